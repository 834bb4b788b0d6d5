// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonReader.h"

#include "ArmatureSkeletonIO.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkSkeletonReader);

struct vtkSkeletonReader::vtkInternals
{
  std::string LoadedFile;
  long LoadedTime = -1;
  vtkNew<vtkPolyData> Skeleton; // the file as read
  armature::Skeleton Rest;      // validated joints of the file
  std::vector<armature::AnimationClip> Clips;
};

vtkSkeletonReader::vtkSkeletonReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkSkeletonReader::~vtkSkeletonReader()
{
  this->SetFileName(nullptr);
}

int vtkSkeletonReader::GetNumberOfClips() const
{
  return static_cast<int>(this->Internals->Clips.size());
}

const char* vtkSkeletonReader::GetClipName(int index) const
{
  const auto& clips = this->Internals->Clips;
  return index >= 0 && index < static_cast<int>(clips.size()) ? clips[index].Name.c_str() : nullptr;
}

int vtkSkeletonReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInternals& in = *this->Internals;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return 0;
  }
  if (!vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro("cannot open skeleton file '" << this->FileName << "'");
    return 0;
  }
  const long mtime = vtksys::SystemTools::ModifiedTime(this->FileName);
  if (in.LoadedFile != this->FileName || in.LoadedTime != mtime)
  {
    in.LoadedFile.clear();
    in.Clips.clear();
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(this->FileName);
    reader->Update();
    if (reader->GetErrorCode() != 0 || !reader->GetOutput() ||
      reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("cannot read a skeleton from '" << this->FileName
                                                    << "' (not a VTK XML polydata file, or empty)");
      return 0;
    }
    armature::Skeleton& check = in.Rest;
    std::string error = armature::vtk::ReadSkeleton(reader->GetOutput(), check);
    if (error.empty())
    {
      error = armature::vtk::ReadClips(reader->GetOutput()->GetFieldData(), in.Clips);
    }
    for (std::size_t c = 0; error.empty() && c < in.Clips.size(); ++c)
    {
      error = in.Clips[c].Validate(check.size());
    }
    if (!error.empty())
    {
      vtkErrorMacro("'" << this->FileName << "': " << error);
      in.Clips.clear();
      return 0;
    }
    in.Skeleton->DeepCopy(reader->GetOutput());
    in.LoadedFile = this->FileName;
    in.LoadedTime = mtime;
  }

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // Skeletons are small: every piece gets the whole skeleton (so every MPI rank has it).
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (this->ActiveClip > 0 && this->ActiveClip >= static_cast<int>(in.Clips.size()))
  {
    vtkErrorMacro("ActiveClip is " << this->ActiveClip << " but '" << this->FileName << "' stores "
                                   << in.Clips.size() << " clips");
    return 0;
  }
  if (this->ActiveClip >= 0 && this->ActiveClip < static_cast<int>(in.Clips.size()))
  {
    const auto& clip = in.Clips[this->ActiveClip];
    const std::vector<double> times = clip.KeyTimes();
    double range[2];
    clip.TimeRange(range);
    outInfo->Set(
      vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkSkeletonReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInternals& in = *this->Internals;
  armature::Skeleton skeleton = in.Rest;
  output->ShallowCopy(in.Skeleton);
  if (this->ActiveClip >= 0 && this->ActiveClip < static_cast<int>(in.Clips.size()))
  {
    const armature::AnimationClip& clip = in.Clips[this->ActiveClip];
    double range[2];
    clip.TimeRange(range);
    const double time = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : range[0];
    std::string error = armature::vtk::PoseFromClip(clip, time, skeleton);
    vtkNew<vtkFieldData> fd; // the morph weights at this time
    fd->ShallowCopy(output->GetFieldData());
    if (error.empty())
    {
      error = armature::vtk::WriteMorphWeights(&clip, time, fd);
    }
    if (!error.empty())
    {
      vtkErrorMacro("'" << this->FileName << "': " << error);
      return 0;
    }
    output->SetFieldData(fd);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  }
  armature::vtk::WriteSkeleton(skeleton, output);
  return 1;
}

void vtkSkeletonReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "NumberOfClips: " << this->Internals->Clips.size() << "\n";
}
