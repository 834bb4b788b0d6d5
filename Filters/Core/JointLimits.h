// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Joint limits for the IK solvers, and the rotation helpers the solvers share.
//
// A limit constrains a joint's rotation relative to its rest pose: with the local
// transforms written T * R * S (ComposeTRS), the limited rotation is R_rel such that
//
//   R(poseLocal) = R(restLocal) * R_rel.
//
// R_rel acts in the joint's rest-local frame: the parent frame rotated by the rest
// rotation, before the joint's own scale (for a uniformly scaled joint, the frame of
// the joint at rest). Limit axes are given in that frame.
#ifndef JointLimits_h
#define JointLimits_h

#include "ArmatureMath.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <string>

namespace armature
{

struct JointLimit
{
  enum Type
  {
    None,  // unconstrained
    Hinge, // rotation about Axis only, angle in [MinAngle, MaxAngle]
    Cone   // swing off Axis <= ConeHalfAngle, twist about Axis in [TwistMin, TwistMax]
  };
  Type Kind = None;
  /// Unit (normalized on use) axis in the joint's rest-local frame.
  Vec3 Axis = Vec3(1.0, 0.0, 0.0);
  /// Hinge: signed angle about Axis, radians, -pi <= MinAngle <= MaxAngle <= pi.
  double MinAngle = -3.14159265358979323846;
  double MaxAngle = 3.14159265358979323846;
  /// Cone: the angle between Axis and R_rel * Axis, radians in [0, pi].
  double ConeHalfAngle = 3.14159265358979323846;
  /// Cone: twist about Axis (swing-twist decomposition R_rel = swing * twist), radians,
  /// -pi <= TwistMin <= TwistMax <= pi.
  double TwistMin = -3.14159265358979323846;
  double TwistMax = 3.14159265358979323846;
};

/// Returns "" or why the limit is unusable (unknown kind, zero or non-finite axis,
/// angles out of range or min > max).
std::string ValidateJointLimit(const JointLimit& limit);

/// Splits q = swing * twist with twist a rotation about the unit axis and swing a
/// rotation about an axis perpendicular to it. When q is a half turn about an axis
/// perpendicular to axis, the twist is undefined and returned as identity.
void SwingTwist(const Quat& q, const Vec3& axis, Quat& swing, Quat& twist);

/// Signed angle of q's twist about the unit axis, in [-pi, pi].
double TwistAngle(const Quat& q, const Vec3& axis);

/// Angle between axis and q * axis (the swing angle), in [0, pi].
double SwingAngle(const Quat& q, const Vec3& axis);

/// Nearest rotation that satisfies the limit (hinge: the twist about Axis with its angle
/// clamped, the swing dropped; cone: swing and twist clamped separately). rel: R_rel.
Quat ClampToLimit(const JointLimit& limit, const Quat& rel);

/// Whether rel satisfies the limit, with tol radians of slack.
bool IsWithinLimit(const JointLimit& limit, const Quat& rel, double tol = 1e-9);

/// The local rotation after the limit: restRotation * ClampToLimit(rest^-1 * rotation).
Quat ApplyLimit(const JointLimit& limit, const Quat& restRotation, const Quat& rotation);

/// R_rel of a joint from its local pose and rest matrices. False if either matrix does
/// not decompose (DecomposeTRS).
bool RelativeRotation(const Mat4& poseLocal, const Mat4& restLocal, Quat& rel);

// ---------------------------------------------------------------------------------------
// Rotation helpers shared by the solvers (inline: they sit in the inner loops).

/// A unit vector perpendicular to v (v need not be normalized; any unit vector for v = 0).
inline Vec3 AnyPerpendicular(const Vec3& v)
{
  const Vec3 a = glm::abs(v);
  // Cross with the axis least aligned with v.
  const Vec3 other = (a.x <= a.y && a.x <= a.z) ? Vec3(1, 0, 0)
    : (a.y <= a.z)                              ? Vec3(0, 1, 0)
                                                : Vec3(0, 0, 1);
  const Vec3 c = glm::cross(v, other);
  const double n = glm::length(c);
  return n > 0.0 ? c / n : Vec3(0.0, 0.0, 1.0);
}

/// The smallest rotation taking the direction of a to the direction of b. Identity when
/// either is zero (or not finite); a half turn about an axis perpendicular to a (about
/// fallbackAxis when given and perpendicular) when they are opposite.
inline Quat MinimalRotation(const Vec3& a, const Vec3& b, const Vec3* fallbackAxis = nullptr)
{
  const double ab = std::sqrt(glm::dot(a, a) * glm::dot(b, b));
  if (!(ab > 1e-300) || !(ab < 1e300))
  {
    return Quat(1.0, 0.0, 0.0, 0.0);
  }
  const double w = ab + glm::dot(a, b);
  if (w <= 1e-14 * ab)
  {
    const Vec3 axis = fallbackAxis ? *fallbackAxis : AnyPerpendicular(a);
    return Quat(0.0, axis.x, axis.y, axis.z);
  }
  const Vec3 v = glm::cross(a, b);
  const double inv = 1.0 / std::sqrt(w * w + glm::dot(v, v));
  return Quat(w * inv, v.x * inv, v.y * inv, v.z * inv);
}

/// The matrix of MinimalRotation(a, b), built directly (R = c I + [v]x + v v^T / (1 + c) in
/// unnormalized form: one square root, one division) for the conversion loops. Angles
/// beyond ~150 degrees, where that form loses orthogonality, go through the quaternion.
inline glm::dmat3 MinimalRotationMatrix(const Vec3& a, const Vec3& b)
{
  const double ab = std::sqrt(glm::dot(a, a) * glm::dot(b, b));
  if (!(ab > 1e-300) || !(ab < 1e300))
  {
    return glm::dmat3(1.0);
  }
  const double c = glm::dot(a, b);
  const double w = ab + c;
  if (w < 0.1 * ab)
  {
    return glm::mat3_cast(MinimalRotation(a, b));
  }
  const Vec3 v = glm::cross(a, b);
  const double r = 1.0 / (ab * w); // 1 / (|a||b| (|a||b| + a.b))
  const double k = w * r;          // 1 / (|a||b|)
  const double ck = c * k;
  return glm::dmat3(ck + v.x * v.x * r,
    v.z * k + v.y * v.x * r,
    -v.y * k + v.z * v.x * r,
    -v.z * k + v.x * v.y * r,
    ck + v.y * v.y * r,
    v.x * k + v.z * v.y * r,
    v.y * k + v.x * v.z * r,
    -v.x * k + v.y * v.z * r,
    ck + v.z * v.z * r);
}

/// The rotation about the unit axis that best aligns a with b (their projections onto
/// the plane perpendicular to axis). Identity when a projection vanishes.
inline Quat HingeRotation(const Vec3& axis, const Vec3& a, const Vec3& b)
{
  const Vec3 ap = a - glm::dot(a, axis) * axis;
  const Vec3 bp = b - glm::dot(b, axis) * axis;
  Quat q = MinimalRotation(ap, bp, &axis);
  // Rounding can leave a sliver of the rotation off the axis; keep it exact.
  const double s = q.x * axis.x + q.y * axis.y + q.z * axis.z;
  const double n = std::sqrt(q.w * q.w + s * s);
  return n > 0.0 ? Quat(q.w / n, axis.x * (s / n), axis.y * (s / n), axis.z * (s / n))
                 : Quat(1.0, 0.0, 0.0, 0.0);
}

/// Limits the rotation angle of the unit quaternion q to maxAngle (radians, > 0), keeping
/// its axis. cosHalf, sinHalf: cos and sin of maxAngle / 2.
inline Quat ClampRotationAngle(const Quat& q, double cosHalf, double sinHalf)
{
  const Quat p = q.w < 0.0 ? -q : q;
  if (p.w >= cosHalf)
  {
    return p;
  }
  const Vec3 v(p.x, p.y, p.z);
  const double n = glm::length(v);
  if (!(n > 0.0))
  {
    return p;
  }
  const Vec3 axis = v * (sinHalf / n);
  return Quat(cosHalf, axis.x, axis.y, axis.z);
}

/// Rotation q' that best maps every from[i] onto to[i] (least squares over the pairs),
/// refined from q by the iteration of Mueller et al. 2016 ("A robust method to extract
/// the rotational part of deformations"). Used where one joint drives several chains.
Quat BestFitRotation(const Vec3* from, const Vec3* to, int count, Quat q, int iterations = 12);

} // namespace armature

#endif
