// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// What the glTF tests compare with: the polydata leaves of a reader's mesh output (ours or
// VTK's vtkGLTFReader), the diagonal of their bounds, and the largest point distance between
// corresponding leaves.
#ifndef GLTFTestCompare_h
#define GLTFTestCompare_h

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gltf_test
{

/// `data` itself when it is a polydata, else the polydata leaves of the composite in order.
inline std::vector<vtkPolyData*> Leaves(vtkDataObject* data)
{
  std::vector<vtkPolyData*> leaves;
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    leaves.push_back(pd);
    return leaves;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    return leaves;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
    {
      leaves.push_back(pd);
    }
  }
  return leaves;
}

/// The diagonal of the leaves' joint bounds.
inline double Diagonal(const std::vector<vtkPolyData*>& leaves)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (vtkPolyData* pd : leaves)
  {
    double b[6];
    pd->GetBounds(b);
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], b[2 * c]);
      hi[c] = std::max(hi[c], b[2 * c + 1]);
    }
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// Max point distance between corresponding leaves; -1 when the structure differs.
inline double MaxDistance(const std::vector<vtkPolyData*>& a, const std::vector<vtkPolyData*>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return -1;
  }
  double worst = 0;
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l]->GetNumberOfPoints() != b[l]->GetNumberOfPoints())
    {
      return -1;
    }
    for (vtkIdType v = 0; v < a[l]->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      a[l]->GetPoint(v, p);
      b[l]->GetPoint(v, q);
      worst = std::max(worst,
        std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
          (p[2] - q[2]) * (p[2] - q[2])));
    }
  }
  return worst;
}

} // namespace gltf_test

#endif
