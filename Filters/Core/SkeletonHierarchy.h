// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Checks a joint hierarchy given as a parent array and orders it top-down.
#ifndef SkeletonHierarchy_h
#define SkeletonHierarchy_h

#include "ArmatureSpan.h"

#include <string>
#include <vector>

namespace armature
{

/// Validates a forest and returns a top-down order of its joints.
///
/// Inputs:
///   parents  #J parent index per joint, -1 for a root; parents need not precede children.
/// Outputs:
///   order    #J joint indices, depth-first from each root (roots in index order, children in
///            index order), so every parent comes before its children.
/// Returns "" on success, else a message naming the offending joint: a parent index out of
/// range ("dangling"), a joint that is its own parent, or a cycle.
std::string OrderHierarchy(Span<const int> parents, std::vector<int>& order);

} // namespace armature

#endif
