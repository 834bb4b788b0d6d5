#include "SkinningJob.h"

#include "ArmatureSkinningSimd.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <type_traits>

namespace armature
{

std::size_t ScalarSize(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int8:
    case ScalarType::UInt8:
      return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16:
      return 2;
    case ScalarType::Int32:
    case ScalarType::UInt32:
    case ScalarType::Float32:
      return 4;
    default:
      return 8;
  }
}

namespace
{

using simd::FastConstants;
using simd::FastPointers;
using simd::IsInteger;
using simd::IsReal;
using simd::MakeFastPointers;
using simd::MaxFastSets;
using simd::SkinPartial;
using simd::WithFastTypes;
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
void Accumulate(const InfluenceSet& set, std::size_t first, std::size_t count,
  const Affine34<Real>* palette, std::size_t numberOfJoints, Chunk<Real>& chunk)
{
  const int c = set.Components;
  const J* joints = static_cast<const J*>(set.Joints) + first * c;
  const W* weights = static_cast<const W*>(set.Weights) + first * c;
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
void ApplyPoints(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinPoint(chunk.Blend[v].m, in + 3 * v, out + 3 * v);
  }
}

template <class T, class Real>
void ApplyNormals(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const T* in = static_cast<const T*>(s.In) + 3 * first;
  T* out = static_cast<T*>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinNormal(chunk.Blend[v].m, in + 3 * v, out + 3 * v);
  }
}

template <class T, class Real>
void ApplyTangents(const VertexStream& s, std::size_t first, std::size_t count, const Chunk<Real>& chunk)
{
  const int c = s.Components;
  const T* in = static_cast<const T*>(s.In) + c * first;
  T* out = static_cast<T*>(s.Out) + c * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    SkinTangent(chunk.Blend[v].m, in + c * v, out + c * v, c);
  }
}

template <class Real>
std::size_t RunTyped(const SkinningJob& job, const Affine34<Real>* palette, std::size_t begin,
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
      WithType(set.JointType, [&](auto j) {
        using J = decltype(j);
        WithRealType(set.WeightType, [&](auto w) {
          using W = decltype(w);
          Accumulate<J, W, Real>(set, first, count, palette, numberOfJoints, chunk);
        });
      });
    }
    zero += FinishBlend(count, job.NormalizeWeights, chunk);
    WithRealType(job.Points.Type, [&](auto t) {
      ApplyPoints<decltype(t), Real>(job.Points, first, count, chunk);
    });
    if (job.Normals.In)
    {
      WithRealType(job.Normals.Type, [&](auto t) {
        ApplyNormals<decltype(t), Real>(job.Normals, first, count, chunk);
      });
    }
    if (job.Tangents.In)
    {
      WithRealType(job.Tangents.Type, [&](auto t) {
        ApplyTangents<decltype(t), Real>(job.Tangents, first, count, chunk);
      });
    }
  }
  return zero;
}

std::string CheckStream(const VertexStream& s, const char* what, bool tangent)
{
  if (!s.Out)
  {
    return std::string(what) + " has no output array";
  }
  if (!IsReal(s.Type))
  {
    return std::string(what) + " must be float or double";
  }
  if (s.Components != 3 && !(tangent && s.Components == 4))
  {
    return std::string(what) + (tangent ? " must have 3 or 4 components" : " must have 3 components");
  }
  return std::string();
}

// ---------------------------------------------------------------------------------------------
// SIMD kernels for the common layout (see the header's "fast-path jobs"): one pass over the
// vertices, without the chunk buffer and without per-vertex type switches; everything in
// double precision like the reference, with fused multiply-adds.
//
// Vertices go in groups of 4 (AVX2) or 8 (AVX-512) vectors lanes, one vertex per lane. Per group:
//  1. Prepare (done one group ahead): per set, the 16 or 32 joint indices and weights are loaded
//     as vectors; an influence is kept when its weight is non-zero (NaN kept, as the reference
//     keeps it) and its index < #J (unsigned); rejected ones get weight +0 and the padded
//     palette's all-zero joint #J, so they add exactly nothing and their index is never used
//     to read. The byte offsets and weights (in double) go to a small buffer: the blend reads
//     each weight as a broadcast memory operand (load unit) instead of shuffling it out of a
//     vector (the shuffle unit is the busy one; that alone was a third of the time), and
//     preparing a group ahead keeps those loads from waiting on the stores. The weight sums are
//     formed as the reference forms them: ((w0 + w1) + w2) + w3 per set, sets in order.
//  2. Blend: per vertex, the 3 rows of each influence's joint (128-byte stride, 64-byte
//     aligned: no load splits a cache line) are accumulated with one FMA per row (AVX-512:
//     rows 0-1 as one 8-double vector and row 2) -- the palette stays in L1.
//  3. The blended rows are transposed in registers so that each of the 12 entries is one vector
//     across the group's vertices, normalised by 1 / sum (exact division; vertices whose
//     weights are all zero get the identity).
//  4. Apply: positions, normals (cofactor with the det sign, renormalised by an exact square
//     root and division) and tangents (w copied) are deinterleaved with shuffles, transformed
//     across the group's vertices, rounded once, reinterleaved and stored.
// Non-temporal stores were measured and left out: on this kind of machine they were slower
// than plain stores even for 96 MB of output. Partial groups at the ends of a range go through
// small zero-padded copies with the same code, so a vertex's result never depends on how the
// vertex range was split.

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

// The influences of a group, read and checked one group ahead of its blend (as in the
// AVX-512 kernel: the blend broadcasts the weights from memory in the load unit).
struct Prepared
{
  alignas(32) std::uint32_t Offsets[MaxFastSets][16]; ///< bytes in the padded palette
  alignas(32) double Weights[MaxFastSets][16];        ///< rejected influences: +0
  __m256d Total;                                     ///< weight sums of the 4 vertices
};

template <std::size_t Sets, class J, class W, class T>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline void Prepare(
  const FastConstants& c, const FastPointers<J, W, T>& p, Prepared& out)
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
    total = _mm256_add_pd(
      total, _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(w[0], w[1]), w[2]), w[3]));
  }
  out.Total = total;
}

// Blends the 4 vertices prepared in `in` into b (entry e of their blended, normalised 3x4
// matrices). Returns the zero-sum mask (bit v: vertex v keeps its rest position).
template <std::size_t Sets>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline int Blend(
  const FastConstants& c, const Prepared& in, __m256d b[12])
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

// One group of 4 (the partial groups at the ends of a range).
template <class J, class W, class T>
struct GroupFunction
{
  ARMATURE_TARGET_AVX2 std::size_t operator()(
    const FastConstants& c, const FastPointers<J, W, T>& p) const
  {
    Prepared prepared;
    Prepare<0>(c, p, prepared);
    __m256d b[12];
    const int zero = Blend<0>(c, prepared, b);
    Apply(c, p, b);
    return Count(zero);
  }
};

// Whole groups [v, end), end - v a multiple of 4, each prepared one group ahead.
template <std::size_t Sets, class J, class W, class T>
ARMATURE_TARGET_AVX2 std::size_t RunGroups(const FastConstants& c,
  const FastPointers<J, W, T>& base, std::size_t v, std::size_t end)
{
  const int tc = c.TangentComponents;
  const std::size_t sets = Sets ? Sets : c.NumberOfSets;
  std::size_t zero = 0;
  Prepared prepared[2];
  if (v < end)
  {
    Prepare<Sets>(c, base.At(v, sets, tc), prepared[0]);
  }
  for (int i = 0; v < end; v += 4, i ^= 1)
  {
    if (v + 4 < end)
    {
      Prepare<Sets>(c, base.At(v + 4, sets, tc), prepared[i ^ 1]);
    }
    __m256d b[12];
    zero += Count(Blend<Sets>(c, prepared[i], b));
    Apply(c, base.At(v, sets, tc), b);
  }
  return zero;
}

template <class J, class W, class T>
ARMATURE_TARGET_AVX2 std::size_t Run(const SkinningJob& job, std::size_t begin, std::size_t end)
{
  const FastConstants c = MakeFastConstants(job);
  const FastPointers<J, W, T> base = MakeFastPointers<J, W, T>(job);
  std::size_t zero = 0;
  std::size_t v = begin;
  const std::size_t head = std::min(end, (begin + 3) & ~std::size_t(3));
  if (v < head)
  {
    zero += SkinPartial<4>(
      c, base.At(v, c.NumberOfSets, c.TangentComponents), head - v, GroupFunction<J, W, T>());
    v = head;
  }
  const std::size_t tail = v + (end - v) / 4 * 4;
  switch (c.NumberOfSets)
  {
    case 1:
      zero += RunGroups<1>(c, base, v, tail);
      break;
    case 2:
      zero += RunGroups<2>(c, base, v, tail);
      break;
    default:
      zero += RunGroups<0>(c, base, v, tail);
  }
  v = tail;
  if (v < end)
  {
    zero += SkinPartial<4>(
      c, base.At(v, c.NumberOfSets, c.TangentComponents), end - v, GroupFunction<J, W, T>());
  }
  return zero;
}

} // namespace avx2


#define ARMATURE_TARGET_AVX512                                                                     \
  __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")))

namespace avx512
{

// 16 joint indices (4 vertices) as 32-bit lanes (unsigned 32-bit ones keep their bits).
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::uint8_t* j)
{
  return _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(j)));
}
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::int8_t* j)
{
  return _mm512_cvtepi8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(j)));
}
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::uint16_t* j)
{
  return _mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(j)));
}
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::int16_t* j)
{
  return _mm512_cvtepi16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(j)));
}
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::int32_t* j)
{
  return _mm512_loadu_si512(j);
}
ARMATURE_TARGET_AVX512 inline __m512i Joints16(const std::uint32_t* j)
{
  return _mm512_loadu_si512(j);
}

// 16 weights (4 vertices) in double, 2 vertices per vector; returns the non-zero mask
// (unordered: a NaN weight is kept, as the reference keeps it).
ARMATURE_TARGET_AVX512 inline __mmask16 Weights16(const float* w, __m512d& lo, __m512d& hi)
{
  const __m512 f = _mm512_loadu_ps(w);
  lo = _mm512_cvtps_pd(_mm512_castps512_ps256(f));
  hi = _mm512_cvtps_pd(_mm512_extractf32x8_ps(f, 1));
  return _mm512_cmp_ps_mask(f, _mm512_setzero_ps(), _CMP_NEQ_UQ);
}
ARMATURE_TARGET_AVX512 inline __mmask16 Weights16(const double* w, __m512d& lo, __m512d& hi)
{
  lo = _mm512_loadu_pd(w);
  hi = _mm512_loadu_pd(w + 8);
  const unsigned a = _mm512_cmp_pd_mask(lo, _mm512_setzero_pd(), _CMP_NEQ_UQ);
  const unsigned b = _mm512_cmp_pd_mask(hi, _mm512_setzero_pd(), _CMP_NEQ_UQ);
  return static_cast<__mmask16>(a | (b << 8));
}

ARMATURE_TARGET_AVX512 inline void Store(float* p, __m512 v)
{
  _mm512_storeu_ps(p, v);
}
ARMATURE_TARGET_AVX512 inline void Store(float* p, __m256 v)
{
  _mm256_storeu_ps(p, v);
}
ARMATURE_TARGET_AVX512 inline void Store(double* p, __m512d v)
{
  _mm512_storeu_pd(p, v);
}

// 8 interleaved xyz vectors to x, y, z across the vertices (double), and back.
ARMATURE_TARGET_AVX512 inline void Load3(const float* p, __m512d& x, __m512d& y, __m512d& z)
{
  const __m512 a = _mm512_loadu_ps(p);                            // floats 0..15
  const __m512 b = _mm512_castps256_ps512(_mm256_loadu_ps(p + 16)); // floats 16..23
  const __m512i ix = _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m512i iy = _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m512i iz = _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 0, 0, 0, 0, 0, 0, 0, 0);
  x = _mm512_cvtps_pd(_mm512_castps512_ps256(_mm512_permutex2var_ps(a, ix, b)));
  y = _mm512_cvtps_pd(_mm512_castps512_ps256(_mm512_permutex2var_ps(a, iy, b)));
  z = _mm512_cvtps_pd(_mm512_castps512_ps256(_mm512_permutex2var_ps(a, iz, b)));
}

ARMATURE_TARGET_AVX512 inline void Store3(float* p, __m512d x, __m512d y, __m512d z)
{
  const __m512 xy =
    _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(x)), _mm512_cvtpd_ps(y), 1);
  const __m512 zz = _mm512_castps256_ps512(_mm512_cvtpd_ps(z));
  // x_v at v, y_v at 8 + v, z_v at 16 + v.
  const __m512i i0 = _mm512_setr_epi32(0, 8, 16, 1, 9, 17, 2, 10, 18, 3, 11, 19, 4, 12, 20, 5);
  const __m512i i1 = _mm512_setr_epi32(13, 21, 6, 14, 22, 7, 15, 23, 0, 0, 0, 0, 0, 0, 0, 0);
  Store(p, _mm512_permutex2var_ps(xy, i0, zz));
  Store(p + 16, _mm512_castps512_ps256(_mm512_permutex2var_ps(xy, i1, zz)));
}

ARMATURE_TARGET_AVX512 inline void Load3(const double* p, __m512d& x, __m512d& y, __m512d& z)
{
  const __m512d a = _mm512_loadu_pd(p);
  const __m512d b = _mm512_loadu_pd(p + 8);
  const __m512d c = _mm512_loadu_pd(p + 16);
  x = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b), 0xC0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 2, 5), c);
  y = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b), 0xE0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 3, 6), c);
  z = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b), 0xE0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 4, 7), c);
}

ARMATURE_TARGET_AVX512 inline void Store3(double* p, __m512d x, __m512d y, __m512d z)
{
  // x_v at v, y_v at 8 + v of (x, y); then z where it belongs.
  const __m512d a = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), y), 0x24,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0), z);
  const __m512d b = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), y), 0x49,
    _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0), z);
  const __m512d c = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), y), 0x92,
    _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7), z);
  Store(p, a);
  Store(p + 8, b);
  Store(p + 16, c);
}

// 8 xyzw vectors (tangents): w is carried as raw bits and stored back unchanged.
ARMATURE_TARGET_AVX512 inline void Load4(
  const float* p, __m512d& x, __m512d& y, __m512d& z, __m512d& w)
{
  const __m512 a = _mm512_loadu_ps(p);
  const __m512 b = _mm512_loadu_ps(p + 16);
  const __m512i i = _mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m512i one = _mm512_set1_epi32(1);
  const __m512 xf = _mm512_permutex2var_ps(a, i, b);
  const __m512 yf = _mm512_permutex2var_ps(a, _mm512_add_epi32(i, one), b);
  const __m512 zf = _mm512_permutex2var_ps(a, _mm512_add_epi32(i, _mm512_add_epi32(one, one)), b);
  const __m512 wf = _mm512_permutex2var_ps(a, _mm512_add_epi32(i, _mm512_set1_epi32(3)), b);
  x = _mm512_cvtps_pd(_mm512_castps512_ps256(xf));
  y = _mm512_cvtps_pd(_mm512_castps512_ps256(yf));
  z = _mm512_cvtps_pd(_mm512_castps512_ps256(zf));
  w = _mm512_castps_pd(wf); // the low 8 floats
}

ARMATURE_TARGET_AVX512 inline void Store4(
  float* p, __m512d x, __m512d y, __m512d z, __m512d w)
{
  const __m512 xy =
    _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(x)), _mm512_cvtpd_ps(y), 1);
  const __m512 zw = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(z)),
    _mm512_castps512_ps256(_mm512_castpd_ps(w)), 1);
  // x_v at v, y_v at 8 + v of xy; z_v at 16 + v, w_v at 24 + v of zw.
  const __m512i i0 = _mm512_setr_epi32(0, 8, 16, 24, 1, 9, 17, 25, 2, 10, 18, 26, 3, 11, 19, 27);
  const __m512i i1 = _mm512_add_epi32(i0, _mm512_set1_epi32(4));
  Store(p, _mm512_permutex2var_ps(xy, i0, zw));
  Store(p + 16, _mm512_permutex2var_ps(xy, i1, zw));
}

ARMATURE_TARGET_AVX512 inline __m512d Gather4(
  __m512d a, __m512d b, __m512d c, __m512d d, int component)
{
  // Component `component` of the 8 xyzw vectors a (vertices 0, 1), b (2, 3), c, d.
  const __m512i i = _mm512_add_epi64(
    _mm512_setr_epi64(0, 4, 8, 12, 0, 4, 8, 12), _mm512_set1_epi64(component));
  return _mm512_mask_blend_pd(0xF0, _mm512_permutex2var_pd(a, i, b), _mm512_permutex2var_pd(c, i, d));
}

ARMATURE_TARGET_AVX512 inline void Load4(
  const double* p, __m512d& x, __m512d& y, __m512d& z, __m512d& w)
{
  const __m512d a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8), c = _mm512_loadu_pd(p + 16),
                d = _mm512_loadu_pd(p + 24);
  x = Gather4(a, b, c, d, 0);
  y = Gather4(a, b, c, d, 1);
  z = Gather4(a, b, c, d, 2);
  w = Gather4(a, b, c, d, 3);
}

ARMATURE_TARGET_AVX512 inline void Store4(
  double* p, __m512d x, __m512d y, __m512d z, __m512d w)
{
  // Output vector q holds vertices 2q, 2q+1: (x y z w x y z w).
  for (int q = 0; q < 4; ++q)
  {
    const __m512i ixy = _mm512_add_epi64(
      _mm512_setr_epi64(0, 8, 0, 0, 1, 9, 0, 0), _mm512_set1_epi64(2 * q));
    const __m512i izw = _mm512_add_epi64(
      _mm512_setr_epi64(0, 0, 0, 8, 0, 0, 1, 9), _mm512_set1_epi64(2 * q));
    const __m512d v = _mm512_mask_blend_pd(0xCC, _mm512_permutex2var_pd(x, ixy, y),
      _mm512_permutex2var_pd(z, izw, w));
    Store(p + 8 * q, v);
  }
}

ARMATURE_TARGET_AVX512 inline void Normalize(__m512d& x, __m512d& y, __m512d& z)
{
  const __m512d len2 = _mm512_fmadd_pd(z, z, _mm512_fmadd_pd(y, y, _mm512_mul_pd(x, x)));
  const __m512d one = _mm512_set1_pd(1.0);
  const __mmask8 positive = _mm512_cmp_pd_mask(len2, _mm512_setzero_pd(), _CMP_GT_OQ);
  const __m512d inv = _mm512_mask_div_pd(one, positive, one, _mm512_sqrt_pd(len2));
  x = _mm512_mul_pd(x, inv);
  y = _mm512_mul_pd(y, inv);
  z = _mm512_mul_pd(z, inv);
}

// In-register 8x8 transpose: r[v] holds entries 0..7 of vertex v; afterwards r[e] holds entry
// e of the 8 vertices.
ARMATURE_TARGET_AVX512 inline void Transpose8(__m512d r[8])
{
  __m512d u[8], s[8];
  for (int i = 0; i < 4; ++i)
  {
    u[2 * i] = _mm512_unpacklo_pd(r[2 * i], r[2 * i + 1]);     // e0 e2 e4 e6 of v, v+1
    u[2 * i + 1] = _mm512_unpackhi_pd(r[2 * i], r[2 * i + 1]); // e1 e3 e5 e7
  }
  // s[0] = (01:e0, 01:e4, 23:e0, 23:e4), s[1] = (01:e2, 01:e6, 23:e2, 23:e6), s[2], s[3] for
  // e1/e5, e3/e7; s[4..7] the same for vertices 4..7.
  for (int h = 0; h < 2; ++h)
  {
    s[4 * h] = _mm512_shuffle_f64x2(u[4 * h], u[4 * h + 2], 0x88);
    s[4 * h + 1] = _mm512_shuffle_f64x2(u[4 * h], u[4 * h + 2], 0xDD);
    s[4 * h + 2] = _mm512_shuffle_f64x2(u[4 * h + 1], u[4 * h + 3], 0x88);
    s[4 * h + 3] = _mm512_shuffle_f64x2(u[4 * h + 1], u[4 * h + 3], 0xDD);
  }
  r[0] = _mm512_shuffle_f64x2(s[0], s[4], 0x88);
  r[4] = _mm512_shuffle_f64x2(s[0], s[4], 0xDD);
  r[2] = _mm512_shuffle_f64x2(s[1], s[5], 0x88);
  r[6] = _mm512_shuffle_f64x2(s[1], s[5], 0xDD);
  r[1] = _mm512_shuffle_f64x2(s[2], s[6], 0x88);
  r[5] = _mm512_shuffle_f64x2(s[2], s[6], 0xDD);
  r[3] = _mm512_shuffle_f64x2(s[3], s[7], 0x88);
  r[7] = _mm512_shuffle_f64x2(s[3], s[7], 0xDD);
}

// r[v] (4 entries of vertex v, v = 0..7) to out[e] (entry e of the 8 vertices, e = 0..3).
ARMATURE_TARGET_AVX512 inline void Transpose8x4(const __m256d r[8], __m512d out[4])
{
  __m512d lo[2], hi[2];
  for (int h = 0; h < 2; ++h)
  {
    // (v, v+1) pairs 4h..4h+3: e0 e2 pairs and e1 e3 pairs, two pairs of vertices per vector.
    const __m256d l0 = _mm256_unpacklo_pd(r[4 * h], r[4 * h + 1]);     // a0 b0 a2 b2
    const __m256d h0 = _mm256_unpackhi_pd(r[4 * h], r[4 * h + 1]);     // a1 b1 a3 b3
    const __m256d l1 = _mm256_unpacklo_pd(r[4 * h + 2], r[4 * h + 3]); // c0 d0 c2 d2
    const __m256d h1 = _mm256_unpackhi_pd(r[4 * h + 2], r[4 * h + 3]); // c1 d1 c3 d3
    lo[h] = _mm512_insertf64x4(_mm512_castpd256_pd512(l0), l1, 1); // ab:e0 ab:e2 cd:e0 cd:e2
    hi[h] = _mm512_insertf64x4(_mm512_castpd256_pd512(h0), h1, 1); // ab:e1 ab:e3 cd:e1 cd:e3
  }
  out[0] = _mm512_shuffle_f64x2(lo[0], lo[1], 0x88);
  out[2] = _mm512_shuffle_f64x2(lo[0], lo[1], 0xDD);
  out[1] = _mm512_shuffle_f64x2(hi[0], hi[1], 0x88);
  out[3] = _mm512_shuffle_f64x2(hi[0], hi[1], 0xDD);
}

// The influences of a group, read and checked one group ahead of its blend: the offsets and
// weights go through memory (the blend broadcasts each weight straight from it in the load
// unit, and extracting them from vectors would load the shuffle unit, the scarce one), and
// preparing the next group while this one blends keeps those loads from waiting on the stores.
struct Prepared
{
  alignas(64) std::uint32_t Offsets[MaxFastSets][32]; ///< bytes in the padded palette
  alignas(64) double Weights[MaxFastSets][32];        ///< rejected influences: +0
  __m512d Total;                                     ///< weight sums of the 8 vertices
};

template <std::size_t Sets, class J, class W, class T>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Prepare(
  const FastConstants& c, const FastPointers<J, W, T>& p, Prepared& out)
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
    total = _mm512_add_pd(
      total, _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(w0, w1), w2), w3));
  }
  out.Total = total;
}

// Blends the 8 vertices prepared in `in`: b[e] = entry e of their blended (and, with
// NormalizeWeights, normalised) 3x4 matrices. Returns the mask of the vertices whose weights
// are all zero (their b is the identity). Sets: the number of influence sets when known at
// compile time (1, 2), else 0 (c.NumberOfSets).
template <std::size_t Sets>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline __mmask8 Blend(
  const FastConstants& c, const Prepared& in, __m512d b[12])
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

// Transforms the points, normals and tangents of the 8 vertices at p by their blends b.
template <class J, class W, class T>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Apply(
  const FastConstants& c, const FastPointers<J, W, T>& p, const __m512d b[12])
{
  const __m512d zero = _mm512_setzero_pd();
  __m512d x, y, z;
  Load3(p.PointsIn, x, y, z);
  {
    const __m512d px = _mm512_add_pd(
      _mm512_fmadd_pd(b[2], z, _mm512_fmadd_pd(b[1], y, _mm512_mul_pd(b[0], x))), b[3]);
    const __m512d py = _mm512_add_pd(
      _mm512_fmadd_pd(b[6], z, _mm512_fmadd_pd(b[5], y, _mm512_mul_pd(b[4], x))), b[7]);
    const __m512d pz = _mm512_add_pd(
      _mm512_fmadd_pd(b[10], z, _mm512_fmadd_pd(b[9], y, _mm512_mul_pd(b[8], x))), b[11]);
    Store3(p.PointsOut, px, py, pz);
  }
  if (p.NormalsIn)
  {
    Load3(p.NormalsIn, x, y, z);
    // Cofactor columns c1 x c2, c2 x c0, c0 x c1 of the linear part (columns c_i = b[i], b[4+i],
    // b[8+i]).
    const __m512d ax = _mm512_fmsub_pd(b[5], b[10], _mm512_mul_pd(b[9], b[6]));
    const __m512d ay = _mm512_fmsub_pd(b[9], b[2], _mm512_mul_pd(b[1], b[10]));
    const __m512d az = _mm512_fmsub_pd(b[1], b[6], _mm512_mul_pd(b[5], b[2]));
    const __m512d bx = _mm512_fmsub_pd(b[6], b[8], _mm512_mul_pd(b[10], b[4]));
    const __m512d by = _mm512_fmsub_pd(b[10], b[0], _mm512_mul_pd(b[2], b[8]));
    const __m512d bz = _mm512_fmsub_pd(b[2], b[4], _mm512_mul_pd(b[6], b[0]));
    const __m512d cx = _mm512_fmsub_pd(b[4], b[9], _mm512_mul_pd(b[8], b[5]));
    const __m512d cy = _mm512_fmsub_pd(b[8], b[1], _mm512_mul_pd(b[0], b[9]));
    const __m512d cz = _mm512_fmsub_pd(b[0], b[5], _mm512_mul_pd(b[4], b[1]));
    const __m512d det =
      _mm512_fmadd_pd(b[8], az, _mm512_fmadd_pd(b[4], ay, _mm512_mul_pd(b[0], ax)));
    const __mmask8 flip = _mm512_cmp_pd_mask(det, zero, _CMP_LT_OQ);
    const __m512d sign = _mm512_set1_pd(-0.0);
    __m512d nx = _mm512_fmadd_pd(cx, z, _mm512_fmadd_pd(bx, y, _mm512_mul_pd(ax, x)));
    __m512d ny = _mm512_fmadd_pd(cy, z, _mm512_fmadd_pd(by, y, _mm512_mul_pd(ay, x)));
    __m512d nz = _mm512_fmadd_pd(cz, z, _mm512_fmadd_pd(bz, y, _mm512_mul_pd(az, x)));
    nx = _mm512_mask_xor_pd(nx, flip, nx, sign);
    ny = _mm512_mask_xor_pd(ny, flip, ny, sign);
    nz = _mm512_mask_xor_pd(nz, flip, nz, sign);
    Normalize(nx, ny, nz);
    Store3(p.NormalsOut, nx, ny, nz);
  }
  if (p.TangentsIn)
  {
    __m512d w = zero;
    if (c.TangentComponents == 4)
    {
      Load4(p.TangentsIn, x, y, z, w);
    }
    else
    {
      Load3(p.TangentsIn, x, y, z);
    }
    __m512d tx = _mm512_fmadd_pd(b[2], z, _mm512_fmadd_pd(b[1], y, _mm512_mul_pd(b[0], x)));
    __m512d ty = _mm512_fmadd_pd(b[6], z, _mm512_fmadd_pd(b[5], y, _mm512_mul_pd(b[4], x)));
    __m512d tz = _mm512_fmadd_pd(b[10], z, _mm512_fmadd_pd(b[9], y, _mm512_mul_pd(b[8], x)));
    Normalize(tx, ty, tz);
    if (c.TangentComponents == 4)
    {
      Store4(p.TangentsOut, tx, ty, tz, w);
    }
    else
    {
      Store3(p.TangentsOut, tx, ty, tz);
    }
  }
}

inline std::size_t Count(__mmask8 m)
{
  return static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(m)));
}

// One group of 8 (the partial groups at the ends of a range).
template <class J, class W, class T>
struct GroupFunction
{
  ARMATURE_TARGET_AVX512 std::size_t operator()(
    const FastConstants& c, const FastPointers<J, W, T>& p) const
  {
    Prepared prepared;
    Prepare<0>(c, p, prepared);
    __m512d b[12];
    const __mmask8 zero = Blend<0>(c, prepared, b);
    Apply(c, p, b);
    return Count(zero);
  }
};

// Whole groups [v, end), end - v a multiple of 8.
template <std::size_t Sets, class J, class W, class T>
ARMATURE_TARGET_AVX512 std::size_t RunGroups(const FastConstants& c,
  const FastPointers<J, W, T>& base, std::size_t v, std::size_t end)
{
  const int tc = c.TangentComponents;
  const std::size_t sets = Sets ? Sets : c.NumberOfSets;
  std::size_t zero = 0;
  Prepared prepared[2];
  if (v < end)
  {
    Prepare<Sets>(c, base.At(v, sets, tc), prepared[0]);
  }
  for (int i = 0; v < end; v += 8, i ^= 1)
  {
    if (v + 8 < end)
    {
      Prepare<Sets>(c, base.At(v + 8, sets, tc), prepared[i ^ 1]);
    }
    __m512d b[12];
    zero += Count(Blend<Sets>(c, prepared[i], b));
    Apply(c, base.At(v, sets, tc), b);
  }
  return zero;
}

template <class J, class W, class T>
ARMATURE_TARGET_AVX512 std::size_t Run(const SkinningJob& job, std::size_t begin, std::size_t end)
{
  const FastConstants c = MakeFastConstants(job);
  const FastPointers<J, W, T> base = MakeFastPointers<J, W, T>(job);
  const int tc = c.TangentComponents;
  std::size_t zero = 0;
  std::size_t v = begin;
  const std::size_t head = std::min(end, (begin + 7) & ~std::size_t(7));
  if (v < head)
  {
    zero += SkinPartial<8>(c, base.At(v, c.NumberOfSets, tc), head - v, GroupFunction<J, W, T>());
    v = head;
  }
  const std::size_t tail = v + (end - v) / 8 * 8;
  switch (c.NumberOfSets)
  {
    case 1:
      zero += RunGroups<1>(c, base, v, tail);
      break;
    case 2:
      zero += RunGroups<2>(c, base, v, tail);
      break;
    default:
      zero += RunGroups<0>(c, base, v, tail);
  }
  v = tail;
  if (v < end)
  {
    zero += SkinPartial<8>(c, base.At(v, c.NumberOfSets, tc), end - v, GroupFunction<J, W, T>());
  }
  return zero;
}

} // namespace avx512

bool CpuHasAvx512()
{
  static const bool has = __builtin_cpu_supports("avx512f") &&
    __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
    __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("fma");
  return has;
}

#endif // ARMATURE_SKINNING_X86

} // namespace

namespace simd
{

SkinningKernel EnvironmentKernel()
{
  static const SkinningKernel kernel = [] {
    const char* e = std::getenv("ARMATURE_SKINNING_KERNEL");
    const std::string name = e ? e : "";
    for (SkinningKernel k :
      { SkinningKernel::Reference, SkinningKernel::AVX2, SkinningKernel::AVX512 })
    {
      if (name == SkinningKernelName(k))
      {
        return k;
      }
    }
    return SkinningKernel::Auto;
  }();
  return kernel;
}

#if ARMATURE_SKINNING_X86
bool CpuHasAvx2()
{
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}
#endif

} // namespace simd

std::string SkinningJob::Validate() const
{
  if (!this->Points.In)
  {
    return "no points to skin";
  }
  std::string e = CheckStream(this->Points, "points", false);
  if (e.empty() && this->Normals.In)
  {
    e = CheckStream(this->Normals, "normals", false);
  }
  if (e.empty() && this->Tangents.In)
  {
    e = CheckStream(this->Tangents, "tangents", true);
  }
  if (!e.empty())
  {
    return e;
  }
  if (this->Palette.empty())
  {
    return "the palette is empty";
  }
  for (std::size_t s = 0; s < this->Influences.size(); ++s)
  {
    const InfluenceSet& set = this->Influences[s];
    if ((!set.Joints || !set.Weights) && this->NumberOfVertices > 0)
    {
      return "influence set " + std::to_string(s) + " has no joint or weight array";
    }
    if (!IsInteger(set.JointType))
    {
      return "joint indices of influence set " + std::to_string(s) + " must be integers";
    }
    if (!IsReal(set.WeightType))
    {
      return "weights of influence set " + std::to_string(s) + " must be float or double";
    }
    if (set.Components < 1)
    {
      return "influence set " + std::to_string(s) + " has no components";
    }
  }
  return std::string();
}

SkinningKernel SkinningJob::SelectedKernel() const
{
  const SkinningKernel requested =
    this->Kernel == SkinningKernel::Auto ? simd::EnvironmentKernel() : this->Kernel;
  if (requested == SkinningKernel::Reference || !FastEligible(*this))
  {
    return SkinningKernel::Reference;
  }
  if (requested != SkinningKernel::Auto && IsSkinningKernelAvailable(requested))
  {
    return requested;
  }
  for (SkinningKernel k : { SkinningKernel::AVX512, SkinningKernel::AVX2 })
  {
    if (IsSkinningKernelAvailable(k))
    {
      return k;
    }
  }
  return SkinningKernel::Reference;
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

std::size_t SkinningJob::Run(std::size_t begin, std::size_t end) const
{
  if (begin >= end)
  {
    return 0;
  }
  switch (this->SelectedKernel())
  {
#if ARMATURE_SKINNING_X86
    case SkinningKernel::AVX2:
      return WithFastTypes(*this, [&](auto j, auto w, auto t) {
        return avx2::Run<decltype(j), decltype(w), decltype(t)>(*this, begin, end);
      });
    case SkinningKernel::AVX512:
      return WithFastTypes(*this, [&](auto j, auto w, auto t) {
        return avx512::Run<decltype(j), decltype(w), decltype(t)>(*this, begin, end);
      });
#endif
    default:
      return RunTyped<double>(*this, this->Palette.data(), begin, end);
  }
}

bool IsSkinningKernelAvailable(SkinningKernel kernel)
{
  switch (kernel)
  {
    case SkinningKernel::Auto:
    case SkinningKernel::Reference:
      return true;
#if ARMATURE_SKINNING_X86
    case SkinningKernel::AVX2:
      return simd::CpuHasAvx2();
    case SkinningKernel::AVX512:
      return CpuHasAvx512();
#endif
    default:
      return false;
  }
}

const char* SkinningKernelName(SkinningKernel kernel)
{
  switch (kernel)
  {
    case SkinningKernel::Reference:
      return "reference";
    case SkinningKernel::AVX2:
      return "avx2";
    case SkinningKernel::AVX512:
      return "avx512";
    default:
      return "auto";
  }
}

InfluenceReport CheckInfluences(
  Span<const InfluenceSet> sets, std::size_t numberOfVertices, std::size_t numberOfJoints)
{
  InfluenceReport report;
  std::vector<double> sums(numberOfVertices, 0.0);
  for (std::size_t s = 0; s < sets.size() && report.Error.empty(); ++s)
  {
    const InfluenceSet& set = sets[s];
    const int c = set.Components;
    WithType(set.JointType, [&](auto jt) {
      using J = decltype(jt);
      WithRealType(set.WeightType, [&](auto wt) {
        using W = decltype(wt);
        const J* joints = static_cast<const J*>(set.Joints);
        const W* weights = static_cast<const W*>(set.Weights);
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
