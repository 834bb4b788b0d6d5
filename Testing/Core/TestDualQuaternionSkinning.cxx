// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Dual-quaternion skinning: the candy-wrapper cylinder (DQS keeps the cross-section, LBS
// collapses it), equality with LBS on single-joint vertices, rigid blends against an
// independent quaternion implementation, the two-phase scale/shear fallback, antipodality,
// the palette decomposition (mirrors, singular joints) and the job's bookkeeping.
#include "DualQuaternionSkinningJob.h"
#include "Skeleton.h"
#include "SkinningJob.h"

#include "../Common/ArmatureTestReference.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

using namespace armature;
using armature_test::M16;

namespace
{

// --- Independent reference: quaternions as (w, x, y, z) arrays, no GLM -----------------------

using Q4 = std::array<double, 4>; // w, x, y, z

Q4 QMul(const Q4& a, const Q4& b)
{
  return { a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0] };
}

// Shepperd's method on a row-major rotation.
Q4 QFromRotation(const M16& m)
{
  const double tr = m[0] + m[5] + m[10];
  Q4 q;
  if (tr > 0)
  {
    const double s = 2 * std::sqrt(tr + 1);
    q = { s / 4, (m[9] - m[6]) / s, (m[2] - m[8]) / s, (m[4] - m[1]) / s };
  }
  else if (m[0] > m[5] && m[0] > m[10])
  {
    const double s = 2 * std::sqrt(1 + m[0] - m[5] - m[10]);
    q = { (m[9] - m[6]) / s, s / 4, (m[1] + m[4]) / s, (m[2] + m[8]) / s };
  }
  else if (m[5] > m[10])
  {
    const double s = 2 * std::sqrt(1 + m[5] - m[0] - m[10]);
    q = { (m[2] - m[8]) / s, (m[1] + m[4]) / s, s / 4, (m[6] + m[9]) / s };
  }
  else
  {
    const double s = 2 * std::sqrt(1 + m[10] - m[0] - m[5]);
    q = { (m[4] - m[1]) / s, (m[2] + m[8]) / s, (m[6] + m[9]) / s, s / 4 };
  }
  return q;
}

// Reference DQS of point p by rigid transforms `rigid` (row-major [R | t]) with weights w.
std::array<double, 3> ReferenceDQS(const std::vector<M16>& rigid,
  const std::vector<double>& w,
  const std::array<double, 3>& p)
{
  Q4 real{ 0, 0, 0, 0 }, dual{ 0, 0, 0, 0 };
  Q4 first{};
  bool haveFirst = false;
  for (std::size_t i = 0; i < rigid.size(); ++i)
  {
    if (w[i] == 0)
    {
      continue;
    }
    const Q4 r = QFromRotation(rigid[i]);
    const Q4 t{ 0, rigid[i][3], rigid[i][7], rigid[i][11] };
    Q4 d = QMul(t, r);
    for (double& x : d)
    {
      x *= 0.5;
    }
    if (!haveFirst)
    {
      first = r;
      haveFirst = true;
    }
    const double dot = first[0] * r[0] + first[1] * r[1] + first[2] * r[2] + first[3] * r[3];
    const double s = dot < 0 ? -w[i] : w[i];
    for (int k = 0; k < 4; ++k)
    {
      real[k] += s * r[k];
      dual[k] += s * d[k];
    }
  }
  const double n =
    std::sqrt(real[0] * real[0] + real[1] * real[1] + real[2] * real[2] + real[3] * real[3]);
  for (int k = 0; k < 4; ++k)
  {
    real[k] /= n;
    dual[k] /= n;
  }
  // p' = r p r* + 2 (dual r*).vec, the dual-part translation for a (possibly non-orthogonal)
  // normalised blend.
  const Q4 conj{ real[0], -real[1], -real[2], -real[3] };
  const Q4 rotated = QMul(QMul(real, Q4{ 0, p[0], p[1], p[2] }), conj);
  const Q4 t = QMul(dual, conj);
  return { rotated[1] + 2 * t[1], rotated[2] + 2 * t[2], rotated[3] + 2 * t[3] };
}

// Vector area of a closed polygon (|0.5 sum p_i x p_i+1|).
double PolygonArea(const std::vector<std::array<double, 3>>& ring)
{
  double a[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < ring.size(); ++i)
  {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    a[0] += p[1] * q[2] - p[2] * q[1];
    a[1] += p[2] * q[0] - p[0] * q[2];
    a[2] += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

Skeleton TwoJointArm(double twistDegrees)
{
  Skeleton s;
  s.Names = { "root", "twist" };
  s.Parents = { -1, 0 };
  s.RestLocal = { Mat4(1.0), FromRowMajor(armature_test::Translation(4, 0, 0).data()) };
  const M16 pose = armature_test::Multiply(armature_test::Translation(4, 0, 0),
    armature_test::Rotation(twistDegrees * M_PI / 180.0, 1, 0, 0));
  s.PoseLocal = { Mat4(1.0), FromRowMajor(pose.data()) };
  EXPECT_EQ(s.Finalize(), "");
  return s;
}

// A cylinder of radius 1 along x in [0, 8]: rings every 0.25 (x = 4 is ring 16), `sides` points
// each, weights blending from joint 0 to joint 1 linearly over x in [2, 6].
struct Cylinder
{
  int Rings = 33;
  int Sides = 48;
  std::vector<double> Points, Normals;
  std::vector<std::uint16_t> Joints;
  std::vector<float> Weights;
  Cylinder()
  {
    for (int r = 0; r < this->Rings; ++r)
    {
      const double x = 0.25 * r;
      const double w1 = std::min(1.0, std::max(0.0, (x - 2) / 4));
      for (int s = 0; s < this->Sides; ++s)
      {
        const double a = 2 * M_PI * s / this->Sides;
        this->Points.insert(this->Points.end(), { x, std::cos(a), std::sin(a) });
        this->Normals.insert(this->Normals.end(), { 0, std::cos(a), std::sin(a) });
        this->Joints.insert(this->Joints.end(), { 0, 1, 0, 0 });
        this->Weights.insert(
          this->Weights.end(), { static_cast<float>(1 - w1), static_cast<float>(w1), 0, 0 });
      }
    }
  }
  std::size_t Size() const { return static_cast<std::size_t>(this->Rings * this->Sides); }
  std::vector<std::array<double, 3>> Ring(const std::vector<double>& p, int r) const
  {
    std::vector<std::array<double, 3>> ring;
    for (int s = 0; s < this->Sides; ++s)
    {
      const std::size_t v = static_cast<std::size_t>(r * this->Sides + s);
      ring.push_back({ p[3 * v], p[3 * v + 1], p[3 * v + 2] });
    }
    return ring;
  }
};

struct SkinResult
{
  std::vector<double> Points, Normals;
};

SkinResult SkinCylinder(const Cylinder& c, const Skeleton& s, bool dualQuaternion)
{
  SkinResult out;
  out.Points.resize(c.Points.size());
  out.Normals.resize(c.Normals.size());
  InfluenceSet set = MakeInfluenceSet(c.Joints, c.Weights, 4);
  VertexStream points = MakeVertexStream(c.Points, out.Points, 3);
  VertexStream normals = MakeVertexStream(c.Normals, out.Normals, 3);
  if (dualQuaternion)
  {
    std::vector<Vec3> pivots;
    BindPositions(s.InverseBind, pivots);
    DualQuaternionPalette palette;
    EXPECT_EQ(palette.Build(s.Skinning, pivots), "");
    EXPECT_TRUE(palette.AllRigid);
    DualQuaternionSkinningJob job;
    job.NumberOfVertices = c.Size();
    job.Palette = &palette;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = points;
    job.Normals = normals;
    EXPECT_EQ(job.Validate(), "");
    EXPECT_EQ(job.Run(0, 37) + job.Run(37, c.Size()), 0u); // a split inside a chunk
  }
  else
  {
    SkinningJob job;
    job.NumberOfVertices = c.Size();
    job.Palette = s.Palette;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = points;
    job.Normals = normals;
    EXPECT_EQ(job.Validate(), "");
    EXPECT_EQ(job.Run(0, c.Size()), 0u);
  }
  return out;
}

Mat4 RandomRigid(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  double ax = u(rng), ay = u(rng), az = u(rng);
  const double len = std::sqrt(ax * ax + ay * ay + az * az);
  const M16 m =
    armature_test::Multiply(armature_test::Translation(3 * u(rng), 3 * u(rng), 3 * u(rng)),
      armature_test::Rotation(3.1 * u(rng), ax / len, ay / len, az / len));
  return FromRowMajor(m.data());
}

M16 ToM16(const Mat4& m)
{
  M16 r;
  ToRowMajor(m, r.data());
  return r;
}

// Rebuilds S from the palette entry: C = [R(q) | t(q, d)], K = Stretch; returns C K.
M16 Recompose(const DualQuaternionJoint& j)
{
  const Q4 r{ j.Real[3], j.Real[0], j.Real[1], j.Real[2] };
  const Q4 d{ j.Dual[3], j.Dual[0], j.Dual[1], j.Dual[2] };
  const Q4 conj{ r[0], -r[1], -r[2], -r[3] };
  const Q4 t = QMul(d, conj);
  M16 c = armature_test::Identity();
  for (int col = 0; col < 3; ++col)
  {
    const Q4 e{ 0, col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0, col == 2 ? 1.0 : 0.0 };
    const Q4 re = QMul(QMul(r, e), conj);
    for (int row = 0; row < 3; ++row)
    {
      c[4 * row + col] = re[1 + row];
    }
  }
  for (int row = 0; row < 3; ++row)
  {
    c[4 * row + 3] = 2 * t[1 + row];
  }
  M16 k = armature_test::Identity();
  for (int i = 0; i < 12; ++i)
  {
    k[i] = j.Stretch.m[i];
  }
  return armature_test::Multiply(c, k);
}

double MaxDiff(const M16& a, const M16& b)
{
  double d = 0;
  for (int i = 0; i < 16; ++i)
  {
    d = std::max(d, std::abs(a[i] - b[i]));
  }
  return d;
}

} // namespace

TEST(DualQuaternionSkinning, TwistedCylinderKeepsItsCrossSection)
{
  const Cylinder c;
  const Skeleton s = TwoJointArm(180.0);
  const SkinResult dqs = SkinCylinder(c, s, true);
  const SkinResult lbs = SkinCylinder(c, s, false);
  const int mid = 16; // x = 4: weights 0.5 / 0.5
  const double rest = PolygonArea(c.Ring(c.Points, mid));
  // The rest ring is the regular 48-gon of radius 1.
  EXPECT_NEAR(rest, 0.5 * c.Sides * std::sin(2 * M_PI / c.Sides), 1e-12);
  const double areaDQS = PolygonArea(c.Ring(dqs.Points, mid));
  const double areaLBS = PolygonArea(c.Ring(lbs.Points, mid));
  EXPECT_LT(std::abs(areaDQS - rest) / rest, 0.05) << "DQS area " << areaDQS << " rest " << rest;
  EXPECT_LT(areaLBS, 0.5 * rest) << "LBS area " << areaLBS << " rest " << rest;
  // Every ring keeps its area with DQS (each ring moves rigidly); LBS loses area wherever
  // the weights blend.
  for (int r = 0; r < c.Rings; ++r)
  {
    const double a = PolygonArea(c.Ring(dqs.Points, r));
    EXPECT_LT(std::abs(a - rest) / rest, 0.05) << "ring " << r;
  }
  // At the mid ring DQS turns by 90 degrees (either way: 180 is ambiguous): the normals stay
  // unit, radial and perpendicular to their rest direction.
  for (int k = 0; k < c.Sides; ++k)
  {
    const std::size_t v = static_cast<std::size_t>(mid * c.Sides + k);
    const double* n = &dqs.Normals[3 * v];
    const double* n0 = &c.Normals[3 * v];
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-12);
    EXPECT_NEAR(n[0], 0.0, 1e-12);
    EXPECT_NEAR(n[1] * n0[1] + n[2] * n0[2], 0.0, 1e-12);
  }
}

TEST(DualQuaternionSkinning, PartialTwistRotatesRingsAndNormalsByTheBlendedAngle)
{
  // Twist 170 degrees: the blend of identity and R(170) with weights (1 - a, a) is the rotation
  // by 2 atan2(a sin 85, (1 - a) + a cos 85) (closed form of the normalised quaternion blend).
  const Cylinder c;
  const Skeleton s = TwoJointArm(170.0);
  const SkinResult dqs = SkinCylinder(c, s, true);
  const double h = 85.0 * M_PI / 180.0;
  for (int r = 0; r < c.Rings; ++r)
  {
    const double x = 0.25 * r;
    const double a =
      static_cast<double>(static_cast<float>(std::min(1.0, std::max(0.0, (x - 2) / 4))));
    const double b =
      static_cast<double>(static_cast<float>(1 - std::min(1.0, std::max(0.0, (x - 2) / 4))));
    const double angle = 2 * std::atan2(a * std::sin(h), b + a * std::cos(h));
    for (int k = 0; k < c.Sides; ++k)
    {
      const std::size_t v = static_cast<std::size_t>(r * c.Sides + k);
      const double y = c.Points[3 * v + 1], z = c.Points[3 * v + 2];
      EXPECT_NEAR(dqs.Points[3 * v], x, 1e-12);
      EXPECT_NEAR(dqs.Points[3 * v + 1], std::cos(angle) * y - std::sin(angle) * z, 1e-6);
      EXPECT_NEAR(dqs.Points[3 * v + 2], std::sin(angle) * y + std::cos(angle) * z, 1e-6);
      EXPECT_NEAR(dqs.Normals[3 * v + 1], std::cos(angle) * y - std::sin(angle) * z, 1e-6);
      EXPECT_NEAR(dqs.Normals[3 * v + 2], std::sin(angle) * y + std::cos(angle) * z, 1e-6);
    }
  }
}

TEST(DualQuaternionSkinning, EqualsLinearBlendOnSingleJointVertices)
{
  // Random forests with scale (RandomTRS): per vertex a single joint, by one weight of 1, one
  // weight below 1, or the same joint in two slots.
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    std::mt19937 rng(seed);
    const armature_test::Forest f = armature_test::RandomForest(rng, 30, 2);
    Skeleton s;
    s.Names = f.Names;
    s.Parents = f.Parents;
    for (std::size_t j = 0; j < f.Parents.size(); ++j)
    {
      s.RestLocal.push_back(FromRowMajor(f.RestLocal[j].data()));
      s.PoseLocal.push_back(FromRowMajor(f.PoseLocal[j].data()));
    }
    ASSERT_EQ(s.Finalize(), "");
    const std::size_t nv = 500;
    std::vector<double> points(3 * nv), normals(3 * nv), lbsP(3 * nv), lbsN(3 * nv), dqsP(3 * nv),
      dqsN(3 * nv);
    std::vector<std::int32_t> joints(4 * nv, 0);
    std::vector<double> weights(4 * nv, 0.0);
    std::uniform_real_distribution<double> u(-3, 3);
    std::uniform_int_distribution<int> pick(0, 29);
    for (std::size_t v = 0; v < nv; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        points[3 * v + k] = u(rng);
        normals[3 * v + k] = u(rng);
      }
      const int j = pick(rng);
      joints[4 * v] = j;
      weights[4 * v] = 1.0;
      if (v % 3 == 1)
      {
        weights[4 * v] = 0.25; // normalised: still one joint
      }
      else if (v % 3 == 2)
      {
        joints[4 * v + 2] = j;
        weights[4 * v] = 0.4;
        weights[4 * v + 2] = 0.6;
        joints[4 * v + 3] = 999; // zero weight: never read
      }
    }
    InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
    SkinningJob lbs;
    lbs.NumberOfVertices = nv;
    lbs.Palette = s.Palette;
    lbs.Influences = Span<const InfluenceSet>(&set, 1);
    lbs.Points = MakeVertexStream(points, lbsP, 3);
    lbs.Normals = MakeVertexStream(normals, lbsN, 3);
    ASSERT_EQ(lbs.Validate(), "");
    lbs.Run(0, nv);

    std::vector<Vec3> pivots;
    BindPositions(s.InverseBind, pivots);
    DualQuaternionPalette palette;
    ASSERT_EQ(palette.Build(s.Skinning, pivots), "");
    EXPECT_FALSE(palette.AllRigid); // the forest has scale
    DualQuaternionSkinningJob dqs;
    dqs.NumberOfVertices = nv;
    dqs.Palette = &palette;
    dqs.Influences = Span<const InfluenceSet>(&set, 1);
    dqs.Points = MakeVertexStream(points, dqsP, 3);
    dqs.Normals = MakeVertexStream(normals, dqsN, 3);
    ASSERT_EQ(dqs.Validate(), "");
    EXPECT_EQ(dqs.Run(0, nv), 0u);
    for (std::size_t i = 0; i < 3 * nv; ++i)
    {
      // Same matrix: equal up to the LBS kernel's own rounding of w S / w.
      EXPECT_NEAR(dqsP[i], lbsP[i], 1e-12 * std::max(1.0, std::abs(lbsP[i]))) << i;
      EXPECT_NEAR(dqsN[i], lbsN[i], 1e-12) << i;
    }
  }
}

TEST(DualQuaternionSkinning, RigidBlendsMatchAnIndependentImplementation)
{
  std::mt19937 rng(7);
  const int nj = 12;
  std::vector<Mat4> skinning;
  std::vector<M16> rigid;
  for (int j = 0; j < nj; ++j)
  {
    skinning.push_back(RandomRigid(rng));
    rigid.push_back(ToM16(skinning.back()));
  }
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(skinning, {}), "");
  EXPECT_TRUE(palette.AllRigid);
  const std::size_t nv = 1000;
  std::vector<float> points(3 * nv), out(3 * nv);
  std::vector<std::uint8_t> joints(4 * nv);
  std::vector<float> weights(4 * nv);
  std::uniform_real_distribution<double> u(-2, 2), w(0, 1);
  std::uniform_int_distribution<int> pick(0, nj - 1);
  for (std::size_t i = 0; i < 3 * nv; ++i)
  {
    points[i] = static_cast<float>(u(rng));
  }
  for (std::size_t i = 0; i < 4 * nv; ++i)
  {
    joints[i] = static_cast<std::uint8_t>(pick(rng));
    weights[i] = static_cast<float>(w(rng));
  }
  InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  DualQuaternionSkinningJob job;
  job.NumberOfVertices = nv;
  job.Palette = &palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(points, out, 3);
  ASSERT_EQ(job.Validate(), "");
  job.Run(0, nv);
  double worst = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    std::vector<M16> r;
    std::vector<double> ws;
    for (int k = 0; k < 4; ++k)
    {
      r.push_back(rigid[joints[4 * v + k]]);
      ws.push_back(weights[4 * v + k]);
    }
    const auto ref = ReferenceDQS(r, ws, { points[3 * v], points[3 * v + 1], points[3 * v + 2] });
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(static_cast<double>(out[3 * v + k]) - ref[k]));
    }
  }
  EXPECT_LT(worst, 4e-6); // float storage of coordinates up to ~6
}

TEST(DualQuaternionSkinning, ScaleAndShearUseTheTwoPhaseFallback)
{
  // S_j = C_j * K_j with C_j rigid and K_j = T(c_j) P_j T(-c_j), P_j symmetric positive
  // definite: the expected result is DQS of the C_j applied to the linear blend of the K_j.
  std::mt19937 rng(11);
  const int nj = 6;
  std::vector<Mat4> skinning;
  std::vector<Vec3> pivots;
  std::vector<M16> rigid, stretch;
  std::uniform_real_distribution<double> u(-1, 1), sc(0.5, 2.0);
  for (int j = 0; j < nj; ++j)
  {
    const M16 c = ToM16(RandomRigid(rng));
    double ax = u(rng), ay = u(rng), az = u(rng);
    const double len = std::sqrt(ax * ax + ay * ay + az * az);
    const M16 q = armature_test::Rotation(3 * u(rng), ax / len, ay / len, az / len);
    M16 qt = q;
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 3; ++k)
      {
        qt[4 * r + k] = q[4 * k + r];
      }
    }
    const M16 p = armature_test::Multiply(
      armature_test::Multiply(q, armature_test::Scale(sc(rng), sc(rng), sc(rng))), qt);
    const double px = 2 * u(rng), py = 2 * u(rng), pz = 2 * u(rng);
    const M16 k =
      armature_test::Multiply(armature_test::Multiply(armature_test::Translation(px, py, pz), p),
        armature_test::Translation(-px, -py, -pz));
    rigid.push_back(c);
    stretch.push_back(k);
    pivots.emplace_back(px, py, pz);
    const M16 s = armature_test::Multiply(c, k);
    skinning.push_back(FromRowMajor(s.data()));
  }
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(skinning, pivots), "");
  EXPECT_FALSE(palette.AllRigid);
  for (int j = 0; j < nj; ++j)
  {
    EXPECT_FALSE(palette.Joints[j].Rigid);
    // The polar decomposition is unique for positive definite P: the stored stretch is K_j.
    M16 k = armature_test::Identity();
    for (int i = 0; i < 12; ++i)
    {
      k[i] = palette.Joints[j].Stretch.m[i];
    }
    EXPECT_LT(MaxDiff(k, stretch[j]), 1e-10) << j;
    EXPECT_LT(MaxDiff(Recompose(palette.Joints[j]), ToM16(skinning[j])), 1e-10) << j;
  }
  const std::size_t nv = 300;
  std::vector<double> points(3 * nv), out(3 * nv);
  std::vector<std::uint16_t> joints(4 * nv);
  std::vector<double> weights(4 * nv);
  std::uniform_int_distribution<int> pick(0, nj - 1);
  std::uniform_real_distribution<double> w(0, 1);
  for (std::size_t i = 0; i < 3 * nv; ++i)
  {
    points[i] = 2 * u(rng);
  }
  for (std::size_t i = 0; i < 4 * nv; ++i)
  {
    joints[i] = static_cast<std::uint16_t>(pick(rng));
    weights[i] = w(rng);
  }
  InfluenceSet set = MakeInfluenceSet(joints, weights, 4);
  DualQuaternionSkinningJob job;
  job.NumberOfVertices = nv;
  job.Palette = &palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(points, out, 3);
  ASSERT_EQ(job.Validate(), "");
  job.Run(0, nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    std::vector<M16> r;
    std::vector<double> ws;
    double kb[12] = {};
    double sum = 0;
    for (int k = 0; k < 4; ++k)
    {
      const int j = joints[4 * v + k];
      r.push_back(rigid[j]);
      ws.push_back(weights[4 * v + k]);
      for (int i = 0; i < 12; ++i)
      {
        kb[i] += weights[4 * v + k] * stretch[j][i];
      }
      sum += weights[4 * v + k];
    }
    const double* p = &points[3 * v];
    std::array<double, 3> kp;
    for (int row = 0; row < 3; ++row)
    {
      kp[row] =
        (kb[4 * row] * p[0] + kb[4 * row + 1] * p[1] + kb[4 * row + 2] * p[2] + kb[4 * row + 3]) /
        sum;
    }
    const bool single = joints[4 * v] == joints[4 * v + 1] && joints[4 * v] == joints[4 * v + 2] &&
      joints[4 * v] == joints[4 * v + 3];
    const auto ref = ReferenceDQS(r, ws, kp);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(out[3 * v + k], ref[k], 1e-9) << "vertex " << v << (single ? " (single)" : "");
    }
  }
}

TEST(DualQuaternionSkinning, PaletteReproducesMirroredAndSingularJoints)
{
  std::mt19937 rng(5);
  std::vector<Mat4> skinning;
  for (int j = 0; j < 20; ++j)
  {
    M16 s = ToM16(RandomRigid(rng));
    switch (j % 5)
    {
      case 0:
        break; // rigid
      case 1:
        s = armature_test::Multiply(s, armature_test::Scale(-1, 1, 1)); // mirror
        break;
      case 2:
        s = armature_test::Multiply(s, armature_test::Scale(2, 0, 0.5)); // singular, rank 2
        break;
      case 3:
        s = armature_test::Multiply(s, armature_test::Scale(0, 0, 1.5)); // rank 1
        break;
      default:
        s = armature_test::Multiply(s, armature_test::Scale(0, 0, 0)); // collapsed to a point
        break;
    }
    skinning.push_back(FromRowMajor(s.data()));
  }
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(skinning, {}), "");
  for (std::size_t j = 0; j < skinning.size(); ++j)
  {
    const DualQuaternionJoint& d = palette.Joints[j];
    const double n = std::sqrt(d.Real[0] * d.Real[0] + d.Real[1] * d.Real[1] +
      d.Real[2] * d.Real[2] + d.Real[3] * d.Real[3]);
    EXPECT_NEAR(n, 1.0, 1e-14) << j;
    EXPECT_EQ(d.Rigid, j % 5 == 0) << j;
    EXPECT_LT(MaxDiff(Recompose(d), ToM16(skinning[j])), 1e-12) << j;
  }
  // A mirrored joint blended with a rigid one stays finite and equals the two-phase formula;
  // its own vertices get exactly its matrix.
  const double points[6] = { 0.3, -0.2, 0.7, 1, 2, 3 };
  double out[6];
  const std::uint8_t joints[4] = { 1, 0, 1, 1 };
  const float weights[4] = { 0.5f, 0.5f, 0, 0 };
  const std::uint8_t joints2[4] = { 1, 1, 0, 0 };
  const float weights2[4] = { 0.3f, 0.7f, 0, 0 };
  InfluenceSet sets[2] = { MakeInfluenceSet(joints, weights, 4),
    MakeInfluenceSet(joints2, weights2, 4) };
  for (int v = 0; v < 2; ++v)
  {
    DualQuaternionSkinningJob job;
    job.NumberOfVertices = 1;
    job.Palette = &palette;
    job.Influences = Span<const InfluenceSet>(&sets[v], 1);
    job.Points = MakeVertexStream(points + 3 * v, out + 3 * v, 1, 3);
    ASSERT_EQ(job.Validate(), "");
    job.Run(0, 1);
  }
  const std::array<double, 3> mirrored = armature_test::Apply(ToM16(skinning[1]), points + 3);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(out[3 + k], mirrored[k], 1e-12);
    EXPECT_TRUE(std::isfinite(out[k]));
  }
}

TEST(DualQuaternionSkinning, BlendsInTheHemisphereOfTheFirstInfluence)
{
  // +170 and -170 degrees about z: the short way between them passes through 180 degrees, the
  // long way (a blend ignoring the quaternions' signs) through 0.
  std::vector<Mat4> skinning = { FromRowMajor(
                                   armature_test::Rotation(170 * M_PI / 180, 0, 0, 1).data()),
    FromRowMajor(armature_test::Rotation(-170 * M_PI / 180, 0, 0, 1).data()) };
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(skinning, {}), "");
  const double point[3] = { 1, 0, 0 };
  const std::uint16_t joints[2] = { 0, 1 };
  const double weights[2] = { 0.5, 0.5 };
  InfluenceSet set = MakeInfluenceSet(joints, weights, 2);
  // q and -q are the same transform: whichever signs the palette stores, the blend must take
  // the short way. Try all four sign combinations.
  for (int signs = 0; signs < 4; ++signs)
  {
    DualQuaternionPalette flipped = palette;
    for (int j = 0; j < 2; ++j)
    {
      if (signs & (1 << j))
      {
        for (int i = 0; i < 4; ++i)
        {
          flipped.Joints[j].Real[i] = -flipped.Joints[j].Real[i];
          flipped.Joints[j].Dual[i] = -flipped.Joints[j].Dual[i];
        }
      }
    }
    flipped.UpdateLayouts();
    double out[3];
    DualQuaternionSkinningJob job;
    job.NumberOfVertices = 1;
    job.Palette = &flipped;
    job.Influences = Span<const InfluenceSet>(&set, 1);
    job.Points = MakeVertexStream(point, out, 3);
    ASSERT_EQ(job.Validate(), "");
    job.Run(0, 1);
    EXPECT_NEAR(out[0], -1.0, 1e-12) << signs;
    EXPECT_NEAR(out[1], 0.0, 1e-12) << signs;
    EXPECT_NEAR(out[2], 0.0, 1e-12) << signs;
  }
}

TEST(DualQuaternionSkinning, ZeroWeightsBadIndicesTangentsAndValidation)
{
  std::vector<Mat4> skinning = { FromRowMajor(armature_test::Translation(1, 2, 3).data()),
    FromRowMajor(armature_test::Rotation(1.0, 0, 1, 0).data()) };
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(skinning, {}), "");
  const float points[9] = { 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  float out[9];
  const float tangents[12] = { 1, 0, 0, -1, 0, 1, 0, 1, 0, 0, 2, 1 };
  float tout[12];
  const std::int16_t joints[6] = { 0, 1, 5, 0, 1, -3 };
  const float weights[6] = { 0, 0, 1, 0.5f, 0.5f, 1 }; // vertex 0: zero; 1: 5 out of range
  InfluenceSet set = MakeInfluenceSet(joints, weights, 2);
  DualQuaternionSkinningJob job;
  job.NumberOfVertices = 3;
  job.Palette = &palette;
  job.Influences = Span<const InfluenceSet>(&set, 1);
  job.Points = MakeVertexStream(points, out, 3);
  job.Tangents = MakeVertexStream(tangents, tout, 4);
  ASSERT_EQ(job.Validate(), "");
  EXPECT_EQ(job.Run(0, 3), 1u); // vertex 0 has no weight; vertex 1's bad index is skipped
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(out[2], 3.0f);
  // Vertex 1: joints (5, 0), weights (1, 0.5): 5 is out of range and skipped, so joint 0
  // alone moves it (a translation by (1, 2, 3)).
  EXPECT_NEAR(out[3], 5.0f, 1e-6);
  EXPECT_NEAR(out[4], 7.0f, 1e-6);
  EXPECT_NEAR(out[5], 9.0f, 1e-6);
  EXPECT_EQ(tout[7], 1.0f); // w kept
  EXPECT_EQ(tout[11], 1.0f);
  // Vertex 2: joint 1 (0.5) and -3 (skipped): the rotation by 1 radian about y; tangent
  // (0, 0, 2) becomes the unit (sin 1, 0, cos 1).
  EXPECT_NEAR(tout[8], std::sin(1.0), 1e-6);
  EXPECT_NEAR(tout[9], 0.0f, 1e-6);
  EXPECT_NEAR(tout[10], std::cos(1.0), 1e-6);

  DualQuaternionSkinningJob bad = job;
  bad.Palette = nullptr;
  EXPECT_NE(bad.Validate().find("palette"), std::string::npos);
  bad = job;
  bad.Points.Type = ScalarType::Int32;
  EXPECT_NE(bad.Validate().find("float or double"), std::string::npos);
  bad = job;
  bad.Tangents.Components = 2;
  EXPECT_NE(bad.Validate().find("tangents"), std::string::npos);
  InfluenceSet badSet = set;
  badSet.WeightType = ScalarType::UInt8;
  bad = job;
  bad.Influences = Span<const InfluenceSet>(&badSet, 1);
  EXPECT_NE(bad.Validate().find("weights"), std::string::npos);
  Mat4 nan(1.0);
  nan[1][2] = std::nan("");
  std::vector<Mat4> badPalette = { nan };
  EXPECT_NE(palette.Build(badPalette, {}).find("joint 0"), std::string::npos);
}
