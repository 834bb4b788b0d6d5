// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature skin` and `armature info` end to end: a random forest of 30+ joints with random
// TRS poses and 8 influences per vertex, written to .vtp/.vtu files, skinned by the tool and
// compared with the independent double-precision reference (1e-9 relative for double points,
// 1e-6 for float points); stored clips sampled with --time; bad input gives exit 1 and a
// message on stderr naming the problem, usage errors exit 2.
#include "ArmatureCLITestUtilities.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace armature_test;

using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

Result Run(const std::string& args)
{
  return armature_cli_test::Run(Exe, Dir, args);
}

template <class Writer>
void Write(vtkDataObject* data, const std::string& path)
{
  vtkNew<Writer> w;
  w->SetInputDataObject(data);
  w->SetFileName(path.c_str());
  w->Write();
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: TestArmatureCLI ARMATURE_EXE TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  Dir = argv[2];
  vtksys::SystemTools::MakeDirectory(Dir);

  // --- Random forests through `armature skin`.
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 4; ++trial)
  {
    const bool floatPoints = trial % 2 == 1;
    const Forest f = RandomForest(rng, 30 + 3 * trial, 1 + trial);
    vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);
    vtkSmartPointer<vtkPolyData> mesh =
      MakeMesh(rng, 3000, static_cast<int>(f.Parents.size()), 2, floatPoints);
    const std::string sk = Dir + "/skeleton" + std::to_string(trial) + ".vtp";
    Write<vtkXMLPolyDataWriter>(skeleton, sk);
    std::string in, out;
    if (trial < 2)
    {
      in = Dir + "/mesh" + std::to_string(trial) + ".vtp";
      out = Dir + "/skinned" + std::to_string(trial) + ".vtp";
      Write<vtkXMLPolyDataWriter>(mesh, in);
    }
    else
    {
      vtkNew<vtkUnstructuredGrid> grid;
      grid->SetPoints(mesh->GetPoints());
      grid->GetPointData()->ShallowCopy(mesh->GetPointData());
      in = Dir + "/mesh" + std::to_string(trial) + ".vtu";
      out = Dir + "/skinned" + std::to_string(trial) + ".vtu";
      Write<vtkXMLUnstructuredGridWriter>(grid, in);
    }
    const Result r = Run("skin \"" + in + "\" \"" + sk + "\" -o \"" + out + "\"");
    ARMATURE_CHECK(r.Code == 0);
    vtkSmartPointer<vtkPointSet> skinned;
    if (trial < 2)
    {
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName(out.c_str());
      reader->Update();
      skinned = reader->GetOutput();
    }
    else
    {
      vtkNew<vtkXMLUnstructuredGridReader> reader;
      reader->SetFileName(out.c_str());
      reader->Update();
      skinned = reader->GetOutput();
    }
    ARMATURE_CHECK(skinned && skinned->GetNumberOfPoints() == mesh->GetNumberOfPoints());
    ARMATURE_CHECK(skinned->GetPoints()->GetDataType() == (floatPoints ? VTK_FLOAT : VTK_DOUBLE));
    const double err = MaxRelativeError(f, mesh, skinned);
    std::cout << "trial " << trial << (floatPoints ? " float" : " double")
              << ": max relative error " << err << "\n";
    ARMATURE_CHECK(err < (floatPoints ? 1e-6 : 1e-9));
  }

  // --- A stored clip sampled with --time equals the filter's result at that time.
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<vtkKeyframeAnimation> anim;
  anim->SetInputConnection(arm->GetOutputPort());
  anim->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  anim->AddRotationKey("forearm", 2, 120, 0, 0, 1);
  anim->Update();
  const std::string clipFile = Dir + "/arm.vtp";
  Write<vtkXMLPolyDataWriter>(anim->GetOutput(), clipFile);
  vtkSmartPointer<vtkPolyData> armMesh = MakeMesh(rng, 200, 3, 1, false);
  const std::string armMeshFile = Dir + "/arm-mesh.vtp";
  Write<vtkXMLPolyDataWriter>(armMesh, armMeshFile);
  const std::string armOut = Dir + "/arm-skinned.vtp";
  Result r =
    Run("skin \"" + armMeshFile + "\" \"" + clipFile + "\" -o \"" + armOut + "\" --time 0.7");
  ARMATURE_CHECK(r.Code == 0);
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(armMesh);
  skin->SetSkeletonConnection(anim->GetOutputPort());
  skin->UpdateTimeStep(0.7);
  vtkNew<vtkXMLPolyDataReader> armReader;
  armReader->SetFileName(armOut.c_str());
  armReader->Update();
  for (vtkIdType v = 0; v < armMesh->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    armReader->GetOutput()->GetPoint(v, a);
    skin->GetPolyDataOutput()->GetPoint(v, b);
    for (int k = 0; k < 3; ++k)
    {
      ARMATURE_CHECK_NEAR(a[k], b[k], 0);
    }
  }

  // --- info on a skeleton and on a mesh.
  r = Run("info \"" + clipFile + "\"");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "3 joints, 1 root"));
  ARMATURE_CHECK(Contains(r.Out, "    [2] hand"));
  ARMATURE_CHECK(Contains(r.Out, "time range: 0 to 2"));
  r = Run("info \"" + clipFile + "\" --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "\"type\": \"skeleton\""));
  ARMATURE_CHECK(Contains(r.Out, "{\"index\": 2, \"name\": \"hand\", \"parent\": 1}"));
  ARMATURE_CHECK(Contains(r.Out, "\"time_range\": [0, 2]"));
  r = Run("info \"" + Dir + "/mesh0.vtp\" --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "\"influence_sets\": 2"));
  ARMATURE_CHECK(Contains(r.Out, "\"influences_per_vertex\": 8"));

  // --- Bad input: exit 1 and a message naming the problem; usage errors exit 2.
  vtkSmartPointer<vtkPolyData> bad = MakeMesh(rng, 20, 3, 1, false);
  bad->GetPointData()->GetArray("JOINTS_0")->SetComponent(7, 0, 9);
  bad->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(7, 0, 0.5);
  const std::string badFile = Dir + "/bad.vtp";
  Write<vtkXMLPolyDataWriter>(bad, badFile);
  r = Run("skin \"" + badFile + "\" \"" + clipFile + "\" -o \"" + Dir + "/never.vtp\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "vertex 7 references joint index 9"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.vtp"));
  r = Run("skin \"" + Dir + "/missing.vtp\" \"" + clipFile + "\" -o \"" + Dir + "/never.vtp\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "cannot open"));
  r = Run("skin \"" + armMeshFile + "\" \"" + armMeshFile + "\" -o \"" + Dir + "/never.vtp\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "JointName"));
  r = Run(
    "skin \"" + armMeshFile + "\" \"" + clipFile + "\" -o \"" + Dir + "/never.vtp\" --time abc");
  ARMATURE_CHECK(r.Code == 2); // a usage error, as in every command
  ARMATURE_CHECK(Contains(r.Err, "--time expects a finite number"));
  r = Run("skin \"" + armMeshFile + "\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "usage: armature skin"));
  r = Run("frobnicate");
  ARMATURE_CHECK(r.Code == 2);
  const std::string garbage = Dir + "/garbage.vtp";
  {
    std::ofstream g(garbage, std::ios::binary);
    g << "\x01\x02not xml at all\xff";
  }
  r = Run("info \"" + garbage + "\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "cannot read"));
  std::cout << "all CLI checks passed\n";
  return EXIT_SUCCESS;
}
