// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Dual-quaternion skinning (Kavan, Collins, Zara and O'Sullivan, "Geometric Skinning with
// Approximate Dual Quaternion Blending", ACM TOG 27(4), 2008) on raw interleaved arrays, with
// the paper's two-phase treatment of scale and shear.
//
// Same shape as SkinningJob (and the same InfluenceSet / VertexStream / ScalarType types): the
// palette is prepared once per pose by DualQuaternionPalette::Build, then
// DualQuaternionSkinningJob::Run skins disjoint vertex ranges, thread-safe.
#ifndef DualQuaternionSkinningJob_h
#define DualQuaternionSkinningJob_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"
#include "SkinningJob.h"

#include <cstdint>
#include <string>
#include <vector>

namespace armature
{

/// One joint of the DQS palette: its skinning matrix S = M_ia M_id^-1 split as
///
///   S = C * K,   C = [R | t] rigid (det R = +1), K = [P | c - P c] (affine, fixes the pivot c),
///
/// where R is the rotation nearest to S's linear part A (polar decomposition via the SVD,
/// A = U S V^T, R = U V^T with the sign of U's last column chosen so that det R = +1), P =
/// R^T A the residual stretch/shear (symmetric positive semi-definite unless S mirrors, in which
/// case P holds the reflection), c the joint's bind position. C is stored as a unit dual
/// quaternion. For a rigid joint (|P - I| <= 1e-10) K is the identity and Rigid is true.
struct DualQuaternionJoint
{
  double Real[4];           ///< rotation quaternion (x, y, z, w), unit, w >= 0 not guaranteed
  double Dual[4];           ///< dual part (x, y, z, w): 0.5 * (t, 0) * Real
  Affine34<double> Stretch; ///< K, row-major 3x4 (identity when Rigid)
  Affine34<double> Matrix;  ///< S itself (single-influence vertices use it directly)
  bool Rigid = true;
};

/// One joint in the SIMD kernel's layout: Real, Dual, then Matrix's rows; a cache line apart.
struct alignas(64) DualQuaternionSimdJoint
{
  double Data[32];
};

/// The per-pose DQS palette.
struct DualQuaternionPalette
{
  std::vector<DualQuaternionJoint> Joints; ///< #J
  bool AllRigid = true;                    ///< every joint rigid: the stretch phase is skipped
  /// #J + 1, built with Joints for the SIMD kernel (the last one all zero: rejected
  /// influences read it with weight +0, so they add exactly nothing).
  std::vector<DualQuaternionSimdJoint> Simd;
  /// The hemisphere signs, built with Joints for palettes of up to MaxHemisphereJoints joints
  /// (else empty): rows of W = ceil(#J / 64) words, bit b % 64 of word a W + b / 64 set when
  /// the real parts of joints a and b have a negative dot product, so that a vertex whose
  /// first influence is on joint a blends joint b with its weight negated. Every kernel takes
  /// its signs from here, so they all decide alike however close a dot product is to zero.
  /// A last row (joint #J, the all-zero joint) and one word of padding are clear.
  std::vector<std::uint64_t> Hemispheres;
  static constexpr std::size_t MaxHemisphereJoints = 1024; ///< at most 128 KiB
  /// Some bit of Hemispheres is set, or there is no table (false: every sign is +).
  bool Opposites = true;
  std::vector<double> RealParts; ///< scratch for Hemispheres: the real parts by component
  /// W, the words in a row of Hemispheres.
  std::size_t HemisphereWords() const { return (this->Joints.size() + 63) / 64; }
  /// Whether Hemispheres is built for the current Joints ((#J + 1) W + 1 words).
  bool HemispheresBuilt() const
  {
    return this->Hemispheres.size() == (this->Joints.size() + 1) * this->HemisphereWords() + 1;
  }

  /// Whether a vertex whose first influence is on joint `first` blends joint j in the other
  /// hemisphere: <r_first, r_j> < 0, from Hemispheres when built.
  bool Opposite(std::size_t first, std::size_t j) const;

  /// skinning: #J skinning matrices S_j (finite, affine; singular allowed: a bone scaled to
  /// zero); pivots: #J bind positions c_j (the origin of M_jd), or empty for the origin.
  /// The pivot only matters for non-rigid joints: their stretch is applied about it, so a
  /// joint scaled in place scales its vertices about the joint, not about the world origin.
  /// Returns "" or a message naming the joint and the problem. Allocates only when #J grows.
  std::string Build(Span<const Mat4> skinning, Span<const Vec3> pivots);

  /// Lays Simd and Hemispheres out from Joints: Build calls it; call it after editing Joints.
  void UpdateLayouts();
};

/// The bind positions c_j = origin of inverse(InverseBind_j), the pivots for Build.
void BindPositions(Span<const Mat4> inverseBind, std::vector<Vec3>& out);

/// Skins positions, normals and tangents of #V vertices by dual-quaternion blending.
///
/// Per vertex, with the non-zero influences (w_i, j_i) in set order:
///   - no influence (all weights zero): the rest position is kept and the vertex counted;
///   - a single joint (every non-zero weight on the same joint): v_a = S_j v_d, exactly what
///     linear blend skinning gives (the palette matrix itself, whatever the weights' sum);
///   - otherwise (Kavan's two-phase skinning):
///       K_b = sum w_i K_i / sum w_i                      (phase 1: stretch, linear blend)
///       q_b = sum w_i s_i q_i, s_i = sign(<r_0, r_i>)    (phase 2: rigid, dual quaternions)
///     where r_i is the real part of q_i and r_0 that of the first influence, so every
///     quaternion is taken in the hemisphere of the first (antipodality: q and -q are the same
///     rotation, the blend takes the short way). q_b / |real(q_b)| is a unit dual quaternion
///     [R_b | t_b], and v_a = R_b (K_b v_d) + t_b. <r_0, q_b> >= w_0 > 0, so the normalisation
///     never divides by zero. For rigid palettes K_b is the identity and phase 1 is skipped.
///   - normals: by the cofactor of the linear part L = R_b L(K_b), i.e. rotated by R_b (exactly,
///     when the joints are rigid) after K_b's inverse-transpose, then renormalised; tangents by L,
///     renormalised, w kept.
///
/// Weights always act relative to their sum (the dual quaternion is normalised by
/// construction and K_b is divided by the weight sum): there is no un-normalised DQS.
/// Influences with zero weight are skipped and bad joint indices are skipped, as in
/// SkinningJob (call CheckInfluences first to report them).
///
/// Kernels: palettes whose joints are all rigid, in SkinningJob's fast-path layout (4-component
/// sets of 8/16/32-bit indices, one weight type, normals and tangents of the points' type),
/// run an AVX-512 (8 vertices per step) or AVX2 + FMA (4) kernel on CPUs that have them,
/// detected at run time, for palettes of up to MaxHemisphereJoints joints; anything else runs
/// the reference path. Every path takes the hemisphere signs s_i from the palette's table
/// (larger palettes: the reference path computes the same dot products), so they all make
/// the same choices; their results agree to a few ulps (fused multiply-adds).
/// `Kernel` or ARMATURE_SKINNING_KERNEL forces one as for SkinningJob.
///
/// Accuracy: computed in double precision and rounded once when stored. For rigid skeletons
/// the result is the exact DQS; for joints with scale or shear it is the two-phase
/// approximation above (exact for single-joint vertices and for blends of joints with equal
/// stretch about the same pivot), never a silent rigid truncation.
struct DualQuaternionSkinningJob
{
  std::size_t NumberOfVertices = 0;
  const DualQuaternionPalette* Palette = nullptr; ///< built for the current pose
  Span<const InfluenceSet> Influences;            ///< #S sets
  VertexStream Points;                            ///< required
  VertexStream Normals;                           ///< optional (absent: In empty and null)
  VertexStream Tangents;                          ///< optional
  SkinningKernel Kernel = SkinningKernel::Auto;   ///< see above

  /// "" when the job is well formed (supported types and components, every array's size
  /// covering #V vertices, a built palette), else the reason (see ArmatureJob.h).
  std::string Validate() const;

  /// The kernel Run uses for this job on this CPU (never Auto).
  SkinningKernel SelectedKernel() const;

  /// Skins vertices [begin, end) clamped to [0, #V). Thread-safe for disjoint ranges.
  /// Returns the number of vertices in the range whose weights are all zero. Requires
  /// Validate() == "" (asserted in debug builds; see ArmatureJob.h).
  std::size_t Run(std::size_t begin, std::size_t end) const;

  /// Validates, then skins all #V vertices on this thread. False (nothing written) when
  /// Validate() reports an error; else the zero-weight count goes to zeroWeightVertices.
  bool Run(std::size_t* zeroWeightVertices = nullptr) const;
};

} // namespace armature

#endif
