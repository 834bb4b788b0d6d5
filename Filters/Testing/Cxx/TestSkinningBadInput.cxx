// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Bad meshes and skeletons given to vtkSkinningFilter: each is a clear error naming the
// problem (or a documented warning with a defined result), never a crash, never a modified input,
// with linear blend and with dual-quaternion skinning alike.
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <functional>

using namespace armature_test;

namespace
{

struct Case
{
  const char* Name;
  std::function<void(vtkPolyData* mesh, vtkPolyData* skeleton)> Break;
  const char* Expected; // substring of the error; nullptr: success expected
};

} // namespace

int TestSkinningBadInput(int, char*[])
{
  std::mt19937 rng(3);
  const Forest f = RandomForest(rng, 6, 1);
  const Case cases[] = {
    { "no influence arrays",
      [](vtkPolyData* m, vtkPolyData*)
      {
        for (const char* name : { "JOINTS_0", "WEIGHTS_0", "JOINTS_1", "WEIGHTS_1" })
        {
          m->GetPointData()->RemoveArray(name);
        }
      },
      "no JOINTS_0/WEIGHTS_0" },
    { "sets numbered from 1",
      [](vtkPolyData* m, vtkPolyData*)
      {
        m->GetPointData()->RemoveArray("JOINTS_0");
        m->GetPointData()->RemoveArray("WEIGHTS_0");
      },
      "numbered from 0 without gaps (found 0)" },
    { "JOINTS_0 without WEIGHTS_0",
      [](vtkPolyData* m, vtkPolyData*) { m->GetPointData()->RemoveArray("WEIGHTS_0"); },
      "has JOINTS_0 but no WEIGHTS_0" },
    { "WEIGHTS_1 without JOINTS_1",
      [](vtkPolyData* m, vtkPolyData*) { m->GetPointData()->RemoveArray("JOINTS_1"); },
      "has WEIGHTS_1 but no JOINTS_1" },
    { "mismatched components",
      [](vtkPolyData* m, vtkPolyData*)
      {
        vtkNew<vtkFloatArray> w;
        w->SetName("WEIGHTS_0");
        w->SetNumberOfComponents(3);
        w->SetNumberOfTuples(m->GetNumberOfPoints());
        w->Fill(0.3);
        m->GetPointData()->AddArray(w);
      },
      "JOINTS_0 has 4 components but WEIGHTS_0 has 3" },
    { "float joints",
      [](vtkPolyData* m, vtkPolyData*)
      {
        vtkNew<vtkFloatArray> j;
        j->SetName("JOINTS_0");
        j->SetNumberOfComponents(4);
        j->SetNumberOfTuples(m->GetNumberOfPoints());
        j->Fill(0);
        m->GetPointData()->AddArray(j);
      },
      "JOINTS_0 must be an integer array" },
    { "integer weights",
      [](vtkPolyData* m, vtkPolyData*)
      {
        vtkNew<vtkIntArray> w;
        w->SetName("WEIGHTS_0");
        w->SetNumberOfComponents(4);
        w->SetNumberOfTuples(m->GetNumberOfPoints());
        w->Fill(1);
        m->GetPointData()->AddArray(w);
      },
      "WEIGHTS_0 must be a float or double array" },
    { "short weights array",
      [](vtkPolyData* m, vtkPolyData*)
      {
        vtkNew<vtkFloatArray> w;
        w->SetName("WEIGHTS_0");
        w->SetNumberOfComponents(4);
        w->SetNumberOfTuples(3);
        w->Fill(0.25);
        m->GetPointData()->AddArray(w);
      },
      "must have one tuple per point" },
    { "joint index out of range",
      [](vtkPolyData* m, vtkPolyData*)
      {
        m->GetPointData()->GetArray("JOINTS_0")->SetComponent(17, 2, 6);
        m->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(17, 2, 0.5);
      },
      "vertex 17 references joint index 6" },
    { "negative weight",
      [](vtkPolyData* m, vtkPolyData*)
      { m->GetPointData()->GetArray("WEIGHTS_1")->SetComponent(9, 1, -0.25); },
      "vertex 9 has weight -0.25" },
    { "NaN weight",
      [](vtkPolyData* m, vtkPolyData*)
      { m->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(4, 0, std::nan("")); },
      "vertex 4 has weight nan" },
    { "infinite weight",
      [](vtkPolyData* m, vtkPolyData*)
      { m->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(4, 0, INFINITY); },
      "vertex 4 has weight inf" },
    { "gap in the sets",
      [](vtkPolyData* m, vtkPolyData*)
      {
        vtkDataArray* j = m->GetPointData()->GetArray("JOINTS_1");
        vtkDataArray* w = m->GetPointData()->GetArray("WEIGHTS_1");
        j->SetName("JOINTS_2");
        w->SetName("WEIGHTS_2");
      },
      "numbered from 0 without gaps" },
    { "cycle in the skeleton",
      [](vtkPolyData*, vtkPolyData* s)
      {
        vtkDataArray* p = s->GetPointData()->GetArray("JointParent");
        const int root = static_cast<int>(p->GetComponent(0, 0)) < 0 ? 0 : -1;
        (void)root;
        for (vtkIdType j = 0; j < p->GetNumberOfTuples(); ++j)
        {
          if (p->GetComponent(j, 0) < 0)
          {
            p->SetComponent(j, 0, (j + 1) % p->GetNumberOfTuples());
          }
        }
      },
      "invalid skeleton" },
    { "NaN pose",
      [](vtkPolyData*, vtkPolyData* s)
      { s->GetPointData()->GetArray("PoseLocal")->SetComponent(2, 5, std::nan("")); },
      "PoseLocal of joint 2" },
    { "skeleton without joints",
      [](vtkPolyData*, vtkPolyData* s) { s->Initialize(); },
      "no joints" },
    { "already posed (skinned) mesh",
      [](vtkPolyData* m, vtkPolyData* s)
      {
        vtkNew<vtkSkinningFilter> first;
        first->SetInputData(m);
        first->SetSkeletonData(s);
        first->Update();
        m->DeepCopy(first->GetOutput());
      },
      "the mesh is already posed (field array SkinnedAtTime)" },
    { "all-zero weights (warning, rest position)",
      [](vtkPolyData* m, vtkPolyData*)
      {
        for (const char* n : { "WEIGHTS_0", "WEIGHTS_1" })
        {
          for (int k = 0; k < 4; ++k)
          {
            m->GetPointData()->GetArray(n)->SetComponent(3, k, 0);
          }
        }
      },
      nullptr },
  };

  int failures = 0;
  for (const int method : { vtkSkinningFilter::LINEAR, vtkSkinningFilter::DUAL_QUATERNION })
  {
    for (const Case& c : cases)
    {
      vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, 50, 6, 2, true);
      vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);
      c.Break(mesh, skeleton);
      // Snapshot to prove the input is not modified.
      vtkNew<vtkPolyData> before;
      before->DeepCopy(mesh);

      vtkNew<vtkSkinningFilter> skin;
      vtkNew<ErrorObserver> errors;
      errors->Observe(skin);
      skin->SetMethod(method);
      skin->SetInputData(mesh);
      skin->SetSkeletonData(skeleton);
      const int ok = skin->Update(0, nullptr);
      bool pass;
      if (c.Expected)
      {
        pass = !ok && errors->HasError(c.Expected);
      }
      else
      {
        pass = ok && errors->Errors.empty() &&
          errors->Warnings.find("1 vertices have all-zero weights") != std::string::npos;
        double p[3], q[3];
        mesh->GetPoint(3, p);
        skin->GetPolyDataOutput()->GetPoint(3, q);
        pass = pass && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
        pass = pass && skin->GetNumberOfZeroWeightVertices() == 1;
      }
      for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
      {
        double p[3], q[3];
        mesh->GetPoint(v, p);
        before->GetPoint(v, q);
        pass = pass && p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
      }
      if (!pass)
      {
        std::cerr << "case '" << c.Name << "' (" << skin->GetMethodAsString()
                  << ") failed: ok=" << ok << " errors: " << errors->Errors
                  << " warnings: " << errors->Warnings << "\n";
        ++failures;
      }
    }
  }

  // No skeleton connected at all.
  {
    vtkNew<vtkSkinningFilter> skin;
    vtkNew<ErrorObserver> errors;
    errors->Observe(skin);
    errors->Observe(skin->GetExecutive());
    skin->SetInputData(MakeMesh(rng, 10, 6, 1, true));
    skin->Update();
    if (errors->Errors.empty())
    {
      std::cerr << "unconnected skeleton port gave no error\n";
      ++failures;
    }
  }

  // An empty mesh is not an error: the output is empty.
  {
    vtkNew<vtkSkinningFilter> skin;
    vtkNew<ErrorObserver> errors;
    errors->Observe(skin);
    vtkNew<vtkPolyData> empty;
    skin->SetInputData(empty);
    skin->SetSkeletonData(MakeSkeleton(f));
    if (!skin->Update(0, nullptr) || !errors->Errors.empty() ||
      skin->GetPolyDataOutput()->GetNumberOfPoints() != 0)
    {
      std::cerr << "empty mesh: " << errors->Errors << "\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
