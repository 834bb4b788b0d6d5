// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkSkinnedPolyDataMapper: each case renders without crashing, reports one error
// (or more) on the mapper whose message names the problem, and draws nothing (the window stays
// the background colour). Cases: no skeleton connected, a mesh without weights, WEIGHTS_0
// without JOINTS_0, a joint index out of range, a NaN weight, more than 8 influences (a third
// set; a set of 5 components), an invalid skeleton (a cycle), a palette forced into uniforms
// that does not fit. Then a valid mesh with an all-zero-weight vertex draws, warns and counts it,
// and vtkSkeletonAnimationPlayer finds a clip's time through the mapper's skeleton port.
#include "ArmatureGPUSkinningTest.h"

#include "../../../Examples/Common/ArmatureSampleArm.h"
#include "../../../Examples/Common/ArmatureSyntheticCharacter.h"

#include "vtkSkeletonAnimationPlayer.h"

#include "vtkSkinnedPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

namespace
{

struct Messages
{
  std::string Errors;
  int ErrorCount = 0;
  std::string Warnings;
  vtkNew<vtkCallbackCommand> OnError;
  vtkNew<vtkCallbackCommand> OnWarning;
  Messages()
  {
    this->OnError->SetClientData(this);
    this->OnError->SetCallback(
      [](vtkObject*, unsigned long, void* data, void* message)
      {
        auto* self = static_cast<Messages*>(data);
        ++self->ErrorCount;
        self->Errors += static_cast<const char*>(message);
      });
    this->OnWarning->SetClientData(this);
    this->OnWarning->SetCallback([](vtkObject*, unsigned long, void* data, void* message)
      { static_cast<Messages*>(data)->Warnings += static_cast<const char*>(message); });
  }
};

// Any pixel not of the background?
bool DrewSomething(vtkRenderWindow* window)
{
  vtkSmartPointer<vtkImageData> image = armature_test::Snapshot(window);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  const vtkIdType n = image->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (pixels[3 * i] != 0 || pixels[3 * i + 1] != 0 || pixels[3 * i + 2] != 0)
    {
      return true;
    }
  }
  return false;
}

} // namespace

int TestSkinnedPolyDataMapperErrors(int, char*[])
{
  armature::example::TentacleShape shape;
  shape.Joints = 8;
  shape.Sides = 8;
  shape.RingsPerJoint = 2;
  vtkSmartPointer<vtkSkeletonBuilder> skeleton = armature::example::MakeTentacleSkeleton(shape);
  armature::example::PoseTentacle(skeleton, shape, 10, 0);
  vtkSmartPointer<vtkPolyData> good = armature::example::MakeTentacleMesh(shape);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(120, 90);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->SetPosition(4, 0, 20);
  renderer->GetActiveCamera()->SetFocalPoint(4, 0, 0);
  renderer->ResetCameraClippingRange(-10, 10, -10, 10, -10, 10);

  int failures = 0;
  // Runs one case on a fresh mapper: `setup` prepares it; `expected` must appear in the errors.
  auto check = [&](const char* name,
                 const std::function<void(vtkSkinnedPolyDataMapper*)>& setup,
                 const char* expected)
  {
    vtkNew<vtkSkinnedPolyDataMapper> mapper;
    Messages messages;
    mapper->AddObserver(vtkCommand::ErrorEvent, messages.OnError);
    mapper->AddObserver(vtkCommand::WarningEvent, messages.OnWarning);
    setup(mapper);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    const bool drew = DrewSomething(window);
    renderer->RemoveActor(actor);
    // (Not the raw text: the test driver fails on any "ERROR: " in the output.)
    const std::size_t at = messages.Errors.find("): ");
    const std::string first = at == std::string::npos
      ? std::string()
      : messages.Errors.substr(at + 3, messages.Errors.find('\n', at) - at - 3);
    std::printf("%s: %d error(s), the first: %s\n", name, messages.ErrorCount, first.c_str());
    if (messages.ErrorCount == 0 || messages.Errors.find(expected) == std::string::npos)
    {
      std::printf("FAIL: %s: expected an error containing '%s'\n", name, expected);
      ++failures;
    }
    if (drew)
    {
      std::printf("FAIL: %s: something was drawn\n", name);
      ++failures;
    }
  };
  auto copy = [&](const std::function<void(vtkPolyData*)>& edit)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(good);
    edit(mesh);
    return mesh;
  };

  check(
    "no skeleton",
    [&](vtkSkinnedPolyDataMapper* m) { m->SetInputData(good); },
    "no skeleton: connect one to port 1");
  check(
    "no weights",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          p->GetPointData()->RemoveArray("JOINTS_0");
          p->GetPointData()->RemoveArray("WEIGHTS_0");
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "the mesh has no JOINTS_0/WEIGHTS_0 point arrays");
  check(
    "weights without joints",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy([](vtkPolyData* p) { p->GetPointData()->RemoveArray("JOINTS_0"); }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "the mesh has WEIGHTS_0 but no JOINTS_0 point array");
  check(
    "joint out of range",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          auto* j = vtkUnsignedShortArray::SafeDownCast(p->GetPointData()->GetArray("JOINTS_0"));
          auto* w = vtkFloatArray::SafeDownCast(p->GetPointData()->GetArray("WEIGHTS_0"));
          j->SetTypedComponent(5, 0, 8);
          w->SetTypedComponent(5, 0, 0.5f);
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "vertex 5");
  check(
    "NaN weight",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          auto* w = vtkFloatArray::SafeDownCast(p->GetPointData()->GetArray("WEIGHTS_0"));
          w->SetTypedComponent(7, 1, std::numeric_limits<float>::quiet_NaN());
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "vertex 7");
  check(
    "three influence sets",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          for (int s = 1; s < 3; ++s)
          {
            vtkNew<vtkUnsignedShortArray> j;
            j->DeepCopy(p->GetPointData()->GetArray("JOINTS_0"));
            j->SetName(("JOINTS_" + std::to_string(s)).c_str());
            vtkNew<vtkFloatArray> w;
            w->DeepCopy(p->GetPointData()->GetArray("WEIGHTS_0"));
            w->SetName(("WEIGHTS_" + std::to_string(s)).c_str());
            p->GetPointData()->AddArray(j);
            p->GetPointData()->AddArray(w);
          }
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "12 influences per vertex in 3 sets");
  check(
    "five components",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          const vtkIdType n = p->GetNumberOfPoints();
          vtkNew<vtkUnsignedCharArray> j;
          j->SetName("JOINTS_0");
          j->SetNumberOfComponents(5);
          j->SetNumberOfTuples(n);
          j->FillValue(0);
          vtkNew<vtkFloatArray> w;
          w->SetName("WEIGHTS_0");
          w->SetNumberOfComponents(5);
          w->SetNumberOfTuples(n);
          w->FillValue(0.2f);
          p->GetPointData()->AddArray(j);
          p->GetPointData()->AddArray(w);
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "the GPU skins at most 8");
  check(
    "morph targets",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          vtkNew<vtkFloatArray> d;
          d->SetName("MorphPosition_0");
          d->SetNumberOfComponents(3);
          d->SetNumberOfTuples(p->GetNumberOfPoints());
          d->FillValue(0.1f);
          p->GetPointData()->AddArray(d);
          vtkNew<vtkFloatArray> weights;
          weights->SetName("MorphWeights");
          weights->InsertNextValue(0.5f);
          p->GetFieldData()->AddArray(weights);
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "the GPU mapper does not apply morph targets");
  check(
    "a mesh that is already posed",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      m->SetInputData(copy(
        [](vtkPolyData* p)
        {
          vtkNew<vtkDoubleArray> marker;
          marker->SetName("SkinnedAtTime");
          marker->InsertNextValue(0.5);
          p->GetFieldData()->AddArray(marker);
        }));
      m->SetSkeletonConnection(skeleton->GetOutputPort());
    },
    "is already posed (SkinnedAtTime");
  check(
    "cyclic skeleton",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      skeleton->Update();
      auto bad = vtkSmartPointer<vtkPolyData>::New();
      bad->DeepCopy(skeleton->GetOutput());
      vtkDataArray* parents = bad->GetPointData()->GetArray("JointParent");
      parents->SetComponent(0, 0, 3);
      m->SetInputData(good);
      m->SetSkeletonData(bad);
    },
    "invalid skeleton");
  check(
    "palette too large for uniforms",
    [&](vtkSkinnedPolyDataMapper* m)
    {
      armature::example::TentacleShape big = shape;
      big.Joints = 1200; // 1200 joints x 8 vectors: past any vertex uniform limit
      big.RingsPerJoint = 1;
      big.Sides = 3;
      vtkSmartPointer<vtkSkeletonBuilder> chain = armature::example::MakeTentacleSkeleton(big);
      chain->Update();
      auto data = vtkSmartPointer<vtkPolyData>::New();
      data->DeepCopy(chain->GetOutput());
      m->SetInputData(armature::example::MakeTentacleMesh(big));
      m->SetSkeletonData(data);
      m->SetMethodToDualQuaternion();
      m->SetPaletteStorageToUniforms();
    },
    "uniform vectors");

  // A valid mesh with one unweighted vertex: drawn, one warning, counted.
  {
    vtkNew<vtkSkinnedPolyDataMapper> mapper;
    Messages messages;
    mapper->AddObserver(vtkCommand::ErrorEvent, messages.OnError);
    mapper->AddObserver(vtkCommand::WarningEvent, messages.OnWarning);
    mapper->SetInputData(copy(
      [](vtkPolyData* p)
      {
        auto* w = vtkFloatArray::SafeDownCast(p->GetPointData()->GetArray("WEIGHTS_0"));
        for (int c = 0; c < 4; ++c)
        {
          w->SetTypedComponent(3, c, 0.0f);
        }
      }));
    mapper->SetSkeletonConnection(skeleton->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    const bool drew = DrewSomething(window);
    renderer->RemoveActor(actor);
    std::printf("zero weights: %d errors, %s warning, %lld counted\n",
      messages.ErrorCount,
      messages.Warnings.find("all-zero weights") == std::string::npos ? "no" : "the",
      static_cast<long long>(mapper->GetNumberOfZeroWeightVertices()));
    if (messages.ErrorCount != 0 || !drew || mapper->GetNumberOfZeroWeightVertices() != 1 ||
      messages.Warnings.find("all-zero weights") == std::string::npos)
    {
      std::printf("FAIL: a valid mesh with an unweighted vertex\n");
      ++failures;
    }
  }

  // A window with only a GPU-skinned arm: the player finds the clip's time through the mapper's
  // skeleton port (the mesh port has no time).
  {
    vtkSmartPointer<vtkSkeletonBuilder> arm = armature::example::MakeArmSkeleton();
    vtkSmartPointer<vtkKeyframeAnimation> wave =
      armature::example::MakeArmAnimation(arm->GetOutputPort());
    vtkNew<vtkSkinnedPolyDataMapper> mapper;
    mapper->SetInputData(armature::example::MakeArmMesh(true));
    mapper->SetSkeletonConnection(wave->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkNew<vtkRenderWindow> armWindow;
    armWindow->SetSize(64, 48);
    vtkNew<vtkRenderer> armRenderer;
    armRenderer->AddActor(actor);
    armWindow->AddRenderer(armRenderer);
    vtkNew<vtkSkeletonAnimationPlayer> player;
    player->SetRenderWindow(armWindow);
    const bool animated = player->UpdateTimeInformation();
    double range[2];
    player->GetTimeRange(range);
    std::printf("player through the skeleton port: animated %d, range [%g, %g]\n",
      animated,
      range[0],
      range[1]);
    if (!animated || range[0] != 0.0 || range[1] != 2.0)
    {
      std::printf("FAIL: the player did not find the clip through the skeleton port\n");
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
