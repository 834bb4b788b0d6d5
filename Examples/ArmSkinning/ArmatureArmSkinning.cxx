// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The sample arm, animated at the elbow and the wrist, skinned two ways side by side:
//   left:  rigid per bone (each vertex follows only the bone it lies on), so the skin
//          cracks open on the outside of the elbow and folds into itself on the inside;
//   right: blended (the sample arm's weights table, 0.7/0.3, 0.5/0.5, 0.3/0.7 across the elbow),
//          so the skin bends smoothly.
// The skeleton is drawn inside the semi-transparent skin.
//
// usage: armature-arm-skinning [--frames DIR] [--fps N] [--size WxH]
//   (with --frames, writes the frames as PNGs off screen; otherwise opens a window)
#include "ArmatureExampleUtilities.h"
#include "ArmatureSampleArm.h"

#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

namespace
{
// One half of the window: the arm's skin (rigid or blended) over its skeleton.
void AddArm(vtkRenderWindow* window,
  vtkAlgorithmOutput* animatedSkeleton,
  bool blended,
  double xmin,
  double xmax)
{
  // Skinning takes the bind-pose mesh and the animated skeleton; it publishes the clip's
  // time steps, so the mapper below plays the clip when the player changes the time.
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(armature::example::MakeArmMesh(blended));
  skinning->SetSkeletonConnection(animatedSkeleton);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(skinning->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> skin;
  skin->SetMapper(mapper);
  skin->GetProperty()->SetColor(0.95, 0.75, 0.6);
  skin->GetProperty()->SetOpacity(0.6);
  skin->GetProperty()->BackfaceCullingOn(); // one layer of skin over the bones

  // The skeleton: octahedral bones and joint spheres sized by bone length. The hand is a
  // leaf joint; its bone is drawn a third of the forearm long, as long as the hand.
  vtkNew<vtkSkeletonRepresentation> bones;
  bones->SetInputConnection(animatedSkeleton);
  bones->GetGlyphFilter()->SetLeafBoneLength(armature::example::ArmLeafBoneLength);

  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(xmin, 0, xmax, 1);
  renderer->SetBackground(0.32, 0.34, 0.38);
  renderer->SetBackground2(0.12, 0.13, 0.15);
  renderer->GradientBackgroundOn();
  renderer->AddActor(skin);
  renderer->AddViewProp(bones);
  armature::example::AddCaption(renderer, blended ? "blended weights" : "rigid per bone");
  // A fixed camera that frames every pose of the clip (the arm bends up, in the xy plane).
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(3.8, 1.8, 0);
  camera->SetPosition(1.0, -1.0, 19);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange(-2, 10, -3, 6, -3, 3);
  window->AddRenderer(renderer);
}
} // namespace

int main(int argc, char* argv[])
{
  armature::example::ExampleOptions options;
  int exitCode = 0;
  if (!armature::example::ParseExampleOptions(argc,
        argv,
        "armature-arm-skinning",
        "The sample arm bending at the elbow and wrist: rigid per bone (left) versus blended "
        "skinning (right).",
        options,
        exitCode))
  {
    return exitCode;
  }

  // Skeleton source -> keyframe clip: one animated skeleton shared by both halves.
  auto skeleton = armature::example::MakeArmSkeleton();
  auto animation = armature::example::MakeArmAnimation(skeleton->GetOutputPort());

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  AddArm(window, animation->GetOutputPort(), false, 0.0, 0.5);
  AddArm(window, animation->GetOutputPort(), true, 0.5, 1.0);
  return armature::example::RunExample("armature-arm-skinning", window, options, animation);
}
