// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonRetarget.h"

#include "ArmatureSkeletonIO.h"
#include "ArmatureTimeIO.h"
#include "JointMapSearch.h"
#include "Retarget.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSkeletonRetarget);

struct vtkSkeletonRetarget::vtkInternals
{
  std::vector<std::pair<std::string, std::string>> Mapping; // (source, target)
  std::vector<std::string> Reasons;                         // per pair, "" when set by hand
  armature::Retargeter Retargeter;

  void Set(std::vector<std::pair<std::string, std::string>> mapping, std::vector<std::string> why)
  {
    this->Mapping = std::move(mapping);
    this->Reasons = std::move(why);
  }
};

vtkSkeletonRetarget::vtkSkeletonRetarget()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

vtkSkeletonRetarget::~vtkSkeletonRetarget() = default;

void vtkSkeletonRetarget::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSkeletonRetarget::SetSourceData(vtkDataObject* source)
{
  this->SetInputData(1, source);
}

void vtkSkeletonRetarget::SetMapping(const char* source, const char* target)
{
  if (!source || !*source || !target || !*target)
  {
    vtkErrorMacro("SetMapping needs a source and a target joint name");
    return;
  }
  auto& mapping = this->Internals->Mapping;
  for (std::size_t i = 0; i < mapping.size(); ++i)
  {
    if (mapping[i].second == target)
    {
      if (mapping[i].first != source)
      {
        mapping[i].first = source;
        this->Internals->Reasons[i].clear();
        this->Modified();
      }
      return;
    }
  }
  mapping.emplace_back(source, target);
  this->Internals->Reasons.emplace_back();
  this->Modified();
}

void vtkSkeletonRetarget::RemoveMapping(const char* target)
{
  auto& mapping = this->Internals->Mapping;
  for (auto it = mapping.begin(); target && it != mapping.end(); ++it)
  {
    if (it->second == target)
    {
      this->Internals->Reasons.erase(this->Internals->Reasons.begin() + (it - mapping.begin()));
      mapping.erase(it);
      this->Modified();
      return;
    }
  }
}

void vtkSkeletonRetarget::RemoveAllMappings()
{
  if (!this->Internals->Mapping.empty())
  {
    this->Internals->Set({}, {});
    this->Modified();
  }
}

int vtkSkeletonRetarget::GetNumberOfMappings() const
{
  return static_cast<int>(this->Internals->Mapping.size());
}

const char* vtkSkeletonRetarget::GetMappingSource(int i) const
{
  const auto& m = this->Internals->Mapping;
  return i >= 0 && i < static_cast<int>(m.size()) ? m[i].first.c_str() : nullptr;
}

const char* vtkSkeletonRetarget::GetMappingTarget(int i) const
{
  const auto& m = this->Internals->Mapping;
  return i >= 0 && i < static_cast<int>(m.size()) ? m[i].second.c_str() : nullptr;
}

const char* vtkSkeletonRetarget::GetMappingReason(int i) const
{
  const auto& r = this->Internals->Reasons;
  return i >= 0 && i < static_cast<int>(r.size()) ? r[i].c_str() : nullptr;
}

namespace
{
// The automatic map of `source` onto `target` as (source, target) name pairs.
std::string AutomaticMap(const armature::Skeleton& source,
  const armature::Skeleton& target,
  std::vector<std::pair<std::string, std::string>>& pairs,
  std::vector<std::string>& reasons,
  armature::JointMap& map)
{
  std::string error = armature::FindJointMap(source, target, map);
  pairs.clear();
  reasons.clear();
  for (const armature::JointMapPair& p : map.Pairs)
  {
    pairs.emplace_back(source.Names[p.Source], target.Names[p.Target]);
    reasons.push_back(p.Reason);
  }
  return error;
}
}

bool vtkSkeletonRetarget::ComputeAutomaticMapping(vtkPolyData* source, vtkPolyData* target)
{
  armature::Skeleton s, t;
  std::string error = source ? armature::vtk::ReadSkeleton(source, s) : "no skeleton";
  if (!error.empty())
  {
    vtkErrorMacro("source skeleton: " << error);
    return false;
  }
  error = target ? armature::vtk::ReadSkeleton(target, t) : "no skeleton";
  if (!error.empty())
  {
    vtkErrorMacro("target skeleton: " << error);
    return false;
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<std::string> reasons;
  armature::JointMap map;
  error = AutomaticMap(s, t, pairs, reasons, map);
  this->SourceHipHeight = map.SourceHipHeight;
  this->TargetHipHeight = map.TargetHipHeight;
  this->FacingYaw = map.FacingYawDegrees;
  if (!error.empty())
  {
    vtkErrorMacro("no automatic joint map: " << error);
    return false;
  }
  this->Internals->Set(std::move(pairs), std::move(reasons));
  this->Modified();
  return true;
}

void vtkSkeletonRetarget::SetSourceToTargetRotation(double angleDegrees,
  double x,
  double y,
  double z)
{
  const double v[4] = { angleDegrees, x, y, z };
  bool changed = false;
  for (int i = 0; i < 4; ++i)
  {
    changed = changed || this->SourceToTargetRotation[i] != v[i];
    this->SourceToTargetRotation[i] = v[i];
  }
  if (changed)
  {
    this->Modified();
  }
}

void vtkSkeletonRetarget::GetSourceToTargetRotation(double& angleDegrees,
  double& x,
  double& y,
  double& z) const
{
  angleDegrees = this->SourceToTargetRotation[0];
  x = this->SourceToTargetRotation[1];
  y = this->SourceToTargetRotation[2];
  z = this->SourceToTargetRotation[3];
}

int vtkSkeletonRetarget::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSkeletonRetarget::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // The executive copies time only from port 0; the motion lives on the source port.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* sourceInfo = inputVector[1]->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (sourceInfo)
  {
    outInfo->CopyEntry(sourceInfo, vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->CopyEntry(sourceInfo, vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  }
  return 1;
}

int vtkSkeletonRetarget::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  armature::vtk::RequestWholeAtTime(outputVector->GetInformationObject(0), inputVector, 2);
  return 1;
}

int vtkSkeletonRetarget::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* targetInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* sourceInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfMappedJoints = 0;
  this->NumberOfAlignedJoints = 0;
  if (!targetInput)
  {
    vtkErrorMacro("no target skeleton on port 0");
    return 0;
  }
  if (!sourceInput)
  {
    vtkErrorMacro("no source skeleton on port 1 (SetSourceConnection)");
    return 0;
  }
  armature::Skeleton target, source;
  std::string error = armature::vtk::ReadSkeleton(targetInput, target);
  if (!error.empty())
  {
    vtkErrorMacro("target skeleton (port 0): " << error);
    return 0;
  }
  error = armature::vtk::ReadSkeleton(sourceInput, source);
  if (!error.empty())
  {
    vtkErrorMacro("source skeleton (port 1): " << error);
    return 0;
  }

  armature::RetargetOptions options;
  options.RootTranslationScale = this->RootTranslationScale;
  options.AlignBoneDirections = this->AlignBoneDirections;
  options.UseSourceRootReference = this->UseSourceRootReference;
  options.SourceRootReference = armature::Vec3(
    this->SourceRootReference[0], this->SourceRootReference[1], this->SourceRootReference[2]);
  const double* r = this->SourceToTargetRotation;
  const double axisLength = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  if (!std::isfinite(r[0]) || !(axisLength > 0.0) || !std::isfinite(axisLength))
  {
    vtkErrorMacro("SourceToTargetRotation needs a finite angle and a non-zero axis");
    return 0;
  }
  const double half = 0.5 * r[0] * 3.14159265358979323846 / 180.0;
  const double s = std::sin(half) / axisLength;
  options.SourceToTarget = armature::Quat(std::cos(half), s * r[1], s * r[2], s * r[3]);

  std::vector<std::pair<std::string, std::string>> automatic;
  if (this->AutomaticMapping && this->Internals->Mapping.empty())
  {
    std::vector<std::string> reasons;
    armature::JointMap map;
    error = AutomaticMap(source, target, automatic, reasons, map);
    this->SourceHipHeight = map.SourceHipHeight;
    this->TargetHipHeight = map.TargetHipHeight;
    this->FacingYaw = map.FacingYawDegrees;
    if (!error.empty())
    {
      vtkErrorMacro("no automatic joint map: " << error);
      return 0;
    }
  }
  armature::Retargeter& retargeter = this->Internals->Retargeter;
  error = retargeter.Prepare(
    source, target, automatic.empty() ? this->Internals->Mapping : automatic, options);
  if (error.empty())
  {
    error = retargeter.Apply(source.PoseLocal, target.PoseLocal);
  }
  if (error.empty())
  {
    error = target.UpdatePose();
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->NumberOfMappedJoints = static_cast<int>(retargeter.GetNumberOfMappedJoints());
  this->NumberOfAlignedJoints = static_cast<int>(retargeter.GetNumberOfAlignedJoints());

  output->ShallowCopy(targetInput);
  armature::vtk::WriteSkeleton(target, output);
  armature::vtk::RemoveClips(output->GetFieldData());
  vtkInformation* sourceData = sourceInput->GetInformation();
  if (sourceData->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(
      vtkDataObject::DATA_TIME_STEP(), sourceData->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  else
  {
    output->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  }
  return 1;
}

void vtkSkeletonRetarget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RootTranslationScale: " << this->RootTranslationScale << "\n";
  os << indent << "UseSourceRootReference: " << (this->UseSourceRootReference ? "On" : "Off")
     << ", SourceRootReference: (" << this->SourceRootReference[0] << ", "
     << this->SourceRootReference[1] << ", " << this->SourceRootReference[2] << ")\n";
  os << indent << "SourceToTargetRotation: " << this->SourceToTargetRotation[0]
     << " degrees about (" << this->SourceToTargetRotation[1] << ", "
     << this->SourceToTargetRotation[2] << ", " << this->SourceToTargetRotation[3] << ")\n";
  os << indent << "AlignBoneDirections: " << (this->AlignBoneDirections ? "On" : "Off") << "\n";
  os << indent << "AutomaticMapping: " << (this->AutomaticMapping ? "On" : "Off") << "\n";
  os << indent << "SourceHipHeight: " << this->SourceHipHeight
     << ", TargetHipHeight: " << this->TargetHipHeight << ", FacingYaw: " << this->FacingYaw
     << "\n";
  os << indent << "NumberOfMappedJoints: " << this->NumberOfMappedJoints << "\n";
  os << indent << "NumberOfAlignedJoints: " << this->NumberOfAlignedJoints << "\n";
  os << indent << "Mappings: " << this->Internals->Mapping.size()
     << (this->Internals->Mapping.empty() ? " (joints with equal names)" : "") << "\n";
  for (const auto& pair : this->Internals->Mapping)
  {
    os << indent.GetNextIndent() << pair.first << " -> " << pair.second << "\n";
  }
}
