// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: the candy wrapper. A striped cylinder whose far half is twisted 160
// degrees about its axis, skinned with linear blending (left: the cross-section collapses
// where the weights blend) and with dual quaternions (right: it keeps its radius and the
// stripes spiral). Also asserts the mid cross-section's radius in
// both, so the image and the numbers agree.
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>

namespace
{

constexpr int Rings = 81; // x in [0, 8], ring 40 at the twisting joint (x = 4)
constexpr int Sides = 48;

// A radius-1 cylinder along x with caps, 8 stripes around it (point scalar "Stripe"), weights
// blending from the root to the twisting joint over x in [2, 6].
vtkSmartPointer<vtkPolyData> StripedCylinder()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkFloatArray> stripe;
  stripe->SetName("Stripe");
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  auto add = [&](double x, double y, double z, double s)
  {
    points->InsertNextPoint(x, y, z);
    stripe->InsertNextValue(static_cast<float>(s));
    const float w1 = static_cast<float>(std::min(1.0, std::max(0.0, (x - 2) / 4)));
    const unsigned char j[4] = { 0, 1, 0, 0 };
    const float w[4] = { 1 - w1, w1, 0, 0 };
    joints->InsertNextTypedTuple(j);
    weights->InsertNextTypedTuple(w);
  };
  for (int r = 0; r < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const double a = 2 * M_PI * s / Sides;
      add(8.0 * r / (Rings - 1), std::cos(a), std::sin(a), (s / 6) % 2);
    }
  }
  for (int r = 0; r + 1 < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const vtkIdType a = r * Sides + s, b = r * Sides + (s + 1) % Sides;
      const vtkIdType q[4] = { a, b, b + Sides, a + Sides };
      polys->InsertNextCell(4, q);
    }
  }
  const vtkIdType start = points->GetNumberOfPoints();
  add(0, 0, 0, 0.5);
  add(8, 0, 0, 0.5);
  for (int s = 0; s < Sides; ++s)
  {
    const vtkIdType a = s, b = (s + 1) % Sides, last = (Rings - 1) * Sides;
    const vtkIdType c0[3] = { start, a, b };
    const vtkIdType c1[3] = { start + 1, last + b, last + a };
    polys->InsertNextCell(3, c0);
    polys->InsertNextCell(3, c1);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  mesh->GetPointData()->SetScalars(stripe);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SetFeatureAngle(60);
  normals->AutoOrientNormalsOn();
  normals->Update();
  return normals->GetOutput();
}

// Mean distance from the x axis of the ring at the joint (x = 4).
double MidRadius(vtkPolyData* skinned, vtkPolyData* rest)
{
  double sum = 0;
  int n = 0;
  for (vtkIdType v = 0; v < rest->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    rest->GetPoint(v, p);
    skinned->GetPoint(v, q);
    if (std::abs(p[0] - 4) < 1e-9 && std::abs(p[1] * p[1] + p[2] * p[2] - 1) < 1e-9)
    {
      sum += std::sqrt(q[1] * q[1] + q[2] * q[2]);
      ++n;
    }
  }
  return n ? sum / n : -1;
}

} // namespace

int TestSkinningDualQuaternionTwist(int argc, char* argv[])
{
  vtkNew<vtkSkeletonBuilder> skeleton;
  skeleton->AddJoint("root", nullptr, 0, 0, 0);
  skeleton->AddJoint("twist", "root", 4, 0, 0);
  skeleton->AddJoint("end", "twist", 4, 0, 0);
  skeleton->SetJointRotation("twist", 160, 1, 0, 0);
  vtkSmartPointer<vtkPolyData> cylinder = StripedCylinder();

  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(3);
  lut->SetTableRange(0, 1);
  lut->SetTableValue(0, 0.92, 0.9, 0.85);
  lut->SetTableValue(1, 0.6, 0.6, 0.6);
  lut->SetTableValue(2, 0.85, 0.25, 0.2);
  lut->Build();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(640, 260);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  double radius[2];
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSkinningFilter> skin;
    skin->SetMethod(i == 0 ? vtkSkinningFilter::LINEAR : vtkSkinningFilter::DUAL_QUATERNION);
    skin->SetInputData(cylinder);
    skin->SetSkeletonConnection(skeleton->GetOutputPort());
    skin->Update();
    radius[i] = MidRadius(skin->GetPolyDataOutput(), cylinder);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(skin->GetOutputPort());
    mapper->SetLookupTable(lut);
    mapper->SetScalarRange(0, 1);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.2);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(4, 0, 0);
    camera->SetPosition(2, 6, 15);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange(-2, 10, -3, 3, -3, 3);
    window->AddRenderer(renderer);
  }
  window->Render();
  std::cout << "mid cross-section radius: LBS " << radius[0] << ", DQS " << radius[1] << "\n";
  // LBS: |(1 + R(160)) / 2| = cos(80 degrees) ~ 0.17; DQS keeps 1.
  if (!(std::abs(radius[1] - 1) < 0.05 && radius[0] < 0.5))
  {
    std::cerr << "unexpected radii\n";
    return EXIT_FAILURE;
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
