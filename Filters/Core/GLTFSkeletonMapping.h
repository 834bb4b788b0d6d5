// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Maps a glTF 2.0 node hierarchy and its skins onto one Armature skeleton. VTK-free: plain
// C++17 + GLM. The glTF reader decodes the file; this file holds the decisions that make the
// skinned result equal the glTF definition
//
//   v' = sum_i w_i * jointGlobal(skin.joints[j_i]) * inverseBind(skin, j_i) * v
//
// where jointGlobal is the node's world transform (all its ancestors up to the scene root,
// joints or not) and the transform of the node that holds the skinned mesh is ignored, as the
// specification requires ("only the joint transforms are applied to the skinned mesh").
//
// Mapping
// -------
// * Skeleton joints are the nodes used as joints by any skin, plus every ancestor of those
//   nodes (non-joint ancestors such as an "Armature" or "Z_UP" node are kept as joints of
//   their own rather than folded into their children: their transform may be animated, and a
//   channel on a joint must override that joint's own T/R/S only). So PoseWorld of every joint
//   is the node's glTF world transform, and RestLocal is the node's own matrix or T*R*S.
// * Nodes that carry a mesh without a skin (RigidMesh) are joints too, with their ancestors:
//   such a mesh is rigidly attached to its node, i.e. skinned with weight 1 to the node's
//   joint, so it follows the node's animated world transform like every other vertex. Its
//   InverseBind is the inverse of its bind-pose world transform (the rule of non-joint
//   ancestors below) unless a skin uses the node too, in which case the skin's matrix wins.
// * Joints are listed in node index order. Without skins every node becomes a joint (a bare
//   node hierarchy still yields a skeleton to pose).
// * InverseBind of a skin joint is the skin's inverse bind matrix (identity when the skin has
//   none); a non-joint ancestor, which no vertex refers to, gets the inverse of its bind-pose
//   world transform (identity when that is singular).
// * A node used by several skins with different inverse bind matrices cannot be one joint of
//   the data contract (one InverseBind per joint). It gets one joint per distinct matrix: the
//   first is the node's joint, the others are siblings with the same parent and RestLocal,
//   named "<name>@skin<k>", and every animation channel on the node drives all of them
//   (NodeJoints lists them). The node's children hang under the first.
// * Joint names are the node names; an empty name becomes "node<index>", a name already taken
//   becomes "<name>.node<index>", so names are unique and non-empty.
#ifndef GLTFSkeletonMapping_h
#define GLTFSkeletonMapping_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <string>
#include <vector>

namespace armature
{

/// One glTF node, as decoded by the reader.
struct GLTFNode
{
  std::string Name;
  std::vector<int> Children; ///< node indices
  Mat4 Local = Mat4(1.0);    ///< node.matrix, or T * R * S
  bool RigidMesh = false;    ///< the node carries a mesh without a skin: it becomes a joint
};

/// One glTF skin.
struct GLTFSkin
{
  std::string Name;
  std::vector<int> Joints;       ///< node indices, in the order JOINTS_n refers to them
  std::vector<Mat4> InverseBind; ///< one per joint, or empty (identity, as glTF specifies)
};

/// The result of MapGLTFSkeleton.
struct GLTFSkeletonMapping
{
  // Skeleton inputs (see Skeleton): #J entries each.
  std::vector<std::string> Names;
  std::vector<int> Parents;
  std::vector<Mat4> RestLocal;
  std::vector<Mat4> InverseBind;
  std::vector<int> JointNode;    ///< #J: the node each joint stands for
  std::vector<bool> IsSkinJoint; ///< #J: false for non-joint ancestors, rigid mesh nodes (and
                                 ///< bare-hierarchy nodes) that no skin uses

  /// Per skin, per entry of skin.joints: the skeleton joint that JOINTS_n values map to.
  std::vector<std::vector<int>> SkinJoints;
  /// Per node: the skeleton joints that stand for it (empty when the node is not part of the
  /// skeleton, several for a node shared by skins with different inverse bind matrices).
  std::vector<std::vector<int>> NodeJoints;
};

/// Builds the skeleton of a glTF document.
///
/// Inputs:
///   nodes  all nodes of the document
///   skins  all skins (each InverseBind empty or one per joint)
/// Outputs:
///   out    the mapping (cleared first; left empty on failure)
/// Returns "" or what is wrong: a child index out of range, a node with two parents or its own
/// ancestor (cycle), a skin joint index out of range or listed twice, an inverse bind count
/// that differs from the joint count, a non-finite or singular inverse bind matrix, a node
/// matrix that is not finite and affine. Messages name the node or skin.
std::string MapGLTFSkeleton(Span<const GLTFNode> nodes,
  Span<const GLTFSkin> skins,
  GLTFSkeletonMapping& out);

/// Decodes a raw 16-float glTF matrix (column-major, as glTF stores it) into a Mat4.
Mat4 FromGLTFMatrix(const double* columnMajor);

} // namespace armature

#endif
