// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: root motion. walk.bvh split by vtkRootMotion (ground travel and heading):
// the skeleton plays in place at frame 120 over the first frame's ground position, drawn next
// to the path the hips travel over the take (yellow line on the floor, 344 points along +z).
#include "vtkBVHReader.h"
#include "vtkRootMotion.h"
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

int TestRootMotionPath(int argc, char* argv[])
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
  vtkNew<vtkRootMotion> split;
  split->SetInputConnection(reader->GetOutputPort());
  split->ExtractYawOn();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 300);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.15, 0.16, 0.2);
  window->AddRenderer(renderer);

  vtkNew<vtkSkeletonRepresentation> skeleton;
  skeleton->SetInputConnection(split->GetOutputPort());
  skeleton->SetColorModeToColorByJoint();
  renderer->AddViewProp(skeleton);
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputConnection(split->GetOutputPort(1));
  vtkNew<vtkActor> path;
  path->SetMapper(pathMapper);
  path->GetProperty()->SetColor(1.0, 0.85, 0.2);
  path->GetProperty()->SetLineWidth(3);
  path->GetProperty()->LightingOff();
  renderer->AddActor(path);
  vtkNew<vtkPlaneSource> floorSource;
  floorSource->SetOrigin(-12, 0, -40);
  floorSource->SetPoint1(28, 0, -40);
  floorSource->SetPoint2(-12, 0, 35);
  floorSource->SetResolution(8, 15);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floorSource->GetOutputPort());
  vtkNew<vtkActor> floor;
  floor->SetMapper(floorMapper);
  floor->GetProperty()->SetRepresentationToWireframe();
  floor->GetProperty()->SetColor(0.5, 0.55, 0.6);
  floor->GetProperty()->LightingOff();
  renderer->AddActor(floor);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(8, 8, -1);
  camera->SetPosition(100, 40, -1);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40);
  renderer->ResetCameraClippingRange(-20, 40, -5, 40, -50, 40);
  vtkSkeletonAnimationPlayer::SetRendererTime(renderer, time);
  window->Render();

  // The skeleton is in place: its hips over the path's first point, not the take's frame 120.
  double hips[3], start[3];
  split->GetOutput()->GetPoint(0, hips);
  split->GetPathOutput()->GetPoint(0, start);
  std::cout << "in-place hips at frame 120: " << hips[0] << " " << hips[1] << " " << hips[2]
            << "\n";
  if (std::abs(hips[0] - start[0]) > 1e-9 || std::abs(hips[2] - start[2]) > 1e-9 ||
    split->GetPathOutput()->GetNumberOfPoints() != 344)
  {
    std::cerr << "the skeleton is not in place or the path is incomplete\n";
    return EXIT_FAILURE;
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
