// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Finds which joint of a source skeleton (a mocap take) should drive which joint of a target
// skeleton (a character) for retargeting, without a hand-written table. VTK-free.
//
// Two ways, tried in this order:
//  1. Same names. When at least 80% of the target's joints have a source joint with the same
//     canonical name (case, separators and namespace prefixes such as "mixamorig:" ignored),
//     those pairs are the map: the two skeletons share a naming convention.
//  2. Body structure, from the hierarchy and the rest positions, names used only to tell left
//     from right (tokens "left"/"right", "l"/"r", ".L"/"_R", "LHip"-style prefixes):
//      - hips: the first joint from the root with three or more branches below it (one with the
//        most joints is the spine, the two whose tips lie lowest are the legs; any other is a
//        tail or a prop, mapped to its like only by proportion);
//      - chest: the first joint up the spine with two or more branches; the branch whose tip
//        lies farthest along the spine's direction is the neck and head, the others the arms
//        (the two longest when there are more, e.g. breast or weapon bones);
//      - each limb's joints get roles from its bone lengths: the pair of consecutive bones with
//        the largest total length is the upper and lower limb (thigh and shin, upper arm and
//        forearm), the joint after them the end (foot, hand), one more the toe on legs, and the
//        joint before them the clavicle (or a leg's hip joint); roles map to roles;
//      - spine joints between hips and chest, and neck joints between the neck's first joint
//        and the head, map by their fraction of the way along (ends to ends); a joint at its
//        parent's position (a zero-length bone, common in BVH) pairs with another such joint
//        before any other;
//      - leaves whose names mark them as end markers ("_End", "End Site", "Nub", "_end") are
//        never mapped; fingers and other joints beyond the ends are left out.
//     Up is +Y (glTF's and the data contract's world; the BVH reader converts Z-up takes), so
//     a quadruped with a level spine works too. Sides come from the names, else from the toes
//     (they point forward: left = up x forward), else +X is the left (glTF's convention: a
//     character faces +Z).
//
// What it also measures: each skeleton's hip height (the hips' height above their lowest leg
// tip, along Y), whose ratio scales the root's translation so that a retargeted character
// neither skates nor floats, and the yaw from the source's facing to the target's.
#ifndef JointMapSearch_h
#define JointMapSearch_h

#include "ArmatureMath.h"
#include "Skeleton.h"

#include <string>
#include <vector>

namespace armature
{

struct JointMapPair
{
  int Source = -1;    ///< index of the source joint
  int Target = -1;    ///< index of the target joint
  std::string Reason; ///< "name", "hips", "spine", "chest", "neck", "head", "left leg upper"...
};

struct JointMap
{
  std::vector<JointMapPair> Pairs; ///< one per mapped target joint, in target joint order
  bool ByName = false;             ///< true when the skeletons share names (way 1)
  double SourceHipHeight = 0.0;    ///< 0 when no legs were found
  double TargetHipHeight = 0.0;
  /// Rotation about the target's up axis (degrees) taking the source's facing onto the
  /// target's, 0 when either facing is unknown. Both skeletons are assumed to share up axes.
  double FacingYawDegrees = 0.0;
  /// Source root index that drives the target's hips (for root motion), -1 if none.
  int SourceHips = -1;
  int TargetHips = -1;
};

/// Finds the map from `source` to `target` (both Finalized). Returns "" or the reason no map
/// could be found (no hips, no legs, nothing in common); `out` holds what was found either way.
std::string FindJointMap(const Skeleton& source, const Skeleton& target, JointMap& out);

/// Canonical form of a joint name for comparisons: lower case, namespace prefixes up to ':' or
/// '|' removed, separators (space, '_', '.', '-') removed.
std::string CanonicalJointName(const std::string& name);

/// -1 left, +1 right, 0 unknown, from the name's tokens alone.
int JointNameSide(const std::string& name);

} // namespace armature

#endif
