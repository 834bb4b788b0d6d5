// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Pieces without MPI: the mesh port of vtkSkinningFilter follows the requested piece, the
// skeleton port always gets the whole skeleton, and the skeleton sources (vtkSkeletonBuilder,
// vtkSkeletonReader, vtkBVHReader) output the whole skeleton for any piece. The skinned pieces of a
// partitioned file (vtkXMLPPolyDataReader) equal the serial result bit for bit.
// usage: TestSkinningPieces TEMP_DIR [BVH_FILE]
#include "ArmatureParallelTestData.h"

#include "vtkBVHReader.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    ++failures;
    std::cerr << "FAIL: " << what << "\n";
  }
}
using SDDP = vtkStreamingDemandDrivenPipeline;
} // namespace

int main(int argc, char* argv[])
{
  const std::string temp = argc > 1 ? argv[1] : ".";
  vtksys::SystemTools::MakeDirectory(temp);

  vtkNew<vtkSkeletonBuilder> arm;
  vtkNew<vtkKeyframeAnimation> clip;
  armature_test::MakeArm(arm, clip);

  // Sources: the whole skeleton for every piece (asked first for a piece other than 0, so
  // no earlier whole output can stand in), and they say they can handle the request.
  for (int piece : { 2, 1, 0 })
  {
    vtkNew<vtkSkeletonBuilder> fresh;
    vtkNew<vtkKeyframeAnimation> freshClip;
    armature_test::MakeArm(fresh, freshClip);
    freshClip->UpdatePiece(piece, 3, 0);
    Check(freshClip->GetOutput()->GetNumberOfPoints() == 3,
      "vtkSkeletonBuilder -> vtkKeyframeAnimation piece " + std::to_string(piece) +
        "/3 has the 3 joints");
  }
  arm->UpdatePiece(1, 3, 0);
  Check(arm->GetOutputInformation(0)->Get(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST()) == 1,
    "vtkSkeletonBuilder sets CAN_HANDLE_PIECE_REQUEST");

  const std::string skeletonFile = temp + "/pieces_skeleton.vtp";
  clip->UpdateTimeStep(0);
  vtkNew<vtkXMLPolyDataWriter> skeletonWriter;
  skeletonWriter->SetInputConnection(clip->GetOutputPort());
  skeletonWriter->SetFileName(skeletonFile.c_str());
  Check(skeletonWriter->Write() == 1, "write " + skeletonFile);
  vtkNew<vtkSkeletonReader> wholeReader;
  wholeReader->SetFileName(skeletonFile.c_str());
  wholeReader->UpdateTimeStep(1.5, 0, 1, 0);
  vtkPolyData* whole = wholeReader->GetOutput();
  vtkNew<vtkSkeletonReader> skeletonReader;
  skeletonReader->SetFileName(skeletonFile.c_str());
  skeletonReader->UpdateTimeStep(1.5, 2, 3, 0);
  vtkPolyData* piece2 = skeletonReader->GetOutput();
  Check(piece2->GetNumberOfPoints() == 3, "vtkSkeletonReader piece 2/3 has the 3 joints");
  Check(skeletonReader->GetOutputInformation(0)->Get(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST()) == 1,
    "vtkSkeletonReader sets CAN_HANDLE_PIECE_REQUEST");
  if (piece2->GetNumberOfPoints() == 3)
  {
    for (vtkIdType j = 0; j < 3; ++j)
    {
      double a[3], b[3];
      piece2->GetPoint(j, a);
      whole->GetPoint(j, b);
      Check(std::memcmp(a, b, sizeof a) == 0,
        "vtkSkeletonReader piece 2/3: joint " + std::to_string(j) + " posed as in the whole");
    }
  }

  // The BVH reader too (walk.bvh: 1 root, joints and End Sites).
  if (argc > 2)
  {
    vtkNew<vtkBVHReader> bvh;
    bvh->SetFileName(argv[2]);
    bvh->UpdatePiece(1, 2, 0);
    Check(bvh->GetNumberOfJoints() > 1 &&
        bvh->GetOutput()->GetNumberOfPoints() == bvh->GetNumberOfJoints(),
      "vtkBVHReader piece 1/2 has every joint (" +
        std::to_string(bvh->GetOutput()->GetNumberOfPoints()) + " of " +
        std::to_string(bvh->GetNumberOfJoints()) + ")");
  }

  // The mesh, as a partitioned file of 3 pieces.
  vtkSmartPointer<vtkPolyData> tube = armature_test::MakeTube(33, 24);
  const std::string meshFile = temp + "/pieces_tube.pvtp";
  Check(armature_test::WritePartitioned(tube, meshFile, 3), "write " + meshFile);

  // The serial result: the whole mesh in memory, in VertexId order.
  vtkNew<vtkSkinningFilter> serialSkin;
  serialSkin->SetInputData(tube);
  serialSkin->SetSkeletonConnection(clip->GetOutputPort());
  // Pieces blend in double (their boxes differ from the whole mesh's): so does the reference.
  serialSkin->AllowSinglePrecisionOff();

  // The default whole-mesh run may blend in single precision: within 1e-6 of the diagonal.
  vtkNew<vtkSkinningFilter> defaultSkin;
  defaultSkin->SetInputData(tube);
  defaultSkin->SetSkeletonConnection(clip->GetOutputPort());

  vtkNew<vtkXMLPPolyDataReader> pieceReader;
  pieceReader->SetFileName(meshFile.c_str());
  vtkNew<vtkSkinningFilter> pieceSkin;
  pieceSkin->SetInputConnection(pieceReader->GetOutputPort());
  pieceSkin->SetSkeletonConnection(clip->GetOutputPort());

  for (double t : { 0.7, 1.9 })
  {
    const std::string at = "t=" + std::to_string(t) + ": ";
    serialSkin->UpdateTimeStep(t);
    vtkNew<vtkPolyData> serial;
    serial->DeepCopy(serialSkin->GetOutput());
    Check(serial->GetNumberOfPoints() == tube->GetNumberOfPoints(), at + "serial: every point");
    defaultSkin->UpdateTimeStep(t);
    vtkPolyData* fast = vtkPolyData::SafeDownCast(defaultSkin->GetOutputDataObject(0));
    Check(fast && fast->GetNumberOfPoints() == tube->GetNumberOfPoints(), at + "default run");
    double worst = fast ? 0.0 : 1e300;
    for (vtkIdType v = 0; fast && v < tube->GetNumberOfPoints(); ++v)
    {
      double a[3], b[3];
      serial->GetPoint(v, a);
      fast->GetPoint(v, b);
      worst = std::max(worst,
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2])));
    }
    Check(worst <= 1e-6 * tube->GetLength(),
      at + "the default run is within 1e-6 of the diagonal of the double one (" +
        std::to_string(worst) + ")");

    std::vector<char> covered(static_cast<std::size_t>(tube->GetNumberOfPoints()), 0);
    for (int piece = 0; piece < 3; ++piece)
    {
      const std::string what = at + "piece " + std::to_string(piece) + "/3";
      Check(pieceSkin->UpdateTimeStep(t, piece, 3, 0) == 1, what + ": update");
      vtkPolyData* out = vtkPolyData::SafeDownCast(pieceSkin->GetOutputDataObject(0));
      vtkInformation* meshInfo = pieceSkin->GetInputInformation(0, 0);
      vtkInformation* skeletonInfo = pieceSkin->GetInputInformation(1, 0);
      Check(meshInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) == piece &&
          meshInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) == 3,
        what + ": the mesh port is asked for this piece");
      Check(skeletonInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) == 0 &&
          skeletonInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) == 1,
        what + ": the skeleton port is asked for the whole skeleton");
      Check(pieceSkin->GetInputDataObject(1, 0) &&
          vtkPolyData::SafeDownCast(pieceSkin->GetInputDataObject(1, 0))->GetNumberOfPoints() == 3,
        what + ": the whole skeleton arrives");
      Check(
        out && out->GetNumberOfPoints() > 0 && out->GetNumberOfPoints() < tube->GetNumberOfPoints(),
        what + ": a proper part of the mesh (" +
          std::to_string(out ? out->GetNumberOfPoints() : -1) + " points)");
      if (out)
      {
        Check(armature_test::ComparePiece(out, serial, covered, what) == 0,
          what + ": equals the serial result bit for bit");
      }
    }
    bool all = true;
    for (char c : covered)
    {
      all = all && c;
    }
    Check(all, at + "the pieces cover every vertex");
  }

  if (failures)
  {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "all checks passed\n";
  return 0;
}
