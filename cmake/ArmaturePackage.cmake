# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Armature's CMake package: ArmatureConfig.cmake and its version file, for the install tree
# (<prefix>/${CMAKE_INSTALL_LIBDIR}/cmake/Armature) and for the build tree (same relative
# folder under the build directory, next to the targets file vtk_module_build exports there).
# Included from the top-level CMakeLists.txt after vtk_module_build (and the Python wrapping).
include(CMakePackageConfigHelpers)

set(ARMATURE_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Armature")

# VTK components the modules use, publicly and privately (DEPENDS and PRIVATE_DEPENDS in
# vtk.module): the linker needs the private ones' own dependencies too (e.g. IOGeometry ->
# JsonCpp), and Debian's VTK config only finds those for the components it is asked for.
set(_armature_vtk_components "")
set(ARMATURE_COMPONENTS "")
foreach(_armature_module IN LISTS armature_modules)
  string(REGEX REPLACE "^Armature::" "" _armature_component "${_armature_module}")
  list(APPEND ARMATURE_COMPONENTS "${_armature_component}")
  foreach(_armature_property IN ITEMS depends private_depends)
    _vtk_module_get_module_property("${_armature_module}" PROPERTY "${_armature_property}"
      VARIABLE _armature_depends)
    foreach(_armature_dep IN LISTS _armature_depends)
      if(_armature_dep MATCHES "^VTK::(.+)$")
        list(APPEND _armature_vtk_components "${CMAKE_MATCH_1}")
      endif()
    endforeach()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _armature_vtk_components)
list(SORT _armature_vtk_components)
string(REPLACE ";" " " ARMATURE_VTK_COMPONENTS "${_armature_vtk_components}")

# The other packages the modules find with vtk_module_find_package (OpenMesh...), replayed by
# ArmatureConfig.cmake for the components asked for.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${ARMATURE_CMAKE_DESTINATION}"
  FILE_NAME         "Armature-vtk-module-find-packages.cmake"
  MODULES           ${armature_modules})

if(NOT DEFINED ARMATURE_PYTHON_DESTINATION)
  set(ARMATURE_PYTHON_DESTINATION "")
endif()
if(ARMATURE_WRAP_PYTHON)
  set(ARMATURE_CONFIG_WRAPPED_PYTHON TRUE)
else()
  set(ARMATURE_CONFIG_WRAPPED_PYTHON FALSE)
endif()

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ArmatureConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${ARMATURE_CMAKE_DESTINATION}/ArmatureConfig.cmake"
  INSTALL_DESTINATION "${ARMATURE_CMAKE_DESTINATION}"
  PATH_VARS ARMATURE_PYTHON_DESTINATION
  INSTALL_PREFIX "${CMAKE_BINARY_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ArmatureConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/ArmatureConfig.cmake.install"
  INSTALL_DESTINATION "${ARMATURE_CMAKE_DESTINATION}"
  PATH_VARS ARMATURE_PYTHON_DESTINATION)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${ARMATURE_CMAKE_DESTINATION}/ArmatureConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)

install(FILES "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/ArmatureConfig.cmake.install"
  DESTINATION "${ARMATURE_CMAKE_DESTINATION}"
  RENAME      "ArmatureConfig.cmake"
  COMPONENT   development)
install(FILES "${CMAKE_BINARY_DIR}/${ARMATURE_CMAKE_DESTINATION}/ArmatureConfigVersion.cmake"
  DESTINATION "${ARMATURE_CMAKE_DESTINATION}"
  COMPONENT   development)

# The licence travels with the libraries (runtime component: every install has it).
set(ARMATURE_DOC_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/armature")
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE"
  DESTINATION "${ARMATURE_DOC_DESTINATION}"
  COMPONENT   runtime)
