// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: an IK pose. The sample arm reaching for its moving target at t = 0.6 s
// (a point in front of and above the arm, off its plane), solved by CCD, FABRIK and two-bone
// IK side by side (the armature-ik-reach scene, without captions), the skin semi-transparent
// over the skeleton and the target drawn as a red ball on its path. Also asserts that each
// solver put the hand on the target, so the picture and the numbers agree.
#include "../../../Examples/Common/ArmatureIKReachScene.h"

#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkTwoBoneInverseKinematics.h"

#include "vtkRegressionTestImage.h"
#include "vtkRenderWindowInteractor.h"

#include <iostream>

int TestIKReach(int argc, char* argv[])
{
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
  window->SetSize(600, 240);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  armature::example::AddSolver(window, ccd, target, nullptr, 0);
  armature::example::AddSolver(window, fabrik, target, nullptr, 1);
  armature::example::AddSolver(window, twoBone, target, nullptr, 2);

  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetAnimationTime(0.6);

  vtkInverseKinematicsBase* solvers[3] = { ccd, fabrik, twoBone };
  for (vtkInverseKinematicsBase* ik : solvers)
  {
    std::cout << ik->GetClassName() << ": " << ik->GetIterations() << " iterations, "
              << ik->GetDistance() << " from the target\n";
    if (!ik->GetReached() || ik->GetDistance() > 1e-3)
    {
      std::cerr << ik->GetClassName() << " did not reach the target\n";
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
