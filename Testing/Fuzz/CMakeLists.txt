# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets: each <name>.cxx defines LLVMFuzzerTestOneInput and has a seed corpus in
# corpus/<dir> (crash inputs found later go there too, as regression inputs).
#
# ARMATURE_BUILD_FUZZERS=ON (clang only): libFuzzer executables bin/<name>, run by
# scripts/fuzz.sh, e.g.
#   bin/FuzzBVHParser -dict=Testing/Fuzz/FuzzBVHParser.dict -max_total_time=60 \
#     <scratch corpus folder> Testing/Fuzz/corpus/bvh
# Any other build: bin/<name>Replay (the target linked with FuzzReplay.cxx) replays its corpus
# as the ctest Armature.Fuzz.<name>.Corpus, so a plain build, and the sanitizer build, check
# every corpus input.
#
# armature_add_fuzzer(<name> <corpus dir> FUZZ <libs...> REPLAY <libs...>): the libraries the
# libFuzzer and the replay executables link. scripts/fuzz.sh reads the first two arguments.

if(ARMATURE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARMATURE_BUILD_FUZZERS needs clang with libFuzzer "
      "(configure with -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()

  set(ARMATURE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  set(_armature_fuzz_instrument
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)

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
  target_compile_options(ArmatureCoreFuzz PRIVATE ${_armature_fuzz_instrument})
  target_include_directories(ArmatureCoreFuzz PUBLIC
    $<TARGET_PROPERTY:ArmatureCore,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(ArmatureCoreFuzz PUBLIC
    $<TARGET_PROPERTY:ArmatureCore,INTERFACE_COMPILE_DEFINITIONS>)
  # ArmatureCore's own link libraries (glm, and Eigen and OpenMesh for the skin weights),
  # whose imported targets are local to Filters/Core: found again here.
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(OpenMesh REQUIRED)
  target_link_libraries(ArmatureCoreFuzz PUBLIC
    $<TARGET_PROPERTY:ArmatureCore,LINK_LIBRARIES>)

  # The glTF reader path of the Filters module (the reader, its loader workarounds, document
  # builder and accessor decoding, and the skeleton I/O), instrumented likewise over
  # ArmatureCoreFuzz, in place of the module's library. VTK's own vtkGLTFDocumentLoader is
  # Debian's, uninstrumented: a wild access inside it shows as a SEGV, not as an ASan report.
  set(_armature_filters "${PROJECT_SOURCE_DIR}/Filters")
  add_library(ArmatureGLTFReaderFuzz OBJECT
    "${_armature_filters}/vtkGLTFCharacterReader.cxx"
    "${_armature_filters}/ArmatureGLTFAccessor.cxx"
    "${_armature_filters}/ArmatureGLTFDocument.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentClips.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentImages.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentMaterials.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentMeshes.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentMorphs.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentRigid.cxx"
    "${_armature_filters}/ArmatureGLTFDocumentSkeleton.cxx"
    "${_armature_filters}/ArmatureGLTFLoader.cxx"
    "${_armature_filters}/ArmatureImageIO.cxx"
    "${_armature_filters}/ArmatureSkeletonIO.cxx")
  target_compile_options(ArmatureGLTFReaderFuzz PRIVATE ${_armature_fuzz_instrument})
  target_include_directories(ArmatureGLTFReaderFuzz PUBLIC
    "${_armature_filters}" "${PROJECT_BINARY_DIR}/Filters")
  target_link_libraries(ArmatureGLTFReaderFuzz PUBLIC ArmatureCoreFuzz
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
    VTK::CommonTransforms VTK::IOGeometry VTK::IOImage VTK::vtksys)
endif()

function(armature_add_fuzzer name corpus)
  cmake_parse_arguments(PARSE_ARGV 2 _fuzz "" "" "FUZZ;REPLAY")
  if(ARMATURE_BUILD_FUZZERS)
    add_executable(${name} ${name}.cxx)
    target_link_libraries(${name} PRIVATE ${_fuzz_FUZZ})
    target_compile_options(${name} PRIVATE ${ARMATURE_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE ${ARMATURE_FUZZ_FLAGS})
  else()
    add_executable(${name}Replay ${name}.cxx FuzzReplay.cxx)
    target_link_libraries(${name}Replay PRIVATE ${_fuzz_REPLAY})
    add_test(NAME Armature.Fuzz.${name}.Corpus
      COMMAND ${name}Replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}")
    set_tests_properties(Armature.Fuzz.${name}.Corpus PROPERTIES LABELS "fuzz")
  endif()
endfunction()

armature_add_fuzzer(FuzzBVHParser bvh
  FUZZ ArmatureCoreFuzz REPLAY ArmatureCore)
armature_add_fuzzer(FuzzSkeletonAndSkinning skinning
  FUZZ ArmatureCoreFuzz REPLAY ArmatureCore)
# The replay links the module's library; the private headers it includes (the skeleton I/O)
# come from the source folders.
# (Objects of an OBJECT library reach only the targets that link it directly: both are named.)
armature_add_fuzzer(FuzzGLTFCharacterReader gltf
  FUZZ ArmatureGLTFReaderFuzz ArmatureCoreFuzz
  REPLAY Armature::Filters glm::glm VTK::CommonCore VTK::CommonDataModel
    VTK::CommonExecutionModel)
if(TARGET FuzzGLTFCharacterReaderReplay)
  target_include_directories(FuzzGLTFCharacterReaderReplay PRIVATE
    "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Filters/Core")
  target_compile_definitions(FuzzGLTFCharacterReaderReplay PRIVATE GLM_ENABLE_EXPERIMENTAL)
endif()
