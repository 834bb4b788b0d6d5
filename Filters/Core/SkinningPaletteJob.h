// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The skinning palette of a pose: world transforms times inverse bind matrices.
#ifndef SkinningPaletteJob_h
#define SkinningPaletteJob_h

#include "ArmatureJob.h"
#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <string>

namespace armature
{

/// Skinning[j] = World[j] * InverseBind[j] (M_ia M_id^-1), also converted to the
/// compact 3x4 palette used by SkinningJob.
///
/// Inputs:  World, InverseBind  #J
/// Outputs: Skinning (#J 4x4; may be empty), Palette (#J 3x4)
struct SkinningPaletteJob
{
  Span<const Mat4> World;
  Span<const Mat4> InverseBind;
  Span<Mat4> Skinning;
  Span<Affine34<double>> Palette;

  /// "" when the spans have one entry per joint (Skinning: or none), else the reason.
  std::string Validate() const;
  /// Validates, then computes Skinning and Palette. False (nothing written) when Validate()
  /// reports an error.
  bool Run() const;
};

} // namespace armature

#endif
