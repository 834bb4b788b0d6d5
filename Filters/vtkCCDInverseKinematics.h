// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCCDInverseKinematics
 * @brief   Cyclic coordinate descent IK on a skeleton, one or several effector/target goals.
 *
 * Each iteration rotates the chain's joints one at a time, from the effector's parent back to
 * the chain root, each by the smallest rotation that points its joint-to-effector vector at
 * the target, until every effector is within Tolerance of its target or MaximumIterations is
 * spent (Filters/Core/CCDSolver.h). An iteration costs O(chain length): world transforms are
 * carried incrementally from joint to joint, never recomputed by a full FK.
 *
 * Goals (see vtkIterativeInverseKinematics): the single goal and the added ones. Chains may
 * share joints; each iteration sweeps the goals in turn. MaximumIterations defaults to 200.
 *
 * Joint limits (the skeleton's LimitType/LimitAxis/LimitAngles arrays, see
 * vtkInverseKinematicsBase) are honoured: a hinge joint turns about its axis only, a cone
 * joint is clamped after each turn. MaximumStepAngle damps each joint's turn per iteration.
 * With AnalyticFinish (default on, no damping, no limits on those joints) the two joints
 * nearest each effector are solved by the two-bone law of cosines every iteration, which cures
 * plain CCD's crawl near full extension.
 *
 * See vtkIterativeInverseKinematics for the goals and vtkInverseKinematicsBase for the
 * ports, time, the output and its field data.
 *
 * @code
 * vtkNew<vtkCCDInverseKinematics> ik;
 * ik->SetInputConnection(skeletonSource->GetOutputPort());
 * ik->SetEffector("hand");
 * ik->SetRoot("upper_arm");
 * ik->SetTarget(3, 4, 0);
 * skinning->SetSkeletonConnection(ik->GetOutputPort());
 * @endcode
 */
#ifndef vtkCCDInverseKinematics_h
#define vtkCCDInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkIterativeInverseKinematics.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkCCDInverseKinematics : public vtkIterativeInverseKinematics
{
public:
  static vtkCCDInverseKinematics* New();
  vtkTypeMacro(vtkCCDInverseKinematics, vtkIterativeInverseKinematics);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Solve the two joints nearest each effector analytically every iteration (see above).
   * Default on; not used with damping, where the joints belong to another goal's chain, or
   * where either of them has a joint limit (clamping after the analytic step stalls much more
   * often than CCD steps against the limit).
   */
  vtkSetMacro(AnalyticFinish, bool);
  vtkGetMacro(AnalyticFinish, bool);
  vtkBooleanMacro(AnalyticFinish, bool);
  ///@}

protected:
  vtkCCDInverseKinematics();
  ~vtkCCDInverseKinematics() override;

  bool Solve(vtkProblem& problem) override;

  bool AnalyticFinish = true;

private:
  vtkCCDInverseKinematics(const vtkCCDInverseKinematics&) = delete;
  void operator=(const vtkCCDInverseKinematics&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
