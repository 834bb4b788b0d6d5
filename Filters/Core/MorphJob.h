// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Morph targets (glTF blend shapes): v = v_0 + sum_k w_k d_k for positions, normals and
// tangents, on raw interleaved arrays.
#ifndef MorphJob_h
#define MorphJob_h

#include "ArmatureJob.h"
#include "ArmatureSpan.h"
#include "SkinningJob.h" // For VertexStream

#include <cstddef>
#include <string>

namespace armature
{

/// The deltas of one morph target, each #V by 3 elements of the job's Type (glTF's target
/// POSITION, NORMAL and TANGENT: tangent deltas have no w). A target without deltas for a
/// stream has that span empty (and null); a stream's deltas are ignored when the job has no
/// such stream.
struct MorphTarget
{
  ConstBytes Positions;
  ConstBytes Normals;
  ConstBytes Tangents;
};

/// Applies #T morph targets to #V vertices:
///
///   Points.Out   = Points.In   + sum_k Weights[k] Targets[k].Positions
///   Normals.Out  = Normals.In  + sum_k Weights[k] Targets[k].Normals      (not renormalised)
///   Tangents.Out = Tangents.In + sum_k Weights[k] Targets[k].Tangents     (xyz; w copied)
///
/// Targets whose weight is 0 are skipped (their deltas are never read). The sums are computed
/// in double precision and rounded once when stored. In == Out is allowed, so a morph can run
/// in place in the skinning job's input buffer (glTF morphs before it skins): run both on the
/// same range, morph first, for a fused pass over each chunk.
///
/// Every stream, and every delta, is of one Type (Float32 or Float64). Normals and tangents
/// are optional (absent: In empty and null, as in SkinningJob). Range job (ArmatureJob.h):
/// Run(begin, end) is thread-safe for disjoint ranges and allocates nothing.
struct MorphJob
{
  std::size_t NumberOfVertices = 0;
  ScalarType Type = ScalarType::Float32;
  Span<const MorphTarget> Targets; ///< #T
  Span<const double> Weights;      ///< #T, finite
  VertexStream Points;             ///< required
  VertexStream Normals;            ///< optional, 3 components
  VertexStream Tangents;           ///< optional, 3 or 4 components

  /// "" when the job is well formed (types, components, every span's size covering #V
  /// vertices, as many weights as targets, weights finite), else the reason.
  std::string Validate() const;

  /// Morphs vertices [begin, end) clamped to [0, #V). Requires Validate() == "".
  void Run(std::size_t begin, std::size_t end) const;

  /// Validates, then morphs all #V vertices on this thread; false (nothing written) when
  /// Validate() reports an error.
  bool Run() const;
};

} // namespace armature

#endif
