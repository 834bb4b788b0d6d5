// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Every array of the skeleton contract missing, of the wrong type or shape, and the hierarchy
// errors: vtkForwardKinematics reports each clearly and never modifies its input.
#include "vtkForwardKinematics.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <functional>

using namespace armature_test;

int TestSkeletonBadInput(int, char*[])
{
  std::mt19937 rng(9);
  const Forest f = RandomForest(rng, 8, 1);
  struct Case
  {
    const char* Name;
    std::function<void(vtkPolyData*)> Break;
    const char* Expected;
    const char* AlsoExpected = nullptr; // a second substring of the same message
  };
  auto parents = [](vtkPolyData* s) { return s->GetPointData()->GetArray("JointParent"); };
  const Case cases[] = {
    { "no JointName",
      [](vtkPolyData* s) { s->GetPointData()->RemoveArray("JointName"); },
      "no JointName" },
    { "numeric JointName",
      [](vtkPolyData* s)
      {
        s->GetPointData()->RemoveArray("JointName");
        vtkNew<vtkFloatArray> a;
        a->SetName("JointName");
        a->SetNumberOfTuples(s->GetNumberOfPoints());
        s->GetPointData()->AddArray(a);
      },
      "JointName must be a vtkStringArray" },
    { "no JointParent",
      [](vtkPolyData* s) { s->GetPointData()->RemoveArray("JointParent"); },
      "no JointParent" },
    { "float JointParent",
      [](vtkPolyData* s)
      {
        s->GetPointData()->RemoveArray("JointParent");
        vtkNew<vtkFloatArray> a;
        a->SetName("JointParent");
        a->SetNumberOfTuples(s->GetNumberOfPoints());
        a->Fill(-1);
        s->GetPointData()->AddArray(a);
      },
      "JointParent must be an integer array" },
    { "no RestLocal",
      [](vtkPolyData* s) { s->GetPointData()->RemoveArray("RestLocal"); },
      "no RestLocal" },
    { "RestLocal with 9 components",
      [](vtkPolyData* s)
      {
        vtkNew<vtkDoubleArray> a;
        a->SetName("RestLocal");
        a->SetNumberOfComponents(9);
        a->SetNumberOfTuples(s->GetNumberOfPoints());
        s->GetPointData()->AddArray(a);
      },
      "RestLocal must have 16 components" },
    { "PoseLocal too short",
      [](vtkPolyData* s) { s->GetPointData()->GetArray("PoseLocal")->SetNumberOfTuples(3); },
      "PoseLocal has 3 tuples for 8 joints" },
    { "InverseBind singular",
      [](vtkPolyData* s)
      {
        vtkNew<vtkDoubleArray> a;
        a->SetName("InverseBind");
        a->SetNumberOfComponents(16);
        a->SetNumberOfTuples(s->GetNumberOfPoints());
        a->Fill(0);
        // Affine (bottom row 0 0 0 1) with a zero 3x3 part: singular, not projective.
        for (vtkIdType j = 0; j < a->GetNumberOfTuples(); ++j)
        {
          a->SetComponent(j, 15, 1);
        }
        s->GetPointData()->AddArray(a);
      },
      "InverseBind of joint 0",
      "is singular" },
    { "NaN RestLocal",
      [](vtkPolyData* s)
      { s->GetPointData()->GetArray("RestLocal")->SetComponent(5, 3, std::nan("")); },
      "RestLocal of joint 5",
      "has a NaN or infinite entry" },
    { "infinite PoseLocal",
      [](vtkPolyData* s)
      { s->GetPointData()->GetArray("PoseLocal")->SetComponent(1, 0, INFINITY); },
      "PoseLocal of joint 1",
      "has a NaN or infinite entry" },
    { "projective RestLocal",
      [](vtkPolyData* s) { s->GetPointData()->GetArray("RestLocal")->SetComponent(2, 12, 0.5); },
      "is not affine (bottom row 0.5 0 0 1, expected 0 0 0 1)" },
    { "self parent",
      [&](vtkPolyData* s) { parents(s)->SetComponent(4, 0, 4); },
      "joint 4 is its own parent" },
    { "dangling parent",
      [&](vtkPolyData* s) { parents(s)->SetComponent(3, 0, 42); },
      "dangling parent index 42" },
    { "cycle",
      [&](vtkPolyData* s)
      {
        // Make the root's parent one of its descendants.
        for (vtkIdType j = 0; j < 8; ++j)
        {
          if (parents(s)->GetComponent(j, 0) < 0)
          {
            for (vtkIdType k = 0; k < 8; ++k)
            {
              if (parents(s)->GetComponent(k, 0) == j)
              {
                parents(s)->SetComponent(j, 0, k);
                break;
              }
            }
          }
        }
      },
      "the hierarchy has a cycle through joint" },
    { "world overflow",
      [](vtkPolyData* s)
      {
        // Finite locals whose composition is not: every joint 1.7e308 along x of its parent.
        vtkDataArray* pose = s->GetPointData()->GetArray("PoseLocal");
        for (vtkIdType j = 0; j < pose->GetNumberOfTuples(); ++j)
        {
          pose->SetComponent(j, 3, 1.7e308);
        }
      },
      "PoseWorld of joint",
      "overflows (the chain's scales are too large)" },
    { "duplicate names",
      [](vtkPolyData* s)
      {
        vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"))
          ->SetValue(6, "joint_0");
      },
      "duplicate joint name 'joint_0'" },
    { "empty name",
      [](vtkPolyData* s)
      {
        vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"))
          ->SetValue(2, "");
      },
      "joint 2 has an empty name" },
    { "no joints", [](vtkPolyData* s) { s->Initialize(); }, "no joints" },
  };

  int failures = 0;
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);
    c.Break(skeleton);
    vtkNew<vtkPolyData> before;
    before->DeepCopy(skeleton);
    vtkNew<vtkForwardKinematics> fk;
    vtkNew<ErrorObserver> errors;
    errors->Observe(fk);
    fk->SetInputData(skeleton);
    const int ok = fk->Update(0, nullptr);
    bool pass =
      !ok && errors->HasError(c.Expected) && (!c.AlsoExpected || errors->HasError(c.AlsoExpected));
    pass = pass &&
      skeleton->GetPointData()->GetNumberOfArrays() ==
        before->GetPointData()->GetNumberOfArrays() &&
      !skeleton->GetPointData()->GetArray("PoseWorld");
    if (!pass)
    {
      std::cerr << "case '" << c.Name << "' failed: ok=" << ok << " errors: " << errors->Errors
                << "\n";
      ++failures;
    }
  }

  // A 100k-joint chain is fine (no recursion, linear time).
  {
    Forest big;
    const int n = 100000;
    for (int j = 0; j < n; ++j)
    {
      big.Parents.push_back(j == 0 ? -1 : j - 1);
      big.RestLocal.push_back(Translation(0, 1e-3, 0));
      big.PoseLocal.push_back(Translation(0, 1e-3, 0));
      big.Names.push_back("j" + std::to_string(j));
    }
    vtkNew<vtkForwardKinematics> fk;
    fk->SetInputData(MakeSkeleton(big, false));
    fk->Update();
    double p[3];
    fk->GetOutput()->GetPoint(n - 1, p);
    if (fk->GetOutput()->GetNumberOfPoints() != n || std::abs(p[1] - n * 1e-3) > 1e-9)
    {
      std::cerr << "100k-joint chain failed: y = " << p[1] << "\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
