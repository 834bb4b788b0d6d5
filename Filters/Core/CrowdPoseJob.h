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
#include "SkinningJob.h"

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
/// Several characters are posed at once (2, 4 or 8: SSE2, AVX2 or AVX-512, chosen like
/// SkinningJob's kernels: Kernel, or ARMATURE_SKINNING_KERNEL when Auto), joint by joint in
/// Order, each step one vector operation over the characters. The lanes do the arithmetic of
/// SampleTrack, ComposeTRS, LocalToWorldJob and SkinningPaletteJob in their order (slerp's
/// trigonometry is TrackMath.h's polynomials on both sides), so every kernel writes the same
/// bits as posing each character alone with those functions.
///
/// A range job over characters (ArmatureJob.h): Run(begin, end, scratch) poses characters
/// [begin, end) clamped to [0, #B), thread-safe for disjoint ranges with one scratch each
/// (ScratchSize() doubles), and allocates nothing; Run() validates, then poses all #B.
struct CrowdPoseJob
{
  const armature::Skeleton* Skeleton = nullptr;
  const ClipSampler* Sampler = nullptr;
  Span<const double> Times;
  Span<Mat4> Skinning;
  Span<Affine34<double>> Palettes;
  /// The instruction set of the lanes (Reference: portable C++); Auto picks the fastest.
  SkinningKernel Kernel = SkinningKernel::Auto;

  /// "" when the job can run (a finalized skeleton, a sampler prepared for its #J joints,
  /// finite times, outputs of #B x #J entries), else the reason naming the member (and the
  /// character for a time).
  std::string Validate() const;
  /// Doubles of scratch Run(begin, end, scratch) needs: up to 8 world poses of each joint
  /// and room to align them (96 #J + 8).
  std::size_t ScratchSize() const;
  /// Poses characters [begin, end); requires Validate() == "" and a scratch of ScratchSize().
  void Run(std::size_t begin, std::size_t end, Span<double> scratch) const;
  /// Validates, then poses all #B characters on this thread. False (nothing written) when
  /// Validate() reports an error.
  bool Run() const;
};

} // namespace armature

#endif
