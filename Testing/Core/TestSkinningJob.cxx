// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Linear blend skinning against the independent reference and the sample arm's weights table.
#include "Skeleton.h"
#include "SkinningJob.h"

#include "../Common/ArmatureTestReference.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace armature;

namespace
{

Skeleton FromForest(const armature_test::Forest& f)
{
  Skeleton s;
  s.Names = f.Names;
  s.Parents = f.Parents;
  for (std::size_t j = 0; j < f.Parents.size(); ++j)
  {
    s.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
    s.PoseLocal.push_back(FromRowMajor(f.PoseLocal[j].data()));
  }
  EXPECT_EQ(s.Finalize(), "");
  return s;
}

template <class Real, class JointT>
void CheckRandom(unsigned seed, double tolerance)
{
  std::mt19937 rng(seed);
  const armature_test::Forest f = armature_test::RandomForest(rng, 40, 3);
  const Skeleton s = FromForest(f);
  const auto skinning = armature_test::SkinningMatrices(f);
  const int nv = 3000;
  const int perSet = 4;
  std::vector<Real> points(3 * nv), out(3 * nv);
  std::vector<JointT> joints[2];
  std::vector<float> weights0(perSet * nv);
  std::vector<double> weights1(perSet * nv);
  joints[0].resize(perSet * nv);
  joints[1].resize(perSet * nv);
  std::uniform_real_distribution<double> u(-3, 3);
  std::uniform_real_distribution<double> w(0, 1);
  std::uniform_int_distribution<int> j(0, 39);
  for (int v = 0; v < nv; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      points[3 * v + c] = static_cast<Real>(u(rng));
    }
    for (int k = 0; k < perSet; ++k)
    {
      joints[0][perSet * v + k] = static_cast<JointT>(j(rng));
      joints[1][perSet * v + k] = static_cast<JointT>(j(rng));
      weights0[perSet * v + k] = static_cast<float>(w(rng));
      weights1[perSet * v + k] = (k == 3 && v % 5 == 0) ? 0.0 : w(rng); // some zero weights
    }
  }
  const InfluenceSet sets[2] = { MakeInfluenceSet(joints[0], weights0, perSet),
    MakeInfluenceSet(joints[1], weights1, perSet) };

  SkinningJob job;
  job.NumberOfVertices = nv;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(sets, 2);
  job.Points = MakeVertexStream(points, out, 3);
  ASSERT_EQ(job.Validate(), "");
  const InfluenceReport report = CheckInfluences(job.Influences, nv, 40);
  ASSERT_EQ(report.Error, "");
  EXPECT_EQ(job.Run(0, nv / 3) + job.Run(nv / 3, nv), 0u);

  double maxRel = 0;
  for (int v = 0; v < nv; ++v)
  {
    int jj[8];
    double ww[8];
    double p[3];
    for (int k = 0; k < perSet; ++k)
    {
      jj[k] = joints[0][perSet * v + k];
      ww[k] = weights0[perSet * v + k];
      jj[4 + k] = joints[1][perSet * v + k];
      ww[4 + k] = weights1[perSet * v + k];
    }
    for (int c = 0; c < 3; ++c)
    {
      p[c] = static_cast<double>(points[3 * v + c]);
    }
    const auto ref = armature_test::SkinPoint(skinning, p, jj, ww, 8);
    const double norm = std::sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
    double err = 0;
    for (int c = 0; c < 3; ++c)
    {
      err = std::max(err, std::abs(static_cast<double>(out[3 * v + c]) - ref[c]));
    }
    maxRel = std::max(maxRel, err / std::max(norm, 1.0));
  }
  EXPECT_LT(maxRel, tolerance);
}

} // namespace

TEST(Skinning, RandomForestDoubleEightInfluences)
{
  CheckRandom<double, std::uint16_t>(1, 1e-12);
  CheckRandom<double, std::int32_t>(2, 1e-12);
  CheckRandom<double, std::uint8_t>(3, 1e-12);
}

TEST(Skinning, RandomForestFloatEightInfluences)
{
  CheckRandom<float, std::uint16_t>(4, 2e-7);
  CheckRandom<float, std::uint8_t>(5, 2e-7);
}

TEST(Skinning, SampleArmWeightsTable)
{
  // Upper arm and forearm (elbow at x = 4), elbow bent 90 degrees. Vertices near the elbow
  // blend the two bones with the sample arm's weights 0.7/0.3, 0.5/0.5, 0.3/0.7.
  Skeleton s;
  s.Names = { "upper_arm", "forearm", "hand" };
  s.Parents = { -1, 0, 1 };
  s.RestLocal = {
    Mat4(1.0), glm::translate(Mat4(1.0), Vec3(4, 0, 0)), glm::translate(Mat4(1.0), Vec3(3, 0, 0))
  };
  ASSERT_EQ(s.Finalize(), "");
  s.PoseLocal[1] = s.RestLocal[1] * glm::rotate(Mat4(1.0), glm::radians(90.0), Vec3(0, 0, 1));
  ASSERT_EQ(s.UpdatePose(), "");

  const double points[9] = { 3.5, 1, 0, 4, 1, 0, 4.5, 1, 0 };
  const double weights[12] = { 0.7, 0.3, 0, 0, 0.5, 0.5, 0, 0, 0.3, 0.7, 0, 0 };
  const std::uint8_t joints[12] = { 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0 };
  double out[9];
  InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  SkinningJob job;
  job.NumberOfVertices = 3;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(points, out, 3);
  ASSERT_EQ(job.Validate(), "");
  job.Run(0, 3);
  for (int v = 0; v < 3; ++v)
  {
    // Upper arm leaves the vertex in place; the forearm rotates it 90 degrees about (4,0):
    // (x, y) -> (4 - y, x - 4).
    const double x = points[3 * v], y = points[3 * v + 1];
    const double wu = weights[4 * v], wf = weights[4 * v + 1];
    EXPECT_NEAR(out[3 * v], wu * x + wf * (4 - y), 1e-14);
    EXPECT_NEAR(out[3 * v + 1], wu * y + wf * (x - 4), 1e-14);
  }
  // 0.5/0.5 at the elbow (4,1): halfway between (4,1) and (3,0).
  EXPECT_NEAR(out[3], 3.5, 1e-14);
  EXPECT_NEAR(out[4], 0.5, 1e-14);
}

TEST(Skinning, NormalsInverseTransposeAndTangents)
{
  // One joint with a non-uniform scale: normals need the inverse transpose.
  Skeleton s;
  s.Names = { "root" };
  s.Parents = { -1 };
  s.RestLocal = { Mat4(1.0) };
  ASSERT_EQ(s.Finalize(), "");
  s.PoseLocal[0] =
    glm::rotate(Mat4(1.0), 0.3, Vec3(0, 0, 1)) * glm::scale(Mat4(1.0), Vec3(3, 1, 1));
  ASSERT_EQ(s.UpdatePose(), "");

  const double p[3] = { 1, 1, 0 };
  double po[3];
  const double n[3] = { 1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0 };
  double no[3];
  const double t[4] = { 1 / std::sqrt(2.0), -1 / std::sqrt(2.0), 0, -1 };
  double to[4];
  const std::uint16_t joints[4] = { 0, 0, 0, 0 };
  const float weights[4] = { 2, 0, 0, 0 }; // normalised to 1
  InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  SkinningJob job;
  job.NumberOfVertices = 1;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(p, po, 3);
  job.Normals = MakeVertexStream(n, no, 3);
  job.Tangents = MakeVertexStream(t, to, 4);
  ASSERT_EQ(job.Validate(), "");
  job.Run(0, 1);

  const glm::dmat3 l(s.PoseLocal[0]);
  const glm::dvec3 en =
    glm::normalize(glm::transpose(glm::inverse(l)) * glm::dvec3(n[0], n[1], n[2]));
  const glm::dvec3 et = glm::normalize(l * glm::dvec3(t[0], t[1], t[2]));
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(no[c], en[c], 1e-14);
    EXPECT_NEAR(to[c], et[c], 1e-14);
  }
  EXPECT_EQ(to[3], -1.0);
  // The skinned tangent stays perpendicular to the skinned normal.
  EXPECT_NEAR(no[0] * to[0] + no[1] * to[1] + no[2] * to[2], 0.0, 1e-14);
  const glm::dvec4 ep = s.PoseLocal[0] * glm::dvec4(1, 1, 0, 1);
  EXPECT_NEAR(po[0], ep.x, 1e-14);
  EXPECT_NEAR(po[1], ep.y, 1e-14);
}

TEST(Skinning, MirroredJointKeepsNormalsOutward)
{
  Skeleton s;
  s.Names = { "root" };
  s.Parents = { -1 };
  s.RestLocal = { Mat4(1.0) };
  ASSERT_EQ(s.Finalize(), "");
  s.PoseLocal[0] = glm::scale(Mat4(1.0), Vec3(-1, 1, 1));
  ASSERT_EQ(s.UpdatePose(), "");
  const float p[3] = { 1, 0, 0 }, n[3] = { 1, 0, 0 };
  float po[3], no[3];
  const std::uint8_t joints[1] = { 0 };
  const float weights[1] = { 1 };
  InfluenceSet set = MakeInfluenceSet(joints, weights, 1);
  SkinningJob job;
  job.NumberOfVertices = 1;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(p, po, 3);
  job.Normals = MakeVertexStream(n, no, 3);
  job.Run(0, 1);
  EXPECT_EQ(po[0], -1.0f);
  EXPECT_EQ(no[0], -1.0f); // the mirrored point's outward normal
}

TEST(Skinning, ZeroWeightsKeepRestAndAreCounted)
{
  Skeleton s;
  s.Names = { "root" };
  s.Parents = { -1 };
  s.RestLocal = { Mat4(1.0) };
  ASSERT_EQ(s.Finalize(), "");
  s.PoseLocal[0] = glm::translate(Mat4(1.0), Vec3(5, 0, 0));
  ASSERT_EQ(s.UpdatePose(), "");
  const double p[6] = { 1, 2, 3, 1, 2, 3 };
  double po[6];
  // Vertex 0 all zero (with an out-of-range index that must never be read), vertex 1 weighted.
  const std::int32_t joints[4] = { 99, -4, 0, 0 };
  const double weights[4] = { 0, 0, 0.25, 0 };
  InfluenceSet set = MakeInfluenceSet(joints, weights, 2);
  const InfluenceReport report = CheckInfluences(Span<const InfluenceSet>(&set, 1), 2, 1);
  EXPECT_EQ(report.Error, "");
  EXPECT_EQ(report.ZeroWeightVertices, 1u);
  EXPECT_EQ(report.NonUnitWeightVertices, 1u);
  SkinningJob job;
  job.NumberOfVertices = 2;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(p, po, 3);
  EXPECT_EQ(job.Run(0, 2), 1u);
  EXPECT_EQ(po[0], 1.0);
  EXPECT_EQ(po[3], 6.0); // weight 0.25 normalised to 1
  // Without normalisation the blend is 0.25 * T(5): (0.25*(1+5), 0.5, 0.75).
  job.NormalizeWeights = false;
  job.Run(0, 2);
  EXPECT_DOUBLE_EQ(po[3], 1.5);
  EXPECT_DOUBLE_EQ(po[4], 0.5);
}

TEST(Skinning, CheckInfluencesErrors)
{
  const std::uint16_t joints[4] = { 0, 7, 0, 0 };
  const float weights[4] = { 0.5f, 0.5f, 0, 0 };
  InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  InfluenceReport r = CheckInfluences(Span<const InfluenceSet>(&set, 1), 1, 3);
  EXPECT_NE(r.Error.find("vertex 0 references joint index 7"), std::string::npos) << r.Error;

  const float negative[4] = { 1.5f, -0.5f, 0, 0 };
  const std::uint16_t ok[4] = { 0, 1, 0, 0 };
  set = MakeInfluenceSet(ok, negative, 4);
  r = CheckInfluences(Span<const InfluenceSet>(&set, 1), 1, 3);
  EXPECT_NE(r.Error.find("weight -0.5"), std::string::npos) << r.Error;

  const float nan[4] = { std::nanf(""), 0, 0, 0 };
  set = MakeInfluenceSet(ok, nan, 4);
  r = CheckInfluences(Span<const InfluenceSet>(&set, 1), 1, 3);
  EXPECT_NE(r.Error.find("finite"), std::string::npos) << r.Error;

  const std::int8_t negativeIndex[1] = { -1 };
  const double one[1] = { 1 };
  set = MakeInfluenceSet(negativeIndex, one, 1);
  r = CheckInfluences(Span<const InfluenceSet>(&set, 1), 1, 3);
  EXPECT_NE(r.Error.find("joint index -1"), std::string::npos) << r.Error;
}

TEST(Skinning, ValidateRejectsMalformedJobs)
{
  SkinningJob job;
  EXPECT_NE(job.Validate(), "");
  double p[3] = { 0, 0, 0 }, o[3];
  job.Points = MakeVertexStream(p, o, 3);
  job.Points.Type = ScalarType::Int32;
  std::vector<Affine34<double>> palette(1);
  job.Palette = palette;
  EXPECT_NE(job.Validate().find("float or double"), std::string::npos);
  job.Points = MakeVertexStream(p, o, 3);
  EXPECT_EQ(job.Validate(), "");
}
