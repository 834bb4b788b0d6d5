// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "DualQuaternionSkinningJob.h"

#include "ArmatureSkinningSimd.h"
#include "SkinningJobCommon.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace armature
{

namespace
{

// --- Palette preparation -------------------------------------------------------------------

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: a (row-major) is
// destroyed, d receives the eigenvalues and the columns of v the eigenvectors.
void SymmetricEigen(double a[3][3], double v[3][3], double d[3])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      v[r][c] = r == c ? 1.0 : 0.0;
    }
  }
  for (int sweep = 0; sweep < 64; ++sweep)
  {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-36 * diag || off == 0.0)
    {
      break;
    }
    for (int p = 0; p < 2; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        const double apq = a[p][q];
        if (apq == 0.0)
        {
          continue;
        }
        const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
        const double t =
          (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (int k = 0; k < 3; ++k)
        {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    d[i] = a[i][i];
  }
}

// Any unit vector perpendicular to unit u.
glm::dvec3 Perpendicular(const glm::dvec3& u)
{
  const glm::dvec3 axis = std::abs(u.x) < 0.6
    ? glm::dvec3(1, 0, 0)
    : (std::abs(u.y) < 0.6 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  return glm::normalize(glm::cross(u, axis));
}

// The rotation nearest to a (the orthogonal polar factor, made proper): a = U S V^T by the
// eigen-decomposition of a^T a, R = U V^T, with U's last column flipped when det(U V^T) < 0.
// Rank-deficient a (a bone scaled to zero) completes U by cross products.
glm::dmat3 NearestRotation(const glm::dmat3& a)
{
  const glm::dmat3 ata = glm::transpose(a) * a;
  double m[3][3], v[3][3], d[3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = ata[c][r];
    }
  }
  SymmetricEigen(m, v, d);
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&](int x, int y) { return d[x] > d[y]; });
  glm::dvec3 vc[3];
  double sigma[3];
  for (int i = 0; i < 3; ++i)
  {
    const int k = order[i];
    vc[i] = glm::dvec3(v[0][k], v[1][k], v[2][k]);
    sigma[i] = std::sqrt(std::max(d[k], 0.0));
  }
  // Re-orthonormalise V (Jacobi keeps it orthogonal to rounding).
  vc[0] = glm::normalize(vc[0]);
  vc[1] = glm::normalize(vc[1] - glm::dot(vc[1], vc[0]) * vc[0]);
  vc[2] = glm::cross(vc[0], vc[1]); // det V = +1
  if (!(sigma[0] > 0.0))
  {
    return glm::dmat3(1.0); // the zero matrix: any rotation; take the identity
  }
  const double eps = 1e-12 * sigma[0];
  glm::dvec3 u[3];
  u[0] = glm::normalize(a * vc[0]);
  if (sigma[1] > eps)
  {
    const glm::dvec3 w = a * vc[1];
    u[1] = glm::normalize(w - glm::dot(w, u[0]) * u[0]);
  }
  else
  {
    u[1] = Perpendicular(u[0]);
  }
  u[2] = glm::cross(u[0], u[1]); // det U = det V = +1, so det R = +1
  // R = U V^T = sum_i u_i v_i^T.
  glm::dmat3 r(0.0);
  for (int i = 0; i < 3; ++i)
  {
    r += glm::outerProduct(u[i], vc[i]);
  }
  return r;
}

Affine34<double> Identity34()
{
  Affine34<double> r{};
  r.m[0] = r.m[5] = r.m[10] = 1.0;
  return r;
}

// <a, b> of two real parts, left to right: the one expression every kernel's hemisphere signs
// come from (through Hemispheres, or Opposite without them).
inline double HemisphereDot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// Bit i: HemisphereDot(r, joint i) < 0 for the 64 joints whose components start at x[0],
// x[stride], x[2 stride], x[3 stride].
std::uint64_t HemisphereWord(const double* r, const double* x, std::size_t stride)
{
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < 64; ++i)
  {
    const double b[4] = { x[i], x[stride + i], x[2 * stride + i], x[3 * stride + i] };
    bits |= std::uint64_t(HemisphereDot(r, b) < 0.0) << i;
  }
  return bits;
}

#if ARMATURE_SKINNING_X86
// The same, 4 joints at a time, with HemisphereDot's operations in its order (no fused
// multiply-adds: the same bits).
ARMATURE_TARGET_AVX2 std::uint64_t HemisphereWordAVX2(const double* r,
  const double* x,
  std::size_t stride)
{
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < 64; i += 4)
  {
    const __m256d p0 = _mm256_mul_pd(_mm256_set1_pd(r[0]), _mm256_loadu_pd(x + i));
    const __m256d p1 = _mm256_mul_pd(_mm256_set1_pd(r[1]), _mm256_loadu_pd(x + stride + i));
    const __m256d p2 = _mm256_mul_pd(_mm256_set1_pd(r[2]), _mm256_loadu_pd(x + 2 * stride + i));
    const __m256d p3 = _mm256_mul_pd(_mm256_set1_pd(r[3]), _mm256_loadu_pd(x + 3 * stride + i));
    const __m256d dot = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(p0, p1), p2), p3);
    const int negative = _mm256_movemask_pd(_mm256_cmp_pd(dot, _mm256_setzero_pd(), _CMP_LT_OQ));
    bits |= static_cast<std::uint64_t>(negative) << i;
  }
  return bits;
}
#endif

// --- The kernel ------------------------------------------------------------------------------

using simd::WithRealType;
using simd::WithType;

// As in SkinningJob: influences accumulate chunk by chunk into a small buffer that stays in
// L1, the per-vertex blend is then turned into a 3x4 matrix, and the streams go through it.
constexpr std::size_t ChunkSize = 64;
constexpr std::int64_t NoJoint = -1;
constexpr std::int64_t SeveralJoints = -2;

struct Chunk
{
  double Real[ChunkSize][4];
  double Dual[ChunkSize][4];
  double Stretch[ChunkSize][12];
  double WeightSum[ChunkSize];
  std::int64_t Joint[ChunkSize]; // the single joint, NoJoint or SeveralJoints
  std::size_t First[ChunkSize];  // the joint of the first influence (hemisphere)
  Affine34<double> Blend[ChunkSize];
};

template <class J, class W>
void Accumulate(const InfluenceSet& set,
  std::size_t first,
  std::size_t count,
  const DualQuaternionPalette& palette,
  bool stretch,
  Chunk& chunk)
{
  const int c = set.Components;
  const J* joints = simd::Typed<J>(set.Joints) + first * c;
  const W* weights = simd::Typed<W>(set.Weights) + first * c;
  const std::size_t numberOfJoints = palette.Joints.size();
  for (std::size_t v = 0; v < count; ++v)
  {
    double* real = chunk.Real[v];
    double* dual = chunk.Dual[v];
    for (int k = 0; k < c; ++k)
    {
      const double w = static_cast<double>(weights[v * c + k]);
      const J j = joints[v * c + k];
      if (w == 0.0 || static_cast<std::uint64_t>(j) >= numberOfJoints)
      {
        continue;
      }
      const auto index = static_cast<std::int64_t>(j);
      const DualQuaternionJoint& joint = palette.Joints[static_cast<std::size_t>(index)];
      if (chunk.Joint[v] == NoJoint)
      {
        chunk.Joint[v] = index;
        chunk.First[v] = static_cast<std::size_t>(index);
      }
      else if (chunk.Joint[v] != index)
      {
        chunk.Joint[v] = SeveralJoints;
      }
      const double* r = joint.Real;
      const double sw = palette.Opposite(chunk.First[v], static_cast<std::size_t>(index)) ? -w : w;
      for (int i = 0; i < 4; ++i)
      {
        real[i] += sw * r[i];
        dual[i] += sw * joint.Dual[i];
      }
      if (stretch)
      {
        double* s = chunk.Stretch[v];
        const double* p = joint.Stretch.m;
        for (int i = 0; i < 12; ++i)
        {
          s[i] += w * p[i];
        }
      }
      chunk.WeightSum[v] += w;
    }
  }
}

// Turns each vertex's blend into its 3x4 matrix. Returns the number of unweighted vertices.
std::size_t FinishBlend(std::size_t count,
  const DualQuaternionJoint* palette,
  bool stretch,
  Chunk& chunk)
{
  std::size_t zero = 0;
  for (std::size_t v = 0; v < count; ++v)
  {
    double* b = chunk.Blend[v].m;
    const std::int64_t joint = chunk.Joint[v];
    if (joint == NoJoint)
    {
      chunk.Blend[v] = Identity34();
      ++zero;
      continue;
    }
    if (joint != SeveralJoints)
    {
      chunk.Blend[v] = palette[joint].Matrix;
      continue;
    }
    const double* q = chunk.Real[v];
    const double* e = chunk.Dual[v];
    const double inv = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double x = q[0] * inv, y = q[1] * inv, z = q[2] * inv, w = q[3] * inv;
    const double ex = e[0] * inv, ey = e[1] * inv, ez = e[2] * inv, ew = e[3] * inv;
    // Rotation of the unit quaternion (x, y, z, w), row-major.
    const double r[9] = { 1 - 2 * (y * y + z * z),
      2 * (x * y - w * z),
      2 * (x * z + w * y),
      2 * (x * y + w * z),
      1 - 2 * (x * x + z * z),
      2 * (y * z - w * x),
      2 * (x * z - w * y),
      2 * (y * z + w * x),
      1 - 2 * (x * x + y * y) };
    // Translation 2 (w e_v - e_w q_v + q_v x e_v): exact also when the blended dual part is
    // not orthogonal to the real part (Kavan et al., section 3).
    const double t[3] = { 2 * (w * ex - ew * x + (y * ez - z * ey)),
      2 * (w * ey - ew * y + (z * ex - x * ez)),
      2 * (w * ez - ew * z + (x * ey - y * ex)) };
    if (!stretch)
    {
      for (int row = 0; row < 3; ++row)
      {
        b[4 * row] = r[3 * row];
        b[4 * row + 1] = r[3 * row + 1];
        b[4 * row + 2] = r[3 * row + 2];
        b[4 * row + 3] = t[row];
      }
      continue;
    }
    // [R | t] * K_b, K_b = sum w K / sum w.
    const double is = 1.0 / chunk.WeightSum[v];
    const double* k = chunk.Stretch[v];
    for (int row = 0; row < 3; ++row)
    {
      for (int col = 0; col < 4; ++col)
      {
        b[4 * row + col] =
          (r[3 * row] * k[col] + r[3 * row + 1] * k[4 + col] + r[3 * row + 2] * k[8 + col]) * is +
          (col == 3 ? t[row] : 0.0);
      }
    }
  }
  return zero;
}

template <class T>
void ApplyPoints(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const T* in = simd::Typed<T>(s.In) + 3 * first;
  T* out = simd::Typed<T>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double x = static_cast<double>(in[3 * v]);
    const double y = static_cast<double>(in[3 * v + 1]);
    const double z = static_cast<double>(in[3 * v + 2]);
    out[3 * v] = static_cast<T>(b[0] * x + b[1] * y + b[2] * z + b[3]);
    out[3 * v + 1] = static_cast<T>(b[4] * x + b[5] * y + b[6] * z + b[7]);
    out[3 * v + 2] = static_cast<T>(b[8] * x + b[9] * y + b[10] * z + b[11]);
  }
}

inline void Normalize3(double& x, double& y, double& z)
{
  const double len2 = x * x + y * y + z * z;
  if (len2 > 0.0)
  {
    const double inv = 1.0 / std::sqrt(len2);
    x *= inv;
    y *= inv;
    z *= inv;
  }
}

template <class T>
void ApplyNormals(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const T* in = simd::Typed<T>(s.In) + 3 * first;
  T* out = simd::Typed<T>(s.Out) + 3 * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double c0x = b[0], c0y = b[4], c0z = b[8];
    const double c1x = b[1], c1y = b[5], c1z = b[9];
    const double c2x = b[2], c2y = b[6], c2z = b[10];
    // Cofactor columns c1 x c2, c2 x c0, c0 x c1 (for a rotation: the rotation itself).
    const double ax = c1y * c2z - c1z * c2y, ay = c1z * c2x - c1x * c2z, az = c1x * c2y - c1y * c2x;
    const double bx = c2y * c0z - c2z * c0y, by = c2z * c0x - c2x * c0z, bz = c2x * c0y - c2y * c0x;
    const double cx = c0y * c1z - c0z * c1y, cy = c0z * c1x - c0x * c1z, cz = c0x * c1y - c0y * c1x;
    const double det = c0x * ax + c0y * ay + c0z * az;
    const double sign = det < 0.0 ? -1.0 : 1.0;
    const double x = static_cast<double>(in[3 * v]);
    const double y = static_cast<double>(in[3 * v + 1]);
    const double z = static_cast<double>(in[3 * v + 2]);
    double nx = sign * (ax * x + bx * y + cx * z);
    double ny = sign * (ay * x + by * y + cy * z);
    double nz = sign * (az * x + bz * y + cz * z);
    Normalize3(nx, ny, nz);
    out[3 * v] = static_cast<T>(nx);
    out[3 * v + 1] = static_cast<T>(ny);
    out[3 * v + 2] = static_cast<T>(nz);
  }
}

template <class T>
void ApplyTangents(const VertexStream& s, std::size_t first, std::size_t count, const Chunk& chunk)
{
  const int c = s.Components;
  const T* in = simd::Typed<T>(s.In) + c * first;
  T* out = simd::Typed<T>(s.Out) + c * first;
  for (std::size_t v = 0; v < count; ++v)
  {
    const double* b = chunk.Blend[v].m;
    const double x = static_cast<double>(in[c * v]);
    const double y = static_cast<double>(in[c * v + 1]);
    const double z = static_cast<double>(in[c * v + 2]);
    double tx = b[0] * x + b[1] * y + b[2] * z;
    double ty = b[4] * x + b[5] * y + b[6] * z;
    double tz = b[8] * x + b[9] * y + b[10] * z;
    Normalize3(tx, ty, tz);
    out[c * v] = static_cast<T>(tx);
    out[c * v + 1] = static_cast<T>(ty);
    out[c * v + 2] = static_cast<T>(tz);
    if (c == 4)
    {
      out[c * v + 3] = in[c * v + 3];
    }
  }
}

// --- The AVX2 kernel (rigid palettes, fast-path layout) -------------------------------------
//
// Four vertices per step, one per lane, in double precision like the reference:
//  1. Prepare: per set, the indices and weights are loaded and checked as in SkinningJob's
//     kernel (rejected influences: weight +0 and the all-zero joint #J); per vertex the first
//     kept influence (its rotation picks the hemisphere), whether all kept influences are on one
//     joint (then the joint's own matrix is used, exactly as linear blending), or none is;
//     then each weight takes its sign from the first joint's row of the hemisphere table.
//  2. Blend, per vertex: the signed weights are broadcast from memory and the real and dual
//     parts accumulate by fused multiply-adds, in set order.
//  3. The blended dual quaternions are transposed to one vector per component across the 4
//     vertices, normalised and turned into 3x4 matrices; single-joint lanes take their joint's
//     matrix, unweighted lanes the identity.
//  4. The linear kernel's Apply transforms positions, normals (cofactor) and tangents.
#if ARMATURE_SKINNING_X86

namespace dqavx2
{

using namespace ::armature::simd::avx2;
using simd::FastConstants;
using simd::InfluencePointers;
using simd::MaxFastSets;

// Byte offset of joint j in the DualQuaternionSimdJoint array.
constexpr int JointShift = 8;
static_assert(sizeof(DualQuaternionSimdJoint) == (1 << JointShift), "256 bytes per joint");

struct PreparedGroup
{
  alignas(32) std::uint32_t Offsets[MaxFastSets][16]; ///< bytes in the SIMD palette
  alignas(32) double Weights[MaxFastSets][16];        ///< rejected influences: +0
  std::uint32_t First[4];                             ///< first kept influence (or joint #J)
  int Single = 0;                                     ///< bit v: all kept on one joint
  int None = 0;                                       ///< bit v: no kept influence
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
  int kept[4] = { 0, 0, 0, 0 }; // bit 4 s + k: influence k of set s is kept
  for (std::size_t s = 0; s < numberOfSets; ++s)
  {
    for (int v = 0; v < 4; ++v)
    {
      const __m128i j = Joints4(p.Joints[s] + 4 * v);
      __m128i valid = _mm_cmpgt_epi32(limit, _mm_xor_si128(j, bias)); // unsigned j < #J
      _mm256_store_pd(out.Weights[s] + 4 * v, MaskedWeights4(p.Weights[s] + 4 * v, valid));
      _mm_store_si128(reinterpret_cast<__m128i*>(out.Offsets[s] + 4 * v),
        _mm_slli_epi32(_mm_blendv_epi8(zeroJoint, j, valid), JointShift));
      kept[v] |= _mm_movemask_ps(_mm_castsi128_ps(valid)) << (4 * s);
    }
  }
  out.Single = out.None = 0;
  for (int v = 0; v < 4; ++v)
  {
    if (!kept[v])
    {
      out.First[v] = c.NumberOfJoints << JointShift;
      out.None |= 1 << v;
      continue;
    }
    const int i = __builtin_ctz(static_cast<unsigned>(kept[v]));
    const std::uint32_t first = out.Offsets[i >> 2][4 * v + (i & 3)];
    out.First[v] = first;
    const __m128i f = _mm_set1_epi32(static_cast<int>(first));
    int same = 0;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      const __m128i o = _mm_load_si128(reinterpret_cast<const __m128i*>(out.Offsets[s] + 4 * v));
      same |= _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(o, f))) << (4 * s);
    }
    out.Single |= (kept[v] & ~same) == 0 ? 1 << v : 0;
  }
  // The weights in the hemisphere of each vertex's first kept influence: bit j of the first
  // joint's row of the table (joint #J when none is kept: a clear row).
  const __m256i one = _mm256_set1_epi64x(1);
  for (int v = 0; c.Hemispheres && v < 4; ++v)
  {
    const auto row = static_cast<int>((out.First[v] >> JointShift) * c.HemisphereWords);
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      const __m128i j = _mm_srli_epi32(
        _mm_load_si128(reinterpret_cast<const __m128i*>(out.Offsets[s] + 4 * v)), JointShift);
      const __m256i words =
        _mm256_i32gather_epi64(reinterpret_cast<const long long*>(c.Hemispheres),
          _mm_add_epi32(_mm_set1_epi32(row), _mm_srli_epi32(j, 6)),
          8);
      const __m256i bit = _mm256_and_si256(
        _mm256_srlv_epi64(words, _mm256_cvtepu32_epi64(_mm_and_si128(j, _mm_set1_epi32(63)))), one);
      double* w = out.Weights[s] + 4 * v;
      _mm256_store_pd(
        w, _mm256_xor_pd(_mm256_load_pd(w), _mm256_castsi256_pd(_mm256_slli_epi64(bit, 63))));
    }
  }
}

// All-ones lanes where bit v of `bits` is set.
ARMATURE_TARGET_AVX2 inline __m256d LaneMask(int bits)
{
  const __m256i select = _mm256_setr_epi64x(1, 2, 4, 8);
  return _mm256_castsi256_pd(
    _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(bits), select), select));
}

template <std::size_t Sets>
ARMATURE_TARGET_AVX2 __attribute__((always_inline)) inline void BlendGroup(const FastConstants& c,
  const PreparedGroup& in,
  __m256d b[12])
{
  const __m256d zero = _mm256_setzero_pd();
  __m256d q[4], e[4]; // per vertex: blended real and dual parts (x, y, z, w)
  for (int v = 0; v < 4; ++v)
  {
    __m256d real = zero, dual = zero;
    for (std::size_t s = 0; s < (Sets ? Sets : c.NumberOfSets); ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        const double* m = reinterpret_cast<const double*>(c.Palette + in.Offsets[s][4 * v + k]);
        const __m256d w = _mm256_broadcast_sd(in.Weights[s] + 4 * v + k);
        real = _mm256_fmadd_pd(w, _mm256_load_pd(m), real);
        dual = _mm256_fmadd_pd(w, _mm256_load_pd(m + 4), dual);
      }
    }
    q[v] = real;
    e[v] = dual;
  }
  Transpose4(q[0], q[1], q[2], q[3]);
  Transpose4(e[0], e[1], e[2], e[3]);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d n2 = _mm256_fmadd_pd(q[3],
    q[3],
    _mm256_fmadd_pd(q[2], q[2], _mm256_fmadd_pd(q[1], q[1], _mm256_mul_pd(q[0], q[0]))));
  // The matrix is quadratic in the blended dual quaternion (q, e): normalising it is scaling
  // every entry's products by 1 / |q|^2, so no square root. Unweighted lanes have n2 = 0; they
  // are replaced by the identity below.
  const __m256d two =
    _mm256_div_pd(_mm256_set1_pd(2.0), _mm256_blendv_pd(n2, one, LaneMask(in.None)));
  const __m256d x = q[0], y = q[1], z = q[2], w = q[3];
  const __m256d ex = e[0], ey = e[1], ez = e[2], ew = e[3];
  const __m256d xx = _mm256_mul_pd(x, x), yy = _mm256_mul_pd(y, y), zz = _mm256_mul_pd(z, z);
  const __m256d xy = _mm256_mul_pd(x, y), xz = _mm256_mul_pd(x, z), yz = _mm256_mul_pd(y, z);
  const __m256d wx = _mm256_mul_pd(w, x), wy = _mm256_mul_pd(w, y), wz = _mm256_mul_pd(w, z);
  b[0] = _mm256_fnmadd_pd(two, _mm256_add_pd(yy, zz), one);
  b[1] = _mm256_mul_pd(two, _mm256_sub_pd(xy, wz));
  b[2] = _mm256_mul_pd(two, _mm256_add_pd(xz, wy));
  b[4] = _mm256_mul_pd(two, _mm256_add_pd(xy, wz));
  b[5] = _mm256_fnmadd_pd(two, _mm256_add_pd(xx, zz), one);
  b[6] = _mm256_mul_pd(two, _mm256_sub_pd(yz, wx));
  b[8] = _mm256_mul_pd(two, _mm256_sub_pd(xz, wy));
  b[9] = _mm256_mul_pd(two, _mm256_add_pd(yz, wx));
  b[10] = _mm256_fnmadd_pd(two, _mm256_add_pd(xx, yy), one);
  // t = 2 (w e_v - e_w q_v + q_v x e_v), as the reference.
  b[3] = _mm256_mul_pd(two,
    _mm256_add_pd(
      _mm256_fmsub_pd(w, ex, _mm256_mul_pd(ew, x)), _mm256_fmsub_pd(y, ez, _mm256_mul_pd(z, ey))));
  b[7] = _mm256_mul_pd(two,
    _mm256_add_pd(
      _mm256_fmsub_pd(w, ey, _mm256_mul_pd(ew, y)), _mm256_fmsub_pd(z, ex, _mm256_mul_pd(x, ez))));
  b[11] = _mm256_mul_pd(two,
    _mm256_add_pd(
      _mm256_fmsub_pd(w, ez, _mm256_mul_pd(ew, z)), _mm256_fmsub_pd(x, ey, _mm256_mul_pd(y, ex))));
  if (in.Single)
  {
    // The joint's matrix itself (rows at doubles 8, 12, 16 of its SIMD joint).
    const __m256d single = LaneMask(in.Single);
    for (int row = 0; row < 3; ++row)
    {
      __m256d m[4];
      for (int v = 0; v < 4; ++v)
      {
        m[v] =
          _mm256_load_pd(reinterpret_cast<const double*>(c.Palette + in.First[v]) + 8 + 4 * row);
      }
      Transpose4(m[0], m[1], m[2], m[3]);
      for (int col = 0; col < 4; ++col)
      {
        b[4 * row + col] = _mm256_blendv_pd(b[4 * row + col], m[col], single);
      }
    }
  }
  if (in.None)
  {
    const __m256d unweighted = LaneMask(in.None);
    for (int i = 0; i < 12; ++i)
    {
      b[i] = _mm256_blendv_pd(b[i], (i == 0 || i == 5 || i == 10) ? one : zero, unweighted);
    }
  }
}

// The dual-quaternion blend for the shared block loop (ArmatureSkinningDriver.h).
struct DualQuaternionKernel
{
  using Prepared = PreparedGroup;
  static constexpr bool SpecialisesSets = true;
  static constexpr bool Rotations = true; // rigid palettes: every blend is a rotation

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
    BlendGroup<Sets>(c, in, b);
    return in.None;
  }
};

} // namespace dqavx2

// --- The AVX-512 kernel: the same steps, 8 vertices per step ----------------------------------
// The hemisphere signs come from the palette's table, looked up (gathered) while the
// influences are prepared, so the blend is one fused multiply-add per influence on the joint's
// real and dual parts as one 8-double vector; the 8 vertices' blends are then transposed in
// registers.
namespace dqavx512
{

using namespace ::armature::simd::avx512;
using dqavx2::JointShift;
using simd::FastConstants;
using simd::InfluencePointers;
using simd::MaxFastSets;

struct PreparedGroup
{
  alignas(64) std::uint32_t Offsets[MaxFastSets][32]; ///< bytes in the SIMD palette
  /// In the hemisphere of the vertex's first kept influence; rejected influences +0.
  alignas(64) double Weights[MaxFastSets][32];
  std::uint32_t First[8]; ///< offset of the first kept influence (or joint #J)
  __mmask8 Single = 0;    ///< bit v: all kept on one joint
  __mmask8 None = 0;      ///< bit v: no kept influence
};

template <std::size_t Sets, class J, class W>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void Prepare(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  PreparedGroup& out)
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  const __m512i limit = _mm512_set1_epi32(static_cast<int>(c.NumberOfJoints));
  const __m512d signBit = _mm512_set1_pd(-0.0);
  const __m512i lanes = _mm512_setr_epi32(0, 4, 8, 12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  unsigned single = 0, none = 0;
  for (int h = 0; h < 2; ++h) // vertices 4h .. 4h + 3, a 128-bit lane of 4 influences each
  {
    __m512i joints[MaxFastSets]; // kept: the joint; rejected: joint #J (all zero)
    __m512d lo[MaxFastSets], hi[MaxFastSets];
    __mmask16 keep[MaxFastSets] = {}; // FastLayoutEligible admits 1 to MaxFastSets sets
    unsigned any = 0;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      const __m512i j = Joints16(p.Joints[s] + 16 * h);
      const __mmask16 nonZero = Weights16(p.Weights[s] + 16 * h, lo[s], hi[s]);
      keep[s] = _mm512_mask_cmplt_epu32_mask(nonZero, j, limit);
      joints[s] = _mm512_mask_mov_epi32(limit, keep[s], j);
      any |= keep[s];
    }
    // The joint of each vertex's first kept influence, in set order, replicated across its
    // lane (joint #J when none is kept): influence 0 of set 0 when it is kept for all four,
    // else by folding the sets and influences from the last to the first.
    __m512i first;
    if ((keep[0] & 0x1111u) == 0x1111u)
    {
      first = _mm512_shuffle_epi32(joints[0], _MM_PERM_AAAA);
    }
    else
    {
      first = limit;
      for (std::size_t s = numberOfSets; s-- > 0;)
      {
        const unsigned k = keep[s];
        auto lane = [k](int i) { return static_cast<__mmask16>(((k >> i) & 0x1111u) * 0xFu); };
        const __m512i o = joints[s];
        first = _mm512_mask_mov_epi32(first, lane(3), _mm512_shuffle_epi32(o, _MM_PERM_DDDD));
        first = _mm512_mask_mov_epi32(first, lane(2), _mm512_shuffle_epi32(o, _MM_PERM_CCCC));
        first = _mm512_mask_mov_epi32(first, lane(1), _mm512_shuffle_epi32(o, _MM_PERM_BBBB));
        first = _mm512_mask_mov_epi32(first, lane(0), _mm512_shuffle_epi32(o, _MM_PERM_AAAA));
      }
    }
    // The row of each vertex's first joint: one word when #J <= 64 (the 4 vertices' words
    // gathered once, each influence's bit shifted out), else each influence's bit gathered (the
    // 4 bytes from its byte). Without opposite pairs every sign is +.
    const __m128i firstOf4 = _mm512_castsi512_si128(_mm512_permutexvar_epi32(lanes, first));
    const bool oneWord = c.Hemispheres && c.HemisphereWords == 1;
    const bool gathered = c.Hemispheres && c.HemisphereWords > 1;
    __m512i rows = _mm512_setzero_si512();
    __m512i rowBits = _mm512_setzero_si512();
    if (oneWord)
    {
      rows = _mm512_castsi256_si512(
        _mm256_i32gather_epi64(reinterpret_cast<const long long*>(c.Hemispheres), firstOf4, 8));
    }
    else if (gathered)
    {
      rowBits =
        _mm512_mullo_epi32(first, _mm512_set1_epi32(static_cast<int>(64 * c.HemisphereWords)));
    }
    unsigned same = 0xFFFFu;
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      same &=
        static_cast<unsigned>(_mm512_cmpeq_epi32_mask(joints[s], first)) | (~keep[s] & 0xFFFFu);
      const auto keepLo = static_cast<__mmask8>(keep[s]),
                 keepHi = static_cast<__mmask8>(keep[s] >> 8);
      __mmask8 flipLo = 0, flipHi = 0;
      if (oneWord)
      {
        const __m512i one = _mm512_set1_epi64(1);
        const __m512i jLo = _mm512_cvtepu32_epi64(_mm512_castsi512_si256(joints[s]));
        const __m512i jHi = _mm512_cvtepu32_epi64(_mm512_extracti64x4_epi64(joints[s], 1));
        const __m512i rowLo =
          _mm512_permutexvar_epi64(_mm512_setr_epi64(0, 0, 0, 0, 1, 1, 1, 1), rows);
        const __m512i rowHi =
          _mm512_permutexvar_epi64(_mm512_setr_epi64(2, 2, 2, 2, 3, 3, 3, 3), rows);
        flipLo = _mm512_mask_test_epi64_mask(keepLo, _mm512_srlv_epi64(rowLo, jLo), one);
        flipHi = _mm512_mask_test_epi64_mask(keepHi, _mm512_srlv_epi64(rowHi, jHi), one);
      }
      else if (gathered)
      {
        const __m512i bit = _mm512_add_epi32(rowBits, joints[s]);
        const __m512i bytes = _mm512_i32gather_epi32(_mm512_srli_epi32(bit, 3), c.Hemispheres, 1);
        const __mmask16 opposite = _mm512_mask_test_epi32_mask(keep[s],
          _mm512_srlv_epi32(bytes, _mm512_and_si512(bit, _mm512_set1_epi32(7))),
          _mm512_set1_epi32(1));
        flipLo = static_cast<__mmask8>(opposite);
        flipHi = static_cast<__mmask8>(opposite >> 8);
      }
      _mm512_store_pd(out.Weights[s] + 16 * h,
        _mm512_mask_xor_pd(_mm512_maskz_mov_pd(keepLo, lo[s]), flipLo, lo[s], signBit));
      _mm512_store_pd(out.Weights[s] + 16 * h + 8,
        _mm512_mask_xor_pd(_mm512_maskz_mov_pd(keepHi, hi[s]), flipHi, hi[s], signBit));
      _mm512_store_si512(out.Offsets[s] + 16 * h, _mm512_slli_epi32(joints[s], JointShift));
    }
    _mm_storeu_si128(
      reinterpret_cast<__m128i*>(out.First + 4 * h), _mm_slli_epi32(firstOf4, JointShift));
    // Per vertex (a nibble of the masks): none kept, or every kept one on the first joint.
    const auto nibbles = [](unsigned m) { return (((m & 0x1111u) * 0x1248u) >> 12) & 0xFu; };
    const unsigned anyKept = nibbles(any | any >> 1 | any >> 2 | any >> 3);
    const unsigned allSame = nibbles(same & same >> 1 & same >> 2 & same >> 3);
    none |= (~anyKept & 0xFu) << (4 * h);
    single |= (allSame & anyKept) << (4 * h);
  }
  out.Single = static_cast<__mmask8>(single);
  out.None = static_cast<__mmask8>(none);
}

template <std::size_t Sets>
ARMATURE_TARGET_AVX512 __attribute__((always_inline)) inline void BlendGroup(const FastConstants& c,
  const PreparedGroup& in,
  __m512d b[12])
{
  const std::size_t numberOfSets = Sets ? Sets : c.NumberOfSets;
  __m512d qe[8]; // per vertex: blended real (lanes 0-3) and dual (4-7) parts
  for (int v = 0; v < 8; ++v)
  {
    __m512d acc = _mm512_setzero_pd();
    for (std::size_t s = 0; s < numberOfSets; ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        const double* m = reinterpret_cast<const double*>(c.Palette + in.Offsets[s][4 * v + k]);
        acc = _mm512_fmadd_pd(_mm512_set1_pd(in.Weights[s][4 * v + k]), _mm512_load_pd(m), acc);
      }
    }
    qe[v] = acc;
  }
  Transpose8(qe); // qe[e]: component e (x y z w of the real part, then of the dual) of 8 vertices
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d n2 = _mm512_fmadd_pd(qe[3],
    qe[3],
    _mm512_fmadd_pd(qe[2], qe[2], _mm512_fmadd_pd(qe[1], qe[1], _mm512_mul_pd(qe[0], qe[0]))));
  // The matrix is quadratic in the blended dual quaternion: normalising it is scaling every
  // entry's products by 1 / |q|^2 (see the AVX2 kernel), so no square root.
  const __m512d r = Reciprocal(_mm512_mask_mov_pd(n2, in.None, one));
  const __m512d two = _mm512_add_pd(r, r);
  const __m512d x = qe[0], y = qe[1], z = qe[2], w = qe[3];
  const __m512d ex = qe[4], ey = qe[5], ez = qe[6], ew = qe[7];
  const __m512d xx = _mm512_mul_pd(x, x), yy = _mm512_mul_pd(y, y), zz = _mm512_mul_pd(z, z);
  const __m512d xy = _mm512_mul_pd(x, y), xz = _mm512_mul_pd(x, z), yz = _mm512_mul_pd(y, z);
  const __m512d wx = _mm512_mul_pd(w, x), wy = _mm512_mul_pd(w, y), wz = _mm512_mul_pd(w, z);
  b[0] = _mm512_fnmadd_pd(two, _mm512_add_pd(yy, zz), one);
  b[1] = _mm512_mul_pd(two, _mm512_sub_pd(xy, wz));
  b[2] = _mm512_mul_pd(two, _mm512_add_pd(xz, wy));
  b[4] = _mm512_mul_pd(two, _mm512_add_pd(xy, wz));
  b[5] = _mm512_fnmadd_pd(two, _mm512_add_pd(xx, zz), one);
  b[6] = _mm512_mul_pd(two, _mm512_sub_pd(yz, wx));
  b[8] = _mm512_mul_pd(two, _mm512_sub_pd(xz, wy));
  b[9] = _mm512_mul_pd(two, _mm512_add_pd(yz, wx));
  b[10] = _mm512_fnmadd_pd(two, _mm512_add_pd(xx, yy), one);
  b[3] = _mm512_mul_pd(two,
    _mm512_add_pd(
      _mm512_fmsub_pd(w, ex, _mm512_mul_pd(ew, x)), _mm512_fmsub_pd(y, ez, _mm512_mul_pd(z, ey))));
  b[7] = _mm512_mul_pd(two,
    _mm512_add_pd(
      _mm512_fmsub_pd(w, ey, _mm512_mul_pd(ew, y)), _mm512_fmsub_pd(z, ex, _mm512_mul_pd(x, ez))));
  b[11] = _mm512_mul_pd(two,
    _mm512_add_pd(
      _mm512_fmsub_pd(w, ez, _mm512_mul_pd(ew, z)), _mm512_fmsub_pd(x, ey, _mm512_mul_pd(y, ex))));
  // Single-joint lanes: their joint's matrix (doubles 8..19 of its SIMD joint), entry by
  // entry into the lane (cheaper than transposing 8 matrices for the few lanes that need it).
  for (unsigned single = in.Single; single; single &= single - 1)
  {
    const int v = __builtin_ctz(single);
    const double* m = reinterpret_cast<const double*>(c.Palette + in.First[v]) + 8;
    const auto lane = static_cast<__mmask8>(1u << v);
    for (int e = 0; e < 12; ++e)
    {
      b[e] = _mm512_mask_broadcastsd_pd(b[e], lane, _mm_load_sd(m + e));
    }
  }
  if (in.None)
  {
    const __m512d zero = _mm512_setzero_pd();
    for (int i = 0; i < 12; ++i)
    {
      b[i] = _mm512_mask_mov_pd(b[i], in.None, (i == 0 || i == 5 || i == 10) ? one : zero);
    }
  }
}

// The dual-quaternion blend for the shared block loop (ArmatureSkinningDriver.h).
struct DualQuaternionKernel
{
  using Prepared = PreparedGroup;
  static constexpr bool SpecialisesSets = true;
  static constexpr bool Rotations = true; // rigid palettes: every blend is a rotation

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
    BlendGroup<Sets>(c, in, b);
    return in.None;
  }
};

} // namespace dqavx512

#endif // ARMATURE_SKINNING_X86

} // namespace

std::string DualQuaternionPalette::Build(Span<const Mat4> skinning, Span<const Vec3> pivots)
{
  if (!pivots.empty() && pivots.size() != skinning.size())
  {
    return "the pivots must be empty or one per joint";
  }
  this->Joints.resize(skinning.size());
  this->AllRigid = true;
  for (std::size_t j = 0; j < skinning.size(); ++j)
  {
    const Mat4& s = skinning[j];
    if (!IsFinite(s) || !IsAffine(s))
    {
      return "the skinning matrix of joint " + std::to_string(j) + " " + CheckTransform(s);
    }
    DualQuaternionJoint& out = this->Joints[j];
    out.Matrix = ToAffine34<double>(s);
    const glm::dmat3 a(s);
    const glm::dvec3 t(s[3]);
    const Quat q = glm::normalize(glm::quat_cast(NearestRotation(a)));
    // The rotation actually represented by q, so that C K reproduces S to rounding.
    const glm::dmat3 r = glm::mat3_cast(q);
    const glm::dmat3 p = glm::transpose(r) * a; // stretch / shear (reflection when S mirrors)
    double deviation = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      for (int row = 0; row < 3; ++row)
      {
        deviation = std::max(deviation, std::abs(p[c][row] - (c == row ? 1.0 : 0.0)));
      }
    }
    out.Rigid = deviation <= 1e-10;
    glm::dvec3 rigidT = t;
    if (out.Rigid)
    {
      out.Stretch = Identity34();
    }
    else
    {
      // K = [P | c - P c] fixes the pivot; C = [R | S(c) - R c] then maps c where S does.
      const glm::dvec3 c = pivots.empty() ? glm::dvec3(0.0) : pivots[j];
      const glm::dvec3 k = c - p * c;
      for (int row = 0; row < 3; ++row)
      {
        for (int col = 0; col < 3; ++col)
        {
          out.Stretch.m[4 * row + col] = p[col][row];
        }
        out.Stretch.m[4 * row + 3] = k[row];
      }
      rigidT = a * c + t - r * c;
      this->AllRigid = false;
    }
    // Dual part 0.5 * (t, 0) * q.
    const Quat d = 0.5 * (Quat(0.0, rigidT.x, rigidT.y, rigidT.z) * q);
    out.Real[0] = q.x;
    out.Real[1] = q.y;
    out.Real[2] = q.z;
    out.Real[3] = q.w;
    out.Dual[0] = d.x;
    out.Dual[1] = d.y;
    out.Dual[2] = d.z;
    out.Dual[3] = d.w;
  }
  this->UpdateLayouts();
  return std::string();
}

void DualQuaternionPalette::UpdateLayouts()
{
  // Hemisphere bits, row by row, 64 at a time, from the real parts laid out by component.
  if (this->Joints.size() <= MaxHemisphereJoints)
  {
    const std::size_t n = this->Joints.size(), words = this->HemisphereWords();
    const std::size_t padded = 64 * words;
    this->RealParts.resize(4 * padded);
    std::fill(this->RealParts.begin(), this->RealParts.end(), 0.0); // padding: dot 0, clear
    for (std::size_t j = 0; j < n; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        this->RealParts[i * padded + j] = this->Joints[j].Real[i];
      }
    }
    this->Hemispheres.resize((n + 1) * words + 1);
    std::fill(this->Hemispheres.begin(), this->Hemispheres.end(), std::uint64_t(0));
#if ARMATURE_SKINNING_X86
    auto* word =
      IsSkinningKernelAvailable(SkinningKernel::AVX2) ? HemisphereWordAVX2 : HemisphereWord;
#else
    auto* word = HemisphereWord;
#endif
    std::uint64_t any = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
      for (std::size_t w = 0; w < words; ++w)
      {
        const std::uint64_t bits =
          word(this->Joints[a].Real, this->RealParts.data() + 64 * w, padded);
        this->Hemispheres[a * words + w] = bits;
        any |= bits;
      }
    }
    this->Opposites = any != 0;
  }
  else
  {
    this->Hemispheres.clear();
    this->Opposites = true;
  }
  // The SIMD layout: Real, Dual, Matrix rows, zero padding; then the all-zero joint #J.
  this->Simd.resize(this->Joints.size() + 1);
  for (std::size_t j = 0; j <= this->Joints.size(); ++j)
  {
    double* d = this->Simd[j].Data;
    std::fill(d, d + 32, 0.0);
    if (j < this->Joints.size())
    {
      const DualQuaternionJoint& joint = this->Joints[j];
      std::copy(joint.Real, joint.Real + 4, d);
      std::copy(joint.Dual, joint.Dual + 4, d + 4);
      std::copy(joint.Matrix.m, joint.Matrix.m + 12, d + 8);
    }
  }
}

bool DualQuaternionPalette::Opposite(std::size_t first, std::size_t j) const
{
  if (this->Hemispheres.empty())
  {
    return HemisphereDot(this->Joints[first].Real, this->Joints[j].Real) < 0.0;
  }
  return (this->Hemispheres[first * this->HemisphereWords() + (j >> 6)] >> (j & 63)) & 1u;
}

void BindPositions(Span<const Mat4> inverseBind, std::vector<Vec3>& out)
{
  out.resize(inverseBind.size());
  for (std::size_t j = 0; j < inverseBind.size(); ++j)
  {
    out[j] = Vec3(AffineInverse(inverseBind[j])[3]);
  }
}

std::string DualQuaternionSkinningJob::Validate() const
{
  std::string e = skinning::ValidateVertexInputs(
    this->NumberOfVertices, this->Influences, this->Points, this->Normals, this->Tangents);
  if (e.empty() && (!this->Palette || this->Palette->Joints.empty()))
  {
    e = "the palette is empty";
  }
  return e;
}

SkinningKernel DualQuaternionSkinningJob::SelectedKernel() const
{
  const DualQuaternionPalette* palette = this->Palette;
  const SkinningKernel kernel = skinning::SelectKernel(this->Kernel,
    palette && palette->AllRigid && palette->Simd.size() == palette->Joints.size() + 1 &&
      simd::FastLayoutEligible(*this, palette->Joints.size()));
  // The SIMD kernels take their signs from the hemisphere table (palettes of up to
  // MaxHemisphereJoints joints); larger ones run the reference path.
  if (kernel != SkinningKernel::Reference && !palette->HemispheresBuilt())
  {
    return SkinningKernel::Reference;
  }
  return kernel;
}

bool DualQuaternionSkinningJob::Run(std::size_t* zeroWeightVertices) const
{
  return skinning::RunValidated(*this, zeroWeightVertices);
}

std::size_t DualQuaternionSkinningJob::Run(std::size_t begin, std::size_t end) const
{
  assert(
    this->Validate().empty() && "DualQuaternionSkinningJob::Run(begin, end) requires a valid job");
  end = std::min(end, this->NumberOfVertices);
  if (begin >= end)
  {
    return 0;
  }
#if ARMATURE_SKINNING_X86
  const SkinningKernel kernel = this->SelectedKernel();
  if (kernel == SkinningKernel::AVX512 || kernel == SkinningKernel::AVX2)
  {
    simd::FastConstants c;
    c.Palette = reinterpret_cast<const char*>(this->Palette->Simd.data());
    c.NumberOfJoints = static_cast<std::uint32_t>(this->Palette->Joints.size());
    c.NumberOfSets = this->Influences.size();
    c.TangentComponents = this->Tangents.Components;
    c.Hemispheres = this->Palette->Opposites ? this->Palette->Hemispheres.data() : nullptr;
    c.HemisphereWords = static_cast<std::uint32_t>(this->Palette->HemisphereWords());
    return kernel == SkinningKernel::AVX512
      ? simd::avx512::RunKernel<dqavx512::DualQuaternionKernel>(*this, c, begin, end)
      : simd::avx2::RunKernel<dqavx2::DualQuaternionKernel>(*this, c, begin, end);
  }
#endif
  const DualQuaternionJoint* palette = this->Palette->Joints.data();
  const bool stretch = !this->Palette->AllRigid;
  Chunk chunk;
  std::size_t zero = 0;
  for (std::size_t first = begin; first < end; first += ChunkSize)
  {
    const std::size_t count = std::min(ChunkSize, end - first);
    for (std::size_t v = 0; v < count; ++v)
    {
      for (int i = 0; i < 4; ++i)
      {
        chunk.Real[v][i] = 0.0;
        chunk.Dual[v][i] = 0.0;
      }
      if (stretch)
      {
        for (double& x : chunk.Stretch[v])
        {
          x = 0.0;
        }
      }
      chunk.WeightSum[v] = 0.0;
      chunk.Joint[v] = NoJoint;
      chunk.First[v] = 0;
    }
    for (const InfluenceSet& set : this->Influences)
    {
      WithType(set.JointType,
        [&](auto j)
        {
          using J = decltype(j);
          if constexpr (std::is_integral<J>::value) // Validate admits integer indices only
          {
            WithRealType(set.WeightType,
              [&](auto w)
              {
                using W = decltype(w);
                Accumulate<J, W>(set, first, count, *this->Palette, stretch, chunk);
              });
          }
        });
    }
    zero += FinishBlend(count, palette, stretch, chunk);
    WithRealType(this->Points.Type,
      [&](auto t) { ApplyPoints<decltype(t)>(this->Points, first, count, chunk); });
    if (this->Normals.Present())
    {
      WithRealType(this->Normals.Type,
        [&](auto t) { ApplyNormals<decltype(t)>(this->Normals, first, count, chunk); });
    }
    if (this->Tangents.Present())
    {
      WithRealType(this->Tangents.Type,
        [&](auto t) { ApplyTangents<decltype(t)>(this->Tangents, first, count, chunk); });
    }
  }
  return zero;
}

} // namespace armature
