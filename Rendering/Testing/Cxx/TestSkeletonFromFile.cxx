// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: RiggedFigure's skeleton saved as .vtp (as `armature pose --skeleton-out`
// writes it) and read back by vtkSkeletonReader in its stored pose, drawn by
// vtkSkeletonRepresentation without any reader at hand: no bone from the scene origin to the
// hips (the JointInSkin array hides the Z_UP and Armature nodes). Left: every joint labelled;
// right: the major joints only (roots, leaves, branchings), as `armature render --labels`.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonReader.h"
#include "vtkSkeletonRepresentation.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "vtkCamera.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataWriter.h"

#include <string>

int TestSkeletonFromFile(int argc, char* argv[])
{
  vtkNew<vtkGLTFCharacterReader> figure;
  figure->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf").c_str());
  figure->Update(1);
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string saved = std::string(temp) + "/TestSkeletonFromFile.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(figure->GetOutputPort(1));
  writer->SetFileName(saved.c_str());
  if (writer->Write() != 1)
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(600, 300);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkSmartPointer<vtkCamera> camera;
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkSkeletonReader> reader;
    reader->SetFileName(saved.c_str());
    reader->SetActiveClip(-1); // the stored pose
    vtkNew<vtkSkeletonRepresentation> skeleton;
    skeleton->SetInputConnection(reader->GetOutputPort());
    skeleton->SetLabelVisibility(true);
    if (i == 1)
    {
      skeleton->GetGlyphFilter()->SetLabeledJointsToMajor();
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * i, 0, 0.5 * (i + 1), 1);
    renderer->SetBackground(0.18, 0.2, 0.24);
    renderer->AddViewProp(skeleton);
    if (!camera)
    {
      reader->Update();
      double bounds[6];
      reader->GetOutput()->GetBounds(bounds);
      vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.9);
      camera = renderer->GetActiveCamera();
    }
    else
    {
      renderer->SetActiveCamera(camera);
    }
    window->AddRenderer(renderer);
  }
  window->Render();

  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return !result;
}
