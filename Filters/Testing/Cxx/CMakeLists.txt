# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
vtk_add_test_cxx(vtkArmatureFiltersCxxTests tests
  NO_DATA NO_VALID
  TestSkeletonBuilder.cxx
  TestForwardKinematicsFilter.cxx
  TestKeyframeAnimation.cxx
  TestSkinningFilter.cxx
  TestSkinningBadInput.cxx
  TestSkinningCrowd.cxx
  TestInfluenceArraysBadInput.cxx
  TestSkinningProgress.cxx
  TestSkinningDualQuaternion.cxx
  TestSkinWeightsFilter.cxx
  TestSkeletonBadInput.cxx
  TestGLTFCharacterReader.cxx
  TestGLTFCharacterWriter.cxx
  TestGLTFInterpolation.cxx
  TestGLTFMoreInfluences.cxx
  TestGLTFMorphTargets.cxx
  TestGLTFBadInput.cxx
  TestGLTFDocument.cxx
  TestGLTFReaderPortTimes.cxx
  TestGLTFRigidMeshes.cxx
  TestGLTFMaterials.cxx
  TestGLTFWriterMaterials.cxx
  TestGLTFImageFieldData.cxx
  TestBVHReader.cxx
  TestBVHReaderBadInput.cxx
  TestBVHWriter.cxx
  TestSkeletonRetarget.cxx
  TestRetargetAutomaticMap.cxx
  TestInverseKinematicsFilters.cxx
  TestInverseKinematicsBadInput.cxx
  TestInverseKinematicsAnimatedTarget.cxx
  TestSkeletonBlend.cxx
  TestRootMotionFilter.cxx
  TestAimInverseKinematics.cxx
  )
vtk_test_cxx_executable(vtkArmatureFiltersCxxTests tests)
target_compile_definitions(vtkArmatureFiltersCxxTests PRIVATE
  ARMATURE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
# TestGLTFDocument reaches the glTF reader's document builder, a private header over core
# types (the core's headers and GLM; nothing of the core is linked twice).
target_include_directories(vtkArmatureFiltersCxxTests PRIVATE
  $<TARGET_PROPERTY:ArmatureCore,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(vtkArmatureFiltersCxxTests PRIVATE
  $<TARGET_PROPERTY:ArmatureCore,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(vtkArmatureFiltersCxxTests PRIVATE glm::glm)
# The files the writer test leaves in Testing/Temporary/gltf-writer are validated by
# Armature::Validator-GLTFCharacterWriter (Testing/Validator) when the validator is found.
set_tests_properties(Armature::FiltersCxx-TestGLTFCharacterWriter PROPERTIES
  FIXTURES_SETUP ArmatureGLTFWriterFiles)
# And of the BVH writer's BVH -> glTF -> BVH round trip (Testing/Temporary/bvh-gltf).
set_tests_properties(Armature::FiltersCxx-TestBVHWriter PROPERTIES
  FIXTURES_SETUP ArmatureBVHGLTFFiles)
# The same for the files of the writer's materials test (Testing/Temporary/gltf-writer-materials).
set_tests_properties(Armature::FiltersCxx-TestGLTFWriterMaterials PROPERTIES
  FIXTURES_SETUP ArmatureGLTFWriterMaterialFiles)
# And of the images-in-field-data test (Testing/Temporary/gltf-image-field-data).
set_tests_properties(Armature::FiltersCxx-TestGLTFImageFieldData PROPERTIES
  FIXTURES_SETUP ArmatureGLTFImageFieldDataFiles)

# The same filter-level oracles (sample arm numbers, dual quaternions, vtkGLTFReader's skinning,
# more than 4 influences) on each skinning kernel forced in turn: the SIMD kernels are chosen at run time,
# so without these a CPU's default would be the only path tested here. A kernel this CPU lacks
# falls back as Auto does (the core tests check that it is reported).
# Each kernel's runs write their scratch files in a folder of their own: the same test under
# another kernel may run at the same time (ctest -j) and would read a file half written.
foreach(kernel reference avx2 avx512)
  set(_armature_kernel_temp "${CMAKE_BINARY_DIR}/Testing/Temporary/kernel-${kernel}")
  file(MAKE_DIRECTORY "${_armature_kernel_temp}")
  foreach(test TestSkinningFilter TestSkinningDualQuaternion TestGLTFCharacterReader
    TestGLTFMoreInfluences)
    add_test(NAME Armature::FiltersCxx-${test}-${kernel}
      COMMAND vtkArmatureFiltersCxxTests ${test} -T "${_armature_kernel_temp}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(Armature::FiltersCxx-${test}-${kernel} PROPERTIES
      ENVIRONMENT "ARMATURE_SKINNING_KERNEL=${kernel}"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|"
      LABELS "Armature::Filters")
  endforeach()
endforeach()
