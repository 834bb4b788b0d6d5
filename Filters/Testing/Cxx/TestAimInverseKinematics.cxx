// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkAimInverseKinematics: a head on a neck looks at a target (parameter and port-1 point over
// time), the pole orients its up axis, a spine chain shares the turn, IKDistance measures how
// far the aim line misses, and bad input (no joint, zero axis, target at the joint) is reported.
#include "vtkAimInverseKinematics.h"
#include "vtkSkeletonBuilder.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>

using namespace armature_test;

namespace
{
// The world direction of axis `a` of joint j (from the output's PoseWorld, row-major).
void AxisOf(vtkPolyData* s, vtkIdType j, const double a[3], double out[3])
{
  double m[16];
  s->GetPointData()->GetArray("PoseWorld")->GetTuple(j, m);
  for (int r = 0; r < 3; ++r)
  {
    out[r] = m[4 * r] * a[0] + m[4 * r + 1] * a[1] + m[4 * r + 2] * a[2];
  }
}

double AngleTo(vtkPolyData* s, vtkIdType j, const double axis[3], const double target[3])
{
  double f[3], o[3];
  AxisOf(s, j, axis, f);
  s->GetPoint(j, o);
  const double d[3] = { target[0] - o[0], target[1] - o[1], target[2] - o[2] };
  const double c[3] = {
    f[1] * d[2] - f[2] * d[1], f[2] * d[0] - f[0] * d[2], f[0] * d[1] - f[1] * d[0]
  };
  return std::atan2(
    std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), f[0] * d[0] + f[1] * d[1] + f[2] * d[2]);
}
} // namespace

int TestAimInverseKinematics(int, char*[])
{
  vtkNew<vtkSkeletonBuilder> body;
  body->AddJoint("hips", nullptr, 0, 1, 0);
  body->AddJoint("spine", "hips", 0, 0.5, 0);
  body->AddJoint("chest", "spine", 0, 0.5, 0);
  body->AddJoint("neck", "chest", 0, 0.4, 0);
  body->AddJoint("head", "neck", 0, 0.2, 0);

  vtkNew<vtkAimInverseKinematics> look;
  look->SetInputConnection(body->GetOutputPort());
  look->SetAimJoint("head");
  const double forward[3] = { 0, 0, 1 };
  const double target[3] = { 3, 2.5, 1 };
  look->SetTarget(target[0], target[1], target[2]);
  look->Update();
  vtkPolyData* out = look->GetOutput();
  ARMATURE_CHECK(AngleTo(out, 4, forward, target) < 1e-9);
  ARMATURE_CHECK(look->GetReached());
  ARMATURE_CHECK(out->GetFieldData()->GetArray("IKDistance")->GetTuple1(0) < 1e-9);
  // Only the head turned: the neck and below keep the builder's rest.
  double m[16];
  out->GetPointData()->GetArray("PoseLocal")->GetTuple(3, m);
  ARMATURE_CHECK(m[0] == 1 && m[5] == 1 && m[10] == 1 && m[7] == 0.4);

  // The pole: the head's up axis in the plane of head, target and pole (above the target).
  look->UsePoleOn();
  look->SetPole(3, 10, 1);
  look->Update();
  out = look->GetOutput();
  {
    double up[3], o[3];
    const double y[3] = { 0, 1, 0 };
    AxisOf(out, 4, y, up);
    out->GetPoint(4, o);
    const double d[3] = { target[0] - o[0], target[1] - o[1], target[2] - o[2] };
    const double p[3] = { 3 - o[0], 10 - o[1], 1 - o[2] };
    const double n[3] = {
      d[1] * p[2] - d[2] * p[1], d[2] * p[0] - d[0] * p[2], d[0] * p[1] - d[1] * p[0]
    };
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    ARMATURE_CHECK_NEAR((up[0] * n[0] + up[1] * n[1] + up[2] * n[2]) / nn, 0.0, 1e-9);
    ARMATURE_CHECK(up[1] > 0.0);
    ARMATURE_CHECK(AngleTo(out, 4, forward, target) < 1e-9);
  }
  look->UsePoleOff();

  // A chain of 4: the spine, chest and neck share the turn, the head still aims exactly.
  look->SetChainLength(4);
  look->Update();
  out = look->GetOutput();
  ARMATURE_CHECK(AngleTo(out, 4, forward, target) < 1e-9);
  out->GetPointData()->GetArray("PoseLocal")->GetTuple(1, m);
  ARMATURE_CHECK(m[0] < 1.0 - 1e-3); // the spine turned
  out->GetPointData()->GetArray("PoseLocal")->GetTuple(0, m);
  ARMATURE_CHECK(m[0] == 1.0); // the hips did not
  look->SetChainLength(1);

  // Half weight: the aim line misses, and IKDistance says by how much.
  look->SetWeight(0.5);
  look->Update();
  ARMATURE_CHECK(!look->GetReached());
  ARMATURE_CHECK(look->GetDistance() > 0.1);
  look->SetWeight(1.0);

  // The target from port 1: a point set's point 1.
  vtkNew<vtkPolyData> targets;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(-2, 1, -3);
  targets->SetPoints(points);
  look->SetTargetData(targets);
  look->SetTargetPointId(1);
  look->Update();
  const double second[3] = { -2, 1, -3 };
  ARMATURE_CHECK(AngleTo(look->GetOutput(), 4, forward, second) < 1e-9);

  // Bad input.
  vtkNew<ErrorObserver> errors;
  errors->Observe(look);
  look->SetForwardAxis(0, 0, 0);
  look->Update();
  ARMATURE_CHECK(errors->HasError("forward axis must be a finite, non-zero vector"));
  ARMATURE_CHECK(look->GetOutput()->GetNumberOfPoints() == 0);
  look->SetForwardAxis(0, 0, 1);
  look->SetAimJoint("skull");
  look->Update();
  ARMATURE_CHECK(errors->HasError("'skull'"));
  look->SetAimJoint("head");
  points->SetPoint(1, 0, 2.6, 0); // the head's own origin
  points->Modified();
  targets->Modified();
  errors->Clear();
  look->Update();
  ARMATURE_CHECK(errors->Warnings.find("nothing to aim at") != std::string::npos);
  look->GetOutput()->GetPointData()->GetArray("PoseLocal")->GetTuple(4, m);
  ARMATURE_CHECK(m[0] == 1 && m[5] == 1 && m[10] == 1);
  return EXIT_SUCCESS;
}
