// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the affine matrix products behind LocalToWorldJob and
// SkinningPaletteJob, chosen once per process: AVX (4 doubles per column, the same multiplies
// and additions in the same order as AffineMultiply, so bit-identical results) where the CPU
// has it, else AffineMultiply itself. Not installed, no VTK.
#ifndef AffineKernels_h
#define AffineKernels_h

#include "LocalToWorldJob.h"

#include <cfloat>
#include <cmath>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define ARMATURE_FK_X86 1
#include <immintrin.h>
#else
#define ARMATURE_FK_X86 0
#endif

namespace armature
{
namespace affine
{

// Matrices are GLM's column-major dmat4.
static_assert(sizeof(Mat4) == 16 * sizeof(double), "dmat4 is 16 packed doubles");

struct GenericKernel
{
  static void Multiply(const Mat4& a, const Mat4& b, Mat4& r) { r = AffineMultiply(a, b); }

  // b given as 16 row-major doubles (the data contract's layout).
  static void MultiplyRowMajor(const Mat4& a, const double* b, Mat4& r)
  {
    r = AffineMultiply(a, FromRowMajor(b));
  }

  // Every one of 16 doubles finite.
  static bool Finite(const double* m)
  {
    bool ok = true;
    for (int k = 0; k < 16; ++k)
    {
      ok &= std::abs(m[k]) <= DBL_MAX;
    }
    return ok;
  }

  static void MultiplyToPalette(const Mat4& a,
    const Mat4& b,
    Mat4* skinning,
    Affine34<double>& palette)
  {
    const Mat4 s = AffineMultiply(a, b);
    palette = ToAffine34<double>(s);
    if (skinning)
    {
      *skinning = s;
    }
  }
};

#if ARMATURE_FK_X86

#define ARMATURE_FK_AVX __attribute__((target("avx")))

struct AvxKernel
{
  // r = a * b for affine a, b: columns r_c = (a0 b_c.x + a1 b_c.y) + a2 b_c.z (+ a3 for c = 3),
  // bottom row forced to (0, 0, 0, 1). b is column-major (GLM's), or row-major when RowMajorB.
  template <bool RowMajorB = false>
  ARMATURE_FK_AVX static inline void Columns(const double* a, const double* b, __m256d r[4])
  {
    // b's entry (row k, column c).
    constexpr int Row = RowMajorB ? 4 : 1;
    constexpr int Column = RowMajorB ? 1 : 4;
    const __m256d a0 = _mm256_loadu_pd(a);
    const __m256d a1 = _mm256_loadu_pd(a + 4);
    const __m256d a2 = _mm256_loadu_pd(a + 8);
    const __m256d a3 = _mm256_loadu_pd(a + 12);
    for (int c = 0; c < 4; ++c)
    {
      const double* bc = b + Column * c;
      __m256d x = _mm256_add_pd(_mm256_mul_pd(a0, _mm256_broadcast_sd(bc)),
        _mm256_mul_pd(a1, _mm256_broadcast_sd(bc + Row)));
      x = _mm256_add_pd(x, _mm256_mul_pd(a2, _mm256_broadcast_sd(bc + 2 * Row)));
      if (c == 3)
      {
        x = _mm256_add_pd(x, a3);
      }
      r[c] = _mm256_blend_pd(x, c == 3 ? _mm256_set1_pd(1.0) : _mm256_setzero_pd(), 0x8);
    }
  }

  ARMATURE_FK_AVX static void Multiply(const Mat4& a, const Mat4& b, Mat4& r)
  {
    __m256d c[4];
    Columns(&a[0][0], &b[0][0], c);
    double* out = &r[0][0];
    for (int i = 0; i < 4; ++i)
    {
      _mm256_storeu_pd(out + 4 * i, c[i]);
    }
  }

  ARMATURE_FK_AVX static bool Finite(const double* m)
  {
    const __m256d sign = _mm256_set1_pd(-0.0);
    const __m256d max = _mm256_set1_pd(DBL_MAX);
    __m256d ok = _mm256_cmp_pd(_mm256_andnot_pd(sign, _mm256_loadu_pd(m)), max, _CMP_LE_OQ);
    for (int i = 1; i < 4; ++i)
    {
      ok = _mm256_and_pd(
        ok, _mm256_cmp_pd(_mm256_andnot_pd(sign, _mm256_loadu_pd(m + 4 * i)), max, _CMP_LE_OQ));
    }
    return _mm256_movemask_pd(ok) == 0xF; // NaN compares false
  }

  ARMATURE_FK_AVX static void MultiplyRowMajor(const Mat4& a, const double* b, Mat4& r)
  {
    __m256d c[4];
    Columns<true>(&a[0][0], b, c);
    double* out = &r[0][0];
    for (int i = 0; i < 4; ++i)
    {
      _mm256_storeu_pd(out + 4 * i, c[i]);
    }
  }

  ARMATURE_FK_AVX static void MultiplyToPalette(const Mat4& a,
    const Mat4& b,
    Mat4* skinning,
    Affine34<double>& palette)
  {
    __m256d c[4];
    Columns(&a[0][0], &b[0][0], c);
    if (skinning)
    {
      double* out = &(*skinning)[0][0];
      for (int i = 0; i < 4; ++i)
      {
        _mm256_storeu_pd(out + 4 * i, c[i]);
      }
    }
    // Rows 0..2 of s: a 4x4 transpose of the columns, the bottom row dropped.
    const __m256d t0 = _mm256_unpacklo_pd(c[0], c[1]); // s00 s01 s20 s21
    const __m256d t1 = _mm256_unpackhi_pd(c[0], c[1]); // s10 s11 s30 s31
    const __m256d t2 = _mm256_unpacklo_pd(c[2], c[3]); // s02 s03 s22 s23
    const __m256d t3 = _mm256_unpackhi_pd(c[2], c[3]); // s12 s13 s32 s33
    _mm256_storeu_pd(palette.m, _mm256_permute2f128_pd(t0, t2, 0x20));
    _mm256_storeu_pd(palette.m + 4, _mm256_permute2f128_pd(t1, t3, 0x20));
    _mm256_storeu_pd(palette.m + 8, _mm256_permute2f128_pd(t0, t2, 0x31));
  }
};

inline bool UseAvx()
{
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
}

#endif

} // namespace affine
} // namespace armature

#endif
