// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// PosePaletteJob: a row-major pose straight to the palette gives Skeleton::UpdatePose's bits,
// fails exactly where UpdatePose reports an error, and validates its spans.
#include "PosePaletteJob.h"
#include "Skeleton.h"

#include "../Common/ArmatureTestReference.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace armature;

namespace
{

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

// A finalized skeleton of a random forest (joints in shuffled order), and a pose for it as the
// data contract stores it: 16 row-major doubles a joint.
struct Posed
{
  Skeleton S;
  std::vector<double> Pose;
};

Posed RandomPosed(std::mt19937& rng, int joints, int roots)
{
  const armature_test::Forest f = armature_test::RandomForest(rng, joints, roots);
  Posed p;
  p.S.Names = f.Names;
  p.S.Parents = f.Parents;
  for (std::size_t j = 0; j < f.Parents.size(); ++j)
  {
    p.S.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
    p.Pose.insert(p.Pose.end(), f.PoseLocal[j].begin(), f.PoseLocal[j].end());
  }
  EXPECT_EQ(p.S.Finalize(), "");
  return p;
}

// UpdatePose on `pose`: "" or its error; the palette into `palette`.
std::string Reference(Skeleton s,
  const std::vector<double>& pose,
  std::vector<Affine34<double>>& palette)
{
  for (std::size_t j = 0; j < s.size(); ++j)
  {
    s.PoseLocal[j] = FromRowMajor(pose.data() + 16 * j);
  }
  const std::string e = s.UpdatePose();
  palette = s.Palette;
  return e;
}

bool Job(const Skeleton& s, const std::vector<double>& pose, std::vector<Affine34<double>>& palette)
{
  std::vector<Mat4> world(s.size());
  palette.assign(s.size(), Affine34<double>{});
  const PosePaletteJob job{ &s, pose, world, palette };
  return job.Run();
}

} // namespace

TEST(PosePalette, SameBitsAsUpdatePose)
{
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> tiny(-9e-10, 9e-10);
  for (int trial = 0; trial < 40; ++trial)
  {
    Posed p = RandomPosed(rng, 1 + trial * 3, 1 + trial % 5);
    if (trial % 2)
    {
      // Bottom rows off by less than UpdatePose's tolerance: accepted, and a root's world keeps
      // its local's bottom row, as UpdatePose's does.
      for (std::size_t j = 0; j < p.S.size(); ++j)
      {
        for (int k = 12; k < 16; ++k)
        {
          p.Pose[16 * j + k] += tiny(rng);
        }
      }
    }
    std::vector<Affine34<double>> expected, got;
    ASSERT_EQ(Reference(p.S, p.Pose, expected), "");
    ASSERT_TRUE(Job(p.S, p.Pose, got)) << "trial " << trial;
    for (std::size_t j = 0; j < expected.size(); ++j)
    {
      for (int k = 0; k < 12; ++k)
      {
        // Bit for bit (a signed zero included).
        EXPECT_EQ(std::memcmp(&got[j].m[k], &expected[j].m[k], sizeof(double)), 0)
          << "trial " << trial << " joint " << j << " entry " << k << ": " << got[j].m[k] << " vs "
          << expected[j].m[k];
      }
    }
  }
}

TEST(PosePalette, AnInverseBindOfItsOwn)
{
  std::mt19937 rng(11);
  Posed p = RandomPosed(rng, 20, 2);
  std::vector<Affine34<double>> own;
  ASSERT_TRUE(Job(p.S, p.Pose, own));
  // An equal copy (a rig's, shared) gives the same bits; other matrices give their palette.
  std::vector<Mat4> copy = p.S.InverseBind, moved = p.S.InverseBind;
  moved[7][3][1] += 0.5;
  for (const bool same : { true, false })
  {
    std::vector<Mat4> world(p.S.size());
    std::vector<Affine34<double>> palette(p.S.size());
    PosePaletteJob job{ &p.S, p.Pose, world, palette };
    job.InverseBind = same ? copy : moved;
    ASSERT_TRUE(job.Run());
    Skeleton other = p.S;
    other.InverseBind = same ? copy : moved;
    std::vector<Affine34<double>> expected;
    ASSERT_EQ(Reference(other, p.Pose, expected), "");
    for (std::size_t j = 0; j < palette.size(); ++j)
    {
      EXPECT_EQ(std::memcmp(palette[j].m, expected[j].m, sizeof(palette[j].m)), 0) << j;
      const bool differs = std::memcmp(palette[j].m, own[j].m, sizeof(palette[j].m)) != 0;
      EXPECT_EQ(differs, !same && j == 7) << j;
    }
  }
}

TEST(PosePalette, FailsWhereUpdatePoseReportsAnError)
{
  std::mt19937 rng(7);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[] = { nan, inf, -inf };
  int failures = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    Posed p = RandomPosed(rng, 12, 1 + trial % 3);
    const std::size_t joint = static_cast<std::size_t>(trial) % 12;
    const int entry = (trial * 5) % 16;
    std::string expectedError;
    switch (trial % 4)
    {
      case 0: // NaN or an infinity anywhere in a local, the bottom row included
        p.Pose[16 * joint + entry] = bad[trial % 3];
        expectedError = "has a NaN or infinite entry";
        break;
      case 1: // a bottom row off by more than 1e-9
        p.Pose[16 * joint + 12 + trial % 4] += 2e-9;
        expectedError = "is not affine";
        break;
      case 2: // finite locals whose product overflows down the chain
        for (std::size_t j = 0; j < p.S.size(); ++j)
        {
          for (int k = 0; k < 12; ++k)
          {
            p.Pose[16 * j + k] *= 1e120;
          }
        }
        expectedError = "overflows";
        break;
      default: // a pose that is fine
        break;
    }
    std::vector<Affine34<double>> expected, got;
    const std::string e = Reference(p.S, p.Pose, expected);
    EXPECT_TRUE(Contains(e, expectedError)) << "trial " << trial << ": " << e;
    EXPECT_EQ(Job(p.S, p.Pose, got), e.empty()) << "trial " << trial << ": " << e;
    failures += e.empty() ? 0 : 1;
  }
  EXPECT_EQ(failures, 45); // three cases in four fail
}

TEST(PosePalette, Validation)
{
  std::mt19937 rng(3);
  Posed p = RandomPosed(rng, 5, 2);
  std::vector<Mat4> world(5);
  std::vector<Affine34<double>> palette(5);
  PosePaletteJob job{ &p.S, p.Pose, world, palette };
  EXPECT_EQ(job.Validate(), "");

  job.Skeleton = nullptr;
  EXPECT_TRUE(Contains(job.Validate(), "Skeleton is null"));
  EXPECT_FALSE(job.Run());
  Skeleton unfinalized = p.S;
  unfinalized.Order.clear();
  job.Skeleton = &unfinalized;
  EXPECT_TRUE(Contains(job.Validate(), "not finalized"));
  job.Skeleton = &p.S;

  job.PoseLocal = Span<const double>(p.Pose.data(), p.Pose.size() - 1);
  EXPECT_TRUE(Contains(job.Validate(), "PoseLocal")) << job.Validate();
  job.PoseLocal = Span<const double>(nullptr, p.Pose.size());
  EXPECT_TRUE(Contains(job.Validate(), "PoseLocal")) << job.Validate();
  job.PoseLocal = p.Pose;

  job.World = Span<Mat4>(world.data(), 4);
  EXPECT_TRUE(Contains(job.Validate(), "World")) << job.Validate();
  job.World = world;
  std::vector<Mat4> inverseBind(4);
  job.InverseBind = inverseBind;
  EXPECT_TRUE(Contains(job.Validate(), "InverseBind")) << job.Validate();
  job.InverseBind = Span<const Mat4>();
  job.Palette = Span<Affine34<double>>(palette.data(), 6);
  EXPECT_TRUE(Contains(job.Validate(), "Palette")) << job.Validate();

  // A refused job writes nothing.
  const double guard = 12345.0;
  for (Affine34<double>& a : palette)
  {
    std::fill(a.m, a.m + 12, guard);
  }
  EXPECT_FALSE(job.Run());
  for (const Affine34<double>& a : palette)
  {
    for (double v : a.m)
    {
      EXPECT_EQ(v, guard);
    }
  }
}
