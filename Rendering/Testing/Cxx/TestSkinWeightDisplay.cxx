// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: weight display on the sample arm posed at t = 0.5. Left: the forearm's
// weight (continuous blue-to-red table, scalar bar) on the blended skin. Right: the dominant
// joint (categorical table, scalar bar listing the joint names).
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinWeightColoring.h"
#include "vtkSkinWeightRepresentation.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkScalarBarActor.h"

int TestSkinWeightDisplay(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(640, 260);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  // Left: one joint's weight.
  armature_test::ArmScene left(true);
  vtkNew<vtkSkinWeightRepresentation> weight;
  weight->SetInputConnection(left.Skinning->GetOutputPort());
  weight->SetSkeletonConnection(left.Animation->GetOutputPort());
  weight->SetJointName("forearm");
  vtkNew<vtkRenderer> leftRenderer;
  leftRenderer->SetViewport(0, 0, 0.5, 1);
  leftRenderer->SetBackground(0.18, 0.2, 0.24);
  leftRenderer->AddViewProp(weight);

  // Right: the dominant joint.
  armature_test::ArmScene right(true);
  vtkNew<vtkSkinWeightRepresentation> dominant;
  dominant->SetInputConnection(right.Skinning->GetOutputPort());
  dominant->SetSkeletonConnection(right.Animation->GetOutputPort());
  dominant->SetColorModeToDominantJoint();
  vtkNew<vtkRenderer> rightRenderer;
  rightRenderer->SetViewport(0.5, 0, 1, 1);
  rightRenderer->SetBackground(0.18, 0.2, 0.24);
  rightRenderer->AddViewProp(dominant);

  for (vtkRenderer* renderer : { leftRenderer.GetPointer(), rightRenderer.GetPointer() })
  {
    armature_test::FrameArm(renderer);
    // Leave room for the scalar bar on the right.
    renderer->GetActiveCamera()->SetFocalPoint(5.2, 1.8, 0);
    renderer->GetActiveCamera()->SetPosition(5.2, -2.0, 24);
    renderer->ResetCameraClippingRange();
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, 0.5);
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
