// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Root motion: ExtractRootMotion leaves a clip whose root holds its ground position (and its
// heading) and a path that carries them; ApplyRootMotion puts them back exactly.
#include "RootMotion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace armature;

namespace
{

// A clip of joint 0 walking along a wavy ground path while bobbing and turning (LINEAR keys,
// translation and rotation at the same times), and joint 1 waving its own rotation.
AnimationClip Walk(std::mt19937& rng, int keys, bool sameTimes)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  AnimationClip clip;
  clip.Name = "walk";
  AnimationChannel t, r, w;
  t.Joint = r.Joint = 0;
  t.Path = TrackPath::Translation;
  r.Path = TrackPath::Rotation;
  w.Joint = 1;
  w.Path = TrackPath::Rotation;
  double time = 0.0;
  for (int k = 0; k < keys; ++k)
  {
    time += 0.1 + 0.5 * (u(rng) + 1.0);
    t.Times.push_back(time);
    r.Times.push_back(sameTimes ? time : time + 0.05);
    w.Times.push_back(time);
    t.Values.insert(t.Values.end(), { 0.8 * k + u(rng), 1.0 + 0.1 * u(rng), 2.0 * u(rng) });
    // A heading turning by up to ~100 degrees per key (unwrapping is needed), with a swing.
    const double yaw = 0.4 * k * k + 1.5 * u(rng);
    const Quat q = glm::angleAxis(yaw, Vec3(0, 1, 0)) *
      glm::angleAxis(0.3 * u(rng), glm::normalize(Vec3(1, 0, 0.3 * u(rng))));
    r.Values.insert(r.Values.end(), { q.x, q.y, q.z, q.w });
    const Quat qw = glm::angleAxis(u(rng), Vec3(0, 0, 1));
    w.Values.insert(w.Values.end(), { qw.x, qw.y, qw.z, qw.w });
  }
  clip.Channels = { t, r, w };
  return clip;
}

void SampleChannel(const AnimationClip& clip, int joint, TrackPath path, double t, double* out)
{
  for (const AnimationChannel& c : clip.Channels)
  {
    if (c.Joint == joint && c.Path == path)
    {
      SampleTrack(c.View(), t, out);
      return;
    }
  }
  FAIL() << "no channel";
}

double QuatDistance(const double* a, const double* b)
{
  double same = 0.0, opposite = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    same = std::max(same, std::abs(a[k] - b[k]));
    opposite = std::max(opposite, std::abs(a[k] + b[k]));
  }
  return std::min(same, opposite);
}

} // namespace

TEST(RootMotion, ExtractThenApplyIsExact)
{
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round)
  {
    const AnimationClip clip = Walk(rng, 3 + round % 10, true);
    ASSERT_EQ(clip.Validate(2), "");
    RootMotionOptions options;
    options.ExtractYaw = true;
    AnimationClip inPlace, back;
    RootPath path;
    ASSERT_EQ(ExtractRootMotion(clip, Mat4(1.0), options, inPlace, path), "");
    ASSERT_EQ(path.Times.size(), clip.Channels[0].Times.size());
    ASSERT_EQ(path.Yaw.size(), path.Times.size());
    for (std::size_t p = 0; p < path.Times.size(); ++p)
    {
      // The path is the root's ground position at each key.
      double v[3];
      SampleChannel(clip, 0, TrackPath::Translation, path.Times[p], v);
      EXPECT_EQ(path.Positions[p].x, v[0]);
      EXPECT_EQ(path.Positions[p].y, 0.0);
      EXPECT_EQ(path.Positions[p].z, v[2]);
      // Unwrapped: consecutive yaws never jump by more than pi.
      if (p > 0)
      {
        EXPECT_LE(std::abs(path.Yaw[p] - path.Yaw[p - 1]), M_PI + 1e-12);
      }
    }
    ASSERT_EQ(inPlace.Validate(2), "");
    const double t0 = path.Times.front(), t1 = path.Times.back();
    for (int s = 0; s <= 40; ++s)
    {
      const double t = t0 + (t1 - t0) * s / 40.0;
      double a[4], b[4];
      // In place: the ground position and heading of the first key; the height still moves.
      SampleChannel(inPlace, 0, TrackPath::Translation, t, a);
      SampleChannel(clip, 0, TrackPath::Translation, t, b);
      EXPECT_NEAR(a[0], path.Positions.front().x, 1e-12);
      EXPECT_NEAR(a[2], path.Positions.front().z, 1e-12);
      EXPECT_NEAR(a[1], b[1], 1e-12);
      SampleChannel(inPlace, 0, TrackPath::Rotation, t, a);
      if (s % 10 == 0)
      {
        std::vector<double> keys = inPlace.Channels[1].Values;
        for (std::size_t k = 0; k < keys.size(); k += 4)
        {
          const double yaw = 2 * std::atan2(keys[k + 1], keys[k + 3]);
          EXPECT_NEAR(std::remainder(yaw - path.Yaw.front(), 2 * M_PI), 0.0, 1e-12);
        }
      }
    }
    ASSERT_EQ(ApplyRootMotion(inPlace, Mat4(1.0), options, path, back), "");
    ASSERT_EQ(back.Validate(2), "");
    for (int s = -2; s <= 42; ++s)
    {
      const double t = t0 + (t1 - t0) * s / 40.0;
      for (int joint = 0; joint < 2; ++joint)
      {
        double a[4], b[4];
        SampleChannel(back, joint, TrackPath::Rotation, t, a);
        SampleChannel(clip, joint, TrackPath::Rotation, t, b);
        EXPECT_LE(QuatDistance(a, b), 1e-12) << "t = " << t << " joint " << joint;
      }
      double a[3], b[3];
      SampleChannel(back, 0, TrackPath::Translation, t, a);
      SampleChannel(clip, 0, TrackPath::Translation, t, b);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(a[k], b[k], 1e-12) << "t = " << t;
      }
    }
  }
}

TEST(RootMotion, TranslationOnlyAndOtherChannelTimes)
{
  // Without yaw the rotation channel is untouched; translation comes back exactly at every
  // time even when the rotation keys sit at other times.
  std::mt19937 rng(11);
  const AnimationClip clip = Walk(rng, 9, false);
  RootMotionOptions options;
  AnimationClip inPlace, back;
  RootPath path;
  ASSERT_EQ(ExtractRootMotion(clip, Mat4(1.0), options, inPlace, path), "");
  EXPECT_TRUE(path.Yaw.empty());
  EXPECT_EQ(inPlace.Channels[1].Values, clip.Channels[1].Values);
  ASSERT_EQ(ApplyRootMotion(inPlace, Mat4(1.0), options, path, back), "");
  for (int s = 0; s <= 50; ++s)
  {
    const double t = clip.Channels[0].Times.front() + 0.13 * s;
    double a[3], b[3];
    SampleChannel(back, 0, TrackPath::Translation, t, a);
    SampleChannel(clip, 0, TrackPath::Translation, t, b);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(a[k], b[k], 1e-12);
    }
  }
  // Z up: the z component stays, x and y travel.
  options.UpAxis = 2;
  ASSERT_EQ(ExtractRootMotion(clip, Mat4(1.0), options, inPlace, path), "");
  EXPECT_EQ(path.Positions[3].z, 0.0);
  EXPECT_EQ(inPlace.Channels[0].Values[3 * 4 + 2], clip.Channels[0].Values[3 * 4 + 2]);
  EXPECT_EQ(inPlace.Channels[0].Values[3 * 4 + 1], clip.Channels[0].Values[1]);
}

TEST(RootMotion, CubicAndStepChannels)
{
  AnimationClip clip;
  AnimationChannel c;
  c.Joint = 0;
  c.Path = TrackPath::Translation;
  c.Mode = Interpolation::CubicSpline;
  c.Times = { 0.0, 1.0 };
  c.Values = { 1, 1, 1, 0, 2, 0, 1, 1, 1, /**/ 1, 1, 1, 5, 3, 7, 1, 1, 1 };
  clip.Channels = { c };
  AnimationClip inPlace;
  RootPath path;
  ASSERT_EQ(ExtractRootMotion(clip, Mat4(1.0), RootMotionOptions(), inPlace, path), "");
  const std::vector<double> held = { 0, 1, 0, 0, 2, 0, 0, 1, 0, /**/ 0, 1, 0, 0, 3, 0, 0, 1, 0 };
  EXPECT_EQ(inPlace.Channels[0].Values, held);
  ASSERT_EQ(path.Positions.size(), 2u);
  EXPECT_EQ(path.Positions[1], Vec3(5, 0, 7));

  // No channel on the root: one path point at its rest position, the clip unchanged.
  clip.Channels[0].Joint = 1;
  Mat4 rest(1.0);
  rest[3] = glm::dvec4(4, 5, 6, 1);
  ASSERT_EQ(ExtractRootMotion(clip, rest, RootMotionOptions(), inPlace, path), "");
  ASSERT_EQ(path.Positions.size(), 1u);
  EXPECT_EQ(path.Positions[0], Vec3(4, 0, 6));
  EXPECT_EQ(inPlace.Channels[0].Values, clip.Channels[0].Values);
}

TEST(RootMotion, Errors)
{
  AnimationClip clip, out;
  RootPath path;
  RootMotionOptions options;
  options.UpAxis = 3;
  EXPECT_NE(
    ExtractRootMotion(clip, Mat4(1.0), options, out, path).find("up axis"), std::string::npos);
  options.UpAxis = 1;
  options.Joint = -1;
  EXPECT_NE(
    ExtractRootMotion(clip, Mat4(1.0), options, out, path).find("negative"), std::string::npos);
  options.Joint = 0;
  Mat4 shear(1.0);
  shear[1][0] = 0.5;
  EXPECT_NE(ExtractRootMotion(clip, shear, options, out, path).find("shear"), std::string::npos);
  EXPECT_NE(ApplyRootMotion(clip, Mat4(1.0), options, path, out).find("at least one point"),
    std::string::npos);
  path.Times = { 0.0, 0.0 };
  path.Positions = { Vec3(0.0), Vec3(1.0) };
  EXPECT_NE(ApplyRootMotion(clip, Mat4(1.0), options, path, out).find("times must increase"),
    std::string::npos);
  path.Times = { 0.0, 1.0 };
  path.Positions[1].x = std::nan("");
  EXPECT_NE(ApplyRootMotion(clip, Mat4(1.0), options, path, out).find("point 1 has a NaN"),
    std::string::npos);
  path.Positions[1].x = 0.0;
  path.Yaw = { 0.0 };
  EXPECT_NE(
    ApplyRootMotion(clip, Mat4(1.0), options, path, out).find("1 yaw values"), std::string::npos);
}
