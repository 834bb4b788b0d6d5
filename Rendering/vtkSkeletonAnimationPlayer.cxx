// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonAnimationPlayer.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkActor2DCollection.h"
#include "vtkAlgorithm.h"
#include "vtkAssembly.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkGenericMovieWriter.h"
#include "vtkInformation.h"
#include "vtkMapper.h"
#include "vtkMapper2D.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkProp3DCollection.h"
#include "vtkPropAssembly.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

vtkStandardNewMacro(vtkSkeletonAnimationPlayer);
vtkCxxSetObjectMacro(vtkSkeletonAnimationPlayer, RenderWindow, vtkRenderWindow);
vtkCxxSetObjectMacro(vtkSkeletonAnimationPlayer, TimeSource, vtkAlgorithm);

struct vtkSkeletonAnimationPlayer::vtkInternals
{
  std::vector<double> Frames{ 0.0 };
  double Range[2] = { 0, 0 };
  bool Animated = false;
  bool Computed = false;
  vtkTimeStamp ComputeTime;

  // Interactive playback.
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkCallbackCommand> TimerCallback;
  unsigned long Observer = 0;
  int TimerId = -1;
  double StartWallClock = 0;
};

namespace
{
/// Calls `f` on each mapper (any vtkAlgorithm that renders a prop) below `prop`.
void ForEachMapper(vtkProp* prop, const std::function<void(vtkAlgorithm*)>& f)
{
  if (!prop)
  {
    return;
  }
  if (auto* assembly = vtkPropAssembly::SafeDownCast(prop))
  {
    vtkPropCollection* parts = assembly->GetParts();
    vtkCollectionSimpleIterator it;
    parts->InitTraversal(it);
    while (vtkProp* part = parts->GetNextProp(it))
    {
      ForEachMapper(part, f);
    }
    return;
  }
  if (auto* assembly = vtkAssembly::SafeDownCast(prop))
  {
    vtkProp3DCollection* parts = assembly->GetParts();
    vtkCollectionSimpleIterator it;
    parts->InitTraversal(it);
    while (vtkProp3D* part = parts->GetNextProp3D(it))
    {
      ForEachMapper(part, f);
    }
    return;
  }
  vtkAlgorithm* mapper = nullptr;
  if (auto* actor = vtkActor::SafeDownCast(prop))
  {
    mapper = actor->GetMapper();
  }
  else if (auto* actor2D = vtkActor2D::SafeDownCast(prop))
  {
    mapper = actor2D->GetMapper();
  }
  else if (auto* volume = vtkVolume::SafeDownCast(prop))
  {
    mapper = volume->GetMapper();
  }
  if (mapper)
  {
    f(mapper);
  }
}

void ForEachProp(vtkRenderWindow* window, const std::function<void(vtkProp*)>& f)
{
  if (!window)
  {
    return;
  }
  vtkRendererCollection* renderers = window->GetRenderers();
  vtkCollectionSimpleIterator rit;
  renderers->InitTraversal(rit);
  while (vtkRenderer* renderer = renderers->GetNextRenderer(rit))
  {
    vtkPropCollection* props = renderer->GetViewProps();
    vtkCollectionSimpleIterator pit;
    props->InitTraversal(pit);
    while (vtkProp* prop = props->GetNextProp(pit))
    {
      f(prop);
    }
  }
}

/// The output information a mapper reads (its producer's), nullptr when it has no input.
vtkInformation* MapperInputInformation(vtkAlgorithm* mapper)
{
  if (mapper->GetNumberOfInputPorts() < 1 || mapper->GetNumberOfInputConnections(0) < 1)
  {
    return nullptr;
  }
  return mapper->GetInputInformation(0, 0);
}
} // namespace

vtkSkeletonAnimationPlayer::vtkSkeletonAnimationPlayer()
  : Internals(new vtkInternals)
{
  this->Internals->TimerCallback->SetClientData(this);
  this->Internals->TimerCallback->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* self = static_cast<vtkSkeletonAnimationPlayer*>(clientData);
      const int id = callData ? *static_cast<int*>(callData) : -1;
      if (id == self->Internals->TimerId)
      {
        self->OnTimer();
      }
    });
}

vtkSkeletonAnimationPlayer::~vtkSkeletonAnimationPlayer()
{
  this->Stop();
  this->SetRenderWindow(nullptr);
  this->SetTimeSource(nullptr);
}

void vtkSkeletonAnimationPlayer::SetPropTime(vtkProp* prop, double time)
{
  ForEachMapper(prop,
    [time](vtkAlgorithm* mapper)
    {
      if (vtkInformation* info = MapperInputInformation(mapper))
      {
        // A pipeline that has never run creates its output data objects on its first update
        // and resets the output information then, UPDATE_TIME_STEP included: run that first
        // pass now (it is a no-op afterwards), so the request set below survives.
        if (vtkAlgorithm* producer = mapper->GetInputAlgorithm(0, 0))
        {
          producer->UpdateInformation();
        }
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
      }
    });
}

void vtkSkeletonAnimationPlayer::SetRendererTime(vtkRenderer* renderer, double time)
{
  if (!renderer)
  {
    return;
  }
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    vtkSkeletonAnimationPlayer::SetPropTime(prop, time);
  }
}

void vtkSkeletonAnimationPlayer::FrameCharacter(vtkRenderer* renderer,
  const double bounds[6],
  double zoom)
{
  if (!renderer || !bounds)
  {
    return;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 1);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(25);
  camera->Elevation(12);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera(bounds);
  camera->Zoom(zoom);
}

bool vtkSkeletonAnimationPlayer::UpdateTimeInformation()
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  std::vector<double> steps;
  double range[2] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool animated = false;
  auto gather = [&](vtkInformation* info)
  {
    if (!info)
    {
      return;
    }
    if (info->Has(SDDP::TIME_STEPS()))
    {
      const int n = info->Length(SDDP::TIME_STEPS());
      const double* t = info->Get(SDDP::TIME_STEPS());
      for (int i = 0; i < n; ++i)
      {
        steps.push_back(t[i]);
        range[0] = std::min(range[0], t[i]);
        range[1] = std::max(range[1], t[i]);
      }
      animated = animated || n > 0;
    }
    if (info->Has(SDDP::TIME_RANGE()) && info->Length(SDDP::TIME_RANGE()) == 2)
    {
      const double* r = info->Get(SDDP::TIME_RANGE());
      range[0] = std::min(range[0], r[0]);
      range[1] = std::max(range[1], r[1]);
      animated = true;
    }
  };
  if (this->TimeSource)
  {
    this->TimeSource->UpdateInformation();
    if (this->TimeSource->GetNumberOfOutputPorts() > 0)
    {
      gather(this->TimeSource->GetOutputInformation(0));
    }
  }
  else
  {
    ForEachProp(this->RenderWindow,
      [&](vtkProp* prop)
      {
        ForEachMapper(prop,
          [&](vtkAlgorithm* mapper)
          {
            if (vtkInformation* info = MapperInputInformation(mapper))
            {
              if (vtkAlgorithm* producer = mapper->GetInputAlgorithm(0, 0))
              {
                producer->UpdateInformation();
              }
              gather(info);
            }
            // Further ports (vtkSkinnedPolyDataMapper's skeleton) may carry the time too.
            for (int port = 1; port < mapper->GetNumberOfInputPorts(); ++port)
            {
              if (mapper->GetNumberOfInputConnections(port) > 0)
              {
                mapper->GetInputAlgorithm(port, 0)->UpdateInformation();
                gather(mapper->GetInputInformation(port, 0));
              }
            }
          });
      });
  }

  vtkInternals& in = *this->Internals;
  in.Frames.clear();
  in.Animated = animated && range[0] <= range[1];
  if (!in.Animated)
  {
    in.Range[0] = in.Range[1] = 0;
    in.Frames.push_back(0.0);
  }
  else
  {
    in.Range[0] = range[0];
    in.Range[1] = range[1];
    if (this->PlayMode == TIME_STEPS && !steps.empty())
    {
      std::sort(steps.begin(), steps.end());
      steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
      in.Frames = steps;
    }
    else
    {
      // Uniform frames from the start; the end is included when it falls on a frame.
      const double duration = range[1] - range[0];
      const int n = static_cast<int>(std::floor(duration * this->FrameRate + 1e-6)) + 1;
      for (int i = 0; i < n; ++i)
      {
        in.Frames.push_back(std::min(range[0] + i / this->FrameRate, range[1]));
      }
    }
  }
  in.Computed = true;
  in.ComputeTime.Modified();
  return in.Animated;
}

void vtkSkeletonAnimationPlayer::GetTimeRange(double range[2])
{
  if (!this->Internals->Computed || this->GetMTime() > this->Internals->ComputeTime)
  {
    this->UpdateTimeInformation();
  }
  range[0] = this->Internals->Range[0];
  range[1] = this->Internals->Range[1];
}

int vtkSkeletonAnimationPlayer::GetNumberOfFrames()
{
  if (!this->Internals->Computed || this->GetMTime() > this->Internals->ComputeTime)
  {
    this->UpdateTimeInformation();
  }
  return static_cast<int>(this->Internals->Frames.size());
}

double vtkSkeletonAnimationPlayer::GetFrameTime(int frame)
{
  const int n = this->GetNumberOfFrames();
  frame = std::max(0, std::min(frame, n - 1));
  return this->Internals->Frames[frame];
}

void vtkSkeletonAnimationPlayer::SetAnimationTime(double time)
{
  this->AnimationTime = time;
  ForEachProp(this->RenderWindow,
    [time](vtkProp* prop) { vtkSkeletonAnimationPlayer::SetPropTime(prop, time); });
  if (this->RenderWindow)
  {
    this->RenderWindow->Render();
  }
}

void vtkSkeletonAnimationPlayer::GoToFrame(int frame)
{
  this->SetAnimationTime(this->GetFrameTime(frame));
}

bool vtkSkeletonAnimationPlayer::WriteImage(const char* fileName)
{
  if (!this->RenderWindow || !fileName)
  {
    vtkErrorMacro(<< "WriteImage needs a render window and a file name");
    return false;
  }
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(this->RenderWindow);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff(); // the picture is the one just rendered
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(fileName);
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    vtkErrorMacro(<< "cannot write " << fileName);
    return false;
  }
  return true;
}

int vtkSkeletonAnimationPlayer::WriteFrames(const char* directory, const char* prefix)
{
  if (!this->RenderWindow || !directory)
  {
    vtkErrorMacro(<< "WriteFrames needs a render window and a directory");
    return -1;
  }
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
  {
    vtkErrorMacro(<< "cannot create directory " << directory << ": " << ec.message());
    return -1;
  }
  this->UpdateTimeInformation();
  const int n = this->GetNumberOfFrames();
  const std::string stem = std::string(directory) + "/" + (prefix ? prefix : "frame") + "_";
  for (int i = 0; i < n; ++i)
  {
    this->CurrentFrame = i;
    this->GoToFrame(i);
    char number[16];
    std::snprintf(number, sizeof(number), "%04d", i);
    if (!this->WriteImage((stem + number + ".png").c_str()))
    {
      this->CurrentFrame = -1;
      return -1;
    }
    double progress = (i + 1.0) / n;
    this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
  }
  this->CurrentFrame = -1;
  return n;
}

bool vtkSkeletonAnimationPlayer::WriteMovie(vtkGenericMovieWriter* writer)
{
  if (!this->RenderWindow || !writer)
  {
    vtkErrorMacro(<< "WriteMovie needs a render window and a movie writer");
    return false;
  }
  this->UpdateTimeInformation();
  const int n = this->GetNumberOfFrames();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(this->RenderWindow);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff();
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Start();
  bool ok = writer->GetError() == 0;
  for (int i = 0; ok && i < n; ++i)
  {
    this->CurrentFrame = i;
    this->GoToFrame(i);
    capture->Modified();
    writer->Write();
    ok = writer->GetError() == 0;
    double progress = (i + 1.0) / n;
    this->InvokeEvent(vtkCommand::ProgressEvent, &progress);
  }
  writer->End();
  writer->SetInputConnection(nullptr);
  this->CurrentFrame = -1;
  if (!ok || writer->GetError() != 0)
  {
    vtkErrorMacro(<< "the movie writer failed (error " << writer->GetError() << ")");
    return false;
  }
  return true;
}

void vtkSkeletonAnimationPlayer::Play()
{
  vtkRenderWindowInteractor* interactor =
    this->RenderWindow ? this->RenderWindow->GetInteractor() : nullptr;
  if (!interactor)
  {
    vtkErrorMacro(<< "Play needs a render window with an interactor");
    return;
  }
  this->Stop();
  this->UpdateTimeInformation();
  vtkInternals& in = *this->Internals;
  in.Interactor = interactor;
  if (!interactor->GetInitialized())
  {
    interactor->Initialize();
  }
  in.Observer = interactor->AddObserver(vtkCommand::TimerEvent, in.TimerCallback);
  const int period = std::max(1, static_cast<int>(std::lround(1000.0 / this->FrameRate)));
  in.TimerId = interactor->CreateRepeatingTimer(static_cast<unsigned long>(period));
  in.StartWallClock = vtkTimerLog::GetUniversalTime();
  this->SetAnimationTime(in.Range[0]);
}

void vtkSkeletonAnimationPlayer::Stop()
{
  vtkInternals& in = *this->Internals;
  if (in.Interactor)
  {
    if (in.TimerId >= 0)
    {
      in.Interactor->DestroyTimer(in.TimerId);
    }
    if (in.Observer)
    {
      in.Interactor->RemoveObserver(in.Observer);
    }
  }
  in.Interactor = nullptr;
  in.TimerId = -1;
  in.Observer = 0;
}

bool vtkSkeletonAnimationPlayer::IsPlaying() const
{
  return this->Internals->TimerId >= 0;
}

void vtkSkeletonAnimationPlayer::OnTimer()
{
  vtkInternals& in = *this->Internals;
  const double duration = in.Range[1] - in.Range[0];
  double elapsed = vtkTimerLog::GetUniversalTime() - in.StartWallClock;
  if (duration <= 0)
  {
    this->SetAnimationTime(in.Range[0]);
    return;
  }
  if (elapsed > duration)
  {
    if (!this->Loop)
    {
      this->SetAnimationTime(in.Range[1]);
      this->Stop();
      return;
    }
    elapsed = std::fmod(elapsed, duration);
  }
  double time = in.Range[0] + elapsed;
  if (this->PlayMode == TIME_STEPS)
  {
    // Hold each key until the next one.
    auto it = std::upper_bound(in.Frames.begin(), in.Frames.end(), time);
    time = it == in.Frames.begin() ? in.Frames.front() : *(it - 1);
  }
  this->SetAnimationTime(time);
}

void vtkSkeletonAnimationPlayer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->RenderWindow << "\n";
  os << indent << "TimeSource: " << this->TimeSource << "\n";
  os << indent << "PlayMode: " << (this->PlayMode == TIME_STEPS ? "TIME_STEPS" : "FRAME_RATE")
     << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "Loop: " << this->Loop << "\n";
  os << indent << "AnimationTime: " << this->AnimationTime << "\n";
  os << indent << "CurrentFrame: " << this->CurrentFrame << "\n";
  os << indent << "Playing: " << this->IsPlaying() << "\n";
}
