// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Inverse kinematics on Armature skeletons: the data model shared by the solvers
// (TwoBoneSolver.h, CCDSolver.h, FABRIKSolver.h) and their joint limits (JointLimits.h).
//
// Skeleton (IKSkeleton), #J joints:
//   Parents    #J ints, the parent joint of each joint, -1 for roots.
//   Order      #J joint indices, every parent before its children. The solvers read only
//              its size: chains are parent paths.
//   PoseLocal  #J Mat4, the current local-to-parent transforms (world = parentWorld * local).
//              IK edits it in place.
//   RestLocal  #J Mat4, the bind pose; joint limits are relative to it. May be empty when
//              no limits are given.
//
// Goal (IKGoal): move joint Effector onto the world-space point Target by rotating the
// joints of its chain, the parent path Root, ..., parent(Effector). Root must be a proper
// ancestor of Effector. The effector's own transform is never changed. The world transform
// of Root's parent comes from forward kinematics of PoseLocal.
//
// What a solve changes: only the rotation R of PoseLocal (written T * R * S, see ComposeTRS)
// of joints on the chains; translation T and scale S are kept, so bone lengths (the local
// translations) are preserved exactly. Joints off the chains are not written at all.
// Rest and pose matrices may carry scale (DecomposeTRS must succeed, i.e. no shear). The
// analytic and angle computations are exact for similarity transforms (rotation with
// uniform scale) above and on the chain. Under a non-uniformly scaled parent a turning
// joint changes its bone's world length and direction non-rigidly; the solvers then only
// approximate (the iterative ones keep iterating on the true geometry), and the reported
// distance is still the true one.
//
// Honesty: IKResult::Distance is measured by forward kinematics of the matrices written,
// and Reached is exactly Distance <= Tolerance. No solver produces NaN for finite input,
// whatever the target (at the root, at a joint, out of reach) or the bone lengths (zero).
//
// Each solver is an ozz-animation-style job: set the public inputs, call Validate() for a
// reason ("" when usable), call Run(). Run() returns false, and writes nothing, exactly when
// Validate() would report an error. The solver object owns its workspace; it is sized on the
// first Run (or by Reserve) and reused, so repeated solves never allocate (Validate() may:
// it builds the message and runs the setup on a scratch workspace).
#ifndef InverseKinematics_h
#define InverseKinematics_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "JointLimits.h"
#include "LocalToWorldJob.h" // AffineMultiply

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace armature
{

/// One end-effector goal. Several goals may share chain joints (CCD and FABRIK).
struct IKGoal
{
  int Effector = -1;       // joint to move onto Target
  int Root = -1;           // topmost joint the solve may rotate, a proper ancestor of Effector
  Vec3 Target = Vec3(0.0); // world space
  /// Pole target (CCD, FABRIK): after the solve, the chain root twists about the line from
  /// its origin to the effector so that the chain's bend (the mean offset of the joints
  /// below the root from that line) points toward Pole, a world-space point (a knee or elbow
  /// marker), as the two-bone solver's pole does. See IKChainSolver.h.
  bool UsePole = false;
  Vec3 Pole = Vec3(0.0);
};

struct IKSettings
{
  int MaxIterations = 50;
  /// Absolute world distance at which a goal counts as reached.
  double Tolerance = 1e-3;
  /// Damping: the most a joint may turn per iteration, radians; 0 = unlimited.
  double MaxStepAngle = 0.0;
};

struct IKResult
{
  int Iterations = 0;
  /// Max over the goals of the final effector-target distance (fresh FK).
  double Distance = std::numeric_limits<double>::infinity();
  /// Distance <= Tolerance, exactly that.
  bool Reached = false;
};

/// Views of the skeleton arrays (see the top of this file for shapes).
struct IKSkeleton
{
  Span<const int> Parents;
  Span<const int> Order;
  Span<Mat4> PoseLocal;
  Span<const Mat4> RestLocal;
};

namespace ik_detail
{

/// A local transform split as T * R * S.
struct TRS
{
  Vec3 T = Vec3(0.0);
  Quat R = Quat(1.0, 0.0, 0.0, 0.0);
  Vec3 S = Vec3(1.0);
};

/// p in the joint's frame -> p in its parent's frame.
inline Vec3 ToParent(const TRS& x, const Vec3& p)
{
  return x.T + x.R * (x.S * p);
}
/// p in the parent's frame -> p in the joint's frame.
inline Vec3 FromParent(const TRS& x, const Vec3& p)
{
  return (glm::conjugate(x.R) * (p - x.T)) / x.S;
}
/// Affine matrix times point.
inline Vec3 TransformPoint(const Mat4& m, const Vec3& p)
{
  return Vec3(m[0]) * p.x + Vec3(m[1]) * p.y + Vec3(m[2]) * p.z + Vec3(m[3]);
}
/// The twist about the unit axis d that takes the part of `bend` perpendicular to d into
/// the half plane of d and `pole` (both offsets from a point on the axis): the plane math of
/// every pole target (two-bone, CCD, FABRIK). Identity when either part is no longer than
/// eps (a length below which the problem's offsets count as zero) or, for the pole, than
/// 1e-12 |pole|: a straight chain, or a pole on the line, has no plane to turn to.
inline Quat PoleTwist(const Vec3& d, const Vec3& bend, const Vec3& pole, double eps)
{
  const Vec3 bp = bend - glm::dot(bend, d) * d;
  const Vec3 pp = pole - glm::dot(pole, d) * d;
  if (!(glm::length(bp) > eps) || !(glm::length(pp) > std::max(eps, 1e-12 * glm::length(pole))))
  {
    return Quat(1.0, 0.0, 0.0, 0.0);
  }
  return HingeRotation(d, bp, pp);
}

inline std::string CheckSkeleton(const IKSkeleton& s, bool needRest)
{
  const std::size_t n = s.Parents.size();
  if (s.Order.size() != n || s.PoseLocal.size() != n)
  {
    return "skeleton arrays differ in size (Parents, Order, PoseLocal)";
  }
  if (needRest && s.RestLocal.size() != n)
  {
    return "RestLocal must have one matrix per joint when joint limits are given";
  }
  return std::string();
}

inline std::string CheckSettings(const IKSettings& s)
{
  if (s.MaxIterations < 0)
  {
    return "MaxIterations must be >= 0";
  }
  if (!(s.Tolerance >= 0.0) || !std::isfinite(s.Tolerance))
  {
    return "Tolerance must be finite and >= 0";
  }
  if (!(s.MaxStepAngle >= 0.0) || !std::isfinite(s.MaxStepAngle))
  {
    return "MaxStepAngle must be finite and >= 0";
  }
  return std::string();
}

inline bool IsFinite(const Vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Checks that root is a proper ancestor of effector; length receives the number of joints
/// on the chain (root .. parent(effector)).
inline std::string CheckPath(Span<const int> parents, int root, int effector, int& length)
{
  const int n = static_cast<int>(parents.size());
  if (effector < 0 || effector >= n || root < 0 || root >= n)
  {
    return "goal joint index out of range";
  }
  length = 0;
  int j = effector;
  for (int steps = 0; steps <= n; ++steps)
  {
    const int p = parents[j];
    if (p < -1 || p >= n)
    {
      return "parent index out of range";
    }
    if (p < 0)
    {
      return "effector is not a descendant of the chain root";
    }
    ++length;
    if (p == root)
    {
      return std::string();
    }
    j = p;
  }
  return "parent cycle";
}

/// World transform of joint's parent (identity for a root), by FK up the parent path.
/// False on a parent cycle or an out-of-range parent.
inline bool ParentWorld(const IKSkeleton& s, int joint, Mat4& world)
{
  const int n = static_cast<int>(s.Parents.size());
  world = Mat4(1.0);
  int j = s.Parents[joint];
  for (int steps = 0; j >= 0; ++steps)
  {
    if (j >= n || steps > n)
    {
      return false;
    }
    world = AffineMultiply(s.PoseLocal[j], world);
    j = s.Parents[j];
  }
  return j == -1;
}

/// The checks shared by the multi-goal solvers (CCD, FABRIK) that need no matrix work:
/// sizes, settings, goal paths, targets, and the limits of the chain joints.
inline std::string CheckGoals(const IKSkeleton& skeleton,
  Span<const IKGoal> goals,
  Span<const JointLimit> limits,
  const IKSettings& settings)
{
  std::string why = CheckSkeleton(skeleton, !limits.empty());
  if (!why.empty())
  {
    return why;
  }
  if (!limits.empty() && limits.size() != skeleton.Parents.size())
  {
    return "Limits must be empty or have one entry per joint";
  }
  why = CheckSettings(settings);
  if (!why.empty())
  {
    return why;
  }
  for (const IKGoal& g : goals)
  {
    int length = 0;
    why = CheckPath(skeleton.Parents, g.Root, g.Effector, length);
    if (!why.empty())
    {
      return why;
    }
    if (!IsFinite(g.Target))
    {
      return "goal target is not finite";
    }
    if (g.UsePole && !IsFinite(g.Pole))
    {
      return "goal pole is not finite";
    }
    if (limits.empty())
    {
      continue;
    }
    for (int j = skeleton.Parents[g.Effector];; j = skeleton.Parents[j])
    {
      if (limits[j].Kind != JointLimit::None)
      {
        why = ValidateJointLimit(limits[j]);
        if (!why.empty())
        {
          return why;
        }
      }
      if (j == g.Root)
      {
        break;
      }
    }
  }
  return std::string();
}

/// A frame usable for IK: finite, affine and invertible.
inline bool IsUsableFrame(const Mat4& m)
{
  return CheckTransform(m).empty();
}

/// Whether DecomposeTRS accepts m (finite, affine, no zero column, no shear at its
/// tolerance of 1e-6), without decomposing it.
inline bool IsTRS(const Mat4& m)
{
  // x * 0 is 0 for finite x and NaN otherwise: one test for all 16 entries.
  double probe = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    probe += (m[c][0] + m[c][1] + m[c][2] + m[c][3]) * 0.0;
  }
  const double tol = AffineTolerance;
  if (probe != 0.0 || std::abs(m[0][3]) > tol || std::abs(m[1][3]) > tol ||
    std::abs(m[2][3]) > tol || std::abs(m[3][3] - 1.0) > tol)
  {
    return false;
  }
  const Vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const double n0 = glm::dot(c0, c0), n1 = glm::dot(c1, c1), n2 = glm::dot(c2, c2);
  if (!(n0 > 1e-300) || !(n1 > 1e-300) || !(n2 > 1e-300))
  {
    return false;
  }
  const double tol2 = 1e-12; // (1e-6)^2, on squared cosines
  const double d01 = glm::dot(c0, c1), d02 = glm::dot(c0, c2), d12 = glm::dot(c1, c2);
  return d01 * d01 <= tol2 * n0 * n1 && d02 * d02 <= tol2 * n0 * n2 && d12 * d12 <= tol2 * n1 * n2;
}

inline bool Decompose(const Mat4& m, TRS& x)
{
  return DecomposeTRS(m, x.T, x.R, x.S) && IsFinite(x.S) && std::abs(x.S.x) > 1e-300 &&
    std::abs(x.S.y) > 1e-300 && std::abs(x.S.z) > 1e-300;
}

inline const JointLimit* LimitOf(Span<const JointLimit> limits, int joint)
{
  if (limits.empty() || limits[joint].Kind == JointLimit::None)
  {
    return nullptr;
  }
  return &limits[joint];
}

} // namespace ik_detail
} // namespace armature

#endif
