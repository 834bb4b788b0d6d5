// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: walk.bvh (CMU, 38 joints with End Sites) read by vtkBVHReader and drawn by
// vtkSkeletonRepresentation (bones and joints coloured by joint) at frame 120 of 344 (t = 1 s,
// mid-stride: left foot forward), seen from the front-right (left viewport) and from the
// side (right viewport), over a floor grid at y = 0. The cameras are fixed numbers, so a change
// in the reader (hierarchy, channel order, degrees, End Site offsets, sampling) or in the
// glyphs shows up in the image.
#include "vtkBVHReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonRepresentation.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cmath>
#include <iostream>
#include <string>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

int TestBVHSkeleton(int argc, char* argv[])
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

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 400);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  // At frame 120 the hips are at (9.5052, 17.1772, -10.0934) (file units, y up, walking along
  // +z from z = -30 to 29).
  struct View
  {
    double Position[3];
  };
  const View views[2] = { { { 45, 24, 42 } }, { { 75, 16, -10.1 } } };
  vtkNew<vtkPlaneSource> floorSource;
  floorSource->SetOrigin(-12, 0, -40);
  floorSource->SetPoint1(28, 0, -40);
  floorSource->SetPoint2(-12, 0, 20);
  floorSource->SetResolution(8, 12);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floorSource->GetOutputPort());
  for (int v = 0; v < 2; ++v)
  {
    vtkNew<vtkSkeletonRepresentation> skeleton;
    skeleton->SetInputConnection(reader->GetOutputPort());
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
    camera->SetFocalPoint(9.5, 13.5, -10.1);
    camera->SetPosition(views[v].Position);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange(-20, 40, -5, 40, -50, 30);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, time);
    window->AddRenderer(renderer);
  }
  window->Render();

  // The skeleton really is the take at frame 120 (not the rest pose or frame 0).
  vtkPolyData* pose = reader->GetOutput();
  double hips[3];
  pose->GetPoint(0, hips);
  std::cout << "hips at frame 120: " << hips[0] << " " << hips[1] << " " << hips[2] << "\n";
  if (pose->GetNumberOfPoints() != 38 || std::abs(hips[0] - 9.5052) > 1e-9 ||
    std::abs(hips[1] - 17.1772) > 1e-9 || std::abs(hips[2] - -10.0934) > 1e-9)
  {
    std::cerr << "unexpected pose\n";
    return EXIT_FAILURE;
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
