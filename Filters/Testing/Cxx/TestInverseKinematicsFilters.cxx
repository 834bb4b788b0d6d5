// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The IK filters (vtkCCDInverseKinematics, vtkFABRIKInverseKinematics,
// vtkTwoBoneInverseKinematics) through the data contract. Every result is checked on the
// output's PoseLocal with the independent reference math of Testing/Common (row-major
// products, no GLM, no Armature code): the sample arm reaching targets, the two-bone law of
// cosines and pole, honest IKReached/IKDistance, joint limits never violated, unreachable
// targets giving the straight chain pointing at the target, bone lengths, degenerate targets
// and bones without NaN, several goals, chain selection and what the output carries.
#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkIterativeInverseKinematics.h"
#include "vtkTwoBoneInverseKinematics.h"

#include "vtkSkeletonBuilder.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

using namespace armature_test;

namespace
{

constexpr double Pi = 3.14159265358979323846;

using V3 = std::array<double, 3>;

V3 Sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 Cross(const V3& a, const V3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Norm(const V3& a)
{
  return std::sqrt(Dot(a, a));
}
double Dist(const V3& a, const V3& b)
{
  return Norm(Sub(a, b));
}
V3 Origin(const M16& m)
{
  return { m[3], m[7], m[11] };
}
/// The 3x3 block times v.
V3 Linear(const M16& m, const V3& v)
{
  return { m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
    m[4] * v[0] + m[5] * v[1] + m[6] * v[2],
    m[8] * v[0] + m[9] * v[1] + m[10] * v[2] };
}

/// The skeleton as the output carries it, with world transforms by the reference FK.
struct Pose
{
  std::vector<int> Parents;
  std::vector<M16> Local, Rest, World;
  int Find(const std::string& name, vtkPolyData* s) const
  {
    auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
    for (vtkIdType j = 0; names && j < names->GetNumberOfValues(); ++j)
    {
      if (names->GetValue(j) == name)
      {
        return static_cast<int>(j);
      }
    }
    return -1;
  }
  V3 At(int j) const { return Origin(this->World[static_cast<std::size_t>(j)]); }
};

std::vector<M16> Matrices(vtkPolyData* s, const char* name)
{
  std::vector<M16> out;
  vtkDataArray* a = s->GetPointData()->GetArray(name);
  for (vtkIdType j = 0; a && j < a->GetNumberOfTuples(); ++j)
  {
    M16 m;
    a->GetTuple(j, m.data());
    out.push_back(m);
  }
  return out;
}

Pose Read(vtkPolyData* s)
{
  Pose p;
  vtkDataArray* parents = s->GetPointData()->GetArray("JointParent");
  for (vtkIdType j = 0; parents && j < parents->GetNumberOfTuples(); ++j)
  {
    p.Parents.push_back(static_cast<int>(parents->GetComponent(j, 0)));
  }
  p.Local = Matrices(s, "PoseLocal");
  p.Rest = Matrices(s, "RestLocal");
  if (p.Local.empty())
  {
    p.Local = p.Rest;
  }
  p.World = World(p.Parents, p.Local);
  return p;
}

bool AllFinite(vtkPolyData* s)
{
  for (const char* name : { "PoseLocal", "PoseWorld", "Skinning" })
  {
    vtkDataArray* a = s->GetPointData()->GetArray(name);
    if (!a)
    {
      return false;
    }
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 16; ++c)
      {
        if (!std::isfinite(a->GetComponent(i, c)))
        {
          return false;
        }
      }
    }
  }
  for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i)
  {
    double p[3];
    s->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
  }
  return true;
}

enum Kind
{
  CCD,
  FABRIK,
  TWO_BONE
};
const char* KindName(Kind k)
{
  return k == CCD ? "CCD" : k == FABRIK ? "FABRIK" : "two-bone";
}

vtkSmartPointer<vtkInverseKinematicsBase> MakeIK(Kind kind,
  const char* effector,
  const char* root,
  int iterations = -1)
{
  if (kind == CCD)
  {
    auto ik = vtkSmartPointer<vtkCCDInverseKinematics>::New();
    ik->SetEffector(effector);
    ik->SetRoot(root);
    if (iterations >= 0)
    {
      ik->SetMaximumIterations(iterations);
    }
    return ik;
  }
  if (kind == FABRIK)
  {
    auto ik = vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
    ik->SetEffector(effector);
    ik->SetRoot(root);
    if (iterations >= 0)
    {
      ik->SetMaximumIterations(iterations);
    }
    return ik;
  }
  auto ik = vtkSmartPointer<vtkTwoBoneInverseKinematics>::New();
  ik->SetEndJoint(effector);
  ik->SetUpperJoint(root);
  return ik;
}

/// Runs `ik` on `skeleton`; nullptr (with the errors printed) on failure.
vtkSmartPointer<vtkPolyData> Solve(vtkInverseKinematicsBase* ik, vtkPolyData* skeleton)
{
  vtkNew<ErrorObserver> errors;
  errors->Observe(ik);
  ik->SetInputData(skeleton);
  ik->Update();
  if (!errors->Errors.empty())
  {
    std::cerr << ik->GetClassName() << ": " << errors->Errors;
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(ik->GetOutput());
  return out;
}

double FieldValue(vtkPolyData* s, const char* name, int index = 0)
{
  vtkDataArray* a = s->GetFieldData()->GetArray(name);
  return a && index < a->GetNumberOfTuples() ? a->GetComponent(index, 0) : std::nan("");
}

/// A random unit vector.
V3 RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> n(0, 1);
  for (;;)
  {
    const V3 v{ n(rng), n(rng), n(rng) };
    const double l = Norm(v);
    if (l > 1e-3)
    {
      return { v[0] / l, v[1] / l, v[2] / l };
    }
  }
}

M16 RandomRotation(std::mt19937& rng, double maxAngle = Pi)
{
  const V3 a = RandomUnit(rng);
  return Rotation(
    std::uniform_real_distribution<double>(-maxAngle, maxAngle)(rng), a[0], a[1], a[2]);
}

/// A chain root -> j1 -> ... -> j<bones> with random bone directions and lengths in [0.5, 1.5]
/// and random rest rotations, under a parent "base" with a random rigid transform.
Forest RandomChain(std::mt19937& rng, int bones, double* length)
{
  Forest f;
  std::uniform_real_distribution<double> len(0.5, 1.5);
  f.Names.push_back("base");
  f.Parents.push_back(-1);
  f.RestLocal.push_back(Multiply(Translation(0.3, -0.2, 0.5), RandomRotation(rng)));
  *length = 0;
  for (int j = 0; j <= bones; ++j)
  {
    const double l = j == 0 ? 0.0 : len(rng);
    const V3 d = RandomUnit(rng);
    *length += l;
    f.Names.push_back("j" + std::to_string(j));
    f.Parents.push_back(j);
    f.RestLocal.push_back(Multiply(Translation(d[0] * l, d[1] * l, d[2] * l), RandomRotation(rng)));
  }
  f.PoseLocal = f.RestLocal;
  return f;
}

/// The world position of `joint` after a random rotation of every joint in [first, last]:
/// a reachable target.
V3 RandomReachable(const Forest& f, int first, int last, int joint, std::mt19937& rng)
{
  std::vector<M16> local = f.PoseLocal;
  for (int j = first; j <= last; ++j)
  {
    const M16& m = local[j];
    local[j] = Multiply(Translation(m[3], m[7], m[11]), RandomRotation(rng));
  }
  return Origin(World(f.Parents, local)[joint]);
}

/// Matrix to unit quaternion (w, x, y, z), w >= 0 (Shepperd).
std::array<double, 4> ToQuaternion(const M16& m)
{
  const double t = m[0] + m[5] + m[10];
  std::array<double, 4> q{};
  if (t > 0)
  {
    const double s = 2 * std::sqrt(1 + t);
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
  if (q[0] < 0)
  {
    for (double& c : q)
    {
      c = -c;
    }
  }
  return q;
}

/// R_rel = R(rest)^T R(pose) of an unscaled joint (3x3 blocks; translations dropped).
M16 Relative(const M16& rest, const M16& pose)
{
  M16 rt = Identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      rt[4 * r + c] = rest[4 * c + r];
    }
  }
  M16 p = pose;
  p[3] = p[7] = p[11] = 0;
  return Multiply(rt, p);
}

/// The sample arm: upper_arm at the origin, forearm 4 along x, hand 3 further, and a
/// fingertip 1 beyond the hand (a descendant of the effector).
vtkSmartPointer<vtkPolyData> SampleArm()
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  arm->AddJoint("fingertip", "hand", 1, 0, 0);
  arm->Update();
  auto s = vtkSmartPointer<vtkPolyData>::New();
  s->DeepCopy(arm->GetOutput());
  return s;
}

int TestSampleArm()
{
  vtkSmartPointer<vtkPolyData> arm = SampleArm();
  const Pose before = Read(arm);
  const V3 targets[] = {
    { 5, 3, 0 }, { 2, 2, 2 }, { -3, 4, 1 }, { 0, 6.5, 0 }, { 1.5, 0, -0.5 }, { 6.9, 0.1, 0 }
  };
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    for (const V3& t : targets)
    {
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", "upper_arm");
      ik->SetTarget(t[0], t[1], t[2]);
      ik->SetTolerance(1e-6);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
      ARMATURE_CHECK(out);
      const Pose p = Read(out);
      const int hand = p.Find("hand", out);
      const double d = Dist(p.At(hand), t);
      if (!(d <= 1e-6))
      {
        std::cerr << KindName(kind) << ": hand " << d << " from (" << t[0] << ", " << t[1] << ", "
                  << t[2] << ")\n";
        return EXIT_FAILURE;
      }
      ARMATURE_CHECK(FieldValue(out, "IKReached") == 1);
      ARMATURE_CHECK(ik->GetReached());
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance"), d, 1e-12);
      ARMATURE_CHECK(FieldValue(out, "IKIterations") >= (kind == TWO_BONE ? 1 : 0));
      if (kind == TWO_BONE)
      {
        ARMATURE_CHECK(FieldValue(out, "IKIterations") == 1);
        ARMATURE_CHECK(d <= 1e-12 * 8);
      }
      // Bone lengths, the effector's and its descendant's local transforms, the points and
      // the PoseWorld array against the reference FK.
      ARMATURE_CHECK_NEAR(Dist(p.At(1), p.At(0)), 4.0, 4e-9);
      ARMATURE_CHECK_NEAR(Dist(p.At(2), p.At(1)), 3.0, 3e-9);
      ARMATURE_CHECK_NEAR(Dist(p.At(3), p.At(2)), 1.0, 1e-9);
      ARMATURE_CHECK(p.Local[2] == before.Local[2] && p.Local[3] == before.Local[3]);
      ARMATURE_CHECK(out->GetNumberOfPoints() == 4 && out->GetNumberOfLines() == 3);
      const std::vector<M16> world = Matrices(out, "PoseWorld");
      for (int j = 0; j < 4; ++j)
      {
        double x[3];
        out->GetPoint(j, x);
        ARMATURE_CHECK(Dist(V3{ x[0], x[1], x[2] }, p.At(j)) < 1e-12);
        for (int c = 0; c < 16; ++c)
        {
          ARMATURE_CHECK_NEAR(world[j][c], p.World[j][c], 1e-12);
        }
      }
      if (kind == TWO_BONE)
      {
        // The elbow's interior angle is the law of cosines' theta.
        const double lu = 4, lf = 3, lg = Dist(t, p.At(0));
        const double theta = std::acos((lu * lu + lf * lf - lg * lg) / (2 * lu * lf));
        const V3 a = Sub(p.At(0), p.At(1)), b = Sub(p.At(2), p.At(1));
        const double angle = std::acos(Dot(a, b) / (Norm(a) * Norm(b)));
        ARMATURE_CHECK_NEAR(angle, theta, 1e-7);
      }
    }
  }
  // The input is never modified.
  const Pose after = Read(arm);
  ARMATURE_CHECK(after.Local == before.Local);
  ARMATURE_CHECK(!arm->GetFieldData()->GetArray("IKDistance"));
  return EXIT_SUCCESS;
}

int TestTwoBoneClosedForm()
{
  std::mt19937 rng(41);
  for (int trial = 0; trial < 200; ++trial)
  {
    double length = 0;
    Forest f = RandomChain(rng, 2, &length); // base, j0 (upper), j1 (middle), j2 (end)
    const double lu =
      Dist(Origin(World(f.Parents, f.RestLocal)[2]), Origin(World(f.Parents, f.RestLocal)[1]));
    const double lf =
      Dist(Origin(World(f.Parents, f.RestLocal)[3]), Origin(World(f.Parents, f.RestLocal)[2]));
    vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
    const V3 upper = Origin(World(f.Parents, f.RestLocal)[1]);
    // A target at a distance strictly inside the annulus |lu - lf| .. lu + lf.
    const double lo = std::abs(lu - lf), hi = lu + lf;
    const double lg = lo + (hi - lo) * std::uniform_real_distribution<double>(0.02, 0.98)(rng);
    const V3 dir = RandomUnit(rng);
    const V3 t{ upper[0] + lg * dir[0], upper[1] + lg * dir[1], upper[2] + lg * dir[2] };
    const bool pole = trial % 2 == 1;
    const V3 polePoint = RandomUnit(rng);
    vtkNew<vtkTwoBoneInverseKinematics> ik;
    ik->SetEndJoint("j2"); // middle and upper: its parent and grandparent
    ik->SetTarget(t[0], t[1], t[2]);
    ik->SetTolerance(1e-9);
    ik->SetUsePole(pole);
    ik->SetPole(polePoint[0] * 3, polePoint[1] * 3, polePoint[2] * 3);
    vtkSmartPointer<vtkPolyData> out = Solve(ik, s);
    ARMATURE_CHECK(out);
    const Pose p = Read(out);
    ARMATURE_CHECK(Dist(p.At(3), t) <= 1e-9);
    ARMATURE_CHECK(FieldValue(out, "IKReached") == 1);
    const double theta = std::acos((lu * lu + lf * lf - lg * lg) / (2 * lu * lf));
    const V3 a = Sub(p.At(1), p.At(2)), b = Sub(p.At(3), p.At(2));
    ARMATURE_CHECK_NEAR(std::acos(Dot(a, b) / (Norm(a) * Norm(b))), theta, 1e-7);
    ARMATURE_CHECK_NEAR(Norm(a), lu, 1e-9 * lu);
    ARMATURE_CHECK_NEAR(Norm(b), lf, 1e-9 * lf);
    ARMATURE_CHECK(p.Local[0] == f.PoseLocal[0] && p.Local[3] == f.PoseLocal[3]);
    if (pole)
    {
      // The elbow lies in the half plane of (upper, target, pole).
      const V3 axis = Sub(t, p.At(1));
      const V3 pp = Sub({ polePoint[0] * 3, polePoint[1] * 3, polePoint[2] * 3 }, p.At(1));
      const V3 m = Sub(p.At(2), p.At(1));
      const V3 n = Cross(axis, pp);
      if (Norm(n) > 1e-3 * Norm(axis) * Norm(pp))
      {
        ARMATURE_CHECK(std::abs(Dot(m, n)) <= 1e-9 * Norm(m) * Norm(n));
        const double ua = Dot(m, axis) / Dot(axis, axis), pa = Dot(pp, axis) / Dot(axis, axis);
        const V3 mPerp = Sub(m, { axis[0] * ua, axis[1] * ua, axis[2] * ua });
        const V3 pPerp = Sub(pp, { axis[0] * pa, axis[1] * pa, axis[2] * pa });
        ARMATURE_CHECK(Dot(mPerp, pPerp) > 0);
      }
    }
  }
  return EXIT_SUCCESS;
}

int TestReachedIsHonest()
{
  std::mt19937 rng(7);
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    int reached = 0, missed = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
      const int bones = kind == TWO_BONE ? 2 : 5;
      double length = 0;
      Forest f = RandomChain(rng, bones, &length);
      vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
      // Half reachable, half anywhere (some out of reach); few iterations so that the
      // iterative solvers sometimes stop short.
      V3 t = RandomReachable(f, 1, bones, bones + 1, rng);
      if (trial % 2)
      {
        const V3 d = RandomUnit(rng);
        const double r = 2.0 * length * std::uniform_real_distribution<double>(0, 1)(rng);
        t = { d[0] * r, d[1] * r, d[2] * r };
      }
      const std::string effector = "j" + std::to_string(bones);
      vtkSmartPointer<vtkInverseKinematicsBase> ik =
        MakeIK(kind, effector.c_str(), "j0", 1 + trial % 4);
      ik->SetTarget(t[0], t[1], t[2]);
      const double tolerance = 1e-4 * length;
      ik->SetTolerance(tolerance);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, s);
      ARMATURE_CHECK(out);
      const Pose p = Read(out);
      const double d = Dist(p.At(bones + 1), t);
      const double reported = FieldValue(out, "IKDistance");
      ARMATURE_CHECK_NEAR(reported, d, 1e-12 * std::max(1.0, d));
      ARMATURE_CHECK(FieldValue(out, "IKReached") == (reported <= tolerance ? 1 : 0));
      ARMATURE_CHECK(ik->GetReached() == (reported <= tolerance));
      ARMATURE_CHECK(ik->GetDistance() == reported);
      ARMATURE_CHECK(ik->GetIterations() == FieldValue(out, "IKIterations"));
      ARMATURE_CHECK(FieldValue(out, "IKIterations") <= 1 + trial % 4);
      (d <= tolerance ? reached : missed)++;
    }
    // Both outcomes occurred, so the flag was tested both ways.
    if (reached == 0 || missed == 0)
    {
      std::cerr << KindName(kind) << ": reached " << reached << ", missed " << missed << "\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}

/// Limit arrays on the sample arm: upper_arm a cone about x (half-angle 60, twist -30..30;
/// none with freeShoulder), forearm a hinge about z (0..120 degrees).
void AddArmLimits(vtkPolyData* s,
  double hingeMin = 0,
  double hingeMax = 120,
  bool freeShoulder = false)
{
  vtkNew<vtkIntArray> type;
  type->SetName("LimitType");
  vtkNew<vtkDoubleArray> axis;
  axis->SetName("LimitAxis");
  axis->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> angles;
  angles->SetName("LimitAngles");
  angles->SetNumberOfComponents(3);
  const int types[4] = { freeShoulder ? 0 : 2, 1, 0, 0 };
  const double axes[4][3] = { { 1, 0, 0 }, { 0, 0, 2 }, { 1, 0, 0 }, { 1, 0, 0 } };
  const double limits[4][3] = {
    { 60, -30, 30 }, { hingeMin, hingeMax, 0 }, { 0, 0, 0 }, { 0, 0, 0 }
  };
  for (int j = 0; j < 4; ++j)
  {
    type->InsertNextValue(types[j]);
    axis->InsertNextTuple(axes[j]);
    angles->InsertNextTuple(limits[j]);
  }
  s->GetPointData()->AddArray(type);
  s->GetPointData()->AddArray(axis);
  s->GetPointData()->AddArray(angles);
}

// freeShoulder: only the elbow's hinge is limited (the targets stay those of poses within the
// cone, so they remain reachable).
int LimitsNeverViolated(bool freeShoulder)
{
  std::mt19937 rng(3);
  const double eps = 1e-7;
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    vtkSmartPointer<vtkPolyData> arm = SampleArm();
    AddArmLimits(arm, 0, 120, freeShoulder);
    const int trials = 80;
    int feasible = 0;
    for (int trial = 0; trial < trials; ++trial)
    {
      // Even trials: targets anywhere within reach of the unconstrained arm, many outside the
      // limits. Odd trials: the hand of a random pose within the limits (reachable with them).
      V3 t;
      if (trial % 2 == 0)
      {
        const V3 d = RandomUnit(rng);
        const double r = std::uniform_real_distribution<double>(1.5, 6.9)(rng);
        t = { d[0] * r, d[1] * r, d[2] * r };
      }
      else
      {
        std::uniform_real_distribution<double> u(0, 1);
        const double swingAxis = 2 * Pi * u(rng);
        const M16 swing =
          Rotation(60 * Pi / 180 * u(rng), 0, std::cos(swingAxis), std::sin(swingAxis));
        const M16 twist = Rotation((60 * u(rng) - 30) * Pi / 180, 1, 0, 0);
        const M16 bend = Rotation(120 * Pi / 180 * u(rng), 0, 0, 1);
        const M16 shoulderLocal = Multiply(swing, twist);
        const M16 elbowLocal = Multiply(Translation(4, 0, 0), bend);
        const M16 handWorld = Multiply(Multiply(shoulderLocal, elbowLocal), Translation(3, 0, 0));
        t = Origin(handWorld);
      }
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", "upper_arm");
      ik->SetTarget(t[0], t[1], t[2]);
      ik->SetTolerance(1e-4);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
      ARMATURE_CHECK(out);
      ARMATURE_CHECK(out->GetPointData()->GetArray("LimitType")); // passed through
      const Pose p = Read(out);
      // Hinge: a rotation about z only, by 0..120 degrees.
      const M16 elbow = Relative(p.Rest[1], p.Local[1]);
      const V3 z = Linear(elbow, { 0, 0, 1 });
      ARMATURE_CHECK(Dist(z, { 0, 0, 1 }) < 1e-9);
      const double hinge = std::atan2(elbow[4], elbow[0]);
      if (hinge < -eps || hinge > 120 * Pi / 180 + eps)
      {
        std::cerr << KindName(kind) << ": elbow at " << hinge * 180 / Pi << " degrees\n";
        return EXIT_FAILURE;
      }
      // Cone: swing off x at most 60 degrees, twist about x within +-30.
      const M16 shoulder = Relative(p.Rest[0], p.Local[0]);
      const double swing =
        std::acos(std::max(-1.0, std::min(1.0, Linear(shoulder, { 1, 0, 0 })[0])));
      const std::array<double, 4> q = ToQuaternion(shoulder);
      const double twist = 2 * std::atan2(q[1], q[0]);
      if (!freeShoulder && (swing > 60 * Pi / 180 + eps || std::abs(twist) > 30 * Pi / 180 + eps))
      {
        std::cerr << KindName(kind) << ": shoulder swing " << swing * 180 / Pi << ", twist "
                  << twist * 180 / Pi << " degrees\n";
        return EXIT_FAILURE;
      }
      const double dist = Dist(p.At(2), t);
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance"), dist, 1e-12);
      ARMATURE_CHECK(FieldValue(out, "IKReached") == (dist <= 1e-4 ? 1 : 0));
      if (trial % 2 == 1)
      {
        feasible += dist <= 1e-4;
      }
    }
    // Targets that a pose within the limits reaches. CCD meets most of them; FABRIK twists
    // the shoulder so that the elbow's hinge plane holds its solved positions, and meets most
    // under a free shoulder, fewer under the cone's +-30 degree twist (its passes place the
    // elbow without knowing that limit). Two-bone clamps after its analytic step: printed only.
    // (Floors a little under this seed's counts, 30/30 for CCD, 32/18 for FABRIK.)
    std::cout << KindName(kind) << (freeShoulder ? " with a hinge elbow: " : " with limits: ")
              << feasible << "/" << trials / 2 << " feasible targets reached\n";
    const int floor = kind == CCD ? trials / 2 / 2 : kind == FABRIK ? (freeShoulder ? 28 : 15) : 0;
    if (feasible < floor)
    {
      std::cerr << KindName(kind) << ": only " << feasible << " feasible targets reached\n";
      return EXIT_FAILURE;
    }
  }

  // A locked hinge (0..0) keeps the elbow straight; with UseJointLimits off it bends.
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    vtkSmartPointer<vtkPolyData> arm = SampleArm();
    AddArmLimits(arm, 0, 0);
    for (bool use : { true, false })
    {
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", "upper_arm");
      ik->SetTarget(3, 3, 0);
      ik->SetUseJointLimits(use);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
      ARMATURE_CHECK(out);
      const Pose p = Read(out);
      const M16 elbow = Relative(p.Rest[1], p.Local[1]);
      const double bend =
        std::acos(std::max(-1.0, std::min(1.0, (elbow[0] + elbow[5] + elbow[10] - 1) / 2)));
      if (use)
      {
        ARMATURE_CHECK(bend < 1e-7);
        ARMATURE_CHECK(FieldValue(out, "IKReached") == 0); // |t| = 4.24 < 7: straight arm misses
      }
      else
      {
        ARMATURE_CHECK(bend > 0.1);
        ARMATURE_CHECK(FieldValue(out, "IKReached") == 1);
      }
    }
  }
  return EXIT_SUCCESS;
}

int TestUnreachableStretches()
{
  std::mt19937 rng(5);
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    for (int trial = 0; trial < 20; ++trial)
    {
      const int bones = kind == TWO_BONE ? 2 : 2 + trial % 6;
      double length = 0;
      Forest f = RandomChain(rng, bones, &length);
      vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
      const V3 root = Origin(World(f.Parents, f.RestLocal)[1]);
      const V3 d = RandomUnit(rng);
      const double r = length * std::uniform_real_distribution<double>(1.05, 3.0)(rng);
      const V3 t{ root[0] + d[0] * r, root[1] + d[1] * r, root[2] + d[2] * r };
      const std::string effector = "j" + std::to_string(bones);
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, effector.c_str(), "j0");
      ik->SetTarget(t[0], t[1], t[2]);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, s);
      ARMATURE_CHECK(out);
      ARMATURE_CHECK(FieldValue(out, "IKReached") == 0);
      ARMATURE_CHECK(!ik->GetReached());
      const Pose p = Read(out);
      // Every joint on the ray from the root toward the target, at its cumulative length.
      double along = 0;
      for (int j = 1; j <= bones + 1; ++j)
      {
        if (j > 1)
        {
          along += Dist(
            Origin(World(f.Parents, f.RestLocal)[j]), Origin(World(f.Parents, f.RestLocal)[j - 1]));
        }
        const V3 expected{ root[0] + d[0] * along, root[1] + d[1] * along, root[2] + d[2] * along };
        if (Dist(p.At(j), expected) > 1e-6 * length)
        {
          std::cerr << KindName(kind) << ", " << bones << " bones: joint " << j << " is "
                    << Dist(p.At(j), expected) << " off the stretched chain\n";
          return EXIT_FAILURE;
        }
      }
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance"), r - length, 1e-6 * length);
    }
  }
  return EXIT_SUCCESS;
}

int TestBoneLengthsAndDegenerate()
{
  std::mt19937 rng(11);
  // Random chains with scaled joints: every bone keeps its length.
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    for (int trial = 0; trial < 20; ++trial)
    {
      const int bones = kind == TWO_BONE ? 2 : 3 + trial % 8;
      double length = 0;
      Forest f = RandomChain(rng, bones, &length);
      for (std::size_t j = 1; j < f.RestLocal.size(); ++j)
      {
        const double k = std::uniform_real_distribution<double>(0.7, 1.4)(rng);
        f.RestLocal[j] = Multiply(f.RestLocal[j], Scale(k, k, k));
      }
      f.PoseLocal = f.RestLocal;
      vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
      const std::vector<M16> rest = World(f.Parents, f.RestLocal);
      const V3 t = RandomReachable(f, 1, bones, bones + 1, rng);
      const std::string effector = "j" + std::to_string(bones);
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, effector.c_str(), "j0");
      ik->SetTarget(t[0], t[1], t[2]);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, s);
      ARMATURE_CHECK(out);
      const Pose p = Read(out);
      for (int j = 2; j <= bones + 1; ++j)
      {
        const double l0 = Dist(Origin(rest[j]), Origin(rest[j - 1]));
        const double l1 = Dist(p.At(j), p.At(j - 1));
        if (!(std::abs(l1 - l0) <= 1e-9 * l0))
        {
          std::cerr << KindName(kind) << ": bone " << j << " length " << l1 << " instead of " << l0
                    << "\n";
          return EXIT_FAILURE;
        }
        // The local translation (the bone in the parent frame) is kept.
        for (int c : { 3, 7, 11 })
        {
          ARMATURE_CHECK(p.Local[j][c] == f.PoseLocal[j][c]);
        }
      }
    }
  }

  // Degenerate targets and bones: finite output, reported distance honest.
  vtkNew<vtkSkeletonBuilder> b;
  b->AddJoint("root", nullptr, 1, 2, 3);
  b->AddJoint("a", "root", 0, 0, 0); // zero-length bone
  b->AddJoint("b", "a", 2, 0, 0);
  b->AddJoint("c", "b", 0, 0, 0); // zero-length bone
  b->AddJoint("d", "c", 1, 0, 0);
  b->Update();
  vtkSmartPointer<vtkPolyData> zero = b->GetOutput();
  vtkSmartPointer<vtkPolyData> arm = SampleArm();
  struct Case
  {
    vtkPolyData* Skeleton;
    const char* Effector;
    const char* Root;
    V3 Target;
  };
  const Case cases[] = {
    { arm, "hand", "upper_arm", { 0, 0, 0 } },    // at the root
    { arm, "hand", "upper_arm", { 4, 0, 0 } },    // at the elbow
    { arm, "hand", "upper_arm", { 7, 0, 0 } },    // where the hand already is
    { arm, "hand", "upper_arm", { -1e6, 0, 0 } }, // far behind
    { arm, "hand", "upper_arm", { 1, 0, 0 } },    // too close: fold
    { zero, "d", "a", { 1, 2, 3 } },              // zero-length bones, target at the root
    { zero, "d", "a", { 2, 4, 3 } },
    { zero, "b", "a", { 5, 5, 5 } },
    { zero, "c", "b", { 0, 0, 0 } },
  };
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    for (const Case& c : cases)
    {
      vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, c.Effector, c.Root);
      if (kind == TWO_BONE && std::string(c.Effector) == "b")
      {
        continue; // a one-bone chain has no two-bone problem
      }
      if (kind == TWO_BONE)
      {
        // The limb is the effector, its parent and grandparent.
        vtkTwoBoneInverseKinematics::SafeDownCast(ik)->SetUpperJoint(nullptr);
      }
      ik->SetTarget(c.Target[0], c.Target[1], c.Target[2]);
      vtkSmartPointer<vtkPolyData> out = Solve(ik, c.Skeleton);
      ARMATURE_CHECK(out);
      ARMATURE_CHECK(AllFinite(out));
      const Pose p = Read(out);
      const int e = p.Find(c.Effector, out);
      const double d = Dist(p.At(e), c.Target);
      ARMATURE_CHECK(std::isfinite(FieldValue(out, "IKDistance")));
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance"), d, 1e-9 * std::max(1.0, d));
      const Pose in = Read(c.Skeleton);
      for (std::size_t j = 1; j < p.Parents.size(); ++j)
      {
        const double l0 = Dist(in.At(static_cast<int>(j)), in.At(p.Parents[j]));
        ARMATURE_CHECK_NEAR(
          Dist(p.At(static_cast<int>(j)), p.At(p.Parents[j])), l0, 1e-9 * std::max(l0, 1.0));
      }
    }
  }
  return EXIT_SUCCESS;
}

/// torso -> spine -> {l_shoulder -> l_elbow -> l_hand, r_shoulder -> r_elbow -> r_hand}, head.
Forest TwoArms()
{
  Forest f;
  auto add = [&](const char* name, int parent, const M16& m)
  {
    f.Names.push_back(name);
    f.Parents.push_back(parent);
    f.RestLocal.push_back(m);
  };
  add("torso", -1, Translation(0, 1, 0));
  add("spine", 0, Translation(0, 0.5, 0));
  add("l_shoulder", 1, Translation(0.4, 0.5, 0));
  add("l_elbow", 2, Translation(0.6, 0, 0));
  add("l_hand", 3, Translation(0.5, 0, 0));
  add("r_shoulder", 1, Multiply(Translation(-0.4, 0.5, 0), Rotation(Pi, 0, 1, 0)));
  add("r_elbow", 5, Translation(0.6, 0, 0));
  add("r_hand", 6, Translation(0.5, 0, 0));
  add("head", 1, Translation(0, 0.8, 0));
  f.PoseLocal = f.RestLocal;
  return f;
}

int TestSeveralGoals()
{
  std::mt19937 rng(17);
  for (Kind kind : { CCD, FABRIK })
  {
    int reached = 0;
    const int trials = 40;
    for (int trial = 0; trial < trials; ++trial)
    {
      Forest f = TwoArms();
      vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
      // Both hands of one random pose (moderate spine bend): reachable together.
      std::vector<M16> posed = f.PoseLocal;
      posed[1] = Multiply(Translation(0, 0.5, 0), RandomRotation(rng, 0.4));
      for (int j : { 2, 3, 5, 6 })
      {
        posed[j] =
          Multiply(Translation(posed[j][3], posed[j][7], posed[j][11]), RandomRotation(rng));
      }
      const std::vector<M16> w = World(f.Parents, posed);
      const V3 tl = Origin(w[4]), tr = Origin(w[7]);
      vtkSmartPointer<vtkPolyData> out;
      vtkSmartPointer<vtkInverseKinematicsBase> ik;
      const bool fromPort = trial % 2 == 1;
      vtkNew<vtkPolyData> targets;
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->InsertNextPoint(9, 9, 9); // unused point 0
      points->InsertNextPoint(tr.data());
      points->InsertNextPoint(tl.data());
      targets->SetPoints(points);
      if (kind == CCD)
      {
        vtkNew<vtkCCDInverseKinematics> ccd;
        if (fromPort)
        {
          ccd->AddGoalAtTargetPoint("l_hand", "spine", 2);
          ccd->AddGoalAtTargetPoint("r_hand", "spine", 1);
        }
        else
        {
          ccd->AddGoal("l_hand", "spine", tl[0], tl[1], tl[2]);
          ccd->AddGoal("r_hand", "spine", tr[0], tr[1], tr[2]);
        }
        ARMATURE_CHECK(ccd->GetNumberOfGoals() == 2);
        ik = ccd.Get();
      }
      else
      {
        vtkNew<vtkFABRIKInverseKinematics> fabrik;
        if (fromPort)
        {
          fabrik->AddGoalAtTargetPoint("l_hand", "spine", 2);
          fabrik->AddGoalAtTargetPoint("r_hand", "spine", 1);
        }
        else
        {
          fabrik->AddGoal("l_hand", "spine", tl[0], tl[1], tl[2]);
          fabrik->AddGoal("r_hand", "spine", tr[0], tr[1], tr[2]);
        }
        fabrik->SetMaximumIterations(200);
        ik = fabrik.Get();
      }
      if (fromPort)
      {
        ik->SetTargetData(targets);
      }
      ik->SetTolerance(1e-4);
      out = Solve(ik, s);
      ARMATURE_CHECK(out);
      const Pose p = Read(out);
      const double dl = Dist(p.At(4), tl), dr = Dist(p.At(7), tr);
      ARMATURE_CHECK(out->GetFieldData()->GetArray("IKDistance")->GetNumberOfTuples() == 2);
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance", 0), dl, 1e-12);
      ARMATURE_CHECK_NEAR(FieldValue(out, "IKDistance", 1), dr, 1e-12);
      ARMATURE_CHECK(FieldValue(out, "IKReached", 0) == (dl <= 1e-4 ? 1 : 0));
      ARMATURE_CHECK(FieldValue(out, "IKReached", 1) == (dr <= 1e-4 ? 1 : 0));
      ARMATURE_CHECK(ik->GetReached() == (std::max(dl, dr) <= 1e-4));
      reached += ik->GetReached();
      // Joints off both chains keep their local transforms bit for bit.
      for (int j : { 0, 4, 7, 8 })
      {
        ARMATURE_CHECK(p.Local[j] == f.PoseLocal[j]);
      }
    }
    std::cout << KindName(kind) << " two hands: " << reached << "/" << trials << " reached\n";
    ARMATURE_CHECK(reached >= trials * 9 / 10);
  }
  return EXIT_SUCCESS;
}

int TestChainSelection()
{
  vtkSmartPointer<vtkPolyData> arm = SampleArm();
  const Pose before = Read(arm);
  // ChainLength 1: only the forearm turns; the hand lands on the circle of radius 3 about
  // the elbow nearest the target.
  for (Kind kind : { CCD, FABRIK })
  {
    vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", nullptr);
    if (kind == CCD)
    {
      vtkCCDInverseKinematics::SafeDownCast(ik)->SetChainLength(1);
    }
    else
    {
      vtkFABRIKInverseKinematics::SafeDownCast(ik)->SetChainLength(1);
    }
    ik->SetTarget(4, 3, 0);
    vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
    ARMATURE_CHECK(out);
    const Pose p = Read(out);
    ARMATURE_CHECK(p.Local[0] == before.Local[0]);
    ARMATURE_CHECK(Dist(p.At(2), { 4, 3, 0 }) < 1e-3);
    // ChainLength 0: up to the skeleton's root (here upper_arm, the same as Root).
    vtkSmartPointer<vtkInverseKinematicsBase> all = MakeIK(kind, "fingertip", nullptr);
    all->SetTarget(0, 5, 5);
    out = Solve(all, arm);
    ARMATURE_CHECK(out);
    ARMATURE_CHECK(Dist(Read(out).At(3), { 0, 5, 5 }) < 1e-3);
  }
  // Target from port 1, point TargetPointId; Target itself is then ignored.
  for (Kind kind : { CCD, FABRIK, TWO_BONE })
  {
    vtkNew<vtkPolyData> target;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(100, 100, 100);
    points->InsertNextPoint(2, 5, 1);
    target->SetPoints(points);
    vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", "upper_arm");
    ik->SetTarget(100, 100, 100);
    ik->SetTargetData(target);
    ik->SetTargetPointId(1);
    vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
    ARMATURE_CHECK(out);
    ARMATURE_CHECK(Dist(Read(out).At(2), { 2, 5, 1 }) < 1e-3);
    ARMATURE_CHECK(FieldValue(out, "IKReached") == 1);
  }
  // A second IK filter downstream replaces the field data of the first, and solves from the
  // pose the first one left.
  vtkNew<vtkCCDInverseKinematics> first;
  first->SetInputData(arm);
  first->SetEffector("hand");
  first->SetTarget(3, 3, 3);
  vtkNew<vtkTwoBoneInverseKinematics> second;
  second->SetInputConnection(first->GetOutputPort());
  second->SetEndJoint("hand");
  second->SetTarget(5, -2, 0);
  second->Update();
  vtkPolyData* out = second->GetOutput();
  ARMATURE_CHECK(out->GetFieldData()->GetArray("IKDistance")->GetNumberOfTuples() == 1);
  ARMATURE_CHECK(FieldValue(out, "IKIterations") == 1);
  ARMATURE_CHECK(Dist(Read(out).At(2), { 5, -2, 0 }) < 1e-9);
  return EXIT_SUCCESS;
}

int TestSofteningAndDamping()
{
  vtkSmartPointer<vtkPolyData> arm = SampleArm();
  const Pose before = Read(arm);
  // Softness s: a target beyond d_a = (1 - s) L stops at d_a + s L (1 - exp(-(l_g - d_a) / (s L)))
  // from the shoulder, in the target's direction.
  const double L = 7, s = 0.2, da = (1 - s) * L;
  for (double lg : { 3.0, 5.0, 6.0, 6.9, 9.0 })
  {
    const V3 dir{ 0.6, 0.0, 0.8 };
    const V3 t{ dir[0] * lg, dir[1] * lg, dir[2] * lg };
    vtkNew<vtkTwoBoneInverseKinematics> ik;
    ik->SetEndJoint("hand");
    ik->SetSoftness(s);
    ik->SetTarget(t[0], t[1], t[2]);
    vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
    ARMATURE_CHECK(out);
    const double expected = lg <= da ? lg : da + s * L * (1 - std::exp(-(lg - da) / (s * L)));
    const V3 hand = Read(out).At(2);
    ARMATURE_CHECK_NEAR(Norm(hand), expected, 1e-9);
    ARMATURE_CHECK_NEAR(Dot(hand, dir), expected, 1e-9);
    ARMATURE_CHECK(FieldValue(out, "IKReached") == (lg <= da ? 1 : 0));
  }
  // Damping: with MaximumStepAngle 5 degrees and one iteration, no joint turns by more.
  for (Kind kind : { CCD, FABRIK })
  {
    vtkSmartPointer<vtkInverseKinematicsBase> ik = MakeIK(kind, "hand", "upper_arm", 1);
    if (kind == CCD)
    {
      vtkCCDInverseKinematics::SafeDownCast(ik)->SetMaximumStepAngle(5);
    }
    else
    {
      vtkFABRIKInverseKinematics::SafeDownCast(ik)->SetMaximumStepAngle(5);
    }
    ik->SetTarget(-2, 5, 1);
    vtkSmartPointer<vtkPolyData> out = Solve(ik, arm);
    ARMATURE_CHECK(out);
    const Pose p = Read(out);
    double largest = 0;
    for (int j : { 0, 1 })
    {
      const M16 turn = Relative(before.Local[j], p.Local[j]);
      const double angle =
        std::acos(std::max(-1.0, std::min(1.0, (turn[0] + turn[5] + turn[10] - 1) / 2)));
      ARMATURE_CHECK(angle <= 5 * Pi / 180 + 1e-9);
      largest = std::max(largest, angle);
    }
    ARMATURE_CHECK(largest > 4 * Pi / 180); // it did turn
    ARMATURE_CHECK(FieldValue(out, "IKReached") == 0);
  }
  return EXIT_SUCCESS;
}

int TestLimitsNeverViolated()
{
  return LimitsNeverViolated(false) == EXIT_SUCCESS && LimitsNeverViolated(true) == EXIT_SUCCESS
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}

} // namespace

/// The chain's bend (the mean offset of the joints strictly between root and effector from
/// the root-effector line) and the pole's offset from that line, from world positions.
void BendAndPole(const Pose& p, int root, int effector, const V3& pole, V3& bend, V3& polePerp)
{
  const V3 a = p.At(root);
  const V3 line = Sub(p.At(effector), a);
  const double ll = Dot(line, line);
  auto perp = [&](const V3& v)
  {
    const double k = Dot(v, line) / ll;
    return V3{ v[0] - k * line[0], v[1] - k * line[1], v[2] - k * line[2] };
  };
  bend = { 0, 0, 0 };
  for (int j = p.Parents[static_cast<std::size_t>(effector)]; j != root;
       j = p.Parents[static_cast<std::size_t>(j)])
  {
    const V3 o = perp(Sub(p.At(j), a));
    bend = { bend[0] + o[0], bend[1] + o[1], bend[2] + o[2] };
  }
  polePerp = perp(Sub(pole, a));
}

int TestPoleTargets()
{
  std::mt19937 rng(23);
  for (Kind kind : { CCD, FABRIK })
  {
    int checked = 0;
    for (int trial = 0; trial < 30; ++trial)
    {
      double length = 0;
      Forest f = RandomChain(rng, 4, &length); // base, j0 (root) .. j4 (effector)
      vtkSmartPointer<vtkPolyData> s = MakeSkeleton(f);
      const V3 t = RandomReachable(f, 1, 4, 5, rng);
      const V3 u = RandomUnit(rng);
      const V3 pole{ 10 * u[0], 10 * u[1], 10 * u[2] };
      // The single goal's pole, and the same goal added with SetGoalPole: the same pose.
      vtkSmartPointer<vtkPolyData> outs[2];
      for (int added = 0; added < 2; ++added)
      {
        vtkSmartPointer<vtkInverseKinematicsBase> ik =
          MakeIK(kind, added ? nullptr : "j4", added ? nullptr : "j0", 500);
        auto* iterative = vtkIterativeInverseKinematics::SafeDownCast(ik);
        if (added)
        {
          iterative->SetGoalPole(
            iterative->AddGoal("j4", "j0", t[0], t[1], t[2]), pole[0], pole[1], pole[2]);
        }
        else
        {
          ik->SetTarget(t[0], t[1], t[2]);
          iterative->UsePoleOn();
          iterative->SetPole(pole[0], pole[1], pole[2]);
        }
        ik->SetTolerance(1e-6);
        outs[added] = Solve(ik, s);
        ARMATURE_CHECK(outs[added] && AllFinite(outs[added]));
      }
      ARMATURE_CHECK(Matrices(outs[0], "PoseLocal") == Matrices(outs[1], "PoseLocal"));
      const Pose p = Read(outs[0]);
      const double d = Dist(p.At(5), t);
      ARMATURE_CHECK_NEAR(FieldValue(outs[0], "IKDistance"), d, 1e-12);
      if (FieldValue(outs[0], "IKReached") != 1)
      {
        continue;
      }
      ARMATURE_CHECK(d <= 1e-6);
      V3 bend, polePerp;
      BendAndPole(p, 1, 5, pole, bend, polePerp);
      if (Norm(bend) < 1e-3 || Norm(polePerp) < 1e-3)
      {
        continue;
      }
      ARMATURE_CHECK(Dot(bend, polePerp) > 0);
      ARMATURE_CHECK(Norm(Cross(bend, polePerp)) <= 1e-7 * Norm(bend) * Norm(polePerp));
      ++checked;
    }
    std::cout << KindName(kind) << " pole: " << checked << "/30 checked\n";
    ARMATURE_CHECK(checked >= 20);
  }
  return EXIT_SUCCESS;
}

int TestInverseKinematicsFilters(int, char*[])
{
  int (*tests[])() = { TestSampleArm,
    TestTwoBoneClosedForm,
    TestReachedIsHonest,
    TestLimitsNeverViolated,
    TestUnreachableStretches,
    TestBoneLengthsAndDegenerate,
    TestSeveralGoals,
    TestChainSelection,
    TestSofteningAndDamping,
    TestPoleTargets };
  const char* names[] = { "SampleArm",
    "TwoBoneClosedForm",
    "ReachedIsHonest",
    "LimitsNeverViolated",
    "UnreachableStretches",
    "BoneLengthsAndDegenerate",
    "SeveralGoals",
    "ChainSelection",
    "SofteningAndDamping",
    "PoleTargets" };
  int failed = 0;
  for (std::size_t i = 0; i < sizeof(tests) / sizeof(tests[0]); ++i)
  {
    if (tests[i]() != EXIT_SUCCESS)
    {
      std::cerr << "FAILED: " << names[i] << "\n";
      ++failed;
    }
  }
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
