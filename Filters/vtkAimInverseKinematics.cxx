// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkAimInverseKinematics.h"

#include "AimSolver.h"
#include "ArmatureIKIO.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkAimInverseKinematics);

vtkAimInverseKinematics::~vtkAimInverseKinematics()
{
  this->SetAimJoint(nullptr);
}

bool vtkAimInverseKinematics::Solve(vtkProblem& problem)
{
  const int joint = problem.FindJoint(this->AimJoint, "aim");
  if (joint < 0)
  {
    return false;
  }
  armature::Vec3 target;
  if (!problem.Target(problem.Targets != nullptr, this->TargetPointId, this->Target, target))
  {
    return false;
  }
  armature::AimSolver solver;
  solver.Skeleton = problem.View();
  solver.Joint = joint;
  solver.Forward = armature::Vec3(this->ForwardAxis[0], this->ForwardAxis[1], this->ForwardAxis[2]);
  solver.Up = armature::Vec3(this->UpAxis[0], this->UpAxis[1], this->UpAxis[2]);
  solver.UsePole = this->UsePole;
  solver.Pole = armature::Vec3(this->Pole[0], this->Pole[1], this->Pole[2]);
  solver.Target = target;
  solver.Weight = this->Weight;
  solver.ChainLength = this->ChainLength;
  solver.Limits = problem.Limits;
  if (!solver.Run())
  {
    problem.Error = "aim: " + solver.Validate();
    return false;
  }
  if (solver.Result.Degenerate)
  {
    vtkWarningMacro("the target is at joint '" << this->AimJoint
                                               << "''s own origin: nothing to aim at, the pose "
                                                  "is unchanged");
  }
  problem.Effectors.assign(1, joint);
  problem.GoalTargets.assign(1, target);
  problem.GoalAxes.assign(1, solver.Forward);
  problem.Iterations = 1;
  return true;
}

void vtkAimInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AimJoint: " << (this->AimJoint ? this->AimJoint : "(none)") << "\n";
  os << indent << "ForwardAxis: (" << this->ForwardAxis[0] << ", " << this->ForwardAxis[1] << ", "
     << this->ForwardAxis[2] << ")\n";
  os << indent << "UpAxis: (" << this->UpAxis[0] << ", " << this->UpAxis[1] << ", "
     << this->UpAxis[2] << ")\n";
  os << indent << "UsePole: " << (this->UsePole ? "On" : "Off") << "\n";
  os << indent << "Pole: (" << this->Pole[0] << ", " << this->Pole[1] << ", " << this->Pole[2]
     << ")\n";
  os << indent << "Weight: " << this->Weight << "\n";
  os << indent << "ChainLength: " << this->ChainLength << "\n";
}
