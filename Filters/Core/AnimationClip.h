// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// An animation clip: translation / rotation / scale channels of joints, sampled into a pose.
#ifndef AnimationClip_h
#define AnimationClip_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "KeyframeTrack.h"

#include <string>
#include <vector>

namespace armature
{

enum class TrackPath : int
{
  Translation = 0, ///< 3 values
  Rotation = 1,    ///< 4 values, quaternion (x, y, z, w)
  Scale = 2,       ///< 3 values
  Weights = 3      ///< morph target weights: Components values (one per target)
};

/// One animated property of one joint, or (Path Weights) the morph target weights of one
/// morph node: then Joint is the morph node's index (the skeleton's MorphNodes, see
/// docs/DataContract.md), not a joint, and Components its number of targets.
struct AnimationChannel
{
  int Joint = 0;
  TrackPath Path = TrackPath::Rotation;
  Interpolation Mode = Interpolation::Linear;
  int Components = 0;         ///< Weights only: values per key (the targets)
  std::vector<double> Times;  ///< #K
  std::vector<double> Values; ///< #K by C, or #K by 3 by C for CubicSpline

  TrackView View() const;
  /// C: 3 (translation, scale), 4 (rotation) or Components (weights).
  int ValueComponents() const
  {
    return this->Path == TrackPath::Weights ? this->Components : ComponentsOf(this->Path);
  }
  static int ComponentsOf(TrackPath path) { return path == TrackPath::Rotation ? 4 : 3; }
};

/// A named set of channels. A joint's properties without a channel keep their rest values,
/// as glTF node animation does.
struct AnimationClip
{
  std::string Name;
  std::vector<AnimationChannel> Channels;

  /// "" or what is wrong, naming the channel (no channels, joint out of range, bad track,
  /// two channels for the same joint property or morph node). Weights channels are checked
  /// for a non-negative morph node and at least one component, not against the joints.
  std::string Validate(std::size_t numberOfJoints) const;
  /// Earliest and latest key time over all channels (0, 0 when there are none).
  void TimeRange(double range[2]) const;
  /// Sorted union of every channel's key times.
  std::vector<double> KeyTimes() const;
};

/// Samples a clip into local poses (its Weights channels are sampled with SampleTrack on
/// their View()). Prepare once per clip and skeleton (it decomposes the
/// rest transforms of animated joints), then Sample at any time without allocating.
class ClipSampler
{
public:
  /// restLocal: #J. Returns "" or why the clip cannot drive this skeleton (validation, or an
  /// animated joint whose rest transform has shear and so has no T/R/S to override).
  std::string Prepare(const AnimationClip& clip, Span<const Mat4> restLocal);
  /// poseLocal: #J. Joints without channels get their rest transform. Time is clamped to
  /// the clip's range.
  void Sample(double time, Span<Mat4> poseLocal) const;

  /// An animated joint: its rest transform as T, R, S and its clip's channels.
  struct JointTRS
  {
    int Joint;
    Vec3 T;
    Quat R;
    Vec3 S;
    int Channel[3]; ///< per path (TrackPath), -1 when not animated (the rest value holds)
  };
  /// For sampling many times at once (CrowdPoseJob), after a successful Prepare: the clip,
  /// the number of joints, joint j's entry (null when the clip does not animate j: its pose
  /// is its rest transform) and its rest transform.
  const AnimationClip* GetClip() const { return this->Clip; }
  std::size_t NumberOfJoints() const { return this->Clip ? this->Rest.size() : 0; }
  const JointTRS* Animation(std::size_t joint) const
  {
    const int slot = this->Slot[joint];
    return slot < 0 ? nullptr : &this->Animated[static_cast<std::size_t>(slot)];
  }
  const Mat4& RestLocal(std::size_t joint) const { return this->Rest[joint]; }

private:
  const AnimationClip* Clip = nullptr;
  std::vector<Mat4> Rest;
  std::vector<JointTRS> Animated;
  std::vector<int> Slot;  // #J: index in Animated, -1 for a joint without a T/R/S channel
  std::vector<int> Still; // joints without a T/R/S channel: Sample copies their rest transform
};

} // namespace armature

#endif
