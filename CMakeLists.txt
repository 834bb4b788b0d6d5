# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(Armature VERSION 0.1.0 LANGUAGES C CXX)

# Skeletal character animation for VTK: skeletons, forward kinematics, skinning and IK
# as VTK filters over a VTK-free math core (Filters/Core).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries (required by the Python wrapping)" ON)
option(ARMATURE_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARMATURE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
include(CTest)
include(GNUInstallDirs)

# Installed programs (the armature tool, the examples) and libraries find the installed
# Armature libraries without LD_LIBRARY_PATH: an RPATH relative to their own folder, so the
# prefix can move (`cmake --install --prefix`). VTK adds its own for the Python modules.
if(NOT DEFINED CMAKE_INSTALL_RPATH AND NOT APPLE AND NOT WIN32)
  file(RELATIVE_PATH _armature_bin_to_lib
    "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${_armature_bin_to_lib}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

if(ARMATURE_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's VTK config pulls Qt5/MPI/HDF5 when no components are listed.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersGeometry FiltersSources FiltersHybrid
  IOGeometry IOXML IOLegacy
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingLabel RenderingFreeType
  InteractionStyle IOImage IOMovie TestingCore TestingRendering
  OPTIONAL_COMPONENTS Python IOOggTheora ParallelCore ParallelMPI FiltersParallel IOParallelXML)
find_package(glm REQUIRED)
# Python wrapping: on by default when VTK was wrapped (Debian: python3-vtk9).
set(_armature_wrap_python_default OFF)
if(VTK_Python_FOUND AND TARGET VTK::WrappingPythonCore)
  set(_armature_wrap_python_default ON)
endif()
option(ARMATURE_WRAP_PYTHON "Wrap the modules for Python" ${_armature_wrap_python_default})

# Symbols are hidden unless marked: a library exports its vtk*.h classes (the module's
# VTKARMATURE*_EXPORT) and the few bridge functions other modules and programs call (marked
# VTKARMATUREFILTERS_EXPORT in Filters/Armature*IO.h). The core exports nothing: a module or
# program that calls the core itself compiles in $<TARGET_OBJECTS:ArmatureCore> (or links
# ArmatureCore) and keeps its own hidden copy. Testing/Exports checks the count.
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# The VTK-free math core: plain C++17 + GLM. Compiled once as an object library and
# linked into the Filters and Rendering modules, the unit tests, the benchmarks and the fuzzers.
add_subdirectory(Filters/Core)

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES   Armature::Filters Armature::Rendering
  PROVIDES_MODULES  armature_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${armature_modules}
  INSTALL_EXPORT      ArmatureTargets
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/armature"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Armature"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DIRECTORY_NAME "Testing"
  TEST_DATA_TARGET    ArmatureData)

# Python package `armature`, CMake package (find_package(Armature)), ParaView plugin.
if(ARMATURE_WRAP_PYTHON)
  include(cmake/ArmaturePython.cmake)
endif()
include(cmake/ArmaturePackage.cmake)
include(cmake/ArmatureParaView.cmake)

add_subdirectory(Tools/armature)
add_subdirectory(Examples)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
