// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "AnimationClip.h"

#include <algorithm>
#include <map>

namespace armature
{

namespace
{
const char* PathName(TrackPath p)
{
  switch (p)
  {
    case TrackPath::Translation:
      return "translation";
    case TrackPath::Rotation:
      return "rotation";
    case TrackPath::Weights:
      return "weights";
    default:
      return "scale";
  }
}
} // namespace

TrackView AnimationChannel::View() const
{
  TrackView v;
  v.Times = this->Times;
  v.Values = this->Values;
  v.Components = this->ValueComponents();
  v.Mode = this->Mode;
  v.IsRotation = this->Path == TrackPath::Rotation;
  return v;
}

std::string AnimationClip::Validate(std::size_t numberOfJoints) const
{
  const std::string clip = "clip '" + this->Name + "'";
  if (this->Channels.empty())
  {
    return clip + " has no channels";
  }
  std::map<std::pair<int, int>, std::size_t> seen;
  for (std::size_t c = 0; c < this->Channels.size(); ++c)
  {
    const AnimationChannel& ch = this->Channels[c];
    const std::string where = clip + " channel " + std::to_string(c);
    const int path = static_cast<int>(ch.Path);
    if (path < 0 || path > 3)
    {
      return where + " has an unknown path " + std::to_string(path);
    }
    const bool weights = ch.Path == TrackPath::Weights;
    if (weights && (ch.Joint < 0 || ch.Components < 1))
    {
      return where + " animates the weights of morph node " + std::to_string(ch.Joint) + " with " +
        std::to_string(ch.Components) + " components (a node index >= 0 and at least 1 target)";
    }
    if (!weights && (ch.Joint < 0 || static_cast<std::size_t>(ch.Joint) >= numberOfJoints))
    {
      return where + " targets joint " + std::to_string(ch.Joint) + " but the skeleton has " +
        std::to_string(numberOfJoints) + " joints";
    }
    const int mode = static_cast<int>(ch.Mode);
    if (mode < 0 || mode > 2)
    {
      return where + " has an unknown interpolation " + std::to_string(mode);
    }
    auto inserted = seen.emplace(std::make_pair(ch.Joint, path), c);
    if (!inserted.second)
    {
      return where + " animates the " + PathName(ch.Path) +
        (weights ? " of morph node " : " of joint ") + std::to_string(ch.Joint) +
        " already animated by channel " + std::to_string(inserted.first->second);
    }
    const std::string e = ValidateTrack(ch.View());
    if (!e.empty())
    {
      std::string message = where;
      message += " (";
      message += PathName(ch.Path);
      message +=
        (weights ? " of morph node " : " of joint ") + std::to_string(ch.Joint) + "): " + e;
      return message;
    }
  }
  return std::string();
}

void AnimationClip::TimeRange(double range[2]) const
{
  bool first = true;
  range[0] = range[1] = 0.0;
  for (const AnimationChannel& ch : this->Channels)
  {
    if (ch.Times.empty())
    {
      continue;
    }
    range[0] = first ? ch.Times.front() : std::min(range[0], ch.Times.front());
    range[1] = first ? ch.Times.back() : std::max(range[1], ch.Times.back());
    first = false;
  }
}

std::vector<double> AnimationClip::KeyTimes() const
{
  std::vector<double> times;
  for (const AnimationChannel& ch : this->Channels)
  {
    times.insert(times.end(), ch.Times.begin(), ch.Times.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

std::string ClipSampler::Prepare(const AnimationClip& clip, Span<const Mat4> restLocal)
{
  this->Clip = nullptr;
  this->Animated.clear();
  std::string e = clip.Validate(restLocal.size());
  if (!e.empty())
  {
    return e;
  }
  this->Rest.assign(restLocal.begin(), restLocal.end());
  std::vector<int> slot(restLocal.size(), -1);
  for (std::size_t c = 0; c < clip.Channels.size(); ++c)
  {
    if (clip.Channels[c].Path == TrackPath::Weights)
    {
      continue; // not a joint's property
    }
    const int j = clip.Channels[c].Joint;
    if (slot[j] < 0)
    {
      JointTRS trs;
      trs.Joint = j;
      trs.Channel[0] = trs.Channel[1] = trs.Channel[2] = -1;
      if (!DecomposeTRS(restLocal[j], trs.T, trs.R, trs.S))
      {
        return "clip '" + clip.Name + "' animates joint " + std::to_string(j) +
          " whose rest transform is not a translation-rotation-scale (shear or singular)";
      }
      slot[j] = static_cast<int>(this->Animated.size());
      this->Animated.push_back(trs);
    }
    this->Animated[slot[j]].Channel[static_cast<int>(clip.Channels[c].Path)] = static_cast<int>(c);
  }
  this->Slot = slot;
  this->Still.clear();
  for (std::size_t j = 0; j < restLocal.size(); ++j)
  {
    if (slot[j] < 0)
    {
      this->Still.push_back(static_cast<int>(j));
    }
  }
  this->Clip = &clip;
  return std::string();
}

void ClipSampler::Sample(double time, Span<Mat4> poseLocal) const
{
  if (!this->Clip)
  {
    std::copy(this->Rest.begin(), this->Rest.end(), poseLocal.begin());
    return;
  }
  // Only the joints the clip does not animate get their rest transform (in a crowd, Sample
  // runs once per character per step: the animated ones are all written below).
  for (const int j : this->Still)
  {
    poseLocal[j] = this->Rest[j];
  }
  for (const JointTRS& a : this->Animated)
  {
    Vec3 t = a.T;
    Quat r = a.R;
    Vec3 s = a.S;
    double v[4];
    if (a.Channel[0] >= 0)
    {
      SampleTrack(this->Clip->Channels[a.Channel[0]].View(), time, v);
      t = Vec3(v[0], v[1], v[2]);
    }
    if (a.Channel[1] >= 0)
    {
      SampleTrack(this->Clip->Channels[a.Channel[1]].View(), time, v);
      r = QuatFromXYZW(v);
    }
    if (a.Channel[2] >= 0)
    {
      SampleTrack(this->Clip->Channels[a.Channel[2]].View(), time, v);
      s = Vec3(v[0], v[1], v[2]);
    }
    poseLocal[a.Joint] = ComposeTRS(t, r, s);
  }
}

} // namespace armature
