// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBVHWriter.h"

#include "ArmatureFileIO.h"
#include "ArmatureSkeletonIO.h"
#include "ArmatureTimeIO.h"
#include "BVHParser.h"
#include "BVHWriter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkBVHWriter);

namespace
{

using armature::AnimationClip;
using armature::BVHChannel;
using armature::Mat4;
using armature::Vec3;

const BVHChannel kRotations[3] = { BVHChannel::Xrotation,
  BVHChannel::Yrotation,
  BVHChannel::Zrotation };
const BVHChannel kPositions[3] = { BVHChannel::Xposition,
  BVHChannel::Yposition,
  BVHChannel::Zposition };

/// The rotation channels of an order (vtkBVHWriter::RotationOrders, SOURCE meaning ZXY).
std::vector<BVHChannel> OrderChannels(int order)
{
  static const int axes[7][3] = {
    { 2, 0, 1 }, { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 }
  };
  return { kRotations[axes[order][0]], kRotations[axes[order][1]], kRotations[axes[order][2]] };
}

bool ParseChannels(const std::string& list, std::vector<BVHChannel>& out)
{
  std::istringstream in(list);
  std::string name;
  out.clear();
  while (in >> name)
  {
    bool found = false;
    for (int c = 0; c < 6; ++c)
    {
      if (name == armature::BVHChannelName(static_cast<BVHChannel>(c)))
      {
        out.push_back(static_cast<BVHChannel>(c));
        found = true;
      }
    }
    if (!found)
    {
      return false;
    }
  }
  return true;
}

bool IsRotation(BVHChannel c)
{
  return c == BVHChannel::Xrotation || c == BVHChannel::Yrotation || c == BVHChannel::Zrotation;
}

/// The common spacing of `times` when it is uniform, else 0. Uniform to 1e-4 of the spacing:
/// a take that went through glTF has float key times (a 120 fps take over 3 s is off by up to
/// 3e-5 of its frame time).
double UniformSpacing(const std::vector<double>& times)
{
  if (times.size() < 2)
  {
    return 0;
  }
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  for (std::size_t k = 1; k < times.size(); ++k)
  {
    if (!(std::abs(times[k] - times[k - 1] - dt) <= 1e-4 * dt))
    {
      return 0;
    }
  }
  return dt;
}

} // namespace

//------------------------------------------------------------------------------
vtkBVHWriter::vtkBVHWriter() = default;

//------------------------------------------------------------------------------
vtkBVHWriter::~vtkBVHWriter()
{
  this->SetFileName(nullptr);
  this->SetClipName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBVHWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkBVHWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    return;
  }
  const std::string path = this->FileName;
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  armature::Skeleton sk;
  std::string e = input ? armature::vtk::ReadSkeleton(input, sk) : "no skeleton";
  if (e.empty() && sk.size() == 0)
  {
    e = "the skeleton has no joints";
  }
  std::vector<AnimationClip> clips;
  if (e.empty())
  {
    e = armature::vtk::ReadClips(input->GetFieldData(), clips);
  }
  if (!e.empty())
  {
    vtkErrorMacro("Cannot write " << path << ": skeleton: " << e);
    return;
  }
  const std::size_t n = sk.size();

  // Which clip, if any.
  int clip = -1;
  if (this->ClipName && *this->ClipName)
  {
    for (std::size_t c = 0; c < clips.size(); ++c)
    {
      if (clips[c].Name == this->ClipName)
      {
        clip = static_cast<int>(c);
        break;
      }
    }
    if (clip < 0)
    {
      vtkErrorMacro("Cannot write " << path << ": no clip named '" << this->ClipName
                                    << "' (the skeleton has " << clips.size() << ")");
      return;
    }
  }
  else if (!clips.empty())
  {
    if (this->ClipIndex < 0 || this->ClipIndex >= static_cast<int>(clips.size()))
    {
      vtkErrorMacro("Cannot write " << path << ": no clip " << this->ClipIndex
                                    << " (the skeleton has " << clips.size() << ")");
      return;
    }
    clip = this->ClipIndex;
  }
  if (clip >= 0)
  {
    e = clips[clip].Validate(n);
    if (!e.empty())
    {
      vtkErrorMacro("Cannot write " << path << ": clip '" << clips[clip].Name << "': " << e);
      return;
    }
  }

  // The frames: times and poses.
  vtkInformation* inInfo = this->GetInputInformation(0, 0);
  const bool timed = inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) ||
    inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  const bool useClip = clip >= 0 && this->Bake != BAKE_ALWAYS;
  const bool sample = !useClip && timed && this->Bake != BAKE_NEVER;
  std::vector<double> keys;
  double range[2] = { 0, 0 };
  if (useClip)
  {
    clips[clip].TimeRange(range);
    keys = clips[clip].KeyTimes();
  }
  else if (sample)
  {
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
    {
      const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      keys.assign(steps, steps + inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    }
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
    }
    else if (!keys.empty())
    {
      range[0] = keys.front();
      range[1] = keys.back();
    }
  }
  double frameTime = this->FrameTime;
  vtkDataArray* recordedTime = input->GetFieldData()->GetArray("BVHFrameTime");
  if (!(frameTime > 0) && recordedTime && recordedTime->GetNumberOfTuples() == 1 &&
    recordedTime->GetTuple1(0) > 0 && std::isfinite(recordedTime->GetTuple1(0)))
  {
    frameTime = recordedTime->GetTuple1(0);
  }
  if (!(frameTime > 0))
  {
    frameTime = UniformSpacing(keys);
  }
  if (!(frameTime > 0))
  {
    frameTime = 1.0 / 30.0;
  }
  const double span = range[1] - range[0];
  const int frames =
    (useClip || sample) && span > 0 ? static_cast<int>(std::ceil(span / frameTime - 1e-9)) + 1 : 1;
  std::vector<Mat4> poses(static_cast<std::size_t>(frames) * n);
  armature::ClipSampler sampler;
  if (useClip)
  {
    e = sampler.Prepare(clips[clip], sk.RestLocal);
    if (!e.empty())
    {
      vtkErrorMacro("Cannot write " << path << ": clip '" << clips[clip].Name << "': " << e);
      return;
    }
  }
  int port = 0;
  vtkAlgorithm* source = sample ? this->GetInputAlgorithm(0, 0, port) : nullptr;
  for (int f = 0; f < frames; ++f)
  {
    const double t = std::min(range[0] + f * frameTime, range[1]);
    armature::Span<Mat4> pose(poses.data() + static_cast<std::size_t>(f) * n, n);
    if (useClip)
    {
      sampler.Sample(t, pose);
    }
    else if (sample)
    {
      if (!armature::vtk::UpdatePortAtTime(source, port, t)) // the skeleton's own port
      {
        vtkErrorMacro("Cannot write " << path << ": the input failed to update at t = " << t);
        return;
      }
      armature::Skeleton at;
      auto* out = vtkPolyData::SafeDownCast(source->GetOutputDataObject(port));
      e = out ? armature::vtk::ReadSkeleton(out, at) : "no skeleton";
      if (e.empty() && at.Names != sk.Names)
      {
        e = "the joints changed";
      }
      if (!e.empty())
      {
        vtkErrorMacro("Cannot write " << path << ": at t = " << t << ": " << e);
        return;
      }
      std::copy(at.PoseLocal.begin(), at.PoseLocal.end(), pose.begin());
    }
    else
    {
      std::copy(sk.PoseLocal.begin(), sk.PoseLocal.end(), pose.begin());
    }
  }

  // The hierarchy in depth-first order.
  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (std::size_t j = 0; j < n; ++j)
  {
    (sk.Parents[j] < 0 ? roots : children[sk.Parents[j]]).push_back(static_cast<int>(j));
  }
  std::vector<int> order;
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty())
  {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    stack.insert(stack.end(), children[j].rbegin(), children[j].rend());
  }
  // BVH has no scale: each joint's local rotation and translation are taken from the world
  // transforms (the rotation of each world frame, its origin in the parent's rotated frame),
  // so every joint's world position is kept exactly even where a scale is dropped.
  std::vector<Vec3> translation(poses.size());
  std::vector<Mat4> rotation(poses.size());
  std::vector<Vec3> offsets(n);
  double worstScale = 0;
  int worstJoint = -1;
  std::vector<Mat4> world(n), frame(n);
  const auto localFromWorld =
    [&](
      const std::vector<Mat4>& local, std::size_t base, std::vector<Vec3>& t, std::vector<Mat4>* r)
  {
    for (const int j : order)
    {
      const int p = sk.Parents[j];
      world[j] = p < 0 ? local[base + j] : world[p] * local[base + j];
      // The rotation of the world frame (Gram-Schmidt: exact for rotation times scale).
      const Vec3 x = glm::normalize(Vec3(world[j][0]));
      const Vec3 y0 = Vec3(world[j][1]);
      const Vec3 y = glm::normalize(y0 - glm::dot(y0, x) * x);
      Mat4 q(1.0);
      q[0] = glm::dvec4(x, 0);
      q[1] = glm::dvec4(y, 0);
      q[2] = glm::dvec4(glm::cross(x, y), 0);
      frame[j] = q;
      const Vec3 origin(world[j][3]);
      const Mat4 parentFrame = p < 0 ? Mat4(1.0) : frame[p];
      const Vec3 parentOrigin = p < 0 ? Vec3(0.0) : Vec3(world[p][3]);
      const Mat4 back = glm::transpose(parentFrame);
      t[base + j] = Vec3(back * glm::dvec4(origin - parentOrigin, 0));
      if (r)
      {
        (*r)[base + j] = back * q;
        for (int a = 0; a < 3; ++a)
        {
          const double ds = std::abs(glm::length(Vec3(local[base + j][a])) - 1.0);
          if (ds > worstScale)
          {
            worstScale = ds;
            worstJoint = j;
          }
        }
      }
    }
  };
  localFromWorld(sk.RestLocal, 0, offsets, nullptr);
  for (int f = 0; f < frames; ++f)
  {
    localFromWorld(poses, static_cast<std::size_t>(f) * n, translation, &rotation);
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    if (!armature::IsFinite(rotation[i]) || !std::isfinite(translation[i].x) ||
      !std::isfinite(translation[i].y) || !std::isfinite(translation[i].z))
    {
      const std::size_t j = i % n;
      vtkErrorMacro("Cannot write " << path << ": the pose of joint " << j << " ('" << sk.Names[j]
                                    << "') at frame " << i / n
                                    << " is singular (a scale of 0 has no rotation)");
      return;
    }
  }
  if (worstScale > 1e-4)
  {
    vtkWarningMacro(<< path << ": BVH has no scale; the scale of joint " << worstJoint << " ('"
                    << sk.Names[worstJoint] << "') is off 1 by up to " << worstScale
                    << " and is dropped (joint positions are kept)");
  }

  auto* recorded =
    vtkStringArray::SafeDownCast(input->GetPointData()->GetAbstractArray("BVHChannels"));
  if (recorded && recorded->GetNumberOfValues() != static_cast<vtkIdType>(n))
  {
    recorded = nullptr;
  }

  armature::BVHDocument doc;
  doc.NumberOfFrames = frames;
  doc.FrameTime = frameTime;
  std::vector<int> newIndex(n, -1);
  std::vector<std::vector<BVHChannel>> channels(n);
  for (const int j : order)
  {
    const Vec3 offset = offsets[j];
    bool moves = false;
    for (int f = 0; f < frames; ++f)
    {
      moves = moves ||
        glm::length(translation[static_cast<std::size_t>(f) * n + j] - offset) >
          1e-12 * (1.0 + glm::length(offset));
    }
    const std::string given = recorded ? recorded->GetValue(j) : std::string();
    armature::BVHJoint joint;
    joint.Name = sk.Names[j];
    joint.Parent = sk.Parents[j] < 0 ? -1 : newIndex[sk.Parents[j]];
    joint.Offset = offset;
    joint.FirstChannel = doc.NumberOfChannels;
    joint.IsEndSite =
      children[j].empty() && sk.Parents[j] >= 0 && !moves && (!recorded || given.empty());
    if (!joint.IsEndSite)
    {
      std::vector<BVHChannel> list;
      const bool useGiven = this->RotationOrder == SOURCE && ParseChannels(given, list) &&
        std::count_if(list.begin(), list.end(), IsRotation) == 3;
      if (!useGiven)
      {
        list = OrderChannels(this->RotationOrder);
        if (sk.Parents[j] < 0 || moves)
        {
          list.insert(list.begin(), kPositions, kPositions + 3);
        }
      }
      else if (sk.Parents[j] < 0 || moves)
      {
        for (int a = 2; a >= 0; --a)
        {
          if (std::find(list.begin(), list.end(), kPositions[a]) == list.end())
          {
            list.insert(list.begin(), kPositions[a]);
          }
        }
        std::stable_partition(
          list.begin(), list.end(), [](BVHChannel c) { return !IsRotation(c); });
      }
      joint.Channels = list;
      doc.NumberOfChannels += static_cast<int>(list.size());
    }
    channels[j] = joint.Channels;
    newIndex[j] = static_cast<int>(doc.Joints.size());
    doc.Joints.push_back(joint);
  }

  doc.Motion.reserve(static_cast<std::size_t>(frames) * doc.NumberOfChannels);
  std::vector<double> previous(3 * n, 0.0);
  for (int f = 0; f < frames; ++f)
  {
    for (const int j : order)
    {
      const std::vector<BVHChannel>& list = channels[j];
      if (list.empty())
      {
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(f) * n + j;
      BVHChannel rot[3];
      int r = 0;
      for (BVHChannel c : list)
      {
        if (IsRotation(c))
        {
          rot[r++] = c;
        }
      }
      double angles[3];
      armature::BVHEulerAngles(rotation[i], rot, angles);
      for (int a = 0; a < 3; ++a)
      {
        // The same rotation, nearest the previous frame's angles.
        double& prev = previous[3 * j + a];
        if (f > 0)
        {
          angles[a] += 360.0 * std::round((prev - angles[a]) / 360.0);
        }
        prev = angles[a];
      }
      const Vec3& offset = offsets[j];
      r = 0;
      for (BVHChannel c : list)
      {
        if (IsRotation(c))
        {
          doc.Motion.push_back(angles[r++]);
        }
        else
        {
          const int axis = static_cast<int>(c) - static_cast<int>(BVHChannel::Xposition);
          doc.Motion.push_back(translation[i][axis] - offset[axis]);
        }
      }
    }
  }

  std::string text;
  e = armature::FormatBVH(doc, text);
  if (e.empty())
  {
    e = armature::vtk::WriteFilesReplacing({ { path, { { text.data(), text.size() } } } });
  }
  if (!e.empty())
  {
    vtkErrorMacro("Cannot write " << path << ": " << e);
  }
}

//------------------------------------------------------------------------------
void vtkBVHWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "RotationOrder: " << this->RotationOrder << "\n";
  os << indent << "FrameTime: " << this->FrameTime << "\n";
  os << indent << "ClipIndex: " << this->ClipIndex << "\n";
  os << indent << "ClipName: " << (this->ClipName ? this->ClipName : "(none)") << "\n";
  os << indent << "Bake: " << this->Bake << "\n";
}
