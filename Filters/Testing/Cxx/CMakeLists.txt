vtk_add_test_cxx(vtkArmatureFiltersCxxTests tests
  NO_DATA NO_VALID
  TestSkeletonBuilder.cxx
  TestForwardKinematicsFilter.cxx
  TestKeyframeAnimation.cxx
  TestSkinningFilter.cxx
  TestSkinningBadInput.cxx
  TestSkeletonBadInput.cxx
  )
vtk_test_cxx_executable(vtkArmatureFiltersCxxTests tests)
