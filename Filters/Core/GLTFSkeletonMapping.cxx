// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "GLTFSkeletonMapping.h"

#include "SkeletonHierarchy.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace armature
{

namespace
{

std::string NodeLabel(Span<const GLTFNode> nodes, int i)
{
  const std::string& name = nodes[static_cast<std::size_t>(i)].Name;
  return "node " + std::to_string(i) + (name.empty() ? std::string() : " ('" + name + "')");
}

std::string SkinLabel(Span<const GLTFSkin> skins, std::size_t s)
{
  return "skin " + std::to_string(s) +
    (skins[s].Name.empty() ? std::string() : " ('" + skins[s].Name + "')");
}

// Inverse bind matrices shared between skins are normally bit-identical copies; a tolerance
// still merges values that were rounded differently by an exporter.
bool SameMatrix(const Mat4& a, const Mat4& b)
{
  double scale = 1.0;
  double diff = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      scale = std::max(scale, std::abs(a[c][r]));
      diff = std::max(diff, std::abs(a[c][r] - b[c][r]));
    }
  }
  return diff <= 1e-6 * scale;
}

class UniqueNames
{
public:
  std::string Claim(std::string name, const std::string& suffix)
  {
    if (!this->Used.count(name))
    {
      this->Used.insert(name);
      return name;
    }
    name += suffix;
    std::string candidate = name;
    for (int k = 2; this->Used.count(candidate); ++k)
    {
      candidate = name + "." + std::to_string(k);
    }
    this->Used.insert(candidate);
    return candidate;
  }

private:
  std::unordered_set<std::string> Used;
};

} // namespace

Mat4 FromGLTFMatrix(const double* columnMajor)
{
  Mat4 r;
  for (int c = 0; c < 4; ++c)
  {
    for (int row = 0; row < 4; ++row)
    {
      r[c][row] = columnMajor[4 * c + row];
    }
  }
  return r;
}

std::string MapGLTFSkeleton(Span<const GLTFNode> nodes,
  Span<const GLTFSkin> skins,
  GLTFSkeletonMapping& out)
{
  out = GLTFSkeletonMapping();
  const int n = static_cast<int>(nodes.size());

  // Node hierarchy: parents from the children lists, each node at most one parent.
  std::vector<int> parent(nodes.size(), -1);
  for (int i = 0; i < n; ++i)
  {
    for (const int c : nodes[static_cast<std::size_t>(i)].Children)
    {
      if (c < 0 || c >= n)
      {
        return NodeLabel(nodes, i) + " has child index " + std::to_string(c) +
          " but the file has " + std::to_string(n) + " nodes";
      }
      if (c == i)
      {
        return NodeLabel(nodes, i) + " lists itself as its child";
      }
      if (parent[static_cast<std::size_t>(c)] >= 0)
      {
        return NodeLabel(nodes, c) + " has two parents (" +
          NodeLabel(nodes, parent[static_cast<std::size_t>(c)]) + " and " + NodeLabel(nodes, i) +
          ")";
      }
      parent[static_cast<std::size_t>(c)] = i;
    }
  }
  {
    std::vector<int> order;
    const std::string e = OrderHierarchy(parent, order);
    if (!e.empty())
    {
      return "the node hierarchy has a cycle (" + e + ")";
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const Mat4& m = nodes[static_cast<std::size_t>(i)].Local;
    if (!IsFinite(m) || !IsAffine(m))
    {
      return NodeLabel(nodes, i) + " has a transform that " + CheckTransform(m);
    }
  }

  // Skins: joint indices in range and unique, inverse binds well formed.
  std::vector<char> included(nodes.size(), 0);
  for (std::size_t s = 0; s < skins.size(); ++s)
  {
    const GLTFSkin& skin = skins[s];
    if (skin.Joints.empty())
    {
      return SkinLabel(skins, s) + " has no joints";
    }
    if (!skin.InverseBind.empty() && skin.InverseBind.size() != skin.Joints.size())
    {
      return SkinLabel(skins, s) + " has " + std::to_string(skin.InverseBind.size()) +
        " inverse bind matrices for " + std::to_string(skin.Joints.size()) + " joints";
    }
    std::unordered_set<int> seen;
    for (std::size_t k = 0; k < skin.Joints.size(); ++k)
    {
      const int j = skin.Joints[k];
      if (j < 0 || j >= n)
      {
        return SkinLabel(skins, s) + " joint " + std::to_string(k) + " is node " +
          std::to_string(j) + " but the file has " + std::to_string(n) + " nodes";
      }
      if (!seen.insert(j).second)
      {
        return SkinLabel(skins, s) + " lists " + NodeLabel(nodes, j) + " twice";
      }
      if (!skin.InverseBind.empty())
      {
        const std::string why = CheckTransform(skin.InverseBind[k]);
        if (!why.empty())
        {
          return "inverse bind matrix " + std::to_string(k) + " of " + SkinLabel(skins, s) + " " +
            why;
        }
      }
      included[static_cast<std::size_t>(j)] = 1;
    }
  }
  if (skins.empty())
  {
    std::fill(included.begin(), included.end(), 1);
  }
  // Nodes of rigid meshes: the mesh is skinned to the node's own joint (3: not a skin joint).
  for (int i = 0; i < n; ++i)
  {
    if (nodes[static_cast<std::size_t>(i)].RigidMesh && !included[static_cast<std::size_t>(i)])
    {
      included[static_cast<std::size_t>(i)] = 3;
    }
  }
  // Ancestors of joints: their transforms are part of the joints' world transforms.
  for (int i = 0; i < n; ++i)
  {
    if (included[static_cast<std::size_t>(i)] == 1 || included[static_cast<std::size_t>(i)] == 3)
    {
      for (int p = parent[static_cast<std::size_t>(i)];
           p >= 0 && !included[static_cast<std::size_t>(p)];
           p = parent[static_cast<std::size_t>(p)])
      {
        included[static_cast<std::size_t>(p)] = 2;
      }
    }
  }

  // One joint per included node, in node order.
  out.NodeJoints.assign(nodes.size(), {});
  UniqueNames names;
  for (int i = 0; i < n; ++i)
  {
    if (!included[static_cast<std::size_t>(i)])
    {
      continue;
    }
    const GLTFNode& node = nodes[static_cast<std::size_t>(i)];
    out.NodeJoints[static_cast<std::size_t>(i)].push_back(static_cast<int>(out.Names.size()));
    out.Names.push_back(names.Claim(
      node.Name.empty() ? "node" + std::to_string(i) : node.Name, ".node" + std::to_string(i)));
    out.RestLocal.push_back(node.Local);
    out.JointNode.push_back(i);
    out.IsSkinJoint.push_back(included[static_cast<std::size_t>(i)] == 1 && !skins.empty());
  }
  const std::size_t primaries = out.Names.size();
  out.Parents.assign(primaries, -1);
  for (std::size_t j = 0; j < primaries; ++j)
  {
    const int p = parent[static_cast<std::size_t>(out.JointNode[j])];
    out.Parents[j] = p >= 0 ? out.NodeJoints[static_cast<std::size_t>(p)].front() : -1;
  }

  // Bind-pose world transforms, for the inverse binds of the non-joint ancestors.
  std::vector<int> order;
  OrderHierarchy(out.Parents, order);
  std::vector<Mat4> world(primaries);
  for (const int j : order)
  {
    const int p = out.Parents[static_cast<std::size_t>(j)];
    world[static_cast<std::size_t>(j)] = p >= 0
      ? world[static_cast<std::size_t>(p)] * out.RestLocal[static_cast<std::size_t>(j)]
      : out.RestLocal[static_cast<std::size_t>(j)];
  }
  out.InverseBind.resize(primaries);
  std::vector<char> bound(primaries, 0);
  for (std::size_t j = 0; j < primaries; ++j)
  {
    out.InverseBind[j] = IsInvertibleAffine(world[j]) ? AffineInverse(world[j]) : Mat4(1.0);
  }

  // Skin joints: the first skin to use a node sets its joint's inverse bind; a later skin
  // with another matrix gets a sibling joint of its own.
  out.SkinJoints.resize(skins.size());
  for (std::size_t s = 0; s < skins.size(); ++s)
  {
    const GLTFSkin& skin = skins[s];
    out.SkinJoints[s].resize(skin.Joints.size());
    for (std::size_t k = 0; k < skin.Joints.size(); ++k)
    {
      const int node = skin.Joints[k];
      const Mat4 ibm = skin.InverseBind.empty() ? Mat4(1.0) : skin.InverseBind[k];
      std::vector<int>& candidates = out.NodeJoints[static_cast<std::size_t>(node)];
      int joint = -1;
      const int primary = candidates.front();
      if (!bound[static_cast<std::size_t>(primary)])
      {
        bound[static_cast<std::size_t>(primary)] = 1;
        out.InverseBind[static_cast<std::size_t>(primary)] = ibm;
        joint = primary;
      }
      else
      {
        for (const int c : candidates)
        {
          if (SameMatrix(out.InverseBind[static_cast<std::size_t>(c)], ibm))
          {
            joint = c;
            break;
          }
        }
      }
      if (joint < 0)
      {
        joint = static_cast<int>(out.Names.size());
        out.Names.push_back(names.Claim(
          out.Names[static_cast<std::size_t>(primary)] + "@skin" + std::to_string(s), ""));
        out.Parents.push_back(out.Parents[static_cast<std::size_t>(primary)]);
        out.RestLocal.push_back(out.RestLocal[static_cast<std::size_t>(primary)]);
        out.InverseBind.push_back(ibm);
        out.JointNode.push_back(node);
        out.IsSkinJoint.push_back(true);
        candidates.push_back(joint);
      }
      out.SkinJoints[s][k] = joint;
    }
  }
  return std::string();
}

} // namespace armature
