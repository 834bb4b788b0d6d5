// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A glTF character playing its clip, its skeleton drawn over the semi-transparent skin, the
// way an animation tool shows a rig:
//
//   vtkGLTFCharacterReader --port 0: bind-pose mesh--> vtkSkinningFilter --> mapper (skin)
//                          --port 1: posed skeleton--^                  \
//                                                  \--> vtkSkeletonRepresentation (bones)
//
// The reader poses the skeleton at whatever time the pipeline asks for; the player asks for
// each frame's time on both mappers, so mesh and bones always show the same instant.
//
// usage: armature-gltf-character [FILE.gltf|.glb] [--frames DIR] [--fps N] [--size WxH]
//   (default file: the bundled RiggedFigure, CC-BY 4.0 Cesium; with --frames, writes the frames
//   as PNGs off screen, otherwise opens a window)
#include "ArmatureExampleUtilities.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkProperty.h"

#include <iostream>

int main(int argc, char* argv[])
{
  armature::example::ExampleOptions options;
  options.Width = 480;
  options.Height = 600;
  options.FrameRate = 24;
  int exitCode = 0;
  if (!armature::example::ParseExampleOptions(argc,
        argv,
        "armature-gltf-character",
        "A glTF character playing its first clip, skeleton over the semi-transparent skin.",
        options,
        exitCode,
        "FILE.gltf"))
  {
    return exitCode;
  }
  const std::string file = options.File.empty() ? ARMATURE_DEFAULT_CHARACTER : options.File;

  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  if (reader->GetErrorCode() != 0 || reader->GetNumberOfSkins() == 0)
  {
    std::cerr << "armature-gltf-character: error: " << file << " is not a skinned glTF file\n";
    return 1;
  }

  // Skin the bind-pose mesh (a multiblock, one block per primitive) with the posed skeleton.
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
  skin->GetProperty()->BackfaceCullingOn(); // one layer of skin over the bones

  // The skeleton straight from the reader's port 1; the nodes no skin uses are not drawn.
  vtkNew<vtkSkeletonRepresentation> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort(1));
  skeleton->GetGlyphFilter()->HideNonSkinJoints(reader);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.12, 0.13, 0.15);
  renderer->SetBackground2(0.36, 0.38, 0.43);
  renderer->GradientBackgroundOn();
  // Depth peeling sorts the translucent skin's fragments so it reads the same at any angle.
  renderer->SetUseDepthPeeling(1);
  renderer->SetMaximumNumberOfPeels(8);
  renderer->SetOcclusionRatio(0.0);
  renderer->AddActor(skin);
  renderer->AddViewProp(skeleton);

  // Frame the character as it stands at the start of the clip.
  skinning->Update();
  double bounds[6];
  vtkCompositeDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBounds(bounds);
  vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  window->AddRenderer(renderer);
  return armature::example::RunExample("armature-gltf-character", window, options, skinning);
}
