// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGLTFCharacterWriter's materials and images, each file written as .glb, .gltf + .bin and
// embedded .gltf and read back by vtkGLTFCharacterReader:
// - Fox.glb (its reader's images added to the writer): every block's material field data the
//   same, the image the same pixel for pixel and the same encoded bytes (the PNG is kept, not
//   encoded again), the same TEXCOORD_0; VTK 9.1's own glTF loader (vtkGLTFDocumentLoader)
//   finds the material's base colour texture and decodes the same pixels, and vtkGLTFReader
//   reads the same number of points and that texture;
// - a file written here with GLTFTestWriter: four materials (every factor and texture slot, a
//   normal scale, an occlusion strength, an emissive texture, alpha MASK and BLEND, double
//   sided, a sampler with wrap modes and filters, a texCoord set 1), a primitive without one,
//   and images embedded and in a buffer view: the same field data and pixels back, and the
//   samplers, textures and materials written once each however many blocks use them; an
//   image given without encoded bytes is encoded as PNG (pixels back exactly);
// - bad input: a slot whose image the writer was not given (by AddImage or the mesh's field
//   data), and one whose texcoord set the
//   block lacks, are left out with a warning naming them (the file still valid); an image that
//   cannot be encoded (float pixels) is an error and nothing is written.
// Every file lands in <temp>/gltf-writer-materials, which the ctest
// Armature::Validator-GLTFWriterMaterials runs the Khronos glTF-Validator on (0 errors).
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestCompare.h"
#include "GLTFTestImages.h"
#include "GLTFTestWriter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkGLTFReader.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

using namespace gltf_test;

namespace
{

using gltf_test::Leaves;

const char* const MaterialArrays[] = { "MaterialIndex",
  "BaseColorFactor",
  "MetallicRoughnessFactor",
  "EmissiveFactor",
  "AlphaMode",
  "AlphaCutoff",
  "DoubleSided",
  "NormalScale",
  "OcclusionStrength",
  "BaseColorTexture",
  "MetallicRoughnessTexture",
  "NormalTexture",
  "OcclusionTexture",
  "EmissiveTexture" };

const char* const Suffixes[3] = { ".glb", "-bin.gltf", ".gltf" };

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string Encoded(vtkImageData* image)
{
  auto* a = image
    ? vtkUnsignedCharArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("EncodedImage"))
    : nullptr;
  return a ? std::string(reinterpret_cast<const char*>(a->GetPointer(0)),
               static_cast<std::size_t>(a->GetNumberOfValues()))
           : std::string();
}

/// Every material array of every block the same (exactly: the factors are written with 17
/// digits), and the texture coordinates the same to float rounding.
bool SameMaterials(vtkDataObject* a, vtkDataObject* b)
{
  const std::vector<vtkPolyData*> la = Leaves(a), lb = Leaves(b);
  if (la.size() != lb.size() || la.empty())
  {
    std::cerr << la.size() << " blocks and " << lb.size() << "\n";
    return false;
  }
  for (std::size_t k = 0; k < la.size(); ++k)
  {
    vtkFieldData* fa = la[k]->GetFieldData();
    vtkFieldData* fb = lb[k]->GetFieldData();
    for (const char* name : MaterialArrays)
    {
      vtkDataArray* x = fa->GetArray(name);
      vtkDataArray* y = fb->GetArray(name);
      if (!x != !y || (x && x->GetNumberOfComponents() != y->GetNumberOfComponents()))
      {
        std::cerr << "block " << k << " " << name << ": " << (x ? "present" : "absent") << " vs "
                  << (y ? "present" : "absent") << "\n";
        return false;
      }
      for (int c = 0; x && c < x->GetNumberOfComponents(); ++c)
      {
        if (x->GetComponent(0, c) != y->GetComponent(0, c))
        {
          std::cerr << "block " << k << " " << name << "[" << c << "]: " << x->GetComponent(0, c)
                    << " vs " << y->GetComponent(0, c) << "\n";
          return false;
        }
      }
    }
    auto* na = vtkStringArray::SafeDownCast(fa->GetAbstractArray("MaterialName"));
    auto* nb = vtkStringArray::SafeDownCast(fb->GetAbstractArray("MaterialName"));
    if (!na != !nb || (na && na->GetValue(0) != nb->GetValue(0)))
    {
      std::cerr << "block " << k << " MaterialName differs\n";
      return false;
    }
    for (int t = 0; t < 2; ++t)
    {
      const std::string set = "TEXCOORD_" + std::to_string(t);
      vtkDataArray* x = la[k]->GetPointData()->GetArray(set.c_str());
      vtkDataArray* y = lb[k]->GetPointData()->GetArray(set.c_str());
      if (!x != !y || (x && x->GetNumberOfValues() != y->GetNumberOfValues()))
      {
        std::cerr << "block " << k << " " << set << " differs in shape\n";
        return false;
      }
      for (vtkIdType i = 0; x && i < x->GetNumberOfValues(); ++i)
      {
        // (u, 1 - v) through float twice: within a float step of 1.
        if (!(std::abs(x->GetVariantValue(i).ToDouble() - y->GetVariantValue(i).ToDouble()) <=
              1.2e-7))
        {
          std::cerr << "block " << k << " " << set << " value " << i << " differs\n";
          return false;
        }
      }
    }
  }
  return true;
}

/// Writes `reader`'s character with its images to `path`; true when Write() succeeds.
bool WriteCharacter(vtkGLTFCharacterReader* reader,
  const std::string& path,
  bool images,
  ErrorObserver* errors)
{
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(0, reader->GetOutputPort(1));
  writer->SetMeshConnection(reader->GetOutputPort(0));
  writer->SetEmbedBuffers(path.find("-bin.gltf") == std::string::npos);
  if (images)
  {
    for (int i = 0; i < reader->GetNumberOfImages(); ++i)
    {
      writer->AddImage(reader->GetImage(i), reader->GetImageName(i));
    }
  }
  writer->SetFileName(path.c_str());
  return writer->Write() == 1;
}

int CheckFox(const std::string& dir)
{
  const std::string source = std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb";
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(source.c_str());
  reader->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(reader->GetNumberOfImages() == 1 && reader->GetImage(0));
  const std::string png = Encoded(reader->GetImage(0));
  ARMATURE_CHECK(png.size() > 8 && png.compare(1, 3, "PNG") == 0);
  for (const char* suffix : Suffixes)
  {
    const std::string out = dir + "/Fox" + suffix;
    ARMATURE_CHECK(WriteCharacter(reader, out, true, errors));
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
    vtkNew<vtkGLTFCharacterReader> back;
    errors->Observe(back);
    back->SetFileName(out.c_str());
    back->Update();
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
    ARMATURE_CHECK(SameMaterials(reader->GetMeshOutput(), back->GetMeshOutput()));
    ARMATURE_CHECK(back->GetNumberOfImages() == 1);
    ARMATURE_CHECK(SameImage(reader->GetImage(0), back->GetImage(0)));
    ARMATURE_CHECK(Encoded(back->GetImage(0)) == png); // kept, not encoded again
    ARMATURE_CHECK(std::string(back->GetImageName(0)) == reader->GetImageName(0));
    ARMATURE_CHECK(std::string(back->GetMaterialName(0)) == reader->GetMaterialName(0));

    // VTK's own loader: the material's base colour texture and the same pixels.
    vtkNew<vtkGLTFDocumentLoader> loader;
    ARMATURE_CHECK(loader->LoadModelMetaDataFromFile(out));
    std::vector<char> glb;
    if (std::string(suffix) == ".glb")
    {
      ARMATURE_CHECK(loader->LoadFileBuffer(out, glb));
    }
    ARMATURE_CHECK(loader->LoadModelData(glb));
    const auto model = loader->GetInternalModel();
    ARMATURE_CHECK(model->Materials.size() == 1 && model->Images.size() == 1);
    const int texture = model->Materials[0].PbrMetallicRoughness.BaseColorTexture.Index;
    ARMATURE_CHECK(texture == 0 && model->Textures[0].Source == 0);
    ARMATURE_CHECK(SameImage(model->Images[0].ImageData, reader->GetImage(0)));

    // And VTK's reader: the geometry of the original (as many points) and its one texture.
    vtkNew<vtkGLTFReader> vtkOriginal, vtkWritten;
    errors->Observe(vtkWritten);
    vtkOriginal->SetFileName(source.c_str());
    vtkWritten->SetFileName(out.c_str());
    vtkOriginal->Update();
    vtkWritten->Update();
    ARMATURE_CHECK(errors->Errors.empty());
    ARMATURE_CHECK(vtkWritten->GetOutput()->GetNumberOfPoints() ==
      vtkOriginal->GetOutput()->GetNumberOfPoints());
    ARMATURE_CHECK(vtkWritten->GetNumberOfTextures() == 1);
    ARMATURE_CHECK(SameImage(vtkWritten->GetGLTFTexture(0).Image, reader->GetImage(0)));
  }
  return EXIT_SUCCESS;
}

int CheckSeveralMaterials(const std::string& dir)
{
  vtkSmartPointer<vtkImageData> rgb = Pattern(4, 2, 3, 1);
  vtkSmartPointer<vtkImageData> rgba = Pattern(2, 3, 4, 2);
  GLTFTestWriter w;
  const std::string rgbaBytes = PNGBytes(rgba);
  w.Add(std::vector<char>(rgbaBytes.begin(), rgbaBytes.end()), GLTF_UNSIGNED_BYTE, "SCALAR");
  const std::string rgbaView = std::to_string(w.Views.size() - 1);
  {
    const std::string uri = GLTFTestWriter::DataUri(PNGBytes(rgb));
    w.Images = "{\"name\": \"embedded\", \"uri\": \"data:image/png;base64," +
      uri.substr(uri.find(',') + 1) + "\"},";
  }
  w.Images +=
    "{\"name\": \"packed\", \"mimeType\": \"image/png\", \"bufferView\": " + rgbaView + "}";
  w.Samplers = "{\"wrapS\": 33071, \"wrapT\": 33648, \"minFilter\": 9987, \"magFilter\": 9729}";
  w.Textures = "{\"source\": 0, \"sampler\": 0}, {\"source\": 1}, {\"source\": 0}";
  w.Materials =
    "{\"name\": \"full\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.5, 0.25, 1, 0.75],"
    " \"baseColorTexture\": {\"index\": 0}, \"metallicRoughnessTexture\": {\"index\": 1,"
    " \"texCoord\": 1}, \"metallicFactor\": 0.2, \"roughnessFactor\": 0.9},"
    " \"normalTexture\": {\"index\": 2, \"scale\": 0.5}, \"occlusionTexture\": {\"index\": 1,"
    " \"strength\": 0.3}, \"emissiveTexture\": {\"index\": 2}, \"emissiveFactor\": [1, 0.5, 0],"
    " \"alphaMode\": \"MASK\", \"alphaCutoff\": 0.3, \"doubleSided\": true},"
    "{\"name\": \"glass\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.1, 0.2, 0.3, 0.5],"
    " \"baseColorTexture\": {\"index\": 1}}, \"alphaMode\": \"BLEND\"},"
    "{\"name\": \"plain\"},"
    "{\"name\": \"masked\", \"alphaMode\": \"MASK\", \"pbrMetallicRoughness\": "
    "{\"baseColorTexture\": {\"index\": 0}}}";
  const int pos =
    w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3", false, true);
  const int uv0 = w.Add(std::vector<float>{ 0, 0, 1, 0.125f, 0.3f, 1 }, GLTF_FLOAT, "VEC2");
  const int uv1 = w.Add(std::vector<float>{ 0.5f, 0.5f, 1, 0.75f, 0.5f, 1 }, GLTF_FLOAT, "VEC2");
  const int normal = w.Add(std::vector<float>{ 0, 0, 1, 0, 0, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC3");
  const int tangent =
    w.Add(std::vector<float>{ 1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC4");
  auto s = [](int i) { return std::to_string(i); };
  const std::string all = "{\"POSITION\": " + s(pos) + ", \"NORMAL\": " + s(normal) +
    ", \"TANGENT\": " + s(tangent) + ", \"TEXCOORD_0\": " + s(uv0) + ", \"TEXCOORD_1\": " + s(uv1) +
    "}";
  const std::string one = "{\"POSITION\": " + s(pos) + ", \"TEXCOORD_0\": " + s(uv0) + "}";
  // Materials 0, 1, 2, none, 3, and 0 again (one material for both blocks).
  w.Meshes = "{\"name\": \"thing\", \"primitives\": [{\"attributes\": " + all +
    ", \"material\": 0}, {\"attributes\": " + one + ", \"material\": 1}, {\"attributes\": " + one +
    ", \"material\": 2}, {\"attributes\": " + one + "}, {\"attributes\": " + one +
    ", \"material\": 3}, {\"attributes\": " + all + ", \"material\": 0}]}";
  w.Nodes = "{\"name\": \"Thing\", \"mesh\": 0}";
  const std::string source = dir + "/materials-source.gltf";
  ARMATURE_CHECK(w.Write(source));

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(source.c_str());
  reader->Update();
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  ARMATURE_CHECK(Leaves(reader->GetMeshOutput()).size() == 6);
  for (const char* suffix : Suffixes)
  {
    const std::string out = dir + "/materials" + suffix;
    ARMATURE_CHECK(WriteCharacter(reader, out, true, errors));
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
    vtkNew<vtkGLTFCharacterReader> back;
    errors->Observe(back);
    back->SetFileName(out.c_str());
    back->Update();
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
    ARMATURE_CHECK(SameMaterials(reader->GetMeshOutput(), back->GetMeshOutput()));
    ARMATURE_CHECK(back->GetNumberOfImages() == 2 && back->GetNumberOfMaterials() == 4);
    ARMATURE_CHECK(SameImage(back->GetImage(0), rgb) && SameImage(back->GetImage(1), rgba));
    ARMATURE_CHECK(Encoded(back->GetImage(1)) == rgbaBytes);
  }
  // Written once each: 4 materials, 1 sampler (the other textures use the defaults), and the
  // textures (image 0 + sampler, image 1, image 0 without a sampler).
  std::string json = Slurp(dir + "/materials-bin.gltf");
  const auto count = [&json](const std::string& what)
  {
    std::size_t n = 0;
    for (std::size_t at = json.find(what); at != std::string::npos; at = json.find(what, at + 1))
    {
      ++n;
    }
    return n;
  };
  ARMATURE_CHECK(count("\"source\":") == 3);
  ARMATURE_CHECK(count("\"wrapS\":") == 1);
  ARMATURE_CHECK(count("\"alphaMode\":") == 3);
  ARMATURE_CHECK(count("\"mimeType\":\"image/png\"") == 2);

  // An image without encoded bytes (pixels given by the caller) is encoded as PNG.
  vtkSmartPointer<vtkImageData> plain = Pattern(3, 5, 2, 4);
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(0, reader->GetOutputPort(1));
  writer->SetMeshConnection(reader->GetOutputPort(0));
  writer->AddImage(plain, "gray-alpha");
  writer->AddImage(rgba);
  ARMATURE_CHECK(writer->GetNumberOfImages() == 2 && writer->GetImage(0) == plain);
  const std::string encoded = dir + "/materials-encoded.glb";
  writer->SetFileName(encoded.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  vtkNew<vtkGLTFCharacterReader> back;
  back->SetFileName(encoded.c_str());
  back->Update();
  ARMATURE_CHECK(back->GetNumberOfImages() == 2);
  ARMATURE_CHECK(std::string(back->GetImageName(0)) == "gray-alpha");
  ARMATURE_CHECK(SameImage(back->GetImage(0), plain));
  ARMATURE_CHECK(SameImage(back->GetImage(1), rgba));
  return EXIT_SUCCESS;
}

int CheckBadInput(const std::string& dir)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb").c_str());
  reader->Update();

  // The image was not given to the writer, and the mesh's field data lacks it: a warning, the
  // texture left out.
  const std::string noImage = dir + "/fox-no-image.glb";
  {
    vtkNew<vtkMultiBlockDataSet> stripped;
    stripped->ShallowCopy(reader->GetMeshOutput());
    vtkNew<vtkFieldData> none;
    stripped->SetFieldData(none);
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(reader->GetSkeletonOutput());
    writer->SetMeshData(stripped);
    writer->SetFileName(noImage.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
  }
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(
    errors->Warnings.find("BaseColorTexture uses image 0, which the writer was not "
                          "given (it has 0 images, from AddImage or else the mesh's "
                          "field data); the texture is left out") != std::string::npos);
  errors->Clear();
  vtkNew<vtkGLTFCharacterReader> back;
  back->SetFileName(noImage.c_str());
  back->Update();
  vtkPolyData* block = Leaves(back->GetMeshOutput()).at(0);
  ARMATURE_CHECK(block->GetFieldData()->GetArray("MaterialIndex")->GetComponent(0, 0) == 0);
  ARMATURE_CHECK(!block->GetFieldData()->GetArray("BaseColorTexture"));
  ARMATURE_CHECK(back->GetNumberOfImages() == 0);

  // A texcoord set the block lacks: a warning naming it, the texture left out.
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(Leaves(reader->GetMeshOutput()).at(0));
  copy->GetFieldData()->GetArray("BaseColorTexture")->SetComponent(0, 1, 3);
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputData(reader->GetSkeletonOutput());
  writer->SetMeshData(copy);
  writer->AddImage(reader->GetImage(0));
  const std::string noSet = dir + "/fox-no-texcoord-set.glb";
  writer->SetFileName(noSet.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(errors->Warnings.find("BaseColorTexture uses TEXCOORD_3, which the block does "
                                       "not have; the texture is left out") != std::string::npos);
  errors->Clear();

  // An image that cannot be encoded (float pixels, no encoded bytes): an error, no file.
  copy->GetFieldData()->GetArray("BaseColorTexture")->SetComponent(0, 1, 0);
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(2, 2, 1);
  floats->AllocateScalars(VTK_FLOAT, 3);
  writer->RemoveAllImages();
  writer->AddImage(floats, "floats");
  const std::string bad = dir + "/bad/fox-float-image.glb";
  vtksys::SystemTools::MakeDirectory(dir + "/bad");
  writer->SetFileName(bad.c_str());
  writer->Write();
  ARMATURE_CHECK(
    errors->HasError("image 0 ('floats') cannot be encoded as PNG: it is 2 x 2 x 1 with 3 "
                     "components of float"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(bad));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(bad + ".armature-tmp"));
  vtksys::SystemTools::RemoveADirectory(dir + "/bad");
  return EXIT_SUCCESS;
}

} // namespace

int TestGLTFWriterMaterials(int argc, char* argv[])
{
  const std::string dir = FreshTestDirectory(argc, argv, "gltf-writer-materials");
  ARMATURE_CHECK(CheckFox(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckSeveralMaterials(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckBadInput(dir) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
