// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonRetarget (Filters/Core/Retarget.h): closed-form rotations with differing rest
// orientations and a world rotation W; walk.bvh retargeted onto a skeleton with the same rest
// joint positions but random joint frames, other names, other joint order and an extra
// unmapped twist joint: the target's joint positions equal the take's (with the root's
// displacement) or the take's minus the root's displacement (rotations only); time follows the
// source port; default mapping by equal names; the clip arrays of the target are dropped; bad
// mappings are clear errors.
#include "vtkBVHReader.h"
#include "vtkSkeletonRetarget.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;
using SDDP = vtkStreamingDemandDrivenPipeline;

namespace
{
const double kPi = 3.14159265358979323846;

M16 Tuple16(vtkDataArray* a, vtkIdType i)
{
  M16 m;
  a->GetTuple(i, m.data());
  return m;
}

M16 RandomRotation(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  double x = u(rng), y = u(rng), z = u(rng);
  const double n = std::sqrt(x * x + y * y + z * z) + 1e-12;
  return Rotation(kPi * u(rng), x / n, y / n, z / n);
}

double MaxDifference(vtkPolyData* a,
  const std::vector<vtkIdType>& ids,
  vtkPolyData* b,
  const double shift[3])
{
  double worst = 0;
  for (vtkIdType j = 0; j < static_cast<vtkIdType>(ids.size()); ++j)
  {
    double p[3], q[3];
    a->GetPoint(ids[j], p);
    b->GetPoint(j, q);
    for (int i = 0; i < 3; ++i)
    {
      worst = std::max(worst, std::abs(p[i] - (q[i] - shift[i])));
    }
  }
  return worst;
}
} // namespace

int TestSkeletonRetarget(int, char*[])
{
  // --- Closed form: one joint each -------------------------------------------------------
  {
    Forest source;
    source.Names = { "S" };
    source.Parents = { -1 };
    source.RestLocal = { Identity() };
    source.PoseLocal = { Rotation(kPi / 2, 0, 0, 1) };
    Forest target;
    target.Names = { "T" };
    target.Parents = { -1 };
    target.RestLocal = { Multiply(Translation(1, 2, 3), Rotation(kPi / 2, 1, 0, 0)) };
    target.PoseLocal = target.RestLocal;
    vtkNew<vtkSkeletonRetarget> retarget;
    retarget->SetInputData(MakeSkeleton(target, false));
    retarget->SetSourceData(MakeSkeleton(source));
    retarget->SetMapping("S", "T");
    ARMATURE_CHECK(retarget->GetNumberOfMappings() == 1);
    ARMATURE_CHECK(std::string(retarget->GetMappingSource(0)) == "S");
    ARMATURE_CHECK(std::string(retarget->GetMappingTarget(0)) == "T");
    // (Angle about Y of W, expected world rotation of T.)
    const std::pair<double, M16> cases[] = {
      { 0.0, Multiply(Rotation(kPi / 2, 0, 0, 1), Rotation(kPi / 2, 1, 0, 0)) },
      { 180.0, Multiply(Rotation(-kPi / 2, 0, 0, 1), Rotation(kPi / 2, 1, 0, 0)) },
    };
    for (const auto& c : cases)
    {
      retarget->SetSourceToTargetRotation(c.first, 0, 1, 0);
      retarget->Update();
      ARMATURE_CHECK(retarget->GetNumberOfMappedJoints() == 1);
      const M16 pose = Tuple16(retarget->GetOutput()->GetPointData()->GetArray("PoseLocal"), 0);
      const M16 expected = Multiply(Translation(1, 2, 3), c.second);
      for (int i = 0; i < 16; ++i)
      {
        ARMATURE_CHECK_NEAR(pose[i], expected[i], 1e-14);
      }
    }
  }

  // --- Root motion moves the whole target tree, through its topmost (unmapped) ancestor ----
  {
    Forest source;
    source.Names = { "S" };
    source.Parents = { -1 };
    source.RestLocal = { Identity() };
    source.PoseLocal = { Multiply(Translation(4, 5, 6), Rotation(kPi / 2, 0, 0, 1)) };
    Forest target;
    target.Names = { "Top", "T" };
    target.Parents = { -1, 0 };
    target.RestLocal = { Multiply(Translation(0, 0, 5), Rotation(kPi / 2, 1, 0, 0)),
      Translation(1, 2, 3) };
    target.PoseLocal = target.RestLocal;
    vtkNew<vtkSkeletonRetarget> retarget;
    retarget->SetInputData(MakeSkeleton(target, false));
    retarget->SetSourceData(MakeSkeleton(source));
    retarget->SetMapping("S", "T");
    retarget->SetRootTranslationScale(1);
    retarget->Update();
    double p[3];
    retarget->GetOutput()->GetPoint(1, p); // rest (1, -3, 7) + (4, 5, 6)
    ARMATURE_CHECK_NEAR(p[0], 5, 1e-14);
    ARMATURE_CHECK_NEAR(p[1], 2, 1e-14);
    ARMATURE_CHECK_NEAR(p[2], 13, 1e-14);
    retarget->GetOutput()->GetPoint(0, p); // the unmapped top moved along
    ARMATURE_CHECK_NEAR(p[0], 4, 1e-14);
    ARMATURE_CHECK_NEAR(p[1], 5, 1e-14);
    ARMATURE_CHECK_NEAR(p[2], 11, 1e-14);
    // T's world rotation: the source's delta (Rz 90) on its rest (Rx 90).
    const M16 expected = Multiply(Rotation(kPi / 2, 0, 0, 1), Rotation(kPi / 2, 1, 0, 0));
    const M16 world = Tuple16(retarget->GetOutput()->GetPointData()->GetArray("PoseWorld"), 1);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        ARMATURE_CHECK_NEAR(world[4 * r + c], expected[4 * r + c], 1e-14);
      }
    }
    // With a reference position and k = 0.5: displaced by 0.5 * ((4, 5, 6) - (2, 1, 0)).
    retarget->SetSourceRootReference(2, 1, 0);
    retarget->UseSourceRootReferenceOn();
    retarget->SetRootTranslationScale(0.5);
    retarget->Update();
    retarget->GetOutput()->GetPoint(1, p);
    ARMATURE_CHECK_NEAR(p[0], 1 + 1, 1e-14);
    ARMATURE_CHECK_NEAR(p[1], -3 + 2, 1e-14);
    ARMATURE_CHECK_NEAR(p[2], 7 + 3, 1e-14);
  }

  // --- walk.bvh onto a skeleton with other joint frames, names and order -------------------
  const std::string walkPath = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  vtkNew<vtkBVHReader> bvh;
  bvh->SetFileName(walkPath.c_str());
  bvh->Update();
  vtkPolyData* rest = bvh->GetOutput();
  const vtkIdType nj = rest->GetNumberOfPoints();
  ARMATURE_CHECK(nj == 38);
  vtkDataArray* restLocal = rest->GetPointData()->GetArray("RestLocal");
  vtkDataArray* parentArray = rest->GetPointData()->GetArray("JointParent");
  // Copies: the reader's arrays are replaced at each update.
  std::vector<std::string> names(nj);
  {
    auto* nameArray =
      vtkStringArray::SafeDownCast(rest->GetPointData()->GetAbstractArray("JointName"));
    for (vtkIdType j = 0; j < nj; ++j)
    {
      names[j] = nameArray->GetValue(j);
    }
  }
  // Rest world positions: the sum of the offsets down each chain.
  std::vector<std::array<double, 3>> restPosition(nj);
  std::vector<int> sourceParent(nj);
  for (vtkIdType j = 0; j < nj; ++j)
  {
    const M16 m = Tuple16(restLocal, j);
    sourceParent[j] = static_cast<int>(parentArray->GetComponent(j, 0));
    const int p = sourceParent[j];
    for (int i = 0; i < 3; ++i)
    {
      restPosition[j][i] = (p < 0 ? 0.0 : restPosition[p][i]) + m[4 * i + 3];
    }
  }
  // Target joint k = source joint order[k] (reversed order: children before parents), with a
  // random world frame at the same rest position, plus a twist joint halfway along
  // LeftUpLeg -> LeftLeg that LeftLeg hangs from.
  const int leftUpLeg = 2, leftLeg = 3;
  ARMATURE_CHECK(names.at(leftUpLeg) == "LeftUpLeg" && names.at(leftLeg) == "LeftLeg");
  std::mt19937 rng(11);
  std::vector<vtkIdType> order(nj); // target index -> source index
  std::vector<int> targetOf(nj);
  for (vtkIdType k = 0; k < nj; ++k)
  {
    order[k] = nj - 1 - k;
    targetOf[nj - 1 - k] = static_cast<int>(k);
  }
  const int twist = static_cast<int>(nj);
  Forest target;
  target.Names.resize(nj + 1);
  target.Parents.resize(nj + 1);
  std::vector<M16> world(nj + 1);
  for (vtkIdType k = 0; k < nj; ++k)
  {
    const vtkIdType s = order[k];
    target.Names[k] = "tgt_" + names.at(s);
    target.Parents[k] = sourceParent[s] < 0 ? -1 : targetOf[sourceParent[s]];
    world[k] = Multiply(
      Translation(restPosition[s][0], restPosition[s][1], restPosition[s][2]), RandomRotation(rng));
  }
  target.Names[twist] = "tgt_LeftUpLegTwist";
  target.Parents[twist] = targetOf[leftUpLeg];
  target.Parents[targetOf[leftLeg]] = twist;
  {
    const auto& a = restPosition[leftUpLeg];
    const auto& b = restPosition[leftLeg];
    world[twist] = Multiply(
      Translation((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2), RandomRotation(rng));
  }
  for (std::size_t k = 0; k < world.size(); ++k)
  {
    const int p = target.Parents[k];
    target.RestLocal.push_back(p < 0 ? world[k] : Multiply(Inverse(world[p]), world[k]));
  }
  target.PoseLocal = target.RestLocal;

  vtkNew<vtkSkeletonRetarget> retarget;
  vtkNew<ErrorObserver> errors;
  errors->Observe(retarget);
  retarget->SetInputData(MakeSkeleton(target, false));
  retarget->SetSourceConnection(bvh->GetOutputPort());
  retarget->SetMapping("Hips", "wrong"); // replaced below
  for (vtkIdType s = 0; s < nj; ++s)
  {
    retarget->SetMapping(names.at(s).c_str(), target.Names[targetOf[s]].c_str());
  }
  ARMATURE_CHECK(retarget->GetNumberOfMappings() == 39);
  retarget->RemoveMapping("wrong");
  ARMATURE_CHECK(retarget->GetNumberOfMappings() == 38);
  retarget->UpdateInformation();
  ARMATURE_CHECK(retarget->GetOutputInformation(0)->Length(SDDP::TIME_STEPS()) == 344);
  const double ft = bvh->GetFrameTime();
  std::vector<vtkIdType> ids(nj);
  for (vtkIdType s = 0; s < nj; ++s)
  {
    ids[s] = targetOf[s];
  }
  for (const double k : { 1.0, 0.0 })
  {
    retarget->SetRootTranslationScale(k);
    for (double t : { 0.0, 13 * ft, 150.5 * ft, 343 * ft })
    {
      ARMATURE_CHECK(retarget->UpdateTimeStep(t));
      ARMATURE_CHECK(retarget->GetNumberOfMappedJoints() == 38);
      ARMATURE_CHECK(
        retarget->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t);
      vtkPolyData* source = bvh->GetOutput();
      ARMATURE_CHECK(source->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t);
      // Rotations only: the whole figure is shifted back by the root's displacement.
      double shift[3] = { 0, 0, 0 };
      if (k == 0.0)
      {
        source->GetPoint(0, shift);
      }
      const double e = MaxDifference(retarget->GetOutput(), ids, source, shift);
      if (!(e < 1e-9))
      {
        std::cerr << "k = " << k << ", t = " << t << ": max position difference " << e << "\n";
        return EXIT_FAILURE;
      }
      // The twist joint stays halfway along the posed thigh.
      double a[3], b[3], m[3];
      source->GetPoint(leftUpLeg, a);
      source->GetPoint(leftLeg, b);
      retarget->GetOutput()->GetPoint(twist, m);
      for (int i = 0; i < 3; ++i)
      {
        ARMATURE_CHECK_NEAR(m[i], (a[i] + b[i]) / 2 - shift[i], 1e-9);
      }
    }
  }
  // Unmapped joints keep their rest local transform.
  retarget->UpdateTimeStep(100 * ft);
  {
    vtkDataArray* pose = retarget->GetOutput()->GetPointData()->GetArray("PoseLocal");
    const M16 p = Tuple16(pose, twist);
    for (int i = 0; i < 16; ++i)
    {
      ARMATURE_CHECK(p[i] == target.RestLocal[twist][i]);
    }
  }
  ARMATURE_CHECK(errors->Errors.empty());

  // --- AlignBoneDirections: another rest posture and other proportions ---------------------
  {
    // Every rest bone of the take turned by up to 60 degrees and scaled by 0.5 to 2; random
    // joint frames; the target faces the source's -X (W = 90 degrees about Y).
    std::uniform_real_distribution<double> angle(-kPi / 3, kPi / 3), length(0.5, 2.0);
    Forest posture;
    posture.Names.resize(nj);
    posture.Parents = sourceParent;
    std::vector<std::array<double, 3>> p(nj);
    std::vector<M16> w(nj);
    const M16 facing = Rotation(kPi / 2, 0, 1, 0);
    for (vtkIdType j = 0; j < nj; ++j)
    {
      posture.Names[j] = "alt_" + names.at(j);
      const int parent = sourceParent[j];
      double bone[3] = { 0, 0, 0 };
      for (int i = 0; i < 3; ++i)
      {
        bone[i] = restPosition[j][i] - (parent < 0 ? 0.0 : restPosition[parent][i]);
      }
      const M16 turn = Multiply(Scale(length(rng), length(rng), length(rng)),
        Multiply(Rotation(angle(rng), 1, 0, 0), Rotation(angle(rng), 0, 0, 1)));
      const std::array<double, 3> b = Apply(Multiply(facing, turn), bone);
      for (int i = 0; i < 3; ++i)
      {
        p[j][i] = (parent < 0 ? 0.0 : p[parent][i]) + b[i];
      }
      w[j] = Multiply(Translation(p[j][0], p[j][1], p[j][2]), RandomRotation(rng));
      posture.RestLocal.push_back(parent < 0 ? w[j] : Multiply(Inverse(w[parent]), w[j]));
    }
    posture.PoseLocal = posture.RestLocal;
    vtkNew<vtkSkeletonRetarget> aligned;
    aligned->SetInputData(MakeSkeleton(posture, false));
    aligned->SetSourceConnection(bvh->GetOutputPort());
    for (vtkIdType j = 0; j < nj; ++j)
    {
      aligned->SetMapping(names.at(j).c_str(), posture.Names[j].c_str());
    }
    aligned->SetSourceToTargetRotation(90, 0, 1, 0);
    aligned->AlignBoneDirectionsOn();
    // Single-child joints: their bone must follow the source bone's direction (turned by W).
    std::vector<int> childCount(nj, 0), onlyChild(nj, -1);
    for (vtkIdType j = 0; j < nj; ++j)
    {
      if (sourceParent[j] >= 0)
      {
        ++childCount[sourceParent[j]];
        onlyChild[sourceParent[j]] = static_cast<int>(j);
      }
    }
    int single = 0;
    for (vtkIdType j = 0; j < nj; ++j)
    {
      single += childCount[j] == 1 ? 1 : 0;
    }
    for (double t : { 0.0, 40.5 * ft, 222 * ft })
    {
      ARMATURE_CHECK(aligned->UpdateTimeStep(t));
      ARMATURE_CHECK(aligned->GetNumberOfAlignedJoints() == single);
      vtkPolyData* out = aligned->GetOutput();
      vtkPolyData* source = bvh->GetOutput();
      for (vtkIdType j = 0; j < nj; ++j)
      {
        if (childCount[j] != 1)
        {
          continue;
        }
        double a[3], b[3], c[3], d[3];
        out->GetPoint(j, a);
        out->GetPoint(onlyChild[j], b);
        source->GetPoint(j, c);
        source->GetPoint(onlyChild[j], d);
        const double vt[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double sv[3] = { d[0] - c[0], d[1] - c[1], d[2] - c[2] };
        const std::array<double, 3> vs = Apply(facing, sv);
        const double nt = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
        const double ns = std::sqrt(vs[0] * vs[0] + vs[1] * vs[1] + vs[2] * vs[2]);
        for (int i = 0; i < 3; ++i)
        {
          ARMATURE_CHECK_NEAR(vt[i] / nt, vs[i] / ns, 1e-9);
        }
      }
    }
    // Root motion from the first frame, doubled and turned by W.
    bvh->UpdateTimeStep(0);
    double reference[3];
    bvh->GetOutput()->GetPoint(0, reference);
    aligned->SetRootTranslationScale(2);
    aligned->SetSourceRootReference(reference);
    aligned->UseSourceRootReferenceOn();
    for (double t : { 0.0, 300 * ft })
    {
      ARMATURE_CHECK(aligned->UpdateTimeStep(t));
      double root[3], hips[3];
      aligned->GetOutput()->GetPoint(0, root);
      bvh->GetOutput()->GetPoint(0, hips);
      const double delta[3] = {
        2 * (hips[0] - reference[0]), 2 * (hips[1] - reference[1]), 2 * (hips[2] - reference[2])
      };
      const std::array<double, 3> expected = Apply(facing, delta);
      for (int i = 0; i < 3; ++i)
      {
        ARMATURE_CHECK_NEAR(root[i], expected[i], 1e-9);
      }
    }
    aligned->SetRootTranslationScale(0);

    // Off: the bones keep the target's own rest directions at the source's rest pose, so they
    // do not follow the source's.
    aligned->AlignBoneDirectionsOff();
    ARMATURE_CHECK(aligned->UpdateTimeStep(0));
    ARMATURE_CHECK(aligned->GetNumberOfAlignedJoints() == 0);
  }

  // --- Default mapping by equal names; the target's clip arrays are dropped ---------------
  {
    bvh->UpdateTimeStep(0);
    vtkNew<vtkPolyData> same;
    same->DeepCopy(bvh->GetOutput());
    ARMATURE_CHECK(same->GetFieldData()->GetAbstractArray("ClipNames"));
    vtkNew<vtkSkeletonRetarget> self;
    self->SetInputData(same);
    self->SetSourceConnection(bvh->GetOutputPort());
    self->SetRootTranslationScale(1);
    ARMATURE_CHECK(self->UpdateTimeStep(77.7 * ft));
    ARMATURE_CHECK(self->GetNumberOfMappedJoints() == 38);
    ARMATURE_CHECK(!self->GetOutput()->GetFieldData()->GetAbstractArray("ClipNames"));
    std::vector<vtkIdType> identity(nj);
    for (vtkIdType j = 0; j < nj; ++j)
    {
      identity[j] = j;
    }
    const double zero[3] = { 0, 0, 0 };
    ARMATURE_CHECK(MaxDifference(self->GetOutput(), identity, bvh->GetOutput(), zero) < 1e-10);
    std::ostringstream os;
    self->SetMapping("Hips", "Hips");
    self->Print(os);
    ARMATURE_CHECK(os.str().find("Hips -> Hips") != std::string::npos);
    ARMATURE_CHECK(os.str().find("RootTranslationScale: 1") != std::string::npos);
  }

  // --- Errors ------------------------------------------------------------------------------
  {
    struct Case
    {
      const char* Source;
      const char* Target;
      const char* Expected;
    };
    const Case cases[] = {
      { "Nope",
        "tgt_Hips",
        "mapping 'Nope' -> 'tgt_Hips': no joint 'Nope' in the source skeleton" },
      { "Hips", "Nope", "mapping 'Hips' -> 'Nope': no joint 'Nope' in the target skeleton" },
      { nullptr, nullptr, "no joint name is common to both skeletons" },
    };
    for (const Case& c : cases)
    {
      vtkNew<vtkSkeletonRetarget> r;
      vtkNew<ErrorObserver> e;
      e->Observe(r);
      r->SetInputData(MakeSkeleton(target, false));
      r->SetSourceConnection(bvh->GetOutputPort());
      if (c.Source)
      {
        r->SetMapping(c.Source, c.Target);
      }
      if (r->Update(0, nullptr) || !e->HasError(c.Expected))
      {
        std::cerr << "case '" << c.Expected << "' failed: " << e->Errors << "\n";
        return EXIT_FAILURE;
      }
    }
    // Two sources for one target: the later SetMapping replaces the earlier.
    vtkNew<vtkSkeletonRetarget> r;
    r->SetMapping("Hips", "tgt_Hips");
    r->SetMapping("Spine", "tgt_Hips");
    ARMATURE_CHECK(r->GetNumberOfMappings() == 1 && std::string(r->GetMappingSource(0)) == "Spine");
    // Missing source port, bad rotation.
    vtkNew<ErrorObserver> e;
    e->Observe(r);
    r->SetInputData(MakeSkeleton(target, false));
    ARMATURE_CHECK(!r->Update(0, nullptr));
    ARMATURE_CHECK(!e->Errors.empty());
    e->Clear();
    r->SetSourceConnection(bvh->GetOutputPort());
    r->SetSourceToTargetRotation(90, 0, 0, 0);
    ARMATURE_CHECK(!r->Update(0, nullptr));
    ARMATURE_CHECK(e->HasError("SourceToTargetRotation needs a finite angle and a non-zero axis"));
    e->Clear();
    r->SetSourceToTargetRotation(0, 0, 1, 0);
    ARMATURE_CHECK(r->Update(0, nullptr) && e->Errors.empty());
  }
  return EXIT_SUCCESS;
}
