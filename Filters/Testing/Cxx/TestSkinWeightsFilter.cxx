// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkinWeights and vtkSkinWeightTools on the sample arm: array layout, partition of unity,
// rigid far from the joints, the nearest-bone closed form, skinning the arm bent with the
// computed weights without artefacts (every triangle outward-facing, none collapsed), the
// tools' guarantees, progress and abort, bad input.
#include "vtkSkeletonBuilder.h"
#include "vtkSkinWeightTools.h"
#include "vtkSkinWeights.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCallbackCommand.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace armature_test;

namespace
{

constexpr int Rings = 17; // the sample arm: x = 0, 0.5, ..., 8
constexpr int Sides = 16;
constexpr double Radius = 0.4;

// The sample arm's tube (as armature-sample-arm writes it) without weights.
vtkSmartPointer<vtkPolyData> ArmTube()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int r = 0; r < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const double a = 2 * M_PI * s / Sides;
      points->InsertNextPoint(0.5 * r, Radius * std::cos(a), Radius * std::sin(a));
      normals->InsertNextTuple3(0, std::cos(a), std::sin(a));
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
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}

double Weight(vtkPolyData* mesh, vtkIdType v, int joint)
{
  double w = 0;
  for (int s = 0;; ++s)
  {
    vtkDataArray* ja = mesh->GetPointData()->GetArray(("JOINTS_" + std::to_string(s)).c_str());
    vtkDataArray* wa = mesh->GetPointData()->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
    if (!ja || !wa)
    {
      return w;
    }
    for (int k = 0; k < 4; ++k)
    {
      if (static_cast<int>(ja->GetComponent(v, k)) == joint)
      {
        w += wa->GetComponent(v, k);
      }
    }
  }
}

// Checks JOINTS_s unsigned short / WEIGHTS_s float, 4 components, `sets` sets; weights
// non-negative, sorted, summing to 1 (float). Returns the largest |sum - 1|, or -1 on a
// layout error.
double CheckLayout(vtkPolyData* mesh, int sets)
{
  vtkPointData* pd = mesh->GetPointData();
  double worst = 0;
  for (int s = 0; s < sets; ++s)
  {
    vtkDataArray* ja = pd->GetArray(("JOINTS_" + std::to_string(s)).c_str());
    vtkDataArray* wa = pd->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
    if (!ja || !wa || ja->GetDataType() != VTK_UNSIGNED_SHORT || wa->GetDataType() != VTK_FLOAT ||
      ja->GetNumberOfComponents() != 4 || wa->GetNumberOfComponents() != 4 ||
      wa->GetNumberOfTuples() != mesh->GetNumberOfPoints())
    {
      return -1;
    }
  }
  if (pd->GetArray(("JOINTS_" + std::to_string(sets)).c_str()))
  {
    return -1;
  }
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    double sum = 0, previous = 2;
    for (int s = 0; s < sets; ++s)
    {
      vtkDataArray* wa = pd->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
      for (int k = 0; k < 4; ++k)
      {
        const double w = wa->GetComponent(v, k);
        if (w < 0 || w > previous)
        {
          return -1;
        }
        previous = w;
        sum += w;
      }
    }
    worst = std::max(worst, std::abs(sum - 1));
  }
  return worst;
}

// Closest point on the polyline `chain` to p.
void Closest(const std::vector<std::array<double, 3>>& chain, const double p[3], double out[3])
{
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i)
  {
    const double* a = chain[i].data();
    const double* b = chain[i + 1].data();
    double ab[3], ap[3];
    for (int k = 0; k < 3; ++k)
    {
      ab[k] = b[k] - a[k];
      ap[k] = p[k] - a[k];
    }
    double t = (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) /
      (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]);
    t = std::min(1.0, std::max(0.0, t));
    double q[3], d2 = 0;
    for (int k = 0; k < 3; ++k)
    {
      q[k] = a[k] + t * ab[k];
      d2 += (p[k] - q[k]) * (p[k] - q[k]);
    }
    if (d2 < best)
    {
      best = d2;
      out[0] = q[0];
      out[1] = q[1];
      out[2] = q[2];
    }
  }
}

struct Artefacts
{
  int InwardTriangles = 0;
  double MinAreaRatio = 1e300, MaxAreaRatio = 0;
  double MinDistance = 1e300, MaxDistance = 0;
  double MaxCrease = 0; // largest angle (degrees) between consecutive quads along the tube
};

// The skinned tube against the posed bone chain: each quad's two triangles must face away
// from the chain and keep a reasonable area; each vertex's distance to the chain is recorded.
Artefacts Inspect(vtkPolyData* rest,
  vtkPolyData* skinned,
  const std::vector<std::array<double, 3>>& chain)
{
  Artefacts a;
  auto tri = [&](vtkIdType i, vtkIdType j, vtkIdType k)
  {
    double p[3][3], r[3][3];
    skinned->GetPoint(i, p[0]);
    skinned->GetPoint(j, p[1]);
    skinned->GetPoint(k, p[2]);
    rest->GetPoint(i, r[0]);
    rest->GetPoint(j, r[1]);
    rest->GetPoint(k, r[2]);
    auto normal = [](double q[3][3], double n[3])
    {
      const double u[3] = { q[1][0] - q[0][0], q[1][1] - q[0][1], q[1][2] - q[0][2] };
      const double v[3] = { q[2][0] - q[0][0], q[2][1] - q[0][1], q[2][2] - q[0][2] };
      n[0] = u[1] * v[2] - u[2] * v[1];
      n[1] = u[2] * v[0] - u[0] * v[2];
      n[2] = u[0] * v[1] - u[1] * v[0];
      return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    };
    double n[3], m[3];
    const double area = normal(p, n);
    const double restArea = normal(r, m);
    const double c[3] = { (p[0][0] + p[1][0] + p[2][0]) / 3,
      (p[0][1] + p[1][1] + p[2][1]) / 3,
      (p[0][2] + p[1][2] + p[2][2]) / 3 };
    double q[3];
    Closest(chain, c, q);
    const double out = (c[0] - q[0]) * n[0] + (c[1] - q[1]) * n[1] + (c[2] - q[2]) * n[2];
    a.InwardTriangles += out > 0 ? 0 : 1;
    a.MinAreaRatio = std::min(a.MinAreaRatio, area / restArea);
    a.MaxAreaRatio = std::max(a.MaxAreaRatio, area / restArea);
  };
  for (int r = 0; r + 1 < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const vtkIdType q[4] = { r * Sides + s,
        r * Sides + (s + 1) % Sides,
        (r + 1) * Sides + (s + 1) % Sides,
        (r + 1) * Sides + s };
      tri(q[0], q[1], q[3]);
      tri(q[1], q[2], q[3]);
    }
  }
  // Quad normals (diagonal cross product) and the crease between neighbours along the tube.
  std::vector<std::array<double, 3>> normals;
  for (int r = 0; r + 1 < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      double p0[3], p1[3], p2[3], p3[3];
      skinned->GetPoint(r * Sides + s, p0);
      skinned->GetPoint(r * Sides + (s + 1) % Sides, p1);
      skinned->GetPoint((r + 1) * Sides + (s + 1) % Sides, p2);
      skinned->GetPoint((r + 1) * Sides + s, p3);
      const double u[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
      const double v[3] = { p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2] };
      std::array<double, 3> n = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& x : n)
      {
        x /= len;
      }
      normals.push_back(n);
    }
  }
  for (int r = 0; r + 2 < Rings; ++r)
  {
    for (int s = 0; s < Sides; ++s)
    {
      const auto& n = normals[static_cast<std::size_t>(r * Sides + s)];
      const auto& m = normals[static_cast<std::size_t>((r + 1) * Sides + s)];
      const double c = std::max(-1.0, std::min(1.0, n[0] * m[0] + n[1] * m[1] + n[2] * m[2]));
      a.MaxCrease = std::max(a.MaxCrease, std::acos(c) * 180 / M_PI);
    }
  }
  for (vtkIdType v = 0; v < skinned->GetNumberOfPoints(); ++v)
  {
    double p[3], q[3];
    skinned->GetPoint(v, p);
    Closest(chain, p, q);
    const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - q[2]) * (p[2] - q[2]));
    a.MinDistance = std::min(a.MinDistance, d);
    a.MaxDistance = std::max(a.MaxDistance, d);
  }
  return a;
}

} // namespace

int TestSkinWeightsFilter(int, char*[])
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkSmartPointer<vtkPolyData> tube = ArmTube();

  // --- Defaults and PrintSelf.
  vtkNew<vtkSkinWeights> weights;
  ARMATURE_CHECK(weights->GetMethod() == vtkSkinWeights::BONE_HEAT);
  ARMATURE_CHECK(weights->GetMaximumInfluences() == 4);
  std::ostringstream printed;
  weights->Print(printed);
  ARMATURE_CHECK(printed.str().find("Method: BoneHeat") != std::string::npos);

  // --- Bone heat on the sample arm.
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progressEvents);
  onProgress->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  weights->AddObserver(vtkCommand::ProgressEvent, onProgress);
  weights->SetInputData(tube);
  weights->SetSkeletonConnection(arm->GetOutputPort());
  weights->Update();
  vtkPolyData* heat = weights->GetOutput();
  ARMATURE_CHECK(progressEvents >= 3);
  ARMATURE_CHECK(weights->GetNumberOfSolves() == 3);
  ARMATURE_CHECK(weights->GetNumberOfRejectedTriangles() == 0);
  const double heatSum = CheckLayout(heat, 1);
  ARMATURE_CHECK(heatSum >= 0 && heatSum < 1e-6);
  ARMATURE_CHECK(heat->GetPolys() == tube->GetPolys());
  ARMATURE_CHECK(heat->GetPointData()->GetNormals() == tube->GetPointData()->GetNormals());
  ARMATURE_CHECK(!tube->GetPointData()->GetArray("JOINTS_0")); // input untouched
  for (int r = 0; r < Rings; ++r)
  {
    const double x = 0.5 * r;
    for (int s = 0; s < Sides; ++s)
    {
      const vtkIdType v = r * Sides + s;
      if (x <= 2.5)
      {
        ARMATURE_CHECK(Weight(heat, v, 0) > 0.98); // the upper arm, far from the elbow
      }
      if (x >= 5.0 && x <= 6.0)
      {
        ARMATURE_CHECK(Weight(heat, v, 1) > 0.9); // mid forearm
      }
      if (x >= 8.0)
      {
        ARMATURE_CHECK(Weight(heat, v, 2) > 0.9); // the hand
      }
      // The same on every side of a ring (the tube is round).
      ARMATURE_CHECK_NEAR(Weight(heat, v, 1), Weight(heat, r * Sides, 1), 1e-4);
    }
    if (x < 5.5)
    {
      // Across the elbow the forearm's weight rises monotonically (up to mid forearm).
      ARMATURE_CHECK(Weight(heat, r * Sides, 1) <= Weight(heat, (r + 1) * Sides, 1) + 1e-6);
    }
  }
  // At the elbow both bones share.
  ARMATURE_CHECK(Weight(heat, 8 * Sides, 0) > 0.2 && Weight(heat, 8 * Sides, 1) > 0.2);

  // --- Nearest bone: the closed form at the shoulder ring (x = 0): d_upper = 0.4, d_fore =
  // sqrt(16 + 0.16) > 2 * 0.4, so the upper arm alone; at the elbow ring (x = 4) both bones
  // are at 0.4: 0.5 / 0.5.
  vtkNew<vtkSkinWeights> nearest;
  nearest->SetMethodToNearestBone();
  nearest->SetMaximumInfluences(6);
  nearest->SetInputData(tube);
  nearest->SetSkeletonConnection(arm->GetOutputPort());
  nearest->Update();
  const double nearestSum = CheckLayout(nearest->GetOutput(), 2);
  ARMATURE_CHECK(nearestSum >= 0 && nearestSum < 1e-6);
  ARMATURE_CHECK(Weight(nearest->GetOutput(), 0, 0) == 1.0);
  ARMATURE_CHECK_NEAR(Weight(nearest->GetOutput(), 8 * Sides + 5, 0), 0.5, 1e-7);
  ARMATURE_CHECK_NEAR(Weight(nearest->GetOutput(), 8 * Sides + 5, 1), 0.5, 1e-7);
  // x = 4.5: d_fore = 0.4, d_upper = sqrt(0.25 + 0.16); w_upper = (1 - (d_u / 0.4 - 1))^2.
  {
    const double du = std::sqrt(0.25 + 0.16);
    const double x = du / 0.4 - 1;
    const double wu = (1 - x) * (1 - x);
    ARMATURE_CHECK_NEAR(Weight(nearest->GetOutput(), 9 * Sides + 3, 0), wu / (1 + wu), 1e-6);
  }

  // --- Skin the arm bent at the elbow (90) and wrist (-45) with the computed weights.
  vtkNew<vtkSkeletonBuilder> bent;
  bent->AddJoint("upper_arm", nullptr, 0, 0, 0);
  bent->AddJoint("forearm", "upper_arm", 4, 0, 0);
  bent->AddJoint("hand", "forearm", 3, 0, 0);
  bent->SetJointRotation("forearm", 90, 0, 0, 1);
  bent->SetJointRotation("hand", -45, 0, 0, 1);
  const double h = std::sqrt(0.5);
  const std::vector<std::array<double, 3>> chain = {
    { 0, 0, 0 }, { 4, 0, 0 }, { 4, 3, 0 }, { 4 + 1.5 * h, 3 + 1.5 * h, 0 }
  };
  for (int method : { vtkSkinningFilter::LINEAR, vtkSkinningFilter::DUAL_QUATERNION })
  {
    vtkNew<vtkSkinningFilter> skin;
    skin->SetMethod(method);
    skin->SetInputConnection(weights->GetOutputPort());
    skin->SetSkeletonConnection(bent->GetOutputPort());
    skin->Update();
    const Artefacts a = Inspect(tube, skin->GetPolyDataOutput(), chain);
    std::cout << skin->GetMethodAsString() << ": inward triangles " << a.InwardTriangles
              << ", area ratio [" << a.MinAreaRatio << ", " << a.MaxAreaRatio
              << "], distance to the bones [" << a.MinDistance << ", " << a.MaxDistance
              << "], crease " << a.MaxCrease << " degrees\n";
    ARMATURE_CHECK(a.InwardTriangles == 0);
    ARMATURE_CHECK(a.MinAreaRatio > 0.2 && a.MaxAreaRatio < 3);
    ARMATURE_CHECK(a.MinDistance > 0.3 * Radius && a.MaxDistance < 1.6 * Radius);
    // The inner side of a 90 degree elbow folds on this coarse tube (rings 0.5 apart, radius
    // 0.4): about 110 degrees between consecutive quads with LBS, 85 with DQS; a seam where the
    // weights jump folds to 150.
    ARMATURE_CHECK(a.MaxCrease < 125);
  }
  // The same check fails for weights that do not blend (nearest bone, no falloff): the elbow
  // folds sharply at the seam.
  {
    vtkNew<vtkSkinWeights> hard;
    hard->SetMethodToNearestBone();
    hard->SetFalloff(1e-6);
    hard->SetInputData(tube);
    hard->SetSkeletonConnection(arm->GetOutputPort());
    vtkNew<vtkSkinningFilter> skin;
    skin->SetInputConnection(hard->GetOutputPort());
    skin->SetSkeletonConnection(bent->GetOutputPort());
    skin->Update();
    const Artefacts a = Inspect(tube, skin->GetPolyDataOutput(), chain);
    std::cout << "hard weights: inward triangles " << a.InwardTriangles << ", area ratio ["
              << a.MinAreaRatio << ", " << a.MaxAreaRatio << "], crease " << a.MaxCrease
              << " degrees\n";
    ARMATURE_CHECK(a.MaxCrease > 125);
  }

  // --- Tools: prune, limit, smooth on the bone-heat weights.
  vtkNew<vtkSkinWeightTools> tools;
  tools->SetInputConnection(weights->GetOutputPort());
  tools->SetPruneThreshold(0.05);
  tools->Update();
  vtkPolyData* pruned = tools->GetOutput();
  double sum = CheckLayout(pruned, 1);
  ARMATURE_CHECK(sum >= 0 && sum < 1e-6);
  for (vtkIdType v = 0; v < pruned->GetNumberOfPoints(); ++v)
  {
    for (int k = 0; k < 4; ++k)
    {
      const double w = pruned->GetPointData()->GetArray("WEIGHTS_0")->GetComponent(v, k);
      ARMATURE_CHECK(w == 0 || w >= 0.05);
    }
  }
  ARMATURE_CHECK(Weight(pruned, 0, 0) == 1.0); // far from the elbow: pruned to one bone

  tools->SetPruneThreshold(0);
  tools->SetMaximumInfluences(1);
  tools->Update();
  sum = CheckLayout(tools->GetOutput(), 1);
  ARMATURE_CHECK(sum >= 0 && sum < 1e-6);
  for (vtkIdType v = 0; v < tools->GetOutput()->GetNumberOfPoints(); ++v)
  {
    ARMATURE_CHECK(
      tools->GetOutput()->GetPointData()->GetArray("WEIGHTS_0")->GetComponent(v, 0) == 1.0);
  }

  // Smoothing the hard split blends it: the largest jump between neighbouring rings drops.
  vtkNew<vtkSkinWeights> hard;
  hard->SetMethodToNearestBone();
  hard->SetFalloff(1e-6);
  hard->SetInputData(tube);
  hard->SetSkeletonConnection(arm->GetOutputPort());
  tools->SetInputConnection(hard->GetOutputPort());
  tools->SetMaximumInfluences(4);
  tools->SetSmoothingIterations(10);
  tools->Update();
  sum = CheckLayout(tools->GetOutput(), 1);
  ARMATURE_CHECK(sum >= 0 && sum < 1e-6);
  auto maxJump = [](vtkPolyData* m)
  {
    double worst = 0;
    for (int r = 0; r + 1 < Rings; ++r)
    {
      worst = std::max(worst, std::abs(Weight(m, r * Sides, 1) - Weight(m, (r + 1) * Sides, 1)));
    }
    return worst;
  };
  hard->Update();
  const double before = maxJump(hard->GetOutput());
  const double after = maxJump(tools->GetOutput());
  std::cout << "ring-to-ring jump of the forearm weight: hard " << before << ", smoothed " << after
            << "\n";
  ARMATURE_CHECK(before >= 0.5 && after < 0.3);

  // --- Abort from a progress observer: empty output, no error.
  ErrorObserver* errors = ErrorObserver::New();
  vtkNew<vtkSkinWeights> aborted;
  errors->Observe(aborted);
  vtkNew<vtkCallbackCommand> stop;
  stop->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  aborted->AddObserver(vtkCommand::ProgressEvent, stop);
  aborted->SetInputData(tube);
  aborted->SetSkeletonConnection(arm->GetOutputPort());
  aborted->Update();
  ARMATURE_CHECK(aborted->GetOutput()->GetNumberOfPoints() == 0);
  ARMATURE_CHECK(errors->Errors.empty());

  // --- Bad input.
  vtkNew<vtkSkinWeights> noSkeleton;
  errors->Observe(noSkeleton);
  noSkeleton->SetInputData(tube);
  noSkeleton->Update();
  std::cout << "missing skeleton: " << errors->Errors;
  ARMATURE_CHECK(noSkeleton->GetOutput()->GetNumberOfPoints() == 0);
  ARMATURE_CHECK(errors->HasError("port 1") || errors->HasError("no skeleton"));
  errors->Clear();
  vtkNew<vtkPolyData> notASkeleton;
  noSkeleton->SetSkeletonData(notASkeleton);
  noSkeleton->Update();
  ARMATURE_CHECK(errors->HasError("invalid skeleton"));
  errors->Clear();
  vtkSmartPointer<vtkPolyData> negative = vtkSmartPointer<vtkPolyData>::New();
  negative->DeepCopy(heat);
  negative->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(7, 1, -0.25);
  vtkNew<vtkSkinWeightTools> badTools;
  errors->Observe(badTools);
  badTools->SetInputData(negative);
  badTools->Update();
  ARMATURE_CHECK(errors->HasError("vertex 7 has weight -0.25"));
  errors->Clear();
  negative->GetPointData()->RemoveArray("WEIGHTS_0");
  badTools->Modified();
  badTools->Update();
  ARMATURE_CHECK(errors->HasError("JOINTS_0 but no WEIGHTS_0"));
  // A negative joint index under a non-zero weight.
  errors->Clear();
  vtkSmartPointer<vtkPolyData> badIndex = vtkSmartPointer<vtkPolyData>::New();
  badIndex->DeepCopy(heat);
  badIndex->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(5, 0, 1.0);
  vtkNew<vtkIntArray> negativeJoints;
  negativeJoints->DeepCopy(badIndex->GetPointData()->GetArray("JOINTS_0"));
  negativeJoints->SetName("JOINTS_0");
  negativeJoints->SetComponent(5, 0, -3);
  badIndex->GetPointData()->AddArray(negativeJoints);
  badTools->SetInputData(badIndex);
  badTools->Update();
  ARMATURE_CHECK(errors->HasError("vertex 5 references joint -3 (JOINTS_0 component 0)"));
  ARMATURE_CHECK(badTools->GetOutput()->GetNumberOfPoints() == 0);
  // The setters clamp, but a NaN passes a clamp: the jobs reject it.
  errors->Clear();
  badTools->SetInputData(heat);
  badTools->SetSmoothingIterations(2);
  badTools->SetSmoothingFactor(std::nan(""));
  badTools->Update();
  ARMATURE_CHECK(errors->HasError("the smoothing factor must be in (0, 1]"));
  ARMATURE_CHECK(badTools->GetOutput()->GetNumberOfPoints() == 0);
  errors->Clear();
  vtkNew<vtkSkinWeights> badWeights;
  errors->Observe(badWeights);
  badWeights->SetInputData(tube);
  badWeights->SetSkeletonConnection(arm->GetOutputPort());
  badWeights->SetMethodToNearestBone();
  badWeights->SetFalloff(std::nan(""));
  badWeights->Update();
  ARMATURE_CHECK(errors->HasError("Falloff must be positive and finite"));
  ARMATURE_CHECK(badWeights->GetOutput()->GetNumberOfPoints() == 0);
  errors->Clear();
  badWeights->SetMethodToBoneHeat();
  badWeights->SetHeatConstant(std::nan(""));
  badWeights->Update();
  ARMATURE_CHECK(errors->HasError("HeatConstant must be positive and finite"));
  // A NaN mesh point.
  errors->Clear();
  vtkSmartPointer<vtkPolyData> nanPoint = vtkSmartPointer<vtkPolyData>::New();
  nanPoint->DeepCopy(tube);
  nanPoint->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  badWeights->SetHeatConstant(1.0);
  badWeights->SetInputData(nanPoint);
  badWeights->Update();
  ARMATURE_CHECK(errors->HasError("point 3 is not finite"));
  ARMATURE_CHECK(badWeights->GetOutput()->GetNumberOfPoints() == 0);
  // Degenerate triangles (a repeated vertex, three collinear points): a warning with the
  // count, and the rest of the mesh is weighted.
  errors->Clear();
  vtkSmartPointer<vtkPolyData> degenerate = vtkSmartPointer<vtkPolyData>::New();
  degenerate->DeepCopy(tube);
  {
    const vtkIdType repeated[3] = { 0, 0, 1 };
    degenerate->GetPolys()->InsertNextCell(3, repeated);
    const vtkIdType collinear[3] = { 0, Sides, 2 * Sides }; // three rings along one line
    degenerate->GetPolys()->InsertNextCell(3, collinear);
  }
  badWeights->SetInputData(degenerate);
  badWeights->Update();
  std::cout << "degenerate triangles: " << errors->Warnings;
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(errors->Warnings.find(
                   "triangles are degenerate or non-manifold and were left out of the weight "
                   "solve") != std::string::npos);
  ARMATURE_CHECK(badWeights->GetNumberOfRejectedTriangles() >= 2);
  ARMATURE_CHECK(badWeights->GetOutput()->GetNumberOfPoints() == tube->GetNumberOfPoints());
  ARMATURE_CHECK(badWeights->GetOutput()->GetPointData()->GetArray("WEIGHTS_0") != nullptr);
  errors->Delete();
  return EXIT_SUCCESS;
}
