// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureInfluenceIO.h"

#include "ArmatureSkeletonIO.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <cstring>

namespace armature
{
namespace vtk
{

namespace
{

// The view the core reads of one contiguous pair; the only place that fills InfluenceSet.
InfluenceSet MakeSet(vtkDataArray* joints, vtkDataArray* weights)
{
  InfluenceSet set;
  ToScalarType(joints->GetDataType(), set.JointType);
  ToScalarType(weights->GetDataType(), set.WeightType);
  set.Components = joints->GetNumberOfComponents();
  set.Joints = RawBytes(joints->GetVoidPointer(0),
    static_cast<std::size_t>(joints->GetNumberOfValues()),
    set.JointType);
  set.Weights = RawBytes(weights->GetVoidPointer(0),
    static_cast<std::size_t>(weights->GetNumberOfValues()),
    set.WeightType);
  return set;
}

// The set number s of an array named JOINTS_<s> or WEIGHTS_<s> (s decimal digits), or -1 for
// other names.
long SetNumber(const char* name)
{
  for (const char* prefix : { "JOINTS_", "WEIGHTS_" })
  {
    const std::size_t len = std::strlen(prefix);
    if (name && std::strncmp(name, prefix, len) == 0)
    {
      const char* digits = name + len;
      char* end = nullptr;
      const long s = std::strtol(digits, &end, 10);
      return end != digits && *end == '\0' && *digits >= '0' && *digits <= '9' ? s : -1;
    }
  }
  return -1;
}

} // namespace

std::string ReadInfluenceSets(vtkPointData* pd, vtkIdType numberOfPoints, InfluenceArrays& out)
{
  out = InfluenceArrays();
  for (int s = 0;; ++s)
  {
    const std::string jn = "JOINTS_" + std::to_string(s);
    const std::string wn = "WEIGHTS_" + std::to_string(s);
    vtkAbstractArray* ja = pd->GetAbstractArray(jn.c_str());
    vtkAbstractArray* wa = pd->GetAbstractArray(wn.c_str());
    if (!ja && !wa)
    {
      break;
    }
    if (!ja || !wa)
    {
      return "the mesh has " + (ja ? jn : wn) + " but no " + (ja ? wn : jn) + " point array";
    }
    vtkDataArray* j = vtkDataArray::SafeDownCast(ja);
    vtkDataArray* w = vtkDataArray::SafeDownCast(wa);
    ScalarType type = ScalarType::UInt16;
    if (!j || !IsIntegerArray(j) || !ToScalarType(j->GetDataType(), type))
    {
      return jn + " must be an integer array, not " + ja->GetDataTypeAsString();
    }
    if (!w || (w->GetDataType() != VTK_FLOAT && w->GetDataType() != VTK_DOUBLE))
    {
      return wn + " must be a float or double array, not " + wa->GetDataTypeAsString();
    }
    if (j->GetNumberOfComponents() != w->GetNumberOfComponents())
    {
      return jn + " has " + std::to_string(j->GetNumberOfComponents()) + " components but " + wn +
        " has " + std::to_string(w->GetNumberOfComponents());
    }
    if (j->GetNumberOfTuples() != numberOfPoints || w->GetNumberOfTuples() != numberOfPoints)
    {
      return jn + "/" + wn + " must have one tuple per point (" + std::to_string(numberOfPoints) +
        ")";
    }
    out.Stamp.emplace_back(j, j->GetMTime());
    out.Stamp.emplace_back(w, w->GetMTime());
    j = Contiguous(j, out.Keep);
    w = Contiguous(w, out.Keep);
    out.Joints.push_back(j);
    out.Weights.push_back(w);
    out.Sets.push_back(MakeSet(j, w));
  }
  const long found = static_cast<long>(out.Sets.size());
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    if (SetNumber(pd->GetArrayName(a)) >= found)
    {
      return std::string("the mesh has ") + pd->GetArrayName(a) +
        " but the influence sets must be numbered from 0 without gaps (found " +
        std::to_string(found) + ")";
    }
  }
  if (found == 0)
  {
    return "the mesh has no JOINTS_0/WEIGHTS_0 point arrays";
  }
  return std::string();
}

} // namespace vtk
} // namespace armature
