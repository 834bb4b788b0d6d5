// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Crowds through vtkSkinningFilter (docs/DataContract.md, "Crowds"): a composite mesh posed by
// a composite of skeletons of the same structure, and by one skeleton's clip at each block's
// own time (PoseTime, PoseTimeOffset). The oracle is the same filter skinning each block alone
// with its own skeleton (a second vtkKeyframeAnimation posed at the block's time), linear and
// dual-quaternion; then the bad inputs of docs/BadInput.md's crowd rows.
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkKeyframeAnimation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSkeletonBuilder.h"
#include "vtkUnstructuredGrid.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

using namespace armature_test;

namespace
{

constexpr int Joints = 6;
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures;
  }
}

vtkSmartPointer<vtkSkeletonBuilder> MakeChain()
{
  auto b = vtkSmartPointer<vtkSkeletonBuilder>::New();
  for (int j = 0; j < Joints; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    const std::string parent = "j" + std::to_string(j - 1);
    b->AddJoint(name.c_str(), j == 0 ? nullptr : parent.c_str(), j == 0 ? 0.0 : 0.3, 0, 0.8);
  }
  return b;
}

// A clip over [0, 1] that moves every joint, so any two times give different poses.
vtkSmartPointer<vtkKeyframeAnimation> MakeAnimation(vtkSkeletonBuilder* chain)
{
  auto a = vtkSmartPointer<vtkKeyframeAnimation>::New();
  a->SetInputConnection(chain->GetOutputPort());
  a->AddTranslationKey("j0", 0.0, 0, 0, 0);
  a->AddTranslationKey("j0", 1.0, 1.5, -0.5, 0.25);
  for (int j = 0; j < Joints; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    a->AddRotationKey(name.c_str(), 0.0, 0.0, 1, 0, 0);
    a->AddRotationKey(name.c_str(), 0.5, 25.0 + 5 * j, 1, 0.3, 0);
    a->AddRotationKey(name.c_str(), 1.0, -30.0, 0.2, 1, 0.4);
  }
  return a;
}

// The skeleton posed by the clip at time t, as a stored pose (no clip, no time).
vtkSmartPointer<vtkPolyData> PosedAt(double t)
{
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> anim = MakeAnimation(chain);
  anim->UpdateTimeStep(t);
  auto s = vtkSmartPointer<vtkPolyData>::New();
  s->DeepCopy(anim->GetOutput());
  return s;
}

// A mesh with random influences over the chain and active normals.
vtkSmartPointer<vtkPolyData> MakeCharacter(std::mt19937& rng, int vertices, int sets = 1)
{
  vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, vertices, Joints, sets, true);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(vertices);
  std::normal_distribution<double> g(0, 1);
  for (int v = 0; v < vertices; ++v)
  {
    normals->SetTuple3(v, g(rng), g(rng), g(rng) + 0.1);
  }
  mesh->GetPointData()->SetNormals(normals);
  return mesh;
}

void SetFieldValue(vtkDataObject* d, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  d->GetFieldData()->AddArray(a);
}

// A block of its own: a shallow copy shares the points and influence arrays with `mesh`.
vtkSmartPointer<vtkPolyData> Share(vtkPolyData* mesh)
{
  auto b = vtkSmartPointer<vtkPolyData>::New();
  b->ShallowCopy(mesh);
  b->GetFieldData()->Initialize();
  return b;
}

std::vector<vtkDataObject*> Leaves(vtkDataObject* d)
{
  std::vector<vtkDataObject*> out;
  auto* c = vtkCompositeDataSet::SafeDownCast(d);
  vtkSmartPointer<vtkCompositeDataIterator> it =
    vtkSmartPointer<vtkCompositeDataIterator>::Take(c->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    out.push_back(it->GetCurrentDataObject());
  }
  return out;
}

// Max |a - b| over the points and normals of two skinned blocks (infinity when they differ in
// shape).
double MaxDifference(vtkPointSet* a, vtkPointSet* b)
{
  if (!a || !b || a->GetNumberOfPoints() != b->GetNumberOfPoints() || !a->GetPointData() ||
    !b->GetPointData()->GetNormals() || !a->GetPointData()->GetNormals())
  {
    return std::numeric_limits<double>::infinity();
  }
  double d = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3], m[3], n[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    a->GetPointData()->GetNormals()->GetTuple(i, m);
    b->GetPointData()->GetNormals()->GetTuple(i, n);
    for (int k = 0; k < 3; ++k)
    {
      d = std::max({ d, std::abs(p[k] - q[k]), std::abs(m[k] - n[k]) });
    }
  }
  return d;
}

// The oracle: `mesh` skinned alone by the single-mesh path with `skeleton` (posed as it is:
// without the block's own time).
vtkSmartPointer<vtkPolyData> Alone(vtkPolyData* mesh, vtkPolyData* skeleton, int method)
{
  vtkNew<vtkPolyData> alone;
  alone->ShallowCopy(mesh);
  alone->GetFieldData()->RemoveArray(vtkSkinningFilter::GetPoseTimeArrayName());
  alone->GetFieldData()->RemoveArray(vtkSkinningFilter::GetPoseTimeOffsetArrayName());
  vtkNew<vtkSkinningFilter> skin;
  skin->SetMethod(method);
  skin->SetInputData(alone);
  skin->SetSkeletonData(skeleton);
  skin->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(skin->GetOutput());
  return out;
}

double SkinnedAt(vtkDataObject* d)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(vtkSkinningFilter::GetSkinnedAtTimeArrayName());
  return a ? a->GetComponent(0, 0) : -999;
}

// One skeleton, blocks at their own times.
void TestPerBlockTime(int method)
{
  const std::string tag = std::string(method ? " (dual quaternion)" : " (linear)");
  std::mt19937 rng(11);
  vtkSmartPointer<vtkPolyData> shared = MakeCharacter(rng, 700);
  vtkSmartPointer<vtkPolyData> other = MakeCharacter(rng, 300);
  // Blocks 0, 1, 3 share one mesh's arrays; 2 and 4 have their own.
  vtkNew<vtkMultiBlockDataSet> crowd;
  const char* kinds[5] = { "PoseTime", "PoseTimeOffset", nullptr, "PoseTime", "PoseTimeOffset" };
  const double values[5] = { 0.2, 0.3, 0, 0.9, -0.1 };
  std::vector<vtkSmartPointer<vtkPolyData>> blocks;
  for (int b = 0; b < 5; ++b)
  {
    blocks.push_back(Share(
      b == 2 || b == 4 ? (b == 2 ? other.Get() : MakeCharacter(rng, 450).Get()) : shared.Get()));
    if (kinds[b])
    {
      SetFieldValue(blocks[b], kinds[b], values[b]);
    }
  }
  vtkNew<vtkMultiBlockDataSet> inner;
  inner->SetBlock(0, blocks[0]);
  inner->SetBlock(1, blocks[1]);
  crowd->SetBlock(0, inner);
  for (int b = 2; b < 5; ++b)
  {
    crowd->SetBlock(b - 1, blocks[b]);
  }

  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> anim = MakeAnimation(chain);
  vtkNew<vtkSkinningFilter> skin;
  skin->SetMethod(method);
  skin->SetInputData(crowd);
  skin->SetSkeletonConnection(anim->GetOutputPort());
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  // A block of the first step that the caller keeps: the next steps must not write into it.
  vtkSmartPointer<vtkPointSet> held;
  vtkNew<vtkPolyData> heldCopy;
  for (double t : { 0.4, 0.6, 0.8 })
  {
    skin->UpdateTimeStep(t);
    Check(errors->Errors.empty(), "no error" + tag + ": " + errors->Errors);
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    Check(out.size() == 5, "five skinned blocks" + tag);
    if (out.size() != 5)
    {
      break;
    }
    const double times[5] = { 0.2, t + 0.3, t, 0.9, t - 0.1 };
    for (int b = 0; b < 5; ++b)
    {
      vtkSmartPointer<vtkPolyData> expected = Alone(blocks[b], PosedAt(times[b]), method);
      const double d = MaxDifference(vtkPointSet::SafeDownCast(out[b]), expected);
      Check(d <= 1e-12,
        "block " + std::to_string(b) + " at " + std::to_string(t) + tag +
          " equals the block skinned alone at its time (" + std::to_string(d) + ")");
      Check(std::abs(SkinnedAt(out[b]) - times[b]) < 1e-15,
        "block " + std::to_string(b) + " records its own time" + tag);
    }
    if (!held)
    {
      held = vtkPointSet::SafeDownCast(out[1]);
      heldCopy->DeepCopy(held);
    }
    else
    {
      Check(
        MaxDifference(held, heldCopy) == 0, "a block the caller holds is not overwritten" + tag);
      Check(held != out[1], "a held block is replaced by a new one" + tag);
    }
    // The oracle itself tells the times apart: blocks 0 and 3 share a mesh, not a pose.
    Check(
      MaxDifference(vtkPointSet::SafeDownCast(out[0]), vtkPointSet::SafeDownCast(out[3])) > 1e-2,
      "blocks 0 and 3 are posed at different times" + tag);
  }
  // An input block edited in place (its points moved, Modified) is skinned again, not reused.
  vtkPoints* moved = blocks[2]->GetPoints();
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->SetPoint(i, p[0] + 0.5, p[1], p[2] - 0.25);
  }
  moved->Modified();
  crowd->Modified(); // a composite's MTime leaves its blocks out: the pipeline needs this
  skin->UpdateTimeStep(0.8);
  {
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    const double d = out.size() == 5
      ? MaxDifference(vtkPointSet::SafeDownCast(out[2]), Alone(blocks[2], PosedAt(0.8), method))
      : 1.0;
    Check(d <= 1e-12, "an edited block is skinned again" + tag + " (" + std::to_string(d) + ")");
  }
  // The input is not modified.
  Check(!blocks[0]->GetFieldData()->GetArray(vtkSkinningFilter::GetSkinnedAtTimeArrayName()),
    "the input block is not marked" + tag);
  errors->Delete();
}

// A composite of skeletons of the mesh's structure.
void TestPerBlockSkeleton(int method)
{
  const std::string tag = std::string(method ? " (dual quaternion)" : " (linear)");
  std::mt19937 rng(5);
  vtkSmartPointer<vtkPolyData> shared = MakeCharacter(rng, 900, 2);
  const double times[4] = { 0.1, 0.35, 0.35, 0.8 };
  vtkNew<vtkMultiBlockDataSet> mesh, skeletons, innerMesh, innerSkeletons;
  std::vector<vtkSmartPointer<vtkPolyData>> blocks, poses;
  for (int b = 0; b < 4; ++b)
  {
    blocks.push_back(Share(b == 2 ? MakeCharacter(rng, 333).Get() : shared.Get()));
    poses.push_back(PosedAt(times[b]));
  }
  innerMesh->SetBlock(0, blocks[0]);
  innerMesh->SetBlock(1, blocks[1]);
  innerSkeletons->SetBlock(0, poses[0]);
  innerSkeletons->SetBlock(1, poses[1]);
  mesh->SetBlock(0, innerMesh);
  skeletons->SetBlock(0, innerSkeletons);
  mesh->SetBlock(1, blocks[2]);
  mesh->SetBlock(2, blocks[3]);
  skeletons->SetBlock(1, poses[2]);
  skeletons->SetBlock(2, poses[3]);

  vtkNew<vtkSkinningFilter> skin;
  skin->SetMethod(method);
  skin->SetInputData(mesh);
  skin->SetSkeletonData(skeletons);
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  for (int step = 0; step < 3; ++step)
  {
    if (step == 1)
    {
      // A new pose for skeleton 3 only: its block follows, the others keep theirs.
      vtkSmartPointer<vtkPolyData> moved = PosedAt(0.55);
      poses[3]->GetPointData()->AddArray(moved->GetPointData()->GetArray("PoseLocal"));
      poses[3]->Modified();
      skeletons->Modified();
    }
    if (step == 2)
    {
      // Skeleton 2's new pose in float (read through GetTuple, not the double fast path),
      // over the double pose its block read before.
      vtkNew<vtkFloatArray> later;
      later->DeepCopy(PosedAt(0.9)->GetPointData()->GetArray("PoseLocal"));
      later->SetName("PoseLocal");
      poses[2]->GetPointData()->AddArray(later);
      poses[2]->Modified();
      skeletons->Modified();
    }
    skin->Update();
    Check(errors->Errors.empty(), "no error" + tag + ": " + errors->Errors);
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    Check(out.size() == 4, "four skinned blocks" + tag);
    if (out.size() != 4)
    {
      break;
    }
    for (int b = 0; b < 4; ++b)
    {
      vtkSmartPointer<vtkPolyData> expected = Alone(blocks[b], poses[b], method);
      const double d = MaxDifference(vtkPointSet::SafeDownCast(out[b]), expected);
      Check(d <= 1e-12,
        "step " + std::to_string(step) + " block " + std::to_string(b) + tag +
          " equals the block skinned alone with its skeleton (" + std::to_string(d) + ")");
    }
    Check(
      MaxDifference(vtkPointSet::SafeDownCast(out[0]), vtkPointSet::SafeDownCast(out[1])) > 1e-2,
      "blocks 0 and 1 have different skeletons" + tag);
    Check(step == 0 ||
        MaxDifference(
          vtkPointSet::SafeDownCast(out[3]), Alone(blocks[3], PosedAt(times[3]), method)) > 1e-2,
      "block 3 follows its edited skeleton" + tag);
    Check(step < 2 ||
        MaxDifference(
          vtkPointSet::SafeDownCast(out[2]), Alone(blocks[2], PosedAt(times[2]), method)) > 1e-2,
      "block 2 follows its skeleton's float pose" + tag);
  }
  errors->Delete();
}

// Each bad crowd is an error naming the problem, with an empty output.
void TestBadInput()
{
  std::mt19937 rng(2);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 50);
  auto crowdOf = [&](int n)
  {
    auto c = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    for (int b = 0; b < n; ++b)
    {
      c->SetBlock(b, Share(character));
    }
    return c;
  };
  auto skeletonsOf = [](int n)
  {
    auto c = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    for (int b = 0; b < n; ++b)
    {
      c->SetBlock(b, PosedAt(0.1 * b));
    }
    return c;
  };
  auto expectError = [](vtkDataObject* mesh,
                       vtkAlgorithm* skeletonSource,
                       vtkDataObject* skeleton,
                       double time,
                       const std::string& expected,
                       const std::string& what)
  {
    vtkNew<vtkSkinningFilter> skin;
    skin->SetInputData(mesh);
    if (skeletonSource)
    {
      skin->SetSkeletonConnection(skeletonSource->GetOutputPort());
    }
    else
    {
      skin->SetSkeletonData(skeleton);
    }
    ErrorObserver* errors = ErrorObserver::New();
    errors->Observe(skin.Get());
    if (std::isnan(time))
    {
      skin->Update();
    }
    else
    {
      skin->UpdateTimeStep(time);
    }
    Check(errors->HasError(expected),
      what + ": expected \"" + expected + "\", got \"" + errors->Errors + "\"");
    vtkDataObject* out = skin->GetOutputDataObject(0);
    auto* c = vtkCompositeDataSet::SafeDownCast(out);
    Check(!c || c->GetNumberOfPoints() == 0, what + ": no output");
    errors->Delete();
  };
  const double none = std::numeric_limits<double>::quiet_NaN();

  // A composite of skeletons of another structure.
  expectError(crowdOf(3),
    nullptr,
    skeletonsOf(2),
    none,
    "block 3: the skeleton composite has no skeleton (vtkPolyData) at this block's place",
    "fewer skeletons than blocks");
  expectError(crowdOf(2),
    nullptr,
    skeletonsOf(3),
    none,
    "the skeleton composite does not have the mesh's structure: 3 skeletons for 2 mesh blocks",
    "more skeletons than blocks");
  {
    vtkSmartPointer<vtkMultiBlockDataSet> s = skeletonsOf(3);
    s->SetBlock(1, vtkSmartPointer<vtkUnstructuredGrid>::New());
    expectError(crowdOf(3),
      nullptr,
      s,
      none,
      "block 2: the skeleton composite has no skeleton (vtkPolyData)",
      "a grid for a skeleton");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> nested = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    nested->SetBlock(0, skeletonsOf(3));
    expectError(crowdOf(3),
      nullptr,
      nested,
      none,
      "the skeleton composite has no skeleton (vtkPolyData) at this block's place",
      "the skeletons one level deeper");
  }
  expectError(Share(character),
    nullptr,
    skeletonsOf(1),
    none,
    "a composite of skeletons needs a composite mesh",
    "one mesh, a composite of skeletons");
  {
    // Block 1's skeleton lacks the joints its influences name.
    vtkSmartPointer<vtkMultiBlockDataSet> s = skeletonsOf(2);
    vtkNew<vtkSkeletonBuilder> small;
    small->AddJoint("j0", nullptr, 0, 0, 0);
    small->AddJoint("j1", "j0", 0, 0, 1);
    small->Update();
    s->SetBlock(1, small->GetOutput());
    expectError(crowdOf(2),
      nullptr,
      s,
      none,
      "block 2: vertex ",
      "influences naming joints the block's skeleton lacks");
    expectError(crowdOf(2),
      nullptr,
      s,
      none,
      "references joint index",
      "influences naming joints the block's skeleton lacks (the index)");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> s = skeletonsOf(2);
    vtkNew<vtkPolyData> broken;
    broken->DeepCopy(s->GetBlock(1));
    broken->GetPointData()->RemoveArray("RestLocal");
    s->SetBlock(1, broken);
    expectError(
      crowdOf(2), nullptr, s, none, "block 2: invalid skeleton: ", "an invalid skeleton block");
    // Named blocks are named too, with the name they have now.
    vtkSmartPointer<vtkMultiBlockDataSet> named = crowdOf(2);
    named->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "walker 2");
    vtkNew<vtkSkinningFilter> skin;
    skin->SetInputData(named);
    skin->SetSkeletonData(s);
    ErrorObserver* errors = ErrorObserver::New();
    errors->Observe(skin.Get());
    skin->Update();
    Check(errors->HasError("block 2 (walker 2): invalid skeleton: "),
      "a named block's error: got \"" + errors->Errors + "\"");
    errors->Errors.clear();
    named->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "runner");
    named->Modified();
    skin->Update();
    Check(errors->HasError("block 2 (runner): invalid skeleton: "),
      "a renamed block's error: got \"" + errors->Errors + "\"");
    errors->Delete();
  }

  // One skeleton, per-block times.
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> anim = MakeAnimation(chain);
  {
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(3);
    SetFieldValue(c->GetBlock(2), "PoseTime", std::numeric_limits<double>::quiet_NaN());
    expectError(c,
      anim,
      nullptr,
      0.5,
      "block 3: field array PoseTime is nan: the block's time must be finite",
      "a NaN time");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(3);
    SetFieldValue(c->GetBlock(1), "PoseTimeOffset", std::numeric_limits<double>::infinity());
    expectError(
      c, anim, nullptr, 0.5, "block 2: field array PoseTimeOffset is inf", "an infinite offset");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    vtkNew<vtkDoubleArray> empty;
    empty->SetName("PoseTime");
    c->GetBlock(1)->GetFieldData()->AddArray(empty);
    expectError(c,
      anim,
      nullptr,
      0.5,
      "block 2: field array PoseTime must be one numeric value (the block's time), but has 0 "
      "tuples",
      "a missing time value");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    vtkNew<vtkStringArray> text;
    text->SetName("PoseTime");
    text->InsertNextValue("0.5");
    c->GetBlock(0)->GetFieldData()->AddArray(text);
    expectError(c,
      anim,
      nullptr,
      0.5,
      "block 1: field array PoseTime must be one numeric value",
      "a time as text");
  }
  {
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    SetFieldValue(c->GetBlock(1), "PoseTime", 0.1);
    SetFieldValue(c->GetBlock(1), "PoseTimeOffset", 0.1);
    expectError(c,
      anim,
      nullptr,
      0.5,
      "block 2: the block has both PoseTime and PoseTimeOffset",
      "both time arrays");
  }
  {
    // An offset with no time to add it to: a stored skeleton, no time requested.
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    SetFieldValue(c->GetBlock(1), "PoseTimeOffset", 0.1);
    anim->UpdateTimeStep(0.5);
    vtkNew<vtkPolyData> stored;
    stored->DeepCopy(anim->GetOutput());
    stored->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
    expectError(c,
      nullptr,
      stored,
      none,
      "block 2: PoseTimeOffset is relative to the skeleton's time, but the skeleton has none",
      "an offset without a time");
  }
  {
    // A time but no clip to sample there.
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    SetFieldValue(c->GetBlock(0), "PoseTime", 0.1);
    chain->Update();
    expectError(c,
      nullptr,
      chain->GetOutput(),
      0.5,
      "are posed from the skeleton's clip 0 (ActiveClip), but the skeleton has 0 clips",
      "a time without a clip");
  }
  {
    // Per-block time: influences naming joints the skeleton lacks.
    vtkSmartPointer<vtkMultiBlockDataSet> c = crowdOf(2);
    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(character);
    auto* joints = bad->GetPointData()->GetArray("JOINTS_0");
    joints->SetComponent(7, 0, 40);
    bad->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(7, 0, 0.5);
    c->SetBlock(1, bad);
    SetFieldValue(bad, "PoseTime", 0.25);
    expectError(c,
      anim,
      nullptr,
      0.5,
      "block 2: vertex 7 references joint index 40",
      "a timed block naming a joint the skeleton lacks");
  }
}

// A new pose of a block's skeleton (its joints unchanged: PoseLocal alone is read) is checked as
// a whole skeleton's is: NaN, an infinity or a bottom row off is an error naming the block and
// the joint, with no output, and the next good pose skins again. A new pose left unread because
// another block failed is read at the next execution, not lost.
void TestNewPosesAreChecked(int method)
{
  const std::string tag = std::string(method ? " (dual quaternion)" : " (linear)");
  std::mt19937 rng(13);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 80);
  vtkNew<vtkMultiBlockDataSet> mesh, skeletons;
  std::vector<vtkSmartPointer<vtkPolyData>> blocks, poses;
  for (int b = 0; b < 3; ++b)
  {
    blocks.push_back(Share(character));
    poses.push_back(PosedAt(0.2 + 0.3 * b));
    mesh->SetBlock(b, blocks[b]);
    skeletons->SetBlock(b, poses[b]);
  }
  vtkNew<vtkSkinningFilter> skin;
  skin->SetMethod(method);
  skin->SetInputData(mesh);
  skin->SetSkeletonData(skeletons);
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  // Skeleton b's PoseLocal replaced by the clip's pose at t, entry `entry` of joint 3 set to
  // `value` (none when entry < 0).
  auto pose = [&](int b, double t, int entry, double value)
  {
    vtkNew<vtkDoubleArray> p;
    p->DeepCopy(PosedAt(t)->GetPointData()->GetArray("PoseLocal"));
    p->SetName("PoseLocal");
    if (entry >= 0)
    {
      p->SetComponent(3, entry, value);
    }
    poses[b]->GetPointData()->AddArray(p);
    poses[b]->Modified();
    skeletons->Modified();
  };
  auto matches = [&](int b, double t, const std::string& what)
  {
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    const double d = out.size() == 3
      ? MaxDifference(vtkPointSet::SafeDownCast(out[b]), Alone(blocks[b], PosedAt(t), method))
      : std::numeric_limits<double>::infinity();
    Check(d <= 1e-12, what + tag + " (" + std::to_string(d) + ")");
  };
  auto fails = [&](const std::string& expected, const std::string& what)
  {
    errors->Errors.clear();
    skin->Update();
    Check(errors->HasError(expected),
      what + tag + ": expected \"" + expected + "\", got \"" + errors->Errors + "\"");
    auto* out = vtkCompositeDataSet::SafeDownCast(skin->GetOutputDataObject(0));
    Check(!out || out->GetNumberOfPoints() == 0, what + tag + ": no output");
  };
  skin->Update();
  Check(errors->Errors.empty(), "a crowd of three" + tag + ": " + errors->Errors);
  matches(1, 0.5, "block 1 posed by its skeleton");

  pose(1, 0.6, 5, std::numeric_limits<double>::quiet_NaN());
  fails("block 2: invalid skeleton: PoseLocal of joint 3 ('j3') has a NaN or infinite entry",
    "a new pose with a NaN");
  pose(1, 0.6, 14, 1e-6);
  fails("block 2: invalid skeleton: PoseLocal of joint 3 ('j3') is not affine",
    "a new pose with a bottom row off");
  pose(1, 0.6, 11, std::numeric_limits<double>::infinity());
  fails("block 2: invalid skeleton: PoseLocal of joint 3 ('j3') has a NaN or infinite entry",
    "a new pose with an infinity");
  pose(1, 0.6, -1, 0);
  errors->Errors.clear();
  skin->Update();
  Check(errors->Errors.empty(), "a good pose again" + tag + ": " + errors->Errors);
  matches(1, 0.6, "block 1 follows its good pose again");

  // Skeleton 0's new pose, in the execution that block 2's bad mesh fails.
  pose(0, 0.9, -1, 0);
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(character);
  bad->GetPointData()->GetArray("JOINTS_0")->SetComponent(7, 0, 40);
  bad->GetPointData()->GetArray("WEIGHTS_0")->SetComponent(7, 0, 0.5);
  mesh->SetBlock(2, bad);
  fails("block 3: vertex 7 references joint index 40", "a bad mesh beside a new pose");
  mesh->SetBlock(2, blocks[2]);
  errors->Errors.clear();
  skin->Update();
  Check(errors->Errors.empty(), "the mesh mended" + tag + ": " + errors->Errors);
  matches(0, 0.9, "block 0 has the new pose of the failed execution");
  matches(2, 0.8, "block 2 skinned again");
  errors->Delete();
}

// A skeleton's PoseLocal edited in place is read again whichever object the edit marks modified:
// the array, the skeleton's point data or the skeleton itself (the pipeline's own signal).
void TestPoseEditedInPlace()
{
  std::mt19937 rng(23);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 60);
  vtkNew<vtkMultiBlockDataSet> mesh, skeletons;
  vtkSmartPointer<vtkPolyData> block = Share(character), pose = PosedAt(0.2);
  mesh->SetBlock(0, Share(character));
  mesh->SetBlock(1, block);
  skeletons->SetBlock(0, PosedAt(0.7));
  skeletons->SetBlock(1, pose);
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(mesh);
  skin->SetSkeletonData(skeletons);
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  skin->Update();
  const double times[3] = { 0.45, 0.6, 0.95 };
  for (int kind = 0; kind < 3; ++kind)
  {
    vtkDataArray* local = pose->GetPointData()->GetArray("PoseLocal");
    vtkSmartPointer<vtkPolyData> posed = PosedAt(times[kind]);
    vtkDataArray* next = posed->GetPointData()->GetArray("PoseLocal");
    for (vtkIdType j = 0; j < local->GetNumberOfTuples(); ++j)
    {
      local->SetTuple(j, next->GetTuple(j)); // SetTuple marks nothing modified
    }
    vtkObject* marked = kind == 0 ? static_cast<vtkObject*>(local)
      : kind == 1                 ? static_cast<vtkObject*>(pose->GetPointData())
                                  : static_cast<vtkObject*>(pose);
    marked->Modified();
    skeletons->Modified();
    skin->Update();
    Check(errors->Errors.empty(), "a pose edited in place: " + errors->Errors);
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    const double d = out.size() == 2
      ? MaxDifference(vtkPointSet::SafeDownCast(out[1]),
          Alone(block, PosedAt(times[kind]), vtkSkinningFilter::LINEAR))
      : std::numeric_limits<double>::infinity();
    const char* names[3] = { "the array", "the point data", "the skeleton" };
    Check(d <= 1e-12,
      std::string("a pose edited in place, ") + names[kind] + " marked modified, is read again (" +
        std::to_string(d) + ")");
  }
  errors->Delete();
}

// Skeletons of two rigs (other inverse bind matrices, the same joints) in turn: the blocks of a
// rig share its matrices, and each block is posed by its own rig, after a whole read and after
// new poses alone.
void TestTwoRigs()
{
  std::mt19937 rng(17);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 70);
  vtkNew<vtkMultiBlockDataSet> mesh, skeletons;
  std::vector<vtkSmartPointer<vtkPolyData>> blocks, poses;
  for (int b = 0; b < 4; ++b)
  {
    blocks.push_back(Share(character));
    poses.push_back(PosedAt(0.1 + 0.2 * b));
    if (b % 2)
    {
      // Rig B: joint 2's bind pose moved, so its inverse bind matrix differs.
      vtkDataArray* inverseBind = poses[b]->GetPointData()->GetArray("InverseBind");
      inverseBind->SetComponent(2, 3, inverseBind->GetComponent(2, 3) + 0.25);
    }
    mesh->SetBlock(b, blocks[b]);
    skeletons->SetBlock(b, poses[b]);
  }
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(mesh);
  skin->SetSkeletonData(skeletons);
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  for (int step = 0; step < 4; ++step)
  {
    if (step == 1)
    {
      for (int b = 0; b < 4; ++b)
      {
        poses[b]->GetPointData()->AddArray(
          PosedAt(0.9 - 0.2 * b)->GetPointData()->GetArray("PoseLocal"));
        poses[b]->Modified();
      }
    }
    if (step == 2)
    {
      // Skeleton 0's inverse bind matrices edited in place: it is read whole again, its rig
      // now its own.
      vtkDataArray* inverseBind = poses[0]->GetPointData()->GetArray("InverseBind");
      inverseBind->SetComponent(4, 7, inverseBind->GetComponent(4, 7) - 0.3);
      inverseBind->Modified();
    }
    if (step == 3)
    {
      // Arrays whose names are like the joints' (and one unnamed) change nothing.
      for (const char* name : { "J", "JointNames", "Joint", "P", "RestLocalCopy", "" })
      {
        vtkNew<vtkDoubleArray> decoy;
        decoy->SetName(*name ? name : nullptr);
        decoy->SetNumberOfTuples(poses[2]->GetNumberOfPoints());
        decoy->Fill(1.0);
        poses[2]->GetPointData()->AddArray(decoy);
      }
      poses[2]->Modified();
    }
    skeletons->Modified();
    skin->Update();
    Check(errors->Errors.empty(), "two rigs: " + errors->Errors);
    const std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
    Check(out.size() == 4, "two rigs: four skinned blocks");
    for (std::size_t b = 0; b < out.size() && out.size() == 4; ++b)
    {
      const double d = MaxDifference(
        vtkPointSet::SafeDownCast(out[b]), Alone(blocks[b], poses[b], vtkSkinningFilter::LINEAR));
      Check(d <= 1e-12,
        "step " + std::to_string(step) + " block " + std::to_string(b) +
          " is posed by its own rig (" + std::to_string(d) + ")");
    }
    // Block 1's pose with rig A's matrices: what sharing the wrong rig would give.
    vtkNew<vtkPolyData> asA;
    asA->DeepCopy(poses[1]);
    vtkNew<vtkDoubleArray> inverseBindA;
    inverseBindA->DeepCopy(poses[0]->GetPointData()->GetArray("InverseBind"));
    asA->GetPointData()->AddArray(inverseBindA);
    Check(out.size() == 4 &&
        MaxDifference(vtkPointSet::SafeDownCast(out[1]),
          Alone(blocks[1], asA, vtkSkinningFilter::LINEAR)) > 1e-3,
      "block 1 is not posed by rig A");
  }
  errors->Delete();
}

// A block whose mesh is unchanged is reused from step to step, but its influences are checked
// again against the joints that pose it now: its skeleton swapped for a shorter one is an
// error naming the joint, not a silent skinning that skips the missing joints.
void TestReusedBlockRechecksJoints()
{
  std::mt19937 rng(9);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 60);
  vtkNew<vtkMultiBlockDataSet> mesh, skeletons;
  for (int b = 0; b < 2; ++b)
  {
    mesh->SetBlock(b, Share(character));
    skeletons->SetBlock(b, PosedAt(0.2 + 0.3 * b));
  }
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(mesh);
  skin->SetSkeletonData(skeletons);
  ErrorObserver* errors = ErrorObserver::New();
  errors->Observe(skin.Get());
  skin->Update();
  Check(errors->Errors.empty(), "a crowd of two skinned: " + errors->Errors);
  skeletons->SetBlock(1, PosedAt(0.7)); // a new pose, the same joints: reused, no error
  skin->Update();
  Check(errors->Errors.empty(), "a new skeleton with the same joints: " + errors->Errors);
  vtkNew<vtkSkeletonBuilder> shorter;
  for (int j = 0; j < 3; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    const std::string parent = "j" + std::to_string(j - 1);
    shorter->AddJoint(name.c_str(), j == 0 ? nullptr : parent.c_str(), 0, 0, 0.8);
  }
  shorter->Update();
  vtkNew<vtkPolyData> three;
  three->DeepCopy(shorter->GetOutput());
  skeletons->SetBlock(1, three);
  skin->Update();
  Check(errors->HasError("block 2: vertex") && errors->HasError("but the skeleton has 3 joints"),
    "a reused block's skeleton with fewer joints than its influences name: got \"" +
      errors->Errors + "\"");
  auto* out = vtkCompositeDataSet::SafeDownCast(skin->GetOutputDataObject(0));
  Check(!out || out->GetNumberOfPoints() == 0, "no output after the error");
  errors->Delete();
}

// Counts ModifiedEvent callbacks and whether any ran off the thread that created it.
class ModifiedCounter : public vtkCommand
{
public:
  static ModifiedCounter* New() { return new ModifiedCounter; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    ++this->Calls; // atomic: a callback on another thread must not lose a count
    if (std::this_thread::get_id() != this->Owner)
    {
      this->OffThread = true;
    }
  }
  std::atomic<int> Calls{ 0 };
  std::atomic<bool> OffThread{ false };
  std::thread::id Owner = std::this_thread::get_id();
};

// The reused blocks of a crowd step are refreshed in parallel, but an output array observed
// for ModifiedEvent gets its callback on the thread that runs the filter, once per step.
void TestObservedOutputsAreModifiedOnTheCallingThread()
{
  std::mt19937 rng(4);
  vtkSmartPointer<vtkPolyData> character = MakeCharacter(rng, 40);
  constexpr int count = 96; // several parallel tasks
  vtkNew<vtkMultiBlockDataSet> crowd;
  for (int b = 0; b < count; ++b)
  {
    vtkSmartPointer<vtkPolyData> block = Share(character);
    SetFieldValue(block, "PoseTimeOffset", 0.01 * b);
    crowd->SetBlock(b, block);
  }
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> anim = MakeAnimation(chain);
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(crowd);
  skin->SetSkeletonConnection(anim->GetOutputPort());
  skin->UpdateTimeStep(0.1);
  std::vector<vtkDataObject*> out = Leaves(skin->GetOutputDataObject(0));
  Check(out.size() == count, "the observed crowd is skinned");
  vtkNew<ModifiedCounter> counter;
  std::vector<vtkDataArray*> observed;
  for (vtkDataObject* d : out)
  {
    vtkDataArray* points = vtkPointSet::SafeDownCast(d)->GetPoints()->GetData();
    points->AddObserver(vtkCommand::ModifiedEvent, counter);
    observed.push_back(points);
  }
  skin->UpdateTimeStep(0.2);
  out = Leaves(skin->GetOutputDataObject(0));
  bool reused = out.size() == count;
  for (std::size_t b = 0; reused && b < out.size(); ++b)
  {
    reused = vtkPointSet::SafeDownCast(out[b])->GetPoints()->GetData() == observed[b];
  }
  Check(reused, "the blocks' output arrays are reused");
  Check(counter->Calls == count,
    "one ModifiedEvent per observed block and step (" + std::to_string(counter->Calls) + ")");
  Check(!counter->OffThread, "every ModifiedEvent callback on the filter's thread");
  for (vtkDataArray* a : observed)
  {
    a->RemoveObserver(counter);
  }
}

// Blocks sharing their influence arrays (shallow copies of two models, interleaved) against
// the same crowd of deep copies (nothing shared): the same bits, before and after the shared
// weights change (the influences prepared once for the shared arrays follow them).
void TestSharedInfluences()
{
  std::mt19937 rng(77);
  for (int sets : { 1, 2 })
  {
    vtkSmartPointer<vtkPolyData> models[2] = { MakeCharacter(rng, 1003, sets),
      MakeCharacter(rng, 517, sets) };
    const int count = 13;
    vtkNew<vtkMultiBlockDataSet> shared, copied;
    for (int c = 0; c < count; ++c)
    {
      vtkPolyData* model = models[c % 3 == 1 ? 1 : 0];
      vtkSmartPointer<vtkPolyData> a = Share(model);
      auto b = vtkSmartPointer<vtkPolyData>::New();
      b->DeepCopy(model);
      b->GetFieldData()->Initialize();
      for (vtkPolyData* block : { a.Get(), b.Get() })
      {
        SetFieldValue(block, vtkSkinningFilter::GetPoseTimeOffsetArrayName(), 0.037 * c);
      }
      shared->SetBlock(static_cast<unsigned int>(c), a);
      copied->SetBlock(static_cast<unsigned int>(c), b);
    }
    vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
    vtkSmartPointer<vtkKeyframeAnimation> anim = MakeAnimation(chain);
    vtkNew<vtkSkinningFilter> skinShared, skinCopied;
    skinShared->SetInputData(shared);
    skinCopied->SetInputData(copied);
    for (vtkSkinningFilter* f : { skinShared.Get(), skinCopied.Get() })
    {
      f->SetSkeletonConnection(anim->GetOutputPort());
    }
    auto compare = [&](double t, const std::string& when)
    {
      skinShared->UpdateTimeStep(t);
      skinCopied->UpdateTimeStep(t);
      const std::vector<vtkDataObject*> a = Leaves(skinShared->GetOutputDataObject(0));
      const std::vector<vtkDataObject*> b = Leaves(skinCopied->GetOutputDataObject(0));
      Check(a.size() == static_cast<std::size_t>(count) && b.size() == a.size(),
        "shared influences: every block skinned " + when);
      double worst = a.size() == b.size() ? 0 : 1;
      for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
      {
        worst = std::max(
          worst, MaxDifference(vtkPointSet::SafeDownCast(a[k]), vtkPointSet::SafeDownCast(b[k])));
      }
      Check(worst == 0,
        "shared influences give the bits of unshared ones " + when + " (" + std::to_string(sets) +
          " sets, " + std::to_string(worst) + ")");
      Check(
        skinShared->GetNumberOfZeroWeightVertices() == skinCopied->GetNumberOfZeroWeightVertices(),
        "shared influences: the same zero-weight count " + when);
      auto out = vtkSmartPointer<vtkPolyData>::New();
      out->DeepCopy(vtkPolyData::SafeDownCast(a.empty() ? nullptr : a[0]));
      return out;
    };
    const vtkSmartPointer<vtkPolyData> before = compare(0.3, "at first");
    compare(0.7, "at the next step");
    // Vertex 9 of model 0 now follows joint 2 alone, in the shared arrays and in the copies.
    auto reweigh = [](vtkPolyData* mesh)
    {
      vtkDataArray* joints = mesh->GetPointData()->GetArray("JOINTS_0");
      vtkDataArray* weights = mesh->GetPointData()->GetArray("WEIGHTS_0");
      joints->SetTuple4(9, 2, 0, 0, 0);
      weights->SetTuple4(9, 1, 0, 0, 0);
      joints->Modified();
      weights->Modified();
    };
    reweigh(models[0]);
    for (int c = 0; c < count; ++c)
    {
      if (c % 3 != 1)
      {
        reweigh(vtkPolyData::SafeDownCast(copied->GetBlock(static_cast<unsigned int>(c))));
      }
    }
    shared->Modified();
    copied->Modified();
    const vtkSmartPointer<vtkPolyData> after = compare(0.3, "after the weights change");
    double moved = 0;
    for (int k = 0; k < 3; ++k)
    {
      moved = std::max(moved, std::abs(before->GetPoint(9)[k] - after->GetPoint(9)[k]));
    }
    Check(moved > 1e-3, "the reweighed vertex moves (" + std::to_string(moved) + ")");
  }
}

} // namespace

int TestSkinningCrowd(int, char*[])
{
  for (int method : { static_cast<int>(vtkSkinningFilter::LINEAR),
         static_cast<int>(vtkSkinningFilter::DUAL_QUATERNION) })
  {
    TestPerBlockTime(method);
    TestPerBlockSkeleton(method);
    TestNewPosesAreChecked(method);
  }
  TestTwoRigs();
  TestPoseEditedInPlace();
  TestBadInput();
  TestReusedBlockRechecksJoints();
  TestObservedOutputsAreModifiedOnTheCallingThread();
  TestSharedInfluences();
  if (Failures)
  {
    std::cerr << Failures << " checks failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
