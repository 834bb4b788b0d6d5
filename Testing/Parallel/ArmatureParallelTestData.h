// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Shared data of the piece and MPI tests: the sample arm (skeleton with its bending clip) and a
// tube along it, with a VertexId point array that survives the split into pieces, so that a
// skinned piece can be compared point by point with the serial result.
#ifndef ArmatureParallelTestData_h
#define ArmatureParallelTestData_h

#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkExtractPolyDataPiece.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace armature_test
{

// Upper arm, forearm (4 along x), hand (3 along x); the clip bends the elbow to 90 degrees and
// the wrist to -45 over [0, 2]. `clip` is the skeleton port's source.
inline void MakeArm(vtkSkeletonBuilder* arm, vtkKeyframeAnimation* clip)
{
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  clip->SetInputConnection(arm->GetOutputPort());
  clip->SetClipName("bend");
  clip->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  clip->AddRotationKey("forearm", 2, 90, 0, 0, 1);
  clip->AddRotationKey("hand", 0, 0, 0, 0, 1);
  clip->AddRotationKey("hand", 2, -45, 0, 0, 1);
}

// A tube of `rings` x `sides` points along x in [0, 8], radius 0.4, quads between rings;
// JOINTS_0 (unsigned char x4) / WEIGHTS_0 (float x4) blend across the elbow and the wrist,
// Normals, and VertexId (the point's index in this whole mesh).
inline vtkSmartPointer<vtkPolyData> MakeTube(int rings, int sides)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("VertexId");
  for (int r = 0; r < rings; ++r)
  {
    const double x = 8.0 * r / (rings - 1);
    // Share of the child bone across each joint, linear over +-1.
    const double elbow = std::min(1.0, std::max(0.0, (x - 3.0) / 2.0));
    const double wrist = std::min(1.0, std::max(0.0, (x - 6.0) / 2.0));
    const float w[4] = { static_cast<float>(1 - elbow),
      static_cast<float>(elbow - wrist),
      static_cast<float>(wrist),
      0.f };
    for (int s = 0; s < sides; ++s)
    {
      const double a = 2 * M_PI * s / sides;
      points->InsertNextPoint(x, 0.4 * std::cos(a), 0.4 * std::sin(a));
      normals->InsertNextTuple3(0, std::cos(a), std::sin(a));
      const unsigned char j[4] = { 0, 1, 2, 0 };
      joints->InsertNextTypedTuple(j);
      weights->InsertNextTypedTuple(w);
      ids->InsertNextValue(ids->GetNumberOfTuples());
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const vtkIdType q[4] = { r * sides + s,
        r * sides + (s + 1) % sides,
        (r + 1) * sides + (s + 1) % sides,
        (r + 1) * sides + s };
      quads->InsertNextCell(4, q);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  mesh->GetPointData()->AddArray(ids);
  return mesh;
}

// Writes `mesh` as a partitioned file (`path`.pvtp and one .vtp per piece), split into
// `pieces` by vtkExtractPolyDataPiece, all from the calling process. Returns false on a write
// error.
inline bool WritePartitioned(vtkPolyData* mesh, const std::string& path, int pieces)
{
  vtkNew<vtkExtractPolyDataPiece> split;
  split->SetInputData(mesh);
  vtkNew<vtkXMLPPolyDataWriter> writer;
  writer->SetInputConnection(split->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->SetNumberOfPieces(pieces);
  writer->SetStartPiece(0);
  writer->SetEndPiece(pieces - 1);
  // One process writes every piece: no collective calls on the global (MPI) controller.
  writer->SetController(nullptr);
  return writer->Write() == 1;
}

// Compares a skinned piece with the serial result point by point through VertexId: points
// and normals must be bitwise equal. Marks the ids seen in `covered`. Returns the number of
// mismatches (each one printed, up to a few).
inline int ComparePiece(vtkPolyData* piece,
  vtkPolyData* serial,
  std::vector<char>& covered,
  const std::string& what)
{
  auto* ids = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetArray("VertexId"));
  if (!ids || !piece->GetPoints() || !serial->GetPoints())
  {
    std::cerr << what << ": no VertexId array or no points\n";
    return 1;
  }
  vtkDataArray* pn = piece->GetPointData()->GetNormals();
  vtkDataArray* sn = serial->GetPointData()->GetNormals();
  if (!pn || !sn)
  {
    std::cerr << what << ": normals missing\n";
    return 1;
  }
  int bad = 0;
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    const vtkIdType v = ids->GetValue(i);
    if (v < 0 || v >= serial->GetNumberOfPoints())
    {
      std::cerr << what << ": VertexId " << v << " out of range\n";
      return bad + 1;
    }
    covered[v] = 1;
    double a[3], b[3], na[3], nb[3];
    piece->GetPoint(i, a);
    serial->GetPoint(v, b);
    pn->GetTuple(i, na);
    sn->GetTuple(v, nb);
    if (std::memcmp(a, b, sizeof a) != 0 || std::memcmp(na, nb, sizeof na) != 0)
    {
      if (bad++ < 5)
      {
        std::cerr.precision(17);
        std::cerr << what << ": vertex " << v << " is (" << a[0] << ", " << a[1] << ", " << a[2]
                  << ") but (" << b[0] << ", " << b[1] << ", " << b[2] << ") serially\n";
      }
    }
  }
  return bad;
}

} // namespace armature_test

#endif
