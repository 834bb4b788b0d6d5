// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Synthetic characters with hundreds of joints on the GPU against the CPU filter: left, a
// 200-joint tentacle curled into a helix (4 influences, linear blending); right, a 300-joint one
// (6 influences in JOINTS_0 with 4 components and JOINTS_1 with 2, dual quaternions, every 10th
// joint also scaled by 1.45 across the chain, so the two-phase scale/shear path runs). Asserts:
// the 200-joint palette in uniforms and in the texture buffer both give the CPU image within
// the regression threshold; the 300-joint palette goes to the texture buffer by itself
// (AUTOMATIC) and gives the CPU image; the pose changes the picture (the rest skeleton gives
// another one); the bounds contain the CPU-skinned meshes; no errors. Baseline: the GPU image.
#include "ArmatureGPUSkinningTest.h"

#include "../../../Examples/Common/ArmatureSyntheticCharacter.h"

#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstdio>

namespace
{

struct Character
{
  armature::example::TentacleShape Shape;
  vtkSmartPointer<vtkSkeletonBuilder> Skeleton;
  vtkSmartPointer<vtkSkeletonBuilder> Rest;
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkNew<vtkSkinningFilter> Skinning;
  vtkNew<vtkPolyDataMapper> CPUMapper;
  vtkNew<vtkSkinnedPolyDataMapper> GPUMapper;
  vtkNew<vtkActor> CPU;
  vtkNew<vtkActor> GPU;
  vtkNew<vtkRenderer> Renderer;

  Character(int joints,
    int influences,
    bool dualQuaternion,
    double curlZ,
    double curlY,
    int stretchEvery,
    double stretch)
  {
    this->Shape.Joints = joints;
    this->Shape.JointLength = 0.5;
    this->Shape.Radius = 1.1;
    this->Shape.RingsPerJoint = 3;
    this->Shape.Sides = 24;
    this->Shape.Influences = influences;
    this->Skeleton = armature::example::MakeTentacleSkeleton(this->Shape);
    armature::example::PoseTentacle(
      this->Skeleton, this->Shape, curlZ, curlY, stretchEvery, stretch);
    this->Rest = armature::example::MakeTentacleSkeleton(this->Shape);
    this->Mesh = armature::example::MakeTentacleMesh(this->Shape);
    this->Skinning->SetInputData(this->Mesh);
    this->Skinning->SetSkeletonConnection(this->Skeleton->GetOutputPort());
    this->Skinning->SetMethod(
      dualQuaternion ? vtkSkinningFilter::DUAL_QUATERNION : vtkSkinningFilter::LINEAR);
    this->CPUMapper->SetInputConnection(this->Skinning->GetOutputPort());
    this->CPUMapper->ScalarVisibilityOff();
    this->GPUMapper->SetInputData(this->Mesh);
    this->GPUMapper->SetSkeletonConnection(this->Skeleton->GetOutputPort());
    this->GPUMapper->SetMethod(dualQuaternion ? vtkSkinnedPolyDataMapper::DUAL_QUATERNION
                                              : vtkSkinnedPolyDataMapper::LINEAR);
    this->GPUMapper->ScalarVisibilityOff();
    this->CPU->SetMapper(this->CPUMapper);
    this->GPU->SetMapper(this->GPUMapper);
    this->CPU->GetProperty()->SetColor(0.55, 0.75, 0.95);
    this->CPU->GetProperty()->SetSpecular(0.3);
    this->CPU->GetProperty()->SetSpecularPower(20);
    this->GPU->SetProperty(this->CPU->GetProperty());
    this->Renderer->SetBackground(0.18, 0.2, 0.24);
    this->Renderer->AddActor(this->CPU);
    this->Renderer->AddActor(this->GPU);
  }

  // The camera on the CPU-skinned mesh, looking down -z.
  void Frame()
  {
    this->Skinning->Update();
    double b[6];
    this->Skinning->GetPolyDataOutput()->GetBounds(b);
    this->Renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    this->Renderer->GetActiveCamera()->SetPosition(0.2, 1.0, 0.6);
    this->Renderer->GetActiveCamera()->SetViewUp(0, 0, -1);
    this->Renderer->ResetCamera(b);
  }

  bool CheckBounds(const char* what)
  {
    double gpu[6], cpu[6];
    this->GPUMapper->GetBounds(gpu);
    this->Skinning->GetPolyDataOutput()->GetBounds(cpu);
    std::printf("%s: GPU bounds [%g %g] [%g %g] [%g %g], CPU mesh [%g %g] [%g %g] [%g %g]\n",
      what,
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
      cpu[5]);
    if (!armature_test::Contains(gpu, cpu, 1e-4))
    {
      std::printf("FAIL: %s: the mapper's bounds miss part of the skinned mesh\n", what);
      return false;
    }
    return true;
  }
};

} // namespace

int TestSkinnedPolyDataMapperManyJoints(int argc, char* argv[])
{
  vtkNew<vtkRenderWindow> window;
  window->SetSize(640, 320);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  Character left(200, 4, false, 1.6, 0.8, 0, 1.0);
  Character right(300, 6, true, 1.1, 0.6, 10, 1.45);
  left.Renderer->SetViewport(0, 0, 0.5, 1);
  right.Renderer->SetViewport(0.5, 0, 1, 1);
  window->AddRenderer(left.Renderer);
  window->AddRenderer(right.Renderer);
  left.Frame();
  right.Frame();

  armature_test::ErrorCounter errors;
  for (vtkObject* o : { static_cast<vtkObject*>(left.GPUMapper),
         static_cast<vtkObject*>(right.GPUMapper),
         static_cast<vtkObject*>(left.Skinning),
         static_cast<vtkObject*>(right.Skinning) })
  {
    errors.Watch(o);
  }
  armature_test::Comparison comparison;
  comparison.CPU = { left.CPU, right.CPU };
  comparison.GPU = { left.GPU, right.GPU };

  bool ok = true;
  left.GPUMapper->SetPaletteStorageToUniforms();
  if (!(comparison.Error(window, "200 joints in uniforms, 300 joints automatic") <=
        armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU images differ from the CPU images (uniform palette)\n");
    ok = false;
  }
  if (left.GPUMapper->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::UNIFORMS ||
    right.GPUMapper->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::TEXTURE_BUFFER ||
    left.GPUMapper->GetNumberOfJoints() != 200 || right.GPUMapper->GetNumberOfJoints() != 300)
  {
    std::printf("FAIL: storage %d and %d for %lld and %lld joints (expected uniforms for 200, "
                "the texture buffer for 300)\n",
      left.GPUMapper->GetPaletteStorageInUse(),
      right.GPUMapper->GetPaletteStorageInUse(),
      static_cast<long long>(left.GPUMapper->GetNumberOfJoints()),
      static_cast<long long>(right.GPUMapper->GetNumberOfJoints()));
    ok = false;
  }
  left.GPUMapper->SetPaletteStorageToTextureBuffer();
  if (!(comparison.Error(window, "200 joints in the texture buffer, 300 joints automatic") <=
        armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU images differ from the CPU images (texture palette)\n");
    ok = false;
  }
  if (left.GPUMapper->GetPaletteStorageInUse() != vtkSkinnedPolyDataMapper::TEXTURE_BUFFER)
  {
    std::printf("FAIL: TEXTURE_BUFFER was not used\n");
    ok = false;
  }
  ok = left.CheckBounds("200 joints") && ok;
  ok = right.CheckBounds("300 joints") && ok;

  // The pose matters: the rest skeletons give another picture.
  vtkSmartPointer<vtkImageData> posed = armature_test::Snapshot(window);
  left.GPUMapper->SetSkeletonConnection(left.Rest->GetOutputPort());
  right.GPUMapper->SetSkeletonConnection(right.Rest->GetOutputPort());
  vtkSmartPointer<vtkImageData> rest = armature_test::Snapshot(window);
  const double poseError = armature_test::ImageError(posed, rest);
  std::printf("posed versus rest image error %g\n", poseError);
  if (!(poseError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU pose does not change the picture\n");
    ok = false;
  }
  left.GPUMapper->SetSkeletonConnection(left.Skeleton->GetOutputPort());
  right.GPUMapper->SetSkeletonConnection(right.Skeleton->GetOutputPort());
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
