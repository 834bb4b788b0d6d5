# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# armature-bvh-playback: plays a BVH motion-capture take with the skeleton renderer.
if(NOT TARGET Armature::Rendering)
  return()
endif()
add_executable(armature-bvh-playback BVHPlayback.cxx)
target_link_libraries(armature-bvh-playback PRIVATE
  Armature::Filters Armature::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersSources
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS armature-bvh-playback
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS armature-bvh-playback RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(BUILD_TESTING)
  # Smoke test: three frames off-screen (needs a display: run under xvfb-run).
  add_test(NAME Example.BVHPlayback
    COMMAND armature-bvh-playback "${PROJECT_SOURCE_DIR}/Testing/Data/walk.bvh"
      --frames "${CMAKE_CURRENT_BINARY_DIR}/frames" --fps 1)
  set_tests_properties(Example.BVHPlayback PROPERTIES PASS_REGULAR_EXPRESSION "wrote 3 frames to")
endif()
