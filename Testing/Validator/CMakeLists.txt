# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The Khronos glTF-Validator (npm package gltf-validator, installed by
# scripts/install-dependencies.sh) run with node on the files the writer tests produce: 0
# errors each. Registered only when node and the package are found.
find_program(ARMATURE_NODE_EXECUTABLE NAMES node nodejs)
find_path(ARMATURE_GLTF_VALIDATOR_MODULES gltf-validator/package.json
  PATHS "$ENV{ARMATURE_GLTF_VALIDATOR_PREFIX}/node_modules"
        /opt/armature/gltf-validator/node_modules
        "${PROJECT_SOURCE_DIR}/.deps/gltf-validator/node_modules"
  NO_DEFAULT_PATH)
if(NOT ARMATURE_NODE_EXECUTABLE OR NOT ARMATURE_GLTF_VALIDATOR_MODULES)
  message(STATUS "Armature: glTF-Validator not found (node: ${ARMATURE_NODE_EXECUTABLE}, "
    "package: ${ARMATURE_GLTF_VALIDATOR_MODULES}); run scripts/install-dependencies.sh to "
    "validate the written glTF files")
  return()
endif()
message(STATUS "Armature: glTF-Validator in ${ARMATURE_GLTF_VALIDATOR_MODULES}")

set(_validate "${CMAKE_CURRENT_SOURCE_DIR}/validate.js")
set(_data "${PROJECT_SOURCE_DIR}/Testing/Data")
# The validator itself: the Khronos samples pass, a file with a dangling reference fails.
add_test(NAME Armature::Validator-Samples
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${_data}/RiggedSimple.gltf" "${_data}/RiggedFigure.gltf" "${_data}/SimpleSkin.gltf")
add_test(NAME Armature::Validator-RejectsInvalid
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}" "${_data}/InvalidReference.gltf")
set_tests_properties(Armature::Validator-RejectsInvalid PROPERTIES
  PASS_REGULAR_EXPRESSION "UNRESOLVED_REFERENCE")
# Every file TestGLTFCharacterWriter writes (it sets up the fixture).
add_test(NAME Armature::Validator-GLTFCharacterWriter
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/gltf-writer")
set_tests_properties(Armature::Validator-GLTFCharacterWriter PROPERTIES
  FIXTURES_REQUIRED ArmatureGLTFWriterFiles)
# Every file TestGLTFWriterMaterials writes (materials, textures, samplers, images).
add_test(NAME Armature::Validator-GLTFWriterMaterials
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/gltf-writer-materials")
set_tests_properties(Armature::Validator-GLTFWriterMaterials PROPERTIES
  FIXTURES_REQUIRED ArmatureGLTFWriterMaterialFiles)
# Every file TestGLTFImageFieldData writes (textures from the mesh's field data, bad images).
add_test(NAME Armature::Validator-GLTFImageFieldData
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/gltf-image-field-data")
set_tests_properties(Armature::Validator-GLTFImageFieldData PROPERTIES
  FIXTURES_REQUIRED ArmatureGLTFImageFieldDataFiles)
# Every file TestBVHWriter's BVH -> glTF -> BVH round trip writes (float64 keys in extras).
add_test(NAME Armature::Validator-BVHThroughGLTF
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/bvh-gltf")
set_tests_properties(Armature::Validator-BVHThroughGLTF PROPERTIES
  FIXTURES_REQUIRED ArmatureBVHGLTFFiles)
set_tests_properties(Armature::Validator-Samples Armature::Validator-RejectsInvalid
  Armature::Validator-BVHThroughGLTF Armature::Validator-GLTFCharacterWriter Armature::Validator-GLTFWriterMaterials
  Armature::Validator-GLTFImageFieldData PROPERTIES
  ENVIRONMENT "NODE_PATH=${ARMATURE_GLTF_VALIDATOR_MODULES}"
  LABELS "Armature::Validator")
# Every glTF file the `armature convert` test writes.
add_test(NAME Armature::Validator-Convert
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-convert")
set_tests_properties(Armature::Validator-Convert PROPERTIES
  FIXTURES_REQUIRED ArmatureConvertFiles
  ENVIRONMENT "NODE_PATH=${ARMATURE_GLTF_VALIDATOR_MODULES}"
  LABELS "Armature::Validator")
# Every glTF file the `armature retarget` test writes.
add_test(NAME Armature::Validator-Retarget
  COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-retarget")
set_tests_properties(Armature::Validator-Retarget PROPERTIES
  FIXTURES_REQUIRED ArmatureRetargetFiles
  ENVIRONMENT "NODE_PATH=${ARMATURE_GLTF_VALIDATOR_MODULES}"
  LABELS "Armature::Validator")
