// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureMorphIO.h"

#include "ArmatureSkeletonIO.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace armature
{
namespace vtk
{

std::string ReadMorphTargets(vtkDataSet* mesh,
  vtkIdType numberOfPoints,
  ScalarType type,
  MorphArrays& out)
{
  out = MorphArrays();
  out.Type = type;
  vtkDataArray* weights = mesh->GetFieldData()->GetArray("MorphWeights");
  if (!weights)
  {
    if (mesh->GetFieldData()->GetAbstractArray("MorphWeights"))
    {
      return "MorphWeights must be a numeric array";
    }
    return std::string();
  }
  if (weights->GetNumberOfComponents() != 1)
  {
    return "MorphWeights must have 1 component, not " +
      std::to_string(weights->GetNumberOfComponents());
  }
  const vtkIdType targets = weights->GetNumberOfTuples();
  for (vtkIdType k = 0; k < targets; ++k)
  {
    const double w = weights->GetComponent(k, 0);
    if (!std::isfinite(w))
    {
      return "MorphWeights value " + std::to_string(k) + " is NaN or infinite";
    }
    out.Weights.push_back(w);
  }
  out.Targets.resize(static_cast<std::size_t>(targets));
  const int vtkType = type == ScalarType::Float64 ? VTK_DOUBLE : VTK_FLOAT;
  vtkPointData* pd = mesh->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    const char* cname = pd->GetArrayName(i);
    const std::string name = cname ? cname : "";
    static const char* const prefixes[] = { "MorphPosition_", "MorphNormal_", "MorphTangent_" };
    int which = -1;
    for (int p = 0; p < 3; ++p)
    {
      if (name.rfind(prefixes[p], 0) == 0)
      {
        which = p;
      }
    }
    if (which < 0)
    {
      continue;
    }
    const std::string digits = name.substr(std::char_traits<char>::length(prefixes[which]));
    if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    {
      continue; // not a delta array's name
    }
    const long k = std::stol(digits);
    if (k >= targets)
    {
      return name + " is a delta of target " + digits + " but MorphWeights has " +
        std::to_string(targets) + " targets";
    }
    vtkDataArray* a = pd->GetArray(i);
    if (!a)
    {
      return name + " must be a numeric array";
    }
    if (a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != numberOfPoints)
    {
      return name + " must have 3 components and " + std::to_string(numberOfPoints) +
        " tuples (one per point), not " + std::to_string(a->GetNumberOfComponents()) + " and " +
        std::to_string(a->GetNumberOfTuples());
    }
    if (a->GetDataType() != vtkType)
    {
      vtkSmartPointer<vtkDataArray> copy =
        vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
      copy->DeepCopy(a);
      out.Keep.push_back(copy);
      a = copy;
    }
    a = Contiguous(a, out.Keep);
    const ConstBytes bytes =
      RawBytes(a->GetVoidPointer(0), static_cast<std::size_t>(a->GetNumberOfValues()), type);
    MorphTarget& t = out.Targets[static_cast<std::size_t>(k)];
    (which == 0 ? t.Positions : which == 1 ? t.Normals : t.Tangents) = bytes;
  }
  return std::string();
}

} // namespace vtk
} // namespace armature
