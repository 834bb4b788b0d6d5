# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# armature-bvh-retarget: a BVH take drives a glTF character's skeleton through a joint-name
# mapping table (vtkSkeletonRetarget), and vtkSkinningFilter moves the character's skin.
if(NOT TARGET Armature::Rendering)
  return()
endif()
add_executable(armature-bvh-retarget BVHRetarget.cxx)
target_compile_definitions(armature-bvh-retarget PRIVATE
  ARMATURE_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data")
target_link_libraries(armature-bvh-retarget PRIVATE
  Armature::Filters Armature::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::FiltersGeneral VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS armature-bvh-retarget
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS armature-bvh-retarget RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(BUILD_TESTING)
  # Smoke test: three frames off-screen (needs a display: run under xvfb-run).
  add_test(NAME Example.BVHRetarget
    COMMAND armature-bvh-retarget --frames "${CMAKE_CURRENT_BINARY_DIR}/frames" --fps 1)
  set_tests_properties(Example.BVHRetarget PROPERTIES PASS_REGULAR_EXPRESSION "wrote 3 frames to")
endif()
