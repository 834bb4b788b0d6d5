// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFSkeletonMapping.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace armature;

namespace
{
GLTFNode Node(const std::string& name, std::vector<int> children, const Vec3& t = Vec3(0.0))
{
  GLTFNode n;
  n.Name = name;
  n.Children = std::move(children);
  n.Local = glm::translate(Mat4(1.0), t);
  return n;
}
} // namespace

// Scene -> Armature (non-joint) -> A -> B (non-joint) -> C; D elsewhere, Mesh unrelated.
TEST(GLTFSkeletonMapping, KeepsAncestorsAndRemapsSkinJoints)
{
  std::vector<GLTFNode> nodes = { Node("Mesh", {}),
    Node("Scene", { 2 }, Vec3(0, 0, 1)),
    Node("Armature", { 3, 6 }, Vec3(1, 0, 0)),
    Node("A", { 4 }, Vec3(0, 1, 0)),
    Node("B", { 5 }, Vec3(0, 2, 0)),
    Node("C", {}, Vec3(0, 3, 0)),
    Node("", {}) };
  GLTFSkin skin;
  skin.Joints = { 5, 3, 6 }; // C, A and the unnamed node 6: not one subtree
  GLTFSkeletonMapping m;
  ASSERT_EQ(MapGLTFSkeleton(nodes, std::vector<GLTFSkin>{ skin }, m), "");
  // Nodes 1..6 in node order; the mesh node is not part of the skeleton.
  EXPECT_EQ(m.JointNode, (std::vector<int>{ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(m.Names, (std::vector<std::string>{ "Scene", "Armature", "A", "B", "C", "node6" }));
  EXPECT_EQ(m.Parents, (std::vector<int>{ -1, 0, 1, 2, 3, 1 }));
  EXPECT_EQ(m.IsSkinJoint, (std::vector<bool>{ false, false, true, false, true, true }));
  EXPECT_EQ(m.SkinJoints[0], (std::vector<int>{ 4, 2, 5 }));
  EXPECT_TRUE(m.NodeJoints[0].empty());
  // No inverse binds in the skin: identity for skin joints; the ancestors get the inverse of
  // their bind-pose world transform.
  EXPECT_EQ(m.InverseBind[4], Mat4(1.0));
  EXPECT_EQ(m.InverseBind[3], glm::translate(Mat4(1.0), Vec3(-1, -3, -1)));
}

// A rigid prop under a non-joint node under the skeleton's root, a second rigid mesh in a
// separate subtree, and a rigid mesh on a skin joint (which keeps the skin's inverse bind).
TEST(GLTFSkeletonMapping, RigidMeshNodesAndTheirAncestorsBecomeJoints)
{
  std::vector<GLTFNode> nodes = { Node("Root", { 1 }),
    Node("Hand", { 2 }, Vec3(0, 1, 0)),
    Node("Grip", { 3 }, Vec3(0, 0, 2)),
    Node("Sword", {}, Vec3(3, 0, 0)),
    Node("World", { 5 }, Vec3(0, 0, 5)),
    Node("Lamp", {}, Vec3(0, 7, 0)),
    Node("Unused", {}) };
  nodes[3].RigidMesh = true;
  nodes[5].RigidMesh = true;
  nodes[1].RigidMesh = true;
  GLTFSkin skin;
  skin.Joints = { 0, 1 };
  skin.InverseBind = { Mat4(1.0), glm::translate(Mat4(1.0), Vec3(0, -4, 0)) };
  GLTFSkeletonMapping m;
  ASSERT_EQ(MapGLTFSkeleton(nodes, std::vector<GLTFSkin>{ skin }, m), "");
  EXPECT_EQ(m.JointNode, (std::vector<int>{ 0, 1, 2, 3, 4, 5 }));
  EXPECT_EQ(m.Parents, (std::vector<int>{ -1, 0, 1, 2, -1, 4 }));
  EXPECT_EQ(m.IsSkinJoint, (std::vector<bool>{ true, true, false, false, false, false }));
  EXPECT_TRUE(m.NodeJoints[6].empty());
  // Not skin joints: the inverse of the bind-pose world transform; Hand keeps the skin's.
  EXPECT_EQ(m.InverseBind[3], glm::translate(Mat4(1.0), Vec3(-3, -1, -2)));
  EXPECT_EQ(m.InverseBind[5], glm::translate(Mat4(1.0), Vec3(0, -7, -5)));
  EXPECT_EQ(m.InverseBind[1], glm::translate(Mat4(1.0), Vec3(0, -4, 0)));
}

TEST(GLTFSkeletonMapping, SharedNodeWithAnotherInverseBindGetsASecondJoint)
{
  std::vector<GLTFNode> nodes = { Node("Root", { 1 }), Node("Arm", {}, Vec3(0, 1, 0)) };
  GLTFSkin a, b;
  a.Joints = { 0, 1 };
  a.InverseBind = { Mat4(1.0), glm::translate(Mat4(1.0), Vec3(0, -1, 0)) };
  b.Joints = { 1, 0 };
  b.InverseBind = { glm::translate(Mat4(1.0), Vec3(0, -2, 0)), Mat4(1.0) };
  GLTFSkeletonMapping m;
  ASSERT_EQ(MapGLTFSkeleton(nodes, std::vector<GLTFSkin>{ a, b }, m), "");
  ASSERT_EQ(m.Names.size(), 3u);
  EXPECT_EQ(m.Names[2], "Arm@skin1");
  EXPECT_EQ(m.Parents[2], 0);
  EXPECT_EQ(m.RestLocal[2], m.RestLocal[1]);
  EXPECT_EQ(m.SkinJoints[0], (std::vector<int>{ 0, 1 }));
  EXPECT_EQ(m.SkinJoints[1], (std::vector<int>{ 2, 0 })); // Root's matrix is shared
  EXPECT_EQ(m.NodeJoints[1], (std::vector<int>{ 1, 2 }));
}

TEST(GLTFSkeletonMapping, UniqueNamesAndBareHierarchy)
{
  std::vector<GLTFNode> nodes = { Node("x", { 1 }), Node("x", {}), Node("", {}) };
  GLTFSkeletonMapping m;
  ASSERT_EQ(MapGLTFSkeleton(nodes, std::vector<GLTFSkin>{}, m), "");
  EXPECT_EQ(m.Names, (std::vector<std::string>{ "x", "x.node1", "node2" }));
  EXPECT_EQ(m.IsSkinJoint, (std::vector<bool>{ false, false, false }));
}

TEST(GLTFSkeletonMapping, Errors)
{
  auto error = [](std::vector<GLTFNode> nodes, std::vector<GLTFSkin> skins)
  {
    GLTFSkeletonMapping m;
    const std::string e = MapGLTFSkeleton(nodes, skins, m);
    EXPECT_TRUE(m.Names.empty());
    return e;
  };
  GLTFSkin skin;
  skin.Joints = { 0 };
  EXPECT_EQ(
    error({ Node("a", { 3 }) }, {}), "node 0 ('a') has child index 3 but the file has 1 nodes");
  EXPECT_EQ(error({ Node("a", { 0 }) }, {}), "node 0 ('a') lists itself as its child");
  EXPECT_EQ(error({ Node("a", { 2 }), Node("b", { 2 }), Node("c", {}) }, {}),
    "node 2 ('c') has two parents (node 0 ('a') and node 1 ('b'))");
  EXPECT_NE(error({ Node("a", { 1 }), Node("b", { 0 }) }, {}).find("cycle"), std::string::npos);
  skin.Joints = { 0, 7 };
  EXPECT_EQ(
    error({ Node("a", {}) }, { skin }), "skin 0 joint 1 is node 7 but the file has 1 nodes");
  skin.Joints = { 0, 0 };
  EXPECT_EQ(error({ Node("a", {}) }, { skin }), "skin 0 lists node 0 ('a') twice");
  skin.Joints = { 0 };
  skin.InverseBind = { Mat4(1.0), Mat4(1.0) };
  EXPECT_EQ(error({ Node("a", {}) }, { skin }), "skin 0 has 2 inverse bind matrices for 1 joints");
  skin.InverseBind = { Mat4(0.0) };
  EXPECT_NE(
    error({ Node("a", {}) }, { skin }).find("inverse bind matrix 0 of skin 0"), std::string::npos);
  GLTFNode nan = Node("n", {});
  nan.Local[3][0] = std::nan("");
  EXPECT_NE(error({ nan }, {}).find("node 0 ('n') has a transform that"), std::string::npos);
  skin = GLTFSkin();
  EXPECT_EQ(error({ Node("a", {}) }, { skin }), "skin 0 has no joints");
}

TEST(GLTFSkeletonMapping, ColumnMajorMatrices)
{
  double m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1 };
  const Mat4 a = FromGLTFMatrix(m);
  EXPECT_EQ(a[3][0], 5);
  EXPECT_EQ(a[3][1], 6);
  EXPECT_EQ(a[3][2], 7);
}
