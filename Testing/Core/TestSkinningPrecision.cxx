// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// SkinningJob's precision rule (SkinningJob.h): the single-precision blend for float data is
// used where its error bound keeps every skinned point within 1e-6 of the bounding-box
// diagonal, and double elsewhere. On deep random forests (a 300-joint chain, 1000-joint random
// trees; random rigid rest and pose transforms; 4 and 8 influences with random weights), every
// kernel (Reference, AVX2, AVX512, forced through SkinningJob::Kernel; a kernel the CPU lacks
// is skipped) is checked against an independent double reference written here
// (ArmatureTestReference.h: world transforms by recursion, Gauss-Jordan inverses): points within
// 1e-6 of the diagonal, normals (cofactor, renormalised) and tangents (w kept) within a few float
// ulps times the blend's condition number. The rule must pick single precision on the AVX512 kernel
// for these forests, and double for a small mesh far from the origin and for huge translations,
// whose results still meet the contract.
#include "SkinningJob.h"

#include "../Common/ArmatureTestReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace armature;
using armature_test::M16;

namespace
{

/// A rigid transform: rotation by up to `angle` radians about a random axis, then a random
/// translation of up to `translation` per coordinate.
M16 RandomRigid(std::mt19937& rng, double angle, double translation)
{
  std::uniform_real_distribution<double> u(-1, 1);
  double ax = u(rng), ay = u(rng), az = u(rng);
  const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-12;
  const M16 r = armature_test::Rotation(angle * u(rng), ax / len, ay / len, az / len);
  return armature_test::Multiply(
    armature_test::Translation(translation * u(rng), translation * u(rng), translation * u(rng)),
    r);
}

struct Forest
{
  std::vector<int> Parents;
  std::vector<M16> RestLocal, PoseLocal;
};

/// A chain (each joint the child of the previous one) or a random tree (parents drawn among
/// the joints before), with bones of up to `bone` and pose rotations of up to pi.
Forest MakeForest(std::mt19937& rng, int joints, bool chain, double bone)
{
  Forest f;
  for (int j = 0; j < joints; ++j)
  {
    f.Parents.push_back(
      j == 0 ? -1 : (chain ? j - 1 : std::uniform_int_distribution<int>(0, j - 1)(rng)));
    const M16 rest = RandomRigid(rng, 0.3, bone);
    f.RestLocal.push_back(rest);
    f.PoseLocal.push_back(armature_test::Multiply(rest, RandomRigid(rng, 3.14159, 0.0)));
  }
  return f;
}

/// Vertices near the rest joints, their normals, and `influences` random joints and weights
/// each (about one weight in five zero; some vertices with no weight at all).
struct Mesh
{
  std::vector<float> Points, Normals, Tangents; // tangents: xyzw, w = +-1
  std::vector<std::uint16_t> Joints;
  std::vector<float> Weights;
  int Influences = 4;
  std::size_t Vertices = 0;
  std::array<double, 6> Bounds{};
  double Diagonal = 0;
};

Mesh MakeMesh(std::mt19937& rng,
  const std::vector<M16>& restWorld,
  std::size_t vertices,
  int influences,
  double spread,
  const double offset[3])
{
  Mesh m;
  m.Vertices = vertices;
  m.Influences = influences;
  const int joints = static_cast<int>(restWorld.size());
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<float> w(0.0f, 1.0f);
  std::uniform_int_distribution<int> pick(0, joints - 1);
  for (std::size_t v = 0; v < vertices; ++v)
  {
    const M16& at = restWorld[static_cast<std::size_t>(pick(rng))];
    for (int c = 0; c < 3; ++c)
    {
      m.Points.push_back(static_cast<float>(offset[c] + at[4 * c + 3] + spread * u(rng)));
    }
    double n[3] = { u(rng), u(rng), u(rng) };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-12;
    for (double x : n)
    {
      m.Normals.push_back(static_cast<float>(x / len));
    }
    // A tangent: the normal's components permuted (any direction will do), w = +-1.
    m.Tangents.push_back(m.Normals[3 * v + 1]);
    m.Tangents.push_back(m.Normals[3 * v + 2]);
    m.Tangents.push_back(m.Normals[3 * v]);
    m.Tangents.push_back(v % 2 ? 1.0f : -1.0f);
    const bool unweighted = v % 97 == 5;
    for (int k = 0; k < influences; ++k)
    {
      m.Joints.push_back(static_cast<std::uint16_t>(pick(rng)));
      m.Weights.push_back(unweighted || w(rng) < 0.2f ? 0.0f : w(rng));
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    m.Bounds[2 * c] = m.Bounds[2 * c + 1] = m.Points[c];
  }
  for (std::size_t v = 0; v < vertices; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double x = m.Points[3 * v + c];
      m.Bounds[2 * c] = std::min(m.Bounds[2 * c], x);
      m.Bounds[2 * c + 1] = std::max(m.Bounds[2 * c + 1], x);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    const double e = m.Bounds[2 * c + 1] - m.Bounds[2 * c];
    m.Diagonal += e * e;
  }
  m.Diagonal = std::sqrt(m.Diagonal);
  return m;
}

/// The reference: v = sum w_i S_i p / sum w_i and n = cof(L) n (det sign) renormalised, with L
/// the blend's linear part, in double; and the condition number |L| |L^-1| (Frobenius).
struct Expected
{
  std::vector<double> Points, Normals, Tangents, Condition; // tangents: xyz
};

Expected Reference(const std::vector<M16>& skinning, const Mesh& m)
{
  Expected e;
  const int k = m.Influences;
  for (std::size_t v = 0; v < m.Vertices; ++v)
  {
    double b[12] = {}, sum = 0;
    for (int i = 0; i < k; ++i)
    {
      const double w = m.Weights[v * k + i];
      const M16& s = skinning[m.Joints[v * k + i]];
      for (int x = 0; x < 12; ++x)
      {
        b[x] += w * s[x];
      }
      sum += w;
    }
    if (sum == 0)
    {
      for (int x = 0; x < 12; ++x)
      {
        b[x] = (x == 0 || x == 5 || x == 10) ? 1 : 0;
      }
      sum = 1;
    }
    for (double& x : b)
    {
      x /= sum;
    }
    const double p[3] = { m.Points[3 * v], m.Points[3 * v + 1], m.Points[3 * v + 2] };
    for (int r = 0; r < 3; ++r)
    {
      e.Points.push_back(
        b[4 * r] * p[0] + b[4 * r + 1] * p[1] + b[4 * r + 2] * p[2] + b[4 * r + 3]);
    }
    // Cofactor matrix C_rc = the (r, c) cofactor of L; n' = C n.
    auto l = [&](int r, int c) { return b[4 * ((r + 3) % 3) + (c + 3) % 3]; };
    double cof[3][3], det = 0;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        cof[r][c] = l(r + 1, c + 1) * l(r + 2, c + 2) - l(r + 1, c + 2) * l(r + 2, c + 1);
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      det += l(0, c) * cof[0][c];
    }
    const double n[3] = { m.Normals[3 * v], m.Normals[3 * v + 1], m.Normals[3 * v + 2] };
    double out[3], len = 0, lf = 0, cf = 0;
    for (int r = 0; r < 3; ++r)
    {
      out[r] = (det < 0 ? -1 : 1) * (cof[r][0] * n[0] + cof[r][1] * n[1] + cof[r][2] * n[2]);
      len += out[r] * out[r];
      for (int c = 0; c < 3; ++c)
      {
        lf += l(r, c) * l(r, c);
        cf += cof[r][c] * cof[r][c];
      }
    }
    len = std::sqrt(len);
    for (double x : out)
    {
      e.Normals.push_back(len > 0 ? x / len : x);
    }
    const float* t = &m.Tangents[4 * v];
    double tl = 0;
    for (int r = 0; r < 3; ++r)
    {
      out[r] = l(r, 0) * t[0] + l(r, 1) * t[1] + l(r, 2) * t[2];
      tl += out[r] * out[r];
    }
    tl = std::sqrt(tl);
    for (double x : out)
    {
      e.Tangents.push_back(tl > 0 ? x / tl : x);
    }
    // |L^-1|_F = |cof(L)|_F / |det L|.
    e.Condition.push_back(det != 0 ? std::sqrt(lf) * std::sqrt(cf) / std::abs(det) : 1e300);
  }
  return e;
}

struct Case
{
  std::vector<M16> Skinning;
  std::vector<Affine34<double>> Palette;
  Mesh Data;
};

Case MakeCase(std::uint32_t seed,
  int joints,
  bool chain,
  int influences,
  double offset = 0,
  double poseTranslation = 0)
{
  std::mt19937 rng(seed);
  const double bone = chain ? 0.01 : 0.05;
  Forest f = MakeForest(rng, joints, chain, bone);
  if (poseTranslation != 0)
  {
    f.PoseLocal[0] = armature_test::Multiply(
      armature_test::Translation(poseTranslation, -poseTranslation, 0.5 * poseTranslation),
      f.PoseLocal[0]);
  }
  const std::vector<M16> rest = armature_test::World(f.Parents, f.RestLocal);
  const std::vector<M16> pose = armature_test::World(f.Parents, f.PoseLocal);
  Case c;
  for (std::size_t j = 0; j < rest.size(); ++j)
  {
    // The mesh and its skeleton are moved by `offset`: S_j = T(offset) P_j R_j^-1 T(-offset).
    c.Skinning.push_back(armature_test::Multiply(armature_test::Translation(offset, offset, offset),
      armature_test::Multiply(armature_test::Multiply(pose[j], armature_test::Inverse(rest[j])),
        armature_test::Translation(-offset, -offset, -offset))));
    Affine34<double> a;
    std::copy(c.Skinning.back().begin(), c.Skinning.back().begin() + 12, a.m);
    c.Palette.push_back(a);
  }
  const double o[3] = { offset, offset, offset };
  c.Data = MakeMesh(rng, rest, 4001, influences, 0.05, o);
  return c;
}

struct Result
{
  std::vector<float> Points, Normals, Tangents;
  SkinningPrecision Precision = SkinningPrecision::Double;
  std::size_t ZeroWeight = 0;
  bool Shared = false; // PrepareInfluences prepared them
};

// share: the influences prepared once (PrepareInfluences), as a crowd's blocks share them.
Result Skin(const Case& c, SkinningKernel kernel, bool prepare, bool share = false)
{
  const Mesh& m = c.Data;
  std::vector<InfluenceSet> sets;
  for (int s = 0; s < m.Influences / 4; ++s)
  {
    InfluenceSet set;
    set.JointType = ScalarType::UInt16;
    set.WeightType = ScalarType::Float32;
    set.Components = 4;
    // Set s holds influences 4s..4s+3 of every vertex: de-interleave into its own arrays.
    thread_local std::vector<std::vector<std::uint16_t>> joints;
    thread_local std::vector<std::vector<float>> weights;
    joints.resize(2);
    weights.resize(2);
    joints[s].clear();
    weights[s].clear();
    for (std::size_t v = 0; v < m.Vertices; ++v)
    {
      for (int k = 0; k < 4; ++k)
      {
        joints[s].push_back(m.Joints[v * m.Influences + 4 * s + k]);
        weights[s].push_back(m.Weights[v * m.Influences + 4 * s + k]);
      }
    }
    sets.push_back(MakeInfluenceSet(joints[s], weights[s], 4));
  }
  Result r;
  r.Points.assign(m.Points.size(), 0.0f);
  r.Normals.assign(m.Normals.size(), 0.0f);
  r.Tangents.assign(m.Tangents.size(), 0.0f);
  SkinningJob job;
  job.NumberOfVertices = m.Vertices;
  job.Palette = c.Palette;
  job.Influences = sets;
  job.Points = MakeVertexStream(m.Points, r.Points, 3);
  job.Normals = MakeVertexStream(m.Normals, r.Normals, 3);
  job.Tangents = MakeVertexStream(m.Tangents, r.Tangents, 4);
  job.PointBounds = Span<const double>(m.Bounds.data(), 6);
  job.Kernel = kernel;
  EXPECT_EQ(job.Validate(), "");
  PreparedPalette prepared;
  if (prepare)
  {
    job.PreparePalette(prepared);
  }
  PreparedInfluences influences;
  if (share)
  {
    job.PrepareInfluences(influences);
    r.Shared = job.SharedInfluences != nullptr;
  }
  r.Precision = job.SelectedPrecision();
  // Uneven ranges: partial groups at either end, starts on a group's first vertex and not.
  const std::size_t ends[] = { 0, 1237, 1240, 2000, m.Vertices };
  for (std::size_t k = 0; k + 1 < sizeof(ends) / sizeof(ends[0]); ++k)
  {
    r.ZeroWeight += job.Run(ends[k], ends[k + 1]);
  }
  return r;
}

// Checks every kernel against the reference; returns the precisions the kernels chose.
void CheckAllKernels(const Case& c, bool expectSingle, const std::string& what)
{
  const Expected e = Reference(c.Skinning, c.Data);
  double bound = 0, diagonal = 0;
  {
    SkinningJob probe;
    probe.Palette = c.Palette;
    std::vector<InfluenceSet> sets(static_cast<std::size_t>(c.Data.Influences / 4));
    probe.Influences = sets;
    probe.PointBounds = Span<const double>(c.Data.Bounds.data(), 6);
    probe.SinglePrecisionBound(bound, diagonal);
  }
  EXPECT_NEAR(diagonal, c.Data.Diagonal, 1e-9 * c.Data.Diagonal) << what;
  EXPECT_EQ(1.01 * bound <= 1e-6 * diagonal, expectSingle)
    << what << ": bound " << bound << ", diagonal " << diagonal;
  const SkinningKernel kernels[] = {
    SkinningKernel::Reference, SkinningKernel::AVX2, SkinningKernel::AVX512
  };
  for (SkinningKernel kernel : kernels)
  {
    if (!IsSkinningKernelAvailable(kernel))
    {
      std::printf(
        "%s: kernel %s not on this CPU, skipped\n", what.c_str(), SkinningKernelName(kernel));
      continue;
    }
    for (bool prepare : { true, false })
    {
      const Result r = Skin(c, kernel, prepare);
      const bool single = kernel == SkinningKernel::AVX512 && expectSingle;
      EXPECT_EQ(r.Precision == SkinningPrecision::Single, single)
        << what << " " << SkinningKernelName(kernel);
      double worst = 0, worstNormal = 0;
      for (std::size_t v = 0; v < c.Data.Vertices; ++v)
      {
        double d2 = 0, n2 = 0;
        for (int k = 0; k < 3; ++k)
        {
          const double d = r.Points[3 * v + k] - e.Points[3 * v + k];
          const double n = r.Normals[3 * v + k] - e.Normals[3 * v + k];
          d2 += d * d;
          n2 += n * n;
        }
        worst = std::max(worst, std::sqrt(d2));
        // Float normals: 64 float ulps times the blend's condition number.
        const double allowed = 64 * std::ldexp(1.0, -24) * std::max(1.0, e.Condition[v]);
        worstNormal = std::max(worstNormal, std::sqrt(n2) / allowed);
        double t2 = 0;
        for (int k = 0; k < 3; ++k)
        {
          const double d = r.Tangents[4 * v + k] - e.Tangents[3 * v + k];
          t2 += d * d;
        }
        worstNormal = std::max(worstNormal, std::sqrt(t2) / allowed);
        EXPECT_EQ(r.Tangents[4 * v + 3], c.Data.Tangents[4 * v + 3]) << v;
      }
      EXPECT_LE(worst, 1e-6 * c.Data.Diagonal)
        << what << " " << SkinningKernelName(kernel) << (prepare ? " prepared" : "");
      EXPECT_LE(worstNormal, 1.0) << what << " " << SkinningKernelName(kernel);
      std::printf("%s %s%s: %s, max error %.3g of the diagonal (bound %.3g), normals and "
                  "tangents %.3g of their tolerance\n",
        what.c_str(),
        SkinningKernelName(kernel),
        prepare ? " prepared" : "",
        r.Precision == SkinningPrecision::Single ? "single" : "double",
        worst / c.Data.Diagonal,
        bound / diagonal,
        worstNormal);
    }
  }
}

} // namespace

TEST(SkinningPrecision, LongChainFourInfluences)
{
  CheckAllKernels(MakeCase(11, 300, true, 4), true, "chain of 300, 4 influences");
}

TEST(SkinningPrecision, LongChainEightInfluences)
{
  CheckAllKernels(MakeCase(12, 300, true, 8), true, "chain of 300, 8 influences");
}

TEST(SkinningPrecision, RandomTreesFourInfluences)
{
  for (std::uint32_t seed = 21; seed < 24; ++seed)
  {
    CheckAllKernels(MakeCase(seed, 1000, false, 4), true, "tree of 1000, 4 influences");
  }
}

TEST(SkinningPrecision, RandomTreesEightInfluences)
{
  for (std::uint32_t seed = 31; seed < 34; ++seed)
  {
    CheckAllKernels(MakeCase(seed, 1000, false, 8), true, "tree of 1000, 8 influences");
  }
}

TEST(SkinningPrecision, SmallMeshFarFromTheOriginKeepsDouble)
{
  // Under 1 across, 5 units from the origin: a float blend's roundings of the far
  // coordinates would exceed 1e-6 of the diagonal; the double path's single rounding does not.
  CheckAllKernels(MakeCase(41, 200, false, 4, 5.0), false, "small mesh far away");
}

TEST(SkinningPrecision, HugeTranslationsKeepDouble)
{
  CheckAllKernels(MakeCase(42, 200, false, 8, 0.0, 5.0), false, "huge translations");
}

// Influences prepared once (SkinningJob::PrepareInfluences, a crowd of one model) give the
// same bits and zero-weight counts as influences prepared in every Run, on ranges that start
// inside groups and end inside them; a job whose influences differ ignores them.
TEST(SkinningPrecision, SharedInfluencesGiveTheSameBits)
{
  for (int influences : { 4, 8 })
  {
    const Case c = MakeCase(61, 200, false, influences);
    const Result fresh = Skin(c, SkinningKernel::AVX512, true);
    const Result shared = Skin(c, SkinningKernel::AVX512, true, true);
    EXPECT_EQ(shared.Shared, fresh.Precision == SkinningPrecision::Single) << influences;
    EXPECT_EQ(shared.Precision, fresh.Precision);
    EXPECT_GT(fresh.ZeroWeight, 0u);
    EXPECT_EQ(shared.ZeroWeight, fresh.ZeroWeight) << influences;
    EXPECT_EQ(shared.Points, fresh.Points) << influences;
    EXPECT_EQ(shared.Normals, fresh.Normals) << influences;
    EXPECT_EQ(shared.Tangents, fresh.Tangents) << influences;
  }
  // Another job's prepared influences are not used: other weights, the same sizes.
  const Case c = MakeCase(62, 50, false, 4);
  std::vector<std::uint16_t> joints(c.Data.Joints);
  std::vector<float> weights(c.Data.Weights), other(c.Data.Weights.size(), 0.25f);
  std::vector<float> out(c.Data.Points.size()), expected(c.Data.Points.size());
  const InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  const InfluenceSet otherSet = MakeInfluenceSet(joints, other, 4);
  SkinningJob job;
  job.NumberOfVertices = c.Data.Vertices;
  job.Palette = c.Palette;
  job.Influences = Span<const InfluenceSet>(&otherSet, 1);
  job.Points = MakeVertexStream(c.Data.Points, expected, 3);
  job.PointBounds = Span<const double>(c.Data.Bounds.data(), 6);
  job.Kernel = SkinningKernel::AVX512;
  ASSERT_TRUE(job.Run());
  SkinningJob first = job;
  first.Influences = Span<const InfluenceSet>(&set, 1);
  PreparedInfluences prepared;
  first.PrepareInfluences(prepared);
  EXPECT_EQ(prepared.Data != nullptr, IsSkinningKernelAvailable(SkinningKernel::AVX512));
  job.SharedInfluences = &prepared;
  job.Points = MakeVertexStream(c.Data.Points, out, 3);
  ASSERT_TRUE(job.Run());
  EXPECT_EQ(out, expected);
  // Beyond MaxSharedInfluenceVertices: not prepared.
  const std::size_t many = SkinningJob::MaxSharedInfluenceVertices + 1;
  std::vector<float> points(3 * many, 0.5f), outMany(3 * many);
  std::vector<std::uint16_t> manyJoints(4 * many, 0);
  std::vector<float> manyWeights(4 * many, 0.25f);
  const InfluenceSet manySet = MakeInfluenceSet(manyJoints, manyWeights, 4);
  SkinningJob big = job;
  big.NumberOfVertices = many;
  big.Influences = Span<const InfluenceSet>(&manySet, 1);
  big.Points = MakeVertexStream(points, outMany, 3);
  PreparedInfluences none;
  big.PrepareInfluences(none);
  EXPECT_EQ(big.SharedInfluences, nullptr);
  EXPECT_EQ(none.Data, nullptr);
}

TEST(SkinningPrecision, SinglePrecisionNeedsBoundsNormalisedWeightsAndFloat)
{
  const Case c = MakeCase(51, 100, false, 4);
  std::vector<float> out(c.Data.Points.size());
  std::vector<double> points(c.Data.Points.begin(), c.Data.Points.end()), outD(points.size());
  std::vector<std::uint16_t> joints(c.Data.Joints);
  std::vector<float> weights(c.Data.Weights);
  const InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  SkinningJob job;
  job.NumberOfVertices = c.Data.Vertices;
  job.Palette = c.Palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(c.Data.Points, out, 3);
  job.Kernel = SkinningKernel::AVX512;
  EXPECT_EQ(job.SelectedPrecision(), SkinningPrecision::Double) << "no bounds";
  job.PointBounds = Span<const double>(c.Data.Bounds.data(), 6);
  EXPECT_EQ(job.SelectedPrecision(),
    job.SelectedKernel() == SkinningKernel::AVX512 ? SkinningPrecision::Single
                                                   : SkinningPrecision::Double);
  job.NormalizeWeights = false;
  EXPECT_EQ(job.SelectedPrecision(), SkinningPrecision::Double) << "weights not normalised";
  job.NormalizeWeights = true;
  job.AllowSinglePrecision = false;
  EXPECT_EQ(job.SelectedPrecision(), SkinningPrecision::Double) << "not allowed";
  job.AllowSinglePrecision = true;
  job.Points = MakeVertexStream(points, outD, 3);
  EXPECT_EQ(job.SelectedPrecision(), SkinningPrecision::Double) << "double points";
  const double five[5] = { 0, 1, 0, 1, 0 };
  job.PointBounds = Span<const double>(five, 5);
  EXPECT_NE(job.Validate().find("point bounds have 5 values"), std::string::npos) << job.Validate();
  const double inverted[6] = { 1, 0, 0, 1, 0, 1 };
  job.Points = MakeVertexStream(c.Data.Points, out, 3);
  job.PointBounds = Span<const double>(inverted, 6);
  EXPECT_EQ(job.SelectedPrecision(), SkinningPrecision::Double) << "empty box";
}
