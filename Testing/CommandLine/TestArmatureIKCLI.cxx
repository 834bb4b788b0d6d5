// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature ik` end to end: the sample arm (.vtp written here) with each solver, tolerance as an
// absolute distance, the two-bone pole and upper joint, unreachable targets, a stored clip at
// --time, and RiggedFigure.gltf at a time with the skinned mesh (--mesh-out) compared with the
// same pipeline run in-process. Results are checked by FK written here on the written
// PoseLocal; bad input exits 1 with a message, usage errors exit 2.
#include "ArmatureCLITestUtilities.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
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
using V3 = std::array<double, 3>;

std::string Q(const std::string& path)
{
  return "\"" + path + "\"";
}

std::string Point(const V3& p)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(17) << p[0] << "," << p[1] << "," << p[2];
  return os.str();
}

double Dist(const V3& a, const V3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

void Write(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(data);
  w->SetFileName(path.c_str());
  w->Write();
}

std::vector<M16> Matrices(vtkPolyData* s, const char* name)
{
  std::vector<M16> out;
  vtkDataArray* a = s->GetPointData()->GetArray(name);
  for (vtkIdType j = 0; a && j < a->GetNumberOfTuples(); ++j)
  {
    M16 m;
    a->GetTuple(j, m.data());
    out.push_back(m);
  }
  return out;
}

/// Joint positions by the reference FK of PoseLocal and JointParent.
std::vector<V3> Positions(vtkPolyData* s)
{
  std::vector<int> parents;
  vtkDataArray* a = s->GetPointData()->GetArray("JointParent");
  for (vtkIdType j = 0; a && j < a->GetNumberOfTuples(); ++j)
  {
    parents.push_back(static_cast<int>(a->GetComponent(j, 0)));
  }
  std::vector<V3> p;
  for (const M16& m : World(parents, Matrices(s, "PoseLocal")))
  {
    p.push_back({ m[3], m[7], m[11] });
  }
  return p;
}

int Find(vtkPolyData* s, const std::string& name)
{
  auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType j = 0; names && j < names->GetNumberOfValues(); ++j)
  {
    if (names->GetValue(j) == name)
    {
      return static_cast<int>(j);
    }
  }
  return -1;
}

double Field(vtkPolyData* s, const char* name)
{
  vtkDataArray* a = s->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : std::nan("");
}

/// Max distance between the points of `a` and the blocks of `b` taken in order.
double Distance(vtkPolyData* a, vtkMultiBlockDataSet* b)
{
  vtkIdType offset = 0;
  double worst = 0;
  for (unsigned int k = 0; k < b->GetNumberOfBlocks(); ++k)
  {
    auto* block = vtkPolyData::SafeDownCast(b->GetBlock(k));
    for (vtkIdType v = 0; block && v < block->GetNumberOfPoints(); ++v)
    {
      if (offset + v >= a->GetNumberOfPoints())
      {
        return 1e300;
      }
      double p[3], q[3];
      a->GetPoint(offset + v, p);
      block->GetPoint(v, q);
      worst = std::max(worst, Dist({ p[0], p[1], p[2] }, { q[0], q[1], q[2] }));
    }
    offset += block ? block->GetNumberOfPoints() : 0;
  }
  return offset == a->GetNumberOfPoints() ? worst : 1e300;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureIKCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);

  // The sample arm as a file.
  vtkNew<vtkSkeletonBuilder> builder;
  builder->AddJoint("upper_arm", nullptr, 0, 0, 0);
  builder->AddJoint("forearm", "upper_arm", 4, 0, 0);
  builder->AddJoint("hand", "forearm", 3, 0, 0);
  builder->Update();
  const std::string arm = Dir + "/arm.vtp";
  Write(builder->GetOutput(), arm);
  const std::string out = Dir + "/arm_ik.vtp";

  // --- each solver reaches a target; the written skeleton is consistent.
  for (const char* solver : { "ccd", "fabrik", "two-bone" })
  {
    const V3 target{ 3, 4, 1 };
    Result r = Run("ik " + Q(arm) + " --effector hand --target " + Point(target) + " --solver " +
      solver + " --tolerance 1e-6 -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0 && r.Err.empty());
    ARMATURE_CHECK(Contains(r.Out, std::string("armature ik: ") + solver + ", hand: distance "));
    ARMATURE_CHECK(Contains(r.Out, ", reached (tolerance 1e-06)"));
    vtkSmartPointer<vtkPolyData> s = ReadPolyData(out);
    ARMATURE_CHECK(s->GetNumberOfPoints() == 3);
    const std::vector<V3> p = Positions(s);
    ARMATURE_CHECK(Dist(p[2], target) <= 1e-6);
    ARMATURE_CHECK(std::abs(Dist(p[1], p[0]) - 4) < 1e-9 && std::abs(Dist(p[2], p[1]) - 3) < 1e-9);
    ARMATURE_CHECK(Field(s, "IKReached") == 1);
    ARMATURE_CHECK(std::abs(Field(s, "IKDistance") - Dist(p[2], target)) < 1e-12);
    double x[3];
    s->GetPoint(2, x);
    ARMATURE_CHECK(Dist({ x[0], x[1], x[2] }, p[2]) < 1e-12);
  }

  // --- tolerance is an absolute distance: 0.4 away from the resting hand is within 0.5, so
  // CCD with no iterations is done and leaves the pose as it was.
  {
    Result r = Run("ik " + Q(arm) +
      " --effector hand --target 7,0.4,0 --tolerance 0.5 --iterations 0 -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Out, "distance 0.4 after 0 iterations, reached (tolerance 0.5)"));
    r = Run("ik " + Q(arm) +
      " --effector hand --target 7,0.4,0 --tolerance 0.3 --iterations 0 -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Out, "not reached (tolerance 0.3)"));
  }

  // --- unreachable: the arm straight at the target, exit 0, "not reached".
  for (const char* solver : { "ccd", "fabrik", "two-bone" })
  {
    Result r = Run(
      "ik " + Q(arm) + " --effector hand --target 0,-20,0 --solver " + solver + " -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Out, "distance 13 after"));
    ARMATURE_CHECK(Contains(r.Out, "not reached"));
    const std::vector<V3> p = Positions(ReadPolyData(out));
    ARMATURE_CHECK(Dist(p[1], { 0, -4, 0 }) < 1e-6 && Dist(p[2], { 0, -7, 0 }) < 1e-6);
  }

  // --- two-bone: the pole picks the elbow's side; --root names the upper joint.
  for (double side : { -1.0, 1.0 })
  {
    Result r = Run("ik " + Q(arm) +
      " --effector hand --root upper_arm --solver two-bone --target 5,0,0 --pole 3," +
      std::to_string(5 * side) + ",0 -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0);
    const std::vector<V3> p = Positions(ReadPolyData(out));
    ARMATURE_CHECK(Dist(p[2], { 5, 0, 0 }) < 1e-9);
    ARMATURE_CHECK(p[1][1] * side > 1 && std::abs(p[1][2]) < 1e-9);
  }

  // --- a stored clip at --time: the solve starts from the clip's pose at that time (the
  // hand's own rotation is the clip's; only the forearm turns with --chain-length 1).
  {
    vtkNew<vtkKeyframeAnimation> clip;
    clip->SetInputConnection(builder->GetOutputPort());
    clip->AddRotationKey("hand", 0, 0, 0, 0, 1);
    clip->AddRotationKey("hand", 2, 90, 0, 0, 1);
    clip->AddRotationKey("upper_arm", 0, 0, 0, 0, 1);
    clip->AddRotationKey("upper_arm", 2, 40, 0, 0, 1);
    clip->UpdateTimeStep(1.0);
    const std::string animated = Dir + "/arm_clip.vtp";
    Write(clip->GetOutput(), animated);
    const std::vector<M16> expected = Matrices(clip->GetOutput(), "PoseLocal");
    const std::vector<V3> at1 = Positions(clip->GetOutput());
    // A target 3 from the elbow of t = 1: reachable by the forearm alone.
    const V3 target{ at1[1][0], at1[1][1] + 3, at1[1][2] };
    Result r = Run("ik " + Q(animated) + " --effector hand --chain-length 1 --time 1 --target " +
      Point(target) + " -o " + Q(out));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Out, "reached (tolerance 0.001) at time 1"));
    vtkSmartPointer<vtkPolyData> s = ReadPolyData(out);
    const std::vector<M16> pose = Matrices(s, "PoseLocal");
    ARMATURE_CHECK(pose[0] == expected[0] && pose[2] == expected[2]);
    ARMATURE_CHECK(Dist(Positions(s)[2], target) <= 1e-3);
  }

  // --- a glTF character at a time, with the skinned mesh.
  const std::string figure = data + "/RiggedFigure.gltf";
  {
    const double t = 0.5;
    vtkNew<vtkGLTFCharacterReader> reader;
    reader->SetFileName(figure.c_str());
    reader->UpdateInformation();
    reader->GetOutputInformation(1)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), t);
    reader->Update(1);
    vtkPolyData* skeleton = reader->GetSkeletonOutput();
    const int upper = Find(skeleton, "arm_joint_L_1"), hand = Find(skeleton, "arm_joint_L_3");
    ARMATURE_CHECK(upper >= 0 && hand >= 0);
    const std::vector<V3> p = Positions(skeleton);
    // 80% of the way from the shoulder to the hand: reachable.
    const V3 target{ p[upper][0] + 0.8 * (p[hand][0] - p[upper][0]),
      p[upper][1] + 0.8 * (p[hand][1] - p[upper][1]) + 0.05,
      p[upper][2] + 0.8 * (p[hand][2] - p[upper][2]) };
    const std::string skeletonOut = Dir + "/figure_ik.vtp", meshOut = Dir + "/figure_ik_mesh.vtp",
                      blocksOut = Dir + "/figure_ik_mesh.vtm";
    Result r = Run("ik " + Q(figure) +
      " --effector arm_joint_L_3 --root arm_joint_L_1 --solver fabrik --target " + Point(target) +
      " --tolerance 1e-7 --time 0.5 -o " + Q(skeletonOut) + " --mesh-out " + Q(meshOut));
    ARMATURE_CHECK(r.Code == 0 && r.Err.empty());
    ARMATURE_CHECK(Contains(r.Out, "reached (tolerance 1e-07) at time 0.5"));
    vtkSmartPointer<vtkPolyData> solved = ReadPolyData(skeletonOut);
    ARMATURE_CHECK(Dist(Positions(solved)[hand], target) <= 1e-7);
    // Joints off the chain keep the clip's pose of t = 0.5.
    const std::vector<M16> before = Matrices(skeleton, "PoseLocal"),
                           after = Matrices(solved, "PoseLocal");
    for (std::size_t j = 0; j < before.size(); ++j)
    {
      const bool chain =
        static_cast<int>(j) == upper || static_cast<int>(j) == Find(skeleton, "arm_joint_L_2");
      ARMATURE_CHECK(chain || before[j] == after[j]);
    }

    // The same pipeline in-process.
    vtkNew<vtkFABRIKInverseKinematics> ik;
    ik->SetInputConnection(reader->GetOutputPort(1));
    ik->SetEffector("arm_joint_L_3");
    ik->SetRoot("arm_joint_L_1");
    ik->SetTarget(target.data());
    ik->SetTolerance(1e-7);
    vtkNew<vtkSkinningFilter> skinning;
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(ik->GetOutputPort());
    skinning->UpdateTimeStep(t);
    auto* expected = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
    ARMATURE_CHECK(Distance(ReadPolyData(meshOut), expected) <= 1e-6);

    // .vtm: one block per primitive.
    r = Run("ik " + Q(figure) +
      " --effector arm_joint_L_3 --root arm_joint_L_1 --solver fabrik --target " + Point(target) +
      " --tolerance 1e-7 --time 0.5 --mesh-out " + Q(blocksOut));
    ARMATURE_CHECK(r.Code == 0);
    vtkNew<vtkXMLMultiBlockDataReader> vtm;
    vtm->SetFileName(blocksOut.c_str());
    vtm->Update();
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(vtm->GetOutputDataObject(0));
    ARMATURE_CHECK(blocks && blocks->GetNumberOfBlocks() == expected->GetNumberOfBlocks());

    // Two-bone on the character, default upper joint (the effector's grandparent). The clip
    // scales the arm joints non-uniformly by ~1e-7 (float keys), so the analytic step is
    // exact only to about that.
    r = Run("ik " + Q(figure) + " --effector arm_joint_L_3 --solver two-bone --target " +
      Point(target) + " --time 0.5 -o " + Q(skeletonOut));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Dist(Positions(ReadPolyData(skeletonOut))[hand], target) <= 1e-6);
  }

  // --- usage errors (exit 2) and bad input (exit 1).
  struct Case
  {
    std::string Args;
    int Code;
    std::string Message;
  };
  const std::string o = " -o " + Q(out);
  const Case cases[] = {
    { "ik " + Q(arm) + " --target 1,2,3" + o, 2, "--effector and --target are required" },
    { "ik " + Q(arm) + " --effector hand" + o, 2, "--effector and --target are required" },
    { "ik " + Q(arm) + " --effector hand --target 1,2" + o,
      2,
      "--target expects X,Y,Z (three finite numbers), got '1,2'" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,nan" + o, 2, "--target expects X,Y,Z" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3,4" + o, 2, "--target expects X,Y,Z" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --solver jacobian" + o,
      2,
      "--solver must be ccd, fabrik, two-bone or aim, not 'jacobian'" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --solver two-bone --pole 0,1" + o,
      2,
      "--pole expects X,Y,Z (three finite numbers), got '0,1'" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --iterations -3" + o,
      2,
      "--iterations expects a non-negative integer" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --tolerance -1" + o,
      2,
      "--tolerance must be >= 0" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --root forearm --chain-length 1" + o,
      2,
      "give --root or --chain-length, not both" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3", 2, "-o OUT.vtp is required" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --mesh-out m.vtp" + o,
      2,
      "--mesh-out needs a glTF character" },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 --frobnicate" + o,
      2,
      "unknown option --frobnicate" },
    { "ik " + Q(arm) + " --effector wrist --target 1,2,3" + o,
      1,
      "armature ik: error: effector joint 'wrist' is not in the skeleton" },
    { "ik " + Q(arm) + " --effector hand --root thumb --target 1,2,3" + o,
      1,
      "chain root joint 'thumb' is not in the skeleton" },
    { "ik " + Q(arm) + " --effector forearm --root hand --target 1,2,3" + o,
      1,
      "armature ik: error: chain root 'hand' is not an ancestor of the effector 'forearm'" },
    { "ik " + Q(arm) + " --effector upper_arm --target 1,2,3" + o,
      1,
      "effector 'upper_arm' is a root joint" },
    { "ik " + Q(arm) + " --effector hand --chain-length 5 --target 1,2,3" + o,
      1,
      "chain length 5 exceeds the 2 ancestor joint(s)" },
    { "ik " + Q(arm) + " --effector hand --root forearm --solver two-bone --target 1,2,3" + o,
      1,
      "middle joint 'forearm' is not a child of the upper joint 'forearm'" },
    { "ik " + Q(Dir + "/missing.vtp") + " --effector hand --target 1,2,3" + o,
      1,
      "armature ik: error: " },
    { "ik " + Q(arm) + " --effector hand --target 1,2,3 -o " + Q(Dir + "/out.vtu"),
      1,
      "unsupported output file type '.vtu' for -o" },
    { "ik " + Q(Dir + "/arm.obj") + " --effector hand --target 1,2,3" + o,
      1,
      "unsupported file type '.obj'" },
    { "ik " + Q(figure) + " --effector arm_joint_L_3 --target 1,2,3 --mesh-out " +
        Q(Dir + "/m.vtu"),
      1,
      "unsupported output file type '.vtu' for --mesh-out" },
  };
  for (const Case& c : cases)
  {
    const Result r = Run(c.Args);
    if (r.Code != c.Code || !Contains(r.Err, c.Message))
    {
      std::cerr << "armature " << c.Args << ": exit " << r.Code << " (expected " << c.Code << ")\n";
      return EXIT_FAILURE;
    }
  }
  // The usage text lists the command.
  const Result help = Run("--help");
  ARMATURE_CHECK(help.Code == 0 &&
    Contains(
      help.Out, "  ik SKELETON.vtp|.bvh|CHARACTER.gltf|.glb --effector NAME --target X,Y,Z"));
  return EXIT_SUCCESS;
}
