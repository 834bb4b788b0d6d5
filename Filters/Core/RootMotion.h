// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Root motion: the travel of a clip's root joint split out into a path, and put back.
#ifndef RootMotion_h
#define RootMotion_h

#include "AnimationClip.h"
#include "ArmatureMath.h"

#include <string>
#include <vector>

namespace armature
{

/// The ground path of a root joint: its translation without the up component and, when the
/// heading is extracted too, its yaw (rotation about the up axis), at increasing times.
///
///   Times      #P increasing
///   Positions  #P translations with the up component 0 (in the joint's parent frame)
///   Yaw        #P radians about the up axis, unwrapped (continuous), or empty: no heading
struct RootPath
{
  std::vector<double> Times;
  std::vector<Vec3> Positions;
  std::vector<double> Yaw;
};

struct RootMotionOptions
{
  int Joint = 0;           ///< the joint whose translation (and yaw) travels
  int UpAxis = 1;          ///< 0, 1, 2: x, y (the default, glTF's and BVH's), z
  bool ExtractYaw = false; ///< also split the heading out of its rotation
};

/// Splits root motion out of `clip`. The path has a point at every key time of the joint's
/// translation channel (and of its rotation channel when ExtractYaw), sampled from the clip.
/// `inPlace` is `clip` with the joint's horizontal translation held at the path's first
/// position (its up component keeps moving: the character still bobs) and, with ExtractYaw,
/// its rotation keys turned by the yaw back to the first key's heading. For LINEAR and STEP
/// channels the in-place clip plus the path is the clip exactly at every time; CUBICSPLINE
/// translations keep their values at the keys (their horizontal tangents go to 0).
/// `restLocal` is the joint's rest transform (its T and R when the joint has no channel).
/// Returns "" or why not (joint out of range, up axis, rest with shear).
std::string ExtractRootMotion(const AnimationClip& clip,
  const Mat4& restLocal,
  const RootMotionOptions& options,
  AnimationClip& inPlace,
  RootPath& path);

/// The reverse: `out` is `inPlace` moved along `path` (linear between its points): the joint's
/// translation at time t is inPlace's plus (P(t) - P(t_0)), and with a Yaw its rotation is
/// turned by Yaw(t) - Yaw(t_0) about the up axis. The joint's channels in `out` are LINEAR with
/// keys at the union of the path's times and their own (exact for LINEAR in-place channels).
/// Returns "" or why not (empty path, times not increasing, sizes, non-finite values).
std::string ApplyRootMotion(const AnimationClip& inPlace,
  const Mat4& restLocal,
  const RootMotionOptions& options,
  const RootPath& path,
  AnimationClip& out);

} // namespace armature

#endif
