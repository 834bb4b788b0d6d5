// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "PosePaletteJob.h"

#include "AffineKernels.h"

#include <cmath>
#include <string>

namespace armature
{

namespace
{

// UpdatePose's checks (IsFinite, IsAffine's bottom row) on 16 row-major doubles.
template <class Kernel>
inline bool FiniteAffineRowMajor(const double* m)
{
  const double tol = AffineTolerance;
  return Kernel::Finite(m) && std::abs(m[12]) <= tol && std::abs(m[13]) <= tol &&
    std::abs(m[14]) <= tol && std::abs(m[15] - 1.0) <= tol;
}

template <class Kernel>
inline bool PoseToPalette(const PosePaletteJob& job)
{
  const Skeleton& s = *job.Skeleton;
  const int* parents = s.Parents.data();
  const Mat4* inverseBind = job.InverseBind.empty() ? s.InverseBind.data() : job.InverseBind.data();
  const double* local = job.PoseLocal.data();
  Mat4* world = job.World.data();
  Affine34<double>* palette = job.Palette.data();
  for (const int j : s.Order)
  {
    const double* l = local + 16 * j;
    if (!FiniteAffineRowMajor<Kernel>(l))
    {
      return false;
    }
    const int p = parents[j];
    if (p < 0)
    {
      world[j] = FromRowMajor(l); // as UpdatePose: a root's world is its local, bottom row kept
    }
    else
    {
      Kernel::MultiplyRowMajor(world[p], l, world[j]);
    }
    if (!Kernel::Finite(&world[j][0][0]))
    {
      return false;
    }
    Kernel::MultiplyToPalette(world[j], inverseBind[j], nullptr, palette[j]);
  }
  return true;
}

#if ARMATURE_FK_X86
// One function for the whole pass, so that AvxKernel's products are inlined into it.
ARMATURE_FK_AVX __attribute__((flatten)) bool PoseToPaletteAvx(const PosePaletteJob& job)
{
  return PoseToPalette<affine::AvxKernel>(job);
}
#endif

} // namespace

std::string PosePaletteJob::Validate() const
{
  if (!this->Skeleton)
  {
    return "Skeleton is null";
  }
  const std::size_t n = this->Skeleton->size();
  if (n == 0 || this->Skeleton->Order.size() != n || this->Skeleton->Parents.size() != n ||
    this->Skeleton->InverseBind.size() != n)
  {
    return "Skeleton is empty or not finalized (Skeleton::Finalize)";
  }
  std::string e = CheckSpan(this->PoseLocal, 16 * n, "PoseLocal");
  if (e.empty())
  {
    e = CheckSpan(this->World, n, "World");
  }
  if (e.empty())
  {
    e = CheckSpan(this->Palette, n, "Palette");
  }
  if (e.empty() && !this->InverseBind.empty())
  {
    e = CheckSpan(this->InverseBind, n, "InverseBind (when not empty)");
  }
  return e.empty() ? e : e + " (PoseLocal 16 doubles a joint, " + std::to_string(n) + " joints)";
}

bool PosePaletteJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
#if ARMATURE_FK_X86
  if (affine::UseAvx())
  {
    return PoseToPaletteAvx(*this);
  }
#endif
  return PoseToPalette<affine::GenericKernel>(*this);
}

} // namespace armature
