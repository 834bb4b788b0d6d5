// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkKeyframeAnimation.h"

#include "ArmatureSkeletonIO.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkKeyframeAnimation);

struct vtkKeyframeAnimation::vtkInternals
{
  // Channels name their joint; indices are resolved against each input skeleton.
  std::vector<std::string> JointNames;
  armature::AnimationClip Clip; // Joint fields hold -1 until resolved
};

vtkKeyframeAnimation::vtkKeyframeAnimation()
  : Internals(new vtkInternals)
{
  this->SetClipName("clip");
}

vtkKeyframeAnimation::~vtkKeyframeAnimation()
{
  this->SetClipName(nullptr);
}

int vtkKeyframeAnimation::AddChannel(const char* joint, int path, int interpolation)
{
  if (!joint || !*joint || path < TRANSLATION || path > SCALE || interpolation < STEP ||
    interpolation > CUBICSPLINE)
  {
    vtkErrorMacro("AddChannel: needs a joint name, a path (0 translation, 1 rotation, 2 scale) "
                  "and an interpolation (0 STEP, 1 LINEAR, 2 CUBICSPLINE)");
    return -1;
  }
  armature::AnimationChannel ch;
  ch.Joint = -1;
  ch.Path = static_cast<armature::TrackPath>(path);
  ch.Mode = static_cast<armature::Interpolation>(interpolation);
  this->Internals->Clip.Channels.push_back(ch);
  this->Internals->JointNames.emplace_back(joint);
  this->Modified();
  return static_cast<int>(this->Internals->Clip.Channels.size()) - 1;
}

bool vtkKeyframeAnimation::AddKey(int channel, double time, const double* value)
{
  auto& channels = this->Internals->Clip.Channels;
  if (channel < 0 || channel >= static_cast<int>(channels.size()) || !value ||
    channels[channel].Mode == armature::Interpolation::CubicSpline)
  {
    vtkErrorMacro("AddKey: no STEP or LINEAR channel " << std::to_string(channel));
    return false;
  }
  auto& ch = channels[channel];
  ch.Times.push_back(time);
  ch.Values.insert(
    ch.Values.end(), value, value + armature::AnimationChannel::ComponentsOf(ch.Path));
  this->Modified();
  return true;
}

bool vtkKeyframeAnimation::AddCubicKey(int channel,
  double time,
  const double* inTangent,
  const double* value,
  const double* outTangent)
{
  auto& channels = this->Internals->Clip.Channels;
  if (channel < 0 || channel >= static_cast<int>(channels.size()) || !inTangent || !value ||
    !outTangent || channels[channel].Mode != armature::Interpolation::CubicSpline)
  {
    vtkErrorMacro("AddCubicKey: no CUBICSPLINE channel " << std::to_string(channel));
    return false;
  }
  auto& ch = channels[channel];
  const int c = armature::AnimationChannel::ComponentsOf(ch.Path);
  ch.Times.push_back(time);
  for (const double* v : { inTangent, value, outTangent })
  {
    ch.Values.insert(ch.Values.end(), v, v + c);
  }
  this->Modified();
  return true;
}

namespace
{
int FindOrAddChannel(vtkKeyframeAnimation* self,
  const std::vector<std::string>& names,
  const armature::AnimationClip& clip,
  const char* joint,
  int path)
{
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    if (joint && names[c] == joint && static_cast<int>(clip.Channels[c].Path) == path &&
      clip.Channels[c].Mode == armature::Interpolation::Linear)
    {
      return static_cast<int>(c);
    }
  }
  return self->AddChannel(joint, path, vtkKeyframeAnimation::LINEAR);
}
} // namespace

bool vtkKeyframeAnimation::AddTranslationKey(const char* joint,
  double time,
  double x,
  double y,
  double z)
{
  const int c =
    FindOrAddChannel(this, this->Internals->JointNames, this->Internals->Clip, joint, TRANSLATION);
  const double v[3] = { x, y, z };
  return c >= 0 && this->AddKey(c, time, v);
}

bool vtkKeyframeAnimation::AddRotationKey(const char* joint,
  double time,
  double angleDegrees,
  double ax,
  double ay,
  double az)
{
  const armature::Vec3 axis(ax, ay, az);
  if (!(glm::length(axis) > 0.0))
  {
    vtkErrorMacro("AddRotationKey: zero rotation axis");
    return false;
  }
  const int c =
    FindOrAddChannel(this, this->Internals->JointNames, this->Internals->Clip, joint, ROTATION);
  const armature::Quat q = glm::angleAxis(glm::radians(angleDegrees), glm::normalize(axis));
  double v[4];
  armature::QuatToXYZW(q, v);
  return c >= 0 && this->AddKey(c, time, v);
}

void vtkKeyframeAnimation::RemoveAllChannels()
{
  this->Internals->Clip.Channels.clear();
  this->Internals->JointNames.clear();
  this->Modified();
}

int vtkKeyframeAnimation::GetNumberOfChannels() const
{
  return static_cast<int>(this->Internals->Clip.Channels.size());
}

int vtkKeyframeAnimation::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  // Without channels of our own, the input's time information (copied by the executive)
  // stands: the upstream reader knows the stored clip.
  const auto& clip = this->Internals->Clip;
  if (clip.Channels.empty())
  {
    return 1;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const std::vector<double> times = clip.KeyTimes();
  if (times.empty())
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    return 1;
  }
  double range[2];
  clip.TimeRange(range);
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkKeyframeAnimation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  armature::Skeleton skeleton;
  std::string error = armature::vtk::ReadSkeleton(input, skeleton);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  std::vector<armature::AnimationClip> clips;
  const armature::AnimationClip* clip = nullptr;
  if (!this->Internals->Clip.Channels.empty())
  {
    clips.push_back(this->Internals->Clip);
    armature::AnimationClip& own = clips.back();
    own.Name = this->ClipName ? this->ClipName : "";
    for (std::size_t c = 0; c < own.Channels.size(); ++c)
    {
      own.Channels[c].Joint = skeleton.Find(this->Internals->JointNames[c]);
      if (own.Channels[c].Joint < 0)
      {
        vtkErrorMacro("channel " << c << " animates joint '" << this->Internals->JointNames[c]
                                 << "', which the input skeleton does not have");
        return 0;
      }
    }
    clip = &own;
  }
  else
  {
    error = armature::vtk::ReadClips(input->GetFieldData(), clips);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    if (this->ActiveClip > 0 && this->ActiveClip >= static_cast<int>(clips.size()))
    {
      vtkErrorMacro("ActiveClip is " << this->ActiveClip << " but the input stores " << clips.size()
                                     << " clips");
      return 0;
    }
    clip = this->ActiveClip >= 0 && this->ActiveClip < static_cast<int>(clips.size())
      ? &clips[this->ActiveClip]
      : nullptr;
  }

  if (clip && this->Internals->Clip.Channels.empty() &&
    !inputVector[0]->GetInformationObject(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
  {
    // Without time information upstream the executive would never re-run this filter when
    // the requested time changes; a silently stale pose is worse than none.
    vtkWarningMacro("the input stores clips but its source publishes no TIME_RANGE, so they "
                    "cannot follow the pipeline's time; read the skeleton with "
                    "vtkSkeletonReader (or a character reader). Passing the input pose through.");
    clip = nullptr;
  }

  double time = 0.0;
  if (clip)
  {
    double range[2];
    clip->TimeRange(range);
    time = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : range[0];
    error = armature::vtk::PoseFromClip(*clip, time, skeleton);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }

  output->ShallowCopy(input);
  armature::vtk::WriteSkeleton(skeleton, output);
  if (!this->Internals->Clip.Channels.empty())
  {
    // A fresh field data: the input's must not change.
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(input->GetFieldData());
    armature::vtk::WriteClips(clips, fd);
    output->SetFieldData(fd);
  }
  if (clip)
  {
    vtkNew<vtkFieldData> fd; // the morph weights at this time
    fd->ShallowCopy(output->GetFieldData());
    error = armature::vtk::WriteMorphWeights(clip, time, fd);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    output->SetFieldData(fd);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  }
  return 1;
}

void vtkKeyframeAnimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ClipName: " << (this->ClipName ? this->ClipName : "(none)") << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "NumberOfChannels: " << this->Internals->Clip.Channels.size() << "\n";
  for (std::size_t c = 0; c < this->Internals->Clip.Channels.size(); ++c)
  {
    const auto& ch = this->Internals->Clip.Channels[c];
    os << indent.GetNextIndent() << c << ": " << this->Internals->JointNames[c] << " path "
       << static_cast<int>(ch.Path) << " interpolation " << static_cast<int>(ch.Mode) << ", "
       << ch.Times.size() << " keys\n";
  }
}
