// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CrowdPoseJob.h"

#include "ArmatureSkinningSimd.h"
#include "TrackMath.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

// The lanes must round like the scalar functions they mirror: this file is compiled with
// -ffp-contract=off (Filters/Core/CMakeLists.txt), so that no variant fuses a multiply-add.

namespace armature
{

namespace
{

// Each instruction set poses L characters at once (SSE2 2, AVX2 4, AVX-512 8: one register of
// doubles), in its own namespace; the lanes are GCC / Clang vectors (vector_size).
constexpr int MaxLanes = 8;

namespace reference
{
#define ARMATURE_LANES_TARGET
#define ARMATURE_LANES_WIDTH 128
#include "CrowdPoseLanes.h"
} // namespace reference

#if ARMATURE_SKINNING_X86
namespace avx2
{
#define ARMATURE_LANES_TARGET __attribute__((target("avx2")))
#define ARMATURE_LANES_WIDTH 256
#include "CrowdPoseLanes.h"
} // namespace avx2

namespace avx512
{
#define ARMATURE_LANES_TARGET __attribute__((target("avx512f")))
#define ARMATURE_LANES_WIDTH 512
#include "CrowdPoseLanes.h"
} // namespace avx512
#endif

// Poses characters [begin, end) with a scratch of ScratchSize() doubles.
using PoseFunction = void (*)(const CrowdPoseJob&, std::size_t, std::size_t, double*);

PoseFunction ChoosePose(SkinningKernel kernel)
{
  if (kernel == SkinningKernel::Auto)
  {
    kernel = simd::EnvironmentKernel();
  }
#if ARMATURE_SKINNING_X86
  if ((kernel == SkinningKernel::Auto || kernel == SkinningKernel::AVX512) && simd::CpuHasAvx512())
  {
    return avx512::PoseRange;
  }
  if (kernel != SkinningKernel::Reference && simd::CpuHasAvx2())
  {
    return avx2::PoseRange;
  }
#endif
  return reference::PoseRange;
}

} // namespace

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
  if (this->Sampler->NumberOfJoints() != joints)
  {
    return "Sampler is prepared for " + std::to_string(this->Sampler->NumberOfJoints()) +
      " joints, not the skeleton's " + std::to_string(joints) + " (ClipSampler::Prepare)";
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
  // #J Lanes34 of the widest lanes, and room to align them to 64 bytes.
  return this->Skeleton ? this->Skeleton->size() * 12 * MaxLanes + 8 : 0;
}

void CrowdPoseJob::Run(std::size_t begin, std::size_t end, Span<double> scratch) const
{
  assert(this->Validate().empty());
  end = std::min(end, this->Times.size());
  if (scratch.size() < this->ScratchSize() || begin >= end)
  {
    return;
  }
  ChoosePose(this->Kernel)(*this, begin, end, scratch.data());
}

bool CrowdPoseJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
  std::vector<double> scratch(this->ScratchSize());
  this->Run(0, this->Times.size(), scratch);
  return true;
}

} // namespace armature
