// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkinningJob.h"

#include "ArmatureSkinningSimd.h"
#include "SkinningJobCommon.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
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
//  4. Apply: positions, normals (cofactor with the det sign, renormalised by an exact square
//     root and division) and tangents (w copied) are deinterleaved with shuffles, transformed
//     across the group's vertices, rounded once, reinterleaved and stored.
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

// The job's prepared palette when it matches, else a per-thread copy made now.
const char* PaddedPalette(const SkinningJob& job)
{
  const PreparedPalette* p = job.Prepared;
  if (p && p->Data && p->Source == job.Palette.data() && p->NumberOfJoints == job.Palette.size())
  {
    return reinterpret_cast<const char*>(p->Data);
  }
  thread_local std::vector<double> storage;
  return reinterpret_cast<const char*>(LayOutPalette(job.Palette, storage));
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

  template <class J, class W>
  ARMATURE_TARGET_AVX2 static void PrepareGroups(const FastConstants& c,
    const InfluencePointers<J, W>& p,
    std::size_t groups,
    Prepared* out)
  {
    switch (c.NumberOfSets)
    {
      case 1:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<1>(c, p.At(4 * g, 1), out[g]);
        }
        break;
      case 2:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<2>(c, p.At(4 * g, 2), out[g]);
        }
        break;
      default:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<0>(c, p.At(4 * g, c.NumberOfSets), out[g]);
        }
    }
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

  template <class J, class W>
  ARMATURE_TARGET_AVX512 static void PrepareGroups(const FastConstants& c,
    const InfluencePointers<J, W>& p,
    std::size_t groups,
    Prepared* out)
  {
    switch (c.NumberOfSets)
    {
      case 1:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<1>(c, p.At(8 * g, 1), out[g]);
        }
        break;
      case 2:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<2>(c, p.At(8 * g, 2), out[g]);
        }
        break;
      default:
        for (std::size_t g = 0; g < groups; ++g)
        {
          Prepare<0>(c, p.At(8 * g, c.NumberOfSets), out[g]);
        }
    }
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
  return e;
}

SkinningKernel SkinningJob::SelectedKernel() const
{
  return skinning::SelectKernel(this->Kernel, FastEligible(*this));
}

void SkinningJob::PreparePalette(PreparedPalette& out)
{
  this->Prepared = nullptr;
  if (this->SelectedKernel() == SkinningKernel::Reference)
  {
    return;
  }
  out.Data = LayOutPalette(this->Palette, out.Storage);
  out.Source = this->Palette.data();
  out.NumberOfJoints = this->Palette.size();
  this->Prepared = &out;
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
