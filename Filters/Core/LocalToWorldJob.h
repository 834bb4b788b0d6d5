// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Forward kinematics: local-to-parent transforms to character-space (world) transforms.
#ifndef LocalToWorldJob_h
#define LocalToWorldJob_h

#include "ArmatureJob.h"
#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <string>

namespace armature
{

/// World[j] = World[parent(j)] * Local[j] (M_ia = M_(p)a M_ip M_il when Local is
/// the pose M_ip M_il; M_id = M_(p)d M_ip when Local is the rest pose). Roots: World = Local.
///
/// Inputs:
///   Parents  #J parent index, -1 for roots
///   Order    #J joints with parents before children (see OrderHierarchy)
///   Local    #J local-to-parent transforms (affine)
/// Outputs:
///   World    #J character-space transforms (may not alias Local)
struct LocalToWorldJob
{
  Span<const int> Parents;
  Span<const int> Order;
  Span<const Mat4> Local;
  Span<Mat4> World;

  /// "" when the spans have one entry per joint, every Order and Parents entry is in range
  /// and World does not alias Local, else the reason (see ArmatureJob.h).
  std::string Validate() const;
  /// Validates, then computes World. False (nothing written) when Validate() reports an error.
  bool Run() const;
};

/// Multiplies two affine matrices (bottom rows (0,0,0,1)) with 36 multiplies instead of 64.
Mat4 AffineMultiply(const Mat4& a, const Mat4& b);

} // namespace armature

#endif
