// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature render --method linear|dualquat` and `--gpu` end to end: a cylinder twisted 180
// degrees at its middle (written to .vtp files) and the bundled character, rendered by the tool
// on the CPU and on the GPU. Asserts: linear and dualquat give different pictures (the candy
// wrapper); for each method the GPU picture equals the CPU picture within the regression
// threshold (vtkImageDifference); the same for the bundled character, opaque and with its
// skeleton over the semi-transparent skin; a bad method and --gpu with --weights are usage
// errors (exit 2) naming the problem, writing nothing. Needs a display (ctest under xvfb-run).
#include "ArmatureCLITestUtilities.h"
#include "vtkSkeletonBuilder.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkPNGReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

Result Run(const std::string& args)
{
  Result r = armature_cli_test::Run(Exe, Dir, args);
  if (r.Code != 0)
  {
    std::cout << "armature " << args << ": exit " << r.Code << ": " << r.Err;
  }
  return r;
}
constexpr double Threshold = 0.15; // vtkRegressionTestImage's

double Difference(const std::string& a, const std::string& b)
{
  vtkNew<vtkPNGReader> ra, rb;
  ra->SetFileName(a.c_str());
  rb->SetFileName(b.c_str());
  ra->Update();
  rb->Update();
  vtkNew<vtkImageDifference> difference;
  difference->SetInputConnection(ra->GetOutputPort());
  difference->SetImageConnection(rb->GetOutputPort());
  difference->Update();
  const double e = difference->GetThresholdedError();
  std::cout << vtksys::SystemTools::GetFilenameName(a) << " versus "
            << vtksys::SystemTools::GetFilenameName(b) << ": image error " << e << "\n";
  return e;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: TestArmatureRenderCLI ARMATURE_EXE TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  Dir = argv[2];
  vtksys::SystemTools::MakeDirectory(Dir);

  // Cylinder along x (radius 1, length 8), weights blending over x in [2, 6], normals.
  constexpr int Rings = 33, Sides = 32;
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedShortArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  vtkNew<vtkCellArray> polys;
  for (int r = 0; r < Rings; ++r)
  {
    const double x = 0.25 * r;
    const float w1 = static_cast<float>(std::min(1.0, std::max(0.0, (x - 2) / 4)));
    for (int s = 0; s < Sides; ++s)
    {
      const double a = 2 * M_PI * s / Sides;
      points->InsertNextPoint(x, std::cos(a), std::sin(a));
      normals->InsertNextTuple3(0, std::cos(a), std::sin(a));
      const unsigned short j[4] = { 0, 1, 0, 0 };
      const float w[4] = { 1 - w1, w1, 0, 0 };
      joints->InsertNextTypedTuple(j);
      weights->InsertNextTypedTuple(w);
      if (r + 1 < Rings)
      {
        const vtkIdType p0 = r * Sides + s, p1 = r * Sides + (s + 1) % Sides;
        const vtkIdType quad[4] = { p0, p1, p1 + Sides, p0 + Sides };
        polys->InsertNextCell(4, quad);
      }
    }
  }
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->SetNormals(normals);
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
  const std::string files = "\"" + meshFile + "\" \"" + skeletonFile + "\" --size 320x240";
  auto png = [](const char* name) { return Dir + "/" + name + ".png"; };

  // The twisted cylinder, each method on the CPU and on the GPU.
  ARMATURE_CHECK(
    Run("render " + files + " --method linear -o \"" + png("linear") + "\"").Code == 0);
  ARMATURE_CHECK(
    Run("render " + files + " --method dualquat -o \"" + png("dualquat") + "\"").Code == 0);
  Result gpuLinear = Run("render " + files + " --gpu -o \"" + png("linear-gpu") + "\"");
  ARMATURE_CHECK(gpuLinear.Code == 0);
  ARMATURE_CHECK(gpuLinear.Out.find("skinned on the GPU") != std::string::npos);
  ARMATURE_CHECK(
    Run("render " + files + " --gpu --method dualquat -o \"" + png("dualquat-gpu") + "\"").Code ==
    0);
  ARMATURE_CHECK(Difference(png("linear"), png("dualquat")) > Threshold); // the candy wrapper
  ARMATURE_CHECK(Difference(png("linear-gpu"), png("linear")) <= Threshold);
  ARMATURE_CHECK(Difference(png("dualquat-gpu"), png("dualquat")) <= Threshold);
  ARMATURE_CHECK(Difference(png("dualquat-gpu"), png("linear-gpu")) > Threshold);

  // The bundled character (RiggedFigure), opaque and with its skeleton.
  ARMATURE_CHECK(Run("render --time 0.6 --size 320x240 -o \"" + png("figure") + "\"").Code == 0);
  ARMATURE_CHECK(
    Run("render --time 0.6 --size 320x240 --gpu -o \"" + png("figure-gpu") + "\"").Code == 0);
  ARMATURE_CHECK(Difference(png("figure-gpu"), png("figure")) <= Threshold);
  ARMATURE_CHECK(Run("render --time 0.6 --size 320x240 --skeleton --method dualquat -o \"" +
                   png("figure-skeleton") + "\"")
                   .Code == 0);
  ARMATURE_CHECK(Run("render --time 0.6 --size 320x240 --skeleton --method dualquat --gpu -o \"" +
                   png("figure-skeleton-gpu") + "\"")
                   .Code == 0);
  ARMATURE_CHECK(Difference(png("figure-skeleton-gpu"), png("figure-skeleton")) <= Threshold);

  // Usage errors.
  Result r = Run("render " + files + " --method cubic -o \"" + png("never") + "\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(r.Err.find("'cubic'") != std::string::npos);
  ARMATURE_CHECK(r.Err.find("--method linear|dualquat") != std::string::npos);
  r = Run("render --gpu --weights 1 -o \"" + png("never") + "\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(r.Err.find("--gpu") != std::string::npos);
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(png("never")));
  return EXIT_SUCCESS;
}
