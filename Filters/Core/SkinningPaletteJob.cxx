// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkinningPaletteJob.h"

#include "AffineKernels.h"

#include <string>

namespace armature
{

namespace
{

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
    Kernel::MultiplyToPalette(
      world[j], inverseBind[j], skinning ? skinning + j : nullptr, palette[j]);
  }
}

} // namespace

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
  if (affine::UseAvx())
  {
    RunPalette<affine::AvxKernel>(*this);
    return true;
  }
#endif
  RunPalette<affine::GenericKernel>(*this);
  return true;
}

} // namespace armature
