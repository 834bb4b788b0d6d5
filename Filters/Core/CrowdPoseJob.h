// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A crowd of one skeleton: its clip sampled at one time per character, to one palette each.
#ifndef CrowdPoseJob_h
#define CrowdPoseJob_h

#include "AnimationClip.h"
#include "ArmatureJob.h"
#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "Skeleton.h"

#include <cstddef>
#include <string>

namespace armature
{

/// Poses #B characters that share one skeleton, each at its own time: for character b,
///   PoseLocal_b = the clip sampled at Times[b] (ClipSampler: clamped to the clip, joints
///                 without channels at rest),
///   PoseWorld_b = LocalToWorldJob of PoseLocal_b,
///   Skinning_b  = PoseWorld_b InverseBind (SkinningPaletteJob),
/// written to Skinning[b #J .. (b + 1) #J) and Palettes[b #J .. (b + 1) #J).
///
/// Inputs:
///   Skeleton   a finalized skeleton (#J joints: Parents, Order, InverseBind)
///   Sampler    prepared for Skeleton's RestLocal (ClipSampler::Prepare)
///   Times      #B finite times
/// Outputs:
///   Skinning   #B x #J 4x4 skinning matrices, or empty (not written)
///   Palettes   #B x #J 3x4 palettes (SkinningJob::Palette of character b: the b-th #J)
///
/// A range job over characters (ArmatureJob.h): Run(begin, end, scratch) poses characters
/// [begin, end) clamped to [0, #B), thread-safe for disjoint ranges with one scratch each
/// (ScratchSize() matrices), and allocates nothing; Run() validates, then poses all #B.
struct CrowdPoseJob
{
  const armature::Skeleton* Skeleton = nullptr;
  const ClipSampler* Sampler = nullptr;
  Span<const double> Times;
  Span<Mat4> Skinning;
  Span<Affine34<double>> Palettes;

  /// "" when the job can run (a finalized skeleton, a sampler, finite times, outputs of
  /// #B x #J entries), else the reason naming the member (and the character for a time).
  std::string Validate() const;
  /// Matrices of scratch Run(begin, end, scratch) needs: 2 #J (the local and world poses).
  std::size_t ScratchSize() const;
  /// Poses characters [begin, end); requires Validate() == "" and a scratch of ScratchSize().
  void Run(std::size_t begin, std::size_t end, Span<Mat4> scratch) const;
  /// Validates, then poses all #B characters on this thread. False (nothing written) when
  /// Validate() reports an error.
  bool Run() const;
};

} // namespace armature

#endif
