// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkinningFilter with Method DUAL_QUATERNION: the candy-wrapper cylinder through the
// pipeline and over time (DQS keeps the mid cross-section, LBS collapses it), equality with
// LBS on single-joint vertices of random forests, a scaled joint (two-phase fallback, equal
// to LBS when no joint rotates), multiblocks, the method option and PrintSelf.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkMultiBlockDataSet.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace armature_test;

namespace
{

constexpr int Rings = 33; // x = 0, 0.25, ..., 8; ring 16 at x = 4
constexpr int Sides = 48;

// A radius-1 cylinder along x, weights blending linearly from joint 0 to joint 1 over [2, 6].
vtkSmartPointer<vtkPolyData> Cylinder()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkUnsignedCharArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int r = 0; r < Rings; ++r)
  {
    const double x = 0.25 * r;
    const float w1 = static_cast<float>(std::min(1.0, std::max(0.0, (x - 2) / 4)));
    for (int s = 0; s < Sides; ++s)
    {
      const double a = 2 * M_PI * s / Sides;
      points->InsertNextPoint(x, std::cos(a), std::sin(a));
      normals->InsertNextTuple3(0, std::cos(a), std::sin(a));
      const unsigned char j[4] = { 0, 1, 0, 0 };
      const float w[4] = { 1 - w1, w1, 0, 0 };
      joints->InsertNextTypedTuple(j);
      weights->InsertNextTypedTuple(w);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int r = 0; r + 1 < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const vtkIdType q[4] = { r * Sides + s,
        r * Sides + (s + 1) % Sides,
        (r + 1) * Sides + (s + 1) % Sides,
        (r + 1) * Sides + s };
      quads->InsertNextCell(4, q);
    }
  }
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}

// Vector area of ring r of a skinned cylinder.
double RingArea(vtkPointSet* mesh, int r)
{
  double a[3] = { 0, 0, 0 };
  for (int s = 0; s < Sides; ++s)
  {
    double p[3], q[3];
    mesh->GetPoint(r * Sides + s, p);
    mesh->GetPoint(r * Sides + (s + 1) % Sides, q);
    a[0] += p[1] * q[2] - p[2] * q[1];
    a[1] += p[2] * q[0] - p[0] * q[2];
    a[2] += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

double MaxPointDifference(vtkPointSet* a, vtkPointSet* b)
{
  double worst = 0;
  for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    a->GetPoint(v, p);
    b->GetPoint(v, q);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(p[k] - q[k]) / std::max(1.0, std::abs(q[k])));
    }
  }
  return worst;
}

} // namespace

int TestSkinningDualQuaternion(int, char*[])
{
  // --- The option.
  vtkNew<vtkSkinningFilter> skin;
  ARMATURE_CHECK(skin->GetMethod() == vtkSkinningFilter::LINEAR);
  skin->SetMethodToDualQuaternion();
  ARMATURE_CHECK(skin->GetMethod() == vtkSkinningFilter::DUAL_QUATERNION);
  ARMATURE_CHECK(std::string(skin->GetMethodAsString()) == "DualQuaternion");
  skin->SetMethod(7);
  ARMATURE_CHECK(skin->GetMethod() == vtkSkinningFilter::DUAL_QUATERNION); // clamped
  skin->SetMethodToLinear();
  ARMATURE_CHECK(std::string(skin->GetMethodAsString()) == "Linear");
  std::ostringstream printed;
  skin->Print(printed);
  ARMATURE_CHECK(printed.str().find("Method: Linear") != std::string::npos);

  // --- Twist 180 degrees at the middle of the cylinder.
  vtkNew<vtkSkeletonBuilder> twist;
  twist->AddJoint("root", nullptr, 0, 0, 0);
  twist->AddJoint("twist", "root", 4, 0, 0);
  twist->SetJointRotation("twist", 180, 1, 0, 0);
  vtkSmartPointer<vtkPolyData> cylinder = Cylinder();
  const double rest = RingArea(cylinder, 16);
  ARMATURE_CHECK_NEAR(rest, 0.5 * Sides * std::sin(2 * M_PI / Sides), 1e-12);
  skin->SetInputData(cylinder);
  skin->SetSkeletonConnection(twist->GetOutputPort());
  skin->Update();
  const double linear = RingArea(skin->GetPolyDataOutput(), 16);
  vtkNew<vtkSkinningFilter> dqs;
  dqs->SetMethodToDualQuaternion();
  dqs->SetInputData(cylinder);
  dqs->SetSkeletonConnection(twist->GetOutputPort());
  dqs->Update();
  vtkPolyData* dqsOut = dqs->GetPolyDataOutput();
  const double dual = RingArea(dqsOut, 16);
  std::cout << "mid-ring area: rest " << rest << ", LBS " << linear << ", DQS " << dual << "\n";
  ARMATURE_CHECK(std::abs(dual - rest) / rest < 0.05);
  ARMATURE_CHECK(linear < 0.5 * rest);
  for (int r = 0; r < Rings; ++r)
  {
    ARMATURE_CHECK(std::abs(RingArea(dqsOut, r) - rest) / rest < 0.05);
  }
  // Normals stay unit and radial (rotated about the axis).
  vtkDataArray* normals = dqsOut->GetPointData()->GetNormals();
  ARMATURE_CHECK(normals && normals != cylinder->GetPointData()->GetNormals());
  for (vtkIdType v = 0; v < dqsOut->GetNumberOfPoints(); ++v)
  {
    double n[3], p[3];
    normals->GetTuple(v, n);
    dqsOut->GetPoint(v, p);
    ARMATURE_CHECK_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-6);
    ARMATURE_CHECK_NEAR(n[0], 0.0, 1e-6);
    ARMATURE_CHECK_NEAR(n[1], p[1], 1e-6); // on a unit cylinder about x, the normal is (0, y, z)
    ARMATURE_CHECK_NEAR(n[2], p[2], 1e-6);
  }
  // The input is untouched.
  double p0[3];
  cylinder->GetPoint(16 * Sides + 3, p0);
  ARMATURE_CHECK_NEAR(p0[1], std::cos(2 * M_PI * 3 / Sides), 0);

  // --- Animated: the twist keyed 0, 90, 180 degrees at t = 0, 0.5, 1; the DQS palette is
  // rebuilt per time step.
  vtkNew<vtkSkeletonBuilder> still;
  still->AddJoint("root", nullptr, 0, 0, 0);
  still->AddJoint("twist", "root", 4, 0, 0);
  vtkNew<vtkKeyframeAnimation> anim;
  anim->SetInputConnection(still->GetOutputPort());
  anim->AddRotationKey("twist", 0, 0, 1, 0, 0);
  anim->AddRotationKey("twist", 0.5, 90, 1, 0, 0);
  anim->AddRotationKey("twist", 1, 180, 1, 0, 0);
  dqs->SetSkeletonConnection(anim->GetOutputPort());
  for (double t : { 0.0, 0.5, 1.0, 0.25 })
  {
    ARMATURE_CHECK(dqs->UpdateTimeStep(t));
    vtkPolyData* out = dqs->GetPolyDataOutput();
    ARMATURE_CHECK(std::abs(RingArea(out, 16) - rest) / rest < 0.05);
    if (t == 1.0)
    {
      continue; // 180 degrees: either way round is right
    }
    // At the mid ring (0.5 / 0.5) DQS turns by half the twist: check one point.
    const double half = 0.5 * t * M_PI; // twist angle t * 180 degrees, halved
    double p[3];
    out->GetPoint(16 * Sides, p); // rest (4, 1, 0)
    ARMATURE_CHECK_NEAR(p[1], std::cos(half), 1e-6);
    ARMATURE_CHECK_NEAR(p[2], std::sin(half), 1e-6);
  }

  // --- Random forests (with scale): single-joint vertices skin exactly as with LBS.
  std::mt19937 rng(9);
  for (int trial = 0; trial < 3; ++trial)
  {
    const Forest f = RandomForest(rng, 24, 1 + trial);
    vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);
    vtkSmartPointer<vtkPolyData> m = MakeMesh(rng, 3000, 24, 1, false);
    vtkDataArray* w = m->GetPointData()->GetArray("WEIGHTS_0");
    for (vtkIdType v = 0; v < m->GetNumberOfPoints(); ++v)
    {
      w->SetComponent(v, 0, 1.0);
      for (int k = 1; k < 4; ++k)
      {
        w->SetComponent(v, k, 0.0);
      }
    }
    vtkNew<vtkSkinningFilter> l;
    l->SetInputData(m);
    l->SetSkeletonData(skeleton);
    l->Update();
    vtkNew<vtkSkinningFilter> d;
    d->SetMethodToDualQuaternion();
    d->SetInputData(m);
    d->SetSkeletonData(skeleton);
    d->Update();
    ARMATURE_CHECK(MaxPointDifference(d->GetPolyDataOutput(), l->GetPolyDataOutput()) < 1e-12);
    ARMATURE_CHECK(MaxRelativeError(f, m, d->GetPolyDataOutput()) < 1e-9);

    // A multiblock of the same mesh twice: each block as the mesh alone.
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, m);
    blocks->SetBlock(1, m);
    d->SetInputData(blocks);
    d->Update();
    auto* out = vtkMultiBlockDataSet::SafeDownCast(d->GetOutputDataObject(0));
    ARMATURE_CHECK(out && out->GetNumberOfBlocks() == 2);
    for (unsigned int b = 0; b < 2; ++b)
    {
      ARMATURE_CHECK(MaxPointDifference(vtkPointSet::SafeDownCast(out->GetBlock(b)),
                       l->GetPolyDataOutput()) < 1e-12);
    }
  }

  // --- A joint scaled in place (no rotation anywhere): the two-phase fallback blends the
  // stretch linearly about the joint, which is then exactly LBS.
  vtkNew<vtkSkeletonBuilder> scaled;
  scaled->AddJoint("root", nullptr, 0, 0, 0);
  scaled->AddJoint("twist", "root", 4, 0, 0);
  const double pose[16] = { 2, 0, 0, 4, 0, 1.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1 };
  ARMATURE_CHECK(scaled->SetJointPoseLocal("twist", pose));
  vtkNew<vtkSkinningFilter> ls;
  ls->SetInputData(cylinder);
  ls->SetSkeletonConnection(scaled->GetOutputPort());
  ls->Update();
  vtkNew<vtkSkinningFilter> ds;
  ds->SetMethodToDualQuaternion();
  ds->SetInputData(cylinder);
  ds->SetSkeletonConnection(scaled->GetOutputPort());
  ds->Update();
  ARMATURE_CHECK(MaxPointDifference(ds->GetPolyDataOutput(), ls->GetPolyDataOutput()) < 1e-12);
  // ... and it really moved: the far end is stretched to x = 4 + 2 * 4 = 12.
  double end[3];
  ds->GetPolyDataOutput()->GetPoint((Rings - 1) * Sides, end);
  ARMATURE_CHECK_NEAR(end[0], 12.0, 1e-12);
  ARMATURE_CHECK_NEAR(end[1], 1.5, 1e-12);

  // Scale and twist together: rings keep their shape up to the blended stretch (finite,
  // the far end exactly the joint's matrix).
  const double c = std::cos(M_PI), s = std::sin(M_PI);
  const double twistScale[16] = {
    1, 0, 0, 4, 0, 1.5 * c, -1.5 * s, 0, 0, 1.5 * s, 1.5 * c, 0, 0, 0, 0, 1
  };
  ARMATURE_CHECK(scaled->SetJointPoseLocal("twist", twistScale));
  ds->Update();
  ls->Update();
  ds->GetPolyDataOutput()->GetPoint((Rings - 1) * Sides, end);
  double lend[3];
  ls->GetPolyDataOutput()->GetPoint((Rings - 1) * Sides, lend);
  ARMATURE_CHECK_NEAR(end[1], lend[1], 1e-12);
  ARMATURE_CHECK_NEAR(end[1], -1.5, 1e-12);
  // The mid ring: DQS keeps a radius of (1 + 1.5) / 2 = 1.25 (half stretch, quarter turn)
  // where LBS collapses it.
  const double mid = RingArea(ds->GetPolyDataOutput(), 16);
  ARMATURE_CHECK(std::abs(mid - 1.25 * 1.25 * rest) / (1.25 * 1.25 * rest) < 0.05);
  ARMATURE_CHECK(RingArea(ls->GetPolyDataOutput(), 16) < 0.5 * rest);
  return EXIT_SUCCESS;
}
