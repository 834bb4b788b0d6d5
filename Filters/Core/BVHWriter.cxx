// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BVHWriter.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

namespace armature
{

namespace
{

/// The axis of a rotation channel (0, 1, 2), -1 for a position channel.
int RotationAxis(BVHChannel c)
{
  switch (c)
  {
    case BVHChannel::Xrotation:
      return 0;
    case BVHChannel::Yrotation:
      return 1;
    case BVHChannel::Zrotation:
      return 2;
    default:
      return -1;
  }
}

/// The elementary rotation about `axis` by `radians` (right-handed, column vectors).
Mat4 Elementary(int axis, double radians)
{
  Mat4 r(1.0);
  const double c = std::cos(radians), s = std::sin(radians);
  const int j = (axis + 1) % 3, k = (axis + 2) % 3;
  // glm is column-major: r[col][row].
  r[j][j] = c;
  r[k][j] = -s;
  r[j][k] = s;
  r[k][k] = c;
  return r;
}

void Append(std::string& text, double v)
{
  char buffer[32];
  // 17 significant digits: the parsed double is the written one.
  std::snprintf(buffer, sizeof(buffer), "%.17g", v == 0 ? 0.0 : v);
  text += buffer;
}

std::string CheckName(const std::string& name, std::size_t j)
{
  const std::string label = "joint " + std::to_string(j) + " ('" + name + "')";
  if (name.empty())
  {
    return "joint " + std::to_string(j) + " has an empty name";
  }
  if (name.find_first_of("{}\r\n") != std::string::npos)
  {
    return label + ": a BVH name cannot contain a brace or a line break";
  }
  if (name.find_first_of(" \t") == 0 || name.find_last_of(" \t") == name.size() - 1)
  {
    return label + ": a BVH name cannot start or end with a blank";
  }
  return std::string();
}

} // namespace

bool BVHEulerAngles(const Mat4& m, const BVHChannel order[3], double degrees[3])
{
  const int i = RotationAxis(order[0]), j = RotationAxis(order[1]), k = RotationAxis(order[2]);
  if (i < 0 || j < 0 || k < 0 || i == j || j == k || i == k)
  {
    return false;
  }
  // s = +1 for an even permutation (XYZ, YZX, ZXY), -1 for an odd one.
  const double s = (j == (i + 1) % 3) ? 1.0 : -1.0;
  const auto R = [&m](int row, int col) { return m[col][row]; };
  // R[i][k] = s sin(b); R[i][i] = cos(b) cos(c), R[i][j] = -s cos(b) sin(c).
  const double cb = std::hypot(R(i, i), R(i, j));
  const double b = std::atan2(s * R(i, k), cb);
  const double c = cb > 1e-12 ? std::atan2(-s * R(i, j), R(i, i)) : 0.0;
  // The first angle from what is left: R_i(a) = R * R_k(c)^T * R_j(b)^T, exact at gimbal lock.
  const Mat4 left = m * glm::transpose(Elementary(k, c)) * glm::transpose(Elementary(j, b));
  const int jj = (i + 1) % 3, kk = (i + 2) % 3;
  const double a = std::atan2(left[jj][kk], left[jj][jj]);
  const double toDegrees = 180.0 / 3.14159265358979323846;
  degrees[0] = a * toDegrees;
  degrees[1] = b * toDegrees;
  degrees[2] = c * toDegrees;
  return true;
}

std::string FormatBVH(const BVHDocument& doc, std::string& text)
{
  const std::size_t n = doc.Joints.size();
  if (n == 0)
  {
    return "the skeleton has no joints";
  }
  if (doc.NumberOfFrames < 1)
  {
    return "a BVH take needs at least one frame";
  }
  if (!(std::isfinite(doc.FrameTime) && doc.FrameTime > 0))
  {
    return "the frame time must be finite and positive";
  }
  int channels = 0;
  std::set<std::string> names;
  std::vector<int> depth(n, 0);
  // Open subtrees along the current path; a joint must be a child of one of them.
  std::vector<int> path;
  for (std::size_t j = 0; j < n; ++j)
  {
    const BVHJoint& joint = doc.Joints[j];
    // An End Site's name is not written (readers name it after its parent).
    std::string e = joint.IsEndSite ? std::string() : CheckName(joint.Name, j);
    if (!e.empty())
    {
      return e;
    }
    if (!joint.IsEndSite && !names.insert(joint.Name).second)
    {
      return "duplicate joint name '" + joint.Name + "'";
    }
    while (!path.empty() && path.back() != joint.Parent)
    {
      path.pop_back();
    }
    if (joint.Parent >= 0 && path.empty())
    {
      return "joint " + std::to_string(j) + " ('" + joint.Name +
        "') does not follow its parent's subtree (joints must be in depth-first order)";
    }
    if (joint.Parent >= 0 && doc.Joints[joint.Parent].IsEndSite)
    {
      return "End Site " + std::to_string(joint.Parent) + " has a child";
    }
    if (joint.IsEndSite && (joint.Parent < 0 || !joint.Channels.empty()))
    {
      return "joint " + std::to_string(j) + " ('" + joint.Name +
        "'): an End Site has a parent and no channels";
    }
    if (!joint.IsEndSite && (joint.Channels.empty() || joint.Channels.size() > 6))
    {
      return "joint " + std::to_string(j) + " ('" + joint.Name + "') has " +
        std::to_string(joint.Channels.size()) + " channels (1 to 6)";
    }
    if (joint.FirstChannel != channels)
    {
      return "joint " + std::to_string(j) + " ('" + joint.Name + "') starts at channel " +
        std::to_string(joint.FirstChannel) + ", not " + std::to_string(channels);
    }
    for (std::size_t a = 0; a < joint.Channels.size(); ++a)
    {
      for (std::size_t b = 0; b < a; ++b)
      {
        if (joint.Channels[a] == joint.Channels[b])
        {
          return "joint " + std::to_string(j) + " ('" + joint.Name + "') repeats channel " +
            BVHChannelName(joint.Channels[a]);
        }
      }
    }
    channels += static_cast<int>(joint.Channels.size());
    depth[j] = static_cast<int>(path.size());
    path.push_back(static_cast<int>(j));
  }
  if (channels != doc.NumberOfChannels ||
    doc.Motion.size() != static_cast<std::size_t>(doc.NumberOfFrames) * channels)
  {
    return "the motion has " + std::to_string(doc.Motion.size()) + " values for " +
      std::to_string(doc.NumberOfFrames) + " frames of " + std::to_string(channels) + " channels";
  }
  for (std::size_t v = 0; v < doc.Motion.size(); ++v)
  {
    if (!std::isfinite(doc.Motion[v]))
    {
      return "motion value " + std::to_string(v % channels) + " of frame " +
        std::to_string(v / channels) + " is not finite";
    }
  }

  std::string out = "HIERARCHY\n";
  const auto indent = [&out](int d) { out.append(static_cast<std::size_t>(d), '\t'); };
  for (std::size_t j = 0; j < n; ++j)
  {
    const BVHJoint& joint = doc.Joints[j];
    indent(depth[j]);
    out += joint.IsEndSite ? "End Site" : (joint.Parent < 0 ? "ROOT " : "JOINT ") + joint.Name;
    out += "\n";
    indent(depth[j]);
    out += "{\n";
    indent(depth[j] + 1);
    out += "OFFSET";
    for (int c = 0; c < 3; ++c)
    {
      out += " ";
      Append(out, joint.Offset[c]);
    }
    out += "\n";
    if (!joint.IsEndSite)
    {
      indent(depth[j] + 1);
      out += "CHANNELS " + std::to_string(joint.Channels.size());
      for (BVHChannel c : joint.Channels)
      {
        out += " ";
        out += BVHChannelName(c);
      }
      out += "\n";
    }
    // Close this joint and every open ancestor the next joint is not inside.
    const int nextDepth = j + 1 < n ? depth[j + 1] : 0;
    for (int d = depth[j]; d >= nextDepth; --d)
    {
      indent(d);
      out += "}\n";
    }
  }
  out += "MOTION\nFrames: " + std::to_string(doc.NumberOfFrames) + "\nFrame Time: ";
  Append(out, doc.FrameTime);
  out += "\n";
  for (int f = 0; f < doc.NumberOfFrames; ++f)
  {
    for (int c = 0; c < channels; ++c)
    {
      if (c)
      {
        out += " ";
      }
      Append(out, doc.Motion[static_cast<std::size_t>(f) * channels + c]);
    }
    out += "\n";
  }
  text.swap(out);
  return std::string();
}

} // namespace armature
