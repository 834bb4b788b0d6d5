// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: a morphing mesh at two times. A sphere with two morph targets (target 0
// stretches it along x, target 1 raises a bump on its top half) skinned to one joint; the
// skeleton, saved as .vtp with a weights channel (path 3, LINEAR, weights 0 at t = 0 and 1 at
// t = 1) as docs/DataContract.md describes it, is read back by vtkSkeletonReader, and
// vtkSkinningFilter is asked for t = 0.25 (left) and t = 0.9 (right). Also checks every point
// against the deltas' formula at both times, so image and numbers agree.
#include "vtkSkeletonBuilder.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace
{

vtkSmartPointer<vtkPolyData> MorphedSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  joints->SetNumberOfTuples(n);
  joints->FillValue(0);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  weights->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> stretch, bump;
  stretch->SetName("MorphPosition_0");
  bump->SetName("MorphPosition_1");
  for (vtkFloatArray* d : { stretch.Get(), bump.Get() })
  {
    d->SetNumberOfComponents(3);
    d->SetNumberOfTuples(n);
  }
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    const float w[4] = { 1, 0, 0, 0 };
    weights->SetTypedTuple(v, w);
    stretch->SetTuple3(v, 1.6 * p[0], 0, 0);
    bump->SetTuple3(v, 0, p[1] > 0 ? 2.8 * p[1] * p[1] : 0, 0);
  }
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  mesh->GetPointData()->AddArray(stretch);
  mesh->GetPointData()->AddArray(bump);
  vtkNew<vtkDoubleArray> defaults;
  defaults->SetName("MorphWeights");
  defaults->SetNumberOfTuples(2);
  defaults->FillValue(0);
  vtkNew<vtkStringArray> node;
  node->SetName("MorphNode");
  node->InsertNextValue("blob");
  mesh->GetFieldData()->AddArray(defaults);
  mesh->GetFieldData()->AddArray(node);
  return mesh;
}

/// The one-joint skeleton with its clip: morph node "blob" (2 targets), weights 0 -> 1.
bool WriteSkeleton(const std::string& file)
{
  vtkNew<vtkSkeletonBuilder> builder;
  builder->AddJoint("root", nullptr, 0, 0, 0);
  builder->Update();
  vtkNew<vtkPolyData> skeleton;
  skeleton->DeepCopy(builder->GetOutput());
  vtkFieldData* fd = skeleton->GetFieldData();
  vtkNew<vtkStringArray> nodes;
  nodes->SetName("MorphNodes");
  nodes->InsertNextValue("blob");
  vtkNew<vtkIntArray> targets;
  targets->SetName("MorphNodeTargets");
  targets->InsertNextValue(2);
  vtkNew<vtkStringArray> clips;
  clips->SetName("ClipNames");
  clips->InsertNextValue("grow");
  vtkNew<vtkIntArray> channels;
  channels->SetName("ClipChannels");
  channels->SetNumberOfComponents(4);
  const int channel[4] = { 0, 0, 3, 1 }; // clip 0, morph node 0, weights, LINEAR
  channels->InsertNextTypedTuple(channel);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetName("ClipChannelKeyOffsets");
  offsets->InsertNextValue(0);
  offsets->InsertNextValue(2);
  vtkNew<vtkDoubleArray> times;
  times->SetName("ClipKeyTimes");
  times->InsertNextValue(0);
  times->InsertNextValue(1);
  vtkNew<vtkDoubleArray> values;
  values->SetName("ClipKeyValues");
  for (double v : { 0.0, 0.0, 1.0, 1.0 })
  {
    values->InsertNextValue(v);
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         nodes, targets, clips, channels, offsets, times, values })
  {
    fd->AddArray(a);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(skeleton);
  return writer->Write() == 1;
}

} // namespace

int TestMorphTargetsTwoTimes(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string file = std::string(tempDirC) + "/TestMorphTargetsTwoTimes.vtp";
  if (!WriteSkeleton(file))
  {
    std::cerr << "cannot write " << file << "\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> mesh = MorphedSphere();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(480, 260);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  const double times[2] = { 0.25, 0.9 };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSkeletonReader> skeleton;
    skeleton->SetFileName(file.c_str());
    vtkNew<vtkSkinningFilter> skin;
    skin->SetInputData(mesh);
    skin->SetSkeletonConnection(skeleton->GetOutputPort());
    if (!skin->UpdateTimeStep(times[i]))
    {
      std::cerr << "skinning failed at t = " << times[i] << "\n";
      return EXIT_FAILURE;
    }
    vtkNew<vtkPolyData> posed;
    posed->DeepCopy(skin->GetPolyDataOutput());
    // Every point against the deltas' formula: x (1 + 1.6 w), y + 2.8 w y^2 on the top half.
    const double w = times[i];
    double worst = 0;
    for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      mesh->GetPoint(v, p);
      posed->GetPoint(v, q);
      const double expected[3] = {
        p[0] * (1 + 1.6 * w), p[1] + (p[1] > 0 ? 2.8 * w * p[1] * p[1] : 0), p[2]
      };
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(q[c] - expected[c]));
      }
    }
    double b[6];
    posed->GetBounds(b);
    std::cout << "t = " << w << ": x up to " << b[1] << ", top at " << b[3] << ", max error "
              << worst << "\n";
    if (!(worst < 1e-6))
    {
      std::cerr << "the morphed points are wrong at t = " << w << "\n";
      return EXIT_FAILURE;
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(posed);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.55, 0.35);
    actor->GetProperty()->SetSpecular(0.2);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0.2, 0);
    camera->SetPosition(0.6, 1.4, 6.5);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange(-2, 2, -1, 2, -1, 1);
    window->AddRenderer(renderer);
  }
  window->Render();
  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
