// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureMath.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <sstream>

namespace armature
{

Mat4 FromRowMajor(const double* m)
{
  Mat4 a;
  for (int row = 0; row < 4; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      a[col][row] = m[4 * row + col];
    }
  }
  return a;
}

void ToRowMajor(const Mat4& a, double* out)
{
  for (int row = 0; row < 4; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      out[4 * row + col] = a[col][row];
    }
  }
}

Quat QuatFromXYZW(const double* q)
{
  Quat r;
  r.x = q[0];
  r.y = q[1];
  r.z = q[2];
  r.w = q[3];
  return r;
}

void QuatToXYZW(const Quat& q, double* out)
{
  out[0] = q.x;
  out[1] = q.y;
  out[2] = q.z;
  out[3] = q.w;
}

Mat4 ComposeTRS(const Vec3& t, const Quat& r, const Vec3& s)
{
  const glm::dmat3 rot = glm::mat3_cast(r);
  Mat4 m(1.0);
  for (int col = 0; col < 3; ++col)
  {
    m[col] = glm::dvec4(rot[col] * s[col], 0.0);
  }
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

bool DecomposeTRS(const Mat4& m, Vec3& t, Quat& r, Vec3& s)
{
  if (!IsAffine(m) || !IsFinite(m))
  {
    return false;
  }
  glm::dmat3 a(m);
  t = Vec3(m[3]);
  for (int col = 0; col < 3; ++col)
  {
    s[col] = glm::length(a[col]);
    if (!(s[col] > 0.0))
    {
      return false;
    }
  }
  if (glm::determinant(a) < 0.0)
  {
    s.x = -s.x;
  }
  glm::dmat3 rot(a[0] / s.x, a[1] / s.y, a[2] / s.z);
  // Shear shows up as non-orthogonal columns.
  const double tol = 1e-6;
  if (std::abs(glm::dot(rot[0], rot[1])) > tol || std::abs(glm::dot(rot[0], rot[2])) > tol ||
    std::abs(glm::dot(rot[1], rot[2])) > tol)
  {
    return false;
  }
  r = glm::normalize(glm::quat_cast(rot));
  return true;
}

bool IsFinite(const Mat4& m)
{
  for (int col = 0; col < 4; ++col)
  {
    for (int row = 0; row < 4; ++row)
    {
      if (!std::isfinite(m[col][row]))
      {
        return false;
      }
    }
  }
  return true;
}

bool IsAffine(const Mat4& m, double tol)
{
  return std::abs(m[0][3]) <= tol && std::abs(m[1][3]) <= tol && std::abs(m[2][3]) <= tol &&
    std::abs(m[3][3] - 1.0) <= tol;
}

bool IsInvertibleAffine(const Mat4& m)
{
  const glm::dmat3 a(m);
  const double scale = glm::length(a[0]) * glm::length(a[1]) * glm::length(a[2]);
  return scale > 0.0 && std::abs(glm::determinant(a)) > 1e-12 * scale;
}

std::string CheckTransform(const Mat4& m)
{
  if (!IsFinite(m))
  {
    return "has a NaN or infinite entry";
  }
  if (!IsAffine(m))
  {
    std::ostringstream os;
    os << "is not affine (bottom row " << m[0][3] << " " << m[1][3] << " " << m[2][3] << " "
       << m[3][3] << ", expected 0 0 0 1)";
    return os.str();
  }
  if (!IsInvertibleAffine(m))
  {
    return "is singular";
  }
  return std::string();
}

Mat4 AffineInverse(const Mat4& m)
{
  const glm::dmat3 inv = glm::inverse(glm::dmat3(m));
  Mat4 r(inv);
  r[3] = glm::dvec4(-(inv * Vec3(m[3])), 1.0);
  return r;
}

} // namespace armature
