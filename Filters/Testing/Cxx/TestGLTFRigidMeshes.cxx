// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Every mesh of a glTF scene: meshes on nodes without a skin are rigid blocks, skinned with
// weight 1 to their node's joint. Files written here, read by vtkGLTFCharacterReader ->
// vtkSkinningFilter and compared with VTK 9.1's vtkGLTFReader (ApplyDeformationsToGeometry,
// which moves a rigid mesh by its node's global transform) at times between the keys and at
// rest, every block's points (and the rigid blocks' normals) to 1e-5 of the scene diagonal:
// - a rigid prop with two primitives under an animated bone, through a non-joint node with a
//   scale of its own;
// - one mesh on three nodes: on a skin joint whose inverse bind is not its rest world
//   inverse, on an animated node outside every skin, and on that node's child;
// - two skinned meshes with two skins sharing a node under different inverse binds;
// - a file without skins (a node-animated mechanism, like box_animated.gltf).
// Also the block order and names, the reader's per-block getters, and the skeleton's joints.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestCompare.h"
#include "GLTFTestWriter.h"

#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkGLTFReader.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

using gltf_test::Diagonal;
using gltf_test::Leaves;

double Distance3(const double* p, const double* q)
{
  return std::sqrt(
    (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

/// Max point distance between corresponding leaves (and, where `normalsToo`, between their
/// normals); -1 when the structure differs.
double MaxDistance(const std::vector<vtkPolyData*>& a,
  const std::vector<vtkPolyData*>& b,
  const std::vector<bool>& normalsToo,
  double& normalError)
{
  normalError = 0;
  if (a.size() != b.size() || a.empty() || normalsToo.size() != a.size())
  {
    std::cerr << "blocks: " << a.size() << " and " << b.size() << "\n";
    return -1;
  }
  double worst = 0;
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l]->GetNumberOfPoints() != b[l]->GetNumberOfPoints() ||
      a[l]->GetNumberOfCells() != b[l]->GetNumberOfCells())
    {
      std::cerr << "block " << l << ": " << a[l]->GetNumberOfPoints() << " and "
                << b[l]->GetNumberOfPoints() << " points, " << a[l]->GetNumberOfCells() << " and "
                << b[l]->GetNumberOfCells() << " cells\n";
      return -1;
    }
    vtkDataArray* na = a[l]->GetPointData()->GetNormals();
    vtkDataArray* nb = b[l]->GetPointData()->GetNormals();
    if (normalsToo[l] && (!na || !nb))
    {
      std::cerr << "block " << l << " has no normals\n";
      return -1;
    }
    for (vtkIdType v = 0; v < a[l]->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      a[l]->GetPoint(v, p);
      b[l]->GetPoint(v, q);
      worst = std::max(worst, Distance3(p, q));
      if (normalsToo[l])
      {
        na->GetTuple(v, p);
        nb->GetTuple(v, q);
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        for (double& x : q)
        {
          x /= len; // VTK's vtkTransformPolyDataFilter keeps normals unit for rigid transforms
        }
        normalError = std::max(normalError, Distance3(p, q));
      }
    }
  }
  return worst;
}

std::string S(int i)
{
  return std::to_string(i);
}

std::string Floats(const std::vector<float>& v)
{
  std::ostringstream o;
  o.precision(9);
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    o << (i ? ", " : "") << v[i];
  }
  return o.str();
}

/// The character with props. Node index order is the scene's depth-first order (a node's mesh
/// before its children), which is how vtkGLTFReader orders its leaves.
///   0 Root (animated rotation)  -> 1 Arm (skin joint, animated; carries the lamp mesh)
///                                    -> 2 Grip (not animated, scaled) -> 3 Sword (rigid, 2 prims)
///                               -> 4 Body (skinned by skin 0)
///   5 Lamp (rigid lamp, animated translation) -> 6 Lamp2 (rigid lamp)
///   7 Cape (skinned by skin 1: Arm under another inverse bind)
GLTFTestWriter Character()
{
  GLTFTestWriter w;
  // Meshes: positions with normals; the lamp's and sword's normals are not unit on purpose
  // (glTF requires unit normals, so both readers renormalise or keep direction only).
  const int lampP = w.Add(
    std::vector<float>{ 0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0.2f }, GLTF_FLOAT, "VEC3", false, true);
  const int lampN =
    w.Add(std::vector<float>{ 0, 0, 1, 0, 0.6f, 0.8f, 0.8f, 0, 0.6f }, GLTF_FLOAT, "VEC3");
  const int swordP0 = w.Add(
    std::vector<float>{ 0, 0, 0, 0.1f, 1, 0, -0.1f, 1, 0.05f }, GLTF_FLOAT, "VEC3", false, true);
  const int swordN0 =
    w.Add(std::vector<float>{ 0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f }, GLTF_FLOAT, "VEC3");
  const int swordP1 =
    w.Add(std::vector<float>{ -0.3f, 0, 0, 0.3f, 0, 0, 0.3f, 0.1f, 0, -0.3f, 0.1f, 0.1f },
      GLTF_FLOAT,
      "VEC3",
      false,
      true);
  const int swordN1 =
    w.Add(std::vector<float>{ 0, 1, 0, 0, 1, 0, 0, 0.8f, 0.6f, 0, 0.6f, 0.8f }, GLTF_FLOAT, "VEC3");
  const int swordI1 =
    w.Add(std::vector<std::uint16_t>{ 0, 1, 2, 0, 2, 3 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  const int bodyP =
    w.Add(std::vector<float>{ -0.5f, 0, 0, 0.5f, 0, 0, 0.5f, 1.5f, 0, -0.5f, 1.5f, 0.3f },
      GLTF_FLOAT,
      "VEC3",
      false,
      true);
  const int bodyJ =
    w.Add(std::vector<std::uint8_t>{ 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 },
      GLTF_UNSIGNED_BYTE,
      "VEC4");
  const int bodyW =
    w.Add(std::vector<float>{ 1, 0, 0, 0, 0.7f, 0.3f, 0, 0, 1, 0, 0, 0, 0.6f, 0.4f, 0, 0 },
      GLTF_FLOAT,
      "VEC4");
  const int bodyI =
    w.Add(std::vector<std::uint16_t>{ 0, 1, 2, 0, 2, 3 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  const int capeP = w.Add(std::vector<float>{ 0, 1, -0.2f, 0.4f, 1, -0.2f, 0.2f, 1.6f, -0.3f },
    GLTF_FLOAT,
    "VEC3",
    false,
    true);
  const int capeJ = w.Add(std::vector<std::uint8_t>(12, 0), GLTF_UNSIGNED_BYTE, "VEC4");
  const int capeW =
    w.Add(std::vector<float>{ 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 }, GLTF_FLOAT, "VEC4");
  // Skins: skin 0 binds Arm away from its rest pose; skin 1 binds it elsewhere again.
  const M16 rootBind = Identity();
  const M16 armBind0 = Multiply(Translation(0.1, 1.1, 0), Rotation(0.2, 0, 0, 1));
  const M16 armBind1 = Multiply(Translation(0, 0.9, -0.1), Rotation(-0.3, 1, 0, 0));
  std::vector<float> ibm0 = ColumnMajor(Inverse(rootBind));
  const std::vector<float> arm0 = ColumnMajor(Inverse(armBind0));
  ibm0.insert(ibm0.end(), arm0.begin(), arm0.end());
  const int ibmSkin0 = w.Add(ibm0, GLTF_FLOAT, "MAT4");
  const int ibmSkin1 = w.Add(ColumnMajor(Inverse(armBind1)), GLTF_FLOAT, "MAT4");
  // Animation: LINEAR keys at 0, 1, 2 on Root, Arm and Lamp.
  const int times = w.Add(std::vector<float>{ 0, 1, 2 }, GLTF_FLOAT, "SCALAR", false, true);
  const int rootR =
    w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0.2588190f, 0, 0.9659258f, 0, 0.5f, 0, 0.8660254f },
      GLTF_FLOAT,
      "VEC4");
  const int armR = w.Add(
    std::vector<float>{ 0, 0, 0, 1, 0, 0, 0.3826834f, 0.9238795f, 0.3826834f, 0, 0, 0.9238795f },
    GLTF_FLOAT,
    "VEC4");
  const int armT =
    w.Add(std::vector<float>{ 0, 1, 0, 0.2f, 1.3f, 0, 0, 0.8f, 0.4f }, GLTF_FLOAT, "VEC3");
  const int lampT =
    w.Add(std::vector<float>{ 2, 0, 0, 2.5f, 0.5f, 0, 3, 0, -1 }, GLTF_FLOAT, "VEC3");

  w.Nodes = "{\"name\": \"Root\", \"children\": [1, 4]},"
            "{\"name\": \"Arm\", \"translation\": [0, 1, 0], \"mesh\": 2, \"children\": [2]},"
            "{\"name\": \"Grip\", \"translation\": [0, 0.5, 0.25], \"scale\": [1.5, 1.5, 1.5],"
            " \"rotation\": [0, 0, 0.3826834, 0.9238795], \"children\": [3]},"
            "{\"name\": \"Sword\", \"translation\": [0.2, 0, 0], \"mesh\": 1},"
            "{\"name\": \"Body\", \"translation\": [5, 5, 5], \"mesh\": 0, \"skin\": 0},"
            "{\"name\": \"Lamp\", \"translation\": [2, 0, 0], \"mesh\": 2, \"children\": [6]},"
            "{\"name\": \"Lamp2\", \"translation\": [0, 0, 1], \"rotation\": [0.7071068, 0, 0,"
            " 0.7071068], \"mesh\": 2},"
            "{\"name\": \"Cape\", \"mesh\": 3, \"skin\": 1}";
  w.SceneNodes = "0, 5, 7";
  w.Meshes = "{\"name\": \"body\", \"primitives\": [{\"attributes\": {\"POSITION\": " + S(bodyP) +
    ", \"JOINTS_0\": " + S(bodyJ) + ", \"WEIGHTS_0\": " + S(bodyW) + "}, \"indices\": " + S(bodyI) +
    "}]},"
    "{\"name\": \"sword\", \"primitives\": [{\"attributes\": {\"POSITION\": " +
    S(swordP0) + ", \"NORMAL\": " + S(swordN0) +
    "}}, {\"attributes\": {\"POSITION\": " + S(swordP1) + ", \"NORMAL\": " + S(swordN1) +
    "}, \"indices\": " + S(swordI1) +
    "}]},"
    "{\"name\": \"lamp\", \"primitives\": [{\"attributes\": {\"POSITION\": " +
    S(lampP) + ", \"NORMAL\": " + S(lampN) +
    "}}]},"
    "{\"name\": \"cape\", \"primitives\": [{\"attributes\": {\"POSITION\": " +
    S(capeP) + ", \"JOINTS_0\": " + S(capeJ) + ", \"WEIGHTS_0\": " + S(capeW) + "}}]}";
  w.Skins = "{\"name\": \"rig\", \"joints\": [0, 1], \"inverseBindMatrices\": " + S(ibmSkin0) +
    "}, {\"name\": \"cape\", \"joints\": [1], \"inverseBindMatrices\": " + S(ibmSkin1) + "}";
  w.Animations = "{\"name\": \"wave\", \"channels\": ["
                 "{\"sampler\": 0, \"target\": {\"node\": 0, \"path\": \"rotation\"}},"
                 "{\"sampler\": 1, \"target\": {\"node\": 1, \"path\": \"rotation\"}},"
                 "{\"sampler\": 2, \"target\": {\"node\": 1, \"path\": \"translation\"}},"
                 "{\"sampler\": 3, \"target\": {\"node\": 5, \"path\": \"translation\"}}],"
                 " \"samplers\": [{\"input\": " +
    S(times) + ", \"output\": " + S(rootR) + "}, {\"input\": " + S(times) +
    ", \"output\": " + S(armR) + "}, {\"input\": " + S(times) + ", \"output\": " + S(armT) +
    "}, {\"input\": " + S(times) + ", \"output\": " + S(lampT) + "}]}";
  return w;
}

/// A mechanism without skins: a base, a lid hinged on it and a knob on the lid.
GLTFTestWriter Mechanism()
{
  GLTFTestWriter w;
  const int boxP = w.Add(std::vector<float>{ -1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0.2f, 1 },
    GLTF_FLOAT,
    "VEC3",
    false,
    true);
  const int boxN =
    w.Add(std::vector<float>{ 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3");
  // Counter-clockwise seen from +y, the side the normals face.
  const int boxI =
    w.Add(std::vector<std::uint16_t>{ 0, 2, 1, 0, 3, 2 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  const int times = w.Add(std::vector<float>{ 0, 0.5f, 1.5f }, GLTF_FLOAT, "SCALAR", false, true);
  const int lidR = w.Add(
    std::vector<float>{ 0, 0, 0, 1, 0.3826834f, 0, 0, 0.9238795f, 0.7071068f, 0, 0, 0.7071068f },
    GLTF_FLOAT,
    "VEC4");
  const int knobS =
    w.Add(std::vector<float>{ 1, 1, 1, 2, 2, 2, 0.5f, 1, 0.5f }, GLTF_FLOAT, "VEC3");
  w.Nodes = "{\"name\": \"Base\", \"mesh\": 0, \"children\": [1]},"
            "{\"name\": \"Lid\", \"translation\": [0, 0.5, -1], \"mesh\": 0, \"children\": [2]},"
            "{\"translation\": [0, 0.3, 1], \"mesh\": 0}";
  w.Meshes = "{\"primitives\": [{\"attributes\": {\"POSITION\": " + S(boxP) +
    ", \"NORMAL\": " + S(boxN) + "}, \"indices\": " + S(boxI) + "}]}";
  w.Animations = "{\"channels\": ["
                 "{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}},"
                 "{\"sampler\": 1, \"target\": {\"node\": 2, \"path\": \"scale\"}}],"
                 " \"samplers\": [{\"input\": " +
    S(times) + ", \"output\": " + S(lidR) + "}, {\"input\": " + S(times) +
    ", \"output\": " + S(knobS) + "}]}";
  return w;
}

/// Ours against vtkGLTFReader at `times` (and at rest, with no clip and no animation).
int CompareWithVTK(const std::string& path, const std::vector<double>& times, bool hasClip)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(path.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->UpdateInformation();
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  ARMATURE_CHECK(reader->GetNumberOfClips() == (hasClip ? 1 : 0));
  const int blocks = reader->GetNumberOfPrimitives();
  std::vector<bool> rigid;
  for (int b = 0; b < blocks; ++b)
  {
    rigid.push_back(reader->GetPrimitiveIsRigid(b));
  }

  // A fresh vtkGLTFReader per time: VTK 9.1, executing again, writes every primitive of a mesh
  // into the mesh's first block (its block index is never advanced), so only a first
  // execution has a mesh with two primitives right.
  auto vtkAt = [&](double t, bool animate)
  {
    vtkSmartPointer<vtkGLTFReader> r = vtkSmartPointer<vtkGLTFReader>::New();
    errors->Observe(r);
    r->SetFileName(path.c_str());
    r->ApplyDeformationsToGeometryOn();
    r->UpdateInformation();
    if (animate)
    {
      r->EnableAnimation(0);
    }
    r->UpdateTimeStep(t);
    return r;
  };
  double worst = 0, worstNormal = 0;
  // At rest: our bind pose (no clip) against VTK's file without animation.
  reader->SetActiveClip(-1);
  ARMATURE_CHECK(skinning->UpdateTimeStep(0));
  {
    vtkSmartPointer<vtkGLTFReader> vtkReader = vtkAt(0, false);
    const auto theirs = Leaves(vtkReader->GetOutput());
    const double diagonal = Diagonal(theirs);
    double normalError = 0;
    const double d =
      MaxDistance(Leaves(skinning->GetOutputDataObject(0)), theirs, rigid, normalError);
    if (d < 0 || !(d <= 1e-5 * diagonal) || !(normalError <= 1e-5))
    {
      std::cerr << path << " at rest: distance " << d << " (diagonal " << diagonal << "), normals "
                << normalError << "\n";
      return EXIT_FAILURE;
    }
    // The reader's own bind-pose blocks are that rest pose too where the bind pose is the
    // rest pose: rigid blocks on nodes that no skin uses.
    std::vector<bool> skinJoint(
      static_cast<std::size_t>(reader->GetSkeletonOutput()->GetNumberOfPoints()), false);
    for (int s = 0; s < reader->GetNumberOfSkins(); ++s)
    {
      vtkNew<vtkIdList> ids;
      reader->GetSkinJoints(s, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        skinJoint[static_cast<std::size_t>(ids->GetId(k))] = true;
      }
    }
    const auto bindPose = Leaves(reader->GetMeshOutput());
    std::vector<vtkPolyData*> ours, vtks;
    for (int b = 0; b < blocks && b < static_cast<int>(theirs.size()); ++b)
    {
      const int joint = reader->GetPrimitiveJoint(b);
      if (joint >= 0 && !skinJoint[static_cast<std::size_t>(joint)])
      {
        ours.push_back(bindPose[static_cast<std::size_t>(b)]);
        vtks.push_back(theirs[static_cast<std::size_t>(b)]);
      }
    }
    const double bind = MaxDistance(ours, vtks, std::vector<bool>(ours.size(), true), normalError);
    ARMATURE_CHECK(bind >= 0 && bind <= 1e-5 * diagonal && normalError <= 1e-5);
  }
  reader->SetActiveClip(0);
  for (const double t : times)
  {
    ARMATURE_CHECK(skinning->UpdateTimeStep(t));
    vtkSmartPointer<vtkGLTFReader> vtkReader = vtkAt(t, hasClip);
    const auto ours = Leaves(skinning->GetOutputDataObject(0));
    const auto theirs = Leaves(vtkReader->GetOutput());
    const double diagonal = Diagonal(theirs);
    double normalError = 0;
    const double d = MaxDistance(ours, theirs, rigid, normalError);
    if (d < 0 || !(d <= 1e-5 * diagonal) || !(normalError <= 1e-5))
    {
      std::cerr << path << " at t = " << t << ": distance " << d << " (diagonal " << diagonal
                << "), normals " << normalError << "\n";
      return EXIT_FAILURE;
    }
    worst = std::max(worst, d / diagonal);
    worstNormal = std::max(worstNormal, normalError);
  }
  ARMATURE_CHECK(errors->Errors.empty());
  std::cout << path << ": " << blocks << " blocks, max distance to vtkGLTFReader "
            << std::scientific << std::setprecision(3) << worst << " of the diagonal, normals "
            << worstNormal << std::defaultfloat << "\n";
  return EXIT_SUCCESS;
}

} // namespace

int TestGLTFRigidMeshes(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = temp;

  // --- the character with props, three containers of the same document.
  const GLTFTestWriter character = Character();
  const std::string file = dir + "/rigid_character.gltf";
  ARMATURE_CHECK(character.Write(file));
  ARMATURE_CHECK(character.Write(dir + "/rigid_character.glb", GLTFTestWriter::Container::GLB));
  const std::vector<double> times = { 0.3, 0.77, 1.41, 1.9, 2.5 };
  ARMATURE_CHECK(CompareWithVTK(file, times, true) == EXIT_SUCCESS);
  ARMATURE_CHECK(CompareWithVTK(dir + "/rigid_character.glb", times, true) == EXIT_SUCCESS);

  // Blocks in node order, then primitive order; named node/mesh/primitive.
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  reader->Update(1, nullptr);
  ARMATURE_CHECK(errors->Errors.empty());
  const std::vector<std::string> names = { "Arm/lamp/0",
    "Sword/sword/0",
    "Sword/sword/1",
    "Body/body/0",
    "Lamp/lamp/0",
    "Lamp2/lamp/0",
    "Cape/cape/0" };
  const std::vector<int> nodes = { 1, 3, 3, 4, 5, 6, 7 };
  const std::vector<int> meshes = { 2, 1, 1, 0, 2, 2, 3 };
  const std::vector<int> inMesh = { 0, 0, 1, 0, 0, 0, 0 };
  const std::vector<int> skins = { -1, -1, -1, 0, -1, -1, 1 };
  ARMATURE_CHECK(reader->GetNumberOfPrimitives() == 7);
  vtkMultiBlockDataSet* mesh = reader->GetMeshOutput();
  ARMATURE_CHECK(mesh->GetNumberOfBlocks() == 7);
  vtkPolyData* skeleton = reader->GetSkeletonOutput();
  auto* jointNames =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  vtkDataArray* jointNodes = skeleton->GetPointData()->GetArray("GLTFNode");
  ARMATURE_CHECK(jointNames && jointNodes);
  for (int b = 0; b < 7; ++b)
  {
    const std::size_t k = static_cast<std::size_t>(b);
    ARMATURE_CHECK(reader->GetPrimitiveName(b) == names[k]);
    ARMATURE_CHECK(
      mesh->GetMetaData(static_cast<unsigned int>(b))->Get(vtkCompositeDataSet::NAME()) ==
      names[k]);
    ARMATURE_CHECK(reader->GetPrimitiveNode(b) == nodes[k]);
    ARMATURE_CHECK(reader->GetPrimitiveMesh(b) == meshes[k]);
    ARMATURE_CHECK(reader->GetPrimitiveIndexInMesh(b) == inMesh[k]);
    ARMATURE_CHECK(reader->GetPrimitiveSkin(b) == skins[k]);
    ARMATURE_CHECK(reader->GetPrimitiveIsRigid(b) == (skins[k] < 0));
    ARMATURE_CHECK(reader->GetPrimitiveMaterial(b) == -1);
    ARMATURE_CHECK(reader->GetPrimitiveNumberOfInfluenceSets(b) == 1);
    const int joint = reader->GetPrimitiveJoint(b);
    if (skins[k] < 0)
    {
      // The joint of the block's node; every vertex has that joint with weight 1.
      ARMATURE_CHECK(joint >= 0 && jointNodes->GetComponent(joint, 0) == nodes[k]);
      auto* pd = vtkPolyData::SafeDownCast(mesh->GetBlock(static_cast<unsigned int>(b)));
      vtkDataArray* j0 = pd->GetPointData()->GetArray("JOINTS_0");
      vtkDataArray* w0 = pd->GetPointData()->GetArray("WEIGHTS_0");
      ARMATURE_CHECK(j0 && w0 && !pd->GetPointData()->GetArray("JOINTS_1"));
      for (vtkIdType v = 0; v < pd->GetNumberOfPoints(); ++v)
      {
        ARMATURE_CHECK(j0->GetComponent(v, 0) == joint && w0->GetComponent(v, 0) == 1);
        ARMATURE_CHECK(w0->GetComponent(v, 1) == 0 && w0->GetComponent(v, 2) == 0 &&
          w0->GetComponent(v, 3) == 0);
      }
    }
    else
    {
      ARMATURE_CHECK(joint == -1);
    }
  }
  // Out of range: the documented fallbacks.
  ARMATURE_CHECK(reader->GetPrimitiveNode(7) == -1 && !reader->GetPrimitiveIsRigid(-1));
  // Joints: the skins' (Root, Arm, Arm@skin1), the rigid nodes and Grip, their non-joint
  // ancestor; not Body or Cape (skinned mesh nodes are not joints).
  ARMATURE_CHECK(skeleton->GetNumberOfPoints() == 7);
  const std::vector<std::string> expectedJoints = {
    "Root", "Arm", "Grip", "Sword", "Lamp", "Lamp2", "Arm@skin1"
  };
  for (vtkIdType j = 0; j < 7; ++j)
  {
    ARMATURE_CHECK(jointNames->GetValue(j) == expectedJoints[static_cast<std::size_t>(j)]);
  }
  // The animation moves Root, Arm and Lamp: 4 glTF channels, 6 joint channels (Arm's two drive
  // both of its joints, Arm and Arm@skin1).
  ARMATURE_CHECK(reader->GetNumberOfClips() == 1 && reader->GetClipNumberOfChannels(0) == 6);

  // --- a mechanism without skins: every node a joint, every mesh rigid.
  const std::string mechanism = dir + "/rigid_mechanism.gltf";
  ARMATURE_CHECK(Mechanism().Write(mechanism, GLTFTestWriter::Container::External));
  ARMATURE_CHECK(CompareWithVTK(mechanism, { 0.1, 0.37, 0.9, 1.2, 3.0 }, true) == EXIT_SUCCESS);
  reader->SetFileName(mechanism.c_str());
  reader->Update(1, nullptr);
  ARMATURE_CHECK(reader->GetNumberOfPrimitives() == 3 && reader->GetNumberOfSkins() == 0);
  ARMATURE_CHECK(reader->GetPrimitiveName(0) == std::string("Base/mesh0/0"));
  ARMATURE_CHECK(reader->GetPrimitiveName(2) == std::string("node2/mesh0/0"));
  ARMATURE_CHECK(reader->GetPrimitiveJoint(2) == 2);

  // --- a TRIANGLE_STRIP (mode 5) is read as triangles (the writer, the skinning and the
  // renderer take polygons; a strip cell made `armature convert` fail): glTF's triangle i is
  // (v_i, v_i+1, v_i+2) for even i, (v_i+1, v_i, v_i+2) for odd i, so every triangle of this
  // zigzag in the z = 0 plane faces -z; the last index, repeated, makes a degenerate triangle
  // that is left out.
  GLTFTestWriter strip;
  const int stripPoints =
    strip.Add(std::vector<float>{ 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0 },
      GLTF_FLOAT,
      "VEC3",
      false,
      true);
  const int stripIndices =
    strip.Add(std::vector<std::uint16_t>{ 0, 1, 2, 3, 4, 5, 5 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  strip.Nodes = "{\"name\": \"ribbon\", \"mesh\": 0}";
  strip.Meshes =
    "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(stripPoints) +
    "}, \"indices\": " + std::to_string(stripIndices) + ", \"mode\": 5}]}";
  const std::string stripFile = dir + "/rigid_strip.gltf";
  ARMATURE_CHECK(strip.Write(stripFile));
  reader->SetFileName(stripFile.c_str());
  reader->Update(1, nullptr);
  ARMATURE_CHECK(errors->Errors.empty());
  auto* ribbon = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(ribbon && ribbon->GetNumberOfStrips() == 0 && ribbon->GetNumberOfPolys() == 4);
  const vtkIdType expected[4][3] = { { 0, 1, 2 }, { 2, 1, 3 }, { 2, 3, 4 }, { 4, 3, 5 } };
  vtkNew<vtkIdList> tri;
  for (vtkIdType c = 0; ribbon && c < ribbon->GetNumberOfCells() && c < 4; ++c)
  {
    ribbon->GetCellPoints(c, tri);
    ARMATURE_CHECK(tri->GetNumberOfIds() == 3);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      ARMATURE_CHECK(tri->GetId(k) == expected[c][k]);
      ribbon->GetPoint(tri->GetId(k), p[k]);
    }
    // z of (p1 - p0) x (p2 - p0): every triangle winds the same way.
    const double z =
      (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    ARMATURE_CHECK(z < 0);
  }

  // --- TRIANGLES with 7 indices: two triangles, and a warning that the last index is left out.
  GLTFTestWriter partial;
  const int partialPoints = partial.Add(
    std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 }, GLTF_FLOAT, "VEC3", false, true);
  const int partialIndices =
    partial.Add(std::vector<std::uint16_t>{ 0, 1, 2, 2, 1, 3, 0 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  partial.Nodes = "{\"name\": \"quad\", \"mesh\": 0}";
  partial.Meshes =
    "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(partialPoints) +
    "}, \"indices\": " + std::to_string(partialIndices) + "}]}";
  const std::string partialFile = dir + "/rigid_partial_triangle.gltf";
  ARMATURE_CHECK(partial.Write(partialFile));
  errors->Clear();
  reader->SetFileName(partialFile.c_str());
  reader->Update(1, nullptr);
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(
    errors->Warnings.find("mesh 0 primitive 0 has 7 indices for TRIANGLES, not a "
                          "multiple of 3: the last 1 are left out") != std::string::npos);
  auto* quad = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(quad && quad->GetNumberOfPolys() == 2);
  return EXIT_SUCCESS;
}
