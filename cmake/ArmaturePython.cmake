# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Python wrapping of the Armature modules: a package `armature` holding one extension module
# per VTK module (vtkArmatureFilters, vtkArmatureRendering when it is built), importable by
# the interpreter VTK was wrapped for (Debian: /usr/bin/python3 with python3-vtk9).
#
# Build tree:   ${CMAKE_BINARY_DIR}/${ARMATURE_PYTHON_DESTINATION}   (put it on PYTHONPATH)
# Install tree: ${CMAKE_INSTALL_PREFIX}/${ARMATURE_PYTHON_DESTINATION}
# Included from the top-level CMakeLists.txt after vtk_module_build.

vtk_module_python_default_destination(ARMATURE_PYTHON_DESTINATION)
set(ARMATURE_PYTHON_DESTINATION "${ARMATURE_PYTHON_DESTINATION}"
  CACHE STRING "Where the armature Python package goes, relative to the prefix")
mark_as_advanced(ARMATURE_PYTHON_DESTINATION)

# The interpreter the tests run: the one VTK's Python modules were built for.
if(EXISTS "/usr/bin/python3")
  set(_armature_python_default "/usr/bin/python3")
else()
  set(_armature_python_default "${Python3_EXECUTABLE}")
endif()
set(ARMATURE_PYTHON_EXECUTABLE "${_armature_python_default}"
  CACHE FILEPATH "Python interpreter that imports VTK's vtkmodules (tests and examples)")

vtk_module_wrap_python(
  MODULES             ${armature_modules}
  TARGET              Armature::Python
  WRAPPED_MODULES     armature_python_wrapped_modules
  PYTHON_PACKAGE      armature
  MODULE_DESTINATION  "${ARMATURE_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Armature"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# __init__.py: load VTK's modules the classes derive from, then every wrapped module.
set(_armature_python_imports "")
foreach(_armature_module IN LISTS armature_python_wrapped_modules)
  # The extension module is named after the module's LIBRARY_NAME (vtkArmatureFilters).
  _vtk_module_get_module_property("${_armature_module}" PROPERTY "library_name"
    VARIABLE _armature_library)
  string(APPEND _armature_python_imports "from .${_armature_library} import *  # noqa: F401,F403\n")
endforeach()
set(_armature_python_init
  "${CMAKE_BINARY_DIR}/${ARMATURE_PYTHON_DESTINATION}/armature/__init__.py")
configure_file("${PROJECT_SOURCE_DIR}/Wrapping/Python/__init__.py.in"
  "${_armature_python_init}" @ONLY)
install(FILES "${_armature_python_init}"
  DESTINATION "${ARMATURE_PYTHON_DESTINATION}/armature"
  COMPONENT   python)
