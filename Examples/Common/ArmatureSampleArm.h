// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The sample arm, ready to render: a three-bone skeleton (upper arm, forearm, hand), a clip
// that bends the elbow and the wrist, and a skin whose vertex weights follow the sample arm's
// weight table (0.7/0.3, 0.5/0.5, 0.3/0.7 across the elbow). Shared by the examples, the `armature
// render` fallback and the rendering tests, so that all of them show the same arm.
//
// Header-only on purpose: it is example data, not library API.
#ifndef ArmatureSampleArm_h
#define ArmatureSampleArm_h

#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

namespace armature
{
namespace example
{

/// Joint positions along x in the bind pose: shoulder 0, elbow 4, wrist 7, fingertips 8.
constexpr double ArmElbow = 4.0;
constexpr double ArmWrist = 7.0;
constexpr double ArmLength = 8.0;
/// The hand bone is a leaf: drawn 1 long, a third of the forearm (see vtkSkeletonGlyphFilter).
constexpr double ArmLeafBoneLength = 1.0 / 3.0;
/// The clip lasts this long (seconds) and returns to the bind pose at its end.
constexpr double ArmClipDuration = 2.0;

/// The sample arm: upper_arm at the origin, forearm 4 further along x, hand 3 further.
inline vtkSmartPointer<vtkSkeletonBuilder> MakeArmSkeleton()
{
  auto arm = vtkSmartPointer<vtkSkeletonBuilder>::New();
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", ArmElbow, 0, 0);
  arm->AddJoint("hand", "forearm", ArmWrist - ArmElbow, 0, 0);
  return arm;
}

/// A wave: the elbow bends up to 110 degrees and back about z while the wrist flexes and
/// extends, keys every 0.5 s (LINEAR, so between keys the rotation is a slerp).
inline vtkSmartPointer<vtkKeyframeAnimation> MakeArmAnimation(vtkAlgorithmOutput* skeleton)
{
  auto animation = vtkSmartPointer<vtkKeyframeAnimation>::New();
  animation->SetInputConnection(skeleton);
  animation->SetClipName("wave");
  const double times[] = { 0.0, 0.5, 1.0, 1.5, 2.0 };
  const double elbow[] = { 0, 60, 110, 60, 0 };
  const double wrist[] = { 0, 35, 50, -35, 0 };
  for (int k = 0; k < 5; ++k)
  {
    animation->AddRotationKey("forearm", times[k], elbow[k], 0, 0, 1);
    animation->AddRotationKey("hand", times[k], wrist[k], 0, 0, 1);
  }
  return animation;
}

/// Weights of (upper_arm, forearm, hand) at bind-pose position x. Blended: the sample arm's weight
/// table across the elbow (x = 3.5, 4, 4.5 give 0.7/0.3, 0.5/0.5, 0.3/0.7), extended linearly, and
/// the same ramp across the wrist. Rigid: each vertex belongs to the bone it lies on.
inline void ArmWeights(double x, bool blended, double w[3])
{
  if (!blended)
  {
    w[0] = x < ArmElbow ? 1 : 0;
    w[1] = (x >= ArmElbow && x < ArmWrist) ? 1 : 0;
    w[2] = x >= ArmWrist ? 1 : 0;
    return;
  }
  auto ramp = [](double d) { return std::min(1.0, std::max(0.0, 0.5 + 0.4 * d)); };
  const double pastElbow = ramp(x - ArmElbow);
  const double pastWrist = ramp(x - ArmWrist);
  w[0] = 1 - pastElbow;
  w[1] = pastElbow - pastWrist;
  w[2] = pastWrist;
}

/// The skin in the bind pose: a closed tube along x from 0 to 8, thinning from shoulder to
/// wrist and flattening into a hand, with normals and JOINTS_0 / WEIGHTS_0 (4 influences,
/// glTF layout).
inline vtkSmartPointer<vtkPolyData> MakeArmMesh(bool blended, int rings = 65, int sides = 24)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  auto radius = [](double x, double& ry, double& rz)
  {
    const double r = 0.6 - 0.025 * x;
    // The hand is wider (y) and flatter (z) than the wrist.
    const double hand = std::min(1.0, std::max(0.0, (x - ArmWrist + 0.2) / 0.6));
    ry = r * (1.0 + 0.35 * hand);
    rz = r * (1.0 - 0.45 * hand);
  };
  for (int i = 0; i < rings; ++i)
  {
    const double x = ArmLength * i / (rings - 1);
    double ry, rz;
    radius(x, ry, rz);
    for (int k = 0; k < sides; ++k)
    {
      const double a = 2.0 * M_PI * k / sides;
      points->InsertNextPoint(x, ry * std::cos(a), rz * std::sin(a));
    }
  }
  for (int i = 0; i + 1 < rings; ++i)
  {
    for (int k = 0; k < sides; ++k)
    {
      const vtkIdType a = i * sides + k, b = i * sides + (k + 1) % sides;
      const vtkIdType quad[4] = { a, a + sides, b + sides, b };
      polys->InsertNextCell(4, quad);
    }
  }
  // Caps: a centre point at each end.
  const vtkIdType start = points->InsertNextPoint(0, 0, 0);
  const vtkIdType end = points->InsertNextPoint(ArmLength, 0, 0);
  for (int k = 0; k < sides; ++k)
  {
    const vtkIdType a = k, b = (k + 1) % sides;
    const vtkIdType s[3] = { start, b, a };
    polys->InsertNextCell(3, s);
    const vtkIdType last = (rings - 1) * sides;
    const vtkIdType e[3] = { end, last + a, last + b };
    polys->InsertNextCell(3, e);
  }

  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double w[3];
    ArmWeights(points->GetPoint(p)[0], blended, w);
    const unsigned char j[4] = { 0, 1, 2, 0 };
    const float wf[4] = {
      static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2]), 0.0f
    };
    joints->InsertNextTypedTuple(j);
    weights->InsertNextTypedTuple(wf);
  }
  vtkNew<vtkPolyData> tube;
  tube->SetPoints(points);
  tube->SetPolys(polys);
  tube->GetPointData()->AddArray(joints);
  tube->GetPointData()->AddArray(weights);

  // Smooth normals, split at the caps' rims; the influence arrays follow the split points.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(tube);
  normals->SetFeatureAngle(60);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->Update();
  return normals->GetOutput();
}

} // namespace example
} // namespace armature

#endif
