// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the slerp of rotation tracks in plain arithmetic (no libm calls), so
// that SampleTrack (T = double) and CrowdPoseJob's lanes (T = a GCC vector of doubles, one
// character per element) compute the same bits. Not installed, no VTK, no GLM.
#ifndef SlerpMath_h
#define SlerpMath_h

#if defined(__GNUC__) || defined(__clang__)
#define ARMATURE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ARMATURE_ALWAYS_INLINE inline
#endif

namespace armature
{
namespace slerp
{

/// sin x for x in [0, pi/2]: its Taylor polynomial to x^21 (truncation below 1.2e-18; within
/// 2 ulp of sin).
template <class T>
ARMATURE_ALWAYS_INLINE T SinQuadrant(const T& x)
{
  const T x2 = x * x;
  T p = x2 * (1.0 / 51090942171709440000.0); // 1 / 21!
  p = (p - 1.0 / 121645100408832000.0) * x2;
  p = (p + 1.0 / 355687428096000.0) * x2;
  p = (p - 1.0 / 1307674368000.0) * x2;
  p = (p + 1.0 / 6227020800.0) * x2;
  p = (p - 1.0 / 39916800.0) * x2;
  p = (p + 1.0 / 362880.0) * x2;
  p = (p - 1.0 / 5040.0) * x2;
  p = (p + 1.0 / 120.0) * x2;
  p = (p - 1.0 / 6.0) * x2;
  return x + x * p;
}

/// asin x for x in [0, 1/2]: x + x^3 g(x^2), g a polynomial of degree 12 fitted to
/// (asin x - x) / x^3 by Chebyshev interpolation (mpmath.chebyfit, fit error 1.5e-17);
/// within 1 ulp of asin in 200000 random points.
template <class T>
ARMATURE_ALWAYS_INLINE T AsinHalf(const T& x)
{
  const T x2 = x * x;
  T p = x2 * 0.028757851367421566;
  p = (p - 0.014851887071247204) * x2;
  p = (p + 0.01740087944269402) * x2;
  p = (p + 0.005457506718640358) * x2;
  p = (p + 0.01032281435018578) * x2;
  p = (p + 0.011479177415184906) * x2;
  p = (p + 0.013971212973552933) * x2;
  p = (p + 0.017352392720869973) * x2;
  p = (p + 0.02237217294214989) * x2;
  p = (p + 0.030381944138531247) * x2;
  p = (p + 0.04464285714635543) * x2;
  p = (p + 0.07499999999998433) * x2;
  p = p + 0.16666666666666669;
  return x + x * (x2 * p);
}

/// acos d for d in [0, 1], given root = sqrt((1 - d) / 2) (correctly rounded: std::sqrt, or a
/// vector instruction): pi/2 - asin d up to 1/2, 2 asin root above (1 - d is exact there).
template <class T>
ARMATURE_ALWAYS_INLINE T AcosUnit(const T& d, const T& root)
{
  const T a = AsinHalf(d <= 0.5 ? d : root);
  return d <= 0.5 ? 1.5707963267948966 - a : 2.0 * a;
}

/// Shortest-path slerp between unit quaternions a and b is wa a + wb b with b in a's hemisphere
/// (d = a.b >= 0, b negated where it was not): below LinearAbove with theta = acos d,
///   wa = sin((1 - u) theta) / sin theta,  wb = sin(u theta) / sin theta,
/// at and above it linearly, (1 - u, u).
constexpr double LinearAbove = 1.0 - 1e-12;

/// The slerp weights at u in [0, 1] for d in [0, 1] (the caller clamps it), root as for
/// AcosUnit. Every term is computed for every d and the weights chosen at the end, so that
/// lanes need no branch.
template <class T>
ARMATURE_ALWAYS_INLINE void Weights(const T& d, const T& root, const T& u, T& wa, T& wb)
{
  const T theta = AcosUnit(d, root);
  const T s = SinQuadrant(theta);
  const T sa = SinQuadrant((1.0 - u) * theta);
  const T sb = SinQuadrant(u * theta);
  wa = d < LinearAbove ? sa / s : 1.0 - u;
  wb = d < LinearAbove ? sb / s : u;
}

} // namespace slerp
} // namespace armature

#endif
