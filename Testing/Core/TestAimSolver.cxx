// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// AimSolver on random skeletons (non-uniform scales above and on the joint): the forward axis
// points at the target to 1e-9 rad, only the turned joints' rotations change, the pole puts
// the up axis in the joint-target-pole plane, chains spread the turn and still aim exactly,
// weights and limits hold, and bad input gets its reason.
#include "AimSolver.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace armature;

namespace
{

struct Rig
{
  std::vector<int> Parents, Order;
  std::vector<Mat4> Pose, Rest;
  IKSkeleton View()
  {
    IKSkeleton s;
    s.Parents = Parents;
    s.Order = Order;
    s.PoseLocal = Pose;
    s.RestLocal = Rest;
    return s;
  }
};

Quat RandomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

// A random forest: each joint's parent is an earlier joint (or none), with random T R S.
Rig RandomRig(std::mt19937& rng, int joints)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(0.6, 1.6);
  Rig r;
  for (int j = 0; j < joints; ++j)
  {
    r.Parents.push_back(j == 0 ? -1 : static_cast<int>(rng() % static_cast<unsigned>(j)));
    r.Order.push_back(j);
    const Vec3 t(u(rng), 1.0 + u(rng), u(rng));
    r.Pose.push_back(ComposeTRS(t, RandomRotation(rng), Vec3(scale(rng), scale(rng), scale(rng))));
    r.Rest.push_back(ComposeTRS(t, RandomRotation(rng), Vec3(1.0)));
  }
  return r;
}

Mat4 WorldOf(const Rig& r, int j)
{
  Mat4 w = r.Pose[static_cast<std::size_t>(j)];
  for (int p = r.Parents[static_cast<std::size_t>(j)]; p >= 0;
       p = r.Parents[static_cast<std::size_t>(p)])
  {
    w = r.Pose[static_cast<std::size_t>(p)] * w;
  }
  return w;
}

Vec3 Dir(const Mat4& m, const Vec3& v)
{
  return glm::dmat3(m) * v;
}

double Angle(const Vec3& a, const Vec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

int Depth(const Rig& r, int j)
{
  int d = 0;
  for (int p = r.Parents[static_cast<std::size_t>(j)]; p >= 0;
       p = r.Parents[static_cast<std::size_t>(p)])
  {
    ++d;
  }
  return d;
}

void ExpectOnlyRotationChanged(const Mat4& before, const Mat4& after)
{
  Vec3 t0, s0, t1, s1;
  Quat r0, r1;
  ASSERT_TRUE(DecomposeTRS(before, t0, r0, s0));
  ASSERT_TRUE(DecomposeTRS(after, t1, r1, s1));
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(t0[k], t1[k], 1e-12);
    EXPECT_NEAR(s0[k], s1[k], 1e-9 * s0[k]);
  }
}

} // namespace

TEST(Aim, RandomSkeletonsAimExactly)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int chains = 0;
  for (int round = 0; round < 400; ++round)
  {
    Rig rig = RandomRig(rng, 2 + static_cast<int>(rng() % 12));
    const Rig before = rig;
    AimSolver aim;
    aim.Skeleton = rig.View();
    aim.Joint = static_cast<int>(rng() % rig.Parents.size());
    aim.Forward = Vec3(u(rng), u(rng), u(rng));
    aim.Target = Vec3(5 * u(rng), 5 * u(rng), 5 * u(rng));
    aim.ChainLength =
      1 + static_cast<int>(rng() % static_cast<unsigned>(1 + Depth(rig, aim.Joint)));
    chains += aim.ChainLength > 1 ? 1 : 0;
    aim.UsePole = round % 2 == 0;
    aim.Up = Vec3(u(rng), u(rng), u(rng));
    aim.Pole = Vec3(5 * u(rng), 5 * u(rng), 5 * u(rng));
    ASSERT_EQ(aim.Validate(), "");
    ASSERT_TRUE(aim.Run());
    ASSERT_FALSE(aim.Result.Degenerate);

    const Mat4 w = WorldOf(rig, aim.Joint);
    const Vec3 origin(w[3]);
    const double angle = Angle(Dir(w, aim.Forward), aim.Target - origin);
    EXPECT_LE(angle, 1e-9) << "round " << round;
    EXPECT_NEAR(aim.Result.Angle, angle, 1e-12);
    if (aim.UsePole)
    {
      // The up axis in the plane of the joint, the target and the pole, on the pole's side.
      const Vec3 d = glm::normalize(aim.Target - origin);
      const Vec3 n = glm::normalize(glm::cross(d, aim.Pole - origin));
      const Vec3 up = glm::normalize(Dir(w, aim.Up));
      EXPECT_LE(std::abs(glm::dot(up, n)), 1e-9) << "round " << round;
      const Vec3 polePerp = (aim.Pole - origin) - glm::dot(aim.Pole - origin, d) * d;
      EXPECT_GT(glm::dot(up, polePerp), 0.0);
    }
    // Only the chain's rotations changed.
    std::vector<char> turned(rig.Parents.size(), 0);
    for (int k = 0, j = aim.Joint; k < aim.ChainLength;
         ++k, j = rig.Parents[static_cast<std::size_t>(j)])
    {
      turned[static_cast<std::size_t>(j)] = 1;
    }
    for (std::size_t j = 0; j < rig.Parents.size(); ++j)
    {
      if (turned[j])
      {
        ExpectOnlyRotationChanged(before.Pose[j], rig.Pose[j]);
      }
      else
      {
        EXPECT_EQ(before.Pose[j], rig.Pose[j]) << "joint " << j << " is not in the chain";
      }
    }
  }
  EXPECT_GT(chains, 100);
}

TEST(Aim, ChainSpreadsTheTurn)
{
  // A straight spine of 4 joints along +y, forward +z; a target to the side: every joint
  // turns (the spread), and the head finishes the aim exactly.
  Rig rig;
  for (int j = 0; j < 4; ++j)
  {
    rig.Parents.push_back(j - 1);
    rig.Order.push_back(j);
    rig.Pose.push_back(ComposeTRS(Vec3(0, j == 0 ? 0 : 1, 0), Quat(1, 0, 0, 0), Vec3(1)));
  }
  rig.Rest = rig.Pose;
  AimSolver aim;
  aim.Skeleton = rig.View();
  aim.Joint = 3;
  aim.Target = Vec3(10, 3, 0); // 90 degrees to the right of +z, level with the head
  aim.ChainLength = 4;
  ASSERT_TRUE(aim.Run());
  EXPECT_LE(aim.Result.Angle, 1e-9);
  for (int j = 0; j < 4; ++j)
  {
    Vec3 t, s;
    Quat r;
    ASSERT_TRUE(DecomposeTRS(rig.Pose[static_cast<std::size_t>(j)], t, r, s));
    const double turn = 2 * std::acos(std::min(1.0, std::abs(r.w)));
    EXPECT_GT(turn, 0.1) << "joint " << j << " takes part of the turn";
    EXPECT_LT(turn, 1.2) << "joint " << j << " does not take it all";
  }
}

TEST(Aim, WeightLimitsAndDegenerateTargets)
{
  std::mt19937 rng(3);
  Rig rig = RandomRig(rng, 5);
  const Rig before = rig;
  AimSolver aim;
  aim.Skeleton = rig.View();
  aim.Joint = 4;
  aim.Target = Vec3(3, -2, 4);
  aim.Weight = 0.0;
  ASSERT_TRUE(aim.Run());
  for (int k = 0; k < 4; ++k)
  {
    for (int c = 0; c < 4; ++c)
    {
      EXPECT_NEAR(rig.Pose[4][k][c], before.Pose[4][k][c], 1e-12);
    }
  }
  // Half weight: the error is between none and the unaimed one.
  const Mat4 w0 = WorldOf(before, 4);
  const double start = Angle(Dir(w0, aim.Forward), aim.Target - Vec3(w0[3]));
  aim.Weight = 0.5;
  ASSERT_TRUE(aim.Run());
  EXPECT_GT(aim.Result.Angle, 0.1 * start);
  EXPECT_LT(aim.Result.Angle, 0.9 * start);

  // A cone limit of 10 degrees on the joint: the result never leaves it.
  rig.Pose = before.Pose;
  std::vector<JointLimit> limits(5);
  limits[4].Kind = JointLimit::Cone;
  limits[4].Axis = Vec3(0, 0, 1);
  limits[4].ConeHalfAngle = 10.0 * M_PI / 180.0;
  limits[4].TwistMin = -0.1;
  limits[4].TwistMax = 0.1;
  aim.Limits = limits;
  aim.Weight = 1.0;
  for (int round = 0; round < 50; ++round)
  {
    rig.Pose = before.Pose;
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    aim.Target = Vec3(u(rng), u(rng), u(rng));
    ASSERT_TRUE(aim.Run());
    Vec3 t, s, tr, sr;
    Quat r, rest;
    ASSERT_TRUE(DecomposeTRS(rig.Pose[4], t, r, s));
    ASSERT_TRUE(DecomposeTRS(rig.Rest[4], tr, rest, sr));
    EXPECT_TRUE(IsWithinLimit(limits[4], glm::conjugate(rest) * r, 1e-9));
  }

  // A target at the joint's own origin: nothing to aim at, the pose unchanged.
  aim.Limits = {};
  rig.Pose = before.Pose;
  aim.Target = Vec3(WorldOf(rig, 4)[3]);
  ASSERT_TRUE(aim.Run());
  EXPECT_TRUE(aim.Result.Degenerate);
  EXPECT_EQ(rig.Pose, before.Pose);
}

TEST(Aim, ValidationErrors)
{
  std::mt19937 rng(5);
  Rig rig = RandomRig(rng, 3);
  rig.Parents = { -1, 0, 1 };
  AimSolver aim;
  aim.Skeleton = rig.View();
  aim.Joint = 2;
  aim.Target = Vec3(1, 2, 3);
  EXPECT_EQ(aim.Validate(), "");
  auto expect = [&](const char* part)
  {
    const std::string why = aim.Validate();
    EXPECT_NE(why.find(part), std::string::npos) << why;
    EXPECT_FALSE(aim.Run());
  };
  aim.Forward = Vec3(0.0);
  expect("forward axis must be a finite, non-zero vector");
  aim.Forward = Vec3(0, 0, 1);
  aim.UsePole = true;
  aim.Up = Vec3(0, 0, 2);
  expect("up axis is parallel to the forward axis");
  aim.UsePole = false;
  aim.Weight = 1.5;
  expect("weight must be in [0, 1]");
  aim.Weight = 1.0;
  aim.ChainLength = 4;
  expect("longer than the aimed joint's ancestry (3 joints)");
  aim.ChainLength = 1;
  aim.Joint = 7;
  expect("out of range");
  aim.Joint = 2;
  aim.Target.x = std::nan("");
  expect("target is not finite");
}
