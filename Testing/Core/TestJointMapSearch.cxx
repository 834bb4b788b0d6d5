// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// FindJointMap on random humanoids built with known parts: in several naming conventions
// (CMU/BVH, Mixamo, Blender rigify, none at all), with or without clavicles, hip joints at the
// hips' position, toes, fingers, end markers, extra spine and neck joints, joints stored in a
// random order, turned and scaled. The oracle is the construction: each joint records its
// part, and the map must pair parts with the same parts.
#include "BVHParser.h"
#include "JointMapSearch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace armature;

namespace
{

enum class Names
{
  CMU,
  Mixamo,
  Rigify,
  None
};

struct Options
{
  Names Convention = Names::CMU;
  int SpineJoints = 2; // between hips and chest
  int NeckJoints = 1;  // between the neck's first joint and the head
  bool Clavicles = true;
  bool HipJoints = false; // CMU-style LHipJoint at the hips' position
  bool StillLowerBack = false;
  bool Toes = true;
  int Fingers = 2; // finger chains per hand (0: none)
  bool EndMarkers = true;
  bool RootAboveHips = false;
  double Scale = 1.0;
  double YawDegrees = 0.0;  // the whole body turned about +Y
  unsigned ShuffleSeed = 0; // the order the joints are stored in (0: from the builder's rng)
};

struct Humanoid
{
  Skeleton S;
  std::vector<std::string> Part; // "" for joints no map should pair
};

class Builder
{
public:
  Builder(const Options& o, std::mt19937& rng)
    : O(o)
    , Rng(rng)
    , Salt(std::uniform_int_distribution<int>(0, 1 << 30)(rng))
  {
  }

  Humanoid Build()
  {
    std::uniform_real_distribution<double> u(0.8, 1.25);
    int top = -1;
    if (O.RootAboveHips)
    {
      top = this->Add(-1, { 0, 0, 0 }, Name("root", "Root", "root", 0), "");
    }
    const int hips = this->Add(
      top, { 0, O.RootAboveHips ? 1.0 * u(Rng) : 1.0, 0 }, Name("hips", "Hips", "hips", 0), "hips");
    for (int side = 0; side < 2; ++side)
    {
      const double s = side == 0 ? 1.0 : -1.0; // +X is the left
      int parent = hips;
      if (O.HipJoints)
      {
        parent = this->Add(parent, { 0, 0, 0 }, Name("hipjoint", "HipJoint", "pelvis", side), "");
      }
      const int upper = this->Add(parent,
        { s * 0.1 * u(Rng), -0.05 * u(Rng), 0 },
        Name("upleg", "UpLeg", "thigh", side),
        Side(side) + " leg upper");
      const int lower = this->Add(upper,
        { s * 0.02, -0.45 * u(Rng), 0.01 },
        Name("leg", "Leg", "shin", side),
        Side(side) + " leg lower");
      const int foot = this->Add(lower,
        { 0, -0.42 * u(Rng), -0.02 },
        Name("foot", "Foot", "foot", side),
        Side(side) + " leg foot");
      int last = foot;
      if (O.Toes)
      {
        last = this->Add(foot,
          { 0, -0.06, 0.12 * u(Rng) },
          Name("toe", "ToeBase", "toe", side),
          Side(side) + " leg toe");
      }
      this->End(last, { 0, 0, 0.05 });
    }
    int parent = hips;
    for (int i = 0; i < O.SpineJoints; ++i)
    {
      const bool still = i == 0 && O.StillLowerBack;
      parent = this->Add(
        parent, { 0, still ? 0.0 : 0.12 * u(Rng), 0.0 }, Name("spine", "Spine", "spine", 0, i), "");
    }
    const int chest =
      this->Add(parent, { 0, 0.15 * u(Rng), 0 }, Name("chest", "Chest", "chest", 0), "chest");
    int neck = this->Add(chest, { 0, 0.12 * u(Rng), 0 }, Name("neck", "Neck", "neck", 0), "neck");
    for (int i = 0; i < O.NeckJoints; ++i)
    {
      neck = this->Add(neck, { 0, 0.05 * u(Rng), 0 }, Name("neck", "Neck", "neck", 0, i + 1), "");
    }
    const int head =
      this->Add(neck, { 0, 0.08 * u(Rng), 0.01 }, Name("head", "Head", "head", 0), "head");
    this->End(head, { 0, 0.2, 0 });
    for (int side = 0; side < 2; ++side)
    {
      const double s = side == 0 ? 1.0 : -1.0;
      int p = chest;
      if (O.Clavicles)
      {
        p = this->Add(p,
          { s * 0.03, 0.1, 0 },
          Name("shoulder", "Shoulder", "shoulder", side),
          Side(side) + " arm clavicle");
      }
      const int upper = this->Add(p,
        { s * 0.15 * u(Rng), 0.02, 0 },
        Name("arm", "Arm", "upper_arm", side),
        Side(side) + " arm upper");
      const int lower = this->Add(upper,
        { s * 0.28 * u(Rng), 0, 0 },
        Name("forearm", "ForeArm", "forearm", side),
        Side(side) + " arm lower");
      const int hand = this->Add(lower,
        { s * 0.26 * u(Rng), 0, 0 },
        Name("hand", "Hand", "hand", side),
        Side(side) + " arm hand");
      for (int f = 0; f < O.Fingers; ++f)
      {
        int q = hand;
        for (int k = 0; k < 3; ++k)
        {
          q = this->Add(q,
            { s * 0.03, 0, 0.02 * (f - 1) },
            Name("finger", "HandIndex", "finger", side, 10 * f + k),
            "");
        }
        this->End(q, { s * 0.02, 0, 0 });
      }
    }
    return this->Shuffled();
  }

private:
  int Add(int parent, Vec3 offset, const std::string& name, const std::string& part)
  {
    const double yaw = O.YawDegrees * M_PI / 180.0;
    if (parent < 0)
    {
      offset = Vec3(std::cos(yaw) * offset.x + std::sin(yaw) * offset.z,
        offset.y,
        -std::sin(yaw) * offset.x + std::cos(yaw) * offset.z);
    }
    Mat4 m(1.0);
    m[3] = glm::dvec4(O.Scale * offset, 1.0);
    if (parent < 0)
    {
      m = m * glm::dmat4(glm::angleAxis(yaw, Vec3(0, 1, 0)));
    }
    H.S.Names.push_back(name);
    H.S.Parents.push_back(parent);
    H.S.RestLocal.push_back(m);
    H.Part.push_back(part);
    return static_cast<int>(H.S.Names.size()) - 1;
  }

  void End(int parent, const Vec3& offset)
  {
    if (O.EndMarkers)
    {
      this->Add(parent, offset, H.S.Names[parent] + "_End", "");
    }
  }

  static std::string Side(int side) { return side == 0 ? "left" : "right"; }

  std::string Name(const char* cmuLower,
    const char* cmu,
    const char* rigify,
    int side,
    int index = -1)
  {
    const bool sided = std::string(cmu) != "Hips" && std::string(cmuLower) != "spine" &&
      std::string(cmuLower) != "chest" && std::string(cmuLower) != "neck" &&
      std::string(cmuLower) != "head" && std::string(cmuLower) != "root";
    const std::string number = index < 0 ? "" : std::to_string(index);
    switch (O.Convention)
    {
      case Names::CMU:
        return (sided ? (side == 0 ? "Left" : "Right") : "") + std::string(cmu) + number;
      case Names::Mixamo:
        return "mixamorig:" + (sided ? std::string(side == 0 ? "Left" : "Right") : "") + cmu +
          number;
      case Names::Rigify:
        return std::string(rigify) + (index < 0 ? "" : "." + std::to_string(100 + index)) +
          (sided ? (side == 0 ? ".L" : ".R") : "");
      case Names::None:
      default:
        // Meaningless and different for every skeleton built.
        return "j" + std::to_string(Salt) + "_" + std::to_string(Counter++);
    }
  }

  // The same skeleton with its joints stored in a random order (parents after children too).
  Humanoid Shuffled()
  {
    const std::size_t n = H.S.Names.size();
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937 own(O.ShuffleSeed);
    std::shuffle(perm.begin(), perm.end(), O.ShuffleSeed ? own : Rng);
    std::vector<int> where(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      where[perm[i]] = static_cast<int>(i);
    }
    Humanoid out;
    out.S.Names.resize(n);
    out.S.Parents.resize(n);
    out.S.RestLocal.resize(n);
    out.Part.resize(n);
    for (std::size_t j = 0; j < n; ++j)
    {
      const int k = where[j];
      out.S.Names[k] = H.S.Names[j];
      out.S.Parents[k] = H.S.Parents[j] < 0 ? -1 : where[H.S.Parents[j]];
      out.S.RestLocal[k] = H.S.RestLocal[j];
      out.Part[k] = H.Part[j];
    }
    EXPECT_EQ(out.S.Finalize(), "");
    return out;
  }

  Options O;
  std::mt19937& Rng;
  int Salt;
  Humanoid H;
  int Counter = 0;
};

// Every target joint with a part is paired with the source joint of the same part (when the
// source has that part), and nothing is paired with a joint of another part.
void ExpectPartsPaired(const Humanoid& src,
  const Humanoid& tgt,
  const JointMap& map,
  const std::string& what)
{
  std::map<std::string, int> sourceByPart;
  for (std::size_t j = 0; j < src.Part.size(); ++j)
  {
    if (!src.Part[j].empty())
    {
      sourceByPart[src.Part[j]] = static_cast<int>(j);
    }
  }
  std::map<int, int> pairs;
  for (const JointMapPair& p : map.Pairs)
  {
    EXPECT_TRUE(pairs.emplace(p.Target, p.Source).second) << what << ": target paired twice";
  }
  for (std::size_t t = 0; t < tgt.Part.size(); ++t)
  {
    const std::string& part = tgt.Part[t];
    const auto it = pairs.find(static_cast<int>(t));
    if (part.empty())
    {
      continue; // spine, neck interior, fingers: checked elsewhere
    }
    const auto s = sourceByPart.find(part);
    if (s == sourceByPart.end())
    {
      continue;
    }
    ASSERT_NE(it, pairs.end()) << what << ": " << part << " (" << tgt.S.Names[t]
                               << ") is not mapped";
    EXPECT_EQ(src.Part[it->second], part)
      << what << ": target " << tgt.S.Names[t] << " (" << part << ") mapped to "
      << src.S.Names[it->second] << " (" << src.Part[it->second] << ")";
  }
  for (const auto& p : pairs)
  {
    const std::string& sp = src.Part[p.second];
    const std::string& tp = tgt.Part[p.first];
    if (!sp.empty() && !tp.empty())
    {
      EXPECT_EQ(sp, tp) << what << ": " << src.S.Names[p.second] << " -> " << tgt.S.Names[p.first];
    }
    EXPECT_FALSE(tgt.S.Names[p.first].find("_End") != std::string::npos) << what;
    EXPECT_FALSE(src.S.Names[p.second].find("_End") != std::string::npos) << what;
  }
}

// The builder's hips stand straight below the chest: the hip height is the hips' height
// above the lowest leg joint (a toe or a foot; end markers lie at their joint's height).
double HipHeight(const Humanoid& h)
{
  double hips = 0.0, lowest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < h.S.size(); ++j)
  {
    const double y = glm::inverse(h.S.InverseBind[j])[3][1];
    if (h.Part[j] == "hips")
    {
      hips = y;
    }
    if (h.Part[j].find(" leg ") != std::string::npos)
    {
      lowest = std::min(lowest, y);
    }
  }
  return hips - lowest;
}

Options RandomOptions(std::mt19937& rng)
{
  std::uniform_int_distribution<int> coin(0, 1), spine(1, 4), neck(0, 2), fingers(0, 5),
    names(0, 3);
  Options o;
  o.Convention = static_cast<Names>(names(rng));
  o.SpineJoints = spine(rng);
  o.NeckJoints = neck(rng);
  o.Clavicles = coin(rng) != 0;
  o.HipJoints = coin(rng) != 0;
  o.StillLowerBack = coin(rng) != 0;
  o.Toes = coin(rng) != 0;
  o.Fingers = fingers(rng);
  if (o.Fingers == 1)
  {
    o.Fingers = 0; // one finger chain makes the hand's end ambiguous: not a humanoid hand
  }
  o.EndMarkers = coin(rng) != 0;
  o.RootAboveHips = coin(rng) != 0;
  o.Scale = std::uniform_real_distribution<double>(0.01, 100.0)(rng);
  o.YawDegrees = std::uniform_real_distribution<double>(-170.0, 170.0)(rng);
  if (o.Convention == Names::None && !o.Toes)
  {
    o.YawDegrees = 0.0; // nothing tells left from right but glTF's +X convention
  }
  return o;
}

} // namespace

TEST(JointMapSearch, RandomHumanoidsOfDifferentConventions)
{
  std::mt19937 rng(20261222);
  for (int trial = 0; trial < 300; ++trial)
  {
    Options so = RandomOptions(rng), to = RandomOptions(rng);
    if (so.Convention == to.Convention && so.Convention != Names::None)
    {
      to.Convention = Names::None; // the same names take the by-name way: tested below
      if (!to.Toes)
      {
        to.YawDegrees = 0.0; // as RandomOptions does for unnamed skeletons without toes
      }
    }
    Humanoid src = Builder(so, rng).Build();
    Humanoid tgt = Builder(to, rng).Build();
    JointMap map;
    const std::string what = "trial " + std::to_string(trial);
    ASSERT_EQ(FindJointMap(src.S, tgt.S, map), "") << what;
    ExpectPartsPaired(src, tgt, map, what);
    // Hip heights: the hips' height above the lowest toe or foot, in each one's units.
    EXPECT_GT(map.SourceHipHeight, 0.0) << what;
    EXPECT_NEAR(map.SourceHipHeight, HipHeight(src), 1e-9 * so.Scale) << what;
    EXPECT_NEAR(map.TargetHipHeight, HipHeight(tgt), 1e-9 * to.Scale) << what;
    // Facing: both built facing +Z, then turned.
    double yaw = to.YawDegrees - so.YawDegrees;
    yaw = std::remainder(yaw, 360.0);
    EXPECT_NEAR(std::remainder(map.FacingYawDegrees - yaw, 360.0), 0.0, 1e-6) << what;
  }
}

TEST(JointMapSearch, IdenticalPartsMapOneToOne)
{
  // The same build, renamed (no names at all) and reordered: every joint, spine and neck
  // interior included, maps to its original.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    Options o = RandomOptions(rng);
    o.Convention = Names::CMU;
    o.Fingers = 0;
    if (!o.Toes)
    {
      o.YawDegrees = 0.0; // the unnamed copy has nothing but +X to tell its left
    }
    std::mt19937 a(trial), b(trial);
    o.ShuffleSeed = 1000 + trial;
    Humanoid src = Builder(o, a).Build();
    o.Convention = Names::None;
    o.ShuffleSeed = 2000 + trial; // stored in another order
    Humanoid tgt = Builder(o, b).Build();
    JointMap map;
    ASSERT_EQ(FindJointMap(src.S, tgt.S, map), "");
    // Same construction, same random lengths: the joints match by rest position.
    for (const JointMapPair& p : map.Pairs)
    {
      const Vec3 ps = Vec3(glm::inverse(src.S.InverseBind[p.Source])[3]);
      const Vec3 pt = Vec3(glm::inverse(tgt.S.InverseBind[p.Target])[3]);
      EXPECT_NEAR(glm::length(ps - pt), 0.0, 1e-9 * o.Scale)
        << src.S.Names[p.Source] << " -> " << tgt.S.Names[p.Target] << " (" << p.Reason << ")";
    }
    int spineMapped = 0;
    for (const JointMapPair& p : map.Pairs)
    {
      spineMapped += p.Reason == "spine" ? 1 : 0;
    }
    EXPECT_EQ(spineMapped, o.SpineJoints) << "trial " << trial;
  }
}

TEST(JointMapSearch, SameNamesMapByName)
{
  std::mt19937 rng(3);
  Options o;
  o.Convention = Names::Mixamo;
  Humanoid src = Builder(o, rng).Build();
  // The same names without the namespace, in another case, reordered.
  Humanoid tgt = Builder(o, rng).Build();
  for (std::string& n : tgt.S.Names)
  {
    n = n.substr(n.find(':') + 1);
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::toupper(c); });
  }
  JointMap map;
  ASSERT_EQ(FindJointMap(src.S, tgt.S, map), "");
  EXPECT_TRUE(map.ByName);
  for (const JointMapPair& p : map.Pairs)
  {
    EXPECT_EQ(CanonicalJointName(src.S.Names[p.Source]), CanonicalJointName(tgt.S.Names[p.Target]));
  }
  EXPECT_GE(map.Pairs.size(), src.S.size() - 8); // all but the end markers
}

TEST(JointMapSearch, NameSides)
{
  for (const char* left : { "LeftArm",
         "mixamorig:LeftUpLeg",
         "upper_arm.L",
         "leg_joint_L_1",
         "LHipJoint",
         "lShldr",
         "Bip01 L Thigh",
         "b_LeftLeg01_015",
         "hand_l",
         "leftfoot" })
  {
    EXPECT_EQ(JointNameSide(left), -1) << left;
  }
  for (const char* right :
    { "RightArm", "forearm.R", "arm_joint_R_2", "RThumb", "rShin", "Bip01 R Foot", "foot_r" })
  {
    EXPECT_EQ(JointNameSide(right), 1) << right;
  }
  for (const char* none : { "Hips", "Spine1", "neck_joint_1", "torso_joint_2", "Head", "Ribs" })
  {
    EXPECT_EQ(JointNameSide(none), 0) << none;
  }
  EXPECT_EQ(CanonicalJointName("mixamorig:Left_Up-Leg.001"), "leftupleg001");
}

TEST(JointMapSearch, CMUWalkOntoItselfRenamed)
{
  BVHDocument doc;
  ASSERT_EQ(ReadBVHFile(ARMATURE_TEST_DATA_DIR "/walk.bvh", doc), "");
  Skeleton src;
  for (std::size_t j = 0; j < doc.Joints.size(); ++j)
  {
    src.Names.push_back(doc.Joints[j].Name);
    src.Parents.push_back(doc.Joints[j].Parent);
    src.RestLocal.push_back(BVHRestLocalTransform(doc, static_cast<int>(j)));
  }
  ASSERT_EQ(src.Finalize(), "");
  Skeleton tgt = src;
  for (std::size_t j = 0; j < tgt.size(); ++j)
  {
    // Sides kept in a convention of another kind, the rest of the name dropped.
    const int side = JointNameSide(src.Names[j]);
    // End Sites stay recognisable, as they would through any converter.
    const bool end =
      src.Names[j].size() > 4 && src.Names[j].substr(src.Names[j].size() - 4) == "_End";
    tgt.Names[j] = "bone" + std::to_string(j) +
      (side < 0      ? ".L"
          : side > 0 ? ".R"
                     : "") +
      (end ? "_end" : "");
  }
  JointMap map;
  ASSERT_EQ(FindJointMap(src, tgt, map), "");
  EXPECT_FALSE(map.ByName);
  std::map<std::string, std::string> got;
  for (const JointMapPair& p : map.Pairs)
  {
    EXPECT_EQ(p.Source, p.Target) << src.Names[p.Source] << " -> " << tgt.Names[p.Target];
    got[src.Names[p.Source]] = p.Reason;
  }
  // What a person would map on a CMU skeleton.
  for (const char* name : { "Hips",
         "LowerBack",
         "Spine",
         "Spine1",
         "Neck",
         "Head",
         "LeftUpLeg",
         "LeftLeg",
         "LeftFoot",
         "LeftToeBase",
         "RightUpLeg",
         "RightLeg",
         "RightFoot",
         "RightToeBase",
         "LeftShoulder",
         "LeftArm",
         "LeftForeArm",
         "LeftHand",
         "RightShoulder",
         "RightArm",
         "RightForeArm",
         "RightHand" })
  {
    EXPECT_EQ(got.count(name), 1u) << name << " is not mapped";
  }
  EXPECT_EQ(got["LeftArm"], "left arm upper");
  EXPECT_EQ(got["RightFoot"], "right leg foot");
  EXPECT_NEAR(map.FacingYawDegrees, 0.0, 1e-9);
  EXPECT_NEAR(map.SourceHipHeight, map.TargetHipHeight, 1e-12);
}

TEST(JointMapSearch, NoBodyIsAnError)
{
  Skeleton chain;
  for (int j = 0; j < 4; ++j)
  {
    chain.Names.push_back("j" + std::to_string(j));
    chain.Parents.push_back(j - 1);
    Mat4 m(1.0);
    m[3] = glm::dvec4(0, 1, 0, 1);
    chain.RestLocal.push_back(m);
  }
  ASSERT_EQ(chain.Finalize(), "");
  std::mt19937 rng(1);
  Options o;
  o.Convention = Names::None;
  Humanoid body = Builder(o, rng).Build();
  JointMap map;
  const std::string e1 = FindJointMap(chain, body.S, map);
  EXPECT_NE(e1.find("source skeleton: no hips"), std::string::npos) << e1;
  const std::string e2 = FindJointMap(body.S, chain, map);
  EXPECT_NE(e2.find("target skeleton: no hips"), std::string::npos) << e2;
}
