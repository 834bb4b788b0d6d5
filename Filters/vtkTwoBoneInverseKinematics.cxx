// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTwoBoneInverseKinematics.h"

#include "ArmatureIKIO.h"
#include "TwoBoneSolver.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkTwoBoneInverseKinematics);

vtkTwoBoneInverseKinematics::vtkTwoBoneInverseKinematics() = default;

vtkTwoBoneInverseKinematics::~vtkTwoBoneInverseKinematics()
{
  this->SetUpperJoint(nullptr);
  this->SetMiddleJoint(nullptr);
  this->SetEndJoint(nullptr);
}

bool vtkTwoBoneInverseKinematics::Solve(vtkProblem& problem)
{
  const armature::Skeleton& s = problem.Skeleton;
  const int end = problem.FindJoint(this->EndJoint, "end");
  if (end < 0)
  {
    return false;
  }
  auto parentOf = [&](int joint, const char* role, int& out) -> bool
  {
    out = s.Parents[static_cast<std::size_t>(joint)];
    if (out < 0)
    {
      problem.Error = std::string("no ") + role + " joint given, and '" +
        s.Names[static_cast<std::size_t>(joint)] + "' is a root joint (it has no parent to use)";
      return false;
    }
    return true;
  };
  int middle = -1;
  if (this->MiddleJoint && *this->MiddleJoint)
  {
    middle = problem.FindJoint(this->MiddleJoint, "middle");
    if (middle < 0)
    {
      return false;
    }
  }
  else if (!parentOf(end, "middle", middle))
  {
    return false;
  }
  int upper = -1;
  if (this->UpperJoint && *this->UpperJoint)
  {
    upper = problem.FindJoint(this->UpperJoint, "upper");
    if (upper < 0)
    {
      return false;
    }
  }
  else if (!parentOf(middle, "upper", upper))
  {
    return false;
  }
  if (s.Parents[static_cast<std::size_t>(end)] != middle)
  {
    problem.Error = "end joint '" + s.Names[static_cast<std::size_t>(end)] +
      "' is not a child of the middle joint '" + s.Names[static_cast<std::size_t>(middle)] + "'";
    return false;
  }
  if (s.Parents[static_cast<std::size_t>(middle)] != upper)
  {
    problem.Error = "middle joint '" + s.Names[static_cast<std::size_t>(middle)] +
      "' is not a child of the upper joint '" + s.Names[static_cast<std::size_t>(upper)] + "'";
    return false;
  }
  armature::Vec3 target;
  if (!problem.Target(problem.Targets != nullptr, this->TargetPointId, this->Target, target))
  {
    return false;
  }
  if (this->UsePole &&
    !(std::isfinite(this->Pole[0]) && std::isfinite(this->Pole[1]) && std::isfinite(this->Pole[2])))
  {
    problem.Error = "the pole is not finite";
    return false;
  }

  armature::TwoBoneSolver solver;
  solver.Skeleton = problem.View();
  solver.Upper = upper;
  solver.Middle = middle;
  solver.End = end;
  solver.Target = target;
  solver.UsePole = this->UsePole;
  solver.Pole = armature::Vec3(this->Pole[0], this->Pole[1], this->Pole[2]);
  solver.Softness = this->Softness;
  solver.Limits = problem.Limits;
  solver.Settings.Tolerance = this->Tolerance;
  if (!solver.Run())
  {
    problem.Error = "two-bone: " + solver.Validate();
    return false;
  }
  problem.Effectors.assign(1, end);
  problem.GoalTargets.assign(1, target);
  problem.Iterations = solver.Result.Iterations;
  return true;
}

void vtkTwoBoneInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UpperJoint: " << (this->UpperJoint ? this->UpperJoint : "(parent of middle)")
     << "\n";
  os << indent << "MiddleJoint: " << (this->MiddleJoint ? this->MiddleJoint : "(parent of end)")
     << "\n";
  os << indent << "EndJoint: " << (this->EndJoint ? this->EndJoint : "(none)") << "\n";
  os << indent << "UsePole: " << (this->UsePole ? "On" : "Off") << "\n";
  os << indent << "Pole: (" << this->Pole[0] << ", " << this->Pole[1] << ", " << this->Pole[2]
     << ")\n";
  os << indent << "Softness: " << this->Softness << "\n";
}
