# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the VTK-free core (GoogleTest), command-line tests, and the fuzz targets
# (libFuzzer executables with ARMATURE_BUILD_FUZZERS, corpus replay tests otherwise).
add_subdirectory(Core)
add_subdirectory(CommandLine)
add_subdirectory(Fuzz)
# The Khronos glTF-Validator on the written glTF files (when node and the package are found).
add_subdirectory(Validator)
# What the shared libraries export (hidden visibility).
add_subdirectory(Exports)
# Integration: Python package, pieces and MPI, find_package(Armature) from an install,
# ParaView plugin.
if(ARMATURE_WRAP_PYTHON)
  add_subdirectory(Python)
endif()
add_subdirectory(Parallel)
add_subdirectory(Downstream)
if(ARMATURE_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(ParaView)
endif()
# README.md's shell and Python examples, run against this build.
add_subdirectory(Readme)
