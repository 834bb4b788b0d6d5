# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# IK reach: CCD, FABRIK and two-bone IK on the sample arm following a moving target.
add_executable(armature-ik-reach ArmatureIKReach.cxx)
target_include_directories(armature-ik-reach PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
target_link_libraries(armature-ik-reach PRIVATE
  Armature::Filters Armature::Rendering
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersSources VTK::InteractionStyle
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS armature-ik-reach
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS armature-ik-reach RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(BUILD_TESTING)
  # Headless smoke test: the target's 4 s loop at 2 fps is 9 frames.
  add_test(NAME Example.IKReach
    COMMAND armature-ik-reach --frames "${CMAKE_CURRENT_BINARY_DIR}/frames" --fps 2 --size 450x170)
  set_tests_properties(Example.IKReach PROPERTIES PASS_REGULAR_EXPRESSION "wrote 9 frames to")
endif()
