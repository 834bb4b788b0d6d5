// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A pose in the data contract's layout straight to its skinning palette, in one pass.
#ifndef PosePaletteJob_h
#define PosePaletteJob_h

#include "ArmatureJob.h"
#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "Skeleton.h"

#include <string>

namespace armature
{

/// Poses a finalized skeleton from #J local transforms given as row-major 4x4 matrices (16
/// doubles each: a skeleton's PoseLocal point array, as the data contract stores it), joint by
/// joint in Order: the local is checked (finite, bottom row (0, 0, 0, 1) within
/// AffineTolerance, as Skeleton::UpdatePose checks it), M_ia = M_(parent)a M_il into World and
/// checked finite, then Palette[j] = M_ia M_id^-1 (SkinningJob's 3x4 palette).
///
/// The products are LocalToWorldJob's and SkinningPaletteJob's (AffineKernels.h), so Palette
/// has the bits UpdatePose gives the same pose. Nothing else is written: not the skeleton's
/// PoseLocal, PoseWorld or 4x4 Skinning copies, which a crowd of skeletons re-posed every step
/// would stream through memory (World is a scratch the caller can keep in cache).
///
/// Inputs:  Skeleton (finalized: Parents, Order, InverseBind), PoseLocal (16 #J doubles),
///          InverseBind (#J, or empty: the skeleton's own)
/// Outputs: World (#J, scratch), Palette (#J)
struct PosePaletteJob
{
  const armature::Skeleton* Skeleton = nullptr;
  Span<const double> PoseLocal;
  Span<Mat4> World;
  Span<Affine34<double>> Palette;
  /// M_id^-1 when not the skeleton's own: an equal copy that the skeletons of one rig (a
  /// crowd's) share, so that it stays in cache from one skeleton to the next.
  Span<const Mat4> InverseBind;

  /// "" when the job can run (a finalized skeleton, spans of 16 #J and #J entries, InverseBind
  /// empty or #J), else the reason naming the member.
  std::string Validate() const;
  /// Validates, then poses. False when Validate() reports an error (nothing written) or when a
  /// local is not finite and affine or a world transform overflows: World and Palette are then
  /// partly written, and Skeleton::UpdatePose on the same pose names the joint.
  bool Run() const;
};

} // namespace armature

#endif
