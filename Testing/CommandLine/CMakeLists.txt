# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the `armature` tool: files in, files out, exit codes and messages.
add_executable(TestArmatureCLI TestArmatureCLI.cxx)
target_link_libraries(TestArmatureCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.SkinAndInfo
  COMMAND TestArmatureCLI $<TARGET_FILE:armature> "${CMAKE_CURRENT_BINARY_DIR}/cli-temp")
add_executable(TestArmatureSkinMethodCLI TestArmatureSkinMethodCLI.cxx)
target_link_libraries(TestArmatureSkinMethodCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.SkinMethod
  COMMAND TestArmatureSkinMethodCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-method-temp")
add_executable(TestArmatureGLTFCLI TestArmatureGLTFCLI.cxx)
target_link_libraries(TestArmatureGLTFCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOXML)
add_test(NAME Armature.CLI.GLTF
  COMMAND TestArmatureGLTFCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-gltf-temp")
add_executable(TestArmatureBVHCLI TestArmatureBVHCLI.cxx)
target_link_libraries(TestArmatureBVHCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.BVH
  COMMAND TestArmatureBVHCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data/walk.bvh"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-bvh-temp")
add_executable(TestArmatureIKCLI TestArmatureIKCLI.cxx)
target_link_libraries(TestArmatureIKCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.IK
  COMMAND TestArmatureIKCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-ik-temp")
# `armature pose --layer/--mask` and `armature ik --solver aim` / --pole (issue 17).
add_executable(TestArmatureLayersCLI TestArmatureLayersCLI.cxx)
target_link_libraries(TestArmatureLayersCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.Layers
  COMMAND TestArmatureLayersCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-layers-temp")
# `armature render --method` and `--gpu`: pictures compared with vtkImageDifference (needs a
# display: ctest under xvfb-run).
add_executable(TestArmatureRenderCLI TestArmatureRenderCLI.cxx)
target_link_libraries(TestArmatureRenderCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOImage VTK::IOXML)
add_test(NAME Armature.CLI.RenderGPUAndMethod
  COMMAND TestArmatureRenderCLI $<TARGET_FILE:armature> "${CMAKE_CURRENT_BINARY_DIR}/cli-render-temp")
# glTF materials in `armature render`: textures, colours, --no-materials, unusable textures.
add_executable(TestArmatureRenderMaterialsCLI TestArmatureRenderMaterialsCLI.cxx)
target_link_libraries(TestArmatureRenderMaterialsCLI PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore VTK::IOCore VTK::IOImage)
add_test(NAME Armature.CLI.RenderMaterials
  COMMAND TestArmatureRenderMaterialsCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-render-materials-temp")
# Both render tests start many `armature render` processes on one X server; run side by side
# they were seen to fail opening the display (":101"), so they take turns.
set_tests_properties(Armature.CLI.RenderGPUAndMethod Armature.CLI.RenderMaterials PROPERTIES
  RESOURCE_LOCK ArmatureRenderCLI)
# The conventions of every command: --help, exit codes, times outside the clip, no display,
# numbers and JSON, stderr free of VTK's raw output.
add_executable(TestArmatureCLIConventions TestArmatureCLIConventions.cxx)
target_link_libraries(TestArmatureCLIConventions PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.Conventions
  COMMAND TestArmatureCLIConventions $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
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
add_executable(TestArmatureComposableCLI TestArmatureComposableCLI.cxx)
target_link_libraries(TestArmatureComposableCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML)
add_test(NAME Armature.CLI.Composable
  COMMAND TestArmatureComposableCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-composable-temp")
# `armature convert`: formats round trip, units, exit codes (its glTF files are validated by
# Armature::Validator-Convert when the glTF-Validator is found).
add_executable(TestArmatureConvertCLI TestArmatureConvertCLI.cxx)
target_link_libraries(TestArmatureConvertCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.Convert
  COMMAND TestArmatureConvertCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-convert")
set_tests_properties(Armature.CLI.Convert PROPERTIES FIXTURES_SETUP ArmatureConvertFiles)
# Pictures (issue 18 item 4): --frames framing every frame, --follow, --view, --labels, checked
# on the written PNGs' pixels (needs a display: ctest under xvfb-run).
add_executable(TestArmatureRenderFramingCLI TestArmatureRenderFramingCLI.cxx)
target_link_libraries(TestArmatureRenderFramingCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
add_test(NAME Armature.CLI.RenderFraming
  COMMAND TestArmatureRenderFramingCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-framing-temp")
# One option vocabulary (issue 18 item 5): every subcommand's and example's usage spells the
# shared options one way; the tool's other spellings write the same files.
add_executable(TestArmatureCLIVocabulary TestArmatureCLIVocabulary.cxx)
target_link_libraries(TestArmatureCLIVocabulary PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.Vocabulary
  COMMAND TestArmatureCLIVocabulary $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_CURRENT_BINARY_DIR}/cli-vocabulary-temp"
    $<TARGET_FILE:armature-arm-skinning> $<TARGET_FILE:armature-gltf-character>
    $<TARGET_FILE:armature-ik-reach> $<TARGET_FILE:armature-bvh-playback>
    $<TARGET_FILE:armature-bvh-retarget> $<TARGET_FILE:armature-gpu-skinning-bench>)
# `armature retarget`: the CMU walk onto RiggedFigure and Fox with the automatic map (printed,
# read back), as .glb compared with the same retargeting in-process and as .bvh; bad maps,
# inputs and outputs.
add_executable(TestArmatureRetargetCLI TestArmatureRetargetCLI.cxx)
target_link_libraries(TestArmatureRetargetCLI PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME Armature.CLI.Retarget
  COMMAND TestArmatureRetargetCLI $<TARGET_FILE:armature> "${PROJECT_SOURCE_DIR}/Testing/Data"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/cli-retarget")
set_tests_properties(Armature.CLI.Retarget PROPERTIES FIXTURES_SETUP ArmatureRetargetFiles)
