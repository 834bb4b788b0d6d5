// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGLTFCharacterReader.h"

#include "ArmatureGLTFDocument.h"
#include "ArmatureGLTFLoader.h"
#include "ArmatureSkeletonIO.h"

#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkGLTFCharacterReader);

using armature::gltf::Document;

struct vtkGLTFCharacterReader::vtkInternals
{
  std::string LoadedFile;
  long LoadedTime = -1;
  bool LoadedNormalize = true;
  std::unique_ptr<Document> Doc;
  int PlayingClip = -1;
};

vtkGLTFCharacterReader::vtkGLTFCharacterReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkGLTFCharacterReader::~vtkGLTFCharacterReader()
{
  this->SetFileName(nullptr);
  delete[] this->ActiveClipName;
}

void vtkGLTFCharacterReader::SetActiveClip(int index)
{
  if (this->ActiveClip != index || this->ActiveClipName)
  {
    this->ActiveClip = index;
    delete[] this->ActiveClipName;
    this->ActiveClipName = nullptr;
    this->Modified();
  }
}

void vtkGLTFCharacterReader::SetActiveClipName(const char* name)
{
  const bool none = !name || !*name;
  if (none && !this->ActiveClipName)
  {
    return;
  }
  if (!none && this->ActiveClipName && std::string(name) == this->ActiveClipName)
  {
    return;
  }
  delete[] this->ActiveClipName;
  this->ActiveClipName = nullptr;
  if (!none)
  {
    const std::size_t n = std::char_traits<char>::length(name);
    this->ActiveClipName = new char[n + 1];
    std::copy(name, name + n + 1, this->ActiveClipName);
  }
  this->Modified();
}

int vtkGLTFCharacterReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkMultiBlockDataSet" : "vtkPolyData");
  return 1;
}

vtkMultiBlockDataSet* vtkGLTFCharacterReader::GetMeshOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkGLTFCharacterReader::GetSkeletonOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

bool vtkGLTFCharacterReader::Load()
{
  vtkInternals& in = *this->Internals;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return false;
  }
  const std::string file = this->FileName;
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    vtkErrorMacro("cannot open glTF file '" << file << "'");
    in.Doc.reset();
    in.LoadedFile.clear();
    return false;
  }
  const long mtime = vtksys::SystemTools::ModifiedTime(file);
  if (in.Doc && in.LoadedFile == file && in.LoadedTime == mtime &&
    in.LoadedNormalize == this->NormalizeWeights)
  {
    return true;
  }
  in.Doc.reset();
  in.LoadedFile.clear();

  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(file));
  if (ext != ".gltf" && ext != ".glb")
  {
    vtkErrorMacro("'" << file << "' is not a glTF file (expected the extension .gltf or .glb)");
    return false;
  }

  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro("cannot read glTF file '" << file << "': " << what);
    return false;
  };
  std::shared_ptr<vtkGLTFDocumentLoader::Model> model;
  std::vector<std::string> warnings;
  std::vector<std::vector<std::string>> targetNames;
  std::vector<std::vector<std::array<int, 2>>> samplerFloat64;
  std::vector<std::vector<double>> nodeTRS;
  const std::string loadError = armature::gltf::LoadModel(
    file, ext == ".glb", model, warnings, &targetNames, &samplerFloat64, &nodeTRS);
  if (!loadError.empty())
  {
    return fail(loadError);
  }
  for (const std::string& w : warnings)
  {
    vtkWarningMacro("'" << file << "': " << w);
  }

  std::unique_ptr<Document> doc(new Document);
  doc->MeshTargetNames = std::move(targetNames);
  doc->SamplerFloat64 = std::move(samplerFloat64);
  doc->NodeTRS = std::move(nodeTRS);
  const std::string error = armature::gltf::BuildDocument(*model, this->NormalizeWeights, *doc);
  if (!error.empty())
  {
    return fail(error);
  }
  for (const std::string& w : doc->Warnings)
  {
    vtkWarningMacro("'" << file << "': " << w);
  }
  in.Doc = std::move(doc);
  in.LoadedFile = file;
  in.LoadedTime = mtime;
  in.LoadedNormalize = this->NormalizeWeights;
  return true;
}

int vtkGLTFCharacterReader::ResolveActiveClip()
{
  const Document& doc = *this->Internals->Doc;
  const int n = static_cast<int>(doc.Clips.size());
  if (this->ActiveClipName)
  {
    const int found = this->FindClip(this->ActiveClipName);
    if (found < 0)
    {
      std::string names;
      for (const auto& c : doc.Clips)
      {
        names += (names.empty() ? "'" : ", '") + c.Name + "'";
      }
      vtkErrorMacro("'" << this->FileName << "' has no clip named '" << this->ActiveClipName
                        << "' (clips: " << (names.empty() ? "none" : names) << ")");
      return -2;
    }
    return found;
  }
  if (this->ActiveClip < -1 || (this->ActiveClip >= n && !(this->ActiveClip == 0 && n == 0)))
  {
    vtkErrorMacro("ActiveClip is " << this->ActiveClip << " but '" << this->FileName << "' has "
                                   << n << " clip(s)");
    return -2;
  }
  return this->ActiveClip < n ? this->ActiveClip : -1;
}

int vtkGLTFCharacterReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  const int clip = this->ResolveActiveClip();
  if (clip < -1)
  {
    return 0;
  }
  this->Internals->PlayingClip = clip;
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    if (clip >= 0)
    {
      const armature::AnimationClip& c =
        this->Internals->Doc->Clips[static_cast<std::size_t>(clip)];
      const std::vector<double> times = c.KeyTimes();
      double range[2];
      c.TimeRange(range);
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
        times.data(),
        static_cast<int>(times.size()));
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
  }
  return 1;
}

int vtkGLTFCharacterReader::RequestData(vtkInformation* request,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* meshInfo = outputVector->GetInformationObject(0);
  vtkInformation* skeletonInfo = outputVector->GetInformationObject(1);
  vtkMultiBlockDataSet* mesh = vtkMultiBlockDataSet::GetData(meshInfo);
  vtkPolyData* skeleton = vtkPolyData::GetData(skeletonInfo);
  const Document* doc = this->Internals->Doc.get();
  if (!doc || !mesh || !skeleton)
  {
    vtkErrorMacro("no glTF file loaded");
    return 0;
  }
  const auto timeKey = vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP();

  // Port 0: the bind-pose mesh, shared with the cache (downstream filters do not modify it).
  mesh->ShallowCopy(doc->Mesh);
  mesh->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  if (meshInfo->Has(timeKey))
  {
    // Same mesh at every time; stamping the request keeps the executive from re-running.
    mesh->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), meshInfo->Get(timeKey));
  }

  // Port 1: the skeleton posed at its requested time.
  armature::Skeleton pose = doc->Rest;
  skeleton->ShallowCopy(doc->Skeleton);
  skeleton->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  const int clip = this->Internals->PlayingClip;
  if (clip >= 0 && clip < static_cast<int>(doc->Clips.size()))
  {
    const armature::AnimationClip& c = doc->Clips[static_cast<std::size_t>(clip)];
    double range[2];
    c.TimeRange(range);
    // One execution fills both ports, asked for by one of them: its time poses the skeleton.
    // The other port's request may be left over from an earlier update (a skeleton posed at it
    // and stamped with the asked port's time would be stale, and the executive would not run
    // again for the same time).
    const bool fromMesh = request->Has(vtkExecutive::FROM_OUTPUT_PORT()) &&
      request->Get(vtkExecutive::FROM_OUTPUT_PORT()) == 0;
    vtkInformation* first = fromMesh ? meshInfo : skeletonInfo;
    vtkInformation* second = fromMesh ? skeletonInfo : meshInfo;
    const double time = first->Has(timeKey) ? first->Get(timeKey)
      : second->Has(timeKey)                ? second->Get(timeKey)
                                            : range[0];
    std::string error = armature::vtk::PoseFromClip(c, time, pose);
    // The morph weights at this time, in a field data of the output's own (the document's
    // is shared).
    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(skeleton->GetFieldData());
    if (error.empty())
    {
      error = armature::vtk::WriteMorphWeights(&c, time, fd);
    }
    if (!error.empty())
    {
      vtkErrorMacro("'" << this->FileName << "': " << error);
      return 0;
    }
    skeleton->SetFieldData(fd);
    skeleton->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  }
  armature::vtk::WriteSkeleton(pose, skeleton);
  // Which joints a skin uses (the others are nodes kept for their transforms, "Z_UP",
  // "Armature"): the skeleton saved as .vtp still tells vtkSkeletonGlyphFilter what to hide.
  vtkNew<vtkUnsignedCharArray> inSkin;
  inSkin->SetName("JointInSkin");
  inSkin->SetNumberOfTuples(skeleton->GetNumberOfPoints());
  inSkin->FillValue(0);
  for (const auto& skin : doc->Skins)
  {
    for (const int j : skin.Joints)
    {
      if (j >= 0 && j < skeleton->GetNumberOfPoints())
      {
        inSkin->SetValue(j, 1);
      }
    }
  }
  skeleton->GetPointData()->AddArray(inSkin);
  return 1;
}

int vtkGLTFCharacterReader::GetNumberOfClips() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Clips.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetClipName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Clips.size())
    ? doc->Clips[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

int vtkGLTFCharacterReader::FindClip(const char* name) const
{
  const Document* doc = this->Internals->Doc.get();
  for (int c = 0; doc && name && c < static_cast<int>(doc->Clips.size()); ++c)
  {
    if (doc->Clips[static_cast<std::size_t>(c)].Name == name)
    {
      return c;
    }
  }
  return -1;
}

void vtkGLTFCharacterReader::GetClipTimeRange(int index, double range[2]) const
{
  range[0] = range[1] = 0.0;
  const Document* doc = this->Internals->Doc.get();
  if (doc && index >= 0 && index < static_cast<int>(doc->Clips.size()))
  {
    doc->Clips[static_cast<std::size_t>(index)].TimeRange(range);
  }
}

int vtkGLTFCharacterReader::GetClipNumberOfChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Clips.size())
    ? static_cast<int>(doc->Clips[static_cast<std::size_t>(index)].Channels.size())
    : 0;
}

int vtkGLTFCharacterReader::GetClipNumberOfMorphWeightChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->ClipInfos.size())
    ? doc->ClipInfos[static_cast<std::size_t>(index)].MorphChannels
    : 0;
}

int vtkGLTFCharacterReader::GetClipAnimationIndex(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->ClipInfos.size())
    ? doc->ClipInfos[static_cast<std::size_t>(index)].Animation
    : -1;
}

int vtkGLTFCharacterReader::GetNumberOfAnimations() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Animations.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetAnimationName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Animations.size())
    ? doc->Animations[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

int vtkGLTFCharacterReader::GetAnimationNumberOfMorphWeightChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Animations.size())
    ? doc->Animations[static_cast<std::size_t>(index)].MorphChannels
    : 0;
}

int vtkGLTFCharacterReader::GetNumberOfSkins() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Skins.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetSkinName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Skins.size())
    ? doc->Skins[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

void vtkGLTFCharacterReader::GetSkinJoints(int index, vtkIdList* joints) const
{
  if (!joints)
  {
    return;
  }
  joints->Reset();
  const Document* doc = this->Internals->Doc.get();
  if (doc && index >= 0 && index < static_cast<int>(doc->Skins.size()))
  {
    for (const int j : doc->Skins[static_cast<std::size_t>(index)].Joints)
    {
      joints->InsertNextId(j);
    }
  }
}

int vtkGLTFCharacterReader::GetNumberOfPrimitives() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Primitives.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetPrimitiveName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

vtkIdType vtkGLTFCharacterReader::GetPrimitiveNumberOfPoints(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Points
    : 0;
}

int vtkGLTFCharacterReader::GetPrimitiveNumberOfInfluenceSets(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Sets
    : 0;
}

int vtkGLTFCharacterReader::GetPrimitiveNumberOfMorphTargets(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].MorphTargets
    : 0;
}

namespace
{
/// A field of primitive `index`, or `fallback` out of range or before a read.
template <class T>
T PrimitiveField(const Document* doc,
  int index,
  T armature::gltf::PrimitiveInfo::*field,
  T fallback)
{
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].*field
    : fallback;
}
} // namespace

const char* vtkGLTFCharacterReader::GetPrimitiveMorphTargetName(int index, int target) const
{
  const Document* doc = this->Internals->Doc.get();
  const int mesh = PrimitiveField(doc, index, &armature::gltf::PrimitiveInfo::Mesh, -1);
  const int targets = this->GetPrimitiveNumberOfMorphTargets(index);
  if (mesh < 0 || static_cast<std::size_t>(mesh) >= doc->MeshTargetNames.size() || target < 0 ||
    target >= targets)
  {
    return "";
  }
  // The names count only when there is one per target (as for MorphTargetNames).
  const std::vector<std::string>& names = doc->MeshTargetNames[static_cast<std::size_t>(mesh)];
  return names.size() == static_cast<std::size_t>(targets)
    ? names[static_cast<std::size_t>(target)].c_str()
    : "";
}

int vtkGLTFCharacterReader::GetPrimitiveNode(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Node, -1);
}

int vtkGLTFCharacterReader::GetPrimitiveMesh(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Mesh, -1);
}

int vtkGLTFCharacterReader::GetPrimitiveIndexInMesh(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Primitive, -1);
}

int vtkGLTFCharacterReader::GetPrimitiveSkin(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Skin, -1);
}

bool vtkGLTFCharacterReader::GetPrimitiveIsRigid(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size()) &&
    doc->Primitives[static_cast<std::size_t>(index)].Skin < 0;
}

int vtkGLTFCharacterReader::GetPrimitiveJoint(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Joint, -1);
}

int vtkGLTFCharacterReader::GetPrimitiveMaterial(int index) const
{
  return PrimitiveField(
    this->Internals->Doc.get(), index, &armature::gltf::PrimitiveInfo::Material, -1);
}

int vtkGLTFCharacterReader::GetNumberOfMaterials() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->MaterialNames.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetMaterialName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->MaterialNames.size())
    ? doc->MaterialNames[static_cast<std::size_t>(index)].c_str()
    : nullptr;
}

int vtkGLTFCharacterReader::GetNumberOfImages() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Images.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetImageName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->ImageNames.size())
    ? doc->ImageNames[static_cast<std::size_t>(index)].c_str()
    : nullptr;
}

vtkImageData* vtkGLTFCharacterReader::GetImage(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Images.size())
    ? doc->Images[static_cast<std::size_t>(index)].Get()
    : nullptr;
}

void vtkGLTFCharacterReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "ActiveClipName: " << (this->ActiveClipName ? this->ActiveClipName : "(none)")
     << "\n";
  os << indent << "NormalizeWeights: " << (this->NormalizeWeights ? "On" : "Off") << "\n";
  os << indent << "NumberOfClips: " << this->GetNumberOfClips() << "\n";
  os << indent << "NumberOfAnimations: " << this->GetNumberOfAnimations() << "\n";
  os << indent << "NumberOfSkins: " << this->GetNumberOfSkins() << "\n";
  os << indent << "NumberOfPrimitives: " << this->GetNumberOfPrimitives() << "\n";
  os << indent
     << "NumberOfJoints: " << (this->Internals->Doc ? this->Internals->Doc->Rest.size() : 0)
     << "\n";
}
