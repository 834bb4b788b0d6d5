// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Analytic two-bone IK (shoulder-elbow-wrist, hip-knee-ankle) by the law of cosines.
//
// Joints: Upper (u), Middle (m, a child of u) and End (e, a child of m). With the bone
// lengths l_u = |m - u|, l_f = |e - m| and l_g = |target - u|, the interior angle at the
// middle joint becomes
//
//   theta = acos((l_u^2 + l_f^2 - l_g^2) / (2 l_u l_f))   (argument clamped to [-1, 1])
//
// so the chain is straight (theta = pi) for targets out of reach and folded (theta = 0)
// for targets closer than |l_u - l_f|; the upper joint then aims the end at the target.
// Reachable targets are met exactly (to rounding). Steps:
//   1. bend the middle joint about the chain's bend axis (its hinge axis when it has a
//      hinge limit) to the interior angle theta;
//   2. rotate the upper joint by the smallest rotation taking the end onto the line to the
//      target;
//   3. with a pole, twist the upper joint about the upper-target axis so that the middle
//      joint lies in the half plane of (upper, target, Pole). Pole is a world-space POINT
//      (e.g. a knee marker in front of the leg), not a direction. Without a pole the bend
//      plane is rotated minimally from the current one.
// Degenerate cases keep the current pose for the undefined part (no NaN): zero-length
// bones skip the bend, a target at the upper joint skips the aim, a pole on the
// upper-target line (or a straight chain) skips the twist, and a straight chain bends
// about its pole side (or any perpendicular axis).
//
// Softening (Softness = s in [0, 1], 0 = off) avoids the pop at full extension: with
// L = l_u + l_f and d_a = (1 - s) L, a target distance l_g > d_a is replaced by
//
//   l_g' = d_a + s L (1 - exp(-(l_g - d_a) / (s L)))
//
// (continuous with slope 1 at d_a, tends to L), the target direction being kept. The end
// then stops short of targets beyond d_a, and Reached says so.
//
// Limits (optional, #J or empty): the middle joint is clamped after the bend, the upper
// joint after the aim and twist; a limited solve is no longer exact, Reached tells.
#ifndef TwoBoneSolver_h
#define TwoBoneSolver_h

#include "InverseKinematics.h"

namespace armature
{

class TwoBoneSolver
{
public:
  // Inputs.
  IKSkeleton Skeleton;
  int Upper = -1;
  int Middle = -1;
  int End = -1;
  Vec3 Target = Vec3(0.0); // world space
  bool UsePole = false;
  Vec3 Pole = Vec3(0.0); // world-space point the middle joint bends toward
  double Softness = 0.0;
  Span<const JointLimit> Limits; // #J or empty
  /// Only Tolerance is used (the solve is one analytic step).
  IKSettings Settings;

  // Output of the last successful Run(): Iterations is 1.
  IKResult Result;

  /// "" or why Run() would fail.
  std::string Validate() const;
  /// Solves, writing PoseLocal[Upper] and PoseLocal[Middle]. False (nothing written) on
  /// invalid input.
  bool Run();

private:
  std::string Check(bool full) const;
};

namespace ik_detail
{

/// The two-bone problem expressed in the frame F of the upper joint's parent: the upper
/// and middle joints' decomposed locals, the end joint's translation, the target (and
/// pole point) in F coordinates. Shared with CCDSolver's analytic last step.
struct TwoBoneProblem
{
  TRS Upper;
  TRS Middle;
  Vec3 EndT = Vec3(0.0);
  Vec3 Target = Vec3(0.0);
  const Vec3* Pole = nullptr;
  double Softness = 0.0;
  const JointLimit* UpperLimit = nullptr;
  Quat UpperRest = Quat(1.0, 0.0, 0.0, 0.0);
  const JointLimit* MiddleLimit = nullptr;
  Quat MiddleRest = Quat(1.0, 0.0, 0.0, 0.0);
};

/// Updates p.Upper.R and p.Middle.R (always within their limits). Returns the end joint's
/// position in F after the solve.
Vec3 SolveTwoBone(TwoBoneProblem& p);

/// The softened target distance (see the top of this file).
double SoftenedDistance(double distance, double chainLength, double softness);

} // namespace ik_detail
} // namespace armature

#endif
