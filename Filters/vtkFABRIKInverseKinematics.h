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
 * Goals: the single goal (Effector, with Root or ChainLength, and the target: port 1's point
 * TargetPointId when port 1 is connected, else Target), when Effector is set, followed by the
 * goals added with AddGoal / AddGoalAtTargetPoint (e.g. both hands).
 *
 * Joint limits (the skeleton's LimitType/LimitAxis/LimitAngles arrays, see
 * vtkInverseKinematicsBase) are honoured: the pose is made rigid after every iteration, hinge
 * joints turning about their axis only and every limited joint clamped. MaximumStepAngle damps
 * each joint's turn per iteration.
 *
 * See vtkInverseKinematicsBase for the ports, time, the output and its field data.
 */
#ifndef vtkFABRIKInverseKinematics_h
#define vtkFABRIKInverseKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkInverseKinematicsBase.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkFABRIKInverseKinematics : public vtkInverseKinematicsBase
{
public:
  static vtkFABRIKInverseKinematics* New();
  vtkTypeMacro(vtkFABRIKInverseKinematics, vtkInverseKinematicsBase);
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
   * Iterations at most (each one backward and one forward pass). Default 50.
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
  vtkFABRIKInverseKinematics();
  ~vtkFABRIKInverseKinematics() override;

  bool Solve(vtkProblem& problem) override;

  char* Effector = nullptr;
  char* Root = nullptr;
  int ChainLength = 0;
  int MaximumIterations = 50;
  double MaximumStepAngle = 0.0;

private:
  vtkFABRIKInverseKinematics(const vtkFABRIKInverseKinematics&) = delete;
  void operator=(const vtkFABRIKInverseKinematics&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
