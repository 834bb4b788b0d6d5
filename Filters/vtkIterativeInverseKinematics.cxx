// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkIterativeInverseKinematics.h"

#include "ArmatureIKIO.h"

#include <vector>

// The goals added with AddGoal*, and the list solved (the single goal first), kept to be
// reused across executions (time steps).
struct vtkIterativeInverseKinematics::vtkGoalList
{
  std::vector<vtkProblem::GoalSpec> Added;
  std::vector<vtkProblem::GoalSpec> Specs;
};

vtkIterativeInverseKinematics::vtkIterativeInverseKinematics()
  : GoalList(new vtkGoalList)
{
}

vtkIterativeInverseKinematics::~vtkIterativeInverseKinematics()
{
  this->SetEffector(nullptr);
  this->SetRoot(nullptr);
}

int vtkIterativeInverseKinematics::AddGoal(const char* effector,
  const char* root,
  double x,
  double y,
  double z)
{
  vtkProblem::GoalSpec g;
  g.Effector = effector ? effector : "";
  g.Root = root ? root : "";
  g.Position[0] = x;
  g.Position[1] = y;
  g.Position[2] = z;
  this->GoalList->Added.push_back(g);
  this->Modified();
  return static_cast<int>(this->GoalList->Added.size()) - 1;
}

int vtkIterativeInverseKinematics::AddGoalAtTargetPoint(const char* effector,
  const char* root,
  vtkIdType pointId)
{
  vtkProblem::GoalSpec g;
  g.Effector = effector ? effector : "";
  g.Root = root ? root : "";
  g.FromPort = true;
  g.PointId = pointId;
  this->GoalList->Added.push_back(g);
  this->Modified();
  return static_cast<int>(this->GoalList->Added.size()) - 1;
}

int vtkIterativeInverseKinematics::AddGoalWithPole(const char* effector,
  const char* root,
  double x,
  double y,
  double z,
  int usePole,
  double px,
  double py,
  double pz)
{
  const int goal = this->AddGoal(effector, root, x, y, z);
  if (usePole)
  {
    this->SetGoalPole(goal, px, py, pz);
  }
  return goal;
}

void vtkIterativeInverseKinematics::RemoveAllGoals()
{
  if (!this->GoalList->Added.empty())
  {
    this->GoalList->Added.clear();
    this->Modified();
  }
}

void vtkIterativeInverseKinematics::SetGoalPole(int goal, double x, double y, double z)
{
  if (goal < 0 || goal >= this->GetNumberOfGoals())
  {
    return;
  }
  vtkProblem::GoalSpec& g = this->GoalList->Added[static_cast<std::size_t>(goal)];
  g.UsePole = true;
  g.Pole[0] = x;
  g.Pole[1] = y;
  g.Pole[2] = z;
  this->Modified();
}

void vtkIterativeInverseKinematics::RemoveGoalPole(int goal)
{
  if (goal >= 0 && goal < this->GetNumberOfGoals() &&
    this->GoalList->Added[static_cast<std::size_t>(goal)].UsePole)
  {
    this->GoalList->Added[static_cast<std::size_t>(goal)].UsePole = false;
    this->Modified();
  }
}

int vtkIterativeInverseKinematics::GetNumberOfGoals() const
{
  return static_cast<int>(this->GoalList->Added.size());
}

bool vtkIterativeInverseKinematics::PrepareGoals(vtkProblem& problem)
{
  std::vector<vtkProblem::GoalSpec>& specs = this->GoalList->Specs;
  specs.clear();
  if (this->Effector && *this->Effector)
  {
    vtkProblem::GoalSpec g;
    g.Effector = this->Effector;
    g.Root = this->Root ? this->Root : "";
    g.ChainLength = this->ChainLength;
    g.FromPort = problem.Targets != nullptr;
    g.PointId = this->TargetPointId;
    g.Position[0] = this->Target[0];
    g.Position[1] = this->Target[1];
    g.Position[2] = this->Target[2];
    g.UsePole = this->UsePole;
    g.Pole[0] = this->Pole[0];
    g.Pole[1] = this->Pole[1];
    g.Pole[2] = this->Pole[2];
    specs.push_back(g);
  }
  specs.insert(specs.end(), this->GoalList->Added.begin(), this->GoalList->Added.end());
  problem.Settings.MaxIterations = this->MaximumIterations;
  problem.Settings.Tolerance = this->Tolerance;
  problem.Settings.MaxStepAngle = this->MaximumStepAngle * (3.14159265358979323846 / 180.0);
  return problem.ResolveGoals(specs);
}

void vtkIterativeInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effector: " << (this->Effector ? this->Effector : "(none)") << "\n";
  os << indent << "Root: " << (this->Root ? this->Root : "(none)") << "\n";
  os << indent << "ChainLength: " << this->ChainLength << "\n";
  os << indent << "UsePole: " << (this->UsePole ? "On" : "Off") << "\n";
  os << indent << "Pole: (" << this->Pole[0] << ", " << this->Pole[1] << ", " << this->Pole[2]
     << ")\n";
  os << indent << "Goals added: " << this->GoalList->Added.size() << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MaximumStepAngle: " << this->MaximumStepAngle << "\n";
}
