// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkinnedPolyDataMapper options against vtkSkinningFilter, rendered in the same window: a
// 40-joint tentacle whose weights sum to 0.75 (not normalised), curled. With NormalizeWeights
// off on both, the GPU image equals the CPU image within the regression threshold and the
// mapper's bounds contain the CPU mesh (the un-normalised blend shrinks it toward the origin);
// with it on (both), they agree again and the picture differs from the un-normalised one beyond
// the threshold. Switching the GPU mapper between methods and palette storages at run time
// rebuilds its shaders (each image equals the CPU filter's with the same settings). The
// dual-quaternion bounds of a rigid and of a stretched pose contain the CPU mesh.
#include "ArmatureGPUSkinningTest.h"

#include "../../../Examples/Common/ArmatureSyntheticCharacter.h"

#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>

int TestSkinnedPolyDataMapperOptions(int, char*[])
{
  armature::example::TentacleShape shape;
  shape.Joints = 40;
  shape.JointLength = 0.5;
  shape.Radius = 0.8;
  shape.Sides = 24;
  vtkSmartPointer<vtkSkeletonBuilder> skeleton = armature::example::MakeTentacleSkeleton(shape);
  armature::example::PoseTentacle(skeleton, shape, 6.0, 2.0, 5, 1.3);
  vtkSmartPointer<vtkPolyData> mesh = armature::example::MakeTentacleMesh(shape);
  auto* weights = vtkFloatArray::SafeDownCast(mesh->GetPointData()->GetArray("WEIGHTS_0"));
  for (vtkIdType i = 0; i < weights->GetNumberOfValues(); ++i)
  {
    weights->SetValue(i, 0.75f * weights->GetValue(i));
  }

  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(mesh);
  skinning->SetSkeletonConnection(skeleton->GetOutputPort());
  vtkNew<vtkPolyDataMapper> cpuMapper;
  cpuMapper->SetInputConnection(skinning->GetOutputPort());
  cpuMapper->ScalarVisibilityOff();
  vtkNew<vtkSkinnedPolyDataMapper> gpuMapper;
  gpuMapper->SetInputData(mesh);
  gpuMapper->SetSkeletonConnection(skeleton->GetOutputPort());
  gpuMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> cpu, gpu;
  cpu->SetMapper(cpuMapper);
  gpu->SetMapper(gpuMapper);
  cpu->GetProperty()->SetColor(0.9, 0.7, 0.5);
  gpu->SetProperty(cpu->GetProperty());

  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.18, 0.2, 0.24);
  renderer->AddActor(cpu);
  renderer->AddActor(gpu);
  window->AddRenderer(renderer);
  skinning->Update();
  double frame[6];
  skinning->GetPolyDataOutput()->GetBounds(frame);
  renderer->GetActiveCamera()->SetPosition(0.3, 0.3, 1);
  renderer->ResetCamera(frame);
  renderer->GetActiveCamera()->Zoom(0.8);

  armature_test::ErrorCounter errors;
  errors.Watch(gpuMapper);
  errors.Watch(skinning);
  armature_test::Comparison comparison;
  comparison.CPU = { cpu };
  comparison.GPU = { gpu };
  bool ok = true;
  auto same = [&](const char* what)
  {
    if (!(comparison.Error(window, what) <= armature_test::RegressionThreshold))
    {
      std::printf("FAIL: %s: the GPU image differs from the CPU image\n", what);
      ok = false;
    }
  };

  skinning->NormalizeWeightsOff();
  gpuMapper->NormalizeWeightsOff();
  same("weights summing to 0.75, not normalised");
  vtkSmartPointer<vtkImageData> raw = armature_test::Snapshot(window);
  double gpuBounds[6], cpuBounds[6];
  gpuMapper->GetBounds(gpuBounds);
  skinning->Update();
  skinning->GetPolyDataOutput()->GetBounds(cpuBounds);
  std::printf("not normalised: GPU bounds [%g %g] [%g %g] [%g %g], CPU mesh [%g %g] [%g %g] "
              "[%g %g]\n",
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
    std::printf("FAIL: the bounds miss part of the un-normalised mesh\n");
    ok = false;
  }

  skinning->NormalizeWeightsOn();
  gpuMapper->NormalizeWeightsOn();
  same("the same weights, normalised");
  vtkSmartPointer<vtkImageData> normalised = armature_test::Snapshot(window);
  const double e = armature_test::ImageError(raw, normalised);
  std::printf("normalised versus not image error %g\n", e);
  if (!(e > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: NormalizeWeights does not change the picture\n");
    ok = false;
  }

  // Run-time switches rebuild the shaders.
  skinning->SetMethodToDualQuaternion();
  gpuMapper->SetMethodToDualQuaternion();
  gpuMapper->SetPaletteStorageToTextureBuffer();
  same("dual quaternions, texture buffer");
  gpuMapper->SetPaletteStorageToUniforms();
  same("dual quaternions, uniforms");
  skinning->SetMethodToLinear();
  gpuMapper->SetMethodToLinear();
  same("linear, uniforms");
  if (gpuMapper->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::UNIFORMS)
  {
    std::printf("FAIL: storage %d\n", gpuMapper->GetPaletteStorageInUse());
    ok = false;
  }
  // Dual-quaternion bounds of rigid and of stretched poses (4 influences per vertex) contain
  // the CPU filter's mesh.
  skinning->SetMethodToDualQuaternion();
  gpuMapper->SetMethodToDualQuaternion();
  for (int stretched = 0; stretched < 2; ++stretched)
  {
    armature::example::PoseTentacle(skeleton, shape, 9.0, 4.0, stretched ? 5 : 0, 1.3);
    window->Render();
    skinning->Update();
    gpuMapper->GetBounds(gpuBounds);
    skinning->GetPolyDataOutput()->GetBounds(cpuBounds);
    std::printf("dual quaternions, %s: GPU bounds [%g %g] [%g %g] [%g %g], CPU mesh [%g %g] "
                "[%g %g] [%g %g]\n",
      stretched ? "stretched" : "rigid",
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
      std::printf("FAIL: the dual-quaternion bounds miss part of the mesh\n");
      ok = false;
    }
  }
  if (errors.Errors != 0)
  {
    std::printf("FAIL: %d errors\n", errors.Errors);
    ok = false;
  }
  return ok ? 0 : 1;
}
