// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Scenes shared by the rendering tests: the sample arm's pipeline (skeleton -> clip ->
// skinning) with its skin and skeleton props, and fixed cameras, so that every image test
// frames the arm the same way.
#ifndef ArmatureRenderingTestScenes_h
#define ArmatureRenderingTestScenes_h

#include "../../../Examples/Common/ArmatureSampleArm.h"

#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

namespace armature_test
{

/// One arm pipeline and its props. Several can live in one window, each at its own time.
struct ArmScene
{
  vtkSmartPointer<vtkSkeletonBuilder> Skeleton = armature::example::MakeArmSkeleton();
  vtkSmartPointer<vtkKeyframeAnimation> Animation =
    armature::example::MakeArmAnimation(Skeleton->GetOutputPort());
  vtkNew<vtkSkinningFilter> Skinning;
  vtkNew<vtkPolyDataMapper> SkinMapper;
  vtkNew<vtkActor> Skin;
  vtkNew<vtkSkeletonRepresentation> Bones;

  explicit ArmScene(bool blended = true)
  {
    this->Skinning->SetInputData(armature::example::MakeArmMesh(blended));
    this->Skinning->SetSkeletonConnection(this->Animation->GetOutputPort());
    this->SkinMapper->SetInputConnection(this->Skinning->GetOutputPort());
    this->SkinMapper->ScalarVisibilityOff();
    this->Skin->SetMapper(this->SkinMapper);
    this->Skin->GetProperty()->SetColor(0.95, 0.75, 0.6);
    this->Skin->GetProperty()->SetSpecular(0.2);
    this->Skin->GetProperty()->SetSpecularPower(15);
    this->Bones->SetInputConnection(this->Animation->GetOutputPort());
    this->Bones->GetGlyphFilter()->SetLeafBoneLength(armature::example::ArmLeafBoneLength);
  }

  void AddTo(vtkRenderer* renderer)
  {
    renderer->AddActor(this->Skin);
    renderer->AddViewProp(this->Bones);
  }
};

/// Looks down -z at the arm's reach (its poses stay within x in [-1, 9], y in [-1, 5]).
inline void FrameArm(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(3.8, 1.8, 0);
  camera->SetPosition(3.8, -2.0, 21);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange(-2, 10, -3, 6, -3, 3);
}

} // namespace armature_test

#endif
