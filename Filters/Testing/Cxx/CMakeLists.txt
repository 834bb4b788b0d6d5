vtk_add_test_cxx(vtkArmatureFiltersCxxTests tests
  NO_DATA NO_VALID
  TestSkeletonBuilder.cxx
  TestForwardKinematicsFilter.cxx
  TestKeyframeAnimation.cxx
  TestSkinningFilter.cxx
  TestSkinningBadInput.cxx
  TestSkinningProgress.cxx
  TestSkinningDualQuaternion.cxx
  TestSkinWeightsFilter.cxx
  TestSkeletonBadInput.cxx
  TestGLTFCharacterReader.cxx
  TestGLTFInterpolation.cxx
  TestGLTFMoreInfluences.cxx
  TestGLTFBadInput.cxx
  TestBVHReader.cxx
  TestBVHReaderBadInput.cxx
  TestSkeletonRetarget.cxx
  TestInverseKinematicsFilters.cxx
  TestInverseKinematicsBadInput.cxx
  TestInverseKinematicsAnimatedTarget.cxx
  )
vtk_test_cxx_executable(vtkArmatureFiltersCxxTests tests)
target_compile_definitions(vtkArmatureFiltersCxxTests PRIVATE
  ARMATURE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
