// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// CrowdPoseJob: one skeleton's clip at one time per character, against the closed form of a
// two-joint chain turned about z, and its validation.
#include "CrowdPoseJob.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace armature;

namespace
{

// Joint 0 at the origin, joint 1 one unit along x; joint 0 turns 0 -> 90 degrees about z over
// t in [0, 1] (LINEAR: slerp, so the angle is 90 t).
Skeleton Chain()
{
  Skeleton s;
  s.Names = { "root", "tip" };
  s.Parents = { -1, 0 };
  s.RestLocal = { Mat4(1.0), glm::translate(Mat4(1.0), Vec3(1, 0, 0)) };
  return s;
}

AnimationClip Turn()
{
  AnimationClip clip;
  AnimationChannel ch;
  ch.Joint = 0;
  ch.Path = TrackPath::Rotation;
  ch.Times = { 0, 1 };
  const double h = std::acos(-1.0) / 4; // half of 90 degrees
  ch.Values = { 0, 0, 0, 1, 0, 0, std::sin(h), std::cos(h) };
  clip.Channels.push_back(ch);
  return clip;
}

} // namespace

TEST(CrowdPose, EachCharacterAtItsTimeClosedForm)
{
  Skeleton s = Chain();
  ASSERT_EQ(s.Finalize(), "");
  const AnimationClip clip = Turn();
  ClipSampler sampler;
  ASSERT_EQ(sampler.Prepare(clip, s.RestLocal), "");
  const std::vector<double> times = { 0.0, 0.25, 0.5, 1.0, 2.0, -1.0 };
  std::vector<Affine34<double>> palettes(times.size() * 2);
  std::vector<Mat4> skinning(times.size() * 2);
  CrowdPoseJob job;
  job.Skeleton = &s;
  job.Sampler = &sampler;
  job.Times = times;
  job.Palettes = palettes;
  job.Skinning = skinning;
  ASSERT_EQ(job.Validate(), "");
  ASSERT_TRUE(job.Run());
  for (std::size_t b = 0; b < times.size(); ++b)
  {
    // Both joints' skinning matrices are Rz(90 t) (the tip's bind offset cancels), the time
    // clamped to the clip.
    const double t = std::min(1.0, std::max(0.0, times[b]));
    const double a = std::acos(-1.0) / 2 * t;
    const double expected[12] = {
      std::cos(a), -std::sin(a), 0, 0, std::sin(a), std::cos(a), 0, 0, 0, 0, 1, 0
    };
    for (std::size_t j = 0; j < 2; ++j)
    {
      for (int k = 0; k < 12; ++k)
      {
        EXPECT_NEAR(palettes[b * 2 + j].m[k], expected[k], 1e-14)
          << "character " << b << " joint " << j << " element " << k;
      }
      EXPECT_NEAR(skinning[b * 2 + j][3][0], 0.0, 1e-14); // no translation (column-major)
    }
  }
}

TEST(CrowdPose, RangesAreIndependent)
{
  Skeleton s = Chain();
  ASSERT_EQ(s.Finalize(), "");
  const AnimationClip clip = Turn();
  ClipSampler sampler;
  ASSERT_EQ(sampler.Prepare(clip, s.RestLocal), "");
  std::vector<double> times(37);
  for (std::size_t b = 0; b < times.size(); ++b)
  {
    times[b] = 0.027 * static_cast<double>(b);
  }
  std::vector<Affine34<double>> whole(times.size() * 2), pieces(times.size() * 2);
  CrowdPoseJob job{ &s, &sampler, times, {}, whole };
  ASSERT_TRUE(job.Run());
  job.Palettes = pieces;
  std::vector<Mat4> scratch(job.ScratchSize());
  for (std::size_t b = 0; b < times.size(); b += 5)
  {
    job.Run(b, b + 5, scratch); // the last range runs past #B: clamped
  }
  for (std::size_t i = 0; i < whole.size(); ++i)
  {
    for (int k = 0; k < 12; ++k)
    {
      EXPECT_EQ(whole[i].m[k], pieces[i].m[k]);
    }
  }
}

TEST(CrowdPose, ValidationNamesTheMember)
{
  Skeleton s = Chain();
  ASSERT_EQ(s.Finalize(), "");
  const AnimationClip clip = Turn();
  ClipSampler sampler;
  ASSERT_EQ(sampler.Prepare(clip, s.RestLocal), "");
  std::vector<double> times = { 0.1, 0.2 };
  std::vector<Affine34<double>> palettes(4);
  CrowdPoseJob job{ &s, &sampler, times, {}, palettes };
  EXPECT_EQ(job.Validate(), "");
  CrowdPoseJob noSkeleton = job;
  noSkeleton.Skeleton = nullptr;
  EXPECT_NE(noSkeleton.Validate().find("Skeleton is null"), std::string::npos);
  Skeleton raw = Chain(); // not finalized
  CrowdPoseJob unfinished = job;
  unfinished.Skeleton = &raw;
  EXPECT_NE(unfinished.Validate().find("not finalized"), std::string::npos);
  CrowdPoseJob noSampler = job;
  noSampler.Sampler = nullptr;
  EXPECT_NE(noSampler.Validate().find("Sampler is null"), std::string::npos);
  std::vector<double> nan = { 0.1, std::numeric_limits<double>::quiet_NaN() };
  CrowdPoseJob badTime = job;
  badTime.Times = nan;
  EXPECT_NE(badTime.Validate().find("Times[1] is not finite"), std::string::npos);
  EXPECT_FALSE(badTime.Run());
  std::vector<Affine34<double>> shortPalettes(3);
  CrowdPoseJob shortOut = job;
  shortOut.Palettes = shortPalettes;
  EXPECT_NE(shortOut.Validate().find("Palettes"), std::string::npos);
  EXPECT_NE(shortOut.Validate().find("2 x 2"), std::string::npos);
  std::vector<Mat4> shortSkinning(1);
  CrowdPoseJob shortSkin = job;
  shortSkin.Skinning = shortSkinning;
  EXPECT_NE(shortSkin.Validate().find("Skinning"), std::string::npos);
}
