// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Tests of the BVH writer's core (Filters/Core/BVHWriter.h): Euler angles in every channel
// order rebuild the rotation (checked with glm::rotate, not the library's evaluation), also at
// gimbal lock; FormatBVH's text parses back to the same document (walk.bvh, bit for bit); and
// the documents it refuses.
#include "BVHParser.h"
#include "BVHWriter.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>
#include <string>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

namespace
{

using armature::BVHChannel;
using armature::BVHDocument;
using armature::Mat4;
using armature::Vec3;

const double kPi = 3.14159265358979323846;

Vec3 Axis(BVHChannel c)
{
  return c == BVHChannel::Xrotation ? Vec3(1, 0, 0)
                                    : (c == BVHChannel::Yrotation ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
}

Mat4 Rebuild(const BVHChannel order[3], const double degrees[3])
{
  Mat4 r(1.0);
  for (int a = 0; a < 3; ++a)
  {
    r = glm::rotate(r, degrees[a] * kPi / 180.0, Axis(order[a]));
  }
  return r;
}

double MaxDifference(const Mat4& a, const Mat4& b)
{
  double worst = 0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    }
  }
  return worst;
}

const BVHChannel kOrders[6][3] = {
  { BVHChannel::Xrotation, BVHChannel::Yrotation, BVHChannel::Zrotation },
  { BVHChannel::Xrotation, BVHChannel::Zrotation, BVHChannel::Yrotation },
  { BVHChannel::Yrotation, BVHChannel::Xrotation, BVHChannel::Zrotation },
  { BVHChannel::Yrotation, BVHChannel::Zrotation, BVHChannel::Xrotation },
  { BVHChannel::Zrotation, BVHChannel::Xrotation, BVHChannel::Yrotation },
  { BVHChannel::Zrotation, BVHChannel::Yrotation, BVHChannel::Xrotation },
};

TEST(BVHWriter, EulerAnglesRebuildTheRotationInEveryOrder)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180), middle(-90, 90);
  for (const auto& order : kOrders)
  {
    for (int trial = 0; trial < 500; ++trial)
    {
      // Random rotations, then exactly and nearly at gimbal lock (middle angle +-90).
      double given[3] = { angle(rng), middle(rng), angle(rng) };
      if (trial % 5 == 1)
      {
        given[1] = trial % 2 ? 90.0 : -90.0;
      }
      else if (trial % 5 == 2)
      {
        given[1] = 90.0 - 1e-7;
      }
      const Mat4 r = Rebuild(order, given);
      double found[3];
      ASSERT_TRUE(armature::BVHEulerAngles(r, order, found));
      EXPECT_LE(std::abs(found[1]), 90.0 + 1e-9);
      EXPECT_LT(MaxDifference(Rebuild(order, found), r), 1e-12)
        << "order " << armature::BVHChannelName(order[0]) << armature::BVHChannelName(order[1])
        << armature::BVHChannelName(order[2]) << " angles " << given[0] << " " << given[1] << " "
        << given[2];
      if (trial % 5 >= 3)
      {
        // Away from the lock the angles themselves come back.
        for (int a = 0; a < 3; ++a)
        {
          EXPECT_NEAR(found[a], given[a], 1e-9);
        }
      }
    }
  }
  const BVHChannel bad[3] = { BVHChannel::Xrotation, BVHChannel::Xrotation, BVHChannel::Zrotation };
  double out[3];
  EXPECT_FALSE(armature::BVHEulerAngles(Mat4(1.0), bad, out));
}

TEST(BVHWriter, WalkRoundTripsBitForBit)
{
  BVHDocument doc;
  ASSERT_EQ(armature::ReadBVHFile(std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh", doc), "");
  std::string text;
  ASSERT_EQ(armature::FormatBVH(doc, text), "");
  BVHDocument back;
  ASSERT_EQ(armature::ParseBVH(text.data(), text.size(), back), "");
  ASSERT_EQ(back.Joints.size(), doc.Joints.size());
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    EXPECT_EQ(back.Joints[j].Name, doc.Joints[j].Name);
    EXPECT_EQ(back.Joints[j].Parent, doc.Joints[j].Parent);
    EXPECT_EQ(back.Joints[j].Offset, doc.Joints[j].Offset);
    EXPECT_EQ(back.Joints[j].Channels, doc.Joints[j].Channels);
    EXPECT_EQ(back.Joints[j].IsEndSite, doc.Joints[j].IsEndSite);
  }
  EXPECT_EQ(back.NumberOfFrames, doc.NumberOfFrames);
  EXPECT_EQ(back.FrameTime, doc.FrameTime);
  EXPECT_EQ(back.Motion, doc.Motion);
}

BVHDocument TwoJoints()
{
  BVHDocument doc;
  doc.Joints.resize(3);
  doc.Joints[0].Name = "hips";
  doc.Joints[0].Channels = { BVHChannel::Xposition,
    BVHChannel::Yposition,
    BVHChannel::Zposition,
    BVHChannel::Zrotation,
    BVHChannel::Xrotation,
    BVHChannel::Yrotation };
  doc.Joints[1].Name = "spine";
  doc.Joints[1].Parent = 0;
  doc.Joints[1].Offset = Vec3(0, 1, 0);
  doc.Joints[1].Channels = { BVHChannel::Yrotation };
  doc.Joints[1].FirstChannel = 6;
  doc.Joints[2].Name = "spine_End";
  doc.Joints[2].Parent = 1;
  doc.Joints[2].IsEndSite = true;
  doc.Joints[2].FirstChannel = 7;
  doc.NumberOfChannels = 7;
  doc.NumberOfFrames = 2;
  doc.FrameTime = 0.1;
  doc.Motion.assign(14, 1.0);
  return doc;
}

TEST(BVHWriter, RefusesWhatBVHCannotHold)
{
  std::string text;
  ASSERT_EQ(armature::FormatBVH(TwoJoints(), text), "");
  EXPECT_NE(text.find("End Site"), std::string::npos);

  BVHDocument d = TwoJoints();
  d.Joints[1].Name = "";
  EXPECT_NE(armature::FormatBVH(d, text).find("empty name"), std::string::npos);
  d = TwoJoints();
  d.Joints[1].Name = "a{b";
  EXPECT_NE(armature::FormatBVH(d, text).find("brace"), std::string::npos);
  d = TwoJoints();
  d.Joints[1].Name = "hips";
  EXPECT_NE(armature::FormatBVH(d, text).find("duplicate joint name 'hips'"), std::string::npos);
  d = TwoJoints();
  d.Joints[2].Parent = 0;
  d.Joints[1].Parent = 2;
  EXPECT_NE(armature::FormatBVH(d, text).find("depth-first"), std::string::npos);
  d = TwoJoints();
  d.Motion.pop_back();
  EXPECT_NE(armature::FormatBVH(d, text).find("13 values"), std::string::npos);
  d = TwoJoints();
  d.Motion[3] = std::nan("");
  EXPECT_NE(armature::FormatBVH(d, text).find("not finite"), std::string::npos);
  d = TwoJoints();
  d.FrameTime = 0;
  EXPECT_NE(armature::FormatBVH(d, text).find("frame time"), std::string::npos);
}

} // namespace
