// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: animation layers. walk.bvh (CMU) at frame 120 with an additive layer that
// raises the left arm (shoulder 75 degrees about z, elbow 60 about x on top of the walk), masked
// to the left arm with SetLayerMask (everything 0, then LeftArm and its descendants 1). Left
// viewport: the walk alone; right viewport: the blend. Everything but the left arm must stay
// where the walk has it (checked on the joint points before the image).
#include "vtkBVHReader.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonBlend.h"
#include "vtkSkeletonRepresentation.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

#include <cmath>
#include <iostream>
#include <string>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

int TestSkeletonBlendLayers(int argc, char* argv[])
{
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh").c_str());
  reader->UpdateInformation();
  if (reader->GetNumberOfFrames() != 344)
  {
    std::cerr << "walk.bvh was not read\n";
    return EXIT_FAILURE;
  }
  const double time = 120 * reader->GetFrameTime();

  // The wave: rotations on the BVH rest skeleton (identity rest rotations), added on top.
  vtkNew<vtkKeyframeAnimation> wave;
  wave->SetInputConnection(reader->GetOutputPort());
  wave->AddRotationKey("LeftArm", 0.0, 75, 0, 0, 1);
  wave->AddRotationKey("LeftForeArm", 0.0, 60, 1, 0, 0);
  vtkNew<vtkSkeletonBlend> blend;
  blend->AddInputConnection(reader->GetOutputPort());
  blend->AddInputConnection(wave->GetOutputPort());
  blend->SetLayerModeToAdditive(1);
  blend->SetLayerMask(1, "Hips", 0.0, true);
  blend->SetLayerMask(1, "LeftArm", 1.0, true);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 400);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkPlaneSource> floorSource;
  floorSource->SetOrigin(-12, 0, -40);
  floorSource->SetPoint1(28, 0, -40);
  floorSource->SetPoint2(-12, 0, 20);
  floorSource->SetResolution(8, 12);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floorSource->GetOutputPort());
  vtkAlgorithm* sources[2] = { reader, blend };
  for (int v = 0; v < 2; ++v)
  {
    vtkNew<vtkSkeletonRepresentation> skeleton;
    skeleton->SetInputConnection(sources[v]->GetOutputPort());
    skeleton->SetColorModeToColorByJoint();
    vtkNew<vtkActor> floor;
    floor->SetMapper(floorMapper);
    floor->GetProperty()->SetRepresentationToWireframe();
    floor->GetProperty()->SetColor(0.5, 0.55, 0.6);
    floor->GetProperty()->LightingOff();
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(v / 2.0, 0, (v + 1) / 2.0, 1);
    renderer->SetBackground(0.15, 0.16, 0.2);
    renderer->AddViewProp(skeleton);
    renderer->AddActor(floor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(9.5, 15.5, -10.1);
    camera->SetPosition(45, 26, 42);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(34);
    renderer->ResetCameraClippingRange(-20, 40, -5, 40, -50, 30);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, time);
    window->AddRenderer(renderer);
  }
  window->Render();

  // Only the left arm moved: every other joint is where the walk has it; the left hand moved.
  vtkPolyData* walk = reader->GetOutput();
  vtkPolyData* blended = blend->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(walk->GetPointData()->GetAbstractArray("JointName"));
  if (!names || blended->GetNumberOfPoints() != walk->GetNumberOfPoints())
  {
    std::cerr << "the blend lost joints\n";
    return EXIT_FAILURE;
  }
  const std::string arm[] = {
    "LeftArm", "LeftForeArm", "LeftHand", "LeftFingerBase", "LeftHandIndex1", "LThumb"
  };
  double handMoved = 0.0;
  for (vtkIdType j = 0; j < walk->GetNumberOfPoints(); ++j)
  {
    double a[3], b[3];
    walk->GetPoint(j, a);
    blended->GetPoint(j, b);
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
    const std::string name = names->GetValue(j);
    bool inArm = false;
    for (const std::string& n : arm)
    {
      inArm = inArm || name.rfind(n, 0) == 0;
    }
    if (!inArm && d > 1e-9)
    {
      std::cerr << "joint " << name << " moved by " << d << " outside the masked arm\n";
      return EXIT_FAILURE;
    }
    if (name == "LeftHand")
    {
      handMoved = d;
    }
  }
  std::cout << "left hand moved by " << handMoved << "\n";
  if (handMoved < 2.0)
  {
    std::cerr << "the additive layer did not raise the arm\n";
    return EXIT_FAILURE;
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
