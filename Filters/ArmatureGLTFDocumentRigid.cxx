// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedShortArray.h"

namespace armature
{
namespace gltf
{

void BuildRigidInfluence(int joint, std::size_t numberOfJoints, vtkPolyData* block)
{
  // The block is in its joint's bind pose already (BuildMeshes moved it there): weight 1 on
  // the joint makes it follow the node's animated world transform.
  const vtkIdType n = block->GetNumberOfPoints();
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
}

} // namespace gltf
} // namespace armature
