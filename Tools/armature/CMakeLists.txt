# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The `armature` command-line tool (info, skin, pose, ik, render, convert, retarget), installed to bin/. A product,
# not an example: it uses the Armature libraries only, never the examples' headers.
add_executable(armature
  armature.cxx
  ArmatureCommands.cxx
  ArmatureBVHCommands.cxx
  ArmatureCLIUtilities.cxx
  ArmatureConvert.cxx
  ArmatureRetarget.cxx
  ArmatureGLTFInfo.cxx
  ArmaturePose.cxx
  ArmatureLayers.cxx
  ArmatureIK.cxx
  )
target_link_libraries(armature PRIVATE
  Armature::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore VTK::IOXML)
install(TARGETS armature RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

# `armature render`: off-screen pictures, frames and movies through Armature::Rendering.
target_sources(armature PRIVATE ArmatureRender.cxx ArmatureDisplay.cxx)
# Xlib checks the display before VTK's GLX window would abort without one.
find_package(X11 QUIET)
if(TARGET X11::X11)
  target_link_libraries(armature PRIVATE X11::X11)
  target_compile_definitions(armature PRIVATE ARMATURE_HAVE_XLIB)
endif()
target_link_libraries(armature PRIVATE
  Armature::Rendering
  VTK::FiltersExtraction VTK::FiltersGeometry VTK::IOImage VTK::InteractionStyle VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2)
if(TARGET VTK::IOOggTheora)
  # Debian's VTK has no FFMPEG writer; Ogg Theora is its movie writer.
  target_link_libraries(armature PRIVATE VTK::IOOggTheora)
  target_compile_definitions(armature PRIVATE ARMATURE_HAVE_OGG_THEORA)
endif()
vtk_module_autoinit(TARGETS armature
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
# The bundled default character of `armature render` (RiggedFigure, CC-BY 4.0, Cesium): read
# from the source tree in a build, from share/armature once installed.
set(_armature_character "${PROJECT_SOURCE_DIR}/Testing/Data/RiggedFigure.gltf")
# Relative to the installed binary too, so that a prefix moved or chosen at install time
# (`cmake --install --prefix`) still finds it.
file(RELATIVE_PATH _armature_relative_character "${CMAKE_INSTALL_FULL_BINDIR}"
  "${CMAKE_INSTALL_FULL_DATADIR}/armature/RiggedFigure.gltf")
target_compile_definitions(armature PRIVATE
  "ARMATURE_SOURCE_CHARACTER=\"${_armature_character}\""
  "ARMATURE_RELATIVE_CHARACTER=\"${_armature_relative_character}\""
  "ARMATURE_INSTALLED_CHARACTER=\"${CMAKE_INSTALL_FULL_DATADIR}/armature/RiggedFigure.gltf\"")
if(EXISTS "${_armature_character}")
  install(FILES "${_armature_character}" DESTINATION "${CMAKE_INSTALL_DATADIR}/armature"
    COMPONENT runtime)
  install(FILES DefaultCharacter.md DESTINATION "${CMAKE_INSTALL_DATADIR}/armature"
    RENAME RiggedFigure.LICENSE.md COMPONENT runtime)
endif()

if(BUILD_TESTING)
  # `armature render` end to end (off screen, but GLX needs a display: ctest under xvfb-run).
  set(_render_out "${CMAKE_CURRENT_BINARY_DIR}/render-test")
  add_test(NAME Armature.CLI.Render
    COMMAND armature render --skeleton --size 320x240 -o "${_render_out}/default.png")
  set_tests_properties(Armature.CLI.Render PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*default.png")
  set(_movie "")
  if(TARGET VTK::IOOggTheora)
    set(_movie --movie "${_render_out}/clip.ogv")
  endif()
  add_test(NAME Armature.CLI.RenderFrames
    COMMAND armature render --frames "${_render_out}/frames" --fps 6 --size 160x120 ${_movie})
  set_tests_properties(Armature.CLI.RenderFrames PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote [0-9]+ frames")
  add_test(NAME Armature.CLI.RenderWeights
    COMMAND armature render --weights 1 --size 320x240 -o "${_render_out}/weights.png")
  set_tests_properties(Armature.CLI.RenderWeights PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*weights.png")
  add_test(NAME Armature.CLI.RenderUsage COMMAND armature render --time 1)
  set_tests_properties(Armature.CLI.RenderUsage PROPERTIES
    PASS_REGULAR_EXPRESSION "error: nothing to write")
  # An empty ARMATURE_DEFAULT_CHARACTER stands for a tree without the bundled character.
  add_test(NAME Armature.CLI.RenderNoCharacter
    COMMAND armature render -o "${_render_out}/none.png")
  set_tests_properties(Armature.CLI.RenderNoCharacter PROPERTIES
    ENVIRONMENT "ARMATURE_DEFAULT_CHARACTER="
    PASS_REGULAR_EXPRESSION "armature render: error: no file given and the bundled character")
  add_test(NAME Armature.CLI.RenderBadJoint
    COMMAND armature render --weights no_such_joint -o "${_render_out}/bad.png")
  set_tests_properties(Armature.CLI.RenderBadJoint PROPERTIES
    PASS_REGULAR_EXPRESSION "armature render: error: .*no joint named 'no_such_joint'")
endif()
