# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The sample arm: rigid-per-bone versus blended skinning, side by side.
add_executable(armature-arm-skinning ArmatureArmSkinning.cxx)
target_include_directories(armature-arm-skinning PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
target_link_libraries(armature-arm-skinning PRIVATE
  Armature::Filters Armature::Rendering
  VTK::FiltersCore VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS armature-arm-skinning
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS armature-arm-skinning RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(BUILD_TESTING)
  # Headless smoke test (needs a display for GLX: run ctest under xvfb-run).
  add_test(NAME Example.ArmSkinning
    COMMAND armature-arm-skinning --frames "${CMAKE_CURRENT_BINARY_DIR}/frames" --fps 4 --size 400x200)
  set_tests_properties(Example.ArmSkinning PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote 9 frames to")
endif()
