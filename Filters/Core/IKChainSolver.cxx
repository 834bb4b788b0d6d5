// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "IKChainSolver.h"

#include <cmath>

namespace armature
{
namespace ik_detail
{
namespace
{
// Whether joint lies below (or is) ancestor.
bool IsBelow(Span<const int> parents, int joint, int ancestor)
{
  const int n = static_cast<int>(parents.size());
  for (int steps = 0; joint >= 0 && joint < n && steps <= n; ++steps)
  {
    if (joint == ancestor)
    {
      return true;
    }
    joint = parents[joint];
  }
  return false;
}

// The twist of goal g's chain root, written to PoseLocal.
void ApplyPole(const IKSkeleton& s, const IKGoal& g, Span<const JointLimit> limits)
{
  const Span<const int> parents = s.Parents;
  const Span<Mat4> pose = s.PoseLocal;
  // The effector and the sum of the joints below the root, carried up into the root's frame:
  // an affine map takes a sum of k points to linear * sum + k * translation.
  Vec3 end = Vec3(pose[g.Effector][3]);
  Vec3 sum(0.0);
  double count = 0.0;
  for (int j = parents[g.Effector]; j != g.Root; j = parents[j])
  {
    const Mat4& m = pose[j];
    const glm::dmat3 linear(m);
    const Vec3 t(m[3]);
    end = linear * end + t;
    sum = linear * sum + count * t + t;
    count += 1.0;
  }
  if (count == 0.0)
  {
    return; // one joint: no bend
  }
  TRS x;
  if (!Decompose(pose[g.Root], x))
  {
    return;
  }
  Mat4 frame;
  if (!ParentWorld(s, g.Root, frame) || !IsUsableFrame(frame))
  {
    return;
  }
  // Offsets from the root's origin, in its parent frame F.
  const glm::dmat3 linear(pose[g.Root]);
  const Vec3 toEnd = linear * end;
  const Vec3 bend = linear * sum;
  const Vec3 pole = TransformPoint(AffineInverse(frame), g.Pole) - x.T;
  // Offsets shorter than this (relative to the chain's size) count as zero: rounding.
  const double length = glm::length(toEnd);
  const double eps = 1e-9 * (length + glm::length(bend) / count);
  if (!(length > eps))
  {
    return; // effector at the root: no line
  }
  const Vec3 d = toEnd / length;
  const Quat twist = PoleTwist(d, bend, pole, eps);
  Quat r = glm::normalize(twist * x.R);
  if (const JointLimit* limit = LimitOf(limits, g.Root))
  {
    TRS rest;
    if (!Decompose(s.RestLocal[g.Root], rest) ||
      !IsWithinLimit(*limit, glm::conjugate(rest.R) * x.R))
    {
      return;
    }
    if (!IsWithinLimit(*limit, glm::conjugate(rest.R) * r, 0.0))
    {
      // The largest share of the twist (a rotation about d) that the limit allows (without
      // slack), by bisection from the solved rotation, which satisfies it.
      const Quat t = twist.w < 0.0 ? -twist : twist;
      const double angle = 2.0 * std::atan2(glm::dot(Vec3(t.x, t.y, t.z), d), t.w);
      double lo = 0.0, hi = 1.0;
      for (int i = 0; i < 48; ++i)
      {
        const double mid = 0.5 * (lo + hi);
        const double h = 0.5 * mid * angle;
        const Quat q(std::cos(h), d.x * std::sin(h), d.y * std::sin(h), d.z * std::sin(h));
        (IsWithinLimit(*limit, glm::conjugate(rest.R) * glm::normalize(q * x.R), 0.0) ? lo : hi) =
          mid;
      }
      const double h = 0.5 * lo * angle;
      r = glm::normalize(
        Quat(std::cos(h), d.x * std::sin(h), d.y * std::sin(h), d.z * std::sin(h)) * x.R);
    }
  }
  pose[g.Root] = ComposeTRS(x.T, r, x.S);
}
} // namespace

void ApplyPoles(const IKSkeleton& skeleton, Span<const IKGoal> goals, Span<const JointLimit> limits)
{
  for (std::size_t gi = 0; gi < goals.size(); ++gi)
  {
    const IKGoal& g = goals[gi];
    if (!g.UsePole)
    {
      continue;
    }
    bool alone = true;
    for (std::size_t k = 0; k < goals.size() && alone; ++k)
    {
      alone = k == gi || !IsBelow(skeleton.Parents, goals[k].Effector, g.Root);
    }
    if (alone)
    {
      ApplyPole(skeleton, g, limits);
    }
  }
}

bool AnyPole(Span<const IKGoal> goals)
{
  for (const IKGoal& g : goals)
  {
    if (g.UsePole)
    {
      return true;
    }
  }
  return false;
}

double EffectorDistance(const IKSkeleton& s, const IKGoal& g)
{
  Mat4 parent;
  ParentWorld(s, g.Effector, parent);
  return glm::length(TransformPoint(parent, Vec3(s.PoseLocal[g.Effector][3])) - g.Target);
}

} // namespace ik_detail
} // namespace armature
