// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: the sample arm with blended skinning at three times of its clip (bind
// pose; elbow 60 and wrist 35 degrees; elbow 110 and wrist 50 degrees), the skin
// semi-transparent over the skeleton, one viewport per pose.
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <memory>
#include <vector>

int TestSampleArmPoses(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(660, 240);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[3] = { 0.0, 0.5, 1.0 };
  std::vector<std::unique_ptr<armature_test::ArmScene>> scenes;
  for (int i = 0; i < 3; ++i)
  {
    scenes.emplace_back(new armature_test::ArmScene(true));
    armature_test::ArmScene& scene = *scenes.back();
    // Front faces only, so the skeleton is seen through one layer of skin.
    scene.Skin->GetProperty()->SetOpacity(0.35);
    scene.Skin->GetProperty()->BackfaceCullingOn();
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
    scene.AddTo(renderer);
    armature_test::FrameArm(renderer);
    // Each viewport shows its own time: set it on that renderer's props only.
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, times[i]);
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
