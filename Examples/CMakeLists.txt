# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(SampleArmData)
add_subdirectory(Benchmark)
add_subdirectory(BVHPlayback)
add_subdirectory(BVHRetarget)
add_subdirectory(ArmSkinning)
add_subdirectory(SkinWeightsBench)
add_subdirectory(GLTFCharacter)
add_subdirectory(IKReach)
add_subdirectory(GPUSkinning)
