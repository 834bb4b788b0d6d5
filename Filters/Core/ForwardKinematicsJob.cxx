#include "ForwardKinematicsJob.h"

#include <algorithm>
#include <cstring>
#include <string>

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define ARMATURE_FK_X86 1
#include <immintrin.h>
#else
#define ARMATURE_FK_X86 0
#endif

namespace armature
{

Mat4 AffineMultiply(const Mat4& a, const Mat4& b)
{
  Mat4 r;
  for (int col = 0; col < 4; ++col)
  {
    const glm::dvec4& bc = b[col];
    r[col] = a[0] * bc.x + a[1] * bc.y + a[2] * bc.z;
  }
  r[3] += a[3];
  // Keep the bottom row exact.
  r[0][3] = r[1][3] = r[2][3] = 0.0;
  r[3][3] = 1.0;
  return r;
}

namespace
{

// The jobs' loops run a kernel chosen once per process: AVX (4 doubles per column, the same
// multiplies and additions in the same order as AffineMultiply, so bit-identical results)
// where the CPU has it, else AffineMultiply itself. Matrices are GLM's column-major dmat4.
static_assert(sizeof(Mat4) == 16 * sizeof(double), "dmat4 is 16 packed doubles");

struct GenericKernel
{
  static void Multiply(const Mat4& a, const Mat4& b, Mat4& r) { r = AffineMultiply(a, b); }

  static void MultiplyToPalette(const Mat4& a, const Mat4& b, Mat4* skinning, Affine34<double>& palette)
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
  // bottom row forced to (0, 0, 0, 1).
  ARMATURE_FK_AVX static inline void Columns(const double* a, const double* b, __m256d r[4])
  {
    const __m256d a0 = _mm256_loadu_pd(a);
    const __m256d a1 = _mm256_loadu_pd(a + 4);
    const __m256d a2 = _mm256_loadu_pd(a + 8);
    const __m256d a3 = _mm256_loadu_pd(a + 12);
    for (int c = 0; c < 4; ++c)
    {
      const double* bc = b + 4 * c;
      __m256d x = _mm256_add_pd(_mm256_mul_pd(a0, _mm256_broadcast_sd(bc)),
        _mm256_mul_pd(a1, _mm256_broadcast_sd(bc + 1)));
      x = _mm256_add_pd(x, _mm256_mul_pd(a2, _mm256_broadcast_sd(bc + 2)));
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

  ARMATURE_FK_AVX static void MultiplyToPalette(
    const Mat4& a, const Mat4& b, Mat4* skinning, Affine34<double>& palette)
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

bool UseAvx()
{
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
}

#endif

template <class Kernel>
void RunLocalToWorld(const LocalToWorldJob& job)
{
  const int* parents = job.Parents.data();
  const Mat4* local = job.Local.data();
  Mat4* world = job.World.data();
  for (const int j : job.Order)
  {
    const int p = parents[j];
    if (p < 0)
    {
      world[j] = local[j];
    }
    else
    {
      Kernel::Multiply(world[p], local[j], world[j]);
    }
  }
}

template <class Kernel>
void RunPalette(const SkinningPaletteJob& job)
{
  const std::size_t n = job.World.size();
  const Mat4* world = job.World.data();
  const Mat4* inverseBind = job.InverseBind.data();
  Mat4* skinning = job.Skinning.empty() ? nullptr : job.Skinning.data();
  Affine34<double>* palette = job.Palette.data();
  for (std::size_t j = 0; j < n; ++j)
  {
    Kernel::MultiplyToPalette(world[j], inverseBind[j], skinning ? skinning + j : nullptr, palette[j]);
  }
}

} // namespace

std::string LocalToWorldJob::Validate() const
{
  const std::size_t n = this->Parents.size();
  std::string e = CheckSpan(this->Order, n, "Order");
  if (e.empty())
  {
    e = CheckSpan(this->Local, n, "Local");
  }
  if (e.empty())
  {
    e = CheckSpan(this->World, n, "World");
  }
  if (e.empty() && !this->Parents.data() && n > 0)
  {
    e = "Parents is null but has a size of " + std::to_string(n);
  }
  if (!e.empty())
  {
    return e + " (one entry per joint, " + std::to_string(n) + " parents)";
  }
  if (this->World.data() == this->Local.data() && n > 0)
  {
    return "World must not alias Local";
  }
  // Run indexes World by Order and by Parents: both must stay in range. A branch-free pass
  // (it vectorises) keeps this cheap next to Run's matrix products; the reason is looked
  // for only when it finds one.
  // Any int index is below a count past INT_MAX.
  const auto joints = static_cast<unsigned>(std::min<std::size_t>(n, 0x80000000u));
  unsigned bad = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    bad |= static_cast<unsigned>(static_cast<unsigned>(this->Order[i]) >= joints);
    bad |= static_cast<unsigned>(static_cast<unsigned>(this->Parents[i]) + 1u > joints);
  }
  for (std::size_t i = 0; bad && i < n; ++i)
  {
    if (this->Order[i] < 0 || static_cast<unsigned>(this->Order[i]) >= joints)
    {
      return "Order[" + std::to_string(i) + "] = " + std::to_string(this->Order[i]) +
        " is not a joint index";
    }
    if (this->Parents[i] < -1 ||
      (this->Parents[i] >= 0 && static_cast<unsigned>(this->Parents[i]) >= joints))
    {
      return "Parents[" + std::to_string(i) + "] = " + std::to_string(this->Parents[i]) +
        " is neither -1 nor a joint index";
    }
  }
  return std::string();
}

bool LocalToWorldJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
#if ARMATURE_FK_X86
  if (UseAvx())
  {
    RunLocalToWorld<AvxKernel>(*this);
    return true;
  }
#endif
  RunLocalToWorld<GenericKernel>(*this);
  return true;
}

std::string SkinningPaletteJob::Validate() const
{
  const std::size_t n = this->World.size();
  std::string e = CheckSpan(this->InverseBind, n, "InverseBind");
  if (e.empty())
  {
    e = CheckSpan(this->Palette, n, "Palette");
  }
  if (e.empty() && !this->Skinning.empty())
  {
    e = CheckSpan(this->Skinning, n, "Skinning (when not empty)");
  }
  if (e.empty() && !this->World.data() && n > 0)
  {
    e = "World is null but has a size of " + std::to_string(n);
  }
  return e.empty() ? e : e + " (one entry per joint, " + std::to_string(n) + " in World)";
}

bool SkinningPaletteJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
#if ARMATURE_FK_X86
  if (UseAvx())
  {
    RunPalette<AvxKernel>(*this);
    return true;
  }
#endif
  RunPalette<GenericKernel>(*this);
  return true;
}

} // namespace armature
