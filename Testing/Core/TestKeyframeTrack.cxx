// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Keyframe sampling against closed forms (glTF sampler semantics).
#include "AnimationClip.h"
#include "KeyframeTrack.h"
#include "TrackMath.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

using namespace armature;

TEST(Track, StepLinearAndClamp)
{
  const std::vector<double> times = { 1, 2, 4 };
  const std::vector<double> values = { 0, 0, 0, 10, 20, 30, 30, 40, 50 };
  TrackView t{ times, values, 3, Interpolation::Linear, false };
  ASSERT_EQ(ValidateTrack(t), "");
  double out[3];
  SampleTrack(t, 1.5, out);
  EXPECT_DOUBLE_EQ(out[0], 5);
  EXPECT_DOUBLE_EQ(out[2], 15);
  SampleTrack(t, 3.0, out); // halfway between keys 1 and 2
  EXPECT_DOUBLE_EQ(out[0], 20);
  EXPECT_DOUBLE_EQ(out[1], 30);
  SampleTrack(t, -5, out); // clamped before
  EXPECT_DOUBLE_EQ(out[0], 0);
  SampleTrack(t, 99, out); // clamped after
  EXPECT_DOUBLE_EQ(out[2], 50);
  SampleTrack(t, 2.0, out); // exactly on a key
  EXPECT_DOUBLE_EQ(out[1], 20);

  t.Mode = Interpolation::Step;
  SampleTrack(t, 3.999, out);
  EXPECT_DOUBLE_EQ(out[0], 10);
  SampleTrack(t, 4.0, out);
  EXPECT_DOUBLE_EQ(out[0], 30);
  SampleTrack(t, 1.0, out);
  EXPECT_DOUBLE_EQ(out[0], 0);
}

TEST(Track, SlerpShortestPath)
{
  // 0 and 170 degrees about z; the second key stored with a negated sign (same rotation).
  const double a = 0.0, b = glm::radians(170.0);
  const std::vector<double> times = { 0, 1 };
  const std::vector<double> values = {
    0, 0, std::sin(a / 2), std::cos(a / 2), 0, 0, -std::sin(b / 2), -std::cos(b / 2)
  };
  TrackView t{ times, values, 4, Interpolation::Linear, true };
  ASSERT_EQ(ValidateTrack(t), "");
  for (double u : { 0.1, 0.25, 0.5, 0.9 })
  {
    double q[4];
    SampleTrack(t, u, q);
    // Angle about z grows linearly to 170 degrees (not the long way round).
    const double angle = 2 * std::atan2(q[2], q[3]);
    const double expected = u * b;
    EXPECT_NEAR(std::remainder(angle - expected, 2 * M_PI), 0.0, 1e-12) << u;
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);
  }
}

// Slerp's polynomials against libm on dense grids: sin on [0, pi/2], acos on [0, 1] (with the
// last ulps below 1, where the angle is tiny), within 2 ulp of libm's value.
TEST(Track, SlerpPolynomialsMatchLibm)
{
  const int n = 200000;
  double worstSin = 0;
  double worstAcos = 0;
  for (int i = 0; i <= n; ++i)
  {
    const double x = 1.5707963267948966 * i / n;
    const double s = std::sin(x);
    double ourSin = -1;
    track::SinQuadrant(x, ourSin);
    if (s > 0)
    {
      worstSin = std::max(worstSin, std::abs(ourSin - s) / (std::nextafter(s, 2.0) - s));
    }
    else
    {
      EXPECT_EQ(ourSin, 0.0);
    }
    for (double d : { static_cast<double>(i) / n, 1.0 - std::ldexp(static_cast<double>(i), -60) })
    {
      const double a = std::acos(d);
      const double ulp = std::nextafter(a, 4.0) - a;
      double ours = -1;
      track::AcosUnit(d, std::sqrt((1.0 - d) * 0.5), ours);
      if (a > 0)
      {
        worstAcos = std::max(worstAcos, std::abs(ours - a) / ulp);
      }
      else
      {
        EXPECT_EQ(ours, 0.0);
      }
    }
  }
  EXPECT_LE(worstSin, 2.5); // 2.00 with glibc 2.36
  EXPECT_LE(worstAcos, 2.0);
  std::printf(
    "slerp polynomials: sin within %.2f ulp, acos within %.2f ulp of libm\n", worstSin, worstAcos);
}

TEST(Track, CubicSplineHermite)
{
  // One component: p(t) with values 1 -> 3, out-tangent 2 at key 0, in-tangent -1 at key 1,
  // key interval 2 (tangents are scaled by it, glTF Appendix C).
  const std::vector<double> times = { 1, 3 };
  const std::vector<double> values = { 9, 1, 2, -1, 3, 9 }; // (in, value, out) per key
  TrackView t{ times, values, 1, Interpolation::CubicSpline, false };
  ASSERT_EQ(ValidateTrack(t), "");
  for (double time : { 1.0, 1.5, 2.0, 2.7, 3.0 })
  {
    const double s = (time - 1) / 2, dt = 2;
    const double expected = (2 * s * s * s - 3 * s * s + 1) * 1 +
      (s * s * s - 2 * s * s + s) * dt * 2 + (-2 * s * s * s + 3 * s * s) * 3 +
      (s * s * s - s * s) * dt * -1;
    double out;
    SampleTrack(t, time, &out);
    EXPECT_NEAR(out, expected, 1e-14) << time;
  }
}

TEST(Track, ValidationErrors)
{
  const std::vector<double> times = { 0, 1 };
  const std::vector<double> bad = { 0, 0 };
  const std::vector<double> values = { 0, 1 };
  EXPECT_NE(ValidateTrack({ times, bad, 3, Interpolation::Linear, false }).find("expected 6"),
    std::string::npos);
  const std::vector<double> backwards = { 1, 0 };
  EXPECT_NE(
    ValidateTrack({ backwards, values, 1, Interpolation::Linear, false }).find("increasing"),
    std::string::npos);
  const std::vector<double> nan = { 0, std::nan("") };
  EXPECT_NE(
    ValidateTrack({ times, nan, 1, Interpolation::Linear, false }).find("NaN"), std::string::npos);
  const std::vector<double> none;
  EXPECT_NE(ValidateTrack({ none, none, 1, Interpolation::Linear, false }).find("no keys"),
    std::string::npos);
  const std::vector<double> one = { 0 };
  const std::vector<double> zeroQuat = { 0, 0, 0, 0 };
  EXPECT_NE(
    ValidateTrack({ one, zeroQuat, 4, Interpolation::Linear, true }).find("zero quaternion"),
    std::string::npos);
}

TEST(Clip, SamplerOverridesRestTRS)
{
  // Joint 1 rests at translation (4,0,0) with scale 2; its rotation is animated, so its
  // translation and scale stay at rest values.
  std::vector<Mat4> rest = { Mat4(1.0),
    glm::scale(glm::translate(Mat4(1.0), Vec3(4, 0, 0)), Vec3(2, 2, 2)) };
  AnimationClip clip;
  clip.Name = "bend";
  AnimationChannel ch;
  ch.Joint = 1;
  ch.Path = TrackPath::Rotation;
  ch.Times = { 0, 2 };
  const double h = glm::radians(90.0) / 2;
  ch.Values = { 0, 0, 0, 1, 0, 0, std::sin(h), std::cos(h) };
  clip.Channels.push_back(ch);
  ClipSampler sampler;
  ASSERT_EQ(sampler.Prepare(clip, rest), "");
  std::vector<Mat4> pose(2);
  sampler.Sample(1.0, pose); // 45 degrees
  const Mat4 expected = glm::scale(
    glm::rotate(glm::translate(Mat4(1.0), Vec3(4, 0, 0)), glm::radians(45.0), Vec3(0, 0, 1)),
    Vec3(2, 2, 2));
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      EXPECT_NEAR(pose[1][c][r], expected[c][r], 1e-14);
      EXPECT_EQ(pose[0][c][r], c == r ? 1.0 : 0.0);
    }
  }
  double range[2];
  clip.TimeRange(range);
  EXPECT_EQ(range[0], 0);
  EXPECT_EQ(range[1], 2);
}

// Sample writes every joint of the pose, also into a buffer that held another pose (a crowd
// reuses one per thread): the joints without channels get their rest transform, the animated
// ones their sample, whatever was there; a sampler prepared again for another clip forgets
// which joints the first one animated.
TEST(Clip, SampleOverwritesAReusedPose)
{
  Mat4 moved(1.0);
  moved[3] = glm::dvec4(1, 2, 3, 1);
  const std::vector<Mat4> rest = { Mat4(1.0), moved, glm::scale(Mat4(1.0), Vec3(2, 2, 2)) };
  AnimationChannel ch;
  ch.Joint = 1;
  ch.Path = TrackPath::Translation;
  ch.Times = { 0, 1 };
  ch.Values = { 0, 0, 0, 10, 0, 0 };
  AnimationClip first;
  first.Name = "first";
  first.Channels.push_back(ch);
  ClipSampler sampler;
  ASSERT_EQ(sampler.Prepare(first, rest), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Mat4> pose(3, Mat4(nan));
  sampler.Sample(0.25, pose);
  EXPECT_EQ(pose[0], rest[0]);
  EXPECT_EQ(pose[2], rest[2]);
  Mat4 expected(1.0); // the rest has no rotation or scale: the translation alone is replaced
  expected[3] = glm::dvec4(2.5, 0, 0, 1);
  auto near = [](const Mat4& a, const Mat4& b)
  {
    double d = 0;
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        d = std::max(d, std::abs(a[c][r] - b[c][r]));
        if (std::isnan(a[c][r]))
        {
          return false;
        }
      }
    }
    return d < 1e-14;
  };
  EXPECT_TRUE(near(pose[1], expected));

  AnimationClip second;
  second.Name = "second";
  ch.Joint = 2;
  second.Channels.push_back(ch);
  ASSERT_EQ(sampler.Prepare(second, rest), "");
  sampler.Sample(1.0, pose); // the buffer still holds the first clip's joint 1
  EXPECT_EQ(pose[0], rest[0]);
  EXPECT_EQ(pose[1], rest[1]);
  EXPECT_TRUE(near(pose[2], glm::scale(glm::translate(Mat4(1.0), Vec3(10, 0, 0)), Vec3(2, 2, 2))));

  // A failed Prepare leaves a sampler that poses the rest.
  Mat4 shear(1.0);
  shear[1][0] = 0.4;
  const std::vector<Mat4> sheared = { Mat4(1.0), Mat4(1.0), shear };
  EXPECT_NE(sampler.Prepare(second, sheared), "");
  std::fill(pose.begin(), pose.end(), Mat4(nan));
  sampler.Sample(0.5, pose);
  for (std::size_t j = 0; j < 3; ++j)
  {
    EXPECT_EQ(pose[j], sheared[j]) << "joint " << j;
  }
}

TEST(Clip, ValidationErrors)
{
  AnimationClip clip;
  clip.Name = "c";
  EXPECT_NE(clip.Validate(3).find("no channels"), std::string::npos);
  AnimationChannel ch;
  ch.Joint = 5;
  ch.Path = TrackPath::Translation;
  ch.Times = { 0 };
  ch.Values = { 1, 2, 3 };
  clip.Channels.push_back(ch);
  EXPECT_NE(clip.Validate(3).find("targets joint 5"), std::string::npos);
  clip.Channels[0].Joint = 1;
  EXPECT_EQ(clip.Validate(3), "");
  clip.Channels.push_back(clip.Channels[0]);
  EXPECT_NE(clip.Validate(3).find("already animated"), std::string::npos);
  clip.Channels.pop_back();
  clip.Channels[0].Values[1] = std::nan("");
  EXPECT_NE(clip.Validate(3).find("NaN"), std::string::npos);

  // A sheared rest transform cannot take a T/R/S channel.
  clip.Channels[0].Values[1] = 0;
  Mat4 shear(1.0);
  shear[1][0] = 0.4;
  std::vector<Mat4> rest = { Mat4(1.0), shear, Mat4(1.0) };
  ClipSampler sampler;
  EXPECT_NE(sampler.Prepare(clip, rest).find("shear"), std::string::npos);
}

TEST(Clip, KeyTimesUnion)
{
  AnimationClip clip;
  AnimationChannel a, b;
  a.Joint = 0;
  a.Path = TrackPath::Translation;
  a.Times = { 0, 1, 2 };
  a.Values.assign(9, 0.0);
  b.Joint = 0;
  b.Path = TrackPath::Scale;
  b.Times = { 0.5, 1, 3 };
  b.Values.assign(9, 1.0);
  clip.Channels = { a, b };
  const std::vector<double> expected = { 0, 0.5, 1, 2, 3 };
  EXPECT_EQ(clip.KeyTimes(), expected);
}
