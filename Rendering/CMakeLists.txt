set(classes
  vtkSkeletonAnimationPlayer
  vtkSkeletonGlyphFilter
  vtkSkeletonRepresentation
  vtkSkinWeightColoring
  vtkSkinWeightRepresentation
  vtkSkinnedPolyDataMapper
  )
vtk_module_add_module(Armature::Rendering
  CLASSES ${classes})
# vtkSkinnedPolyDataMapper and vtkSkinWeightColoring read the skeleton and the influences, and
# the mapper builds its palette, with the Filters module's private bridge and core (GLM stays
# private: no wrapped header includes them).
vtk_module_include(Armature::Rendering PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters"
  "${PROJECT_SOURCE_DIR}/Filters/Core")
vtk_module_link(Armature::Rendering PRIVATE glm::glm)
vtk_module_definitions(Armature::Rendering PRIVATE GLM_ENABLE_EXPERIMENTAL)
