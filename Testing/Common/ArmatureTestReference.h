// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Independent reference math for the tests: plain row-major double[16] matrices, written
// without GLM or any Armature code, so the library is checked against a separate path.
#ifndef ArmatureTestReference_h
#define ArmatureTestReference_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace armature_test
{

using M16 = std::array<double, 16>; // row-major, column vectors

inline M16 Identity()
{
  return M16{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
}

inline M16 Multiply(const M16& a, const M16& b)
{
  M16 r{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0;
      for (int k = 0; k < 4; ++k)
      {
        s += a[4 * i + k] * b[4 * k + j];
      }
      r[4 * i + j] = s;
    }
  }
  return r;
}

/// Gauss-Jordan with partial pivoting.
inline M16 Inverse(const M16& m)
{
  double a[4][8];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      a[i][j] = m[4 * i + j];
      a[i][j + 4] = i == j ? 1.0 : 0.0;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
    {
      if (std::abs(a[r][c]) > std::abs(a[p][c]))
      {
        p = r;
      }
    }
    for (int j = 0; j < 8; ++j)
    {
      std::swap(a[c][j], a[p][j]);
    }
    const double d = a[c][c];
    for (int j = 0; j < 8; ++j)
    {
      a[c][j] /= d;
    }
    for (int r = 0; r < 4; ++r)
    {
      if (r != c)
      {
        const double f = a[r][c];
        for (int j = 0; j < 8; ++j)
        {
          a[r][j] -= f * a[c][j];
        }
      }
    }
  }
  M16 r{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      r[4 * i + j] = a[i][j + 4];
    }
  }
  return r;
}

inline std::array<double, 3> Apply(const M16& m, const double p[3])
{
  return { m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
    m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
    m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11] };
}

/// Rotation by angle (radians) about a unit axis (Rodrigues), as a row-major matrix.
inline M16 Rotation(double angle, double x, double y, double z)
{
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return M16{ t * x * x + c,
    t * x * y - s * z,
    t * x * z + s * y,
    0,
    t * x * y + s * z,
    t * y * y + c,
    t * y * z - s * x,
    0,
    t * x * z - s * y,
    t * y * z + s * x,
    t * z * z + c,
    0,
    0,
    0,
    0,
    1 };
}

inline M16 Translation(double x, double y, double z)
{
  return M16{ 1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1 };
}

inline M16 Scale(double x, double y, double z)
{
  return M16{ x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1 };
}

/// Random translation * rotation * scale (scale in [0.7, 1.4], positive).
inline M16 RandomTRS(std::mt19937& rng, double translation = 2.0)
{
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> s(0.7, 1.4);
  double ax = u(rng), ay = u(rng), az = u(rng);
  const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-12;
  const M16 r = Rotation(3.0 * u(rng), ax / len, ay / len, az / len);
  return Multiply(
    Multiply(Translation(translation * u(rng), translation * u(rng), translation * u(rng)), r),
    Scale(s(rng), s(rng), s(rng)));
}

/// A random forest: `roots` trees, joints in shuffled order (parents need not come first).
struct Forest
{
  std::vector<int> Parents;
  std::vector<M16> RestLocal;
  std::vector<M16> PoseLocal;
  std::vector<std::string> Names;
};

inline Forest RandomForest(std::mt19937& rng, int joints, int roots)
{
  // Build in topological order, then shuffle the indices.
  std::vector<int> topoParent(joints, -1);
  for (int j = roots; j < joints; ++j)
  {
    topoParent[j] = std::uniform_int_distribution<int>(0, j - 1)(rng);
  }
  std::vector<int> perm(joints);
  for (int j = 0; j < joints; ++j)
  {
    perm[j] = j;
  }
  std::shuffle(perm.begin(), perm.end(), rng);
  Forest f;
  f.Parents.resize(joints);
  f.RestLocal.resize(joints);
  f.PoseLocal.resize(joints);
  f.Names.resize(joints);
  for (int t = 0; t < joints; ++t)
  {
    const int j = perm[t];
    f.Parents[j] = topoParent[t] < 0 ? -1 : perm[topoParent[t]];
    f.RestLocal[j] = RandomTRS(rng);
    f.PoseLocal[j] = RandomTRS(rng);
    f.Names[j] = "joint_" + std::to_string(t);
  }
  return f;
}

/// World transforms by recursion to the root (no ordering needed; O(depth) each).
inline std::vector<M16> World(const std::vector<int>& parents, const std::vector<M16>& local)
{
  std::vector<M16> world(parents.size());
  for (std::size_t j = 0; j < parents.size(); ++j)
  {
    M16 m = local[j];
    for (int p = parents[j]; p >= 0; p = parents[p])
    {
      m = Multiply(local[p], m);
    }
    world[j] = m;
  }
  return world;
}

/// Skinning matrices S_j = World(pose)_j * World(rest)_j^-1.
inline std::vector<M16> SkinningMatrices(const Forest& f)
{
  const std::vector<M16> pose = World(f.Parents, f.PoseLocal);
  const std::vector<M16> rest = World(f.Parents, f.RestLocal);
  std::vector<M16> s(pose.size());
  for (std::size_t j = 0; j < s.size(); ++j)
  {
    s[j] = Multiply(pose[j], Inverse(rest[j]));
  }
  return s;
}

/// v_a = sum_i w_i S_i v_d / sum_i w_i.
inline std::array<double, 3> SkinPoint(const std::vector<M16>& skinning,
  const double p[3],
  const int* joints,
  const double* weights,
  int count)
{
  std::array<double, 3> r{ 0, 0, 0 };
  double sum = 0;
  for (int k = 0; k < count; ++k)
  {
    if (weights[k] == 0)
    {
      continue;
    }
    const std::array<double, 3> q = Apply(skinning[joints[k]], p);
    for (int c = 0; c < 3; ++c)
    {
      r[c] += weights[k] * q[c];
    }
    sum += weights[k];
  }
  if (sum == 0)
  {
    return { p[0], p[1], p[2] };
  }
  for (double& x : r)
  {
    x /= sum;
  }
  return r;
}

} // namespace armature_test

#endif
