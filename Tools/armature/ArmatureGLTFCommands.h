// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The glTF parts of the `armature` tool: `info FILE.gltf|.glb [--json]` and
// `pose FILE.gltf|.glb ...`. The generic commands dispatch here by the file's extension
// (IsGLTFFile).
#ifndef ArmatureGLTFCommands_h
#define ArmatureGLTFCommands_h

#include <string>

namespace armature
{
namespace cli
{

/// The path ends in .gltf or .glb (any case).
bool IsGLTFFile(const std::string& path);

/// `armature info FILE.gltf|.glb [--json]`: skins, joints (hierarchy, which are skin joints),
/// primitives, clips with their time ranges, morph targets and morph-target weight channels.
int GLTFInfo(const std::string& file, bool json);

/// `armature pose FILE.gltf|.glb [--time T] [--clip K|NAME] [-o OUT.vtp|.vtm]
/// [--skeleton-out S.vtp] [--no-normalize]`; argv holds the arguments after "pose".
int GLTFPose(int argc, char** argv);

/// The usage line of GLTFPose.
const char* GLTFPoseUsage();

} // namespace cli
} // namespace armature

#endif
