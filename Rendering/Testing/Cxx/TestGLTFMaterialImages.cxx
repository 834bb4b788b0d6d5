// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGLTFMaterial without a reader, its images from the mesh's field data (SetImages;
// docs/DataContract.md, "glTF images"): Fox.glb's mesh written to a .vtm and read back by VTK's
// XML reader gives the block a base colour texture whose image has the reader's pixels, one
// vtkTexture for every Apply (decoded once); bad input: bytes that do not decode and a slot
// whose image the field data lacks are warnings naming the image, the block drawn untextured.
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFMaterial.h"

#include "../../../Filters/Testing/Cxx/GLTFTestImages.h"
#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTestUtilities.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <string>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

using namespace gltf_test;

namespace
{

vtkImageData* TextureImage(vtkProperty* property)
{
  vtkTexture* t = property->GetTexture("albedoTex");
  return t ? vtkImageData::SafeDownCast(t->GetInput()) : nullptr;
}

} // namespace

int TestGLTFMaterialImages(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string vtm = std::string(temp) + "/gltf-material-images/fox.vtm";
  vtksys::SystemTools::MakeDirectory(vtksys::SystemTools::GetFilenamePath(vtm));

  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb").c_str());
  reader->Update();
  ARMATURE_CHECK(reader->GetImage(0));
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  writer->SetInputData(reader->GetMeshOutput());
  writer->SetFileName(vtm.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  vtkNew<vtkXMLMultiBlockDataReader> vtmReader;
  vtmReader->SetFileName(vtm.c_str());
  vtmReader->Update();
  auto* mesh = vtkMultiBlockDataSet::SafeDownCast(vtmReader->GetOutput());
  ARMATURE_CHECK(mesh && mesh->GetNumberOfBlocks() >= 1);
  vtkDataObject* block = mesh->GetBlock(0);

  // Without SetImages (and no reader): no texture.
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFMaterial> material;
  errors->Observe(material);
  vtkNew<vtkProperty> plain;
  ARMATURE_CHECK(material->Apply(block, plain) && !TextureImage(plain));

  // The .vtm's images: the reader's pixels, decoded once for every Apply.
  material->SetImages(mesh);
  ARMATURE_CHECK(material->GetImages() == mesh);
  vtkNew<vtkProperty> first, second;
  ARMATURE_CHECK(material->Apply(block, first));
  ARMATURE_CHECK(SameImage(TextureImage(first), reader->GetImage(0)));
  ARMATURE_CHECK(material->Apply(block, second));
  ARMATURE_CHECK(second->GetTexture("albedoTex") == first->GetTexture("albedoTex"));
  ARMATURE_CHECK(errors->Warnings.empty() && errors->Errors.empty());

  // Bytes that do not decode: a warning naming the image, once; the block untextured.
  vtkNew<vtkMultiBlockDataSet> broken;
  broken->ShallowCopy(mesh);
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(mesh->GetFieldData());
  vtkNew<vtkUnsignedCharArray> junk;
  junk->SetName("GLTFImage_0");
  junk->SetNumberOfValues(16);
  junk->FillValue(7);
  fd->AddArray(junk); // replaces the array of that name
  broken->SetFieldData(fd);
  material->SetImages(broken);
  vtkNew<vtkProperty> untextured;
  ARMATURE_CHECK(material->Apply(broken->GetBlock(0), untextured) && !TextureImage(untextured));
  ARMATURE_CHECK(errors->Warnings.find("image 0 in the mesh's field data cannot be used (it is "
                                       "not a PNG or JPEG image): the meshes that use it are "
                                       "drawn without it") != std::string::npos);
  ARMATURE_CHECK(
    std::string(material->GetNotes()).find("image 0 is not available") != std::string::npos);
  errors->Clear();
  ARMATURE_CHECK(material->Apply(broken->GetBlock(0), untextured) && errors->Warnings.empty());

  // A slot whose image the field data lacks.
  vtkNew<vtkPolyData> other;
  other->ShallowCopy(block);
  vtkNew<vtkFieldData> otherFields;
  otherFields->DeepCopy(block->GetFieldData());
  otherFields->GetArray("BaseColorTexture")->SetComponent(0, 0, 5);
  other->SetFieldData(otherFields);
  material->SetImages(mesh);
  vtkNew<vtkProperty> missing;
  ARMATURE_CHECK(material->Apply(other, missing) && !TextureImage(missing));
  ARMATURE_CHECK(errors->Warnings.find("a texture uses image 5, which the mesh's field data "
                                       "lacks (it has 1 images): the meshes that use it are "
                                       "drawn without it") != std::string::npos);
  return EXIT_SUCCESS;
}
