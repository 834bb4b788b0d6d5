// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A node-animated rigid model (a robot arm: base, shoulder, upper arm, forearm and a gripper,
// boxes on nodes without a skin, like the Khronos box_animated sample) written as glTF here,
// read by vtkGLTFCharacterReader and drawn at two times (columns): skinned on the CPU by
// vtkSkinningFilter and on the GPU by vtkSkinnedPolyDataMapper (the blocks merged into one
// bind-pose polydata). The rigid blocks go through the same pipeline as skinned ones, weight 1
// to their node's joint. Asserts the GPU image equals the CPU image within the regression
// threshold, the pose changes the picture, no errors; then the baseline of the GPU image.
#include "ArmatureGPUSkinningTest.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "../../../Filters/Testing/Cxx/GLTFTestWriter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTestUtilities.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

/// An axis-aligned box from `lo` to `hi` as 24 vertices (4 per face, outward normals) and 12
/// counter-clockwise triangles; appended to `w`, returns the primitive's JSON.
std::string Box(armature_test::GLTFTestWriter& w, const float lo[3], const float hi[3])
{
  std::vector<float> p, n;
  std::vector<std::uint16_t> index;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const std::uint16_t base = static_cast<std::uint16_t>(p.size() / 3);
      const float corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
      for (const auto& c : corners)
      {
        float q[3];
        q[axis] = side ? hi[axis] : lo[axis];
        q[u] = c[0] ? hi[u] : lo[u];
        q[v] = c[1] ? hi[v] : lo[v];
        p.insert(p.end(), q, q + 3);
        float normal[3] = { 0, 0, 0 };
        normal[axis] = side ? 1.0f : -1.0f;
        n.insert(n.end(), normal, normal + 3);
      }
      // (u, v) is right-handed about +axis: counter-clockwise seen from +axis.
      const std::uint16_t ccw[6] = { 0, 1, 2, 0, 2, 3 }, cw[6] = { 0, 2, 1, 0, 3, 2 };
      for (const std::uint16_t k : side ? ccw : cw)
      {
        index.push_back(static_cast<std::uint16_t>(base + k));
      }
    }
  }
  using armature_test::GLTF_FLOAT;
  const int pa = w.Add(p, GLTF_FLOAT, "VEC3", false, true);
  const int na = w.Add(n, GLTF_FLOAT, "VEC3");
  const int ia = w.Add(index, armature_test::GLTF_UNSIGNED_SHORT, "SCALAR");
  return "{\"attributes\": {\"POSITION\": " + std::to_string(pa) +
    ", \"NORMAL\": " + std::to_string(na) + "}, \"indices\": " + std::to_string(ia) + "}";
}

armature_test::GLTFTestWriter RobotArm()
{
  armature_test::GLTFTestWriter w;
  const float baseLo[3] = { -0.8f, 0, -0.8f }, baseHi[3] = { 0.8f, 0.3f, 0.8f };
  const float segLo[3] = { -0.15f, 0, -0.15f }, segHi[3] = { 0.15f, 1.2f, 0.15f };
  const float jawLo[3] = { -0.05f, 0, -0.1f }, jawHi[3] = { 0.05f, 0.4f, 0.1f };
  const std::string base = Box(w, baseLo, baseHi);
  const std::string segment = Box(w, segLo, segHi);
  const std::string jaw = Box(w, jawLo, jawHi);
  w.Meshes = "{\"name\": \"base\", \"primitives\": [" + base +
    "]}, {\"name\": \"segment\", \"primitives\": [" + segment +
    "]}, {\"name\": \"jaw\", \"primitives\": [" + jaw + "]}";
  // Base -> Turntable (yaw) -> UpperArm (pitch) -> ForeArm (pitch) -> two jaws (one mesh).
  w.Nodes = "{\"name\": \"Base\", \"mesh\": 0, \"children\": [1]},"
            "{\"name\": \"Turntable\", \"translation\": [0, 0.3, 0], \"children\": [2]},"
            "{\"name\": \"UpperArm\", \"mesh\": 1, \"children\": [3]},"
            "{\"name\": \"ForeArm\", \"translation\": [0, 1.2, 0], \"mesh\": 1,"
            " \"children\": [4, 5]},"
            "{\"name\": \"JawL\", \"translation\": [-0.1, 1.2, 0], \"mesh\": 2},"
            "{\"name\": \"JawR\", \"translation\": [0.1, 1.2, 0], \"mesh\": 2}";
  using armature_test::GLTF_FLOAT;
  const int times = w.Add(std::vector<float>{ 0, 1, 2 }, GLTF_FLOAT, "SCALAR", false, true);
  const int yaw = w.Add(
    std::vector<float>{ 0, 0, 0, 1, 0, 0.3826834f, 0, 0.9238795f, 0, 0.7071068f, 0, 0.7071068f },
    GLTF_FLOAT,
    "VEC4");
  const int shoulder = w.Add(
    std::vector<float>{
      0, 0, 0.1305262f, 0.9914449f, 0, 0, -0.3826834f, 0.9238795f, 0, 0, -0.2588190f, 0.9659258f },
    GLTF_FLOAT,
    "VEC4");
  const int elbow = w.Add(
    std::vector<float>{
      0, 0, 0.2588190f, 0.9659258f, 0, 0, 0.7071068f, 0.7071068f, 0, 0, 0.5f, 0.8660254f },
    GLTF_FLOAT,
    "VEC4");
  const int openL = w.Add(
    std::vector<float>{ -0.1f, 1.2f, 0, -0.25f, 1.2f, 0, -0.05f, 1.2f, 0 }, GLTF_FLOAT, "VEC3");
  const int openR =
    w.Add(std::vector<float>{ 0.1f, 1.2f, 0, 0.25f, 1.2f, 0, 0.05f, 1.2f, 0 }, GLTF_FLOAT, "VEC3");
  auto s = [](int i) { return std::to_string(i); };
  auto sampler = [&](int output)
  { return "{\"input\": " + s(times) + ", \"output\": " + s(output) + "}"; };
  w.Animations = "{\"name\": \"reach\", \"channels\": ["
                 "{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}},"
                 "{\"sampler\": 1, \"target\": {\"node\": 2, \"path\": \"rotation\"}},"
                 "{\"sampler\": 2, \"target\": {\"node\": 3, \"path\": \"rotation\"}},"
                 "{\"sampler\": 3, \"target\": {\"node\": 4, \"path\": \"translation\"}},"
                 "{\"sampler\": 4, \"target\": {\"node\": 5, \"path\": \"translation\"}}],"
                 " \"samplers\": [" +
    sampler(yaw) + ", " + sampler(shoulder) + ", " + sampler(elbow) + ", " + sampler(openL) + ", " +
    sampler(openR) + "]}";
  return w;
}

} // namespace

int TestGLTFRigidMechanism(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string file = std::string(temp) + "/robot_arm.gltf";
  if (!RobotArm().Write(file))
  {
    std::printf("FAIL: cannot write %s\n", file.c_str());
    return 1;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 400);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[2] = { 0.4, 1.7 };
  armature_test::Comparison comparison;
  armature_test::ErrorCounter errors;
  std::vector<vtkSmartPointer<vtkObject>> keep;
  std::vector<vtkRenderer*> renderers;
  vtkSmartPointer<vtkCamera> camera;
  bool ok = true;
  for (int i = 0; i < 2; ++i)
  {
    auto reader = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    reader->SetFileName(file.c_str());
    errors.Watch(reader);
    reader->Update(0);
    if (reader->GetNumberOfPrimitives() != 5 || !reader->GetPrimitiveIsRigid(4))
    {
      std::printf("FAIL: expected 5 rigid blocks, got %d\n", reader->GetNumberOfPrimitives());
      return 1;
    }
    // The GPU mapper draws one polydata: the bind-pose blocks merged (influences kept).
    vtkNew<vtkCompositeDataGeometryFilter> merge;
    merge->SetInputData(reader->GetOutputDataObject(0));
    merge->Update();
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(merge->GetOutput());
    auto skinning = vtkSmartPointer<vtkSkinningFilter>::New();
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(reader->GetOutputPort(1));
    errors.Watch(skinning);
    auto cpuMapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
    cpuMapper->SetInputConnection(skinning->GetOutputPort());
    cpuMapper->ScalarVisibilityOff();
    auto gpuMapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
    gpuMapper->SetInputData(mesh);
    gpuMapper->SetSkeletonConnection(reader->GetOutputPort(1));
    gpuMapper->ScalarVisibilityOff();
    errors.Watch(gpuMapper);
    auto cpu = vtkSmartPointer<vtkActor>::New();
    cpu->SetMapper(cpuMapper);
    cpu->GetProperty()->SetColor(0.55, 0.7, 0.85);
    cpu->GetProperty()->SetSpecular(0.25);
    cpu->GetProperty()->SetSpecularPower(20);
    auto gpu = vtkSmartPointer<vtkActor>::New();
    gpu->SetMapper(gpuMapper);
    gpu->SetProperty(cpu->GetProperty());

    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(0.5 * i, 0, 0.5 * (i + 1), 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->AddActor(cpu);
    renderer->AddActor(gpu);
    if (!camera)
    {
      // One camera for both: bounds of both poses.
      double bounds[6], other[6];
      skinning->UpdateTimeStep(times[0]);
      vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
      skinning->UpdateTimeStep(times[1]);
      vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(other);
      for (int k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], other[2 * k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], other[2 * k + 1]);
      }
      vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.9);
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
    renderers.push_back(renderer);
    keep.insert(keep.end(), { reader, skinning, cpuMapper, gpuMapper, cpu, gpu, renderer, mesh });
  }
  window->Render();
  for (vtkRenderer* r : renderers)
  {
    r->ResetCameraClippingRange();
  }
  if (!(comparison.Error(window, "robot arm") <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU-skinned rigid blocks differ from the CPU-skinned ones\n");
    ok = false;
  }
  vtkSmartPointer<vtkImageData> posed = armature_test::Snapshot(window);
  for (vtkRenderer* r : renderers)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(r, 1.0);
  }
  vtkSmartPointer<vtkImageData> other = armature_test::Snapshot(window);
  const double poseError = armature_test::ImageError(posed, other);
  std::printf("t = 0.4 / 1.7 versus t = 1 image error %g\n", poseError);
  if (!(poseError > armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the rigid blocks do not follow time\n");
    ok = false;
  }
  for (std::size_t k = 0; k < renderers.size(); ++k)
  {
    vtkSkeletonAnimationPlayer::SetRendererTime(renderers[k], times[k]);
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
