// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature pose FILE ...`: the character (skinned mesh and/or skeleton) of a file at one time.
// Pose dispatches by the file's extension; each format has its own implementation (glTF here).
#include "ArmatureBVHCommands.h"
#include "ArmatureCommands.h"
#include "ArmatureGLTFCommands.h"

#include "ArmatureCLIUtilities.h"
#include "ArmatureLayers.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonBlend.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace armature
{
namespace cli
{

namespace
{

/// The input of `pose`: the first argument with the extension of an input format that is not
/// the value of an output option. (Formats have options of their own, so the input cannot be
/// told by its position alone.)
std::string InputFile(int argc, char** argv, bool (*isInput)(const std::string&))
{
  for (int i = 0; i < argc; ++i)
  {
    std::string a = argv[i];
    if (a == "-o" || a == "--skeleton-out" || a == "--mesh-out")
    {
      ++i;
    }
    else if (isInput(a))
    {
      return a;
    }
  }
  return std::string();
}

bool IsSkeletonInput(const std::string& path)
{
  return Extension(path) == ".vtp";
}

bool IsInputFile(const std::string& path)
{
  return IsGLTFFile(path) || IsBVHFile(path) || IsSkeletonInput(path);
}

bool IsInteger(const std::string& s)
{
  std::size_t i = !s.empty() && s[0] == '-' ? 1 : 0;
  if (i == s.size() || s.size() > 9)
  {
    return false;
  }
  for (; i < s.size(); ++i)
  {
    if (!std::isdigit(static_cast<unsigned char>(s[i])))
    {
      return false;
    }
  }
  return true;
}

const char* const SkeletonPoseUsage =
  "pose SKELETON.vtp -o|--skeleton-out S.vtp [--time T] [--clip K | --layer "
  "CLIP[:WEIGHT[:additive]] "
  "[--mask JOINT[:VALUE]]... ...]";

/// The names of a reader's clips (after UpdateInformation).
template <typename Reader>
std::vector<std::string> ClipNames(Reader* reader)
{
  std::vector<std::string> names;
  for (int k = 0; k < reader->GetNumberOfClips(); ++k)
  {
    const char* name = reader->GetClipName(k);
    names.emplace_back(name ? name : "");
  }
  return names;
}

/// The time of a layered pose: --time (checked against the blend's range), else the start of
/// the blend's range (0 without one).
void LayersTime(vtkSkeletonBlend* blend, bool timed, double& time)
{
  vtkInformation* info = blend->GetOutputInformation(0);
  if (timed)
  {
    CheckClipTime("pose", time, info);
  }
  else if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
  {
    time = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[0];
  }
}

/// `pose SKELETON.vtp`: the skeleton's own pose (what `ik` or `pose` wrote), or its clip at
/// --time, written again (e.g. to pick one time out of a clip).
int SkeletonPose(int argc, char** argv)
{
  Arguments args;
  std::string error =
    args.Parse(argc, argv, { "-o", "--time", "--clip", "--skeleton-out", "--layer", "--mask" }, {});
  if (error.empty())
  {
    error = args.Alias("-o", "--skeleton-out"); // the one output, as every command spells it
  }
  if (args.Help)
  {
    return PrintUsage(SkeletonPoseUsage);
  }
  std::vector<LayerSpec> layers;
  if (error.empty())
  {
    error = ParseLayers(args, layers);
  }
  if (error.empty() && !layers.empty() && args.Has("--clip"))
  {
    error = "give --clip or --layer, not both";
  }
  if (error.empty() && args.Positional.size() != 1)
  {
    error = "expected one input file";
  }
  if (error.empty() && !args.Has("--skeleton-out"))
  {
    error = "--skeleton-out is required";
  }
  double time = 0.0;
  const bool timed = args.Has("--time");
  if (error.empty() && timed)
  {
    args.GetNumber("--time", time, error);
  }
  int clip = timed ? 0 : -1; // without --time: the skeleton's own pose
  if (error.empty() && args.Has("--clip"))
  {
    const std::string text = args.Get("--clip");
    if (text == "none")
    {
      clip = -1;
    }
    else if (!IsInteger(text) || std::stoi(text) < 0)
    {
      error = "--clip takes an index (or none) for a .vtp skeleton, got '" + text + "'";
    }
    else
    {
      clip = std::stoi(text);
    }
  }
  if (!error.empty())
  {
    return UsageError("pose", SkeletonPoseUsage, error);
  }
  const std::string file = args.Positional[0];
  const std::string out = args.Get("--skeleton-out");
  if (Extension(out) != ".vtp")
  {
    return Fail("pose", "--skeleton-out must name a .vtp file, got '" + out + "'");
  }
  if (!IsSkeletonFile(file))
  {
    return Fail("pose", file + " is not a skeleton file (.vtp with a JointName array)");
  }
  ErrorCapture errors;
  vtkNew<vtkSkeletonReader> reader;
  errors.Watch(reader);
  reader->SetFileName(file.c_str());
  reader->SetActiveClip(clip);
  reader->UpdateInformation();
  if (errors.Failed())
  {
    return Fail("pose", errors.Message("cannot read skeleton " + file));
  }
  if (!layers.empty())
  {
    // One reader per layer, each playing its clip, blended.
    const std::vector<std::string> names = ClipNames(reader.Get());
    std::vector<vtkSmartPointer<vtkSkeletonReader>> readers;
    std::vector<vtkAlgorithm*> sources;
    for (const LayerSpec& layer : layers)
    {
      const int k = FindLayerClip(layer.Clip, names, file, error);
      if (k < 0)
      {
        return Fail("pose", error);
      }
      auto layerReader = vtkSmartPointer<vtkSkeletonReader>::New();
      errors.Watch(layerReader);
      errors.Watch(layerReader->GetExecutive());
      layerReader->SetFileName(file.c_str());
      layerReader->SetActiveClip(k);
      readers.push_back(layerReader);
      sources.push_back(layerReader);
    }
    vtkSmartPointer<vtkSkeletonBlend> blend = BlendLayers(layers, sources, 0, file, error);
    if (!blend)
    {
      return Fail("pose", errors.Message(error));
    }
    errors.Watch(blend);
    errors.Watch(blend->GetExecutive());
    blend->UpdateInformation();
    LayersTime(blend, timed, time);
    if (!blend->UpdateTimeStep(time) || errors.Failed())
    {
      return Fail("pose", errors.Message("cannot blend the layers of " + file));
    }
    if (!WriteDataObject(blend->GetOutput(), out, error))
    {
      return Fail("pose", error);
    }
    return 0;
  }
  if (clip >= reader->GetNumberOfClips())
  {
    return Fail("pose",
      "--clip " + std::to_string(clip) + ": " + file + " has " +
        std::to_string(reader->GetNumberOfClips()) + " clip(s)");
  }
  if (timed)
  {
    CheckClipTime("pose", time, reader->GetOutputInformation(0));
  }
  const int ok = timed ? reader->UpdateTimeStep(time) : reader->Update(0, nullptr);
  // The observer records the errors of the update (after the information pass above).
  // cppcheck-suppress identicalConditionAfterEarlyExit
  if (!ok || errors.Failed())
  {
    return Fail("pose", errors.Message("cannot pose " + file));
  }
  if (!WriteDataObject(reader->GetOutput(), out, error))
  {
    return Fail("pose", error);
  }
  return 0;
}

const std::vector<std::string> GLTFValueOptions = { "-o",
  "--time",
  "--clip",
  "--skeleton-out",
  "--mesh-out",
  "--method",
  "--layer",
  "--mask" };

int GLTFUsage(const std::string& error)
{
  return UsageError("pose", GLTFPoseUsage(), error);
}

} // namespace

const char* GLTFPoseUsage()
{
  return "pose FILE.gltf|.glb [--time T] [--clip K|NAME | --layer CLIP[:WEIGHT[:additive]] "
         "[--mask JOINT[:VALUE]]... ...] [-o|--mesh-out MESH.vtp|.vtm] [--skeleton-out S.vtp] "
         "[--no-normalize] [--method linear|dualquat]";
}

int GLTFPose(int argc, char** argv)
{
  Arguments args;
  std::string error = args.Parse(argc, argv, GLTFValueOptions, { "--no-normalize" });
  if (args.Help)
  {
    return PrintUsage(GLTFPoseUsage());
  }
  if (error.empty())
  {
    error = args.Alias("--mesh-out", "-o"); // the mesh, as `ik` spells it
  }
  int method = vtkSkinningFilter::LINEAR;
  if (error.empty())
  {
    ParseSkinningMethod(args.Get("--method"), method, error);
  }
  std::vector<LayerSpec> layers;
  if (error.empty())
  {
    error = ParseLayers(args, layers);
  }
  if (error.empty() && !layers.empty() && args.Has("--clip"))
  {
    error = "give --clip or --layer, not both";
  }
  if (!error.empty())
  {
    return GLTFUsage(error);
  }
  if (args.Positional.size() != 1)
  {
    return GLTFUsage("expected one input file");
  }
  if (!args.Has("-o") && !args.Has("--skeleton-out"))
  {
    return GLTFUsage("nothing to write: give -o OUT.vtp|.vtm and/or --skeleton-out S.vtp");
  }
  const std::string file = args.Positional[0];
  const std::string out = args.Get("-o");
  const std::string skeletonOut = args.Get("--skeleton-out");
  if (args.Has("-o") && Extension(out) != ".vtp" && Extension(out) != ".vtm")
  {
    return Fail("pose",
      "unsupported output file type '" + Extension(out) + "' for -o (expected .vtp or .vtm)");
  }
  if (args.Has("--skeleton-out") && Extension(skeletonOut) != ".vtp")
  {
    return Fail("pose",
      "unsupported output file type '" + Extension(skeletonOut) +
        "' for --skeleton-out (expected .vtp)");
  }
  double time = 0.0;
  const bool timed = args.Has("--time");
  if (timed && !args.GetNumber("--time", time, error))
  {
    return GLTFUsage(error);
  }

  ErrorCapture errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors.Watch(reader);
  errors.Watch(reader->GetExecutive());
  reader->SetFileName(file.c_str());
  reader->SetNormalizeWeights(!args.Has("--no-normalize"));
  reader->SetActiveClip(-1); // read the file without choosing a clip yet
  reader->UpdateInformation();
  if (errors.Failed())
  {
    return Fail("pose", errors.Message("cannot read glTF file " + file));
  }

  // --layer: one reader per layer, each playing its clip, blended; the mesh is the first's.
  std::vector<vtkSmartPointer<vtkGLTFCharacterReader>> readers;
  vtkSmartPointer<vtkSkeletonBlend> blend;
  if (!layers.empty())
  {
    const std::vector<std::string> names = ClipNames(reader.Get());
    std::vector<vtkAlgorithm*> sources;
    for (const LayerSpec& layer : layers)
    {
      const int k = FindLayerClip(layer.Clip, names, file, error);
      if (k < 0)
      {
        return Fail("pose", error);
      }
      auto layerReader = vtkSmartPointer<vtkGLTFCharacterReader>::New();
      errors.Watch(layerReader);
      errors.Watch(layerReader->GetExecutive());
      layerReader->SetFileName(file.c_str());
      layerReader->SetNormalizeWeights(!args.Has("--no-normalize"));
      layerReader->SetActiveClip(k);
      readers.push_back(layerReader);
      sources.push_back(layerReader);
    }
    blend = BlendLayers(layers, sources, 1, file, error);
    if (!blend)
    {
      return Fail("pose", errors.Message(error));
    }
    errors.Watch(blend);
    errors.Watch(blend->GetExecutive());
    blend->UpdateInformation();
    if (errors.Failed())
    {
      return Fail("pose", errors.Message("cannot blend the layers of " + file));
    }
    LayersTime(blend, timed, time);
  }
  // --clip: an index (-1: none, the bind pose), a name, or "none".
  else if (args.Has("--clip"))
  {
    const std::string clip = args.Get("--clip");
    if (IsInteger(clip))
    {
      const int k = std::stoi(clip);
      if (k < -1 || k >= reader->GetNumberOfClips())
      {
        return Fail("pose",
          "--clip " + clip + ": " + file + " has " + std::to_string(reader->GetNumberOfClips()) +
            " clip(s)");
      }
      reader->SetActiveClip(k);
    }
    else if (clip == "none" && reader->FindClip("none") < 0)
    {
      reader->SetActiveClip(-1);
    }
    else
    {
      reader->SetActiveClipName(clip.c_str());
    }
  }
  else
  {
    reader->SetActiveClip(0); // the first clip, or the bind pose without clips
  }
  reader->UpdateInformation();
  // The observer records the errors of this second pass (the clip chosen above).
  // cppcheck-suppress identicalConditionAfterEarlyExit
  if (errors.Failed())
  {
    return Fail("pose", errors.Message("cannot select the clip"));
  }
  if (!blend && !timed)
  {
    // Without --time: the start of the clip (a blend's time was chosen above).
    vtkInformation* info = reader->GetOutputInformation(1);
    if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
    {
      time = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[0];
    }
  }
  else if (!blend)
  {
    CheckClipTime("pose", time, reader->GetOutputInformation(1));
  }

  if (args.Has("-o"))
  {
    if (reader->GetNumberOfPrimitives() == 0)
    {
      return Fail("pose",
        file +
          " has no skinned mesh (a bare skeleton): leave out -o and write "
          "the posed skeleton with --skeleton-out");
    }
    vtkNew<vtkSkinningFilter> skinning;
    errors.Watch(skinning);
    errors.Watch(skinning->GetExecutive());
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(blend ? blend->GetOutputPort() : reader->GetOutputPort(1));
    skinning->SetNormalizeWeights(!args.Has("--no-normalize"));
    skinning->SetMethod(method);
    if (!skinning->UpdateTimeStep(time) || errors.Failed())
    {
      return Fail("pose", errors.Message("skinning failed"));
    }
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
    vtkSmartPointer<vtkDataObject> result = blocks;
    if (Extension(out) == ".vtp")
    {
      result = AppendBlocks(blocks);
    }
    if (!WriteDataObject(result, out, error))
    {
      return Fail("pose", error);
    }
  }

  if (args.Has("--skeleton-out") && blend)
  {
    if (!blend->UpdateTimeStep(time) || errors.Failed())
    {
      return Fail("pose", errors.Message("cannot blend the layers of " + file));
    }
    if (!WriteDataObject(blend->GetOutput(), skeletonOut, error))
    {
      return Fail("pose", error);
    }
  }
  else if (args.Has("--skeleton-out"))
  {
    // Port 1 at the same time (already there when the mesh was skinned).
    vtkNew<vtkInformationVector> requests;
    requests->SetNumberOfInformationObjects(reader->GetNumberOfOutputPorts());
    requests->GetInformationObject(1)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
    if (!reader->Update(1, requests) || errors.Failed())
    {
      return Fail("pose", errors.Message("cannot pose the skeleton"));
    }
    if (!WriteDataObject(reader->GetSkeletonOutput(), skeletonOut, error))
    {
      return Fail("pose", error);
    }
  }
  return 0;
}

int Pose(int argc, char** argv)
{
  // Dispatch by the input's extension. Each format parses its own options.
  const std::string file = InputFile(argc, argv, IsInputFile);
  if (file.empty() &&
    std::any_of(argv,
      argv + argc,
      [](const char* a) { return std::string(a) == "-h" || std::string(a) == "--help"; }))
  {
    PrintUsage(GLTFPoseUsage());
    PrintUsage(BVHPoseUsage());
    return PrintUsage(SkeletonPoseUsage);
  }
  if (IsGLTFFile(file))
  {
    return GLTFPose(argc, argv);
  }
  if (IsBVHFile(file))
  {
    return BVHPose(argc, argv);
  }
  if (IsSkeletonInput(file))
  {
    return SkeletonPose(argc, argv);
  }
  // No input of a known type: name the argument that looks like the input, if any.
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (std::find(GLTFValueOptions.begin(), GLTFValueOptions.end(), a) != GLTFValueOptions.end())
    {
      ++i;
    }
    else if (!a.empty() && a[0] != '-')
    {
      return Fail("pose",
        "unsupported file type '" + Extension(a) + "' for " + a +
          " (expected .gltf, .glb, .bvh or a skeleton .vtp)");
    }
  }
  UsageError("pose", GLTFPoseUsage(), "");
  return UsageError("pose", BVHPoseUsage(), "expected an input file (.gltf, .glb or .bvh)");
}

} // namespace cli
} // namespace armature
