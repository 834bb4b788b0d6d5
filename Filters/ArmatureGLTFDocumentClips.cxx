// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "ArmatureGLTFAccessor.h"
#include "KeyframeTrack.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <utility>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// The float64 copy of `floats` (an accessor's values) that Armature's writer keeps in buffer
/// view `view`: "" with `out` set, or why it cannot stand for them (a view out of range or of
/// the wrong size, a double that does not round to the accessor's float).
std::string ReadFloat64View(const Loader::Model& m,
  int view,
  const AccessorValues& floats,
  std::vector<double>& out)
{
  out.clear();
  if (view < 0 || static_cast<std::size_t>(view) >= m.BufferViews.size())
  {
    return "bufferView " + std::to_string(view) + " does not exist";
  }
  const Loader::BufferView& bv = m.BufferViews[static_cast<std::size_t>(view)];
  const std::size_t n = floats.Values.size();
  if (bv.ByteLength < 0 || static_cast<std::size_t>(bv.ByteLength) != 8 * n)
  {
    return "bufferView " + std::to_string(view) + " has " + std::to_string(bv.ByteLength) +
      " bytes, not 8 for each of the accessor's " + std::to_string(n) + " values";
  }
  if (bv.Buffer < 0 || static_cast<std::size_t>(bv.Buffer) >= m.Buffers.size() ||
    bv.ByteOffset < 0 ||
    static_cast<std::size_t>(bv.ByteOffset) + 8 * n >
      m.Buffers[static_cast<std::size_t>(bv.Buffer)].size())
  {
    return "bufferView " + std::to_string(view) + " lies outside its buffer";
  }
  const unsigned char* bytes =
    reinterpret_cast<const unsigned char*>(m.Buffers[static_cast<std::size_t>(bv.Buffer)].data()) +
    bv.ByteOffset;
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t bits = 0;
    for (int b = 7; b >= 0; --b)
    {
      bits = (bits << 8) | bytes[8 * i + static_cast<std::size_t>(b)];
    }
    double d = 0;
    std::memcpy(&d, &bits, sizeof(d));
    if (!(static_cast<float>(d) == static_cast<float>(floats.Values[i])))
    {
      std::ostringstream why;
      why.precision(17);
      why << "value " << i << " is " << d << ", which does not round to the accessor's "
          << floats.Values[i];
      out.clear();
      return why.str();
    }
    out[i] = d;
  }
  return std::string();
}

/// Clips, ClipInfos and Animations of a Document: one clip per animation that moves a joint of
/// the skeleton, one channel per animated property of each joint.
class ClipBuilder
{
public:
  ClipBuilder(const Loader::Model& model, Document& doc)
    : Model(model)
    , Doc(doc)
  {
  }

  std::string Build()
  {
    const Loader::Model& m = this->Model;
    for (std::size_t a = 0; a < m.Animations.size(); ++a)
    {
      const Loader::Animation& animation = m.Animations[a];
      const std::string label = "animation " + std::to_string(a) + Quoted(animation.Name);
      AnimationInfo info;
      info.Name = animation.Name.empty() ? "animation" + std::to_string(a) : animation.Name;
      if (animation.Channels.empty())
      {
        return label + " has no channels";
      }
      armature::AnimationClip clip;
      clip.Name = info.Name;
      for (std::size_t c = 0; c < animation.Channels.size(); ++c)
      {
        std::string e = this->BuildChannel(
          a, c, label + " channel " + std::to_string(c), clip, info.MorphChannels);
        if (!e.empty())
        {
          return e;
        }
      }
      this->Doc.Animations.push_back(info);
      if (clip.Channels.empty())
      {
        continue; // nodes outside the skeleton only: nothing to pose
      }
      armature::ClipSampler check;
      const std::string e = check.Prepare(clip, this->Doc.Rest.RestLocal);
      if (!e.empty())
      {
        return label + ": " + e;
      }
      this->Doc.Clips.push_back(std::move(clip));
      this->Doc.ClipInfos.push_back({ static_cast<int>(a), info.MorphChannels });
    }
    return std::string();
  }

private:
  std::string BuildChannel(std::size_t a,
    std::size_t c,
    const std::string& label,
    armature::AnimationClip& clip,
    int& morphChannels)
  {
    const Loader::Model& m = this->Model;
    const Loader::Animation& animation = m.Animations[a];
    const Loader::Animation::Channel& ch = animation.Channels[c];
    if (ch.Sampler < 0 || ch.Sampler >= static_cast<int>(animation.Samplers.size()))
    {
      return label + " uses sampler " + std::to_string(ch.Sampler) + ", which does not exist (" +
        std::to_string(animation.Samplers.size()) + " samplers)";
    }
    const bool weights = ch.TargetPath == Loader::Animation::Channel::PathType::WEIGHTS;
    if (weights)
    {
      ++morphChannels;
    }
    if (ch.TargetNode < 0)
    {
      return std::string(); // glTF: a channel without a target node is ignored
    }
    if (ch.TargetNode >= static_cast<int>(m.Nodes.size()))
    {
      return label + " targets node " + std::to_string(ch.TargetNode) +
        ", which does not exist (the file has " + std::to_string(m.Nodes.size()) + " nodes)";
    }
    std::vector<int> targets = weights
      ? std::vector<int>()
      : this->Doc.Mapping.NodeJoints[static_cast<std::size_t>(ch.TargetNode)];
    armature::AnimationChannel channel;
    const char* pathName = "rotation";
    int components = 4;
    if (weights)
    {
      const std::vector<int>& morphNodes = this->Doc.MorphNodeOfNode;
      const int morphNode = static_cast<std::size_t>(ch.TargetNode) < morphNodes.size()
        ? morphNodes[static_cast<std::size_t>(ch.TargetNode)]
        : -1;
      if (morphNode < 0)
      {
        this->Doc.Warnings.push_back(label + " animates the morph weights of " +
          NodeLabel(this->Model, ch.TargetNode) +
          ", which has no mesh with morph targets: ignored");
        return std::string();
      }
      targets.push_back(morphNode);
      channel.Path = armature::TrackPath::Weights;
      channel.Components = this->Doc.MorphNodeTargets[static_cast<std::size_t>(morphNode)];
      pathName = "weights";
      components = channel.Components;
    }
    if (targets.empty())
    {
      return std::string(); // a node outside the skeleton cannot move the character
    }
    switch (weights ? Loader::Animation::Channel::PathType::WEIGHTS : ch.TargetPath)
    {
      case Loader::Animation::Channel::PathType::WEIGHTS:
        break;
      case Loader::Animation::Channel::PathType::TRANSLATION:
        channel.Path = armature::TrackPath::Translation;
        pathName = "translation";
        components = 3;
        break;
      case Loader::Animation::Channel::PathType::SCALE:
        channel.Path = armature::TrackPath::Scale;
        pathName = "scale";
        components = 3;
        break;
      default:
        channel.Path = armature::TrackPath::Rotation;
        break;
    }
    const Loader::Animation::Sampler& sampler =
      animation.Samplers[static_cast<std::size_t>(ch.Sampler)];
    switch (sampler.Interpolation)
    {
      case Loader::Animation::Sampler::InterpolationMode::STEP:
        channel.Mode = armature::Interpolation::Step;
        break;
      case Loader::Animation::Sampler::InterpolationMode::CUBICSPLINE:
        channel.Mode = armature::Interpolation::CubicSpline;
        break;
      default:
        channel.Mode = armature::Interpolation::Linear;
        break;
    }
    const std::string what =
      label + " (" + pathName + " of " + NodeLabel(this->Model, ch.TargetNode) + ")";
    AccessorValues input;
    AccessorValues output;
    std::string e = ReadAccessor(m, static_cast<int>(sampler.Input), input);
    if (!e.empty())
    {
      return what + " input: " + e;
    }
    e = ReadAccessor(m, static_cast<int>(sampler.Output), output);
    if (!e.empty())
    {
      return what + " output: " + e;
    }
    if (input.Type != Loader::AccessorType::SCALAR || input.IsInteger())
    {
      return what + " input must be FLOAT SCALAR key times";
    }
    const std::size_t perKey = channel.Mode == armature::Interpolation::CubicSpline ? 3 : 1;
    if (weights)
    {
      // One SCALAR per target and key (CUBICSPLINE: in-tangents, values, out-tangents, each
      // one per target).
      if (output.Type != Loader::AccessorType::SCALAR)
      {
        return what + " output must be SCALAR, not " + TypeName(output.Type);
      }
      const std::size_t expected =
        perKey * input.Count * static_cast<std::size_t>(channel.Components);
      if (output.Count != expected)
      {
        return what + " has " + std::to_string(output.Count) + " output values for " +
          std::to_string(input.Count) + " key times and " + std::to_string(channel.Components) +
          " morph targets" +
          (output.Count % channel.Components ? " (not a multiple of the targets)" : "") +
          "; expected " + std::to_string(expected);
      }
    }
    else
    {
      if (output.Components != components || output.Type == Loader::AccessorType::MAT2)
      {
        return what + " output must be VEC" + std::to_string(components) + ", not " +
          TypeName(output.Type);
      }
      if (output.Count != perKey * input.Count)
      {
        return what + " has " + std::to_string(input.Count) + " key times but " +
          std::to_string(output.Count) + " output values (expected " +
          std::to_string(perKey * input.Count) + ")";
      }
    }
    channel.Times = input.Values;
    channel.Values = output.Values;
    // Armature's writer keeps keys that float32 rounds as doubles too (sampler extras); they
    // are used when they agree with the accessors, else (a file another tool edited) the
    // floats are.
    const std::vector<std::vector<std::array<int, 2>>>& f64 = this->Doc.SamplerFloat64;
    const std::size_t s = static_cast<std::size_t>(ch.Sampler);
    if (a < f64.size() && s < f64[a].size() && f64[a][s][0] != -1)
    {
      std::vector<double> times, values;
      std::string why = f64[a][s][0] < 0
        ? "extras.armature does not name two buffer views (inputFloat64, outputFloat64)"
        : ReadFloat64View(m, f64[a][s][0], input, times);
      if (why.empty())
      {
        why = ReadFloat64View(m, f64[a][s][1], output, values);
        why = why.empty() ? why : "outputFloat64: " + why;
      }
      else if (f64[a][s][0] >= 0)
      {
        why = "inputFloat64: " + why;
      }
      if (why.empty())
      {
        channel.Times.swap(times);
        channel.Values.swap(values);
      }
      else
      {
        this->Doc.Warnings.push_back(what + ": its float64 keys (sampler " + std::to_string(s) +
          " extras) do not match its accessors (" + why + "); the float32 keys are used");
      }
    }
    // Rotation keys are kept as stored: SampleTrack slerps them and normalises the result,
    // which is what VTK's reader does too. (Normalising the keys first would differ by up to
    // the keys' deviation from unit length, 2e-4 in SimpleSkin.gltf.)
    e = armature::ValidateTrack(channel.View());
    if (!e.empty())
    {
      return what + ": " + e;
    }
    // glTF key times start at 0 or later (the writer refuses negative ones, so a file read
    // with them could not be written back).
    if (!channel.Times.empty() && channel.Times.front() < 0)
    {
      std::ostringstream first;
      first << channel.Times.front();
      return what + ": key 0 is at t = " + first.str() + "; glTF key times must not be negative";
    }
    for (const int joint : targets)
    {
      channel.Joint = joint;
      clip.Channels.push_back(channel);
    }
    return std::string();
  }

  const Loader::Model& Model;
  Document& Doc;
};

} // namespace

std::string BuildClips(const vtkGLTFDocumentLoader::Model& model, Document& doc)
{
  return ClipBuilder(model, doc).Build();
}

} // namespace gltf
} // namespace armature
