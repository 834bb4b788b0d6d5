// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The runtime skeleton of the core: names, hierarchy, bind pose and current pose.
#ifndef Skeleton_h
#define Skeleton_h

#include "ArmatureMath.h"

#include <string>
#include <vector>

namespace armature
{

/// A joint forest with its bind (rest) pose and one current pose.
///
/// Filled by a reader/adapter (Names, Parents, RestLocal, optionally InverseBind and
/// PoseLocal), then Finalize() validates it and derives the rest. Allocation happens here,
/// once per skeleton; the per-frame work (UpdatePose) only writes into sized vectors.
struct Skeleton
{
  // Inputs -----------------------------------------------------------------------------
  std::vector<std::string> Names; ///< #J unique, non-empty
  std::vector<int> Parents;       ///< #J parent index, -1 for roots (any order, no cycles)
  std::vector<Mat4> RestLocal;    ///< #J to-parent transforms in the bind pose (M_ip)
  std::vector<Mat4> InverseBind;  ///< #J M_id^-1, or empty: derived top-down from RestLocal
  std::vector<Mat4> PoseLocal;    ///< #J current local-to-parent transforms, or empty: rest

  // Derived by Finalize / UpdatePose -----------------------------------------------------
  std::vector<int> Order;                ///< #J joints, parents before children
  std::vector<Mat4> PoseWorld;           ///< #J M_ia
  std::vector<Mat4> Skinning;            ///< #J M_ia M_id^-1
  std::vector<Affine34<double>> Palette; ///< #J Skinning as 3x4 rows
  bool InverseBindDerived = false;       ///< true when InverseBind came from RestLocal

  std::size_t size() const { return this->Names.size(); }

  /// Validates the inputs and derives Order, InverseBind (when absent), PoseLocal (when
  /// absent), PoseWorld, Skinning and the palettes. Returns "" or a message naming the joint
  /// and the problem (empty skeleton, empty or duplicate name, dangling parent, cycle, NaN,
  /// non-affine or singular matrix).
  std::string Finalize();

  /// Recomputes PoseWorld, Skinning and the palettes from PoseLocal (after Finalize). Returns
  /// "" or the name of a joint whose PoseLocal is not finite and affine.
  std::string UpdatePose();

  /// Index of a joint by name, -1 when absent (linear search; skeletons are small).
  int Find(const std::string& name) const;
};

} // namespace armature

#endif
