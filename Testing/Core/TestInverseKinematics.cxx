// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Tests of the IK core: TwoBoneSolver, CCDSolver, FABRIKSolver and JointLimits.
// Results are checked against closed forms and an FK written here, independent of the
// solvers' own frame arithmetic.
#include "CCDSolver.h"
#include "FABRIKSolver.h"
#include "InverseKinematics.h"
#include "JointLimits.h"
#include "TwoBoneSolver.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
using armature::CCDSolver;
using armature::FABRIKSolver;
using armature::IKGoal;
using armature::IKResult;
using armature::IKSettings;
using armature::IKSkeleton;
using armature::JointLimit;
using armature::Mat4;
using armature::Quat;
using armature::Span;
using armature::TwoBoneSolver;
using armature::Vec3;

constexpr double Pi = 3.14159265358979323846;

struct Rig
{
  std::vector<int> Parents;
  std::vector<int> Order;
  std::vector<Mat4> Pose;
  std::vector<Mat4> Rest;

  int Add(int parent, const Mat4& local)
  {
    this->Parents.push_back(parent);
    this->Order.push_back(static_cast<int>(this->Order.size()));
    this->Pose.push_back(local);
    this->Rest.push_back(local);
    return static_cast<int>(this->Parents.size()) - 1;
  }
  IKSkeleton View()
  {
    IKSkeleton s;
    s.Parents = this->Parents;
    s.Order = this->Order;
    s.PoseLocal = this->Pose;
    s.RestLocal = this->Rest;
    return s;
  }
};

// Independent FK: plain GLM products in Order.
std::vector<Mat4> WorldOf(const Rig& rig)
{
  std::vector<Mat4> world(rig.Pose.size());
  for (int j : rig.Order)
  {
    const int p = rig.Parents[j];
    world[j] = p >= 0 ? world[p] * rig.Pose[j] : rig.Pose[j];
  }
  return world;
}

Vec3 PositionOf(const Rig& rig, int joint)
{
  return Vec3(WorldOf(rig)[joint][3]);
}

Mat4 Translate(const Vec3& t)
{
  return glm::translate(Mat4(1.0), t);
}

Quat RandomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

Vec3 RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;)
  {
    const Vec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-3)
    {
      return glm::normalize(v);
    }
  }
}

// Rotation part of an affine matrix without shear (columns normalized), independent of
// DecomposeTRS.
Quat RotationOf(const Mat4& m)
{
  glm::dmat3 a(m);
  for (int c = 0; c < 3; ++c)
  {
    a[c] = glm::normalize(a[c]);
  }
  if (glm::determinant(a) < 0.0)
  {
    a[0] = -a[0];
  }
  return glm::normalize(glm::quat_cast(a));
}

Vec3 ScaleOf(const Mat4& m)
{
  return Vec3(glm::length(Vec3(m[0])), glm::length(Vec3(m[1])), glm::length(Vec3(m[2])));
}

// A chain of `bones` bones: joint 0 at the origin, joint i+1 at a random direction and
// length from joint i, random rest rotations. Joints 0..bones.
Rig RandomChain(int bones, std::mt19937& rng, double* totalLength = nullptr)
{
  std::uniform_real_distribution<double> len(0.5, 1.5);
  Rig rig;
  rig.Add(-1, glm::mat4_cast(RandomRotation(rng)));
  double total = 0.0;
  for (int i = 0; i < bones; ++i)
  {
    const double l = len(rng);
    total += l;
    rig.Add(i, Translate(RandomUnit(rng) * l) * glm::mat4_cast(RandomRotation(rng)));
  }
  if (totalLength)
  {
    *totalLength = total;
  }
  return rig;
}

// A reachable target: the effector of a random pose of the chain joints.
Vec3 RandomReachable(Rig rig, const std::vector<int>& chain, int effector, std::mt19937& rng)
{
  for (int j : chain)
  {
    rig.Pose[j] = Translate(Vec3(rig.Pose[j][3])) * glm::mat4_cast(RandomRotation(rng)) *
      glm::scale(Mat4(1.0),
        ScaleOf(rig.Pose[j]) *
          (glm::determinant(glm::dmat3(rig.Pose[j])) < 0 ? Vec3(-1, 1, 1) : Vec3(1)));
  }
  return PositionOf(rig, effector);
}

void RandomizePose(Rig& rig, const std::vector<int>& joints, std::mt19937& rng)
{
  for (int j : joints)
  {
    rig.Pose[j] = Translate(Vec3(rig.Pose[j][3])) * glm::mat4_cast(RandomRotation(rng)) *
      glm::scale(Mat4(1.0), ScaleOf(rig.Pose[j]));
  }
}

std::vector<int> Range(int begin, int end)
{
  std::vector<int> r;
  for (int i = begin; i < end; ++i)
  {
    r.push_back(i);
  }
  return r;
}

bool AllFinite(const std::vector<Mat4>& ms)
{
  for (const Mat4& m : ms)
  {
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        if (!std::isfinite(m[c][r]))
        {
          return false;
        }
      }
    }
  }
  return true;
}

// Angle of rel about the unit axis, measured on a perpendicular vector.
double AngleAbout(const Quat& rel, const Vec3& axis)
{
  const Vec3 p = armature::AnyPerpendicular(axis);
  const Vec3 q = rel * p;
  return std::atan2(glm::dot(axis, glm::cross(p, q)), glm::dot(p, q));
}

// Independent check of a limit on R_rel.
bool Satisfies(const JointLimit& limit, const Quat& rel, double tol, std::string* why)
{
  if (limit.Kind == JointLimit::None)
  {
    return true;
  }
  const Vec3 axis = glm::normalize(limit.Axis);
  const Vec3 moved = rel * axis;
  if (limit.Kind == JointLimit::Hinge)
  {
    const double off = glm::length(moved - axis);
    const double angle = AngleAbout(rel, axis);
    *why = "hinge off-axis " + std::to_string(off) + " angle " + std::to_string(angle);
    return off <= tol && angle >= limit.MinAngle - tol && angle <= limit.MaxAngle + tol;
  }
  const double swing = std::acos(std::clamp(glm::dot(axis, moved), -1.0, 1.0));
  // Twist: what is left after undoing the minimal rotation axis -> moved.
  const Vec3 c = glm::cross(axis, moved);
  Quat swingQ(1.0 + glm::dot(axis, moved), c.x, c.y, c.z);
  swingQ = glm::length(swingQ) > 1e-9 ? glm::normalize(swingQ) : Quat(1, 0, 0, 0);
  const double twist = AngleAbout(glm::conjugate(swingQ) * rel, axis);
  *why = "cone swing " + std::to_string(swing) + " twist " + std::to_string(twist);
  return swing <= limit.ConeHalfAngle + tol && twist >= limit.TwistMin - tol &&
    twist <= limit.TwistMax + tol;
}

// The sample arm: upper arm at the origin, forearm at (4,0,0), hand at (3,0,0).
Rig SampleArm()
{
  Rig rig;
  rig.Add(-1, Mat4(1.0));
  rig.Add(0, Translate(Vec3(4, 0, 0)));
  rig.Add(1, Translate(Vec3(3, 0, 0)));
  return rig;
}

enum class Solver
{
  TwoBone,
  CCD,
  FABRIK
};
const char* Name(Solver s)
{
  return s == Solver::TwoBone ? "two-bone" : (s == Solver::CCD ? "CCD" : "FABRIK");
}

// One goal on a chain (upper = root), solved by the given solver.
bool Solve(Solver which,
  Rig& rig,
  const IKGoal& goal,
  const IKSettings& settings,
  IKResult& result,
  Span<const JointLimit> limits = Span<const JointLimit>())
{
  if (which == Solver::TwoBone)
  {
    TwoBoneSolver s;
    s.Skeleton = rig.View();
    s.End = goal.Effector;
    s.Middle = rig.Parents[goal.Effector];
    s.Upper = rig.Parents[s.Middle];
    s.Target = goal.Target;
    s.Limits = limits;
    s.Settings = settings;
    const bool ok = s.Run();
    result = s.Result;
    return ok;
  }
  if (which == Solver::CCD)
  {
    CCDSolver s;
    s.Skeleton = rig.View();
    s.Goals = Span<const IKGoal>(&goal, 1);
    s.Limits = limits;
    s.Settings = settings;
    const bool ok = s.Run();
    result = s.Result;
    return ok;
  }
  FABRIKSolver s;
  s.Skeleton = rig.View();
  s.Goals = Span<const IKGoal>(&goal, 1);
  s.Limits = limits;
  s.Settings = settings;
  const bool ok = s.Run();
  result = s.Result;
  return ok;
}

const Solver AllSolvers[] = { Solver::TwoBone, Solver::CCD, Solver::FABRIK };

} // namespace

TEST(IKSampleArm, AllSolversReachTargets)
{
  const Vec3 targets[] = {
    Vec3(5, 2, 0), Vec3(0, 6, 1), Vec3(-3, -3, 3), Vec3(1.5, 0, 0), Vec3(2, 2, 2)
  };
  for (Solver which : AllSolvers)
  {
    for (const Vec3& target : targets)
    {
      Rig rig = SampleArm();
      IKSettings settings;
      settings.Tolerance = 1e-6;
      settings.MaxIterations = 200;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ 2, 0, target }, settings, result)) << Name(which);
      const double d = glm::length(PositionOf(rig, 2) - target);
      EXPECT_LE(d, 1e-6) << Name(which);
      EXPECT_TRUE(result.Reached) << Name(which);
      EXPECT_NEAR(result.Distance, d, 1e-12) << Name(which);
      if (which == Solver::TwoBone)
      {
        EXPECT_LE(d, 1e-9);
      }
    }
  }
}

TEST(IKTwoBone, LawOfCosinesOnRandomReachableTargets)
{
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial)
  {
    // A scaled, rotated parent above the upper joint, random bone directions and poses.
    Rig rig;
    const double parentScale = 0.5 + 1.5 * uni(rng);
    rig.Add(-1,
      Translate(RandomUnit(rng)) * glm::mat4_cast(RandomRotation(rng)) *
        glm::scale(Mat4(1.0), Vec3(parentScale)));
    rig.Add(0, Translate(RandomUnit(rng) * 0.3) * glm::mat4_cast(RandomRotation(rng)));
    const double lu = 0.5 + uni(rng), lf = 0.5 + uni(rng);
    rig.Add(1, Translate(RandomUnit(rng) * lu) * glm::mat4_cast(RandomRotation(rng)));
    rig.Add(2, Translate(RandomUnit(rng) * lf));
    RandomizePose(rig, { 1, 2 }, rng);
    const std::vector<Mat4> before = WorldOf(rig);
    const Vec3 a(before[1][3]);
    const double wu = lu * parentScale, wf = lf * parentScale; // world bone lengths
    const double lg = std::abs(wu - wf) + (wu + wf - std::abs(wu - wf)) * (0.02 + 0.96 * uni(rng));
    const Vec3 target = a + RandomUnit(rng) * lg;

    TwoBoneSolver s;
    s.Skeleton = rig.View();
    s.Upper = 1;
    s.Middle = 2;
    s.End = 3;
    s.Target = target;
    s.Settings.Tolerance = 1e-9;
    ASSERT_EQ(s.Validate(), "");
    ASSERT_TRUE(s.Run());
    const std::vector<Mat4> w = WorldOf(rig);
    const Vec3 A(w[1][3]), B(w[2][3]), C(w[3][3]);
    ASSERT_LE(glm::length(C - target), 1e-9) << trial;
    EXPECT_TRUE(s.Result.Reached);
    const double theta = std::acos((wu * wu + wf * wf - lg * lg) / (2 * wu * wf));
    const Vec3 u = A - B, f = C - B;
    const double measured = std::atan2(glm::length(glm::cross(u, f)), glm::dot(u, f));
    EXPECT_NEAR(measured, theta, 1e-9) << trial;
    EXPECT_NEAR(glm::length(B - A), wu, 1e-9 * wu);
    EXPECT_NEAR(glm::length(C - B), wf, 1e-9 * wf);
  }
}

TEST(IKTwoBone, PolePointSetsTheBendPlane)
{
  std::mt19937 rng(77);
  for (int trial = 0; trial < 200; ++trial)
  {
    Rig rig = SampleArm();
    RandomizePose(rig, { 0, 1 }, rng);
    const Vec3 target =
      RandomUnit(rng) * (1.5 + 5.0 * std::uniform_real_distribution<double>(0, 1)(rng));
    const Vec3 pole = RandomUnit(rng) * 10.0;
    TwoBoneSolver s;
    s.Skeleton = rig.View();
    s.Upper = 0;
    s.Middle = 1;
    s.End = 2;
    s.Target = target;
    s.UsePole = true;
    s.Pole = pole;
    ASSERT_TRUE(s.Run());
    const std::vector<Mat4> w = WorldOf(rig);
    const Vec3 A(w[0][3]), B(w[1][3]), C(w[2][3]);
    ASSERT_LE(glm::length(C - target), 1e-9);
    const Vec3 d = glm::normalize(target - A);
    const Vec3 bPerp = (B - A) - glm::dot(B - A, d) * d;
    const Vec3 pPerp = pole - glm::dot(pole, d) * d;
    if (glm::length(pPerp) < 1e-3)
    {
      continue; // pole nearly on the axis: no plane to test
    }
    // The elbow lies in the half plane (A, target, pole).
    const Vec3 n = glm::normalize(glm::cross(d, pPerp));
    EXPECT_NEAR(glm::dot(n, B - A), 0.0, 1e-9) << trial;
    EXPECT_GT(glm::dot(bPerp, pPerp), 0.0) << trial;
  }
}

TEST(IKTwoBone, SofteningFollowsItsFormula)
{
  const double s = 0.2, L = 7.0, da = (1 - s) * L;
  for (double lg : { 3.0, 5.0, 5.6, 6.0, 6.9, 7.0, 8.0, 20.0 })
  {
    Rig rig = SampleArm();
    const Vec3 dir = glm::normalize(Vec3(1, 2, -0.5));
    TwoBoneSolver solver;
    solver.Skeleton = rig.View();
    solver.Upper = 0;
    solver.Middle = 1;
    solver.End = 2;
    solver.Target = dir * lg;
    solver.Softness = s;
    ASSERT_TRUE(solver.Run());
    const double expected = lg <= da ? lg : da + s * L * (1 - std::exp(-(lg - da) / (s * L)));
    const Vec3 end = PositionOf(rig, 2);
    EXPECT_NEAR(glm::length(end), expected, 1e-9) << lg;
    EXPECT_LT(glm::length(glm::normalize(end) - dir), 1e-9) << lg;
    EXPECT_LT(glm::length(end), L) << lg;
    EXPECT_EQ(solver.Result.Reached, glm::length(end - dir * lg) <= solver.Settings.Tolerance);
  }
}

TEST(IKReached, FlagIsHonestForAllSolvers)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int reached = 0, missed = 0;
  for (Solver which : AllSolvers)
  {
    for (int trial = 0; trial < 200; ++trial)
    {
      const int bones = which == Solver::TwoBone ? 2 : 2 + trial % 6;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      const Vec3 target = RandomUnit(rng) * total * (0.1 + 1.2 * uni(rng));
      IKSettings settings;
      settings.Tolerance = total * std::pow(10.0, -1 - 5 * uni(rng));
      settings.MaxIterations = 1 + trial % 20;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result));
      const double d = glm::length(PositionOf(rig, bones) - target);
      EXPECT_NEAR(result.Distance, d, 1e-12 * total) << Name(which);
      EXPECT_EQ(result.Reached, d <= settings.Tolerance) << Name(which) << " " << d;
      EXPECT_LE(result.Iterations, settings.MaxIterations);
      (result.Reached ? reached : missed)++;
    }
  }
  // Both outcomes occurred, so the flag was tested both ways.
  EXPECT_GT(reached, 50);
  EXPECT_GT(missed, 50);
}

TEST(IKLimits, NeverViolatedOnRandomTargets)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int checked = 0;
  for (Solver which : AllSolvers)
  {
    for (int trial = 0; trial < 120; ++trial)
    {
      const int bones = which == Solver::TwoBone ? 2 : 2 + trial % 5;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      std::vector<JointLimit> limits(rig.Parents.size());
      for (int j = 0; j < bones; ++j)
      {
        JointLimit& l = limits[j];
        l.Axis = RandomUnit(rng) * (0.5 + uni(rng)); // not unit: normalized on use
        if ((trial + j) % 2 == 0)
        {
          l.Kind = JointLimit::Hinge;
          l.MinAngle = -Pi * uni(rng);
          l.MaxAngle = Pi * uni(rng) * 0.8;
        }
        else
        {
          l.Kind = JointLimit::Cone;
          l.ConeHalfAngle = 0.1 + 1.2 * uni(rng);
          l.TwistMin = -uni(rng);
          l.TwistMax = uni(rng);
        }
      }
      // Start from a random pose, which usually violates the limits.
      RandomizePose(rig, Range(0, bones), rng);
      const Vec3 target = RandomUnit(rng) * total * 1.2 * uni(rng);
      IKSettings settings;
      settings.MaxIterations = 30;
      settings.Tolerance = 1e-4;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result, limits));
      EXPECT_EQ(result.Reached, glm::length(PositionOf(rig, bones) - target) <= 1e-4);
      for (int j = 0; j < bones; ++j)
      {
        const Quat rel = glm::conjugate(RotationOf(rig.Rest[j])) * RotationOf(rig.Pose[j]);
        std::string why;
        EXPECT_TRUE(Satisfies(limits[j], rel, 1e-9, &why))
          << Name(which) << " trial " << trial << " joint " << j << ": " << why;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(IKLimits, ClampHelpers)
{
  JointLimit hinge;
  hinge.Kind = JointLimit::Hinge;
  hinge.Axis = Vec3(0, 0, 1);
  hinge.MinAngle = -0.5;
  hinge.MaxAngle = 1.0;
  // A rotation about the axis beyond the max is clamped to the max.
  Quat q = armature::ClampToLimit(hinge, glm::angleAxis(1.5, Vec3(0, 0, 1)));
  EXPECT_NEAR(AngleAbout(q, Vec3(0, 0, 1)), 1.0, 1e-12);
  // Swing is dropped.
  q = armature::ClampToLimit(hinge, glm::angleAxis(0.3, glm::normalize(Vec3(1, 0, 1))));
  EXPECT_LT(glm::length(q * Vec3(0, 0, 1) - Vec3(0, 0, 1)), 1e-12);
  EXPECT_TRUE(armature::IsWithinLimit(hinge, q));
  EXPECT_FALSE(armature::IsWithinLimit(hinge, glm::angleAxis(-0.6, Vec3(0, 0, 1))));

  JointLimit cone;
  cone.Kind = JointLimit::Cone;
  cone.Axis = Vec3(1, 0, 0);
  cone.ConeHalfAngle = 0.4;
  cone.TwistMin = -0.2;
  cone.TwistMax = 0.3;
  const Quat rel = glm::angleAxis(1.0, Vec3(0, 1, 0)) * glm::angleAxis(0.9, Vec3(1, 0, 0));
  q = armature::ClampToLimit(cone, rel);
  std::string why;
  EXPECT_TRUE(Satisfies(cone, q, 1e-12, &why)) << why;
  EXPECT_NEAR(std::acos(glm::dot(q * Vec3(1, 0, 0), Vec3(1, 0, 0))), 0.4, 1e-12);
  // The swing keeps its direction (about y).
  EXPECT_NEAR((q * Vec3(1, 0, 0)).y, 0.0, 1e-12);
  EXPECT_EQ(armature::ValidateJointLimit(cone), "");
  cone.TwistMin = 1.0;
  EXPECT_NE(armature::ValidateJointLimit(cone), "");
}

TEST(IKUnreachable, ChainStretchesTowardTarget)
{
  std::mt19937 rng(5);
  for (Solver which : AllSolvers)
  {
    for (int trial = 0; trial < 40; ++trial)
    {
      const int bones = which == Solver::TwoBone ? 2 : 2 + trial % 7;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      RandomizePose(rig, Range(0, bones), rng);
      const Vec3 dir = RandomUnit(rng);
      const Vec3 target = dir * total * 1.5;
      IKSettings settings;
      settings.Tolerance = 0.0;
      settings.MaxIterations = 2000;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result));
      EXPECT_FALSE(result.Reached);
      const std::vector<Mat4> w = WorldOf(rig);
      for (int j = 0; j < bones; ++j)
      {
        const Vec3 bone = glm::normalize(Vec3(w[j + 1][3]) - Vec3(w[j][3]));
        EXPECT_LT(glm::length(bone - dir), 1e-6)
          << Name(which) << " trial " << trial << " bone " << j;
      }
      EXPECT_NEAR(result.Distance, 0.5 * total, 1e-6 * total) << Name(which);
    }
  }
}

TEST(IKUnreachable, TooCloseFoldsTowardTarget)
{
  // l_g < |l_u - l_f|: folded, the hand on the target's side at |l_u - l_f| = 1.
  Rig rig = SampleArm();
  const Vec3 target(0.2, 0.3, 0.1);
  IKResult result;
  ASSERT_TRUE(Solve(Solver::TwoBone, rig, IKGoal{ 2, 0, target }, IKSettings(), result));
  const Vec3 end = PositionOf(rig, 2);
  EXPECT_NEAR(glm::length(end), 1.0, 1e-9);
  EXPECT_LT(glm::length(glm::normalize(end) - glm::normalize(target)), 1e-9);
}

TEST(IKBoneLengths, PreservedByAllSolvers)
{
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (Solver which : AllSolvers)
  {
    for (int trial = 0; trial < 50; ++trial)
    {
      const int bones = which == Solver::TwoBone ? 2 : 3 + trial % 8;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      // Uniformly scaled joints: lengths in the world scale with them.
      for (int j = 0; j <= bones; ++j)
      {
        rig.Pose[j] = rig.Pose[j] * glm::scale(Mat4(1.0), Vec3(0.5 + uni(rng)));
        rig.Rest[j] = rig.Pose[j];
      }
      const std::vector<Mat4> before = WorldOf(rig);
      const std::vector<Mat4> localBefore = rig.Pose;
      const Vec3 target = RandomUnit(rng) * total * uni(rng);
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, IKSettings(), result));
      const std::vector<Mat4> after = WorldOf(rig);
      for (int j = 0; j < bones; ++j)
      {
        const double l0 = glm::length(Vec3(before[j + 1][3]) - Vec3(before[j][3]));
        const double l1 = glm::length(Vec3(after[j + 1][3]) - Vec3(after[j][3]));
        EXPECT_NEAR(l1, l0, 1e-9 * l0) << Name(which);
        // Local translation and scale kept.
        EXPECT_EQ(Vec3(rig.Pose[j][3]), Vec3(localBefore[j][3]));
        const Vec3 s0 = ScaleOf(localBefore[j]), s1 = ScaleOf(rig.Pose[j]);
        EXPECT_LT(glm::length(s1 - s0), 1e-12 * glm::length(s0)) << Name(which);
      }
    }
  }
}

TEST(IKDegenerate, NoNaN)
{
  for (Solver which : AllSolvers)
  {
    std::vector<Vec3> targets = { Vec3(0, 0, 0),
      Vec3(4, 0, 0),
      Vec3(7, 0, 0),
      Vec3(-7, 0, 0),
      Vec3(1, 0, 0),
      Vec3(2, 0, 0),
      Vec3(1e-300, 0, 0),
      Vec3(0, 1e-12, 0),
      Vec3(1e12, 0, 0) };
    for (const Vec3& target : targets)
    {
      for (int variant = 0; variant < 4; ++variant)
      {
        Rig rig = SampleArm();
        if (variant == 1)
        {
          rig.Pose[1] = Translate(Vec3(0, 0, 0)); // zero-length upper arm
        }
        else if (variant == 2)
        {
          rig.Pose[2] = Translate(Vec3(0, 0, 0)); // zero-length forearm
        }
        else if (variant == 3)
        {
          rig.Pose[1] = Translate(Vec3(3, 0, 0)); // equal lengths: folds onto the shoulder
          rig.Pose[2] = Translate(Vec3(-3, 0, 0));
        }
        rig.Rest = rig.Pose;
        IKResult result;
        if (which == Solver::TwoBone)
        {
          TwoBoneSolver s;
          s.Skeleton = rig.View();
          s.Upper = 0;
          s.Middle = 1;
          s.End = 2;
          s.Target = target;
          s.UsePole = true;
          s.Pole = target * 2.0; // collinear with the target
          s.Softness = variant == 0 ? 0.1 : 0.0;
          ASSERT_TRUE(s.Run());
          result = s.Result;
        }
        else
        {
          ASSERT_TRUE(Solve(which, rig, IKGoal{ 2, 0, target }, IKSettings(), result));
        }
        EXPECT_TRUE(AllFinite(rig.Pose)) << Name(which) << " variant " << variant;
        EXPECT_TRUE(std::isfinite(result.Distance));
        EXPECT_NEAR(result.Distance,
          glm::length(PositionOf(rig, 2) - target),
          1e-9 * (1 + glm::length(target)));
      }
    }
  }
  // A chain of zero-length bones.
  for (Solver which : { Solver::CCD, Solver::FABRIK })
  {
    Rig rig;
    rig.Add(-1, Mat4(1.0));
    for (int i = 0; i < 4; ++i)
    {
      rig.Add(i, Mat4(1.0));
    }
    IKResult result;
    ASSERT_TRUE(Solve(which, rig, IKGoal{ 4, 0, Vec3(1, 1, 1) }, IKSettings(), result));
    EXPECT_TRUE(AllFinite(rig.Pose));
    EXPECT_NEAR(result.Distance, std::sqrt(3.0), 1e-12);
  }
}

namespace
{
// Hips -> spine0 -> spine1 -> chest -> {left, right} shoulder -> elbow -> hand.
Rig TwoArmRig(std::mt19937& rng)
{
  Rig rig;
  rig.Add(-1, Translate(Vec3(0, 1, 0)));     // 0 hips
  rig.Add(0, Translate(Vec3(0, 0.2, 0)));    // 1 spine0
  rig.Add(1, Translate(Vec3(0, 0.25, 0)));   // 2 spine1
  rig.Add(2, Translate(Vec3(0, 0.25, 0)));   // 3 chest
  rig.Add(3, Translate(Vec3(0.2, 0.1, 0)));  // 4 left shoulder
  rig.Add(4, Translate(Vec3(0.3, 0, 0)));    // 5 left elbow
  rig.Add(5, Translate(Vec3(0.25, 0, 0)));   // 6 left hand
  rig.Add(3, Translate(Vec3(-0.2, 0.1, 0))); // 7 right shoulder
  rig.Add(7, Translate(Vec3(-0.3, 0, 0)));   // 8 right elbow
  rig.Add(8, Translate(Vec3(-0.25, 0, 0)));  // 9 right hand
  rig.Add(9, Translate(Vec3(-0.1, 0, 0)));   // 10 right finger (below effector)
  rig.Add(0, Translate(Vec3(0.1, -0.1, 0))); // 11 left hip (off chain)
  (void)rng;
  return rig;
}
} // namespace

TEST(IKMultiGoal, TwoArmsOffOneSpine)
{
  std::mt19937 rng(8);
  for (int which = 0; which < 2; ++which)
  {
    int reached = 0;
    const int trials = 100;
    for (int trial = 0; trial < trials; ++trial)
    {
      Rig rig = TwoArmRig(rng);
      // Reachable targets: both hands of one random pose of the spine and arms (spine
      // bends kept moderate, as a character's).
      Rig posed = rig;
      for (int j : { 1, 2, 3 })
      {
        posed.Pose[j] =
          Translate(Vec3(rig.Pose[j][3])) * glm::mat4_cast(glm::angleAxis(0.4, RandomUnit(rng)));
      }
      RandomizePose(posed, { 4, 5, 7, 8 }, rng);
      const std::vector<IKGoal> goals = { IKGoal{ 6, 1, PositionOf(posed, 6) },
        IKGoal{ 9, 1, PositionOf(posed, 9) } };
      const std::vector<Mat4> before = rig.Pose;
      IKSettings settings;
      settings.Tolerance = 1e-4;
      settings.MaxIterations = 200;
      IKResult result;
      if (which == 0)
      {
        CCDSolver s;
        s.Skeleton = rig.View();
        s.Goals = goals;
        s.Settings = settings;
        ASSERT_EQ(s.Validate(), "");
        ASSERT_TRUE(s.Run());
        result = s.Result;
      }
      else
      {
        FABRIKSolver s;
        s.Skeleton = rig.View();
        s.Goals = goals;
        s.Settings = settings;
        ASSERT_EQ(s.Validate(), "");
        ASSERT_TRUE(s.Run());
        result = s.Result;
      }
      const double dl = glm::length(PositionOf(rig, 6) - goals[0].Target);
      const double dr = glm::length(PositionOf(rig, 9) - goals[1].Target);
      EXPECT_NEAR(result.Distance, std::max(dl, dr), 1e-12);
      EXPECT_EQ(result.Reached, std::max(dl, dr) <= settings.Tolerance);
      reached += result.Reached;
      // Joints off both chains untouched, bit for bit.
      for (int j : { 0, 6, 9, 10, 11 })
      {
        EXPECT_EQ(rig.Pose[j], before[j]) << j;
      }
    }
    EXPECT_GE(reached, trials * 95 / 100) << (which == 0 ? "CCD" : "FABRIK");
  }
}

TEST(IKChainOnly, OtherJointsUnchanged)
{
  std::mt19937 rng(12);
  for (Solver which : AllSolvers)
  {
    // root -> a -> b -> c -> d -> e, with side branches; the chain is b..e (effector e)
    // for CCD/FABRIK and c..e for two-bone.
    Rig rig;
    rig.Add(-1, Translate(Vec3(0, 1, 0)) * glm::mat4_cast(RandomRotation(rng)));
    for (int i = 0; i < 5; ++i)
    {
      rig.Add(i, Translate(RandomUnit(rng)) * glm::mat4_cast(RandomRotation(rng)));
    }
    rig.Add(2, Translate(RandomUnit(rng))); // 6, sibling branch
    rig.Add(5, Translate(RandomUnit(rng))); // 7, below the effector
    rig.Add(1, Translate(RandomUnit(rng))); // 8
    const std::vector<Mat4> before = rig.Pose;
    const int root = which == Solver::TwoBone ? 3 : 2;
    IKResult result;
    ASSERT_TRUE(Solve(which, rig, IKGoal{ 5, root, Vec3(1, 2, 0.5) }, IKSettings(), result));
    for (int j = 0; j < static_cast<int>(before.size()); ++j)
    {
      const bool onChain = j >= root && j < 5;
      if (!onChain)
      {
        EXPECT_EQ(rig.Pose[j], before[j]) << Name(which) << " joint " << j;
      }
    }
    // And the chain did move.
    EXPECT_NE(rig.Pose[4], before[4]) << Name(which);
  }
}

TEST(IKValidate, ReportsBadInputAndWritesNothing)
{
  Rig rig = SampleArm();
  rig.Add(-1, Mat4(1.0)); // 3, a second root
  const std::vector<Mat4> before = rig.Pose;
  const double nan = std::nan("");
  struct Case
  {
    IKGoal Goal;
    const char* What;
  };
  const Case cases[] = {
    { IKGoal{ 2, 3, Vec3(1, 1, 0) }, "descendant" },
    { IKGoal{ 2, 2, Vec3(1, 1, 0) }, "descendant" },
    { IKGoal{ 7, 0, Vec3(1, 1, 0) }, "out of range" },
    { IKGoal{ 2, -1, Vec3(1, 1, 0) }, "out of range" },
    { IKGoal{ 2, 0, Vec3(nan, 1, 0) }, "not finite" },
  };
  for (const Case& c : cases)
  {
    CCDSolver ccd;
    ccd.Skeleton = rig.View();
    ccd.Goals = Span<const IKGoal>(&c.Goal, 1);
    EXPECT_NE(ccd.Validate().find(c.What), std::string::npos) << ccd.Validate();
    EXPECT_FALSE(ccd.Run());
    FABRIKSolver fab;
    fab.Skeleton = rig.View();
    fab.Goals = Span<const IKGoal>(&c.Goal, 1);
    EXPECT_NE(fab.Validate().find(c.What), std::string::npos) << fab.Validate();
    EXPECT_FALSE(fab.Run());
    EXPECT_EQ(rig.Pose, before);
  }
  // Size mismatch.
  IKGoal ok{ 2, 0, Vec3(1, 1, 0) };
  CCDSolver ccd;
  ccd.Skeleton = rig.View();
  ccd.Skeleton.Order = Span<const int>(rig.Order.data(), 2);
  ccd.Goals = Span<const IKGoal>(&ok, 1);
  EXPECT_NE(ccd.Validate().find("size"), std::string::npos);
  EXPECT_FALSE(ccd.Run());
  // Limits size mismatch, bad limit, singular matrix.
  std::vector<JointLimit> limits(2);
  FABRIKSolver fab;
  fab.Skeleton = rig.View();
  fab.Goals = Span<const IKGoal>(&ok, 1);
  fab.Limits = limits;
  EXPECT_NE(fab.Validate(), "");
  EXPECT_FALSE(fab.Run());
  limits.resize(rig.Parents.size());
  limits[1].Kind = JointLimit::Hinge;
  limits[1].MinAngle = 1;
  limits[1].MaxAngle = 0;
  fab.Limits = limits;
  EXPECT_NE(fab.Validate().find("hinge"), std::string::npos);
  EXPECT_FALSE(fab.Run());
  rig.Pose[1] = glm::scale(Mat4(1.0), Vec3(0.0));
  fab.Limits = Span<const JointLimit>();
  EXPECT_NE(fab.Validate().find("decompose"), std::string::npos);
  EXPECT_FALSE(fab.Run());
  rig.Pose[1] = before[1];
  EXPECT_EQ(fab.Validate(), "");
  EXPECT_TRUE(fab.Run());
  // Two-bone: wrong hierarchy.
  TwoBoneSolver two;
  two.Skeleton = rig.View();
  two.Upper = 1;
  two.Middle = 0;
  two.End = 2;
  EXPECT_NE(two.Validate(), "");
  EXPECT_FALSE(two.Run());
}

namespace
{
struct ConvergenceStats
{
  int Trials = 0;
  int Converged = 0;
  double Iterations = 0;
};

ConvergenceStats Convergence(Solver which, int bones, int trials, int maxIterations, unsigned seed)
{
  std::mt19937 rng(seed);
  ConvergenceStats stats;
  for (int trial = 0; trial < trials; ++trial)
  {
    double total = 0;
    Rig rig = RandomChain(bones, rng, &total);
    const Vec3 target = RandomReachable(rig, Range(0, bones), bones, rng);
    IKSettings settings;
    settings.Tolerance = 1e-3 * total;
    settings.MaxIterations = maxIterations;
    IKResult result;
    Solve(which, rig, IKGoal{ bones, 0, target }, settings, result);
    ++stats.Trials;
    stats.Converged += result.Reached;
    stats.Iterations += result.Iterations;
  }
  stats.Iterations /= trials;
  return stats;
}
} // namespace

TEST(IKConvergence, CCDReachesRandomTargets)
{
  for (int bones : { 2, 3, 5, 7, 10 })
  {
    const ConvergenceStats s = Convergence(Solver::CCD, bones, 300, 200, 100 + bones);
    EXPECT_GE(s.Converged, s.Trials * 99 / 100)
      << bones << " bones, mean iterations " << s.Iterations;
  }
}

TEST(IKConvergence, PlainCCDReachesRandomTargets)
{
  // Textbook CCD (no analytic finish, no reach mode) on the same problems.
  for (int bones : { 2, 5, 10 })
  {
    std::mt19937 rng(300 + bones);
    int converged = 0;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial)
    {
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      const IKGoal goal{ bones, 0, RandomReachable(rig, Range(0, bones), bones, rng) };
      CCDSolver s;
      s.AnalyticFinish = false;
      s.Skeleton = rig.View();
      s.Goals = Span<const IKGoal>(&goal, 1);
      s.Settings.Tolerance = 1e-3 * total;
      s.Settings.MaxIterations = 200;
      ASSERT_TRUE(s.Run());
      EXPECT_EQ(
        s.Result.Reached, glm::length(PositionOf(rig, bones) - goal.Target) <= 1e-3 * total);
      converged += s.Result.Reached;
    }
    EXPECT_GE(converged, trials * 97 / 100) << bones << " bones";
  }
}

TEST(IKConvergence, FABRIKReachesRandomTargets)
{
  for (int bones : { 2, 5, 10, 20, 50 })
  {
    const ConvergenceStats s = Convergence(Solver::FABRIK, bones, 300, 50, 200 + bones);
    EXPECT_GE(s.Converged, s.Trials * 99 / 100) << bones << " bones";
    EXPECT_LT(s.Iterations, 10.0) << bones << " bones";
  }
}

TEST(IKDamping, MaxStepAngleBoundsEveryTurn)
{
  std::mt19937 rng(404);
  for (Solver which : { Solver::CCD, Solver::FABRIK })
  {
    for (int trial = 0; trial < 30; ++trial)
    {
      const int bones = 3 + trial % 5;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      const Vec3 target = RandomReachable(rig, Range(0, bones), bones, rng);
      IKSettings settings;
      settings.MaxStepAngle = 0.05;
      settings.MaxIterations = 1;
      settings.Tolerance = 1e-4 * total;
      const std::vector<Mat4> before = rig.Pose;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result));
      for (int j = 0; j < bones; ++j)
      {
        const Quat delta = RotationOf(rig.Pose[j]) * glm::conjugate(RotationOf(before[j]));
        const double angle = 2.0 * std::acos(std::min(1.0, std::abs(delta.w)));
        EXPECT_LE(angle, 0.05 + 1e-9) << Name(which) << " joint " << j;
      }
      // Damped, it still gets there given iterations.
      settings.MaxIterations = 2000;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result));
      EXPECT_TRUE(result.Reached) << Name(which) << " trial " << trial << " distance "
                                  << result.Distance / total;
    }
  }
}

TEST(IKMultiGoal, ChainsHangingBelowAnotherChain)
{
  std::mt19937 rng(66);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // Goal A: spine0 .. left hand. Goal B's root is the right shoulder (its parent, the
  // chest, is on A's chain) or the right elbow (hanging from the chest through the
  // unmoved shoulder). B's chain moves with A's spine, so it can only be required to
  // reach where it keeps slack: for the shoulder root a target well inside the arm's reach;
  // for the elbow root (one joint, no slack) only honesty and locality are checked.
  for (int rightRoot : { 7, 8 })
  {
    for (int which = 0; which < 2; ++which)
    {
      int reached = 0;
      const int trials = 60;
      for (int trial = 0; trial < trials; ++trial)
      {
        Rig rig = TwoArmRig(rng);
        Rig posed = rig;
        RandomizePose(posed, { 4, 5 }, rng);
        const Vec3 shoulder = PositionOf(rig, 7);
        const Vec3 rightTarget = rightRoot == 7
          ? shoulder + RandomUnit(rng) * (0.15 + 0.25 * uni(rng)) // reach 0.05 .. 0.55
          : PositionOf(rig, 9);
        const std::vector<IKGoal> goals = { IKGoal{ 6, 1, PositionOf(posed, 6) },
          IKGoal{ 9, rightRoot, rightTarget } };
        const std::vector<Mat4> before = rig.Pose;
        IKSettings settings;
        settings.Tolerance = 1e-4;
        settings.MaxIterations = 300;
        IKResult result;
        if (which == 0)
        {
          CCDSolver s;
          s.Skeleton = rig.View();
          s.Goals = goals;
          s.Settings = settings;
          ASSERT_EQ(s.Validate(), "");
          ASSERT_TRUE(s.Run());
          result = s.Result;
        }
        else
        {
          FABRIKSolver s;
          s.Skeleton = rig.View();
          s.Goals = goals;
          s.Settings = settings;
          ASSERT_EQ(s.Validate(), "");
          ASSERT_TRUE(s.Run());
          result = s.Result;
        }
        ASSERT_TRUE(AllFinite(rig.Pose));
        const double d = std::max(glm::length(PositionOf(rig, 6) - goals[0].Target),
          glm::length(PositionOf(rig, 9) - goals[1].Target));
        EXPECT_NEAR(result.Distance, d, 1e-12);
        EXPECT_EQ(result.Reached, d <= settings.Tolerance);
        reached += result.Reached;
        for (int j = 0; j < static_cast<int>(before.size()); ++j)
        {
          const bool onChain = (j >= 1 && j <= 5) || (j >= rightRoot && j <= 8);
          if (!onChain)
          {
            EXPECT_EQ(rig.Pose[j], before[j]) << j;
          }
        }
      }
      if (rightRoot == 7)
      {
        EXPECT_GE(reached, trials * 95 / 100) << (which == 0 ? "CCD" : "FABRIK");
      }
    }
  }
}

TEST(IKMultiGoal, EffectorInsideAnotherChain)
{
  std::mt19937 rng(67);
  for (int which = 0; which < 2; ++which)
  {
    int reached = 0;
    const int trials = 60;
    for (int trial = 0; trial < trials; ++trial)
    {
      Rig rig = TwoArmRig(rng);
      Rig posed = rig;
      RandomizePose(posed, { 1, 2, 3, 4, 5 }, rng);
      // Elbow and hand of the same arm.
      const std::vector<IKGoal> goals = { IKGoal{ 6, 1, PositionOf(posed, 6) },
        IKGoal{ 5, 1, PositionOf(posed, 5) } };
      IKSettings settings;
      settings.Tolerance = 1e-4;
      settings.MaxIterations = 300;
      IKResult result;
      if (which == 0)
      {
        CCDSolver s;
        s.Skeleton = rig.View();
        s.Goals = goals;
        s.Settings = settings;
        ASSERT_TRUE(s.Run());
        result = s.Result;
      }
      else
      {
        FABRIKSolver s;
        s.Skeleton = rig.View();
        s.Goals = goals;
        s.Settings = settings;
        ASSERT_TRUE(s.Run());
        result = s.Result;
      }
      const double d = std::max(glm::length(PositionOf(rig, 6) - goals[0].Target),
        glm::length(PositionOf(rig, 5) - goals[1].Target));
      EXPECT_NEAR(result.Distance, d, 1e-12);
      EXPECT_EQ(result.Reached, d <= settings.Tolerance);
      reached += result.Reached;
    }
    EXPECT_GE(reached, trials * 95 / 100) << (which == 0 ? "CCD" : "FABRIK");
  }
}

TEST(IKScale, ScaledJointsReachAndNonUniformStaysHonest)
{
  std::mt19937 rng(515);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (Solver which : AllSolvers)
  {
    for (int trial = 0; trial < 60; ++trial)
    {
      const int bones = which == Solver::TwoBone ? 2 : 2 + trial % 6;
      double total = 0;
      Rig rig = RandomChain(bones, rng, &total);
      const bool uniform = trial % 2 == 0;
      for (int j = 0; j <= bones; ++j)
      {
        const Vec3 s =
          uniform ? Vec3(0.5 + uni(rng)) : Vec3(0.5 + uni(rng), 0.5 + uni(rng), 0.5 + uni(rng));
        rig.Pose[j] = rig.Pose[j] * glm::scale(Mat4(1.0), s);
        rig.Rest[j] = rig.Pose[j];
      }
      if (trial % 3 == 0)
      {
        rig.Pose[0] = rig.Pose[0] * glm::scale(Mat4(1.0), Vec3(-1, 1, 1)); // mirrored root
        rig.Rest[0] = rig.Pose[0];
      }
      const Vec3 target = RandomReachable(rig, Range(0, bones), bones, rng);
      const std::vector<Mat4> before = rig.Pose;
      IKSettings settings;
      settings.Tolerance = 1e-6;
      settings.MaxIterations = 500;
      IKResult result;
      ASSERT_TRUE(Solve(which, rig, IKGoal{ bones, 0, target }, settings, result));
      ASSERT_TRUE(AllFinite(rig.Pose));
      const double d = glm::length(PositionOf(rig, bones) - target);
      EXPECT_EQ(result.Reached, d <= settings.Tolerance);
      if (uniform && which != Solver::TwoBone)
      {
        // (Random 2-bone poses with scaled joints stay reachable only for a uniformly
        // scaled upper joint, which these are; the iterative solvers must get there.)
        EXPECT_TRUE(result.Reached) << Name(which) << " trial " << trial << " " << d;
      }
      if (uniform && which == Solver::TwoBone)
      {
        EXPECT_LE(d, 1e-9) << trial;
      }
      for (int j = 0; j < bones; ++j)
      {
        EXPECT_EQ(Vec3(rig.Pose[j][3]), Vec3(before[j][3]));
        EXPECT_LT(glm::length(ScaleOf(rig.Pose[j]) - ScaleOf(before[j])), 1e-12);
        EXPECT_GT(
          glm::determinant(glm::dmat3(rig.Pose[j])) * glm::determinant(glm::dmat3(before[j])), 0.0);
      }
    }
  }
}

TEST(IKReuse, OneSolverManySkeletons)
{
  // A solver reused across skeletons of different sizes gives what a fresh one gives.
  std::mt19937 rng(9);
  CCDSolver ccd;
  FABRIKSolver fab;
  for (int trial = 0; trial < 20; ++trial)
  {
    const int bones = 2 + (trial * 7) % 12;
    Rig rig = RandomChain(bones, rng);
    const Vec3 target = RandomReachable(rig, Range(0, bones), bones, rng);
    const IKGoal goal{ bones, 0, target };
    for (int which = 0; which < 2; ++which)
    {
      Rig a = rig, b = rig;
      IKResult ra, rb;
      if (which == 0)
      {
        ccd.Skeleton = a.View();
        ccd.Goals = Span<const IKGoal>(&goal, 1);
        ASSERT_TRUE(ccd.Run());
        ra = ccd.Result;
        CCDSolver fresh;
        fresh.Skeleton = b.View();
        fresh.Goals = Span<const IKGoal>(&goal, 1);
        ASSERT_TRUE(fresh.Run());
        rb = fresh.Result;
      }
      else
      {
        fab.Skeleton = a.View();
        fab.Goals = Span<const IKGoal>(&goal, 1);
        ASSERT_TRUE(fab.Run());
        ra = fab.Result;
        FABRIKSolver fresh;
        fresh.Skeleton = b.View();
        fresh.Goals = Span<const IKGoal>(&goal, 1);
        ASSERT_TRUE(fresh.Run());
        rb = fresh.Result;
      }
      EXPECT_EQ(a.Pose, b.Pose);
      EXPECT_EQ(ra.Iterations, rb.Iterations);
      EXPECT_EQ(ra.Distance, rb.Distance);
    }
  }
}

namespace
{
// Pole targets: the chain hangs below a scaled, rotated joint 0 (so the pole is worked in a
// frame that is not the world's); the chain root is joint 1, the effector joint bones + 1.
Rig PoleChain(int bones, std::mt19937& rng)
{
  Rig rig = RandomChain(bones + 1, rng);
  rig.Pose[0] = rig.Pose[0] * glm::scale(Mat4(1.0), Vec3(1.7));
  rig.Rest[0] = rig.Pose[0];
  return rig;
}

// The chain's bend measured from world positions: the mean offset of the joints strictly
// between the root and the effector from the root-effector line, and the pole's offset.
void BendAndPole(const Rig& rig,
  int root,
  int effector,
  const Vec3& pole,
  Vec3& bend,
  Vec3& polePerp)
{
  const std::vector<Mat4> w = WorldOf(rig);
  const Vec3 a(w[root][3]);
  const Vec3 d = glm::normalize(Vec3(w[effector][3]) - a);
  bend = Vec3(0.0);
  for (int j = rig.Parents[effector]; j != root; j = rig.Parents[j])
  {
    const Vec3 o = Vec3(w[j][3]) - a;
    bend += o - glm::dot(o, d) * d;
  }
  const Vec3 p = pole - a;
  polePerp = p - glm::dot(p, d) * d;
}

} // namespace

TEST(IKPole, BendPlaneTurnsTowardThePoleOnRandomChains)
{
  std::mt19937 rng(1717);
  int checked = 0;
  for (Solver which : { Solver::CCD, Solver::FABRIK })
  {
    for (int trial = 0; trial < 150; ++trial)
    {
      const int bones = 3 + trial % 5;
      Rig rig = PoleChain(bones, rng);
      RandomizePose(rig, Range(1, bones + 1), rng);
      IKGoal goal{ bones + 1, 1, RandomReachable(rig, Range(1, bones + 1), bones + 1, rng) };
      goal.UsePole = true;
      goal.Pole = RandomUnit(rng) * 20.0;
      IKSettings settings;
      settings.MaxIterations = 500;
      settings.Tolerance = 1e-6;
      Rig plain = rig;
      IKGoal plainGoal = goal;
      plainGoal.UsePole = false;
      IKResult result, plainResult;
      ASSERT_TRUE(Solve(which, rig, goal, settings, result));
      ASSERT_TRUE(Solve(which, plain, plainGoal, settings, plainResult));
      ASSERT_TRUE(AllFinite(rig.Pose));
      // The effector stays where the solve put it: on its target when reached.
      const double distance = glm::length(PositionOf(rig, goal.Effector) - goal.Target);
      EXPECT_NEAR(distance, glm::length(PositionOf(plain, goal.Effector) - goal.Target), 1e-9)
        << Name(which) << " trial " << trial;
      EXPECT_EQ(result.Reached, plainResult.Reached);
      EXPECT_EQ(result.Reached, distance <= settings.Tolerance);
      if (!result.Reached)
      {
        continue;
      }
      EXPECT_LE(distance, settings.Tolerance);
      // Only the chain root's rotation differs from the pole-less solve.
      for (int j = 2; j <= bones + 1; ++j)
      {
        for (int c = 0; c < 4; ++c)
        {
          EXPECT_LE(glm::length(rig.Pose[j][c] - plain.Pose[j][c]), 1e-12) << j;
        }
      }
      Vec3 bend, polePerp;
      BendAndPole(rig, 1, goal.Effector, goal.Pole, bend, polePerp);
      if (glm::length(bend) < 1e-3 || glm::length(polePerp) < 1e-3)
      {
        continue; // nearly straight, or the pole nearly on the line: no plane to test
      }
      // The bend lies in the half plane of the root-effector line and the pole.
      EXPECT_GT(glm::dot(bend, polePerp), 0.0) << Name(which) << " trial " << trial;
      EXPECT_LE(glm::length(glm::cross(glm::normalize(bend), glm::normalize(polePerp))), 1e-7)
        << Name(which) << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(IKPole, PoleOnTheLineIsANoOp)
{
  std::mt19937 rng(404);
  for (Solver which : { Solver::CCD, Solver::FABRIK })
  {
    for (int trial = 0; trial < 40; ++trial)
    {
      const int bones = 3 + trial % 4;
      Rig rig = PoleChain(bones, rng);
      RandomizePose(rig, Range(1, bones + 1), rng);
      const IKGoal plainGoal{
        bones + 1, 1, RandomReachable(rig, Range(1, bones + 1), bones + 1, rng)
      };
      IKSettings settings;
      settings.MaxIterations = 300;
      settings.Tolerance = 1e-6;
      Rig plain = rig;
      IKResult plainResult;
      ASSERT_TRUE(Solve(which, plain, plainGoal, settings, plainResult));
      const Vec3 a = PositionOf(plain, 1);
      const Vec3 e = PositionOf(plain, bones + 1);
      // Beyond the effector on the root-effector line, and at the root itself.
      for (const Vec3& pole : { a + 2.5 * (e - a), a })
      {
        Rig posed = rig;
        IKGoal goal = plainGoal;
        goal.UsePole = true;
        goal.Pole = pole;
        IKResult result;
        ASSERT_TRUE(Solve(which, posed, goal, settings, result));
        ASSERT_TRUE(AllFinite(posed.Pose));
        EXPECT_EQ(result.Reached, plainResult.Reached);
        for (int j = 0; j <= bones + 1; ++j)
        {
          for (int c = 0; c < 4; ++c)
          {
            EXPECT_LE(glm::length(posed.Pose[j][c] - plain.Pose[j][c]), 1e-9)
              << Name(which) << " trial " << trial << " joint " << j;
          }
        }
      }
    }
  }
}

TEST(IKPole, JointLimitsStillHold)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int checked = 0;
  for (Solver which : { Solver::CCD, Solver::FABRIK })
  {
    for (int trial = 0; trial < 80; ++trial)
    {
      const int bones = 3 + trial % 4;
      Rig rig = PoleChain(bones, rng);
      std::vector<JointLimit> limits(rig.Parents.size());
      for (int j = 1; j <= bones; ++j)
      {
        JointLimit& l = limits[j];
        l.Kind = JointLimit::Cone;
        l.Axis = RandomUnit(rng);
        l.ConeHalfAngle = 0.3 + 1.2 * uni(rng);
        l.TwistMin = -0.2 - 0.5 * uni(rng); // the root's twist is bounded too
        l.TwistMax = 0.2 + 0.5 * uni(rng);
      }
      const IKGoal plainGoal{ bones + 1, 1, RandomUnit(rng) * (0.5 + 2.0 * uni(rng)) };
      IKGoal goal = plainGoal;
      goal.UsePole = true;
      goal.Pole = RandomUnit(rng) * 10.0;
      IKSettings settings;
      settings.MaxIterations = 40;
      settings.Tolerance = 1e-4;
      Rig plain = rig;
      IKResult result, plainResult;
      ASSERT_TRUE(Solve(which, rig, goal, settings, result, limits));
      ASSERT_TRUE(Solve(which, plain, plainGoal, settings, plainResult, limits));
      ASSERT_TRUE(AllFinite(rig.Pose));
      EXPECT_NEAR(glm::length(PositionOf(rig, goal.Effector) - goal.Target),
        glm::length(PositionOf(plain, goal.Effector) - goal.Target),
        1e-9);
      for (int j = 1; j <= bones; ++j)
      {
        const Quat rel = glm::conjugate(RotationOf(rig.Rest[j])) * RotationOf(rig.Pose[j]);
        std::string why;
        EXPECT_TRUE(Satisfies(limits[j], rel, 1e-9, &why))
          << Name(which) << " trial " << trial << " joint " << j << ": " << why;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(IKPole, NotFinitePoleIsRefused)
{
  Rig rig = SampleArm();
  IKGoal goal{ 2, 0, Vec3(3, 3, 0) };
  goal.UsePole = true;
  goal.Pole = Vec3(0, std::nan(""), 0);
  CCDSolver ccd;
  ccd.Skeleton = rig.View();
  ccd.Goals = Span<const IKGoal>(&goal, 1);
  EXPECT_EQ(ccd.Validate(), "goal pole is not finite");
  EXPECT_FALSE(ccd.Run());
  FABRIKSolver fab;
  fab.Skeleton = rig.View();
  fab.Goals = Span<const IKGoal>(&goal, 1);
  EXPECT_EQ(fab.Validate(), "goal pole is not finite");
  EXPECT_FALSE(fab.Run());
}

TEST(IKPole, SeveralGoals)
{
  // The left arm's goal (chain root: the left shoulder) has a pole and is twisted; the right
  // arm's (chain root: spine0, with the left hand below it) has one too but is left as solved,
  // since its twist would move the left hand.
  std::mt19937 rng(31);
  int checked = 0;
  for (int which = 0; which < 2; ++which)
  {
    for (int trial = 0; trial < 40; ++trial)
    {
      Rig rig = TwoArmRig(rng);
      Rig posed = rig;
      RandomizePose(posed, { 4, 5, 7, 8 }, rng);
      std::vector<IKGoal> goals = { IKGoal{ 6, 4, PositionOf(posed, 6) },
        IKGoal{ 9, 1, PositionOf(posed, 9) } };
      IKSettings settings;
      settings.Tolerance = 1e-6;
      settings.MaxIterations = 300;
      Rig plain = rig;
      auto solve = [&](Rig& r, const std::vector<IKGoal>& g, IKResult& result)
      {
        if (which == 0)
        {
          CCDSolver s;
          s.Skeleton = r.View();
          s.Goals = g;
          s.Settings = settings;
          ASSERT_TRUE(s.Run());
          result = s.Result;
        }
        else
        {
          FABRIKSolver s;
          s.Skeleton = r.View();
          s.Goals = g;
          s.Settings = settings;
          ASSERT_TRUE(s.Run());
          result = s.Result;
        }
      };
      IKResult plainResult, result;
      solve(plain, goals, plainResult);
      for (IKGoal& g : goals)
      {
        g.UsePole = true;
        g.Pole = RandomUnit(rng) * 5.0;
      }
      solve(rig, goals, result);
      ASSERT_TRUE(AllFinite(rig.Pose));
      EXPECT_NEAR(result.Distance, plainResult.Distance, 1e-9);
      for (int j = 0; j < static_cast<int>(rig.Pose.size()); ++j)
      {
        if (j != 4)
        {
          EXPECT_EQ(rig.Pose[j], plain.Pose[j]) << (which ? "FABRIK" : "CCD") << " joint " << j;
        }
      }
      if (!result.Reached)
      {
        continue;
      }
      Vec3 bend, polePerp;
      BendAndPole(rig, 4, 6, goals[0].Pole, bend, polePerp);
      if (glm::length(bend) < 1e-3 || glm::length(polePerp) < 1e-3)
      {
        continue;
      }
      EXPECT_GT(glm::dot(bend, polePerp), 0.0);
      EXPECT_LE(glm::length(glm::cross(glm::normalize(bend), glm::normalize(polePerp))), 1e-7);
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}
