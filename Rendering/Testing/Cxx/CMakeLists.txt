# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Unit tests (no baseline) and regression image tests (baselines in ../Data/Baseline, compared
# by vtkRegressionTestImage). All need a display: run them under xvfb-run.
vtk_add_test_cxx(vtkArmatureRenderingCxxTests tests
  NO_DATA
  TestBVHSkeleton.cxx
  TestSkeletonBlendLayers.cxx
  TestRootMotionPath.cxx
  TestSkeletonGlyphFilter.cxx,NO_VALID
  TestSkinWeightColoring.cxx,NO_VALID
  TestSkeletonAnimationPlayer.cxx,NO_VALID
  TestSampleArmPoses.cxx
  TestSkinWeightDisplay.cxx
  TestRiggedFigureSkeleton.cxx
  TestSkeletonFromFile.cxx
  TestIKReach.cxx
  TestInverseKinematicsCharacter.cxx
  TestSkinningDualQuaternionTwist.cxx
  TestMorphTargetsTwoTimes.cxx
  TestSkinWeightsSampleArm.cxx
  TestSkinnedPolyDataMapper.cxx
  TestSkinnedPolyDataMapperManyJoints.cxx
  TestSkinnedPolyDataMapperRiggedFigure.cxx
  TestSkinnedPolyDataMapperCrowd.cxx
  TestGLTFRigidMechanism.cxx
  TestGLTFMaterialRendering.cxx
  TestGLTFMaterialFeatures.cxx
  TestGLTFWrittenMaterialRendering.cxx,NO_VALID
  TestGLTFMaterialImages.cxx,NO_VALID
  TestSkinnedPolyDataMapperErrors.cxx,NO_VALID
  TestSkinnedPolyDataMapperOptions.cxx,NO_VALID
  )
vtk_test_cxx_executable(vtkArmatureRenderingCxxTests tests RENDERING_FACTORY)
target_compile_definitions(vtkArmatureRenderingCxxTests PRIVATE
  ARMATURE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
