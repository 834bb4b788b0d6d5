// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature ik`: inverse kinematics on a skeleton (.vtp: its own pose, or its clip at --time),
// a BVH take or a glTF character (.gltf, .glb) at one time, with the CCD, FABRIK, two-bone or
// aim filter; writes the solved skeleton and, for a character, the skinned mesh.
#include "ArmatureBVHCommands.h"
#include "ArmatureCommands.h"
#include "ArmatureGLTFCommands.h"

#include "ArmatureCLIUtilities.h"

#include "vtkAimInverseKinematics.h"
#include "vtkBVHReader.h"
#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"
#include "vtkTwoBoneInverseKinematics.h"

#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <iostream>
#include <locale>
#include <sstream>
#include <utility>

namespace armature
{
namespace cli
{

namespace
{

const char* IKUsageText =
  "ik SKELETON.vtp|.bvh|CHARACTER.gltf|.glb --effector NAME --target X,Y,Z [--root NAME | "
  "--chain-length N] [--solver ccd|fabrik|two-bone|aim] [--iterations N] [--tolerance E] "
  "[--pole X,Y,Z] [--max-step DEGREES] [--forward X,Y,Z] [--up X,Y,Z] [--weight W] "
  "[--no-limits] [--time T] [-o|--skeleton-out S.vtp] [--mesh-out MESH.vtp|.vtm]";

int IKUsage(const std::string& error)
{
  return UsageError("ik", IKUsageText, error);
}

/// "X,Y,Z": three finite numbers (C locale).
bool ParsePoint(const std::string& text, double p[3])
{
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  char comma1 = 0, comma2 = 0;
  is >> p[0] >> comma1 >> p[1] >> comma2 >> p[2];
  if (!is || comma1 != ',' || comma2 != ',' || !std::isfinite(p[0]) || !std::isfinite(p[1]) ||
    !std::isfinite(p[2]))
  {
    return false;
  }
  is >> std::ws;
  return is.eof();
}

/// A non-negative integer of at most 9 digits.
bool ParseCount(const std::string& text, int& value)
{
  if (text.empty() || text.size() > 9)
  {
    return false;
  }
  for (const char c : text)
  {
    if (c < '0' || c > '9')
    {
      return false;
    }
  }
  value = std::stoi(text);
  return true;
}

} // namespace

int IK(int argc, char** argv)
{
  Arguments args;
  std::string error = args.Parse(argc,
    argv,
    { "-o",
      "--effector",
      "--target",
      "--root",
      "--chain-length",
      "--solver",
      "--iterations",
      "--tolerance",
      "--pole",
      "--max-step",
      "--forward",
      "--up",
      "--weight",
      "--time",
      "--skeleton-out",
      "--mesh-out" },
    { "--no-limits" });
  if (error.empty())
  {
    error = args.Alias("--skeleton-out", "-o"); // the skeleton, as `pose` spells it
  }
  if (args.Help)
  {
    return PrintUsage(IKUsageText);
  }
  if (!error.empty())
  {
    return IKUsage(error);
  }
  if (args.Positional.size() != 1)
  {
    return IKUsage("expected one input file (a skeleton .vtp or a glTF character)");
  }
  if (!args.Has("--effector") || !args.Has("--target"))
  {
    return IKUsage("--effector and --target are required");
  }
  const std::string file = args.Positional[0];
  const bool gltf = IsGLTFFile(file);
  const bool bvh = IsBVHFile(file);
  if (!gltf && !bvh && Extension(file) != ".vtp")
  {
    return Fail("ik",
      "unsupported file type '" + Extension(file) + "' for " + file +
        " (expected a skeleton .vtp, .bvh, .gltf or .glb)");
  }
  if (!args.Has("-o") && !(gltf && args.Has("--mesh-out")))
  {
    return IKUsage(gltf ? "nothing to write: give -o OUT.vtp and/or --mesh-out MESH.vtp|.vtm"
                        : "-o OUT.vtp is required");
  }
  if (args.Has("--mesh-out") && !gltf)
  {
    return IKUsage("--mesh-out needs a glTF character (.gltf, .glb): a skeleton .vtp has no mesh");
  }
  const std::string out = args.Get("-o");
  const std::string meshOut = args.Get("--mesh-out");
  if (args.Has("-o") && Extension(out) != ".vtp")
  {
    return Fail(
      "ik", "unsupported output file type '" + Extension(out) + "' for -o (expected .vtp)");
  }
  if (args.Has("--mesh-out") && Extension(meshOut) != ".vtp" && Extension(meshOut) != ".vtm")
  {
    return Fail("ik",
      "unsupported output file type '" + Extension(meshOut) +
        "' for --mesh-out (expected .vtp or .vtm)");
  }
  const std::string solverName = args.Get("--solver", "ccd");
  if (solverName != "ccd" && solverName != "fabrik" && solverName != "two-bone" &&
    solverName != "aim")
  {
    return IKUsage("--solver must be ccd, fabrik, two-bone or aim, not '" + solverName + "'");
  }
  const bool twoBone = solverName == "two-bone";
  const bool aim = solverName == "aim";
  // The aim solver's own options (the effector is the joint that turns to aim).
  double forward[3] = { 0, 0, 1 };
  double up[3] = { 0, 1, 0 };
  double weight = 1.0;
  for (const char* option : { "--forward", "--up", "--weight" })
  {
    if (args.Has(option) && !aim)
    {
      return IKUsage(std::string(option) + " applies to --solver aim only");
    }
  }
  for (const auto& axis : { std::make_pair("--forward", forward), std::make_pair("--up", up) })
  {
    if (args.Has(axis.first) &&
      (!ParsePoint(args.Get(axis.first), axis.second) ||
        std::sqrt(axis.second[0] * axis.second[0] + axis.second[1] * axis.second[1] +
          axis.second[2] * axis.second[2]) <= 1e-12))
    {
      return IKUsage(std::string(axis.first) +
        " expects a non-zero axis X,Y,Z (three finite numbers), got '" + args.Get(axis.first) +
        "'");
    }
  }
  if (args.Has("--weight") &&
    (!args.GetNumber("--weight", weight, error) || weight < 0 || weight > 1))
  {
    return IKUsage(
      error.empty() ? "--weight must be in [0, 1], got '" + args.Get("--weight") + "'" : error);
  }
  if (aim && args.Has("--root"))
  {
    return IKUsage("--root does not apply to --solver aim (use --chain-length for the joints "
                   "that share the turn)");
  }
  double target[3];
  if (!ParsePoint(args.Get("--target"), target))
  {
    return IKUsage(
      "--target expects X,Y,Z (three finite numbers), got '" + args.Get("--target") + "'");
  }
  double pole[3] = { 0, 0, 0 };
  if (args.Has("--pole"))
  {
    if (!ParsePoint(args.Get("--pole"), pole))
    {
      return IKUsage(
        "--pole expects X,Y,Z (three finite numbers), got '" + args.Get("--pole") + "'");
    }
  }
  int iterations = -1;
  if (args.Has("--iterations"))
  {
    if (twoBone || aim)
    {
      return IKUsage(
        "--iterations does not apply to --solver " + solverName + " (one analytic step)");
    }
    if (!ParseCount(args.Get("--iterations"), iterations))
    {
      return IKUsage(
        "--iterations expects a non-negative integer, got '" + args.Get("--iterations") + "'");
    }
  }
  int chainLength = 0;
  if (args.Has("--chain-length"))
  {
    if (twoBone)
    {
      return IKUsage(
        "--chain-length does not apply to --solver two-bone (use --root for the upper joint)");
    }
    if (args.Has("--root") && !aim)
    {
      return IKUsage("give --root or --chain-length, not both");
    }
    if (!ParseCount(args.Get("--chain-length"), chainLength) || chainLength == 0)
    {
      return IKUsage(
        "--chain-length expects a positive integer, got '" + args.Get("--chain-length") + "'");
    }
  }
  double tolerance = 1e-3;
  if (args.Has("--tolerance") &&
    (!args.GetNumber("--tolerance", tolerance, error) || tolerance < 0))
  {
    return IKUsage(error.empty() ? "--tolerance must be >= 0" : error);
  }
  double maxStep = 0;
  if (args.Has("--max-step"))
  {
    if (twoBone || aim)
    {
      return IKUsage("--max-step does not apply to --solver " + solverName);
    }
    if (!args.GetNumber("--max-step", maxStep, error) || maxStep < 0 || maxStep > 180)
    {
      return IKUsage(error.empty() ? "--max-step must be in [0, 180] degrees" : error);
    }
  }
  double time = 0.0;
  const bool timed = args.Has("--time");
  if (timed && !args.GetNumber("--time", time, error))
  {
    return IKUsage(error);
  }
  const std::string effector = args.Get("--effector");
  const std::string root = args.Get("--root");

  // The solver.
  vtkSmartPointer<vtkInverseKinematicsBase> ik;
  if (solverName == "ccd")
  {
    auto ccd = vtkSmartPointer<vtkCCDInverseKinematics>::New();
    ccd->SetEffector(effector.c_str());
    ccd->SetRoot(root.empty() ? nullptr : root.c_str());
    ccd->SetChainLength(chainLength);
    if (iterations >= 0)
    {
      ccd->SetMaximumIterations(iterations);
    }
    ccd->SetMaximumStepAngle(maxStep);
    ccd->SetUsePole(args.Has("--pole"));
    ccd->SetPole(pole);
    ik = ccd;
  }
  else if (solverName == "fabrik")
  {
    auto fabrik = vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
    fabrik->SetEffector(effector.c_str());
    fabrik->SetRoot(root.empty() ? nullptr : root.c_str());
    fabrik->SetChainLength(chainLength);
    if (iterations >= 0)
    {
      fabrik->SetMaximumIterations(iterations);
    }
    fabrik->SetMaximumStepAngle(maxStep);
    fabrik->SetUsePole(args.Has("--pole"));
    fabrik->SetPole(pole);
    ik = fabrik;
  }
  else if (aim)
  {
    auto look = vtkSmartPointer<vtkAimInverseKinematics>::New();
    look->SetAimJoint(effector.c_str());
    look->SetForwardAxis(forward);
    look->SetUpAxis(up);
    look->SetUsePole(args.Has("--pole"));
    look->SetPole(pole);
    look->SetWeight(weight);
    look->SetChainLength(chainLength > 0 ? chainLength : 1);
    ik = look;
  }
  else
  {
    auto limb = vtkSmartPointer<vtkTwoBoneInverseKinematics>::New();
    limb->SetEndJoint(effector.c_str());
    limb->SetUpperJoint(root.empty() ? nullptr : root.c_str());
    limb->SetUsePole(args.Has("--pole"));
    limb->SetPole(pole);
    ik = limb;
  }
  ik->SetTarget(target);
  ik->SetTolerance(tolerance);
  ik->SetUseJointLimits(!args.Has("--no-limits"));

  ErrorCapture errors;
  errors.Watch(ik);
  errors.Watch(ik->GetExecutive());
  vtkNew<vtkSkeletonReader> skeletonReader;
  vtkNew<vtkGLTFCharacterReader> characterReader;
  vtkNew<vtkBVHReader> take;
  vtkNew<vtkSkinningFilter> skinning;
  std::string held; // the note when --time lies outside the clip
  if (gltf)
  {
    errors.Watch(characterReader);
    errors.Watch(characterReader->GetExecutive());
    characterReader->SetFileName(file.c_str());
    characterReader->UpdateInformation();
    if (errors.Failed())
    {
      return Fail("ik", errors.Message("cannot read glTF file " + file));
    }
    if (!timed)
    {
      // Without --time: the start of the first clip (the bind pose without clips).
      vtkInformation* info = characterReader->GetOutputInformation(1);
      if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
      {
        time = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[0];
      }
    }
    else
    {
      held = CheckClipTime("ik", time, characterReader->GetOutputInformation(1));
    }
    ik->SetInputConnection(characterReader->GetOutputPort(1));
  }
  else if (bvh)
  {
    errors.Watch(take);
    take->SetFileName(file.c_str());
    take->UpdateInformation();
    if (errors.Failed())
    {
      return Fail("ik", errors.Message("cannot read BVH file " + file));
    }
    const double range[2] = { 0.0, take->GetDuration() };
    held = timed ? CheckClipTime("ik", time, range) : std::string();
    ik->SetInputConnection(take->GetOutputPort());
  }
  else
  {
    errors.Watch(skeletonReader);
    errors.Watch(skeletonReader->GetExecutive());
    skeletonReader->SetFileName(file.c_str());
    if (!timed)
    {
      skeletonReader->SetActiveClip(-1); // the skeleton's own pose; --time samples its clip
    }
    else
    {
      skeletonReader->UpdateInformation();
      held = CheckClipTime("ik", time, skeletonReader->GetOutputInformation(0));
    }
    ik->SetInputConnection(skeletonReader->GetOutputPort());
  }

  if (args.Has("--mesh-out"))
  {
    if (characterReader->GetNumberOfPrimitives() == 0)
    {
      return Fail("ik", file + " has no skinned mesh (a bare skeleton): leave out --mesh-out");
    }
    errors.Watch(skinning);
    errors.Watch(skinning->GetExecutive());
    skinning->SetInputConnection(0, characterReader->GetOutputPort(0));
    skinning->SetSkeletonConnection(ik->GetOutputPort());
    if (!skinning->UpdateTimeStep(time) || errors.Failed())
    {
      return Fail("ik", errors.Message("inverse kinematics or skinning failed"));
    }
  }
  else
  {
    const int ok = (gltf || bvh || timed) ? ik->UpdateTimeStep(time) : ik->Update(0, nullptr);
    if (!ok || errors.Failed())
    {
      return Fail("ik", errors.Message("inverse kinematics failed"));
    }
  }

  if (args.Has("-o") && !WriteDataObject(ik->GetOutput(), out, error))
  {
    return Fail("ik", error);
  }
  if (args.Has("--mesh-out"))
  {
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
    vtkSmartPointer<vtkDataObject> mesh = blocks;
    if (Extension(meshOut) == ".vtp")
    {
      mesh = AppendBlocks(blocks);
    }
    if (!WriteDataObject(mesh, meshOut, error))
    {
      return Fail("ik", error);
    }
  }
  std::ostringstream summary;
  summary.imbue(std::locale::classic());
  summary << "armature ik: " << solverName << ", " << effector << ": distance "
          << HumanNumber(ik->GetDistance()) << " after " << ik->GetIterations()
          << (ik->GetIterations() == 1 ? " iteration" : " iterations") << ", "
          << (ik->GetReached() ? "reached" : "not reached") << " (tolerance "
          << HumanNumber(tolerance) << ")";
  if (gltf || bvh || timed)
  {
    summary << " at time " << HumanNumber(time) << held;
  }
  std::cout << summary.str() << "\n";
  return 0;
}

} // namespace cli
} // namespace armature
