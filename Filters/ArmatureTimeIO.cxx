// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureTimeIO.h"

#include "vtkAlgorithm.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

namespace armature
{
namespace vtk
{

void PublishTimeUnion(const std::vector<vtkInformation*>& inputs,
  const std::vector<double>& extraSteps,
  vtkInformation* out)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  out->Remove(SDDP::TIME_STEPS());
  out->Remove(SDDP::TIME_RANGE());
  std::vector<double> steps(extraSteps);
  bool continuous = false;
  bool timed = !extraSteps.empty();
  double range[2] = { 0.0, 0.0 };
  if (timed)
  {
    range[0] = *std::min_element(extraSteps.begin(), extraSteps.end());
    range[1] = *std::max_element(extraSteps.begin(), extraSteps.end());
  }
  for (vtkInformation* in : inputs)
  {
    if (!in)
    {
      continue;
    }
    double r[2] = { 0.0, 0.0 };
    bool has = false;
    if (in->Has(SDDP::TIME_STEPS()) && in->Length(SDDP::TIME_STEPS()) > 0)
    {
      const double* s = in->Get(SDDP::TIME_STEPS());
      const int n = in->Length(SDDP::TIME_STEPS());
      steps.insert(steps.end(), s, s + n);
      r[0] = *std::min_element(s, s + n);
      r[1] = *std::max_element(s, s + n);
      has = true;
    }
    else if (in->Has(SDDP::TIME_RANGE()))
    {
      continuous = true;
    }
    if (in->Has(SDDP::TIME_RANGE()) && in->Length(SDDP::TIME_RANGE()) == 2)
    {
      in->Get(SDDP::TIME_RANGE(), r);
      has = true;
    }
    if (has)
    {
      range[0] = timed ? std::min(range[0], r[0]) : r[0];
      range[1] = timed ? std::max(range[1], r[1]) : r[1];
      timed = true;
    }
  }
  if (!timed)
  {
    return;
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  if (!continuous && !steps.empty())
  {
    out->Set(SDDP::TIME_STEPS(), steps.data(), static_cast<int>(steps.size()));
  }
  out->Set(SDDP::TIME_RANGE(), range, 2);
}

void RequestWholeAtTime(vtkInformation* output, vtkInformation* input)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (output->Has(SDDP::UPDATE_TIME_STEP()))
  {
    input->Set(SDDP::UPDATE_TIME_STEP(), output->Get(SDDP::UPDATE_TIME_STEP()));
  }
  else
  {
    input->Remove(SDDP::UPDATE_TIME_STEP());
  }
  input->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
  input->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
  input->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

void RequestWholeAtTime(vtkInformation* output, vtkInformationVector** inputs, int numberOfPorts)
{
  for (int port = 0; port < numberOfPorts; ++port)
  {
    for (int i = 0; i < inputs[port]->GetNumberOfInformationObjects(); ++i)
    {
      RequestWholeAtTime(output, inputs[port]->GetInformationObject(i));
    }
  }
}

bool UpdatePortAtTime(vtkAlgorithm* source, int port, double t)
{
  source->UpdateInformation();
  source->GetOutputInformation(port)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), t);
  return source->GetExecutive()->Update(port) != 0;
}

} // namespace vtk
} // namespace armature
