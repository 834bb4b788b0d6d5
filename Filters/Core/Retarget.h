// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Retargeting by joint name: a source skeleton's pose (e.g. a BVH take) drives a target
// skeleton (e.g. a glTF character) with other joint names, other bone lengths and other rest
// orientations of its joint frames. Rotations only (plus, optionally, the root's displacement).
// VTK-free: plain C++17 + GLM.
//
// Notation (all rotations are unit quaternions; "world" is each skeleton's model space):
//   rs_j, rt_j   rest local rotations of source / target joint j (from RestLocal)
//   As_j, At_j   rest world rotations:  A_j = A_parent(j) * r_j   (A = identity above a root)
//   qs_j         posed local rotation of source joint j (from its PoseLocal)
//   Ps_j, Pt_j   posed world rotations: P_j = P_parent(j) * q_j
//   W            SourceToTarget: the rotation taking source world axes to target world axes
//                (identity when both are Y-up and face the same way)
//
// For a target joint t driven by source joint s (a mapping pair s -> t), the source's world
// rotation away from its rest pose, D = Ps_s * As_s^-1, is applied to the target's rest world
// rotation in the same world axes:
//
//   Pt_t = (W * D * W^-1) * At_t = W * Ps_s * As_s^-1 * W^-1 * At_t
//
// and the target local rotation is what produces it below the target parent's posed rotation:
//
//   qt_t = Pt_parent(t)^-1 * Pt_t
//
// The correction At_t / As_s^-1 is what makes differing rest orientations work: a BVH joint
// frame is usually aligned with the world at rest (As = identity), a glTF joint frame with its
// bone (At != identity), and the same physical motion must give each its own local rotation.
// When the parents are mapped to each other as well (and W = identity), the formula reduces to
// a change of frame of the source's local delta:
//
//   qt_t = C * (qs_s * rs_s^-1) * C^-1 * rt_t,   C = At_parent(t)^-1 * As_parent(s)
//
// Target joints without a source keep their rest local rotation (qt = rt), so a target chain
// with extra joints between two mapped ones (a twist bone) follows correctly. Translations and
// scales of the target stay at their rest values (bone lengths are the target's), except for
// root motion: with RootTranslationScale k != 0, when source ROOT r drives target joint t, the
// whole target tree of t (its topmost ancestor's translation, so that unmapped ancestors such as
// a glTF scene or armature node travel along) moves in world by
//
//   d = W * k * (Ps(r) - ref),   ref = SourceRootReference if set, else the rest position of r
//
// (Ps(r) the source root's posed position): the take walks instead of walking on the spot, k
// converting its units (e.g. 0.01 for a centimetre take on a metre character). A BVH root
// usually rests at the origin while the take stands above it, so pass the take's first-frame
// root position as the reference to start from the target's rest position. When several source
// roots reach the same target tree, the first mapping pair wins.
//
// Rest postures: the formula assumes both rest poses are the same posture (T-pose on T-pose).
// When they differ (a CMU take rests in a T-pose with splayed legs, a glTF character often
// in an A-pose), AlignBoneDirections corrects them: for each driven target joint t whose
// nearest driven descendants in the target are a single joint t' (driven by s'), let
// b_t = p(t') - p(t) and b_s = p(s') - p(s) be the rest bone vectors (world rest positions p),
// and B_t the shortest-arc rotation taking b_t onto W * b_s. Then
//
//   Pt_t = W * Ps_s * As_s^-1 * W^-1 * B_t * At_t
//
// i.e. the target's reference posture is its rest pose with each bone turned onto the source's
// rest bone direction, and every such target bone points exactly along W times its source
// bone, whatever the two rest postures (twist about the bone follows the source's). Joints
// with several driven branches below (hips, chest) or with a zero-length bone get B = identity.
//
// World rotations are composed from local rotations only: exact when scales are uniform, an
// approximation under non-uniform scale.
#ifndef Retarget_h
#define Retarget_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "Skeleton.h"

#include <string>
#include <utility>
#include <vector>

namespace armature
{

struct RetargetOptions
{
  /// k above; 0: rotations only (the default).
  double RootTranslationScale = 0.0;
  /// ref above, in source units, when UseSourceRootReference.
  bool UseSourceRootReference = false;
  Vec3 SourceRootReference = Vec3(0.0);
  /// W above.
  Quat SourceToTarget = Quat(1.0, 0.0, 0.0, 0.0);
  /// Correct differing rest postures (B above). Default off (B = identity).
  bool AlignBoneDirections = false;
};

/// Poses a target skeleton from a source skeleton's pose through a name mapping. Prepare once
/// per pair of skeletons and mapping (it allocates), then Apply per frame (it does not).
class Retargeter
{
public:
  /// source, target: finalized skeletons (their RestLocal, Parents and Order are used).
  /// mapping: (source joint name, target joint name) pairs; a target joint may appear once, a
  /// source joint may drive several targets. An empty mapping maps every joint name present in
  /// both skeletons to itself.
  /// Returns "" or what is wrong: a name absent from its skeleton, a target mapped twice, no
  /// joint mapped, a RestLocal with shear or zero scale, a non-finite or non-positive option.
  std::string Prepare(const Skeleton& source,
    const Skeleton& target,
    const std::vector<std::pair<std::string, std::string>>& mapping,
    const RetargetOptions& options = RetargetOptions());

  /// sourcePoseLocal: #Js local transforms of the source (any translation and scale; the
  /// rotation is taken from the TRS decomposition). targetPoseLocal: #Jt, written.
  /// Returns "" or the name of a source joint whose pose has shear, zero scale or NaN (the
  /// target pose is then unchanged).
  std::string Apply(Span<const Mat4> sourcePoseLocal, Span<Mat4> targetPoseLocal);

  /// Number of target joints driven by a source joint (after Prepare).
  std::size_t GetNumberOfMappedJoints() const;
  /// Per target joint, the index of the source joint that drives it, or -1.
  const std::vector<int>& GetSourceOfTarget() const { return this->SourceOf; }
  /// Number of target joints whose bone direction AlignBoneDirections corrects (B defined).
  std::size_t GetNumberOfAlignedJoints() const { return this->AlignedJoints; }

private:
  RetargetOptions Options;
  // Source.
  std::vector<int> SourceParents;
  std::vector<int> SourceOrder;
  std::vector<Quat> SourceRestWorldInverse; // As^-1
  std::vector<Vec3> SourceRestTranslation;  // roots only are used
  // Target.
  std::vector<int> TargetParents;
  std::vector<int> TargetOrder;
  std::vector<Vec3> TargetT;
  std::vector<Quat> TargetR;
  std::vector<Vec3> TargetS;
  std::vector<Quat> TargetRestWorld; // At
  std::vector<Quat> TargetReference; // B * At (At without AlignBoneDirections)
  std::vector<Mat4> TargetRestLocal;
  std::vector<int> SourceOf;
  std::size_t AlignedJoints = 0;
  // Scratch for Apply.
  std::vector<Quat> SourcePoseWorld;
  std::vector<Quat> TargetPoseWorld;
  // Root motion: (source root, topmost target ancestor of the joint it drives).
  std::vector<std::pair<int, int>> RootMotion;
  std::vector<Mat4> TargetLocal;
};

} // namespace armature

#endif
