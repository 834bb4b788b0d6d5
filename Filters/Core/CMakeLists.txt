# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# VTK-free math core: plain C++17 + GLM. Each job or function has its own file pair.
add_library(ArmatureCore OBJECT
  ArmatureJob.cxx
  ArmatureMath.cxx
  SkeletonHierarchy.cxx
  Skeleton.cxx
  LocalToWorldJob.cxx
  SkinningPaletteJob.cxx
  PosePaletteJob.cxx
  CrowdPoseJob.cxx
  SkinningJob.cxx
  SkinningJobCommon.cxx
  DualQuaternionSkinningJob.cxx
  SkinWeights.cxx
  SkinWeightTools.cxx
  KeyframeTrack.cxx
  AnimationClip.cxx
  BVHParser.cxx
  BVHWriter.cxx
  Retarget.cxx
  JointMapSearch.cxx
  GLTFSkeletonMapping.cxx
  GLTFBindFrame.cxx
  JointLimits.cxx
  TwoBoneSolver.cxx
  IKChainSolver.cxx
  CCDSolver.cxx
  FABRIKSolver.cxx
  BlendingJob.cxx
  RootMotion.cxx
  AimSolver.cxx
  MorphJob.cxx
  )
set_target_properties(ArmatureCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ArmatureCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(ArmatureCore PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(ArmatureCore PUBLIC glm::glm)
# Automatic skin weights: OpenMesh for the mesh connectivity, Eigen's sparse Cholesky for the
# bone heat solves. Both stay private (only SkinWeights*.cxx and SkinWeightsMesh.h include
# them); targets consuming $<TARGET_OBJECTS:ArmatureCore> link OpenMeshCore themselves.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
target_link_libraries(ArmatureCore PRIVATE Eigen3::Eigen OpenMeshCore)
# CrowdPoseJob's AVX2 and AVX-512 lanes compute the same bits as the scalar sampling, FK and
# palette code only if no multiply-add is fused (GCC in GNU mode and Clang fuse by default);
# square roots vectorise only without errno (which nothing reads); its vectors never cross a
# function boundary (always inlined), so GCC's note on their calling convention is moot.
# The dual-quaternion hemisphere table, built 4 pairs at a time, holds the same bits as the
# scalar dot product only if no multiply-add is fused either (the kernels' fused
# multiply-adds are explicit).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(CrowdPoseJob.cxx PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-Wno-psabi")
  set_source_files_properties(DualQuaternionSkinningJob.cxx PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off")
endif()
