// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature retarget` as a user runs it: the CMU walk onto RiggedFigure and onto Fox with the
// automatic map (printed as a person would write it, and read back with --map), written as an
// animated .glb (read back, skinned and compared with the same retargeting run in-process) and
// as .bvh; bad maps, inputs and outputs exit 1 or 2 with a message and write nothing.
#include "ArmatureCLITestUtilities.h"

#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonRetarget.h"
#include "vtkSkinningFilter.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace armature_cli_test;

namespace
{

std::string Exe, Data, Dir;
int failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << "\n";
    ++failures;
  }
}

Result Tool(const std::string& args)
{
  return Run(Exe, Dir, args);
}

std::string Q(const std::string& path)
{
  return "\"" + path + "\"";
}

// Every point of every block of a composite, in block order.
std::vector<double> Points(vtkDataObject* data)
{
  std::vector<double> out;
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  auto add = [&](vtkPointSet* ps)
  {
    for (vtkIdType i = 0; ps && i < ps->GetNumberOfPoints(); ++i)
    {
      const double* p = ps->GetPoint(i);
      out.insert(out.end(), p, p + 3);
    }
  };
  if (!composite)
  {
    add(vtkPointSet::SafeDownCast(data));
    return out;
  }
  auto iter = vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
  for (iter->InitTraversal(); !iter->IsDoneWithTraversal(); iter->GoToNextItem())
  {
    add(vtkPointSet::SafeDownCast(iter->GetCurrentDataObject()));
  }
  return out;
}

double Diagonal(const std::vector<double>& p)
{
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], p[i]);
    hi[i % 3] = std::max(hi[i % 3], p[i]);
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

void RetargetOnto(const std::string& character, const std::vector<std::string>& expectedLines)
{
  const std::string take = Data + "/walk.bvh";
  const std::string name = vtksys::SystemTools::GetFilenameWithoutLastExtension(character);

  // The printed map: what a person would write, and a file --map reads back unchanged.
  Result r = Tool("retarget " + Q(take) + " " + Q(character) + " --print-map");
  Check(r.Code == 0, name + ": --print-map exits 0, got " + std::to_string(r.Code) + ": " + r.Err);
  for (const std::string& line : expectedLines)
  {
    Check(Contains(r.Out, line + "  #"), name + ": the map has '" + line + "'");
  }
  const std::string mapFile = Dir + "/" + name + ".map";
  {
    std::ofstream(mapFile) << r.Out;
  }
  Result again =
    Tool("retarget " + Q(take) + " " + Q(character) + " --map " + Q(mapFile) + " --print-map");
  Check(again.Code == 0, name + ": --map of the printed map exits 0: " + again.Err);
  for (const std::string& line : expectedLines)
  {
    Check(Contains(again.Out, line + "\n"), name + ": read back, the map keeps '" + line + "'");
  }

  // The animated glTF, read back and skinned, against the same retargeting in-process.
  const std::string out = Dir + "/" + name + "-walk.glb";
  r = Tool("retarget " + Q(take) + " " + Q(character) + " -o " + Q(out));
  Check(r.Code == 0, name + ": retarget -o .glb exits 0: " + r.Err);
  Check(Contains(r.Out, "joints mapped (automatic)"), name + ": the summary line");
  vtkNew<vtkGLTFCharacterReader> written;
  written->SetFileName(out.c_str());
  written->UpdateInformation();
  Check(written->GetNumberOfClips() == 1, name + ": one clip in the output");
  double range[2] = { 0, 0 };
  written->GetClipTimeRange(0, range);
  Check(std::abs(range[1] - 2.858) < 0.01,
    name + ": the clip lasts the take's 2.86 s, not " + std::to_string(range[1]));
  vtkNew<vtkSkinningFilter> skinWritten;
  skinWritten->SetInputConnection(0, written->GetOutputPort(0));
  skinWritten->SetInputConnection(1, written->GetOutputPort(1));

  vtkNew<vtkBVHReader> bvh;
  bvh->SetFileName(take.c_str());
  vtkNew<vtkGLTFCharacterReader> source;
  source->SetFileName(character.c_str());
  source->SetActiveClip(-1);
  source->Update();
  vtkNew<vtkSkeletonRetarget> retarget;
  bvh->Update();
  Check(retarget->ComputeAutomaticMapping(bvh->GetOutput(), source->GetSkeletonOutput()),
    name + ": in-process map");
  retarget->SetInputConnection(source->GetOutputPort(1));
  retarget->SetSourceConnection(bvh->GetOutputPort());
  retarget->AlignBoneDirectionsOn();
  retarget->SetRootTranslationScale(
    retarget->GetTargetHipHeight() / retarget->GetSourceHipHeight());
  retarget->UseSourceRootReferenceOn();
  retarget->SetSourceRootReference(bvh->GetOutput()->GetPoint(0));
  retarget->SetSourceToTargetRotation(retarget->GetFacingYaw(), 0, 1, 0);
  vtkNew<vtkSkinningFilter> skinHere;
  skinHere->SetInputConnection(0, source->GetOutputPort(0));
  skinHere->SetInputConnection(1, retarget->GetOutputPort());

  skinHere->UpdateTimeStep(0.0);
  const double restDiagonal = Diagonal(Points(source->GetOutputDataObject(0)));
  // Times of the take's frames (120 fps), where the baked clip has keys.
  for (int frame : { 0, 60, 150, 343 })
  {
    const double t = frame / 120.0;
    skinHere->UpdateTimeStep(t);
    skinWritten->UpdateTimeStep(t);
    const std::vector<double> a = Points(skinHere->GetOutputDataObject(0));
    const std::vector<double> b = Points(skinWritten->GetOutputDataObject(0));
    Check(a.size() == b.size() && !a.empty(), name + ": the same vertices");
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    {
      worst = std::max(worst, std::abs(a[i] - b[i]));
    }
    Check(worst < 1e-4 * restDiagonal,
      name + ": the written animation skins like the in-process one at frame " +
        std::to_string(frame) + " (off by " + std::to_string(worst / restDiagonal) +
        " of the diagonal)");
    // The mesh keeps its size: a walking figure's box stays within 25% of its rest diagonal.
    const double d = Diagonal(b);
    Check(d > 0.75 * restDiagonal && d < 1.25 * restDiagonal,
      name + ": the mesh keeps its size at frame " + std::to_string(frame) + " (" +
        std::to_string(d / restDiagonal) + " of its rest diagonal)");
  }

  // The same as a BVH take of the character's skeleton.
  const std::string outBVH = Dir + "/" + name + "-walk.bvh";
  r = Tool("retarget " + Q(take) + " " + Q(character) + " -o " + Q(outBVH) + " --fps 30");
  Check(r.Code == 0, name + ": retarget -o .bvh exits 0: " + r.Err);
  vtkNew<vtkBVHReader> back;
  back->SetFileName(outBVH.c_str());
  back->Update();
  Check(back->GetOutput() && back->GetOutput()->GetNumberOfPoints() > 0,
    name + ": the written BVH reads back");
  Check(std::abs(back->GetFrameTime() - 1.0 / 30.0) < 1e-6, name + ": 30 fps in the BVH");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureRetargetCLI ARMATURE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  Data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::RemoveADirectory(Dir);
  vtksys::SystemTools::MakeDirectory(Dir);

  RetargetOnto(Data + "/RiggedFigure.gltf",
    { "Hips -> torso_joint_1",
      "Spine -> torso_joint_2",
      "Spine1 -> torso_joint_3",
      "Neck -> neck_joint_1",
      "Head -> neck_joint_2",
      "LeftUpLeg -> leg_joint_L_1",
      "LeftLeg -> leg_joint_L_2",
      "LeftFoot -> leg_joint_L_3",
      "LeftToeBase -> leg_joint_L_5",
      "RightArm -> arm_joint_R_1",
      "RightForeArm -> arm_joint_R_2",
      "RightHand -> arm_joint_R_3" });
  RetargetOnto(Data + "/Fox.glb",
    { "Hips -> b_Hip_01",
      "Spine1 -> b_Spine02_03",
      "Head -> b_Head_05",
      "LeftUpLeg -> b_LeftLeg01_015",
      "LeftLeg -> b_LeftLeg02_016",
      "LeftFoot -> b_LeftFoot01_017",
      "LeftArm -> b_LeftUpperArm_09",
      "RightHand -> b_RightHand_08" });

  const std::string take = Q(Data + "/walk.bvh"), figure = Q(Data + "/RiggedFigure.gltf");
  // A map line naming a joint the take lacks: a warning, the other lines used.
  {
    const std::string map = Dir + "/partial.map";
    std::ofstream(map) << "# two lines\nNoSuchJoint -> torso_joint_2\nHips -> torso_joint_1\n";
    Result r = Tool(
      "retarget " + take + " " + figure + " --map " + Q(map) + " -o " + Q(Dir + "/partial.glb"));
    Check(r.Code == 0, "a partly wrong map still retargets: " + r.Err);
    Check(
      Contains(r.Err, "warning: ") && Contains(r.Err, "line 2") && Contains(r.Err, "'NoSuchJoint'"),
      "the wrong line is named");
    Check(Contains(r.Out, "1 joints mapped"), "one pair used");
  }
  // A map matching nothing: exit 1, nothing written.
  {
    const std::string map = Dir + "/none.map";
    std::ofstream(map) << "Foo -> Bar\n";
    const std::string out = Dir + "/none.glb";
    Result r = Tool("retarget " + take + " " + figure + " --map " + Q(map) + " -o " + Q(out));
    Check(r.Code == 1, "a map that matches nothing exits 1, got " + std::to_string(r.Code));
    Check(Contains(r.Err, "pairs no joint"), "and says so");
    Check(!vtksys::SystemTools::FileExists(out), "and writes nothing");
  }
  // A malformed map line: exit 1 naming the line.
  {
    const std::string map = Dir + "/bad.map";
    std::ofstream(map) << "Hips torso_joint_1\n";
    Result r =
      Tool("retarget " + take + " " + figure + " --map " + Q(map) + " -o " + Q(Dir + "/bad.glb"));
    Check(r.Code == 1 && Contains(r.Err, "line 1"), "a malformed map line exits 1 naming it");
  }
  // No body to find in a skeleton without legs (a chain): exit 1 naming what is missing.
  {
    const std::string chain = Dir + "/chain.bvh";
    std::ofstream(chain) << "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation "
                            "Xrotation Yrotation\n JOINT B\n {\n  OFFSET 0 1 0\n  CHANNELS 3 "
                            "Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  "
                            "}\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0 0 0 0\n0 0 "
                            "0 10 0 0\n";
    const std::string out = Dir + "/chain.glb";
    Result r = Tool("retarget " + Q(chain) + " " + figure + " -o " + Q(out));
    Check(r.Code == 1, "no hips in the motion exits 1, got " + std::to_string(r.Code));
    Check(Contains(r.Err, "no hips") && Contains(r.Err, "--map"), "and says what to do");
    Check(!vtksys::SystemTools::FileExists(out), "and writes nothing");
  }
  // Usage errors: exit 2.
  for (const std::string& args : { std::string("retarget ") + take + " " + figure,
         "retarget " + take + " " + figure + " -o " + Q(Dir + "/x.vtp"),
         "retarget " + take + " -o " + Q(Dir + "/x.glb"),
         "retarget " + take + " " + figure + " -o x.glb --in-place --root-scale 2",
         "retarget " + take + " " + figure + " -o x.glb --fps 0",
         "retarget " + take + " " + figure + " -o x.glb --clip 1" })
  {
    Result r = Tool(args);
    Check(r.Code == 2, "usage error exits 2: " + args + " -> " + std::to_string(r.Code));
    Check(Contains(r.Err, "usage: armature retarget"), "and prints the usage");
  }
  // Files that cannot be read, a folder that does not exist: exit 1, nothing written.
  {
    Result r =
      Tool("retarget " + Q(Dir + "/missing.bvh") + " " + figure + " -o " + Q(Dir + "/m.glb"));
    Check(r.Code == 1, "a missing motion exits 1, got " + std::to_string(r.Code));
    r = Tool("retarget " + take + " " + figure + " -o " + Q(Dir + "/no/such/folder/x.glb"));
    Check(r.Code == 1, "a missing output folder exits 1, got " + std::to_string(r.Code));
  }
  Result help = Tool("retarget --help");
  Check(help.Code == 0 && Contains(help.Out, "usage: armature retarget"), "--help");
  return failures == 0 ? 0 : 1;
}
