// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureMath.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace armature;

TEST(Math, RowMajorRoundTripAndLayout)
{
  // Row-major: m[4*row+col]; translation in the last column.
  const double m[16] = { 1, 2, 3, 10, 4, 5, 6, 20, 7, 8, 9, 30, 0, 0, 0, 1 };
  const Mat4 a = FromRowMajor(m);
  EXPECT_EQ(a[3][0], 10); // GLM: column 3, row 0
  EXPECT_EQ(a[0][1], 4);  // column 0, row 1
  double back[16];
  ToRowMajor(a, back);
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_EQ(back[i], m[i]);
  }
  const glm::dvec4 p = a * glm::dvec4(1, 0, 0, 1);
  EXPECT_EQ(p.x, 11);
  EXPECT_EQ(p.y, 24);
  EXPECT_EQ(p.z, 37);
}

TEST(Math, ComposeDecomposeTRS)
{
  const double q[4] = { 0.1, -0.5, 0.3, 0.8 };
  Quat r = glm::normalize(QuatFromXYZW(q));
  const Vec3 t(1, -2, 3), s(0.5, 2, 1.5);
  const Mat4 m = ComposeTRS(t, r, s);
  Vec3 t2, s2;
  Quat r2;
  ASSERT_TRUE(DecomposeTRS(m, t2, r2, s2));
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(t2[i], t[i], 1e-12);
    EXPECT_NEAR(s2[i], s[i], 1e-12);
  }
  EXPECT_NEAR(std::abs(glm::dot(r, r2)), 1.0, 1e-12);
  // A sheared matrix has no TRS.
  Mat4 shear(1.0);
  shear[1][0] = 0.5;
  EXPECT_FALSE(DecomposeTRS(shear, t2, r2, s2));
}

TEST(Math, CheckTransform)
{
  Mat4 m(1.0);
  EXPECT_EQ(CheckTransform(m), "");
  m[0][0] = std::nan("");
  EXPECT_NE(CheckTransform(m).find("NaN"), std::string::npos);
  m = Mat4(1.0);
  m[2][2] = 0;
  EXPECT_NE(CheckTransform(m).find("singular"), std::string::npos);
  m = Mat4(1.0);
  m[0][3] = 0.5;
  EXPECT_NE(CheckTransform(m).find("not affine"), std::string::npos);
}

TEST(Math, AffineInverse)
{
  const Mat4 m =
    ComposeTRS(Vec3(1, 2, 3), glm::angleAxis(0.7, glm::normalize(Vec3(1, 1, 0))), Vec3(2, 3, 4));
  const Mat4 i = AffineInverse(m) * m;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      EXPECT_NEAR(i[c][r], c == r ? 1.0 : 0.0, 1e-12);
    }
  }
}
