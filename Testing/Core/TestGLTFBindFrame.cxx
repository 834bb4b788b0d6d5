// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFBindFrame.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace armature;

namespace
{
GLTFNode Node(const std::string& name, std::vector<int> children, const Mat4& local)
{
  GLTFNode n;
  n.Name = name;
  n.Children = std::move(children);
  n.Local = local;
  return n;
}

Mat4 T(double x, double y, double z)
{
  return glm::translate(Mat4(1.0), Vec3(x, y, z));
}

// glTF's Z_UP node of a Collada export: -90 degrees about x (z up becomes y up).
Mat4 ZUp()
{
  return glm::rotate(Mat4(1.0), glm::radians(-90.0), Vec3(1, 0, 0));
}

double MaxDifference(const Mat4& a, const Mat4& b)
{
  double d = 0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      d = std::max(d, std::abs(a[c][r] - b[c][r]));
    }
  }
  return d;
}

// Z_UP (node 0) -> Armature (1, scale 2) -> hips (2, up 1 in z) -> spine (3, up 0.5); the mesh
// was modelled in the Z-up space below Z_UP and the Armature: its inverse binds are those of
// the joints' transforms below Z_UP, without it.
struct Rig
{
  std::vector<GLTFNode> Nodes;
  GLTFSkin Skin;
  Rig()
  {
    const Mat4 armature = glm::scale(Mat4(1.0), Vec3(2.0));
    Nodes = { Node("Z_UP", { 1 }, ZUp()),
      Node("Armature", { 2 }, armature),
      Node("hips", { 3 }, T(0, 0, 1)),
      Node("spine", {}, T(0, 0, 0.5)) };
    Skin.Joints = { 3, 2 }; // the child first: the top joint is found by depth
    Skin.InverseBind = { glm::inverse(armature * T(0, 0, 1.5)),
      glm::inverse(armature * T(0, 0, 1)) };
  }
};
} // namespace

// The frame is what lies above the bind space: Z_UP's rotation, whichever joint gives it.
TEST(GLTFBindFrame, FrameIsTheTransformAboveTheBindSpace)
{
  Rig rig;
  const auto frames = ComputeGLTFBindFrames(rig.Nodes, std::vector<GLTFSkin>{ rig.Skin });
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_LT(MaxDifference(frames[0].Frame, ZUp()), 1e-12);
  EXPECT_LT(frames[0].Deviation, 1e-12);
}

// Rebased, the skin gives the identity Skinning at rest and the same skinned points.
TEST(GLTFBindFrame, RebasedSkinIsIdentityAtRestAndSkinsTheSame)
{
  Rig rig;
  std::vector<GLTFSkin> skins{ rig.Skin };
  const auto frames = ComputeGLTFBindFrames(rig.Nodes, skins);
  RebaseGLTFSkins(skins, frames);
  const Mat4 world[2] = { ZUp() * rig.Nodes[1].Local * T(0, 0, 1) * T(0, 0, 0.5),
    ZUp() * rig.Nodes[1].Local * T(0, 0, 1) };
  const glm::dvec4 v(0.3, -0.2, 2.9, 1.0); // a bind-space vertex
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_LT(MaxDifference(world[k] * skins[0].InverseBind[k], Mat4(1.0)), 1e-12);
    // A posed joint: the rebased skin moves B v where the original moved v.
    const Mat4 posed = world[k] * glm::rotate(Mat4(1.0), 0.7, Vec3(0, 1, 0));
    const glm::dvec4 original = posed * rig.Skin.InverseBind[k] * v;
    const glm::dvec4 rebased = posed * skins[0].InverseBind[k] * (frames[0].Frame * v);
    EXPECT_LT(glm::length(original - rebased), 1e-12);
  }
}

// A rest pose that is not the bind pose: the top joint decides, the deviation says so.
TEST(GLTFBindFrame, TopJointDecidesWhenTheRestPoseIsNotTheBindPose)
{
  Rig rig;
  rig.Nodes[3].Local = T(0, 0, 0.5) * glm::rotate(Mat4(1.0), 1.0, Vec3(1, 0, 0));
  const auto frames = ComputeGLTFBindFrames(rig.Nodes, std::vector<GLTFSkin>{ rig.Skin });
  EXPECT_LT(MaxDifference(frames[0].Frame, ZUp()), 1e-12);
  EXPECT_GT(frames[0].Deviation, 0.1);
}

// No inverse binds (identity): the frame is the top joint's world transform, and rebasing
// fills the inverse binds in; an identity frame leaves a skin as it is.
TEST(GLTFBindFrame, MissingInverseBindsAndIdentityFrames)
{
  std::vector<GLTFNode> nodes = {
    Node("root", { 1 }, T(1, 2, 3)), Node("tip", {}, T(0, 1, 0)), Node("solo", {}, T(1, 3, 3))
  };
  GLTFSkin lifted, plain;
  lifted.Joints = { 0, 1 };
  plain.Joints = { 2 }; // its bind pose is its rest pose: an identity frame
  plain.InverseBind = { glm::inverse(T(1, 3, 3)) };
  std::vector<GLTFSkin> skins{ lifted, plain };
  const auto frames = ComputeGLTFBindFrames(nodes, skins);
  EXPECT_EQ(frames[0].Frame, T(1, 2, 3));
  EXPECT_EQ(frames[1].Frame, Mat4(1.0));
  RebaseGLTFSkins(skins, frames);
  ASSERT_EQ(skins[0].InverseBind.size(), 2u);
  EXPECT_LT(MaxDifference(skins[0].InverseBind[0], glm::inverse(T(1, 2, 3))), 1e-12);
  EXPECT_EQ(skins[1].InverseBind, plain.InverseBind);
}

// A joint scaled to zero at rest gives no usable frame: the identity, never a NaN.
TEST(GLTFBindFrame, SingularFrameFallsBackToIdentity)
{
  std::vector<GLTFNode> nodes = { Node("flat", {}, glm::scale(Mat4(1.0), Vec3(0.0))) };
  GLTFSkin skin;
  skin.Joints = { 0 };
  const auto frames = ComputeGLTFBindFrames(nodes, std::vector<GLTFSkin>{ skin, GLTFSkin() });
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].Frame, Mat4(1.0));
  EXPECT_EQ(frames[1].Frame, Mat4(1.0)); // a skin without joints
}

// Skins sharing a node (here through a third one) take the first one's frame, so a node they
// share with one inverse bind matrix keeps one matrix once rebased; a separate character does
// not.
TEST(GLTFBindFrame, SkinsSharingANodeShareTheFrame)
{
  std::vector<GLTFNode> nodes = { Node("a", { 1 }, T(1, 0, 0)),
    Node("b", { 2 }, T(0, 1, 0)),
    Node("c", {}, T(0, 0, 1)),
    Node("other", {}, T(5, 5, 5)) };
  GLTFSkin first, second, bridge, apart;
  first.Joints = { 0 };
  second.Joints = { 2 };
  bridge.Joints = { 2, 0 };
  apart.Joints = { 3 };
  std::vector<GLTFSkin> skins{ first, second, bridge, apart };
  const auto frames = ComputeGLTFBindFrames(nodes, skins);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].Frame, T(1, 0, 0));
  EXPECT_EQ(frames[1].Frame, T(1, 0, 0)); // its own top joint would give T(1, 1, 1)
  EXPECT_EQ(frames[2].Frame, T(1, 0, 0));
  EXPECT_EQ(frames[3].Frame, T(5, 5, 5));
  EXPECT_GT(frames[1].Deviation, 0.5);
  RebaseGLTFSkins(skins, frames);
  EXPECT_EQ(skins[1].InverseBind[0], skins[2].InverseBind[0]); // node c, one matrix
}
