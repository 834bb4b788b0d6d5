# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Armature's ParaView plugin, a separate CMake project: ParaView (Debian 12: paraview-dev
# 5.11) brings its own VTK (9.2), whose targets cannot share a project with the VTK 9.1 the
# main build uses. The top-level build drives this project as an ExternalProject when
# ARMATURE_BUILD_PARAVIEW_PLUGIN is on; it can also be built alone:
#   cmake -S Plugin -B build-pv -DParaView_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
#   cmake --build build-pv
# and loaded in ParaView (Tools > Manage Plugins, or PV_PLUGIN_PATH) from
#   build-pv/lib/paraview-5.11/plugins/Armature/Armature.so
cmake_minimum_required(VERSION 3.16)
project(ArmatureParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(BUILD_SHARED_LIBS "Build shared libraries (plugins must be shared)" ON)
set(BUILD_TESTING OFF) # the module's tests belong to the VTK build
# Hidden by default, as in the VTK build (see the top-level CMakeLists.txt): the module
# exports its classes and marked bridge functions only.
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/ArmatureDebianParaView.cmake")
# Components: a server-side plugin needs no Qt (Debian's SDK otherwise demands qtbase5-dev).
# RemotingViews brings ParaView's VTK rendering modules and their packages (X11, GLEW,
# Freetype), which the Armature::Rendering module links.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)
get_property(_armature_missing GLOBAL PROPERTY ARMATURE_PARAVIEW_MISSING_PYTHON_MODULES)
if(_armature_missing)
  message(STATUS "Armature: ParaView ${ParaView_VERSION} SDK without its Python modules "
    "(${_armature_missing} missing, python3-paraview not installed): not needed by the plugin")
endif()
armature_paraview_fix_hierarchy()
find_package(glm REQUIRED)
include(GNUInstallDirs)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

get_filename_component(ARMATURE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
# The VTK-free core, compiled into the module as in the VTK build.
add_subdirectory("${ARMATURE_SOURCE_DIR}/Filters/Core" Core)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Armature/paraview.plugin"
  PROVIDES_PLUGINS  armature_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${armature_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME    "armature.plugins.xml"
  INSTALL_HEADERS      OFF)
