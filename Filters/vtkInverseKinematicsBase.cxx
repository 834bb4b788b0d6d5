// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkInverseKinematicsBase.h"

#include "ArmatureIKIO.h"
#include "ArmatureSkeletonIO.h"
#include "ArmatureTimeIO.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkInverseKinematicsBase::vtkInverseKinematicsBase()
{
  this->SetNumberOfInputPorts(2);
}

vtkInverseKinematicsBase::~vtkInverseKinematicsBase() = default;

void vtkInverseKinematicsBase::SetTargetConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkInverseKinematicsBase::SetTargetData(vtkDataObject* target)
{
  this->SetInputData(1, target);
}

int vtkInverseKinematicsBase::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    // Any data object: RequestData rejects one that is not a vtkPointSet with an error naming
    // it, and an empty output (the executive's own type check would keep the last output).
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkInverseKinematicsBase::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // The executive copies time from port 0 only; the target port may animate too.
  armature::vtk::PublishTimeUnion(
    { inputVector[0]->GetInformationObject(0), inputVector[1]->GetInformationObject(0) },
    {},
    outputVector->GetInformationObject(0));
  return 1;
}

int vtkInverseKinematicsBase::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // The same time on both ports: the pose and the target of one time step.
  armature::vtk::RequestWholeAtTime(outputVector->GetInformationObject(0), inputVector, 2);
  return 1;
}

int vtkInverseKinematicsBase::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->Iterations = 0;
  this->Distance = 0.0;
  this->Reached = false;
  output->Initialize();

  vtkProblem problem;
  std::string error = armature::vtk::ReadSkeleton(input, problem.Skeleton);
  if (!error.empty())
  {
    vtkErrorMacro("invalid skeleton: " << error);
    return 0;
  }
  if (this->UseJointLimits)
  {
    error = armature::vtk::ReadJointLimits(input, problem.Skeleton, problem.Limits);
    if (!error.empty())
    {
      vtkErrorMacro("invalid joint limits: " << error);
      return 0;
    }
  }
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    problem.Targets = vtkPointSet::GetData(inputVector[1]);
    vtkDataObject* target = vtkDataObject::GetData(inputVector[1]);
    if (!problem.Targets && target)
    {
      vtkErrorMacro(
        "the target (port 1) is a " << target->GetClassName() << ", but a vtkPointSet is required");
      return 0;
    }
  }

  if (!this->Solve(problem))
  {
    vtkErrorMacro(<< problem.Error);
    return 0;
  }
  error = problem.Skeleton.UpdatePose();
  if (!error.empty())
  {
    vtkErrorMacro("the solved pose is invalid: " << error);
    return 0;
  }

  // Distances on the output's own PoseWorld: what a consumer of the output measures.
  const std::size_t goals = problem.Effectors.size();
  vtkNew<vtkDoubleArray> distances;
  distances->SetName("IKDistance");
  distances->SetNumberOfTuples(static_cast<vtkIdType>(goals));
  vtkNew<vtkIntArray> reached;
  reached->SetName("IKReached");
  reached->SetNumberOfTuples(static_cast<vtkIdType>(goals));
  bool all = goals > 0;
  double worst = 0.0;
  for (std::size_t g = 0; g < goals; ++g)
  {
    const armature::Vec3 p(
      problem.Skeleton.PoseWorld[static_cast<std::size_t>(problem.Effectors[g])][3]);
    const armature::Vec3 toTarget = problem.GoalTargets[g] - p;
    double d = glm::length(toTarget);
    if (!problem.GoalAxes.empty())
    {
      const armature::Mat4& world =
        problem.Skeleton.PoseWorld[static_cast<std::size_t>(problem.Effectors[g])];
      const armature::Vec3 axis = glm::normalize(glm::dmat3(world) * problem.GoalAxes[g]);
      const double along = glm::dot(toTarget, axis);
      d = along >= 0.0 ? glm::length(toTarget - along * axis) : d;
    }
    const bool ok = d <= this->Tolerance;
    distances->SetValue(static_cast<vtkIdType>(g), d);
    reached->SetValue(static_cast<vtkIdType>(g), ok ? 1 : 0);
    all = all && ok;
    worst = std::max(worst, d);
  }
  vtkNew<vtkIntArray> iterations;
  iterations->SetName("IKIterations");
  iterations->InsertNextValue(problem.Iterations);

  output->ShallowCopy(input);
  armature::vtk::WriteSkeleton(problem.Skeleton, output);
  vtkFieldData* fd = output->GetFieldData();
  // The solved pose is no longer the clips' pose (as after vtkSkeletonBlend and
  // vtkSkeletonRetarget): without them a writer bakes the pose instead of writing stale clips.
  armature::vtk::RemoveClips(fd);
  for (const char* name : { "IKIterations", "IKDistance", "IKReached" })
  {
    fd->RemoveArray(name);
  }
  fd->AddArray(iterations);
  fd->AddArray(distances);
  fd->AddArray(reached);

  this->Iterations = problem.Iterations;
  this->Distance = worst;
  this->Reached = all;

  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* data = output->GetInformation();
  if (outInfo->Has(SDDP::UPDATE_TIME_STEP()) &&
    (outInfo->Has(SDDP::TIME_STEPS()) || outInfo->Has(SDDP::TIME_RANGE())))
  {
    data->Set(vtkDataObject::DATA_TIME_STEP(), outInfo->Get(SDDP::UPDATE_TIME_STEP()));
  }
  else if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    data->Set(vtkDataObject::DATA_TIME_STEP(),
      input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  return 1;
}

void vtkInverseKinematicsBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Target: (" << this->Target[0] << ", " << this->Target[1] << ", "
     << this->Target[2] << ")\n";
  os << indent << "TargetPointId: " << this->TargetPointId << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "UseJointLimits: " << (this->UseJointLimits ? "On" : "Off") << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Distance: " << this->Distance << "\n";
  os << indent << "Reached: " << (this->Reached ? "true" : "false") << "\n";
}
