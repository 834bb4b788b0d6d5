// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "KeyframeTrack.h"

#include "TrackMath.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armature
{

std::string ValidateTrack(const TrackView& track)
{
  const std::size_t k = track.Times.size();
  if (k == 0)
  {
    return "the track has no keys";
  }
  if (track.Components < 1 || (track.IsRotation && track.Components != 4))
  {
    return "the track has a wrong number of components";
  }
  const std::size_t perKey = track.Components * (track.Mode == Interpolation::CubicSpline ? 3 : 1);
  if (track.Values.size() != k * perKey)
  {
    std::ostringstream os;
    os << "the track has " << track.Values.size() << " values for " << k << " keys (expected "
       << k * perKey << ")";
    return os.str();
  }
  for (std::size_t i = 0; i < k; ++i)
  {
    if (!std::isfinite(track.Times[i]))
    {
      return "key " + std::to_string(i) + " has a non-finite time";
    }
    if (i > 0 && !(track.Times[i] > track.Times[i - 1]))
    {
      return "key times are not strictly increasing at key " + std::to_string(i);
    }
  }
  for (std::size_t i = 0; i < track.Values.size(); ++i)
  {
    if (!std::isfinite(track.Values[i]))
    {
      return "key " + std::to_string(i / perKey) + " has a NaN or infinite value";
    }
  }
  if (track.IsRotation)
  {
    const std::size_t offset = track.Mode == Interpolation::CubicSpline ? 4 : 0;
    for (std::size_t i = 0; i < k; ++i)
    {
      const double* q = track.Values.data() + i * perKey + offset;
      if (!(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] > 1e-12))
      {
        return "key " + std::to_string(i) + " has a zero quaternion";
      }
    }
  }
  return std::string();
}

namespace
{

void NormalizeQuat(double* q)
{
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i)
  {
    q[i] /= len;
  }
}

// Shortest-path slerp of (x, y, z, w) quaternions (track::SlerpWeights; SampleTrack normalises).
void Slerp(const double* a, const double* bIn, double u, double* out)
{
  double b[4] = { bIn[0], bIn[1], bIn[2], bIn[3] };
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0.0)
  {
    d = -d;
    for (double& x : b)
    {
      x = -x;
    }
  }
  double wa = 0;
  double wb = 0;
  d = std::min(d, 1.0);
  track::SlerpWeights(d, std::sqrt((1.0 - d) * 0.5), u, wa, wb);
  for (int i = 0; i < 4; ++i)
  {
    out[i] = wa * a[i] + wb * b[i];
  }
}

} // namespace

void SampleTrack(const TrackView& track, double t, double* out)
{
  const int c = track.Components;
  const std::size_t k = track.Times.size();
  const bool cubic = track.Mode == Interpolation::CubicSpline;
  const std::size_t perKey = c * (cubic ? 3 : 1);
  const std::size_t valueOffset = cubic ? c : 0;
  auto value = [&](std::size_t i) { return track.Values.data() + i * perKey + valueOffset; };

  // Hold the end keys outside the range (and for a single key).
  if (k == 1 || !(t > track.Times[0]))
  {
    std::copy(value(0), value(0) + c, out);
  }
  else if (t >= track.Times[k - 1])
  {
    std::copy(value(k - 1), value(k - 1) + c, out);
  }
  else
  {
    // Key i with Times[i] <= t < Times[i+1].
    const std::size_t i =
      static_cast<std::size_t>(
        std::upper_bound(track.Times.begin(), track.Times.end(), t) - track.Times.begin()) -
      1;
    const double t0 = track.Times[i];
    const double t1 = track.Times[i + 1];
    const double dt = t1 - t0;
    const double u = (t - t0) / dt;
    const double* v0 = value(i);
    const double* v1 = value(i + 1);
    switch (track.Mode)
    {
      case Interpolation::Step:
        std::copy(v0, v0 + c, out);
        break;
      case Interpolation::Linear:
        if (track.IsRotation)
        {
          Slerp(v0, v1, u, out);
        }
        else
        {
          for (int j = 0; j < c; ++j)
          {
            out[j] = v0[j] + u * (v1[j] - v0[j]);
          }
        }
        break;
      case Interpolation::CubicSpline:
      {
        // glTF 2.0 Appendix C: Hermite spline with tangents scaled by the key interval.
        const double* outTangent0 = track.Values.data() + i * perKey + 2 * c;
        const double* inTangent1 = track.Values.data() + (i + 1) * perKey;
        for (int j = 0; j < c; ++j)
        {
          track::Hermite(u, dt, v0[j], outTangent0[j], v1[j], inTangent1[j], out[j]);
        }
        break;
      }
    }
  }
  if (track.IsRotation)
  {
    NormalizeQuat(out);
  }
}

} // namespace armature
