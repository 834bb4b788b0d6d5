// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Tests of the BVH parser (Filters/Core/BVHParser.h).
#include "BVHParser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <locale>
#include <random>
#include <sstream>
#include <string>
#include <vector>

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

std::string WalkPath()
{
  return std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
}

std::string Parse(const std::string& text, BVHDocument& doc)
{
  return armature::ParseBVH(text.data(), text.size(), doc);
}

std::string ParseError(const std::string& text)
{
  BVHDocument doc;
  std::string e = Parse(text, doc);
  if (!e.empty())
  {
    // A failed parse leaves the document empty.
    EXPECT_TRUE(doc.Joints.empty());
    EXPECT_TRUE(doc.Motion.empty());
    EXPECT_EQ(doc.NumberOfFrames, 0);
  }
  return e;
}

// Asserts that text fails with an error that starts with "line N: " and contains `what`.
void ExpectError(const std::string& text, const std::string& what, int line = -1)
{
  const std::string e = ParseError(text);
  ASSERT_FALSE(e.empty()) << "accepted: " << text.substr(0, 200);
  EXPECT_EQ(e.rfind("line ", 0), 0u) << e;
  EXPECT_NE(e.find(what), std::string::npos) << "error '" << e << "' lacks '" << what << "'";
  if (line >= 0)
  {
    EXPECT_EQ(e.rfind("line " + std::to_string(line) + ": ", 0), 0u) << e;
  }
}

// ---------------------------------------------------------------------------------------------
// An independent evaluation: a naive line-based reader and explicit matrices.

struct NaiveJoint
{
  std::string Name;
  int Parent = -1;
  double Offset[3] = { 0, 0, 0 };
  std::vector<std::string> Channels;
  int First = 0;
};

struct NaiveBVH
{
  std::vector<NaiveJoint> Joints; // End Sites included, file order
  std::vector<std::vector<double>> Frames;
  double FrameTime = 0;
};

NaiveBVH NaiveRead(const std::string& path)
{
  NaiveBVH b;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::vector<int> open;
  int pending = -1;
  int channels = 0;
  bool motion = false;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream ss(line);
    ss.imbue(std::locale::classic());
    if (motion)
    {
      std::string word;
      ss >> word;
      if (word == "Frames:")
      {
        continue;
      }
      if (word == "Frame")
      {
        ss >> word >> b.FrameTime;
        continue;
      }
      std::istringstream vs(line);
      vs.imbue(std::locale::classic());
      std::vector<double> row;
      double v;
      while (vs >> v)
      {
        row.push_back(v);
      }
      if (!row.empty())
      {
        b.Frames.push_back(row);
      }
      continue;
    }
    std::string word;
    ss >> word;
    if (word == "ROOT" || word == "JOINT" || word == "End")
    {
      NaiveJoint j;
      ss >> j.Name;
      if (word == "End")
      {
        j.Name = b.Joints[static_cast<std::size_t>(open.back())].Name + "_End";
      }
      j.Parent = open.empty() ? -1 : open.back();
      b.Joints.push_back(j);
      pending = static_cast<int>(b.Joints.size()) - 1;
    }
    else if (word == "{")
    {
      open.push_back(pending);
    }
    else if (word == "}")
    {
      open.pop_back();
    }
    else if (word == "OFFSET")
    {
      NaiveJoint& j = b.Joints[static_cast<std::size_t>(open.back())];
      ss >> j.Offset[0] >> j.Offset[1] >> j.Offset[2];
    }
    else if (word == "CHANNELS")
    {
      NaiveJoint& j = b.Joints[static_cast<std::size_t>(open.back())];
      int n = 0;
      ss >> n;
      j.First = channels;
      for (int i = 0; i < n; ++i)
      {
        std::string c;
        ss >> c;
        j.Channels.push_back(c);
      }
      channels += n;
    }
    else if (word == "MOTION")
    {
      motion = true;
    }
  }
  return b;
}

// Row-major 4x4, column vectors.
struct M4
{
  double a[4][4];
};

M4 Identity()
{
  M4 m{};
  for (int i = 0; i < 4; ++i)
  {
    m.a[i][i] = 1;
  }
  return m;
}

M4 Mul(const M4& x, const M4& y)
{
  M4 r{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int k = 0; k < 4; ++k)
      {
        r.a[i][j] += x.a[i][k] * y.a[k][j];
      }
    }
  }
  return r;
}

M4 RotX(double deg)
{
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  M4 m = Identity();
  m.a[1][1] = c;
  m.a[1][2] = -s;
  m.a[2][1] = s;
  m.a[2][2] = c;
  return m;
}

M4 RotY(double deg)
{
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  M4 m = Identity();
  m.a[0][0] = c;
  m.a[0][2] = s;
  m.a[2][0] = -s;
  m.a[2][2] = c;
  return m;
}

M4 RotZ(double deg)
{
  const double t = deg * kPi / 180, c = std::cos(t), s = std::sin(t);
  M4 m = Identity();
  m.a[0][0] = c;
  m.a[0][1] = -s;
  m.a[1][0] = s;
  m.a[1][1] = c;
  return m;
}

// Local rotation (translation part zero) and translation of a naive joint at a frame.
void NaiveLocal(const NaiveJoint& j, const std::vector<double>* row, M4& rot, double t[3])
{
  rot = Identity();
  t[0] = j.Offset[0];
  t[1] = j.Offset[1];
  t[2] = j.Offset[2];
  for (std::size_t i = 0; row && i < j.Channels.size(); ++i)
  {
    const double v = (*row)[static_cast<std::size_t>(j.First) + i];
    const std::string& c = j.Channels[i];
    if (c == "Xposition")
      t[0] += v;
    else if (c == "Yposition")
      t[1] += v;
    else if (c == "Zposition")
      t[2] += v;
    else if (c == "Xrotation")
      rot = Mul(rot, RotX(v));
    else if (c == "Yrotation")
      rot = Mul(rot, RotY(v));
    else if (c == "Zrotation")
      rot = Mul(rot, RotZ(v));
  }
}

M4 WithTranslation(M4 rot, const double t[3])
{
  rot.a[0][3] = t[0];
  rot.a[1][3] = t[1];
  rot.a[2][3] = t[2];
  return rot;
}

std::vector<M4> NaiveWorld(const NaiveBVH& b, const std::vector<M4>& local)
{
  std::vector<M4> world(local.size());
  for (std::size_t j = 0; j < local.size(); ++j)
  {
    const int p = b.Joints[j].Parent;
    world[j] = p < 0 ? local[j] : Mul(world[static_cast<std::size_t>(p)], local[j]);
  }
  return world;
}

std::vector<M4> NaiveWorldAtFrame(const NaiveBVH& b, int f)
{
  std::vector<M4> local(b.Joints.size());
  for (std::size_t j = 0; j < b.Joints.size(); ++j)
  {
    M4 rot;
    double t[3];
    NaiveLocal(b.Joints[j], &b.Frames[static_cast<std::size_t>(f)], rot, t);
    local[j] = WithTranslation(rot, t);
  }
  return NaiveWorld(b, local);
}

// Rotation-matrix slerp without quaternions: R0 * exp(a * log(R0^T R1)).
M4 NaiveRotationSlerp(const M4& r0, const M4& r1, double a)
{
  M4 r0t = Identity();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      r0t.a[i][j] = r0.a[j][i];
    }
  }
  const M4 rel = Mul(r0t, r1);
  const double cosAngle =
    std::max(-1.0, std::min(1.0, (rel.a[0][0] + rel.a[1][1] + rel.a[2][2] - 1) / 2));
  const double angle = std::acos(cosAngle);
  if (angle < 1e-12)
  {
    return r0;
  }
  double axis[3] = {
    rel.a[2][1] - rel.a[1][2], rel.a[0][2] - rel.a[2][0], rel.a[1][0] - rel.a[0][1]
  };
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& x : axis)
  {
    x /= n;
  }
  // Rodrigues.
  const double t = a * angle, c = std::cos(t), s = std::sin(t);
  const double x = axis[0], y = axis[1], z = axis[2];
  M4 r = Identity();
  r.a[0][0] = c + x * x * (1 - c);
  r.a[0][1] = x * y * (1 - c) - z * s;
  r.a[0][2] = x * z * (1 - c) + y * s;
  r.a[1][0] = y * x * (1 - c) + z * s;
  r.a[1][1] = c + y * y * (1 - c);
  r.a[1][2] = y * z * (1 - c) - x * s;
  r.a[2][0] = z * x * (1 - c) - y * s;
  r.a[2][1] = z * y * (1 - c) + x * s;
  r.a[2][2] = c + z * z * (1 - c);
  return Mul(r0, r);
}

std::vector<Mat4> ParserWorld(const BVHDocument& doc, const std::vector<Mat4>& local)
{
  std::vector<Mat4> world(local.size());
  EXPECT_TRUE(armature::BVHLocalToWorld(doc, local, world));
  return world;
}

std::vector<Mat4> ParserWorldAtFrame(const BVHDocument& doc, int f)
{
  std::vector<Mat4> local(doc.Joints.size());
  for (std::size_t j = 0; j < local.size(); ++j)
  {
    local[j] = armature::BVHLocalTransform(doc, static_cast<int>(j), f);
  }
  return ParserWorld(doc, local);
}

void ExpectSamePositions(const std::vector<M4>& naive,
  const std::vector<Mat4>& world,
  double tol,
  const std::string& where)
{
  ASSERT_EQ(naive.size(), world.size());
  for (std::size_t j = 0; j < world.size(); ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(world[j][3][i], naive[j].a[i][3], tol)
        << where << " joint " << j << " axis " << i;
    }
  }
}

void ExpectSameRotation(const Mat4& m, const M4& r, double tol, const std::string& where)
{
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      EXPECT_NEAR(m[col][row], r.a[row][col], tol) << where << " (" << row << "," << col << ")";
    }
  }
}

const char* const kTiny =
  "HIERARCHY\n"
  "ROOT Root\n"
  "{\n"
  "  OFFSET 1 2 3\n"
  "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
  "  JOINT Child\n"
  "  {\n"
  "    OFFSET 1 0 0\n"
  "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
  "    End Site\n"
  "    {\n"
  "      OFFSET 0 2 0\n"
  "    }\n"
  "  }\n"
  "}\n"
  "MOTION\n"
  "Frames: 2\n"
  "Frame Time: 0.5\n"
  "10 20 30 90 0 0 0 0 0\n"
  "0 0 0 0 0 0 90 0 0\n";

} // namespace

// ---------------------------------------------------------------------------------------------

TEST(BVHParser, WalkCounts)
{
  BVHDocument doc;
  ASSERT_EQ(armature::ReadBVHFile(WalkPath(), doc), "");
  EXPECT_EQ(doc.Joints.size(), 38u);
  int endSites = 0;
  for (const auto& j : doc.Joints)
  {
    endSites += j.IsEndSite ? 1 : 0;
    EXPECT_EQ(j.Channels.empty(), j.IsEndSite) << j.Name;
  }
  EXPECT_EQ(endSites, 7);
  EXPECT_EQ(doc.NumberOfChannels, 96);
  EXPECT_EQ(doc.NumberOfFrames, 344);
  EXPECT_DOUBLE_EQ(doc.FrameTime, 0.0083333);
  EXPECT_EQ(doc.Motion.size(), 344u * 96u);
  EXPECT_NEAR(armature::BVHDuration(doc), 343 * 0.0083333, 1e-12);

  const auto& root = doc.Joints[0];
  EXPECT_EQ(root.Name, "Hips");
  EXPECT_EQ(root.Parent, -1);
  ASSERT_EQ(root.Channels.size(), 6u);
  EXPECT_EQ(root.Channels[0], BVHChannel::Xposition);
  EXPECT_EQ(root.Channels[3], BVHChannel::Zrotation);
  EXPECT_EQ(root.Channels[5], BVHChannel::Xrotation);
  EXPECT_EQ(doc.Joints[1].Name, "LHipJoint");
  EXPECT_EQ(doc.Joints[1].FirstChannel, 6);
  EXPECT_EQ(doc.Joints[2].Name, "LeftUpLeg");
  EXPECT_EQ(doc.Joints[2].Parent, 1);
  EXPECT_EQ(doc.Joints[2].Offset, Vec3(1.65674, -1.80282, 0.62477));
  EXPECT_EQ(doc.Joints[6].Name, "LeftToeBase_End");
  EXPECT_TRUE(doc.Joints[6].IsEndSite);
  EXPECT_EQ(doc.Joints[6].Parent, 5);
  EXPECT_EQ(doc.Joints[6].Offset, Vec3(0.0, -0.0, 1.11249));
  EXPECT_EQ(doc.Joints[6].FirstChannel, 21); // 6 + 5 x 3
  // Parents precede children, channel ranges tile [0, 96).
  int next = 0;
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    EXPECT_LT(doc.Joints[j].Parent, static_cast<int>(j));
    EXPECT_EQ(doc.Joints[j].FirstChannel, next) << doc.Joints[j].Name;
    next += static_cast<int>(doc.Joints[j].Channels.size());
  }
  EXPECT_EQ(next, 96);
  // First and last values of the motion.
  EXPECT_DOUBLE_EQ(doc.Motion[0], 10.4194);
  EXPECT_DOUBLE_EQ(doc.Motion[1], 16.7048);
  EXPECT_DOUBLE_EQ(doc.Motion[2], -30.1003);
  EXPECT_DOUBLE_EQ(doc.Motion.back(), 3.3779);
}

TEST(BVHParser, WalkMatchesIndependentEvaluation)
{
  BVHDocument doc;
  ASSERT_EQ(armature::ReadBVHFile(WalkPath(), doc), "");
  const NaiveBVH naive = NaiveRead(WalkPath());
  ASSERT_EQ(naive.Joints.size(), doc.Joints.size());
  ASSERT_EQ(naive.Frames.size(), 344u);
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    EXPECT_EQ(naive.Joints[j].Name, doc.Joints[j].Name);
    EXPECT_EQ(naive.Joints[j].Parent, doc.Joints[j].Parent);
  }
  double maxReach = 0;
  for (const int f : { 0, 1, 100, 343 })
  {
    const std::vector<M4> expected = NaiveWorldAtFrame(naive, f);
    const std::vector<Mat4> world = ParserWorldAtFrame(doc, f);
    ExpectSamePositions(expected, world, 1e-9, "frame " + std::to_string(f));
    for (std::size_t j = 0; j < world.size(); ++j)
    {
      ExpectSameRotation(world[j], expected[j], 1e-12, "frame " + std::to_string(f));
      maxReach = std::max(maxReach, std::abs(world[j][3][1]));
    }
    // SampleBVH at the frame's time gives the same pose.
    std::vector<Mat4> local(doc.Joints.size());
    ASSERT_TRUE(armature::SampleBVH(doc, f * doc.FrameTime, false, local));
    ExpectSamePositions(expected, ParserWorld(doc, local), 1e-9, "sampled frame");
    ASSERT_TRUE(armature::SampleBVH(doc, f * doc.FrameTime, true, local));
    ExpectSamePositions(expected, ParserWorld(doc, local), 1e-9, "nearest frame");
  }
  EXPECT_GT(maxReach, 10.0); // the skeleton is not degenerate

  // Between frames 100 and 101.
  const double a = 0.37;
  std::vector<M4> local(naive.Joints.size());
  for (std::size_t j = 0; j < naive.Joints.size(); ++j)
  {
    M4 r0, r1;
    double t0[3], t1[3], t[3];
    NaiveLocal(naive.Joints[j], &naive.Frames[100], r0, t0);
    NaiveLocal(naive.Joints[j], &naive.Frames[101], r1, t1);
    for (int i = 0; i < 3; ++i)
    {
      t[i] = (1 - a) * t0[i] + a * t1[i];
    }
    local[j] = WithTranslation(NaiveRotationSlerp(r0, r1, a), t);
  }
  const std::vector<M4> expected = NaiveWorld(naive, local);
  std::vector<Mat4> sampled(doc.Joints.size());
  ASSERT_TRUE(armature::SampleBVH(doc, (100 + a) * doc.FrameTime, false, sampled));
  const std::vector<Mat4> world = ParserWorld(doc, sampled);
  ExpectSamePositions(expected, world, 1e-9, "t = 100.37 frames");
  // And it differs from both neighbours (the test can see the blend).
  const std::vector<M4> w100 = NaiveWorldAtFrame(naive, 100);
  const std::vector<M4> w101 = NaiveWorldAtFrame(naive, 101);
  double d100 = 0, d101 = 0;
  for (std::size_t j = 0; j < world.size(); ++j)
  {
    d100 = std::max(d100, std::abs(world[j][3][0] - w100[j].a[0][3]));
    d101 = std::max(d101, std::abs(world[j][3][0] - w101[j].a[0][3]));
  }
  EXPECT_GT(d100, 1e-3);
  EXPECT_GT(d101, 1e-3);
  // Nearest frame at 100.37 frames is frame 100, at 100.5 frames frame 101.
  ASSERT_TRUE(armature::SampleBVH(doc, (100 + a) * doc.FrameTime, true, sampled));
  ExpectSamePositions(w100, ParserWorld(doc, sampled), 1e-9, "nearest 100");
  ASSERT_TRUE(armature::SampleBVH(doc, 100.5 * doc.FrameTime, true, sampled));
  ExpectSamePositions(w101, ParserWorld(doc, sampled), 1e-9, "nearest 101");
}

TEST(BVHParser, TinyClosedForm)
{
  BVHDocument doc;
  ASSERT_EQ(Parse(kTiny, doc), "");
  ASSERT_EQ(doc.Joints.size(), 3u);
  EXPECT_EQ(doc.Joints[2].Name, "Child_End");
  EXPECT_EQ(doc.NumberOfChannels, 9);
  EXPECT_EQ(doc.Joints[1].FirstChannel, 6);
  EXPECT_EQ(doc.Joints[2].FirstChannel, 9);
  // Frame 0: root at OFFSET + position = (11, 22, 33), rotated 90 degrees about Z; the child's
  // OFFSET (1, 0, 0) becomes (0, 1, 0); the end site's (0, 2, 0) becomes (-2, 0, 0).
  std::vector<Mat4> w = ParserWorldAtFrame(doc, 0);
  const double tol = 1e-12;
  EXPECT_NEAR(w[0][3][0], 11, tol);
  EXPECT_NEAR(w[0][3][1], 22, tol);
  EXPECT_NEAR(w[0][3][2], 33, tol);
  EXPECT_NEAR(w[1][3][0], 11, tol);
  EXPECT_NEAR(w[1][3][1], 23, tol);
  EXPECT_NEAR(w[1][3][2], 33, tol);
  EXPECT_NEAR(w[2][3][0], 9, tol);
  EXPECT_NEAR(w[2][3][1], 23, tol);
  EXPECT_NEAR(w[2][3][2], 33, tol);
  // Frame 1: root at its OFFSET, unrotated; the child turns 90 degrees about Z.
  w = ParserWorldAtFrame(doc, 1);
  EXPECT_NEAR(w[1][3][0], 2, tol);
  EXPECT_NEAR(w[1][3][1], 2, tol);
  EXPECT_NEAR(w[2][3][0], 0, tol);
  EXPECT_NEAR(w[2][3][1], 2, tol);
  EXPECT_NEAR(w[2][3][2], 3, tol);
  // Frames are clamped.
  w = ParserWorldAtFrame(doc, 7);
  EXPECT_NEAR(w[2][3][0], 0, tol);
  w = ParserWorldAtFrame(doc, -3);
  EXPECT_NEAR(w[2][3][0], 9, tol);
  // Rest pose: offsets only.
  const Mat4 rest = armature::BVHRestLocalTransform(doc, 0);
  EXPECT_EQ(rest[3], glm::dvec4(1, 2, 3, 1));
  EXPECT_EQ(glm::dmat3(rest), glm::dmat3(1.0));
  // Out-of-range joints give the identity.
  EXPECT_EQ(armature::BVHLocalTransform(doc, 3, 0), Mat4(1.0));
  EXPECT_EQ(armature::BVHLocalTransform(doc, -1, 0), Mat4(1.0));
}

TEST(BVHParser, RotationOrders)
{
  const double angles[3] = { 30, -50, 70 }; // values in listed order
  for (const char* order : { "ZXY", "ZYX", "YXZ", "XYZ", "XZY", "YZX" })
  {
    std::string channels;
    M4 expected = Identity();
    for (int i = 0; i < 3; ++i)
    {
      channels += std::string(" ") + order[i] + "rotation";
      expected = Mul(expected,
        order[i] == 'X'     ? RotX(angles[i])
          : order[i] == 'Y' ? RotY(angles[i])
                            : RotZ(angles[i]));
    }
    const std::string text = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3" + channels +
      "\n}\nMOTION\nFrames: 1\nFrame Time: 1\n30 -50 70\n";
    BVHDocument doc;
    ASSERT_EQ(Parse(text, doc), "") << order;
    const Mat4 m = armature::BVHLocalTransform(doc, 0, 0);
    ExpectSameRotation(m, expected, 1e-14, order);
    EXPECT_EQ(m[3], glm::dvec4(0, 0, 0, 1));
  }
  // The order matters: ZXY and YXZ differ for these angles.
  const M4 zxy = Mul(Mul(RotZ(30), RotX(-50)), RotY(70));
  const M4 yxz = Mul(Mul(RotY(30), RotX(-50)), RotZ(70));
  EXPECT_GT(std::abs(zxy.a[0][1] - yxz.a[0][1]), 0.1);
  // Position channels interleaved with rotations translate in the parent frame.
  BVHDocument doc;
  ASSERT_EQ(Parse("HIERARCHY\nROOT A\n{\nOFFSET 1 0 0\nCHANNELS 4 Zrotation Xposition Yrotation "
                  "Zposition\n}\nMOTION\nFrames: 1\nFrame Time: 1\n90 5 90 7\n",
              doc),
    "");
  const Mat4 m = armature::BVHLocalTransform(doc, 0, 0);
  EXPECT_EQ(m[3], glm::dvec4(6, 0, 7, 1));
  ExpectSameRotation(m, Mul(RotZ(90), RotY(90)), 1e-14, "ZY");
}

TEST(BVHParser, LineEndingsAndWhitespace)
{
  BVHDocument lf;
  ASSERT_EQ(Parse(kTiny, lf), "");
  auto replaceAll = [](std::string s, const std::string& from, const std::string& to)
  {
    std::string r;
    std::size_t pos = 0, hit;
    while ((hit = s.find(from, pos)) != std::string::npos)
    {
      r += s.substr(pos, hit - pos) + to;
      pos = hit + from.size();
    }
    return r + s.substr(pos);
  };
  const std::string base = kTiny;
  std::string noFinal = base;
  noFinal.pop_back();
  const std::vector<std::string> variants = {
    replaceAll(base, "\n", "\r\n"),   // CRLF
    replaceAll(base, "\n", "\r"),     // old Mac CR
    replaceAll(base, " ", "\t"),      // tabs
    replaceAll(base, "\n", " \t \n"), // trailing blanks
    replaceAll(replaceAll(base, "\n", "\r\n"), " ", "\t \t"),
    noFinal, // no final newline
    replaceAll(noFinal, "\n", "\r\n"),
    "\xEF\xBB\xBF" + base,                                               // UTF-8 BOM
    replaceAll(base, "0 0 0 0 0 0 90 0 0\n", "0 0 0\n0 0 0\n90\n0 0\n"), // frame over lines
    replaceAll(base, "10 20 30", "+10 2e1 30."),                         // number spellings
  };
  for (std::size_t v = 0; v < variants.size(); ++v)
  {
    BVHDocument doc;
    ASSERT_EQ(Parse(variants[v], doc), "") << "variant " << v;
    ASSERT_EQ(doc.Joints.size(), lf.Joints.size()) << v;
    for (std::size_t j = 0; j < doc.Joints.size(); ++j)
    {
      EXPECT_EQ(doc.Joints[j].Name, lf.Joints[j].Name) << v;
      EXPECT_EQ(doc.Joints[j].Offset, lf.Joints[j].Offset) << v;
      EXPECT_EQ(doc.Joints[j].Channels, lf.Joints[j].Channels) << v;
    }
    EXPECT_EQ(doc.Motion, lf.Motion) << v;
    EXPECT_EQ(doc.FrameTime, 0.5) << v;
  }
  // Line numbers count CRLF and CR line ends once.
  const std::string bad = replaceAll(base, "Yrotation Xrotation\n", "Yrotation Wrotation\n");
  ExpectError(bad, "unknown channel name 'Wrotation'", 5);
  ExpectError(replaceAll(bad, "\n", "\r\n"), "unknown channel name", 5);
  ExpectError(replaceAll(bad, "\n", "\r"), "unknown channel name", 5);
  // Names keep inner spaces, lose surrounding blanks.
  BVHDocument doc;
  ASSERT_EQ(Parse(replaceAll(base, "JOINT Child\n", "JOINT \tLeft Arm \t\r\n"), doc), "");
  EXPECT_EQ(doc.Joints[1].Name, "Left Arm");
  EXPECT_EQ(doc.Joints[2].Name, "Left Arm_End");
}

TEST(BVHParser, ForestAndEndSiteNames)
{
  const std::string text = "HIERARCHY\n"
                           "ROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n"
                           " JOINT A_End\n {\n  OFFSET 1 0 0\n  CHANNELS 1 Zrotation\n"
                           "  End Site\n  {\n   OFFSET 1 0 0\n  }\n }\n"
                           " End Site\n {\n  OFFSET 0 1 0\n }\n"
                           " End Site\n {\n  OFFSET 0 0 1\n }\n"
                           "}\n"
                           "ROOT B\n{\n OFFSET 5 0 0\n CHANNELS 2 Yrotation Yposition\n"
                           " End Site\n {\n  OFFSET 0 0 0\n }\n}\n"
                           "MOTION\nFrames: 2\nFrame Time: 0.1\n"
                           "1 2 3 4\n5 6 7 8\n";
  BVHDocument doc;
  ASSERT_EQ(Parse(text, doc), "");
  ASSERT_EQ(doc.Joints.size(), 7u);
  const char* names[7] = { "A", "A_End", "A_End_End", "A_End2", "A_End3", "B", "B_End" };
  const int parents[7] = { -1, 0, 1, 0, 0, -1, 5 };
  const int first[7] = { 0, 1, 2, 2, 2, 2, 4 };
  for (int j = 0; j < 7; ++j)
  {
    EXPECT_EQ(doc.Joints[static_cast<std::size_t>(j)].Name, names[j]);
    EXPECT_EQ(doc.Joints[static_cast<std::size_t>(j)].Parent, parents[j]);
    EXPECT_EQ(doc.Joints[static_cast<std::size_t>(j)].FirstChannel, first[j]) << j;
  }
  EXPECT_EQ(doc.NumberOfChannels, 4);
  // Second root: Yrotation 7 degrees, Yposition 8 at frame 1 => translation (5, 8, 0).
  const Mat4 b = armature::BVHLocalTransform(doc, 5, 1);
  EXPECT_EQ(b[3], glm::dvec4(5, 8, 0, 1));
  EXPECT_NEAR(b[0][0], std::cos(7 * kPi / 180), 1e-15);
  EXPECT_NEAR(b[0][2], -std::sin(7 * kPi / 180), 1e-15);
}

TEST(BVHParser, SlerpSamplingClosedForm)
{
  // One joint turning about Z from 0 to 90 degrees, moving from x = 0 to x = 4.
  const std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\n"
                           "CHANNELS 4 Xposition Zrotation Xrotation Yrotation\n}\nMOTION\n"
                           "Frames: 3\nFrame Time: 0.25\n0 0 0 0\n4 90 0 0\n4 90 0 0\n";
  BVHDocument doc;
  ASSERT_EQ(Parse(text, doc), "");
  std::vector<Mat4> pose(1);
  for (const double a : { 0.0, 0.1, 0.25, 0.5, 0.9 })
  {
    ASSERT_TRUE(armature::SampleBVH(doc, a * 0.25, false, pose));
    const double angle = a * kPi / 2;
    EXPECT_NEAR(pose[0][0][0], std::cos(angle), 1e-14) << a;
    EXPECT_NEAR(pose[0][0][1], std::sin(angle), 1e-14) << a;
    EXPECT_NEAR(pose[0][1][0], -std::sin(angle), 1e-14) << a;
    EXPECT_NEAR(pose[0][2][2], 1.0, 1e-14) << a;
    EXPECT_NEAR(pose[0][3][0], 4 * a, 1e-14) << a;
  }
  // Nearest frame: 0.1 -> frame 0, 0.6 -> frame 1 (ties round up).
  ASSERT_TRUE(armature::SampleBVH(doc, 0.1 * 0.25, true, pose));
  EXPECT_NEAR(pose[0][3][0], 0, 1e-15);
  ASSERT_TRUE(armature::SampleBVH(doc, 0.5 * 0.25, true, pose));
  EXPECT_NEAR(pose[0][3][0], 4, 1e-15);
  // Clamped to the take; NaN reads as 0.
  ASSERT_TRUE(armature::SampleBVH(doc, -3, false, pose));
  EXPECT_NEAR(pose[0][3][0], 0, 1e-15);
  ASSERT_TRUE(armature::SampleBVH(doc, 1e300, false, pose));
  EXPECT_NEAR(pose[0][0][1], 1, 1e-15);
  ASSERT_TRUE(armature::SampleBVH(doc, std::nan(""), false, pose));
  EXPECT_NEAR(pose[0][0][1], 0, 1e-15);
  // A wrong output size is refused.
  std::vector<Mat4> wrong(2, Mat4(0.0));
  EXPECT_FALSE(armature::SampleBVH(doc, 0, false, wrong));
  EXPECT_EQ(wrong[0], Mat4(0.0));

  // Shortest path: 170 -> -170 degrees passes through 180, not through 0.
  ASSERT_EQ(Parse("HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\n"
                  "Frames: 2\nFrame Time: 1\n170\n-170\n",
              doc),
    "");
  for (const double a : { 0.25, 0.5, 0.75 })
  {
    ASSERT_TRUE(armature::SampleBVH(doc, a, false, pose));
    const double angle = (170 + 20 * a) * kPi / 180;
    EXPECT_NEAR(pose[0][0][0], std::cos(angle), 1e-14) << a;
    EXPECT_NEAR(pose[0][0][1], std::sin(angle), 1e-14) << a;
  }
}

TEST(BVHParser, ConvertUnitsAndUpAxis)
{
  BVHDocument doc;
  ASSERT_EQ(armature::ReadBVHFile(WalkPath(), doc), "");
  BVHDocument converted = doc;
  ASSERT_EQ(armature::ConvertBVH(converted, 0.01, armature::BVHUpAxis::Z), "");
  for (const int f : { 0, 57, 343 })
  {
    const std::vector<Mat4> before = ParserWorldAtFrame(doc, f);
    const std::vector<Mat4> after = ParserWorldAtFrame(converted, f);
    for (std::size_t j = 0; j < before.size(); ++j)
    {
      const Vec3 p = 0.01 * Vec3(before[j][3]);
      EXPECT_NEAR(after[j][3][0], p.x, 1e-12);
      EXPECT_NEAR(after[j][3][1], p.z, 1e-12);
      EXPECT_NEAR(after[j][3][2], -p.y, 1e-12);
    }
  }
  // Still a valid document: distinct channels, a Yrotation became a Zrotation.
  EXPECT_EQ(converted.Joints[0].Channels[1], BVHChannel::Zposition);
  EXPECT_EQ(converted.Joints[0].Channels[3], BVHChannel::Yrotation);
  EXPECT_EQ(converted.Joints[0].Channels[4], BVHChannel::Zrotation);
  // Scale only, and the identity conversion.
  BVHDocument scaled = doc;
  ASSERT_EQ(armature::ConvertBVH(scaled, 2.0, armature::BVHUpAxis::Y), "");
  EXPECT_EQ(scaled.Joints[2].Offset, 2.0 * doc.Joints[2].Offset);
  EXPECT_EQ(scaled.Motion[0], 2.0 * doc.Motion[0]);
  EXPECT_EQ(scaled.Motion[3], doc.Motion[3]);
  BVHDocument same = doc;
  ASSERT_EQ(armature::ConvertBVH(same, 1.0, armature::BVHUpAxis::Y), "");
  EXPECT_EQ(same.Motion, doc.Motion);
  EXPECT_NE(armature::ConvertBVH(same, 0.0, armature::BVHUpAxis::Y), "");
  EXPECT_NE(armature::ConvertBVH(same, std::nan(""), armature::BVHUpAxis::Z), "");
  EXPECT_NE(armature::ConvertBVH(same, -1.0, armature::BVHUpAxis::Y), "");
  EXPECT_EQ(same.Motion, doc.Motion);
}

TEST(BVHParser, MalformedStructure)
{
  const std::string m = "MOTION\nFrames: 1\nFrame Time: 1\n0\n";
  const std::string body = "{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n";
  ExpectError("", "empty input", 1);
  ExpectError(" \r\n\t\n", "empty input", 1);
  ExpectError("ROOT A\n" + body + m, "expected HIERARCHY, found 'ROOT'", 1);
  ExpectError("HIERARCHY\nROOT A\n" + body, "missing MOTION", 6);
  ExpectError("HIERARCHY\n", "no ROOT", 1);
  ExpectError("HIERARCHY\n" + m, "no ROOT", 2);
  ExpectError("HIERARCHY\nJOINT A\n" + body + m, "expected ROOT, found 'JOINT'", 2);
  // Unbalanced braces.
  ExpectError("HIERARCHY\nROOT A\n" + body + "}\n" + m, "unbalanced '}'", 7);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n" + m,
    "MOTION inside ROOT 'A' (unbalanced braces: 1 still open)",
    6);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nJOINT B\n{\n",
    "unexpected end of input inside JOINT 'B' (unbalanced braces: 2 still open)");
  ExpectError("HIERARCHY\nROOT A\n{\n{\n", "unexpected '{'", 4);
  ExpectError("HIERARCHY\nROOT A\nOFFSET 0 0 0\n", "expected '{' after 'A', found 'OFFSET'", 3);
  ExpectError("HIERARCHY\nROOT A {\n" + body + m, "contains a brace", 2);
  ExpectError("HIERARCHY\nROOT\n" + body + m, "ROOT without a name", 2);
  ExpectError(
    "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nJOINT\n", "JOINT without a name");
  ExpectError("HIERARCHY\nROOT A\n" + body + "ROOT A\n" + body + m, "duplicate joint name 'A'", 7);
  ExpectError("HIERARCHY\nROOT A\n{\nCHANNELS 1 Xrotation\n}\n" + m, "ROOT 'A' has no OFFSET", 5);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\n" + m, "ROOT 'A' has no CHANNELS", 5);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nOFFSET 0 0 0\n}\n" + m, "second OFFSET", 5);
  ExpectError(
    "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nCHANNELS 1 Yrotation\n}\n" + m,
    "second CHANNELS",
    6);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0\nCHANNELS 1 Xrotation\n}\n" + m,
    "OFFSET of ROOT 'A' needs 3 numbers, found 'CHANNELS'",
    5);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 1.2.3\n", "bad number", 4);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 nan\n", "found 'nan' (bad number)", 4);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nEnd Site\n{\n"
              "OFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n}\n" +
      m,
    "an End Site has no CHANNELS (in the End Site of 'A')",
    9);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nEnd Site\n{\n"
              "OFFSET 0 0 0\nJOINT B\n",
    "an End Site cannot have children",
    9);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nEnd Site\n{\n}\n}\n" + m,
    "the End Site of 'A' has no OFFSET",
    8);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nEnd Sight\n",
    "expected 'End Site', found 'End Sight'",
    6);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nROOT B\n",
    "ROOT inside ROOT 'A'",
    6);
  ExpectError("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\nJOINTS B\n",
    "unexpected 'JOINTS' in ROOT 'A'",
    6);
  ExpectError("HIERARCHY\nROOT A\n" + body + "JOINT B\n", "expected ROOT or MOTION", 7);
  // NUL bytes.
  ExpectError(std::string("HIERARCHY\nROOT A\0B\n", 19) + body + m, "NUL", 2);
  ExpectError(std::string("HIERARCHY\0\n", 11), "expected HIERARCHY", 1);
}

TEST(BVHParser, MalformedChannels)
{
  auto doc = [](const std::string& channels)
  {
    return "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS " + channels +
      "\n}\nMOTION\nFrames: 1\nFrame Time: 1\n0 0 0\n";
  };
  EXPECT_EQ(ParseError(doc("3 Xrotation Yrotation Zrotation")), "");
  ExpectError(doc("3 Xrotation Yrotation Wrotation"), "unknown channel name 'Wrotation'", 5);
  ExpectError(doc("3 Xrotation Yrotation xrotation"), "unknown channel name 'xrotation'", 5);
  ExpectError(doc("3 Xrotation Yrotation Xrotation"), "duplicated channel 'Xrotation'", 5);
  ExpectError(doc("0"), "CHANNELS count must be 1 to 6, found '0'", 5);
  ExpectError(doc("7 Xrotation Yrotation Zrotation Xposition Yposition Zposition Xrotation"),
    "CHANNELS count must be 1 to 6, found '7'",
    5);
  ExpectError(doc("99999999999999999999999 Xrotation"), "CHANNELS count must be 1 to 6", 5);
  ExpectError(doc("-1 Xrotation"), "CHANNELS count must be 1 to 6", 5);
  ExpectError(doc("3.0 Xrotation Yrotation Zrotation"), "CHANNELS count must be 1 to 6", 5);
  // The count says 3, the line has 2: the next token is not a channel.
  ExpectError(doc("3 Xrotation Yrotation"), "unknown channel name '}'", 6);
}

TEST(BVHParser, MalformedMotion)
{
  const std::string h = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Yrotation\n}\n";
  auto motion = [&](const std::string& frames, const std::string& time, const std::string& values)
  { return h + "MOTION\nFrames: " + frames + "\nFrame Time: " + time + "\n" + values; };
  EXPECT_EQ(ParseError(motion("2", "0.1", "1 2\n3 4\n")), "");
  EXPECT_EQ(ParseError(motion("2", "0.1", "1 2 3 4")), "");
  ExpectError(motion("2", "0.1", "1 2\n3\n"),
    "expected 4 motion values (2 frames x 2 channels), found 3 (fewer",
    11);
  ExpectError(motion("2", "0.1", ""), "found 0", 9);
  ExpectError(motion("2", "0.1", "1 2\n3 4\n5\n"), "extra data '5' after the 4 motion values", 12);
  ExpectError(motion("2", "0.1", "1 2\n3 4\nMOTION\n"), "more motion values than Frames", 12);
  for (const char* bad : { "1.2.3",
         "nan",
         "NaN",
         "inf",
         "-inf",
         "infinity",
         "1e",
         "1e+",
         "--1",
         "+-1",
         "0x10",
         "1,5",
         ".",
         "-",
         "e5",
         "1e999",
         "-1e400",
         "1d0",
         "١" })
  {
    ExpectError(motion("2", "0.1", std::string("1 2\n3 ") + bad + "\n"), "bad number", 11);
  }
  ExpectError(motion("2", "0.1", "1 2\n3 1.2.3\n"),
    "bad number '1.2.3' in the motion data (frame 1, channel 1)",
    11);
  ExpectError(motion("2", "0.1", "1 2\n3 \xd9\xa1\n"), "bad number '\\xd9\\xa1'", 11);
  // Accepted spellings.
  for (const char* good : { "-0", "+1", ".5", "5.", "-.5e-3", "1E+2", "00012", "1e-300" })
  {
    BVHDocument d;
    ASSERT_EQ(Parse(motion("1", "1", std::string("0 ") + good), d), "") << good;
    EXPECT_EQ(d.Motion[1], std::stod(good)) << good;
  }
  ExpectError(motion("0", "0.1", ""), "Frames: 0, a take needs at least one frame", 8);
  ExpectError(motion("-1", "0.1", ""), "Frames: must be a positive integer, found '-1'", 8);
  ExpectError(motion("1.5", "0.1", ""), "Frames: must be a positive integer", 8);
  ExpectError(motion("99999999999", "0.1", "1 2\n"), "is too large", 8);
  ExpectError(motion("2147483647", "0.1", "1 2\n"),
    "expected 4294967294 motion values (2147483647 frames x 2 channels), found 2",
    10);
  ExpectError(motion("2", "0", "1 2 3 4"), "Frame Time: must be positive, found '0'", 9);
  ExpectError(motion("2", "-0.1", "1 2 3 4"), "Frame Time: must be positive", 9);
  ExpectError(motion("2", "nan", "1 2 3 4"), "Frame Time: bad number 'nan'", 9);
  ExpectError(motion("2", "inf", "1 2 3 4"), "Frame Time: bad number 'inf'", 9);
  ExpectError(h + "MOTION\nFrames: 2\n1 2 3 4\n", "expected 'Frame Time:'", 9);
  ExpectError(h + "MOTION\nFrame Time: 0.1\nFrames: 2\n1 2 3 4\n", "expected 'Frames:'", 8);
  ExpectError(h + "MOTION\n", "expected 'Frames:' after MOTION, found end of input", 7);
  ExpectError(h + "MOTION\nFrames:", "unexpected end of input after 'Frames:'", 8);
  ExpectError(h + "MOTION\nFrames: 1\nFrame Time:", "unexpected end of input after 'Frame Time:'");
}

TEST(BVHParser, HugeCountsFailFastWithoutAllocating)
{
  // 2^31 - 1 frames of 6 channels would be 100 GB; the input has a few bytes.
  const std::string h = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition "
                        "Zposition Xrotation Yrotation Zrotation\n}\n";
  ExpectError(h + "MOTION\nFrames: 2147483647\nFrame Time: 1\n1 2 3 4 5 6\n",
    "the input is too short for the declared Frames:");
  ExpectError(h + "MOTION\nFrames: 99999999999999999999999999\nFrame Time: 1\n1\n", "too large");
  // A declared count the data could hold, but the values are missing: reported, bounded.
  std::string many = h + "MOTION\nFrames: 100000\nFrame Time: 1\n";
  many += std::string(1200000, ' ') + "1";
  ExpectError(many, "found 1 (fewer");
}

TEST(BVHParser, DeepNestingParsesIteratively)
{
  const int depth = 100000;
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
  for (int i = 1; i < depth; ++i)
  {
    text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 1 0 0\nCHANNELS 1 Zrotation\n";
  }
  text += "End Site\n{\nOFFSET 1 0 0\n}\n";
  std::string closing;
  for (int i = 0; i < depth; ++i)
  {
    closing += "} ";
  }
  std::string balanced = text;
  for (int i = 0; i < depth; ++i)
  {
    balanced += "}\n";
  }
  std::string values;
  for (int i = 0; i < depth; ++i)
  {
    values += i == 0 ? "90 " : "0 ";
  }
  balanced += "MOTION\nFrames: 1\nFrame Time: 1\n" + values + "\n";
  BVHDocument doc;
  ASSERT_EQ(Parse(balanced, doc), "");
  ASSERT_EQ(doc.Joints.size(), static_cast<std::size_t>(depth) + 1);
  EXPECT_EQ(doc.Joints.back().Parent, depth - 1);
  EXPECT_EQ(doc.Joints.back().Name, "J99999_End");
  std::vector<Mat4> local(doc.Joints.size()), world(doc.Joints.size());
  ASSERT_TRUE(armature::SampleBVH(doc, 0, false, local));
  ASSERT_TRUE(armature::BVHLocalToWorld(doc, local, world));
  // The chain of 100000 unit offsets, turned 90 degrees at the root, points along +Y.
  EXPECT_NEAR(world.back()[3][0], 0, 1e-6);
  EXPECT_NEAR(world.back()[3][1], depth, 1e-6);
  // Unbalanced: one brace short.
  ExpectError(text + closing.substr(2) + "\nMOTION\nFrames: 1\nFrame Time: 1\n" + values,
    "MOTION inside ROOT 'J0' (unbalanced braces: 1 still open)");
  // Never closed at all.
  ExpectError(text, "unbalanced braces: 100000 still open");
}

TEST(BVHParser, BinaryGarbageIsRejected)
{
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 200; ++trial)
  {
    std::string data(static_cast<std::size_t>(rng() % 2000), '\0');
    for (char& c : data)
    {
      c = static_cast<char>(rng() & 0xff);
    }
    if (trial % 2)
    {
      data = "HIERARCHY\nROOT A\n{\n" + data; // garbage inside a valid start
    }
    const std::string e = ParseError(data);
    EXPECT_FALSE(e.empty()) << trial;
    EXPECT_EQ(e.rfind("line ", 0), 0u) << e;
    // Messages quote bytes printably and briefly.
    for (const char c : e)
    {
      EXPECT_TRUE(c >= 0x20 && c < 0x7f) << trial;
    }
    EXPECT_LT(e.size(), 400u);
  }
  // A null pointer with a size is refused; an empty one is an empty input.
  BVHDocument doc;
  EXPECT_NE(armature::ParseBVH(nullptr, 10, doc), "");
  EXPECT_NE(armature::ParseBVH(nullptr, 0, doc).find("empty input"), std::string::npos);
}

TEST(BVHParser, ReadFileErrors)
{
  BVHDocument doc;
  EXPECT_EQ(armature::ReadBVHFile("/nonexistent/dir/walk.bvh", doc),
    "cannot open file '/nonexistent/dir/walk.bvh'");
  const std::string dir = ARMATURE_TEST_DATA_DIR;
  EXPECT_EQ(armature::ReadBVHFile(dir, doc), "cannot read file '" + dir + "'");
  EXPECT_TRUE(doc.Joints.empty());
}
