set(classes
  vtkBVHReader
  vtkCCDInverseKinematics
  vtkFABRIKInverseKinematics
  vtkForwardKinematics
  vtkGLTFCharacterReader
  vtkInverseKinematicsBase
  vtkIterativeInverseKinematics
  vtkKeyframeAnimation
  vtkSkeletonBuilder
  vtkSkeletonReader
  vtkSkeletonRetarget
  vtkSkinningFilter
  vtkSkinWeights
  vtkSkinWeightTools
  vtkTwoBoneInverseKinematics
  )

set(private_headers
  ArmatureGLTFAccessor.h
  ArmatureIKIO.h
  ArmatureInfluenceIO.h
  ArmatureSkeletonIO.h
  ArmatureSkinWeightsIO.h
  )

set(sources
  ArmatureGLTFAccessor.cxx
  ArmatureIKIO.cxx
  ArmatureInfluenceIO.cxx
  ArmatureSkeletonIO.cxx
  ArmatureSkinWeightsIO.cxx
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
