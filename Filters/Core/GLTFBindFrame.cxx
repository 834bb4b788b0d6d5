// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFBindFrame.h"

#include <algorithm>
#include <cmath>

namespace armature
{

std::vector<GLTFBindFrame> ComputeGLTFBindFrames(Span<const GLTFNode> nodes,
  Span<const GLTFSkin> skins)
{
  const std::size_t n = nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (const int c : nodes[i].Children)
    {
      if (c >= 0 && static_cast<std::size_t>(c) < n)
      {
        parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
      }
    }
  }
  // World transform and depth of a node; the step bound keeps a malformed hierarchy finite.
  auto world = [&](int node, int& depth)
  {
    Mat4 m(1.0);
    depth = 0;
    for (int k = node; k >= 0 && static_cast<std::size_t>(depth) <= n;
         k = parent[static_cast<std::size_t>(k)], ++depth)
    {
      m = nodes[static_cast<std::size_t>(k)].Local * m;
    }
    return m;
  };

  // Skins that share a node are one character: they share the frame of the first of them,
  // so that a node they share with one inverse bind matrix stays one joint once rebased.
  std::vector<std::size_t> group(skins.size()); // union-find: the smallest skin is the root
  auto root = [&group](std::size_t s)
  {
    while (group[s] != s)
    {
      s = group[s];
    }
    return s;
  };
  std::vector<int> firstSkinOfNode(n, -1);
  for (std::size_t s = 0; s < skins.size(); ++s)
  {
    group[s] = s;
    for (const int j : skins[s].Joints)
    {
      int& first = firstSkinOfNode[static_cast<std::size_t>(j)];
      if (first < 0)
      {
        first = static_cast<int>(s);
        continue;
      }
      const std::size_t a = root(s), b = root(static_cast<std::size_t>(first));
      group[std::max(a, b)] = std::min(a, b);
    }
  }
  for (std::size_t s = 0; s < skins.size(); ++s)
  {
    group[s] = root(s);
  }

  std::vector<GLTFBindFrame> frames(skins.size());
  std::vector<std::vector<Mat4>> binds(skins.size());
  for (std::size_t s = 0; s < skins.size(); ++s)
  {
    const GLTFSkin& skin = skins[s];
    std::vector<Mat4>& bind = binds[s];
    bind.resize(skin.Joints.size());
    std::size_t top = 0;
    int topDepth = -1;
    for (std::size_t k = 0; k < skin.Joints.size(); ++k)
    {
      int depth = 0;
      const Mat4 global = world(skin.Joints[k], depth);
      bind[k] = skin.InverseBind.empty() ? global : global * skin.InverseBind[k];
      if (topDepth < 0 || depth < topDepth)
      {
        top = k;
        topDepth = depth;
      }
    }
    GLTFBindFrame& f = frames[s];
    if (group[s] != s)
    {
      f.Frame = frames[group[s]].Frame;
    }
    else if (!bind.empty())
    {
      f.Frame = bind[top];
    }
    if (!IsFinite(f.Frame) || !IsAffine(f.Frame) || !IsInvertibleAffine(f.Frame))
    {
      f.Frame = Mat4(1.0);
    }
    for (const Mat4& b : bind)
    {
      for (int c = 0; c < 4; ++c)
      {
        for (int r = 0; r < 4; ++r)
        {
          f.Deviation = std::max(f.Deviation, std::abs(b[c][r] - f.Frame[c][r]));
        }
      }
    }
  }
  return frames;
}

void RebaseGLTFSkins(std::vector<GLTFSkin>& skins, const std::vector<GLTFBindFrame>& frames)
{
  for (std::size_t s = 0; s < skins.size() && s < frames.size(); ++s)
  {
    if (frames[s].Frame == Mat4(1.0))
    {
      continue;
    }
    GLTFSkin& skin = skins[s];
    if (skin.InverseBind.empty())
    {
      skin.InverseBind.assign(skin.Joints.size(), Mat4(1.0));
    }
    const Mat4 unframe = AffineInverse(frames[s].Frame);
    for (Mat4& ibm : skin.InverseBind)
    {
      ibm = ibm * unframe;
    }
  }
}

} // namespace armature
