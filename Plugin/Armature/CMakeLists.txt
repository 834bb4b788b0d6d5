# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# The plugin: the Armature::Filters and Armature::Rendering modules (Filters/vtk.module and
# Rendering/vtk.module, the same sources as the VTK build) wrapped for ParaView's client-server
# layer, with the server-manager XML. Rendering brings the bone glyphs and the weight colouring;
# like the VTK build it reaches Filters through that module's exported API and bridge only.
paraview_add_plugin(Armature
  VERSION            "${PROJECT_VERSION}"
  MODULES            Armature::Filters Armature::Rendering
  MODULE_FILES       "${ARMATURE_SOURCE_DIR}/Filters/vtk.module"
                     "${ARMATURE_SOURCE_DIR}/Rendering/vtk.module"
  MODULE_ARGS        TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML Armature.xml
  XML_DOCUMENTATION  OFF)
