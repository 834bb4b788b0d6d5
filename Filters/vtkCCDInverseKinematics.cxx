// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCCDInverseKinematics.h"

#include "ArmatureIKIO.h"
#include "CCDSolver.h"

#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkCCDInverseKinematics);

struct vtkCCDInverseKinematics::vtkInternals
{
  armature::CCDSolver Solver; // workspace reused across executions (time steps)
};

vtkCCDInverseKinematics::vtkCCDInverseKinematics()
  : Internals(new vtkInternals)
{
  this->MaximumIterations = 200;
}

vtkCCDInverseKinematics::~vtkCCDInverseKinematics() = default;

bool vtkCCDInverseKinematics::Solve(vtkProblem& problem)
{
  if (!this->PrepareGoals(problem))
  {
    return false;
  }
  armature::CCDSolver& solver = this->Internals->Solver;
  problem.SetUp(solver);
  // The analytic finish solves the last two joints by the law of cosines and only then
  // clamps them to their limits, which stalls far more often than plain CCD steps against a
  // limit: use it only where those two joints are free.
  bool analytic = this->AnalyticFinish;
  const std::vector<armature::IKGoal>& goals = problem.Goals;
  for (std::size_t g = 0; analytic && !problem.Limits.empty() && g < goals.size(); ++g)
  {
    const std::vector<int>& parents = problem.Skeleton.Parents;
    int j = parents[static_cast<std::size_t>(goals[g].Effector)];
    for (int k = 0; k < 2 && j >= 0; ++k)
    {
      analytic =
        analytic && problem.Limits[static_cast<std::size_t>(j)].Kind == armature::JointLimit::None;
      j = j == goals[g].Root ? -1 : parents[static_cast<std::size_t>(j)];
    }
  }
  solver.AnalyticFinish = analytic;
  return problem.Run(solver, "CCD");
}

void vtkCCDInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AnalyticFinish: " << (this->AnalyticFinish ? "On" : "Off") << "\n";
}
