// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Downstream use of an installed Armature: a two-joint arm bent 90 degrees at the elbow skins
// three points; prints them and exits 0 when they match the closed form.
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->SetJointRotation("forearm", 90, 0, 0, 1);

  // (2, 0, 0) on the upper arm, (4, 0, 0) blended 50/50, (6, 0, 0) on the forearm.
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(2);
  const double xs[3] = { 2, 4.5, 6 };
  const float ws[3][2] = { { 1, 0 }, { 0.5f, 0.5f }, { 0, 1 } };
  for (int i = 0; i < 3; ++i)
  {
    points->InsertNextPoint(xs[i], 0, 0);
    joints->InsertNextTuple2(0, 1);
    weights->InsertNextTuple2(ws[i][0], ws[i][1]);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);

  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(mesh);
  skin->SetSkeletonConnection(arm->GetOutputPort());
  skin->Update();
  vtkPolyData* out = vtkPolyData::SafeDownCast(skin->GetOutput());
  const double expected[3][3] = { { 2, 0, 0 }, { 4.25, 0.25, 0 }, { 4, 2, 0 } };
  bool ok = out && out->GetNumberOfPoints() == 3;
  for (vtkIdType i = 0; ok && i < 3; ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    std::cout << "point " << i << ": " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (int k = 0; k < 3; ++k)
    {
      ok = ok && std::abs(p[k] - expected[i][k]) < 1e-5;
    }
  }
  std::cout << (ok ? "downstream skinning ok" : "downstream skinning WRONG") << "\n";
  return ok ? 0 : 1;
}
