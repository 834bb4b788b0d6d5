// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonAnimationPlayer on the sample arm, off screen: frames found from the mappers or a
// time source, FRAME_RATE and TIME_STEPS frames, SetAnimationTime reaching every pipeline in
// the window (skin and skeleton prop), PNG frames written with progress, frames that differ
// as the arm moves, a still scene, and the interactive timer set up and torn down.
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLabeledDataMapper.h"
#include "vtkPNGReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSphereSource.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{
double Difference(const std::string& a, const std::string& b)
{
  vtkNew<vtkPNGReader> ra, rb;
  ra->SetFileName(a.c_str());
  rb->SetFileName(b.c_str());
  ra->Update();
  rb->Update();
  vtkDataArray* pa = ra->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* pb = rb->GetOutput()->GetPointData()->GetScalars();
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return -1;
  }
  double sum = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    sum += std::abs(pa->GetVariantValue(i).ToDouble() - pb->GetVariantValue(i).ToDouble());
  }
  return sum / pa->GetNumberOfValues();
}
} // namespace

int TestSkeletonAnimationPlayer(int argc, char* argv[])
{
  const std::string tempDir = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string out = std::string(tempDir) + "/TestSkeletonAnimationPlayer";
  std::filesystem::remove_all(out);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(160, 120);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  ArmScene scene(true);
  scene.AddTo(renderer);
  FrameArm(renderer);

  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetFrameRate(4);
  // The 2 s clip at 4 frames per second, both ends included; its range found from the mappers.
  ARMATURE_CHECK(player->UpdateTimeInformation());
  ARMATURE_CHECK(player->GetNumberOfFrames() == 9);
  double range[2];
  player->GetTimeRange(range);
  ARMATURE_CHECK_NEAR(range[0], 0.0, 0);
  ARMATURE_CHECK_NEAR(range[1], 2.0, 0);
  ARMATURE_CHECK_NEAR(player->GetFrameTime(3), 0.75, 1e-12);
  ARMATURE_CHECK_NEAR(player->GetFrameTime(8), 2.0, 1e-12);
  player->SetPlayModeToTimeSteps(); // the clip's keys
  ARMATURE_CHECK(player->GetNumberOfFrames() == 5);
  ARMATURE_CHECK_NEAR(player->GetFrameTime(2), 1.0, 0);
  player->SetPlayModeToFrameRate();
  player->SetTimeSource(scene.Animation);
  ARMATURE_CHECK(player->GetNumberOfFrames() == 9);
  player->SetTimeSource(nullptr);

  // SetAnimationTime poses the skin and the skeleton prop at that time; the skeleton source
  // (no time of its own) is not re-executed for each frame.
  int builds = 0;
  vtkNew<vtkCallbackCommand> countBuilds;
  countBuilds->SetClientData(&builds);
  countBuilds->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  scene.Skeleton->AddObserver(vtkCommand::EndEvent, countBuilds);
  player->SetAnimationTime(1.0);
  const int buildsAfterFirst = builds;
  vtkDataObject* skin = scene.Skinning->GetOutputDataObject(0);
  ARMATURE_CHECK_NEAR(skin->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0, 0);
  vtkDataObject* glyphs = scene.Bones->GetGlyphFilter()->GetOutputDataObject(0);
  ARMATURE_CHECK_NEAR(glyphs->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0, 0);
  double bounds[6];
  vtkPolyData::SafeDownCast(glyphs)->GetBounds(bounds);
  ARMATURE_CHECK(bounds[3] > 2.5); // the elbow is bent
  player->SetAnimationTime(0.25);
  ARMATURE_CHECK_NEAR(skin->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 0.25, 0);
  ARMATURE_CHECK(builds == buildsAfterFirst);

  // Frames to PNG, with one progress event per frame.
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* data, void* call)
    { static_cast<std::vector<double>*>(data)->push_back(*static_cast<double*>(call)); });
  player->AddObserver(vtkCommand::ProgressEvent, onProgress);
  ARMATURE_CHECK(player->WriteFrames(out.c_str(), "arm") == 9);
  ARMATURE_CHECK(progress.size() == 9);
  ARMATURE_CHECK_NEAR(progress.back(), 1.0, 0);
  for (int i = 0; i < 9; ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "/arm_%04d.png", i);
    ARMATURE_CHECK(std::filesystem::exists(out + name));
  }
  // The arm moves between frames and comes back to the bind pose at the end of the clip.
  const double moved = Difference(out + "/arm_0000.png", out + "/arm_0004.png");
  const double back = Difference(out + "/arm_0000.png", out + "/arm_0008.png");
  std::cout << "mean difference frame 0 vs 4: " << moved << ", 0 vs 8: " << back << "\n";
  ARMATURE_CHECK(moved > 1.0);
  ARMATURE_CHECK(back >= 0 && back < 0.01);
  ARMATURE_CHECK(player->WriteImage((out + "/still.png").c_str()));

  // Joint-name labels render at the posed joints (the label mapper follows the time too).
  scene.Bones->SetLabelVisibility(true);
  player->SetAnimationTime(0.5);
  ARMATURE_CHECK(scene.Bones->GetLabelVisibility());
  vtkDataSet* labelled = scene.Bones->GetLabelMapper()->GetInput();
  ARMATURE_CHECK(labelled && labelled->GetNumberOfPoints() == 3);
  ARMATURE_CHECK_NEAR(labelled->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 0.5, 0);
  ARMATURE_CHECK(player->WriteImage((out + "/labels.png").c_str()));
  scene.Bones->SetLabelVisibility(false);

  // A pipeline that has never run: the time set before the first render must survive the
  // first update (which resets the output information of a new pipeline).
  {
    ArmScene fresh(true);
    vtkNew<vtkRenderWindow> freshWindow;
    freshWindow->SetOffScreenRendering(1);
    freshWindow->SetSize(64, 64);
    vtkNew<vtkRenderer> freshRenderer;
    freshWindow->AddRenderer(freshRenderer);
    freshRenderer->AddViewProp(fresh.Bones); // the skeleton alone: no skin pulls the clip
    vtkSkeletonAnimationPlayer::SetRendererTime(freshRenderer, 1.0);
    freshWindow->Render();
    vtkDataObject* freshGlyphs = fresh.Bones->GetGlyphFilter()->GetOutputDataObject(0);
    ARMATURE_CHECK_NEAR(
      freshGlyphs->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0, 0);
    ARMATURE_CHECK_NEAR(fresh.Animation->GetOutputDataObject(0)->GetInformation()->Get(
                          vtkDataObject::DATA_TIME_STEP()),
      1.0,
      0);
  }

  // Nothing animated: a single frame at 0.
  vtkNew<vtkRenderWindow> stillWindow;
  stillWindow->SetOffScreenRendering(1);
  stillWindow->SetSize(64, 64);
  vtkNew<vtkRenderer> stillRenderer;
  stillWindow->AddRenderer(stillRenderer);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  stillRenderer->AddActor(sphereActor);
  vtkNew<vtkSkeletonAnimationPlayer> stillPlayer;
  stillPlayer->SetRenderWindow(stillWindow);
  ARMATURE_CHECK(!stillPlayer->UpdateTimeInformation());
  ARMATURE_CHECK(stillPlayer->GetNumberOfFrames() == 1);

  // Interactive playback: a repeating timer on the interactor, removed by Stop.
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  player->Play();
  ARMATURE_CHECK(player->IsPlaying());
  player->Stop();
  ARMATURE_CHECK(!player->IsPlaying());

  // Errors: no window.
  vtkNew<vtkSkeletonAnimationPlayer> lonely;
  vtkNew<ErrorObserver> observer;
  observer->Observe(lonely.GetPointer());
  ARMATURE_CHECK(lonely->WriteFrames(out.c_str()) == -1);
  ARMATURE_CHECK(observer->HasError("needs a render window"));

  player->Print(std::cout);
  return EXIT_SUCCESS;
}
