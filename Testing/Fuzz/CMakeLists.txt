# libFuzzer targets (ARMATURE_BUILD_FUZZERS=ON, clang only). Run, e.g.:
#   bin/FuzzBVHParser -dict=Testing/Fuzz/FuzzBVHParser.dict -max_total_time=60 \
#     <scratch corpus folder> Testing/Fuzz/corpus/bvh
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARMATURE_BUILD_FUZZERS needs clang with libFuzzer "
    "(configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

set(ARMATURE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# The core sources compiled once more with coverage instrumentation, so that libFuzzer sees
# inside the parsers (ArmatureCore itself stays uninstrumented: the VTK module and the unit
# tests link it without the libFuzzer runtime). Same sources and usage requirements as
# ArmatureCore.
get_target_property(_armature_core_sources ArmatureCore SOURCES)
get_target_property(_armature_core_dir ArmatureCore SOURCE_DIR)
set(_armature_fuzz_core_sources)
foreach(_src IN LISTS _armature_core_sources)
  if(IS_ABSOLUTE "${_src}")
    list(APPEND _armature_fuzz_core_sources "${_src}")
  else()
    list(APPEND _armature_fuzz_core_sources "${_armature_core_dir}/${_src}")
  endif()
endforeach()
add_library(ArmatureCoreFuzz OBJECT ${_armature_fuzz_core_sources})
target_compile_options(ArmatureCoreFuzz PRIVATE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
target_include_directories(ArmatureCoreFuzz PUBLIC
  $<TARGET_PROPERTY:ArmatureCore,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(ArmatureCoreFuzz PUBLIC
  $<TARGET_PROPERTY:ArmatureCore,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(ArmatureCoreFuzz PUBLIC
  $<TARGET_PROPERTY:ArmatureCore,INTERFACE_LINK_LIBRARIES>)

# armature_add_fuzzer(<name>): <name>.cxx defines LLVMFuzzerTestOneInput.
function(armature_add_fuzzer name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ArmatureCoreFuzz)
  target_compile_options(${name} PRIVATE ${ARMATURE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${ARMATURE_FUZZ_FLAGS})
endfunction()

# corpus FuzzBVHParser: bvh
armature_add_fuzzer(FuzzBVHParser)
# corpus FuzzSkeletonAndSkinning: skinning
armature_add_fuzzer(FuzzSkeletonAndSkinning)
