// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkinningJobCommon.h"

#include "ArmatureSkinningSimd.h"

#include <cstdlib>

namespace armature
{

namespace simd
{

SkinningKernel EnvironmentKernel()
{
  static const SkinningKernel kernel = []
  {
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

bool CpuHasAvx512()
{
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
    __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
    __builtin_cpu_supports("fma");
  return has;
}
#endif

} // namespace simd

namespace skinning
{

std::string CheckStream(const VertexStream& s, const char* what, bool tangent)
{
  if (!s.Out.data())
  {
    return std::string(what) + " has no output array";
  }
  if (!simd::IsReal(s.Type))
  {
    return std::string(what) + " must be float or double";
  }
  if (s.Components != 3 && !(tangent && s.Components == 4))
  {
    return std::string(what) +
      (tangent ? " must have 3 or 4 components" : " must have 3 components");
  }
  return std::string();
}

std::string CheckStreamSize(const VertexStream& s, const char* what, std::size_t numberOfVertices)
{
  // Jobs validate every step: the messages are built only for a stream that fails.
  if (RawArrayFits(s.In, numberOfVertices, s.Components, s.Type) &&
    RawArrayFits(s.Out, numberOfVertices, s.Components, s.Type))
  {
    return std::string();
  }
  std::string e =
    CheckRawArray(s.In, numberOfVertices, s.Components, s.Type, std::string("the input ") + what);
  if (e.empty())
  {
    e = CheckRawArray(
      s.Out, numberOfVertices, s.Components, s.Type, std::string("the output ") + what);
  }
  return e;
}

std::string CheckInfluenceSet(const InfluenceSet& set,
  std::size_t index,
  std::size_t numberOfVertices)
{
  if (simd::IsInteger(set.JointType) && simd::IsReal(set.WeightType) && set.Components >= 1 &&
    RawArrayFits(set.Joints, numberOfVertices, set.Components, set.JointType) &&
    RawArrayFits(set.Weights, numberOfVertices, set.Components, set.WeightType))
  {
    return std::string(); // no message built for a set that passes
  }
  const std::string s = std::to_string(index);
  if (!simd::IsInteger(set.JointType))
  {
    return "joint indices of influence set " + s + " must be integers";
  }
  if (!simd::IsReal(set.WeightType))
  {
    return "weights of influence set " + s + " must be float or double";
  }
  if (set.Components < 1)
  {
    return "influence set " + s + " has no components";
  }
  std::string e = CheckRawArray(set.Joints,
    numberOfVertices,
    set.Components,
    set.JointType,
    "the joint indices of influence set " + s);
  if (e.empty())
  {
    e = CheckRawArray(set.Weights,
      numberOfVertices,
      set.Components,
      set.WeightType,
      "the weights of influence set " + s);
  }
  return e;
}

std::string ValidateVertexInputs(std::size_t numberOfVertices,
  Span<const InfluenceSet> influences,
  const VertexStream& points,
  const VertexStream& normals,
  const VertexStream& tangents)
{
  if (!points.Present())
  {
    return "no points to skin";
  }
  if (!influences.data() && !influences.empty())
  {
    return "the influence sets are null but " + std::to_string(influences.size()) + " are given";
  }
  const struct
  {
    const VertexStream& Stream;
    const char* What;
    bool Tangent;
  } streams[] = {
    { points, "points", false }, { normals, "normals", false }, { tangents, "tangents", true }
  };
  for (const auto& s : streams)
  {
    if (!s.Stream.Present())
    {
      continue;
    }
    std::string e = CheckStream(s.Stream, s.What, s.Tangent);
    if (e.empty())
    {
      e = CheckStreamSize(s.Stream, s.What, numberOfVertices);
    }
    if (!e.empty())
    {
      return e;
    }
  }
  for (std::size_t s = 0; s < influences.size(); ++s)
  {
    std::string e = CheckInfluenceSet(influences[s], s, numberOfVertices);
    if (!e.empty())
    {
      return e;
    }
  }
  return std::string();
}

SkinningKernel SelectKernel(SkinningKernel requested, bool fastEligible)
{
  if (requested == SkinningKernel::Auto)
  {
    requested = simd::EnvironmentKernel();
  }
  if (requested == SkinningKernel::Reference || !fastEligible)
  {
    return SkinningKernel::Reference;
  }
  // A forced kernel the CPU lacks falls back as Auto would.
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

} // namespace skinning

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
      return simd::CpuHasAvx512();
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

} // namespace armature
