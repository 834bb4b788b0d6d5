# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# A glTF character playing its clip, skeleton over the semi-transparent skin.
add_executable(armature-gltf-character ArmatureGLTFCharacter.cxx)
target_include_directories(armature-gltf-character PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
target_compile_definitions(armature-gltf-character PRIVATE
  "ARMATURE_DEFAULT_CHARACTER=\"${PROJECT_SOURCE_DIR}/Testing/Data/RiggedFigure.gltf\"")
target_link_libraries(armature-gltf-character PRIVATE
  Armature::Filters Armature::Rendering
  VTK::CommonDataModel VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS armature-gltf-character
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS armature-gltf-character RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(BUILD_TESTING)
  # Headless smoke test: RiggedFigure's 1.25 s clip at 8 fps is 11 frames.
  add_test(NAME Example.GLTFCharacter
    COMMAND armature-gltf-character --frames "${CMAKE_CURRENT_BINARY_DIR}/frames" --fps 8 --size 240x300)
  set_tests_properties(Example.GLTFCharacter PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote 11 frames to")
endif()
