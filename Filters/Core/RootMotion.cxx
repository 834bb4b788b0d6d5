// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "RootMotion.h"

#include "JointLimits.h"

#include <algorithm>
#include <cmath>

namespace armature
{

namespace
{

int FindChannel(const AnimationClip& clip, int joint, TrackPath path)
{
  for (std::size_t c = 0; c < clip.Channels.size(); ++c)
  {
    if (clip.Channels[c].Joint == joint && clip.Channels[c].Path == path)
    {
      return static_cast<int>(c);
    }
  }
  return -1;
}

// The value of a channel at time t, or `fallback` (the rest value) without a channel.
void Sample(const AnimationClip& clip,
  int channel,
  double t,
  const double* fallback,
  int n,
  double* out)
{
  if (channel < 0)
  {
    std::copy(fallback, fallback + n, out);
    return;
  }
  SampleTrack(clip.Channels[static_cast<std::size_t>(channel)].View(), t, out);
}

Vec3 Axis(int axis)
{
  Vec3 a(0.0);
  a[axis] = 1.0;
  return a;
}

// The heading of an (x, y, z, w) rotation: its twist about the up axis.
double Yaw(const double q[4], int up)
{
  return TwistAngle(QuatFromXYZW(q), Axis(up));
}

// Writes turn * q for (x, y, z, w) quaternions, in place; turn is `angle` about the up axis.
void Turn(double angle, int up, double* q)
{
  QuatToXYZW(glm::angleAxis(angle, Axis(up)) * QuatFromXYZW(q), q);
}

std::vector<double> UnionTimes(const std::vector<double>& a, const std::vector<double>& b)
{
  std::vector<double> u(a);
  u.insert(u.end(), b.begin(), b.end());
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

// The path's position and yaw at time t, linear between points, held outside.
void SamplePath(const RootPath& path, double t, Vec3& position, double& yaw)
{
  const auto& times = path.Times;
  const bool hasYaw = !path.Yaw.empty();
  if (t <= times.front() || times.size() == 1)
  {
    position = path.Positions.front();
    yaw = hasYaw ? path.Yaw.front() : 0.0;
    return;
  }
  if (t >= times.back())
  {
    position = path.Positions.back();
    yaw = hasYaw ? path.Yaw.back() : 0.0;
    return;
  }
  const std::size_t k =
    static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double u = (t - times[k - 1]) / (times[k] - times[k - 1]);
  position = path.Positions[k - 1] + u * (path.Positions[k] - path.Positions[k - 1]);
  yaw = hasYaw ? path.Yaw[k - 1] + u * (path.Yaw[k] - path.Yaw[k - 1]) : 0.0;
}

std::string CheckOptions(const AnimationClip& clip,
  const Mat4& restLocal,
  const RootMotionOptions& options,
  Vec3& restT,
  Quat& restR)
{
  if (options.Joint < 0)
  {
    return "the root joint index " + std::to_string(options.Joint) + " is negative";
  }
  if (options.UpAxis < 0 || options.UpAxis > 2)
  {
    return "the up axis must be 0 (x), 1 (y) or 2 (z), not " + std::to_string(options.UpAxis);
  }
  Vec3 s;
  if (!DecomposeTRS(restLocal, restT, restR, s))
  {
    return "the root joint's rest transform has shear or is singular (no T R S to split)";
  }
  for (const AnimationChannel& c : clip.Channels)
  {
    if (c.Joint == options.Joint)
    {
      const std::string e = ValidateTrack(c.View());
      if (!e.empty())
      {
        return "the root joint's channel: " + e;
      }
    }
  }
  return {};
}

} // namespace

std::string ExtractRootMotion(const AnimationClip& clip,
  const Mat4& restLocal,
  const RootMotionOptions& options,
  AnimationClip& inPlace,
  RootPath& path)
{
  Vec3 restT;
  Quat restR;
  std::string error = CheckOptions(clip, restLocal, options, restT, restR);
  if (!error.empty())
  {
    return error;
  }
  const int up = options.UpAxis;
  const int tc = FindChannel(clip, options.Joint, TrackPath::Translation);
  const int rc = options.ExtractYaw ? FindChannel(clip, options.Joint, TrackPath::Rotation) : -1;
  const double restTv[3] = { restT.x, restT.y, restT.z };
  const double restRv[4] = { restR.x, restR.y, restR.z, restR.w };

  RootPath result;
  std::vector<double> none;
  result.Times = UnionTimes(tc >= 0 ? clip.Channels[static_cast<std::size_t>(tc)].Times : none,
    rc >= 0 ? clip.Channels[static_cast<std::size_t>(rc)].Times : none);
  if (result.Times.empty())
  {
    double range[2];
    clip.TimeRange(range);
    result.Times.push_back(range[0]);
  }
  for (const double t : result.Times)
  {
    double v[3];
    Sample(clip, tc, t, restTv, 3, v);
    v[up] = 0.0;
    result.Positions.emplace_back(v[0], v[1], v[2]);
    if (options.ExtractYaw)
    {
      double q[4];
      Sample(clip, rc, t, restRv, 4, q);
      double yaw = Yaw(q, up);
      if (!result.Yaw.empty())
      {
        // Unwrapped: the nearest of yaw + 2 pi k to the previous value.
        const double previous = result.Yaw.back();
        yaw += 2.0 * M_PI * std::round((previous - yaw) / (2.0 * M_PI));
      }
      result.Yaw.push_back(yaw);
    }
  }

  AnimationClip held = clip;
  if (tc >= 0)
  {
    AnimationChannel& c = held.Channels[static_cast<std::size_t>(tc)];
    const bool cubic = c.Mode == Interpolation::CubicSpline;
    const std::size_t stride = cubic ? 9 : 3;
    for (std::size_t k = 0; k < c.Times.size(); ++k)
    {
      double* key = c.Values.data() + k * stride;
      for (int a = 0; a < 3; ++a)
      {
        if (a == up)
        {
          continue;
        }
        if (cubic)
        {
          key[a] = 0.0;     // in-tangent
          key[6 + a] = 0.0; // out-tangent
          key[3 + a] = result.Positions.front()[a];
        }
        else
        {
          key[a] = result.Positions.front()[a];
        }
      }
    }
  }
  if (rc >= 0)
  {
    AnimationChannel& c = held.Channels[static_cast<std::size_t>(rc)];
    const std::size_t stride = c.Mode == Interpolation::CubicSpline ? 12 : 4;
    const std::size_t valueOffset = c.Mode == Interpolation::CubicSpline ? 4 : 0;
    for (std::size_t k = 0; k < c.Times.size(); ++k)
    {
      double* key = c.Values.data() + k * stride;
      const double yaw = Yaw(key + valueOffset, up);
      for (std::size_t part = 0; part < stride / 4; ++part)
      {
        Turn(result.Yaw.front() - yaw, up, key + 4 * part);
      }
    }
  }
  inPlace = std::move(held);
  path = std::move(result);
  return {};
}

std::string ApplyRootMotion(const AnimationClip& inPlace,
  const Mat4& restLocal,
  const RootMotionOptions& options,
  const RootPath& path,
  AnimationClip& out)
{
  Vec3 restT;
  Quat restR;
  std::string error = CheckOptions(inPlace, restLocal, options, restT, restR);
  if (!error.empty())
  {
    return error;
  }
  if (path.Times.empty() || path.Positions.size() != path.Times.size() ||
    (!path.Yaw.empty() && path.Yaw.size() != path.Times.size()))
  {
    return "the path needs one position (and, with a yaw, one yaw) per time, and at least one "
           "point: it has " +
      std::to_string(path.Times.size()) + " times, " + std::to_string(path.Positions.size()) +
      " positions and " + std::to_string(path.Yaw.size()) + " yaw values";
  }
  for (std::size_t p = 0; p < path.Times.size(); ++p)
  {
    const Vec3& x = path.Positions[p];
    if (!std::isfinite(path.Times[p]) || !std::isfinite(x.x) || !std::isfinite(x.y) ||
      !std::isfinite(x.z) || (!path.Yaw.empty() && !std::isfinite(path.Yaw[p])))
    {
      return "path point " + std::to_string(p) + " has a NaN or infinite value";
    }
    if (p > 0 && !(path.Times[p] > path.Times[p - 1]))
    {
      return "path times must increase (point " + std::to_string(p) + ")";
    }
  }
  const int up = options.UpAxis;
  const int tc = FindChannel(inPlace, options.Joint, TrackPath::Translation);
  const int rc = FindChannel(inPlace, options.Joint, TrackPath::Rotation);
  const double restTv[3] = { restT.x, restT.y, restT.z };
  const double restRv[4] = { restR.x, restR.y, restR.z, restR.w };
  const std::vector<double> none;
  const Vec3 start = path.Positions.front();
  const double startYaw = path.Yaw.empty() ? 0.0 : path.Yaw.front();

  // Each replaced channel is LINEAR over the union of its own keys and the path's times: the
  // in-place value there (the rest value without a channel), edited by the path at that time.
  const auto resample = [&](
                          TrackPath channelPath, int channel, const double* rest, int n, auto edit)
  {
    AnimationChannel c;
    c.Joint = options.Joint;
    c.Path = channelPath;
    c.Mode = Interpolation::Linear;
    c.Times = UnionTimes(
      channel >= 0 ? inPlace.Channels[static_cast<std::size_t>(channel)].Times : none, path.Times);
    for (const double t : c.Times)
    {
      double v[4];
      Sample(inPlace, channel, t, rest, n, v);
      Vec3 p;
      double yaw;
      SamplePath(path, t, p, yaw);
      edit(v, p, yaw);
      c.Values.insert(c.Values.end(), v, v + n);
    }
    return c;
  };
  AnimationChannel translation = resample(TrackPath::Translation,
    tc,
    restTv,
    3,
    [&](double* v, const Vec3& p, double)
    {
      for (int a = 0; a < 3; ++a)
      {
        if (a != up)
        {
          v[a] += p[a] - start[a];
        }
      }
    });
  AnimationChannel rotation;
  if (!path.Yaw.empty())
  {
    rotation = resample(TrackPath::Rotation,
      rc,
      restRv,
      4,
      [&](double* q, const Vec3&, double yaw) { Turn(yaw - startYaw, up, q); });
  }

  AnimationClip result;
  result.Name = inPlace.Name;
  for (const AnimationChannel& c : inPlace.Channels)
  {
    const bool replaced = c.Joint == options.Joint &&
      (c.Path == TrackPath::Translation || (c.Path == TrackPath::Rotation && !path.Yaw.empty()));
    if (!replaced)
    {
      result.Channels.push_back(c);
    }
  }
  result.Channels.push_back(std::move(translation));
  if (!path.Yaw.empty())
  {
    result.Channels.push_back(std::move(rotation));
  }
  out = std::move(result);
  return {};
}

} // namespace armature
