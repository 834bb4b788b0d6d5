// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Commands compose, run as a user would: a skeleton .vtp carries its pose, so the skeleton
// that `ik` writes skins a mesh without --time in its IK pose (with --time, its clip is
// sampled instead) and `pose` of it keeps that pose; `ik` and `render` read a .bvh directly.
// A posed mesh (`ik --mesh-out`) says so (field array SkinnedAtTime) and is never skinned
// twice: `render` draws it as is (its points compared with the in-process IK pipeline), with
// its skeleton over it when given; `skin` of it is an error.
#include "vtkFABRIKInverseKinematics.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkAbstractArray.h"
#include "vtkAppendPolyData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVariant.h"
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
/// The largest distance between the points of `a` and those of `b`'s polydata blocks taken
/// one after the other (what `ik --mesh-out MESH.vtp` appends); infinity when counts differ.
double MaxDistance(vtkPolyData* a, vtkMultiBlockDataSet* b)
{
  vtkIdType offset = 0;
  double worst = 0;
  for (unsigned int k = 0; a && b && k < b->GetNumberOfBlocks(); ++k)
  {
    auto* block = vtkPolyData::SafeDownCast(b->GetBlock(k));
    for (vtkIdType v = 0; block && v < block->GetNumberOfPoints(); ++v)
    {
      if (offset + v >= a->GetNumberOfPoints())
      {
        return std::numeric_limits<double>::infinity();
      }
      double p[3], q[3];
      a->GetPoint(offset + v, p);
      block->GetPoint(v, q);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
    offset += block ? block->GetNumberOfPoints() : 0;
  }
  return a && offset > 0 && offset == a->GetNumberOfPoints()
    ? worst
    : std::numeric_limits<double>::infinity();
}

double SkinnedAtTime(vtkPolyData* mesh)
{
  vtkDataArray* a = mesh ? mesh->GetFieldData()->GetArray("SkinnedAtTime") : nullptr;
  return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0)
                                          : std::numeric_limits<double>::infinity();
}

/// The chain `ik -o ik.vtp --mesh-out ikm.vtp` -> render, pose, skin, as a user runs it.
int PosedMeshChain(const std::string& data)
{
  const std::string figure = data + "/RiggedFigure.gltf";
  const double t = 0.5;
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(figure.c_str());
  reader->UpdateInformation();
  reader->GetOutputInformation(1)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), t);
  reader->Update(1);
  vtkPolyData* pose = reader->GetSkeletonOutput();
  const vtkIdType
    upper =
      pose->GetPointData()->GetAbstractArray("JointName")->LookupValue(vtkVariant("arm_joint_L_1")),
    hand =
      pose->GetPointData()->GetAbstractArray("JointName")->LookupValue(vtkVariant("arm_joint_L_3"));
  ARMATURE_CHECK(upper >= 0 && hand >= 0);
  double a[3], b[3], target[3];
  pose->GetPoint(upper, a);
  pose->GetPoint(hand, b);
  for (int k = 0; k < 3; ++k)
  {
    target[k] = a[k] + 0.8 * (b[k] - a[k]) + (k == 1 ? 0.05 : 0.0);
  }
  // The in-process reference: the same IK, and the bind-pose mesh skinned by it.
  vtkNew<vtkFABRIKInverseKinematics> ik;
  ik->SetInputConnection(reader->GetOutputPort(1));
  ik->SetEffector("arm_joint_L_3");
  ik->SetRoot("arm_joint_L_1");
  ik->SetTarget(target);
  ik->SetTolerance(1e-7);
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(ik->GetOutputPort());
  skinning->UpdateTimeStep(t);
  auto* expected = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
  ARMATURE_CHECK(expected && expected->GetNumberOfBlocks() > 0);

  const std::string ikSkeleton = Dir + "/ik-figure.vtp", ikMesh = Dir + "/ikm-figure.vtp";
  std::ostringstream targetText;
  targetText.precision(17);
  targetText << target[0] << "," << target[1] << "," << target[2];
  Result r = Run(Exe,
    Dir,
    "ik " + Quote(figure) +
      " --effector arm_joint_L_3 --root arm_joint_L_1 --solver fabrik --tolerance 1e-7 --target " +
      targetText.str() + " --time 0.5 -o " + Quote(ikSkeleton) + " --mesh-out " + Quote(ikMesh));
  ARMATURE_CHECK(r.Code == 0);
  vtkSmartPointer<vtkPolyData> posed = ReadPolyData(ikMesh);
  ARMATURE_CHECK(MaxDistance(posed, expected) < 1e-6);
  // The posed mesh says so, with the time it was skinned at.
  ARMATURE_CHECK(SkinnedAtTime(posed) == t);
  r = Run(Exe, Dir, "info " + Quote(ikMesh));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "posed by skinning (field array SkinnedAtTime = 0.5)"));

  // `skin` refuses to pose it a second time, naming the array; nothing is written.
  const std::string twice = Dir + "/twice.vtp";
  vtksys::SystemTools::RemoveFile(twice);
  r = Run(Exe, Dir, "skin " + Quote(ikMesh) + " " + Quote(ikSkeleton) + " -o " + Quote(twice));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "is already posed (field array SkinnedAtTime = 0.5)"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(twice));

  // `pose` of ik's skeleton keeps the IK pose (its hand on the target).
  const std::string reposed = Dir + "/ik-figure-pose.vtp";
  r = Run(Exe, Dir, "pose " + Quote(ikSkeleton) + " --skeleton-out " + Quote(reposed));
  ARMATURE_CHECK(r.Code == 0);
  double handAfter[3];
  ReadPolyData(reposed)->GetPoint(hand, handAfter);
  ARMATURE_CHECK(std::sqrt(vtkMath::Distance2BetweenPoints(handAfter, target)) < 1e-6);

  if (!std::getenv("DISPLAY"))
  {
    return EXIT_SUCCESS;
  }
  // `render ikm.vtp`: drawn as is. The drawn mesh (--scene-out, the tests' view of what the
  // picture holds) is the IK pose, not a second skinning of it.
  const std::string alone = Dir + "/posed-alone", withSkeleton = Dir + "/posed-skeleton";
  r = Run(Exe,
    Dir,
    "render " + Quote(ikMesh) + " --size 160x120 -o " + Quote(alone + ".png") + " --scene-out " +
      Quote(alone));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "posed (field array SkinnedAtTime = 0.5)"));
  ARMATURE_CHECK(MaxDistance(ReadPolyData(alone + "/mesh.vtp"), expected) < 1e-6);
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(alone + "/skeleton.vtp"));

  // `render ikm.vtp ik.vtp`: the same mesh, with ik's skeleton (its stored pose) over it.
  r = Run(Exe,
    Dir,
    "render " + Quote(ikMesh) + " " + Quote(ikSkeleton) + " --size 160x120 -o " +
      Quote(withSkeleton + ".png") + " --scene-out " + Quote(withSkeleton));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(MaxDistance(ReadPolyData(withSkeleton + "/mesh.vtp"), expected) < 1e-6);
  vtkSmartPointer<vtkPolyData> drawnSkeleton = ReadPolyData(withSkeleton + "/skeleton.vtp");
  ARMATURE_CHECK(MaxDistance(drawnSkeleton, ik->GetOutput()) < 1e-6);

  // A posed mesh is one pose: options that sample or skin it are errors naming the array.
  for (const char* option : { "--time 0.2", "--frames frames", "--clip 0", "--gpu" })
  {
    r = Run(Exe,
      Dir,
      "render " + Quote(ikMesh) + " " + Quote(ikSkeleton) + " " + option + " -o " +
        Quote(Dir + "/never.png"));
    ARMATURE_CHECK(r.Code == 1);
    ARMATURE_CHECK(Contains(r.Err, "is already posed (field array SkinnedAtTime = 0.5)"));
  }
  r = Run(Exe, Dir, "render " + Quote(ikMesh) + " --skeleton -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "need the skeleton of the posed mesh"));
  // A bind-pose mesh alone is neither a skeleton nor posed: nothing to draw it with.
  r = Run(Exe, Dir, "render " + Quote(Dir + "/arm-mesh.vtp") + " -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "is neither a skeleton (no JointName array) nor a posed mesh"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.png"));
  return EXIT_SUCCESS;
}

// Multi-block meshes (.vtm, one block per primitive, as `convert` and `pose -o X.vtm` write
// them) go through `skin` and `render` like single meshes: skinned block by block, a posed one
// drawn as is. Oracle: RiggedFigure skinned in-process at the same time.
int MultiBlockMeshes(const std::string& data)
{
  const std::string figure = data + "/RiggedFigure.gltf";
  const std::string bind = Dir + "/figure.vtm", skeleton = Dir + "/figure_skeleton.vtp";
  Result r = Run(Exe, Dir, "convert " + Quote(figure) + " " + Quote(bind));
  ARMATURE_CHECK(r.Code == 0);
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(figure.c_str());
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputConnection(0, reader->GetOutputPort(0));
  skin->SetInputConnection(1, reader->GetOutputPort(1));
  skin->UpdateTimeStep(0.5);
  // The blocks' points in block order, as the tool's --scene-out appends them.
  vtkNew<vtkAppendPolyData> append;
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(skin->GetOutputDataObject(0));
  ARMATURE_CHECK(blocks && blocks->GetNumberOfBlocks() > 0);
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    append->AddInputData(vtkPolyData::SafeDownCast(blocks->GetBlock(b)));
  }
  append->Update();
  vtkPolyData* expected = append->GetOutput();

  const std::string posed = Dir + "/figure-posed.vtm";
  r =
    Run(Exe, Dir, "skin " + Quote(bind) + " " + Quote(skeleton) + " --time 0.5 -o " + Quote(posed));
  ARMATURE_CHECK(r.Code == 0);
  const std::string drawn = Dir + "/vtm-posed", skinned = Dir + "/vtm-skinned";
  r = Run(Exe,
    Dir,
    "render " + Quote(posed) + " --size 160x120 -o " + Quote(drawn + ".png") + " --scene-out " +
      Quote(drawn));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "posed (field array SkinnedAtTime = 0.5)"));
  ARMATURE_CHECK(MaxDistance(ReadPolyData(drawn + "/mesh.vtp"), expected) < 1e-5);
  r = Run(Exe,
    Dir,
    "render " + Quote(bind) + " " + Quote(skeleton) + " --time 0.5 --size 160x120 -o " +
      Quote(skinned + ".png") + " --scene-out " + Quote(skinned));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(MaxDistance(ReadPolyData(skinned + "/mesh.vtp"), expected) < 1e-5);
  // `info` reads both, block by block, and says which one is posed.
  r = Run(Exe, Dir, "info " + Quote(bind));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(
    Contains(r.Out, "multi-block mesh, " + std::to_string(blocks->GetNumberOfBlocks())));
  ARMATURE_CHECK(Lacks(r.Out, "posed by skinning"));
  r = Run(Exe, Dir, "info " + Quote(posed) + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "\"type\": \"multiblock mesh\""));
  ARMATURE_CHECK(Contains(r.Out, "\"posed\": true"));
  // Skinned twice, or a multi-block written as one polydata: errors, nothing written.
  r =
    Run(Exe, Dir, "skin " + Quote(posed) + " " + Quote(skeleton) + " -o " + Quote(Dir + "/x.vtm"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "is already posed"));
  r = Run(Exe, Dir, "skin " + Quote(bind) + " " + Quote(skeleton) + " -o " + Quote(Dir + "/x.vtp"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "(use .vtm)"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/x.vtm") &&
    !vtksys::SystemTools::FileExists(Dir + "/x.vtp"));
  return EXIT_SUCCESS;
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
  // ik's output has no clips (they no longer describe its pose), so a time keeps the solved
  // pose instead of replaying the wave over it.
  ARMATURE_CHECK(solved->GetFieldData()->GetAbstractArray("ClipNames") == nullptr);
  r =
    Run(Exe, Dir, "skin " + Quote(mesh) + " " + Quote(ik) + " -o " + Quote(skinned) + " --time 1");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(MaxDistance(ReadPolyData(skinned), reference->GetPolyDataOutput()) < 1e-12);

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

  if (PosedMeshChain(data) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return MultiBlockMeshes(data);
}
