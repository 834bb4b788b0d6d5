// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between a skinned mesh's influence point arrays (JOINTS_n / WEIGHTS_n, see
// docs/DataContract.md) and the core's InfluenceSet views. The one reader of those arrays:
// vtkSkinningFilter, vtkSkinWeightTools (through ReadWeights) and Rendering's
// vtkSkinnedPolyDataMapper and vtkSkinWeightColoring all call it, so each rule has one
// message. Not wrapped: it exposes core types.
#ifndef ArmatureInfluenceIO_h
#define ArmatureInfluenceIO_h

#include "vtkArmatureFiltersModule.h" // For export macro

#include "SkinningJob.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <utility>
#include <vector>

class vtkDataArray;
class vtkPointData;

namespace armature
{
namespace vtk
{

/// The influence sets of a mesh, as the core reads them, with the arrays behind them.
struct InfluenceArrays
{
  /// One per JOINTS_s / WEIGHTS_s pair, s = 0, 1, ...; the views point into Joints[s] and
  /// Weights[s].
  std::vector<InfluenceSet> Sets;
  /// Per set, contiguous (the input array, or a copy of it held in Keep).
  std::vector<vtkDataArray*> Joints;
  std::vector<vtkDataArray*> Weights;
  std::vector<vtkSmartPointer<vtkDataArray>> Keep;
  /// The input arrays (joints, weights, per set) and their MTimes: what a caller compares to
  /// check the influences once per change rather than once per execution.
  std::vector<std::pair<vtkDataArray*, vtkMTimeType>> Stamp;
};

/// Reads every JOINTS_s / WEIGHTS_s pair of `pd` into `out`. The rules, each with one message
/// naming the arrays: the sets are numbered from 0 without gaps, both arrays of a pair are
/// present, joints are an integer array, weights a float or double array, both have the same
/// number of components and one tuple per point (`numberOfPoints`), and there is at least
/// one set. Returns "" or the message; `out` is complete only on "". The values themselves
/// (finite weights, joint indices in range) are checked by CheckInfluences.
VTKARMATUREFILTERS_EXPORT std::string ReadInfluenceSets(vtkPointData* pd,
  vtkIdType numberOfPoints,
  InfluenceArrays& out);

} // namespace vtk
} // namespace armature

#endif
