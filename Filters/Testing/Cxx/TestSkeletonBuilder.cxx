// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonBuilder re-creates the worked examples of docs/DataContract.md: the 2D arm (v_h =
// (1,0) in hand space is (8,0) in upper-arm space) and the pelvis / spine / clavicle chain.
#include "vtkSkeletonBuilder.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdlib>

using namespace armature_test;

namespace
{
M16 Tuple(vtkPolyData* s, const char* name, vtkIdType j)
{
  M16 m{};
  vtkDataArray::SafeDownCast(s->GetPointData()->GetArray(name))->GetTuple(j, m.data());
  return m;
}
} // namespace

int TestSkeletonBuilder(int, char*[])
{
  // The 2D arm.
  vtkNew<vtkSkeletonBuilder> arm;
  ARMATURE_CHECK(arm->AddJoint("upper_arm", nullptr, 0, 0, 0) == 0);
  ARMATURE_CHECK(arm->AddJoint("forearm", "upper_arm", 4, 0, 0) == 1);
  ARMATURE_CHECK(arm->AddJoint("hand", "forearm", 3, 0, 0) == 2);
  arm->Update();
  vtkPolyData* s = arm->GetOutput();
  ARMATURE_CHECK(s->GetNumberOfPoints() == 3);
  ARMATURE_CHECK(s->GetNumberOfLines() == 2);
  double p[3];
  s->GetPoint(2, p);
  ARMATURE_CHECK_NEAR(p[0], 7.0, 0);
  // v_h = (1,0) in hand space: PoseWorld of the hand maps it to (8,0) in upper-arm space.
  const double vh[3] = { 1, 0, 0 };
  auto v = Apply(Tuple(s, "PoseWorld", 2), vh);
  ARMATURE_CHECK_NEAR(v[0], 8.0, 0);
  ARMATURE_CHECK_NEAR(v[1], 0.0, 0);
  // Inverse bind of the hand translates by -7 (derived top-down).
  ARMATURE_CHECK_NEAR(Tuple(s, "InverseBind", 2)[3], -7.0, 0);
  ARMATURE_CHECK_NEAR(Tuple(s, "InverseBind", 1)[3], -4.0, 0);
  // Lines are (parent, child).
  vtkNew<vtkIdList> ids;
  s->GetLines()->InitTraversal();
  s->GetLines()->GetNextCell(ids);
  ARMATURE_CHECK(ids->GetId(0) == 0 && ids->GetId(1) == 1);
  auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
  ARMATURE_CHECK(names && names->GetValue(2) == "hand");
  ARMATURE_CHECK(s->GetPointData()->GetArray("JointParent")->GetComponent(2, 0) == 1);

  // Bend the elbow 90 degrees: the hand joint moves to (4,3), the hand vertex to (4,4).
  ARMATURE_CHECK(arm->SetJointRotation("forearm", 90, 0, 0, 1));
  arm->Update();
  s = arm->GetOutput();
  s->GetPoint(2, p);
  ARMATURE_CHECK_NEAR(p[0], 4.0, 1e-15);
  ARMATURE_CHECK_NEAR(p[1], 3.0, 1e-15);
  v = Apply(Tuple(s, "PoseWorld", 2), vh);
  ARMATURE_CHECK_NEAR(v[0], 4.0, 1e-15);
  ARMATURE_CHECK_NEAR(v[1], 4.0, 1e-15);
  // Skinning = PoseWorld * InverseBind takes the bind-pose vertex (8,0) to the same place.
  const double vd[3] = { 8, 0, 0 };
  v = Apply(Tuple(s, "Skinning", 2), vd);
  ARMATURE_CHECK_NEAR(v[0], 4.0, 1e-14);
  ARMATURE_CHECK_NEAR(v[1], 4.0, 1e-14);
  // PoseLocal = RestLocal * R (M_ip M_il).
  const M16 expected = Multiply(Translation(4, 0, 0), Rotation(M_PI / 2, 0, 0, 1));
  const M16 got = Tuple(s, "PoseLocal", 1);
  for (int i = 0; i < 16; ++i)
  {
    ARMATURE_CHECK_NEAR(got[i], expected[i], 1e-15);
  }

  // Pelvis -> spine -> clavicle, added child-first, with rotated rest transforms (TRS form).
  vtkNew<vtkSkeletonBuilder> chain;
  const double qz45[4] = { 0, 0, std::sin(M_PI / 8), std::cos(M_PI / 8) };
  const double qx90[4] = { std::sin(M_PI / 4), 0, 0, std::cos(M_PI / 4) };
  const double one[3] = { 1, 1, 1 };
  const double tClavicle[3] = { 0.2, 0.5, 0 };
  const double tSpine[3] = { 0, 1, 0 };
  const double tPelvis[3] = { 0, 10, 0 };
  ARMATURE_CHECK(chain->AddJointTRS("clavicle", "spine", tClavicle, qx90, one) == 0);
  ARMATURE_CHECK(chain->AddJointTRS("spine", "pelvis", tSpine, qz45, one) == 1);
  ARMATURE_CHECK(chain->AddJointTRS("pelvis", nullptr, tPelvis, qz45, one) == 2);
  chain->Update();
  s = chain->GetOutput();
  // Clavicle world = T(pelvis) Rz45 T(spine) Rz45 T(clavicle) Rx90.
  const M16 world = Multiply(Multiply(Multiply(Translation(0, 10, 0), Rotation(M_PI / 4, 0, 0, 1)),
                               Multiply(Translation(0, 1, 0), Rotation(M_PI / 4, 0, 0, 1))),
    Multiply(Translation(0.2, 0.5, 0), Rotation(M_PI / 2, 1, 0, 0)));
  const M16 clavicle = Tuple(s, "PoseWorld", 0);
  for (int i = 0; i < 16; ++i)
  {
    ARMATURE_CHECK_NEAR(clavicle[i], world[i], 1e-14);
  }
  const M16 inverse = Tuple(s, "InverseBind", 0);
  const M16 identity = Multiply(inverse, world);
  for (int i = 0; i < 16; ++i)
  {
    ARMATURE_CHECK_NEAR(identity[i], (i % 5 == 0) ? 1.0 : 0.0, 1e-14);
  }

  // Errors: duplicate names, a parent that does not exist, partial inverse binds.
  vtkNew<ErrorObserver> errors;
  errors->Observe(chain);
  ARMATURE_CHECK(chain->AddJoint("spine", nullptr, 0, 0, 0) == -1);
  ARMATURE_CHECK(errors->HasError("duplicate joint name 'spine'"));
  ARMATURE_CHECK(chain->AddJoint("", nullptr, 0, 0, 0) == -1);
  chain->AddJoint("tail", "hips", 0, -1, 0);
  errors->Clear();
  chain->Update();
  ARMATURE_CHECK(errors->HasError("parent 'hips'"));
  chain->RemoveAllJoints();
  chain->AddJoint("a", nullptr, 0, 0, 0);
  chain->AddJoint("b", "a", 1, 0, 0);
  const double ib[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  chain->SetJointInverseBind("b", ib);
  errors->Clear();
  chain->Update();
  ARMATURE_CHECK(errors->HasError("1 of 2 joints have an inverse bind matrix"));
  chain->SetJointInverseBind("a", ib);
  errors->Clear();
  chain->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  // Given inverse binds are kept: Skinning of b = T(1,0,0) * I.
  ARMATURE_CHECK_NEAR(Tuple(chain->GetOutput(), "Skinning", 1)[3], 1.0, 0);
  return EXIT_SUCCESS;
}
