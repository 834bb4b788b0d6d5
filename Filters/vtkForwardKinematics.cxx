// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkForwardKinematics.h"

#include "ArmatureSkeletonIO.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkForwardKinematics);

int vtkForwardKinematics::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  armature::Skeleton skeleton;
  const std::string error = armature::vtk::ReadSkeleton(input, skeleton);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  output->ShallowCopy(input);
  armature::vtk::WriteSkeleton(skeleton, output);
  return 1;
}

void vtkForwardKinematics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
