// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// glTF materials drawn through vtkGLTFMaterial: Fox.glb (CC-BY 4.0, its PNG base-colour
// texture in a buffer view) walking (clip "Walk" at t = 0.3 s, left) and RiggedSimple.gltf
// (CC-BY 4.0, a plain green material, right, at t = 0.8 s), one actor per mesh block. Each is
// drawn skinned on the CPU (vtkSkinningFilter -> vtkExtractBlock -> mapper) and on the GPU
// (vtkSkinnedPolyDataMapper on the bind-pose block), with the same property. Asserts the
// properties (PBR, the texture, RiggedSimple's base colour factor), that the GPU image equals
// the CPU image within the regression threshold, that the textured fox differs from an
// untextured one, no errors; then the baseline of the GPU image.
#include "ArmatureGPUSkinningTest.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFMaterial.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDoubleArray.h"
#include "vtkExtractBlock.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
void AddField(vtkPolyData* pd, const char* name, std::vector<double> values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->InsertNextTuple(values.data());
  pd->GetFieldData()->AddArray(a);
}

/// Apply() on hand-made field data (the data contract's arrays): every property it sets, and
/// the notes for what it cannot show (a texture on another set than the base colour's, an image
/// that is not available; with a property alone, MASK's cutoff and COLOR_0).
bool CheckApply()
{
  vtkNew<vtkPolyData> block;
  vtkNew<vtkProperty> property;
  vtkNew<vtkGLTFMaterial> material;
  std::string notes;
  if (material->Apply(block, property))
  {
    std::printf("FAIL: Apply on a block without material data\n");
    return false;
  }
  AddField(block, "MaterialIndex", { 0 });
  AddField(block, "BaseColorFactor", { 0.1, 0.2, 0.3, 0.4 });
  AddField(block, "MetallicRoughnessFactor", { 0.6, 0.7 });
  AddField(block, "EmissiveFactor", { 0.5, 0.25, 0 });
  AddField(block, "AlphaMode", { 2 });
  AddField(block, "DoubleSided", { 0 });
  AddField(block, "BaseColorTexture", { 0, 1, 10497, 10497, 0, 0 });
  AddField(block, "NormalTexture", { 0, 0, 10497, 10497, 0, 0 });
  double c[3], e[3];
  const bool applied = material->Apply(block, property);
  notes = material->GetNotes();
  property->GetColor(c);
  property->GetEmissiveFactor(e);
  const bool ok = applied && property->GetInterpolation() == VTK_PBR && c[0] == 0.1 &&
    c[1] == 0.2 && c[2] == 0.3 && property->GetOpacity() == 0.4 && property->GetMetallic() == 0.6 &&
    property->GetRoughness() == 0.7 && e[0] == 0.5 && e[1] == 0.25 && e[2] == 0 &&
    property->GetBackfaceCulling() && !property->GetTexture("albedoTex") &&
    notes.find("BaseColorTexture: image 0 is not available") != std::string::npos &&
    notes.find("NormalTexture uses TEXCOORD_0, the material is drawn with TEXCOORD_1") !=
      std::string::npos;
  AddField(block, "AlphaMode", { 1 });
  AddField(block, "DoubleSided", { 1 });
  vtkNew<vtkFloatArray> colors;
  colors->SetName("COLOR_0");
  colors->SetNumberOfComponents(4);
  block->GetPointData()->AddArray(colors);
  material->Apply(block, property);
  notes = material->GetNotes();
  if (!ok || property->GetOpacity() != 1 || property->GetBackfaceCulling() ||
    notes.find("alpha MASK is drawn opaque") == std::string::npos ||
    notes.find("COLOR_0 (vertex colours") == std::string::npos)
  {
    std::printf(
      "FAIL: vtkGLTFMaterial::Apply on hand-made field data; notes:\n%s\n", notes.c_str());
    return false;
  }
  return true;
}
} // namespace

int TestGLTFMaterialRendering(int argc, char* argv[])
{
  if (!CheckApply())
  {
    return 1;
  }
  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 360);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  struct Scene
  {
    const char* File;
    const char* Clip;
    double Time;
  };
  const Scene scenes[2] = { { "Fox.glb", "Walk", 0.3 }, { "RiggedSimple.gltf", nullptr, 0.8 } };
  armature_test::Comparison comparison;
  armature_test::ErrorCounter errors;
  std::vector<vtkSmartPointer<vtkObject>> keep;
  std::vector<vtkRenderer*> renderers;
  std::vector<vtkProperty*> foxProperties;
  bool ok = true;
  for (int i = 0; i < 2; ++i)
  {
    const std::string file = std::string(ARMATURE_TEST_DATA_DIR) + "/" + scenes[i].File;
    auto reader = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    reader->SetFileName(file.c_str());
    if (scenes[i].Clip)
    {
      reader->SetActiveClipName(scenes[i].Clip);
    }
    errors.Watch(reader);
    reader->Update(0);
    auto skinning = vtkSmartPointer<vtkSkinningFilter>::New();
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(reader->GetOutputPort(1));
    errors.Watch(skinning);
    auto material = vtkSmartPointer<vtkGLTFMaterial>::New();
    material->SetReader(reader);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(0.5 * i, 0, 0.5 * (i + 1), 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    keep.insert(keep.end(), { reader, skinning, material, renderer });
    const unsigned int blocks = reader->GetMeshOutput()->GetNumberOfBlocks();
    for (unsigned int b = 0; b < blocks; ++b)
    {
      auto property = vtkSmartPointer<vtkProperty>::New();
      std::string notes;
      const bool applied = material->Apply(reader->GetMeshOutput()->GetBlock(b), property);
      notes = material->GetNotes();
      if (!applied)
      {
        std::printf("FAIL: %s block %u has no material\n", scenes[i].File, b);
        return 1;
      }
      std::printf(
        "%s block %u: %s\n", scenes[i].File, b, notes.empty() ? "all shown" : notes.c_str());
      if (property->GetInterpolation() != VTK_PBR)
      {
        std::printf("FAIL: not PBR\n");
        ok = false;
      }
      if (i == 0)
      {
        foxProperties.push_back(property);
        if (!property->GetTexture("albedoTex"))
        {
          std::printf("FAIL: the fox has no base colour texture\n");
          ok = false;
        }
      }
      else
      {
        // RiggedSimple.gltf's baseColorFactor (0.2796, 0.64, 0.2109, 1).
        double c[3];
        property->GetColor(c);
        if (std::abs(c[0] - 0.2796354) > 1e-6 || std::abs(c[1] - 0.64) > 1e-6 ||
          std::abs(c[2] - 0.2109439) > 1e-6 || property->GetTexture("albedoTex"))
        {
          std::printf("FAIL: RiggedSimple's colour is (%g, %g, %g)\n", c[0], c[1], c[2]);
          ok = false;
        }
      }
      auto extract = vtkSmartPointer<vtkExtractBlock>::New();
      extract->SetInputConnection(skinning->GetOutputPort());
      extract->AddIndex(b + 1); // flat index of block b
      auto cpuMapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
      cpuMapper->SetInputConnection(extract->GetOutputPort());
      cpuMapper->ScalarVisibilityOff();
      auto mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->DeepCopy(vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(b)));
      auto gpuMapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
      gpuMapper->SetInputData(mesh);
      gpuMapper->SetSkeletonConnection(reader->GetOutputPort(1));
      gpuMapper->ScalarVisibilityOff();
      errors.Watch(gpuMapper);
      auto cpu = vtkSmartPointer<vtkActor>::New();
      cpu->SetMapper(cpuMapper);
      cpu->SetProperty(property);
      auto gpu = vtkSmartPointer<vtkActor>::New();
      gpu->SetMapper(gpuMapper);
      gpu->SetProperty(property);
      renderer->AddActor(cpu);
      renderer->AddActor(gpu);
      comparison.CPU.push_back(cpu);
      comparison.GPU.push_back(gpu);
      keep.insert(keep.end(), { property, extract, cpuMapper, mesh, gpuMapper, cpu, gpu });
    }
    skinning->UpdateTimeStep(scenes[i].Time);
    double bounds[6];
    vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
    vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.9);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, scenes[i].Time);
    window->AddRenderer(renderer);
    renderers.push_back(renderer);
  }
  window->Render();
  for (vtkRenderer* r : renderers)
  {
    r->ResetCameraClippingRange();
  }
  if (!(comparison.Error(window, "Fox and RiggedSimple") <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU-skinned materials differ from the CPU-skinned ones\n");
    ok = false;
  }
  // The texture shows: the fox without it is another picture.
  vtkSmartPointer<vtkImageData> textured = armature_test::Snapshot(window);
  std::vector<vtkSmartPointer<vtkTexture>> saved;
  for (vtkProperty* p : foxProperties)
  {
    saved.emplace_back(p->GetTexture("albedoTex"));
    p->RemoveTexture("albedoTex");
  }
  vtkSmartPointer<vtkImageData> plain = armature_test::Snapshot(window);
  const double textureError = armature_test::ImageError(textured, plain);
  std::printf("textured versus untextured fox: image error %g\n", textureError);
  if (!(textureError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the fox's texture does not show\n");
    ok = false;
  }
  for (std::size_t k = 0; k < foxProperties.size(); ++k)
  {
    foxProperties[k]->SetBaseColorTexture(saved[k]);
  }
  window->Render();
  if (errors.Errors != 0)
  {
    std::printf("FAIL: %d errors\n", errors.Errors);
    ok = false;
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return (ok && result) ? 0 : 1;
}
