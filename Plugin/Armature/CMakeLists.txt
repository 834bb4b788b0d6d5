# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin: the Armature::Filters module (Filters/vtk.module, same sources as the VTK build)
# wrapped for ParaView's client-server layer, with the server-manager XML.
paraview_add_plugin(Armature
  VERSION            "${PROJECT_VERSION}"
  MODULES            Armature::Filters
  MODULE_FILES       "${ARMATURE_SOURCE_DIR}/Filters/vtk.module"
  MODULE_ARGS        TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML Armature.xml
  XML_DOCUMENTATION  OFF)
