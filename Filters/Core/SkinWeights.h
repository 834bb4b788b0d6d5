// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Automatic skin weights from a skeleton, and the weight tools (normalise, prune, limit,
// smooth). Plain C++17 + GLM in the interface; OpenMesh (connectivity) and Eigen (sparse
// Cholesky) are used only inside SkinWeights.cxx / SkinWeightTools.cxx.
//
// Shapes follow libigl's style: #V vertices, #F triangles, #B bones, #J joints, K influences.
#ifndef SkinWeights_h
#define SkinWeights_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace armature
{

struct Skeleton;

/// A bone for weight computation: the segment Head-Tail (a point when they coincide), moved
/// by joint Joint. A joint may own several bones (one per child).
struct Bone
{
  int Joint = 0;
  Vec3 Head{ 0.0 };
  Vec3 Tail{ 0.0 };
};

/// The bones of a finalized skeleton in its bind pose (joint positions c_j = the origin of
/// inverse(InverseBind_j), i.e. PoseWorld at rest when the inverse binds are derived):
///   - one segment c_j -> c_k per child k of joint j, owned by j (joint j's transform moves it);
///   - a leaf joint (no child) owns the segment from c_j along its parent's direction,
///     c_j -> c_j + leafFraction (c_j - c_parent); a leaf that is a root, or whose parent sits
///     at the same place, or leafFraction == 0, owns the point bone c_j.
/// Every joint owns at least one bone. out: #B bones, joints in index order.
void SkeletonBones(const Skeleton& skeleton, double leafFraction, std::vector<Bone>& out);

/// Distance from p to the segment a-b (a point when a == b).
double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b);

/// Influences with a fixed stride: vertex v's joints are Joints[K v .. K v + K), its weights
/// Weights[K v ..]; unused slots have weight 0 (and joint 0). The tools keep every vertex's
/// slots sorted by decreasing weight.
struct VertexWeights
{
  std::size_t NumberOfVertices = 0;
  int Influences = 0;          ///< K, the stride
  std::vector<int> Joints;     ///< #V by K
  std::vector<double> Weights; ///< #V by K

  void Resize(std::size_t numberOfVertices, int influences);
};

/// Called with the fraction done in [0, 1]; returning false aborts the computation.
using ProgressFunction = std::function<bool(double)>;

enum class SkinWeightMethod : std::uint8_t
{
  /// Per joint, d_j = distance from the vertex to the nearest of its bones, d = min_j d_j;
  /// w_j = (1 - x_j)^2 with x_j = min(1, (d_j / d - 1) / Falloff): 1 for the nearest joint,
  /// falling smoothly to 0 for joints (1 + Falloff) times farther; continuous across the
  /// places where the nearest joint changes (0.5 / 0.5 between two equidistant joints). Falloff
  /// is relative, so thin parts (fingers) blend over a proportionally short length. O(#V #B).
  NearestBone,
  /// Baran and Popovic, "Automatic Rigging and Animation of 3D Characters" (SIGGRAPH 2007):
  /// per joint j, (L + A H) w_j = A H p_j on the mesh, L the cotangent Laplacian
  /// (sum over edges of (cot a + cot b) / 2 (w_u - w_v)^2), A the barycentric vertex areas,
  /// H_ii = HeatConstant / d_i^2 where d_i is the distance to the nearest bone visible from
  /// vertex i (the segment to its closest point crosses no triangle), p_j(i) = 1 / m when
  /// joint j owns one of the m visible bones within 1e-4 relative of that distance (else 0).
  /// A vertex that sees no bone gets no heat (its weights diffuse from its neighbours); a
  /// connected part of the mesh where no vertex sees a bone, and a vertex in no triangle, get
  /// heat from the nearest bone regardless of visibility. The matrix is factored once (Eigen's
  /// SimplicialLDLT) and solved once per joint that is some vertex's nearest. The weights sum
  /// to 1 by linearity; negatives (obtuse triangles) are clamped to 0.
  BoneHeat
};

/// What a weight computation met, for the caller to report.
struct SkinWeightsReport
{
  std::size_t RejectedTriangles = 0;          ///< degenerate or non-manifold for OpenMesh: ignored
  std::size_t VerticesWithoutVisibleBone = 0; ///< BoneHeat: weights diffused from neighbours
  std::size_t VerticesWithForcedHeat = 0;     ///< BoneHeat: heat from the nearest bone, unseen
  std::size_t Solves = 0;                     ///< BoneHeat: linear solves done
};

/// Computes K = MaximumInfluences weights per vertex: the method's weights, then the K
/// largest kept, sorted by decreasing weight, renormalised to sum to 1.
struct SkinWeightsJob
{
  Span<const Vec3> Points;            ///< #V bind-pose positions
  Span<const std::int64_t> Triangles; ///< #F by 3 vertex indices (BoneHeat needs them)
  Span<const Bone> Bones;             ///< #B, Joint in [0, NumberOfJoints)
  std::size_t NumberOfJoints = 0;
  SkinWeightMethod Method = SkinWeightMethod::BoneHeat;
  int MaximumInfluences = 4; ///< K >= 1
  double Falloff = 1.0;      ///< NearestBone, > 0 (see above)
  double HeatConstant = 1.0; ///< BoneHeat's c, > 0 (the paper's value is 1)
  bool Visibility = true;    ///< BoneHeat: limit heat to visible bones
  ProgressFunction Progress; ///< optional

  /// "" when the job is well formed (indices in range, finite points, parameters valid).
  std::string Validate() const;

  /// Computes `out` (#V by K). Returns "" or an error; "aborted" when Progress said stop
  /// (out is then unspecified).
  std::string Run(VertexWeights& out, SkinWeightsReport* report = nullptr) const;
};

// --- Weight tools: each leaves every vertex with weights summing to 1 (except vertices whose
// weights were all zero, which stay zero and are counted), non-negative, sorted. ------------

/// Divides each vertex's weights by their sum. Returns the number of all-zero vertices.
std::size_t NormalizeWeights(VertexWeights& w);

/// Zeroes the weights below threshold * (the vertex's weight sum), keeping at least the
/// largest, and renormalises. Returns the number of all-zero vertices.
std::size_t PruneWeights(VertexWeights& w, double threshold);

/// Keeps the k largest weights of each vertex (the stride becomes min(k, K)) and renormalises.
/// Returns the number of all-zero vertices.
std::size_t LimitInfluences(VertexWeights& w, int k);

/// `iterations` steps of w_i <- (1 - factor) w_i + factor * mean_{j in ring(i)} w_j (the
/// uniform Laplacian on the triangles' edges, OpenMesh's one-rings; factor in (0, 1]), each
/// joint's weight smoothed, then the maximumInfluences largest kept (the stride becomes
/// maximumInfluences) and renormalised. Convex averaging keeps weights non-negative and
/// summing to 1. Returns "" or an error ("aborted" when progress said stop).
std::string SmoothWeights(VertexWeights& w,
  Span<const std::int64_t> triangles,
  int iterations,
  double factor,
  int maximumInfluences,
  const ProgressFunction& progress = ProgressFunction(),
  std::size_t* rejectedTriangles = nullptr);

} // namespace armature

#endif
