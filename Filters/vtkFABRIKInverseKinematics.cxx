// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFABRIKInverseKinematics.h"

#include "ArmatureIKIO.h"
#include "FABRIKSolver.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkFABRIKInverseKinematics);

struct vtkFABRIKInverseKinematics::vtkInternals
{
  armature::FABRIKSolver Solver; // workspace reused across executions (time steps)
};

vtkFABRIKInverseKinematics::vtkFABRIKInverseKinematics()
  : Internals(new vtkInternals)
{
}

vtkFABRIKInverseKinematics::~vtkFABRIKInverseKinematics() = default;

bool vtkFABRIKInverseKinematics::Solve(vtkProblem& problem)
{
  if (!this->PrepareGoals(problem))
  {
    return false;
  }
  armature::FABRIKSolver& solver = this->Internals->Solver;
  problem.SetUp(solver);
  return problem.Run(solver, "FABRIK");
}

void vtkFABRIKInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
