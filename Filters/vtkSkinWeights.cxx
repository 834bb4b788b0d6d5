// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinWeights.h"

#include "ArmatureSkeletonIO.h"
#include "ArmatureSkinWeightsIO.h"
#include "SkinWeights.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkSkinWeights);

vtkSkinWeights::vtkSkinWeights()
{
  this->SetNumberOfInputPorts(2);
}

void vtkSkinWeights::SetSkeletonConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSkinWeights::SetSkeletonData(vtkDataObject* skeleton)
{
  this->SetInputData(1, skeleton);
}

const char* vtkSkinWeights::GetMethodAsString() const
{
  return this->Method == NEAREST_BONE ? "NearestBone" : "BoneHeat";
}

int vtkSkinWeights::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSkinWeights::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* skeletonData = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfRejectedTriangles = 0;
  this->NumberOfVerticesWithoutVisibleBone = 0;
  this->NumberOfSolves = 0;
  if (!skeletonData)
  {
    vtkErrorMacro("no skeleton: connect one to port 1 (SetSkeletonConnection)");
    return 0;
  }
  armature::Skeleton skeleton;
  const std::string skeletonError = armature::vtk::ReadSkeleton(skeletonData, skeleton);
  if (!skeletonError.empty())
  {
    vtkErrorMacro("invalid skeleton: " << skeletonError);
    return 0;
  }
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    return 1;
  }

  std::vector<armature::Vec3> points(static_cast<std::size_t>(n));
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    input->GetPoint(v, p);
    points[static_cast<std::size_t>(v)] = armature::Vec3(p[0], p[1], p[2]);
  }
  std::vector<std::int64_t> triangles;
  armature::vtk::CollectTriangles(input, triangles);
  std::vector<armature::Bone> bones;
  armature::SkeletonBones(skeleton, this->LeafBoneFraction, bones);

  armature::SkinWeightsJob job;
  job.Points = points;
  job.Triangles = triangles;
  job.Bones = bones;
  job.NumberOfJoints = skeleton.size();
  job.Method = this->Method == NEAREST_BONE ? armature::SkinWeightMethod::NearestBone
                                            : armature::SkinWeightMethod::BoneHeat;
  job.MaximumInfluences = this->MaximumInfluences;
  job.Falloff = this->Falloff;
  job.HeatConstant = this->HeatConstant;
  job.Visibility = this->Visibility;
  job.Progress = [this](double progress)
  {
    this->UpdateProgress(progress);
    return !this->GetAbortExecute();
  };
  armature::VertexWeights weights;
  armature::SkinWeightsReport report;
  const std::string error = job.Run(weights, &report);
  this->NumberOfRejectedTriangles = static_cast<vtkIdType>(report.RejectedTriangles);
  this->NumberOfVerticesWithoutVisibleBone =
    static_cast<vtkIdType>(report.VerticesWithoutVisibleBone);
  this->NumberOfSolves = static_cast<vtkIdType>(report.Solves);
  if (error == "aborted")
  {
    output->Initialize();
    return 1;
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  if (report.RejectedTriangles > 0)
  {
    vtkWarningMacro(
      << report.RejectedTriangles
      << " triangles are degenerate or non-manifold and were left out of the weight solve");
  }
  armature::vtk::WriteWeights(weights, output->GetPointData());
  return 1;
}

void vtkSkinWeights::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "MaximumInfluences: " << this->MaximumInfluences << "\n";
  os << indent << "Falloff: " << this->Falloff << "\n";
  os << indent << "HeatConstant: " << this->HeatConstant << "\n";
  os << indent << "Visibility: " << (this->Visibility ? "On" : "Off") << "\n";
  os << indent << "LeafBoneFraction: " << this->LeafBoneFraction << "\n";
  os << indent << "NumberOfRejectedTriangles: " << this->NumberOfRejectedTriangles << "\n";
  os << indent << "NumberOfVerticesWithoutVisibleBone: " << this->NumberOfVerticesWithoutVisibleBone
     << "\n";
  os << indent << "NumberOfSolves: " << this->NumberOfSolves << "\n";
}
