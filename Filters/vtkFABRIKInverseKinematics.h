// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFABRIKInverseKinematics
 * @brief   FABRIK IK (Aristidou & Lasenby 2011) on a skeleton, one or several goals.
 *
 * Forward And Backward Reaching IK works on joint positions: each iteration places every
 * effector on its target and walks up its chain keeping the bone lengths (backward pass),
 * then walks down from the fixed chain root (forward pass); it converges in far fewer
 * iterations than CCD. The solved positions are then turned back into local rotations: each
 * chain joint turns by the smallest rotation taking its bone onto the solved direction, so
 * the output's PoseLocal, PoseWorld and Skinning are consistent and skinning works
 * (Filters/Core/FABRIKSolver.h). Several goals form a tree of chains whose shared joints
 * (sub-bases) average the positions their branches propose.
 *
 * Goals (see vtkIterativeInverseKinematics): the single goal and the added ones; each
 * iteration is one backward and one forward pass. MaximumIterations defaults to 50.
 *
 * Joint limits (the skeleton's LimitType/LimitAxis/LimitAngles arrays, see
 * vtkInverseKinematicsBase) are honoured: the pose is made rigid after every iteration, hinge
 * joints turning about their axis only and every limited joint clamped. MaximumStepAngle damps
 * each joint's turn per iteration.
 *
 * See vtkIterativeInverseKinematics for the goals and vtkInverseKinematicsBase for the
 * ports, time, the output and its field data.
 */
#ifndef vtkFABRIKInverseKinematics_h
#define vtkFABRIKInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkIterativeInverseKinematics.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkFABRIKInverseKinematics : public vtkIterativeInverseKinematics
{
public:
  static vtkFABRIKInverseKinematics* New();
  vtkTypeMacro(vtkFABRIKInverseKinematics, vtkIterativeInverseKinematics);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkFABRIKInverseKinematics();
  ~vtkFABRIKInverseKinematics() override;

  bool Solve(vtkProblem& problem) override;

private:
  vtkFABRIKInverseKinematics(const vtkFABRIKInverseKinematics&) = delete;
  void operator=(const vtkFABRIKInverseKinematics&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
