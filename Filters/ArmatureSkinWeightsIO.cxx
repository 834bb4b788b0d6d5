// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureSkinWeightsIO.h"

#include "ArmatureInfluenceIO.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedIntArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace armature
{
namespace vtk
{

void CollectTriangles(vtkPolyData* mesh, std::vector<std::int64_t>& triangles)
{
  triangles.clear();
  if (vtkCellArray* polys = mesh->GetPolys())
  {
    auto it = ::vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType i = 1; i + 1 < n; ++i)
      {
        triangles.insert(triangles.end(), { ids[0], ids[i], ids[i + 1] });
      }
    }
  }
  if (vtkCellArray* strips = mesh->GetStrips())
  {
    auto it = ::vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i + 2 < n; ++i)
      {
        if (i % 2 == 0)
        {
          triangles.insert(triangles.end(), { ids[i], ids[i + 1], ids[i + 2] });
        }
        else
        {
          triangles.insert(triangles.end(), { ids[i + 1], ids[i], ids[i + 2] });
        }
      }
    }
  }
}

std::string ReadWeights(vtkPointData* pd, std::int64_t numberOfPoints, VertexWeights& out)
{
  InfluenceArrays read;
  std::string error = ReadInfluenceSets(pd, numberOfPoints, read);
  if (!error.empty())
  {
    return error;
  }
  const std::vector<vtkDataArray*>& joints = read.Joints;
  const std::vector<vtkDataArray*>& weights = read.Weights;
  int k = 0;
  for (vtkDataArray* j : joints)
  {
    k += j->GetNumberOfComponents();
  }
  out.Resize(static_cast<std::size_t>(numberOfPoints), k);
  for (std::int64_t v = 0; v < numberOfPoints; ++v)
  {
    int slot = 0;
    for (std::size_t s = 0; s < joints.size(); ++s)
    {
      const int c = joints[s]->GetNumberOfComponents();
      for (int i = 0; i < c; ++i, ++slot)
      {
        const double w = weights[s]->GetComponent(v, i);
        const double j = joints[s]->GetComponent(v, i);
        if (!std::isfinite(w) || w < 0.0)
        {
          std::ostringstream os;
          os << "vertex " << v << " has weight " << w << " (WEIGHTS_" << s << " component " << i
             << "); weights must be finite and non-negative";
          return os.str();
        }
        if (w != 0.0 && (j < 0 || j > 2147483647.0))
        {
          std::ostringstream os;
          os << "vertex " << v << " references joint " << j << " (JOINTS_" << s << " component "
             << i << ")";
          return os.str();
        }
        const std::size_t at = static_cast<std::size_t>(k) * static_cast<std::size_t>(v) +
          static_cast<std::size_t>(slot);
        out.Joints[at] = w != 0.0 ? static_cast<int>(j) : 0;
        out.Weights[at] = w;
      }
    }
  }
  return std::string();
}

void WriteWeights(const VertexWeights& weights, vtkPointData* pd)
{
  for (int a = pd->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    const char* name = pd->GetArrayName(a);
    if (name &&
      (std::string(name).rfind("JOINTS_", 0) == 0 || std::string(name).rfind("WEIGHTS_", 0) == 0))
    {
      pd->RemoveArray(a);
    }
  }
  const int k = weights.Influences;
  const std::size_t nv = weights.NumberOfVertices;
  const int sets = (k + 3) / 4;
  const int maxJoint =
    weights.Joints.empty() ? 0 : *std::max_element(weights.Joints.begin(), weights.Joints.end());
  for (int s = 0; s < sets; ++s)
  {
    vtkSmartPointer<vtkDataArray> ja;
    if (maxJoint > 65535)
    {
      ja = vtkSmartPointer<vtkUnsignedIntArray>::New();
    }
    else
    {
      ja = vtkSmartPointer<vtkUnsignedShortArray>::New();
    }
    vtkNew<vtkFloatArray> wa;
    ja->SetName(("JOINTS_" + std::to_string(s)).c_str());
    wa->SetName(("WEIGHTS_" + std::to_string(s)).c_str());
    ja->SetNumberOfComponents(4);
    wa->SetNumberOfComponents(4);
    ja->SetNumberOfTuples(static_cast<vtkIdType>(nv));
    wa->SetNumberOfTuples(static_cast<vtkIdType>(nv));
    float* w = wa->GetPointer(0);
    for (std::size_t v = 0; v < nv; ++v)
    {
      for (int i = 0; i < 4; ++i)
      {
        const int slot = 4 * s + i;
        const bool used = slot < k;
        const std::size_t at = static_cast<std::size_t>(k) * v + static_cast<std::size_t>(slot);
        const double x = used ? weights.Weights[at] : 0.0;
        const int j = used && x > 0.0 ? weights.Joints[at] : 0;
        w[4 * v + static_cast<std::size_t>(i)] = static_cast<float>(x);
        ja->SetComponent(static_cast<vtkIdType>(v), i, j);
      }
    }
    pd->AddArray(ja);
    pd->AddArray(wa);
  }
}

} // namespace vtk
} // namespace armature
