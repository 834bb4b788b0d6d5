// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature convert IN OUT`: a character, a skeleton with clips or a BVH take from one format
// into another (.gltf, .glb, .bvh, .vtp, .vtm), every clip unless --clip names one.
#include "ArmatureBVHCommands.h"
#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"
#include "ArmatureGLTFCommands.h"

#include "vtkBVHReader.h"
#include "vtkBVHWriter.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkSkeletonReader.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <vtksys/SystemTools.hxx>

#include <cctype>
#include <iostream>

namespace armature
{
namespace cli
{

namespace
{

const char* const ConvertUsage =
  "convert IN OUT [--clip K|NAME] [--fps N] [--scale S]\n"
  "       armature convert MESH.vtp|.vtu|.vtm SKELETON.vtp OUT [--clip K|NAME] [--fps N]\n"
  "  IN: .gltf, .glb, .bvh, a skeleton .vtp with clips, or a .vtm with its _skeleton.vtp\n"
  "  beside it; OUT: .gltf, .glb, .bvh, .vtp (the skeleton and its clips) or .vtm (the mesh,\n"
  "  its images in its field data, and the skeleton beside it as OUT_skeleton.vtp).\n"
  "  Every clip is kept unless --clip names one (.bvh holds one: the first by default).\n"
  "  --fps: the frame rate of a .bvh output, or resamples the clip of a glTF output at N\n"
  "  frames per second. --scale: multiplies a BVH input's units (kept by default)";

bool IsIndex(const std::string& s)
{
  if (s.empty() || s.size() > 9)
  {
    return false;
  }
  for (char c : s)
  {
    if (!std::isdigit(static_cast<unsigned char>(c)))
    {
      return false;
    }
  }
  return true;
}

/// Keeps clip `k` alone in the clip arrays of `fd` (see docs/DataContract.md).
void KeepOneClip(vtkFieldData* fd, int k)
{
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ClipNames"));
  vtkDataArray* channels = fd->GetArray("ClipChannels");
  vtkDataArray* offsets = fd->GetArray("ClipChannelKeyOffsets");
  vtkDataArray* times = fd->GetArray("ClipKeyTimes");
  vtkDataArray* values = fd->GetArray("ClipKeyValues");
  if (!names || !channels || !offsets || !times || !values)
  {
    return;
  }
  vtkNew<vtkStringArray> newNames;
  newNames->SetName("ClipNames");
  newNames->InsertNextValue(names->GetValue(k));
  vtkNew<vtkIntArray> newChannels;
  newChannels->SetName("ClipChannels");
  newChannels->SetNumberOfComponents(4);
  vtkNew<vtkIdTypeArray> newOffsets;
  newOffsets->SetName("ClipChannelKeyOffsets");
  newOffsets->InsertNextValue(0);
  vtkNew<vtkDoubleArray> newTimes;
  newTimes->SetName("ClipKeyTimes");
  vtkNew<vtkDoubleArray> newValues;
  newValues->SetName("ClipKeyValues");
  // Values follow the channels in order; each channel's count comes from its keys.
  vtkIdType valueAt = 0;
  for (vtkIdType c = 0; c < channels->GetNumberOfTuples(); ++c)
  {
    const vtkIdType k0 = static_cast<vtkIdType>(offsets->GetTuple1(c));
    const vtkIdType k1 = static_cast<vtkIdType>(offsets->GetTuple1(c + 1));
    const int path = static_cast<int>(channels->GetComponent(c, 2));
    const int mode = static_cast<int>(channels->GetComponent(c, 3));
    const vtkIdType count = (k1 - k0) * (path == 1 ? 4 : 3) * (mode == 2 ? 3 : 1);
    if (static_cast<int>(channels->GetComponent(c, 0)) == k)
    {
      newChannels->InsertNextTuple4(0, channels->GetComponent(c, 1), path, mode);
      for (vtkIdType t = k0; t < k1; ++t)
      {
        newTimes->InsertNextValue(times->GetTuple1(t));
      }
      newOffsets->InsertNextValue(newTimes->GetNumberOfTuples());
      for (vtkIdType v = 0; v < count; ++v)
      {
        newValues->InsertNextValue(values->GetTuple1(valueAt + v));
      }
    }
    valueAt += count;
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
         newNames, newChannels, newOffsets, newTimes, newValues })
  {
    fd->RemoveArray(a->GetName());
    fd->AddArray(a);
  }
}

} // namespace

int Convert(int argc, char** argv)
{
  Arguments args;
  std::string error = args.Parse(argc, argv, { "--clip", "--fps", "--scale" }, {});
  if (args.Help)
  {
    return PrintUsage(ConvertUsage);
  }
  if (error.empty() && args.Positional.size() != 2 && args.Positional.size() != 3)
  {
    error = "expected IN OUT, or MESH SKELETON.vtp OUT";
  }
  double fps = 0, scale = 1;
  if (error.empty() && args.Has("--fps") && args.GetNumber("--fps", fps, error) && !(fps > 0))
  {
    error = "--fps must be positive, got '" + args.Get("--fps") + "'";
  }
  if (error.empty() && args.Has("--scale") && args.GetNumber("--scale", scale, error) &&
    !(scale > 0))
  {
    error = "--scale must be positive, got '" + args.Get("--scale") + "'";
  }
  std::string in = error.empty() ? args.Positional[args.Positional.size() - 2] : "";
  const std::string out = error.empty() ? args.Positional.back() : "";
  bool pair = args.Positional.size() == 3;
  std::string meshFile = pair ? args.Positional[0] : "";
  // `convert IN OUT.vtm` writes the skeleton beside the mesh as OUT_skeleton.vtp: a .vtm given
  // alone is read with it.
  if (error.empty() && !pair && Extension(in) == ".vtm")
  {
    const std::string beside = in.substr(0, in.size() - 4) + "_skeleton.vtp";
    if (vtksys::SystemTools::FileExists(beside, true) && IsSkeletonFile(beside))
    {
      meshFile = in;
      in = beside;
      pair = true;
    }
  }
  if (error.empty() && args.Has("--scale") && (pair || !IsBVHFile(in)))
  {
    error = "--scale applies to a .bvh input (it sets the take's units)";
  }
  const std::string outType = Extension(out);
  if (error.empty() && args.Has("--fps") && outType != ".bvh" && outType != ".gltf" &&
    outType != ".glb")
  {
    error = "--fps applies to a .bvh, .gltf or .glb output";
  }
  if (!error.empty())
  {
    return UsageError("convert", ConvertUsage, error);
  }
  if (outType != ".gltf" && outType != ".glb" && outType != ".bvh" && outType != ".vtp" &&
    outType != ".vtm")
  {
    return Fail("convert",
      "unsupported output file type '" + outType + "' (expected .gltf, .glb, .bvh, .vtp or .vtm)");
  }

  // The input: a skeleton source that follows time (its clips play), and the mesh if any.
  ErrorCapture errors;
  vtkSmartPointer<vtkAlgorithm> skeletonSource;
  vtkSmartPointer<vtkAlgorithm> meshSource;
  vtkSmartPointer<vtkDataObject> mesh;
  vtkGLTFCharacterReader* gltf = nullptr;
  vtkSkeletonReader* skeletonReader = nullptr;
  if (!pair && IsGLTFFile(in))
  {
    auto r = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    r->SetFileName(in.c_str());
    gltf = r;
    skeletonSource = r;
    meshSource = r;
  }
  else if (!pair && IsBVHFile(in))
  {
    auto r = vtkSmartPointer<vtkBVHReader>::New();
    r->SetFileName(in.c_str());
    r->SetScale(scale);
    skeletonSource = r;
  }
  else if (Extension(in) == ".vtp" && IsSkeletonFile(in))
  {
    auto r = vtkSmartPointer<vtkSkeletonReader>::New();
    r->SetFileName(in.c_str());
    skeletonReader = r;
    skeletonSource = r;
  }
  else
  {
    return Fail("convert",
      in + " is not a glTF file, a BVH take or a skeleton (.vtp with a JointName array)");
  }
  if (pair)
  {
    mesh = ReadMesh(meshFile, error);
    if (!mesh)
    {
      return Fail("convert", error);
    }
  }
  errors.Watch(skeletonSource);
  errors.Watch(skeletonSource->GetExecutive());
  skeletonSource->UpdateInformation();
  if (errors.Failed() || !skeletonSource->Update(gltf ? 1 : 0, nullptr) || errors.Failed())
  {
    return Fail("convert", errors.Message("cannot read " + in));
  }
  auto* skeleton = vtkPolyData::SafeDownCast(skeletonSource->GetOutputDataObject(gltf ? 1 : 0));
  const std::vector<ClipSummary> clips = SummarizeClips(skeleton->GetFieldData());

  // --clip: an index or a name.
  int clip = -1;
  if (args.Has("--clip"))
  {
    const std::string text = args.Get("--clip");
    for (std::size_t c = 0; c < clips.size(); ++c)
    {
      if (clips[c].Name == text)
      {
        clip = static_cast<int>(c);
      }
    }
    if (clip < 0 && IsIndex(text) && std::stoi(text) < static_cast<int>(clips.size()))
    {
      clip = std::stoi(text);
    }
    if (clip < 0)
    {
      return Fail("convert",
        "--clip " + text + ": " + in + " has " + std::to_string(clips.size()) +
          " clip(s), none with that index or name");
    }
  }
  // The clip that plays (baking, BVH): the one chosen, else the first.
  const int playing = clip >= 0 ? clip : 0;
  if (gltf)
  {
    gltf->SetActiveClip(clips.empty() ? -1 : playing);
  }
  if (skeletonReader)
  {
    skeletonReader->SetActiveClip(clips.empty() ? -1 : playing);
  }
  if (meshSource)
  {
    meshSource->Update(0, nullptr);
    mesh = meshSource->GetOutputDataObject(0);
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(mesh);
    if (blocks && blocks->GetNumberOfBlocks() == 0)
    {
      mesh = nullptr;
    }
  }

  if (outType == ".gltf" || outType == ".glb")
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors.Watch(writer);
    errors.Watch(writer->GetExecutive());
    writer->SetInputConnection(0, skeletonSource->GetOutputPort(gltf ? 1 : 0));
    if (mesh)
    {
      writer->SetMeshData(mesh);
    }
    // The images the blocks' materials use travel in the mesh's field data (the reader's, or
    // a .vtm of it), and the writer takes them from there.
    writer->SetFileName(out.c_str());
    writer->SetClipIndex(clip);
    if (fps > 0)
    {
      if (clips.size() > 1 && clip < 0)
      {
        return Fail("convert",
          "--fps resamples one clip and " + in + " has " + std::to_string(clips.size()) +
            ": name it with --clip");
      }
      writer->SetBake(vtkGLTFCharacterWriter::BAKE_ALWAYS);
      writer->SetSampleRate(fps);
      writer->SetBakedClipName(clips.empty() ? "baked" : clips[playing].Name.c_str());
    }
    if (!writer->Write() || errors.Failed())
    {
      return Fail("convert", errors.Message("cannot write " + out));
    }
  }
  else if (outType == ".bvh")
  {
    if (mesh)
    {
      Warn("convert", "a BVH file holds no mesh: only the skeleton and its motion are written");
    }
    if (clips.size() > 1 && clip < 0)
    {
      Warn("convert",
        "a BVH file holds one clip: writing clip 0 ('" + clips[0].Name + "') of " +
          std::to_string(clips.size()) + " (--clip picks another)");
    }
    vtkNew<vtkBVHWriter> writer;
    errors.Watch(writer);
    errors.Watch(writer->GetExecutive());
    writer->SetInputConnection(skeletonSource->GetOutputPort(gltf ? 1 : 0));
    writer->SetFileName(out.c_str());
    writer->SetClipIndex(playing);
    writer->SetFrameTime(fps > 0 ? 1.0 / fps : 0.0);
    if (!writer->Write() || errors.Failed())
    {
      return Fail("convert", errors.Message("cannot write " + out));
    }
  }
  else
  {
    // VTK XML: the skeleton (in its rest pose, clips in its field data), and the mesh.
    if (gltf)
    {
      gltf->SetActiveClip(-1);
    }
    if (skeletonReader)
    {
      skeletonReader->SetActiveClip(-1);
    }
    skeletonSource->Update(gltf ? 1 : 0, nullptr);
    vtkNew<vtkPolyData> rest;
    rest->DeepCopy(skeletonSource->GetOutputDataObject(gltf ? 1 : 0));
    if (clip >= 0)
    {
      KeepOneClip(rest->GetFieldData(), clip);
    }
    std::string skeletonOut = out;
    if (outType == ".vtm")
    {
      if (!mesh)
      {
        return Fail("convert", in + " has no mesh: write the skeleton to a .vtp file");
      }
      vtkSmartPointer<vtkMultiBlockDataSet> blocks = vtkMultiBlockDataSet::SafeDownCast(mesh);
      if (!blocks)
      {
        blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
        blocks->SetBlock(0, mesh);
      }
      if (!WriteDataObject(blocks, out, error))
      {
        return Fail("convert", error);
      }
      skeletonOut = out.substr(0, out.size() - 4) + "_skeleton.vtp";
    }
    else if (mesh)
    {
      Warn("convert", "a .vtp output holds the skeleton only: write .vtm to keep the mesh");
    }
    if (!WriteDataObject(rest, skeletonOut, error))
    {
      return Fail("convert", error);
    }
    if (skeletonOut != out)
    {
      std::cout << "wrote " << skeletonOut << "\n";
    }
  }
  std::cout << "wrote " << out << "\n";
  return 0;
}

} // namespace cli
} // namespace armature
