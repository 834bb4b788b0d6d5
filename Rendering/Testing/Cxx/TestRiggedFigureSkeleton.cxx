// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: RiggedFigure.gltf (CC-BY 4.0, Cesium) at the two ends of its clip
// (t = 0 and t = 1.25 s), one viewport each: vtkGLTFCharacterReader -> vtkSkinningFilter for
// the skin, semi-transparent, over the reader's posed skeleton drawn by
// vtkSkeletonRepresentation (the non-joint ancestor nodes hidden). Both viewports share one
// camera, so the change of pose is all that differs.

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonRepresentation.h"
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
#include "vtkRendererCollection.h"

#include <string>

int TestRiggedFigureSkeleton(int argc, char* argv[])
{
  const std::string file = std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf";
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);

  const double times[2] = { 0.0, 1.25 };
  vtkSmartPointer<vtkCamera> camera;
  for (int i = 0; i < 2; ++i)
  {
    // One pipeline per viewport: each shows its own time.
    vtkNew<vtkGLTFCharacterReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkSkinningFilter> skinning;
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(reader->GetOutputPort(1));
    vtkNew<vtkCompositePolyDataMapper2> mapper;
    mapper->SetInputConnection(skinning->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> skin;
    skin->SetMapper(mapper);
    skin->GetProperty()->SetColor(0.85, 0.78, 0.72);
    skin->GetProperty()->SetOpacity(0.35);
    skin->GetProperty()->BackfaceCullingOn();
    vtkNew<vtkSkeletonRepresentation> skeleton;
    skeleton->SetInputConnection(reader->GetOutputPort(1));
    skeleton->GetGlyphFilter()->HideNonSkinJoints(reader);

    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0, 0.5 * (i + 1), 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
    renderer->AddActor(skin);
    renderer->AddViewProp(skeleton);
    if (!camera)
    {
      skinning->UpdateTimeStep(times[i]);
      double bounds[6];
      vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
      vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.92);
      camera = renderer->GetActiveCamera();
    }
    else
    {
      renderer->SetActiveCamera(camera);
    }
    vtkSkeletonAnimationPlayer::SetRendererTime(renderer, times[i]);
    window->AddRenderer(renderer);
  }
  window->Render();
  // Keep the clipping range valid for both poses.
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem())
  {
    r->ResetCameraClippingRange();
  }
  window->Render();

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
