// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The sample arm's worked numbers: to-parent concatenation, top-down inverse bind,
// M_ia = M_(i-1)a M_ip M_il, and a random forest against the independent reference.
#include "LocalToWorldJob.h"
#include "Skeleton.h"

#include "../Common/ArmatureTestReference.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace armature;

namespace
{
Skeleton SampleArm()
{
  Skeleton s;
  s.Names = { "upper_arm", "forearm", "hand" };
  s.Parents = { -1, 0, 1 };
  s.RestLocal = {
    Mat4(1.0), glm::translate(Mat4(1.0), Vec3(4, 0, 0)), glm::translate(Mat4(1.0), Vec3(3, 0, 0))
  };
  return s;
}
} // namespace

TEST(FK, SeedToParentConcatenation)
{
  // v_h = (1, 0) in hand space is (8, 0) in upper-arm space: M_fp M_hp v_h.
  Skeleton s = SampleArm();
  ASSERT_EQ(s.Finalize(), "");
  const glm::dvec4 v = s.PoseWorld[2] * glm::dvec4(1, 0, 0, 1);
  EXPECT_DOUBLE_EQ(v.x, 8.0);
  EXPECT_DOUBLE_EQ(v.y, 0.0);
}

TEST(FK, SeedInverseBindTopDown)
{
  // M_id = M_(p)d M_ip: upper (0), forearm (4), hand (7); inverses translate back.
  Skeleton s = SampleArm();
  ASSERT_EQ(s.Finalize(), "");
  EXPECT_TRUE(s.InverseBindDerived);
  const double expected[3] = { 0, -4, -7 };
  for (int j = 0; j < 3; ++j)
  {
    EXPECT_DOUBLE_EQ(s.InverseBind[j][3][0], expected[j]);
    // At rest every skinning matrix is the identity.
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        EXPECT_NEAR(s.Skinning[j][c][r], c == r ? 1.0 : 0.0, 1e-15);
      }
    }
  }
  // A hand-space vertex (1,0) sits at character (8,0) in the bind pose; M_hd^-1 takes it back.
  const glm::dvec4 bone = s.InverseBind[2] * glm::dvec4(8, 0, 0, 1);
  EXPECT_DOUBLE_EQ(bone.x, 1.0);
}

TEST(FK, SeedAnimatedPose)
{
  // Bend the elbow 90 degrees and the wrist -90: M_ia = M_(i-1)a M_ip M_il.
  Skeleton s = SampleArm();
  ASSERT_EQ(s.Finalize(), "");
  const Mat4 elbow = glm::rotate(Mat4(1.0), glm::radians(90.0), Vec3(0, 0, 1));
  const Mat4 wrist = glm::rotate(Mat4(1.0), glm::radians(-90.0), Vec3(0, 0, 1));
  s.PoseLocal[1] = s.RestLocal[1] * elbow;
  s.PoseLocal[2] = s.RestLocal[2] * wrist;
  ASSERT_EQ(s.UpdatePose(), "");
  // Forearm origin stays at (4,0); the hand joint is 3 up the rotated forearm: (4,3).
  EXPECT_NEAR(s.PoseWorld[2][3][0], 4.0, 1e-15);
  EXPECT_NEAR(s.PoseWorld[2][3][1], 3.0, 1e-15);
  // The hand vertex (1,0) in hand space: the wrist undoes the elbow, so it points along +x.
  const glm::dvec4 v = s.PoseWorld[2] * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(v.x, 5.0, 1e-15);
  EXPECT_NEAR(v.y, 3.0, 1e-15);
  // Skinning matrix of the hand applied to the bind-pose vertex (8,0) gives the same point.
  const glm::dvec4 w = s.Skinning[2] * glm::dvec4(8, 0, 0, 1);
  EXPECT_NEAR(w.x, 5.0, 1e-14);
  EXPECT_NEAR(w.y, 3.0, 1e-14);
}

TEST(FK, RandomForestMatchesReference)
{
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial)
  {
    const armature_test::Forest f = armature_test::RandomForest(rng, 35, 1 + trial % 4);
    Skeleton s;
    s.Names = f.Names;
    s.Parents = f.Parents;
    for (std::size_t j = 0; j < f.Parents.size(); ++j)
    {
      s.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
      s.PoseLocal.push_back(FromRowMajor(f.PoseLocal[j].data()));
    }
    ASSERT_EQ(s.Finalize(), "");
    const auto world = armature_test::World(f.Parents, f.PoseLocal);
    const auto skin = armature_test::SkinningMatrices(f);
    for (std::size_t j = 0; j < world.size(); ++j)
    {
      double got[16], gotSkin[16];
      ToRowMajor(s.PoseWorld[j], got);
      ToRowMajor(s.Skinning[j], gotSkin);
      for (int i = 0; i < 16; ++i)
      {
        EXPECT_NEAR(got[i], world[j][i], 1e-9 * (1 + std::abs(world[j][i])));
        EXPECT_NEAR(gotSkin[i], skin[j][i], 1e-9 * (1 + std::abs(skin[j][i])));
      }
    }
  }
}

TEST(FK, JobValidation)
{
  std::vector<int> parents = { -1, 0 };
  std::vector<int> order = { 0 };
  std::vector<Mat4> local(2), world(2);
  LocalToWorldJob job{ parents, order, local, world };
  EXPECT_NE(job.Validate(), "");
  order = { 0, 1 };
  job.Order = order;
  EXPECT_EQ(job.Validate(), "");
  job.World = Span<Mat4>(local.data(), local.size());
  EXPECT_NE(job.Validate(), "") << "aliasing must be rejected";
}

TEST(FK, SkeletonErrors)
{
  Skeleton s = SampleArm();
  s.Names[2] = "forearm";
  EXPECT_NE(s.Finalize().find("duplicate joint name 'forearm'"), std::string::npos);

  s = SampleArm();
  s.Names[1] = "";
  EXPECT_NE(s.Finalize().find("empty name"), std::string::npos);

  s = SampleArm();
  s.Parents = { 2, 0, 1 };
  EXPECT_NE(s.Finalize().find("cycle"), std::string::npos);

  s = SampleArm();
  s.RestLocal[1][3][0] = std::nan("");
  EXPECT_NE(s.Finalize().find("RestLocal of joint 1 ('forearm')"), std::string::npos);

  s = SampleArm();
  s.RestLocal[1][1][1] = 0; // singular bind transform
  EXPECT_NE(s.Finalize().find("singular"), std::string::npos);

  s = SampleArm();
  s.InverseBind = { Mat4(1.0), Mat4(1.0), Mat4(0.0) };
  EXPECT_NE(s.Finalize().find("InverseBind of joint 2"), std::string::npos);

  Skeleton empty;
  EXPECT_NE(empty.Finalize().find("no joints"), std::string::npos);
}

TEST(FK, GivenInverseBindIsKept)
{
  Skeleton s = SampleArm();
  const Mat4 ib = glm::translate(Mat4(1.0), Vec3(0, 0, -1));
  s.InverseBind = { ib, ib, ib };
  ASSERT_EQ(s.Finalize(), "");
  EXPECT_FALSE(s.InverseBindDerived);
  EXPECT_EQ(s.InverseBind[2][3][2], -1.0);
  EXPECT_EQ(s.Skinning[2][3][0], 7.0);
}
