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
 * Goals: the single goal (Effector, with Root or ChainLength, and the target: port 1's point
 * TargetPointId when port 1 is connected, else Target), when Effector is set, followed by the
 * goals added with AddGoal / AddGoalAtTargetPoint (e.g. both hands). Chains may share joints;
 * each iteration sweeps the goals in turn.
 *
 * Joint limits (the skeleton's LimitType/LimitAxis/LimitAngles arrays, see
 * vtkInverseKinematicsBase) are honoured: a hinge joint turns about its axis only, a cone
 * joint is clamped after each turn. MaximumStepAngle damps each joint's turn per iteration.
 * With AnalyticFinish (default on, no damping, no limits on those joints) the two joints
 * nearest each effector are solved by the two-bone law of cosines every iteration, which cures
 * plain CCD's crawl near full extension.
 *
 * See vtkInverseKinematicsBase for the ports, time, the output and its field data.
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
#include "vtkInverseKinematicsBase.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkCCDInverseKinematics : public vtkInverseKinematicsBase
{
public:
  static vtkCCDInverseKinematics* New();
  vtkTypeMacro(vtkCCDInverseKinematics, vtkInverseKinematicsBase);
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
   * Add a goal: the joint named `effector` to the fixed world position (x, y, z), or to point
   * `pointId` of port 1. `root` names the chain root (nullptr or "": up to the skeleton's
   * root). Returns the goal's index among the added goals.
   */
  int AddGoal(const char* effector, const char* root, double x, double y, double z);
  int AddGoalAtTargetPoint(const char* effector, const char* root, vtkIdType pointId);
  void RemoveAllGoals();
  int GetNumberOfGoals() const;
  ///@}

  ///@{
  /**
   * Iterations at most (each sweeps every chain once). Default 200.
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

  char* Effector = nullptr;
  char* Root = nullptr;
  int ChainLength = 0;
  int MaximumIterations = 200;
  double MaximumStepAngle = 0.0;
  bool AnalyticFinish = true;

private:
  vtkCCDInverseKinematics(const vtkCCDInverseKinematics&) = delete;
  void operator=(const vtkCCDInverseKinematics&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
