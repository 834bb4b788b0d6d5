# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# find_package(Armature) from an install: RunDownstream.cmake installs this build (the
# runtime, development and python components) into a fresh prefix, configures and builds
# Project/ against it with only that prefix on CMAKE_PREFIX_PATH, runs the result, and imports
# the installed `armature` Python package.
if(ARMATURE_ENABLE_SANITIZERS)
  # A plain downstream executable cannot load sanitized libraries (the ASan runtime must come
  # first): nothing to test here in that build.
  return()
endif()
set(_armature_downstream_python "")
if(ARMATURE_WRAP_PYTHON)
  set(_armature_downstream_python "${ARMATURE_PYTHON_EXECUTABLE}")
endif()
add_test(NAME Armature.Downstream.FindPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DARMATURE_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DARMATURE_CONFIG=$<CONFIG>"
    "-DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Project"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DPYTHON=${_armature_downstream_python}"
    "-DPYTHON_DESTINATION=${ARMATURE_PYTHON_DESTINATION}"
    "-DCMAKE_DESTINATION=${CMAKE_INSTALL_LIBDIR}/cmake/Armature"
    "-DHEADERS_DESTINATION=${CMAKE_INSTALL_INCLUDEDIR}/armature"
    "-DDOC_DESTINATION=${ARMATURE_DOC_DESTINATION}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties(Armature.Downstream.FindPackage PROPERTIES
  TIMEOUT 600
  PASS_REGULAR_EXPRESSION "downstream: all checks passed"
  # `cmake --install` of the whole build while other tests run is fine; two builds of the
  # downstream project at once are not: run alone in its folder.
  RESOURCE_LOCK ArmatureDownstream)
