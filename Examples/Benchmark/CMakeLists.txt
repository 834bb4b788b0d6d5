# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks. armature-bench: skinning (ours, the bare kernel, VTK's vtkWeightedTransformFilter,
# the memcpy bound), forward kinematics and the per-time-step pipeline cost (GitHub issue 6).
# It calls core functions (SkinningJob, the FK jobs) that the Filters library does not export,
# so it links the ArmatureCore objects as well.
add_executable(armature-bench ArmatureBench.cxx)
set_target_properties(armature-bench PROPERTIES OUTPUT_NAME armature-bench)
target_link_libraries(armature-bench PRIVATE
  Armature::Filters ArmatureCore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::FiltersHybrid VTK::IOCore VTK::IOGeometry)
# The morph row writes its glTF file with the tests' writer.
target_include_directories(armature-bench PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx")
if(BUILD_TESTING)
  # Smoke test only: it runs and prints one JSON object with the expected keys. No timing is
  # asserted (timings on shared machines are noise, not test results).
  add_test(NAME Benchmark.ArmatureBenchSmoke
    COMMAND "${CMAKE_COMMAND}" "-DBENCH=$<TARGET_FILE:armature-bench>"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchJson.cmake")
  set_tests_properties(Benchmark.ArmatureBenchSmoke PROPERTIES TIMEOUT 120)
endif()

# armature-ik-bench: convergence and speed of the IK solvers (GitHub issue 4; figures in the
# README). Core only, no VTK.
add_executable(armature-ik-bench ArmatureIKBench.cxx)
target_link_libraries(armature-ik-bench PRIVATE ArmatureCore)
if(BUILD_TESTING)
  add_test(NAME Benchmark.ArmatureIKBenchSmoke COMMAND armature-ik-bench --quick --ignore-timing --trials 50)
  set_tests_properties(Benchmark.ArmatureIKBenchSmoke PROPERTIES TIMEOUT 120)
endif()
