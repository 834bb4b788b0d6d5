# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# A tiny downstream project: find_package(Armature) from an install, link Armature::Filters,
# skin a few points. Configured, built and run by Testing/Downstream/RunDownstream.cmake.
cmake_minimum_required(VERSION 3.16)
project(ArmatureDownstream VERSION 1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Armature 0.1 REQUIRED COMPONENTS Filters)
message(STATUS "Armature_DIR=${Armature_DIR}")
message(STATUS "Armature_MODULES=${Armature_MODULES}")
message(STATUS "Armature_PYTHONPATH=${Armature_PYTHONPATH}")

add_executable(skin_arm_downstream skin_arm_downstream.cxx)
target_link_libraries(skin_arm_downstream PRIVATE Armature::Filters)
vtk_module_autoinit(TARGETS skin_arm_downstream MODULES Armature::Filters)
