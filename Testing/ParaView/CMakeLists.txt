# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the ParaView plugin with pvbatch (headless, offscreen), serially and under
# mpiexec -n 2. pvbatch needs ParaView's Python package (paraview.simple), which is
# python3-paraview on Debian: that package cannot be installed next to python3-vtk9 (it
# conflicts with it), so scripts/install-dependencies.sh --paraview unpacks its files into
# /opt/armature/python3-paraview instead (nothing else on the system changes), and the tests
# put that folder first on pvbatch's PYTHONPATH.
get_filename_component(_armature_pv_prefix "${ARMATURE_PARAVIEW_DIR}/../../../.." ABSOLUTE)
find_program(ARMATURE_PVBATCH NAMES pvbatch
  HINTS "${_armature_pv_prefix}/bin"
  DOC "ParaView's pvbatch, to test the plugin")
find_path(ARMATURE_PARAVIEW_PYTHONPATH NAMES paraview/simple.py
  PATHS
    "/opt/armature/python3-paraview/usr/lib/python3/dist-packages"
    "${_armature_pv_prefix}/lib/python3/dist-packages"
    "${_armature_pv_prefix}/${CMAKE_INSTALL_LIBDIR}/paraview-${ARMATURE_PARAVIEW_VERSION}/site-packages"
  NO_DEFAULT_PATH
  DOC "Folder holding ParaView's Python package `paraview` (pvbatch's PYTHONPATH)")
if(NOT ARMATURE_PVBATCH OR NOT ARMATURE_PARAVIEW_PYTHONPATH)
  message(STATUS "Armature: no pvbatch or no ParaView Python package "
    "(scripts/install-dependencies.sh --paraview): ParaView plugin tests skipped")
  return()
endif()

set(_armature_pv_env "PYTHONPATH=${ARMATURE_PARAVIEW_PYTHONPATH}")
set(_armature_pv_script "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureParaView.py")
# The IK proxies must work whenever the IK filters are part of Filters/.
set(_armature_pv_ik "")
if(EXISTS "${PROJECT_SOURCE_DIR}/Filters/vtkTwoBoneInverseKinematics.h")
  set(_armature_pv_ik "--require-ik")
endif()

add_test(NAME Armature.ParaView.Plugin
  COMMAND "${ARMATURE_PVBATCH}" --force-offscreen-rendering "${_armature_pv_script}"
          "${ARMATURE_PARAVIEW_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/serial-temp"
          "${PROJECT_SOURCE_DIR}/Testing/Data/walk.bvh" ${_armature_pv_ik})
set_tests_properties(Armature.ParaView.Plugin PROPERTIES
  ENVIRONMENT "${_armature_pv_env}"
  PASS_REGULAR_EXPRESSION "armature paraview: all checks passed"
  TIMEOUT 300)

if(ARMATURE_MPIEXEC_PREFIX)
  add_test(NAME Armature.ParaView.PluginMPI
    COMMAND ${ARMATURE_MPIEXEC_PREFIX} -n 2
            "${ARMATURE_PVBATCH}" --force-offscreen-rendering "${_armature_pv_script}"
            "${ARMATURE_PARAVIEW_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/mpi-temp" --mpi
            ${_armature_pv_ik})
  set_tests_properties(Armature.ParaView.PluginMPI PROPERTIES
    ENVIRONMENT "${_armature_pv_env}"
    PASS_REGULAR_EXPRESSION "armature paraview: all checks passed \\(2 ranks\\)"
    PROCESSORS 2
    TIMEOUT 300)
endif()

# A character as a user meets it (RiggedFigure.gltf): the proxies' labels, the reader's mesh and
# skeleton in one frame, the weight colouring, the retarget filter, and a picture of the skinned
# figure under its bone glyphs against a baseline (rendering needs a display: ctest under
# xvfb-run, as the image tests).
add_test(NAME Armature.ParaView.Character
  COMMAND "${ARMATURE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureParaViewCharacter.py"
          "${ARMATURE_PARAVIEW_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Plugin/Armature/Armature.xml"
          "${PROJECT_SOURCE_DIR}/Testing/Data" "${CMAKE_CURRENT_BINARY_DIR}/character-temp"
          -V "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestArmatureParaViewCharacter.png")
set_tests_properties(Armature.ParaView.Character PROPERTIES
  ENVIRONMENT "${_armature_pv_env}"
  PASS_REGULAR_EXPRESSION "armature paraview character: all checks passed"
  TIMEOUT 300)

# A scene as glTF files hold them (written by the script): a rigid mesh on an animated node and
# a morphing mesh, through the plugin's reader and skinning filter, against the closed form and
# VTK's own vtkGLTFReader outside ParaView's pipeline.
add_test(NAME Armature.ParaView.Scene
  COMMAND "${ARMATURE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureParaViewScene.py"
          "${ARMATURE_PARAVIEW_PLUGIN_FILE}" "${CMAKE_CURRENT_BINARY_DIR}/scene-temp")
set_tests_properties(Armature.ParaView.Scene PROPERTIES
  ENVIRONMENT "${_armature_pv_env}"
  PASS_REGULAR_EXPRESSION "armature paraview scene: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL:"
  TIMEOUT 300)

# File > Save Data: the glTF character and BVH writer proxies are what the writer factory
# picks for a skeleton (and not for other polydata); RiggedFigure.gltf (with its mesh) and
# walk.bvh written through them read back with the plugin's readers to the same joints, clips
# and joint positions; the written glTF files validated when the glTF-Validator is installed.
set(_armature_pv_validator "")
if(ARMATURE_NODE_EXECUTABLE AND ARMATURE_GLTF_VALIDATOR_MODULES)
  set(_armature_pv_validator --validator "${ARMATURE_NODE_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Testing/Validator/validate.js" "${ARMATURE_GLTF_VALIDATOR_MODULES}")
endif()
add_test(NAME Armature.ParaView.Writers
  COMMAND "${ARMATURE_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureParaViewWriters.py"
          "${ARMATURE_PARAVIEW_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}/Testing/Data"
          "${CMAKE_CURRENT_BINARY_DIR}/writers-temp" ${_armature_pv_validator})
set_tests_properties(Armature.ParaView.Writers PROPERTIES
  ENVIRONMENT "${_armature_pv_env}"
  PASS_REGULAR_EXPRESSION "armature paraview writers: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL:"
  TIMEOUT 300)
