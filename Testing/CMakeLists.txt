# Unit tests of the VTK-free core (GoogleTest), command-line tests and fuzzers.
add_subdirectory(Core)
if(ARMATURE_BUILD_FUZZERS)
  add_subdirectory(Fuzz)
endif()
