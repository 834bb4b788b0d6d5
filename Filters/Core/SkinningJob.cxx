// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkinningJob.h"

#include "ArmatureSkinningSimd.h"
#include "SkinningJobCommon.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

namespace armature
{

namespace
{

using simd::FastConstants;
using simd::InfluencePointers;
using simd::MaxFastSets;
using simd::WithRealType;
using simd::WithType;

// Vertices are processed in chunks: all influence sets accumulate into a small blend buffer
// that stays in L1, then positions, normals and tangents stream through it. This keeps each
// inner loop free of type switches whatever mix of index/weight types the sets have.
constexpr std::size_t ChunkSize = 64;

template <class Real>
struct Chunk
{
  Affine34<Real> Blend[ChunkSize];
  Real WeightSum[ChunkSize];
};

template <class J, class W, class Real>
void Accumulate(const InfluenceSet& set,
  std::size_t first,
  std::size_t count,
  const Affine34<Real>* palette,
  std::size_t numberOfJoints,
  Chunk<Real>& chunk)
{
  const int c = set.Components;
  const J* joints = simd::Typed<J>(set.Joints) + first * c;
  const W* weights = simd::Typed<W>(set.Weights) + first * c;
  for (std::size_t v = 0; v < count; ++v)
  {
    Real* b = chunk.Blend[v].m;
    Real sum = 0;
    for (int k = 0; k < c; ++k)
    {
      const Real w = static_cast<Real>(weights[v * c + k]);
      const J j = joints[v * c + k];
      // Unsigned compare also rejects negative signed indices.
      if (w == Real(0) || static_cast<std::uint64_t>(j) >= numberOfJoints)
      {
        continue;
      }
      const Real* p = palette[static_cast<std::size_t>(j)].m;
      for (int i = 0; i < 12; ++i)
      {
        b[i] += w * p[i];
      }
      sum += w;
    }
    chunk.WeightSum[v] += sum;
  }
}

template <class Real>
std::size_t FinishBlend(std::size_t count, bool normalize, Chunk<Real>& chunk)
{
  std::size_t zero = 0;
  for (std::size_t v = 0; v < count; ++v)
  {
    Real* b = chunk.Blend[v].m;
    const Real sum = chunk.WeightSum[v];
    if (sum == Real(0))
    {
      // Rest position: identity.
      for (int i = 0; i < 12; ++i)
      {
        b[i] = (i == 0 || i == 5 || i == 10) ? Real(1) : Real(0);
      }
      ++zero;
    }
    else if (normalize && sum != Real(1))
    {
      const Real inv = Real(1) / sum;
      for (int i = 0; i < 12; ++i)
      {
        b[i] *= inv;
      }
    }
  }
  return zero;
}

// Per-vertex transforms by a blended 3x4 matrix b (the reference path).
template <class T, class Real>
inline void SkinPoint(const Real* b, const T* in, T* out)
{
  const Real x = static_cast<Real>(in[0]);
  const Real y = static_cast<Real>(in[1]);
  const Real z = static_cast<Real>(in[2]);
  out[0] = static_cast<T>(b[0] * x + b[1] * y + b[2] * z + b[3]);
  out[1] = static_cast<T>(b[4] * x + b[5] * y + b[6] * z + b[7]);
  out[2] = static_cast<T>(b[8] * x + b[9] * y + b[10] * z + b[11]);
}

template <class Real>
inline void Normalize3(Real& x, Real& y, Real& z)
{
  const Real len2 = x * x + y * y + z * z;
  if (len2 > Real(0))
  {
    const Real inv = Real(1) / std::sqrt(len2);
    x *= inv;
    y *= inv;
    z *= inv;
  }
}

template <class T, class Real>
inline void SkinNormal(const Real* b, const T* in, T* out)
{
  // Columns of the linear part.
  const Real c0x = b[0], c0y = b[4], c0z = b[8];
  const Real c1x = b[1], c1y = b[5], c1z = b[9];
  const Real c2x = b[2], c2y = b[6], c2z = b[10];
  // Cofactor columns: c1 x c2, c2 x c0, c0 x c1.
  const Real ax = c1y * c2z - c1z * c2y, ay = c1z * c2x - c1x * c2z, az = c1x * c2y - c1y * c2x;
  const Real bx = c2y * c0z - c2z * c0y, by = c2z * c0x - c2x * c0z, bz = c2x * c0y - c2y * c0x;
  const Real cx = c0y * c1z - c0z * c1y, cy = c0z * c1x - c0x * c1z, cz = c0x * c1y - c0y * c1x;
  const Real det = c0x * ax + c0y * ay + c0z * az;
  const Real sign = det < Real(0) ? Real(-1) : Real(1);
  const Real x = static_cast<Real>(in[0]);
  const Real y = static_cast<Real>(in[1]);
  const Real z = static_cast<Real>(in[2]);
  Real nx = sign * (ax * x + bx * y + cx * z);
  Real ny = sign * (ay * x + by * y + cy * z);
  Real nz = sign * (az * x + bz * y + cz * z);
  Normalize3(nx, ny, nz);
  out[0] = static_cast<T>(nx);
  out[1] = static_cast<T>(ny);
  out[2] = static_cast<T>(nz);
}

template <class T, class Real>
inline void SkinTangent(const Real* b, const T* in, T* out, int c)
{
  const Real x = static_cast<Real>(in[0]);
  const Real y = static_cast<Real>(in[1]);
  const Real z = static_cast<Real>(in[2]);
  Real tx = b[0] * x + b[1] * y + b[2] * z;
  Real ty = b[4] * x + b[5] * y + b[6] * z;
  Real tz = b[8] * x + b[9] * y + b[10] * z;
  Normalize3(tx, ty, tz);
  out[0] = static_cast<T>(tx);
  out[1] = static_cast<T>(ty);
  out[2] = static_cast<T>(tz);
  if (c == 4)
  {
    out[3] = in[3];
  }
}

template <class T, class Real>
void ApplyPoints(const VertexStream& s,
  std::size_t first,
  std::size_t count,
  const Chunk<Real>& chunk)
{
  const T* in = simd::Typed<T>(s.In) + 3 * first;
  T* out = simd::Typed<T>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinPoint(chunk.Blend[v].m, in + 3 * v, out + 3 * v);
  }
}

template <class T, class Real>
void ApplyNormals(const VertexStream& s,
  std::size_t first,
  std::size_t count,
  const Chunk<Real>& chunk)
{
  const T* in = simd::Typed<T>(s.In) + 3 * first;
  T* out = simd::Typed<T>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinNormal(chunk.Blend[v].m, in + 3 * v, out + 3 * v);
  }
}

template <class T, class Real>
void ApplyTangents(const VertexStream& s,
  std::size_t first,
  std::size_t count,
  const Chunk<Real>& chunk)
{
  const int c = s.Components;
  const T* in = simd::Typed<T>(s.In) + c * first;
  T* out = simd::Typed<T>(s.Out) + c * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinTangent(chunk.Blend[v].m, in + c * v, out + c * v, c);
  }
}

template <class Real>
std::size_t RunTyped(const SkinningJob& job,
  const Affine34<Real>* palette,
  std::size_t begin,
  std::size_t end)
{
  Chunk<Real> chunk;
  std::size_t zero = 0;
  const std::size_t numberOfJoints = job.Palette.size();
  for (std::size_t first = begin; first < end; first += ChunkSize)
  {
    const std::size_t count = std::min(ChunkSize, end - first);
    for (std::size_t v = 0; v < count; ++v)
    {
      for (Real& x : chunk.Blend[v].m)
      {
        x = Real(0);
      }
      chunk.WeightSum[v] = Real(0);
    }
    for (const InfluenceSet& set : job.Influences)
    {
      WithType(set.JointType,
        [&](auto j)
        {
          using J = decltype(j);
          WithRealType(set.WeightType,
            [&](auto w)
            {
              using W = decltype(w);
              Accumulate<J, W, Real>(set, first, count, palette, numberOfJoints, chunk);
            });
        });
    }
    zero += FinishBlend(count, job.NormalizeWeights, chunk);
    WithRealType(job.Points.Type,
      [&](auto t) { ApplyPoints<decltype(t), Real>(job.Points, first, count, chunk); });
    if (job.Normals.Present())
    {
      WithRealType(job.Normals.Type,
        [&](auto t) { ApplyNormals<decltype(t), Real>(job.Normals, first, count, chunk); });
    }
    if (job.Tangents.Present())
    {
      WithRealType(job.Tangents.Type,
        [&](auto t) { ApplyTangents<decltype(t), Real>(job.Tangents, first, count, chunk); });
    }
  }
  return zero;
}

// ---------------------------------------------------------------------------------------------
// SIMD kernels for the common layout (see the header's "fast-path jobs"): one pass over the
// vertices, without the chunk buffer and without per-vertex type switches; everything in
// double precision like the reference, with fused multiply-adds.
//
// Vertices go in groups of 4 (AVX2) or 8 (AVX-512) vectors lanes, one vertex per lane. Per group:
//  1. Prepare (a block of 32 vertices ahead of the blend, by the one function that depends on
//     the joint and weight types): per set, the 16 or 32 joint indices and weights are loaded
//     as vectors; an influence is kept when its weight is non-zero (NaN kept, as the reference
//     keeps it) and its index < #J (unsigned); rejected ones get weight +0 and the padded
//     palette's all-zero joint #J, so they add exactly nothing and their index is never used
//     to read. The byte offsets and weights (in double) go to a small buffer: the blend reads
//     each weight as a broadcast memory operand (load unit) instead of shuffling it out of a
//     vector (the shuffle unit is the busy one), and preparing a block ahead keeps those loads
//     from waiting on the stores. The weight sums are formed as the reference forms them:
//     ((w0 + w1) + w2) + w3 per set, sets in order.
//  2. Blend: per vertex, the 3 rows of each influence's joint (128-byte stride, 64-byte
//     aligned: no load splits a cache line) are accumulated with one FMA per row (AVX-512:
//     rows 0-1 as one 8-double vector and row 2) -- the palette stays in L1.
//  3. The blended rows are transposed in registers so that each of the 12 entries is one vector
//     across the group's vertices, normalised by 1 / sum (exact division; vertices whose
//     weights are all zero get the identity).
//  4. Apply: positions, normals (cofactor with the det sign, renormalised: AVX2 by an exact
//     square root and division, AVX-512 by 1 / sqrt from the 14-bit estimate and two Newton
//     steps, a double ulp or two) and tangents (w copied) are deinterleaved with shuffles,
//     transformed across the group's vertices, rounded once, reinterleaved and stored.
// Outputs use plain stores: non-temporal ones do not pay off here, even for outputs much
// larger than the caches. Partial groups at the ends of a range go through small zero-padded
// copies with the same code, so a vertex's result never depends on how the range was split.

bool FastEligible(const SkinningJob& job)
{
  return simd::FastLayoutEligible(job, job.Palette.size());
}

// The palette in the SIMD kernels' layout: joint j at 16 j doubles (rows 0..2, then 4 of
// padding) from a 64-byte boundary, so that no row load splits a cache line and an offset is a
// shift, followed by an all-zero joint #J that rejected influences read (with weight +0, so
// they add exactly nothing even next to non-finite joints).
const double* LayOutPalette(Span<const Affine34<double>> palette, std::vector<double>& storage)
{
  const std::size_t n = palette.size();
  storage.resize(16 * (n + 1) + 8);
  // Skip to the first 64-byte boundary (doubles are 8-byte aligned: at most 7 of them).
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(storage.data()) % 64;
  double* out = storage.data() + (64 - misalignment) % 64 / sizeof(double);
  for (std::size_t j = 0; j < n; ++j)
  {
    std::copy(palette[j].m, palette[j].m + 12, out + 16 * j);
    std::fill(out + 16 * j + 12, out + 16 * j + 16, 0.0);
  }
  std::fill(out + 16 * n, out + 16 * n + 16, 0.0);
  return out;
}

// Storage for the single-precision palette of `n` joints: 16 floats per joint from a 64-byte
// boundary, then an all-zero joint (written here), inside the double vector.
float* SingleLayoutStorage(std::size_t n, std::vector<double>& storage)
{
  storage.resize(8 * (n + 1) + 8);
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(storage.data()) % 64;
  // The double vector is raw 64-byte-aligned storage for the float layout.
  // cppcheck-suppress invalidPointerCast
  float* out = reinterpret_cast<float*>(storage.data() + (64 - misalignment) % 64 / sizeof(double));
  std::fill(out + 16 * n, out + 16 * n + 16, 0.0f);
  return out;
}

// The precision rule's bound (see the header): E, the box diagonal D and the float centre c.
// With Layout, the same pass over the palette lays it out for the single-precision blend into
// `layout` (from SingleLayoutStorage): joint j at 16 j floats, rows 0..2 of [L_j | L_j c + t_j]
// (the translations about c that the bound measures), then 4 zeros, one cache line; written
// only when the box is valid (a finite bound), which single precision needs.
template <bool Layout>
void PrecisionPass(const SkinningJob& job,
  double& bound,
  double& diagonal,
  float centre[3],
  float* layout)
{
  bound = 0;
  diagonal = 0;
  std::fill(centre, centre + 3, 0.0f);
  const Span<const double> box = job.PointBounds;
  if (box.size() != 6)
  {
    return;
  }
  double h[3], d2 = 0;
  for (int i = 0; i < 3; ++i)
  {
    const double lo = box[2 * i], hi = box[2 * i + 1];
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi))
    {
      bound = std::numeric_limits<double>::infinity();
      return;
    }
    d2 += (hi - lo) * (hi - lo);
    centre[i] = static_cast<float>(0.5 * lo + 0.5 * hi);
    h[i] = std::max(hi - static_cast<double>(centre[i]), static_cast<double>(centre[i]) - lo);
  }
  diagonal = std::sqrt(d2);
  double a[3] = { 0, 0, 0 };
  const std::size_t n = job.Palette.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const double* m = job.Palette[k].m;
    for (int i = 0; i < 3; ++i)
    {
      double t = m[4 * i + 3], l = 0;
      for (int j = 0; j < 3; ++j)
      {
        t += m[4 * i + j] * static_cast<double>(centre[j]);
        l += std::abs(m[4 * i + j]) * h[j];
      }
      const double ai = l + std::abs(t);
      // Not finite (or beyond what float holds with room to sum): never single precision.
      a[i] = ai < 1e30 ? std::max(a[i], ai) : std::numeric_limits<double>::infinity();
      if constexpr (Layout)
      {
        float* o = layout + 16 * k + 4 * i;
        for (int j = 0; j < 3; ++j)
        {
          o[j] = static_cast<float>(m[4 * i + j]);
        }
        o[3] = static_cast<float>(t);
      }
    }
    if constexpr (Layout)
    {
      std::fill(layout + 16 * k + 12, layout + 16 * k + 16, 0.0f);
    }
  }
  const double u = std::ldexp(1.0, -24);
  const double roundings = static_cast<double>(job.Influences.size() + 8);
  bound = roundings * u * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

void PrecisionBound(const SkinningJob& job, double& bound, double& diagonal, float centre[3])
{
  PrecisionPass<false>(job, bound, diagonal, centre, nullptr);
}

// Whether the job can take the single-precision blend at all (AVX-512 kernel, float data,
// normalised weights, a box), before the bound decides.
bool SingleEligible(const SkinningJob& job, SkinningKernel kernel)
{
  return kernel == SkinningKernel::AVX512 && job.AllowSinglePrecision && job.NormalizeWeights &&
    job.Points.Type == ScalarType::Float32 && job.PointBounds.size() == 6;
}

// The rule's test: the bound within 1e-6 of the diagonal.
bool BoundAdmits(double bound, double diagonal)
{
  return diagonal > 0 && 1.01 * bound <= 1e-6 * diagonal;
}

// Whether the job may use the single-precision blend (SingleEligible, and the bound admits
// it); the centre goes to `centre`.
bool SingleAdmitted(const SkinningJob& job, SkinningKernel kernel, float centre[3])
{
  if (!SingleEligible(job, kernel))
  {
    return false;
  }
  double bound = 0, diagonal = 0;
  PrecisionBound(job, bound, diagonal, centre);
  return BoundAdmits(bound, diagonal);
}

// The bound and, when it admits single precision, the float palette laid out in `storage` in
// the same pass: the layout, else null. `centre` gets the box's float centre.
const float* LayOutSingleIfAdmitted(const SkinningJob& job,
  float centre[3],
  std::vector<double>& storage)
{
  double bound = 0, diagonal = 0;
  float* layout = SingleLayoutStorage(job.Palette.size(), storage);
  PrecisionPass<true>(job, bound, diagonal, centre, layout);
  return BoundAdmits(bound, diagonal) ? layout : nullptr;
}

bool PreparedMatches(const SkinningJob& job)
{
  const PreparedPalette* p = job.Prepared;
  return p && p->Data && p->Source == job.Palette.data() && p->NumberOfJoints == job.Palette.size();
}

// The job's precision on `kernel`: the prepared palette's when it matches, else the rule's.
SkinningPrecision PrecisionOf(const SkinningJob& job, SkinningKernel kernel)
{
  if (kernel != SkinningKernel::AVX512)
  {
    return SkinningPrecision::Double;
  }
  if (PreparedMatches(job))
  {
    return job.Prepared->Precision;
  }
  float centre[3];
  return SingleAdmitted(job, kernel, centre) ? SkinningPrecision::Single
                                             : SkinningPrecision::Double;
}

// The job's prepared palette when it matches, else a per-thread copy made now.
const char* PaddedPalette(const SkinningJob& job)
{
  if (PreparedMatches(job))
  {
    return reinterpret_cast<const char*>(job.Prepared->Data);
  }
  thread_local std::vector<double> storage;
  return reinterpret_cast<const char*>(LayOutPalette(job.Palette, storage));
}

// The constants of the single-precision kernel: the prepared float palette when it matches,
// else a per-thread copy made now.
FastConstants MakeSingleConstants(const SkinningJob& job)
{
  FastConstants c;
  if (PreparedMatches(job))
  {
    c.Palette = reinterpret_cast<const char*>(job.Prepared->Data);
    std::copy(job.Prepared->Centre, job.Prepared->Centre + 3, c.Centre);
  }
  else
  {
    // Reached when the rule admits single precision: the pass lays the palette out.
    thread_local std::vector<double> storage;
    c.Palette = reinterpret_cast<const char*>(LayOutSingleIfAdmitted(job, c.Centre, storage));
  }
  c.NumberOfJoints = static_cast<std::uint32_t>(job.Palette.size());
  c.NumberOfSets = job.Influences.size();
  c.Normalize = job.NormalizeWeights;
  c.TangentComponents = job.Tangents.Components;
  return c;
}

FastConstants MakeFastConstants(const SkinningJob& job)
{
  FastConstants c;
  c.Palette = PaddedPalette(job);
  c.NumberOfJoints = static_cast<std::uint32_t>(job.Palette.size());
  c.NumberOfSets = job.Influences.size();
  c.Normalize = job.NormalizeWeights;
  c.TangentComponents = job.Tangents.Components;
  return c;
}

#if ARMATURE_SKINNING_X86

#define ARMATURE_TARGET_AVX2 __attribute__((target("avx2,fma")))

namespace avx2
{
using namespace ::armature::simd::avx2;

// The influences of a group, read and checked a block ahead of its blend (as in the AVX-512
// kernel: the blend broadcasts the weights from memory in the load unit).
struct PreparedGroup
{
  alignas(32) std::uint32_t Offsets[MaxFastSets][16]; ///< bytes in the padded palette
  alignas(32) double Weights[MaxFastSets][16];        ///< rejected influences: +0
  __m256d Total;                                      ///< weight sums of the 4 vertices
};

template <std::size_t Sets, class J, class W>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline void Prepare(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  PreparedGroup& out)
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m128i bias = _mm_set1_epi32(static_cast<int>(0x80000000u));
  const __m128i limit = _mm_set1_epi32(static_cast<int>(c.NumberOfJoints ^ 0x80000000u));
  const __m128i zeroJoint = _mm_set1_epi32(static_cast<int>(c.NumberOfJoints));
  __m256d total = _mm256_setzero_pd();
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    __m256d w[4];
    for (int v = 0; v < 4; ++v)
    {
      const __m128i j = Joints4(p.Joints[s] + 4 * v);
      // Unsigned j < #J (the bias turns it into a signed compare).
      __m128i valid = _mm_cmpgt_epi32(limit, _mm_xor_si128(j, bias));
      w[v] = MaskedWeights4(p.Weights[s] + 4 * v, valid);
      _mm256_store_pd(out.Weights[s] + 4 * v, w[v]);
      // Byte offsets in the padded palette (128 bytes per joint); rejected influences read
      // the zero joint #J.
      _mm_store_si128(reinterpret_cast<__m128i*>(out.Offsets[s] + 4 * v),
        _mm_slli_epi32(_mm_blendv_epi8(zeroJoint, j, valid), 7));
    }
    // Weight sums in the reference's order: ((w0 + w1) + w2) + w3 per set, sets in order.
    Transpose4(w[0], w[1], w[2], w[3]);
    total =
      _mm256_add_pd(total, _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(w[0], w[1]), w[2]), w[3]));
  }
  out.Total = total;
}

// Blends the 4 vertices prepared in `in` into b (entry e of their blended, normalised 3x4
// matrices). Returns the zero-sum mask (bit v: vertex v keeps its rest position).
template <std::size_t Sets>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline int BlendGroup(const FastConstants& c,
  const PreparedGroup& in,
  __m256d b[12])
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m256d zero = _mm256_setzero_pd();
  __m256d rows[4][3];
  for (int v = 0; v < 4; ++v)
  {
    __m256d r0 = zero, r1 = zero, r2 = zero;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        const double* m = reinterpret_cast<const double*>(c.Palette + in.Offsets[s][4 * v + k]);
        const __m256d w = _mm256_broadcast_sd(in.Weights[s] + 4 * v + k);
        r0 = _mm256_fmadd_pd(w, _mm256_load_pd(m), r0);
        r1 = _mm256_fmadd_pd(w, _mm256_load_pd(m + 4), r1);
        r2 = _mm256_fmadd_pd(w, _mm256_load_pd(m + 8), r2);
      }
    }
    rows[v][0] = r0;
    rows[v][1] = r1;
    rows[v][2] = r2;
  }
  const __m256d total = in.Total;
  for (int r = 0; r < 3; ++r)
  {
    b[4 * r] = rows[0][r];
    b[4 * r + 1] = rows[1][r];
    b[4 * r + 2] = rows[2][r];
    b[4 * r + 3] = rows[3][r];
    Transpose4(b[4 * r], b[4 * r + 1], b[4 * r + 2], b[4 * r + 3]);
  }
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d zeroSum = _mm256_cmp_pd(total, zero, _CMP_EQ_OQ);
  if (c.Normalize)
  {
    const __m256d keep = _mm256_or_pd(zeroSum, _mm256_cmp_pd(total, one, _CMP_EQ_OQ));
    const __m256d inv = _mm256_blendv_pd(_mm256_div_pd(one, total), one, keep);
    for (int e = 0; e < 12; ++e)
    {
      b[e] = _mm256_mul_pd(b[e], inv);
    }
  }
  const int zeroBits = _mm256_movemask_pd(zeroSum);
  if (zeroBits)
  {
    // Rest position: identity.
    for (int e = 0; e < 12; ++e)
    {
      b[e] = _mm256_blendv_pd(b[e], (e == 0 || e == 5 || e == 10) ? one : zero, zeroSum);
    }
  }
  return zeroBits;
}

// The linear blend for the shared block loop (ArmatureSkinningDriver.h).
struct LinearKernel
{
  using Prepared = PreparedGroup;
  static constexpr bool SpecialisesSets = true;
  static constexpr bool Rotations = false;

  template <std::size_t Sets, class J, class W>
  ARMATURE_TARGET_AVX2 __attribute__((always_inline)) static void PrepareGroup(
    const FastConstants& c,
    const InfluencePointers<J, W>& p,
    Prepared& out)
  {
    Prepare<Sets>(c, p, out);
  }

  template <std::size_t Sets>
  ARMATURE_TARGET_AVX2 static int Blend(const FastConstants& c, const Prepared& in, __m256d b[12])
  {
    return BlendGroup<Sets>(c, in, b);
  }
};

} // namespace avx2

namespace avx512
{
using namespace ::armature::simd::avx512;

// The influences of a group, read and checked a block ahead of its blend: the offsets and
// weights go through memory (the blend broadcasts each weight straight from it in the load
// unit, and extracting them from vectors would load the shuffle unit, the scarce one), and
// preparing a block ahead of its blend keeps those loads from waiting on the stores.
struct PreparedGroup
{
  alignas(64) std::uint32_t Offsets[MaxFastSets][32]; ///< bytes in the padded palette
  alignas(64) double Weights[MaxFastSets][32];        ///< rejected influences: +0
  __m512d Total;                                      ///< weight sums of the 8 vertices
};

template <std::size_t Sets, class J, class W>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Prepare(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  PreparedGroup& out)
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m512i limit = _mm512_set1_epi32(static_cast<int>(c.NumberOfJoints));
  __m512d total = _mm512_setzero_pd();
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    __m512d w[4]; // w[q]: the 4 masked weights of vertices 2q (lanes 0-3) and 2q+1 (4-7)
    for (int q = 0; q < 2; ++q)
    {
      const __m512i j = Joints16(p.Joints[s] + 16 * q);
      __m512d lo, hi;
      const __mmask16 nonZero = Weights16(p.Weights[s] + 16 * q, lo, hi);
      // Kept: weight non-zero and unsigned j < #J; rejected ones read the zero joint #J with
      // weight +0.
      const __mmask16 keep = _mm512_mask_cmplt_epu32_mask(nonZero, j, limit);
      w[2 * q] = _mm512_maskz_mov_pd(static_cast<__mmask8>(keep), lo);
      w[2 * q + 1] = _mm512_maskz_mov_pd(static_cast<__mmask8>(keep >> 8), hi);
      _mm512_store_pd(out.Weights[s] + 16 * q, w[2 * q]);
      _mm512_store_pd(out.Weights[s] + 16 * q + 8, w[2 * q + 1]);
      // Byte offsets in the padded palette (128 bytes per joint).
      _mm512_store_si512(
        out.Offsets[s] + 16 * q, _mm512_slli_epi32(_mm512_mask_mov_epi32(limit, keep, j), 7));
    }
    // Weight sums in the reference's order: ((w0 + w1) + w2) + w3 per set, sets in order.
    const __m512i i01 = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
    const __m512i i23 = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
    const __m512d t01 = _mm512_permutex2var_pd(w[0], i01, w[1]); // w0, w1 of vertices 0..3
    const __m512d t23 = _mm512_permutex2var_pd(w[0], i23, w[1]);
    const __m512d u01 = _mm512_permutex2var_pd(w[2], i01, w[3]); // vertices 4..7
    const __m512d u23 = _mm512_permutex2var_pd(w[2], i23, w[3]);
    const __m512d w0 = _mm512_shuffle_f64x2(t01, u01, 0x44);
    const __m512d w1 = _mm512_shuffle_f64x2(t01, u01, 0xEE);
    const __m512d w2 = _mm512_shuffle_f64x2(t23, u23, 0x44);
    const __m512d w3 = _mm512_shuffle_f64x2(t23, u23, 0xEE);
    total = _mm512_add_pd(total, _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(w0, w1), w2), w3));
  }
  out.Total = total;
}

// Blends the 8 vertices prepared in `in`: b[e] = entry e of their blended (and, with
// NormalizeWeights, normalised) 3x4 matrices. Returns the mask of the vertices whose weights
// are all zero (their b is the identity). Sets: the number of influence sets when known at
// compile time (1, 2), else 0 (c.NumberOfSets).
template <std::size_t Sets>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline __mmask8 BlendGroup(
  const FastConstants& c,
  const PreparedGroup& in,
  __m512d b[12])
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m512d zero = _mm512_setzero_pd();
  __m512d r01[8]; // rows 0 and 1 of the blended matrix of each vertex
  __m256d r2[8];  // row 2
  for (int v = 0; v < 8; ++v)
  {
    r01[v] = zero;
    r2[v] = _mm256_setzero_pd();
  }
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    for (int v = 0; v < 8; ++v)
    {
      for (int k = 0; k < 4; ++k)
      {
        const double* m = reinterpret_cast<const double*>(c.Palette + in.Offsets[s][4 * v + k]);
        const double w = in.Weights[s][4 * v + k];
        r01[v] = _mm512_fmadd_pd(_mm512_set1_pd(w), _mm512_load_pd(m), r01[v]);
        r2[v] = _mm256_fmadd_pd(_mm256_set1_pd(w), _mm256_load_pd(m + 8), r2[v]);
      }
    }
  }
  Transpose8(r01);
  for (int e = 0; e < 8; ++e)
  {
    b[e] = r01[e];
  }
  Transpose8x4(r2, b + 8);
  const __m512d total = in.Total;
  const __m512d one = _mm512_set1_pd(1.0);
  const __mmask8 zeroSum = _mm512_cmp_pd_mask(total, zero, _CMP_EQ_OQ);
  if (c.Normalize)
  {
    const __mmask8 scale =
      static_cast<__mmask8>(~(zeroSum | _mm512_cmp_pd_mask(total, one, _CMP_EQ_OQ)));
    const __m512d inv = _mm512_mask_div_pd(one, scale, one, total);
    for (int e = 0; e < 12; ++e)
    {
      b[e] = _mm512_mul_pd(b[e], inv);
    }
  }
  if (zeroSum)
  {
    // Rest position: identity.
    for (int e = 0; e < 12; ++e)
    {
      b[e] = _mm512_mask_mov_pd(b[e], zeroSum, (e == 0 || e == 5 || e == 10) ? one : zero);
    }
  }
  return zeroSum;
}

// The linear blend for the shared block loop (ArmatureSkinningDriver.h).
struct LinearKernel
{
  using Prepared = PreparedGroup;
  static constexpr bool SpecialisesSets = true;
  static constexpr bool Rotations = false;

  template <std::size_t Sets, class J, class W>
  ARMATURE_TARGET_AVX512 __attribute__((always_inline)) static void PrepareGroup(
    const FastConstants& c,
    const InfluencePointers<J, W>& p,
    Prepared& out)
  {
    Prepare<Sets>(c, p, out);
  }

  template <std::size_t Sets>
  ARMATURE_TARGET_AVX512 static __mmask8 Blend(const FastConstants& c,
    const Prepared& in,
    __m512d b[12])
  {
    return BlendGroup<Sets>(c, in, b);
  }
};

} // namespace avx512

// ---------------------------------------------------------------------------------------------
// The single-precision blend (AVX-512, float data, where the precision rule admits it; see the
// header). The same steps as the double kernel, a quarter of the arithmetic:
//  1. Prepare: the weights are normalised here, in double (w / sum, then rounded to float),
//     so the blend needs no division; the offsets are 64 bytes per joint.
//  2. Blend: per vertex, a joint is one 16-float vector (3 rows of 4, then 4 of padding: one
//     cache line) and each influence one fused multiply-add: influences 0, 1 and 2, 3 of a set
//     as two pairs, then the pairs and the sets added in order.
//  3. The 8 blended vectors are transposed (two 8x8 transposes) into 12 vectors of 8 vertices.
//  4. Apply: q = p - c (c the palette's origin, the box centre), then transforms, cofactor and
//     renormalisation in float.

namespace single
{
using namespace ::armature::simd;
using namespace ::armature::simd::avx512;

struct PreparedGroup
{
  alignas(64) std::uint32_t Offsets[MaxFastSets][32]; ///< bytes in the float palette
  alignas(64) float Weights[MaxFastSets][32];         ///< normalised; rejected influences +0
  __mmask8 Zero;                                      ///< vertices whose weights are all zero
};

template <std::size_t Sets, class J, class W>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Prepare(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  PreparedGroup& out)
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m512i limit = _mm512_set1_epi32(static_cast<int>(c.NumberOfJoints));
  __m512d total = _mm512_setzero_pd();
  __m512d ws[MaxFastSets][4];
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    __m512d* w = ws[s]; // w[m]: the 4 masked weights of vertices 2m (lanes 0-3) and 2m+1 (4-7)
    for (int q = 0; q < 2; ++q)
    {
      const __m512i j = Joints16(p.Joints[s] + 16 * q);
      __m512d lo, hi;
      const __mmask16 nonZero = Weights16(p.Weights[s] + 16 * q, lo, hi);
      const __mmask16 keep = _mm512_mask_cmplt_epu32_mask(nonZero, j, limit);
      w[2 * q] = _mm512_maskz_mov_pd(static_cast<__mmask8>(keep), lo);
      w[2 * q + 1] = _mm512_maskz_mov_pd(static_cast<__mmask8>(keep >> 8), hi);
      // Byte offsets in the float palette (64 bytes per joint).
      _mm512_store_si512(
        out.Offsets[s] + 16 * q, _mm512_slli_epi32(_mm512_mask_mov_epi32(limit, keep, j), 6));
    }
    const __m512i i01 = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
    const __m512i i23 = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
    const __m512d t01 = _mm512_permutex2var_pd(w[0], i01, w[1]);
    const __m512d t23 = _mm512_permutex2var_pd(w[0], i23, w[1]);
    const __m512d u01 = _mm512_permutex2var_pd(w[2], i01, w[3]);
    const __m512d u23 = _mm512_permutex2var_pd(w[2], i23, w[3]);
    const __m512d w0 = _mm512_shuffle_f64x2(t01, u01, 0x44);
    const __m512d w1 = _mm512_shuffle_f64x2(t01, u01, 0xEE);
    const __m512d w2 = _mm512_shuffle_f64x2(t23, u23, 0x44);
    const __m512d w3 = _mm512_shuffle_f64x2(t23, u23, 0xEE);
    total = _mm512_add_pd(total, _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(w0, w1), w2), w3));
  }
  const __m512d one = _mm512_set1_pd(1.0);
  const __mmask8 zeroSum = _mm512_cmp_pd_mask(total, _mm512_setzero_pd(), _CMP_EQ_OQ);
  const __mmask8 scale = c.Normalize ? static_cast<__mmask8>(~zeroSum) : __mmask8(0);
  // 1 / total by Reciprocal (a double division's throughput is the cost of the whole group).
  const __m512d inv = _mm512_mask_mov_pd(one, scale, Reciprocal(total));
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    for (int m = 0; m < 4; ++m)
    {
      const __m512i spread = _mm512_setr_epi64(0, 0, 0, 0, 1, 1, 1, 1);
      const __m512d f =
        _mm512_permutexvar_pd(_mm512_add_epi64(spread, _mm512_set1_epi64(2 * m)), inv);
      _mm256_store_ps(out.Weights[s] + 8 * m, _mm512_cvtpd_ps(_mm512_mul_pd(ws[s][m], f)));
    }
  }
  out.Zero = zeroSum;
}

ARMATURE_TARGET_AVX512 inline void Transpose8x8(__m256 r[8])
{
  __m256 t[8], u[8];
  for (int i = 0; i < 4; ++i)
  {
    t[2 * i] = _mm256_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm256_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int h = 0; h < 2; ++h)
  {
    u[4 * h] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * h + 1] = _mm256_shuffle_ps(t[4 * h], t[4 * h + 2], _MM_SHUFFLE(3, 2, 3, 2));
    u[4 * h + 2] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], _MM_SHUFFLE(1, 0, 1, 0));
    u[4 * h + 3] = _mm256_shuffle_ps(t[4 * h + 1], t[4 * h + 3], _MM_SHUFFLE(3, 2, 3, 2));
  }
  for (int i = 0; i < 4; ++i)
  {
    r[i] = _mm256_permute2f128_ps(u[i], u[4 + i], 0x20);
    r[4 + i] = _mm256_permute2f128_ps(u[i], u[4 + i], 0x31);
  }
}

// b[e] = entry e of the blended 3x4 matrices of the 8 vertices prepared in `in` (identity for
// those whose weights are all zero); returns their mask.
template <std::size_t Sets>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline __mmask8 BlendGroup(
  const FastConstants& c,
  const PreparedGroup& in,
  __m256 b[12])
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  __m512 r[8];
  for (int v = 0; v < 8; ++v)
  {
    __m512 sum = _mm512_setzero_ps();
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      const std::uint32_t* o = in.Offsets[s] + 4 * v;
      const float* w = in.Weights[s] + 4 * v;
      const char* palette = c.Palette;
      const __m512 j0 = _mm512_load_ps(reinterpret_cast<const float*>(palette + o[0]));
      const __m512 j1 = _mm512_load_ps(reinterpret_cast<const float*>(palette + o[1]));
      const __m512 j2 = _mm512_load_ps(reinterpret_cast<const float*>(palette + o[2]));
      const __m512 j3 = _mm512_load_ps(reinterpret_cast<const float*>(palette + o[3]));
      const __m512 x =
        _mm512_fmadd_ps(_mm512_set1_ps(w[1]), j1, _mm512_mul_ps(_mm512_set1_ps(w[0]), j0));
      const __m512 y =
        _mm512_fmadd_ps(_mm512_set1_ps(w[3]), j3, _mm512_mul_ps(_mm512_set1_ps(w[2]), j2));
      sum = s == 0 ? _mm512_add_ps(x, y) : _mm512_add_ps(sum, _mm512_add_ps(x, y));
    }
    r[v] = sum;
  }
  __m256 lo[8], hi[8];
  for (int v = 0; v < 8; ++v)
  {
    lo[v] = _mm512_castps512_ps256(r[v]);
    hi[v] = _mm512_extractf32x8_ps(r[v], 1);
  }
  Transpose8x8(lo);
  Transpose8x8(hi);
  for (int e = 0; e < 8; ++e)
  {
    b[e] = lo[e];
  }
  for (int e = 0; e < 4; ++e)
  {
    b[8 + e] = hi[e];
  }
  const __mmask8 zero = in.Zero;
  if (zero)
  {
    // Rest position: the identity about the origin c, so its translation is c.
    for (int e = 0; e < 12; ++e)
    {
      const float id = (e == 0 || e == 5 || e == 10) ? 1.0f
        : e == 3                                     ? c.Centre[0]
        : e == 7                                     ? c.Centre[1]
        : e == 11                                    ? c.Centre[2]
                                                     : 0.0f;
      b[e] = _mm256_mask_mov_ps(b[e], zero, _mm256_set1_ps(id));
    }
  }
  return zero;
}

// 8 interleaved xyz float vectors to x, y, z across the vertices, and back.
ARMATURE_TARGET_AVX512 inline void Load3(const float* p, __m256& x, __m256& y, __m256& z)
{
  const __m512 a = _mm512_loadu_ps(p);
  const __m512 b = _mm512_castps256_ps512(_mm256_loadu_ps(p + 16));
  const __m512i ix = _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m512i iy = _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m512i iz = _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 0, 0, 0, 0, 0, 0, 0, 0);
  x = _mm512_castps512_ps256(_mm512_permutex2var_ps(a, ix, b));
  y = _mm512_castps512_ps256(_mm512_permutex2var_ps(a, iy, b));
  z = _mm512_castps512_ps256(_mm512_permutex2var_ps(a, iz, b));
}

ARMATURE_TARGET_AVX512 inline void Store3(float* p, __m256 x, __m256 y, __m256 z)
{
  const __m512 xy = _mm512_insertf32x8(_mm512_castps256_ps512(x), y, 1);
  const __m512 zz = _mm512_castps256_ps512(z);
  const __m512i i0 = _mm512_setr_epi32(0, 8, 16, 1, 9, 17, 2, 10, 18, 3, 11, 19, 4, 12, 20, 5);
  const __m512i i1 = _mm512_setr_epi32(13, 21, 6, 14, 22, 7, 15, 23, 0, 0, 0, 0, 0, 0, 0, 0);
  _mm512_storeu_ps(p, _mm512_permutex2var_ps(xy, i0, zz));
  _mm256_storeu_ps(p + 16, _mm512_castps512_ps256(_mm512_permutex2var_ps(xy, i1, zz)));
}

ARMATURE_TARGET_AVX512 inline void Normalize(__m256& x, __m256& y, __m256& z)
{
  // 1 / sqrt(len2) from the 14-bit estimate and one Newton step (a float ulp or two, where an
  // exact square root and division would cost more than the rest of the transforms).
  const __m256 len2 = _mm256_fmadd_ps(z, z, _mm256_fmadd_ps(y, y, _mm256_mul_ps(x, x)));
  const __mmask8 positive = _mm256_cmp_ps_mask(len2, _mm256_setzero_ps(), _CMP_GT_OQ);
  const __m256 r = _mm256_rsqrt14_ps(len2);
  const __m256 half = _mm256_mul_ps(len2, _mm256_set1_ps(-0.5f));
  const __m256 refined =
    _mm256_mul_ps(r, _mm256_fmadd_ps(_mm256_mul_ps(half, r), r, _mm256_set1_ps(1.5f)));
  const __m256 inv = _mm256_mask_mov_ps(_mm256_set1_ps(1.0f), positive, refined);
  x = _mm256_mul_ps(x, inv);
  y = _mm256_mul_ps(y, inv);
  z = _mm256_mul_ps(z, inv);
}

// Transforms the points, normals and tangents of the 8 vertices at p by their blends b (linear
// blends: the normals by the cofactor).
template <bool Rotations>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Apply(const FastConstants& c,
  const StreamPointers<float>& p,
  const __m256 b[12])
{
  static_assert(!Rotations, "the single-precision blend is linear");
  __m256 x, y, z;
  Load3(p.PointsIn, x, y, z);
  {
    x = _mm256_sub_ps(x, _mm256_set1_ps(c.Centre[0]));
    y = _mm256_sub_ps(y, _mm256_set1_ps(c.Centre[1]));
    z = _mm256_sub_ps(z, _mm256_set1_ps(c.Centre[2]));
    const __m256 px =
      _mm256_fmadd_ps(b[2], z, _mm256_fmadd_ps(b[1], y, _mm256_fmadd_ps(b[0], x, b[3])));
    const __m256 py =
      _mm256_fmadd_ps(b[6], z, _mm256_fmadd_ps(b[5], y, _mm256_fmadd_ps(b[4], x, b[7])));
    const __m256 pz =
      _mm256_fmadd_ps(b[10], z, _mm256_fmadd_ps(b[9], y, _mm256_fmadd_ps(b[8], x, b[11])));
    Store3(p.PointsOut, px, py, pz);
  }
  if (p.NormalsIn)
  {
    Load3(p.NormalsIn, x, y, z);
    const __m256 ax = _mm256_fmsub_ps(b[5], b[10], _mm256_mul_ps(b[9], b[6]));
    const __m256 ay = _mm256_fmsub_ps(b[9], b[2], _mm256_mul_ps(b[1], b[10]));
    const __m256 az = _mm256_fmsub_ps(b[1], b[6], _mm256_mul_ps(b[5], b[2]));
    const __m256 bx = _mm256_fmsub_ps(b[6], b[8], _mm256_mul_ps(b[10], b[4]));
    const __m256 by = _mm256_fmsub_ps(b[10], b[0], _mm256_mul_ps(b[2], b[8]));
    const __m256 bz = _mm256_fmsub_ps(b[2], b[4], _mm256_mul_ps(b[6], b[0]));
    const __m256 cx = _mm256_fmsub_ps(b[4], b[9], _mm256_mul_ps(b[8], b[5]));
    const __m256 cy = _mm256_fmsub_ps(b[8], b[1], _mm256_mul_ps(b[0], b[9]));
    const __m256 cz = _mm256_fmsub_ps(b[0], b[5], _mm256_mul_ps(b[4], b[1]));
    const __m256 det =
      _mm256_fmadd_ps(b[8], az, _mm256_fmadd_ps(b[4], ay, _mm256_mul_ps(b[0], ax)));
    const __mmask8 flip = _mm256_cmp_ps_mask(det, _mm256_setzero_ps(), _CMP_LT_OQ);
    const __m256 sign = _mm256_set1_ps(-0.0f);
    __m256 nx = _mm256_fmadd_ps(cx, z, _mm256_fmadd_ps(bx, y, _mm256_mul_ps(ax, x)));
    __m256 ny = _mm256_fmadd_ps(cy, z, _mm256_fmadd_ps(by, y, _mm256_mul_ps(ay, x)));
    __m256 nz = _mm256_fmadd_ps(cz, z, _mm256_fmadd_ps(bz, y, _mm256_mul_ps(az, x)));
    nx = _mm256_mask_xor_ps(nx, flip, nx, sign);
    ny = _mm256_mask_xor_ps(ny, flip, ny, sign);
    nz = _mm256_mask_xor_ps(nz, flip, nz, sign);
    Normalize(nx, ny, nz);
    Store3(p.NormalsOut, nx, ny, nz);
  }
  if (p.TangentsIn)
  {
    __m512d w = _mm512_setzero_pd();
    if (c.TangentComponents == 4)
    {
      __m512d dx, dy, dz;
      simd::avx512::Load4(p.TangentsIn, dx, dy, dz, w); // exact: float -> double -> float
      x = _mm512_cvtpd_ps(dx);
      y = _mm512_cvtpd_ps(dy);
      z = _mm512_cvtpd_ps(dz);
    }
    else
    {
      Load3(p.TangentsIn, x, y, z);
    }
    __m256 tx = _mm256_fmadd_ps(b[2], z, _mm256_fmadd_ps(b[1], y, _mm256_mul_ps(b[0], x)));
    __m256 ty = _mm256_fmadd_ps(b[6], z, _mm256_fmadd_ps(b[5], y, _mm256_mul_ps(b[4], x)));
    __m256 tz = _mm256_fmadd_ps(b[10], z, _mm256_fmadd_ps(b[9], y, _mm256_mul_ps(b[8], x)));
    Normalize(tx, ty, tz);
    if (c.TangentComponents == 4)
    {
      simd::avx512::Store4(
        p.TangentsOut, _mm512_cvtps_pd(tx), _mm512_cvtps_pd(ty), _mm512_cvtps_pd(tz), w);
    }
    else
    {
      Store3(p.TangentsOut, tx, ty, tz);
    }
  }
}

// The single-precision blend for the shared block loop (ArmatureSkinningDriver.h, included
// here once more with 8 float vertices a group: its padded partial groups and block loop).
struct Kernel
{
  using Prepared = PreparedGroup;
  static constexpr bool SpecialisesSets = true;
  static constexpr bool Rotations = false;

  template <std::size_t Sets, class J, class W>
  ARMATURE_TARGET_AVX512 __attribute__((always_inline)) static void PrepareGroup(
    const FastConstants& c,
    const InfluencePointers<J, W>& p,
    Prepared& out)
  {
    Prepare<Sets>(c, p, out);
  }

  template <std::size_t Sets>
  ARMATURE_TARGET_AVX512 static __mmask8 Blend(const FastConstants& c,
    const Prepared& in,
    __m256 b[12])
  {
    return BlendGroup<Sets>(c, in, b);
  }
};

constexpr std::size_t GroupSize = 8;
using Vector = __m256;
#define ARMATURE_DRIVER_TARGET ARMATURE_TARGET_AVX512
#include "ArmatureSkinningDriver.h"
#undef ARMATURE_DRIVER_TARGET

// Whether the job's SharedInfluences were prepared from its influences.
bool SharedInfluencesMatch(const SkinningJob& job)
{
  const PreparedInfluences* p = job.SharedInfluences;
  if (!p || !p->Data || p->NumberOfVertices != job.NumberOfVertices ||
    p->NumberOfJoints != job.Palette.size() || p->NormalizeWeights != job.NormalizeWeights ||
    p->Sets.size() != job.Influences.size())
  {
    return false;
  }
  for (std::size_t s = 0; s < p->Sets.size(); ++s)
  {
    const InfluenceSet& a = p->Sets[s];
    const InfluenceSet& b = job.Influences[s];
    if (a.Joints.data() != b.Joints.data() || a.Joints.size() != b.Joints.size() ||
      a.JointType != b.JointType || a.Weights.data() != b.Weights.data() ||
      a.Weights.size() != b.Weights.size() || a.WeightType != b.WeightType ||
      a.Components != b.Components)
    {
      return false;
    }
  }
  return true;
}

// Float streams only (the precision rule admits float data), so not RunKernel, which
// instantiates the block loop for double streams too.
std::size_t Run(const SkinningJob& job, const FastConstants& c, std::size_t begin, std::size_t end)
{
  const PrepareBlockFunction<PreparedGroup> prepare = SelectPrepareBlock<Kernel>(job);
  const InfluenceArrays arrays = MakeInfluenceArrays(job);
  const StreamPointers<float> streams = MakeStreamPointers<float>(job);
  const PreparedGroup* cached = SharedInfluencesMatch(job)
    ? static_cast<const PreparedGroup*>(job.SharedInfluences->Data)
    : nullptr;
  switch (c.NumberOfSets)
  {
    case 1:
      return RunBlocks<Kernel, 1>(c, prepare, arrays, streams, begin, end, cached);
    case 2:
      return RunBlocks<Kernel, 2>(c, prepare, arrays, streams, begin, end, cached);
    default:
      return RunBlocks<Kernel, 0>(c, prepare, arrays, streams, begin, end, cached);
  }
}

// All of the job's groups, for PrepareInfluences; false when they are not needed (the job
// cannot take the single-precision blend) or too many.
bool PrepareAll(const SkinningJob& job, PreparedInfluences& out)
{
  const std::size_t n = job.NumberOfVertices;
  if (!SingleEligible(job, job.SelectedKernel()) || n == 0 ||
    n > SkinningJob::MaxSharedInfluenceVertices)
  {
    return false;
  }
  const std::size_t groups = (n + GroupSize - 1) / GroupSize;
  static_assert(alignof(PreparedGroup) == 64, "groups on cache lines");
  out.Storage.resize((groups * sizeof(PreparedGroup) + 64) / sizeof(double));
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(out.Storage.data());
  auto* first = reinterpret_cast<PreparedGroup*>(
    reinterpret_cast<char*>(out.Storage.data()) + (64 - at % 64) % 64);
  FastConstants c;
  c.NumberOfJoints = static_cast<std::uint32_t>(job.Palette.size());
  c.NumberOfSets = job.Influences.size();
  c.Normalize = job.NormalizeWeights;
  const PrepareBlockFunction<PreparedGroup> prepare = SelectPrepareBlock<Kernel>(job);
  const InfluenceArrays arrays = MakeInfluenceArrays(job);
  for (std::size_t v = 0; v < n; v += BlockVertices)
  {
    prepare(c, arrays, v, std::min(BlockVertices, n - v), first + v / GroupSize);
  }
  out.Data = first;
  return true;
}

} // namespace single

#endif // ARMATURE_SKINNING_X86

} // namespace

std::string SkinningJob::Validate() const
{
  std::string e = skinning::ValidateVertexInputs(
    this->NumberOfVertices, this->Influences, this->Points, this->Normals, this->Tangents);
  if (e.empty() && this->Palette.empty())
  {
    e = "the palette is empty";
  }
  if (e.empty() && !this->Palette.data())
  {
    e = "the palette is null but has " + std::to_string(this->Palette.size()) + " joints";
  }
  if (e.empty() && !this->PointBounds.empty() && this->PointBounds.size() != 6)
  {
    e = "the point bounds have " + std::to_string(this->PointBounds.size()) +
      " values; they need 6 (xmin, xmax, ymin, ymax, zmin, zmax) or none";
  }
  return e;
}

SkinningKernel SkinningJob::SelectedKernel() const
{
  return skinning::SelectKernel(this->Kernel, FastEligible(*this));
}

SkinningPrecision SkinningJob::SelectedPrecision() const
{
  return PrecisionOf(*this, this->SelectedKernel());
}

void SkinningJob::SinglePrecisionBound(double& bound, double& diagonal) const
{
  float centre[3];
  PrecisionBound(*this, bound, diagonal, centre);
}

void SkinningJob::PreparePalette(PreparedPalette& out)
{
  this->Prepared = nullptr;
  const SkinningKernel kernel = this->SelectedKernel();
  if (kernel == SkinningKernel::Reference)
  {
    return;
  }
  // One pass computes the bound and lays out the float palette; the double layout replaces it
  // when the bound refuses single precision.
  const float* layout = SingleEligible(*this, kernel)
    ? LayOutSingleIfAdmitted(*this, out.Centre, out.Storage)
    : nullptr;
  if (layout)
  {
    // Data points at the float layout inside the double storage (read back as floats).
    // cppcheck-suppress invalidPointerCast
    out.Data = reinterpret_cast<const double*>(layout);
    out.Precision = SkinningPrecision::Single;
  }
  else
  {
    out.Data = LayOutPalette(this->Palette, out.Storage);
    out.Precision = SkinningPrecision::Double;
    std::fill(out.Centre, out.Centre + 3, 0.0f);
  }
  out.Source = this->Palette.data();
  out.NumberOfJoints = this->Palette.size();
  this->Prepared = &out;
}

void SkinningJob::PrepareInfluences(PreparedInfluences& out)
{
  this->SharedInfluences = nullptr;
  out.Data = nullptr;
  out.Sets.assign(this->Influences.begin(), this->Influences.end());
  out.NumberOfVertices = this->NumberOfVertices;
  out.NumberOfJoints = this->Palette.size();
  out.NormalizeWeights = this->NormalizeWeights;
#if ARMATURE_SKINNING_X86
  if (single::PrepareAll(*this, out))
  {
    this->SharedInfluences = &out;
    return;
  }
#endif
  out.Storage.clear();
}

bool SkinningJob::Run(std::size_t* zeroWeightVertices) const
{
  return skinning::RunValidated(*this, zeroWeightVertices);
}

std::size_t SkinningJob::Run(std::size_t begin, std::size_t end) const
{
  assert(this->Validate().empty() && "SkinningJob::Run(begin, end) requires a valid job");
  end = std::min(end, this->NumberOfVertices);
  if (begin >= end)
  {
    return 0;
  }
  switch (this->SelectedKernel())
  {
#if ARMATURE_SKINNING_X86
    case SkinningKernel::AVX2:
      return simd::avx2::RunKernel<avx2::LinearKernel>(*this, MakeFastConstants(*this), begin, end);
    case SkinningKernel::AVX512:
      if (PrecisionOf(*this, SkinningKernel::AVX512) == SkinningPrecision::Single)
      {
        return single::Run(*this, MakeSingleConstants(*this), begin, end);
      }
      return simd::avx512::RunKernel<avx512::LinearKernel>(
        *this, MakeFastConstants(*this), begin, end);
#endif
    default:
      return RunTyped<double>(*this, this->Palette.data(), begin, end);
  }
}

InfluenceReport CheckInfluences(Span<const InfluenceSet> sets,
  std::size_t numberOfVertices,
  std::size_t numberOfJoints)
{
  InfluenceReport report;
  for (std::size_t s = 0; s < sets.size() && report.Error.empty(); ++s)
  {
    report.Error = skinning::CheckInfluenceSet(sets[s], s, numberOfVertices);
  }
  if (!report.Error.empty())
  {
    return report;
  }
  std::vector<double> sums(numberOfVertices, 0.0);
  for (std::size_t s = 0; s < sets.size() && report.Error.empty(); ++s)
  {
    const InfluenceSet& set = sets[s];
    const int c = set.Components;
    WithType(set.JointType,
      [&](auto jt)
      {
        using J = decltype(jt);
        WithRealType(set.WeightType,
          [&](auto wt)
          {
            using W = decltype(wt);
            const J* joints = simd::Typed<J>(set.Joints);
            const W* weights = simd::Typed<W>(set.Weights);
            for (std::size_t v = 0; v < numberOfVertices; ++v)
            {
              for (int k = 0; k < c; ++k)
              {
                const double w = static_cast<double>(weights[v * c + k]);
                const J j = joints[v * c + k];
                if (!std::isfinite(w) || w < 0.0)
                {
                  std::ostringstream os;
                  os << "vertex " << v << " has weight " << w << " (WEIGHTS_" << s << " component "
                     << k << "); weights must be finite and non-negative";
                  report.Error = os.str();
                  return;
                }
                if (w != 0.0 && static_cast<std::uint64_t>(j) >= numberOfJoints)
                {
                  std::ostringstream os;
                  os << "vertex " << v << " references joint index " << +j << " (JOINTS_" << s
                     << " component " << k << ") but the skeleton has " << numberOfJoints
                     << " joints";
                  report.Error = os.str();
                  return;
                }
                sums[v] += w;
              }
            }
          });
      });
  }
  if (report.Error.empty())
  {
    for (double sum : sums)
    {
      report.ZeroWeightVertices += sum == 0.0 ? 1 : 0;
      report.NonUnitWeightVertices += (sum != 0.0 && std::abs(sum - 1.0) > 1e-3) ? 1 : 0;
    }
  }
  return report;
}

} // namespace armature
