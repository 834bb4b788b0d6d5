// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkForwardKinematics on random forests (children stored before parents) against the
// independent reference; the input is never modified and extra arrays pass through.
#include "vtkForwardKinematics.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <cstdlib>

using namespace armature_test;

int TestForwardKinematicsFilter(int, char*[])
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial)
  {
    const Forest f = RandomForest(rng, 30 + trial, 1 + trial % 3);
    vtkSmartPointer<vtkPolyData> input = MakeSkeleton(f);
    // Scramble the input's points so the filter must recompute them.
    for (vtkIdType j = 0; j < input->GetNumberOfPoints(); ++j)
    {
      input->GetPoints()->SetPoint(j, 0, 0, 0);
    }
    vtkNew<vtkFloatArray> extra;
    extra->SetName("Stiffness");
    extra->SetNumberOfTuples(input->GetNumberOfPoints());
    extra->FillValue(0.5f);
    input->GetPointData()->AddArray(extra);
    const vtkMTimeType inputTime = input->GetMTime();
    vtkDataArray* inputPose = input->GetPointData()->GetArray("PoseLocal");

    vtkNew<vtkForwardKinematics> fk;
    fk->SetInputData(input);
    fk->Update();
    vtkPolyData* out = fk->GetOutput();
    ARMATURE_CHECK(out->GetNumberOfPoints() == input->GetNumberOfPoints());
    ARMATURE_CHECK(
      out->GetNumberOfLines() == static_cast<vtkIdType>(f.Parents.size()) - (1 + trial % 3));
    ARMATURE_CHECK(out->GetPointData()->GetArray("Stiffness") == extra.Get());

    const auto world = World(f.Parents, f.PoseLocal);
    const auto skinning = SkinningMatrices(f);
    const auto rest = World(f.Parents, f.RestLocal);
    vtkDataArray* pw = out->GetPointData()->GetArray("PoseWorld");
    vtkDataArray* sk = out->GetPointData()->GetArray("Skinning");
    vtkDataArray* ib = out->GetPointData()->GetArray("InverseBind");
    ARMATURE_CHECK(pw && sk && ib);
    for (std::size_t j = 0; j < f.Parents.size(); ++j)
    {
      double a[16], b[16], c[16];
      pw->GetTuple(j, a);
      sk->GetTuple(j, b);
      ib->GetTuple(j, c);
      const M16 ibRef = Inverse(rest[j]);
      for (int i = 0; i < 16; ++i)
      {
        ARMATURE_CHECK_NEAR(a[i], world[j][i], 1e-10 * (1 + std::abs(world[j][i])));
        ARMATURE_CHECK_NEAR(b[i], skinning[j][i], 1e-10 * (1 + std::abs(skinning[j][i])));
        ARMATURE_CHECK_NEAR(c[i], ibRef[i], 1e-10 * (1 + std::abs(ibRef[i])));
      }
      double p[3];
      out->GetPoint(j, p);
      ARMATURE_CHECK_NEAR(p[0], world[j][3], 1e-10 * (1 + std::abs(world[j][3])));
      ARMATURE_CHECK_NEAR(p[2], world[j][11], 1e-10 * (1 + std::abs(world[j][11])));
    }
    // The input is untouched.
    ARMATURE_CHECK(input->GetMTime() == inputTime);
    ARMATURE_CHECK(input->GetPointData()->GetArray("PoseWorld") == nullptr);
    ARMATURE_CHECK(input->GetPointData()->GetArray("PoseLocal") == inputPose);
    double p0[3];
    input->GetPoint(0, p0);
    ARMATURE_CHECK(p0[0] == 0 && p0[1] == 0 && p0[2] == 0);

    // Editing PoseLocal takes effect (it is the source of truth).
    double m[16];
    inputPose->GetTuple(0, m);
    m[3] += 1.0;
    inputPose->SetTuple(0, m);
    inputPose->Modified();
    fk->Update();
    double a[16];
    fk->GetOutput()->GetPointData()->GetArray("PoseWorld")->GetTuple(0, a);
    const int root0 = f.Parents[0] < 0;
    if (root0)
    {
      ARMATURE_CHECK_NEAR(a[3], world[0][3] + 1.0, 1e-10 * (1 + std::abs(world[0][3])));
    }
  }

  // Without PoseLocal the skeleton is in its rest pose: every Skinning matrix is identity.
  const Forest f = RandomForest(rng, 12, 2);
  vtkNew<vtkForwardKinematics> fk;
  fk->SetInputData(MakeSkeleton(f, false));
  fk->Update();
  vtkDataArray* sk = fk->GetOutput()->GetPointData()->GetArray("Skinning");
  for (vtkIdType j = 0; j < sk->GetNumberOfTuples(); ++j)
  {
    double b[16];
    sk->GetTuple(j, b);
    for (int i = 0; i < 16; ++i)
    {
      ARMATURE_CHECK_NEAR(b[i], i % 5 == 0 ? 1.0 : 0.0, 1e-12);
    }
  }
  return EXIT_SUCCESS;
}
