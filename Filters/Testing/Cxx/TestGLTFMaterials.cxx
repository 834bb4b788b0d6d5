// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// glTF materials and images through vtkGLTFCharacterReader:
// - a file written here with PNG images embedded (data URI), in a buffer view and in a file
//   next to it, made from pixels the test chose (vtkPNGWriter to memory), so the decoded
//   images are checked pixel for pixel; a material with every factor and texture slot, a
//   sampler's wrap and filters, glTF's defaults for a material without values and for a
//   primitive without one; and what must give a warning naming the problem, the block drawn
//   without that texture: a missing image file, bytes that are no image, a truncated PNG, a
//   texcoord set the primitive lacks, a texture that does not exist;
// - TEXCOORD_n, COLOR_0 and TANGENT passing to the skinned output as point arrays, and the
//   material field data passing through vtkSkinningFilter;
// - Fox.glb against VTK 9.1's vtkGLTFReader: the same decoded texture, the same factors.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestImages.h"
#include "GLTFTestWriter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGLTFReader.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace armature_test;

using namespace gltf_test;

namespace
{

/// The values of field array `name` of `block` ({} when absent).
std::vector<double> Field(vtkPolyData* block, const char* name)
{
  std::vector<double> v;
  vtkDataArray* a = block->GetFieldData()->GetArray(name);
  for (int c = 0; a && c < a->GetNumberOfComponents(); ++c)
  {
    v.push_back(a->GetComponent(0, c));
  }
  return v;
}

bool Near(const std::vector<double>& got, const std::vector<double>& expected)
{
  bool ok = got.size() == expected.size();
  for (std::size_t i = 0; ok && i < got.size(); ++i)
  {
    ok = std::abs(got[i] - expected[i]) <= 1e-6;
  }
  if (!ok)
  {
    std::cerr << "got (";
    for (double x : got)
    {
      std::cerr << x << " ";
    }
    std::cerr << "), expected (";
    for (double x : expected)
    {
      std::cerr << x << " ";
    }
    std::cerr << ")\n";
  }
  return ok;
}

bool Has(const std::string& text, const std::string& what)
{
  if (text.find(what) == std::string::npos)
  {
    std::cerr << "expected '" << what << "' in:\n" << text << "\n";
    return false;
  }
  return true;
}

} // namespace

int TestGLTFMaterials(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = temp;

  // --- images: embedded, in a buffer view, external; then three that cannot be used.
  vtkSmartPointer<vtkImageData> rgb = Pattern(4, 2, 3, 1);
  vtkSmartPointer<vtkImageData> rgba = Pattern(2, 3, 4, 2);
  vtkSmartPointer<vtkImageData> gray = Pattern(5, 5, 1, 3);
  const std::string truncated = PNGBytes(gray).substr(0, 40);
  ARMATURE_CHECK(GLTFTestWriter::WriteFile(dir + "/material_gray.png", PNGBytes(gray)));
  GLTFTestWriter w;
  auto view = [&w](const std::string& bytes)
  {
    w.Add(std::vector<char>(bytes.begin(), bytes.end()), GLTF_UNSIGNED_BYTE, "SCALAR");
    return std::to_string(w.Views.size() - 1);
  };
  const std::string rgbaView = view(PNGBytes(rgba));
  const std::string garbageView = view("this is not an image at all");
  const std::string truncatedView = view(truncated);
  std::vector<unsigned char> png;
  {
    const std::string bytes = PNGBytes(rgb);
    const std::string uri = GLTFTestWriter::DataUri(bytes);
    w.Images = "{\"name\": \"embedded\", \"uri\": \"data:image/png;base64," +
      uri.substr(uri.find(',') + 1) + "\"},";
  }
  w.Images += "{\"name\": \"packed\", \"mimeType\": \"image/png\", \"bufferView\": " + rgbaView +
    "}, {\"name\": \"external\", \"uri\": \"material_gray.png\"},"
    "{\"name\": \"missing\", \"uri\": \"no_such_image.png\"},"
    "{\"name\": \"garbage\", \"mimeType\": \"image/png\", \"bufferView\": " +
    garbageView +
    "},"
    "{\"name\": \"truncated\", \"mimeType\": \"image/png\", \"bufferView\": " +
    truncatedView + "}";
  w.Samplers = "{\"wrapS\": 33071, \"wrapT\": 33648, \"minFilter\": 9728, \"magFilter\": 9729}";
  w.Textures = "{\"source\": 0, \"sampler\": 0}, {\"source\": 1}, {\"source\": 2},"
               "{\"source\": 3}, {\"source\": 4}, {\"source\": 5}";
  w.Materials =
    "{\"name\": \"full\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.5, 0.25, 1, 0.75],"
    " \"baseColorTexture\": {\"index\": 0}, \"metallicRoughnessTexture\": {\"index\": 1,"
    " \"texCoord\": 1}, \"metallicFactor\": 0.2, \"roughnessFactor\": 0.9},"
    " \"normalTexture\": {\"index\": 2, \"scale\": 0.5}, \"occlusionTexture\": {\"index\": 1,"
    " \"strength\": 0.3}, \"emissiveTexture\": {\"index\": 2}, \"emissiveFactor\": [1, 0.5, 0],"
    " \"alphaMode\": \"MASK\", \"alphaCutoff\": 0.3, \"doubleSided\": true},"
    "{\"name\": \"broken\", \"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 3},"
    " \"metallicRoughnessTexture\": {\"index\": 9}}, \"normalTexture\": {\"index\": 4},"
    " \"emissiveTexture\": {\"index\": 5}, \"occlusionTexture\": {\"index\": 0, \"texCoord\": 2},"
    " \"alphaMode\": \"BLEND\"},"
    "{\"name\": \"plain\"}";
  // One mesh, four primitives on a node without a skin: materials 0, 1, 2 and none.
  const int pos =
    w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3", false, true);
  const int uv0 = w.Add(std::vector<float>{ 0, 0, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC2");
  const int uv1 = w.Add(std::vector<float>{ 0.5f, 0.5f, 1, 0.5f, 0.5f, 1 }, GLTF_FLOAT, "VEC2");
  const int color =
    w.Add(std::vector<float>{ 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1 }, GLTF_FLOAT, "VEC4");
  const int normal = w.Add(std::vector<float>{ 0, 0, 1, 0, 0, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC3");
  const int tangent =
    w.Add(std::vector<float>{ 1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC4");
  auto s = [](int i) { return std::to_string(i); };
  const std::string all = "{\"POSITION\": " + s(pos) + ", \"NORMAL\": " + s(normal) +
    ", \"TANGENT\": " + s(tangent) + ", \"TEXCOORD_0\": " + s(uv0) + ", \"TEXCOORD_1\": " + s(uv1) +
    ", \"COLOR_0\": " + s(color) + "}";
  const std::string one = "{\"POSITION\": " + s(pos) + ", \"TEXCOORD_0\": " + s(uv0) + "}";
  w.Meshes = "{\"name\": \"thing\", \"primitives\": [{\"attributes\": " + all +
    ", \"material\": 0}, {\"attributes\": " + one + ", \"material\": 1}, {\"attributes\": " + one +
    ", \"material\": 2}, {\"attributes\": " + one + "}]}";
  w.Nodes = "{\"name\": \"Thing\", \"mesh\": 0}";
  const std::string file = dir + "/materials.gltf";
  ARMATURE_CHECK(w.Write(file));

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  errors->Observe(skinning);
  skinning->Update();
  ARMATURE_CHECK(errors->Errors.empty());

  ARMATURE_CHECK(reader->GetNumberOfImages() == 6);
  ARMATURE_CHECK(reader->GetImageName(2) == std::string("external"));
  ARMATURE_CHECK(SameImage(reader->GetImage(0), rgb));
  ARMATURE_CHECK(SameImage(reader->GetImage(1), rgba));
  ARMATURE_CHECK(SameImage(reader->GetImage(2), gray));
  ARMATURE_CHECK(!reader->GetImage(3) && !reader->GetImage(4) && !reader->GetImage(5));
  ARMATURE_CHECK(!reader->GetImage(6) && !reader->GetImage(-1) && !reader->GetImageName(6));
  // One warning per image that cannot be used, naming it; one per unusable texture slot.
  const std::string& warn = errors->Warnings;
  ARMATURE_CHECK(Has(warn, "image 3 ('missing') cannot be used (cannot open '"));
  ARMATURE_CHECK(Has(warn, "image 4 ('garbage') cannot be used (it is not a PNG or JPEG image)"));
  ARMATURE_CHECK(Has(warn, "image 5 ('truncated') cannot be used (it is a truncated PNG)"));
  ARMATURE_CHECK(Has(warn,
    "block 'Thing/thing/1' material 1 ('broken') occlusionTexture uses TEXCOORD_2, which the "
    "primitive does not have: drawn without it"));
  ARMATURE_CHECK(Has(warn,
    "block 'Thing/thing/1' material 1 ('broken') metallicRoughnessTexture uses texture 9, which "
    "does not exist: drawn without it"));

  vtkMultiBlockDataSet* mesh = reader->GetMeshOutput();
  ARMATURE_CHECK(mesh->GetNumberOfBlocks() == 4);
  auto block = [&](unsigned int b) { return vtkPolyData::SafeDownCast(mesh->GetBlock(b)); };
  vtkPolyData* full = block(0);
  ARMATURE_CHECK(Near(Field(full, "MaterialIndex"), { 0 }));
  auto* name = vtkStringArray::SafeDownCast(full->GetFieldData()->GetAbstractArray("MaterialName"));
  ARMATURE_CHECK(name && name->GetValue(0) == "full");
  ARMATURE_CHECK(Near(Field(full, "BaseColorFactor"), { 0.5, 0.25, 1, 0.75 }));
  ARMATURE_CHECK(Near(Field(full, "MetallicRoughnessFactor"), { 0.2, 0.9 }));
  ARMATURE_CHECK(Near(Field(full, "EmissiveFactor"), { 1, 0.5, 0 }));
  ARMATURE_CHECK(Near(Field(full, "AlphaMode"), { 1 }));
  ARMATURE_CHECK(Near(Field(full, "AlphaCutoff"), { 0.3 }));
  ARMATURE_CHECK(Near(Field(full, "DoubleSided"), { 1 }));
  ARMATURE_CHECK(Near(Field(full, "NormalScale"), { 0.5 }));
  ARMATURE_CHECK(Near(Field(full, "OcclusionStrength"), { 0.3 }));
  // (image, texcoord set, wrapS, wrapT, minFilter, magFilter); no sampler: REPEAT, 0, 0.
  ARMATURE_CHECK(Near(Field(full, "BaseColorTexture"), { 0, 0, 33071, 33648, 9728, 9729 }));
  ARMATURE_CHECK(Near(Field(full, "MetallicRoughnessTexture"), { 1, 1, 10497, 10497, 0, 0 }));
  ARMATURE_CHECK(Near(Field(full, "NormalTexture"), { 2, 0, 10497, 10497, 0, 0 }));
  ARMATURE_CHECK(Near(Field(full, "OcclusionTexture"), { 1, 0, 10497, 10497, 0, 0 }));
  ARMATURE_CHECK(Near(Field(full, "EmissiveTexture"), { 2, 0, 10497, 10497, 0, 0 }));
  // The broken material keeps its factors, without any of its textures.
  vtkPolyData* broken = block(1);
  ARMATURE_CHECK(Near(Field(broken, "AlphaMode"), { 2 }));
  for (const char* slot : { "BaseColorTexture",
         "MetallicRoughnessTexture",
         "NormalTexture",
         "OcclusionTexture",
         "EmissiveTexture" })
  {
    ARMATURE_CHECK(Field(broken, slot).empty());
  }
  // glTF's defaults: a material without values, and a primitive without a material.
  for (unsigned int b : { 2u, 3u })
  {
    vtkPolyData* plain = block(b);
    ARMATURE_CHECK(Near(Field(plain, "MaterialIndex"), { b == 2 ? 2.0 : -1.0 }));
    ARMATURE_CHECK(Near(Field(plain, "BaseColorFactor"), { 1, 1, 1, 1 }));
    ARMATURE_CHECK(Near(Field(plain, "MetallicRoughnessFactor"), { 1, 1 }));
    ARMATURE_CHECK(Near(Field(plain, "EmissiveFactor"), { 0, 0, 0 }));
    ARMATURE_CHECK(Near(Field(plain, "AlphaMode"), { 0 }));
    ARMATURE_CHECK(Near(Field(plain, "AlphaCutoff"), { 0.5 }));
    ARMATURE_CHECK(Near(Field(plain, "DoubleSided"), { 0 }));
    ARMATURE_CHECK(Field(plain, "BaseColorTexture").empty());
  }
  ARMATURE_CHECK(Near(Field(block(2), "OcclusionStrength"), { 1 }));
  ARMATURE_CHECK(Near(Field(block(2), "NormalScale"), { 1 }));

  // Point arrays and the material through the skinning filter.
  auto* skinned = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
  ARMATURE_CHECK(skinned && skinned->GetNumberOfBlocks() == 4);
  auto* out = vtkPolyData::SafeDownCast(skinned->GetBlock(0));
  vtkPointData* pd = out->GetPointData();
  ARMATURE_CHECK(pd->GetTCoords() && std::string(pd->GetTCoords()->GetName()) == "TEXCOORD_0");
  // (u, 1 - v): VTK's texture origin is the image's bottom-left, glTF's its top-left.
  ARMATURE_CHECK(
    pd->GetTCoords()->GetComponent(2, 1) == 0 && pd->GetTCoords()->GetComponent(1, 0) == 1);
  ARMATURE_CHECK(pd->GetArray("TEXCOORD_1") &&
    pd->GetArray("TEXCOORD_1")->GetComponent(2, 1) == 0 &&
    pd->GetArray("TEXCOORD_1")->GetComponent(0, 1) == 0.5);
  ARMATURE_CHECK(pd->GetScalars() && pd->GetScalars()->GetNumberOfComponents() == 4 &&
    pd->GetScalars()->GetComponent(1, 1) == 1);
  // TANGENT as "Tangents", a named array (VTK 9.1's active tangents take 3 components only),
  // its w (the bitangent sign) kept.
  vtkDataArray* tangents = pd->GetArray("Tangents");
  ARMATURE_CHECK(tangents && tangents->GetNumberOfComponents() == 4 &&
    tangents->GetComponent(1, 3) == -1 && tangents->GetComponent(1, 0) == 1);
  ARMATURE_CHECK(Near(Field(out, "BaseColorFactor"), { 0.5, 0.25, 1, 0.75 }));
  ARMATURE_CHECK(Near(Field(out, "BaseColorTexture"), { 0, 0, 33071, 33648, 9728, 9729 }));

  // --- Fox.glb: the texture and the factors as VTK 9.1's own reader decodes them.
  const std::string fox = std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb";
  errors->Clear();
  reader->SetFileName(fox.c_str());
  reader->Update(0);
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  vtkNew<vtkGLTFReader> vtkReader;
  vtkReader->SetFileName(fox.c_str());
  vtkReader->Update();
  ARMATURE_CHECK(vtkReader->GetNumberOfTextures() == 1 && reader->GetNumberOfImages() == 1);
  ARMATURE_CHECK(SameImage(reader->GetImage(0), vtkReader->GetGLTFTexture(0).Image));
  vtkPolyData* foxBlock = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(0));
  vtkPolyData* theirs = nullptr;
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(vtkReader->GetOutput()->NewIterator());
    it->InitTraversal();
    theirs = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
  }
  ARMATURE_CHECK(foxBlock && theirs);
  // VTK's reader's texture coordinates with v flipped: vtkGLTFReader passes glTF's v as it is
  // (its importer flips the texture image instead).
  vtkDataArray* ourUV = foxBlock->GetPointData()->GetTCoords();
  vtkDataArray* theirUV = theirs->GetPointData()->GetTCoords();
  ARMATURE_CHECK(ourUV && theirUV && ourUV->GetNumberOfTuples() == theirUV->GetNumberOfTuples());
  for (vtkIdType v = 0; v < ourUV->GetNumberOfTuples(); ++v)
  {
    ARMATURE_CHECK_NEAR(ourUV->GetComponent(v, 0), theirUV->GetComponent(v, 0), 1e-6);
    ARMATURE_CHECK_NEAR(ourUV->GetComponent(v, 1), 1 - theirUV->GetComponent(v, 1), 1e-6);
  }
  const std::vector<double> mr = Field(theirs, "MetallicRoughness"); // (0, metallic, roughness)
  ARMATURE_CHECK(
    mr.size() == 3 && Near(Field(foxBlock, "MetallicRoughnessFactor"), { mr[1], mr[2] }));
  ARMATURE_CHECK(Near(Field(foxBlock, "BaseColorFactor"), Field(theirs, "BaseColorMultiplier")));
  const std::vector<double> slot = Field(foxBlock, "BaseColorTexture");
  ARMATURE_CHECK(slot.size() == 6 && slot[0] == 0 && slot[1] == 0);
  ARMATURE_CHECK(Near(Field(theirs, "BaseColorTextureIndex"), { 0 }));
  ARMATURE_CHECK(slot[4] == vtkReader->GetGLTFTexture(0).MinFilterValue &&
    slot[5] == vtkReader->GetGLTFTexture(0).MaxFilterValue);
  return EXIT_SUCCESS;
}
