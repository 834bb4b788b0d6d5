// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the pieces the SIMD skinning kernels share (SkinningJob's linear
// blend, DualQuaternionSkinningJob's dual quaternions): the "fast-path" layout test, typed
// pointers, the zero-padded partial groups at the ends of a range, and the AVX2 helpers that
// deinterleave, transform and store vertex streams, and their AVX-512 counterparts. Not installed,
// no VTK, no GLM.
#ifndef ArmatureSkinningSimd_h
#define ArmatureSkinningSimd_h

#include "SkinningJob.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define ARMATURE_SKINNING_X86 1
#include <immintrin.h>
#else
#define ARMATURE_SKINNING_X86 0
#endif

namespace armature
{
namespace simd
{

inline bool IsInteger(ScalarType t)
{
  return t != ScalarType::Float32 && t != ScalarType::Float64;
}

inline bool IsReal(ScalarType t)
{
  return t == ScalarType::Float32 || t == ScalarType::Float64;
}

// Calls f(T{}) with the C++ type of t.
template <class F>
inline void WithType(ScalarType t, F&& f)
{
  switch (t)
  {
    case ScalarType::Int8:
      f(std::int8_t{});
      break;
    case ScalarType::UInt8:
      f(std::uint8_t{});
      break;
    case ScalarType::Int16:
      f(std::int16_t{});
      break;
    case ScalarType::UInt16:
      f(std::uint16_t{});
      break;
    case ScalarType::Int32:
      f(std::int32_t{});
      break;
    case ScalarType::UInt32:
      f(std::uint32_t{});
      break;
    case ScalarType::Int64:
      f(std::int64_t{});
      break;
    case ScalarType::UInt64:
      f(std::uint64_t{});
      break;
    case ScalarType::Float32:
      f(float{});
      break;
    case ScalarType::Float64:
      f(double{});
      break;
  }
}

template <class F>
inline void WithRealType(ScalarType t, F&& f)
{
  if (t == ScalarType::Float32)
  {
    f(float{});
  }
  else
  {
    f(double{});
  }
}

// The elements of a raw array (its type checked by Validate).
template <class T>
inline const T* Typed(ConstBytes b)
{
  return reinterpret_cast<const T*>(b.data());
}
template <class T>
inline T* Typed(MutableBytes b)
{
  return reinterpret_cast<T*>(b.data());
}

constexpr std::size_t MaxFastSets = 4;
constexpr std::size_t MaxFastJoints = std::size_t(1) << 24;

inline bool IsFastJointType(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int8:
    case ScalarType::UInt8:
    case ScalarType::Int16:
    case ScalarType::UInt16:
    case ScalarType::Int32:
    case ScalarType::UInt32:
      return true;
    default:
      return false;
  }
}
// The layout the SIMD kernels handle (see SkinningJob.h, "fast-path jobs"), for any job type
// with SkinningJob's Influences / Points / Normals / Tangents members.
template <class Job>
bool FastLayoutEligible(const Job& job, std::size_t numberOfJoints)
{
  const std::size_t numberOfSets = job.Influences.size();
  if (numberOfSets == 0 || numberOfSets > MaxFastSets || numberOfJoints == 0 ||
    numberOfJoints >= MaxFastJoints)
  {
    return false;
  }
  const InfluenceSet& first = job.Influences[0];
  if (!IsFastJointType(first.JointType) || !IsReal(first.WeightType))
  {
    return false;
  }
  for (const InfluenceSet& set : job.Influences)
  {
    if (set.Components != 4 || set.JointType != first.JointType ||
      set.WeightType != first.WeightType || !set.Joints.data() || !set.Weights.data())
    {
      return false;
    }
  }
  const VertexStream& p = job.Points;
  if (!p.In.data() || !p.Out.data() || !IsReal(p.Type) || p.Components != 3)
  {
    return false;
  }
  if (job.Normals.Present() &&
    (!job.Normals.Out.data() || job.Normals.Type != p.Type || job.Normals.Components != 3))
  {
    return false;
  }
  if (job.Tangents.Present() &&
    (!job.Tangents.Out.data() || job.Tangents.Type != p.Type ||
      (job.Tangents.Components != 3 && job.Tangents.Components != 4)))
  {
    return false;
  }
  return true;
}

// Calls f(J{}, W{}) with the joint and weight types of a fast-path job; returns its result.
// The kernels instantiate only their influence-preparing step for these 12 pairs; the blend
// and the streams (the bulk of the code) depend on the streams' type alone.
template <class Job, class F>
auto WithInfluenceTypes(const Job& job, F&& f) -> decltype(f(std::uint8_t{}, float{}))
{
  decltype(f(std::uint8_t{}, float{})) result{};
  const InfluenceSet& set = job.Influences[0];
  WithType(set.JointType,
    [&](auto j)
    {
      using J = decltype(j);
      if constexpr (std::is_integral<J>::value && sizeof(J) <= 4)
      {
        WithRealType(set.WeightType, [&](auto w) { result = f(j, w); });
      }
    });
  return result;
}

// The influence arrays of a fast-path job, untyped: what the kernels pass to the
// influence-preparing step chosen for their types.
struct InfluenceArrays
{
  const void* Joints[MaxFastSets] = {};
  const void* Weights[MaxFastSets] = {};
};

template <class Job>
InfluenceArrays MakeInfluenceArrays(const Job& job)
{
  InfluenceArrays a;
  for (std::size_t s = 0; s < job.Influences.size(); ++s)
  {
    a.Joints[s] = job.Influences[s].Joints.data();
    a.Weights[s] = job.Influences[s].Weights.data();
  }
  return a;
}

// Typed influence pointers, offset to one vertex.
template <class J, class W>
struct InfluencePointers
{
  const J* Joints[MaxFastSets] = {};
  const W* Weights[MaxFastSets] = {};

  static InfluencePointers From(const InfluenceArrays& a, std::size_t v, std::size_t numberOfSets)
  {
    InfluencePointers r;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      r.Joints[s] = static_cast<const J*>(a.Joints[s]) + 4 * v;
      r.Weights[s] = static_cast<const W*>(a.Weights[s]) + 4 * v;
    }
    return r;
  }

  InfluencePointers At(std::size_t v, std::size_t numberOfSets) const
  {
    InfluencePointers r = *this;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      r.Joints[s] += 4 * v;
      r.Weights[s] += 4 * v;
    }
    return r;
  }
};

// Zero-padded copies of the influences of `count` (< N) vertices: a whole group for the
// kernels, whose padding vertices have no weight.
template <std::size_t N, class J, class W>
struct PaddedInfluences
{
  J Joints[MaxFastSets][4 * N] = {};
  W Weights[MaxFastSets][4 * N] = {};

  InfluencePointers<J, W> Copy(const InfluencePointers<J, W>& p,
    std::size_t numberOfSets,
    std::size_t count)
  {
    InfluencePointers<J, W> r;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      std::copy(p.Joints[s], p.Joints[s] + 4 * count, this->Joints[s]);
      std::copy(p.Weights[s], p.Weights[s] + 4 * count, this->Weights[s]);
      r.Joints[s] = this->Joints[s];
      r.Weights[s] = this->Weights[s];
    }
    return r;
  }
};

// Typed stream pointers of a fast-path job (all streams of the points' type T), offset to one
// vertex.
template <class T>
struct StreamPointers
{
  const T* PointsIn = nullptr;
  T* PointsOut = nullptr;
  const T* NormalsIn = nullptr; ///< null: no normals
  T* NormalsOut = nullptr;
  const T* TangentsIn = nullptr; ///< null: no tangents
  T* TangentsOut = nullptr;

  StreamPointers At(std::size_t v, int tangentComponents) const
  {
    StreamPointers r = *this;
    r.PointsIn += 3 * v;
    r.PointsOut += 3 * v;
    if (r.NormalsIn)
    {
      r.NormalsIn += 3 * v;
      r.NormalsOut += 3 * v;
    }
    if (r.TangentsIn)
    {
      r.TangentsIn += tangentComponents * v;
      r.TangentsOut += tangentComponents * v;
    }
    return r;
  }
};

template <class T, class Job>
StreamPointers<T> MakeStreamPointers(const Job& job)
{
  StreamPointers<T> p;
  p.PointsIn = Typed<T>(job.Points.In);
  p.PointsOut = Typed<T>(job.Points.Out);
  if (job.Normals.Present())
  {
    p.NormalsIn = Typed<T>(job.Normals.In);
    p.NormalsOut = Typed<T>(job.Normals.Out);
  }
  if (job.Tangents.Present())
  {
    p.TangentsIn = Typed<T>(job.Tangents.In);
    p.TangentsOut = Typed<T>(job.Tangents.Out);
  }
  return p;
}

// Per-job constants of the SIMD kernels.
struct FastConstants
{
  const char* Palette = nullptr; ///< the padded palette (PaddedPalette), as bytes
  std::uint32_t NumberOfJoints = 0;
  std::size_t NumberOfSets = 0;
  bool Normalize = true;
  int TangentComponents = 3;
  float Centre[3] = { 0, 0, 0 }; ///< single-precision blend: the origin of its palette
  /// Dual quaternions: the palette's hemisphere bits (DualQuaternionPalette::Hemispheres).
  const std::uint64_t* Hemispheres = nullptr;
  std::uint32_t HemisphereWords = 0; ///< words per row
};

// The kernels prepare the influences of this many vertices at a time (a whole number of
// groups of 4 or 8) into a small buffer that stays in L1, through a function chosen once per
// Run for the influence types, then blend and apply the block group by group.
constexpr std::size_t BlockVertices = 32;

// Prepares the influences of vertices [first, first + count) (count <= BlockVertices) into
// ceil(count / group size) prepared groups, the last one zero-padded when partial.
template <class Prepared>
using PrepareBlockFunction = void (*)(const FastConstants& c,
  const InfluenceArrays& arrays,
  std::size_t first,
  std::size_t count,
  Prepared* out);

/// The kernel that ARMATURE_SKINNING_KERNEL names (Auto when unset or unknown); read once.
SkinningKernel EnvironmentKernel();

#if ARMATURE_SKINNING_X86

/// Whether the CPU has AVX2 and FMA (read once).
bool CpuHasAvx2();

#define ARMATURE_TARGET_AVX2 __attribute__((target("avx2,fma")))

namespace avx2
{

ARMATURE_TARGET_AVX2 inline void Transpose4(__m256d& r0, __m256d& r1, __m256d& r2, __m256d& r3)
{
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1); // a0 b0 a2 b2
  const __m256d t1 = _mm256_unpackhi_pd(r0, r1); // a1 b1 a3 b3
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3); // c0 d0 c2 d2
  const __m256d t3 = _mm256_unpackhi_pd(r2, r3); // c1 d1 c3 d3
  r0 = _mm256_permute2f128_pd(t0, t2, 0x20);     // a0 b0 c0 d0
  r1 = _mm256_permute2f128_pd(t1, t3, 0x20);     // a1 b1 c1 d1
  r2 = _mm256_permute2f128_pd(t0, t2, 0x31);     // a2 b2 c2 d2
  r3 = _mm256_permute2f128_pd(t1, t3, 0x31);     // a3 b3 c3 d3
}

// The 4 joint indices of one vertex as int32 (unsigned 32-bit ones keep their bits).
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::uint8_t* j)
{
  std::int32_t x;
  std::memcpy(&x, j, 4);
  return _mm_cvtepu8_epi32(_mm_cvtsi32_si128(x));
}
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::int8_t* j)
{
  std::int32_t x;
  std::memcpy(&x, j, 4);
  return _mm_cvtepi8_epi32(_mm_cvtsi32_si128(x));
}
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::uint16_t* j)
{
  return _mm_cvtepu16_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(j)));
}
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::int16_t* j)
{
  return _mm_cvtepi16_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(j)));
}
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::int32_t* j)
{
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(j));
}
ARMATURE_TARGET_AVX2 inline __m128i Joints4(const std::uint32_t* j)
{
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(j));
}

// One vertex's 4 weights in double with the rejected influences zeroed; `valid` (in: the
// joint-range mask, out: the influence mask) has one 32-bit lane per influence.
ARMATURE_TARGET_AVX2 inline __m256d MaskedWeights4(const float* w, __m128i& valid)
{
  const __m128 wf = _mm_loadu_ps(w);
  // cmpneq is unordered: a NaN weight is kept, as the reference keeps it.
  valid = _mm_and_si128(valid, _mm_castps_si128(_mm_cmpneq_ps(wf, _mm_setzero_ps())));
  return _mm256_and_pd(_mm256_cvtps_pd(wf), _mm256_castsi256_pd(_mm256_cvtepi32_epi64(valid)));
}
ARMATURE_TARGET_AVX2 inline __m256d MaskedWeights4(const double* w, __m128i& valid)
{
  const __m256d wd = _mm256_loadu_pd(w);
  const __m256d nonZero = _mm256_cmp_pd(wd, _mm256_setzero_pd(), _CMP_NEQ_UQ);
  const __m256d valid64 = _mm256_and_pd(nonZero, _mm256_castsi256_pd(_mm256_cvtepi32_epi64(valid)));
  valid = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
    _mm256_castpd_si256(valid64), _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6)));
  return _mm256_and_pd(wd, valid64);
}

ARMATURE_TARGET_AVX2 inline void Store(float* p, __m128 v)
{
  _mm_storeu_ps(p, v);
}

ARMATURE_TARGET_AVX2 inline void Store(double* p, __m256d v)
{
  _mm256_storeu_pd(p, v);
}

// 4 interleaved xyz vectors to x, y, z across the vertices, and back.
ARMATURE_TARGET_AVX2 inline void Load3(const float* p, __m256d& x, __m256d& y, __m256d& z)
{
  const __m128 a = _mm_loadu_ps(p);                                   // x0 y0 z0 x1
  const __m128 b = _mm_loadu_ps(p + 4);                               // y1 z1 x2 y2
  const __m128 c = _mm_loadu_ps(p + 8);                               // z2 x3 y3 z3
  const __m128 bc = _mm_shuffle_ps(b, c, _MM_SHUFFLE(0, 1, 0, 2));    // b2 . c1 .
  const __m128 xf = _mm_shuffle_ps(a, bc, _MM_SHUFFLE(2, 0, 3, 0));   // a0 a3 b2 c1
  const __m128 ab = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 0, 1));    // a1 . b0 .
  const __m128 bc2 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3));   // b3 . c2 .
  const __m128 yf = _mm_shuffle_ps(ab, bc2, _MM_SHUFFLE(2, 0, 2, 0)); // a1 b0 b3 c2
  const __m128 ab2 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2));   // a2 . b1 .
  const __m128 cc = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 0, 0));    // c0 . c3 .
  const __m128 zf = _mm_shuffle_ps(ab2, cc, _MM_SHUFFLE(2, 0, 2, 0)); // a2 b1 c0 c3
  x = _mm256_cvtps_pd(xf);
  y = _mm256_cvtps_pd(yf);
  z = _mm256_cvtps_pd(zf);
}

ARMATURE_TARGET_AVX2 inline void Store3(float* p, __m256d x, __m256d y, __m256d z)
{
  const __m128 xf = _mm256_cvtpd_ps(x);
  const __m128 yf = _mm256_cvtpd_ps(y);
  const __m128 zf = _mm256_cvtpd_ps(z);
  const __m128 xy0 = _mm_unpacklo_ps(xf, yf);                         // x0 y0 x1 y1
  const __m128 zx0 = _mm_shuffle_ps(zf, xf, _MM_SHUFFLE(1, 1, 0, 0)); // z0 . x1 .
  const __m128 a = _mm_shuffle_ps(xy0, zx0, _MM_SHUFFLE(2, 0, 1, 0)); // x0 y0 z0 x1
  const __m128 yz1 = _mm_shuffle_ps(yf, zf, _MM_SHUFFLE(1, 1, 1, 1)); // y1 . z1 .
  const __m128 xy2 = _mm_unpackhi_ps(xf, yf);                         // x2 y2 x3 y3
  const __m128 b = _mm_shuffle_ps(yz1, xy2, _MM_SHUFFLE(1, 0, 2, 0)); // y1 z1 x2 y2
  const __m128 zx2 = _mm_shuffle_ps(zf, xf, _MM_SHUFFLE(3, 3, 2, 2)); // z2 . x3 .
  const __m128 yz3 = _mm_shuffle_ps(yf, zf, _MM_SHUFFLE(3, 3, 3, 3)); // y3 . z3 .
  const __m128 c = _mm_shuffle_ps(zx2, yz3, _MM_SHUFFLE(2, 0, 2, 0)); // z2 x3 y3 z3
  Store(p, a);
  Store(p + 4, b);
  Store(p + 8, c);
}

ARMATURE_TARGET_AVX2 inline void Load3(const double* p, __m256d& x, __m256d& y, __m256d& z)
{
  const __m256d a = _mm256_loadu_pd(p);                  // x0 y0 z0 x1
  const __m256d b = _mm256_loadu_pd(p + 4);              // y1 z1 x2 y2
  const __m256d c = _mm256_loadu_pd(p + 8);              // z2 x3 y3 z3
  const __m256d l1 = _mm256_permute2f128_pd(a, b, 0x30); // x0 y0 x2 y2
  const __m256d l2 = _mm256_permute2f128_pd(a, c, 0x21); // z0 x1 z2 x3
  const __m256d l3 = _mm256_permute2f128_pd(b, c, 0x30); // y1 z1 y3 z3
  x = _mm256_shuffle_pd(l1, l2, 0xA);
  y = _mm256_shuffle_pd(l1, l3, 0x5);
  z = _mm256_shuffle_pd(l2, l3, 0xA);
}

ARMATURE_TARGET_AVX2 inline void Store3(double* p, __m256d x, __m256d y, __m256d z)
{
  const __m256d l1 = _mm256_shuffle_pd(x, y, 0x0);    // x0 y0 x2 y2
  const __m256d l2 = _mm256_shuffle_pd(z, x, 0xA);    // z0 x1 z2 x3
  const __m256d l3 = _mm256_shuffle_pd(y, z, 0xF);    // y1 z1 y3 z3
  Store(p, _mm256_permute2f128_pd(l1, l2, 0x20));     // x0 y0 z0 x1
  Store(p + 4, _mm256_permute2f128_pd(l3, l1, 0x30)); // y1 z1 x2 y2
  Store(p + 8, _mm256_permute2f128_pd(l2, l3, 0x31)); // z2 x3 y3 z3
}

// 4 xyzw vectors (tangents): w is carried as raw bits and stored back unchanged.
ARMATURE_TARGET_AVX2 inline void Load4(const float* p,
  __m256d& x,
  __m256d& y,
  __m256d& z,
  __m256d& w)
{
  __m128 r0 = _mm_loadu_ps(p), r1 = _mm_loadu_ps(p + 4), r2 = _mm_loadu_ps(p + 8),
         r3 = _mm_loadu_ps(p + 12);
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  x = _mm256_cvtps_pd(r0);
  y = _mm256_cvtps_pd(r1);
  z = _mm256_cvtps_pd(r2);
  w = _mm256_castps_pd(_mm256_castps128_ps256(r3));
}

ARMATURE_TARGET_AVX2 inline void Store4(float* p, __m256d x, __m256d y, __m256d z, __m256d w)
{
  __m128 r0 = _mm256_cvtpd_ps(x), r1 = _mm256_cvtpd_ps(y), r2 = _mm256_cvtpd_ps(z),
         r3 = _mm256_castps256_ps128(_mm256_castpd_ps(w));
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  Store(p, r0);
  Store(p + 4, r1);
  Store(p + 8, r2);
  Store(p + 12, r3);
}

ARMATURE_TARGET_AVX2 inline void Load4(const double* p,
  __m256d& x,
  __m256d& y,
  __m256d& z,
  __m256d& w)
{
  x = _mm256_loadu_pd(p);
  y = _mm256_loadu_pd(p + 4);
  z = _mm256_loadu_pd(p + 8);
  w = _mm256_loadu_pd(p + 12);
  Transpose4(x, y, z, w);
}

ARMATURE_TARGET_AVX2 inline void Store4(double* p, __m256d x, __m256d y, __m256d z, __m256d w)
{
  Transpose4(x, y, z, w);
  Store(p, x);
  Store(p + 4, y);
  Store(p + 8, z);
  Store(p + 12, w);
}

ARMATURE_TARGET_AVX2 inline void Normalize(__m256d& x, __m256d& y, __m256d& z)
{
  const __m256d len2 = _mm256_fmadd_pd(z, z, _mm256_fmadd_pd(y, y, _mm256_mul_pd(x, x)));
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d inv = _mm256_blendv_pd(one,
    _mm256_div_pd(one, _mm256_sqrt_pd(len2)),
    _mm256_cmp_pd(len2, _mm256_setzero_pd(), _CMP_GT_OQ));
  x = _mm256_mul_pd(x, inv);
  y = _mm256_mul_pd(y, inv);
  z = _mm256_mul_pd(z, inv);
}

// (ox, oy, oz) = the linear part of the blends b applied to (x, y, z): points (before the
// translation), tangents, and the normals of rotations.
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline void
Turn(const __m256d b[12], __m256d x, __m256d y, __m256d z, __m256d& ox, __m256d& oy, __m256d& oz)
{
  ox = _mm256_fmadd_pd(b[2], z, _mm256_fmadd_pd(b[1], y, _mm256_mul_pd(b[0], x)));
  oy = _mm256_fmadd_pd(b[6], z, _mm256_fmadd_pd(b[5], y, _mm256_mul_pd(b[4], x)));
  oz = _mm256_fmadd_pd(b[10], z, _mm256_fmadd_pd(b[9], y, _mm256_mul_pd(b[8], x)));
}

// Transforms the points, normals and tangents of the 4 vertices at p by their blends b.
// Rotations: every blend's linear part is a rotation, which turns normals as its cofactor does
// (the dual-quaternion kernels' rigid blends), so the cofactor and the mirror test are skipped.
template <bool Rotations, class T>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline void Apply(const FastConstants& c,
  const StreamPointers<T>& p,
  const __m256d b[12])
{
  const __m256d zero = _mm256_setzero_pd();
  __m256d x, y, z;
  Load3(p.PointsIn, x, y, z);
  {
    __m256d px, py, pz;
    Turn(b, x, y, z, px, py, pz);
    Store3(p.PointsOut, _mm256_add_pd(px, b[3]), _mm256_add_pd(py, b[7]), _mm256_add_pd(pz, b[11]));
  }
  if (p.NormalsIn)
  {
    Load3(p.NormalsIn, x, y, z);
    __m256d nx, ny, nz;
    if constexpr (Rotations)
    {
      Turn(b, x, y, z, nx, ny, nz);
    }
    else
    {
      // Cofactor columns c1 x c2, c2 x c0, c0 x c1 of the linear part (columns c_i = b[i],
      // b[4+i], b[8+i]).
      const __m256d ax = _mm256_fmsub_pd(b[5], b[10], _mm256_mul_pd(b[9], b[6]));
      const __m256d ay = _mm256_fmsub_pd(b[9], b[2], _mm256_mul_pd(b[1], b[10]));
      const __m256d az = _mm256_fmsub_pd(b[1], b[6], _mm256_mul_pd(b[5], b[2]));
      const __m256d bx = _mm256_fmsub_pd(b[6], b[8], _mm256_mul_pd(b[10], b[4]));
      const __m256d by = _mm256_fmsub_pd(b[10], b[0], _mm256_mul_pd(b[2], b[8]));
      const __m256d bz = _mm256_fmsub_pd(b[2], b[4], _mm256_mul_pd(b[6], b[0]));
      const __m256d cx = _mm256_fmsub_pd(b[4], b[9], _mm256_mul_pd(b[8], b[5]));
      const __m256d cy = _mm256_fmsub_pd(b[8], b[1], _mm256_mul_pd(b[0], b[9]));
      const __m256d cz = _mm256_fmsub_pd(b[0], b[5], _mm256_mul_pd(b[4], b[1]));
      const __m256d det =
        _mm256_fmadd_pd(b[8], az, _mm256_fmadd_pd(b[4], ay, _mm256_mul_pd(b[0], ax)));
      const __m256d flip =
        _mm256_and_pd(_mm256_cmp_pd(det, zero, _CMP_LT_OQ), _mm256_set1_pd(-0.0));
      nx =
        _mm256_xor_pd(_mm256_fmadd_pd(cx, z, _mm256_fmadd_pd(bx, y, _mm256_mul_pd(ax, x))), flip);
      ny =
        _mm256_xor_pd(_mm256_fmadd_pd(cy, z, _mm256_fmadd_pd(by, y, _mm256_mul_pd(ay, x))), flip);
      nz =
        _mm256_xor_pd(_mm256_fmadd_pd(cz, z, _mm256_fmadd_pd(bz, y, _mm256_mul_pd(az, x))), flip);
    }
    Normalize(nx, ny, nz);
    Store3(p.NormalsOut, nx, ny, nz);
  }
  if (p.TangentsIn)
  {
    __m256d w = zero;
    if (c.TangentComponents == 4)
    {
      Load4(p.TangentsIn, x, y, z, w);
    }
    else
    {
      Load3(p.TangentsIn, x, y, z);
    }
    __m256d tx, ty, tz;
    Turn(b, x, y, z, tx, ty, tz);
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

inline std::size_t Count(int bits)
{
  return static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(bits)));
}

constexpr std::size_t GroupSize = 4;
using Vector = __m256d;
#define ARMATURE_DRIVER_TARGET ARMATURE_TARGET_AVX2
#include "ArmatureSkinningDriver.h"
#undef ARMATURE_DRIVER_TARGET

} // namespace avx2

/// Whether the CPU has AVX-512 F, DQ, VL, BW and FMA (read once).
bool CpuHasAvx512();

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
  const __m512 a = _mm512_loadu_ps(p);                              // floats 0..15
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
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b),
    0xC0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 2, 5),
    c);
  y = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b),
    0xE0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 0, 3, 6),
    c);
  z = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b),
    0xE0,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 4, 7),
    c);
}

ARMATURE_TARGET_AVX512 inline void Store3(double* p, __m512d x, __m512d y, __m512d z)
{
  // x_v at v, y_v at 8 + v of (x, y); then z where it belongs.
  const __m512d a = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), y),
    0x24,
    _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0),
    z);
  const __m512d b = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), y),
    0x49,
    _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0),
    z);
  const __m512d c = _mm512_mask_permutexvar_pd(
    _mm512_permutex2var_pd(x, _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), y),
    0x92,
    _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7),
    z);
  Store(p, a);
  Store(p + 8, b);
  Store(p + 16, c);
}

// 8 xyzw vectors (tangents): w is carried as raw bits and stored back unchanged.
ARMATURE_TARGET_AVX512 inline void Load4(const float* p,
  __m512d& x,
  __m512d& y,
  __m512d& z,
  __m512d& w)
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

ARMATURE_TARGET_AVX512 inline void Store4(float* p, __m512d x, __m512d y, __m512d z, __m512d w)
{
  const __m512 xy =
    _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(x)), _mm512_cvtpd_ps(y), 1);
  const __m512 zw = _mm512_insertf32x8(
    _mm512_castps256_ps512(_mm512_cvtpd_ps(z)), _mm512_castps512_ps256(_mm512_castpd_ps(w)), 1);
  // x_v at v, y_v at 8 + v of xy; z_v at 16 + v, w_v at 24 + v of zw.
  const __m512i i0 = _mm512_setr_epi32(0, 8, 16, 24, 1, 9, 17, 25, 2, 10, 18, 26, 3, 11, 19, 27);
  const __m512i i1 = _mm512_add_epi32(i0, _mm512_set1_epi32(4));
  Store(p, _mm512_permutex2var_ps(xy, i0, zw));
  Store(p + 16, _mm512_permutex2var_ps(xy, i1, zw));
}

ARMATURE_TARGET_AVX512 inline __m512d Gather4(__m512d a,
  __m512d b,
  __m512d c,
  __m512d d,
  int component)
{
  // Component `component` of the 8 xyzw vectors a (vertices 0, 1), b (2, 3), c, d.
  const __m512i i =
    _mm512_add_epi64(_mm512_setr_epi64(0, 4, 8, 12, 0, 4, 8, 12), _mm512_set1_epi64(component));
  return _mm512_mask_blend_pd(
    0xF0, _mm512_permutex2var_pd(a, i, b), _mm512_permutex2var_pd(c, i, d));
}

ARMATURE_TARGET_AVX512 inline void Load4(const double* p,
  __m512d& x,
  __m512d& y,
  __m512d& z,
  __m512d& w)
{
  const __m512d a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8), c = _mm512_loadu_pd(p + 16),
                d = _mm512_loadu_pd(p + 24);
  x = Gather4(a, b, c, d, 0);
  y = Gather4(a, b, c, d, 1);
  z = Gather4(a, b, c, d, 2);
  w = Gather4(a, b, c, d, 3);
}

ARMATURE_TARGET_AVX512 inline void Store4(double* p, __m512d x, __m512d y, __m512d z, __m512d w)
{
  // Output vector q holds vertices 2q, 2q+1: (x y z w x y z w).
  for (int q = 0; q < 4; ++q)
  {
    const __m512i ixy =
      _mm512_add_epi64(_mm512_setr_epi64(0, 8, 0, 0, 1, 9, 0, 0), _mm512_set1_epi64(2 * q));
    const __m512i izw =
      _mm512_add_epi64(_mm512_setr_epi64(0, 0, 0, 8, 0, 0, 1, 9), _mm512_set1_epi64(2 * q));
    const __m512d v = _mm512_mask_blend_pd(
      0xCC, _mm512_permutex2var_pd(x, ixy, y), _mm512_permutex2var_pd(z, izw, w));
    Store(p + 8 * q, v);
  }
}

// 1 / sqrt(x) for positive finite x, to a double ulp or two: the 14-bit estimate and two
// Newton steps (an exact square root and division cost several times more per vector).
// 1 / x from the 14-bit estimate and two Newton steps (to about 2^-52).
ARMATURE_TARGET_AVX512 inline __m512d Reciprocal(__m512d x)
{
  const __m512d two = _mm512_set1_pd(2.0);
  const __m512d r = _mm512_rcp14_pd(x);
  const __m512d r1 = _mm512_mul_pd(r, _mm512_fnmadd_pd(x, r, two));
  return _mm512_mul_pd(r1, _mm512_fnmadd_pd(x, r1, two));
}

ARMATURE_TARGET_AVX512 inline __m512d InverseSqrt(__m512d x)
{
  const __m512d half = _mm512_mul_pd(x, _mm512_set1_pd(0.5));
  const __m512d threeHalves = _mm512_set1_pd(1.5);
  __m512d r = _mm512_rsqrt14_pd(x);
  r = _mm512_mul_pd(r, _mm512_fnmadd_pd(_mm512_mul_pd(half, r), r, threeHalves));
  return _mm512_mul_pd(r, _mm512_fnmadd_pd(_mm512_mul_pd(half, r), r, threeHalves));
}

ARMATURE_TARGET_AVX512 inline void Normalize(__m512d& x, __m512d& y, __m512d& z)
{
  const __m512d len2 = _mm512_fmadd_pd(z, z, _mm512_fmadd_pd(y, y, _mm512_mul_pd(x, x)));
  const __m512d one = _mm512_set1_pd(1.0);
  const __mmask8 positive = _mm512_cmp_pd_mask(len2, _mm512_setzero_pd(), _CMP_GT_OQ);
  const __m512d inv = _mm512_mask_mov_pd(one, positive, InverseSqrt(len2));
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
    lo[h] = _mm512_insertf64x4(_mm512_castpd256_pd512(l0), l1, 1);     // ab:e0 ab:e2 cd:e0 cd:e2
    hi[h] = _mm512_insertf64x4(_mm512_castpd256_pd512(h0), h1, 1);     // ab:e1 ab:e3 cd:e1 cd:e3
  }
  out[0] = _mm512_shuffle_f64x2(lo[0], lo[1], 0x88);
  out[2] = _mm512_shuffle_f64x2(lo[0], lo[1], 0xDD);
  out[1] = _mm512_shuffle_f64x2(hi[0], hi[1], 0x88);
  out[3] = _mm512_shuffle_f64x2(hi[0], hi[1], 0xDD);
}

// (ox, oy, oz) = the linear part of the blends b applied to (x, y, z): points (before the
// translation), tangents, and the normals of rotations.
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void
Turn(const __m512d b[12], __m512d x, __m512d y, __m512d z, __m512d& ox, __m512d& oy, __m512d& oz)
{
  ox = _mm512_fmadd_pd(b[2], z, _mm512_fmadd_pd(b[1], y, _mm512_mul_pd(b[0], x)));
  oy = _mm512_fmadd_pd(b[6], z, _mm512_fmadd_pd(b[5], y, _mm512_mul_pd(b[4], x)));
  oz = _mm512_fmadd_pd(b[10], z, _mm512_fmadd_pd(b[9], y, _mm512_mul_pd(b[8], x)));
}

// Transforms the points, normals and tangents of the 8 vertices at p by their blends b.
// Rotations: every blend's linear part is a rotation, which turns normals as its cofactor does
// (the dual-quaternion kernels' rigid blends), so the cofactor and the mirror test are skipped.
template <bool Rotations, class T>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Apply(const FastConstants& c,
  const StreamPointers<T>& p,
  const __m512d b[12])
{
  const __m512d zero = _mm512_setzero_pd();
  __m512d x, y, z;
  Load3(p.PointsIn, x, y, z);
  {
    __m512d px, py, pz;
    Turn(b, x, y, z, px, py, pz);
    Store3(p.PointsOut, _mm512_add_pd(px, b[3]), _mm512_add_pd(py, b[7]), _mm512_add_pd(pz, b[11]));
  }
  if (p.NormalsIn)
  {
    Load3(p.NormalsIn, x, y, z);
    __m512d nx, ny, nz;
    if constexpr (Rotations)
    {
      Turn(b, x, y, z, nx, ny, nz);
    }
    else
    {
      // Cofactor columns c1 x c2, c2 x c0, c0 x c1 of the linear part (columns c_i = b[i],
      // b[4+i], b[8+i]).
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
      nx = _mm512_fmadd_pd(cx, z, _mm512_fmadd_pd(bx, y, _mm512_mul_pd(ax, x)));
      ny = _mm512_fmadd_pd(cy, z, _mm512_fmadd_pd(by, y, _mm512_mul_pd(ay, x)));
      nz = _mm512_fmadd_pd(cz, z, _mm512_fmadd_pd(bz, y, _mm512_mul_pd(az, x)));
      nx = _mm512_mask_xor_pd(nx, flip, nx, sign);
      ny = _mm512_mask_xor_pd(ny, flip, ny, sign);
      nz = _mm512_mask_xor_pd(nz, flip, nz, sign);
    }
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
    __m512d tx, ty, tz;
    Turn(b, x, y, z, tx, ty, tz);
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

constexpr std::size_t GroupSize = 8;
using Vector = __m512d;
#define ARMATURE_DRIVER_TARGET ARMATURE_TARGET_AVX512
#include "ArmatureSkinningDriver.h"
#undef ARMATURE_DRIVER_TARGET

} // namespace avx512

#endif // ARMATURE_SKINNING_X86

} // namespace simd
} // namespace armature

#endif
