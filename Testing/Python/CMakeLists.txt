# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Python tests of the wrapped `armature` package, run by the interpreter VTK was wrapped for
# (Debian's /usr/bin/python3 with python3-vtk9) with the build tree's package folder on
# PYTHONPATH. (vtk_add_test_python needs a vtkpython target Debian does not export.)
set(_armature_pythonpath "${CMAKE_BINARY_DIR}/${ARMATURE_PYTHON_DESTINATION}")

# The pipeline includes IK whenever the IK filters are part of Filters/.
set(_armature_python_ik "")
if(EXISTS "${PROJECT_SOURCE_DIR}/Filters/vtkTwoBoneInverseKinematics.h")
  set(_armature_python_ik "--require-ik")
endif()
add_test(NAME Armature.Python.Pipeline
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestArmaturePipeline.py"
          "${CMAKE_CURRENT_BINARY_DIR}/pipeline-temp" ${_armature_python_ik})
add_test(NAME Armature.Python.Example
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}"
          "${PROJECT_SOURCE_DIR}/Examples/Python/skin_arm.py"
          --out "${CMAKE_CURRENT_BINARY_DIR}/example-temp")
add_test(NAME Armature.Python.Blend
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureBlend.py")
add_test(NAME Armature.Python.Writers
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureWriters.py")
set_tests_properties(Armature.Python.Writers PROPERTIES
  PASS_REGULAR_EXPRESSION "writers: all checks passed")
add_test(NAME Armature.Python.Crowd
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureCrowd.py")
set_tests_properties(Armature.Python.Crowd PROPERTIES
  PASS_REGULAR_EXPRESSION "crowd: all checks passed")
set_tests_properties(Armature.Python.Pipeline Armature.Python.Example Armature.Python.Blend
  Armature.Python.Writers Armature.Python.Crowd PROPERTIES
  ENVIRONMENT "PYTHONPATH=${_armature_pythonpath}"
  TIMEOUT 120)
# The example prints the hand's tip at each time; the last one is the elbow at 90 degrees
# and the wrist at -45, so the hand (1 long) points at 45 degrees from (4, 3): (4.7071, 3.7071).
set_tests_properties(Armature.Python.Example PROPERTIES
  PASS_REGULAR_EXPRESSION "t=2\\.00 tip=\\(4\\.7071, 3\\.7071, 0\\.0000\\)")
# vtkSkinnedPolyDataMapper from Python against vtkSkinningFilter (needs a display: xvfb-run).
add_test(NAME Armature.Python.GPUSkinning
  COMMAND "${ARMATURE_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestArmatureGPUSkinning.py")
set_tests_properties(Armature.Python.GPUSkinning PROPERTIES
  ENVIRONMENT "PYTHONPATH=${_armature_pythonpath}"
  TIMEOUT 120)
