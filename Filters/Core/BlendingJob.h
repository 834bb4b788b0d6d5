// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Blends the local poses of several animation layers into one (normal and additive layers,
// per-joint masks), as a crossfade or an overlay of clips.
#ifndef BlendingJob_h
#define BlendingJob_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <string>

namespace armature
{

/// A local transform split into translation, rotation (unit quaternion) and scale, the form in
/// which clips animate joints and in which poses blend: M = T * R * S.
struct JointTransform
{
  Vec3 Translation{ 0.0 };
  Quat Rotation{ 1.0, 0.0, 0.0, 0.0 };
  Vec3 Scale{ 1.0 };
};

/// One layer of a blend: a pose of #J joints and how much of it to take.
struct BlendLayer
{
  Span<const JointTransform> Pose; ///< #J local transforms of this layer
  Span<const JointTransform> Rest; ///< #J this layer's rest pose (additive layers only)
  Span<const double> Mask;         ///< #J per-joint factors in [0, 1], or empty: 1 everywhere
  double Weight = 1.0;             ///< w_i >= 0 (the layer's weight at the blended time)
  bool Additive = false;
};

/// Blends #L layers over #J joints. With a_ij = Weight_i * Mask_ij:
///
/// Normal layers: with A_j = sum of a_ij over the normal layers, a joint with A_j < Threshold
/// keeps Rest[j]; otherwise T_j = sum(a_ij T_ij) / A_j, S_j = sum(a_ij S_ij) / A_j and
/// q_j = normalize(sum(a_ij s_ij q_ij)), where s_ij = +-1 puts each q_ij in the hemisphere of
/// the first normal layer's rotation with a_kj > 0 (the shorter way round).
///
/// Additive layers, applied afterwards in layer order, relative to the layer's own Rest:
/// T_j += a_ij (T_ij - Trest_ij); q_j = q_j * nlerp(identity, Qrest_ij^-1 q_ij, a_ij) with the
/// delta taken in the hemisphere of the identity; S_j = S_j * (1 + a_ij (S_ij / Srest_ij - 1))
/// component by component.
///
/// Inputs:
///   Layers     #L layers, each with #J-sized Pose (and Rest when additive, Mask when given)
///   Rest       #J the result's rest pose (input 0's), kept where no normal layer has weight
///   Threshold  the A_j below which a joint keeps Rest (1e-6)
/// Outputs:
///   Output     #J blended local transforms (may not alias any input)
///
/// Run() validates and writes nothing when Validate() reports an error; it never allocates.
struct BlendingJob
{
  Span<const BlendLayer> Layers;
  Span<const JointTransform> Rest;
  double Threshold = 1e-6;
  Span<JointTransform> Output;

  /// "" when the job is well formed, else the reason: sizes (poses, rest poses of additive
  /// layers, masks), negative or non-finite weights, mask values outside [0, 1]. As in every
  /// core job (ArmatureJob.h), the transforms' values are not checked: their source validates
  /// them (vtkSkeletonBlend reads PoseLocal through the data contract's checks and splits it
  /// with DecomposeTRS, which refuses zero scales); a non-finite joint only makes its own output
  /// non-finite.
  std::string Validate() const;
  /// Validates, then blends. Returns false (Output untouched) when Validate() fails.
  bool Run() const;
};

/// M = T * R * S as a 4x4 matrix.
Mat4 ToMatrix(const JointTransform& t);

/// Splits an affine matrix without shear into T, R, S (see DecomposeTRS); false otherwise.
bool FromMatrix(const Mat4& m, JointTransform& out);

} // namespace armature

#endif
