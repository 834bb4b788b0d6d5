// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonBuilder.h"

#include "ArmatureSkeletonIO.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <glm/gtc/matrix_transform.hpp>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkSkeletonBuilder);

struct vtkSkeletonBuilder::vtkInternals
{
  struct Joint
  {
    std::string Name;
    std::string Parent;
    armature::Mat4 RestLocal;
    bool HasPose = false;
    armature::Mat4 PoseLocal;
    bool HasInverseBind = false;
    armature::Mat4 InverseBind;
  };
  std::vector<Joint> Joints;

  Joint* Find(const char* name)
  {
    for (Joint& j : this->Joints)
    {
      if (name && j.Name == name)
      {
        return &j;
      }
    }
    return nullptr;
  }
};

vtkSkeletonBuilder::vtkSkeletonBuilder()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

vtkSkeletonBuilder::~vtkSkeletonBuilder() = default;

int vtkSkeletonBuilder::AddJoint(const char* name, const char* parent, const double restLocal[16])
{
  if (!name || !*name)
  {
    vtkErrorMacro("AddJoint: a joint needs a non-empty name");
    return -1;
  }
  if (this->Internals->Find(name))
  {
    vtkErrorMacro("AddJoint: duplicate joint name '" << name << "'");
    return -1;
  }
  vtkInternals::Joint j;
  j.Name = name;
  j.Parent = parent ? parent : "";
  j.RestLocal = armature::FromRowMajor(restLocal);
  this->Internals->Joints.push_back(j);
  this->Modified();
  return static_cast<int>(this->Internals->Joints.size()) - 1;
}

int vtkSkeletonBuilder::AddJoint(const char* name,
  const char* parent,
  double tx,
  double ty,
  double tz)
{
  double m[16] = { 1, 0, 0, tx, 0, 1, 0, ty, 0, 0, 1, tz, 0, 0, 0, 1 };
  return this->AddJoint(name, parent, m);
}

int vtkSkeletonBuilder::AddJointTRS(const char* name,
  const char* parent,
  const double translation[3],
  const double rotationXYZW[4],
  const double scale[3])
{
  const armature::Quat q = armature::QuatFromXYZW(rotationXYZW);
  const double len = glm::length(q);
  if (!(len > 0.0))
  {
    vtkErrorMacro("AddJointTRS: joint '" << (name ? name : "") << "' has a zero quaternion");
    return -1;
  }
  const armature::Mat4 m =
    armature::ComposeTRS(armature::Vec3(translation[0], translation[1], translation[2]),
      q / len,
      armature::Vec3(scale[0], scale[1], scale[2]));
  double rm[16];
  armature::ToRowMajor(m, rm);
  return this->AddJoint(name, parent, rm);
}

bool vtkSkeletonBuilder::SetJointRotation(const char* name,
  double angleDegrees,
  double ax,
  double ay,
  double az)
{
  vtkInternals::Joint* j = this->Internals->Find(name);
  const armature::Vec3 axis(ax, ay, az);
  if (!j || !(glm::length(axis) > 0.0))
  {
    vtkErrorMacro("SetJointRotation: " << (j ? "zero rotation axis" : "no joint named ")
                                       << (j ? "" : (name ? name : "(null)")));
    return false;
  }
  j->PoseLocal = j->RestLocal *
    glm::rotate(armature::Mat4(1.0), glm::radians(angleDegrees), glm::normalize(axis));
  j->HasPose = true;
  this->Modified();
  return true;
}

bool vtkSkeletonBuilder::SetJointPoseLocal(const char* name, const double poseLocal[16])
{
  vtkInternals::Joint* j = this->Internals->Find(name);
  if (!j)
  {
    vtkErrorMacro("SetJointPoseLocal: no joint named " << (name ? name : "(null)"));
    return false;
  }
  j->PoseLocal = armature::FromRowMajor(poseLocal);
  j->HasPose = true;
  this->Modified();
  return true;
}

bool vtkSkeletonBuilder::SetJointInverseBind(const char* name, const double inverseBind[16])
{
  vtkInternals::Joint* j = this->Internals->Find(name);
  if (!j)
  {
    vtkErrorMacro("SetJointInverseBind: no joint named " << (name ? name : "(null)"));
    return false;
  }
  j->InverseBind = armature::FromRowMajor(inverseBind);
  j->HasInverseBind = true;
  this->Modified();
  return true;
}

void vtkSkeletonBuilder::ResetPose()
{
  for (auto& j : this->Internals->Joints)
  {
    j.HasPose = false;
  }
  this->Modified();
}

void vtkSkeletonBuilder::RemoveAllJoints()
{
  this->Internals->Joints.clear();
  this->Modified();
}

int vtkSkeletonBuilder::GetNumberOfJoints() const
{
  return static_cast<int>(this->Internals->Joints.size());
}

int vtkSkeletonBuilder::FindJoint(const char* name) const
{
  const auto& joints = this->Internals->Joints;
  for (std::size_t i = 0; i < joints.size(); ++i)
  {
    if (name && joints[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int vtkSkeletonBuilder::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  // Skeletons are small: every piece gets the whole skeleton (so every MPI rank has it).
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkSkeletonBuilder::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const auto& joints = this->Internals->Joints;

  armature::Skeleton s;
  std::size_t withInverseBind = 0;
  for (const auto& j : joints)
  {
    s.Names.push_back(j.Name);
    s.RestLocal.push_back(j.RestLocal);
    s.PoseLocal.push_back(j.HasPose ? j.PoseLocal : j.RestLocal);
    withInverseBind += j.HasInverseBind ? 1 : 0;
    int parent = -1;
    if (!j.Parent.empty())
    {
      parent = this->FindJoint(j.Parent.c_str());
      if (parent < 0)
      {
        vtkErrorMacro("joint '" << j.Name << "' has parent '" << j.Parent
                                << "', which is not a joint of this skeleton");
        return 0;
      }
    }
    s.Parents.push_back(parent);
  }
  if (withInverseBind > 0)
  {
    if (withInverseBind != joints.size())
    {
      vtkErrorMacro(<< withInverseBind << " of " << joints.size()
                    << " joints have an inverse bind matrix; give one to every joint or none");
      return 0;
    }
    for (const auto& j : joints)
    {
      s.InverseBind.push_back(j.InverseBind);
    }
  }
  const std::string error = s.Finalize();
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  armature::vtk::WriteSkeleton(s, output);
  return 1;
}

void vtkSkeletonBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfJoints: " << this->Internals->Joints.size() << "\n";
  for (const auto& j : this->Internals->Joints)
  {
    os << indent.GetNextIndent() << j.Name << " (parent: " << (j.Parent.empty() ? "none" : j.Parent)
       << (j.HasPose ? ", posed" : "") << (j.HasInverseBind ? ", inverse bind given" : "") << ")\n";
  }
}
