// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Fox.glb written by vtkGLTFCharacterWriter (its materials and its image) looks like Fox.glb:
// both walking (clip "Walk" at t = 0.3 s), skinned on the CPU (vtkSkinningFilter ->
// vtkExtractBlock -> mapper) with vtkGLTFMaterial's PBR properties and texture, under the same
// camera; the two renders agree within the regression threshold, and both differ from the
// written fox drawn without its texture (so the comparison sees the texture). No baseline: the
// original's render is the oracle.
#include "ArmatureGPUSkinningTest.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkGLTFMaterial.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "vtkActor.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkExtractBlock.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTestUtilities.h"
#include "vtkTexture.h"

#include <cstdio>
#include <string>
#include <vector>

namespace
{

constexpr double Time = 0.3;

/// The fox of `file` drawn in `window` (a fresh renderer framed on `bounds`, or on its own
/// bounds when `bounds` is null, which it then receives); `textured` false drops the texture.
vtkSmartPointer<vtkImageData> Render(vtkRenderWindow* window,
  const std::string& file,
  double bounds[6],
  bool frame,
  bool textured,
  armature_test::ErrorCounter& errors,
  bool& ok)
{
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetActiveClipName("Walk");
  errors.Watch(reader);
  reader->Update(0);
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  errors.Watch(skinning);
  vtkNew<vtkGLTFMaterial> material;
  material->SetReader(reader);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.18, 0.2, 0.24);
  std::vector<vtkSmartPointer<vtkObject>> keep;
  const unsigned int blocks = reader->GetMeshOutput()->GetNumberOfBlocks();
  for (unsigned int b = 0; b < blocks; ++b)
  {
    auto property = vtkSmartPointer<vtkProperty>::New();
    if (!material->Apply(reader->GetMeshOutput()->GetBlock(b), property) ||
      !property->GetTexture("albedoTex"))
    {
      std::printf("FAIL: %s block %u has no material or no base colour texture\n", file.c_str(), b);
      ok = false;
    }
    if (!textured)
    {
      property->RemoveTexture("albedoTex");
    }
    auto extract = vtkSmartPointer<vtkExtractBlock>::New();
    extract->SetInputConnection(skinning->GetOutputPort());
    extract->AddIndex(b + 1); // flat index of block b
    auto mapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
    mapper->SetInputConnection(extract->GetOutputPort());
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetProperty(property);
    renderer->AddActor(actor);
    keep.insert(keep.end(), { property, extract, mapper, actor });
  }
  skinning->UpdateTimeStep(Time);
  if (frame)
  {
    vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
  }
  vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.9);
  vtkSkeletonAnimationPlayer::SetRendererTime(renderer, Time);
  window->AddRenderer(renderer);
  window->Render();
  renderer->ResetCameraClippingRange();
  vtkSmartPointer<vtkImageData> image = armature_test::Snapshot(window);
  window->RemoveRenderer(renderer);
  return image;
}

} // namespace

int TestGLTFWrittenMaterialRendering(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string written = std::string(temp) + "/written-fox.glb";
  const std::string source = std::string(ARMATURE_TEST_DATA_DIR) + "/Fox.glb";
  armature_test::ErrorCounter errors;
  bool ok = true;
  {
    vtkNew<vtkGLTFCharacterReader> reader;
    reader->SetFileName(source.c_str());
    errors.Watch(reader);
    reader->Update();
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors.Watch(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshConnection(reader->GetOutputPort(0));
    for (int i = 0; i < reader->GetNumberOfImages(); ++i)
    {
      writer->AddImage(reader->GetImage(i), reader->GetImageName(i));
    }
    writer->SetFileName(written.c_str());
    if (writer->Write() != 1)
    {
      std::printf("FAIL: cannot write %s\n", written.c_str());
      return 1;
    }
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(320, 240);
  window->SetMultiSamples(0);
  double bounds[6];
  vtkSmartPointer<vtkImageData> original = Render(window, source, bounds, true, true, errors, ok);
  vtkSmartPointer<vtkImageData> copy = Render(window, written, bounds, false, true, errors, ok);
  vtkSmartPointer<vtkImageData> plain = Render(window, written, bounds, false, false, errors, ok);
  double raw = 0;
  const double error = armature_test::ImageError(copy, original, &raw);
  const double textureError = armature_test::ImageError(plain, original);
  std::printf("written versus original fox: image error %g (unthresholded %g; threshold %g); "
              "untextured versus original: %g\n",
    error,
    raw,
    armature_test::RegressionThreshold,
    textureError);
  if (!(error <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the written fox does not look like the original\n");
    ok = false;
  }
  if (!(textureError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the texture does not show, so the comparison cannot see it\n");
    ok = false;
  }
  if (errors.Errors != 0)
  {
    std::printf("FAIL: %d errors\n", errors.Errors);
    ok = false;
  }
  return ok ? 0 : 1;
}
