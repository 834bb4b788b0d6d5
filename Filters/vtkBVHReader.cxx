// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBVHReader.h"

#include "ArmatureSkeletonIO.h"
#include "BVHParser.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBVHReader);

struct vtkBVHReader::vtkInternals
{
  // The file as parsed, and what identifies it.
  std::string LoadedFile;
  long LoadedTime = -1;
  unsigned long LoadedSize = 0;
  armature::BVHDocument Raw;
  bool HaveRaw = false;

  // The take after Scale and UpAxis, and what is derived from it.
  bool HaveTake = false;
  double TakeScale = 0.0;
  int TakeUpAxis = 0;
  armature::BVHDocument Take;
  armature::Skeleton Rest; // finalized, rest pose
  std::vector<armature::AnimationClip> Clips;
  // The clip arrays, built once per take and shared by every output (they do not change with
  // the time).
  vtkNew<vtkFieldData> ClipArrays;
  std::vector<double> TimeSteps;
  std::vector<std::string> ChannelText;

  void Clear()
  {
    this->LoadedFile.clear();
    this->LoadedTime = -1;
    this->LoadedSize = 0;
    this->Raw = armature::BVHDocument();
    this->HaveRaw = false;
    this->ClearTake();
  }

  void ClearTake()
  {
    this->HaveTake = false;
    this->Take = armature::BVHDocument();
    this->Rest = armature::Skeleton();
    this->Clips.clear();
    this->ClipArrays->Initialize();
    this->TimeSteps.clear();
    this->ChannelText.clear();
  }

  // Builds the rest skeleton, the clip and the time steps of this->Take.
  std::string Derive();

  const armature::BVHDocument* Document() const { return this->HaveTake ? &this->Take : nullptr; }
  bool ValidJoint(int j) const
  {
    return this->HaveTake && j >= 0 && static_cast<std::size_t>(j) < this->Take.Joints.size();
  }
};

std::string vtkBVHReader::vtkInternals::Derive()
{
  const armature::BVHDocument& doc = this->Take;
  const std::size_t nj = doc.Joints.size();
  armature::Skeleton& s = this->Rest;
  s = armature::Skeleton();
  s.Names.resize(nj);
  s.Parents.resize(nj);
  s.RestLocal.resize(nj);
  this->ChannelText.assign(nj, std::string());
  for (std::size_t j = 0; j < nj; ++j)
  {
    const armature::BVHJoint& joint = doc.Joints[j];
    s.Names[j] = joint.Name;
    s.Parents[j] = joint.Parent;
    s.RestLocal[j] = armature::BVHRestLocalTransform(doc, static_cast<int>(j));
    for (std::size_t c = 0; c < joint.Channels.size(); ++c)
    {
      this->ChannelText[j] +=
        (c ? " " : "") + std::string(armature::BVHChannelName(joint.Channels[c]));
    }
  }
  std::string error = s.Finalize();
  if (!error.empty())
  {
    return error;
  }

  const int frames = doc.NumberOfFrames;
  this->TimeSteps.resize(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k)
  {
    this->TimeSteps[static_cast<std::size_t>(k)] = k * doc.FrameTime;
  }
  return std::string();
}

namespace
{

// The take as a clip: per joint with channels, LINEAR rotation (x, y, z, w) and translation
// keys at the frame times, built from the same local transforms the reader samples.
armature::AnimationClip MakeClip(const armature::BVHDocument& doc,
  const std::vector<double>& times,
  const std::string& name)
{
  armature::AnimationClip clip;
  clip.Name = name;
  const std::size_t frames = times.size();
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    const armature::BVHJoint& joint = doc.Joints[j];
    bool hasRotation = false;
    bool hasPosition = false;
    for (armature::BVHChannel c : joint.Channels)
    {
      (static_cast<int>(c) < 3 ? hasPosition : hasRotation) = true;
    }
    armature::AnimationChannel rotation;
    rotation.Joint = static_cast<int>(j);
    rotation.Path = armature::TrackPath::Rotation;
    rotation.Mode = armature::Interpolation::Linear;
    armature::AnimationChannel translation = rotation;
    translation.Path = armature::TrackPath::Translation;
    if (hasRotation)
    {
      rotation.Times = times;
      rotation.Values.resize(4 * frames);
    }
    if (hasPosition)
    {
      translation.Times = times;
      translation.Values.resize(3 * frames);
    }
    for (std::size_t f = 0; (hasRotation || hasPosition) && f < frames; ++f)
    {
      const armature::Mat4 m =
        armature::BVHLocalTransform(doc, static_cast<int>(j), static_cast<int>(f));
      if (hasRotation)
      {
        const armature::Quat q = glm::normalize(glm::quat_cast(glm::dmat3(m)));
        armature::QuatToXYZW(q, rotation.Values.data() + 4 * f);
      }
      for (int i = 0; hasPosition && i < 3; ++i)
      {
        translation.Values[3 * f + static_cast<std::size_t>(i)] = m[3][i];
      }
    }
    if (hasPosition)
    {
      clip.Channels.push_back(std::move(translation));
    }
    if (hasRotation)
    {
      clip.Channels.push_back(std::move(rotation));
    }
  }
  return clip;
}

} // namespace

vtkBVHReader::vtkBVHReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkBVHReader::~vtkBVHReader()
{
  this->SetFileName(nullptr);
}

int vtkBVHReader::GetNumberOfFrames() const
{
  const auto* doc = this->Internals->Document();
  return doc ? doc->NumberOfFrames : 0;
}

double vtkBVHReader::GetFrameTime() const
{
  const auto* doc = this->Internals->Document();
  return doc ? doc->FrameTime : 0.0;
}

double vtkBVHReader::GetDuration() const
{
  const auto* doc = this->Internals->Document();
  return doc ? armature::BVHDuration(*doc) : 0.0;
}

int vtkBVHReader::GetNumberOfJoints() const
{
  const auto* doc = this->Internals->Document();
  return doc ? static_cast<int>(doc->Joints.size()) : 0;
}

int vtkBVHReader::GetNumberOfChannels() const
{
  const auto* doc = this->Internals->Document();
  return doc ? doc->NumberOfChannels : 0;
}

const char* vtkBVHReader::GetJointName(int j) const
{
  return this->Internals->ValidJoint(j) ? this->Internals->Take.Joints[j].Name.c_str() : nullptr;
}

int vtkBVHReader::GetJointParent(int j) const
{
  return this->Internals->ValidJoint(j) ? this->Internals->Take.Joints[j].Parent : -2;
}

bool vtkBVHReader::GetJointIsEndSite(int j) const
{
  return this->Internals->ValidJoint(j) && this->Internals->Take.Joints[j].IsEndSite;
}

const char* vtkBVHReader::GetJointChannels(int j) const
{
  return this->Internals->ValidJoint(j) ? this->Internals->ChannelText[j].c_str() : nullptr;
}

bool vtkBVHReader::GetJointOffset(int j, double offset[3]) const
{
  if (!this->Internals->ValidJoint(j))
  {
    return false;
  }
  const armature::Vec3& o = this->Internals->Take.Joints[j].Offset;
  offset[0] = o.x;
  offset[1] = o.y;
  offset[2] = o.z;
  return true;
}

int vtkBVHReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInternals& in = *this->Internals;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // Skeletons are small: every piece gets the whole skeleton (so every MPI rank has it).
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  // On failure no stale skeleton stays in the output.
  auto fail = [&]()
  {
    if (vtkDataObject* out = outInfo->Get(vtkDataObject::DATA_OBJECT()))
    {
      out->Initialize();
    }
    return 0;
  };

  if (!this->FileName || !*this->FileName)
  {
    in.Clear();
    vtkErrorMacro("no FileName set");
    return fail();
  }
  if (!(this->Scale > 0.0) || !std::isfinite(this->Scale))
  {
    vtkErrorMacro("Scale must be finite and positive, not " << this->Scale);
    return fail();
  }
  if (this->UpAxis != Y_UP && this->UpAxis != Z_UP)
  {
    vtkErrorMacro(
      "UpAxis must be Y_UP (" << Y_UP << ") or Z_UP (" << Z_UP << "), not " << this->UpAxis);
    return fail();
  }

  const std::string file = this->FileName;
  if (!vtksys::SystemTools::FileExists(file))
  {
    in.Clear();
    vtkErrorMacro("cannot open BVH file '" << file << "' (no such file)");
    return fail();
  }
  if (vtksys::SystemTools::FileIsDirectory(file))
  {
    in.Clear();
    vtkErrorMacro("cannot read BVH file '" << file << "': it is a directory");
    return fail();
  }
  const long mtime = vtksys::SystemTools::ModifiedTime(file);
  const unsigned long size = vtksys::SystemTools::FileLength(file);
  if (!in.HaveRaw || in.LoadedFile != file || in.LoadedTime != mtime || in.LoadedSize != size)
  {
    in.Clear();
    armature::BVHDocument doc;
    const std::string error = armature::ReadBVHFile(file, doc);
    if (!error.empty())
    {
      vtkErrorMacro("cannot read BVH file '" << file << "': " << error);
      return fail();
    }
    in.Raw = std::move(doc);
    in.HaveRaw = true;
    in.LoadedFile = file;
    in.LoadedTime = mtime;
    in.LoadedSize = size;
  }
  if (!in.HaveTake || in.TakeScale != this->Scale || in.TakeUpAxis != this->UpAxis)
  {
    in.ClearTake();
    in.Take = in.Raw;
    std::string error = armature::ConvertBVH(
      in.Take, this->Scale, this->UpAxis == Z_UP ? armature::BVHUpAxis::Z : armature::BVHUpAxis::Y);
    if (error.empty())
    {
      error = in.Derive();
    }
    if (!error.empty())
    {
      in.ClearTake();
      vtkErrorMacro("BVH file '" << file << "': " << error);
      return fail();
    }
    in.HaveTake = true;
    in.TakeScale = this->Scale;
    in.TakeUpAxis = this->UpAxis;
  }
  // The clip depends on StoreClip only; build it lazily (it is the largest derived item).
  if (!this->StoreClip)
  {
    in.Clips.clear();
    in.ClipArrays->Initialize();
  }
  else if (in.Clips.empty())
  {
    in.Clips.push_back(
      MakeClip(in.Take, in.TimeSteps, vtksys::SystemTools::GetFilenameWithoutLastExtension(file)));
    armature::vtk::WriteClips(in.Clips, in.ClipArrays);
  }

  const double range[2] = { 0.0, armature::BVHDuration(in.Take) };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
    in.TimeSteps.data(),
    static_cast<int>(in.TimeSteps.size()));
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkBVHReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInternals& in = *this->Internals;
  if (!in.HaveTake)
  {
    vtkErrorMacro("no BVH take was read");
    return 0;
  }
  const double time = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : 0.0;
  armature::Skeleton skeleton = in.Rest;
  if (!armature::SampleBVH(in.Take, time, this->NearestFrame, skeleton.PoseLocal))
  {
    vtkErrorMacro("internal error: pose size mismatch");
    return 0;
  }
  const std::string error = skeleton.UpdatePose();
  if (!error.empty())
  {
    vtkErrorMacro("BVH file '" << in.LoadedFile << "': " << error);
    return 0;
  }
  output->Initialize();
  armature::vtk::WriteSkeleton(skeleton, output);
  // What vtkBVHWriter needs to write the take back as it was: each joint's channels in file
  // order ("" for an End Site) and the frame time.
  vtkNew<vtkStringArray> channels;
  channels->SetName("BVHChannels");
  channels->SetNumberOfValues(static_cast<vtkIdType>(in.Take.Joints.size()));
  for (std::size_t j = 0; j < in.Take.Joints.size(); ++j)
  {
    std::string list;
    for (const armature::BVHChannel c : in.Take.Joints[j].Channels)
    {
      list += (list.empty() ? "" : " ") + std::string(armature::BVHChannelName(c));
    }
    channels->SetValue(static_cast<vtkIdType>(j), list);
  }
  output->GetPointData()->AddArray(channels);
  vtkNew<vtkDoubleArray> frameTime;
  frameTime->SetName("BVHFrameTime");
  frameTime->InsertNextValue(in.Take.FrameTime);
  output->GetFieldData()->AddArray(frameTime);
  armature::vtk::RemoveClips(output->GetFieldData());
  for (int a = 0; a < in.ClipArrays->GetNumberOfArrays(); ++a)
  {
    output->GetFieldData()->AddArray(in.ClipArrays->GetAbstractArray(a));
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return 1;
}

void vtkBVHReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "UpAxis: "
     << (this->UpAxis == Y_UP      ? "Y_UP"
            : this->UpAxis == Z_UP ? "Z_UP"
                                   : "(invalid)")
     << " (" << this->UpAxis << ")\n";
  os << indent << "NearestFrame: " << (this->NearestFrame ? "On" : "Off") << "\n";
  os << indent << "StoreClip: " << (this->StoreClip ? "On" : "Off") << "\n";
  os << indent << "NumberOfJoints: " << this->GetNumberOfJoints() << "\n";
  os << indent << "NumberOfChannels: " << this->GetNumberOfChannels() << "\n";
  os << indent << "NumberOfFrames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "FrameTime: " << this->GetFrameTime() << "\n";
}
