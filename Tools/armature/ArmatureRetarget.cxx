// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature retarget MOTION CHARACTER -o OUT`: a take (.bvh, a glTF clip, a skeleton .vtp with
// clips) drives a character (.gltf/.glb, or a skeleton .vtp) through vtkSkeletonRetarget, with
// the joint map found automatically (or read from --map), the root's travel scaled by the ratio
// of hip heights and the take turned to face the character's way; the result is written as an
// animated glTF (the character's mesh with it) or a BVH take.
#include "ArmatureBVHCommands.h"
#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"

#include "vtkBVHReader.h"
#include "vtkBVHWriter.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkSkeletonReader.h"
#include "vtkSkeletonRetarget.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace armature
{
namespace cli
{
namespace
{

const char* RetargetUsageText =
  "retarget MOTION.bvh|.gltf|.glb|.vtp CHARACTER.gltf|.glb|.vtp -o OUT.glb|.gltf|.bvh "
  "[--map FILE] [--print-map] [--clip K|NAME] [--fps N] [--root-scale K | --in-place]";

int RetargetUsage(const std::string& error)
{
  return UsageError("retarget", RetargetUsageText, error);
}

bool IsGLTF(const std::string& path)
{
  const std::string e = Extension(path);
  return e == ".gltf" || e == ".glb";
}

std::string Trim(const std::string& s)
{
  const std::size_t b = s.find_first_not_of(" \t\r");
  const std::size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::set<std::string> JointNames(vtkPolyData* skeleton)
{
  std::set<std::string> names;
  auto* a = vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
  {
    names.insert(a->GetValue(i));
  }
  return names;
}

// Reads "SOURCE -> TARGET" lines ('#' starts a comment) into the filter's table; lines naming
// a joint that either skeleton lacks are warned about and skipped. Returns "" or an error.
std::string ReadMap(const std::string& path,
  vtkPolyData* source,
  vtkPolyData* target,
  vtkSkeletonRetarget* retarget)
{
  std::ifstream in(path);
  if (!in)
  {
    return "cannot read the map file " + path;
  }
  const std::set<std::string> sources = JointNames(source), targets = JointNames(target);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty())
    {
      continue;
    }
    const std::size_t arrow = line.find("->");
    const std::string where = path + " line " + std::to_string(number);
    if (arrow == std::string::npos)
    {
      return where + ": expected 'SOURCE -> TARGET', got '" + line + "'";
    }
    const std::string s = Trim(line.substr(0, arrow)), t = Trim(line.substr(arrow + 2));
    if (s.empty() || t.empty())
    {
      return where + ": expected 'SOURCE -> TARGET', got '" + line + "'";
    }
    if (!sources.count(s))
    {
      Warn("retarget", where + ": the motion has no joint '" + s + "'; line skipped");
      continue;
    }
    if (!targets.count(t))
    {
      Warn("retarget", where + ": the character has no joint '" + t + "'; line skipped");
      continue;
    }
    retarget->SetMapping(s.c_str(), t.c_str());
  }
  return "";
}

void PrintMap(std::ostream& os,
  vtkSkeletonRetarget* retarget,
  const std::string& motion,
  const std::string& character)
{
  os << "# joint map: " << motion << " -> " << character << " (SOURCE -> TARGET, "
     << "edit and pass back with --map)\n";
  for (int i = 0; i < retarget->GetNumberOfMappings(); ++i)
  {
    const std::string reason = retarget->GetMappingReason(i);
    os << retarget->GetMappingSource(i) << " -> " << retarget->GetMappingTarget(i);
    if (!reason.empty())
    {
      os << "  # " << reason;
    }
    os << "\n";
  }
}

} // namespace

int Retarget(int argc, char** argv)
{
  Arguments args;
  const std::string parseError = args.Parse(argc,
    argv,
    { "-o", "--map", "--clip", "--fps", "--root-scale" },
    { "--print-map", "--in-place" });
  if (args.Help)
  {
    return PrintUsage(RetargetUsageText);
  }
  if (!parseError.empty())
  {
    return RetargetUsage(parseError);
  }
  if (args.Positional.size() != 2)
  {
    return RetargetUsage("expected a motion and a character");
  }
  const std::string motionFile = args.Positional[0], characterFile = args.Positional[1];
  const std::string out = args.Get("-o");
  const bool printMap = args.Has("--print-map");
  if (out.empty() && !printMap)
  {
    return RetargetUsage("-o OUT.glb|.gltf|.bvh is required (or --print-map alone)");
  }
  const std::string outExt = Extension(out);
  if (!out.empty() && outExt != ".glb" && outExt != ".gltf" && outExt != ".bvh")
  {
    return RetargetUsage("the output is an animation: .glb, .gltf or .bvh, not '" + out + "'");
  }
  if (args.Has("--root-scale") && args.Has("--in-place"))
  {
    return RetargetUsage("--root-scale and --in-place exclude each other");
  }
  double fps = 0.0, rootScale = 0.0;
  std::string error;
  if (args.Has("--fps") && (!args.GetNumber("--fps", fps, error) || fps <= 0.0))
  {
    return RetargetUsage(error.empty() ? "--fps expects a positive number" : error);
  }
  if (args.Has("--root-scale") && !args.GetNumber("--root-scale", rootScale, error))
  {
    return RetargetUsage(error);
  }
  const std::string motionExt = Extension(motionFile), characterExt = Extension(characterFile);
  if (!IsBVHFile(motionFile) && !IsGLTF(motionFile) && motionExt != ".vtp")
  {
    return RetargetUsage(
      "the motion is a .bvh, .gltf, .glb or skeleton .vtp, not '" + motionFile + "'");
  }
  if (!IsGLTF(characterFile) && characterExt != ".vtp")
  {
    return RetargetUsage(
      "the character is a .gltf, .glb or skeleton .vtp, not '" + characterFile + "'");
  }
  if (args.Has("--clip") && IsBVHFile(motionFile))
  {
    return RetargetUsage("--clip picks a clip of a glTF or .vtp motion; a BVH file is one take");
  }

  ErrorCapture errors;
  // The motion: its skeleton over time, as an algorithm output.
  vtkSmartPointer<vtkAlgorithm> motionReader;
  vtkAlgorithmOutput* motionPort = nullptr;
  if (IsBVHFile(motionFile))
  {
    auto r = vtkSmartPointer<vtkBVHReader>::New();
    r->SetFileName(motionFile.c_str());
    motionReader = r;
    motionPort = r->GetOutputPort();
  }
  else if (IsGLTF(motionFile))
  {
    auto r = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    r->SetFileName(motionFile.c_str());
    motionReader = r;
    motionPort = r->GetOutputPort(1);
  }
  else
  {
    auto r = vtkSmartPointer<vtkSkeletonReader>::New();
    r->SetFileName(motionFile.c_str());
    motionReader = r;
    motionPort = r->GetOutputPort();
  }
  errors.Watch(motionReader);
  if (args.Has("--clip"))
  {
    const std::string clip = args.Get("--clip");
    const bool isIndex = !clip.empty() && clip.find_first_not_of("0123456789") == std::string::npos;
    if (auto* g = vtkGLTFCharacterReader::SafeDownCast(motionReader))
    {
      if (isIndex)
      {
        g->SetActiveClip(std::stoi(clip));
      }
      else
      {
        g->SetActiveClipName(clip.c_str());
      }
    }
    else if (auto* s = vtkSkeletonReader::SafeDownCast(motionReader))
    {
      if (!isIndex)
      {
        return RetargetUsage("--clip of a skeleton .vtp is an index");
      }
      s->SetActiveClip(std::stoi(clip));
    }
  }
  motionReader->UpdateInformation();
  vtkInformation* motionInfo = motionReader->GetOutputInformation(motionPort->GetIndex());
  double start = 0.0;
  if (motionInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
  {
    start = motionInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[0];
  }
  motionReader->UpdateTimeStep(start);
  if (errors.Failed())
  {
    return Fail("retarget", errors.Message(motionFile + ": cannot read the motion"));
  }
  vtkPolyData* sourceAtStart =
    vtkPolyData::SafeDownCast(motionReader->GetOutputDataObject(motionPort->GetIndex()));
  if (!sourceAtStart || !sourceAtStart->GetPointData()->GetAbstractArray("JointName"))
  {
    return Fail("retarget", motionFile + " holds no skeleton");
  }
  vtkNew<vtkPolyData> source;
  source->DeepCopy(sourceAtStart);
  if (!motionInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    return Fail("retarget", motionFile + " has no motion (no clip, no time steps)");
  }

  // The character: its skeleton at rest and, for a glTF, its mesh.
  vtkSmartPointer<vtkAlgorithm> characterReader;
  vtkAlgorithmOutput* characterSkeleton = nullptr;
  vtkAlgorithmOutput* characterMesh = nullptr;
  if (IsGLTF(characterFile))
  {
    auto r = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    r->SetFileName(characterFile.c_str());
    r->SetActiveClip(-1); // the bind pose: its own clips are replaced
    characterReader = r;
    characterSkeleton = r->GetOutputPort(1);
    characterMesh = r->GetOutputPort(0);
  }
  else
  {
    auto r = vtkSmartPointer<vtkSkeletonReader>::New();
    r->SetFileName(characterFile.c_str());
    characterReader = r;
    characterSkeleton = r->GetOutputPort();
  }
  errors.Watch(characterReader);
  characterReader->Update();
  if (errors.Failed())
  {
    return Fail("retarget", errors.Message(characterFile + ": cannot read the character"));
  }
  vtkPolyData* target =
    vtkPolyData::SafeDownCast(characterReader->GetOutputDataObject(characterSkeleton->GetIndex()));
  if (!target || !target->GetPointData()->GetAbstractArray("JointName"))
  {
    return Fail("retarget", characterFile + " holds no skeleton");
  }

  // The map: automatic (its search also measures the hips and the facings), or the file's.
  vtkNew<vtkSkeletonRetarget> retarget;
  bool measured = false;
  std::string searchError;
  {
    // With --map, a failed search only leaves the hip heights unmeasured.
    ErrorCapture search;
    search.Watch(retarget);
    measured = retarget->ComputeAutomaticMapping(source, target);
    searchError = search.Message("no joint map found");
  }
  errors.Watch(retarget);
  if (args.Has("--map"))
  {
    retarget->RemoveAllMappings();
    error = ReadMap(args.Get("--map"), source, target, retarget);
    if (!error.empty())
    {
      return Fail("retarget", error);
    }
    if (retarget->GetNumberOfMappings() == 0)
    {
      return Fail("retarget",
        "the map " + args.Get("--map") + " pairs no joint of " + motionFile + " with one of " +
          characterFile);
    }
  }
  else if (!measured)
  {
    return Fail("retarget", searchError + " (write one: SOURCE -> TARGET lines, --map FILE)");
  }
  if (printMap)
  {
    PrintMap(std::cout, retarget, motionFile, characterFile);
    if (out.empty())
    {
      return 0;
    }
  }

  // Root travel: scaled by the hip heights so the feet neither skate nor float, from the
  // take's first frame; the take turned to face the character's way.
  double scale = 0.0;
  if (args.Has("--root-scale"))
  {
    scale = rootScale;
  }
  else if (!args.Has("--in-place"))
  {
    if (measured && retarget->GetSourceHipHeight() > 0.0 && retarget->GetTargetHipHeight() > 0.0)
    {
      scale = retarget->GetTargetHipHeight() / retarget->GetSourceHipHeight();
    }
    else
    {
      scale = 1.0;
      Warn("retarget",
        "cannot measure the hip heights (no legs found): the root travels unscaled; "
        "--root-scale K sets the factor");
    }
  }
  retarget->SetInputConnection(characterSkeleton);
  retarget->SetSourceConnection(motionPort);
  retarget->AlignBoneDirectionsOn();
  retarget->SetRootTranslationScale(scale);
  double reference[3];
  source->GetPoint(0, reference);
  vtkDataArray* parents = source->GetPointData()->GetArray("JointParent");
  for (vtkIdType j = 0; parents && j < source->GetNumberOfPoints(); ++j)
  {
    if (parents->GetComponent(j, 0) < 0)
    {
      source->GetPoint(j, reference); // the first root
      break;
    }
  }
  retarget->UseSourceRootReferenceOn();
  retarget->SetSourceRootReference(reference);
  if (measured)
  {
    retarget->SetSourceToTargetRotation(retarget->GetFacingYaw(), 0.0, 1.0, 0.0);
  }

  // Written through a temporary file and a rename by both writers: no half-written output.
  int frames = 0;
  if (outExt == ".bvh")
  {
    vtkNew<vtkBVHWriter> writer;
    errors.Watch(writer);
    writer->SetInputConnection(retarget->GetOutputPort());
    writer->SetFileName(out.c_str());
    if (fps > 0.0)
    {
      writer->SetFrameTime(1.0 / fps);
    }
    writer->Write();
  }
  else
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors.Watch(writer);
    writer->SetInputConnection(retarget->GetOutputPort());
    if (characterMesh)
    {
      // The images of the character's materials come with its mesh's field data.
      writer->SetMeshConnection(characterMesh);
    }
    writer->SetBakedClipName("retargeted");
    writer->SetSampleRate(fps);
    writer->SetFileName(out.c_str());
    writer->Write();
  }
  if (errors.Failed())
  {
    return Fail("retarget", errors.Message("cannot write " + out));
  }
  vtkInformation* outInfo = retarget->GetOutputInformation(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    frames = outInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  }
  std::cout << "armature retarget: " << motionFile << " onto " << characterFile << ": "
            << retarget->GetNumberOfMappings() << " joints mapped ("
            << (args.Has("--map") ? "from " + args.Get("--map") : std::string("automatic"))
            << "), root scale " << HumanNumber(scale) << ", "
            << (fps > 0.0 ? "sampled at " + HumanNumber(fps) + " fps"
                          : std::to_string(frames) + (frames == 1 ? " time step" : " time steps"))
            << " -> " << out << "\n";
  return 0;
}

} // namespace cli
} // namespace armature
