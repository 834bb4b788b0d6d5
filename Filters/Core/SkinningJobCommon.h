// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the rules SkinningJob and DualQuaternionSkinningJob share -- the
// validation of their vertex streams and influence sets, and the choice of kernel. Not
// installed, no VTK, no GLM.
#ifndef SkinningJobCommon_h
#define SkinningJobCommon_h

#include "SkinningJob.h"

#include <string>

namespace armature
{
namespace skinning
{

/// "" when a stream is usable (an output array, a real type, 3 components or, for tangents,
/// 3 or 4), else the reason, naming `what`.
std::string CheckStream(const VertexStream& s, const char* what, bool tangent);

/// "" when influence set `index` is usable for #V vertices: integer joints, real weights,
/// at least one component, both arrays covering #V x Components elements.
std::string CheckInfluenceSet(const InfluenceSet& set,
  std::size_t index,
  std::size_t numberOfVertices);

/// "" when a stream is usable for #V vertices (see CheckStream; In and Out covering #V x
/// Components elements).
std::string CheckStreamSize(const VertexStream& s, const char* what, std::size_t numberOfVertices);

/// The checks both jobs make of their streams and influence sets: points required, normals
/// and tangents optional (absent: In empty and null), each as CheckStream and CheckStreamSize,
/// every set as CheckInfluenceSet. "" or the first reason.
std::string ValidateVertexInputs(std::size_t numberOfVertices,
  Span<const InfluenceSet> influences,
  const VertexStream& points,
  const VertexStream& normals,
  const VertexStream& tangents);

/// The kernel a job runs: `requested` (Auto: the environment's choice) when the CPU has it,
/// else the fastest the CPU has; Reference when the job is not a fast-path job
/// (`fastEligible` false) or Reference is asked for.
SkinningKernel SelectKernel(SkinningKernel requested, bool fastEligible);

/// The validating Run of both jobs: false when job.Validate() reports an error, else all #V
/// vertices skinned on this thread and the zero-weight count stored (when asked for).
template <class Job>
bool RunValidated(const Job& job, std::size_t* zeroWeightVertices)
{
  if (!job.Validate().empty())
  {
    return false;
  }
  const std::size_t zero = job.Run(0, job.NumberOfVertices);
  if (zeroWeightVertices)
  {
    *zeroWeightVertices = zero;
  }
  return true;
}

} // namespace skinning
} // namespace armature

#endif
