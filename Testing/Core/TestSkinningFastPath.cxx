// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The SIMD skinning kernels (AVX2, AVX-512; linear and dual quaternions) against the
// generic Reference paths.
//
// Every kernel is forced in turn through SkinningJob::Kernel (a kernel this CPU lacks is
// skipped and named in the output); SelectedKernel() must then report it, so a job that
// silently fell back to the reference would fail here instead of comparing the reference
// with itself. ARMATURE_SKINNING_KERNEL=reference|avx2|avx512 forces a kernel for jobs
// left on Auto in any program (the filter, the benchmark), which is how the VTK-level tests
// can be rerun on one path.
//
// Agreement: float results within 1 ulp of the output vector's magnitude (the kernels compute
// in double and round once; only FMA rounding differs), double results within 64 ulps of the
// magnitude of the terms (the cofactor and the blend cancel), zero-weight counts equal.
#include "DualQuaternionSkinningJob.h"
#include "Skeleton.h"
#include "SkinningJob.h"

#include <glm/gtc/matrix_transform.hpp>

#include "../Common/ArmatureTestReference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace armature;

namespace
{

const SkinningKernel FastKernels[] = { SkinningKernel::AVX2, SkinningKernel::AVX512 };

std::vector<Affine34<double>> RandomPalette(std::mt19937& rng, int joints)
{
  const armature_test::Forest f = armature_test::RandomForest(rng, joints, 2);
  Skeleton s;
  s.Names = f.Names;
  s.Parents = f.Parents;
  for (int j = 0; j < joints; ++j)
  {
    s.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
    s.PoseLocal.push_back(FromRowMajor(f.PoseLocal[j].data()));
  }
  EXPECT_EQ(s.Finalize(), "");
  return s.Palette;
}

template <class T>
constexpr ScalarType TypeOf()
{
  if (std::is_same<T, float>::value)
    return ScalarType::Float32;
  if (std::is_same<T, double>::value)
    return ScalarType::Float64;
  if (std::is_same<T, std::int8_t>::value)
    return ScalarType::Int8;
  if (std::is_same<T, std::uint8_t>::value)
    return ScalarType::UInt8;
  if (std::is_same<T, std::int16_t>::value)
    return ScalarType::Int16;
  if (std::is_same<T, std::uint16_t>::value)
    return ScalarType::UInt16;
  if (std::is_same<T, std::int32_t>::value)
    return ScalarType::Int32;
  if (std::is_same<T, std::uint32_t>::value)
    return ScalarType::UInt32;
  if (std::is_same<T, std::int64_t>::value)
    return ScalarType::Int64;
  return ScalarType::UInt64;
}

// Random mesh data with the awkward cases mixed in: zero weights whose index is out of range,
// out-of-range indices with non-zero weights (skipped), all-zero vertices, negative indices
// for signed types, unnormalised weights, zero-length normals.
template <class J, class W, class T>
struct Mesh
{
  std::size_t Vertices = 0;
  int Sets = 1;
  int TangentComponents = 4;
  std::vector<J> Joints[4];
  std::vector<W> Weights[4];
  std::vector<T> Points, Normals, Tangents;
  std::vector<InfluenceSet> InfluenceSets;

  Mesh(std::mt19937& rng, std::size_t vertices, int sets, int joints, int tangentComponents)
    : Vertices(vertices)
    , Sets(sets)
    , TangentComponents(tangentComponents)
  {
    std::uniform_real_distribution<double> u(-3, 3);
    std::uniform_real_distribution<double> w(0, 1);
    std::uniform_int_distribution<int> j(0, joints - 1);
    std::uniform_int_distribution<int> kind(0, 39);
    const int jmax = static_cast<int>(std::min<long long>(std::numeric_limits<J>::max(), 1000000));
    std::vector<int> kinds(vertices); // per vertex, shared by the sets
    for (int& k : kinds)
    {
      k = kind(rng);
    }
    for (int s = 0; s < sets; ++s)
    {
      Joints[s].resize(4 * vertices);
      Weights[s].resize(4 * vertices);
      for (std::size_t v = 0; v < vertices; ++v)
      {
        const int k = kinds[v];
        for (int c = 0; c < 4; ++c)
        {
          J index = static_cast<J>(j(rng));
          W weight = static_cast<W>(w(rng));
          if (k == 0 || (c == 3 && k < 12))
          {
            weight = 0; // all-zero vertex (k == 0) or an unused fourth influence
            index = static_cast<J>(std::min(jmax, joints + 7 + c));
          }
          else if (k == 1 && c == 1)
          {
            index = static_cast<J>(std::min(jmax, joints + c)); // out of range, weighted: skipped
          }
          else if (k == 2 && c == 2 && std::is_signed<J>::value)
          {
            index = static_cast<J>(-1 - c); // negative, weighted: skipped
          }
          else if (k == 3)
          {
            weight = static_cast<W>(3 * w(rng)); // far from normalised
          }
          Joints[s][4 * v + c] = index;
          Weights[s][4 * v + c] = weight;
        }
      }
      InfluenceSets.push_back(MakeInfluenceSet(Joints[s], Weights[s], 4));
    }
    Points.resize(3 * vertices);
    Normals.resize(3 * vertices);
    Tangents.resize(static_cast<std::size_t>(tangentComponents) * vertices);
    for (std::size_t v = 0; v < vertices; ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        Points[3 * v + c] = static_cast<T>(u(rng));
        Normals[3 * v + c] = v % 97 == 5 ? T(0) : static_cast<T>(u(rng));
        Tangents[tangentComponents * v + c] = static_cast<T>(u(rng));
      }
      if (tangentComponents == 4)
      {
        Tangents[4 * v + 3] = v % 2 ? T(1) : T(-1);
      }
    }
  }
};

template <class T>
struct Output
{
  std::vector<T> Points, Normals, Tangents;
  std::size_t Zero = 0;
};

template <class J, class W, class T>
SkinningJob MakeJob(const Mesh<J, W, T>& m,
  const std::vector<Affine34<double>>& palette,
  Output<T>& out,
  bool normals,
  bool tangents)
{
  out.Points.assign(m.Points.size(), T(-7));
  out.Normals.assign(m.Normals.size(), T(-7));
  out.Tangents.assign(m.Tangents.size(), T(-7));
  SkinningJob job;
  job.NumberOfVertices = m.Vertices;
  job.Palette = palette;
  job.Influences = m.InfluenceSets;
  job.Points = MakeVertexStream(m.Points, out.Points, 3);
  if (normals)
  {
    job.Normals = MakeVertexStream(m.Normals, out.Normals, 3);
  }
  if (tangents)
  {
    job.Tangents = MakeVertexStream(m.Tangents, out.Tangents, m.TangentComponents);
  }
  return job;
}

// Largest difference in units of the tolerance (<= 1 passes) over the n-vectors of a and ref:
// 1 ulp (float) or 64 ulps (double) of max(|vector|, scale), scale being the magnitude of the
// terms that cancel (about 30 for positions here, 1 for unit vectors).
double WorstFloat = 0, WorstDouble = 0; // the largest ratios seen, printed at the end

template <class T>
double WorstDifference(const std::vector<T>& a,
  const std::vector<T>& ref,
  int n,
  double scale,
  std::size_t* where)
{
  const double eps = std::numeric_limits<T>::epsilon();
  const bool single = std::is_same<T, float>::value;
  const double allowed = single ? 1.0 : 64.0;
  scale = single ? 1.0 : scale;
  double worst = 0;
  for (std::size_t v = 0; v < ref.size() / n; ++v)
  {
    double norm = 0;
    for (int c = 0; c < 3; ++c)
    {
      norm = std::max(norm, std::abs(static_cast<double>(ref[n * v + c])));
    }
    const double tolerance = allowed * eps * std::max({ norm, scale, 1e-30 });
    for (int c = 0; c < n; ++c)
    {
      const double r = ref[n * v + c], x = a[n * v + c];
      if (std::isnan(r) && std::isnan(x))
      {
        continue;
      }
      const double d = std::abs(x - r) / tolerance;
      if (!(d <= worst))
      {
        worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
        *where = v;
      }
    }
  }
  double& w = single ? WorstFloat : WorstDouble;
  w = std::max(w, worst);
  return worst;
}

template <class J, class W, class T>
void CompareKernels(unsigned seed,
  int sets,
  bool normals,
  bool tangents,
  int tangentComponents,
  bool normalize)
{
  SCOPED_TRACE(::testing::Message()
    << "seed " << seed << " J " << sizeof(J) << (std::is_signed<J>::value ? "s" : "u") << " W "
    << sizeof(W) << " T " << sizeof(T) << " sets " << sets << " normals " << normals << " tangents "
    << tangents << "/" << tangentComponents << " normalize " << normalize);
  std::mt19937 rng(seed);
  const int joints = 30 + static_cast<int>(seed % 50);
  const std::vector<Affine34<double>> palette = RandomPalette(rng, joints);
  // An odd count: partial groups at both ends of the ranges below.
  const Mesh<J, W, T> mesh(rng, 1003, sets, joints, tangentComponents);

  Output<T> ref;
  SkinningJob refJob = MakeJob(mesh, palette, ref, normals, tangents);
  refJob.NormalizeWeights = normalize;
  refJob.Kernel = SkinningKernel::Reference;
  ASSERT_EQ(refJob.Validate(), "");
  ASSERT_EQ(refJob.SelectedKernel(), SkinningKernel::Reference);
  ref.Zero = refJob.Run(0, mesh.Vertices);
  EXPECT_GT(ref.Zero, 0u);

  for (SkinningKernel kernel : FastKernels)
  {
    if (!IsSkinningKernelAvailable(kernel))
    {
      continue;
    }
    SCOPED_TRACE(SkinningKernelName(kernel));
    Output<T> out;
    SkinningJob job = MakeJob(mesh, palette, out, normals, tangents);
    job.NormalizeWeights = normalize;
    job.Kernel = kernel;
    ASSERT_EQ(job.SelectedKernel(), kernel) << "the fast path was not taken";
    // Uneven ranges, none aligned to the SIMD group size.
    const std::size_t cuts[] = { 0, 1, 6, 7, 250, 613, 614, 1001, mesh.Vertices };
    out.Zero = 0;
    for (std::size_t i = 0; i + 1 < sizeof(cuts) / sizeof(cuts[0]); ++i)
    {
      out.Zero += job.Run(cuts[i], cuts[i + 1]);
    }
    EXPECT_EQ(out.Zero, ref.Zero);
    std::size_t where = 0;
    // Points: the terms reach |palette| * |point|, about 30 here.
    EXPECT_LE(WorstDifference(out.Points, ref.Points, 3, 32.0, &where), 1.0) << "point " << where;
    if (normals)
    {
      EXPECT_LE(WorstDifference(out.Normals, ref.Normals, 3, 1.0, &where), 1.0)
        << "normal " << where;
    }
    else
    {
      EXPECT_EQ(out.Normals, std::vector<T>(out.Normals.size(), T(-7))); // untouched
    }
    if (tangents)
    {
      EXPECT_LE(WorstDifference(out.Tangents, ref.Tangents, tangentComponents, 1.0, &where), 1.0)
        << "tangent " << where;
      for (std::size_t v = 0; tangentComponents == 4 && v < mesh.Vertices; ++v)
      {
        ASSERT_EQ(out.Tangents[4 * v + 3], mesh.Tangents[4 * v + 3]);
      }
    }

    // One range over everything gives the same bits as the uneven split.
    Output<T> whole;
    SkinningJob wholeJob = MakeJob(mesh, palette, whole, normals, tangents);
    wholeJob.NormalizeWeights = normalize;
    wholeJob.Kernel = kernel;
    EXPECT_EQ(wholeJob.Run(0, mesh.Vertices), ref.Zero);
    EXPECT_EQ(
      0, std::memcmp(whole.Points.data(), out.Points.data(), out.Points.size() * sizeof(T)));
    EXPECT_EQ(
      0, std::memcmp(whole.Normals.data(), out.Normals.data(), out.Normals.size() * sizeof(T)));
    EXPECT_EQ(
      0, std::memcmp(whole.Tangents.data(), out.Tangents.data(), out.Tangents.size() * sizeof(T)));
  }
}

template <class J, class W, class T>
void CompareAllLayouts(unsigned seed)
{
  CompareKernels<J, W, T>(seed, 1, true, false, 3, true);
  CompareKernels<J, W, T>(seed + 1, 2, true, true, 4, true);
  CompareKernels<J, W, T>(seed + 2, 1, false, false, 3, false);
  CompareKernels<J, W, T>(seed + 3, 3, true, true, 3, false);
  CompareKernels<J, W, T>(seed + 4, 4, false, true, 4, true);
}

} // namespace

TEST(SkinningFastPath, KernelsAreReported)
{
  EXPECT_TRUE(IsSkinningKernelAvailable(SkinningKernel::Reference));
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
  // The dispatch must offer what the CPU has (else the comparisons below would be skipped).
  EXPECT_EQ(IsSkinningKernelAvailable(SkinningKernel::AVX2),
    __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
  EXPECT_EQ(IsSkinningKernelAvailable(SkinningKernel::AVX512),
    __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
      __builtin_cpu_supports("fma"));
#endif
  for (SkinningKernel k : FastKernels)
  {
    std::cout << "[          ] " << SkinningKernelName(k) << ": "
              << (IsSkinningKernelAvailable(k) ? "tested" : "not available on this CPU") << "\n";
  }
}

TEST(SkinningFastPath, FloatPointsUInt16FloatWeights)
{
  CompareAllLayouts<std::uint16_t, float, float>(10);
}

TEST(SkinningFastPath, FloatPointsUInt8FloatWeights)
{
  CompareAllLayouts<std::uint8_t, float, float>(20);
}

TEST(SkinningFastPath, FloatPointsInt32DoubleWeights)
{
  CompareAllLayouts<std::int32_t, double, float>(30);
}

TEST(SkinningFastPath, DoublePointsUInt16FloatWeights)
{
  CompareAllLayouts<std::uint16_t, float, double>(40);
}

TEST(SkinningFastPath, DoublePointsUInt8DoubleWeights)
{
  CompareAllLayouts<std::uint8_t, double, double>(50);
}

TEST(SkinningFastPath, OtherIndexTypes)
{
  CompareKernels<std::int8_t, float, float>(60, 1, true, true, 4, true);
  CompareKernels<std::int16_t, float, float>(61, 2, true, false, 3, true);
  CompareKernels<std::uint32_t, float, double>(62, 1, true, true, 3, true);
  CompareKernels<std::int32_t, float, float>(63, 2, true, true, 4, false);
  std::cout << "[          ] largest difference to the reference kernel: float " << WorstFloat
            << " ulp of max(|v|, 1), double " << 64 * WorstDouble << " ulp of max(|v|, terms)\n";
}

TEST(SkinningFastPath, AutoPicksTheFastestAndOtherLayoutsUseTheReference)
{
  std::mt19937 rng(7);
  const std::vector<Affine34<double>> palette = RandomPalette(rng, 10);
  const Mesh<std::uint16_t, float, float> mesh(rng, 16, 1, 10, 4);
  Output<float> out;
  SkinningJob job = MakeJob(mesh, palette, out, true, true);
  SkinningKernel best = SkinningKernel::Reference;
  for (SkinningKernel k : FastKernels)
  {
    best = IsSkinningKernelAvailable(k) ? k : best;
  }
  const char* env = std::getenv("ARMATURE_SKINNING_KERNEL");
  if (!env || !*env)
  {
    EXPECT_EQ(job.SelectedKernel(), best);
  }
  // A kernel the CPU lacks falls back as Auto would, never to nothing.
  for (SkinningKernel k : FastKernels)
  {
    job.Kernel = k;
    EXPECT_EQ(job.SelectedKernel(), IsSkinningKernelAvailable(k) ? k : best);
  }
  job.Kernel = SkinningKernel::Auto;

  // Layouts outside the fast path.
  std::vector<InfluenceSet> sets = mesh.InfluenceSets;
  sets[0].Components = 3;
  SkinningJob other = job;
  other.Influences = sets;
  EXPECT_EQ(other.SelectedKernel(), SkinningKernel::Reference) << "3 components";
  std::vector<std::int64_t> wide(mesh.Joints[0].begin(), mesh.Joints[0].end());
  sets = mesh.InfluenceSets;
  sets[0].Joints = AsBytes(Span<const std::int64_t>(wide));
  sets[0].JointType = ScalarType::Int64;
  other.Influences = sets;
  EXPECT_EQ(other.SelectedKernel(), SkinningKernel::Reference) << "64-bit indices";
  sets = { mesh.InfluenceSets[0], mesh.InfluenceSets[0] };
  std::vector<double> doubleWeights(mesh.Weights[0].begin(), mesh.Weights[0].end());
  sets[1].Weights = AsBytes(Span<const double>(doubleWeights));
  sets[1].WeightType = ScalarType::Float64;
  other.Influences = sets;
  EXPECT_EQ(other.SelectedKernel(), SkinningKernel::Reference) << "mixed weight types";
  std::vector<double> doubleNormals(mesh.Normals.begin(), mesh.Normals.end());
  std::vector<double> doubleNormalsOut(doubleNormals.size());
  other = job;
  other.Normals = MakeVertexStream(doubleNormals, doubleNormalsOut, 3);
  EXPECT_EQ(other.SelectedKernel(), SkinningKernel::Reference) << "normals of another type";
  other = job;
  other.Kernel = SkinningKernel::Reference;
  EXPECT_EQ(other.SelectedKernel(), SkinningKernel::Reference);
  EXPECT_STREQ(SkinningKernelName(SkinningKernel::AVX2), "avx2");
}

TEST(SkinningFastPath, FloatAccuracyAgainstTheIndependentReference)
{
  // TestSkinningJob's deep random forests (40 joints, 8 influences in two sets), float points:
  // every kernel must stay within 2e-7 of the double-precision reference relative to
  // max(|v|, 1), as the double blend does (a float blend loses up to 6e-7 here).
  for (unsigned seed : { 4u, 5u, 6u, 7u })
  {
    std::mt19937 rng(seed);
    const armature_test::Forest f = armature_test::RandomForest(rng, 40, 3);
    Skeleton s;
    s.Names = f.Names;
    s.Parents = f.Parents;
    for (std::size_t j = 0; j < f.Parents.size(); ++j)
    {
      s.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
      s.PoseLocal.push_back(FromRowMajor(f.PoseLocal[j].data()));
    }
    ASSERT_EQ(s.Finalize(), "");
    const auto skinning = armature_test::SkinningMatrices(f);
    const int nv = 3000;
    std::vector<float> points(3 * nv), out(3 * nv);
    std::vector<std::uint16_t> joints[2];
    std::vector<float> weights[2];
    std::uniform_real_distribution<double> u(-3, 3), w(0, 1);
    std::uniform_int_distribution<int> j(0, 39);
    for (int set = 0; set < 2; ++set)
    {
      joints[set].resize(4 * nv);
      weights[set].resize(4 * nv);
    }
    for (int v = 0; v < nv; ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        points[3 * v + c] = static_cast<float>(u(rng));
      }
      for (int k = 0; k < 8; ++k)
      {
        joints[k / 4][4 * v + k % 4] = static_cast<std::uint16_t>(j(rng));
        weights[k / 4][4 * v + k % 4] = static_cast<float>(w(rng));
      }
    }
    const InfluenceSet sets[2] = { MakeInfluenceSet(joints[0], weights[0], 4),
      MakeInfluenceSet(joints[1], weights[1], 4) };
    for (SkinningKernel kernel :
      { SkinningKernel::Reference, SkinningKernel::AVX2, SkinningKernel::AVX512 })
    {
      if (!IsSkinningKernelAvailable(kernel))
      {
        continue;
      }
      SkinningJob job;
      job.NumberOfVertices = nv;
      job.Palette = s.Palette;
      job.Influences = Span<const InfluenceSet>(sets, 2);
      job.Points = MakeVertexStream(points, out, 3);
      job.Kernel = kernel;
      ASSERT_EQ(job.SelectedKernel(), kernel);
      job.Run(0, nv);
      double maxRel = 0;
      for (int v = 0; v < nv; ++v)
      {
        int jj[8];
        double ww[8], p[3];
        for (int k = 0; k < 8; ++k)
        {
          jj[k] = joints[k / 4][4 * v + k % 4];
          ww[k] = weights[k / 4][4 * v + k % 4];
        }
        for (int c = 0; c < 3; ++c)
        {
          p[c] = points[3 * v + c];
        }
        const auto ref = armature_test::SkinPoint(skinning, p, jj, ww, 8);
        const double norm = std::sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
        for (int c = 0; c < 3; ++c)
        {
          maxRel = std::max(maxRel, std::abs(out[3 * v + c] - ref[c]) / std::max(norm, 1.0));
        }
      }
      EXPECT_LT(maxRel, 2e-7) << SkinningKernelName(kernel) << " seed " << seed;
      if (seed == 4)
      {
        std::cout << "[          ] " << SkinningKernelName(kernel)
                  << ": largest error against the double reference " << maxRel << "\n";
      }
    }
  }
}

TEST(SkinningFastPath, JointsOfRejectedInfluencesAreNeverUsed)
{
  // Joints 0 and 2 are infinite and only referenced with weight 0 or from out-of-range
  // slots; the reference skips them, and so must every kernel (no 0 * inf = NaN).
  std::mt19937 rng(3);
  std::vector<Affine34<double>> palette = RandomPalette(rng, 4);
  for (int j : { 0, 2 })
  {
    for (double& x : palette[j].m)
    {
      x = std::numeric_limits<double>::infinity();
    }
  }
  const int n = 37;
  std::vector<std::uint8_t> joints(4 * n);
  std::vector<float> weights(4 * n);
  std::vector<float> points(3 * n), normals(3 * n);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int v = 0; v < n; ++v)
  {
    const std::uint8_t j[4] = { 1, 0, 3, static_cast<std::uint8_t>(v % 3 ? 2 : 200) };
    const float w[4] = { 0.5f, 0.0f, v % 5 ? 0.5f : 0.0f, 0.0f };
    for (int k = 0; k < 4; ++k)
    {
      joints[4 * v + k] = j[k];
      weights[4 * v + k] = w[k];
    }
    for (int c = 0; c < 3; ++c)
    {
      points[3 * v + c] = u(rng);
      normals[3 * v + c] = u(rng);
    }
  }
  const InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  auto run = [&](SkinningKernel kernel, std::vector<float>& p, std::vector<float>& q)
  {
    p.assign(3 * n, 0);
    q.assign(3 * n, 0);
    SkinningJob job;
    job.NumberOfVertices = n;
    job.Palette = palette;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = MakeVertexStream(points, p, 3);
    job.Normals = MakeVertexStream(normals, q, 3);
    job.Kernel = kernel;
    EXPECT_EQ(job.SelectedKernel(), kernel);
    return job.Run(0, n);
  };
  std::vector<float> refP, refN;
  EXPECT_EQ(run(SkinningKernel::Reference, refP, refN), 0u);
  for (float x : refP)
  {
    ASSERT_TRUE(std::isfinite(x));
  }
  for (SkinningKernel kernel : FastKernels)
  {
    if (!IsSkinningKernelAvailable(kernel))
    {
      continue;
    }
    SCOPED_TRACE(SkinningKernelName(kernel));
    std::vector<float> p, q;
    EXPECT_EQ(run(kernel, p, q), 0u);
    for (int i = 0; i < 3 * n; ++i)
    {
      EXPECT_NEAR(p[i], refP[i], 1e-6f * std::max(1.0f, std::abs(refP[i]))) << i;
      EXPECT_NEAR(q[i], refN[i], 1e-6f) << i;
    }
  }
}

TEST(SkinningFastPath, InPlaceAndUnalignedOutputs)
{
  // Separate outputs, outputs offset by 4 bytes (not 16-byte aligned), then in place, each in
  // two uneven "thread" ranges.
  std::mt19937 rng(99);
  const std::vector<Affine34<double>> palette = RandomPalette(rng, 64);
  const std::size_t n = 200001;
  std::vector<std::uint16_t> joints(4 * n);
  std::vector<float> weights(4 * n), points(3 * n), normals(3 * n);
  std::uniform_int_distribution<int> j(0, 63);
  std::uniform_real_distribution<float> u(-2, 2), w(0, 1);
  for (std::size_t i = 0; i < 4 * n; ++i)
  {
    joints[i] = static_cast<std::uint16_t>(j(rng));
    weights[i] = i % 13 == 0 ? 0.0f : w(rng);
  }
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    points[i] = u(rng);
    normals[i] = u(rng);
  }
  const InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  auto run = [&](SkinningKernel kernel, float* p, float* q, const float* pin, const float* qin)
  {
    SkinningJob job;
    job.NumberOfVertices = n;
    job.Palette = palette;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = MakeVertexStream(pin, p, n, 3);
    job.Normals = MakeVertexStream(qin, q, n, 3);
    job.Kernel = kernel;
    EXPECT_EQ(job.SelectedKernel(), kernel);
    // Two uneven "threads".
    return job.Run(0, n / 3 + 1) + job.Run(n / 3 + 1, n);
  };
  std::vector<float> refP(3 * n), refN(3 * n);
  const std::size_t refZero =
    run(SkinningKernel::Reference, refP.data(), refN.data(), points.data(), normals.data());
  auto check = [&](const float* p, const float* q, const char* what)
  {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < 3 * n; ++i)
    {
      const float ulpP = std::numeric_limits<float>::epsilon() * std::max(1.0f, std::abs(refP[i]));
      bad += std::abs(p[i] - refP[i]) > 4 * ulpP || std::abs(q[i] - refN[i]) > 1e-6f;
    }
    EXPECT_EQ(bad, 0u) << what;
  };
  for (SkinningKernel kernel : FastKernels)
  {
    if (!IsSkinningKernelAvailable(kernel))
    {
      continue;
    }
    SCOPED_TRACE(SkinningKernelName(kernel));
    std::vector<float> p(3 * n + 4), q(3 * n + 4);
    EXPECT_EQ(run(kernel, p.data(), q.data(), points.data(), normals.data()), refZero);
    check(p.data(), q.data(), "separate outputs");
    EXPECT_EQ(run(kernel, p.data() + 1, q.data() + 1, points.data(), normals.data()), refZero);
    check(p.data() + 1, q.data() + 1, "unaligned outputs");
    std::copy(points.begin(), points.end(), p.begin());
    std::copy(normals.begin(), normals.end(), q.begin());
    EXPECT_EQ(run(kernel, p.data(), q.data(), p.data(), q.data()), refZero);
    check(p.data(), q.data(), "in place");
  }
}

TEST(SkinningFastPath, PreparedPaletteGivesTheSameBitsAndAStaleOneIsIgnored)
{
  std::mt19937 rng(5);
  const std::vector<Affine34<double>> palette = RandomPalette(rng, 40);
  const Mesh<std::uint16_t, float, float> mesh(rng, 517, 2, 40, 4);
  for (SkinningKernel kernel : FastKernels)
  {
    if (!IsSkinningKernelAvailable(kernel))
    {
      continue;
    }
    SCOPED_TRACE(SkinningKernelName(kernel));
    Output<float> plain, prepared, stale;
    SkinningJob a = MakeJob(mesh, palette, plain, true, true);
    a.Kernel = kernel;
    const std::size_t zero = a.Run(0, mesh.Vertices);

    PreparedPalette buffer;
    SkinningJob b = MakeJob(mesh, palette, prepared, true, true);
    b.Kernel = kernel;
    b.PreparePalette(buffer);
    ASSERT_EQ(b.Prepared, &buffer);
    EXPECT_EQ(b.Run(0, 200) + b.Run(200, mesh.Vertices), zero);
    EXPECT_EQ(prepared.Points, plain.Points);
    EXPECT_EQ(prepared.Normals, plain.Normals);
    EXPECT_EQ(prepared.Tangents, plain.Tangents);

    // Built from another palette (the pose of another frame, a different joint count): ignored.
    std::vector<Affine34<double>> other = RandomPalette(rng, 41);
    SkinningJob c = MakeJob(mesh, palette, stale, true, true);
    c.Kernel = kernel;
    PreparedPalette wrong;
    SkinningJob otherJob = c;
    otherJob.Palette = other;
    otherJob.PreparePalette(wrong);
    c.Prepared = &wrong;
    EXPECT_EQ(c.Run(0, mesh.Vertices), zero);
    EXPECT_EQ(stale.Points, plain.Points);
  }
  // The reference kernel needs no layout.
  Output<float> out;
  SkinningJob r = MakeJob(mesh, palette, out, true, false);
  r.Kernel = SkinningKernel::Reference;
  PreparedPalette unused;
  r.PreparePalette(unused);
  EXPECT_EQ(r.Prepared, nullptr);
}

// --- Dual-quaternion skinning: the AVX2 kernel against the reference path -------------------

namespace
{

// Rigid skinning matrices: random rotations (by default any angle, so many pairs of joints
// lie in opposite hemispheres) and translations.
std::vector<Mat4> RandomRigid(std::mt19937& rng, int joints, double maxAngle = 3.14159)
{
  std::uniform_real_distribution<double> u(-1, 1), angle(-maxAngle, maxAngle), t(-3, 3);
  std::vector<Mat4> m;
  for (int j = 0; j < joints; ++j)
  {
    glm::dvec3 axis(u(rng), u(rng), u(rng));
    axis = glm::length(axis) > 1e-3 ? glm::normalize(axis) : glm::dvec3(0, 0, 1);
    Mat4 r = glm::rotate(Mat4(1.0), angle(rng), axis);
    r[3] = glm::dvec4(t(rng), t(rng), t(rng), 1.0);
    m.push_back(r);
  }
  return m;
}

// numberOfJoints 0: 20 to 59 by the seed; maxAngle: of the joints' rotations (small: no
// pair of joints in opposite hemispheres).
template <class J, class W, class T>
void CompareDualQuaternionKernels(SkinningKernel kernel,
  unsigned seed,
  int sets,
  bool normals,
  bool tangents,
  int tangentComponents,
  int numberOfJoints = 0,
  double maxAngle = 3.14159)
{
  SCOPED_TRACE(::testing::Message()
    << "DQS " << SkinningKernelName(kernel) << " seed " << seed << " J " << sizeof(J) << " W "
    << sizeof(W) << " T " << sizeof(T) << " sets " << sets << " joints " << numberOfJoints
    << " angle " << maxAngle);
  std::mt19937 rng(seed);
  const int joints = numberOfJoints ? numberOfJoints : 20 + static_cast<int>(seed % 40);
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(RandomRigid(rng, joints, maxAngle), {}), "");
  ASSERT_TRUE(palette.AllRigid);
  ASSERT_EQ(palette.Opposites, maxAngle > 3) << "the palette does not test the intended path";
  Mesh<J, W, T> mesh(rng, 1003, sets, joints, tangentComponents);
  // Every 7th vertex on a single joint (all sets), which must give that joint's matrix.
  for (std::size_t v = 0; v < mesh.Vertices; v += 7)
  {
    for (int s = 0; s < sets; ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        mesh.Joints[s][4 * v + k] = static_cast<J>(v % joints);
      }
    }
  }
  auto makeJob = [&](Output<T>& out, SkinningKernel kernel)
  {
    out.Points.assign(mesh.Points.size(), T(-7));
    out.Normals.assign(mesh.Normals.size(), T(-7));
    out.Tangents.assign(mesh.Tangents.size(), T(-7));
    DualQuaternionSkinningJob job;
    job.NumberOfVertices = mesh.Vertices;
    job.Palette = &palette;
    job.Influences = mesh.InfluenceSets;
    job.Points = MakeVertexStream(mesh.Points, out.Points, 3);
    if (normals)
    {
      job.Normals = MakeVertexStream(mesh.Normals, out.Normals, 3);
    }
    if (tangents)
    {
      job.Tangents = MakeVertexStream(mesh.Tangents, out.Tangents, tangentComponents);
    }
    job.Kernel = kernel;
    return job;
  };
  Output<T> ref, fast;
  const DualQuaternionSkinningJob refJob = makeJob(ref, SkinningKernel::Reference);
  ASSERT_EQ(refJob.Validate(), "");
  ASSERT_EQ(refJob.SelectedKernel(), SkinningKernel::Reference);
  ref.Zero = refJob.Run(0, mesh.Vertices);
  EXPECT_GT(ref.Zero, 0u);
  const DualQuaternionSkinningJob job = makeJob(fast, kernel);
  ASSERT_EQ(job.SelectedKernel(), kernel) << "the fast path was not taken";
  const std::size_t cuts[] = { 0, 1, 6, 7, 250, 613, 614, 1001, mesh.Vertices };
  for (std::size_t i = 0; i + 1 < sizeof(cuts) / sizeof(cuts[0]); ++i)
  {
    fast.Zero += job.Run(cuts[i], cuts[i + 1]);
  }
  EXPECT_EQ(fast.Zero, ref.Zero);
  std::size_t where = 0;
  // Points: terms up to |t| + |p|, about 10 here.
  EXPECT_LE(WorstDifference(fast.Points, ref.Points, 3, 16.0, &where), 1.0) << "point " << where;
  if (normals)
  {
    EXPECT_LE(WorstDifference(fast.Normals, ref.Normals, 3, 1.0, &where), 1.0)
      << "normal " << where;
  }
  if (tangents)
  {
    EXPECT_LE(WorstDifference(fast.Tangents, ref.Tangents, tangentComponents, 1.0, &where), 1.0)
      << "tangent " << where;
  }
  // Single-joint vertices are skinned by the joint's matrix: exactly linear blending.
  for (std::size_t v = 0; v < mesh.Vertices; v += 7)
  {
    bool weighted = false;
    for (int s = 0; s < sets; ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        weighted = weighted || mesh.Weights[s][4 * v + k] != W(0);
      }
    }
    const double* m = palette.Joints[v % joints].Matrix.m;
    for (int r = 0; weighted && r < 3; ++r)
    {
      const double expected = m[4 * r] * double(mesh.Points[3 * v]) +
        m[4 * r + 1] * double(mesh.Points[3 * v + 1]) +
        m[4 * r + 2] * double(mesh.Points[3 * v + 2]) + m[4 * r + 3];
      EXPECT_NEAR(double(fast.Points[3 * v + r]),
        expected,
        4 * std::numeric_limits<T>::epsilon() * std::max(1.0, std::abs(expected)))
        << "single-joint vertex " << v;
    }
  }
}

} // namespace

TEST(SkinningFastPath, DualQuaternionKernelsMatchTheReference)
{
  for (SkinningKernel k : FastKernels)
  {
    if (!IsSkinningKernelAvailable(k))
    {
      std::cout << "[          ] DQS " << SkinningKernelName(k) << ": not available on this CPU\n";
      continue;
    }
    CompareDualQuaternionKernels<std::uint16_t, float, float>(k, 70, 1, true, false, 3);
    CompareDualQuaternionKernels<std::uint8_t, float, float>(k, 71, 2, true, true, 4);
    CompareDualQuaternionKernels<std::int32_t, double, float>(k, 72, 1, false, true, 3);
    CompareDualQuaternionKernels<std::uint16_t, float, double>(k, 73, 3, true, true, 4);
    CompareDualQuaternionKernels<std::int16_t, double, double>(k, 74, 4, true, false, 3);
    CompareDualQuaternionKernels<std::uint32_t, float, float>(k, 75, 2, true, true, 3);
    CompareDualQuaternionKernels<std::int8_t, float, double>(k, 76, 1, true, true, 4);
    // Hemisphere rows of exactly one word, of two and of five (gathered bit by bit), and a
    // palette with no opposite pair (its signs are not looked up).
    CompareDualQuaternionKernels<std::uint16_t, float, float>(k, 77, 1, true, false, 3, 64);
    CompareDualQuaternionKernels<std::uint16_t, float, float>(k, 78, 2, true, false, 3, 65);
    CompareDualQuaternionKernels<std::uint16_t, double, double>(k, 79, 1, true, true, 4, 300);
    CompareDualQuaternionKernels<std::uint8_t, float, float>(k, 80, 1, true, false, 3, 40, 0.5);
  }
}

TEST(SkinningFastPath, DualQuaternionKernelSelection)
{
  std::mt19937 rng(8);
  DualQuaternionPalette rigid, stretched;
  ASSERT_EQ(rigid.Build(RandomRigid(rng, 6), {}), "");
  std::vector<Mat4> scaled = RandomRigid(rng, 6);
  scaled[2] = scaled[2] * glm::scale(Mat4(1.0), glm::dvec3(1.5, 1.0, 1.0));
  ASSERT_EQ(stretched.Build(scaled, {}), "");
  ASSERT_FALSE(stretched.AllRigid);
  const Mesh<std::uint16_t, float, float> mesh(rng, 8, 1, 6, 3);
  std::vector<float> out(mesh.Points.size());
  DualQuaternionSkinningJob job;
  job.NumberOfVertices = mesh.Vertices;
  job.Palette = &rigid;
  job.Influences = mesh.InfluenceSets;
  job.Points = MakeVertexStream(mesh.Points, out, 3);
  SkinningKernel best = SkinningKernel::Reference;
  for (SkinningKernel k : FastKernels)
  {
    best = IsSkinningKernelAvailable(k) ? k : best;
  }
  const char* env = std::getenv("ARMATURE_SKINNING_KERNEL");
  if (!env || !*env)
  {
    EXPECT_EQ(job.SelectedKernel(), best);
  }
  for (SkinningKernel k : FastKernels) // forced; one the CPU lacks falls back as Auto would
  {
    job.Kernel = k;
    EXPECT_EQ(job.SelectedKernel(), IsSkinningKernelAvailable(k) ? k : best);
  }
  job.Kernel = SkinningKernel::Reference;
  EXPECT_EQ(job.SelectedKernel(), SkinningKernel::Reference);
  job.Kernel = SkinningKernel::AVX2;
  job.Palette = &stretched; // scale/shear: the two-phase reference path
  EXPECT_EQ(job.SelectedKernel(), SkinningKernel::Reference);
  std::vector<InfluenceSet> three = mesh.InfluenceSets;
  three[0].Components = 3;
  job.Palette = &rigid;
  job.Influences = three;
  EXPECT_EQ(job.SelectedKernel(), SkinningKernel::Reference) << "3 components";
}

namespace
{

// Joints in pairs half a turn apart, to rounding: their real parts' dot products lie within
// rounding of zero.
std::vector<Mat4> HalfTurnPairs(std::mt19937& rng, int pairs)
{
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Mat4> skinning;
  for (int i = 0; i < pairs; ++i)
  {
    const Mat4 a = RandomRigid(rng, 1)[0];
    glm::dvec3 axis(u(rng), u(rng), u(rng));
    axis = glm::normalize(axis + glm::dvec3(0, 0, 1e-3));
    const double delta = (i % 5 - 2) * 1e-16;
    skinning.push_back(a);
    skinning.push_back(a * glm::rotate(Mat4(1.0), 3.141592653589793 + delta, axis));
  }
  return skinning;
}

// <p, q> left to right with every product rounded (through volatiles: no multiply-add is fused,
// whatever the compiler's flags), as the reference path defines it.
double DotLeftToRight(const double* p, const double* q)
{
  volatile double s = p[0] * q[0];
  volatile double t = p[1] * q[1];
  s = s + t;
  t = p[2] * q[2];
  s = s + t;
  t = p[3] * q[3];
  return s + t;
}

} // namespace

// The hemisphere table holds, for every pair of joints, whether their real parts' dot product
// (left to right, as the reference defines it) is negative, also for pairs within rounding of
// zero; beyond MaxHemisphereJoints there is none and the SIMD kernels give way to the
// reference path.
TEST(SkinningFastPath, DualQuaternionHemisphereTable)
{
  std::mt19937 rng(81);
  for (int joints : { 1, 63, 64, 65, 200, 400, 1024, 1025 })
  {
    SCOPED_TRACE(joints);
    DualQuaternionPalette palette;
    // 400: half-turn pairs, whose signs a fused multiply-add would change.
    ASSERT_EQ(
      palette.Build(joints == 400 ? HalfTurnPairs(rng, 200) : RandomRigid(rng, joints), {}), "");
    const auto n = static_cast<std::size_t>(joints);
    auto dot = [&](std::size_t a, std::size_t b)
    { return DotLeftToRight(palette.Joints[a].Real, palette.Joints[b].Real); };
    if (n > DualQuaternionPalette::MaxHemisphereJoints)
    {
      EXPECT_TRUE(palette.Hemispheres.empty());
      const Mesh<std::uint16_t, float, float> mesh(rng, 8, 1, joints, 3);
      std::vector<float> out(mesh.Points.size());
      DualQuaternionSkinningJob job;
      job.NumberOfVertices = mesh.Vertices;
      job.Palette = &palette;
      job.Influences = mesh.InfluenceSets;
      job.Points = MakeVertexStream(mesh.Points, out, 3);
      EXPECT_EQ(job.SelectedKernel(), SkinningKernel::Reference);
    }
    else
    {
      const std::size_t words = (n + 63) / 64;
      ASSERT_EQ(palette.HemisphereWords(), words);
      ASSERT_EQ(palette.Hemispheres.size(), (n + 1) * words + 1);
      for (std::size_t w = n * words; w < palette.Hemispheres.size(); ++w)
      {
        EXPECT_EQ(palette.Hemispheres[w], 0u) << "the zero joint's row and the padding";
      }
    }
    bool any = false;
    std::size_t wrong = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
      for (std::size_t b = 0; b < n; ++b)
      {
        const bool opposite = dot(a, b) < 0.0;
        any = any || opposite;
        wrong += palette.Opposite(a, b) != opposite;
        if (!palette.Hemispheres.empty())
        {
          const std::uint64_t word = palette.Hemispheres[a * palette.HemisphereWords() + b / 64];
          wrong += ((word >> (b % 64)) & 1u) != (opposite ? 1u : 0u);
        }
      }
    }
    EXPECT_EQ(wrong, 0u);
    EXPECT_EQ(palette.Opposites, any || palette.Hemispheres.empty());
    EXPECT_EQ(any, joints > 1) << "random rotations: some pairs lie in opposite hemispheres";
  }
}

// Joints whose rotations are half a turn apart, to rounding: their real parts' dot product is
// within rounding of zero, where a different sign turns the blend by a quarter turn. Every
// kernel takes the signs the reference takes.
TEST(SkinningFastPath, DualQuaternionKernelsAgreeOnHemispheresAtTheBoundary)
{
  std::mt19937 rng(82);
  std::uniform_real_distribution<double> u(-1, 1);
  const int pairs = 200;
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(HalfTurnPairs(rng, pairs), {}), "");
  ASSERT_TRUE(palette.AllRigid);
  std::size_t tiny = 0;
  for (int i = 0; i < pairs; ++i)
  {
    tiny +=
      std::abs(DotLeftToRight(palette.Joints[2 * i].Real, palette.Joints[2 * i + 1].Real)) < 1e-15;
  }
  EXPECT_GT(tiny, 100u) << "the pairs must lie at the hemisphere boundary";
  // Vertex 2 i + k blends pair i half and half, the first influence on joint 2 i + k.
  const std::size_t vertices = 2 * pairs;
  std::vector<std::uint16_t> joints(4 * vertices);
  std::vector<float> weights(4 * vertices, 0.0f), points(3 * vertices);
  for (std::size_t v = 0; v < vertices; ++v)
  {
    const std::size_t i = v / 2, k = v % 2;
    joints[4 * v] = static_cast<std::uint16_t>(2 * i + k);
    joints[4 * v + 1] = static_cast<std::uint16_t>(2 * i + 1 - k);
    weights[4 * v] = weights[4 * v + 1] = 0.5f;
    for (int c = 0; c < 3; ++c)
    {
      points[3 * v + c] = static_cast<float>(u(rng));
    }
  }
  const InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  auto run = [&](SkinningKernel kernel)
  {
    std::vector<float> out(points.size());
    DualQuaternionSkinningJob job;
    job.NumberOfVertices = vertices;
    job.Palette = &palette;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = MakeVertexStream(points, out, 3);
    job.Kernel = kernel;
    EXPECT_EQ(job.SelectedKernel(), kernel);
    job.Run(0, vertices);
    return out;
  };
  const std::vector<float> reference = run(SkinningKernel::Reference);
  for (SkinningKernel k : FastKernels)
  {
    if (!IsSkinningKernelAvailable(k))
    {
      continue;
    }
    SCOPED_TRACE(SkinningKernelName(k));
    std::size_t where = 0;
    // Points within about 5 of the origin: a different sign moves them by about that much.
    EXPECT_LE(WorstDifference(run(k), reference, 3, 8.0, &where), 1.0) << "point " << where;
  }
}
