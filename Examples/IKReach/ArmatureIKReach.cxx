// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// IK reach: the sample arm follows a target that circles in front of it, solved three ways
// side by side, each frame from the same starting pose:
//   left:   CCD (vtkCCDInverseKinematics), joint by joint from the hand back to the shoulder;
//   middle: FABRIK (vtkFABRIKInverseKinematics), on joint positions, then back to rotations;
//   right:  two-bone (vtkTwoBoneInverseKinematics), the law of cosines, exact in one step.
// All three keep the bone lengths, so the skin (blended weights) follows without stretching.
//
//   target source (a point, animated) --port 1--v
//   vtkSkeletonBuilder (arm, elbow a little bent) --> IK filter --> vtkSkinningFilter --> skin
//                                                           \--> vtkSkeletonRepresentation
//
// The target publishes its time range, the IK filters pass it on, and the player walks it.
//
// usage: armature-ik-reach [--frames DIR] [--fps N] [--size WxH]
//   (with --frames, writes the frames as PNGs off screen; otherwise opens a window)
#include "ArmatureExampleUtilities.h"
#include "ArmatureIKReachScene.h"

#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkTwoBoneInverseKinematics.h"

int main(int argc, char* argv[])
{
  armature::example::ExampleOptions options;
  options.Width = 900;
  options.Height = 340;
  int exitCode = 0;
  if (!armature::example::ParseExampleOptions(argc,
        argv,
        "armature-ik-reach",
        "The sample arm reaching for a moving target: CCD, FABRIK and two-bone IK side by side.",
        options,
        exitCode))
  {
    return exitCode;
  }

  vtkNew<armature::example::EllipseTarget> target;
  vtkNew<vtkCCDInverseKinematics> ccd;
  ccd->SetEffector("hand");
  ccd->SetRoot("upper_arm");
  vtkNew<vtkFABRIKInverseKinematics> fabrik;
  fabrik->SetEffector("hand");
  fabrik->SetRoot("upper_arm");
  vtkNew<vtkTwoBoneInverseKinematics> twoBone;
  twoBone->SetUpperJoint("upper_arm");
  twoBone->SetMiddleJoint("forearm");
  twoBone->SetEndJoint("hand");

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  armature::example::AddSolver(window, ccd, target, "CCD", 0);
  armature::example::AddSolver(window, fabrik, target, "FABRIK", 1);
  armature::example::AddSolver(window, twoBone, target, "two-bone", 2);
  return armature::example::RunExample("armature-ik-reach", window, options, ccd);
}
