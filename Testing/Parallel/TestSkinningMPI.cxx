// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// MPI: every rank reads its piece of a partitioned mesh (vtkXMLPPolyDataReader) and skins it
// with the whole skeleton; rank 0 gathers the pieces through vtkMPIController and checks that
// they equal the serial result bit for bit (points and normals, matched through VertexId) and
// cover every vertex, at two times. Run with mpiexec -n 2 (any number of ranks >= 2 works).
// usage: mpiexec -n 2 TestSkinningMPI TEMP_DIR
#include "ArmatureParallelTestData.h"

#include "vtkSkinningFilter.h"

#include "vtkCommunicator.h"
#include "vtkMPIController.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLPPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

namespace
{
int failures = 0;
void Check(bool ok, int rank, const std::string& what)
{
  if (!ok)
  {
    ++failures;
    std::cerr << "rank " << rank << ": FAIL: " << what << "\n";
  }
}

void Run(vtkMultiProcessController* controller, const std::string& temp)
{
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();
  Check(ranks >= 2,
    rank,
    "run under mpiexec with at least 2 ranks (got " + std::to_string(ranks) + ")");

  vtkSmartPointer<vtkPolyData> tube = armature_test::MakeTube(65, 32);
  const std::string meshFile = temp + "/mpi_tube.pvtp";
  int written = 1;
  if (rank == 0)
  {
    vtksys::SystemTools::MakeDirectory(temp);
    written = armature_test::WritePartitioned(tube, meshFile, ranks) ? 1 : 0;
  }
  controller->Broadcast(&written, 1, 0);
  Check(written == 1, rank, "rank 0 writes " + meshFile);
  if (!written)
  {
    return;
  }

  // Each rank: its own skeleton pipeline and its piece of the mesh.
  vtkNew<vtkSkeletonBuilder> arm;
  vtkNew<vtkKeyframeAnimation> clip;
  armature_test::MakeArm(arm, clip);
  vtkNew<vtkXMLPPolyDataReader> reader;
  reader->SetFileName(meshFile.c_str());
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputConnection(reader->GetOutputPort());
  skin->SetSkeletonConnection(clip->GetOutputPort());

  for (double t : { 0.7, 1.9 })
  {
    const std::string at = "t=" + std::to_string(t) + ": ";
    Check(skin->UpdateTimeStep(t, rank, ranks, 0) == 1, rank, at + "update of this rank's piece");
    vtkNew<vtkPolyData> piece;
    piece->ShallowCopy(skin->GetOutputDataObject(0));
    const vtkIdType n = piece->GetNumberOfPoints();
    Check(n > 0 && n < tube->GetNumberOfPoints(),
      rank,
      at + "this rank skins a proper part of the mesh (" + std::to_string(n) + " points)");
    auto* skeleton = vtkPolyData::SafeDownCast(skin->GetInputDataObject(1, 0));
    Check(skeleton && skeleton->GetNumberOfPoints() == 3, rank, at + "the whole skeleton arrives");

    std::vector<vtkSmartPointer<vtkDataObject>> gathered;
    Check(controller->Gather(piece, gathered, 0) == 1, rank, at + "gather");
    if (rank != 0)
    {
      continue;
    }
    // The serial result: the whole mesh (as written to the file) in VertexId order, skinned
    // on this rank alone.
    vtkNew<vtkSkinningFilter> serialSkin;
    serialSkin->SetInputData(tube);
    serialSkin->SetSkeletonConnection(clip->GetOutputPort());
    // Pieces blend in double (their boxes differ from the whole mesh's): so does the reference.
    serialSkin->AllowSinglePrecisionOff();
    serialSkin->UpdateTimeStep(t, 0, 1, 0);
    vtkPolyData* serial = vtkPolyData::SafeDownCast(serialSkin->GetOutputDataObject(0));
    Check(serial && serial->GetNumberOfPoints() == tube->GetNumberOfPoints(),
      rank,
      at + "serial: every point");
    Check(static_cast<int>(gathered.size()) == ranks, rank, at + "one piece per rank gathered");
    if (!serial)
    {
      continue;
    }
    std::vector<char> covered(static_cast<std::size_t>(tube->GetNumberOfPoints()), 0);
    for (std::size_t r = 0; r < gathered.size(); ++r)
    {
      auto* p = vtkPolyData::SafeDownCast(gathered[r]);
      const std::string what = at + "piece of rank " + std::to_string(r);
      Check(p && p->GetNumberOfPoints() > 0, rank, what + ": not empty");
      if (p)
      {
        Check(armature_test::ComparePiece(p, serial, covered, what) == 0,
          rank,
          what + ": equals the serial result bit for bit");
      }
    }
    bool all = true;
    for (char c : covered)
    {
      all = all && c;
    }
    Check(all, rank, at + "the gathered pieces cover every vertex");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const std::string temp = argc > 1 ? argv[1] : ".";

  Run(controller, temp);

  int local = failures == 0 ? 1 : 0;
  int all = 0;
  controller->AllReduce(&local, &all, 1, vtkCommunicator::MIN_OP);
  if (controller->GetLocalProcessId() == 0)
  {
    std::cout << (all ? "all checks passed on every rank" : "checks failed") << "\n";
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return all ? 0 : 1;
}
