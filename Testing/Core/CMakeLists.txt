# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ArmatureCoreTests
  TestMath.cxx
  TestSkeletonHierarchy.cxx
  TestForwardKinematics.cxx
  TestPosePaletteJob.cxx
  TestCrowdPoseJob.cxx
  TestJobContract.cxx
  TestSkinningJob.cxx
  TestSkinningFastPath.cxx
  TestSkinningPrecision.cxx
  TestDualQuaternionSkinning.cxx
  TestSkinWeights.cxx
  TestKeyframeTrack.cxx
  TestBVHParser.cxx
  TestBVHWriter.cxx
  TestGLTFSkeletonMapping.cxx
  TestGLTFBindFrame.cxx
  TestInverseKinematics.cxx
  TestBlendingJob.cxx
  TestBlendingOzzCases.cxx
  TestJointMapSearch.cxx
  TestRootMotion.cxx
  TestAimSolver.cxx
  TestMorphJob.cxx
  )
target_compile_definitions(ArmatureCoreTests PRIVATE ARMATURE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
target_link_libraries(ArmatureCoreTests PRIVATE ArmatureCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(ArmatureCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
