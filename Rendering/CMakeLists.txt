set(classes
  vtkSkeletonAnimationPlayer
  vtkSkeletonGlyphFilter
  vtkSkeletonRepresentation
  vtkSkinWeightColoring
  vtkSkinWeightRepresentation
  )
vtk_module_add_module(Armature::Rendering
  CLASSES ${classes})
