// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// RiggedFigure.gltf (CC-BY 4.0, Cesium; 19 joints) skinned on the GPU against the CPU filter,
// at both ends of its clip (t = 0 and t = 1.25 s, columns), linear blending (top row) and dual
// quaternions (bottom row). The GPU mapper draws the reader's bind-pose mesh with the reader's
// skeleton output (port 1), so time reaches it through the skeleton port exactly as it reaches
// vtkSkinningFilter. Asserts the GPU image equals the CPU image within the regression threshold,
// the pose changes the picture, the bounds contain the CPU-skinned mesh, no errors; then the
// baseline of the GPU image.
#include "ArmatureGPUSkinningTest.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <string>
#include <vector>

int TestSkinnedPolyDataMapperRiggedFigure(int argc, char* argv[])
{
  const std::string file = std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf";
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 500);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[2] = { 0.0, 1.25 };
  armature_test::Comparison comparison;
  armature_test::ErrorCounter errors;
  std::vector<vtkSmartPointer<vtkObject>> keep;
  std::vector<vtkSkinnedPolyDataMapper*> mappers;
  std::vector<vtkSkinningFilter*> skinnings;
  std::vector<vtkRenderer*> renderers;
  vtkSmartPointer<vtkCamera> camera;
  bool ok = true;
  for (int row = 0; row < 2; ++row)
  {
    for (int i = 0; i < 2; ++i)
    {
      auto reader = vtkSmartPointer<vtkGLTFCharacterReader>::New();
      reader->SetFileName(file.c_str());
      reader->Update(0);
      vtkPolyData* bindMesh = armature_test::FirstPolyData(reader->GetOutputDataObject(0));
      if (!bindMesh)
      {
        std::printf("FAIL: no mesh in %s\n", file.c_str());
        return 1;
      }
      auto mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->DeepCopy(bindMesh);
      auto skinning = vtkSmartPointer<vtkSkinningFilter>::New();
      skinning->SetInputConnection(0, reader->GetOutputPort(0));
      skinning->SetSkeletonConnection(reader->GetOutputPort(1));
      auto cpuMapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
      cpuMapper->SetInputConnection(skinning->GetOutputPort());
      cpuMapper->ScalarVisibilityOff();
      auto gpuMapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
      gpuMapper->SetInputData(mesh);
      gpuMapper->SetSkeletonConnection(reader->GetOutputPort(1));
      gpuMapper->ScalarVisibilityOff();
      if (row == 1)
      {
        skinning->SetMethodToDualQuaternion();
        gpuMapper->SetMethodToDualQuaternion();
      }
      errors.Watch(reader);
      errors.Watch(skinning);
      errors.Watch(gpuMapper);
      auto cpu = vtkSmartPointer<vtkActor>::New();
      cpu->SetMapper(cpuMapper);
      cpu->GetProperty()->SetColor(0.85, 0.78, 0.72);
      cpu->GetProperty()->SetSpecular(0.25);
      cpu->GetProperty()->SetSpecularPower(20);
      auto gpu = vtkSmartPointer<vtkActor>::New();
      gpu->SetMapper(gpuMapper);
      gpu->SetProperty(cpu->GetProperty());

      auto renderer = vtkSmartPointer<vtkRenderer>::New();
      renderer->SetViewport(0.5 * i, 0.5 * (1 - row), 0.5 * (i + 1), 0.5 * (2 - row));
      renderer->SetBackground(0.18, 0.2, 0.24);
      renderer->AddActor(cpu);
      renderer->AddActor(gpu);
      if (!camera)
      {
        skinning->UpdateTimeStep(times[i]);
        double bounds[6];
        vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
        vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.85);
        camera = renderer->GetActiveCamera();
      }
      else
      {
        renderer->SetActiveCamera(camera);
      }
      vtkSkeletonAnimationPlayer::SetRendererTime(renderer, times[i]);
      window->AddRenderer(renderer);
      comparison.CPU.push_back(cpu);
      comparison.GPU.push_back(gpu);
      mappers.push_back(gpuMapper);
      skinnings.push_back(skinning);
      renderers.push_back(renderer);
      keep.insert(keep.end(), { reader, skinning, cpuMapper, gpuMapper, cpu, gpu, renderer, mesh });
    }
  }
  window->Render();
  for (vtkRenderer* r : renderers)
  {
    r->ResetCameraClippingRange();
  }

  if (!(comparison.Error(window, "RiggedFigure, linear and dual quaternions") <=
        armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU-skinned figure differs from the CPU-skinned figure\n");
    ok = false;
  }
  for (std::size_t k = 0; k < mappers.size(); ++k)
  {
    double gpu[6], cpu[6];
    mappers[k]->GetBounds(gpu);
    skinnings[k]->UpdateTimeStep(times[k % 2]);
    vtkCompositeDataSet::SafeDownCast(skinnings[k]->GetOutputDataObject(0))->GetBounds(cpu);
    std::printf("viewport %zu: GPU bounds [%g %g] [%g %g] [%g %g], CPU mesh [%g %g] [%g %g] "
                "[%g %g], %lld joints\n",
      k,
      gpu[0],
      gpu[1],
      gpu[2],
      gpu[3],
      gpu[4],
      gpu[5],
      cpu[0],
      cpu[1],
      cpu[2],
      cpu[3],
      cpu[4],
      cpu[5],
      static_cast<long long>(mappers[k]->GetNumberOfJoints()));
    if (!armature_test::Contains(gpu, cpu, 1e-4))
    {
      std::printf("FAIL: viewport %zu: the mapper's bounds miss part of the skinned mesh\n", k);
      ok = false;
    }
  }
  vtkSmartPointer<vtkImageData> posed = armature_test::Snapshot(window);
  for (vtkRenderer* r : renderers)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(r, 0.6);
  }
  vtkSmartPointer<vtkImageData> other = armature_test::Snapshot(window);
  const double poseError = armature_test::ImageError(posed, other);
  std::printf("t = 0 / 1.25 versus t = 0.6 image error %g\n", poseError);
  if (!(poseError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU pose does not follow time\n");
    ok = false;
  }
  for (std::size_t k = 0; k < renderers.size(); ++k)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(renderers[k], times[k % 2]);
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
