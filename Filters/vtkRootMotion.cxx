// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRootMotion.h"

#include "ArmatureSkeletonIO.h"
#include "RootMotion.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkRootMotion);

namespace
{
void WritePath(const armature::RootPath& path, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> times;
  times->SetName("Time");
  vtkNew<vtkIdList> line;
  for (std::size_t p = 0; p < path.Times.size(); ++p)
  {
    const armature::Vec3& x = path.Positions[p];
    line->InsertNextId(points->InsertNextPoint(x.x, x.y, x.z));
    times->InsertNextValue(path.Times[p]);
  }
  out->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  out->SetLines(lines);
  out->GetPointData()->AddArray(times);
  if (!path.Yaw.empty())
  {
    vtkNew<vtkDoubleArray> yaw;
    yaw->SetName("Yaw");
    for (const double y : path.Yaw)
    {
      yaw->InsertNextValue(y);
    }
    out->GetPointData()->AddArray(yaw);
  }
}

std::string ReadPath(vtkPolyData* in, armature::RootPath& path)
{
  if (!in)
  {
    return "APPLY needs a path on input port 1 (SetPathConnection)";
  }
  const vtkIdType n = in->GetNumberOfPoints();
  vtkDataArray* times = in->GetPointData()->GetArray("Time");
  if (!times || times->GetNumberOfComponents() != 1 || times->GetNumberOfTuples() != n)
  {
    return "the path needs a 1-component point array 'Time' with one value per point (" +
      std::to_string(n) + ")";
  }
  vtkDataArray* yaw = in->GetPointData()->GetArray("Yaw");
  if (yaw && (yaw->GetNumberOfComponents() != 1 || yaw->GetNumberOfTuples() != n))
  {
    return "the path's 'Yaw' point array needs 1 component and one value per point (" +
      std::to_string(n) + ")";
  }
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3];
    in->GetPoint(p, x);
    path.Times.push_back(times->GetComponent(p, 0));
    path.Positions.emplace_back(x[0], x[1], x[2]);
    if (yaw)
    {
      path.Yaw.push_back(yaw->GetComponent(p, 0));
    }
  }
  return {};
}
} // namespace

vtkRootMotion::vtkRootMotion()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkRootMotion::~vtkRootMotion()
{
  this->SetRootJoint(nullptr);
}

int vtkRootMotion::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkRootMotion::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* pathOut = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  pathOut->Initialize();

  armature::Skeleton skeleton;
  std::string error = armature::vtk::ReadSkeleton(input, skeleton);
  if (!error.empty())
  {
    vtkErrorMacro("invalid skeleton: " << error);
    return 0;
  }
  std::vector<armature::AnimationClip> clips;
  error = armature::vtk::ReadClips(input->GetFieldData(), clips);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (this->ActiveClip >= static_cast<int>(clips.size()))
  {
    vtkErrorMacro("ActiveClip is " << this->ActiveClip << " but the skeleton stores "
                                   << clips.size() << " clips");
    return 0;
  }
  armature::RootMotionOptions options;
  options.UpAxis = this->UpAxis;
  options.ExtractYaw = this->ExtractYaw;
  options.Joint = -1;
  if (this->RootJoint && *this->RootJoint)
  {
    options.Joint = skeleton.Find(this->RootJoint);
    if (options.Joint < 0)
    {
      vtkErrorMacro("RootJoint '" << this->RootJoint << "' is not a joint of the skeleton");
      return 0;
    }
  }
  else
  {
    for (std::size_t j = 0; j < skeleton.size() && options.Joint < 0; ++j)
    {
      options.Joint = skeleton.Parents[j] < 0 ? static_cast<int>(j) : -1;
    }
  }
  const armature::Mat4& rest = skeleton.RestLocal[static_cast<std::size_t>(options.Joint)];
  armature::AnimationClip& clip = clips[static_cast<std::size_t>(this->ActiveClip)];
  armature::AnimationClip result;
  armature::RootPath path;
  if (this->Mode == EXTRACT)
  {
    error = armature::ExtractRootMotion(clip, rest, options, result, path);
  }
  else
  {
    error = ReadPath(vtkPolyData::GetData(inputVector[1]), path);
    if (error.empty())
    {
      error = armature::ApplyRootMotion(clip, rest, options, path, result);
    }
  }
  if (error.empty())
  {
    error = result.Validate(skeleton.size());
  }
  if (!error.empty())
  {
    vtkErrorMacro("clip '" << clip.Name << "': " << error);
    return 0;
  }
  clip = std::move(result);

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double range[2];
  clip.TimeRange(range);
  const double time =
    outInfo->Has(SDDP::UPDATE_TIME_STEP()) ? outInfo->Get(SDDP::UPDATE_TIME_STEP()) : range[0];
  error = armature::vtk::PoseFromClip(clip, time, skeleton);
  if (!error.empty())
  {
    vtkErrorMacro("cannot pose the skeleton with clip '" << clip.Name << "': " << error);
    return 0;
  }
  output->ShallowCopy(input);
  armature::vtk::WriteSkeleton(skeleton, output);
  armature::vtk::WriteClips(clips, output->GetFieldData());
  WritePath(path, pathOut);
  return 1;
}

void vtkRootMotion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == EXTRACT ? "EXTRACT" : "APPLY") << "\n";
  os << indent << "RootJoint: " << (this->RootJoint ? this->RootJoint : "(first root)") << "\n";
  os << indent << "UpAxis: " << this->UpAxis << "\n";
  os << indent << "ExtractYaw: " << this->ExtractYaw << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
}
