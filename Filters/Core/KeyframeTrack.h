// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Sampling of one keyframe track (glTF animation sampler semantics).
#ifndef KeyframeTrack_h
#define KeyframeTrack_h

#include "ArmatureSpan.h"

#include <string>

namespace armature
{

enum class Interpolation : int
{
  Step = 0,
  Linear = 1,
  CubicSpline = 2
};

/// A track of #K keys with Components values each.
///
///   Times   #K strictly increasing, finite
///   Values  #K by Components (Step, Linear) or #K by 3 by Components (CubicSpline: in-tangent,
///           value, out-tangent per key, as glTF stores them)
///   IsRotation  values are unit quaternions (x, y, z, w): Linear slerps along the shortest
///           path, CubicSpline renormalises.
struct TrackView
{
  Span<const double> Times;
  Span<const double> Values;
  int Components = 3;
  Interpolation Mode = Interpolation::Linear;
  bool IsRotation = false;
};

/// "" or what is wrong (no keys, value count, times not increasing, NaN, zero quaternion).
std::string ValidateTrack(const TrackView& track);

/// Writes Components values at time t. Outside [Times[0], Times[K-1]] the end key is held.
/// Requires ValidateTrack(track) == "".
void SampleTrack(const TrackView& track, double t, double* out);

} // namespace armature

#endif
