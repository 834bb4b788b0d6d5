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
# armature_validator_test(NAME [FIXTURE f] [PASS regex] PATHS files or folders...): validates
# the files (a folder: every glTF file in it), after the tests that set up fixture f.
function(armature_validator_test name)
  cmake_parse_arguments(_v "" "FIXTURE;PASS" "PATHS" ${ARGN})
  add_test(NAME Armature::Validator-${name}
    COMMAND "${ARMATURE_NODE_EXECUTABLE}" "${_validate}" ${_v_PATHS})
  set_tests_properties(Armature::Validator-${name} PROPERTIES
    ENVIRONMENT "NODE_PATH=${ARMATURE_GLTF_VALIDATOR_MODULES}"
    LABELS "Armature::Validator")
  if(_v_FIXTURE)
    set_tests_properties(Armature::Validator-${name} PROPERTIES FIXTURES_REQUIRED ${_v_FIXTURE})
  endif()
  if(_v_PASS)
    set_tests_properties(Armature::Validator-${name} PROPERTIES PASS_REGULAR_EXPRESSION ${_v_PASS})
  endif()
endfunction()
set(_written "${CMAKE_BINARY_DIR}/Testing/Temporary")

# The validator itself: the Khronos samples pass, a file with a dangling reference fails.
armature_validator_test(Samples
  PATHS "${_data}/RiggedSimple.gltf" "${_data}/RiggedFigure.gltf" "${_data}/SimpleSkin.gltf")
armature_validator_test(RejectsInvalid PASS "UNRESOLVED_REFERENCE"
  PATHS "${_data}/InvalidReference.gltf")
# Every file TestGLTFCharacterWriter writes.
armature_validator_test(GLTFCharacterWriter FIXTURE ArmatureGLTFWriterFiles
  PATHS "${_written}/gltf-writer")
# Every file TestGLTFWriterMaterials writes (materials, textures, samplers, images).
armature_validator_test(GLTFWriterMaterials FIXTURE ArmatureGLTFWriterMaterialFiles
  PATHS "${_written}/gltf-writer-materials")
# Every file TestGLTFImageFieldData writes (textures from the mesh's field data, bad images).
armature_validator_test(GLTFImageFieldData FIXTURE ArmatureGLTFImageFieldDataFiles
  PATHS "${_written}/gltf-image-field-data")
# Every file TestBVHWriter's BVH -> glTF -> BVH round trip writes (float64 keys in extras).
armature_validator_test(BVHThroughGLTF FIXTURE ArmatureBVHGLTFFiles PATHS "${_written}/bvh-gltf")
# Every glTF file the `armature convert` and `armature retarget` tests write.
armature_validator_test(Convert FIXTURE ArmatureConvertFiles PATHS "${_written}/cli-convert")
armature_validator_test(Retarget FIXTURE ArmatureRetargetFiles PATHS "${_written}/cli-retarget")
