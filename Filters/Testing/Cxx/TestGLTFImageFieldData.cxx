// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The glTF images travel with the mesh data (docs/DataContract.md, "glTF images"):
// - vtkGLTFCharacterReader's mesh composite carries Fox.glb's image in its field data: the
//   name, the MIME type and the very bytes of the file's buffer view (VTK 9.1's own
//   vtkGLTFDocumentLoader finds them), compressed (no array of decoded pixels);
// - vtkSkinningFilter and vtkSkinWeightTools pass that field data through, and a .vtm (VTK's XML
// writer and reader)
//   keeps it;
// - armature::vtk::ReadImages decodes it to the pixels VTK's loader decodes, again only when
//   the array changes;
// - vtkGLTFCharacterWriter given the .vtm's mesh and no AddImage writes the texture (the same
//   pixels and bytes back through the reader); AddImage keeps priority;
// - bad input: bytes that do not decode (not an image, a truncated PNG, an array of another
//   type) give a warning naming the image, and the writer leaves the texture out with a
//   warning; the file is still written.
// The files land in <temp>/gltf-image-field-data, which Armature::Validator-GLTFImageFieldData
// runs the Khronos glTF-Validator on (0 errors).
#include "ArmatureImageIO.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkSkinWeightTools.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestCompare.h"
#include "GLTFTestImages.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

using namespace gltf_test;

namespace
{

std::string Bytes(vtkUnsignedCharArray* a)
{
  return a ? std::string(reinterpret_cast<const char*>(a->GetPointer(0)),
               static_cast<std::size_t>(a->GetNumberOfValues()))
           : std::string();
}

std::string FieldBytes(vtkDataObject* data, const char* name)
{
  return Bytes(vtkUnsignedCharArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name)));
}

/// The mesh `source` with its image array GLTFImage_0 replaced by `array`, the image named.
vtkSmartPointer<vtkMultiBlockDataSet> WithImageArray(vtkMultiBlockDataSet* source,
  vtkAbstractArray* array)
{
  auto copy = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  copy->ShallowCopy(source);
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(source->GetFieldData());
  fd->RemoveArray("GLTFImage_0");
  fd->AddArray(array);
  // Named, so that the warnings are seen to name it (Fox.glb's image has no name).
  vtkStringArray::SafeDownCast(fd->GetAbstractArray("GLTFImageNames"))->SetValue(0, "fox skin");
  copy->SetFieldData(fd);
  return copy;
}

vtkSmartPointer<vtkUnsignedCharArray> ByteArray(const std::string& bytes)
{
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName("GLTFImage_0");
  a->SetNumberOfValues(static_cast<vtkIdType>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), a->GetPointer(0));
  return a;
}

} // namespace

int TestGLTFImageFieldData(int argc, char* argv[])
{
  const std::string dir = FreshTestDirectory(argc, argv, "gltf-image-field-data");
  const std::string source = std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb";

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(source.c_str());
  reader->Update();
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  vtkMultiBlockDataSet* mesh = reader->GetMeshOutput();

  // The oracle: VTK's own loader, the image's buffer view bytes and its decoded pixels.
  vtkNew<vtkGLTFDocumentLoader> loader;
  ARMATURE_CHECK(loader->LoadModelMetaDataFromFile(source));
  std::vector<char> glb;
  ARMATURE_CHECK(loader->LoadFileBuffer(source, glb));
  ARMATURE_CHECK(loader->LoadModelData(glb));
  const auto model = loader->GetInternalModel();
  ARMATURE_CHECK(model->Images.size() == 1 && model->Images[0].BufferView >= 0);
  const auto& view = model->BufferViews[static_cast<std::size_t>(model->Images[0].BufferView)];
  const std::vector<char>& buffer = model->Buffers[static_cast<std::size_t>(view.Buffer)];
  const std::string fileBytes(buffer.data() + view.ByteOffset, view.ByteLength);
  vtkImageData* vtkDecoded = model->Images[0].ImageData;

  // 1. The mesh composite's field data: names, MIME types, the file's bytes, nothing decoded.
  vtkFieldData* fd = mesh->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("GLTFImageNames"));
  auto* mimes = vtkStringArray::SafeDownCast(fd->GetAbstractArray("GLTFImageMimeTypes"));
  ARMATURE_CHECK(names && names->GetNumberOfValues() == 1);
  ARMATURE_CHECK(names->GetValue(0) == model->Images[0].Name);
  ARMATURE_CHECK(mimes && mimes->GetNumberOfValues() == 1 && mimes->GetValue(0) == "image/png");
  ARMATURE_CHECK(FieldBytes(mesh, "GLTFImage_0") == fileBytes);
  ARMATURE_CHECK(!fd->GetAbstractArray("GLTFImage_1"));
  int dims[3];
  vtkDecoded->GetDimensions(dims);
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    // Compressed: no array as large as the decoded pixels.
    ARMATURE_CHECK(fd->GetAbstractArray(a)->GetNumberOfValues() < dims[0] * dims[1]);
  }

  // 2. Through vtkSkinningFilter (posed at some time) and through a .vtm.
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->UpdateTimeStep(0.7);
  vtkDataObject* skinned = skinning->GetOutputDataObject(0);
  ARMATURE_CHECK(FieldBytes(skinned, "GLTFImage_0") == fileBytes);
  ARMATURE_CHECK(skinned->GetFieldData()->GetAbstractArray("GLTFImageNames"));
  // A per-block polydata filter (VTK's composite pipeline runs it block by block).
  vtkNew<vtkSkinWeightTools> tools;
  errors->Observe(tools);
  tools->SetInputConnection(reader->GetOutputPort(0));
  tools->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  vtkDataObject* limited = tools->GetOutputDataObject(0);
  ARMATURE_CHECK(limited->IsA("vtkMultiBlockDataSet"));
  ARMATURE_CHECK(FieldBytes(limited, "GLTFImage_0") == fileBytes);
  const std::string vtm = dir + "/fox.vtm";
  {
    vtkNew<vtkXMLMultiBlockDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(vtm.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
  }
  vtkNew<vtkXMLMultiBlockDataReader> vtmReader;
  vtmReader->SetFileName(vtm.c_str());
  vtmReader->Update();
  auto* fromVtm = vtkMultiBlockDataSet::SafeDownCast(vtmReader->GetOutput());
  ARMATURE_CHECK(fromVtm && FieldBytes(fromVtm, "GLTFImage_0") == fileBytes);

  // 3. Decoded from the field data: VTK's pixels; decoded again only when the array changes.
  std::vector<armature::vtk::FieldImage> images;
  ARMATURE_CHECK(armature::vtk::ReadImages(fromVtm->GetFieldData(), images).empty());
  ARMATURE_CHECK(images.size() == 1 && images[0].Name == model->Images[0].Name);
  ARMATURE_CHECK(SameImage(images[0].Image, vtkDecoded));
  ARMATURE_CHECK(SameImage(images[0].Image, reader->GetImage(0)));
  vtkImageData* first = images[0].Image;
  ARMATURE_CHECK(armature::vtk::ReadImages(fromVtm->GetFieldData(), images).empty());
  ARMATURE_CHECK(images[0].Image == first);
  fromVtm->GetFieldData()->GetAbstractArray("GLTFImage_0")->Modified();
  ARMATURE_CHECK(armature::vtk::ReadImages(fromVtm->GetFieldData(), images).empty());
  ARMATURE_CHECK(images[0].Image != first && SameImage(images[0].Image, vtkDecoded));
  ARMATURE_CHECK(armature::vtk::ReadImages(nullptr, images).empty() && images.empty());

  // 4. The writer takes the images from its mesh's field data when AddImage was not called.
  const std::string written = dir + "/fox-from-vtm.glb";
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshData(fromVtm);
    writer->SetFileName(written.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  }
  {
    vtkNew<vtkGLTFCharacterReader> back;
    errors->Observe(back);
    back->SetFileName(written.c_str());
    back->Update();
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
    ARMATURE_CHECK(back->GetNumberOfImages() == 1);
    ARMATURE_CHECK(SameImage(back->GetImage(0), vtkDecoded));
    ARMATURE_CHECK(FieldBytes(back->GetMeshOutput(), "GLTFImage_0") == fileBytes);
    vtkPolyData* block = gltf_test::Leaves(back->GetMeshOutput()).at(0);
    ARMATURE_CHECK(block->GetFieldData()->GetArray("BaseColorTexture"));
  }
  // AddImage keeps priority over the field data.
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(2, 3, 1);
  plain->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (vtkIdType i = 0; i < 18; ++i)
  {
    static_cast<unsigned char*>(plain->GetScalarPointer())[i] = static_cast<unsigned char>(40 * i);
  }
  const std::string added = dir + "/fox-added-image.glb";
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshData(fromVtm);
    writer->AddImage(plain, "plain");
    writer->SetFileName(added.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
    vtkNew<vtkGLTFCharacterReader> back;
    back->SetFileName(added.c_str());
    back->Update();
    ARMATURE_CHECK(back->GetNumberOfImages() == 1 && SameImage(back->GetImage(0), plain));
    ARMATURE_CHECK(std::string(back->GetImageName(0)) == "plain");
  }

  // 5. Bad input: bytes that do not decode, named in a warning; the writer leaves the texture
  // out and still writes the file.
  const std::string imageName = "image 0 ('fox skin') in the mesh's field data";
  struct Bad
  {
    vtkSmartPointer<vtkAbstractArray> Array;
    std::string Why;
  };
  vtkNew<vtkStringArray> strings;
  strings->SetName("GLTFImage_0");
  strings->InsertNextValue("png");
  const std::vector<Bad> bad = { { ByteArray("definitely not an image"),
                                   "(it is not a PNG or JPEG image)" },
    { ByteArray(fileBytes.substr(0, fileBytes.size() / 2)), "(it is a truncated PNG)" },
    { strings.Get(),
      "(its array GLTFImage_0 is a vtkStringArray with 1 components, not a 1-component "
      "vtkUnsignedCharArray)" } };
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    vtkSmartPointer<vtkMultiBlockDataSet> broken = WithImageArray(mesh, bad[k].Array);
    std::vector<armature::vtk::FieldImage> decoded;
    const std::vector<std::string> warnings =
      armature::vtk::ReadImages(broken->GetFieldData(), decoded);
    ARMATURE_CHECK(warnings.size() == 1 && decoded.size() == 1 && !decoded[0].Image);
    ARMATURE_CHECK(warnings[0] ==
      imageName + " cannot be used " + bad[k].Why +
        ": the meshes that use it are drawn without it");
    // Found wanting once: not reported again while the array stays the same.
    ARMATURE_CHECK(armature::vtk::ReadImages(broken->GetFieldData(), decoded).empty());

    errors->Clear();
    const std::string out = dir + "/fox-bad-image-" + std::to_string(k) + ".glb";
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshData(broken);
    writer->SetFileName(out.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    ARMATURE_CHECK(errors->Warnings.find(warnings[0]) != std::string::npos);
    ARMATURE_CHECK(errors->Warnings.find("BaseColorTexture uses image 0, which the writer was "
                                         "not given") != std::string::npos);
    vtkNew<vtkGLTFCharacterReader> back;
    back->SetFileName(out.c_str());
    back->Update();
    ARMATURE_CHECK(back->GetNumberOfImages() == 0);
    ARMATURE_CHECK(!gltf_test::Leaves(back->GetMeshOutput())
                      .at(0)
                      ->GetFieldData()
                      ->GetArray("BaseColorTexture"));
  }
  return EXIT_SUCCESS;
}
