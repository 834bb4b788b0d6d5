// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkinWeights.h"

#include "Skeleton.h"
#include "SkinWeightsMesh.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace armature
{

void VertexWeights::Resize(std::size_t numberOfVertices, int influences)
{
  this->NumberOfVertices = numberOfVertices;
  this->Influences = influences;
  const std::size_t n = numberOfVertices * static_cast<std::size_t>(std::max(influences, 0));
  this->Joints.assign(n, 0);
  this->Weights.assign(n, 0.0);
}

void SkeletonBones(const Skeleton& skeleton, double leafFraction, std::vector<Bone>& out)
{
  out.clear();
  const std::size_t n = skeleton.size();
  std::vector<Vec3> c(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    c[j] = Vec3(AffineInverse(skeleton.InverseBind[j])[3]);
  }
  std::vector<std::vector<int>> children(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const int p = skeleton.Parents[k];
    if (p >= 0)
    {
      children[static_cast<std::size_t>(p)].push_back(static_cast<int>(k));
    }
  }
  for (std::size_t j = 0; j < n; ++j)
  {
    const int joint = static_cast<int>(j);
    for (int k : children[j])
    {
      out.push_back({ joint, c[j], c[static_cast<std::size_t>(k)] });
    }
    if (children[j].empty())
    {
      const int p = skeleton.Parents[j];
      Vec3 tail = c[j];
      if (p >= 0 && leafFraction > 0.0)
      {
        tail = c[j] + leafFraction * (c[j] - c[static_cast<std::size_t>(p)]);
      }
      out.push_back({ joint, c[j], tail });
    }
  }
}

double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  double t = len2 > 0.0 ? glm::dot(p - a, ab) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return glm::length(p - (a + t * ab));
}

namespace
{

Vec3 ClosestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  double t = len2 > 0.0 ? glm::dot(p - a, ab) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return a + t * ab;
}

// Keeps the k largest (joint, weight) pairs of one vertex, sorted by decreasing weight.
inline void InsertTop(int* joints, double* weights, int k, int joint, double weight)
{
  if (!(weight > weights[k - 1]))
  {
    return;
  }
  int i = k - 1;
  while (i > 0 && weights[i - 1] < weight)
  {
    joints[i] = joints[i - 1];
    weights[i] = weights[i - 1];
    --i;
  }
  joints[i] = joint;
  weights[i] = weight;
}

void NormalizeVertex(double* w, int k)
{
  double sum = 0.0;
  for (int i = 0; i < k; ++i)
  {
    sum += w[i];
  }
  if (sum > 0.0)
  {
    for (int i = 0; i < k; ++i)
    {
      w[i] /= sum;
    }
  }
}

// --- Visibility: a bounding-volume hierarchy over the triangles -----------------------------

class SegmentTester
{
public:
  SegmentTester(Span<const Vec3> points, Span<const std::int64_t> triangles)
    : Points(points)
    , Triangles(triangles)
  {
    const std::size_t nf = triangles.size() / 3;
    this->Order.resize(nf);
    std::iota(this->Order.begin(), this->Order.end(), 0);
    this->Centroids.resize(nf);
    this->Boxes.resize(nf);
    for (std::size_t f = 0; f < nf; ++f)
    {
      Box b;
      for (int k = 0; k < 3; ++k)
      {
        b.Grow(points[static_cast<std::size_t>(triangles[3 * f + k])]);
      }
      this->Boxes[f] = b;
      this->Centroids[f] = 0.5 * (b.Lo + b.Hi);
    }
    if (nf > 0)
    {
      this->Nodes.reserve(4 * nf / LeafSize + 2);
      this->Nodes.emplace_back();
      this->BuildInto(0, 0, nf);
    }
  }

  /// True when the open segment p -> q crosses no triangle (triangles having vertex `skip`
  /// are ignored: they touch p).
  bool Visible(const Vec3& p, const Vec3& q, std::int64_t skip) const
  {
    if (this->Nodes.empty())
    {
      return true;
    }
    const Vec3 d = q - p;
    const Vec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0)
    {
      const Node& node = this->Nodes[static_cast<std::size_t>(stack[--top])];
      if (!node.Bounds.HitsSegment(p, inv))
      {
        continue;
      }
      if (node.Count > 0)
      {
        for (int i = 0; i < node.Count; ++i)
        {
          const std::size_t f =
            this->Order[static_cast<std::size_t>(node.First) + static_cast<std::size_t>(i)];
          const std::int64_t* t = &this->Triangles[3 * f];
          if (t[0] == skip || t[1] == skip || t[2] == skip)
          {
            continue;
          }
          if (this->Crosses(p, d, t))
          {
            return false;
          }
        }
      }
      else if (top + 2 <= 128)
      {
        stack[top++] = node.First;
        stack[top++] = node.First + 1;
      }
    }
    return true;
  }

private:
  static constexpr std::size_t LeafSize = 4;

  struct Box
  {
    Vec3 Lo{ std::numeric_limits<double>::infinity() };
    Vec3 Hi{ -std::numeric_limits<double>::infinity() };
    void Grow(const Vec3& p)
    {
      this->Lo = glm::min(this->Lo, p);
      this->Hi = glm::max(this->Hi, p);
    }
    void Grow(const Box& b)
    {
      this->Lo = glm::min(this->Lo, b.Lo);
      this->Hi = glm::max(this->Hi, b.Hi);
    }
    // Slab test of the segment p + t d, t in [0, 1] (inv = 1 / d componentwise).
    bool HitsSegment(const Vec3& p, const Vec3& inv) const
    {
      double t0 = 0.0, t1 = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        double lo = (this->Lo[a] - p[a]) * inv[a];
        double hi = (this->Hi[a] - p[a]) * inv[a];
        if (std::isnan(lo) || std::isnan(hi))
        {
          // d[a] == 0 and p on a slab plane: inside the slab iff Lo <= p <= Hi.
          if (p[a] < this->Lo[a] || p[a] > this->Hi[a])
          {
            return false;
          }
          continue;
        }
        if (lo > hi)
        {
          std::swap(lo, hi);
        }
        t0 = std::max(t0, lo);
        t1 = std::min(t1, hi);
        if (t0 > t1)
        {
          return false;
        }
      }
      return true;
    }
  };

  struct Node
  {
    Box Bounds;
    int First = 0; // leaf: first index into Order; inner: index of the left child
    int Count = 0; // > 0: leaf
  };

  // Fills node `slot` with triangles Order[begin, end); children are allocated next to each
  // other (left = First, right = First + 1), split at the median centroid of the widest axis.
  void BuildInto(int slot, std::size_t begin, std::size_t end)
  {
    Box bounds, centroids;
    for (std::size_t i = begin; i < end; ++i)
    {
      bounds.Grow(this->Boxes[this->Order[i]]);
      centroids.Grow(this->Centroids[this->Order[i]]);
    }
    this->Nodes[static_cast<std::size_t>(slot)].Bounds = bounds;
    if (end - begin <= LeafSize)
    {
      this->Nodes[static_cast<std::size_t>(slot)].First = static_cast<int>(begin);
      this->Nodes[static_cast<std::size_t>(slot)].Count = static_cast<int>(end - begin);
      return;
    }
    const Vec3 extent = centroids.Hi - centroids.Lo;
    const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(this->Order.begin() + static_cast<std::ptrdiff_t>(begin),
      this->Order.begin() + static_cast<std::ptrdiff_t>(mid),
      this->Order.begin() + static_cast<std::ptrdiff_t>(end),
      [&](std::size_t x, std::size_t y)
      { return this->Centroids[x][axis] < this->Centroids[y][axis]; });
    const int left = static_cast<int>(this->Nodes.size());
    this->Nodes.emplace_back();
    this->Nodes.emplace_back();
    this->Nodes[static_cast<std::size_t>(slot)].First = left;
    this->BuildInto(left, begin, mid);
    this->BuildInto(left + 1, mid, end);
  }

  // Moller-Trumbore: does p + t d cross triangle t for t in (0, 1)?
  bool Crosses(const Vec3& p, const Vec3& d, const std::int64_t* t) const
  {
    const Vec3& a = this->Points[static_cast<std::size_t>(t[0])];
    const Vec3 e1 = this->Points[static_cast<std::size_t>(t[1])] - a;
    const Vec3 e2 = this->Points[static_cast<std::size_t>(t[2])] - a;
    const Vec3 h = glm::cross(d, e2);
    const double det = glm::dot(e1, h);
    const double scale = glm::length(e1) * glm::length(e2) * glm::length(d);
    if (std::abs(det) <= 1e-14 * scale)
    {
      return false; // parallel (or degenerate)
    }
    const double inv = 1.0 / det;
    const Vec3 s = p - a;
    const double u = glm::dot(s, h) * inv;
    if (u < 0.0 || u > 1.0)
    {
      return false;
    }
    const Vec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) * inv;
    if (v < 0.0 || u + v > 1.0)
    {
      return false;
    }
    const double hit = glm::dot(e2, q) * inv;
    return hit > 1e-9 && hit < 1.0 - 1e-9;
  }

  Span<const Vec3> Points;
  Span<const std::int64_t> Triangles;
  std::vector<std::size_t> Order;
  std::vector<Vec3> Centroids;
  std::vector<Box> Boxes;
  std::vector<Node> Nodes;
};

// Progress in [from, to] of a loop at i of n, every 4096 steps; false: abort.
bool Step(const ProgressFunction& progress, std::size_t i, std::size_t n, double from, double to)
{
  if (!progress || (i % 4096) != 0)
  {
    return true;
  }
  return progress(from + (to - from) * (n ? static_cast<double>(i) / static_cast<double>(n) : 1.0));
}

std::string NearestBone(const SkinWeightsJob& job, VertexWeights& out)
{
  const std::size_t nv = job.Points.size();
  const int k = job.MaximumInfluences;
  std::vector<double> d(job.NumberOfJoints);
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (!Step(job.Progress, v, nv, 0.0, 1.0))
    {
      return "aborted";
    }
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    double nearest = std::numeric_limits<double>::infinity();
    for (const Bone& b : job.Bones)
    {
      const double x = DistanceToSegment(job.Points[v], b.Head, b.Tail);
      double& dj = d[static_cast<std::size_t>(b.Joint)];
      dj = std::min(dj, x);
      nearest = std::min(nearest, x);
    }
    int* joints = &out.Joints[static_cast<std::size_t>(k) * v];
    double* weights = &out.Weights[static_cast<std::size_t>(k) * v];
    if (!(nearest > 0.0))
    {
      // On a bone: every joint owning a bone through this point shares it.
      for (std::size_t j = 0; j < d.size(); ++j)
      {
        if (d[j] == 0.0)
        {
          InsertTop(joints, weights, k, static_cast<int>(j), 1.0);
        }
      }
    }
    else
    {
      for (std::size_t j = 0; j < d.size(); ++j)
      {
        const double x = (d[j] / nearest - 1.0) / job.Falloff;
        if (x < 1.0)
        {
          InsertTop(joints, weights, k, static_cast<int>(j), (1.0 - x) * (1.0 - x));
        }
      }
    }
    NormalizeVertex(weights, k);
  }
  return std::string();
}

// Heat sources of one vertex: the joints owning its nearest (visible) bones and their shares.
struct Heat
{
  double H = 0.0; // c / d^2, 0 when no bone is visible
  std::vector<std::pair<int, double>> Sources;
};

std::string BoneHeat(const SkinWeightsJob& job, VertexWeights& out, SkinWeightsReport& report)
{
  const std::size_t nv = job.Points.size();
  const std::size_t nb = job.Bones.size();
  const int k = job.MaximumInfluences;
  const ProgressFunction& progress = job.Progress;

  detail::WeightMesh mesh;
  BuildWeightMesh(nv, job.Points, job.Triangles, mesh, report.RejectedTriangles);

  // A length scale for the "on the bone" guard.
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const Vec3& p : job.Points)
  {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = nv ? glm::length(hi - lo) : 1.0;
  const double minDistance = std::max(1e-9 * extent, std::numeric_limits<double>::min());

  // 1. Heat: nearest visible bones (progress 0 - 0.25).
  const SegmentTester tester(job.Points, job.Triangles);
  std::vector<Heat> heat(nv);
  std::vector<double> dist(nb);
  std::vector<std::size_t> order(nb);
  auto assign = [&](std::size_t v, double d, const std::vector<std::size_t>& bones)
  {
    Heat& h = heat[v];
    d = std::max(d, minDistance);
    h.H = job.HeatConstant / (d * d);
    h.Sources.clear();
    const double share = 1.0 / static_cast<double>(bones.size());
    for (std::size_t b : bones)
    {
      const int joint = job.Bones[b].Joint;
      auto it = std::find_if(h.Sources.begin(),
        h.Sources.end(),
        [joint](const std::pair<int, double>& s) { return s.first == joint; });
      if (it == h.Sources.end())
      {
        h.Sources.emplace_back(joint, share);
      }
      else
      {
        it->second += share;
      }
    }
  };
  // Heat from the nearest bones (within 1e-4 relative), visible or not.
  std::vector<std::size_t> chosen;
  auto nearestAll = [&](std::size_t v)
  {
    for (std::size_t b = 0; b < nb; ++b)
    {
      dist[b] = DistanceToSegment(job.Points[v], job.Bones[b].Head, job.Bones[b].Tail);
    }
    const double d = *std::min_element(dist.begin(), dist.end());
    chosen.clear();
    for (std::size_t b = 0; b < nb; ++b)
    {
      if (dist[b] <= d * (1.0 + 1e-4))
      {
        chosen.push_back(b);
      }
    }
    assign(v, d, chosen);
  };
  std::vector<char> isolated(nv, 0);
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (!Step(progress, v, nv, 0.0, 0.25))
    {
      return "aborted";
    }
    const auto vh = detail::WeightMesh::VertexHandle(static_cast<int>(v));
    isolated[v] = mesh.is_isolated(vh) ? 1 : 0;
    if (isolated[v] || !job.Visibility)
    {
      nearestAll(v);
      continue;
    }
    const Vec3& p = job.Points[v];
    for (std::size_t b = 0; b < nb; ++b)
    {
      dist[b] = DistanceToSegment(p, job.Bones[b].Head, job.Bones[b].Tail);
    }
    std::iota(order.begin(), order.end(), 0);
    std::sort(
      order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return dist[x] < dist[y]; });
    chosen.clear();
    double seen = -1.0;
    for (std::size_t b : order)
    {
      if (seen >= 0.0 && dist[b] > seen * (1.0 + 1e-4))
      {
        break;
      }
      const Bone& bone = job.Bones[b];
      if (tester.Visible(
            p, ClosestOnSegment(p, bone.Head, bone.Tail), static_cast<std::int64_t>(v)))
      {
        if (seen < 0.0)
        {
          seen = dist[b];
        }
        chosen.push_back(b);
      }
    }
    if (chosen.empty())
    {
      ++report.VerticesWithoutVisibleBone;
      heat[v].H = 0.0;
      heat[v].Sources.clear();
    }
    else
    {
      assign(v, seen, chosen);
    }
  }

  // 2. Connected parts that see no bone at all get heat from their nearest bones.
  if (job.Visibility && report.VerticesWithoutVisibleBone > 0)
  {
    std::vector<int> component(nv, -1);
    std::vector<std::size_t> stack, members;
    for (std::size_t seed = 0; seed < nv; ++seed)
    {
      if (component[seed] >= 0)
      {
        continue;
      }
      members.clear();
      bool heated = false;
      stack.push_back(seed);
      component[seed] = static_cast<int>(seed);
      while (!stack.empty())
      {
        const std::size_t v = stack.back();
        stack.pop_back();
        members.push_back(v);
        heated = heated || heat[v].H > 0.0;
        for (auto vv = mesh.cvv_iter(detail::WeightMesh::VertexHandle(static_cast<int>(v)));
             vv.is_valid();
             ++vv)
        {
          const auto u = static_cast<std::size_t>(vv->idx());
          if (component[u] < 0)
          {
            component[u] = static_cast<int>(seed);
            stack.push_back(u);
          }
        }
      }
      if (!heated)
      {
        for (std::size_t v : members)
        {
          nearestAll(v);
          ++report.VerticesWithForcedHeat;
          --report.VerticesWithoutVisibleBone;
        }
      }
    }
  }
  if (progress && !progress(0.25))
  {
    return "aborted";
  }

  // 3. The system (L + A H), L the cotangent Laplacian (progress 0.25 - 0.3).
  std::vector<double> area(nv, 0.0);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(4 * mesh.n_edges() + nv);
  std::vector<double> diagonal(nv, 0.0);
  for (const auto f : mesh.faces())
  {
    auto fv = mesh.cfv_iter(f);
    const int a = fv->idx();
    ++fv;
    const int b = fv->idx();
    ++fv;
    const int c = fv->idx();
    const double third =
      glm::length(glm::cross(
        job.Points[static_cast<std::size_t>(b)] - job.Points[static_cast<std::size_t>(a)],
        job.Points[static_cast<std::size_t>(c)] - job.Points[static_cast<std::size_t>(a)])) /
      6.0;
    area[static_cast<std::size_t>(a)] += third;
    area[static_cast<std::size_t>(b)] += third;
    area[static_cast<std::size_t>(c)] += third;
  }
  for (const auto e : mesh.edges())
  {
    double w = 0.0;
    for (int side = 0; side < 2; ++side)
    {
      const auto h = mesh.halfedge_handle(e, side);
      if (mesh.is_boundary(h))
      {
        continue;
      }
      const Vec3& p0 = job.Points[static_cast<std::size_t>(mesh.from_vertex_handle(h).idx())];
      const Vec3& p1 = job.Points[static_cast<std::size_t>(mesh.to_vertex_handle(h).idx())];
      const Vec3& o = job.Points[static_cast<std::size_t>(
        mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx())];
      const Vec3 u = p0 - o, v = p1 - o;
      const double cross = glm::length(glm::cross(u, v));
      if (cross > 1e-14 * glm::dot(u, u) + 1e-300)
      {
        w += 0.5 * glm::dot(u, v) / cross;
      }
    }
    const int i = mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
    const int j = mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
    entries.emplace_back(i, j, -w);
    entries.emplace_back(j, i, -w);
    diagonal[static_cast<std::size_t>(i)] += w;
    diagonal[static_cast<std::size_t>(j)] += w;
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    // A vertex in no triangle has no area and no neighbour: its row is w = p.
    const double ah = isolated[v] ? 1.0 : area[v] * heat[v].H;
    entries.emplace_back(static_cast<int>(v), static_cast<int>(v), diagonal[v] + ah);
  }
  Eigen::SparseMatrix<double> system(static_cast<Eigen::Index>(nv), static_cast<Eigen::Index>(nv));
  system.setFromTriplets(entries.begin(), entries.end());
  entries.clear();
  entries.shrink_to_fit();
  if (progress && !progress(0.3))
  {
    return "aborted";
  }

  // 4. Factor once (progress 0.3 - 0.5), then one solve per heated joint (0.5 - 1).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(system);
  if (solver.info() != Eigen::Success)
  {
    return "the bone heat system could not be factored (degenerate triangles?)";
  }
  // LDLT of a semi-definite matrix may "succeed" with a zero pivot: check D.
  const auto d = solver.vectorD();
  for (Eigen::Index i = 0; i < d.size(); ++i)
  {
    if (!(d[i] > 0.0) || !std::isfinite(d[i]))
    {
      return "the bone heat system is singular (a part of the mesh without heat, or degenerate "
             "triangles)";
    }
  }
  if (progress && !progress(0.5))
  {
    return "aborted";
  }
  std::vector<char> heated(job.NumberOfJoints, 0);
  for (const Heat& h : heat)
  {
    for (const auto& s : h.Sources)
    {
      heated[static_cast<std::size_t>(s.first)] = 1;
    }
  }
  const auto solves = static_cast<std::size_t>(std::count(heated.begin(), heated.end(), 1));
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(nv));
  Eigen::VectorXd w(static_cast<Eigen::Index>(nv));
  std::size_t done = 0;
  for (std::size_t j = 0; j < job.NumberOfJoints; ++j)
  {
    if (!heated[j])
    {
      continue;
    }
    for (std::size_t v = 0; v < nv; ++v)
    {
      double p = 0.0;
      for (const auto& s : heat[v].Sources)
      {
        p += s.first == static_cast<int>(j) ? s.second : 0.0;
      }
      const double ah = isolated[v] ? 1.0 : area[v] * heat[v].H;
      rhs[static_cast<Eigen::Index>(v)] = ah * p;
    }
    w = solver.solve(rhs);
    for (std::size_t v = 0; v < nv; ++v)
    {
      const double x = std::min(1.0, w[static_cast<Eigen::Index>(v)]);
      if (x > 0.0)
      {
        InsertTop(&out.Joints[static_cast<std::size_t>(k) * v],
          &out.Weights[static_cast<std::size_t>(k) * v],
          k,
          static_cast<int>(j),
          x);
      }
    }
    ++done;
    ++report.Solves;
    if (progress && !progress(0.5 + 0.5 * static_cast<double>(done) / static_cast<double>(solves)))
    {
      return "aborted";
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    double* weights = &out.Weights[static_cast<std::size_t>(k) * v];
    if (!(weights[0] > 0.0) && !heat[v].Sources.empty())
    {
      weights[0] = 1.0; // cannot happen with a positive definite system; be safe
      out.Joints[static_cast<std::size_t>(k) * v] = heat[v].Sources.front().first;
    }
    NormalizeVertex(weights, k);
  }
  return std::string();
}

} // namespace

std::string SkinWeightsJob::Validate() const
{
  if (this->MaximumInfluences < 1)
  {
    return "MaximumInfluences must be at least 1";
  }
  if (this->Bones.empty())
  {
    return "no bones";
  }
  if (this->Points.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
  {
    return "too many points";
  }
  if (this->Method == SkinWeightMethod::NearestBone &&
    !(this->Falloff > 0.0 && std::isfinite(this->Falloff)))
  {
    return "Falloff must be positive and finite";
  }
  if (this->Method == SkinWeightMethod::BoneHeat &&
    !(this->HeatConstant > 0.0 && std::isfinite(this->HeatConstant)))
  {
    return "HeatConstant must be positive and finite";
  }
  for (std::size_t b = 0; b < this->Bones.size(); ++b)
  {
    const Bone& bone = this->Bones[b];
    if (bone.Joint < 0 || static_cast<std::size_t>(bone.Joint) >= this->NumberOfJoints)
    {
      return "bone " + std::to_string(b) + " has joint " + std::to_string(bone.Joint) +
        " but there are " + std::to_string(this->NumberOfJoints) + " joints";
    }
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(bone.Head[a]) || !std::isfinite(bone.Tail[a]))
      {
        return "bone " + std::to_string(b) + " is not finite";
      }
    }
  }
  for (std::size_t v = 0; v < this->Points.size(); ++v)
  {
    const Vec3& p = this->Points[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      return "point " + std::to_string(v) + " is not finite";
    }
  }
  if (this->Triangles.size() % 3 != 0)
  {
    return "the triangle list must have 3 indices per triangle";
  }
  const auto n = static_cast<std::int64_t>(this->Points.size());
  for (std::size_t i = 0; i < this->Triangles.size(); ++i)
  {
    if (this->Triangles[i] < 0 || this->Triangles[i] >= n)
    {
      return "triangle " + std::to_string(i / 3) + " references point " +
        std::to_string(this->Triangles[i]) + " but there are " + std::to_string(n) + " points";
    }
  }
  return std::string();
}

std::string SkinWeightsJob::Run(VertexWeights& out, SkinWeightsReport* report) const
{
  std::string error = this->Validate();
  if (!error.empty())
  {
    return error;
  }
  SkinWeightsReport local;
  SkinWeightsReport& r = report ? *report : local;
  r = SkinWeightsReport();
  out.Resize(this->Points.size(), this->MaximumInfluences);
  std::string result = this->Method == SkinWeightMethod::NearestBone ? NearestBone(*this, out)
                                                                     : BoneHeat(*this, out, r);
  if (result.empty() && this->Progress && !this->Progress(1.0))
  {
    result = "aborted";
  }
  return result;
}

} // namespace armature
