// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: the sample arm skin with weights computed from its skeleton
// (vtkSkinWeights, bone heat) instead of the sample arm's weight table. Left: the bind pose painted
// with the forearm's computed weight. Middle and right: the arm at its clip's strongest bend (elbow
// 110, wrist 50 degrees) skinned with those weights, linear blending and dual quaternions, skin
// semi-transparent over the skeleton. Also asserts that the computed weights sum to one everywhere.
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinWeightColoring.h"
#include "vtkSkinWeights.h"

#include "vtkDataArray.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

int TestSkinWeightsSampleArm(int argc, char* argv[])
{
  // The sample arm's skin with its table weights removed.
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(armature::example::MakeArmMesh(true));
  mesh->GetPointData()->RemoveArray("JOINTS_0");
  mesh->GetPointData()->RemoveArray("WEIGHTS_0");
  vtkSmartPointer<vtkSkeletonBuilder> skeleton = armature::example::MakeArmSkeleton();
  vtkNew<vtkSkinWeights> weights;
  weights->SetInputData(mesh);
  weights->SetSkeletonConnection(skeleton->GetOutputPort());
  weights->Update();
  vtkPolyData* weighted = weights->GetOutput();
  vtkDataArray* w = weighted->GetPointData()->GetArray("WEIGHTS_0");
  if (!w || w->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    std::cerr << "no computed weights\n";
    return EXIT_FAILURE;
  }
  for (vtkIdType v = 0; v < w->GetNumberOfTuples(); ++v)
  {
    const double sum =
      w->GetComponent(v, 0) + w->GetComponent(v, 1) + w->GetComponent(v, 2) + w->GetComponent(v, 3);
    if (std::abs(sum - 1) > 1e-5)
    {
      std::cerr << "vertex " << v << ": weights sum to " << sum << "\n";
      return EXIT_FAILURE;
    }
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(660, 240);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  // Left: the computed forearm weight in the bind pose.
  vtkNew<vtkSkinWeightColoring> coloring;
  coloring->SetInputConnection(weights->GetOutputPort());
  coloring->SetSkeletonConnection(skeleton->GetOutputPort());
  coloring->SetJointName("forearm");
  vtkNew<vtkLookupTable> table;
  vtkSkinWeightColoring::BuildWeightLookupTable(table);
  vtkNew<vtkPolyDataMapper> paintMapper;
  paintMapper->SetInputConnection(coloring->GetOutputPort());
  paintMapper->SetLookupTable(table);
  paintMapper->SetScalarRange(0, 1);
  paintMapper->SetScalarModeToUsePointData();
  vtkNew<vtkActor> paint;
  paint->SetMapper(paintMapper);
  vtkNew<vtkRenderer> left;
  left->SetViewport(0, 0, 1 / 3.0, 1);
  left->SetBackground(0.18, 0.2, 0.24);
  left->AddActor(paint);
  armature_test::FrameArm(left);
  window->AddRenderer(left);

  // Middle and right: bent, LBS and DQS.
  std::vector<std::unique_ptr<armature_test::ArmScene>> scenes;
  for (int i = 0; i < 2; ++i)
  {
    scenes.emplace_back(new armature_test::ArmScene(true));
    armature_test::ArmScene& scene = *scenes.back();
    scene.Skinning->SetInputConnection(weights->GetOutputPort());
    scene.Skinning->SetMethod(
      i == 0 ? vtkSkinningFilter::LINEAR : vtkSkinningFilter::DUAL_QUATERNION);
    scene.Skin->GetProperty()->SetOpacity(0.35);
    scene.Skin->GetProperty()->BackfaceCullingOn();
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport((i + 1) / 3.0, 0, (i + 2) / 3.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
    scene.AddTo(renderer);
    armature_test::FrameArm(renderer);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, 1.0);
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
