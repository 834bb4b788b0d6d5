// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A crowd drawn by vtkSkinnedPolyDataMapper: the sample arm uploaded once and drawn as four
// instances posed at their own times of the clip (InstanceTimes), left with linear blending and
// right with dual quaternions, against the CPU path: vtkSkinningFilter on a composite of four
// shallow copies of the arm with PoseTime, drawn by vtkCompositePolyDataMapper2. Asserts: the
// GPU image equals the CPU image within the regression threshold, with the palettes in
// uniforms and in a texture buffer; one instance alone gives another picture (the check can
// fail); four instances are drawn and the mesh is uploaded once while the times change; the
// bounds contain every CPU-skinned block; a NaN time is an error and nothing is drawn. Then
// the regression baseline of the GPU image.
#include "ArmatureGPUSkinningTest.h"
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"

#include "vtkCompositePolyDataMapper2.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>
#include <cstdio>
#include <limits>

int TestSkinnedPolyDataMapperCrowd(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 300);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[4] = { 0.0, 0.35, 0.7, 1.0 };
  vtkNew<vtkDoubleArray> instanceTimes;
  for (double t : times)
  {
    instanceTimes->InsertNextValue(t);
  }
  armature_test::Comparison comparison;
  armature_test::ErrorCounter errors;
  vtkSmartPointer<vtkSkinnedPolyDataMapper> mappers[2];
  vtkSmartPointer<vtkSkinningFilter> filters[2];
  armature_test::ArmScene scene(true);
  vtkPolyData* arm = vtkPolyData::SafeDownCast(scene.Skinning->GetInputDataObject(0, 0));
  for (int column = 0; column < 2; ++column)
  {
    const bool dq = column == 1;
    auto mapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
    mapper->SetInputData(arm);
    mapper->SetSkeletonConnection(scene.Animation->GetOutputPort());
    mapper->SetMethod(
      dq ? vtkSkinnedPolyDataMapper::DUAL_QUATERNION : vtkSkinnedPolyDataMapper::LINEAR);
    mapper->SetInstanceTimes(instanceTimes);
    mapper->ScalarVisibilityOff();
    errors.Watch(mapper);
    vtkNew<vtkActor> gpu;
    gpu->SetMapper(mapper);
    gpu->GetProperty()->DeepCopy(scene.Skin->GetProperty());

    // The CPU crowd: one block per instance, each carrying its time.
    vtkNew<vtkMultiBlockDataSet> crowd;
    for (int i = 0; i < 4; ++i)
    {
      vtkNew<vtkPolyData> block;
      block->ShallowCopy(arm);
      vtkNew<vtkDoubleArray> at;
      at->SetName(vtkSkinningFilter::GetPoseTimeArrayName());
      at->InsertNextValue(times[i]);
      block->GetFieldData()->AddArray(at);
      crowd->SetBlock(i, block);
    }
    auto skin = vtkSmartPointer<vtkSkinningFilter>::New();
    skin->SetInputData(crowd);
    skin->SetSkeletonConnection(scene.Animation->GetOutputPort());
    skin->SetMethod(dq ? vtkSkinningFilter::DUAL_QUATERNION : vtkSkinningFilter::LINEAR);
    errors.Watch(skin);
    vtkNew<vtkCompositePolyDataMapper2> cpuMapper;
    cpuMapper->SetInputConnection(skin->GetOutputPort());
    cpuMapper->ScalarVisibilityOff();
    vtkNew<vtkActor> cpu;
    cpu->SetMapper(cpuMapper);
    cpu->GetProperty()->DeepCopy(scene.Skin->GetProperty());

    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(column / 2.0, 0, (column + 1) / 2.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->AddActor(cpu);
    renderer->AddActor(gpu);
    armature_test::FrameArm(renderer);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, 0.25);
    window->AddRenderer(renderer);
    comparison.CPU.push_back(cpu);
    comparison.GPU.push_back(gpu);
    mappers[column] = mapper;
    filters[column] = skin;
  }

  bool ok = true;
  const double error = comparison.Error(window, "arm crowd, uniforms");
  if (!(error <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU crowd differs from the CPU crowd (uniforms)\n");
    ok = false;
  }
  for (int column = 0; column < 2; ++column)
  {
    vtkSkinnedPolyDataMapper* m = mappers[column];
    if (m->GetNumberOfInstancesDrawn() != 4 ||
      m->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::UNIFORMS)
    {
      std::printf("FAIL: column %d: %d instances drawn, storage %d (expected 4, uniforms)\n",
        column,
        m->GetNumberOfInstancesDrawn(),
        m->GetPaletteStorageInUse());
      ok = false;
    }
    // The bounds contain every block the CPU skinned.
    double gpuBounds[6];
    m->GetBounds(gpuBounds);
    filters[column]->UpdateTimeStep(0.25);
    vtkSmartPointer<vtkCompositeDataIterator> it = vtkSmartPointer<vtkCompositeDataIterator>::Take(
      vtkCompositeDataSet::SafeDownCast(filters[column]->GetOutputDataObject(0))->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      double b[6];
      vtkPolyData::SafeDownCast(it->GetCurrentDataObject())->GetBounds(b);
      if (!armature_test::Contains(gpuBounds, b, 1e-4))
      {
        std::printf(
          "FAIL: column %d: the bounds miss block %u\n", column, it->GetCurrentFlatIndex());
        ok = false;
      }
    }
  }
  // The same crowd with the palettes in a texture buffer.
  for (auto& m : mappers)
  {
    m->SetPaletteStorageToTextureBuffer();
  }
  const double textureError = comparison.Error(window, "arm crowd, texture buffer");
  if (!(textureError <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU crowd differs from the CPU crowd (texture buffer)\n");
    ok = false;
  }
  for (auto& m : mappers)
  {
    if (m->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::TEXTURE_BUFFER)
    {
      std::printf("FAIL: the texture buffer was not used\n");
      ok = false;
    }
  }
  vtkSmartPointer<vtkImageData> crowdImage = armature_test::Snapshot(window);
  // The comparison discriminates: one instance alone is another picture. Changing the times
  // re-uploads the palettes only, never the mesh.
  const int uploads[2] = { mappers[0]->GetNumberOfMeshUploads(),
    mappers[1]->GetNumberOfMeshUploads() };
  vtkNew<vtkDoubleArray> one;
  one->InsertNextValue(0.7);
  for (auto& m : mappers)
  {
    m->GetInstanceTimes()->Initialize();
    vtkDoubleArray::SafeDownCast(m->GetInstanceTimes())->InsertNextValue(0.7);
    m->GetInstanceTimes()->Modified();
  }
  vtkSmartPointer<vtkImageData> single = armature_test::Snapshot(window);
  const double singleError = armature_test::ImageError(crowdImage, single);
  std::printf("four instances versus one: image error %g\n", singleError);
  if (!(singleError > armature_test::RegressionThreshold) ||
    mappers[0]->GetNumberOfInstancesDrawn() != 1)
  {
    std::printf("FAIL: one instance gives the same picture as four (%d drawn)\n",
      mappers[0]->GetNumberOfInstancesDrawn());
    ok = false;
  }
  for (int column = 0; column < 2; ++column)
  {
    if (mappers[column]->GetNumberOfMeshUploads() != uploads[column])
    {
      std::printf("FAIL: column %d: new instance times re-uploaded the mesh\n", column);
      ok = false;
    }
  }
  for (auto& m : mappers)
  {
    m->GetInstanceTimes()->Initialize();
    for (double t : times)
    {
      vtkDoubleArray::SafeDownCast(m->GetInstanceTimes())->InsertNextValue(t);
    }
    m->GetInstanceTimes()->Modified();
  }
  window->Render();
  if (errors.Errors != 0)
  {
    std::printf("FAIL: %d errors\n", errors.Errors);
    ok = false;
  }

  // A NaN instance time: an error naming the instance, nothing drawn.
  {
    vtkNew<vtkRenderWindow> badWindow;
    badWindow->SetSize(100, 100);
    vtkNew<vtkRenderer> renderer;
    badWindow->AddRenderer(renderer);
    vtkNew<vtkSkinnedPolyDataMapper> bad;
    bad->SetInputData(arm);
    bad->SetSkeletonConnection(scene.Animation->GetOutputPort());
    vtkNew<vtkDoubleArray> nan;
    nan->InsertNextValue(0.1);
    nan->InsertNextValue(std::numeric_limits<double>::quiet_NaN());
    bad->SetInstanceTimes(nan);
    vtkNew<vtkActor> actor;
    actor->SetMapper(bad);
    renderer->AddActor(actor);
    armature_test::ErrorCounter badErrors;
    badErrors.Watch(bad);
    badWindow->Render();
    if (badErrors.Errors == 0 || bad->GetNumberOfInstancesDrawn() != 0)
    {
      std::printf("FAIL: a NaN instance time: %d errors, %d instances drawn\n",
        badErrors.Errors,
        bad->GetNumberOfInstancesDrawn());
      ok = false;
    }
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return (ok && result) ? 0 : 1;
}
