// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Linear blend skinning on raw interleaved arrays: v_a = sum_i w_i M_ia M_id^-1 v_d.
#ifndef SkinningJob_h
#define SkinningJob_h

#include "ArmatureJob.h"
#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace armature
{

/// One set of influences (glTF JOINTS_n / WEIGHTS_n): Components joint indices and as many
/// weights per vertex, interleaved and tightly packed (#V by Components each).
/// Joints: any integer type; weights: Float32 or Float64. Each array's size is in bytes and
/// must cover #V x Components elements (Validate checks it). Filled from vtkDataArrays j, w:
///   set.JointType / WeightType = the arrays' types, set.Components = their component count,
///   set.Joints = RawBytes(j->GetVoidPointer(0), j->GetNumberOfValues(), set.JointType),
///   set.Weights = RawBytes(w->GetVoidPointer(0), w->GetNumberOfValues(), set.WeightType).
struct InfluenceSet
{
  ConstBytes Joints;
  ScalarType JointType = ScalarType::UInt16;
  ConstBytes Weights;
  ScalarType WeightType = ScalarType::Float32;
  int Components = 4;
};

/// An interleaved per-vertex vector array (#V by Components) read from In and written to Out
/// (In == Out allowed), each covering #V x Components elements. Float32 or Float64.
/// Components: 3 (points, normals) or 3/4 for tangents (w, the handedness, is copied). An
/// optional stream is absent when In is empty and null.
struct VertexStream
{
  ConstBytes In;
  MutableBytes Out;
  ScalarType Type = ScalarType::Float32;
  int Components = 3;

  bool Present() const { return this->In.data() != nullptr || !this->In.empty(); }
};

/// An influence set over typed arrays (std::vector, std::array, C arrays) of #V x components
/// joint indices and weights; the types follow the element types.
template <class JointArray, class WeightArray>
InfluenceSet MakeInfluenceSet(const JointArray& joints, const WeightArray& weights, int components)
{
  using J = std::remove_cv_t<std::remove_reference_t<decltype(*std::data(joints))>>;
  using W = std::remove_cv_t<std::remove_reference_t<decltype(*std::data(weights))>>;
  InfluenceSet set;
  set.JointType = ScalarTypeOf<J>();
  set.WeightType = ScalarTypeOf<W>();
  set.Joints = AsBytes(Span<const J>(std::data(joints), std::size(joints)));
  set.Weights = AsBytes(Span<const W>(std::data(weights), std::size(weights)));
  set.Components = components;
  return set;
}

/// A vertex stream of #V x components elements at in and out (which may be equal).
template <class T>
VertexStream MakeVertexStream(const T* in, T* out, std::size_t numberOfVertices, int components)
{
  const std::size_t n = numberOfVertices * static_cast<std::size_t>(components);
  VertexStream s;
  s.Type = ScalarTypeOf<T>();
  s.In = AsBytes(Span<const T>(in, in ? n : 0));
  s.Out = AsWritableBytes(Span<T>(out, out ? n : 0));
  s.Components = components;
  return s;
}

/// A vertex stream over typed arrays (in and out may be the same array).
template <class InArray, class OutArray>
VertexStream MakeVertexStream(const InArray& in, OutArray& out, int components)
{
  using T = std::remove_cv_t<std::remove_reference_t<decltype(*std::data(in))>>;
  using U = std::remove_reference_t<decltype(*std::data(out))>;
  static_assert(std::is_same<T, U>::value, "in and out hold the same, writable, type");
  VertexStream s;
  s.Type = ScalarTypeOf<T>();
  s.In = AsBytes(Span<const T>(std::data(in), std::size(in)));
  s.Out = AsWritableBytes(Span<U>(std::data(out), std::size(out)));
  s.Components = components;
  return s;
}

/// The implementations behind SkinningJob::Run. All have the same semantics; in double
/// precision the SIMD ones agree with Reference to a few ulps (they fuse multiply-adds, so
/// they round differently, not less accurately). AVX512 also has a single-precision blend for
/// float data, used only where the precision rule (see SkinningJob) admits it.
enum class SkinningKernel : std::uint8_t
{
  Auto,      ///< the fastest kernel that supports the job on this CPU (the default)
  Reference, ///< the generic chunked path, portable C++: any mix of types and component counts
  AVX2,      ///< AVX2 + FMA, 4 vertices per step, runtime-dispatched; fast-path jobs only
  AVX512     ///< AVX-512 (F, DQ, VL, BW), 8 vertices per step, runtime-dispatched; fast-path jobs
};

/// How SkinningJob::Run blends and transforms: in double (the default and the fallback), or,
/// for float data where the precision rule admits it, in single precision.
enum class SkinningPrecision : std::uint8_t
{
  Double,
  Single
};

/// The palette laid out for the SIMD kernels (16 doubles per joint from a 64-byte boundary,
/// then an all-zero joint; for the single-precision blend 16 floats per joint, translations
/// taken about the points' bounding-box centre), built once per pose by
/// SkinningJob::PreparePalette with the precision it chose. A job without one builds a copy in
/// every Run call: correct, but a cost proportional to #J per call.
struct PreparedPalette
{
  std::vector<double> Storage;
  const double* Data = nullptr;             ///< into Storage; null: not built
  const Affine34<double>* Source = nullptr; ///< the palette it was built from
  std::size_t NumberOfJoints = 0;
  SkinningPrecision Precision = SkinningPrecision::Double; ///< Data's layout
  float Centre[3] = { 0, 0, 0 };                           ///< single precision: the origin
};

/// A job's influences prepared once for the single-precision blend (SkinningJob::
/// PrepareInfluences: joint offsets and normalised float weights, 8 vertices a group), for
/// jobs that share their influence arrays and joint count (the blocks of a crowd of one model)
/// to read instead of preparing them again in every Run. Run uses it only for a job with the
/// same influence views, #V, #J and NormalizeWeights; the arrays' values must not change while
/// it is in use (the caller keys it by them).
struct PreparedInfluences
{
  std::vector<double> Storage;
  const void* Data = nullptr; ///< the groups, into Storage; null: not prepared
  std::vector<InfluenceSet> Sets;
  std::size_t NumberOfVertices = 0;
  std::size_t NumberOfJoints = 0;
  bool NormalizeWeights = true;
};

/// Skins positions, normals and tangents of #V vertices.
///
/// Positions are transformed by the blended matrix B = sum w_i S_i (S = palette), normals by
/// B's cofactor matrix (det(L) L^-T for the linear part L: correct also when the blend is not
/// rigid, the sign keeps mirrored joints facing out) and renormalised, tangents by L and
/// renormalised (w kept).
///
/// Precision rule. By default the blend and the transforms are computed in double precision
/// and rounded once when stored: float points stay within a few ulps of the exact result.
/// For float data the AVX512 kernel blends and transforms in single precision (one fused
/// multiply-add per influence instead of two, twice the vertices per vector in the transforms)
/// when the job guarantees that every skinned point stays within 1e-6 of the bounding-box
/// diagonal D of the input points: when AllowSinglePrecision is set, NormalizeWeights is set,
/// Points (and the normals and tangents) are Float32, and PointBounds gives the box (finite,
/// non-empty). With the box centre c (rounded to float), half extents h_j = max |box_j - c_j|,
/// and for every joint k with linear part L_k and translation about c t'_k = L_k c + t_k, let
///   a_i = max_k ( sum_j |L_k,ij| h_j + |t'_k,i| )          (i, j = x, y, z)
///   E   = (S + 8) u sqrt(a_x^2 + a_y^2 + a_z^2),   u = 2^-24, S = number of influence sets.
/// E bounds the error to first order (with 1% for the higher-order terms): the kernel rounds
/// q = p - c (1 rounding), the float palette (1) and the normalised weights (1), blends each
/// set's 4 influences as two fused pairs and adds the sets in order (S + 2 roundings, each at
/// most the magnitude of a convex combination of the joints' entries, so of a_i), and
/// transforms q by 3 fused multiply-adds (3): S + 8 roundings of magnitude at most a_i in each
/// coordinate. The single-precision blend runs when 1.01 E <= 1e-6 D; otherwise the job runs
/// in double. With 4 or 8 influences that admits palettes whose a is up to about the diagonal
/// (a mesh near the origin, as skinned characters are); a small mesh far from the origin, or
/// huge translations, keep double. Normals and tangents then go through the single-precision
/// cofactor and renormalisation (relative error a few u times the blend's condition number).
/// SelectedPrecision() tells which a job gets; weights are assumed non-negative (as
/// CheckInfluences requires).
///
/// Weights: with NormalizeWeights the blend is divided by the weight sum (as VTK's glTF reader
/// does); a vertex whose weights are all zero keeps its rest position and is counted. Zero
/// weights are skipped, so their joint index is never read. Indices are range-checked in Run
/// as well (a bad index is skipped), so stale data can never read out of bounds; call
/// CheckInfluences first to report them.
///
/// Kernels: on CPUs with AVX2 or AVX-512 (detected at run time; the build needs no -march
/// flag) Run skins the common layout, "fast-path jobs", with a SIMD kernel in one pass: every
/// influence set has 4 components, all sets share one joint type (8-, 16- or 32-bit integers)
/// and one weight type, at most 4 sets, normals and tangents (if any) of the points' type, a
/// palette of fewer than 2^24 joints. Anything else, and any job on other CPUs, runs the
/// generic Reference path. `Kernel` forces one (tests, benchmarks); the environment variable
/// ARMATURE_SKINNING_KERNEL (reference, avx2, avx512) does the same for jobs left on Auto. A
/// forced kernel that the CPU or the job does not support falls back as Auto would.
struct SkinningJob
{
  std::size_t NumberOfVertices = 0;
  Span<const Affine34<double>> Palette; ///< #J
  Span<const InfluenceSet> Influences;  ///< #S sets
  VertexStream Points;                  ///< required
  VertexStream Normals;                 ///< optional (absent: In empty and null)
  VertexStream Tangents;                ///< optional
  bool NormalizeWeights = true;
  SkinningKernel Kernel = SkinningKernel::Auto; ///< see above
  /// The input points' bounding box (xmin, xmax, ymin, ymax, zmin, zmax: vtkDataSet::GetBounds)
  /// or empty. It must contain every input point; it lets Run choose the single-precision
  /// blend under the precision rule above (empty: always double).
  Span<const double> PointBounds;
  bool AllowSinglePrecision = true; ///< false: always double
  /// Optional, from PreparePalette on this Palette after its last change (a stale one whose
  /// source or size differs from Palette's is ignored, not used).
  const PreparedPalette* Prepared = nullptr;
  /// Optional, from PrepareInfluences on a job with the same influences (see there).
  const PreparedInfluences* SharedInfluences = nullptr;

  /// "" when the job is well formed (supported types and components, every array's size
  /// covering #V vertices, a non-empty palette), else the reason (see ArmatureJob.h).
  std::string Validate() const;

  /// The kernel Run uses for this job on this CPU (never Auto).
  SkinningKernel SelectedKernel() const;

  /// The precision Run uses for this job on this CPU (the precision rule above).
  SkinningPrecision SelectedPrecision() const;

  /// The rule's error bound E for this job's palette, influences and PointBounds (whatever
  /// the kernel), and the diagonal D it is compared with (1.01 E <= 1e-6 D admits single
  /// precision); both 0 when PointBounds is empty.
  void SinglePrecisionBound(double& bound, double& diagonal) const;

  /// Lays Palette out for the selected kernel and precision into `out` (allocating only when
  /// #J grows) and points Prepared at it; does nothing for the Reference kernel. Call once per
  /// pose (and after PointBounds changes), before the parallel Run calls.
  void PreparePalette(PreparedPalette& out);

  /// Prepares the influences for the single-precision blend into `out` and points
  /// SharedInfluences at it, when the job can take that blend (the AVX-512 kernel, float data,
  /// NormalizeWeights, a box) and has at most MaxSharedInfluenceVertices vertices (the groups
  /// take 136 bytes a vertex); else empties `out` and leaves SharedInfluences null. The same
  /// results as without it, bit for bit.
  void PrepareInfluences(PreparedInfluences& out);
  static constexpr std::size_t MaxSharedInfluenceVertices = 16384;

  /// Skins vertices [begin, end) clamped to [0, #V). Thread-safe for disjoint ranges.
  /// Returns the number of vertices in the range whose weights are all zero. Requires
  /// Validate() == "" (asserted in debug builds; see ArmatureJob.h).
  std::size_t Run(std::size_t begin, std::size_t end) const;

  /// Validates, then skins all #V vertices on this thread. False (nothing written) when
  /// Validate() reports an error; else the zero-weight count goes to zeroWeightVertices.
  bool Run(std::size_t* zeroWeightVertices = nullptr) const;
};

/// Result of CheckInfluences.
struct InfluenceReport
{
  std::string Error;                     ///< "" when every influence is usable
  std::size_t ZeroWeightVertices = 0;    ///< vertices whose weights are all zero
  std::size_t NonUnitWeightVertices = 0; ///< vertices whose weights do not sum to 1 (1e-3)
};

/// Checks every influence of #V vertices: weights finite and non-negative, joint indices of
/// non-zero weights in [0, numberOfJoints). The error names the vertex, the set, the value.
InfluenceReport CheckInfluences(Span<const InfluenceSet> sets,
  std::size_t numberOfVertices,
  std::size_t numberOfJoints);

/// Whether this CPU (and build) can run `kernel`. Auto and Reference always can.
bool IsSkinningKernelAvailable(SkinningKernel kernel);

/// "auto", "reference", "avx2", "avx512".
const char* SkinningKernelName(SkinningKernel kernel);

} // namespace armature

#endif
