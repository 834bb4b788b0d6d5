// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "TwoBoneSolver.h"

#include <algorithm>
#include <cmath>

namespace armature
{
namespace ik_detail
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

double WrapAngle(double a)
{
  while (a > Pi)
  {
    a -= 2.0 * Pi;
  }
  while (a < -Pi)
  {
    a += 2.0 * Pi;
  }
  return a;
}

/// Angle delta of the rotation about the unit axis h that makes the angle between the unit
/// vectors u and (rotated) f have cosine cosTheta; the solution nearest to no rotation, or
/// the closest achievable angle when the axis cannot reach cosTheta.
double BendAngle(const Vec3& u, const Vec3& f, const Vec3& h, double cosTheta)
{
  // f(delta) = f_h + cos(delta) f_p + sin(delta) (h x f_p), so
  // u . f(delta) = u.f_h + a cos(delta) + b sin(delta) = u.f_h + r cos(delta - phi0).
  const Vec3 fh = glm::dot(f, h) * h;
  const Vec3 fp = f - fh;
  const double a = glm::dot(u, fp);
  const double b = glm::dot(u, glm::cross(h, fp));
  const double r = std::sqrt(a * a + b * b);
  if (!(r > 1e-15))
  {
    return 0.0;
  }
  const double phi0 = std::atan2(b, a);
  const double alpha = std::acos(std::clamp((cosTheta - glm::dot(u, fh)) / r, -1.0, 1.0));
  const double d1 = WrapAngle(phi0 + alpha);
  const double d2 = WrapAngle(phi0 - alpha);
  return std::abs(d1) <= std::abs(d2) ? d1 : d2;
}

Quat AboutAxis(double angle, const Vec3& axis)
{
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s);
}
} // namespace

double SoftenedDistance(double distance, double chainLength, double softness)
{
  if (!(softness > 0.0) || !(chainLength > 0.0))
  {
    return distance;
  }
  const double start = (1.0 - softness) * chainLength;
  if (distance <= start)
  {
    return distance;
  }
  const double zone = softness * chainLength;
  return start + zone * (1.0 - std::exp(-(distance - start) / zone));
}

Vec3 SolveTwoBone(TwoBoneProblem& p)
{
  const Vec3 a = p.Upper.T;
  Vec3 foreU = p.Middle.R * (p.Middle.S * p.EndT); // forearm in the upper joint's frame
  Vec3 b = ToParent(p.Upper, p.Middle.T);
  Vec3 c = a + p.Upper.R * (p.Upper.S * (p.Middle.T + foreU));
  const double lu = glm::length(b - a);
  const double lf = glm::length(c - b);
  const double eps = 1e-12 * (lu + lf);

  Vec3 toTarget = p.Target - a;
  double lg = glm::length(toTarget);
  if (p.Softness > 0.0 && lg > 0.0)
  {
    const double soft = SoftenedDistance(lg, lu + lf, p.Softness);
    toTarget *= soft / lg;
    lg = soft;
  }

  // 1. Bend the middle joint to the interior angle theta. Done in the upper joint's frame
  // (where the middle joint rotates), whose angles equal F's for a uniformly scaled upper.
  if (lu > eps && lf > eps)
  {
    const double cosTheta = std::clamp((lu * lu + lf * lf - lg * lg) / (2.0 * lu * lf), -1.0, 1.0);
    const Vec3 u = -p.Middle.T / glm::length(p.Middle.T);
    const Vec3 f = foreU / glm::length(foreU);
    Vec3 h;
    if (p.MiddleLimit && p.MiddleLimit->Kind == JointLimit::Hinge)
    {
      h = p.MiddleRest * glm::normalize(p.MiddleLimit->Axis);
    }
    else
    {
      h = glm::cross(u, f);
      const double hn = glm::length(h);
      if (hn > 1e-12)
      {
        h /= hn;
      }
      else
      {
        // Straight or folded: bend toward the pole if there is one, else anywhere; the
        // pole twist below settles the plane.
        h = Vec3(0.0);
        if (p.Pole)
        {
          h = glm::cross(u, FromParent(p.Upper, *p.Pole));
          const double pn = glm::length(h);
          h = pn > 1e-12 * glm::length(FromParent(p.Upper, *p.Pole)) ? h / pn : Vec3(0.0);
        }
        if (h == Vec3(0.0))
        {
          h = AnyPerpendicular(u);
        }
      }
    }
    const double delta = BendAngle(u, f, h, cosTheta);
    p.Middle.R = glm::normalize(AboutAxis(delta, h) * p.Middle.R);
  }
  if (p.MiddleLimit)
  {
    p.Middle.R = ApplyLimit(*p.MiddleLimit, p.MiddleRest, p.Middle.R);
  }
  foreU = p.Middle.R * (p.Middle.S * p.EndT);
  c = a + p.Upper.R * (p.Upper.S * (p.Middle.T + foreU));

  // 2. Aim the end at the target.
  const Vec3 ac = c - a;
  if (lg > eps && glm::length(ac) > eps)
  {
    const Quat q = MinimalRotation(ac, toTarget);
    p.Upper.R = glm::normalize(q * p.Upper.R);
    b = a + q * (b - a);
  }

  // 3. Twist about the upper-target axis to put the middle joint on the pole's side.
  if (p.Pole && lg > eps)
  {
    p.Upper.R = glm::normalize(PoleTwist(toTarget / lg, b - a, *p.Pole - a, eps) * p.Upper.R);
  }
  if (p.UpperLimit)
  {
    p.Upper.R = ApplyLimit(*p.UpperLimit, p.UpperRest, p.Upper.R);
  }
  return ToParent(p.Upper, ToParent(p.Middle, p.EndT));
}

} // namespace ik_detail

std::string TwoBoneSolver::Check(bool full) const
{
  using namespace ik_detail;
  std::string why = CheckSkeleton(this->Skeleton, !this->Limits.empty());
  if (!why.empty())
  {
    return why;
  }
  const int n = static_cast<int>(this->Skeleton.Parents.size());
  if (!this->Limits.empty() && static_cast<int>(this->Limits.size()) != n)
  {
    return "Limits must be empty or have one entry per joint";
  }
  why = CheckSettings(this->Settings);
  if (!why.empty())
  {
    return why;
  }
  if (this->Upper < 0 || this->Upper >= n || this->Middle < 0 || this->Middle >= n ||
    this->End < 0 || this->End >= n)
  {
    return "joint index out of range";
  }
  if (this->Skeleton.Parents[this->Middle] != this->Upper ||
    this->Skeleton.Parents[this->End] != this->Middle)
  {
    return "Middle must be a child of Upper and End a child of Middle";
  }
  if (!IsFinite(this->Target))
  {
    return "target is not finite";
  }
  if (this->UsePole && !IsFinite(this->Pole))
  {
    return "pole is not finite";
  }
  if (!(this->Softness >= 0.0 && this->Softness <= 1.0))
  {
    return "Softness must be in [0, 1]";
  }
  for (int j : { this->Upper, this->Middle })
  {
    if (const JointLimit* limit = LimitOf(this->Limits, j))
    {
      why = ValidateJointLimit(*limit);
      if (!why.empty())
      {
        return why;
      }
    }
  }
  if (!full)
  {
    return std::string();
  }
  Mat4 frame;
  if (!ParentWorld(this->Skeleton, this->Upper, frame) || !IsUsableFrame(frame))
  {
    return "the world transform above the upper joint is not finite and invertible";
  }
  TRS x;
  if (!Decompose(this->Skeleton.PoseLocal[this->Upper], x) ||
    !Decompose(this->Skeleton.PoseLocal[this->Middle], x) ||
    !IsFinite(Vec3(this->Skeleton.PoseLocal[this->End][3])))
  {
    return "a chain pose matrix does not decompose into T * R * S";
  }
  for (int j : { this->Upper, this->Middle })
  {
    if (LimitOf(this->Limits, j) && !Decompose(this->Skeleton.RestLocal[j], x))
    {
      return "a limited joint's rest matrix does not decompose into T * R * S";
    }
  }
  return std::string();
}

std::string TwoBoneSolver::Validate() const
{
  return this->Check(true);
}

bool TwoBoneSolver::Run()
{
  using namespace ik_detail;
  if (!this->Check(false).empty())
  {
    return false;
  }
  Mat4 frame;
  if (!ParentWorld(this->Skeleton, this->Upper, frame) || !IsUsableFrame(frame))
  {
    return false;
  }
  Span<Mat4> pose = this->Skeleton.PoseLocal;
  TwoBoneProblem p;
  if (!Decompose(pose[this->Upper], p.Upper) || !Decompose(pose[this->Middle], p.Middle))
  {
    return false;
  }
  p.EndT = Vec3(pose[this->End][3]);
  if (!IsFinite(p.EndT))
  {
    return false;
  }
  p.UpperLimit = LimitOf(this->Limits, this->Upper);
  p.MiddleLimit = LimitOf(this->Limits, this->Middle);
  TRS rest;
  if (p.UpperLimit)
  {
    if (!Decompose(this->Skeleton.RestLocal[this->Upper], rest))
    {
      return false;
    }
    p.UpperRest = rest.R;
  }
  if (p.MiddleLimit)
  {
    if (!Decompose(this->Skeleton.RestLocal[this->Middle], rest))
    {
      return false;
    }
    p.MiddleRest = rest.R;
  }
  const Mat4 inv = AffineInverse(frame);
  p.Target = TransformPoint(inv, this->Target);
  Vec3 pole;
  if (this->UsePole)
  {
    pole = TransformPoint(inv, this->Pole);
    p.Pole = &pole;
  }
  p.Softness = this->Softness;
  SolveTwoBone(p);

  pose[this->Upper] = ComposeTRS(p.Upper.T, p.Upper.R, p.Upper.S);
  pose[this->Middle] = ComposeTRS(p.Middle.T, p.Middle.R, p.Middle.S);
  const Mat4 middleWorld =
    AffineMultiply(AffineMultiply(frame, pose[this->Upper]), pose[this->Middle]);
  const Vec3 end = TransformPoint(middleWorld, p.EndT);
  this->Result.Iterations = 1;
  this->Result.Distance = glm::length(end - this->Target);
  this->Result.Reached = this->Result.Distance <= this->Settings.Tolerance;
  return true;
}

} // namespace armature
