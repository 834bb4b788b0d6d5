// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkinWeightColoring: the sample arm's weights table read back as "Weight" (by index and by
// name), the dominant joint, repeated slots, normalisation, pass-through after skinning,
// errors, and the lookup-table helpers (continuous range, distinct categorical colours).
#include "vtkSkinWeightColoring.h"

#include "../../../Examples/Common/ArmatureSampleArm.h"
#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkLookupTable.h"
#include "vtkSkinningFilter.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <cstdlib>

using namespace armature_test;

namespace
{
/// A mesh of vertices on the x axis with the sample arm's weights.
vtkSmartPointer<vtkPolyData> TableMesh(const std::vector<double>& xs)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedShortArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfComponents(4);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfComponents(4);
  for (double x : xs)
  {
    points->InsertNextPoint(x, 0.5, 0);
    double w[3];
    armature::example::ArmWeights(x, true, w);
    const unsigned short j[4] = { 0, 1, 2, 0 };
    const float wf[4] = { float(w[0]), float(w[1]), float(w[2]), 0.f };
    joints->InsertNextTypedTuple(j);
    weights->InsertNextTypedTuple(wf);
  }
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  return mesh;
}

float Value(vtkDataSet* d, const char* name, vtkIdType i)
{
  return static_cast<float>(d->GetPointData()->GetArray(name)->GetComponent(i, 0));
}
} // namespace

int TestSkinWeightColoring(int, char*[])
{
  auto arm = armature::example::MakeArmSkeleton();
  auto mesh = TableMesh({ 1, 3.5, 4, 4.5, 6, 7, 8 });

  vtkNew<vtkSkinWeightColoring> coloring;
  coloring->SetInputData(mesh);
  coloring->SetJointIndex(1);
  coloring->Update();
  vtkDataSet* out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  // The sample arm's weight table at the elbow: forearm 0.3, 0.5, 0.7.
  const float forearm[] = { 0, 0.3f, 0.5f, 0.7f, 0.9f, 0.5f, 0.1f };
  for (int i = 0; i < 7; ++i)
  {
    ARMATURE_CHECK_NEAR(Value(out, "Weight", i), forearm[i], 1e-6);
  }
  ARMATURE_CHECK(out->GetPointData()->GetScalars() == out->GetPointData()->GetArray("Weight"));
  ARMATURE_CHECK(out->GetPointData()->GetArray("WEIGHTS_0") != nullptr); // passed through
  ARMATURE_CHECK(coloring->GetNumberOfJoints() == 3);                    // largest index + 1
  ARMATURE_CHECK(coloring->GetResolvedJoint() == 1);

  // By name, through the skeleton port.
  coloring->SetJointIndex(-1);
  coloring->SetJointName("hand");
  coloring->SetSkeletonConnection(arm->GetOutputPort());
  coloring->Update();
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  ARMATURE_CHECK(coloring->GetResolvedJoint() == 2);
  ARMATURE_CHECK_NEAR(Value(out, "Weight", 6), 0.9, 1e-6);
  ARMATURE_CHECK_NEAR(Value(out, "Weight", 0), 0.0, 0);

  // Dominant joint: upper arm before the elbow, forearm after, a tie goes to the lower index.
  coloring->SetModeToDominantJoint();
  coloring->Update();
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  const int dominant[] = { 0, 0, 0, 1, 1, 1, 2 };
  for (int i = 0; i < 7; ++i)
  {
    ARMATURE_CHECK(Value(out, "DominantJoint", i) == dominant[i]);
  }
  ARMATURE_CHECK(out->GetPointData()->GetArray("Weight") == nullptr);

  // A joint in two slots is summed; all-zero weights give -1; unnormalised weights.
  vtkNew<vtkPolyData> slots;
  slots->DeepCopy(mesh);
  auto* w = slots->GetPointData()->GetArray("WEIGHTS_0");
  auto* j = slots->GetPointData()->GetArray("JOINTS_0");
  // vertex 0: 0.3 to joint 2 twice and 0.4 to joint 0: joint 2 dominates with 0.6.
  j->SetComponent(0, 0, 2);
  j->SetComponent(0, 1, 0);
  j->SetComponent(0, 2, 2);
  w->SetComponent(0, 0, 0.3);
  w->SetComponent(0, 1, 0.4);
  w->SetComponent(0, 2, 0.3);
  for (int k = 0; k < 4; ++k)
  {
    w->SetComponent(1, k, 0);                  // vertex 1: no weights
    w->SetComponent(2, k, k == 1 ? 2.0 : 0.0); // vertex 2: forearm, weight 2 (unnormalised)
  }
  coloring->SetInputData(slots);
  coloring->Update();
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  ARMATURE_CHECK(Value(out, "DominantJoint", 0) == 2);
  ARMATURE_CHECK(Value(out, "DominantJoint", 1) == -1);
  coloring->SetModeToJointWeight();
  coloring->SetJointName("forearm");
  coloring->Update();
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  ARMATURE_CHECK_NEAR(Value(out, "Weight", 2), 1.0, 1e-6);
  ARMATURE_CHECK_NEAR(Value(out, "Weight", 1), 0.0, 0);
  coloring->NormalizeWeightsOff();
  coloring->Update();
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  ARMATURE_CHECK_NEAR(Value(out, "Weight", 2), 2.0, 1e-6);
  coloring->NormalizeWeightsOn();

  // After skinning: the influence arrays pass through vtkSkinningFilter, so the posed arm
  // is coloured the same, and the time steps of the clip reach the colouring's output.
  auto animation = armature::example::MakeArmAnimation(arm->GetOutputPort());
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(armature::example::MakeArmMesh(true));
  skinning->SetSkeletonConnection(animation->GetOutputPort());
  coloring->SetInputConnection(skinning->GetOutputPort());
  coloring->SetSkeletonConnection(animation->GetOutputPort());
  coloring->SetJointName("forearm");
  coloring->UpdateTimeStep(1.0);
  out = vtkDataSet::SafeDownCast(coloring->GetOutputDataObject(0));
  ARMATURE_CHECK(out && out->GetPointData()->GetArray("Weight"));
  ARMATURE_CHECK(coloring->GetNumberOfJoints() == 3);
  double range[2];
  out->GetPointData()->GetArray("Weight")->GetRange(range);
  ARMATURE_CHECK_NEAR(range[0], 0.0, 1e-6);
  ARMATURE_CHECK_NEAR(range[1], 1.0, 1e-6);
  ARMATURE_CHECK(
    coloring->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));

  // Errors: unknown name, index out of the skeleton, no influences, mismatched arrays.
  vtkNew<ErrorObserver> observer;
  observer->Observe(coloring.GetPointer());
  coloring->SetJointName("tail");
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("no joint named 'tail'"));
  observer->Clear();
  coloring->SetJointIndex(5);
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("joint 5 is out of range"));
  observer->Clear();
  coloring->SetJointIndex(0);
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(mesh->GetPoints());
  coloring->SetInputData(bare);
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("the mesh has no JOINTS_0/WEIGHTS_0 point arrays"));
  observer->Clear();
  vtkNew<vtkPolyData> mismatched;
  mismatched->DeepCopy(mesh);
  mismatched->GetPointData()->GetArray("WEIGHTS_0")->SetNumberOfComponents(2);
  coloring->SetInputData(mismatched);
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("JOINTS_0 has 4 components but WEIGHTS_0 has 2"));
  observer->Clear();
  vtkNew<vtkPolyData> negative;
  negative->DeepCopy(mesh);
  negative->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(3, 1, -0.5);
  coloring->SetInputData(negative);
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("vertex 3 has weight -0.5"));
  observer->Clear();
  coloring->SetJointIndex(-1);
  coloring->SetJointName("forearm");
  coloring->RemoveAllInputConnections(1);
  coloring->SetInputData(mesh);
  coloring->Update();
  ARMATURE_CHECK(observer->HasError("no skeleton with a JointName array is connected"));

  // Lookup tables: weights map 0 to blue and 1 to red; joints get distinct colours.
  vtkNew<vtkLookupTable> weightTable;
  vtkSkinWeightColoring::BuildWeightLookupTable(weightTable);
  double rgb[3];
  weightTable->GetColor(0.0, rgb);
  ARMATURE_CHECK(rgb[2] > 0.9 && rgb[0] < 0.1);
  weightTable->GetColor(1.0, rgb);
  ARMATURE_CHECK(rgb[0] > 0.9 && rgb[2] < 0.1);

  vtkNew<vtkStringArray> names;
  names->InsertNextValue("upper_arm");
  names->InsertNextValue("forearm");
  names->InsertNextValue("hand");
  vtkNew<vtkLookupTable> jointTable;
  vtkSkinWeightColoring::BuildJointLookupTable(jointTable, 3, names);
  ARMATURE_CHECK(jointTable->GetIndexedLookup());
  ARMATURE_CHECK(jointTable->GetNumberOfAnnotatedValues() == 3);
  ARMATURE_CHECK(jointTable->GetAnnotation(1) == "forearm");
  jointTable->GetColor(-1, rgb);
  ARMATURE_CHECK_NEAR(rgb[0], 0.5, 1.0 / 255); // special colours are stored as bytes
  double expected[3];
  vtkSkinWeightColoring::GetJointColor(2, expected);
  jointTable->GetColor(2, rgb);
  ARMATURE_CHECK_NEAR(rgb[0], expected[0], 1.0 / 255);
  ARMATURE_CHECK_NEAR(rgb[1], expected[1], 1.0 / 255);
  ARMATURE_CHECK_NEAR(rgb[2], expected[2], 1.0 / 255);
  // A legend of some joints only: those keep their colours, the others fall to the grey.
  vtkNew<vtkIdList> shown;
  shown->InsertNextId(2);
  shown->InsertNextId(0);
  shown->InsertNextId(7); // beyond the joint count: ignored
  vtkSkinWeightColoring::BuildJointLookupTable(jointTable, 3, names, shown);
  ARMATURE_CHECK(jointTable->GetNumberOfAnnotatedValues() == 2);
  ARMATURE_CHECK(jointTable->GetAnnotation(1) == "hand");
  jointTable->GetColor(2, rgb);
  ARMATURE_CHECK_NEAR(rgb[0], expected[0], 1.0 / 255);
  ARMATURE_CHECK_NEAR(rgb[1], expected[1], 1.0 / 255);
  jointTable->GetColor(1, rgb);
  ARMATURE_CHECK_NEAR(rgb[0], 0.5, 1.0 / 255);

  // The palette's 20 colours are far apart (and from the no-weight grey); beyond it the
  // golden-angle hues still never repeat.
  auto closest = [](int count)
  {
    double worst = 1e9;
    for (int a = 0; a < count; ++a)
    {
      double ca[3];
      vtkSkinWeightColoring::GetJointColor(a, ca);
      const double grey[3] = { 0.5, 0.5, 0.5 };
      worst = std::min(worst, std::sqrt(vtkMath::Distance2BetweenPoints(ca, grey)));
      for (int b = a + 1; b < count; ++b)
      {
        double cb[3];
        vtkSkinWeightColoring::GetJointColor(b, cb);
        worst = std::min(worst, std::sqrt(vtkMath::Distance2BetweenPoints(ca, cb)));
      }
    }
    return worst;
  };
  std::cout << "smallest colour distance: 20 joints " << closest(20) << ", 64 joints "
            << closest(64) << "\n";
  ARMATURE_CHECK(closest(20) > 0.1);
  ARMATURE_CHECK(closest(64) > 0.01);

  coloring->Print(std::cout);
  return EXIT_SUCCESS;
}
