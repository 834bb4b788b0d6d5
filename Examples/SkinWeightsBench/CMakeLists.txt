# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# armature-weights-bench: bone heat and nearest-bone weights on a 50k-vertex, 20-bone tube,
# and the dual-quaternion kernel against linear blending (GitHub issue 10). Calls core jobs the
# Filters library does not export, so it links the ArmatureCore objects (with their private
# OpenMesh/Eigen dependencies).
add_executable(armature-weights-bench ArmatureSkinWeightsBench.cxx)
target_link_libraries(armature-weights-bench PRIVATE ArmatureCore)
if(BUILD_TESTING)
  # Smoke test on a small mesh: it runs and prints its JSON; no timing is asserted.
  add_test(NAME Benchmark.ArmatureWeightsBenchSmoke
    COMMAND armature-weights-bench --vertices 4000 --bones 5 --repeats 1 --json)
  set_tests_properties(Benchmark.ArmatureWeightsBenchSmoke PROPERTIES
    PASS_REGULAR_EXPRESSION "\"bone_heat_s\": [0-9.]+.*\"kernels\"" TIMEOUT 120)
endif()
