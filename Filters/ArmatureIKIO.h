// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between the IK filters and the IK core: joint limit arrays (see
// docs/DataContract.md, "Joint limits"), chain and target resolution, and the problem an IK
// filter hands to its solver. Not wrapped: it exposes core types.
#ifndef ArmatureIKIO_h
#define ArmatureIKIO_h

#include "vtkInverseKinematicsBase.h"

#include "InverseKinematics.h"
#include "JointLimits.h"
#include "Skeleton.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkPointSet;
class vtkPolyData;

namespace armature
{
namespace vtk
{

/// Reads the optional LimitType, LimitAxis and LimitAngles point arrays of `skeleton` (whose
/// joints `s` holds) into `limits` (one entry per joint, radians); `limits` is left empty
/// when the skeleton has none of the arrays. Returns "" or a message naming the array, the
/// joint and the problem (an unknown type, a zero or non-finite axis, an angle out of range,
/// min > max, a missing or misshapen array).
std::string ReadJointLimits(vtkPolyData* skeleton,
  const Skeleton& s,
  std::vector<JointLimit>& limits);

} // namespace vtk
} // namespace armature

/// What vtkInverseKinematicsBase::RequestData hands to a subclass's Solve: the skeleton read
/// from port 0, its limits, the target points of port 1, and the helpers that resolve joint
/// names, chain roots and targets with the error messages every IK filter shares. Solve fills
/// in the goals it solved (effector joint and world target, for the output field data) and
/// the iterations used, or sets Error.
struct vtkInverseKinematicsBase::vtkProblem
{
  /// A goal as the user gave it (joint names, target position or port-1 point).
  struct GoalSpec
  {
    std::string Effector;
    std::string Root;    // "" : by ChainLength
    int ChainLength = 0; // 0 (with no Root): up to the skeleton's root
    bool FromPort = false;
    vtkIdType PointId = 0;
    double Position[3] = { 0.0, 0.0, 0.0 };
    bool UsePole = false;
    double Pole[3] = { 0.0, 0.0, 0.0 }; // world space
  };

  armature::Skeleton Skeleton;              // finalized; the solve edits PoseLocal
  std::vector<armature::JointLimit> Limits; // #J, or empty (no limit arrays or limits off)
  vtkPointSet* Targets = nullptr;           // port 1, or nullptr when not connected

  // Filled by Solve.
  std::vector<armature::IKGoal> Goals;     // per goal, resolved (ResolveGoals)
  armature::IKSettings Settings;           // iterative solvers' settings
  std::vector<int> Effectors;              // per goal
  std::vector<armature::Vec3> GoalTargets; // per goal, world space
  // Per goal, or empty: an aim goal's axis in the effector's frame; its distance is then how
  // far the axis's ray from the effector passes from the target (the whole distance when the
  // target is behind).
  std::vector<armature::Vec3> GoalAxes;
  int Iterations = 0;
  std::string Error;

  /// Joint index by name; -1 with Error set ("<role> joint 'name' is not in the skeleton",
  /// or "no <role> joint given" for nullptr/"").
  int FindJoint(const char* name, const char* role);
  /// The root of the chain ending at `effector`: the joint named rootName when given (it must
  /// be a proper ancestor of the effector), else the chainLength-th ancestor of the effector
  /// (chainLength > 0: the number of joints the chain rotates), else the topmost ancestor.
  /// -1 with Error set when there is none.
  int ChainRoot(int effector, const char* rootName, int chainLength);
  /// Point `id` of port 1 (Error when port 1 is not connected or the id is out of range).
  bool TargetPoint(vtkIdType id, armature::Vec3& out);
  /// A goal's target: point `id` of port 1 when fromPort, else (x, y, z) (Error when not
  /// finite).
  bool Target(bool fromPort, vtkIdType id, const double xyz[3], armature::Vec3& out);

  /// A goal's pole (Error "the pole is not finite" when used and not finite).
  bool Pole(const GoalSpec& spec, armature::IKGoal& goal);
  /// Resolves specs into Goals (and Effectors, GoalTargets); false with Error set.
  bool ResolveGoals(const std::vector<GoalSpec>& specs);

  /// The core's view of the skeleton (PoseLocal writable).
  armature::IKSkeleton View();

  /// Hands the skeleton, Goals, Limits and Settings to a multi-goal core solver
  /// (armature::CCDSolver, armature::FABRIKSolver).
  template <typename Solver>
  void SetUp(Solver& solver)
  {
    solver.Skeleton = this->View();
    solver.Goals = this->Goals;
    solver.Limits = this->Limits;
    solver.Settings = this->Settings;
  }

  /// Runs a solver set up by SetUp: true with Iterations set, or false with Error
  /// "<name>: <why>".
  template <typename Solver>
  bool Run(Solver& solver, const char* name)
  {
    if (!solver.Run())
    {
      this->Error = std::string(name) + ": " + solver.Validate();
      return false;
    }
    this->Iterations = solver.Result.Iterations;
    return true;
  }
};

#endif
