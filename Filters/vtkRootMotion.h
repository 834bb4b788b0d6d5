// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRootMotion
 * @brief   Splits a clip's root motion into a path and an in-place skeleton, or applies a path.
 *
 * Input port 0: a skeleton (Armature data contract) storing clips in its field data, from a
 * reader that publishes time (vtkBVHReader, vtkGLTFCharacterReader, vtkSkeletonReader).
 *
 * EXTRACT (default): the root joint's ground travel (its translation without the UpAxis
 * component) and, with ExtractYaw, its heading (rotation about the up axis) are taken out of the
 * clip ActiveClip. Output port 0 is the skeleton with that clip made in place (the root held at
 * the clip's first ground position and heading; its height still moves) and posed with it at
 * the requested time; output port 1 is the path: a polyline through the root's ground positions
 * at its key times, with the point arrays `Time` and, with ExtractYaw, `Yaw` (radians about the
 * up axis, unwrapped). Applying that path gives the clip back (exactly for LINEAR and STEP keys).
 *
 * APPLY: input port 1 is a path as above (a vtkPolyData with a `Time` point array, increasing,
 * and optionally `Yaw`); the clip's root is moved along it (its position relative to the path's
 * first point, its heading relative to the first yaw). Output 1 is then that path.
 *
 * Other clips pass through unchanged. The root joint is RootJoint (by name), or the first joint
 * without a parent. The path is in the root's parent frame (character space for a root).
 */
#ifndef vtkRootMotion_h
#define vtkRootMotion_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKARMATUREFILTERS_EXPORT vtkRootMotion : public vtkPolyDataAlgorithm
{
public:
  static vtkRootMotion* New();
  vtkTypeMacro(vtkRootMotion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    EXTRACT = 0,
    APPLY = 1
  };

  ///@{
  /**
   * EXTRACT (default) or APPLY.
   */
  vtkSetClampMacro(Mode, int, EXTRACT, APPLY);
  vtkGetMacro(Mode, int);
  void SetModeToExtract() { this->SetMode(EXTRACT); }
  void SetModeToApply() { this->SetMode(APPLY); }
  ///@}

  ///@{
  /**
   * The joint whose motion travels; null or empty (default): the first joint without a parent.
   */
  vtkSetStringMacro(RootJoint);
  vtkGetStringMacro(RootJoint);
  ///@}

  ///@{
  /**
   * The up axis: 0 (x), 1 (y, the default: glTF and BVH) or 2 (z).
   */
  vtkSetClampMacro(UpAxis, int, 0, 2);
  vtkGetMacro(UpAxis, int);
  ///@}

  ///@{
  /**
   * EXTRACT: also take the heading (yaw about the up axis) out of the root's rotation. Off by
   * default.
   */
  vtkSetMacro(ExtractYaw, bool);
  vtkGetMacro(ExtractYaw, bool);
  vtkBooleanMacro(ExtractYaw, bool);
  ///@}

  ///@{
  /**
   * Which stored clip to split or move (default 0).
   */
  vtkSetClampMacro(ActiveClip, int, 0, VTK_INT_MAX);
  vtkGetMacro(ActiveClip, int);
  ///@}

  /**
   * APPLY: the path (input port 1).
   */
  void SetPathConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPathData(vtkDataObject* path) { this->SetInputData(1, path); }

  /**
   * The path output (port 1).
   */
  vtkPolyData* GetPathOutput() { return this->GetOutput(1); }

protected:
  vtkRootMotion();
  ~vtkRootMotion() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = EXTRACT;
  char* RootJoint = nullptr;
  int UpAxis = 1;
  bool ExtractYaw = false;
  int ActiveClip = 0;

private:
  vtkRootMotion(const vtkRootMotion&) = delete;
  void operator=(const vtkRootMotion&) = delete;
};

#endif
