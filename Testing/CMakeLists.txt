# Unit tests of the VTK-free core (GoogleTest), command-line tests and fuzzers.
add_subdirectory(Core)
add_subdirectory(CommandLine)
if(ARMATURE_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif()
