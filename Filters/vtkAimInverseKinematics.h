// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAimInverseKinematics
 * @brief   Aim IK: turns a joint so that its forward axis points at a target (a head looking,
 *          a turret, a spine turning toward something).
 *
 * ForwardAxis (default +z) and UpAxis (default +y) are directions in the frame of the joint
 * named AimJoint. The joint's rotation turns by the smallest rotation that points its world
 * forward axis at the target; exact for any parent transform (the solve works in the parent's
 * frame, Filters/Core/AimSolver.h). With UsePole, it then twists about the aim line so that
 * the up axis lies in the plane through the joint, the target and Pole (a world-space point),
 * on the pole's side.
 *
 * ChainLength N > 1 spreads the turn over the joint and its N - 1 ancestors (each takes its
 * share about its own origin, the joint itself finishes the aim exactly). Weight in [0, 1]
 * blends each turned joint's rotation from the input pose (nlerp); joint limits of the data
 * contract clamp each turned joint afterwards (UseJointLimits). Only the rotations of the
 * turned joints change.
 *
 * The target: port 1's point TargetPointId when port 1 is connected, else Target. One goal;
 * IKDistance is how far the forward ray passes from the target (0 when aimed; the full distance
 * when the target is behind), IKIterations is 1. A target at the joint's own origin is a
 * warning and leaves the pose unchanged. See vtkInverseKinematicsBase for ports, time and the
 * output.
 */
#ifndef vtkAimInverseKinematics_h
#define vtkAimInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkInverseKinematicsBase.h"

class VTKARMATUREFILTERS_EXPORT vtkAimInverseKinematics : public vtkInverseKinematicsBase
{
public:
  static vtkAimInverseKinematics* New();
  vtkTypeMacro(vtkAimInverseKinematics, vtkInverseKinematicsBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The joint that turns to aim (required).
   */
  vtkSetStringMacro(AimJoint);
  vtkGetStringMacro(AimJoint);
  ///@}

  ///@{
  /**
   * The axis, in the joint's frame, that points at the target. Default (0, 0, 1).
   */
  vtkSetVector3Macro(ForwardAxis, double);
  vtkGetVector3Macro(ForwardAxis, double);
  ///@}

  ///@{
  /**
   * The axis, in the joint's frame, that the pole orients. Default (0, 1, 0).
   */
  vtkSetVector3Macro(UpAxis, double);
  vtkGetVector3Macro(UpAxis, double);
  ///@}

  ///@{
  /**
   * Twist the up axis toward Pole (a world-space point) after aiming. Default off.
   */
  vtkSetMacro(UsePole, bool);
  vtkGetMacro(UsePole, bool);
  vtkBooleanMacro(UsePole, bool);
  vtkSetVector3Macro(Pole, double);
  vtkGetVector3Macro(Pole, double);
  ///@}

  ///@{
  /**
   * How much of the aim to apply, 0 (the input pose) to 1 (default).
   */
  vtkSetClampMacro(Weight, double, 0.0, 1.0);
  vtkGetMacro(Weight, double);
  ///@}

  ///@{
  /**
   * Joints that share the turn: the aimed joint and its ChainLength - 1 ancestors. Default 1.
   */
  vtkSetClampMacro(ChainLength, int, 1, VTK_INT_MAX);
  vtkGetMacro(ChainLength, int);
  ///@}

protected:
  vtkAimInverseKinematics() = default;
  ~vtkAimInverseKinematics() override;

  bool Solve(vtkProblem& problem) override;

  char* AimJoint = nullptr;
  double ForwardAxis[3] = { 0.0, 0.0, 1.0 };
  double UpAxis[3] = { 0.0, 1.0, 0.0 };
  bool UsePole = false;
  double Pole[3] = { 0.0, 0.0, 0.0 };
  double Weight = 1.0;
  int ChainLength = 1;

private:
  vtkAimInverseKinematics(const vtkAimInverseKinematics&) = delete;
  void operator=(const vtkAimInverseKinematics&) = delete;
};

#endif
