// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// armature-bvh-playback: plays a BVH motion-capture take (e.g. from the CMU database) with
// the skeleton renderer.
//
//   armature-bvh-playback FILE.bvh [--scale S] [--up y|z] [--nearest] [--labels] [--fps N]
//                         [--frames DIR] [--size WxH]
//
// Interactive by default (drag to orbit while it plays, q to quit); with --frames DIR it
// renders every frame off-screen into DIR/frame_NNNN.png instead. The pipeline is
//
//   vtkBVHReader -> vtkSkeletonRepresentation (bones, joints, optional names)
//
// and vtkSkeletonAnimationPlayer drives its time: it reads the take's TIME_RANGE from the
// reader, samples it at --fps frames per second (default 30; the reader slerps between the
// take's frames, or shows the nearest one with --nearest) and requests each time through the
// representation's mappers. A floor is drawn under the whole take and the camera frames the
// space the take covers, so a walk stays in view.
#include "vtkBVHReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonRepresentation.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
int Usage()
{
  std::cerr
    << "usage: armature-bvh-playback FILE.bvh [--scale S] [--up y|z] [--nearest] [--labels] "
       "[--fps N] [--frames DIR] [--size WxH]\n";
  return 2;
}

bool Number(const char* text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end && end != text && *end == '\0' && std::isfinite(value);
}
} // namespace

int main(int argc, char* argv[])
{
  std::string file, framesDir;
  double scale = 1.0, fps = 30.0, width = 960, height = 720;
  bool zUp = false, nearest = false, labels = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if ((a == "--scale" && hasValue && Number(argv[i + 1], scale) && scale > 0) ||
      (a == "--fps" && hasValue && Number(argv[i + 1], fps) && fps > 0) ||
      (a == "--size" && hasValue && std::sscanf(argv[i + 1], "%lfx%lf", &width, &height) == 2))
    {
      ++i;
    }
    else if (a == "--up" && hasValue &&
      (!std::strcmp(argv[i + 1], "y") || !std::strcmp(argv[i + 1], "z")))
    {
      zUp = !std::strcmp(argv[++i], "z");
    }
    else if (a == "--frames" && hasValue)
    {
      framesDir = argv[++i];
    }
    else if (a == "--size" && i + 2 < argc && Number(argv[i + 1], width) &&
      Number(argv[i + 2], height))
    {
      // The armature tool's spelling is --size WxH: the old one still works.
      std::cerr << "armature-bvh-playback: warning: --size W H is deprecated, use --size WxH\n";
      i += 2;
    }
    else if (a == "--nearest")
    {
      nearest = true;
    }
    else if (a == "--labels")
    {
      labels = true;
    }
    else if (file.empty() && !a.empty() && a[0] != '-')
    {
      file = a;
    }
    else
    {
      return Usage();
    }
  }
  if (file.empty())
  {
    return Usage();
  }

  // The take.
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetScale(scale);
  if (zUp)
  {
    reader->SetUpAxisToZ();
  }
  reader->SetNearestFrame(nearest);
  reader->UpdateInformation();
  if (reader->GetNumberOfJoints() == 0)
  {
    return EXIT_FAILURE; // the reader reported why
  }
  std::cout << file << ": " << reader->GetNumberOfJoints() << " joints, "
            << reader->GetNumberOfFrames() << " frames at " << 1.0 / reader->GetFrameTime()
            << " fps, " << reader->GetDuration() << " s\n";

  // The space the take covers: the union of the skeleton's bounds over its frames.
  double bounds[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  const int frames = reader->GetNumberOfFrames();
  const int stride = std::max(1, frames / 60);
  for (int f = 0; f < frames; f += stride)
  {
    reader->UpdateTimeStep(f * reader->GetFrameTime());
    double b[6];
    reader->GetOutput()->GetBounds(b);
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] = std::min(bounds[2 * i], b[2 * i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], b[2 * i + 1]);
    }
  }
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-6 });
  const double center[3] = {
    (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2
  };

  // Skeleton and floor.
  vtkNew<vtkSkeletonRepresentation> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  skeleton->SetColorModeToColorByJoint();
  skeleton->SetLabelVisibility(labels);

  vtkNew<vtkPlaneSource> floorSource;
  const double margin = 0.25 * size;
  floorSource->SetOrigin(bounds[0] - margin, bounds[2], bounds[4] - margin);
  floorSource->SetPoint1(bounds[1] + margin, bounds[2], bounds[4] - margin);
  floorSource->SetPoint2(bounds[0] - margin, bounds[2], bounds[5] + margin);
  floorSource->SetResolution(12, 12);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floorSource->GetOutputPort());
  vtkNew<vtkActor> floor;
  floor->SetMapper(floorMapper);
  floor->GetProperty()->SetRepresentationToWireframe();
  floor->GetProperty()->SetColor(0.45, 0.5, 0.55);
  floor->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(skeleton);
  renderer->AddActor(floor);
  renderer->SetBackground(0.12, 0.13, 0.16);
  renderer->SetBackground2(0.3, 0.33, 0.38);
  renderer->GradientBackgroundOn();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + 0.9 * size, center[1] + 0.45 * size, center[2] + 1.4 * size);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange(bounds);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(static_cast<int>(width), static_cast<int>(height));
  window->AddRenderer(renderer);
  window->SetWindowName("BVHPlayback");

  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetTimeSource(reader);
  player->SetFrameRate(fps);

  if (!framesDir.empty())
  {
    window->SetOffScreenRendering(1);
    const int written = player->WriteFrames(framesDir.c_str(), "frame");
    if (written < 0)
    {
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << written << " frames to " << framesDir << "\n";
    return EXIT_SUCCESS;
  }

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  player->GoToFrame(0);
  player->Play();
  interactor->Start();
  return EXIT_SUCCESS;
}
