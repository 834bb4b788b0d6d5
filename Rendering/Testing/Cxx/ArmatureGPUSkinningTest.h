// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the GPU skinning tests: every scene holds CPU-skinned actors (vtkSkinningFilter ->
// vtkPolyDataMapper) and GPU-skinned ones (vtkSkinnedPolyDataMapper on the bind-pose mesh) at
// the same place; the test renders each set alone in the same window and compares the images
// with vtkImageDifference, then leaves the GPU set on for vtkRegressionTestImage.
#ifndef ArmatureGPUSkinningTest_h
#define ArmatureGPUSkinningTest_h

#include "vtkSkinnedPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <vector>

namespace armature_test
{

/// vtkRegressionTestImage's threshold (vtkRegressionTestImage.h): the GPU image must be as
/// close to the CPU image as a baseline must be to a new rendering.
constexpr double RegressionThreshold = 0.15;

/// The window's pixels after a render (RGB, back buffer).
inline vtkSmartPointer<vtkImageData> Snapshot(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// vtkImageDifference's thresholded error between two images (what vtkRegressionTestImage
/// compares to its threshold).
inline double ImageError(vtkImageData* a, vtkImageData* b, double* raw = nullptr)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(a);
  difference->SetImageData(b);
  difference->Update();
  if (raw)
  {
    *raw = difference->GetError();
  }
  return difference->GetThresholdedError();
}

/// The share of pixels whose colour differs at all between two images of the same size.
inline double ChangedPixels(vtkImageData* a, vtkImageData* b)
{
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  const vtkIdType n = a->GetNumberOfPoints();
  if (n == 0 || n != b->GetNumberOfPoints())
  {
    return 1.0;
  }
  const int c = a->GetNumberOfScalarComponents();
  vtkIdType changed = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < c; ++k)
    {
      if (pa[c * i + k] != pb[c * i + k])
      {
        ++changed;
        break;
      }
    }
  }
  return static_cast<double>(changed) / n;
}

/// Shows the CPU actors or the GPU actors.
struct Comparison
{
  std::vector<vtkActor*> CPU;
  std::vector<vtkActor*> GPU;

  void Show(bool gpu)
  {
    for (vtkActor* a : this->CPU)
    {
      a->SetVisibility(!gpu);
    }
    for (vtkActor* a : this->GPU)
    {
      a->SetVisibility(gpu);
    }
  }

  /// Renders both and returns the error of the GPU image against the CPU image; the GPU set
  /// stays visible.
  double Error(vtkRenderWindow* window, const char* what)
  {
    this->Show(false);
    vtkSmartPointer<vtkImageData> cpu = Snapshot(window);
    this->Show(true);
    vtkSmartPointer<vtkImageData> gpu = Snapshot(window);
    double raw = 0.0;
    const double error = ImageError(gpu, cpu, &raw);
    std::printf("%s: GPU versus CPU image error %g (threshold %g; unthresholded %g; %.3f%% of "
                "the pixels differ at all)\n",
      what,
      error,
      RegressionThreshold,
      raw,
      100.0 * ChangedPixels(gpu, cpu));
    return error;
  }
};

/// Counts the error events of the objects it watches.
struct ErrorCounter
{
  int Errors = 0;
  vtkNew<vtkCallbackCommand> Callback;
  ErrorCounter()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* data, void*)
      { ++static_cast<ErrorCounter*>(data)->Errors; });
  }
  void Watch(vtkObject* o) { o->AddObserver(vtkCommand::ErrorEvent, this->Callback); }
};

/// The first polydata block of a composite dataset (or the dataset itself).
inline vtkPolyData* FirstPolyData(vtkDataObject* data)
{
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    return pd;
  }
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        return pd;
      }
    }
  }
  return nullptr;
}

/// Whether box `outer` contains box `inner` (up to `tolerance`).
inline bool Contains(const double outer[6], const double inner[6], double tolerance)
{
  for (int i = 0; i < 3; ++i)
  {
    if (inner[2 * i] < outer[2 * i] - tolerance || inner[2 * i + 1] > outer[2 * i + 1] + tolerance)
    {
      return false;
    }
  }
  return true;
}

} // namespace armature_test

#endif
