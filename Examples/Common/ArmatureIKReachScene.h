// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The IK reach scene, shared by the armature-ik-reach example and the TestIKReach image
// test: the sample arm following a target that circles in front of it, one viewport per IK
// solver. Header-only: example code, not library API.
#ifndef ArmatureIKReachScene_h
#define ArmatureIKReachScene_h

#include "ArmatureSampleArm.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkGlyph3D.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkInverseKinematicsBase.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinningFilter.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace armature
{
namespace example
{

/// One point moving on a tilted ellipse in front of the arm, period 4 s. A time-aware
/// source: it publishes TIME_RANGE and answers any UPDATE_TIME_STEP, so everything
/// downstream (IK, skinning, mappers) follows the pipeline's time.
class EllipseTarget : public vtkPolyDataAlgorithm
{
public:
  static EllipseTarget* New() { VTK_STANDARD_NEW_BODY(EllipseTarget); }
  vtkTypeMacro(EllipseTarget, vtkPolyDataAlgorithm);

  static constexpr double Period = 4.0;

  static void Position(double t, double p[3])
  {
    const double a = 2.0 * M_PI * t / Period;
    p[0] = 3.0 + 2.5 * std::cos(a);
    p[1] = 2.0 + 1.5 * std::sin(a);
    p[2] = 1.0 * std::sin(2.0 * a);
  }

protected:
  EllipseTarget() { this->SetNumberOfInputPorts(0); }

  int RequestInformation(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* out) override
  {
    const double range[2] = { 0.0, Period };
    out->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : 0.0;
    double p[3];
    Position(t, p);
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(p);
    vtkNew<vtkCellArray> verts;
    const vtkIdType id = 0;
    verts->InsertNextCell(1, &id);
    vtkPolyData* output = vtkPolyData::GetData(out);
    output->SetPoints(points);
    output->SetVerts(verts);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    return 1;
  }
};

/// Column `column` of three in the window: an IK solver's arm, its skin, the target and the
/// target's path, and (unless `caption` is null) a caption that reports each solve.
inline void AddSolver(vtkRenderWindow* window,
  vtkInverseKinematicsBase* ik,
  vtkAlgorithm* target,
  const char* caption,
  int column)
{
  // The arm starts each solve from the same pose, the elbow bent 20 degrees, which gives all
  // three solvers the same bend plane to start from (a straight arm has none).
  auto arm = armature::example::MakeArmSkeleton();
  arm->SetJointRotation("forearm", 20, 0, 0, 1);
  ik->SetInputConnection(arm->GetOutputPort());
  ik->SetTargetConnection(target->GetOutputPort());
  ik->SetTolerance(1e-3);

  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(armature::example::MakeArmMesh(true));
  skinning->SetSkeletonConnection(ik->GetOutputPort());
  vtkNew<vtkPolyDataMapper> skinMapper;
  skinMapper->SetInputConnection(skinning->GetOutputPort());
  skinMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> skin;
  skin->SetMapper(skinMapper);
  skin->GetProperty()->SetColor(0.95, 0.75, 0.6);
  skin->GetProperty()->SetOpacity(0.45);
  skin->GetProperty()->BackfaceCullingOn();

  vtkNew<vtkSkeletonRepresentation> bones;
  bones->SetInputConnection(ik->GetOutputPort());
  bones->GetGlyphFilter()->SetLeafBoneLength(armature::example::ArmLeafBoneLength);

  // The target: a red ball on the moving point, and its whole path as a thin line.
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(0.25);
  vtkNew<vtkGlyph3D> glyph;
  glyph->SetInputConnection(target->GetOutputPort());
  glyph->SetSourceConnection(ball->GetOutputPort());
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(glyph->GetOutputPort());
  vtkNew<vtkActor> ballActor;
  ballActor->SetMapper(ballMapper);
  ballActor->GetProperty()->SetColor(0.9, 0.15, 0.1);
  vtkNew<vtkPolyData> path;
  vtkNew<vtkPoints> pathPoints;
  vtkNew<vtkCellArray> pathLine;
  pathLine->InsertNextCell(121);
  for (int i = 0; i <= 120; ++i)
  {
    double p[3];
    EllipseTarget::Position(EllipseTarget::Period * i / 120.0, p);
    pathLine->InsertCellPoint(pathPoints->InsertNextPoint(p));
  }
  path->SetPoints(pathPoints);
  path->SetLines(pathLine);
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputData(path);
  vtkNew<vtkActor> pathActor;
  pathActor->SetMapper(pathMapper);
  pathActor->GetProperty()->SetColor(0.9, 0.5, 0.4);

  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(column / 3.0, 0, (column + 1) / 3.0, 1);
  renderer->SetBackground(0.32, 0.34, 0.38);
  renderer->SetBackground2(0.12, 0.13, 0.15);
  renderer->GradientBackgroundOn();
  renderer->AddActor(skin);
  renderer->AddViewProp(bones);
  renderer->AddActor(ballActor);
  renderer->AddActor(pathActor);
  // The caption reports each solve: iterations used and the distance left to the target.
  if (caption)
  {
    vtkNew<vtkTextActor> text;
    text->SetInput(caption);
    text->GetTextProperty()->SetFontSize(14);
    text->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    text->SetPosition(10, 10);
    renderer->AddViewProp(text);
    struct Report
    {
      vtkInverseKinematicsBase* IK;
      vtkTextActor* Text;
      std::string Name;
    };
    auto* report = new Report{ ik, text, caption };
    vtkNew<vtkCallbackCommand> onSolved;
    onSolved->SetClientData(report);
    onSolved->SetClientDataDeleteCallback([](void* data) { delete static_cast<Report*>(data); });
    onSolved->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*)
      {
        auto* r = static_cast<Report*>(data);
        char line[128];
        std::snprintf(line,
          sizeof(line),
          "%s\n%d iteration%s, %.0e off",
          r->Name.c_str(),
          r->IK->GetIterations(),
          r->IK->GetIterations() == 1 ? "" : "s",
          r->IK->GetDistance());
        r->Text->SetInput(line);
      });
    ik->AddObserver(vtkCommand::EndEvent, onSolved);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(3.0, 1.5, 0);
  camera->SetPosition(-1.0, -3.0, 20);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange(-2, 9, -3, 6, -3, 3);
  window->AddRenderer(renderer);
}

} // namespace example
} // namespace armature

#endif
