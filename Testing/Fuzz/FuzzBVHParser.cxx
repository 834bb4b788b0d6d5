// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target of the BVH parser: ParseBVH on arbitrary bytes, and on success the
// document's invariants, sampling and conversion. Any violated invariant aborts.
//
// Standalone build (see Testing/Fuzz/CMakeLists.txt for the CMake target):
//   clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -DGLM_ENABLE_EXPERIMENTAL \
//     -I Filters/Core Filters/Core/ArmatureMath.cxx Filters/Core/BVHParser.cxx \
//     Testing/Fuzz/FuzzBVHParser.cxx -o /tmp/FuzzBVHParser
//   /tmp/FuzzBVHParser -dict=Testing/Fuzz/FuzzBVHParser.dict -max_total_time=60 \
//     /tmp/bvh_corpus Testing/Fuzz/corpus/bvh
#include "BVHParser.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

void Check(bool ok)
{
  if (!ok)
  {
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  armature::BVHDocument doc;
  const std::string error = armature::ParseBVH(reinterpret_cast<const char*>(data), size, doc);
  if (!error.empty())
  {
    Check(error.rfind("line ", 0) == 0);
    Check(doc.Joints.empty() && doc.Motion.empty() && doc.NumberOfFrames == 0);
    return 0;
  }

  // Invariants of a parsed document.
  Check(!doc.Joints.empty());
  Check(doc.NumberOfFrames >= 1);
  Check(doc.NumberOfChannels >= 1);
  Check(std::isfinite(doc.FrameTime) && doc.FrameTime > 0.0);
  Check(doc.Motion.size() ==
    static_cast<std::size_t>(doc.NumberOfFrames) * static_cast<std::size_t>(doc.NumberOfChannels));
  // Motion is bounded by the input: at least 2 bytes a value but the last.
  Check(doc.Motion.size() <= size / 2 + 1);
  int channels = 0;
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    const armature::BVHJoint& joint = doc.Joints[j];
    Check(joint.Parent >= -1 && joint.Parent < static_cast<int>(j));
    Check(joint.Parent >= 0 || !joint.IsEndSite);
    Check(!joint.Name.empty());
    Check(joint.IsEndSite == joint.Channels.empty());
    Check(joint.Channels.size() <= 6);
    Check(joint.FirstChannel >= 0 &&
      joint.FirstChannel + static_cast<int>(joint.Channels.size()) <= doc.NumberOfChannels);
    channels += static_cast<int>(joint.Channels.size());
  }
  Check(channels == doc.NumberOfChannels);
  for (const double v : doc.Motion)
  {
    Check(std::isfinite(v));
  }

  // Sampling at a few times, blended and nearest.
  std::vector<armature::Mat4> local(doc.Joints.size());
  std::vector<armature::Mat4> world(doc.Joints.size());
  const double duration = armature::BVHDuration(doc);
  const double times[] = {
    0.0, 0.37 * doc.FrameTime, 0.5 * duration, duration, -1.0, duration + 1.0, std::nan("")
  };
  for (const double t : times)
  {
    for (const bool nearest : { false, true })
    {
      Check(armature::SampleBVH(doc, t, nearest, local));
      Check(armature::BVHLocalToWorld(doc, local, world));
      for (const armature::Mat4& m : local)
      {
        // Affine with a rotation block: the bottom row is exact.
        Check(m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0);
      }
    }
  }
  (void)armature::BVHLocalTransform(doc, 0, doc.NumberOfFrames);
  (void)armature::BVHLocalTransform(doc, static_cast<int>(doc.Joints.size()), 0);

  armature::BVHDocument converted = doc;
  Check(armature::ConvertBVH(converted, 0.01, armature::BVHUpAxis::Z).empty());
  Check(converted.Joints.size() == doc.Joints.size());
  Check(armature::SampleBVH(converted, 0.5 * duration, false, local));
  return 0;
}
