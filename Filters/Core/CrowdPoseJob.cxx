// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CrowdPoseJob.h"

#include "LocalToWorldJob.h"
#include "SkinningPaletteJob.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace armature
{

std::string CrowdPoseJob::Validate() const
{
  if (!this->Skeleton)
  {
    return "Skeleton is null";
  }
  const std::size_t joints = this->Skeleton->size();
  if (joints == 0 || this->Skeleton->Order.size() != joints ||
    this->Skeleton->InverseBind.size() != joints || this->Skeleton->Parents.size() != joints)
  {
    return "Skeleton is empty or not finalized (Skeleton::Finalize)";
  }
  if (!this->Sampler)
  {
    return "Sampler is null";
  }
  const std::size_t n = this->Times.size();
  if (n > 0 && !this->Times.data())
  {
    return "Times is null but has a size of " + std::to_string(n);
  }
  for (std::size_t b = 0; b < n; ++b)
  {
    if (!std::isfinite(this->Times[b]))
    {
      return "Times[" + std::to_string(b) + "] is not finite";
    }
  }
  std::string e = CheckSpan(this->Palettes, n * joints, "Palettes");
  if (e.empty() && !this->Skinning.empty())
  {
    e = CheckSpan(this->Skinning, n * joints, "Skinning (when not empty)");
  }
  return e.empty()
    ? e
    : e + " (#B x #J = " + std::to_string(n) + " x " + std::to_string(joints) + " entries)";
}

std::size_t CrowdPoseJob::ScratchSize() const
{
  return this->Skeleton ? 2 * this->Skeleton->size() : 0;
}

void CrowdPoseJob::Run(std::size_t begin, std::size_t end, Span<Mat4> scratch) const
{
  assert(this->Validate().empty());
  const std::size_t joints = this->Skeleton->size();
  end = std::min(end, this->Times.size());
  if (scratch.size() < 2 * joints)
  {
    return;
  }
  const Span<Mat4> local(scratch.data(), joints);
  const Span<Mat4> world(scratch.data() + joints, joints);
  for (std::size_t b = begin; b < end; ++b)
  {
    this->Sampler->Sample(this->Times[b], local);
    // Both jobs were validated by the sizes above: their Run checks them again (#J entries).
    LocalToWorldJob{ this->Skeleton->Parents, this->Skeleton->Order, local, world }.Run();
    SkinningPaletteJob{ world,
      this->Skeleton->InverseBind,
      this->Skinning.empty() ? Span<Mat4>()
                             : Span<Mat4>(this->Skinning.data() + b * joints, joints),
      Span<Affine34<double>>(this->Palettes.data() + b * joints, joints) }
      .Run();
  }
}

bool CrowdPoseJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
  std::vector<Mat4> scratch(this->ScratchSize());
  this->Run(0, this->Times.size(), scratch);
  return true;
}

} // namespace armature
