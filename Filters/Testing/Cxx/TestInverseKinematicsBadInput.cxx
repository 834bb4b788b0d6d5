// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to the IK filters: each case is one error naming the problem, no output, and the
// filter works again once the input is fixed. Covers joint names, chains, targets (NaN,
// port 1 missing, point ids), the limit arrays of the data contract (type, axis, angles,
// shapes), two-bone joint relationships and invalid skeletons.
#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkIterativeInverseKinematics.h"
#include "vtkTwoBoneInverseKinematics.h"

#include "vtkSkeletonBuilder.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

using namespace armature_test;

namespace
{

vtkSmartPointer<vtkPolyData> Arm()
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  arm->AddJoint("thumb", "forearm", 2.5, 0.5, 0);
  arm->Update();
  auto s = vtkSmartPointer<vtkPolyData>::New();
  s->DeepCopy(arm->GetOutput());
  return s;
}

/// Limit arrays with one joint's entries replaced.
void AddLimits(vtkPolyData* s,
  double type,
  const double axis[3],
  const double angles[3],
  int joint = 1)
{
  vtkNew<vtkDoubleArray> t;
  t->SetName("LimitType");
  vtkNew<vtkDoubleArray> a;
  a->SetName("LimitAxis");
  a->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> g;
  g->SetName("LimitAngles");
  g->SetNumberOfComponents(3);
  for (vtkIdType j = 0; j < s->GetNumberOfPoints(); ++j)
  {
    const double zero[3] = { 0, 0, 1 };
    const double none[3] = { 0, 0, 0 };
    t->InsertNextValue(j == joint ? type : 0);
    a->InsertNextTuple(j == joint ? axis : zero);
    g->InsertNextTuple(j == joint ? angles : none);
  }
  // LimitType must be an integer array: convert.
  vtkNew<vtkIntArray> ti;
  ti->SetName("LimitType");
  for (vtkIdType j = 0; j < t->GetNumberOfTuples(); ++j)
  {
    ti->InsertNextValue(static_cast<int>(t->GetValue(j)));
  }
  s->GetPointData()->AddArray(ti);
  s->GetPointData()->AddArray(a);
  s->GetPointData()->AddArray(g);
}

/// Runs ik on input, expects an error containing `what` and an empty output; returns 0 on
/// success.
int ExpectError(vtkInverseKinematicsBase* ik,
  vtkPolyData* input,
  const std::string& what,
  const char* label)
{
  vtkNew<ErrorObserver> errors;
  errors->Observe(ik);
  ik->SetInputData(input);
  ik->Update();
  if (!errors->HasError(what))
  {
    std::cerr << label << ": expected an error containing '" << what << "', got '" << errors->Errors
              << "'\n";
    return 1;
  }
  if (ik->GetOutput()->GetNumberOfPoints() != 0)
  {
    std::cerr << label << ": output not empty after an error\n";
    return 1;
  }
  return 0;
}

int ExpectSuccess(vtkInverseKinematicsBase* ik, vtkPolyData* input, const char* label)
{
  vtkNew<ErrorObserver> errors;
  errors->Observe(ik);
  ik->SetInputData(input);
  ik->Update();
  if (!errors->Errors.empty() ||
    ik->GetOutput()->GetNumberOfPoints() != input->GetNumberOfPoints() ||
    !ik->GetOutput()->GetFieldData()->GetArray("IKReached"))
  {
    std::cerr << label << ": expected success, got '" << errors->Errors << "'\n";
    return 1;
  }
  return 0;
}

} // namespace

int TestInverseKinematicsBadInput(int, char*[])
{
  int failures = 0;
  vtkSmartPointer<vtkPolyData> arm = Arm();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // CCD and FABRIK share the goal API: run every goal case on both.
  for (int which = 0; which < 2; ++which)
  {
    auto make = [which]() -> vtkSmartPointer<vtkInverseKinematicsBase>
    {
      if (which == 0)
      {
        return vtkSmartPointer<vtkCCDInverseKinematics>::New();
      }
      return vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
    };
    auto setGoal =
      [which](vtkInverseKinematicsBase* ik, const char* effector, const char* root, int length)
    {
      if (which == 0)
      {
        auto* c = vtkCCDInverseKinematics::SafeDownCast(ik);
        c->SetEffector(effector);
        c->SetRoot(root);
        c->SetChainLength(length);
      }
      else
      {
        auto* f = vtkFABRIKInverseKinematics::SafeDownCast(ik);
        f->SetEffector(effector);
        f->SetRoot(root);
        f->SetChainLength(length);
      }
    };
    const char* label = which == 0 ? "CCD" : "FABRIK";

    vtkSmartPointer<vtkInverseKinematicsBase> ik = make();
    failures += ExpectError(ik, arm, "no goal", label);
    setGoal(ik, "wrist", nullptr, 0);
    failures += ExpectError(ik, arm, "effector joint 'wrist' is not in the skeleton", label);
    setGoal(ik, "upper_arm", nullptr, 0);
    failures += ExpectError(ik, arm, "effector 'upper_arm' is a root joint", label);
    setGoal(ik, "hand", "thumb", 0);
    failures +=
      ExpectError(ik, arm, "chain root 'thumb' is not an ancestor of the effector 'hand'", label);
    setGoal(ik, "hand", "hand", 0);
    failures += ExpectError(ik, arm, "is not an ancestor", label);
    setGoal(ik, "hand", "shoulder", 0);
    failures += ExpectError(ik, arm, "chain root joint 'shoulder' is not in the skeleton", label);
    setGoal(ik, "hand", nullptr, 3);
    failures += ExpectError(ik, arm, "chain length 3 exceeds the 2 ancestor joint(s)", label);
    setGoal(ik, "hand", nullptr, 2);
    ik->SetTarget(nan, 0, 0);
    failures += ExpectError(ik, arm, "target position is not finite", label);
    ik->SetTarget(3, 3, 0);
    auto* iterative = vtkIterativeInverseKinematics::SafeDownCast(ik);
    iterative->UsePoleOn();
    iterative->SetPole(0, nan, 0);
    failures += ExpectError(ik, arm, "the pole is not finite", label);
    iterative->SetPole(0, 5, 0);
    failures += ExpectSuccess(ik, arm, label);
    iterative->UsePoleOff();
    iterative->AddGoal("forearm", nullptr, 2, 2, 0);
    iterative->SetGoalPole(0, std::numeric_limits<double>::infinity(), 0, 0);
    failures += ExpectError(ik, arm, "goal 1: the pole is not finite", label);
    iterative->RemoveGoalPole(0);
    iterative->RemoveAllGoals();
    failures += ExpectSuccess(ik, arm, label);

    // Targets from port 1.
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkPoints> none;
    empty->SetPoints(none);
    ik->SetTargetData(empty);
    failures +=
      ExpectError(ik, arm, "target point id 0 is out of range: the target has 0 point(s)", label);
    vtkNew<vtkPolyData> target;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(3, 3, 0);
    points->InsertNextPoint(nan, 0, 0);
    target->SetPoints(points);
    ik->SetTargetData(target);
    ik->SetTargetPointId(2);
    failures +=
      ExpectError(ik, arm, "target point id 2 is out of range: the target has 2 point(s)", label);
    ik->SetTargetPointId(1);
    failures += ExpectError(ik, arm, "target point 1 is not finite", label);
    ik->SetTargetPointId(0);
    failures += ExpectSuccess(ik, arm, label);
    // A target that is not a point set: an error naming it, and an empty output.
    vtkNew<vtkImageData> image;
    image->SetDimensions(1, 1, 1);
    ik->SetTargetData(image);
    failures += ExpectError(
      ik, arm, "the target (port 1) is a vtkImageData, but a vtkPointSet is required", label);
    ik->SetTargetData(nullptr);

    // Added goals: numbered in the message; from port 1 without a connection.
    vtkSmartPointer<vtkInverseKinematicsBase> multi = make();
    if (which == 0)
    {
      auto* c = vtkCCDInverseKinematics::SafeDownCast(multi);
      c->AddGoal("hand", "upper_arm", 3, 3, 0);
      c->AddGoal("nail", "forearm", 3, 3, 0);
    }
    else
    {
      auto* f = vtkFABRIKInverseKinematics::SafeDownCast(multi);
      f->AddGoal("hand", "upper_arm", 3, 3, 0);
      f->AddGoal("nail", "forearm", 3, 3, 0);
    }
    failures +=
      ExpectError(multi, arm, "goal 1: effector joint 'nail' is not in the skeleton", label);
    if (which == 0)
    {
      auto* c = vtkCCDInverseKinematics::SafeDownCast(multi);
      c->RemoveAllGoals();
      c->AddGoal("hand", "upper_arm", 3, 3, 0);
      c->AddGoalAtTargetPoint("thumb", "upper_arm", 0);
    }
    else
    {
      auto* f = vtkFABRIKInverseKinematics::SafeDownCast(multi);
      f->RemoveAllGoals();
      f->AddGoal("hand", "upper_arm", 3, 3, 0);
      f->AddGoalAtTargetPoint("thumb", "upper_arm", 0);
    }
    failures += ExpectError(multi, arm, "goal 1: a goal takes its target from port 1", label);
    multi->SetTargetData(target);
    failures += ExpectSuccess(multi, arm, label);
  }

  // Two-bone: joint relationships and targets.
  {
    vtkNew<vtkTwoBoneInverseKinematics> ik;
    failures += ExpectError(ik, arm, "no end joint given", "two-bone");
    ik->SetEndJoint("upper_arm");
    failures +=
      ExpectError(ik, arm, "no middle joint given, and 'upper_arm' is a root joint", "two-bone");
    ik->SetEndJoint("forearm");
    failures +=
      ExpectError(ik, arm, "no upper joint given, and 'upper_arm' is a root joint", "two-bone");
    ik->SetEndJoint("hand");
    ik->SetMiddleJoint("thumb");
    failures += ExpectError(
      ik, arm, "end joint 'hand' is not a child of the middle joint 'thumb'", "two-bone");
    ik->SetMiddleJoint("forearm");
    ik->SetUpperJoint("thumb");
    failures += ExpectError(
      ik, arm, "middle joint 'forearm' is not a child of the upper joint 'thumb'", "two-bone");
    ik->SetUpperJoint("elbow");
    failures += ExpectError(ik, arm, "upper joint 'elbow' is not in the skeleton", "two-bone");
    ik->SetUpperJoint(nullptr);
    ik->SetTarget(0, nan, 0);
    failures += ExpectError(ik, arm, "target position is not finite", "two-bone");
    ik->SetTarget(2, 2, 0);
    ik->UsePoleOn();
    ik->SetPole(0, 0, std::numeric_limits<double>::infinity());
    failures += ExpectError(ik, arm, "the pole is not finite", "two-bone");
    ik->SetPole(0, 5, 0);
    failures += ExpectSuccess(ik, arm, "two-bone");
  }

  // Joint limit arrays (the data contract's validation), for every solver.
  struct LimitCase
  {
    double Type;
    double Axis[3];
    double Angles[3];
    const char* What;
  };
  const LimitCase cases[] = {
    { 3,
      { 0, 0, 1 },
      { 0, 90, 0 },
      "invalid joint limits: LimitType of joint 1 ('forearm') is 3 (expected 0 none, 1 hinge or 2 "
      "cone)" },
    { -1, { 0, 0, 1 }, { 0, 90, 0 }, "LimitType of joint 1 ('forearm') is -1" },
    { 1,
      { 0, 0, 0 },
      { 0, 90, 0 },
      "LimitAxis of joint 1 ('forearm') is (0, 0, 0): it must be finite and non-zero" },
    { 1, { nan, 0, 1 }, { 0, 90, 0 }, "LimitAxis of joint 1 ('forearm')" },
    { 1,
      { 0, 0, 1 },
      { 90, 0, 0 },
      "LimitAngles of joint 1 ('forearm'): hinge minimum 90 exceeds maximum 0" },
    { 1,
      { 0, 0, 1 },
      { -200, 0, 0 },
      "LimitAngles of joint 1 ('forearm'): hinge angles (-200, 0) must be finite degrees in [-180, "
      "180]" },
    { 1, { 0, 0, 1 }, { 0, nan, 0 }, "hinge angles" },
    { 2,
      { 1, 0, 0 },
      { 190, -10, 10 },
      "LimitAngles of joint 1 ('forearm'): cone half-angle 190 must be finite degrees in [0, "
      "180]" },
    { 2, { 1, 0, 0 }, { -5, -10, 10 }, "cone half-angle -5" },
    { 2,
      { 1, 0, 0 },
      { 45, 10, -10 },
      "LimitAngles of joint 1 ('forearm'): twist minimum 10 exceeds maximum -10" },
    { 2,
      { 1, 0, 0 },
      { 45, -10, 400 },
      "LimitAngles of joint 1 ('forearm'): twist angles (-10, 400) must be finite degrees in "
      "[-180, 180]" },
  };
  for (int solver = 0; solver < 3; ++solver)
  {
    for (const LimitCase& c : cases)
    {
      vtkSmartPointer<vtkInverseKinematicsBase> ik;
      if (solver == 0)
      {
        auto ccd = vtkSmartPointer<vtkCCDInverseKinematics>::New();
        ccd->SetEffector("hand");
        ik = ccd;
      }
      else if (solver == 1)
      {
        auto fabrik = vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
        fabrik->SetEffector("hand");
        ik = fabrik;
      }
      else
      {
        auto twoBone = vtkSmartPointer<vtkTwoBoneInverseKinematics>::New();
        twoBone->SetEndJoint("hand");
        ik = twoBone;
      }
      ik->SetTarget(3, 3, 0);
      vtkSmartPointer<vtkPolyData> s = Arm();
      AddLimits(s, c.Type, c.Axis, c.Angles);
      failures += ExpectError(ik, s, c.What, "limits");
      // Limits off: the same skeleton solves.
      ik->UseJointLimitsOff();
      failures += ExpectSuccess(ik, s, "limits off");
    }
  }
  // Shapes of the limit arrays.
  {
    vtkNew<vtkCCDInverseKinematics> ik;
    ik->SetEffector("hand");
    ik->SetTarget(3, 3, 0);
    const double axis[3] = { 0, 0, 1 }, angles[3] = { 0, 90, 0 };

    vtkSmartPointer<vtkPolyData> s = Arm();
    AddLimits(s, 1, axis, angles);
    s->GetPointData()->RemoveArray("LimitAngles");
    failures += ExpectError(ik,
      s,
      "LimitType of joint 1 ('forearm') is 1 but the skeleton has no LimitAngles point array",
      "shape");

    s = Arm();
    AddLimits(s, 1, axis, angles);
    s->GetPointData()->RemoveArray("LimitType");
    failures +=
      ExpectError(ik, s, "the skeleton has LimitAxis but no LimitType point array", "shape");

    s = Arm();
    AddLimits(s, 1, axis, angles);
    vtkNew<vtkDoubleArray> realType;
    realType->SetName("LimitType");
    realType->SetNumberOfTuples(4);
    realType->Fill(0);
    s->GetPointData()->AddArray(realType);
    failures += ExpectError(ik, s, "LimitType must be an integer array", "shape");

    s = Arm();
    AddLimits(s, 1, axis, angles);
    vtkNew<vtkDoubleArray> flat;
    flat->SetName("LimitAxis");
    flat->SetNumberOfComponents(2);
    flat->SetNumberOfTuples(4);
    flat->Fill(1);
    s->GetPointData()->AddArray(flat);
    failures += ExpectError(ik, s, "LimitAxis must have 3 components, not 2", "shape");

    s = Arm();
    AddLimits(s, 1, axis, angles);
    vtkNew<vtkDoubleArray> shortAngles;
    shortAngles->SetName("LimitAngles");
    shortAngles->SetNumberOfComponents(3);
    shortAngles->SetNumberOfTuples(2);
    shortAngles->Fill(0);
    s->GetPointData()->AddArray(shortAngles);
    failures += ExpectError(ik, s, "LimitAngles has 2 tuples for 4 joints", "shape");

    // All-zero types: no limits, no other array needed.
    s = Arm();
    AddLimits(s, 0, axis, angles);
    s->GetPointData()->RemoveArray("LimitAxis");
    s->GetPointData()->RemoveArray("LimitAngles");
    failures += ExpectSuccess(ik, s, "no limits");
  }

  // Invalid skeletons and a target of the wrong type.
  {
    vtkNew<vtkFABRIKInverseKinematics> ik;
    ik->SetEffector("hand");
    vtkSmartPointer<vtkPolyData> s = Arm();
    s->GetPointData()->RemoveArray("JointParent");
    failures += ExpectError(
      ik, s, "invalid skeleton: the skeleton has no JointParent point array", "skeleton");
    vtkNew<vtkPolyData> nothing;
    failures +=
      ExpectError(ik, nothing, "invalid skeleton: the skeleton has no joints", "skeleton");
    s = Arm();
    vtkDataArray* pose = s->GetPointData()->GetArray("PoseLocal");
    pose->SetComponent(1, 3, nan);
    failures +=
      ExpectError(ik, s, "invalid skeleton: PoseLocal of joint 1 ('forearm')", "skeleton");
    failures += ExpectSuccess(ik, arm, "skeleton fixed");
  }

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
