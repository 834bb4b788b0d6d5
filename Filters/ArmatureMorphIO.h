// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between a mesh's morph target arrays (MorphWeights in field data, the
// MorphPosition_k / MorphNormal_k / MorphTangent_k point arrays, see docs/DataContract.md) and
// the core's MorphTarget views. Not wrapped: it exposes core types.
#ifndef ArmatureMorphIO_h
#define ArmatureMorphIO_h

#include "MorphJob.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;

namespace armature
{
namespace vtk
{

/// The morph targets of a mesh, as MorphJob reads them, with the arrays behind them.
struct MorphArrays
{
  std::vector<MorphTarget> Targets; ///< #T views into the arrays below
  std::vector<double> Weights;      ///< #T, the mesh's MorphWeights
  ScalarType Type = ScalarType::Float32;
  std::vector<vtkSmartPointer<vtkDataArray>> Keep; ///< contiguous copies, of Type
};

/// Reads the morph targets of `mesh` (numberOfPoints points) for streams of `type` (Float32
/// or Float64; deltas of the other type are converted). No MorphWeights field array: no
/// targets (Targets empty) and "". The rules, each with one message naming the array:
/// MorphWeights is a numeric array with 1 component, its values finite (#T = its tuples);
/// each delta array (optional, any subset per target) is numeric with 3 components and one
/// tuple per point, and its k is below #T. Returns "" or the message.
std::string ReadMorphTargets(vtkDataSet* mesh,
  vtkIdType numberOfPoints,
  ScalarType type,
  MorphArrays& out);

} // namespace vtk
} // namespace armature

#endif
