// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The weight tools of SkinWeights.h: normalise, prune, limit, smooth.
#include "SkinWeights.h"

#include "SkinWeightsMesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace armature
{

namespace
{

// Sorts one vertex's slots by decreasing weight (stable, so ties keep their order).
void SortVertex(int* joints, double* weights, int k)
{
  std::pair<double, int> s[64];
  std::vector<std::pair<double, int>> big;
  std::pair<double, int>* slots = s;
  if (k > 64)
  {
    big.resize(static_cast<std::size_t>(k));
    slots = big.data();
  }
  for (int i = 0; i < k; ++i)
  {
    slots[i] = { weights[i], joints[i] };
  }
  std::stable_sort(slots,
    slots + k,
    [](const std::pair<double, int>& a, const std::pair<double, int>& b)
    { return a.first > b.first; });
  for (int i = 0; i < k; ++i)
  {
    weights[i] = slots[i].first;
    joints[i] = slots[i].first > 0.0 ? slots[i].second : 0;
  }
}

// Returns false for an all-zero vertex.
bool NormalizeVertex(double* weights, int k)
{
  double sum = 0.0;
  for (int i = 0; i < k; ++i)
  {
    sum += weights[i];
  }
  if (!(sum > 0.0))
  {
    return false;
  }
  for (int i = 0; i < k; ++i)
  {
    weights[i] /= sum;
  }
  return true;
}

// Negative or NaN weights count as zero.
void Sanitize(VertexWeights& w)
{
  for (double& x : w.Weights)
  {
    if (!(x > 0.0))
    {
      x = 0.0;
    }
  }
}

} // namespace

std::size_t NormalizeWeights(VertexWeights& w)
{
  Sanitize(w);
  std::size_t zero = 0;
  const int k = w.Influences;
  for (std::size_t v = 0; v < w.NumberOfVertices; ++v)
  {
    int* joints = &w.Joints[static_cast<std::size_t>(k) * v];
    double* weights = &w.Weights[static_cast<std::size_t>(k) * v];
    SortVertex(joints, weights, k);
    zero += NormalizeVertex(weights, k) ? 0 : 1;
  }
  return zero;
}

std::size_t PruneWeights(VertexWeights& w, double threshold)
{
  Sanitize(w);
  std::size_t zero = 0;
  const int k = w.Influences;
  for (std::size_t v = 0; v < w.NumberOfVertices; ++v)
  {
    int* joints = &w.Joints[static_cast<std::size_t>(k) * v];
    double* weights = &w.Weights[static_cast<std::size_t>(k) * v];
    SortVertex(joints, weights, k);
    double sum = 0.0;
    for (int i = 0; i < k; ++i)
    {
      sum += weights[i];
    }
    // Slot 0 holds the largest weight and is always kept.
    for (int i = 1; i < k; ++i)
    {
      if (weights[i] < threshold * sum)
      {
        weights[i] = 0.0;
        joints[i] = 0;
      }
    }
    zero += NormalizeVertex(weights, k) ? 0 : 1;
  }
  return zero;
}

std::size_t LimitInfluences(VertexWeights& w, int k)
{
  Sanitize(w);
  const int old = w.Influences;
  const int keep = std::max(1, std::min(k, old));
  std::size_t zero = 0;
  for (std::size_t v = 0; v < w.NumberOfVertices; ++v)
  {
    int* joints = &w.Joints[static_cast<std::size_t>(old) * v];
    double* weights = &w.Weights[static_cast<std::size_t>(old) * v];
    SortVertex(joints, weights, old);
    // Compact in place: slots [0, keep) of vertex v move to the new stride.
    int* outJ = &w.Joints[static_cast<std::size_t>(keep) * v];
    double* outW = &w.Weights[static_cast<std::size_t>(keep) * v];
    for (int i = 0; i < keep; ++i)
    {
      outJ[i] = joints[i];
      outW[i] = weights[i];
    }
    zero += NormalizeVertex(outW, keep) ? 0 : 1;
  }
  if (old > 0)
  {
    w.Influences = keep;
    w.Joints.resize(static_cast<std::size_t>(keep) * w.NumberOfVertices);
    w.Weights.resize(static_cast<std::size_t>(keep) * w.NumberOfVertices);
  }
  return zero;
}

std::string SmoothWeights(VertexWeights& w,
  Span<const std::int64_t> triangles,
  int iterations,
  double factor,
  int maximumInfluences,
  const ProgressFunction& progress,
  std::size_t* rejectedTriangles)
{
  if (!(factor > 0.0 && factor <= 1.0))
  {
    return "the smoothing factor must be in (0, 1]";
  }
  if (maximumInfluences < 1)
  {
    return "MaximumInfluences must be at least 1";
  }
  if (iterations < 0)
  {
    return "the number of smoothing iterations must not be negative";
  }
  if (triangles.size() % 3 != 0)
  {
    return "the triangle list must have 3 indices per triangle";
  }
  detail::WeightMesh mesh;
  std::size_t rejected = 0;
  BuildWeightMesh(w.NumberOfVertices, Span<const Vec3>(), triangles, mesh, rejected);
  if (rejectedTriangles)
  {
    *rejectedTriangles = rejected;
  }
  Sanitize(w);
  const std::size_t nv = w.NumberOfVertices;
  // Work on every vertex's sparse (joint, weight) list; lists may grow up to the union of the
  // one-ring's joints within a step, then are cut back to maximumInfluences.
  std::vector<std::vector<std::pair<int, double>>> current(nv), next(nv);
  const int k = w.Influences;
  for (std::size_t v = 0; v < nv; ++v)
  {
    for (int i = 0; i < k; ++i)
    {
      const double x = w.Weights[static_cast<std::size_t>(k) * v + static_cast<std::size_t>(i)];
      if (x > 0.0)
      {
        current[v].emplace_back(
          w.Joints[static_cast<std::size_t>(k) * v + static_cast<std::size_t>(i)], x);
      }
    }
  }
  auto normalizeList = [](std::vector<std::pair<int, double>>& list)
  {
    double sum = 0.0;
    for (const auto& e : list)
    {
      sum += e.second;
    }
    if (sum > 0.0)
    {
      for (auto& e : list)
      {
        e.second /= sum;
      }
    }
  };
  for (auto& list : current)
  {
    normalizeList(list);
  }
  std::vector<std::pair<int, double>> acc;
  auto add = [&acc](int joint, double x)
  {
    for (auto& e : acc)
    {
      if (e.first == joint)
      {
        e.second += x;
        return;
      }
    }
    acc.emplace_back(joint, x);
  };
  for (int it = 0; it < iterations; ++it)
  {
    for (std::size_t v = 0; v < nv; ++v)
    {
      acc.clear();
      int valence = 0;
      for (auto vv = mesh.cvv_iter(detail::WeightMesh::VertexHandle(static_cast<int>(v)));
           vv.is_valid();
           ++vv)
      {
        ++valence;
      }
      if (valence == 0 || current[v].empty())
      {
        // Isolated vertices, and vertices without weights, are left as they are (a vertex with
        // no weight stays unweighted rather than taking its neighbours').
        next[v] = current[v];
        continue;
      }
      for (const auto& e : current[v])
      {
        add(e.first, (1.0 - factor) * e.second);
      }
      // Neighbours without weights contribute nothing; renormalising below keeps the sum 1.
      const double share = factor / valence;
      for (auto vv = mesh.cvv_iter(detail::WeightMesh::VertexHandle(static_cast<int>(v)));
           vv.is_valid();
           ++vv)
      {
        for (const auto& e : current[static_cast<std::size_t>(vv->idx())])
        {
          add(e.first, share * e.second);
        }
      }
      std::stable_sort(acc.begin(),
        acc.end(),
        [](const std::pair<int, double>& a, const std::pair<int, double>& b)
        { return a.second > b.second; });
      if (acc.size() > static_cast<std::size_t>(maximumInfluences))
      {
        acc.resize(static_cast<std::size_t>(maximumInfluences));
      }
      normalizeList(acc);
      next[v] = acc;
    }
    std::swap(current, next);
    if (progress && !progress(static_cast<double>(it + 1) / static_cast<double>(iterations)))
    {
      return "aborted";
    }
  }
  w.Resize(nv, maximumInfluences);
  for (std::size_t v = 0; v < nv; ++v)
  {
    auto& list = current[v];
    std::stable_sort(list.begin(),
      list.end(),
      [](const std::pair<int, double>& a, const std::pair<int, double>& b)
      { return a.second > b.second; });
    if (list.size() > static_cast<std::size_t>(maximumInfluences))
    {
      list.resize(static_cast<std::size_t>(maximumInfluences));
    }
    normalizeList(list);
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      w.Joints[static_cast<std::size_t>(maximumInfluences) * v + i] = list[i].first;
      w.Weights[static_cast<std::size_t>(maximumInfluences) * v + i] = list[i].second;
    }
  }
  return std::string();
}

} // namespace armature
