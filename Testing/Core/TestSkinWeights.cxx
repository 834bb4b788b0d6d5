// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Automatic skin weights (nearest bone, bone heat) and the weight tools, on tubes whose
// answers are known: sums, signs, rigid far ends, mirror symmetry, monotonic and smooth
// blends, visibility, the closed form of the nearest-bone falloff, progress and abort.
#include "Skeleton.h"
#include "SkinWeights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace armature;

namespace
{

// A tube of radius `radius` along x in [x0, x0 + length] at (y, z) = (cy, 0): rings every
// `step`, `sides` points each; quads split so that the triangulation is mirror symmetric about
// the middle ring (the ring count is odd). Optionally closed by cap fans (a centre vertex each).
struct Tube
{
  std::vector<Vec3> Points;
  std::vector<std::int64_t> Triangles;
  int Rings = 0;
  int Sides = 0;

  Tube(double x0,
    double length,
    double radius,
    double cy,
    int rings,
    int sides,
    bool caps,
    std::int64_t offset = 0)
  {
    this->Rings = rings;
    this->Sides = sides;
    for (int r = 0; r < rings; ++r)
    {
      const double x = x0 + length * r / (rings - 1);
      for (int s = 0; s < sides; ++s)
      {
        const double a = 2 * M_PI * s / sides;
        this->Points.emplace_back(x, cy + radius * std::cos(a), radius * std::sin(a));
      }
    }
    auto id = [&](int r, int s) { return offset + r * sides + (s % sides); };
    const int mid = (rings - 1) / 2;
    for (int r = 0; r + 1 < rings; ++r)
    {
      for (int s = 0; s < sides; ++s)
      {
        const std::int64_t a = id(r, s), b = id(r, s + 1), c = id(r + 1, s + 1), d = id(r + 1, s);
        if (r < mid)
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, c, a, c, d });
        }
        else
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, d, b, c, d });
        }
      }
    }
    if (caps)
    {
      const std::int64_t c0 = offset + static_cast<std::int64_t>(this->Points.size());
      this->Points.emplace_back(x0, cy, 0);
      const std::int64_t c1 = c0 + 1;
      this->Points.emplace_back(x0 + length, cy, 0);
      for (int s = 0; s < sides; ++s)
      {
        this->Triangles.insert(this->Triangles.end(), { c0, id(0, s + 1), id(0, s) });
        this->Triangles.insert(
          this->Triangles.end(), { c1, id(rings - 1, s), id(rings - 1, s + 1) });
      }
    }
  }
  std::size_t Vertex(int r, int s) const { return static_cast<std::size_t>(r * this->Sides + s); }
};

double WeightOf(const VertexWeights& w, std::size_t v, int joint)
{
  double x = 0;
  for (int i = 0; i < w.Influences; ++i)
  {
    if (w.Joints[w.Influences * v + i] == joint)
    {
      x += w.Weights[w.Influences * v + i];
    }
  }
  return x;
}

void ExpectPartitionOfUnity(const VertexWeights& w, double tolerance = 1e-12)
{
  for (std::size_t v = 0; v < w.NumberOfVertices; ++v)
  {
    double sum = 0;
    for (int i = 0; i < w.Influences; ++i)
    {
      const double x = w.Weights[w.Influences * v + i];
      EXPECT_GE(x, 0.0) << "vertex " << v;
      if (i > 0)
      {
        EXPECT_LE(x, w.Weights[w.Influences * v + i - 1]) << "vertex " << v << " unsorted";
      }
      sum += x;
    }
    EXPECT_NEAR(sum, 1.0, tolerance) << "vertex " << v;
  }
}

// Largest weight difference of one joint across an edge of the triangles.
double MaxEdgeJump(const VertexWeights& w, const std::vector<std::int64_t>& tris, int joint)
{
  double worst = 0;
  for (std::size_t f = 0; f < tris.size(); f += 3)
  {
    for (int e = 0; e < 3; ++e)
    {
      const auto a = static_cast<std::size_t>(tris[f + e]);
      const auto b = static_cast<std::size_t>(tris[f + (e + 1) % 3]);
      worst = std::max(worst, std::abs(WeightOf(w, a, joint) - WeightOf(w, b, joint)));
    }
  }
  return worst;
}

const std::vector<Bone> TwoBones = { { 0, Vec3(0, 0, 0), Vec3(4, 0, 0) },
  { 1, Vec3(4, 0, 0), Vec3(8, 0, 0) } };

} // namespace

TEST(SkinWeights, BoneHeatOnATube)
{
  const Tube tube(0, 8, 0.5, 0, 33, 24, false); // rings every 0.25, ring 16 at x = 4
  SkinWeightsJob job;
  job.Points = tube.Points;
  job.Triangles = tube.Triangles;
  job.Bones = TwoBones;
  job.NumberOfJoints = 2;
  job.Method = SkinWeightMethod::BoneHeat;
  VertexWeights w;
  SkinWeightsReport report;
  ASSERT_EQ(job.Run(w, &report), "");
  EXPECT_EQ(w.Influences, 4);
  EXPECT_EQ(report.RejectedTriangles, 0u);
  EXPECT_EQ(report.VerticesWithoutVisibleBone, 0u);
  EXPECT_EQ(report.Solves, 2u);
  ExpectPartitionOfUnity(w);
  for (int r = 0; r < tube.Rings; ++r)
  {
    const double x = 0.25 * r;
    for (int s = 0; s < tube.Sides; ++s)
    {
      const std::size_t v = tube.Vertex(r, s);
      const std::size_t mirror = tube.Vertex(tube.Rings - 1 - r, s);
      // Mirror symmetry about x = 4 (the triangulation is symmetric): w_0(x) = w_1(8 - x).
      EXPECT_NEAR(WeightOf(w, v, 0), WeightOf(w, mirror, 1), 1e-8) << "ring " << r;
      // Rigid far from the joint.
      if (x <= 2.0)
      {
        EXPECT_GT(WeightOf(w, v, 0), 0.99) << "ring " << r;
      }
      if (r + 1 < tube.Rings)
      {
        // w_1 grows monotonically along the tube.
        EXPECT_LE(WeightOf(w, v, 1), WeightOf(w, tube.Vertex(r + 1, s), 1) + 1e-9) << "ring " << r;
      }
    }
  }
  EXPECT_NEAR(WeightOf(w, tube.Vertex(16, 0), 0), 0.5, 1e-8);
  // Smooth: the largest jump across an edge is a fraction of what the hard nearest-bone
  // assignment has (1 at the joint).
  EXPECT_LT(MaxEdgeJump(w, tube.Triangles, 1), 0.2);
  job.Method = SkinWeightMethod::NearestBone;
  job.Falloff = 1e-6; // practically a hard assignment
  VertexWeights hard;
  ASSERT_EQ(job.Run(hard), "");
  EXPECT_GT(MaxEdgeJump(hard, tube.Triangles, 1), 0.45);
}

TEST(SkinWeights, NearestBoneFalloffClosedForm)
{
  // p = (4 + s, r, 0): d_1 = r (bone 1 runs over x in [4, 8]), d_0 = sqrt(s^2 + r^2).
  std::vector<Vec3> points;
  const double r = 0.5;
  for (double s : { 0.0, 0.1, 0.3, 0.5, 0.8, 1.5 })
  {
    points.emplace_back(4 + s, r, 0);
    points.emplace_back(4 - s, 0, -r); // mirrored: the roles swap
  }
  for (double falloff : { 0.5, 1.0, 2.0 })
  {
    SkinWeightsJob job;
    job.Points = points;
    job.Bones = TwoBones;
    job.NumberOfJoints = 2;
    job.Method = SkinWeightMethod::NearestBone;
    job.Falloff = falloff;
    job.MaximumInfluences = 2;
    VertexWeights w;
    ASSERT_EQ(job.Run(w), "");
    ExpectPartitionOfUnity(w);
    int i = 0;
    for (double s : { 0.0, 0.1, 0.3, 0.5, 0.8, 1.5 })
    {
      const double d0 = std::sqrt(s * s + r * r);
      const double x = std::min(1.0, (d0 / r - 1) / falloff);
      const double far = (1 - x) * (1 - x);
      EXPECT_NEAR(WeightOf(w, 2 * i, 1), 1 / (1 + far), 1e-12) << "s " << s;
      EXPECT_NEAR(WeightOf(w, 2 * i, 0), far / (1 + far), 1e-12) << "s " << s;
      EXPECT_NEAR(WeightOf(w, 2 * i + 1, 0), 1 / (1 + far), 1e-12) << "s " << s;
      ++i;
    }
  }
}

TEST(SkinWeights, VisibilityKeepsHeatInsideItsOwnPart)
{
  // A thick tube (radius 1, bone A on its axis) and, above it, a thin one (radius 0.2, bone B
  // at y = 1.5). The thick tube's top vertices (y = 1) are nearer to B (0.5) than to A (1),
  // but the segment to B crosses the thin tube: with visibility, heat comes from A.
  Tube thick(0, 6, 1.0, 0, 25, 24, true);
  const Tube thin(0, 6, 0.2, 1.5, 25, 12, true, static_cast<std::int64_t>(thick.Points.size()));
  std::vector<Vec3> points = thick.Points;
  points.insert(points.end(), thin.Points.begin(), thin.Points.end());
  std::vector<std::int64_t> tris = thick.Triangles;
  tris.insert(tris.end(), thin.Triangles.begin(), thin.Triangles.end());
  const std::vector<Bone> bones = { { 0, Vec3(0, 0, 0), Vec3(6, 0, 0) },
    { 1, Vec3(0, 1.5, 0), Vec3(6, 1.5, 0) } };
  SkinWeightsJob job;
  job.Points = points;
  job.Triangles = tris;
  job.Bones = bones;
  job.NumberOfJoints = 2;
  VertexWeights seen, blind;
  ASSERT_EQ(job.Run(seen), "");
  job.Visibility = false;
  ASSERT_EQ(job.Run(blind), "");
  ExpectPartitionOfUnity(seen);
  ExpectPartitionOfUnity(blind);
  for (int r = 4; r <= 20; ++r) // away from the caps
  {
    const std::size_t top = thick.Vertex(r, 0); // angle 0: (x, 1, 0)
    EXPECT_GT(WeightOf(seen, top, 0), 0.9) << "ring " << r;
    EXPECT_LT(WeightOf(blind, top, 0), 0.5) << "ring " << r;
    // (x, -1, 0) sees only A; without visibility B's heat on the top diffuses round to it.
    const std::size_t bottom = thick.Vertex(r, 12);
    EXPECT_GT(WeightOf(seen, bottom, 0), 0.99);
    EXPECT_GT(WeightOf(seen, bottom, 0), WeightOf(blind, bottom, 0));
  }
}

TEST(SkinWeights, IsolatedVerticesRejectedTrianglesAndSkeletonBones)
{
  Tube tube(0, 8, 0.5, 0, 17, 12, false);
  std::vector<Vec3> points = tube.Points;
  std::vector<std::int64_t> tris = tube.Triangles;
  const auto lone = static_cast<std::int64_t>(points.size());
  points.emplace_back(7.5, 3, 0); // in no triangle: nearest bone is joint 1's
  // A fin: a third triangle on the edge (0, 1) of the first triangle, non-manifold.
  points.emplace_back(0, 0, 5);
  tris.insert(tris.end(), { 0, 1, lone + 1 });
  tris.insert(tris.end(), { 0, 1, lone + 1 }); // duplicate: rejected too
  tris.insert(tris.end(), { 2, 2, 3 });        // degenerate
  SkinWeightsJob job;
  job.Points = points;
  job.Triangles = tris;
  job.Bones = TwoBones;
  job.NumberOfJoints = 2;
  VertexWeights w;
  SkinWeightsReport report;
  ASSERT_EQ(job.Run(w, &report), "");
  EXPECT_GE(report.RejectedTriangles, 2u);
  ExpectPartitionOfUnity(w);
  EXPECT_EQ(WeightOf(w, static_cast<std::size_t>(lone), 1), 1.0);

  // Bones of a skeleton: the sample arm (0 -> 4 -> 7) plus a second child of the root.
  Skeleton s;
  s.Names = { "upper", "fore", "hand", "side" };
  s.Parents = { -1, 0, 1, 0 };
  auto t = [](double x, double y)
  {
    Mat4 m(1.0);
    m[3] = glm::dvec4(x, y, 0, 1);
    return m;
  };
  s.RestLocal = { t(0, 0), t(4, 0), t(3, 0), t(0, 2) };
  ASSERT_EQ(s.Finalize(), "");
  std::vector<Bone> bones;
  SkeletonBones(s, 0.5, bones);
  ASSERT_EQ(bones.size(), 5u);
  EXPECT_EQ(bones[0].Joint, 0);
  EXPECT_EQ(bones[0].Tail, Vec3(4, 0, 0));
  EXPECT_EQ(bones[1].Joint, 0);
  EXPECT_EQ(bones[1].Tail, Vec3(0, 2, 0));
  EXPECT_EQ(bones[2].Joint, 1);
  EXPECT_EQ(bones[2].Head, Vec3(4, 0, 0));
  EXPECT_EQ(bones[2].Tail, Vec3(7, 0, 0));
  EXPECT_EQ(bones[3].Joint, 2);
  EXPECT_EQ(bones[3].Head, Vec3(7, 0, 0));
  EXPECT_EQ(bones[3].Tail, Vec3(8.5, 0, 0)); // leaf: half its parent's length further on
  EXPECT_EQ(bones[4].Joint, 3);
  EXPECT_EQ(bones[4].Head, Vec3(0, 2, 0));
  EXPECT_EQ(bones[4].Tail, Vec3(0, 3, 0));
  SkeletonBones(s, 0.0, bones);
  EXPECT_EQ(bones[3].Tail, bones[3].Head); // point bones
  EXPECT_EQ(bones[4].Tail, bones[4].Head);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Vec3(9, 1, 0), Vec3(7, 0, 0), Vec3(8, 0, 0)), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(DistanceToSegment(Vec3(7.5, 1, 0), Vec3(7, 0, 0), Vec3(8, 0, 0)), 1.0);
  EXPECT_DOUBLE_EQ(DistanceToSegment(Vec3(1, 1, 1), Vec3(1, 1, 0), Vec3(1, 1, 0)), 1.0);
}

TEST(SkinWeights, ProgressAbortAndValidation)
{
  const Tube tube(0, 8, 0.5, 0, 33, 24, false);
  SkinWeightsJob job;
  job.Points = tube.Points;
  job.Triangles = tube.Triangles;
  job.Bones = TwoBones;
  job.NumberOfJoints = 2;
  std::vector<double> seen;
  job.Progress = [&seen](double p)
  {
    seen.push_back(p);
    return true;
  };
  VertexWeights w;
  ASSERT_EQ(job.Run(w), "");
  ASSERT_GE(seen.size(), 4u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  for (SkinWeightMethod m : { SkinWeightMethod::BoneHeat, SkinWeightMethod::NearestBone })
  {
    int calls = 0;
    job.Method = m;
    job.Progress = [&calls](double) { return ++calls < 2; };
    EXPECT_EQ(job.Run(w), "aborted");
    EXPECT_EQ(calls, 2);
  }
  job.Progress = nullptr;
  job.Method = SkinWeightMethod::BoneHeat;
  job.MaximumInfluences = 0;
  EXPECT_NE(job.Run(w).find("MaximumInfluences"), std::string::npos);
  job.MaximumInfluences = 4;
  std::vector<Bone> bad = TwoBones;
  bad[1].Joint = 2;
  job.Bones = bad;
  EXPECT_NE(job.Validate().find("bone 1 has joint 2"), std::string::npos);
  job.Bones = TwoBones;
  std::vector<std::int64_t> tris = tube.Triangles;
  tris[7] = 100000;
  job.Triangles = tris;
  EXPECT_NE(job.Validate().find("triangle 2 references point 100000"), std::string::npos);
  job.Triangles = tube.Triangles;
  job.Method = SkinWeightMethod::NearestBone;
  job.Falloff = 0;
  EXPECT_NE(job.Validate().find("Falloff"), std::string::npos);
}

TEST(SkinWeightTools, NormalizePruneLimit)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  VertexWeights w;
  w.Resize(200, 6);
  for (std::size_t i = 0; i < w.Weights.size(); ++i)
  {
    w.Weights[i] = u(rng) < 0.2 ? 0.0 : u(rng);
    w.Joints[i] = static_cast<int>(i % 13);
  }
  std::fill(w.Weights.begin() + 6 * 7, w.Weights.begin() + 6 * 8, 0.0); // vertex 7: none
  w.Weights[6 * 9] = -0.5;                                              // negative: ignored
  const VertexWeights original = w;

  VertexWeights n = w;
  EXPECT_EQ(NormalizeWeights(n), 1u);
  for (std::size_t v = 0; v < n.NumberOfVertices; ++v)
  {
    double sum = 0;
    for (int i = 0; i < 6; ++i)
    {
      sum += n.Weights[6 * v + i];
      EXPECT_GE(n.Weights[6 * v + i], 0.0);
    }
    EXPECT_NEAR(sum, v == 7 ? 0.0 : 1.0, 1e-12);
    // Each joint keeps its share of the (non-negative) original weights.
    double osum = 0;
    for (int i = 0; i < 6; ++i)
    {
      osum += std::max(0.0, original.Weights[6 * v + i]);
    }
    for (int i = 0; v != 7 && i < 6; ++i)
    {
      EXPECT_NEAR(WeightOf(n, v, original.Joints[6 * v + i]),
        std::max(0.0, original.Weights[6 * v + i]) / osum,
        1e-12);
    }
  }

  VertexWeights p = w;
  EXPECT_EQ(PruneWeights(p, 0.2), 1u);
  for (std::size_t v = 0; v < p.NumberOfVertices; ++v)
  {
    if (v == 7)
    {
      continue;
    }
    double sum = 0;
    int kept = 0;
    for (int i = 0; i < 6; ++i)
    {
      sum += p.Weights[6 * v + i];
      kept += p.Weights[6 * v + i] > 0 ? 1 : 0;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GE(kept, 1);
    // What was kept was at least 0.2 of the original sum (or the largest), so at least 0.2
    // after renormalising over a smaller sum.
    for (int i = 1; i < 6; ++i)
    {
      const double x = p.Weights[6 * v + i];
      EXPECT_TRUE(x == 0.0 || x >= 0.2 - 1e-12) << v;
    }
  }

  VertexWeights l = w;
  EXPECT_EQ(LimitInfluences(l, 2), 1u);
  ASSERT_EQ(l.Influences, 2);
  ASSERT_EQ(l.Weights.size(), 400u);
  for (std::size_t v = 0; v < l.NumberOfVertices; ++v)
  {
    if (v == 7)
    {
      continue;
    }
    std::vector<std::pair<double, int>> sorted;
    for (int i = 0; i < 6; ++i)
    {
      sorted.emplace_back(std::max(0.0, original.Weights[6 * v + i]), original.Joints[6 * v + i]);
    }
    std::stable_sort(
      sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.first > b.first; });
    const double top = sorted[0].first + sorted[1].first;
    EXPECT_NEAR(l.Weights[2 * v] + l.Weights[2 * v + 1], 1.0, 1e-12);
    EXPECT_EQ(l.Joints[2 * v], sorted[0].second);
    EXPECT_NEAR(l.Weights[2 * v], sorted[0].first / top, 1e-12);
    EXPECT_NEAR(l.Weights[2 * v + 1], sorted[1].first / top, 1e-12);
  }
}

TEST(SkinWeightTools, SmoothKeepsAPartitionOfUnityAndSmooths)
{
  const Tube tube(0, 8, 0.5, 0, 33, 24, false);
  // Start from a hard split at x = 4: joint 0 below, 1 above, and both on the middle ring.
  VertexWeights w;
  w.Resize(tube.Points.size(), 2);
  for (std::size_t v = 0; v < tube.Points.size(); ++v)
  {
    const double x = tube.Points[v].x;
    w.Joints[2 * v] = x < 4 ? 0 : 1;
    w.Weights[2 * v] = 1.0;
    if (x == 4)
    {
      w.Joints[2 * v + 1] = 0;
      w.Weights[2 * v] = w.Weights[2 * v + 1] = 0.5;
    }
  }
  EXPECT_NEAR(MaxEdgeJump(w, tube.Triangles, 1), 0.5, 1e-12);
  VertexWeights s = w;
  int calls = 0;
  ASSERT_EQ(
    SmoothWeights(s, tube.Triangles, 20, 0.5, 4, [&calls](double) { return ++calls > 0; }), "");
  EXPECT_EQ(calls, 20);
  EXPECT_EQ(s.Influences, 4);
  ExpectPartitionOfUnity(s);
  EXPECT_LT(MaxEdgeJump(s, tube.Triangles, 1), 0.25);
  // Far from the split little changes (the blend spreads by one ring per step).
  EXPECT_GT(WeightOf(s, tube.Vertex(0, 0), 0), 0.99);
  // Still monotonic along the tube.
  for (int r = 0; r + 1 < tube.Rings; ++r)
  {
    EXPECT_LE(WeightOf(s, tube.Vertex(r, 3), 1), WeightOf(s, tube.Vertex(r + 1, 3), 1) + 1e-12);
  }
  // Limited to one influence: one-hot again, still summing to one.
  VertexWeights one = w;
  ASSERT_EQ(SmoothWeights(one, tube.Triangles, 3, 1.0, 1), "");
  EXPECT_EQ(one.Influences, 1);
  ExpectPartitionOfUnity(one);
  // Abort and bad arguments.
  VertexWeights a = w;
  EXPECT_EQ(SmoothWeights(a, tube.Triangles, 5, 0.5, 4, [](double) { return false; }), "aborted");
  EXPECT_NE(SmoothWeights(a, tube.Triangles, 5, 1.5, 4), "");
  EXPECT_NE(SmoothWeights(a, tube.Triangles, 5, 0.5, 0), "");
}
