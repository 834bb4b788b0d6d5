// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The glTF reader's document builder on its own (ArmatureGLTFLoader + ArmatureGLTFDocument,
// no pipeline): a small file written here whose node order differs from its hierarchy and
// whose skin lists its joints in yet another order. Checks what each stage builds: joints in
// node order with parents before children in Order, non-joint ancestors kept, inverse binds
// following the skin's order, JOINTS_0 mapped onto skeleton joints, weights normalized or not,
// channels (joint, path, interpolation, keys), clips and their durations, animations that are
// not clips; then one malformed file per class of problem (loader, node transform, skin,
// hierarchy, accessor, mesh, influences, animation, channel) and its exact message.
#include "ArmatureGLTFDocument.h"
#include "ArmatureGLTFLoader.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestWriter.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace armature_test;
using armature::gltf::Document;

namespace
{

/// Row-major translation matrix.
std::vector<double> Translation(double x, double y, double z)
{
  return { 1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1 };
}

/// Nodes: 0 hand (child of 2), 1 the skinned mesh node, 2 arm (child of 3), 3 root (a scaled
/// non-joint ancestor). The skin lists arm before hand. Animations: "wave" (arm rotation,
/// LINEAR over [0, 2]; hand translation, STEP over [0.5, 1.5]), "blink" (morph weights of a
/// mesh without targets, ignored with a warning, and the mesh node: not a clip) and an unnamed one
/// (root translation, CUBICSPLINE over [1, 4]).
GLTFTestWriter Character(const std::function<void(GLTFTestWriter&)>& edit = nullptr)
{
  GLTFTestWriter w;
  w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3", false, true); // 0
  w.Add(std::vector<std::uint8_t>{ 0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0 },
    GLTF_UNSIGNED_BYTE,
    "VEC4");                                                                                   // 1
  w.Add(std::vector<float>{ 1, 0, 0, 0, 1, 0, 0, 0, 0.25f, 0.25f, 0, 0 }, GLTF_FLOAT, "VEC4"); // 2
  w.Add(std::vector<std::uint16_t>{ 0, 1, 2 }, GLTF_UNSIGNED_SHORT, "SCALAR");                 // 3
  std::vector<float> ibm = ColumnMajor(Translation(0, -2, 0)); // arm
  const std::vector<float> hand = ColumnMajor(Translation(0, -6, 0));
  ibm.insert(ibm.end(), hand.begin(), hand.end());
  w.Add(ibm, GLTF_FLOAT, "MAT4");                                                // 4
  w.Add(std::vector<float>{ 0, 2 }, GLTF_FLOAT, "SCALAR", false, true);          // 5
  w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0.6f, 0.8f }, GLTF_FLOAT, "VEC4"); // 6
  w.Add(std::vector<float>{ 0.5f, 1.5f }, GLTF_FLOAT, "SCALAR", false, true);    // 7
  w.Add(std::vector<float>{ 0, 2, 0, 0, 3, 0 }, GLTF_FLOAT, "VEC3");             // 8
  w.Add(std::vector<float>{ 1, 4 }, GLTF_FLOAT, "SCALAR", false, true);          // 9
  w.Add(std::vector<float>(18, 0.5f), GLTF_FLOAT, "VEC3");                       // 10
  w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR");                       // 11
  w.Nodes = "{\"name\": \"hand\", \"translation\": [0, 2, 0]},\n"
            "{\"name\": \"skinned\", \"mesh\": 0, \"skin\": 0, \"translation\": [5, 0, 0]},\n"
            "{\"name\": \"arm\", \"children\": [0], \"translation\": [0, 1, 0]},\n"
            "{\"name\": \"root\", \"children\": [2], \"scale\": [2, 2, 2]}";
  w.SceneNodes = "3, 1";
  w.Meshes = "{\"name\": \"body\", \"primitives\": [{\"attributes\": {\"POSITION\": 0, "
             "\"JOINTS_0\": 1, \"WEIGHTS_0\": 2}, \"indices\": 3}]}";
  w.Skins = "{\"name\": \"rig\", \"joints\": [2, 0], \"inverseBindMatrices\": 4}";
  w.Animations =
    "{\"name\": \"wave\", \"channels\": ["
    "{\"sampler\": 0, \"target\": {\"node\": 2, \"path\": \"rotation\"}},"
    "{\"sampler\": 1, \"target\": {\"node\": 0, \"path\": \"translation\"}}],"
    " \"samplers\": [{\"input\": 5, \"output\": 6},"
    " {\"input\": 7, \"output\": 8, \"interpolation\": \"STEP\"}]},\n"
    "{\"name\": \"blink\", \"channels\": ["
    "{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"weights\"}},"
    "{\"sampler\": 1, \"target\": {\"node\": 1, \"path\": \"translation\"}}],"
    " \"samplers\": [{\"input\": 5, \"output\": 11}, {\"input\": 7, \"output\": 8}]},\n"
    "{\"channels\": [{\"sampler\": 0, \"target\": {\"node\": 3, \"path\": \"translation\"}}],"
    " \"samplers\": [{\"input\": 9, \"output\": 10, \"interpolation\": \"CUBICSPLINE\"}]}";
  if (edit)
  {
    edit(w);
  }
  return w;
}

void Replace(std::string& s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  if (at != std::string::npos)
  {
    s.replace(at, from.size(), to);
  }
}

/// Loads `file` and builds `doc` from it: "" or the loader's or the builder's message.
std::string Build(const std::string& file, bool normalize, Document& doc)
{
  std::shared_ptr<vtkGLTFDocumentLoader::Model> model;
  std::vector<std::string> warnings;
  std::string e = armature::gltf::LoadModel(file, false, model, warnings);
  if (!e.empty())
  {
    return e;
  }
  if (!model)
  {
    return "LoadModel succeeded without a model";
  }
  return armature::gltf::BuildDocument(*model, normalize, doc);
}

bool SameMatrix(const armature::Mat4& m, const std::vector<double>& rowMajor)
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      const std::size_t at = 4 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c);
      if (std::abs(m[c][r] - rowMajor[at]) > 1e-12)
      {
        return false;
      }
    }
  }
  return true;
}

void ClipRange(const armature::AnimationClip& clip, double range[2])
{
  range[0] = 1e300;
  range[1] = -1e300;
  for (const armature::AnimationChannel& c : clip.Channels)
  {
    range[0] = std::min(range[0], c.Times.front());
    range[1] = std::max(range[1], c.Times.back());
  }
}

int CheckValidDocument(const std::string& file)
{
  Document doc;
  const std::string e = Build(file, true, doc);
  if (!e.empty())
  {
    std::cerr << "unexpected error: " << e << "\n";
    return EXIT_FAILURE;
  }

  // Skeleton: the skin joints and their ancestor, in node order; Order has parents first.
  const armature::Skeleton& rest = doc.Rest;
  ARMATURE_CHECK(rest.Names == (std::vector<std::string>{ "hand", "arm", "root" }));
  ARMATURE_CHECK(rest.Parents == (std::vector<int>{ 1, 2, -1 }));
  ARMATURE_CHECK(rest.Order == (std::vector<int>{ 2, 1, 0 }));
  ARMATURE_CHECK(doc.Mapping.JointNode == (std::vector<int>{ 0, 2, 3 }));
  ARMATURE_CHECK(doc.Mapping.IsSkinJoint == (std::vector<bool>{ true, true, false }));
  ARMATURE_CHECK(SameMatrix(rest.RestLocal[0], Translation(0, 2, 0)));
  // The skin's bind frame (GLTFBindFrame.h): its top joint's rest world transform, the arm's
  // S(2) T(0, 1, 0), times its inverse bind T(0, -2, 0): B = S(2) T(0, -1, 0).
  ARMATURE_CHECK(doc.BindFrames.size() == 1);
  const std::vector<double> frame = { 2, 0, 0, 0, 0, 2, 0, -2, 0, 0, 2, 0, 0, 0, 0, 1 };
  ARMATURE_CHECK(SameMatrix(doc.BindFrames[0].Frame, frame));
  // Inverse binds follow the skin's order (arm, hand), not the node order, rebased onto B:
  // the file's T(0, -6, 0) and T(0, -2, 0) times B^-1 = T(0, 1, 0) S(1/2).
  ARMATURE_CHECK(
    SameMatrix(rest.InverseBind[0], { 0.5, 0, 0, 0, 0, 0.5, 0, -5, 0, 0, 0.5, 0, 0, 0, 0, 1 }));
  ARMATURE_CHECK(
    SameMatrix(rest.InverseBind[1], { 0.5, 0, 0, 0, 0, 0.5, 0, -1, 0, 0, 0.5, 0, 0, 0, 0, 1 }));
  // The non-joint root gets the inverse of its bind-pose world transform (scale 2).
  ARMATURE_CHECK(
    SameMatrix(rest.InverseBind[2], { 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1 }));
  ARMATURE_CHECK(doc.Skins.size() == 1 && doc.Skins[0].Name == "rig");
  ARMATURE_CHECK(doc.Skins[0].Joints == (std::vector<int>{ 1, 0 }));
  ARMATURE_CHECK(doc.Skeleton->GetNumberOfPoints() == 3);
  vtkDataArray* gltfNode = doc.Skeleton->GetPointData()->GetArray("GLTFNode");
  ARMATURE_CHECK(gltfNode && gltfNode->GetNumberOfTuples() == 3);
  ARMATURE_CHECK(
    gltfNode->GetTuple1(0) == 0 && gltfNode->GetTuple1(1) == 2 && gltfNode->GetTuple1(2) == 3);

  // Mesh: one block, named after node and mesh, JOINTS_0 as skeleton joints, weights
  // normalized.
  ARMATURE_CHECK(doc.Mesh->GetNumberOfBlocks() == 1);
  ARMATURE_CHECK(
    std::string(doc.Mesh->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME())) == "skinned/body/0");
  ARMATURE_CHECK(doc.Primitives.size() == 1 && doc.Primitives[0].Name == "skinned/body/0");
  ARMATURE_CHECK(doc.Primitives[0].Points == 3 && doc.Primitives[0].Sets == 1);
  ARMATURE_CHECK(doc.Primitives[0].Node == 1 && doc.Primitives[0].Skin == 0 &&
    doc.Primitives[0].Joint == -1 && doc.Primitives[0].Mesh == 0);
  // One warning: "blink" animates the weights of a mesh without morph targets.
  ARMATURE_CHECK(doc.Warnings.size() == 1 &&
    doc.Warnings[0].find("no mesh with morph targets: ignored") != std::string::npos);
  vtkPolyData* block = vtkPolyData::SafeDownCast(doc.Mesh->GetBlock(0));
  ARMATURE_CHECK(block && block->GetNumberOfPoints() == 3 && block->GetNumberOfPolys() == 1);
  // The vertices moved by B: (1, 0, 0) to (2, -2, 0).
  double moved[3];
  block->GetPoint(1, moved);
  ARMATURE_CHECK(moved[0] == 2 && moved[1] == -2 && moved[2] == 0);
  vtkDataArray* joints = block->GetPointData()->GetArray("JOINTS_0");
  vtkDataArray* weights = block->GetPointData()->GetArray("WEIGHTS_0");
  ARMATURE_CHECK(joints && weights && joints->GetNumberOfComponents() == 4);
  // Skin joint 0 is the arm (skeleton joint 1), skin joint 1 the hand (joint 0).
  ARMATURE_CHECK(joints->GetComponent(0, 0) == 1 && joints->GetComponent(0, 1) == 0);
  ARMATURE_CHECK(joints->GetComponent(1, 0) == 0 && joints->GetComponent(1, 1) == 1);
  ARMATURE_CHECK_NEAR(weights->GetComponent(2, 0), 0.5, 1e-7);
  ARMATURE_CHECK_NEAR(weights->GetComponent(2, 1), 0.5, 1e-7);

  // Animations: three, of which two move joints and become clips.
  ARMATURE_CHECK(doc.Animations.size() == 3);
  ARMATURE_CHECK(doc.Animations[0].Name == "wave" && doc.Animations[0].MorphChannels == 0);
  ARMATURE_CHECK(doc.Animations[1].Name == "blink" && doc.Animations[1].MorphChannels == 1);
  ARMATURE_CHECK(doc.Animations[2].Name == "animation2");
  ARMATURE_CHECK(doc.Clips.size() == 2 && doc.ClipInfos.size() == 2);
  ARMATURE_CHECK(doc.ClipInfos[0].Animation == 0 && doc.ClipInfos[1].Animation == 2);

  const armature::AnimationClip& wave = doc.Clips[0];
  ARMATURE_CHECK(wave.Name == "wave" && wave.Channels.size() == 2);
  const armature::AnimationChannel& arm = wave.Channels[0];
  ARMATURE_CHECK(arm.Joint == 1 && arm.Path == armature::TrackPath::Rotation);
  ARMATURE_CHECK(arm.Mode == armature::Interpolation::Linear);
  ARMATURE_CHECK(arm.Times == (std::vector<double>{ 0, 2 }) && arm.Values.size() == 8);
  ARMATURE_CHECK_NEAR(arm.Values[7], 0.8, 1e-7);
  const armature::AnimationChannel& hand = wave.Channels[1];
  ARMATURE_CHECK(hand.Joint == 0 && hand.Path == armature::TrackPath::Translation);
  ARMATURE_CHECK(hand.Mode == armature::Interpolation::Step);
  ARMATURE_CHECK(hand.Times == (std::vector<double>{ 0.5, 1.5 }));
  ARMATURE_CHECK(hand.Values == (std::vector<double>{ 0, 2, 0, 0, 3, 0 }));
  double range[2];
  ClipRange(wave, range);
  ARMATURE_CHECK(range[0] == 0 && range[1] == 2);

  const armature::AnimationClip& late = doc.Clips[1];
  ARMATURE_CHECK(late.Name == "animation2" && late.Channels.size() == 1);
  ARMATURE_CHECK(late.Channels[0].Joint == 2);
  ARMATURE_CHECK(late.Channels[0].Mode == armature::Interpolation::CubicSpline);
  ARMATURE_CHECK(late.Channels[0].Values.size() == 18);
  ClipRange(late, range);
  ARMATURE_CHECK(range[0] == 1 && range[1] == 4);
  // The clips are in the skeleton's field data too (what a saved .vtp replays).
  ARMATURE_CHECK(doc.Skeleton->GetFieldData()->GetNumberOfArrays() > 0);

  // Without normalization the weights stay as stored.
  Document raw;
  ARMATURE_CHECK(Build(file, false, raw).empty());
  vtkDataArray* rawWeights =
    vtkPolyData::SafeDownCast(raw.Mesh->GetBlock(0))->GetPointData()->GetArray("WEIGHTS_0");
  ARMATURE_CHECK_NEAR(rawWeights->GetComponent(2, 0), 0.25, 1e-7);
  return EXIT_SUCCESS;
}

struct BadCase
{
  const char* Class;
  std::function<void(GLTFTestWriter&)> Edit;
  const char* Expected; ///< the whole message
};

} // namespace

int TestGLTFDocument(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = std::string(tempDirC) + "/";

  const std::string good = dir + "document_good.gltf";
  ARMATURE_CHECK(Character().Write(good));
  if (CheckValidDocument(good) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }

  const BadCase cases[] = {
    { "loader: node transform",
      [](GLTFTestWriter& w) { Replace(w.Nodes, "\"translation\": [0, 2, 0]", "\"matrix\": [1]"); },
      "node 0 ('hand'): matrix must be an array of 16 numbers, it has 1 values" },
    { "node transform",
      [](GLTFTestWriter& w)
      { Replace(w.Nodes, "\"scale\": [2, 2, 2]", "\"rotation\": [0, 0, 0, 0]"); },
      "node 3 ('root') has a zero or non-finite rotation quaternion" },
    { "skin",
      [](GLTFTestWriter& w) { Replace(w.Skins, "[2, 0]", "[2, 0, 3]"); },
      "skin 0 ('rig') has 2 inverse bind matrices for 3 joints" },
    { "hierarchy",
      [](GLTFTestWriter& w)
      { Replace(w.Nodes, "\"name\": \"hand\"", "\"name\": \"hand\", \"children\": [3]"); },
      "the node hierarchy has a cycle (the hierarchy has a cycle through joint 0)" },
    { "accessor",
      [](GLTFTestWriter& w) { Replace(w.Meshes, "\"POSITION\": 0", "\"POSITION\": 42"); },
      "mesh 0 ('body') primitive 0 attribute POSITION: accessor 42 does not exist (the file has "
      "12 accessors)" },
    { "mesh",
      [](GLTFTestWriter& w) { Replace(w.Meshes, "\"POSITION\": 0, ", ""); },
      "mesh 0 ('body') primitive 0 has no POSITION attribute" },
    { "influences",
      [](GLTFTestWriter& w) { Replace(w.Meshes, "\"JOINTS_0\": 1, ", ""); },
      "mesh 0 ('body') primitive 0 has WEIGHTS_0 without JOINTS_0 (every influence set needs "
      "both)" },
    { "animation",
      [](GLTFTestWriter& w)
      { w.Animations += ",\n{\"name\": \"empty\", \"channels\": [], \"samplers\": []}"; },
      "animation 3 ('empty') has no channels" },
    { "channel",
      [](GLTFTestWriter& w) { Replace(w.Animations, "\"output\": 6", "\"output\": 10"); },
      "animation 0 ('wave') channel 0 (rotation of node 2 ('arm')) output must be VEC4, not VEC3" },
    { "channel keys",
      [](GLTFTestWriter& w) { Replace(w.Animations, "\"output\": 8, ", "\"output\": 10, "); },
      "animation 0 ('wave') channel 1 (translation of node 0 ('hand')) has 2 key times but 6 "
      "output values (expected 2)" },
  };
  int failures = 0;
  for (const BadCase& c : cases)
  {
    const std::string file = dir + "document_bad.gltf";
    if (!Character(c.Edit).Write(file))
    {
      std::cerr << c.Class << ": cannot write " << file << "\n";
      return EXIT_FAILURE;
    }
    Document doc;
    const std::string e = Build(file, true, doc);
    if (e != c.Expected)
    {
      std::cerr << c.Class << ": expected \"" << c.Expected << "\", got \"" << e << "\"\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
