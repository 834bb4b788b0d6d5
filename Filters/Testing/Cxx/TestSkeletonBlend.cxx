// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonBlend: crossfade weight keys held outside their keys, published time (union of the
// layers' and the keys'), additive layers under masks (SetLayerMask and BlendMask), a layer
// shifted by VTK's vtkTemporalShiftScale, inputs untouched, and every bad input with its message.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBlend.h"
#include "vtkSkeletonBuilder.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTemporalShiftScale.h"

#include <cmath>
#include <cstdlib>
#include <string>

using namespace armature_test;

namespace
{
constexpr double Deg = M_PI / 180.0;

// The rotation angle about z of joint j's PoseLocal (the arm's clips rotate about z only).
double AngleZ(vtkPolyData* skeleton, vtkIdType j)
{
  double m[16];
  skeleton->GetPointData()->GetArray("PoseLocal")->GetTuple(j, m);
  return std::atan2(m[4], m[0]);
}

// The angle of nlerp between rotations a and b about z (radians) with weights wa, wb: the
// independent closed form of the normal-layer rotation blend for two layers.
double NlerpAngleZ(double a, double wa, double b, double wb)
{
  const double s = wa * std::sin(a / 2) + wb * std::sin(b / 2);
  const double c = wa * std::cos(a / 2) + wb * std::cos(b / 2);
  return 2 * std::atan2(s, c);
}

vtkSmartPointer<vtkSkeletonBuilder> Arm(const char* last = "hand")
{
  auto arm = vtkSmartPointer<vtkSkeletonBuilder>::New();
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint(last, "forearm", 3, 0, 0);
  return arm;
}
} // namespace

int TestSkeletonBlend(int, char*[])
{
  auto arm = Arm();
  // Layer 0: the elbow bends 0 -> 90 degrees over [0, 2].
  vtkNew<vtkKeyframeAnimation> bend;
  bend->SetInputConnection(arm->GetOutputPort());
  ARMATURE_CHECK(bend->AddRotationKey("forearm", 0.0, 0, 0, 0, 1));
  ARMATURE_CHECK(bend->AddRotationKey("forearm", 2.0, 90, 0, 0, 1));
  // Layer 1: the elbow at 30 degrees, the shoulder lifting 0 -> 4 over [0, 4].
  vtkNew<vtkKeyframeAnimation> lift;
  lift->SetInputConnection(arm->GetOutputPort());
  ARMATURE_CHECK(lift->AddRotationKey("forearm", 0.0, 30, 0, 0, 1));
  ARMATURE_CHECK(lift->AddTranslationKey("upper_arm", 0.0, 0, 0, 0));
  ARMATURE_CHECK(lift->AddTranslationKey("upper_arm", 4.0, 0, 4, 0));

  vtkNew<vtkSkeletonBlend> blend;
  blend->AddInputConnection(bend->GetOutputPort());
  blend->AddInputConnection(lift->GetOutputPort());
  ARMATURE_CHECK(blend->GetNumberOfLayers() == 2);
  // The crossfade: layer 0 fades out and layer 1 in over [1, 3].
  blend->AddLayerWeightKey(0, 1.0, 1.0);
  blend->AddLayerWeightKey(0, 3.0, 0.0);
  blend->AddLayerWeightKey(1, 3.0, 1.0);
  blend->AddLayerWeightKey(1, 1.0, 0.0); // out of order: kept sorted
  ARMATURE_CHECK(blend->GetNumberOfLayerWeightKeys(1) == 2);
  ARMATURE_CHECK_NEAR(blend->GetLayerWeightAtTime(1, 2.5), 0.75, 1e-15);
  ARMATURE_CHECK_NEAR(blend->GetLayerWeightAtTime(1, -7), 0.0, 0);
  ARMATURE_CHECK_NEAR(blend->GetLayerWeightAtTime(0, 9), 0.0, 0);

  using SDDP = vtkStreamingDemandDrivenPipeline;
  blend->UpdateInformation();
  vtkInformation* info = blend->GetOutputInformation(0);
  ARMATURE_CHECK(info->Length(SDDP::TIME_STEPS()) == 5); // {0, 2} u {0, 4} u {1, 3}
  const double* steps = info->Get(SDDP::TIME_STEPS());
  for (int k = 0; k < 5; ++k)
  {
    ARMATURE_CHECK(steps[k] == k);
  }
  double range[2];
  info->Get(SDDP::TIME_RANGE(), range);
  ARMATURE_CHECK(range[0] == 0 && range[1] == 4);

  // Before the keys the weights hold (1, 0): layer 0 alone.
  blend->UpdateTimeStep(0.5);
  vtkPolyData* out = blend->GetOutput();
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), 22.5 * Deg, 1e-12);
  double p[3];
  out->GetPoint(0, p);
  ARMATURE_CHECK_NEAR(p[1], 0.0, 1e-12);
  // Half way: the exact midpoint of 90 and 30 degrees; the shoulder at half of layer 1's 2.
  blend->UpdateTimeStep(2.0);
  out = blend->GetOutput();
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), 60 * Deg, 1e-12);
  out->GetPoint(0, p);
  ARMATURE_CHECK_NEAR(p[1], 1.0, 1e-12);
  // The hand, from the joint points the output recomputes (PoseWorld): shoulder + 4 + 3 at 60.
  out->GetPoint(2, p);
  ARMATURE_CHECK_NEAR(p[0], 4 + 3 * std::cos(60 * Deg), 1e-12);
  ARMATURE_CHECK_NEAR(p[1], 1.0 + 3 * std::sin(60 * Deg), 1e-12);
  // 0.25 / 0.75 at t = 2.5: nlerp, not slerp (the weights do not map linearly to the angle).
  blend->UpdateTimeStep(2.5);
  out = blend->GetOutput();
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), NlerpAngleZ(90 * Deg, 0.25, 30 * Deg, 0.75), 1e-12);
  ARMATURE_CHECK(std::abs(AngleZ(out, 1) - 45 * Deg) > 1e-3);
  ARMATURE_CHECK(!out->GetFieldData()->GetArray("ClipNames"));

  // An additive layer: the shoulder turned 90 degrees, the elbow 10 more, masked to the
  // shoulder only (forearm and its descendants at 0).
  vtkNew<vtkKeyframeAnimation> turn;
  turn->SetInputConnection(arm->GetOutputPort());
  ARMATURE_CHECK(turn->AddRotationKey("upper_arm", 0.0, 90, 0, 0, 1));
  ARMATURE_CHECK(turn->AddRotationKey("forearm", 0.0, 10, 0, 0, 1));
  blend->AddInputConnection(turn->GetOutputPort());
  blend->SetLayerModeToAdditive(2);
  blend->SetLayerWeight(2, 0.5);
  blend->SetLayerMask(2, "forearm", 0.0, true);
  blend->UpdateTimeStep(0.5);
  out = blend->GetOutput();
  ARMATURE_CHECK_NEAR(AngleZ(out, 0), 45 * Deg, 1e-12); // nlerp(1, q90, 0.5) is 45 degrees
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), 22.5 * Deg, 1e-12);
  // Without the mask edit the elbow gets half of 10 degrees on top.
  blend->RemoveAllLayerMasks(2);
  blend->UpdateTimeStep(0.5);
  out = blend->GetOutput();
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), 22.5 * Deg + 5 * Deg, 1e-12);

  // The same mask given as a BlendMask point array on the layer's skeleton.
  turn->UpdateTimeStep(0.0);
  vtkNew<vtkPolyData> masked;
  masked->DeepCopy(turn->GetOutput());
  vtkNew<vtkDoubleArray> mask;
  mask->SetName("BlendMask");
  mask->InsertNextValue(1.0);
  mask->InsertNextValue(0.0);
  mask->InsertNextValue(0.0);
  masked->GetPointData()->AddArray(mask);
  vtkNew<vtkPolyData> maskedCopy;
  maskedCopy->DeepCopy(masked);
  blend->SetInputConnection(0, bend->GetOutputPort()); // layer 0 alone, then the masked layer
  blend->AddInputData(masked);
  blend->RemoveAllLayerWeightKeys(0);
  blend->RemoveAllLayerWeightKeys(1);
  blend->SetLayerWeight(1, 0.5);
  blend->SetLayerModeToAdditive(1);
  blend->UpdateTimeStep(0.5);
  out = blend->GetOutput();
  ARMATURE_CHECK(blend->GetNumberOfLayers() == 2);
  ARMATURE_CHECK_NEAR(AngleZ(out, 0), 45 * Deg, 1e-12);
  ARMATURE_CHECK_NEAR(AngleZ(out, 1), 22.5 * Deg, 1e-12);
  ARMATURE_CHECK(!out->GetPointData()->GetArray("BlendMask"));
  // The input is not modified.
  ARMATURE_CHECK(masked->GetPointData()->GetArray("BlendMask")->GetTuple1(1) == 0.0);
  ARMATURE_CHECK(
    masked->GetPointData()->GetNumberOfArrays() == maskedCopy->GetPointData()->GetNumberOfArrays());
  for (vtkIdType j = 0; j < 3; ++j)
  {
    double a[16], b[16];
    masked->GetPointData()->GetArray("PoseLocal")->GetTuple(j, a);
    maskedCopy->GetPointData()->GetArray("PoseLocal")->GetTuple(j, b);
    for (int k = 0; k < 16; ++k)
    {
      ARMATURE_CHECK(a[k] == b[k]);
    }
  }

  // A layer through VTK's vtkTemporalShiftScale: shifted by 1 s, blended alone.
  vtkNew<vtkTemporalShiftScale> shift;
  shift->SetInputConnection(bend->GetOutputPort());
  shift->SetPreShift(1.0);
  vtkNew<vtkSkeletonBlend> shifted;
  shifted->AddInputConnection(shift->GetOutputPort());
  shifted->UpdateInformation();
  info = shifted->GetOutputInformation(0);
  ARMATURE_CHECK(info->Length(SDDP::TIME_STEPS()) == 2);
  ARMATURE_CHECK(info->Get(SDDP::TIME_STEPS())[0] == 1.0);
  shifted->UpdateTimeStep(1.5);
  ARMATURE_CHECK_NEAR(AngleZ(shifted->GetOutput(), 1), 22.5 * Deg, 1e-12);

  // Bad input.
  vtkNew<ErrorObserver> errors;
  errors->Observe(blend);
  blend->SetLayerWeight(0, -0.5);
  ARMATURE_CHECK(errors->HasError("layer 0 weight -0.5 is not allowed"));
  ARMATURE_CHECK(blend->GetLayerWeight(0) == 1.0);
  blend->AddLayerWeightKey(0, 1.0, std::nan(""));
  ARMATURE_CHECK(errors->HasError("AddLayerWeightKey: layer 0"));
  ARMATURE_CHECK(blend->GetNumberOfLayerWeightKeys(0) == 0);
  blend->SetLayerMask(0, "hand", 2.0, false);
  ARMATURE_CHECK(errors->HasError("value in [0, 1]"));

  auto expectError = [&](const std::string& text)
  {
    errors->Clear();
    blend->UpdateTimeStep(0.5);
    if (!errors->HasError(text) || blend->GetOutput()->GetNumberOfPoints() != 0)
    {
      std::cerr << "expected an error containing '" << text
                << "' and an empty output, got: " << errors->Errors << std::endl;
      return false;
    }
    return true;
  };
  mask->SetValue(1, 1.5);
  mask->Modified();
  ARMATURE_CHECK(expectError("layer 1: BlendMask of joint 1 ('forearm') is 1.5"));
  mask->InsertNextValue(0.0);
  mask->Modified();
  ARMATURE_CHECK(expectError("layer 1: BlendMask has 4 tuples of 1 components"));
  masked->GetPointData()->RemoveArray("BlendMask");
  masked->Modified();
  blend->SetLayerMask(1, "elbow", 0.0, false);
  ARMATURE_CHECK(expectError("SetLayerMask names the joint 'elbow'"));
  blend->RemoveAllLayerMasks(1);

  vtkNew<vtkSkeletonBuilder> shortArm;
  shortArm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  shortArm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  blend->SetInputConnection(0, bend->GetOutputPort());
  blend->AddInputConnection(shortArm->GetOutputPort());
  ARMATURE_CHECK(expectError("layer 1 has 2 joints, layer 0 has 3"));
  auto renamed = Arm("palm");
  blend->SetInputConnection(0, bend->GetOutputPort());
  blend->AddInputConnection(renamed->GetOutputPort());
  ARMATURE_CHECK(expectError("layer 1's joint 2 is 'palm', layer 0's is 'hand'"));
  blend->SetInputConnection(0, bend->GetOutputPort());
  blend->UpdateTimeStep(0.5);
  ARMATURE_CHECK(blend->GetOutput()->GetNumberOfPoints() == 3);
  return EXIT_SUCCESS;
}
