# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# ParaView plugin (Plugin/): readers and filters with server-manager XML, built from the same
# Filters/ sources against ParaView's SDK.
#
# ParaView (Debian 12: paraview-dev 5.11) ships its own VTK build, whose imported targets
# (VTK::CommonCore...) collide with the VTK found by this project, so Plugin/ is a separate
# CMake project, configured and built here as an ExternalProject in
# ${CMAKE_BINARY_DIR}/Plugin. Its tests run pvbatch (headless), serial and under mpiexec.
# Included from the top-level CMakeLists.txt.

set(_armature_paraview_hints "")
if(ParaView_DIR)
  list(APPEND _armature_paraview_hints "${ParaView_DIR}")
endif()
file(GLOB _armature_paraview_globbed
  "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*"
  "/usr/local/lib/cmake/paraview-*"
  "/usr/local/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*")
find_path(ARMATURE_PARAVIEW_DIR
  NAMES paraview-config.cmake ParaViewConfig.cmake
  HINTS ${_armature_paraview_hints}
  PATHS ${_armature_paraview_globbed}
  NO_DEFAULT_PATH
  DOC "Folder of ParaView's CMake package (paraview-config.cmake) the plugin is built against")

# Debian ships part of the SDK (the wrapping hierarchy files) and pvbatch's Python package in
# python3-paraview, which conflicts with python3-vtk9: scripts/install-dependencies.sh
# --paraview unpacks it into ARMATURE_PARAVIEW_PYTHON_ROOT instead (see
# Plugin/cmake/ArmatureDebianParaView.cmake). On by default when the SDK is complete.
set(ARMATURE_PARAVIEW_PYTHON_ROOT "/opt/armature/python3-paraview" CACHE PATH
  "Where python3-paraview's files were unpacked (Debian: they complete ParaView's SDK)")
# Off in sanitizer and fuzzer builds: the plugin would be built without their flags anyway.
set(_armature_paraview_default OFF)
if(ARMATURE_PARAVIEW_DIR AND BUILD_SHARED_LIBS AND NOT ARMATURE_ENABLE_SANITIZERS AND
   NOT ARMATURE_BUILD_FUZZERS)
  file(GLOB _armature_paraview_hierarchy
    "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/vtk/hierarchy/ParaView/vtkCommonCore-hierarchy.txt"
    "${ARMATURE_PARAVIEW_PYTHON_ROOT}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/vtk/hierarchy/ParaView/vtkCommonCore-hierarchy.txt")
  if(_armature_paraview_hierarchy)
    set(_armature_paraview_default ON)
  else()
    message(STATUS "Armature: ParaView's SDK found in ${ARMATURE_PARAVIEW_DIR} but incomplete "
      "(no wrapping hierarchy files; run scripts/install-dependencies.sh --paraview): "
      "plugin off")
  endif()
endif()
option(ARMATURE_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (Plugin/)" ${_armature_paraview_default})
if(NOT ARMATURE_BUILD_PARAVIEW_PLUGIN)
  return()
endif()
if(NOT ARMATURE_PARAVIEW_DIR)
  message(FATAL_ERROR "ARMATURE_BUILD_PARAVIEW_PLUGIN is ON but ParaView's CMake package was "
    "not found: set ARMATURE_PARAVIEW_DIR (Debian: apt-get install paraview-dev)")
endif()

include(ExternalProject)
set(ARMATURE_PARAVIEW_BINARY_DIR "${CMAKE_BINARY_DIR}/Plugin")
ExternalProject_Add(ArmatureParaViewPlugin
  SOURCE_DIR       "${PROJECT_SOURCE_DIR}/Plugin"
  BINARY_DIR       "${ARMATURE_PARAVIEW_BINARY_DIR}"
  CMAKE_ARGS
    "-DParaView_DIR=${ARMATURE_PARAVIEW_DIR}"
    "-Dglm_DIR=${glm_DIR}"
    "-DARMATURE_PARAVIEW_PYTHON_ROOT=${ARMATURE_PARAVIEW_PYTHON_ROOT}"
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}"
    "-DCMAKE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX}"
    "-DCMAKE_INSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}"
  BUILD_ALWAYS     ON
  INSTALL_COMMAND  ""
  USES_TERMINAL_CONFIGURE ON
  USES_TERMINAL_BUILD ON)
# The plugin installs with the rest (cmake --install): its own folder under ParaView's
# plugin layout, next to the module library built against ParaView's VTK.
install(CODE "execute_process(COMMAND \"${CMAKE_COMMAND}\" --install \"${ARMATURE_PARAVIEW_BINARY_DIR}\" --prefix \"\${CMAKE_INSTALL_PREFIX}\" RESULT_VARIABLE _armature_pv_rc)
  if(_armature_pv_rc)
    message(FATAL_ERROR \"installing the ParaView plugin failed\")
  endif()"
  COMPONENT paraview)

# Where the plugin lands in the sub-build (paraview_plugin_build's layout).
get_filename_component(_armature_paraview_version_dir "${ARMATURE_PARAVIEW_DIR}" NAME)
string(REGEX REPLACE "^paraview-" "" ARMATURE_PARAVIEW_VERSION "${_armature_paraview_version_dir}")
set(ARMATURE_PARAVIEW_PLUGIN_FILE
  "${ARMATURE_PARAVIEW_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ARMATURE_PARAVIEW_VERSION}/plugins/Armature/Armature.so")
