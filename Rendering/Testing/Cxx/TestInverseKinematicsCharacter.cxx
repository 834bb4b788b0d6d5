// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: RiggedFigure.gltf (bind pose) whose left arm follows an animated target
// by IK at three times. Per viewport: vtkGLTFCharacterReader -> vtkFABRIKInverseKinematics
// (target on port 1: a point source circling in front of the left shoulder, publishing its
// own time steps) -> vtkSkinningFilter, the skin semi-transparent over the skeleton, and the
// target drawn as a small red sphere. The hand must sit on the sphere in every viewport.
#include "vtkFABRIKInverseKinematics.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
using V3 = std::array<double, 3>;
using SDDP = vtkStreamingDemandDrivenPipeline;

/// An ellipse (centre C, axes A and B) traversed once over time 0..1.
struct Ellipse
{
  V3 C{ 0, 0, 0 }, A{ 1, 0, 0 }, B{ 0, 1, 0 };
  V3 At(double t) const
  {
    const double a = 2 * 3.14159265358979323846 * t;
    const double c = std::cos(a), s = std::sin(a);
    return { C[0] + c * A[0] + s * B[0], C[1] + c * A[1] + s * B[1], C[2] + c * A[2] + s * B[2] };
  }
};

/// One point moving on the ellipse; publishes five time steps and samples any time.
class EllipseTarget : public vtkPolyDataAlgorithm
{
public:
  static EllipseTarget* New();
  vtkTypeMacro(EllipseTarget, vtkPolyDataAlgorithm);
  Ellipse Path;

protected:
  EllipseTarget() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* out) override
  {
    const double steps[5] = { 0, 0.25, 0.5, 0.75, 1 };
    const double range[2] = { 0, 1 };
    out->GetInformationObject(0)->Set(SDDP::TIME_STEPS(), steps, 5);
    out->GetInformationObject(0)->Set(SDDP::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t =
      info->Has(SDDP::UPDATE_TIME_STEP()) ? info->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const V3 p = this->Path.At(t);
    points->InsertNextPoint(p.data());
    vtkPolyData::GetData(out)->SetPoints(points);
    return 1;
  }
};
vtkStandardNewMacro(EllipseTarget);

V3 JointPosition(vtkPolyData* skeleton, const std::string& name)
{
  auto* names =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType j = 0; names && j < names->GetNumberOfValues(); ++j)
  {
    if (names->GetValue(j) == name)
    {
      double p[3];
      skeleton->GetPoint(j, p);
      return { p[0], p[1], p[2] };
    }
  }
  return { 0, 0, 0 };
}

/// One character pipeline and its props.
struct Scene
{
  vtkNew<vtkGLTFCharacterReader> Reader;
  vtkNew<EllipseTarget> Target;
  vtkNew<vtkFABRIKInverseKinematics> IK;
  vtkNew<vtkSkinningFilter> Skinning;
  vtkNew<vtkCompositePolyDataMapper2> SkinMapper;
  vtkNew<vtkActor> Skin;
  vtkNew<vtkSkeletonRepresentation> Bones;
  vtkNew<vtkSphereSource> Marker;
  vtkNew<vtkPolyDataMapper> MarkerMapper;
  vtkNew<vtkActor> MarkerActor;

  Scene(const std::string& file, const Ellipse& path, double time)
  {
    this->Reader->SetFileName(file.c_str());
    this->Reader->SetActiveClip(-1); // the bind pose: the target alone moves the arm
    this->Target->Path = path;
    this->IK->SetInputConnection(this->Reader->GetOutputPort(1));
    this->IK->SetTargetConnection(this->Target->GetOutputPort());
    this->IK->SetEffector("arm_joint_L_3");
    this->IK->SetRoot("arm_joint_L_1");
    this->IK->SetTolerance(1e-6);
    this->Skinning->SetInputConnection(0, this->Reader->GetOutputPort(0));
    this->Skinning->SetSkeletonConnection(this->IK->GetOutputPort());
    this->SkinMapper->SetInputConnection(this->Skinning->GetOutputPort());
    this->SkinMapper->ScalarVisibilityOff();
    this->Skin->SetMapper(this->SkinMapper);
    this->Skin->GetProperty()->SetColor(0.95, 0.75, 0.6);
    this->Skin->GetProperty()->SetOpacity(0.4);
    this->Skin->GetProperty()->BackfaceCullingOn();
    this->Bones->SetInputConnection(this->IK->GetOutputPort());
    const V3 p = path.At(time);
    this->Marker->SetCenter(p.data());
    this->Marker->SetRadius(0.022);
    this->Marker->SetThetaResolution(24);
    this->Marker->SetPhiResolution(12);
    this->MarkerMapper->SetInputConnection(this->Marker->GetOutputPort());
    this->MarkerActor->SetMapper(this->MarkerMapper);
    this->MarkerActor->GetProperty()->SetColor(0.9, 0.1, 0.1);
  }
};

} // namespace

int TestInverseKinematicsCharacter(int argc, char* argv[])
{
#ifdef ARMATURE_TEST_DATA_DIR
  const std::string data = ARMATURE_TEST_DATA_DIR;
#else
  // This file is Rendering/Testing/Cxx/<name>.cxx; the data is Testing/Data.
  std::string data = __FILE__;
  for (int up = 0; up < 4; ++up)
  {
    data = data.substr(0, data.find_last_of("/\\"));
  }
  data += "/Testing/Data";
#endif
  const std::string file = data + "/RiggedFigure.gltf";

  // The path: an ellipse in front of the left shoulder, within the arm's reach.
  vtkNew<vtkGLTFCharacterReader> probe;
  probe->SetFileName(file.c_str());
  probe->SetActiveClip(-1);
  probe->Update(1);
  vtkPolyData* rest = probe->GetSkeletonOutput();
  const V3 shoulder = JointPosition(rest, "arm_joint_L_1");
  const V3 elbow = JointPosition(rest, "arm_joint_L_2");
  const V3 hand = JointPosition(rest, "arm_joint_L_3");
  const V3 otherShoulder = JointPosition(rest, "arm_joint_R_1");
  auto dist = [](const V3& a, const V3& b)
  {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  };
  const double reach = dist(shoulder, elbow) + dist(elbow, hand);
  double bounds[6];
  rest->GetBounds(bounds);
  // Up is the longest extent of the skeleton; front is +z or +y, whichever is not up (the
  // figure faces the camera placed below).
  const double ext[3] = { bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] };
  const int up = ext[1] >= ext[2] ? 1 : 2;
  const int front = up == 1 ? 2 : 1;
  Ellipse path;
  path.C = shoulder;
  path.C[front] += 0.45 * reach;
  path.C[0] += (shoulder[0] > 0 ? 0.25 : -0.25) * reach;
  path.A = { 0, 0, 0 };
  path.B = { 0, 0, 0 };
  path.A[up] = 0.4 * reach;
  path.B[0] = 0.3 * reach;

  vtkNew<vtkRenderWindow> window;
  window->SetSize(660, 300);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[3] = { 0.0, 0.3, 0.6 };
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  for (int i = 0; i < 3; ++i)
  {
    scenes.emplace_back(new Scene(file, path, times[i]));
    Scene& scene = *scenes.back();
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
    renderer->AddActor(scene.Skin);
    renderer->AddViewProp(scene.Bones);
    renderer->AddActor(scene.MarkerActor);
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, times[i]);
    // The upper body, from the front.
    vtkCamera* camera = renderer->GetActiveCamera();
    double focal[3] = { 0.5 * (shoulder[0] + otherShoulder[0]), 0, 0 };
    focal[up] = shoulder[up] - 0.3 * reach;
    focal[front] = shoulder[front];
    double position[3] = { focal[0], focal[1], focal[2] };
    position[front] += 7 * reach;
    double viewUp[3] = { 0, 0, 0 };
    viewUp[up] = 1;
    camera->SetFocalPoint(focal);
    camera->SetPosition(position);
    camera->SetViewUp(viewUp);
    camera->SetViewAngle(30);
    renderer->ResetCameraClippingRange();
    window->AddRenderer(renderer);
    renderers.emplace_back(renderer);
  }
  window->Render();
  // Reset the clipping ranges once the skinned meshes exist.
  for (vtkRenderer* renderer : renderers)
  {
    renderer->ResetCameraClippingRange();
  }
  window->Render();

  // Not an image matter: every hand on its target.
  for (int i = 0; i < 3; ++i)
  {
    if (!scenes[i]->IK->GetReached())
    {
      std::cerr << "viewport " << i << ": the hand is " << scenes[i]->IK->GetDistance()
                << " from the target\n";
      return EXIT_FAILURE;
    }
  }

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
