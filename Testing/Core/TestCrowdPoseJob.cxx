// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// CrowdPoseJob: one skeleton's clip at one time per character, against the closed form of a
// two-joint chain turned about z and, bit for bit on every kernel, against each character posed
// alone on random forests and clips; and its validation.
#include "CrowdPoseJob.h"

#include "LocalToWorldJob.h"
#include "SkinningPaletteJob.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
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
  std::vector<double> scratch(job.ScratchSize());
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
  ClipSampler unprepared;
  CrowdPoseJob noClip = job;
  noClip.Sampler = &unprepared;
  EXPECT_NE(noClip.Validate().find("Sampler is prepared for 0 joints, not the skeleton's 2"),
    std::string::npos)
    << noClip.Validate();
  EXPECT_FALSE(noClip.Run());
}

namespace
{

// A random forest of #J joints stored in a shuffled order (parents not always first), its
// animated joints' rests T R S, the others' rests any affine (shear too), and a clip of
// random channels: every path, every interpolation, 1 to 6 keys, rotations that cross
// hemispheres, repeat a key (the linear limit of slerp) or are not quite unit.
struct RandomRig
{
  Skeleton Rig;
  AnimationClip Clip;
};

RandomRig MakeRandomRig(std::mt19937& rng, int joints)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::vector<int> slot(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j)
  {
    slot[static_cast<std::size_t>(j)] = j;
  }
  std::shuffle(slot.begin(), slot.end(), rng);
  RandomRig r;
  r.Rig.Names.resize(static_cast<std::size_t>(joints));
  r.Rig.Parents.resize(static_cast<std::size_t>(joints));
  r.Rig.RestLocal.resize(static_cast<std::size_t>(joints));
  auto quat = [&](double scale)
  {
    Quat q(unit(rng), unit(rng), unit(rng), unit(rng));
    return glm::normalize(q) * scale;
  };
  for (int k = 0; k < joints; ++k)
  {
    // Joint slot[k]'s parent is an earlier k (or none): a forest whatever the shuffle.
    const std::size_t j = static_cast<std::size_t>(slot[static_cast<std::size_t>(k)]);
    const int parentK = k == 0 || coin(rng) < 0.1
      ? -1
      : static_cast<int>(std::uniform_int_distribution<int>(0, k - 1)(rng));
    r.Rig.Names[j] = "j" + std::to_string(j);
    r.Rig.Parents[j] = parentK < 0 ? -1 : slot[static_cast<std::size_t>(parentK)];
    const bool animated = coin(rng) < 0.8;
    const Vec3 t(unit(rng), unit(rng), unit(rng));
    const Vec3 sc(0.5 + coin(rng), 0.5 + coin(rng), 0.5 + coin(rng));
    r.Rig.RestLocal[j] = ComposeTRS(t, quat(1.0), sc);
    if (!animated)
    {
      r.Rig.RestLocal[j][1][0] += 0.3 * unit(rng); // shear: no T R S, so no channel
      continue;
    }
    for (TrackPath path : { TrackPath::Translation, TrackPath::Rotation, TrackPath::Scale })
    {
      if (coin(rng) < (path == TrackPath::Rotation ? 0.2 : 0.5))
      {
        continue;
      }
      AnimationChannel ch;
      ch.Joint = static_cast<int>(j);
      ch.Path = path;
      ch.Mode = static_cast<Interpolation>(std::uniform_int_distribution<int>(0, 2)(rng));
      const int keys = std::uniform_int_distribution<int>(1, 6)(rng);
      double time = 2.0 * coin(rng) - 0.5;
      const int c = AnimationChannel::ComponentsOf(path);
      std::vector<double> previous;
      for (int k2 = 0; k2 < keys; ++k2)
      {
        ch.Times.push_back(time);
        time += 0.05 + 0.5 * coin(rng);
        for (int part = 0; part < (ch.Mode == Interpolation::CubicSpline ? 3 : 1); ++part)
        {
          const bool value = ch.Mode != Interpolation::CubicSpline || part == 1;
          std::vector<double> v(static_cast<std::size_t>(c));
          if (path == TrackPath::Rotation && value)
          {
            const double roll = coin(rng);
            Quat q = roll < 0.15 && !previous.empty()
              ? QuatFromXYZW(previous.data()) // a repeated key
              : quat(roll < 0.3 ? 1.0 + 1e-7 * unit(rng) : 1.0);
            if (roll > 0.7)
            {
              q = -q; // the other hemisphere
            }
            QuatToXYZW(q, v.data());
            previous = v;
          }
          else
          {
            for (double& x : v)
            {
              x = path == TrackPath::Scale && value ? 0.5 + coin(rng) : unit(rng);
            }
          }
          ch.Values.insert(ch.Values.end(), v.begin(), v.end());
        }
      }
      r.Clip.Channels.push_back(ch);
    }
  }
  return r;
}

} // namespace

// Every kernel of the lanes against each character posed alone by ClipSampler::Sample,
// LocalToWorldJob and SkinningPaletteJob: the same bits, on random forests and clips, at random
// times, key times and beyond the clip, for crowds that fill no whole number of lanes.
TEST(CrowdPose, EveryKernelMatchesEachCharacterPosedAloneBitForBit)
{
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const int joints = std::uniform_int_distribution<int>(1, 40)(rng);
    RandomRig r = MakeRandomRig(rng, joints);
    ASSERT_EQ(r.Rig.Finalize(), "");
    if (r.Clip.Channels.empty())
    {
      continue;
    }
    ClipSampler sampler;
    ASSERT_EQ(sampler.Prepare(r.Clip, r.Rig.RestLocal), "");
    std::vector<double> times(
      static_cast<std::size_t>(std::uniform_int_distribution<int>(1, 29)(rng)));
    const std::vector<double> keys = r.Clip.KeyTimes();
    for (double& t : times)
    {
      const double roll = coin(rng);
      t = roll < 0.3 ? keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)]
                     : 3.5 * coin(rng) - 1.0;
    }
    const std::size_t n = static_cast<std::size_t>(joints);
    std::vector<Affine34<double>> expected(times.size() * n);
    std::vector<Mat4> expectedSkinning(times.size() * n);
    std::vector<Mat4> local(n), world(n);
    for (std::size_t b = 0; b < times.size(); ++b)
    {
      sampler.Sample(times[b], local);
      ASSERT_TRUE((LocalToWorldJob{ r.Rig.Parents, r.Rig.Order, local, world }.Run()));
      ASSERT_TRUE((SkinningPaletteJob{ world,
        r.Rig.InverseBind,
        Span<Mat4>(expectedSkinning.data() + b * n, n),
        Span<Affine34<double>>(expected.data() + b * n, n) }
                     .Run()));
    }
    for (SkinningKernel kernel : { SkinningKernel::Reference,
           SkinningKernel::AVX2,
           SkinningKernel::AVX512,
           SkinningKernel::Auto })
    {
      std::vector<Affine34<double>> palettes(times.size() * n);
      std::vector<Mat4> skinning(times.size() * n);
      CrowdPoseJob job{ &r.Rig, &sampler, times, skinning, palettes, kernel };
      ASSERT_TRUE(job.Run()) << job.Validate();
      for (std::size_t i = 0; i < palettes.size(); ++i)
      {
        for (int k = 0; k < 12; ++k)
        {
          ASSERT_EQ(palettes[i].m[k], expected[i].m[k])
            << SkinningKernelName(kernel) << " trial " << trial << " character " << i / n
            << " (time " << times[i / n] << ") joint " << i % n << " entry " << k;
        }
        for (int k = 0; k < 16; ++k)
        {
          ASSERT_EQ((&skinning[i][0][0])[k], (&expectedSkinning[i][0][0])[k])
            << SkinningKernelName(kernel) << " trial " << trial << " skinning " << i;
        }
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}
