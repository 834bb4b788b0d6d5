// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Writes the 2D sample arm as Armature files:
//   sample_arm_skeleton.vtp  upper arm, forearm (to-parent translation 4), hand (3), with a clip
//                          bending the elbow to 90 degrees and the wrist to -45 over 2 seconds;
//   sample_arm_mesh.vtp      a tube along the arm, rings every 0.5, weighted rigidly to each
//                          bone away from the joints and with the sample arm's 0.7/0.3, 0.5/0.5,
//                          0.3/0.7 table across the elbow and the wrist.
// usage: armature-sample-arm [--out DIR]
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
// Weights of (upper arm, forearm, hand) for a ring at x: the sample arm's weight table across each
// joint.
void RingWeights(double x, float w[3])
{
  const double table[3] = { 0.3, 0.5, 0.7 }; // share of the child bone at joint -0.5, 0, +0.5
  w[0] = w[1] = w[2] = 0;
  auto blend = [&](double joint, int parent, int child)
  {
    const double d = x - joint;
    if (std::abs(d) > 0.75)
    {
      return false;
    }
    const int i = d < -0.25 ? 0 : (d > 0.25 ? 2 : 1);
    w[child] = static_cast<float>(table[i]);
    w[parent] = static_cast<float>(1 - table[i]);
    return true;
  };
  if (!blend(4.0, 0, 1) && !blend(7.0, 1, 2))
  {
    w[x < 4 ? 0 : (x < 7 ? 1 : 2)] = 1;
  }
}

bool Write(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  if (!writer->Write())
  {
    std::cerr << "armature-sample-arm: error: cannot write " << path << "\n";
    return false;
  }
  std::cout << "wrote " << path << "\n";
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dir = ".";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      dir = argv[++i];
    }
    else
    {
      std::cerr << "usage: armature-sample-arm [--out DIR]\n";
      return 2;
    }
  }

  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<vtkKeyframeAnimation> clip;
  clip->SetInputConnection(arm->GetOutputPort());
  clip->SetClipName("bend");
  clip->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  clip->AddRotationKey("forearm", 2, 90, 0, 0, 1);
  clip->AddRotationKey("hand", 0, 0, 0, 0, 1);
  clip->AddRotationKey("hand", 2, -45, 0, 0, 1);
  clip->UpdateTimeStep(0.0);

  // The tube: rings of 16 points around the x axis, radius 0.4, x = 0, 0.5, ..., 8.
  const int rings = 17, sides = 16;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  for (int r = 0; r < rings; ++r)
  {
    const double x = 0.5 * r;
    float w[3];
    RingWeights(x, w);
    for (int s = 0; s < sides; ++s)
    {
      const double a = 2 * M_PI * s / sides;
      points->InsertNextPoint(x, 0.4 * std::cos(a), 0.4 * std::sin(a));
      normals->InsertNextTuple3(0, std::cos(a), std::sin(a));
      const unsigned char j[4] = { 0, 1, 2, 0 };
      const float wt[4] = { w[0], w[1], w[2], 0 };
      joints->InsertNextTypedTuple(j);
      weights->InsertNextTypedTuple(wt);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const vtkIdType q[4] = { r * sides + s,
        r * sides + (s + 1) % sides,
        (r + 1) * sides + (s + 1) % sides,
        (r + 1) * sides + s };
      quads->InsertNextCell(4, q);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);

  return Write(clip->GetOutput(), dir + "/sample_arm_skeleton.vtp") &&
      Write(mesh, dir + "/sample_arm_mesh.vtp")
    ? 0
    : 1;
}
