// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkIterativeInverseKinematics
 * @brief   Common part of the iterative, multi-goal IK filters: the goals, the iteration
 *          budget and the step damping.
 *
 * Goals: the single goal (Effector, with Root or ChainLength, and the target: port 1's point
 * TargetPointId when port 1 is connected, else Target), when Effector is set, followed by the
 * goals added with AddGoal / AddGoalAtTargetPoint (e.g. both hands), in that order: it is
 * the order of the output's IKDistance and IKReached values.
 *
 * Pole targets: with UsePole, the single goal's chain bends toward Pole (a world-space point,
 * a knee or elbow marker) after the solve: its root twists about the line from the root to
 * the effector, so the effector stays where the solve put it, until the mean offset of the
 * chain's joints from that line points at the pole (Filters/Core/IKChainSolver.h). An added
 * goal gets one with SetGoalPole. A pole on that line, a straight chain or a one-joint chain
 * leave the pose as solved; a limited root twists only as far as its limit allows; a chain
 * whose root has another goal's effector below it is not twisted.
 *
 * Each iteration moves every goal's chain once; the solve stops when every effector is
 * within Tolerance of its target or MaximumIterations is spent. MaximumStepAngle damps each
 * joint's turn per iteration.
 *
 * A subclass (vtkCCDInverseKinematics, vtkFABRIKInverseKinematics) only runs its solver on
 * the goals. See vtkInverseKinematicsBase for the ports, time, joint limits, the output and
 * its field data.
 */
#ifndef vtkIterativeInverseKinematics_h
#define vtkIterativeInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkInverseKinematicsBase.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkIterativeInverseKinematics : public vtkInverseKinematicsBase
{
public:
  vtkTypeMacro(vtkIterativeInverseKinematics, vtkInverseKinematicsBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The single goal's effector joint (by name); nullptr or "" for no single goal.
   */
  vtkSetStringMacro(Effector);
  vtkGetStringMacro(Effector);
  ///@}

  ///@{
  /**
   * The single goal's chain root (by name): the topmost joint the solve rotates, a proper
   * ancestor of the effector. When not set, ChainLength decides.
   */
  vtkSetStringMacro(Root);
  vtkGetStringMacro(Root);
  ///@}

  ///@{
  /**
   * When Root is not set: the number of joints the chain rotates (1: only the effector's
   * parent). 0 (default): every ancestor up to the skeleton's root.
   */
  vtkSetClampMacro(ChainLength, int, 0, VTK_INT_MAX);
  vtkGetMacro(ChainLength, int);
  ///@}

  ///@{
  /**
   * Pole point (world space) the single goal's chain bends toward, used when UsePole is on
   * (default off).
   */
  vtkSetVector3Macro(Pole, double);
  vtkGetVector3Macro(Pole, double);
  vtkSetMacro(UsePole, bool);
  vtkGetMacro(UsePole, bool);
  vtkBooleanMacro(UsePole, bool);
  ///@}

  ///@{
  /**
   * Add a goal: the joint named `effector` to the fixed world position (x, y, z), or to point
   * `pointId` of port 1. `root` names the chain root (nullptr or "": up to the skeleton's
   * root). Returns the goal's index among the added goals.
   */
  int AddGoal(const char* effector, const char* root, double x, double y, double z);
  int AddGoalAtTargetPoint(const char* effector, const char* root, vtkIdType pointId);
  void RemoveAllGoals();
  /**
   * The pole point (world space) of added goal `goal` (an index AddGoal* returned); ignored
   * for an index out of range. RemoveGoalPole: that goal has no pole again.
   */
  void SetGoalPole(int goal, double x, double y, double z);
  void RemoveGoalPole(int goal);
  /**
   * AddGoal and, when usePole is non-zero, SetGoalPole(goal, px, py, pz) in one call (the
   * ParaView plugin's Goals property, one command per goal). Returns the goal's index.
   */
  int AddGoalWithPole(const char* effector,
    const char* root,
    double x,
    double y,
    double z,
    int usePole,
    double px,
    double py,
    double pz);
  int GetNumberOfGoals() const;
  ///@}

  ///@{
  /**
   * Iterations at most. The default is the subclass's (CCD 200, FABRIK 50).
   */
  vtkSetClampMacro(MaximumIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Damping: the most a joint turns per iteration, degrees; 0 (default) = unlimited.
   */
  vtkSetClampMacro(MaximumStepAngle, double, 0.0, 180.0);
  vtkGetMacro(MaximumStepAngle, double);
  ///@}

protected:
  vtkIterativeInverseKinematics();
  ~vtkIterativeInverseKinematics() override;

  /**
   * Resolves the goals (the single goal, then the added ones) into problem.Goals and the
   * iteration settings (MaximumIterations, Tolerance, MaximumStepAngle in radians) into
   * problem.Settings; false with problem.Error set on bad input.
   */
  bool PrepareGoals(vtkProblem& problem);

  char* Effector = nullptr;
  char* Root = nullptr;
  int ChainLength = 0;
  int MaximumIterations = 50;
  double MaximumStepAngle = 0.0;
  double Pole[3] = { 0.0, 0.0, 0.0 };
  bool UsePole = false;

private:
  vtkIterativeInverseKinematics(const vtkIterativeInverseKinematics&) = delete;
  void operator=(const vtkIterativeInverseKinematics&) = delete;

  struct vtkGoalList;
  std::unique_ptr<vtkGoalList> GoalList;
};

#endif
