// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Matrix and transform conventions of the Armature core.
//
// The VTK data contract stores 4x4 matrices as 16 doubles in row-major order (vtkMatrix4x4's
// order) acting on column vectors. GLM stores column-major; FromRowMajor/ToRowMajor convert.
// Quaternions in the data contract are (x, y, z, w), as in glTF.
#ifndef ArmatureMath_h
#define ArmatureMath_h

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>

namespace armature
{

using Mat4 = glm::dmat4;
using Vec3 = glm::dvec3;
using Quat = glm::dquat;

/// m: 16 doubles, row-major (m[4*row + col]).
Mat4 FromRowMajor(const double* m);
/// out: 16 doubles, row-major.
void ToRowMajor(const Mat4& a, double* out);

/// q: (x, y, z, w).
Quat QuatFromXYZW(const double* q);
void QuatToXYZW(const Quat& q, double* out);

/// T * R * S, the glTF node transform.
Mat4 ComposeTRS(const Vec3& t, const Quat& r, const Vec3& s);

/// Splits an affine matrix without shear into T * R * S (positive scale unless the
/// matrix mirrors, in which case the x scale is negative). Returns false when the
/// matrix is not affine, has shear (relative tolerance 1e-6) or is singular.
bool DecomposeTRS(const Mat4& m, Vec3& t, Quat& r, Vec3& s);

/// Every entry finite.
bool IsFinite(const Mat4& m);
/// How far a transform's bottom row may be from (0, 0, 0, 1), entry by entry, to be affine.
constexpr double AffineTolerance = 1e-9;
/// Bottom row (0, 0, 0, 1) exactly up to tol.
bool IsAffine(const Mat4& m, double tol = AffineTolerance);
/// The upper 3x3 block is invertible, judged relative to its column lengths.
bool IsInvertibleAffine(const Mat4& m);

/// Checks a transform of the data contract: finite, affine, invertible. Returns "" or the
/// reason ("has a NaN or infinite entry", "is not affine (bottom row ...)", "is singular").
std::string CheckTransform(const Mat4& m);

/// Inverse of an affine matrix (exact structure: bottom row stays (0,0,0,1)).
Mat4 AffineInverse(const Mat4& m);

/// Row-major 3x4 affine matrix, the skinning palette's compact form (12 values to blend
/// instead of 16).
template <class Real>
struct Affine34
{
  Real m[12];
};

template <class Real>
Affine34<Real> ToAffine34(const Mat4& a)
{
  Affine34<Real> r;
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      r.m[4 * row + col] = static_cast<Real>(a[col][row]);
    }
  }
  return r;
}

} // namespace armature

#endif
