// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Commands compose, run as a user would: a skeleton .vtp carries its pose, so the skeleton
// that `ik` writes skins a mesh without --time in its IK pose (with --time, its clip is
// sampled instead) and `pose` of it keeps that pose; `ik` and `render` read a .bvh directly.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

using namespace armature_test;
using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

std::string Quote(const std::string& path)
{
  return "\"" + path + "\"";
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

void Write(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->Write();
}

/// The largest distance between corresponding points; infinity when the counts differ.
double MaxDistance(vtkPolyData* a, vtkPolyData* b)
{
  if (!a || !b || a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPoints() == 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  double worst = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureComposableCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  const std::string walk = data + "/walk.bvh";

  // --- ik's skeleton carries the IK pose: `skin` with it, without --time, draws that pose
  // (not its clip's first key); with --time, the clip is sampled again.
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<vtkKeyframeAnimation> wave;
  wave->SetInputConnection(arm->GetOutputPort());
  wave->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  wave->AddRotationKey("forearm", 2, 120, 0, 0, 1);
  wave->Update();
  const std::string skeleton = Dir + "/arm.vtp", mesh = Dir + "/arm-mesh.vtp";
  Write(wave->GetOutput(), skeleton);
  std::mt19937 rng(18);
  vtkSmartPointer<vtkPolyData> armMesh = MakeMesh(rng, 300, 3, 1, false);
  Write(armMesh, mesh);
  const std::string ik = Dir + "/ik.vtp";
  Result r = Run(Exe,
    Dir,
    "ik " + Quote(skeleton) + " --effector hand --target 3,4,0 --solver two-bone -o " + Quote(ik));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "reached"));
  vtkSmartPointer<vtkPolyData> solved = ReadPolyData(ik);
  double hand[3];
  solved->GetPoint(2, hand);
  ARMATURE_CHECK_NEAR(hand[0], 3, 1e-3);
  ARMATURE_CHECK_NEAR(hand[1], 4, 1e-3);
  vtkNew<vtkSkinningFilter> reference; // the skinning of ik's PoseLocal, in process
  reference->SetInputData(armMesh);
  reference->SetSkeletonData(solved);
  reference->Update();
  const std::string skinned = Dir + "/arm-ik.vtp";
  r = Run(Exe, Dir, "skin " + Quote(mesh) + " " + Quote(ik) + " -o " + Quote(skinned));
  ARMATURE_CHECK(r.Code == 0);
  const double stored = MaxDistance(ReadPolyData(skinned), reference->GetPolyDataOutput());
  std::cout << "skin with ik's skeleton, without --time: " << stored << " from its PoseLocal\n";
  ARMATURE_CHECK(stored < 1e-12);
  r =
    Run(Exe, Dir, "skin " + Quote(mesh) + " " + Quote(ik) + " -o " + Quote(skinned) + " --time 1");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(MaxDistance(ReadPolyData(skinned), reference->GetPolyDataOutput()) > 1e-3);

  // `pose` of that skeleton keeps its pose.
  const std::string reposed = Dir + "/ik-pose.vtp";
  r = Run(Exe, Dir, "pose " + Quote(ik) + " --skeleton-out " + Quote(reposed));
  ARMATURE_CHECK(r.Code == 0);
  vtkDataArray* before = solved->GetPointData()->GetArray("PoseLocal");
  vtkSmartPointer<vtkPolyData> after = ReadPolyData(reposed);
  vtkDataArray* afterPose = after->GetPointData()->GetArray("PoseLocal");
  ARMATURE_CHECK(
    before && afterPose && before->GetNumberOfValues() == afterPose->GetNumberOfValues());
  for (vtkIdType i = 0; i < before->GetNumberOfValues(); ++i)
  {
    ARMATURE_CHECK_NEAR(
      before->GetVariantValue(i).ToDouble(), afterPose->GetVariantValue(i).ToDouble(), 1e-12);
  }
  r = Run(Exe, Dir, "pose " + Quote(ik) + " --clip x --skeleton-out " + Quote(reposed));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--clip takes an index (or none) for a .vtp skeleton"));

  // --- A BVH take directly.
  r = Run(Exe,
    Dir,
    "ik " + Quote(walk) + " --effector LeftFoot --target 5,0,5 --time 1 -o " +
      Quote(Dir + "/walk-ik.vtp"));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "armature ik: ccd, LeftFoot: distance "));
  ARMATURE_CHECK(Contains(r.Out, " at time 1"));
  ARMATURE_CHECK(vtksys::SystemTools::FileExists(Dir + "/walk-ik.vtp"));
  if (std::getenv("DISPLAY"))
  {
    r = Run(
      Exe, Dir, "render " + Quote(walk) + " --time 1 --size 64x48 -o " + Quote(Dir + "/walk.png"));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Out, "(walk.bvh at t = 1)"));
    ARMATURE_CHECK(vtksys::SystemTools::FileExists(Dir + "/walk.png"));
  }
  r = Run(
    Exe, Dir, "render " + Quote(walk) + " " + Quote(skeleton) + " -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "a BVH take is one skeleton with one clip"));
  return EXIT_SUCCESS;
}
