// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <cmath>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

void AddDoubles(vtkFieldData* fd, const char* name, std::initializer_list<double> values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int c = 0;
  for (const double v : values)
  {
    a->SetComponent(0, c++, v);
  }
  fd->AddArray(a);
}

void AddInts(vtkFieldData* fd, const char* name, std::initializer_list<int> values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int c = 0;
  for (const int v : values)
  {
    a->SetComponent(0, c++, v);
  }
  fd->AddArray(a);
}

/// A factor in [lo, hi] (finite), else `fallback` with a warning.
double Factor(double v,
  double lo,
  double hi,
  double fallback,
  const std::string& what,
  std::vector<std::string>& warnings)
{
  if (std::isfinite(v) && v >= lo && v <= hi)
  {
    return v;
  }
  warnings.push_back(what + " is " + std::to_string(v) + ", outside [" + std::to_string(lo) + ", " +
    std::to_string(hi) + "]: " + std::to_string(fallback) + " is used");
  return fallback;
}

} // namespace

void BuildMaterial(const vtkGLTFDocumentLoader::Model& model,
  Document& doc,
  int materialIndex,
  const std::string& label,
  vtkPolyData* block)
{
  std::vector<std::string>& warnings = doc.Warnings;
  vtkFieldData* fd = block->GetFieldData();
  const bool has = materialIndex >= 0 && materialIndex < static_cast<int>(model.Materials.size());
  if (materialIndex >= 0 && !has)
  {
    warnings.push_back(label + " uses material " + std::to_string(materialIndex) +
      ", which does not exist (the file has " + std::to_string(model.Materials.size()) +
      " materials): the default material is used");
  }
  AddInts(fd, "MaterialIndex", { has ? materialIndex : -1 });
  if (!has)
  {
    // glTF's default material: white, fully metallic and rough, opaque, single-sided.
    AddDoubles(fd, "BaseColorFactor", { 1, 1, 1, 1 });
    AddDoubles(fd, "MetallicRoughnessFactor", { 1, 1 });
    AddDoubles(fd, "EmissiveFactor", { 0, 0, 0 });
    AddInts(fd, "AlphaMode", { 0 });
    AddDoubles(fd, "AlphaCutoff", { 0.5 });
    AddInts(fd, "DoubleSided", { 0 });
    return;
  }
  const Loader::Material& m = model.Materials[static_cast<std::size_t>(materialIndex)];
  const std::string what = label + " material " + std::to_string(materialIndex) + Quoted(m.Name);
  {
    vtkNew<vtkStringArray> name;
    name->SetName("MaterialName");
    name->InsertNextValue(m.Name);
    fd->AddArray(name);
  }
  const std::vector<double>& bc = m.PbrMetallicRoughness.BaseColorFactor;
  double base[4] = { 1, 1, 1, 1 };
  if (bc.size() == 4 || bc.size() == 3)
  {
    for (std::size_t c = 0; c < bc.size(); ++c)
    {
      base[c] =
        Factor(bc[c], 0, 1, 1, what + " baseColorFactor[" + std::to_string(c) + "]", warnings);
    }
  }
  AddDoubles(fd, "BaseColorFactor", { base[0], base[1], base[2], base[3] });
  AddDoubles(fd,
    "MetallicRoughnessFactor",
    { Factor(m.PbrMetallicRoughness.MetallicFactor, 0, 1, 1, what + " metallicFactor", warnings),
      Factor(
        m.PbrMetallicRoughness.RoughnessFactor, 0, 1, 1, what + " roughnessFactor", warnings) });
  double emissive[3] = { 0, 0, 0 };
  if (m.EmissiveFactor.size() == 3)
  {
    for (std::size_t c = 0; c < 3; ++c)
    {
      emissive[c] = Factor(m.EmissiveFactor[c],
        0,
        1,
        0,
        what + " emissiveFactor[" + std::to_string(c) + "]",
        warnings);
    }
  }
  AddDoubles(fd, "EmissiveFactor", { emissive[0], emissive[1], emissive[2] });
  AddInts(fd,
    "AlphaMode",
    { m.AlphaMode == Loader::Material::AlphaModeType::MASK      ? 1
        : m.AlphaMode == Loader::Material::AlphaModeType::BLEND ? 2
                                                                : 0 });
  AddDoubles(
    fd, "AlphaCutoff", { Factor(m.AlphaCutoff, 0, 1e30, 0.5, what + " alphaCutoff", warnings) });
  AddInts(fd, "DoubleSided", { m.DoubleSided ? 1 : 0 });
  // VTK 9.1's loader sets the scale and strength only for a material with that texture (they
  // are uninitialised otherwise): glTF's default 1 without one.
  AddDoubles(fd,
    "NormalScale",
    { m.NormalTexture.Index >= 0 && std::isfinite(m.NormalTextureScale) ? m.NormalTextureScale
                                                                        : 1.0 });
  AddDoubles(fd,
    "OcclusionStrength",
    { m.OcclusionTexture.Index >= 0
        ? Factor(m.OcclusionTextureStrength, 0, 1, 1, what + " occlusion strength", warnings)
        : 1.0 });

  // Texture slots: only those whose texture, image and texcoord set are all usable.
  const struct
  {
    const char* Name;
    const char* Json;
    const Loader::TextureInfo& Info;
  } slots[] = { { "BaseColorTexture", "baseColorTexture", m.PbrMetallicRoughness.BaseColorTexture },
    { "MetallicRoughnessTexture",
      "metallicRoughnessTexture",
      m.PbrMetallicRoughness.MetallicRoughnessTexture },
    { "NormalTexture", "normalTexture", m.NormalTexture },
    { "OcclusionTexture", "occlusionTexture", m.OcclusionTexture },
    { "EmissiveTexture", "emissiveTexture", m.EmissiveTexture } };
  for (const auto& slot : slots)
  {
    const int t = slot.Info.Index;
    if (t < 0)
    {
      continue;
    }
    const std::string where = what + " " + slot.Json;
    if (t >= static_cast<int>(model.Textures.size()))
    {
      warnings.push_back(
        where + " uses texture " + std::to_string(t) + ", which does not exist: drawn without it");
      continue;
    }
    const Loader::Texture& texture = model.Textures[static_cast<std::size_t>(t)];
    const int image = texture.Source;
    if (image < 0 || image >= static_cast<int>(doc.Images.size()))
    {
      warnings.push_back(where + " uses image " + std::to_string(image) +
        ", which does not exist: drawn without it");
      continue;
    }
    if (!doc.Images[static_cast<std::size_t>(image)])
    {
      continue; // the images stage warned, naming the image
    }
    const std::string set = "TEXCOORD_" + std::to_string(slot.Info.TexCoord);
    if (slot.Info.TexCoord < 0 || !block->GetPointData()->GetArray(set.c_str()))
    {
      warnings.push_back(
        where + " uses " + set + ", which the primitive does not have: drawn without it");
      continue;
    }
    // Sampler: glTF's defaults (REPEAT, filters left to the renderer: 0) without one.
    int wrapS = 10497, wrapT = 10497, minFilter = 0, magFilter = 0;
    if (texture.Sampler >= 0 && texture.Sampler < static_cast<int>(model.Samplers.size()))
    {
      const Loader::Sampler& s = model.Samplers[static_cast<std::size_t>(texture.Sampler)];
      wrapS = s.WrapS;
      wrapT = s.WrapT;
      minFilter = s.MinFilter;
      magFilter = s.MagFilter;
    }
    AddInts(fd, slot.Name, { image, slot.Info.TexCoord, wrapS, wrapT, minFilter, magFilter });
  }
}

} // namespace gltf
} // namespace armature
