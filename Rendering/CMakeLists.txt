# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkGLTFMaterial
  vtkGLTFMaterialArrays
  vtkSkeletonAnimationPlayer
  vtkSkeletonGlyphFilter
  vtkSkeletonRepresentation
  vtkSkinWeightColoring
  vtkSkinWeightRepresentation
  vtkSkinnedPolyDataMapper
  )
# vtkSkinnedPolyDataMapper and vtkSkinWeightColoring read the skeleton and the influences with
# the Filters module's exported bridge (Filters/ArmatureSkeletonIO.h, ArmatureInfluenceIO.h),
# and the mapper builds its palette with the core, which the Filters library keeps hidden: the
# core's objects are compiled in here too, as in Filters (GLM stays private: no wrapped header
# includes it).
vtk_module_add_module(Armature::Rendering
  CLASSES ${classes}
  SOURCES $<TARGET_OBJECTS:ArmatureCore>)
# Relative to this folder: the ParaView plugin (Plugin/, a project of its own) builds it too.
vtk_module_include(Armature::Rendering PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/../Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Core")
vtk_module_link(Armature::Rendering PRIVATE glm::glm)
# The core's skin weight objects call OpenMesh (see Filters/CMakeLists.txt).
vtk_module_find_package(PACKAGE OpenMesh)
vtk_module_link(Armature::Rendering PRIVATE OpenMeshCore)
vtk_module_definitions(Armature::Rendering PRIVATE GLM_ENABLE_EXPERIMENTAL)
