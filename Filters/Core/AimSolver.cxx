// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "AimSolver.h"

#include <algorithm>
#include <vector>

namespace armature
{

namespace
{
using ik_detail::TRS;

TRS Split(const Mat4& m)
{
  TRS x;
  DecomposeTRS(m, x.T, x.R, x.S);
  return x;
}

// The world transform of `joint` (parent world times its local).
Mat4 World(const IKSkeleton& s, int joint)
{
  Mat4 parent;
  ik_detail::ParentWorld(s, joint, parent);
  return AffineMultiply(parent, s.PoseLocal[static_cast<std::size_t>(joint)]);
}

Vec3 Direction(const Mat4& m, const Vec3& v)
{
  return Vec3(m[0]) * v.x + Vec3(m[1]) * v.y + Vec3(m[2]) * v.z;
}

double AngleBetween(const Vec3& a, const Vec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}
} // namespace

std::string AimSolver::Validate() const
{
  std::string why = ik_detail::CheckSkeleton(this->Skeleton, !this->Limits.empty());
  if (!why.empty())
  {
    return why;
  }
  const int n = static_cast<int>(this->Skeleton.Parents.size());
  if (this->Joint < 0 || this->Joint >= n)
  {
    return "the aimed joint index " + std::to_string(this->Joint) + " is out of range";
  }
  if (!this->Limits.empty() && this->Limits.size() != this->Skeleton.Parents.size())
  {
    return "Limits must be empty or have one entry per joint";
  }
  const double f = glm::length(this->Forward);
  if (!(f > 1e-12) || !std::isfinite(f))
  {
    return "the forward axis must be a finite, non-zero vector";
  }
  if (this->UsePole)
  {
    const double u = glm::length(this->Up);
    if (!(u > 1e-12) || !std::isfinite(u))
    {
      return "the up axis must be a finite, non-zero vector";
    }
    if (glm::length(glm::cross(this->Forward / f, this->Up / u)) < 1e-9)
    {
      return "the up axis is parallel to the forward axis (it cannot orient the twist)";
    }
    if (!ik_detail::IsFinite(this->Pole))
    {
      return "the pole point is not finite";
    }
  }
  if (!ik_detail::IsFinite(this->Target))
  {
    return "the target is not finite";
  }
  if (!(this->Weight >= 0.0 && this->Weight <= 1.0))
  {
    return "the weight must be in [0, 1]";
  }
  if (this->ChainLength < 1)
  {
    return "the chain length must be at least 1";
  }
  int j = this->Joint;
  for (int k = 0; k < this->ChainLength; ++k)
  {
    if (j < 0)
    {
      return "the chain length " + std::to_string(this->ChainLength) +
        " is longer than the aimed joint's ancestry (" + std::to_string(k) + " joints)";
    }
    if (j >= n)
    {
      return "parent index out of range";
    }
    if (!ik_detail::IsTRS(this->Skeleton.PoseLocal[static_cast<std::size_t>(j)]))
    {
      return "joint " + std::to_string(j) + "'s local transform has shear or is singular";
    }
    if (!this->Limits.empty() && this->Limits[static_cast<std::size_t>(j)].Kind != JointLimit::None)
    {
      why = ValidateJointLimit(this->Limits[static_cast<std::size_t>(j)]);
      if (!why.empty())
      {
        return why;
      }
    }
    j = this->Skeleton.Parents[static_cast<std::size_t>(j)];
  }
  Mat4 parent;
  if (!ik_detail::ParentWorld(this->Skeleton, this->Joint, parent))
  {
    return "parent cycle or parent index out of range";
  }
  return {};
}

bool AimSolver::Run()
{
  if (!this->Validate().empty())
  {
    return false;
  }
  this->Result = AimResult();
  const IKSkeleton& s = this->Skeleton;
  const std::size_t aimed = static_cast<std::size_t>(this->Joint);
  {
    const Mat4 w = World(s, this->Joint);
    // Relative to the coordinates' size: within the rounding of float input (a target point
    // in a vtkFloatArray) is "at" the joint.
    const Vec3 origin(w[3]);
    const double size = 1.0 + std::max(glm::length(this->Target), glm::length(origin));
    if (glm::length(this->Target - origin) <= 1e-6 * size)
    {
      this->Result.Degenerate = true;
      this->Result.Angle = 0.0;
      return true;
    }
  }
  // The chain, top first, and the input rotations (for the weight).
  std::vector<int> chain(static_cast<std::size_t>(this->ChainLength));
  for (int k = this->ChainLength - 1, j = this->Joint; k >= 0; --k)
  {
    chain[static_cast<std::size_t>(k)] = j;
    j = s.Parents[static_cast<std::size_t>(j)];
  }
  std::vector<TRS> input(chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k)
  {
    input[k] = Split(s.PoseLocal[static_cast<std::size_t>(chain[k])]);
  }
  const TRS aimedLocal = Split(s.PoseLocal[aimed]);
  const Vec3 f = glm::normalize(aimedLocal.S * this->Forward);

  for (std::size_t k = 0; k < chain.size(); ++k)
  {
    const int c = chain[k];
    TRS x = Split(s.PoseLocal[static_cast<std::size_t>(c)]);
    Mat4 parent;
    ik_detail::ParentWorld(s, c, parent);
    const Mat4 toParent = AffineInverse(parent);
    // The aimed joint's origin and forward, the target, in c's parent frame.
    const Mat4 aimedWorld = World(s, this->Joint);
    const Vec3 origin = ik_detail::TransformPoint(toParent, Vec3(aimedWorld[3]));
    const Vec3 forward = Direction(toParent, Direction(aimedWorld, this->Forward));
    const Vec3 target = ik_detail::TransformPoint(toParent, this->Target);
    const Vec3 toTarget = target - origin;
    if (!(glm::length(toTarget) > 0.0) || !(glm::length(forward) > 0.0))
    {
      break; // an ancestor step brought the joint onto the target: stop turning
    }
    Quat turn;
    if (c == this->Joint)
    {
      // The exact final step: R f onto the direction to the target.
      turn = MinimalRotation(x.R * f, toTarget);
    }
    else
    {
      const double share = 1.0 / static_cast<double>(chain.size() - k);
      turn = glm::slerp(Quat(1.0, 0.0, 0.0, 0.0), MinimalRotation(forward, toTarget), share);
    }
    x.R = glm::normalize(turn * x.R);
    if (c == this->Joint && this->UsePole)
    {
      // Twist about the aimed axis until Up points at the pole (the plane math of every pole).
      const Vec3 d = glm::normalize(toTarget);
      const Vec3 up = x.R * (x.S * this->Up);
      const Vec3 pole = ik_detail::TransformPoint(toParent, this->Pole) - origin;
      x.R = glm::normalize(ik_detail::PoleTwist(d, up, pole, 1e-9 * glm::length(up)) * x.R);
    }
    s.PoseLocal[static_cast<std::size_t>(c)] = ComposeTRS(x.T, x.R, x.S);
  }

  // Weight and limits, per turned joint.
  for (std::size_t k = 0; k < chain.size(); ++k)
  {
    const std::size_t c = static_cast<std::size_t>(chain[k]);
    if (this->Weight >= 1.0 && (this->Limits.empty() || this->Limits[c].Kind == JointLimit::None))
    {
      continue;
    }
    TRS x = Split(s.PoseLocal[c]);
    if (this->Weight < 1.0)
    {
      Quat a = input[k].R;
      if (glm::dot(a, x.R) < 0.0)
      {
        a = -a;
      }
      x.R = glm::normalize(a * (1.0 - this->Weight) + x.R * this->Weight);
    }
    if (!this->Limits.empty() && this->Limits[c].Kind != JointLimit::None)
    {
      x.R = ApplyLimit(this->Limits[c], Split(s.RestLocal[c]).R, x.R);
    }
    s.PoseLocal[c] = ComposeTRS(input[k].T, x.R, input[k].S);
  }

  const Mat4 w = World(s, this->Joint);
  this->Result.Angle = AngleBetween(Direction(w, this->Forward), this->Target - Vec3(w[3]));
  return true;
}

} // namespace armature
