// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureIKIO.h"

#include "ArmatureSkeletonIO.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

namespace armature
{
namespace vtk
{

namespace
{

constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;

std::string JointLabel(const Skeleton& s, vtkIdType j)
{
  return "joint " + std::to_string(j) + " ('" + s.Names[static_cast<std::size_t>(j)] + "')";
}

std::string Number(double v)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << v;
  return os.str();
}

// A limit array: numeric, `components` wide, one tuple per joint.
std::string CheckArray(vtkPolyData* skeleton,
  const char* name,
  int components,
  bool integer,
  vtkDataArray*& out)
{
  out = nullptr;
  vtkAbstractArray* abstract = skeleton->GetPointData()->GetAbstractArray(name);
  if (!abstract)
  {
    return std::string();
  }
  vtkDataArray* a = vtkDataArray::SafeDownCast(abstract);
  if (!a || (integer && !IsIntegerArray(a)))
  {
    return std::string(name) + (integer ? " must be an integer array" : " must be a numeric array");
  }
  if (a->GetNumberOfComponents() != components)
  {
    return std::string(name) + " must have " + std::to_string(components) + " component" +
      (components > 1 ? "s" : "") + ", not " + std::to_string(a->GetNumberOfComponents());
  }
  if (a->GetNumberOfTuples() != skeleton->GetNumberOfPoints())
  {
    return std::string(name) + " has " + std::to_string(a->GetNumberOfTuples()) + " tuples for " +
      std::to_string(skeleton->GetNumberOfPoints()) + " joints";
  }
  out = a;
  return std::string();
}

bool InRange(double v, double lo, double hi)
{
  return std::isfinite(v) && v >= lo && v <= hi;
}

} // namespace

std::string ReadJointLimits(vtkPolyData* skeleton,
  const Skeleton& s,
  std::vector<JointLimit>& limits)
{
  limits.clear();
  vtkDataArray* type = nullptr;
  vtkDataArray* axis = nullptr;
  vtkDataArray* angles = nullptr;
  std::string e = CheckArray(skeleton, "LimitType", 1, true, type);
  if (e.empty())
  {
    e = CheckArray(skeleton, "LimitAxis", 3, false, axis);
  }
  if (e.empty())
  {
    e = CheckArray(skeleton, "LimitAngles", 3, false, angles);
  }
  if (!e.empty())
  {
    return e;
  }
  if (!type)
  {
    if (axis || angles)
    {
      return std::string("the skeleton has ") + (axis ? "LimitAxis" : "LimitAngles") +
        " but no LimitType point array (0 none, 1 hinge, 2 cone)";
    }
    return std::string();
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  std::vector<JointLimit> out(static_cast<std::size_t>(n));
  bool any = false;
  for (vtkIdType j = 0; j < n; ++j)
  {
    const double t = type->GetComponent(j, 0);
    if (t == 0)
    {
      continue;
    }
    if (t != 1 && t != 2)
    {
      return "LimitType of " + JointLabel(s, j) + " is " + Number(t) +
        " (expected 0 none, 1 hinge or 2 cone)";
    }
    if (!axis || !angles)
    {
      return "LimitType of " + JointLabel(s, j) + " is " + Number(t) + " but the skeleton has no " +
        (axis ? "LimitAngles" : "LimitAxis") + " point array";
    }
    double a[3], g[3];
    axis->GetTuple(j, a);
    angles->GetTuple(j, g);
    const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!std::isfinite(norm) || !(norm > 1e-12))
    {
      return "LimitAxis of " + JointLabel(s, j) + " is (" + Number(a[0]) + ", " + Number(a[1]) +
        ", " + Number(a[2]) + "): it must be finite and non-zero";
    }
    JointLimit& limit = out[static_cast<std::size_t>(j)];
    limit.Axis = Vec3(a[0], a[1], a[2]) / norm;
    const std::string label = "LimitAngles of " + JointLabel(s, j);
    if (t == 1)
    {
      if (!InRange(g[0], -180, 180) || !InRange(g[1], -180, 180))
      {
        return label + ": hinge angles (" + Number(g[0]) + ", " + Number(g[1]) +
          ") must be finite degrees in [-180, 180]";
      }
      if (g[0] > g[1])
      {
        return label + ": hinge minimum " + Number(g[0]) + " exceeds maximum " + Number(g[1]);
      }
      limit.Kind = JointLimit::Hinge;
      limit.MinAngle = g[0] * DegreesToRadians;
      limit.MaxAngle = g[1] * DegreesToRadians;
    }
    else
    {
      if (!InRange(g[0], 0, 180))
      {
        return label + ": cone half-angle " + Number(g[0]) + " must be finite degrees in [0, 180]";
      }
      if (!InRange(g[1], -180, 180) || !InRange(g[2], -180, 180))
      {
        return label + ": twist angles (" + Number(g[1]) + ", " + Number(g[2]) +
          ") must be finite degrees in [-180, 180]";
      }
      if (g[1] > g[2])
      {
        return label + ": twist minimum " + Number(g[1]) + " exceeds maximum " + Number(g[2]);
      }
      limit.Kind = JointLimit::Cone;
      limit.ConeHalfAngle = g[0] * DegreesToRadians;
      limit.TwistMin = g[1] * DegreesToRadians;
      limit.TwistMax = g[2] * DegreesToRadians;
    }
    // Degrees to radians can step past +-pi by an ulp; the core is strict about its range.
    const double pi = 3.14159265358979323846;
    limit.MinAngle = std::max(-pi, std::min(pi, limit.MinAngle));
    limit.MaxAngle = std::max(-pi, std::min(pi, limit.MaxAngle));
    limit.ConeHalfAngle = std::max(0.0, std::min(pi, limit.ConeHalfAngle));
    limit.TwistMin = std::max(-pi, std::min(pi, limit.TwistMin));
    limit.TwistMax = std::max(-pi, std::min(pi, limit.TwistMax));
    const std::string why = ValidateJointLimit(limit);
    if (!why.empty())
    {
      return "joint limit of " + JointLabel(s, j) + ": " + why;
    }
    any = true;
  }
  if (any)
  {
    limits.swap(out);
  }
  return std::string();
}

} // namespace vtk
} // namespace armature

int vtkInverseKinematicsBase::vtkProblem::FindJoint(const char* name, const char* role)
{
  if (!name || !*name)
  {
    this->Error = std::string("no ") + role + " joint given";
    return -1;
  }
  const int j = this->Skeleton.Find(name);
  if (j < 0)
  {
    this->Error = std::string(role) + " joint '" + name + "' is not in the skeleton";
  }
  return j;
}

int vtkInverseKinematicsBase::vtkProblem::ChainRoot(int effector,
  const char* rootName,
  int chainLength)
{
  const std::vector<int>& parents = this->Skeleton.Parents;
  const std::string effectorName = this->Skeleton.Names[static_cast<std::size_t>(effector)];
  if (parents[effector] < 0)
  {
    this->Error = "effector '" + effectorName + "' is a root joint: it has no chain to rotate";
    return -1;
  }
  if (rootName && *rootName)
  {
    const int root = this->FindJoint(rootName, "chain root");
    if (root < 0)
    {
      return -1;
    }
    for (int j = parents[effector]; j >= 0; j = parents[j])
    {
      if (j == root)
      {
        return root;
      }
    }
    this->Error = "chain root '" + std::string(rootName) +
      "' is not an ancestor of the effector '" + effectorName + "'";
    return -1;
  }
  int depth = 0;
  int top = effector;
  for (int j = parents[effector]; j >= 0; j = parents[j])
  {
    ++depth;
    top = j;
    if (depth == chainLength)
    {
      return j;
    }
  }
  if (chainLength > depth)
  {
    this->Error = "chain length " + std::to_string(chainLength) + " exceeds the " +
      std::to_string(depth) + " ancestor joint(s) of the effector '" + effectorName + "'";
    return -1;
  }
  return top; // chainLength <= 0: up to the skeleton's root
}

bool vtkInverseKinematicsBase::vtkProblem::TargetPoint(vtkIdType id, armature::Vec3& out)
{
  if (!this->Targets)
  {
    this->Error = "a goal takes its target from port 1 (point " + std::to_string(id) +
      "), but no target is connected (SetTargetConnection)";
    return false;
  }
  const vtkIdType n = this->Targets->GetNumberOfPoints();
  if (id < 0 || id >= n)
  {
    this->Error = "target point id " + std::to_string(id) + " is out of range: the target has " +
      std::to_string(n) + " point(s)";
    return false;
  }
  double p[3];
  this->Targets->GetPoint(id, p);
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    this->Error = "target point " + std::to_string(id) + " is not finite";
    return false;
  }
  out = armature::Vec3(p[0], p[1], p[2]);
  return true;
}

bool vtkInverseKinematicsBase::vtkProblem::Target(bool fromPort,
  vtkIdType id,
  const double xyz[3],
  armature::Vec3& out)
{
  if (fromPort)
  {
    return this->TargetPoint(id, out);
  }
  if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
  {
    this->Error = "the target position is not finite";
    return false;
  }
  out = armature::Vec3(xyz[0], xyz[1], xyz[2]);
  return true;
}

armature::IKSkeleton vtkInverseKinematicsBase::vtkProblem::View()
{
  armature::IKSkeleton v;
  v.Parents = this->Skeleton.Parents;
  v.Order = this->Skeleton.Order;
  v.PoseLocal = this->Skeleton.PoseLocal;
  v.RestLocal = this->Skeleton.RestLocal;
  return v;
}

bool vtkInverseKinematicsBase::vtkProblem::Pole(const GoalSpec& spec, armature::IKGoal& goal)
{
  goal.UsePole = spec.UsePole;
  goal.Pole = armature::Vec3(spec.Pole[0], spec.Pole[1], spec.Pole[2]);
  if (spec.UsePole && !armature::ik_detail::IsFinite(goal.Pole))
  {
    this->Error = "the pole is not finite";
    return false;
  }
  return true;
}

bool vtkInverseKinematicsBase::vtkProblem::ResolveGoals(const std::vector<GoalSpec>& specs)
{
  std::vector<armature::IKGoal>& goals = this->Goals;
  goals.clear();
  this->Effectors.clear();
  this->GoalTargets.clear();
  if (specs.empty())
  {
    this->Error = "no goal: set an Effector (and a Target) or add goals with AddGoal";
    return false;
  }
  for (std::size_t g = 0; g < specs.size(); ++g)
  {
    const GoalSpec& spec = specs[g];
    armature::IKGoal goal;
    goal.Effector = this->FindJoint(spec.Effector.c_str(), "effector");
    if (goal.Effector >= 0)
    {
      goal.Root = this->ChainRoot(goal.Effector, spec.Root.c_str(), spec.ChainLength);
    }
    if (goal.Effector < 0 || goal.Root < 0 ||
      !this->Target(spec.FromPort, spec.PointId, spec.Position, goal.Target) ||
      !this->Pole(spec, goal))
    {
      if (specs.size() > 1)
      {
        this->Error = "goal " + std::to_string(g) + ": " + this->Error;
      }
      return false;
    }
    goals.push_back(goal);
    this->Effectors.push_back(goal.Effector);
    this->GoalTargets.push_back(goal.Target);
  }
  return true;
}
