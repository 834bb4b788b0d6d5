// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkinningFilter: the sample arm's weights table through the pipeline and over time, random
// forests with 8 influences against the independent reference (double and float points),
// unstructured grids, multiblocks, pass-through and an untouched input.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>

using namespace armature_test;

namespace
{

// Points along the sample arm: rigid on each bone away from the elbow, the weights table at it.
vtkSmartPointer<vtkPolyData> ArmMesh()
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
  const double xs[] = { 1, 2, 3.5, 4, 4.5, 6, 8 };
  const float wu[] = { 1, 1, 0.7f, 0.5f, 0.3f, 0, 0 };
  const float wf[] = { 0, 0, 0.3f, 0.5f, 0.7f, 1, 0 };
  const float wh[] = { 0, 0, 0, 0, 0, 0, 1 };
  for (int i = 0; i < 7; ++i)
  {
    points->InsertNextPoint(xs[i], 0.5, 0);
    const unsigned char j[4] = { 0, 1, 2, 0 };
    const float w[4] = { wu[i], wf[i], wh[i], 0 };
    joints->InsertNextTypedTuple(j);
    weights->InsertNextTypedTuple(w);
    normals->InsertNextTuple3(0, 1, 0);
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}

// Reference skinning of a 2D point by the arm with elbow angle a and wrist angle b (z axis).
void ArmReference(double x,
  double y,
  double wu,
  double wf,
  double wh,
  double a,
  double b,
  double out[2])
{
  // Forearm: rotation a about (4,0). Hand: forearm motion, then rotation b about the wrist,
  // which sits at (4 + 3 cos a, 3 sin a) after the elbow turns.
  const double fx = 4 + std::cos(a) * (x - 4) - std::sin(a) * y;
  const double fy = std::sin(a) * (x - 4) + std::cos(a) * y;
  const double hx0 = 7 + std::cos(b) * (x - 7) - std::sin(b) * y; // wrist turn in bind space
  const double hy0 = std::sin(b) * (x - 7) + std::cos(b) * y;
  const double hx = 4 + std::cos(a) * (hx0 - 4) - std::sin(a) * hy0;
  const double hy = std::sin(a) * (hx0 - 4) + std::cos(a) * hy0;
  out[0] = wu * x + wf * fx + wh * hx;
  out[1] = wu * y + wf * fy + wh * hy;
}

} // namespace

int TestSkinningFilter(int, char*[])
{
  // --- Sample arm animated at the elbow and wrist, sampled between keys.
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<vtkKeyframeAnimation> anim;
  anim->SetInputConnection(arm->GetOutputPort());
  anim->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  anim->AddRotationKey("forearm", 2, 90, 0, 0, 1);
  anim->AddRotationKey("hand", 0, 0, 0, 0, 1);
  anim->AddRotationKey("hand", 2, -60, 0, 0, 1);

  vtkSmartPointer<vtkPolyData> mesh = ArmMesh();
  const vtkMTimeType meshTime = mesh->GetMTime();
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(mesh);
  skin->SetSkeletonConnection(anim->GetOutputPort());
  skin->UpdateInformation();
  vtkInformation* info = skin->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  ARMATURE_CHECK(info->Has(SDDP::TIME_STEPS()) && info->Length(SDDP::TIME_STEPS()) == 2);
  double range[2];
  info->Get(SDDP::TIME_RANGE(), range);
  ARMATURE_CHECK(range[0] == 0 && range[1] == 2);

  vtkSmartPointer<vtkPoints> held;
  for (double t : { 0.0, 0.5, 1.3, 2.0 })
  {
    ARMATURE_CHECK(skin->UpdateTimeStep(t));
    vtkPolyData* out = skin->GetPolyDataOutput();
    ARMATURE_CHECK(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t);
    // The posed mesh says so: SkinnedAtTime holds the skeleton's time step.
    vtkDataArray* skinnedAt = out->GetFieldData()->GetArray("SkinnedAtTime");
    ARMATURE_CHECK(skinnedAt && skinnedAt->GetNumberOfTuples() == 1 &&
      skinnedAt->GetNumberOfComponents() == 1 && skinnedAt->GetTuple1(0) == t);
    ARMATURE_CHECK(!mesh->GetFieldData()->GetArray("SkinnedAtTime"));
    ARMATURE_CHECK(out->GetPoints()->GetDataType() == VTK_DOUBLE);
    const double a = (t / 2) * M_PI / 2, b = -(t / 2) * M_PI / 3;
    vtkDataArray* w = mesh->GetPointData()->GetArray("WEIGHTS_0");
    for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3], e[2];
      mesh->GetPoint(v, p);
      out->GetPoint(v, q);
      ArmReference(
        p[0], p[1], w->GetComponent(v, 0), w->GetComponent(v, 1), w->GetComponent(v, 2), a, b, e);
      ARMATURE_CHECK_NEAR(q[0], e[0], 1e-6); // float weights
      ARMATURE_CHECK_NEAR(q[1], e[1], 1e-6);
    }
    // Rigid vertices: the normal turns with the bone.
    double n[3];
    out->GetPointData()->GetNormals()->GetTuple(5, n);
    ARMATURE_CHECK_NEAR(n[0], -std::sin(a), 1e-6);
    ARMATURE_CHECK_NEAR(n[1], std::cos(a), 1e-6);
    if (t == 0.5)
    {
      held = out->GetPoints(); // a user holding an old output must not see it change
    }
  }
  double heldP[3], e[2];
  held->GetPoint(5, heldP);
  ArmReference(6, 0.5, 0, 1, 0, 0.25 * M_PI / 2, -0.25 * M_PI / 3, e);
  ARMATURE_CHECK_NEAR(heldP[0], e[0], 1e-6);
  ARMATURE_CHECK(mesh->GetMTime() == meshTime);
  double p0[3];
  mesh->GetPoint(5, p0);
  ARMATURE_CHECK(p0[0] == 6 && p0[1] == 0.5);
  ARMATURE_CHECK(skin->GetPolyDataOutput()->GetPointData()->GetArray("JOINTS_0") ==
    mesh->GetPointData()->GetArray("JOINTS_0"));
  ARMATURE_CHECK(skin->GetPolyDataOutput()->GetVerts() == mesh->GetVerts());

  // --- Random forests, 8 influences per vertex in two sets, double and float points.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 6; ++trial)
  {
    const bool floatPoints = trial % 2 == 1;
    const Forest f = RandomForest(rng, 32, 1 + trial % 3);
    vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);
    vtkSmartPointer<vtkPolyData> m = MakeMesh(rng, 2000, 32, 2, floatPoints);
    vtkNew<vtkSkinningFilter> s;
    s->SetInputData(m);
    s->SetSkeletonData(skeleton);
    s->Update();
    vtkPolyData* out = s->GetPolyDataOutput();
    ARMATURE_CHECK(out->GetPoints()->GetDataType() == (floatPoints ? VTK_FLOAT : VTK_DOUBLE));
    const double err = MaxRelativeError(f, m, out);
    // A skeleton without time: SkinnedAtTime is NaN.
    vtkDataArray* untimed = out->GetFieldData()->GetArray("SkinnedAtTime");
    ARMATURE_CHECK(untimed && std::isnan(untimed->GetTuple1(0)));
    ARMATURE_CHECK(err < (floatPoints ? 1e-6 : 1e-9));

    // The same mesh as an unstructured grid, and as two blocks of a multiblock.
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(m->GetPoints());
    grid->GetPointData()->ShallowCopy(m->GetPointData());
    s->SetInputData(grid);
    s->Update();
    auto* gridOut = vtkUnstructuredGrid::SafeDownCast(s->GetOutputDataObject(0));
    ARMATURE_CHECK(gridOut && MaxRelativeError(f, m, gridOut) < (floatPoints ? 1e-6 : 1e-9));

    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, m);
    blocks->SetBlock(1, grid);
    s->SetInputData(blocks);
    s->Update();
    auto* blocksOut = vtkMultiBlockDataSet::SafeDownCast(s->GetOutputDataObject(0));
    ARMATURE_CHECK(blocksOut && blocksOut->GetNumberOfBlocks() == 2);
    ARMATURE_CHECK(
      MaxRelativeError(f, m, vtkPointSet::SafeDownCast(blocksOut->GetBlock(0))) < 1e-6);
    ARMATURE_CHECK(vtkUnstructuredGrid::SafeDownCast(blocksOut->GetBlock(1)) != nullptr);
    ARMATURE_CHECK(
      MaxRelativeError(f, m, vtkPointSet::SafeDownCast(blocksOut->GetBlock(1))) < 1e-6);
    for (unsigned int k = 0; k < 2; ++k) // every block says it is posed
    {
      auto* block = vtkPointSet::SafeDownCast(blocksOut->GetBlock(k));
      ARMATURE_CHECK(block && block->GetFieldData()->GetArray("SkinnedAtTime"));
    }
  }

  // --- Weights that do not sum to one are normalised unless told otherwise.
  vtkSmartPointer<vtkPolyData> doubled = ArmMesh();
  vtkDataArray* w = doubled->GetPointData()->GetArray("WEIGHTS_0");
  for (vtkIdType v = 0; v < w->GetNumberOfTuples(); ++v)
  {
    for (int k = 0; k < 4; ++k)
    {
      w->SetComponent(v, k, 2 * w->GetComponent(v, k));
    }
  }
  vtkNew<vtkSkinningFilter> norm;
  norm->SetInputData(doubled);
  norm->SetSkeletonConnection(anim->GetOutputPort());
  norm->UpdateTimeStep(2.0);
  skin->UpdateTimeStep(2.0);
  for (vtkIdType v = 0; v < doubled->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    norm->GetPolyDataOutput()->GetPoint(v, a);
    skin->GetPolyDataOutput()->GetPoint(v, b);
    ARMATURE_CHECK_NEAR(a[0], b[0], 1e-12);
    ARMATURE_CHECK_NEAR(a[1], b[1], 1e-12);
  }
  norm->NormalizeWeightsOff();
  norm->UpdateTimeStep(2.0);
  double a[3], b[3];
  norm->GetPolyDataOutput()->GetPoint(0, a); // rigid on the upper arm, weight 2: scaled by 2
  skin->GetPolyDataOutput()->GetPoint(0, b);
  ARMATURE_CHECK_NEAR(a[0], 2 * b[0], 1e-12);

  // --- Per time step: the output point and normal arrays are reused (no fresh allocation per
  // frame) yet hold the new pose, and the topology is the input's, shared.
  vtkSmartPointer<vtkPolyData> stepMesh = ArmMesh();
  vtkNew<vtkCellArray> verts;
  for (vtkIdType v = 0; v < stepMesh->GetNumberOfPoints(); ++v)
  {
    verts->InsertNextCell(1, &v);
  }
  stepMesh->SetVerts(verts);
  vtkNew<vtkSkinningFilter> steps;
  steps->SetInputData(stepMesh);
  steps->SetSkeletonConnection(anim->GetOutputPort());
  steps->UpdateTimeStep(1.0);
  vtkDataArray* points1 = steps->GetPolyDataOutput()->GetPoints()->GetData();
  vtkDataArray* normals1 = steps->GetPolyDataOutput()->GetPointData()->GetNormals();
  double p1[3];
  points1->GetTuple(6, p1);
  steps->UpdateTimeStep(2.0);
  vtkPolyData* out2 = steps->GetPolyDataOutput();
  ARMATURE_CHECK(out2->GetPoints()->GetData() == points1);
  ARMATURE_CHECK(out2->GetPointData()->GetNormals() == normals1);
  ARMATURE_CHECK(out2->GetVerts() == stepMesh->GetVerts());
  double p2[3];
  out2->GetPoint(6, p2);
  ARMATURE_CHECK(std::abs(p2[0] - p1[0]) + std::abs(p2[1] - p1[1]) > 1e-3); // a new pose
  skin->UpdateTimeStep(2.0);
  double expected[3];
  skin->GetPolyDataOutput()->GetPoint(6, expected);
  ARMATURE_CHECK_NEAR(p2[0], expected[0], 1e-12);
  ARMATURE_CHECK_NEAR(p2[1], expected[1], 1e-12);
  return EXIT_SUCCESS;
}
