// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the interpolation of keyframe tracks in plain arithmetic (no libm
// calls: slerp's sin and acos are polynomials), written once for SampleTrack (T = double) and
// CrowdPoseJob's lanes (T = a GCC vector of doubles, one character per element), so that both
// compute the same bits. Results go to out-parameters: Clang rejects vector returns from
// functions compiled without the caller's instruction set. Not installed, no VTK, no GLM.
#ifndef TrackMath_h
#define TrackMath_h

#if defined(__GNUC__) || defined(__clang__)
#define ARMATURE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ARMATURE_ALWAYS_INLINE inline
#endif

namespace armature
{
namespace track
{

/// sin x for x in [0, pi/2]: x - x^3 / 6 + x^5 r(y), y = x^2, r the rest of sin's Taylor
/// polynomial to x^21 (truncation below 1.2e-18) by Estrin's scheme (a short dependency chain
/// for the lanes); within 2 ulp of sin.
template <class T>
ARMATURE_ALWAYS_INLINE void SinQuadrant(const T& x, T& out)
{
  const T y = x * x;
  const T y2 = y * y;
  const T y4 = y2 * y2;
  const T e0 = y * (-1.0 / 5040.0) + 1.0 / 120.0;
  const T e1 = y * (-1.0 / 39916800.0) + 1.0 / 362880.0;
  const T e2 = y * (-1.0 / 1307674368000.0) + 1.0 / 6227020800.0;
  const T e3 = y * (-1.0 / 121645100408832000.0) + 1.0 / 355687428096000.0;
  const T f0 = y2 * e1 + e0;
  const T f1 = y2 * e3 + e2;
  const T r = (y4 * f1 + f0) + (y4 * y4) * (1.0 / 51090942171709440000.0);
  out = x + x * (y * (-1.0 / 6.0) + y2 * r);
}

/// asin x for x in [0, 1/2]: x + x z g(z), z = x^2, g a polynomial of degree 12 fitted to
/// (asin x - x) / x^3 by Chebyshev interpolation (mpmath.chebyfit, fit error 1.5e-17) and
/// evaluated by Estrin's scheme; within 1 ulp of asin in 200000 random points.
template <class T>
ARMATURE_ALWAYS_INLINE void AsinHalf(const T& x, T& out)
{
  const T z = x * x;
  const T z2 = z * z;
  const T z4 = z2 * z2;
  const T e0 = z * 0.07499999999998433 + 0.16666666666666669;
  const T e1 = z * 0.030381944138531247 + 0.04464285714635543;
  const T e2 = z * 0.017352392720869973 + 0.02237217294214989;
  const T e3 = z * 0.011479177415184906 + 0.013971212973552933;
  const T e4 = z * 0.005457506718640358 + 0.01032281435018578;
  const T e5 = z * -0.014851887071247204 + 0.01740087944269402;
  const T f0 = z2 * e1 + e0;
  const T f1 = z2 * e3 + e2;
  const T f2 = z2 * e5 + e4;
  const T g0 = z4 * f1 + f0;
  const T g1 = z4 * 0.028757851367421566 + f2;
  const T g = (z4 * z4) * g1 + g0;
  out = x + x * (z * g);
}

/// acos d for d in [0, 1], given root = sqrt((1 - d) / 2) (correctly rounded: std::sqrt, or a
/// vector instruction): pi/2 - asin d up to 1/2, 2 asin root above (1 - d is exact there).
template <class T>
ARMATURE_ALWAYS_INLINE void AcosUnit(const T& d, const T& root, T& out)
{
  const T x = d <= 0.5 ? d : root;
  T a;
  AsinHalf(x, a);
  out = d <= 0.5 ? 1.5707963267948966 - a : 2.0 * a;
}

/// Shortest-path slerp between unit quaternions a and b is wa a + wb b with b in a's hemisphere
/// (d = a.b >= 0, b negated where it was not): below SlerpLinearAbove with theta = acos d,
///   wa = sin((1 - u) theta) / sin theta,  wb = sin(u theta) / sin theta,
/// at and above it linearly, (1 - u, u).
constexpr double SlerpLinearAbove = 1.0 - 1e-12;

/// The slerp weights at u in [0, 1] for d in [0, 1] (the caller clamps it), root as for
/// AcosUnit. Every term is computed for every d and the weights chosen at the end, so that
/// lanes need no branch.
template <class T>
ARMATURE_ALWAYS_INLINE void SlerpWeights(const T& d, const T& root, const T& u, T& wa, T& wb)
{
  T theta;
  AcosUnit(d, root, theta);
  const T thetaA = (1.0 - u) * theta;
  const T thetaB = u * theta;
  T s;
  T sa;
  T sb;
  SinQuadrant(theta, s);
  SinQuadrant(thetaA, sa);
  SinQuadrant(thetaB, sb);
  wa = d < SlerpLinearAbove ? sa / s : 1.0 - u;
  wb = d < SlerpLinearAbove ? sb / s : u;
}

/// glTF 2.0 Appendix C: the cubic Hermite spline between values v0 and v1 with tangents m0 and
/// m1 scaled by the key interval dt, at u in [0, 1], summed in this order.
template <class T>
ARMATURE_ALWAYS_INLINE void
Hermite(const T& u, const T& dt, const T& v0, const T& m0, const T& v1, const T& m1, T& out)
{
  const T u2 = u * u;
  const T u3 = u2 * u;
  const T h00 = 2 * u3 - 3 * u2 + 1;
  const T h10 = u3 - 2 * u2 + u;
  const T h01 = -2 * u3 + 3 * u2;
  const T h11 = u3 - u2;
  out = h00 * v0 + h10 * dt * m0 + h01 * v1 + h11 * dt * m1;
}

} // namespace track
} // namespace armature

#endif
