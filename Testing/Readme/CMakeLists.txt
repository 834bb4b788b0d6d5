# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# README.md as a tested document: every shell and Python example runs against this build
# (run_readme.py says how blocks are marked). The quick start renders through xvfb-run, as
# the README tells the reader to.
set(_armature_readme_args "")
if(NOT ARMATURE_WRAP_PYTHON OR ARMATURE_ENABLE_SANITIZERS)
  list(APPEND _armature_readme_args --no-python)
endif()
if(ARMATURE_BUILD_PARAVIEW_PLUGIN AND ARMATURE_PVBATCH AND ARMATURE_PARAVIEW_PYTHONPATH)
  list(APPEND _armature_readme_args --pvbatch "${ARMATURE_PVBATCH}")
endif()
set(_armature_readme_python "/usr/bin/python3")
if(ARMATURE_PYTHON_EXECUTABLE)
  set(_armature_readme_python "${ARMATURE_PYTHON_EXECUTABLE}")
endif()
add_test(NAME Armature.Readme.Examples
  COMMAND "${_armature_readme_python}" "${CMAKE_CURRENT_SOURCE_DIR}/run_readme.py"
    "${PROJECT_SOURCE_DIR}/README.md" "${CMAKE_BINARY_DIR}" ${_armature_readme_args})
set_tests_properties(Armature.Readme.Examples PROPERTIES
  TIMEOUT 600
  PASS_REGULAR_EXPRESSION "readme: all [0-9]+ examples ran")
