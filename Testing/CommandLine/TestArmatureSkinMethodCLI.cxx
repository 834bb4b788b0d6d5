// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature skin --method linear|dualquat` end to end: a cylinder twisted 180 degrees at its
// middle, written to .vtp files and skinned by the tool both ways; the mid cross-section keeps
// its area with dualquat and collapses with linear (the default); the dualquat output equals
// vtkSkinningFilter's; a bad method is a usage error (exit 2) naming the value. Then
// `armature pose FILE.gltf --method dualquat` on the Khronos RiggedSimple sample: it runs, and
// differs from linear where the weights blend but not where they do not.
#include "ArmatureCLITestUtilities.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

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
constexpr int Rings = 33;
constexpr int Sides = 32;

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

double MidRingArea(vtkPolyData* mesh)
{
  double a[3] = { 0, 0, 0 };
  for (int s = 0; s < Sides; ++s)
  {
    double p[3], q[3];
    mesh->GetPoint(16 * Sides + s, p);
    mesh->GetPoint(16 * Sides + (s + 1) % Sides, q);
    a[0] += p[1] * q[2] - p[2] * q[1];
    a[1] += p[2] * q[0] - p[0] * q[2];
    a[2] += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureSkinMethodCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);

  // Cylinder along x, radius 1, weights blending over x in [2, 6]; ring 16 at x = 4.
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedShortArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  for (int r = 0; r < Rings; ++r)
  {
    const double x = 0.25 * r;
    const float w1 = static_cast<float>(std::min(1.0, std::max(0.0, (x - 2) / 4)));
    for (int s = 0; s < Sides; ++s)
    {
      const double a = 2 * M_PI * s / Sides;
      points->InsertNextPoint(x, std::cos(a), std::sin(a));
      const unsigned short j[4] = { 0, 1, 0, 0 };
      const float w[4] = { 1 - w1, w1, 0, 0 };
      joints->InsertNextTypedTuple(j);
      weights->InsertNextTypedTuple(w);
    }
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  vtkNew<vtkSkeletonBuilder> skeleton;
  skeleton->AddJoint("root", nullptr, 0, 0, 0);
  skeleton->AddJoint("twist", "root", 4, 0, 0);
  skeleton->SetJointRotation("twist", 180, 1, 0, 0);
  skeleton->Update();
  const std::string meshFile = Dir + "/cylinder.vtp", skeletonFile = Dir + "/twist.vtp";
  for (const auto& item : { std::make_pair(static_cast<vtkDataObject*>(mesh), meshFile),
         std::make_pair(static_cast<vtkDataObject*>(skeleton->GetOutput()), skeletonFile) })
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputDataObject(item.first);
    w->SetFileName(item.second.c_str());
    ARMATURE_CHECK(w->Write() == 1);
  }
  const double rest = MidRingArea(mesh);

  const std::string dq = Dir + "/dq.vtp", lin = Dir + "/linear.vtp", dflt = Dir + "/default.vtp";
  Result r =
    Run("skin \"" + meshFile + "\" \"" + skeletonFile + "\" -o \"" + dq + "\" --method dualquat");
  ARMATURE_CHECK(r.Code == 0);
  r = Run("skin \"" + meshFile + "\" \"" + skeletonFile + "\" -o \"" + lin + "\" --method linear");
  ARMATURE_CHECK(r.Code == 0);
  r = Run("skin \"" + meshFile + "\" \"" + skeletonFile + "\" -o \"" + dflt + "\"");
  ARMATURE_CHECK(r.Code == 0);
  vtkSmartPointer<vtkPolyData> dqOut = Read(dq), linOut = Read(lin), defaultOut = Read(dflt);
  ARMATURE_CHECK(dqOut->GetNumberOfPoints() == mesh->GetNumberOfPoints());
  std::cout << "mid-ring area: rest " << rest << ", linear " << MidRingArea(linOut) << ", dualquat "
            << MidRingArea(dqOut) << "\n";
  ARMATURE_CHECK(std::abs(MidRingArea(dqOut) - rest) / rest < 0.05);
  ARMATURE_CHECK(MidRingArea(linOut) < 0.5 * rest);
  ARMATURE_CHECK(MidRingArea(defaultOut) == MidRingArea(linOut)); // linear is the default

  // The tool's dualquat output is the filter's.
  vtkNew<vtkSkinningFilter> filter;
  filter->SetMethodToDualQuaternion();
  filter->SetInputData(mesh);
  filter->SetSkeletonConnection(skeleton->GetOutputPort());
  filter->Update();
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    dqOut->GetPoint(v, a);
    filter->GetPolyDataOutput()->GetPoint(v, b);
    for (int k = 0; k < 3; ++k)
    {
      ARMATURE_CHECK_NEAR(a[k], b[k], 1e-6);
    }
  }

  // A bad method: usage error naming the value.
  r = Run("skin \"" + meshFile + "\" \"" + skeletonFile + "\" -o \"" + Dir +
    "/never.vtp\" --method cubic");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(r.Err.find("'cubic'") != std::string::npos);
  ARMATURE_CHECK(r.Err.find("--method linear|dualquat") != std::string::npos);
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.vtp"));

  // --- pose (glTF) with --method.
  const std::string gltf = data + "/RiggedSimple.gltf";
  const std::string poseDq = Dir + "/pose-dq.vtp", poseLin = Dir + "/pose-linear.vtp";
  r = Run("pose \"" + gltf + "\" --time 1.0 -o \"" + poseDq + "\" --method dualquat");
  ARMATURE_CHECK(r.Code == 0);
  r = Run("pose \"" + gltf + "\" --time 1.0 -o \"" + poseLin + "\"");
  ARMATURE_CHECK(r.Code == 0);
  vtkSmartPointer<vtkPolyData> pd = Read(poseDq), pl = Read(poseLin);
  ARMATURE_CHECK(pd->GetNumberOfPoints() > 0 && pd->GetNumberOfPoints() == pl->GetNumberOfPoints());
  double largest = 0;
  vtkIdType same = 0;
  for (vtkIdType v = 0; v < pd->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    pd->GetPoint(v, a);
    pl->GetPoint(v, b);
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
    largest = std::max(largest, d);
    same += d < 1e-5 ? 1 : 0;
  }
  std::cout << "pose: largest |dualquat - linear| " << largest << ", " << same << " of "
            << pd->GetNumberOfPoints() << " points equal\n";
  ARMATURE_CHECK(largest > 1e-3); // the bend blends two joints
  ARMATURE_CHECK(same > 0);       // single-joint vertices are the same either way
  r = Run("pose \"" + gltf + "\" -o \"" + Dir + "/never.vtp\" --method slerp");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(r.Err.find("'slerp'") != std::string::npos);
  return EXIT_SUCCESS;
}
