// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedShortArray.h"

#include <glm/mat3x3.hpp>

#include <cmath>

namespace armature
{
namespace gltf
{

std::string BuildRigidInfluence(const armature::Mat4& inverseBind,
  int joint,
  std::size_t numberOfJoints,
  vtkPolyData* block)
{
  // The mesh's own coordinates are the joint's frame: the bind-pose mesh is M_id * v, so that
  // skinning gives M_ia M_id^-1 M_id v = M_ia v, the node's animated world transform.
  const armature::Mat4 bind = armature::AffineInverse(inverseBind);
  const glm::dmat3 linear(bind);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  vtkPoints* points = block->GetPoints();
  const vtkIdType n = points->GetNumberOfPoints();
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    points->GetPoint(v, p);
    const armature::Vec3 q = armature::Vec3(bind * glm::dvec4(p[0], p[1], p[2], 1.0));
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(static_cast<float>(q[c])))
      {
        return "vertex " + std::to_string(v) + " is NaN or infinite in the bind pose";
      }
    }
    points->SetPoint(v, q.x, q.y, q.z);
  }
  // Directions follow the same transform (renormalised), as the skinning filter does.
  auto direction = [n](vtkDataArray* a, const glm::dmat3& m)
  {
    if (!a || a->GetNumberOfComponents() < 3)
    {
      return;
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      const glm::dvec3 d =
        m * glm::dvec3(a->GetComponent(v, 0), a->GetComponent(v, 1), a->GetComponent(v, 2));
      const double len = glm::length(d);
      for (int c = 0; c < 3; ++c)
      {
        a->SetComponent(v, c, len > 0 ? d[c] / len : 0.0);
      }
    }
  };
  direction(block->GetPointData()->GetNormals(), normalMatrix);
  vtkDataArray* tangents = block->GetPointData()->GetTangents();
  direction(tangents ? tangents : block->GetPointData()->GetArray("Tangents"), linear);

  vtkSmartPointer<vtkDataArray> joints;
  if (numberOfJoints <= 65536)
  {
    joints = vtkSmartPointer<vtkUnsignedShortArray>::New();
  }
  else
  {
    joints = vtkSmartPointer<vtkIntArray>::New();
  }
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  joints->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  weights->SetNumberOfTuples(n);
  for (vtkIdType v = 0; v < n; ++v)
  {
    const double j[4] = { static_cast<double>(joint), 0, 0, 0 };
    const float w[4] = { 1, 0, 0, 0 };
    joints->SetTuple(v, j);
    weights->SetTypedTuple(v, w);
  }
  block->GetPointData()->AddArray(joints);
  block->GetPointData()->AddArray(weights);
  return std::string();
}

} // namespace gltf
} // namespace armature
