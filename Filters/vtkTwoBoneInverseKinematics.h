// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTwoBoneInverseKinematics
 * @brief   Analytic two-bone IK (shoulder-elbow-wrist, hip-knee-ankle) on a skeleton.
 *
 * The upper, middle and end joints form a limb (middle a child of upper, end a child of
 * middle). With l_u = |middle - upper|, l_f = |end - middle| and l_g = |target - upper|, the
 * middle joint bends to the interior angle
 *
 *   theta = acos((l_u^2 + l_f^2 - l_g^2) / (2 l_u l_f))   (argument clamped to [-1, 1])
 *
 * and the upper joint aims the end at the target (Filters/Core/TwoBoneSolver.h). Reachable
 * targets are met exactly (to rounding); out of reach, the limb is fully stretched toward the
 * target; closer than |l_u - l_f|, fully folded toward it.
 *
 * Pole (optional, UsePole): a world-space point (a knee or elbow marker) the middle joint
 * bends toward: it lies in the half plane of (upper, target, pole). Without a pole the bend
 * plane turns as little as possible from the current pose.
 *
 * Softness s in [0, 1] (0, default: off) eases the approach to full extension: target
 * distances beyond (1 - s) L (L = l_u + l_f) are mapped smoothly below L, so the limb does
 * not pop straight; the end then stops short of such targets and IKReached says so.
 *
 * Joint limits of the upper and middle joints (the skeleton's limit arrays) are applied after
 * the analytic step when UseJointLimits is on; a limited solve is no longer exact.
 *
 * The target: port 1's point TargetPointId when port 1 is connected, else Target. One goal
 * (the end joint); IKIterations is 1. See vtkInverseKinematicsBase for the ports, time and
 * the output.
 */
#ifndef vtkTwoBoneInverseKinematics_h
#define vtkTwoBoneInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkInverseKinematicsBase.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkTwoBoneInverseKinematics : public vtkInverseKinematicsBase
{
public:
  static vtkTwoBoneInverseKinematics* New();
  vtkTypeMacro(vtkTwoBoneInverseKinematics, vtkInverseKinematicsBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The limb's joints by name. EndJoint (the effector) is required; MiddleJoint defaults to
   * the end joint's parent and UpperJoint to the middle joint's parent.
   */
  vtkSetStringMacro(UpperJoint);
  vtkGetStringMacro(UpperJoint);
  vtkSetStringMacro(MiddleJoint);
  vtkGetStringMacro(MiddleJoint);
  vtkSetStringMacro(EndJoint);
  vtkGetStringMacro(EndJoint);
  ///@}

  ///@{
  /**
   * Pole point (world space) the middle joint bends toward, used when UsePole is on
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
   * Softening near full extension, in [0, 1]; 0 (default) = off.
   */
  vtkSetClampMacro(Softness, double, 0.0, 1.0);
  vtkGetMacro(Softness, double);
  ///@}

protected:
  vtkTwoBoneInverseKinematics();
  ~vtkTwoBoneInverseKinematics() override;

  bool Solve(vtkProblem& problem) override;

  char* UpperJoint = nullptr;
  char* MiddleJoint = nullptr;
  char* EndJoint = nullptr;
  double Pole[3] = { 0.0, 0.0, 0.0 };
  bool UsePole = false;
  double Softness = 0.0;

private:
  vtkTwoBoneInverseKinematics(const vtkTwoBoneInverseKinematics&) = delete;
  void operator=(const vtkTwoBoneInverseKinematics&) = delete;
};

#endif
