// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The frame a glTF skin's bind-pose mesh is drawn in. VTK-free: plain C++17 + GLM.
//
// glTF stores a skinned mesh's vertices in the skin's bind space, and only the skinned result
//
//   v' = sum_i w_i * jointGlobal(j_i) * inverseBind(j_i) * v
//
// is placed in the scene. With the node transforms at rest, jointGlobal(j) * inverseBind(j) is
// one transform B for every joint of a skin when the rest pose is the bind pose (the usual
// case): the map from bind space to the scene, which holds every transform above the joints
// (a "Z_UP" node, an armature's scale) that the mesh node's own, ignored, transform need not
// repeat. Drawn as stored, the bind-pose mesh is off the skeleton by B (RiggedFigure: Z up
// while the skeleton is Y up).
//
// Rebasing a skin onto B puts the mesh where the skeleton is: the vertices become B * v (and
// directions B's linear part) and every inverse bind matrix inverseBind(j) * B^-1, so the
// skinned result is the same and, at rest, the data contract's Skinning is the identity
// (M_ia = M_id): the bind-pose mesh and the skeleton at rest overlay.
//
// When the rest pose is not the bind pose the joints disagree on B; the skin's top joint (the
// one nearest the scene root, the first in skin order among equals) decides, so the character
// stands where its root is. Skins that share a node are one character and take the frame of
// the first of them (a node they share with one inverse bind matrix stays one joint). A B that
// is not finite and invertible is replaced by the identity.
#ifndef GLTFBindFrame_h
#define GLTFBindFrame_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "GLTFSkeletonMapping.h"

#include <vector>

namespace armature
{

/// One skin's bind frame.
struct GLTFBindFrame
{
  Mat4 Frame = Mat4(1.0); ///< B: bind space -> scene, from the skin's top joint
  /// Largest entry of |jointGlobal(j) * inverseBind(j) - B| over the skin's joints: 0 up to
  /// rounding when the rest pose is the bind pose (and the skin's group agrees on B).
  double Deviation = 0.0;
};

/// The bind frame of every skin.
///
/// Inputs:
///   nodes  all nodes, a valid hierarchy (MapGLTFSkeleton accepted them)
///   skins  all skins, valid (each InverseBind empty or one per joint, joints in range)
/// Outputs: one GLTFBindFrame per skin; skins sharing a node (directly or through other skins)
/// have the same Frame.
/// Returns one GLTFBindFrame per skin (identity for a skin without joints).
std::vector<GLTFBindFrame> ComputeGLTFBindFrames(Span<const GLTFNode> nodes,
  Span<const GLTFSkin> skins);

/// Rebases each skin onto its frame: InverseBind[k] becomes InverseBind[k] * frames[s]^-1
/// (an empty InverseBind is the identity first). frames has one entry per skin.
void RebaseGLTFSkins(std::vector<GLTFSkin>& skins, const std::vector<GLTFBindFrame>& frames);

} // namespace armature

#endif
