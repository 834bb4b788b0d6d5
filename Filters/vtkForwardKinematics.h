// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkForwardKinematics
 * @brief   Recomputes a skeleton's world pose from its local pose.
 *
 * Input and output are skeletons in the Armature data contract. From PoseLocal (or RestLocal
 * when PoseLocal is absent) the filter computes, top-down, PoseWorld (M_ia = M_(parent)a
 * M_ip M_il) and Skinning (M_ia M_id^-1), moves the joint points to their world origins and
 * rebuilds the bone lines. InverseBind is derived top-down from RestLocal when absent and kept
 * as given otherwise. Other point and field arrays (clips, joint limits) pass through.
 */
#ifndef vtkForwardKinematics_h
#define vtkForwardKinematics_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKARMATUREFILTERS_EXPORT vtkForwardKinematics : public vtkPolyDataAlgorithm
{
public:
  static vtkForwardKinematics* New();
  vtkTypeMacro(vtkForwardKinematics, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkForwardKinematics() = default;
  ~vtkForwardKinematics() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkForwardKinematics(const vtkForwardKinematics&) = delete;
  void operator=(const vtkForwardKinematics&) = delete;
};

#endif
