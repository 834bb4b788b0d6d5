// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkInverseKinematicsBase
 * @brief   Common part of the IK filters: the skeleton and target ports, time, tolerance,
 *          joint limits and the output field data.
 *
 * Port 0: a skeleton in the Armature data contract (any skeleton source: vtkSkeletonBuilder,
 * vtkSkeletonReader, vtkKeyframeAnimation, the glTF and BVH readers). Its PoseLocal is the
 * starting pose of the solve.
 *
 * Port 1 (optional): the target, any vtkPointSet. A goal that takes its target from this port
 * uses one of its points (TargetPointId for the single goal), in the skeleton's world space;
 * a source whose point moves over time animates the target. Without a port-1 connection the
 * targets are the fixed positions given as parameters (SetTarget).
 *
 * Output: the skeleton with PoseLocal changed only for the joints of the solved chains (their
 * rotations; translations and scales, hence bone lengths, are kept), and PoseWorld, Skinning,
 * the points and the lines recomputed from it. The clips (ClipNames and the other clip arrays)
 * are removed, as vtkSkeletonBlend and vtkSkeletonRetarget do: they no longer describe the
 * pose, and without them vtkGLTFCharacterWriter and vtkBVHWriter bake the solved pose over
 * time. Other point and field arrays pass through.
 * Field data added (replacing any from an upstream IK filter, see docs/DataContract.md):
 *   - `IKIterations` (int, 1 value): the iterations the solve used (1 for two-bone).
 *   - `IKDistance` (double, one value per goal, in goal order): the final distance from the
 *     goal's effector to its target, measured on the output's PoseWorld.
 *   - `IKReached` (int 0/1, one value per goal): IKDistance <= Tolerance, exactly.
 *
 * Joint limits: with UseJointLimits (default on), the optional point arrays LimitType,
 * LimitAxis and LimitAngles of the skeleton (docs/DataContract.md) constrain the chain joints'
 * rotations relative to their rest pose; invalid limit arrays are an error naming the joint.
 *
 * Time: the output publishes the sorted union of the TIME_STEPS of both ports (port 0 usually
 * carries a clip's time, port 1 an animated target's) and the hull of their TIME_RANGEs; an
 * UPDATE_TIME_STEP requested downstream is requested on both ports, so the pose and the
 * target of one time step are solved together, and the output's DATA_TIME_STEP is that time.
 * Both inputs are always requested whole (no pieces).
 *
 * A subclass (vtkTwoBoneInverseKinematics; vtkCCDInverseKinematics and
 * vtkFABRIKInverseKinematics through vtkIterativeInverseKinematics, which holds their goals)
 * only resolves its goals and runs its solver.
 */
#ifndef vtkInverseKinematicsBase_h
#define vtkInverseKinematicsBase_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKARMATUREFILTERS_EXPORT vtkInverseKinematicsBase : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkInverseKinematicsBase, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The target (port 1): a point set whose point TargetPointId is the single goal's target.
   */
  void SetTargetConnection(vtkAlgorithmOutput* output);
  void SetTargetData(vtkDataObject* target);
  ///@}

  ///@{
  /**
   * The single goal's target position (world space) when port 1 is not connected.
   * Default (0, 0, 0).
   */
  vtkSetVector3Macro(Target, double);
  vtkGetVector3Macro(Target, double);
  ///@}

  ///@{
  /**
   * Which point of the port-1 point set is the single goal's target. Default 0.
   */
  vtkSetClampMacro(TargetPointId, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetPointId, vtkIdType);
  ///@}

  ///@{
  /**
   * Absolute distance (model units) at which a goal counts as reached; iterative solvers stop
   * when every goal is within it. Default 1e-3.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Honour the skeleton's joint limit arrays (LimitType, LimitAxis, LimitAngles) when it has
   * them. Default on.
   */
  vtkSetMacro(UseJointLimits, bool);
  vtkGetMacro(UseJointLimits, bool);
  vtkBooleanMacro(UseJointLimits, bool);
  ///@}

  ///@{
  /**
   * Results of the last execution (also in the output's field data): iterations used, the
   * largest goal distance, and whether every goal was reached.
   */
  vtkGetMacro(Iterations, int);
  vtkGetMacro(Distance, double);
  vtkGetMacro(Reached, bool);
  ///@}

protected:
  vtkInverseKinematicsBase();
  ~vtkInverseKinematicsBase() override;

  /// Defined in the private ArmatureIKIO.h.
  struct vtkProblem;

  /**
   * Resolve the goals and solve in place (problem.Skeleton.PoseLocal). Fill
   * problem.Effectors, problem.GoalTargets and problem.Iterations; return false with
   * problem.Error set on bad input.
   */
  virtual bool Solve(vtkProblem& problem) = 0;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Target[3] = { 0.0, 0.0, 0.0 };
  vtkIdType TargetPointId = 0;
  double Tolerance = 1e-3;
  bool UseJointLimits = true;

  int Iterations = 0;
  double Distance = 0.0;
  bool Reached = false;

private:
  vtkInverseKinematicsBase(const vtkInverseKinematicsBase&) = delete;
  void operator=(const vtkInverseKinematicsBase&) = delete;
};

#endif
