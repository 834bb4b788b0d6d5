// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// MorphJob against a naive reference (one vertex, one target at a time, in long double),
// its zero-weight skipping, ranges, in-place use before skinning, and its validation.
#include "MorphJob.h"
#include "SkinningJob.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace armature;

namespace
{

template <class T>
struct Morph
{
  std::size_t V = 0;
  std::vector<T> Points, Normals, Tangents; // tangents: 4 components
  std::vector<std::vector<T>> DP, DN, DT;   // per target, empty: no delta
  std::vector<double> Weights;
  std::vector<MorphTarget> Targets;

  Morph(std::size_t v, std::size_t targets, unsigned seed)
    : V(v)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    auto fill = [&](std::size_t n)
    {
      std::vector<T> a(n);
      for (T& x : a)
      {
        x = static_cast<T>(u(rng));
      }
      return a;
    };
    Points = fill(3 * v);
    Normals = fill(3 * v);
    Tangents = fill(4 * v);
    for (std::size_t k = 0; k < targets; ++k)
    {
      DP.push_back(fill(3 * v));
      DN.push_back(k % 3 == 1 ? std::vector<T>() : fill(3 * v)); // some targets: no normals
      DT.push_back(k % 2 == 1 ? std::vector<T>() : fill(3 * v));
      // Every third weight is zero; the others any sign and size.
      Weights.push_back(k % 3 == 2 ? 0.0 : 2 * u(rng));
    }
    Targets.resize(targets);
    for (std::size_t k = 0; k < targets; ++k)
    {
      auto bytes = [](const std::vector<T>& a)
      { return a.empty() ? ConstBytes() : AsBytes(Span<const T>(a.data(), a.size())); };
      Targets[k] = { bytes(DP[k]), bytes(DN[k]), bytes(DT[k]) };
    }
  }

  MorphJob Job(std::vector<T>& p, std::vector<T>& n, std::vector<T>& t) const
  {
    MorphJob job;
    job.NumberOfVertices = V;
    job.Type = ScalarTypeOf<T>();
    job.Targets = Targets;
    job.Weights = Weights;
    job.Points = MakeVertexStream(Points.data(), p.data(), V, 3);
    job.Normals = MakeVertexStream(Normals.data(), n.data(), V, 3);
    job.Tangents = MakeVertexStream(Tangents.data(), t.data(), V, 4);
    return job;
  }

  // The reference: each output value on its own, glTF's formula read literally.
  T Expected(const std::vector<T>& base,
    const std::vector<std::vector<T>>& deltas,
    int stride,
    std::size_t v,
    int c) const
  {
    if (c == 3)
    {
      return base[stride * v + 3];
    }
    long double x = base[stride * v + c];
    for (std::size_t k = 0; k < deltas.size(); ++k)
    {
      if (!deltas[k].empty())
      {
        x += static_cast<long double>(Weights[k]) * deltas[k][3 * v + c];
      }
    }
    return static_cast<T>(x);
  }

  void Check(const std::vector<T>& p, const std::vector<T>& n, const std::vector<T>& t) const
  {
    const double tol = std::is_same<T, float>::value ? 1e-6 : 1e-14;
    for (std::size_t v = 0; v < V; ++v)
    {
      for (int c = 0; c < 4; ++c)
      {
        if (c < 3)
        {
          ASSERT_NEAR(p[3 * v + c], Expected(Points, DP, 3, v, c), tol) << v;
          ASSERT_NEAR(n[3 * v + c], Expected(Normals, DN, 3, v, c), tol) << v;
        }
        ASSERT_NEAR(t[4 * v + c], Expected(Tangents, DT, 4, v, c), tol) << v;
      }
    }
  }
};

template <class T>
void CheckAgainstReference()
{
  // 20 targets (more than glTF viewers' usual 8), 1000 vertices (several blocks, a partial one).
  const Morph<T> m(1000, 20, 7);
  std::vector<T> p(3 * m.V), n(3 * m.V), t(4 * m.V);
  const MorphJob job = m.Job(p, n, t);
  ASSERT_EQ(job.Validate(), "");
  ASSERT_TRUE(job.Run());
  m.Check(p, n, t);
}

} // namespace

TEST(MorphJob, FloatMatchesReference)
{
  CheckAgainstReference<float>();
}

TEST(MorphJob, DoubleMatchesReference)
{
  CheckAgainstReference<double>();
}

TEST(MorphJob, ZeroWeightTargetsAreNeverRead)
{
  Morph<float> m(300, 5, 3);
  // Target 2 has weight 0: NaN deltas there must not reach the output.
  ASSERT_EQ(m.Weights[2], 0.0);
  for (auto* d : { &m.DP[2], &m.DN[2], &m.DT[2] })
  {
    d->assign(3 * m.V, std::numeric_limits<float>::quiet_NaN());
  }
  m.Targets[2] = { AsBytes(Span<const float>(m.DP[2].data(), m.DP[2].size())),
    AsBytes(Span<const float>(m.DN[2].data(), m.DN[2].size())),
    AsBytes(Span<const float>(m.DT[2].data(), m.DT[2].size())) };
  std::vector<float> p(3 * m.V), n(3 * m.V), t(4 * m.V);
  ASSERT_TRUE(m.Job(p, n, t).Run());
  for (float x : p)
  {
    ASSERT_TRUE(std::isfinite(x));
  }
  m.DP[2].clear(); // the reference skips the target as absent
  m.DN[2].clear();
  m.DT[2].clear();
  m.Check(p, n, t);
}

TEST(MorphJob, AllWeightsZeroCopiesTheBase)
{
  Morph<double> m(50, 4, 5);
  std::fill(m.Weights.begin(), m.Weights.end(), 0.0);
  std::vector<double> p(3 * m.V), n(3 * m.V), t(4 * m.V);
  ASSERT_TRUE(m.Job(p, n, t).Run());
  EXPECT_EQ(p, m.Points);
  EXPECT_EQ(n, m.Normals);
  EXPECT_EQ(t, m.Tangents);
}

TEST(MorphJob, RangesInPlaceMatchTheWholeRun)
{
  const Morph<float> m(777, 9, 11);
  std::vector<float> p(3 * m.V), n(3 * m.V), t(4 * m.V);
  ASSERT_TRUE(m.Job(p, n, t).Run());

  // In place (In == Out), in ranges of odd sizes, including one past the end.
  std::vector<float> ip = m.Points, in = m.Normals, it = m.Tangents;
  MorphJob job = m.Job(ip, in, it);
  job.Points = MakeVertexStream(ip.data(), ip.data(), m.V, 3);
  job.Normals = MakeVertexStream(in.data(), in.data(), m.V, 3);
  job.Tangents = MakeVertexStream(it.data(), it.data(), m.V, 4);
  ASSERT_EQ(job.Validate(), "");
  for (std::size_t b = 0; b < m.V; b += 101)
  {
    job.Run(b, b + 101);
  }
  job.Run(m.V, m.V + 5); // clamped: nothing
  EXPECT_EQ(ip, p);
  EXPECT_EQ(in, n);
  EXPECT_EQ(it, t);
}

TEST(MorphJob, MorphThenSkinInOneBuffer)
{
  // glTF's order: morph, then skin. Fused on one chunk through the skinning input buffer, it
  // equals skinning the morphed mesh.
  const Morph<double> m(400, 6, 13);
  std::vector<double> buffer(3 * m.V), unusedN(3 * m.V), unusedT(4 * m.V);
  MorphJob morph = m.Job(buffer, unusedN, unusedT);
  morph.Normals = VertexStream();
  morph.Tangents = VertexStream();
  ASSERT_EQ(morph.Validate(), "");

  const std::vector<Affine34<double>> palette = { ToAffine34<double>(Mat4(1.0)),
    ToAffine34<double>(glm::translate(Mat4(1.0), Vec3(1, 2, 3))) };
  std::vector<unsigned short> joints(4 * m.V, 0);
  std::vector<float> weights(4 * m.V, 0.f);
  for (std::size_t v = 0; v < m.V; ++v)
  {
    joints[4 * v + 1] = 1;
    weights[4 * v] = 0.25f;
    weights[4 * v + 1] = 0.75f;
  }
  const std::vector<InfluenceSet> sets = { MakeInfluenceSet(joints, weights, 4) };
  SkinningJob skin;
  skin.NumberOfVertices = m.V;
  skin.Palette = palette;
  skin.Influences = sets;
  skin.Points = MakeVertexStream(buffer.data(), buffer.data(), m.V, 3);
  ASSERT_EQ(skin.Validate(), "");
  for (std::size_t b = 0; b < m.V; b += 128)
  {
    morph.Run(b, b + 128);
    skin.Run(b, b + 128);
  }
  for (std::size_t v = 0; v < m.V; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double moved = m.Expected(m.Points, m.DP, 3, v, c) + 0.75 * (c + 1);
      ASSERT_NEAR(buffer[3 * v + c], moved, 1e-12) << v;
    }
  }
}

TEST(MorphJob, ValidateNamesWhatIsWrong)
{
  Morph<float> m(10, 3, 1);
  std::vector<float> p(3 * m.V), n(3 * m.V), t(4 * m.V);
  {
    MorphJob job = m.Job(p, n, t);
    EXPECT_EQ(job.Validate(), "");
    std::vector<double> two = { 1, 2 };
    job.Weights = two;
    EXPECT_NE(job.Validate().find("Weights has 2 entries for 3 Targets"), std::string::npos);
  }
  {
    MorphJob job = m.Job(p, n, t);
    std::vector<MorphTarget> targets = m.Targets;
    targets[1].Positions = AsBytes(Span<const float>(m.DP[1].data(), 3 * m.V - 1));
    job.Targets = targets;
    EXPECT_NE(job.Validate().find("Targets[1].Positions"), std::string::npos) << job.Validate();
    EXPECT_FALSE(job.Run());
  }
  {
    MorphJob job = m.Job(p, n, t);
    std::vector<double> w = m.Weights;
    w[0] = std::numeric_limits<double>::infinity();
    job.Weights = w;
    EXPECT_NE(job.Validate().find("Weights[0] is NaN or infinite"), std::string::npos);
  }
  {
    MorphJob job = m.Job(p, n, t);
    job.Type = ScalarType::Float64;
    EXPECT_NE(job.Validate().find("Points must be of the job's Type"), std::string::npos)
      << job.Validate();
    job.Type = ScalarType::Int32;
    EXPECT_NE(job.Validate().find("Float32 or Float64"), std::string::npos);
  }
  {
    MorphJob job = m.Job(p, n, t);
    job.NumberOfVertices = m.V + 1;
    EXPECT_NE(job.Validate().find("Points"), std::string::npos) << job.Validate();
    const std::vector<float> before = p;
    EXPECT_FALSE(job.Run());
    EXPECT_EQ(p, before); // nothing written
  }
}
