# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkAimInverseKinematics
  vtkBVHReader
  vtkBVHWriter
  vtkCCDInverseKinematics
  vtkFABRIKInverseKinematics
  vtkForwardKinematics
  vtkGLTFCharacterReader
  vtkGLTFCharacterWriter
  vtkInverseKinematicsBase
  vtkIterativeInverseKinematics
  vtkKeyframeAnimation
  vtkRootMotion
  vtkSkeletonBlend
  vtkSkeletonBuilder
  vtkSkeletonReader
  vtkSkeletonRetarget
  vtkSkinningFilter
  vtkSkinWeights
  vtkSkinWeightTools
  vtkTwoBoneInverseKinematics
  )

set(private_headers
  ArmatureFileIO.h
  ArmatureGLTFAccessor.h
  ArmatureGLTFBuilder.h
  ArmatureGLTFDocument.h
  ArmatureGLTFLoader.h
  ArmatureIKIO.h
  ArmatureImageIO.h
  ArmatureInfluenceIO.h
  ArmatureMorphIO.h
  ArmatureSkeletonIO.h
  ArmatureSkinWeightsIO.h
  ArmatureTimeIO.h
  )

set(sources
  ArmatureFileIO.cxx
  ArmatureGLTFAccessor.cxx
  ArmatureGLTFBuilder.cxx
  ArmatureGLTFDocument.cxx
  ArmatureGLTFDocumentClips.cxx
  ArmatureGLTFDocumentImages.cxx
  ArmatureGLTFDocumentMaterials.cxx
  ArmatureGLTFDocumentMorphs.cxx
  ArmatureGLTFDocumentMeshes.cxx
  ArmatureGLTFDocumentRigid.cxx
  ArmatureGLTFDocumentSkeleton.cxx
  ArmatureGLTFLoader.cxx
  ArmatureIKIO.cxx
  ArmatureImageIO.cxx
  ArmatureInfluenceIO.cxx
  ArmatureMorphIO.cxx
  ArmatureSkeletonIO.cxx
  ArmatureSkinWeightsIO.cxx
  ArmatureTimeIO.cxx
  $<TARGET_OBJECTS:ArmatureCore>
  )

vtk_module_add_module(Armature::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(Armature::Filters PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
vtk_module_link(Armature::Filters PRIVATE glm::glm)
# The core's skin weights use OpenMesh (connectivity) and Eigen (header-only), privately.
vtk_module_find_package(PACKAGE OpenMesh)
vtk_module_link(Armature::Filters PRIVATE OpenMeshCore)
vtk_module_definitions(Armature::Filters PRIVATE GLM_ENABLE_EXPERIMENTAL)
