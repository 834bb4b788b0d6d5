// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to SkinWeights.cxx and SkinWeightTools.cxx (not installed, not wrapped): the
// OpenMesh triangle mesh the weight computations walk for connectivity.
#ifndef SkinWeightsMesh_h
#define SkinWeightsMesh_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cstdint>

namespace armature
{
namespace detail
{

struct WeightMeshTraits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  VertexAttributes(OpenMesh::Attributes::None);
  FaceAttributes(OpenMesh::Attributes::None);
  EdgeAttributes(OpenMesh::Attributes::None);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using WeightMesh = OpenMesh::TriMesh_ArrayKernelT<WeightMeshTraits>;

/// Vertex v of the mesh is point v (positions may be empty: connectivity only). Triangles
/// with a repeated or out-of-range index, and those OpenMesh refuses (complex edges or
/// vertices: non-manifold), are skipped and counted in `rejected`. OpenMesh's own error
/// stream is silenced meanwhile (the count is reported instead).
inline void BuildWeightMesh(std::size_t numberOfVertices,
  Span<const Vec3> points,
  Span<const std::int64_t> triangles,
  WeightMesh& mesh,
  std::size_t& rejected)
{
  mesh.clear();
  rejected = 0;
  mesh.reserve(numberOfVertices, 3 * triangles.size() / 2, triangles.size() / 3);
  for (std::size_t v = 0; v < numberOfVertices; ++v)
  {
    const Vec3 p = points.empty() ? Vec3(0.0) : points[v];
    mesh.add_vertex(WeightMesh::Point(p.x, p.y, p.z));
  }
  const bool wasEnabled = ::omerr().is_enabled();
  ::omerr().disable();
  const auto n = static_cast<std::int64_t>(numberOfVertices);
  for (std::size_t f = 0; f + 2 < triangles.size(); f += 3)
  {
    const std::int64_t a = triangles[f], b = triangles[f + 1], c = triangles[f + 2];
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n || a == b || b == c || a == c)
    {
      ++rejected;
      continue;
    }
    const OpenMesh::FaceHandle fh = mesh.add_face(WeightMesh::VertexHandle(static_cast<int>(a)),
      WeightMesh::VertexHandle(static_cast<int>(b)),
      WeightMesh::VertexHandle(static_cast<int>(c)));
    if (!fh.is_valid())
    {
      ++rejected;
    }
  }
  if (wasEnabled)
  {
    ::omerr().enable();
  }
}

} // namespace detail
} // namespace armature

#endif
