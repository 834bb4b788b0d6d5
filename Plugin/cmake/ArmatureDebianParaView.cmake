# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Debian 12's paraview-dev (5.11) can be used without python3-paraview, with two workarounds.
#
# ParaView's SDK exports the Python extension modules of python3-paraview as imported targets
# (VTK::vtkCommonCorePython... in vtk/VTKPython-targets.cmake, ParaView::...Python in
# ParaViewPython-targets.cmake), and CMake's generated check that imported files exist stops
# find_package(ParaView) when they are missing. But paraview-dev does not depend on
# python3-paraview, and python3-paraview cannot be installed next to Armature's own
# requirement: it "Conflicts: python3-vtk9" (both ship /usr/lib/python3/dist-packages/
# vtkmodules), and installing it removes python3-vtk9 and libvtk9-dev.
#
# The plugin uses none of these Python targets, so exactly that error (an imported target of
# ParaView's SDK whose file is one of python3-paraview's: a module under
# .../dist-packages/vtkmodules or .../dist-packages/paraview, or bin/pvpython) is counted and
# reported in one status line instead. Every other message goes
# through unchanged. Included once, before find_package(ParaView).
option(ARMATURE_PARAVIEW_ALLOW_MISSING_PYTHON_MODULES
  "Accept ParaView SDKs whose exported Python modules are not installed (Debian without python3-paraview)" ON)
if(NOT ARMATURE_PARAVIEW_ALLOW_MISSING_PYTHON_MODULES)
  return()
endif()

set_property(GLOBAL PROPERTY ARMATURE_PARAVIEW_MISSING_PYTHON_MODULES 0)
function(message)
  if(ARGC GREATER 1 AND "${ARGV0}" STREQUAL "FATAL_ERROR" AND
     "${ARGV1}" MATCHES "^The imported target \"(VTK|ParaView)::[A-Za-z0-9_]*\" references the file[ \t\r\n]+\"([^\"]*/dist-packages/(vtkmodules|paraview)/[^\"]*|[^\"]*/bin/pvpython[0-9.]*)\"[ \t\r\n]+but this file does not exist")
    get_property(count GLOBAL PROPERTY ARMATURE_PARAVIEW_MISSING_PYTHON_MODULES)
    math(EXPR count "${count} + 1")
    set_property(GLOBAL PROPERTY ARMATURE_PARAVIEW_MISSING_PYTHON_MODULES ${count})
    return()
  endif()
  _message(${ARGV})
endfunction()

# Second workaround, applied after find_package(ParaView) by armature_paraview_fix_hierarchy():
# the client-server wrapper of a plugin module reads the wrapping "hierarchy" files of the VTK
# and ParaView modules it depends on (INTERFACE_vtk_module_hierarchy, e.g.
# lib/x86_64-linux-gnu/vtk/hierarchy/ParaView/vtkCommonCore-hierarchy.txt), and Debian ships
# those in python3-paraview too, not in paraview-dev. When python3-paraview's files were
# unpacked elsewhere (scripts/install-dependencies.sh --paraview:
# /opt/armature/python3-paraview), point the imported targets at that copy.
set(ARMATURE_PARAVIEW_PYTHON_ROOT "/opt/armature/python3-paraview" CACHE PATH
  "Where python3-paraview's files were unpacked (its hierarchy files complete the SDK)")
function(armature_paraview_fix_hierarchy)
  get_property(targets DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" PROPERTY IMPORTED_TARGETS)
  set(redirected 0)
  set(missing "")
  foreach(target IN LISTS targets)
    get_property(hierarchy TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy)
    if(NOT hierarchy OR EXISTS "${hierarchy}")
      continue()
    endif()
    if(EXISTS "${ARMATURE_PARAVIEW_PYTHON_ROOT}/${hierarchy}")
      set_property(TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy
        "${ARMATURE_PARAVIEW_PYTHON_ROOT}/${hierarchy}")
      math(EXPR redirected "${redirected} + 1")
    else()
      list(APPEND missing "${target}")
    endif()
  endforeach()
  if(redirected)
    message(STATUS "Armature: ${redirected} wrapping hierarchy files of ParaView's SDK taken "
      "from ${ARMATURE_PARAVIEW_PYTHON_ROOT} (python3-paraview's files)")
  endif()
  foreach(needed IN ITEMS VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
    if(needed IN_LIST missing)
      message(FATAL_ERROR "ParaView's SDK lacks the wrapping hierarchy file of ${needed} "
        "(Debian ships them in python3-paraview, which conflicts with python3-vtk9): run "
        "scripts/install-dependencies.sh --paraview, which unpacks that package into "
        "/opt/armature/python3-paraview, or set ARMATURE_PARAVIEW_PYTHON_ROOT")
    endif()
  endforeach()
endfunction()
