// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between skinned-mesh point arrays (JOINTS_n / WEIGHTS_n) and the core's
// VertexWeights, shared by vtkSkinWeights and vtkSkinWeightTools. Not wrapped.
#ifndef ArmatureSkinWeightsIO_h
#define ArmatureSkinWeightsIO_h

#include "SkinWeights.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkPointData;
class vtkPolyData;

namespace armature
{
namespace vtk
{

/// The polygons of `mesh` as triangles (#F by 3 point ids): each polygon fanned from its first
/// point, each strip unrolled with every other triangle flipped so that orientation stays
/// consistent. Vertices and lines are ignored.
void CollectTriangles(vtkPolyData* mesh, std::vector<std::int64_t>& triangles);

/// Reads every JOINTS_s / WEIGHTS_s pair (as ReadInfluenceSets does, with its messages) into
/// `out`, whose stride is the total number of components. Weights must be finite and
/// non-negative and the joints of non-zero weights non-negative. Returns "" or a message
/// naming the array or vertex.
std::string ReadWeights(vtkPointData* pd, std::int64_t numberOfPoints, VertexWeights& out);

/// Removes every JOINTS_* and WEIGHTS_* array from `pd`, then adds ceil(K / 4) sets of 4
/// components: JOINTS_s (vtkUnsignedShortArray, or vtkUnsignedIntArray when a joint index
/// exceeds 65535) and WEIGHTS_s (vtkFloatArray), slots beyond K zero.
void WriteWeights(const VertexWeights& weights, vtkPointData* pd);

} // namespace vtk
} // namespace armature

#endif
