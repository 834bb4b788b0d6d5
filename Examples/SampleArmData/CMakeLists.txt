# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# armature-sample-arm: writes the sample arm (skeleton with a clip, skinned tube mesh)
# as .vtp files, the bundled input of the README's quick start.
add_executable(armature-sample-arm MakeSampleArm.cxx)
target_link_libraries(armature-sample-arm PRIVATE
  Armature::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
install(TARGETS armature-sample-arm RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
