// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature pose --layer/--mask` and `armature ik --solver aim` (and --pole for CCD and FABRIK)
// end to end: an arm with two stored clips (written here, array by array, as the data contract
// describes them) blended by the tool and by vtkSkeletonBlend in this process on the same
// inputs (equal to 1e-12); RiggedFigure.gltf with one layer equals its --clip pose; the aimed
// axis and the pole side checked by FK written here. Bad input exits 1 with a message, usage
// errors exit 2.
#include "vtkSkeletonBlend.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkeletonReader.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdlib>

using namespace armature_test;
using armature_cli_test::Contains;

namespace
{
std::string Exe;
std::string Dir;
using V3 = std::array<double, 3>;

armature_cli_test::Result Run(const std::string& args)
{
  return armature_cli_test::Run(Exe, Dir, args);
}

std::string Q(const std::string& path)
{
  return "\"" + path + "\"";
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

std::vector<M16> Matrices(vtkPolyData* s, const char* name)
{
  std::vector<M16> out;
  vtkDataArray* a = s ? s->GetPointData()->GetArray(name) : nullptr;
  for (vtkIdType j = 0; a && j < a->GetNumberOfTuples(); ++j)
  {
    M16 m;
    a->GetTuple(j, m.data());
    out.push_back(m);
  }
  return out;
}

double MaxDifference(const std::vector<M16>& a, const std::vector<M16>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return 1e300;
  }
  double worst = 0;
  for (std::size_t j = 0; j < a.size(); ++j)
  {
    for (int c = 0; c < 16; ++c)
    {
      worst = std::max(worst, std::abs(a[j][c] - b[j][c]));
    }
  }
  return worst;
}

/// Quaternion (x, y, z, w) of `degrees` about the unit axis.
std::array<double, 4> Rot(double degrees, double x, double y, double z)
{
  const double h = 0.5 * degrees * 3.14159265358979323846 / 180.0;
  return { x * std::sin(h), y * std::sin(h), z * std::sin(h), std::cos(h) };
}

/// The arm (upper_arm, forearm, hand) with two LINEAR rotation clips in its field data:
/// "lift" (upper_arm 0 -> 90 degrees about z and forearm 0 -> 45 about z over [0, 1]) and
/// "wave" (forearm 0 -> 60 about y and upper_arm 0 -> 30 about x over [0, 2]).
vtkSmartPointer<vtkPolyData> TwoClipArm()
{
  vtkNew<vtkSkeletonBuilder> builder;
  builder->AddJoint("upper_arm", nullptr, 0, 0, 0);
  builder->AddJoint("forearm", "upper_arm", 4, 0, 0);
  builder->AddJoint("hand", "forearm", 3, 0, 0);
  builder->Update();
  auto arm = vtkSmartPointer<vtkPolyData>::New();
  arm->DeepCopy(builder->GetOutput());
  struct Channel
  {
    int Clip, Joint;
    double End;
    std::array<double, 4> Last;
  };
  const Channel channels[] = { { 0, 0, 1.0, Rot(90, 0, 0, 1) },
    { 0, 1, 1.0, Rot(45, 0, 0, 1) },
    { 1, 1, 2.0, Rot(60, 0, 1, 0) },
    { 1, 0, 2.0, Rot(30, 1, 0, 0) } };
  vtkNew<vtkStringArray> names;
  names->SetName("ClipNames");
  names->InsertNextValue("lift");
  names->InsertNextValue("wave");
  vtkNew<vtkIntArray> tuples;
  tuples->SetName("ClipChannels");
  tuples->SetNumberOfComponents(4);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetName("ClipChannelKeyOffsets");
  vtkNew<vtkDoubleArray> times;
  times->SetName("ClipKeyTimes");
  vtkNew<vtkDoubleArray> values;
  values->SetName("ClipKeyValues");
  offsets->InsertNextValue(0);
  for (const Channel& c : channels)
  {
    const int tuple[4] = { c.Clip, c.Joint, 1, 1 }; // rotation, LINEAR
    tuples->InsertNextTypedTuple(tuple);
    times->InsertNextValue(0.0);
    times->InsertNextValue(c.End);
    for (double v : { 0.0, 0.0, 0.0, 1.0 })
    {
      values->InsertNextValue(v);
    }
    for (double v : c.Last)
    {
      values->InsertNextValue(v);
    }
    offsets->InsertNextValue(times->GetNumberOfTuples());
  }
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ names, tuples, offsets, times, values })
  {
    arm->GetFieldData()->AddArray(a);
  }
  return arm;
}

/// vtkSkeletonBlend in this process: clips `clips` of `file` with the given weights and modes.
vtkSmartPointer<vtkSkeletonBlend> ReferenceBlend(const std::string& file,
  const std::vector<int>& clips,
  std::vector<vtkSmartPointer<vtkSkeletonReader>>& readers)
{
  auto blend = vtkSmartPointer<vtkSkeletonBlend>::New();
  for (int k : clips)
  {
    auto r = vtkSmartPointer<vtkSkeletonReader>::New();
    r->SetFileName(file.c_str());
    r->SetActiveClip(k);
    readers.push_back(r);
    blend->AddInputConnection(r->GetOutputPort());
  }
  return blend;
}

int TestLayers(const std::string& data)
{
  const std::string arm = Dir + "/two_clip_arm.vtp";
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(TwoClipArm());
    w->SetFileName(arm.c_str());
    ARMATURE_CHECK(w->Write() == 1);
  }
  const std::string out = Dir + "/blended.vtp";

  // Normal lift at weight 1, wave on top as an additive layer at 0.5 on the forearm (and the
  // hand) only; by name and by index.
  auto r = Run("pose " + Q(arm) + " --skeleton-out " + Q(out) +
    " --time 0.5 --layer lift --layer 1:0.5:additive --mask forearm");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(r.Err.empty());
  {
    std::vector<vtkSmartPointer<vtkSkeletonReader>> readers;
    vtkSmartPointer<vtkSkeletonBlend> blend = ReferenceBlend(arm, { 0, 1 }, readers);
    blend->SetLayerWeight(1, 0.5);
    blend->SetLayerModeToAdditive(1);
    blend->SetLayerMask(1, "upper_arm", 0.0, true);
    blend->SetLayerMask(1, "forearm", 1.0, true);
    blend->UpdateTimeStep(0.5);
    const std::vector<M16> expected = Matrices(blend->GetOutput(), "PoseLocal");
    const std::vector<M16> got = Matrices(ReadPolyData(out), "PoseLocal");
    ARMATURE_CHECK(MaxDifference(got, expected) <= 1e-12);
    // The mask held: the upper arm is lift's alone, the forearm is not.
    readers[0]->UpdateTimeStep(0.5);
    const std::vector<M16> lift = Matrices(readers[0]->GetOutput(), "PoseLocal");
    ARMATURE_CHECK(MaxDifference({ got[0] }, { lift[0] }) <= 1e-12);
    ARMATURE_CHECK(MaxDifference({ got[1] }, { lift[1] }) > 1e-3);
  }
  // Two normal layers with weights, the second masked to half on the forearm.
  r = Run("pose " + Q(arm) + " --skeleton-out " + Q(out) +
    " --time 0.75 --layer lift:0.25 --layer wave:0.75 --mask forearm:0.5");
  ARMATURE_CHECK(r.Code == 0);
  {
    std::vector<vtkSmartPointer<vtkSkeletonReader>> readers;
    vtkSmartPointer<vtkSkeletonBlend> blend = ReferenceBlend(arm, { 0, 1 }, readers);
    blend->SetLayerWeight(0, 0.25);
    blend->SetLayerWeight(1, 0.75);
    blend->SetLayerMask(1, "upper_arm", 0.0, true);
    blend->SetLayerMask(1, "forearm", 0.5, true);
    blend->UpdateTimeStep(0.75);
    ARMATURE_CHECK(MaxDifference(Matrices(ReadPolyData(out), "PoseLocal"),
                     Matrices(blend->GetOutput(), "PoseLocal")) <= 1e-12);
  }

  // Usage errors (exit 2) and bad input (exit 1).
  struct Case
  {
    std::string Args;
    int Code;
    std::string Message;
  };
  const Case cases[] = {
    { "--layer lift:-1", 2, "the weight must be a finite number >= 0, got '-1'" },
    { "--layer lift:heavy", 2, "the weight must be a finite number >= 0, got 'heavy'" },
    { "--layer lift:1:add", 2, "the mode must be additive or normal, got 'add'" },
    { "--layer lift:1:additive:x", 2, "--layer expects CLIP[:WEIGHT[:additive]]" },
    { "--mask forearm --layer lift", 2, "applies to the --layer before it" },
    { "--layer lift --mask forearm:2", 2, "--mask expects JOINT[:VALUE] with VALUE in [0, 1]" },
    { "--clip 0 --layer lift", 2, "give --clip or --layer, not both" },
    { "--layer run", 1, "has no clip named 'run' (its clips: lift, wave)" },
    { "--layer 2", 1, "--layer 2: " },
    { "--layer lift --layer wave --mask elbow", 1, "--mask 'elbow': " },
  };
  for (const Case& c : cases)
  {
    r = Run("pose " + Q(arm) + " --skeleton-out " + Q(Dir + "/bad.vtp") + " " + c.Args);
    if (r.Code != c.Code)
    {
      std::cerr << c.Args << ": exit " << r.Code << ", expected " << c.Code << "\n" << r.Err;
      return EXIT_FAILURE;
    }
    ARMATURE_CHECK(Contains(r.Err, "armature pose: error: "));
    ARMATURE_CHECK(Contains(r.Err, c.Message));
  }
  ARMATURE_CHECK(Contains(r.Err, "has no joint named 'elbow'"));

  // A glTF character: one layer at weight 1 is its clip.
  const std::string figure = data + "/RiggedFigure.gltf";
  const std::string layered = Dir + "/figure_layer.vtp", clipped = Dir + "/figure_clip.vtp";
  r = Run("pose " + Q(figure) + " --time 0.4 --layer 0 --skeleton-out " + Q(layered));
  ARMATURE_CHECK(r.Code == 0);
  r = Run("pose " + Q(figure) + " --time 0.4 --clip 0 --skeleton-out " + Q(clipped));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(MaxDifference(Matrices(ReadPolyData(layered), "PoseLocal"),
                   Matrices(ReadPolyData(clipped), "PoseLocal")) <= 1e-12);
  r = Run("pose " + Q(figure) + " --layer 3 --skeleton-out " + Q(layered));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "has 1 clip(s)"));
  // With the mesh: an additive copy of the clip on top exits 0 and writes it.
  r = Run("pose " + Q(figure) + " --time 0.4 --layer 0 --layer 0:0.5:additive -o " +
    Q(Dir + "/figure.vtp"));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(ReadPolyData(Dir + "/figure.vtp")->GetNumberOfPoints() > 0);
  return EXIT_SUCCESS;
}

V3 Sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const V3& a)
{
  return std::sqrt(Dot(a, a));
}

int TestAimAndPoles()
{
  vtkNew<vtkSkeletonBuilder> builder;
  builder->AddJoint("upper_arm", nullptr, 0, 0, 0);
  builder->AddJoint("forearm", "upper_arm", 4, 0, 0);
  builder->AddJoint("hand", "forearm", 3, 0, 0);
  builder->Update();
  const std::string arm = Dir + "/arm.vtp";
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(builder->GetOutput());
    w->SetFileName(arm.c_str());
    ARMATURE_CHECK(w->Write() == 1);
  }
  const std::string out = Dir + "/aimed.vtp";
  // The forearm's x axis (toward the hand) aims at (4, 5, 2): checked on the written pose.
  auto r = Run("ik " + Q(arm) +
    " --solver aim --effector forearm --forward 1,0,0 --target 4,5,2 -o " + Q(out));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "armature ik: aim, forearm: distance "));
  ARMATURE_CHECK(Contains(r.Out, ", reached"));
  {
    vtkSmartPointer<vtkPolyData> s = ReadPolyData(out);
    std::vector<int> parents = { -1, 0, 1 };
    const std::vector<M16> w = World(parents, Matrices(s, "PoseLocal"));
    const V3 origin{ w[1][3], w[1][7], w[1][11] };
    const V3 axis{ w[1][0], w[1][4], w[1][8] }; // first column
    const V3 to = Sub({ 4, 5, 2 }, origin);
    ARMATURE_CHECK(std::abs(Dot(axis, to) / (Norm(axis) * Norm(to)) - 1.0) <= 1e-12);
    ARMATURE_CHECK(Matrices(s, "PoseLocal")[0] == Matrices(builder->GetOutput(), "PoseLocal")[0]);
  }
  // Half the aim with --weight 0.5: the axis turns part of the way.
  r = Run("ik " + Q(arm) +
    " --solver aim --effector forearm --forward 1,0,0 --target 4,5,2 --weight 0.5 -o " + Q(out));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "not reached"));

  // CCD and FABRIK with a pole: the elbow bends toward +z, then toward -z.
  for (const char* solver : { "ccd", "fabrik" })
  {
    for (double side : { 1.0, -1.0 })
    {
      r = Run("ik " + Q(arm) + " --solver " + solver +
        " --effector hand --target 5,3,0 --tolerance 1e-6 --pole 2,0," + std::to_string(10 * side) +
        " -o " + Q(out));
      ARMATURE_CHECK(r.Code == 0);
      ARMATURE_CHECK(Contains(r.Out, ", reached"));
      const std::vector<M16> w = World({ -1, 0, 1 }, Matrices(ReadPolyData(out), "PoseLocal"));
      const V3 hand{ w[2][3], w[2][7], w[2][11] };
      ARMATURE_CHECK(Norm(Sub(hand, { 5, 3, 0 })) <= 1e-6);
      // The elbow's offset from the shoulder-hand line points to the pole's side (the pole's
      // offset from that line is along z).
      const V3 elbow{ w[1][3], w[1][7], w[1][11] };
      const V3 line{ 5 / std::sqrt(34.0), 3 / std::sqrt(34.0), 0 };
      const double k = Dot(elbow, line);
      const V3 off{ elbow[0] - k * line[0], elbow[1] - k * line[1], elbow[2] - k * line[2] };
      ARMATURE_CHECK(off[2] * side > 0.9 * Norm(off) && Norm(off) > 1);
    }
  }

  // Usage errors.
  struct Case
  {
    std::string Args;
    std::string Message;
  };
  const Case cases[] = {
    { "--solver aim --effector forearm --target 1,2,3 --forward 0,0,0",
      "--forward expects a non-zero axis X,Y,Z" },
    { "--solver aim --effector forearm --target 1,2,3 --weight 2", "--weight must be in [0, 1]" },
    { "--solver aim --effector forearm --target 1,2,3 --iterations 3",
      "--iterations does not apply to --solver aim" },
    { "--solver aim --effector forearm --target 1,2,3 --root upper_arm",
      "--root does not apply to --solver aim" },
    { "--solver ccd --effector hand --target 1,2,3 --forward 1,0,0",
      "--forward applies to --solver aim only" },
    { "--solver ccd --effector hand --target 1,2,3 --pole 1,2", "--pole expects X,Y,Z" },
    { "--solver look --effector hand --target 1,2,3", "ccd, fabrik, two-bone or aim" },
  };
  for (const Case& c : cases)
  {
    r = Run("ik " + Q(arm) + " " + c.Args + " -o " + Q(out));
    if (r.Code != 2)
    {
      std::cerr << c.Args << ": exit " << r.Code << ", expected 2\n" << r.Err;
      return EXIT_FAILURE;
    }
    ARMATURE_CHECK(Contains(r.Err, c.Message));
  }
  // Bad input: an aim joint the skeleton lacks.
  r = Run("ik " + Q(arm) + " --solver aim --effector elbow --target 1,2,3 -o " + Q(out));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "'elbow'"));
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureLayersCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  int failed = 0;
  if (TestLayers(data) != EXIT_SUCCESS)
  {
    std::cerr << "FAILED: Layers\n";
    ++failed;
  }
  if (TestAimAndPoles() != EXIT_SUCCESS)
  {
    std::cerr << "FAILED: AimAndPoles\n";
    ++failed;
  }
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
