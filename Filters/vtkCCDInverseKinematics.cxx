#include "vtkCCDInverseKinematics.h"

#include "ArmatureIKIO.h"
#include "CCDSolver.h"

#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkCCDInverseKinematics);

struct vtkCCDInverseKinematics::vtkInternals
{
  std::vector<vtkProblem::GoalSpec> Added;
  std::vector<vtkProblem::GoalSpec> Specs;
  std::vector<armature::IKGoal> Goals;
  armature::CCDSolver Solver; // workspace reused across executions (time steps)
};

vtkCCDInverseKinematics::vtkCCDInverseKinematics()
  : Internals(new vtkInternals)
{
}

vtkCCDInverseKinematics::~vtkCCDInverseKinematics()
{
  this->SetEffector(nullptr);
  this->SetRoot(nullptr);
}

int vtkCCDInverseKinematics::AddGoal(const char* effector,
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

int vtkCCDInverseKinematics::AddGoalAtTargetPoint(const char* effector,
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

void vtkCCDInverseKinematics::RemoveAllGoals()
{
  if (!this->Internals->Added.empty())
  {
    this->Internals->Added.clear();
    this->Modified();
  }
}

int vtkCCDInverseKinematics::GetNumberOfGoals() const
{
  return static_cast<int>(this->Internals->Added.size());
}

bool vtkCCDInverseKinematics::Solve(vtkProblem& problem)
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
  armature::CCDSolver& solver = in.Solver;
  solver.Skeleton = problem.View();
  solver.Goals = in.Goals;
  solver.Limits = problem.Limits;
  solver.Settings.MaxIterations = this->MaximumIterations;
  solver.Settings.Tolerance = this->Tolerance;
  solver.Settings.MaxStepAngle = this->MaximumStepAngle * (3.14159265358979323846 / 180.0);
  // The analytic finish solves the last two joints by the law of cosines and only then
  // clamps them to their limits, which stalls far more often than plain CCD steps against a
  // limit: use it only where those two joints are free.
  bool analytic = this->AnalyticFinish;
  for (std::size_t g = 0; analytic && !problem.Limits.empty() && g < in.Goals.size(); ++g)
  {
    const std::vector<int>& parents = problem.Skeleton.Parents;
    int j = parents[static_cast<std::size_t>(in.Goals[g].Effector)];
    for (int k = 0; k < 2 && j >= 0; ++k)
    {
      analytic =
        analytic && problem.Limits[static_cast<std::size_t>(j)].Kind == armature::JointLimit::None;
      j = j == in.Goals[g].Root ? -1 : parents[static_cast<std::size_t>(j)];
    }
  }
  solver.AnalyticFinish = analytic;
  if (!solver.Run())
  {
    problem.Error = "CCD: " + solver.Validate();
    return false;
  }
  problem.Iterations = solver.Result.Iterations;
  return true;
}

void vtkCCDInverseKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Effector: " << (this->Effector ? this->Effector : "(none)") << "\n";
  os << indent << "Root: " << (this->Root ? this->Root : "(none)") << "\n";
  os << indent << "ChainLength: " << this->ChainLength << "\n";
  os << indent << "Goals added: " << this->Internals->Added.size() << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MaximumStepAngle: " << this->MaximumStepAngle << "\n";
  os << indent << "AnalyticFinish: " << (this->AnalyticFinish ? "On" : "Off") << "\n";
}
