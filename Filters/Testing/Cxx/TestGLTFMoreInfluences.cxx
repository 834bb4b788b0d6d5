// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Eight influences per vertex (JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1) in a glTF file
// written here, skinned through vtkGLTFCharacterReader + vtkSkinningFilter and compared with
// the independent reference of ArmatureTestReference.h applied to the glTF definition
// v' = sum w_i jointGlobal_i inverseBind_i v / sum w_i. VTK 9.1's vtkGLTFReader reads only the
// first set (its result is reported, and must differ). The file also exercises:
// - weight encodings: float, normalized unsigned byte, normalized unsigned short;
//   joint encodings: unsigned byte and unsigned short;
// - non-joint ancestors (a TRS root with scale, a matrix node) that the joints depend on;
// - a mesh node with a transform of its own, which glTF says skinning ignores;
// - two skins, one whose joints are in two separate subtrees, sharing a node with the other
//   skin under a different inverse bind matrix (the reader gives it a second joint);
// - zero weights whose joint index lies beyond the skin (never read).
#include "vtkGLTFCharacterReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestCompare.h"
#include "GLTFTestWriter.h"

#include "vtkCompositeDataIterator.h"
#include "vtkGLTFReader.h"
#include "vtkIdList.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

using gltf_test::Leaves;

struct NodeSpec
{
  std::string Name;
  std::vector<int> Children;
  bool UseMatrix = false;
  M16 Matrix = Identity();
  float T[3] = { 0, 0, 0 };
  float R[4] = { 0, 0, 0, 1 };
  float S[3] = { 1, 1, 1 };
  int Mesh = -1;
  int Skin = -1;

  M16 Local() const
  {
    if (this->UseMatrix)
    {
      return this->Matrix;
    }
    // The reader normalises the stored quaternion, as a unit one is required.
    double q[4] = { R[0], R[1], R[2], R[3] };
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double x = q[0] / n, y = q[1] / n, z = q[2] / n, w = q[3] / n;
    const M16 r{ 1 - 2 * (y * y + z * z),
      2 * (x * y - z * w),
      2 * (x * z + y * w),
      0,
      2 * (x * y + z * w),
      1 - 2 * (x * x + z * z),
      2 * (y * z - x * w),
      0,
      2 * (x * z - y * w),
      2 * (y * z + x * w),
      1 - 2 * (x * x + y * y),
      0,
      0,
      0,
      0,
      1 };
    return Multiply(Multiply(Translation(T[0], T[1], T[2]), r), Scale(S[0], S[1], S[2]));
  }

  std::string Json() const
  {
    std::ostringstream j;
    j.precision(17);
    j << "{\"name\": \"" << this->Name << "\"";
    if (!this->Children.empty())
    {
      j << ", \"children\": [";
      for (std::size_t c = 0; c < this->Children.size(); ++c)
      {
        j << (c ? ", " : "") << this->Children[c];
      }
      j << "]";
    }
    if (this->UseMatrix)
    {
      j << ", \"matrix\": [";
      for (int c = 0; c < 4; ++c)
      {
        for (int r = 0; r < 4; ++r)
        {
          j << (c || r ? ", " : "") << this->Matrix[4 * r + c];
        }
      }
      j << "]";
    }
    else
    {
      // 9 significant digits round-trip floats: the loader keeps TRS as floats.
      j.precision(9);
      j << ", \"translation\": [" << T[0] << ", " << T[1] << ", " << T[2] << "], \"rotation\": ["
        << R[0] << ", " << R[1] << ", " << R[2] << ", " << R[3] << "], \"scale\": [" << S[0] << ", "
        << S[1] << ", " << S[2] << "]";
    }
    if (this->Mesh >= 0)
    {
      j << ", \"mesh\": " << this->Mesh << ", \"skin\": " << this->Skin;
    }
    j << "}";
    return j.str();
  }
};

void RandomTRS(std::mt19937& rng, NodeSpec& n, bool scaled)
{
  std::uniform_real_distribution<double> u(-1, 1), s(0.8, 1.25);
  for (float& t : n.T)
  {
    t = static_cast<float>(u(rng));
  }
  double q[4] = { u(rng), u(rng), u(rng), u(rng) };
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i)
  {
    n.R[i] = static_cast<float>(q[i] / len);
  }
  for (float& x : n.S)
  {
    x = static_cast<float>(scaled ? s(rng) : 1.0);
  }
}

struct SkinSpec
{
  std::vector<int> Joints;
  std::vector<M16> InverseBind;
};

struct MeshSpec
{
  std::vector<float> Points;                // #V x 3
  std::vector<std::vector<int>> Joints;     // per set, #V x 4 (indices into the skin)
  std::vector<std::vector<double>> Weights; // per set, #V x 4, decoded
};

/// Max over vertices of |p - reference| / max(|reference|, 1).
double Error(const MeshSpec& mesh,
  const SkinSpec& skin,
  const std::vector<M16>& world,
  vtkPolyData* out)
{
  std::vector<M16> skinning;
  for (std::size_t k = 0; k < skin.Joints.size(); ++k)
  {
    skinning.push_back(Multiply(world[skin.Joints[k]], skin.InverseBind[k]));
  }
  const std::size_t nv = mesh.Points.size() / 3;
  if (!out || out->GetNumberOfPoints() != static_cast<vtkIdType>(nv))
  {
    return 1e300;
  }
  double worst = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    std::vector<int> joints;
    std::vector<double> weights;
    for (std::size_t s = 0; s < mesh.Joints.size(); ++s)
    {
      for (int k = 0; k < 4; ++k)
      {
        joints.push_back(mesh.Joints[s][4 * v + k]);
        weights.push_back(mesh.Weights[s][4 * v + k]);
      }
    }
    const double p[3] = { mesh.Points[3 * v], mesh.Points[3 * v + 1], mesh.Points[3 * v + 2] };
    const auto r =
      SkinPoint(skinning, p, joints.data(), weights.data(), static_cast<int>(joints.size()));
    double q[3];
    out->GetPoint(static_cast<vtkIdType>(v), q);
    const double norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double e = std::sqrt((q[0] - r[0]) * (q[0] - r[0]) + (q[1] - r[1]) * (q[1] - r[1]) +
      (q[2] - r[2]) * (q[2] - r[2]));
    worst = std::max(worst, e / std::max(norm, 1.0));
  }
  return worst;
}

} // namespace

int TestGLTFMoreInfluences(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;
  std::mt19937 rng(20240611);

  // Nodes: World (non-joint, scaled) -> Hips -> {Spine -> Head, Leg -> Foot};
  // World -> Rig (non-joint, matrix) -> Tail; BodyMesh and TailMesh at the scene root.
  std::vector<NodeSpec> nodes(10);
  const char* names[] = {
    "World", "Hips", "Spine", "Head", "Leg", "Foot", "Rig", "Tail", "BodyMesh", "TailMesh"
  };
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    nodes[i].Name = names[i];
    RandomTRS(rng, nodes[i], i == 0 || i == 4);
  }
  nodes[0].Children = { 1, 6 };
  nodes[1].Children = { 2, 4 };
  nodes[2].Children = { 3 };
  nodes[4].Children = { 5 };
  nodes[6].Children = { 7 };
  nodes[6].UseMatrix = true;
  nodes[6].Matrix = armature_test::RandomTRS(rng);
  nodes[8].Mesh = 0;
  nodes[8].Skin = 0;
  nodes[9].Mesh = 1;
  nodes[9].Skin = 1;

  std::vector<int> parent(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    for (int c : nodes[i].Children)
    {
      parent[c] = static_cast<int>(i);
    }
  }
  std::vector<M16> local;
  for (const NodeSpec& n : nodes)
  {
    local.push_back(n.Local());
  }
  const std::vector<M16> world = World(parent, local);

  // Skin 0: six joints in two subtrees (Tail is under Rig, not under Hips), in an order of
  // their own. Skin 1 shares Tail (same inverse bind) and Spine (another inverse bind).
  SkinSpec skins[2];
  skins[0].Joints = { 3, 1, 2, 5, 4, 7 };
  for (std::size_t k = 0; k < skins[0].Joints.size(); ++k)
  {
    skins[0].InverseBind.push_back(armature_test::RandomTRS(rng));
  }
  skins[1].Joints = { 7, 2 };
  skins[1].InverseBind = { skins[0].InverseBind[5], armature_test::RandomTRS(rng) };
  // Float storage: round the reference's matrices as the file stores them.
  for (SkinSpec& s : skins)
  {
    for (M16& m : s.InverseBind)
    {
      for (double& x : m)
      {
        x = static_cast<float>(x);
      }
    }
  }

  GLTFTestWriter w;
  std::uniform_real_distribution<double> u(-2, 2), wu(0, 1);
  MeshSpec meshes[2];
  std::string meshJson;
  for (int m = 0; m < 2; ++m)
  {
    MeshSpec& mesh = meshes[m];
    const int nv = m == 0 ? 40 : 12;
    const int sets = m == 0 ? 2 : 1;
    const int skinJoints = static_cast<int>(skins[m].Joints.size());
    std::uniform_int_distribution<int> ju(0, skinJoints - 1);
    for (int v = 0; v < 3 * nv; ++v)
    {
      mesh.Points.push_back(static_cast<float>(u(rng)));
    }
    mesh.Joints.resize(static_cast<std::size_t>(sets));
    mesh.Weights.resize(static_cast<std::size_t>(sets));
    std::string attributes =
      "\"POSITION\": " + std::to_string(w.Add(mesh.Points, GLTF_FLOAT, "VEC3", false, true));
    for (int s = 0; s < sets; ++s)
    {
      std::vector<std::uint8_t> j8, w8;
      std::vector<std::uint16_t> j16, w16;
      std::vector<float> wf;
      for (int v = 0; v < nv; ++v)
      {
        for (int k = 0; k < 4; ++k)
        {
          int joint = ju(rng);
          double weight = wu(rng);
          if (v % 5 == 0 && k == 3)
          {
            weight = 0;
            joint = 200; // beyond the skin, harmless with a zero weight
          }
          // The encodings: set 0 of mesh 0 float, set 1 normalized unsigned byte, mesh 1
          // normalized unsigned short.
          if (m == 0 && s == 0)
          {
            wf.push_back(static_cast<float>(weight));
            weight = wf.back();
            j8.push_back(static_cast<std::uint8_t>(joint));
          }
          else if (m == 0)
          {
            w8.push_back(static_cast<std::uint8_t>(std::lround(weight * 255)));
            weight = w8.back() / 255.0;
            j16.push_back(static_cast<std::uint16_t>(joint));
          }
          else
          {
            w16.push_back(static_cast<std::uint16_t>(std::lround(weight * 65535)));
            weight = w16.back() / 65535.0;
            j16.push_back(static_cast<std::uint16_t>(joint));
          }
          mesh.Joints[s].push_back(joint);
          mesh.Weights[s].push_back(weight);
        }
      }
      const int ja = j8.empty() ? w.Add(j16, GLTF_UNSIGNED_SHORT, "VEC4")
                                : w.Add(j8, GLTF_UNSIGNED_BYTE, "VEC4");
      const int wa = !wf.empty() ? w.Add(wf, GLTF_FLOAT, "VEC4")
        : !w8.empty()            ? w.Add(w8, GLTF_UNSIGNED_BYTE, "VEC4", true)
                                 : w.Add(w16, GLTF_UNSIGNED_SHORT, "VEC4", true);
      attributes += ", \"JOINTS_" + std::to_string(s) + "\": " + std::to_string(ja) +
        ", \"WEIGHTS_" + std::to_string(s) + "\": " + std::to_string(wa);
    }
    meshJson += std::string(m ? ",\n" : "") + "{\"name\": \"" + (m ? "tail" : "body") +
      "\", \"primitives\": [{\"attributes\": {" + attributes + "}, \"mode\": 0}]}";
  }
  w.Meshes = meshJson;
  for (int s = 0; s < 2; ++s)
  {
    std::vector<float> ibm;
    std::string joints;
    for (std::size_t k = 0; k < skins[s].Joints.size(); ++k)
    {
      const std::vector<float> c = ColumnMajor(skins[s].InverseBind[k]);
      ibm.insert(ibm.end(), c.begin(), c.end());
      joints += (k ? ", " : "") + std::to_string(skins[s].Joints[k]);
    }
    w.Skins += std::string(s ? ",\n" : "") + "{\"name\": \"skin" + std::to_string(s) +
      "\", \"joints\": [" + joints +
      "], \"inverseBindMatrices\": " + std::to_string(w.Add(ibm, GLTF_FLOAT, "MAT4")) + "}";
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    w.Nodes += (i ? ",\n" : "") + nodes[i].Json();
  }
  w.SceneNodes = "0, 8, 9";
  const std::string file = tempDir + "/more_influences.gltf";
  ARMATURE_CHECK(w.Write(file));

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  ARMATURE_CHECK(skinning->UpdateTimeStep(0.0));
  ARMATURE_CHECK(errors->Errors.empty());

  // Skeleton: nodes 0-7 (World and Rig as non-joint ancestors) plus a second Spine joint for
  // skin 1's inverse bind matrix.
  vtkPolyData* skeleton = reader->GetSkeletonOutput();
  ARMATURE_CHECK(skeleton->GetNumberOfPoints() == 9);
  auto* jointNames =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  ARMATURE_CHECK(jointNames->GetValue(8) == "Spine@skin1");
  vtkNew<vtkIdList> skin1;
  reader->GetSkinJoints(1, skin1);
  ARMATURE_CHECK(skin1->GetNumberOfIds() == 2 && skin1->GetId(0) == 7 && skin1->GetId(1) == 8);
  ARMATURE_CHECK(reader->GetPrimitiveNumberOfInfluenceSets(0) == 2 &&
    reader->GetPrimitiveNumberOfInfluenceSets(1) == 1);

  const auto ours = Leaves(skinning->GetOutputDataObject(0));
  ARMATURE_CHECK(ours.size() == 2);
  const double e0 = Error(meshes[0], skins[0], world, ours[0]);
  const double e1 = Error(meshes[1], skins[1], world, ours[1]);
  std::cout << "8 influences (JOINTS_0/1, float + normalized byte weights): max relative error "
            << e0 << "\n1 set of normalized unsigned short weights, second skin: " << e1 << "\n";
  ARMATURE_CHECK(e0 <= 2e-6 && e1 <= 2e-6);

  // The bind-pose mesh carries both sets, remapped to skeleton joints.
  auto* bind = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(
    bind->GetPointData()->GetArray("JOINTS_1") && bind->GetPointData()->GetArray("WEIGHTS_1"));
  ARMATURE_CHECK(bind->GetPointData()->GetArray("JOINTS_1")->GetNumberOfComponents() == 4);

  // VTK's own reader skins with JOINTS_0/WEIGHTS_0 only.
  {
    vtkNew<ErrorObserver> vtkErrors;
    vtkNew<vtkGLTFReader> vtkReader;
    vtkErrors->Observe(vtkReader);
    vtkReader->SetFileName(file.c_str());
    // Its weighted transform filter warns about every zero-weight joint index beyond the skin.
    const int warnings = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    vtkReader->Update();
    vtkObject::SetGlobalWarningDisplay(warnings);
    const auto theirs = Leaves(vtkReader->GetOutput());
    const double ev = theirs.size() == 2 ? Error(meshes[0], skins[0], world, theirs[0]) : -1;
    std::cout << "vtkGLTFReader on the same file: max relative error " << ev
              << " (second influence set ignored)\n";
    ARMATURE_CHECK(ev < 0 || ev > 1e-3);
  }
  return EXIT_SUCCESS;
}
