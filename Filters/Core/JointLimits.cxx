// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "JointLimits.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace armature
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool InRange(double v, double lo, double hi)
{
  return std::isfinite(v) && v >= lo && v <= hi;
}

Vec3 UnitAxis(const JointLimit& limit)
{
  return limit.Axis / glm::length(limit.Axis);
}

Quat AboutAxis(double angle, const Vec3& axis)
{
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s);
}
} // namespace

std::string ValidateJointLimit(const JointLimit& limit)
{
  if (limit.Kind == JointLimit::None)
  {
    return std::string();
  }
  if (limit.Kind != JointLimit::Hinge && limit.Kind != JointLimit::Cone)
  {
    return "unknown joint limit kind";
  }
  const double n = glm::length(limit.Axis);
  if (!std::isfinite(n) || !(n > 1e-12))
  {
    return "joint limit axis is zero or not finite";
  }
  // A little slack so that -M_PI / M_PI written in float or via a conversion still pass.
  const double piTol = Pi * (1.0 + 1e-12);
  if (limit.Kind == JointLimit::Hinge)
  {
    if (!InRange(limit.MinAngle, -piTol, piTol) || !InRange(limit.MaxAngle, -piTol, piTol) ||
      limit.MinAngle > limit.MaxAngle)
    {
      return "hinge limit needs -pi <= MinAngle <= MaxAngle <= pi";
    }
    return std::string();
  }
  if (!InRange(limit.ConeHalfAngle, 0.0, piTol))
  {
    return "cone limit needs 0 <= ConeHalfAngle <= pi";
  }
  if (!InRange(limit.TwistMin, -piTol, piTol) || !InRange(limit.TwistMax, -piTol, piTol) ||
    limit.TwistMin > limit.TwistMax)
  {
    return "cone limit needs -pi <= TwistMin <= TwistMax <= pi";
  }
  return std::string();
}

void SwingTwist(const Quat& q, const Vec3& axis, Quat& swing, Quat& twist)
{
  const double p = q.x * axis.x + q.y * axis.y + q.z * axis.z;
  const double n = std::sqrt(q.w * q.w + p * p);
  if (!(n > 1e-12))
  {
    twist = Quat(1.0, 0.0, 0.0, 0.0);
    swing = q;
    return;
  }
  twist = Quat(q.w / n, axis.x * (p / n), axis.y * (p / n), axis.z * (p / n));
  swing = q * glm::conjugate(twist);
}

double TwistAngle(const Quat& q, const Vec3& axis)
{
  double p = q.x * axis.x + q.y * axis.y + q.z * axis.z;
  double w = q.w;
  if (w < 0.0)
  {
    p = -p;
    w = -w;
  }
  if (w == 0.0 && p == 0.0)
  {
    return 0.0;
  }
  return 2.0 * std::atan2(p, w);
}

double SwingAngle(const Quat& q, const Vec3& axis)
{
  const Vec3 moved = q * axis;
  return std::atan2(glm::length(glm::cross(axis, moved)), glm::dot(axis, moved));
}

Quat ClampToLimit(const JointLimit& limit, const Quat& rel)
{
  if (limit.Kind == JointLimit::None)
  {
    return rel;
  }
  const Vec3 axis = UnitAxis(limit);
  if (limit.Kind == JointLimit::Hinge)
  {
    const double angle = std::clamp(TwistAngle(rel, axis), limit.MinAngle, limit.MaxAngle);
    return AboutAxis(angle, axis);
  }
  Quat swing, twist;
  SwingTwist(rel, axis, swing, twist);
  const double twistAngle = std::clamp(TwistAngle(twist, axis), limit.TwistMin, limit.TwistMax);
  if (swing.w < 0.0)
  {
    swing = -swing;
  }
  const Vec3 v(swing.x, swing.y, swing.z);
  const double vn = glm::length(v);
  const double swingAngle = 2.0 * std::atan2(vn, swing.w);
  if (swingAngle > limit.ConeHalfAngle && vn > 0.0)
  {
    // The swing axis is perpendicular to Axis by construction; drop the rounding residue.
    Vec3 swingAxis = v / vn;
    swingAxis -= glm::dot(swingAxis, axis) * axis;
    swingAxis /= glm::length(swingAxis);
    swing = AboutAxis(limit.ConeHalfAngle, swingAxis);
  }
  return glm::normalize(swing * AboutAxis(twistAngle, axis));
}

bool IsWithinLimit(const JointLimit& limit, const Quat& rel, double tol)
{
  if (limit.Kind == JointLimit::None)
  {
    return true;
  }
  const Vec3 axis = UnitAxis(limit);
  Quat swing, twist;
  SwingTwist(rel, axis, swing, twist);
  const double swingAngle = SwingAngle(rel, axis);
  const double twistAngle = TwistAngle(twist, axis);
  if (limit.Kind == JointLimit::Hinge)
  {
    // A hinge allows no swing at all: the whole rotation must be about the axis.
    const double offAxis =
      2.0 * std::asin(std::min(1.0, glm::length(Vec3(swing.x, swing.y, swing.z))));
    return offAxis <= tol && twistAngle >= limit.MinAngle - tol &&
      twistAngle <= limit.MaxAngle + tol;
  }
  return swingAngle <= limit.ConeHalfAngle + tol && twistAngle >= limit.TwistMin - tol &&
    twistAngle <= limit.TwistMax + tol;
}

Quat ApplyLimit(const JointLimit& limit, const Quat& restRotation, const Quat& rotation)
{
  if (limit.Kind == JointLimit::None)
  {
    return rotation;
  }
  return glm::normalize(
    restRotation * ClampToLimit(limit, glm::conjugate(restRotation) * rotation));
}

bool RelativeRotation(const Mat4& poseLocal, const Mat4& restLocal, Quat& rel)
{
  Vec3 t, s, t0, s0;
  Quat r, r0;
  if (!DecomposeTRS(poseLocal, t, r, s) || !DecomposeTRS(restLocal, t0, r0, s0))
  {
    return false;
  }
  rel = glm::normalize(glm::conjugate(r0) * r);
  return true;
}

Quat BestFitRotation(const Vec3* from, const Vec3* to, int count, Quat q, int iterations)
{
  for (int it = 0; it < iterations; ++it)
  {
    Vec3 torque(0.0);
    double align = 0.0;
    for (int i = 0; i < count; ++i)
    {
      const Vec3 a = q * from[i];
      torque += glm::cross(a, to[i]);
      align += glm::dot(a, to[i]);
    }
    const Vec3 omega = torque / (std::abs(align) + 1e-300);
    const double w = glm::length(omega);
    if (!(w > 1e-15) || !std::isfinite(w))
    {
      break;
    }
    q = glm::normalize(AboutAxis(w, omega / w) * q);
  }
  return q;
}

} // namespace armature
