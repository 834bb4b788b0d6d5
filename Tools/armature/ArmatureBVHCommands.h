// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The BVH parts of the `armature` tool: `info FILE.bvh [--json]` and
// `pose FILE.bvh --time T --skeleton-out S.vtp`. The generic commands dispatch here by the
// file's extension (IsBVHFile).
#ifndef ArmatureBVHCommands_h
#define ArmatureBVHCommands_h

#include <string>

namespace armature
{
namespace cli
{

/// The path ends in .bvh (any case).
bool IsBVHFile(const std::string& path);

/// `armature info FILE.bvh [--json]`: hierarchy, channels, frames, frame time, time range.
int BVHInfo(const std::string& file, bool json);

/// `armature pose FILE.bvh --skeleton-out S.vtp [--time T] [--scale S] [--up y|z]
/// [--nearest]`; argv holds the arguments after "pose".
int BVHPose(int argc, char** argv);

/// The usage line of BVHPose.
const char* BVHPoseUsage();

} // namespace cli
} // namespace armature

#endif
