// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// armature-gpu-skinning-bench: frames per second playing a large character, skinned on the CPU
// (vtkSkinningFilter -> vtkPolyDataMapper: skin, then upload the skinned points and normals
// every frame) versus in the vertex shader (vtkSkinnedPolyDataMapper: the bind pose uploaded
// once, only the joint palette per frame), off screen, in one process and one window size.
//
//   armature-gpu-skinning-bench [--vertices N] [--joints J] [--frame-count F] [--size WxH]
//                               [--method linear|dualquat] [--crowd C] [--quick]
//
// The character is the synthetic tentacle (Examples/Common/ArmatureSyntheticCharacter.h): J
// joints (default 200) playing a travelling wave, about N vertices (default 1M) with 4
// influences each. Every frame sets a new time through vtkSkeletonAnimationPlayer (so the
// skeleton is re-posed and, on the CPU path, the mesh re-skinned), renders and waits for the
// frame to complete; the first frame (uploads, shader compilation) is timed apart. A third run
// draws the bind pose with a plain vtkPolyDataMapper (no skinning at all): the renderer's own
// bound. Prints the OpenGL renderer and one line per run:
// "<path>: F frames in S s = X fps (first frame Y ms)".
//
// Then a crowd (issue 20): C characters (default 1000; --quick 16) of a 20-joint tentacle of
// about N / C vertices each, every one at its own phase of the wave, on the CPU
// (vtkSkinningFilter on a composite of C shallow copies with PoseTimeOffset ->
// vtkCompositePolyDataMapper2) and on the GPU (vtkSkinnedPolyDataMapper with C InstanceTimes,
// set anew each frame: the mesh uploaded once, the C palettes per frame), same lines.
#include "ArmatureSyntheticCharacter.h"

#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

int Usage(const char* error)
{
  std::cerr << "usage: armature-gpu-skinning-bench [--vertices N] [--joints J] [--frame-count F] "
               "[--size WxH] [--method linear|dualquat] [--quick]\n";
  if (error)
  {
    std::cerr << "armature-gpu-skinning-bench: error: " << error << "\n";
  }
  return 2;
}

// The OpenGL renderer line of the window's capabilities report.
std::string Renderer(vtkRenderWindow* window)
{
  std::istringstream report(window->ReportCapabilities());
  std::string line;
  while (std::getline(report, line))
  {
    if (line.find("OpenGL renderer string") != std::string::npos)
    {
      return line.substr(line.find(':') + 1);
    }
  }
  return " unknown";
}

struct Timing
{
  double First = 0; // s
  double Rest = 0;  // s, frames 2..F
};

Timing Play(vtkRenderWindow* window,
  vtkRenderer* renderer,
  int frames,
  double period,
  vtkDoubleArray* instanceTimes = nullptr,
  const std::vector<double>* phases = nullptr)
{
  Timing t;
  for (int f = 0; f < frames; ++f)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    const double time = period * f / frames;
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, time);
    if (instanceTimes)
    {
      for (std::size_t i = 0; i < phases->size(); ++i)
      {
        instanceTimes->SetValue(static_cast<vtkIdType>(i), time + (*phases)[i]);
      }
      instanceTimes->Modified();
    }
    window->Render();
    window->WaitForCompletion();
    const double seconds = vtkTimerLog::GetUniversalTime() - start;
    (f == 0 ? t.First : t.Rest) += seconds;
  }
  return t;
}

} // namespace

int main(int argc, char* argv[])
{
  double vertices = 1.0e6;
  int joints = 200, frames = 30, width = 800, height = 600;
  bool dualQuaternion = false;
  int crowd = 1000;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    if (a == "--quick")
    {
      vertices = 2.0e4;
      joints = 50;
      frames = 4;
      width = 200;
      height = 150;
      crowd = 16;
    }
    else if (a == "--crowd" && value)
    {
      crowd = std::atoi(argv[++i]);
    }
    else if (a == "--vertices" && value)
    {
      vertices = std::atof(argv[++i]);
    }
    else if (a == "--joints" && value)
    {
      joints = std::atoi(argv[++i]);
    }
    else if ((a == "--frame-count" || a == "--frames") && value)
    {
      if (a == "--frames")
      {
        // --frames names a folder of frames elsewhere (armature render, the examples).
        std::cerr << "armature-gpu-skinning-bench: warning: --frames N is deprecated, use "
                     "--frame-count N\n";
      }
      frames = std::atoi(argv[++i]);
    }
    else if (a == "--size" && value)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2)
      {
        return Usage("--size expects WxH");
      }
    }
    else if (a == "--method" && value)
    {
      const std::string m = argv[++i];
      if (m != "linear" && m != "dualquat")
      {
        return Usage(("--method must be linear or dualquat, not '" + m + "'").c_str());
      }
      dualQuaternion = m == "dualquat";
    }
    else
    {
      return Usage(("unknown argument '" + a + "'").c_str());
    }
  }
  if (!(vertices >= 1000) || joints < 2 || joints > 60000 || frames < 2 || width < 16 ||
    height < 16 || crowd < 1 || crowd > 100000)
  {
    return Usage(
      "need --vertices >= 1000, --joints in [2, 60000], --frame-count >= 2, --crowd in [1, 1e5]");
  }

  // About `vertices` vertices: 64 sides, rings spread over the joints.
  armature::example::TentacleShape shape;
  shape.Joints = joints;
  shape.JointLength = 0.5;
  shape.Radius = 0.4;
  shape.Sides = 64;
  shape.RingsPerJoint = std::max(1, static_cast<int>(std::lround(vertices / (64.0 * joints))));
  shape.Influences = 4;
  const double period = 2.0;
  vtkSmartPointer<vtkSkeletonBuilder> skeleton = armature::example::MakeTentacleSkeleton(shape);
  vtkSmartPointer<vtkKeyframeAnimation> clip =
    armature::example::MakeTentacleWave(skeleton->GetOutputPort(), shape, 4.0, period, 60.0);
  vtkSmartPointer<vtkPolyData> mesh = armature::example::MakeTentacleMesh(shape);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.18, 0.2, 0.24);
  window->AddRenderer(renderer);

  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(mesh);
  skinning->SetSkeletonConnection(clip->GetOutputPort());
  skinning->SetMethod(
    dualQuaternion ? vtkSkinningFilter::DUAL_QUATERNION : vtkSkinningFilter::LINEAR);
  vtkNew<vtkPolyDataMapper> cpuMapper;
  cpuMapper->SetInputConnection(skinning->GetOutputPort());
  cpuMapper->ScalarVisibilityOff();
  vtkNew<vtkSkinnedPolyDataMapper> gpuMapper;
  gpuMapper->SetInputData(mesh);
  gpuMapper->SetSkeletonConnection(clip->GetOutputPort());
  gpuMapper->SetMethod(
    dualQuaternion ? vtkSkinnedPolyDataMapper::DUAL_QUATERNION : vtkSkinnedPolyDataMapper::LINEAR);
  gpuMapper->ScalarVisibilityOff();
  vtkNew<vtkPolyDataMapper> staticMapper; // the bind pose, no skinning: the renderer's bound
  staticMapper->SetInputData(mesh);
  staticMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> cpu, gpu, still;
  cpu->SetMapper(cpuMapper);
  gpu->SetMapper(gpuMapper);
  still->SetMapper(staticMapper);
  cpu->GetProperty()->SetColor(0.55, 0.75, 0.95);
  gpu->SetProperty(cpu->GetProperty());
  still->SetProperty(cpu->GetProperty());
  renderer->AddActor(cpu);
  renderer->AddActor(gpu);
  renderer->AddActor(still);

  // One camera for both: the mesh's extent over the clip (x along the chain, the wave in y).
  const double length = shape.Joints * shape.JointLength;
  renderer->GetActiveCamera()->SetFocalPoint(0.5 * length, 0, 0);
  renderer->GetActiveCamera()->SetPosition(0.5 * length, 0, 1.1 * length);
  renderer->ResetCameraClippingRange(
    -0.2 * length, 1.2 * length, -0.8 * length, 0.8 * length, -0.8 * length, 0.8 * length);

  std::cout << "character: " << mesh->GetNumberOfPoints() << " vertices, "
            << mesh->GetNumberOfPolys() << " triangles, " << shape.Joints << " joints, "
            << shape.Influences << " influences, "
            << (dualQuaternion ? "dual quaternions" : "linear") << "; " << frames << " frames at "
            << width << "x" << height << "\n";
  gpu->SetVisibility(0);
  still->SetVisibility(0);
  window->Render();
  std::cout << "renderer:" << Renderer(window) << "\n";
  const char* names[3] = { "CPU vtkSkinningFilter",
    "GPU vtkSkinnedPolyDataMapper",
    "static bind pose, no skinning (the renderer's bound)" };
  for (int path = 0; path < 3; ++path)
  {
    cpu->SetVisibility(path == 0);
    gpu->SetVisibility(path == 1);
    still->SetVisibility(path == 2);
    const Timing t = Play(window, renderer, frames, period);
    const double fps = (frames - 1) / t.Rest;
    std::printf("%s: %d frames in %.3f s = %.2f fps (first frame %.0f ms)\n",
      names[path],
      frames - 1,
      t.Rest,
      fps,
      1000.0 * t.First);
    if (path == 1 && gpuMapper->GetNumberOfJoints() != shape.Joints)
    {
      std::cerr << "armature-gpu-skinning-bench: error: the GPU mapper did not draw\n";
      return 1;
    }
    if (path == 1 && gpuMapper->GetNumberOfMeshUploads() != 1)
    {
      std::cerr << "armature-gpu-skinning-bench: error: the GPU mapper uploaded the mesh "
                << gpuMapper->GetNumberOfMeshUploads() << " times (expected once)\n";
      return 1;
    }
  }
  cpu->SetVisibility(0);
  gpu->SetVisibility(0);
  still->SetVisibility(0);

  // The crowd: C small characters sharing one mesh, each at its own phase.
  armature::example::TentacleShape small = shape;
  small.Joints = 20;
  small.RingsPerJoint =
    std::max(1, static_cast<int>(std::lround(vertices / crowd / (64.0 * small.Joints))));
  small.JointLength = length / small.Joints;
  vtkSmartPointer<vtkSkeletonBuilder> smallSkeleton =
    armature::example::MakeTentacleSkeleton(small);
  vtkSmartPointer<vtkKeyframeAnimation> smallClip =
    armature::example::MakeTentacleWave(smallSkeleton->GetOutputPort(), small, 4.0, period, 60.0);
  vtkSmartPointer<vtkPolyData> character = armature::example::MakeTentacleMesh(small);
  std::vector<double> phases(static_cast<std::size_t>(crowd));
  vtkNew<vtkMultiBlockDataSet> blocks;
  vtkNew<vtkDoubleArray> instanceTimes;
  instanceTimes->SetNumberOfValues(crowd);
  for (int c = 0; c < crowd; ++c)
  {
    phases[c] = period * (0.618 * c - std::floor(0.618 * c));
    instanceTimes->SetValue(c, phases[c]);
    vtkNew<vtkPolyData> block;
    block->ShallowCopy(character);
    vtkNew<vtkDoubleArray> offset;
    offset->SetName(vtkSkinningFilter::GetPoseTimeOffsetArrayName());
    offset->InsertNextValue(phases[c]);
    block->GetFieldData()->AddArray(offset);
    blocks->SetBlock(static_cast<unsigned int>(c), block);
  }
  vtkNew<vtkSkinningFilter> crowdSkinning;
  crowdSkinning->SetInputData(blocks);
  crowdSkinning->SetSkeletonConnection(smallClip->GetOutputPort());
  crowdSkinning->SetMethod(skinning->GetMethod());
  vtkNew<vtkCompositePolyDataMapper2> crowdCpuMapper;
  crowdCpuMapper->SetInputConnection(crowdSkinning->GetOutputPort());
  crowdCpuMapper->ScalarVisibilityOff();
  vtkNew<vtkSkinnedPolyDataMapper> crowdGpuMapper;
  crowdGpuMapper->SetInputData(character);
  crowdGpuMapper->SetSkeletonConnection(smallClip->GetOutputPort());
  crowdGpuMapper->SetMethod(gpuMapper->GetMethod());
  crowdGpuMapper->SetInstanceTimes(instanceTimes);
  crowdGpuMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> crowdCpu, crowdGpu;
  crowdCpu->SetMapper(crowdCpuMapper);
  crowdGpu->SetMapper(crowdGpuMapper);
  crowdCpu->SetProperty(cpu->GetProperty());
  crowdGpu->SetProperty(cpu->GetProperty());
  renderer->AddActor(crowdCpu);
  renderer->AddActor(crowdGpu);
  std::cout << "crowd: " << crowd << " characters of " << character->GetNumberOfPoints()
            << " vertices, " << small.Joints << " joints each\n";
  for (int path = 0; path < 2; ++path)
  {
    crowdCpu->SetVisibility(path == 0);
    crowdGpu->SetVisibility(path == 1);
    const Timing t = Play(window,
      renderer,
      frames,
      period,
      path == 1 ? instanceTimes.Get() : nullptr,
      path == 1 ? &phases : nullptr);
    std::printf("%s (%d characters): %d frames in %.3f s = %.2f fps (first frame %.0f ms)\n",
      path == 0 ? "CPU crowd vtkSkinningFilter" : "GPU crowd vtkSkinnedPolyDataMapper",
      crowd,
      frames - 1,
      t.Rest,
      (frames - 1) / t.Rest,
      1000.0 * t.First);
  }
  if (crowdGpuMapper->GetNumberOfInstancesDrawn() != crowd ||
    crowdGpuMapper->GetNumberOfMeshUploads() != 1)
  {
    std::cerr << "armature-gpu-skinning-bench: error: the GPU crowd drew "
              << crowdGpuMapper->GetNumberOfInstancesDrawn() << " instances with "
              << crowdGpuMapper->GetNumberOfMeshUploads() << " mesh uploads (expected " << crowd
              << ", 1)\n";
    return 1;
  }
  return 0;
}
