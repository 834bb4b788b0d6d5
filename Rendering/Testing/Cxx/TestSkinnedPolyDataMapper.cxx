// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The sample arm skinned on the GPU (vtkSkinnedPolyDataMapper) against the CPU filter
// (vtkSkinningFilter), at three times of its clip (bind pose; elbow 60 and wrist 35 degrees;
// elbow 110 and wrist 50 degrees), linear blending in the top row and dual quaternions in the
// bottom row. Asserts, rendered in the same window: the GPU image equals the CPU image within
// the regression threshold; it differs from the bind pose, and the bottom row from linear
// blending, beyond it (the checks can fail); the palette went to uniforms; the mapper's bounds
// follow the pose and contain the CPU-skinned mesh; the mesh is uploaded once whatever the
// pose; no errors. Then the regression baseline of the GPU image.
#include "ArmatureGPUSkinningTest.h"
#include "ArmatureRenderingTestScenes.h"

#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <cstdio>
#include <memory>
#include <vector>

int TestSkinnedPolyDataMapper(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(660, 480);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[3] = { 0.0, 0.5, 1.0 };
  std::vector<std::unique_ptr<armature_test::ArmScene>> scenes;
  std::vector<vtkSmartPointer<vtkSkinnedPolyDataMapper>> mappers;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<vtkRenderer*> renderers;
  armature_test::Comparison comparison;
  armature_test::ErrorCounter errors;
  for (int row = 0; row < 2; ++row)
  {
    for (int i = 0; i < 3; ++i)
    {
      scenes.emplace_back(new armature_test::ArmScene(true));
      armature_test::ArmScene& scene = *scenes.back();
      if (row == 1)
      {
        scene.Skinning->SetMethodToDualQuaternion();
      }
      auto mapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
      mapper->SetInputData(vtkPolyData::SafeDownCast(scene.Skinning->GetInputDataObject(0, 0)));
      mapper->SetSkeletonConnection(scene.Animation->GetOutputPort());
      mapper->SetMethod(
        row == 1 ? vtkSkinnedPolyDataMapper::DUAL_QUATERNION : vtkSkinnedPolyDataMapper::LINEAR);
      mapper->ScalarVisibilityOff();
      errors.Watch(mapper);
      errors.Watch(scene.Skinning);
      auto gpu = vtkSmartPointer<vtkActor>::New();
      gpu->SetMapper(mapper);
      gpu->SetProperty(scene.Skin->GetProperty());

      vtkNew<vtkRenderer> renderer;
      renderer->SetViewport(i / 3.0, (1 - row) / 2.0, (i + 1) / 3.0, (2 - row) / 2.0);
      renderer->SetBackground(0.18, 0.2, 0.24);
      renderer->AddActor(scene.Skin);
      renderer->AddActor(gpu);
      armature_test::FrameArm(renderer);
      vtkSkeletonAnimationPlayer::SetRendererTime(renderer, times[i]);
      window->AddRenderer(renderer);
      comparison.CPU.push_back(scene.Skin);
      comparison.GPU.push_back(gpu);
      mappers.push_back(mapper);
      actors.push_back(gpu);
      renderers.push_back(renderer);
    }
  }

  bool ok = true;
  const double error = comparison.Error(window, "sample arm, linear and dual quaternions");
  if (!(error <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU-skinned arm differs from the CPU-skinned arm\n");
    ok = false;
  }
  for (std::size_t k = 0; k < mappers.size(); ++k)
  {
    vtkSkinnedPolyDataMapper* mapper = mappers[k];
    if (mapper->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::UNIFORMS ||
      mapper->GetNumberOfJoints() != 3)
    {
      std::printf("FAIL: viewport %zu: storage %d, %lld joints (expected uniforms, 3)\n",
        k,
        mapper->GetPaletteStorageInUse(),
        static_cast<long long>(mapper->GetNumberOfJoints()));
      ok = false;
    }
    double gpuBounds[6], cpuBounds[6];
    mapper->GetBounds(gpuBounds);
    scenes[k]->Skinning->UpdateTimeStep(times[k % 3]);
    vtkPointSet::SafeDownCast(scenes[k]->Skinning->GetOutputDataObject(0))->GetBounds(cpuBounds);
    std::printf("viewport %zu: GPU bounds [%g %g] [%g %g] [%g %g], CPU mesh [%g %g] [%g %g] "
                "[%g %g]\n",
      k,
      gpuBounds[0],
      gpuBounds[1],
      gpuBounds[2],
      gpuBounds[3],
      gpuBounds[4],
      gpuBounds[5],
      cpuBounds[0],
      cpuBounds[1],
      cpuBounds[2],
      cpuBounds[3],
      cpuBounds[4],
      cpuBounds[5]);
    if (!armature_test::Contains(gpuBounds, cpuBounds, 1e-4))
    {
      std::printf("FAIL: viewport %zu: the mapper's bounds miss part of the skinned mesh\n", k);
      ok = false;
    }
    // The bent arm reaches up (y > 3 at t = 1): the bounds follow the pose, not the bind pose.
    if (k % 3 == 2 && !(gpuBounds[3] > 3.0))
    {
      std::printf("FAIL: viewport %zu: the bounds did not follow the pose\n", k);
      ok = false;
    }
  }

  // The comparison discriminates: the same mappers at the bind pose give another picture.
  vtkSmartPointer<vtkImageData> posed = armature_test::Snapshot(window);
  for (vtkRenderer* r : renderers)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(r, 0.0);
  }
  vtkSmartPointer<vtkImageData> bind = armature_test::Snapshot(window);
  const double poseError = armature_test::ImageError(posed, bind);
  std::printf("posed versus bind pose image error %g\n", poseError);
  if (!(poseError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU pose does not change the picture\n");
    ok = false;
  }
  for (std::size_t k = 0; k < renderers.size(); ++k)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(renderers[k], times[k % 3]);
  }
  // Every pose change above (three times, the bind pose and back) re-uploaded the palette
  // only: the mesh went to the vertex buffers once per mapper.
  for (std::size_t k = 0; k < mappers.size(); ++k)
  {
    if (mappers[k]->GetNumberOfMeshUploads() != 1)
    {
      std::printf("FAIL: viewport %zu: the mesh was uploaded %d times\n",
        k,
        mappers[k]->GetNumberOfMeshUploads());
      ok = false;
    }
  }
  // The method matters: the bottom row blended linearly is another picture (so a GPU path that
  // ignored the method would fail the comparison above).
  for (std::size_t k = 3; k < mappers.size(); ++k)
  {
    mappers[k]->SetMethodToLinear();
  }
  vtkSmartPointer<vtkImageData> linear = armature_test::Snapshot(window);
  for (std::size_t k = 3; k < mappers.size(); ++k)
  {
    mappers[k]->SetMethodToDualQuaternion();
  }
  const double methodError = armature_test::ImageError(posed, linear);
  std::printf("dual quaternions versus linear image error %g\n", methodError);
  if (!(methodError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the method does not change the picture\n");
    ok = false;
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
