// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonBuilder
 * @brief   Source that builds a skeleton polydata (the Armature data contract) from joints
 *          given in C++ or Python.
 *
 * Each joint has a name, a parent (by name, or none for a root) and its to-parent transform in
 * the bind pose (RestLocal, M_ip), given as a row-major 4x4 matrix, a translation,
 * or translation + rotation + scale. Joints may be added in any order; parents are resolved
 * when the output is built. Optionally a pose (PoseLocal = M_ip M_il) and given inverse bind
 * matrices may be set per joint. The output carries every array of the data contract,
 * including PoseWorld and Skinning. Every piece requested gets the whole skeleton
 * (CAN_HANDLE_PIECE_REQUEST), so each MPI rank has it.
 *
 * @code
 * vtkNew<vtkSkeletonBuilder> arm;
 * arm->AddJoint("upper", nullptr, 0, 0, 0);
 * arm->AddJoint("fore", "upper", 4, 0, 0);
 * arm->AddJoint("hand", "fore", 3, 0, 0);
 * arm->SetJointRotation("fore", 90, 0, 0, 1); // bend the elbow
 * @endcode
 */
#ifndef vtkSkeletonBuilder_h
#define vtkSkeletonBuilder_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkSkeletonBuilder : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonBuilder* New();
  vtkTypeMacro(vtkSkeletonBuilder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Add a joint; `parent` is the name of another joint (added before or after) or
   * nullptr/"" for a root. Returns the joint's index (its point id in the output), or -1 with
   * an error when the name is empty or already used.
   * The matrix form takes 16 values in row-major order (vtkMatrix4x4's order).
   * The TRS form takes a translation, a unit quaternion (x, y, z, w) and a scale.
   */
  int AddJoint(const char* name, const char* parent, double tx, double ty, double tz);
  int AddJoint(const char* name, const char* parent, const double restLocal[16]);
  int AddJointTRS(const char* name,
    const char* parent,
    const double translation[3],
    const double rotationXYZW[4],
    const double scale[3]);
  ///@}

  /**
   * Pose a joint by a local rotation after its rest transform: PoseLocal = RestLocal * R
   * (M_ip M_il). Angle in degrees about the axis (ax, ay, az).
   */
  bool SetJointRotation(const char* name, double angleDegrees, double ax, double ay, double az);

  /**
   * Set a joint's PoseLocal directly (row-major 4x4).
   */
  bool SetJointPoseLocal(const char* name, const double poseLocal[16]);

  /**
   * Give a joint its own inverse bind matrix (row-major 4x4). When no joint has one, all are
   * derived top-down from RestLocal; when some have one, every joint must have one.
   */
  bool SetJointInverseBind(const char* name, const double inverseBind[16]);

  /**
   * Return every joint to its rest pose (PoseLocal = RestLocal).
   */
  void ResetPose();

  /**
   * Remove every joint.
   */
  void RemoveAllJoints();

  /**
   * Number of joints added.
   */
  int GetNumberOfJoints() const;

  /**
   * Index of a joint by name, -1 when absent.
   */
  int FindJoint(const char* name) const;

protected:
  vtkSkeletonBuilder();
  ~vtkSkeletonBuilder() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSkeletonBuilder(const vtkSkeletonBuilder&) = delete;
  void operator=(const vtkSkeletonBuilder&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
