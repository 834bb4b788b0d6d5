// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Aim IK: turn one joint (or spread the turn over a chain ending at it) so that an axis of the
// joint points at a target.
//
// Joint j with local transform T R S (ComposeTRS) under its parent's world transform P. Forward
// F and Up U are directions in j's frame; the joint's world forward is P (R S F) (a direction).
// The solve works in the parent's frame, where the joint's origin is T and the target is
// t = P^-1 target: it turns R by the smallest rotation taking R f (f = S F normalised) onto
// normalize(t - T), so the world forward points exactly at the target for any affine P (a
// linear map takes the direction to t onto the direction to the target). With a pole point, it
// then twists about that direction so that the joint's up (R S U) lies in the plane through the
// joint, the target and the pole, on the pole's side (planes map to planes, so this also holds
// in world space).
//
// Chain mode (ChainLength = N > 1): the joints c_0 (the (N-1)-th ancestor of j) .. c_{N-1} = j
// turn in that order, c_k by 1 / (N - k) of the rotation that would aim j's forward from j's
// current origin, about c_k's own origin; the last step is the full single-joint solve, so the
// aim is exact whatever the spread (a spine turning toward a target, the head finishing).
//
// Weight w in [0, 1]: each turned joint's rotation is nlerp(R_input, R_solved, w). Limits
// (optional, #J): each turned joint is clamped to its limit after weighting (ApplyLimit); a
// weighted or limited aim is no longer exact. Only the rotations of the turned joints change:
// their translations and scales, and every other joint, are left as they were.
//
// Degenerate input keeps the pose (no NaN): a target at the joint's origin (Result.Degenerate),
// a pole on the aim line or an up axis along the aim (the twist is skipped).
#ifndef AimSolver_h
#define AimSolver_h

#include "InverseKinematics.h"

namespace armature
{

class AimSolver
{
public:
  // Inputs.
  IKSkeleton Skeleton;
  int Joint = -1;
  Vec3 Forward = Vec3(0.0, 0.0, 1.0); // in the joint's frame
  Vec3 Target = Vec3(0.0);            // world space
  bool UsePole = false;
  Vec3 Up = Vec3(0.0, 1.0, 0.0); // in the joint's frame, used with a pole
  Vec3 Pole = Vec3(0.0);         // world-space point
  double Weight = 1.0;
  int ChainLength = 1;
  Span<const JointLimit> Limits; // #J or empty

  struct AimResult
  {
    /// Angle between the joint's world forward and the direction to the target after the
    /// solve (radians, by forward kinematics of the matrices written).
    double Angle = 0.0;
    /// The target sits at the joint's origin (within 1e-6 of the coordinates' size): nothing
    /// to aim at, the pose is unchanged.
    bool Degenerate = false;
  };
  AimResult Result;

  /// "" or why Run() would fail: sizes, joint out of range, a chain longer than the joint's
  /// ancestry, zero or non-finite forward or up axes, an up axis parallel to the forward axis,
  /// a weight outside [0, 1], non-finite target or pole, invalid limits, a turned joint
  /// whose local transform has shear.
  std::string Validate() const;
  /// Validates, then solves, writing PoseLocal of the turned joints. False (nothing written)
  /// on invalid input.
  bool Run();
};

} // namespace armature

#endif
