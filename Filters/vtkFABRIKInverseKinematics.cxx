#include "vtkFABRIKInverseKinematics.h"

#include "ArmatureIKIO.h"
#include "FABRIKSolver.h"

#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkFABRIKInverseKinematics);

struct vtkFABRIKInverseKinematics::vtkInternals
{
  std::vector<vtkProblem::GoalSpec> Added;
  std::vector<vtkProblem::GoalSpec> Specs;
  std::vector<armature::IKGoal> Goals;
  armature::FABRIKSolver Solver; // workspace reused across executions (time steps)
};

vtkFABRIKInverseKinematics::vtkFABRIKInverseKinematics()
  : Internals(new vtkInternals)
{
}

vtkFABRIKInverseKinematics::~vtkFABRIKInverseKinematics()
{
  this->SetEffector(nullptr);
  this->SetRoot(nullptr);
}

int vtkFABRIKInverseKinematics::AddGoal(const char* effector,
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
  this->Internals->Added.push_back(g);
  this->Modified();
  return static_cast<int>(this->Internals->Added.size()) - 1;
}

int vtkFABRIKInverseKinematics::AddGoalAtTargetPoint(const char* effector,
  const char* root,
  vtkIdType pointId)
{
  vtkProblem::GoalSpec g;
  g.Effector = effector ? effector : "";
  g.Root = root ? root : "";
  g.FromPort = true;
  g.PointId = pointId;
  this->Internals->Added.push_back(g);
  this->Modified();
  return static_cast<int>(this->Internals->Added.size()) - 1;
}

void vtkFABRIKInverseKinematics::RemoveAllGoals()
{
  if (!this->Internals->Added.empty())
  {
    this->Internals->Added.clear();
    this->Modified();
  }
}

int vtkFABRIKInverseKinematics::GetNumberOfGoals() const
{
  return static_cast<int>(this->Internals->Added.size());
}

bool vtkFABRIKInverseKinematics::Solve(vtkProblem& problem)
{
  vtkInternals& in = *this->Internals;
  in.Specs.clear();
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
    in.Specs.push_back(g);
  }
  in.Specs.insert(in.Specs.end(), in.Added.begin(), in.Added.end());
  if (!problem.ResolveGoals(in.Specs, in.Goals))
  {
    return false;
  }
  armature::FABRIKSolver& solver = in.Solver;
  solver.Skeleton = problem.View();
  solver.Goals = in.Goals;
  solver.Limits = problem.Limits;
  solver.Settings.MaxIterations = this->MaximumIterations;
  solver.Settings.Tolerance = this->Tolerance;
  solver.Settings.MaxStepAngle = this->MaximumStepAngle * (3.14159265358979323846 / 180.0);
  if (!solver.Run())
  {
    problem.Error = "FABRIK: " + solver.Validate();
    return false;
  }
  problem.Iterations = solver.Result.Iterations;
  return true;
}

void vtkFABRIKInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effector: " << (this->Effector ? this->Effector : "(none)") << "\n";
  os << indent << "Root: " << (this->Root ? this->Root : "(none)") << "\n";
  os << indent << "ChainLength: " << this->ChainLength << "\n";
  os << indent << "Goals added: " << this->Internals->Added.size() << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MaximumStepAngle: " << this->MaximumStepAngle << "\n";
}
