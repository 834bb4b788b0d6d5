// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinWeightTools.h"

#include "ArmatureSkinWeightsIO.h"
#include "SkinWeights.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>

vtkStandardNewMacro(vtkSkinWeightTools);

int vtkSkinWeightTools::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfZeroWeightVertices = 0;
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    return 1;
  }
  armature::VertexWeights weights;
  const std::string error = armature::vtk::ReadWeights(input->GetPointData(), n, weights);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  armature::NormalizeWeights(weights);
  if (this->SmoothingIterations > 0)
  {
    std::vector<std::int64_t> triangles;
    armature::vtk::CollectTriangles(input, triangles);
    std::size_t rejected = 0;
    const std::string smoothError = armature::SmoothWeights(
      weights,
      triangles,
      this->SmoothingIterations,
      this->SmoothingFactor,
      std::max(this->MaximumInfluences, weights.Influences),
      [this](double progress)
      {
        this->UpdateProgress(0.95 * progress);
        return !this->GetAbortExecute();
      },
      &rejected);
    if (smoothError == "aborted")
    {
      output->Initialize();
      return 1;
    }
    if (!smoothError.empty())
    {
      vtkErrorMacro(<< smoothError);
      output->Initialize();
      return 0;
    }
    if (rejected > 0)
    {
      vtkWarningMacro(
        << rejected
        << " triangles are degenerate or non-manifold and were left out of the smoothing");
    }
  }
  if (this->PruneThreshold > 0.0)
  {
    armature::PruneWeights(weights, this->PruneThreshold);
  }
  // Every tool keeps all-zero vertices zero: the last one's count is the count.
  const std::size_t zero = armature::LimitInfluences(weights, this->MaximumInfluences);
  this->NumberOfZeroWeightVertices = static_cast<vtkIdType>(zero);
  armature::vtk::WriteWeights(weights, output->GetPointData());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSkinWeightTools::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "SmoothingFactor: " << this->SmoothingFactor << "\n";
  os << indent << "PruneThreshold: " << this->PruneThreshold << "\n";
  os << indent << "MaximumInfluences: " << this->MaximumInfluences << "\n";
  os << indent << "NumberOfZeroWeightVertices: " << this->NumberOfZeroWeightVertices << "\n";
}
