// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonRetarget's automatic joint map on real files: the CMU walk onto RiggedFigure must
// give the table a person wrote for them (Examples/BVHRetarget, repeated here as the oracle),
// and the retargeted character must keep its feet near the ground with the hip-height ratio.
#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonRetarget.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << "\n";
    ++failures;
  }
}

// Lowest height (y) of the figure's leg joints (its root nodes stay at the origin).
double LowestFootY(vtkPolyData* skeleton)
{
  auto* names = skeleton->GetPointData()->GetAbstractArray("JointName");
  double lowest = HUGE_VAL;
  for (vtkIdType i = 0; i < skeleton->GetNumberOfPoints(); ++i)
  {
    if (names->GetVariantValue(i).ToString().rfind("leg_joint", 0) == 0)
    {
      lowest = std::min(lowest, skeleton->GetPoint(i)[1]);
    }
  }
  return lowest;
}

} // namespace

int TestRetargetAutomaticMap(int, char*[])
{
  vtkNew<vtkBVHReader> take;
  take->SetFileName(ARMATURE_TEST_DATA_DIR "/walk.bvh");
  take->Update();
  vtkNew<vtkGLTFCharacterReader> figure;
  figure->SetFileName(ARMATURE_TEST_DATA_DIR "/RiggedFigure.gltf");
  figure->SetActiveClip(-1); // the bind pose
  figure->Update();

  vtkNew<vtkSkeletonRetarget> retarget;
  Check(retarget->ComputeAutomaticMapping(take->GetOutput(), figure->GetSkeletonOutput()),
    "an automatic map of walk.bvh onto RiggedFigure");

  // Examples/BVHRetarget's table, written by hand for these two files.
  const std::map<std::string, std::string> person = { { "torso_joint_1", "Hips" },
    { "torso_joint_2", "Spine" },
    { "torso_joint_3", "Spine1" },
    { "neck_joint_1", "Neck" },
    { "neck_joint_2", "Head" },
    { "leg_joint_L_1", "LeftUpLeg" },
    { "leg_joint_L_2", "LeftLeg" },
    { "leg_joint_L_3", "LeftFoot" },
    { "leg_joint_L_5", "LeftToeBase" },
    { "leg_joint_R_1", "RightUpLeg" },
    { "leg_joint_R_2", "RightLeg" },
    { "leg_joint_R_3", "RightFoot" },
    { "leg_joint_R_5", "RightToeBase" },
    { "arm_joint_L_1", "LeftArm" },
    { "arm_joint_L_2", "LeftForeArm" },
    { "arm_joint_L_3", "LeftHand" },
    { "arm_joint_R_1", "RightArm" },
    { "arm_joint_R_2", "RightForeArm" },
    { "arm_joint_R_3", "RightHand" } };
  std::map<std::string, std::string> found;
  for (int i = 0; i < retarget->GetNumberOfMappings(); ++i)
  {
    found[retarget->GetMappingTarget(i)] = retarget->GetMappingSource(i);
    std::cout << retarget->GetMappingSource(i) << " -> " << retarget->GetMappingTarget(i) << "  ("
              << retarget->GetMappingReason(i) << ")\n";
  }
  for (const auto& pair : person)
  {
    const auto it = found.find(pair.first);
    Check(it != found.end() && it->second == pair.second,
      pair.first + " should be driven by " + pair.second + ", not by " +
        (it == found.end() ? std::string("nothing") : it->second));
  }
  Check(found.size() == person.size(), "no pairs beyond the person's table");

  // Hip heights: the figure's, measured from its own rest skeleton by joint names,
  // independently of the search.
  vtkPolyData* rest = figure->GetSkeletonOutput();
  auto* names = rest->GetPointData()->GetAbstractArray("JointName");
  double hipsY = 0.0, feetY = HUGE_VAL;
  for (vtkIdType i = 0; i < rest->GetNumberOfPoints(); ++i)
  {
    const std::string name = names->GetVariantValue(i).ToString();
    if (name == "torso_joint_1")
    {
      hipsY = rest->GetPoint(i)[1];
    }
    if (name.rfind("leg_joint", 0) == 0)
    {
      feetY = std::min(feetY, rest->GetPoint(i)[1]);
    }
  }
  const double figureHip = hipsY - feetY;
  Check(std::abs(retarget->GetTargetHipHeight() - figureHip) < 1e-9 * figureHip,
    "the figure's hip height " + std::to_string(retarget->GetTargetHipHeight()) + " vs " +
      std::to_string(figureHip));
  Check(retarget->GetSourceHipHeight() > 10.0 && retarget->GetSourceHipHeight() < 25.0,
    "the CMU take's hip height (inches-like units): " +
      std::to_string(retarget->GetSourceHipHeight()));

  // Retargeted with the ratio as root scale, the figure's feet follow the take's: over the
  // walk, the height of the figure's lowest foot joint changes as the take's lowest joint does,
  // scaled by the ratio, to within 5% of the figure's hip height (the take itself climbs by a
  // tenth of its hip height over these 2.8 s, so "on the ground" means "where the take's feet
  // are"). With the root scale off by a factor of 2 they do not (the check can fail).
  auto lowest = [](vtkPolyData* pose)
  {
    double y = HUGE_VAL;
    for (vtkIdType i = 0; i < pose->GetNumberOfPoints(); ++i)
    {
      y = std::min(y, pose->GetPoint(i)[1]);
    }
    return y;
  };
  std::vector<double> times, takeFeet;
  for (double t = 0.0; t < 2.8; t += 0.1)
  {
    take->UpdateTimeStep(t);
    times.push_back(t);
    takeFeet.push_back(lowest(take->GetOutput()));
  }
  take->UpdateTimeStep(0.0);
  double first[3];
  take->GetOutput()->GetPoint(0, first);
  const double k = retarget->GetTargetHipHeight() / retarget->GetSourceHipHeight();
  vtkNew<vtkSkeletonRetarget> run;
  run->SetInputConnection(figure->GetOutputPort(1));
  run->SetSourceConnection(take->GetOutputPort());
  run->AutomaticMappingOn();
  run->AlignBoneDirectionsOn();
  run->UseSourceRootReferenceOn();
  run->SetSourceRootReference(first);
  auto drift = [&](double scale)
  {
    run->SetRootTranslationScale(scale);
    double worst = 0.0, start = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i)
    {
      run->UpdateTimeStep(times[i]);
      const double feet = LowestFootY(run->GetOutput());
      if (i == 0)
      {
        start = feet;
      }
      worst = std::max(worst, std::abs((feet - start) - k * (takeFeet[i] - takeFeet[0])));
    }
    return worst;
  };
  const double good = drift(k);
  Check(run->GetNumberOfMappedJoints() == static_cast<int>(person.size()),
    "the automatic mode maps " + std::to_string(run->GetNumberOfMappedJoints()) + " joints");
  Check(good < 0.05 * figureHip,
    "the figure's feet part from the take's by " + std::to_string(good) + " (hip height " +
      std::to_string(figureHip) + ")");
  const double bad = drift(2.0 * k);
  Check(
    bad > 0.05 * figureHip, "twice the root scale should lift the feet: " + std::to_string(bad));
  std::cout << "feet follow the take to " << good / figureHip
            << " hip heights (twice the scale: " << bad / figureHip << ")\n";
  return failures == 0 ? 0 : 1;
}
