# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the `armature` tool: files in, files out, exit codes and messages.

# armature_cli_test(<test> <executable> LIBS <libraries...> ARGS <arguments...>): builds
# <executable>.cxx linked with the libraries and registers the test that runs it with the
# `armature` tool's path, then the arguments.
function(armature_cli_test name exe)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBS;ARGS")
  add_executable(${exe} ${exe}.cxx)
  target_link_libraries(${exe} PRIVATE ${arg_LIBS})
  add_test(NAME ${name} COMMAND ${exe} $<TARGET_FILE:armature> ${arg_ARGS})
endfunction()

armature_cli_test(Armature.CLI.SkinAndInfo TestArmatureCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${CMAKE_CURRENT_BINARY_DIR}/cli-temp")
armature_cli_test(Armature.CLI.SkinMethod TestArmatureSkinMethodCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-method-temp")
armature_cli_test(Armature.CLI.GLTF TestArmatureGLTFCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-gltf-temp")
armature_cli_test(Armature.CLI.BVH TestArmatureBVHCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data/walk.bvh"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-bvh-temp")
armature_cli_test(Armature.CLI.IK TestArmatureIKCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-ik-temp")
# `armature pose --layer/--mask` and `armature ik --solver aim` / --pole (issue 17).
armature_cli_test(Armature.CLI.Layers TestArmatureLayersCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-layers-temp")
# `armature render --method` and `--gpu`: pictures compared with vtkImageDifference (needs a
# display: ctest under xvfb-run).
armature_cli_test(Armature.CLI.RenderGPUAndMethod TestArmatureRenderCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage VTK::IOXML
  ARGS "${CMAKE_CURRENT_BINARY_DIR}/cli-render-temp")
# glTF materials in `armature render`: textures, colours, --no-materials, unusable textures.
armature_cli_test(Armature.CLI.RenderMaterials TestArmatureRenderMaterialsCLI
  LIBS VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOCore VTK::IOImage
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-render-materials-temp")
# Both render tests start many `armature render` processes on one X server; run side by side
# they were seen to fail opening the display (":101"), so they take turns.
set_tests_properties(Armature.CLI.RenderGPUAndMethod Armature.CLI.RenderMaterials PROPERTIES
  RESOURCE_LOCK ArmatureRenderCLI)
# The conventions of every command: --help, exit codes, times outside the clip, no display,
# numbers and JSON, stderr free of VTK's raw output.
armature_cli_test(Armature.CLI.Conventions TestArmatureCLIConventions
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-conventions-temp")
# The install (issue 18): the runtime and Python components into a fresh prefix, then the
# installed tool and package run without LD_LIBRARY_PATH (the RPATH of the top-level
# CMakeLists.txt). A sanitized build installs sanitized libraries that a plain interpreter
# cannot load: the Python part is left out there.
set(_armature_installed_python "")
if(ARMATURE_WRAP_PYTHON AND NOT ARMATURE_ENABLE_SANITIZERS)
  set(_armature_installed_python "${ARMATURE_PYTHON_EXECUTABLE}")
endif()
add_test(NAME Armature.CLI.Installed
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DCONFIG=$<CONFIG>"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed"
    "-DBINDIR=${CMAKE_INSTALL_BINDIR}"
    "-DDATADIR=${CMAKE_INSTALL_DATADIR}"
    "-DPYTHON=${_armature_installed_python}"
    "-DPYTHON_DESTINATION=${ARMATURE_PYTHON_DESTINATION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunInstalledTool.cmake")
set_tests_properties(Armature.CLI.Installed PROPERTIES
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "installed: all checks passed")
# Commands compose: a skeleton .vtp carries its pose; .bvh takes as inputs.
armature_cli_test(Armature.CLI.Composable TestArmatureComposableCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-composable-temp")
# `armature convert`: formats round trip, units, exit codes (its glTF files are validated by
# Armature::Validator-Convert when the glTF-Validator is found).
armature_cli_test(Armature.CLI.Convert TestArmatureConvertCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-convert")
set_tests_properties(Armature.CLI.Convert PROPERTIES FIXTURES_SETUP ArmatureConvertFiles)
# Pictures (issue 18 item 4): --frames framing every frame, --follow, --view, --labels, checked
# on the written PNGs' pixels (needs a display: ctest under xvfb-run).
armature_cli_test(Armature.CLI.RenderFraming TestArmatureRenderFramingCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOImage
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-framing-temp")
# One option vocabulary (issue 18 item 5): every subcommand's and example's usage spells the
# shared options one way; the tool's other spellings write the same files.
armature_cli_test(Armature.CLI.Vocabulary TestArmatureCLIVocabulary
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-vocabulary-temp"
    $<TARGET_FILE:armature-arm-skinning> $<TARGET_FILE:armature-gltf-character>
    $<TARGET_FILE:armature-ik-reach> $<TARGET_FILE:armature-bvh-playback>
    $<TARGET_FILE:armature-bvh-retarget> $<TARGET_FILE:armature-gpu-skinning-bench>)
# `armature retarget`: the CMU walk onto RiggedFigure and Fox with the automatic map (printed,
# read back), as .glb compared with the same retargeting in-process and as .bvh; bad maps,
# inputs and outputs.
armature_cli_test(Armature.CLI.Retarget TestArmatureRetargetCLI
  LIBS Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-retarget")
set_tests_properties(Armature.CLI.Retarget PROPERTIES FIXTURES_SETUP ArmatureRetargetFiles)
