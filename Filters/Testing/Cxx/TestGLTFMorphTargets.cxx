// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Morph targets read by vtkGLTFCharacterReader and applied by vtkSkinningFilter (morph, then
// skin), on files written here: 10 targets (more than 8) on two primitives of one mesh,
// targets on normals and tangents, a node's weights overriding the mesh's, sparse targets,
// weights channels (STEP, LINEAR, CUBICSPLINE) at exact key times and between them, and the
// .vtp/.vtm pair of the reader's outputs replaying the glTF.
//
// Oracles: VTK 9.1's vtkGLTFReader (ApplyDeformationsToGeometry) on the dense file while the
// skeleton moves, at times off the keys; for sparse targets, the test's own reference
// (v + sum w_k d_k in the bind pose, from the deltas the test wrote), because VTK 9.1 decodes
// sparse morph accessors wrongly (printed below); under a bind frame that is not the
// identity, a skinned and a rigid block (a mesh node without a skin) morphed at rest against
// glTF's result computed in the test (points by the frame, normals by L^-T, tangents by L,
// renormalised), and the rigid one against vtkGLTFReader while the skeleton moves; and the
// bad inputs' errors.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestCompare.h"
#include "GLTFTestWriter.h"

#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGLTFReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestUtilities.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

using gltf_test::Leaves;

constexpr int Targets = 10;
constexpr int Vertices = 7; // per primitive

struct Primitive
{
  std::vector<float> Points, Normals, Tangents; // tangents: 4 components (w = +-1)
  std::vector<std::vector<float>> DP, DN, DT;   // per target, dense (#V x 3); empty: none
};

struct Scene
{
  bool Sparse = false;      // even targets sparse (POSITION and NORMAL), odd ones dense
  bool NodeWeights = false; // node 2 carries weights overriding the mesh's
  bool Animate = true;      // the tip joint turns (LINEAR), so skinning moves the morphed mesh
  bool World = false;       // a non-joint root (turned, scaled unevenly) above joints and mesh node
  bool Rigid = false;       // node 2 has no skin: a rigid block on its node's joint
  /// A weights channel on node 2 in the same animation ("" none): "STEP", "LINEAR" or
  /// "CUBICSPLINE", keys at WeightTimes, WeightKeys per key (in glTF's layout: CUBICSPLINE
  /// has in-tangents, values, out-tangents per key, `Targets` each).
  std::string WeightsInterpolation;
  std::vector<float> WeightTimes = { 0.25f, 1.0f, 1.5f, 2.0f };
  std::vector<float> WeightKeys;
  std::vector<Primitive> Primitives;
  std::vector<float> MeshWeights, NodeWeightValues;

  const std::vector<float>& Weights() const
  {
    return this->NodeWeights ? this->NodeWeightValues : this->MeshWeights;
  }
};

std::string Str(int i)
{
  return std::to_string(i);
}

/// Floats as JSON numbers that read back exactly.
std::string List(const std::vector<float>& v)
{
  std::ostringstream s;
  s.precision(9);
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    s << (i ? ", " : "") << v[i];
  }
  return s.str();
}

/// A delta accessor: dense, or sparse (no bufferView, every second vertex given). The sparse
/// byteOffsets are written although glTF defaults them to 0: VTK 9.1's loader requires them.
int AddDeltas(GLTFTestWriter& w, const std::vector<float>& dense, bool sparse)
{
  if (!sparse)
  {
    return w.Add(dense, GLTF_FLOAT, "VEC3");
  }
  std::vector<std::uint32_t> indices;
  std::vector<float> values;
  for (std::uint32_t v = 1; v < static_cast<std::uint32_t>(Vertices); v += 2)
  {
    indices.push_back(v);
    values.insert(values.end(), dense.begin() + 3 * v, dense.begin() + 3 * v + 3);
  }
  w.Add(indices, GLTF_UNSIGNED_INT, "SCALAR");
  const int indexView = static_cast<int>(w.Views.size()) - 1;
  w.Add(values, GLTF_FLOAT, "VEC3");
  const int valueView = static_cast<int>(w.Views.size()) - 1;
  return w.AddAccessorJson("{\"componentType\": 5126, \"count\": " + Str(Vertices) +
    ", \"type\": \"VEC3\", \"sparse\": {\"count\": " + Str(static_cast<int>(indices.size())) +
    ", \"indices\": {\"bufferView\": " + Str(indexView) +
    ", \"byteOffset\": 0, \"componentType\": 5125}, \"values\": {\"bufferView\": " +
    Str(valueView) + ", \"byteOffset\": 0}}}");
}

/// Writes the scene to `path`: joints root (node 0) -> tip (node 1, one unit up); node 2
/// holds mesh 0 (two primitives, `Targets` targets each) skinned to both joints.
bool WriteScene(const std::string& path, Scene& scene, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_real_distribution<float> a(0, 1);
  GLTFTestWriter w;
  std::string primitives;
  scene.Primitives.assign(2, Primitive());
  for (int p = 0; p < 2; ++p)
  {
    Primitive& prim = scene.Primitives[static_cast<std::size_t>(p)];
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    for (int v = 0; v < Vertices; ++v)
    {
      const float n[3] = { u(rng), u(rng), 1.5f };
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c)
      {
        prim.Points.push_back(u(rng) + (c == 1 ? 1.f : 0.f));
        prim.Normals.push_back(n[c] / len);
      }
      const float tangent[4] = { 1.f, 0.3f * u(rng), 0.3f * u(rng), v % 2 ? 1.f : -1.f };
      prim.Tangents.insert(prim.Tangents.end(), tangent, tangent + 4);
      const float t = a(rng);
      joints.insert(joints.end(), { 0, 1, 0, 0 });
      weights.insert(weights.end(), { 1 - t, t, 0, 0 });
    }
    std::string targets;
    for (int k = 0; k < Targets; ++k)
    {
      std::vector<float> dp, dn, dt;
      for (int i = 0; i < 3 * Vertices; ++i)
      {
        dp.push_back(0.3f * u(rng));
        dn.push_back(0.2f * u(rng));
        dt.push_back(0.2f * u(rng));
      }
      const bool sparse = scene.Sparse && k % 2 == 0;
      if (sparse)
      {
        for (int v = 0; v < Vertices; v += 2) // the vertices a sparse accessor leaves at 0
        {
          for (int c = 0; c < 3; ++c)
          {
            dp[3 * v + c] = 0;
            dn[3 * v + c] = 0;
            dt[3 * v + c] = 0;
          }
        }
      }
      std::string t = "{\"POSITION\": " + Str(AddDeltas(w, dp, sparse));
      if (k % 3 == 0)
      {
        t += ", \"NORMAL\": " + Str(AddDeltas(w, dn, sparse));
      }
      else
      {
        dn.clear();
      }
      if (k % 5 == 0)
      {
        t += ", \"TANGENT\": " + Str(AddDeltas(w, dt, sparse));
      }
      else
      {
        dt.clear();
      }
      targets += (k ? ", " : "") + t + "}";
      prim.DP.push_back(dp);
      prim.DN.push_back(dn);
      prim.DT.push_back(dt);
    }
    primitives += std::string(p ? ", " : "") + "{\"attributes\": {\"POSITION\": " +
      Str(w.Add(prim.Points, GLTF_FLOAT, "VEC3", false, true)) +
      ", \"NORMAL\": " + Str(w.Add(prim.Normals, GLTF_FLOAT, "VEC3")) +
      ", \"TANGENT\": " + Str(w.Add(prim.Tangents, GLTF_FLOAT, "VEC4")) +
      ", \"JOINTS_0\": " + Str(w.Add(joints, GLTF_UNSIGNED_SHORT, "VEC4")) +
      ", \"WEIGHTS_0\": " + Str(w.Add(weights, GLTF_FLOAT, "VEC4")) + "}, \"mode\": 0, " +
      "\"targets\": [" + targets + "]}";
  }
  scene.MeshWeights.clear();
  scene.NodeWeightValues.clear();
  for (int k = 0; k < Targets; ++k)
  {
    // Every fourth weight 0 (skipped), the others of either sign and above 1.
    scene.MeshWeights.push_back(k % 4 == 1 ? 0.f : 1.2f * u(rng));
    scene.NodeWeightValues.push_back(k % 4 == 2 ? 0.f : 1.2f * u(rng));
  }
  std::string names;
  for (int k = 0; k < Targets; ++k)
  {
    names += std::string(k ? ", " : "") + "\"shape" + Str(k) + "\"";
  }
  w.Meshes = "{\"name\": \"face\", \"primitives\": [" + primitives + "], \"weights\": [" +
    List(scene.MeshWeights) + "], \"extras\": {\"targetNames\": [" + names + "]}}";
  const std::vector<float> ibm = { 1,
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    0,
    0,
    1, // root
    1,
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    0,
    0,
    1,
    0,
    0,
    -1,
    0,
    1 }; // tip
  w.Skins =
    "{\"joints\": [0, 1], \"inverseBindMatrices\": " + Str(w.Add(ibm, GLTF_FLOAT, "MAT4")) + "}";
  w.Nodes = "{\"name\": \"root\", \"children\": [1]},\n"
            "{\"name\": \"tip\", \"translation\": [0, 1, 0]},\n"
            "{\"name\": \"body\", \"mesh\": 0" +
    std::string(scene.Rigid ? "" : ", \"skin\": 0") +
    (scene.NodeWeights ? ", \"weights\": [" + List(scene.NodeWeightValues) + "]" : "") + "}";
  w.SceneNodes = "0, 2";
  if (scene.World)
  {
    // The skin's bind frame is then this node's transform: the reader moves the mesh, and
    // its deltas, into it.
    w.Nodes += ",\n{\"name\": \"world\", \"children\": [0, 2], \"rotation\": [0.5, 0, 0, "
               "0.8660254], \"scale\": [2, 1.5, 1]}";
    w.SceneNodes = "3";
  }
  std::string samplers, channels;
  if (!scene.WeightsInterpolation.empty())
  {
    const std::size_t perKey = scene.WeightsInterpolation == "CUBICSPLINE" ? 3 : 1;
    scene.WeightKeys.clear();
    for (std::size_t i = 0; i < perKey * scene.WeightTimes.size() * Targets; ++i)
    {
      scene.WeightKeys.push_back(1.5f * u(rng));
    }
    const int in = w.Add(scene.WeightTimes, GLTF_FLOAT, "SCALAR", false, true);
    const int out = w.Add(scene.WeightKeys, GLTF_FLOAT, "SCALAR");
    samplers = "{\"input\": " + Str(in) + ", \"output\": " + Str(out) + ", \"interpolation\": \"" +
      scene.WeightsInterpolation + "\"}";
    channels = "{\"sampler\": 0, \"target\": {\"node\": 2, \"path\": \"weights\"}}";
  }
  if (scene.Animate)
  {
    const std::vector<float> times = { 0, 1, 2 };
    const double s1 = std::sin(0.35), c1 = std::cos(0.35), s2 = std::sin(0.8), c2 = std::cos(0.8);
    const std::vector<float> rotations = { 0,
      0,
      0,
      1,
      0,
      0,
      static_cast<float>(s1),
      static_cast<float>(c1),
      0,
      0,
      static_cast<float>(s2),
      static_cast<float>(c2) };
    const int in = w.Add(times, GLTF_FLOAT, "SCALAR", false, true);
    const int out = w.Add(rotations, GLTF_FLOAT, "VEC4");
    const int sampler = samplers.empty() ? 0 : 1;
    samplers += std::string(samplers.empty() ? "" : ", ") + "{\"input\": " + Str(in) +
      ", \"output\": " + Str(out) + ", \"interpolation\": \"LINEAR\"}";
    channels += std::string(channels.empty() ? "" : ", ") + "{\"sampler\": " + Str(sampler) +
      ", \"target\": {\"node\": 1, \"path\": \"rotation\"}}";
  }
  if (!samplers.empty())
  {
    w.Animations =
      "{\"name\": \"bend\", \"samplers\": [" + samplers + "], \"channels\": [" + channels + "]}";
  }
  return w.Write(path);
}

/// Max point distance between corresponding leaves, and the diagonal of b's bounds; -1 when
/// the structures differ.
double MaxDistance(const std::vector<vtkPolyData*>& a,
  const std::vector<vtkPolyData*>& b,
  double& diagonal)
{
  if (a.size() != b.size() || a.empty())
  {
    return -1;
  }
  double worst = 0, lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l]->GetNumberOfPoints() != b[l]->GetNumberOfPoints())
    {
      return -1;
    }
    for (vtkIdType v = 0; v < a[l]->GetNumberOfPoints(); ++v)
    {
      double p[3], q[3];
      a[l]->GetPoint(v, p);
      b[l]->GetPoint(v, q);
      double d = 0;
      for (int c = 0; c < 3; ++c)
      {
        d += (p[c] - q[c]) * (p[c] - q[c]);
        lo[c] = std::min(lo[c], q[c]);
        hi[c] = std::max(hi[c], q[c]);
      }
      worst = std::max(worst, std::sqrt(d));
    }
  }
  diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return worst;
}

/// Dense targets, node weights, an animated skeleton: against vtkGLTFReader off the keys; with
/// `world`, under a turned, unevenly scaled non-joint root (a bind frame that is not the
/// identity).
int CheckAgainstVTK(const std::string& tempDir, bool world)
{
  Scene scene;
  scene.NodeWeights = true;
  scene.World = world;
  const std::string file = tempDir + (world ? "/morph_dense_world.gltf" : "/morph_dense.gltf");
  ARMATURE_CHECK(WriteScene(file, scene, 5));

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->UpdateInformation();
  ARMATURE_CHECK(reader->GetNumberOfPrimitives() == 2);
  ARMATURE_CHECK(reader->GetPrimitiveNumberOfMorphTargets(0) == Targets &&
    reader->GetPrimitiveNumberOfMorphTargets(1) == Targets);

  double worst = 0;
  for (const double t : { 0.37, 1.21, 1.83 })
  {
    // A fresh vtkGLTFReader per time: VTK 9.1 morphs its already morphed geometry again on
    // each further time step of one reader (its points drift away from the file's), so only
    // its first update is an oracle.
    vtkNew<vtkGLTFReader> vtkReader;
    vtkReader->SetFileName(file.c_str());
    vtkReader->ApplyDeformationsToGeometryOn();
    vtkReader->UpdateInformation();
    vtkReader->EnableAnimation(0);
    ARMATURE_CHECK(skinning->UpdateTimeStep(t));
    ARMATURE_CHECK(vtkReader->UpdateTimeStep(t));
    ARMATURE_CHECK(errors->Errors.empty());
    double diagonal = 0;
    const double d = MaxDistance(
      Leaves(skinning->GetOutputDataObject(0)), Leaves(vtkReader->GetOutput()), diagonal);
    std::cout << "t = " << t << ": distance to vtkGLTFReader " << d << " (diagonal " << diagonal
              << ")\n";
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
    worst = std::max(worst, d / diagonal);
  }
  std::cout << "10 dense targets, node weights, two primitives" << (world ? ", bind frame" : "")
            << ": max distance to vtkGLTFReader " << worst << " of the diagonal\n";
  if (world)
  {
    return EXIT_SUCCESS; // the checks below need the mesh as written
  }

  // The block carries the deltas and the node's weights, which override the mesh's.
  auto* bind = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(bind && bind->GetPointData()->GetArray("MorphPosition_9") &&
    bind->GetPointData()->GetArray("MorphNormal_9") &&
    !bind->GetPointData()->GetArray("MorphNormal_8"));
  auto* names =
    vtkStringArray::SafeDownCast(bind->GetFieldData()->GetAbstractArray("MorphTargetNames"));
  ARMATURE_CHECK(names && names->GetNumberOfValues() == Targets && names->GetValue(7) == "shape7");
  vtkDataArray* weights = bind->GetFieldData()->GetArray("MorphWeights");
  ARMATURE_CHECK(weights && weights->GetNumberOfTuples() == Targets);
  for (int k = 0; k < Targets; ++k)
  {
    ARMATURE_CHECK(weights->GetComponent(k, 0) == scene.NodeWeightValues[k]); // node overrides
  }

  // Dual quaternions morph first too: the same as skinning the mesh morphed here by hand
  // (v + sum w d, without morph arrays) with the same skeleton.
  vtkNew<vtkMultiBlockDataSet> premorphed;
  premorphed->DeepCopy(reader->GetMeshOutput());
  for (unsigned int b = 0; b < premorphed->GetNumberOfBlocks(); ++b)
  {
    auto* pd = vtkPolyData::SafeDownCast(premorphed->GetBlock(b));
    const Primitive& prim = scene.Primitives[b];
    for (int v = 0; v < Vertices; ++v)
    {
      double x[3];
      for (int c = 0; c < 3; ++c)
      {
        x[c] = prim.Points[3 * v + c];
        for (int k = 0; k < Targets; ++k)
        {
          x[c] += scene.NodeWeightValues[k] * prim.DP[k][3 * v + c];
        }
      }
      pd->GetPoints()->SetPoint(v, x);
    }
    pd->GetFieldData()->RemoveArray("MorphWeights");
  }
  vtkNew<vtkSkinningFilter> dq, dqByHand;
  errors->Observe(dq);
  errors->Observe(dqByHand);
  dq->SetMethod(vtkSkinningFilter::DUAL_QUATERNION);
  dq->SetInputConnection(0, reader->GetOutputPort(0));
  dq->SetSkeletonConnection(reader->GetOutputPort(1));
  dqByHand->SetMethod(vtkSkinningFilter::DUAL_QUATERNION);
  dqByHand->SetInputData(0, premorphed);
  dqByHand->SetSkeletonConnection(reader->GetOutputPort(1));
  ARMATURE_CHECK(dq->UpdateTimeStep(1.4) && dqByHand->UpdateTimeStep(1.4));
  ARMATURE_CHECK(errors->Errors.empty());
  double diagonal = 0;
  const double d = MaxDistance(
    Leaves(dq->GetOutputDataObject(0)), Leaves(dqByHand->GetOutputDataObject(0)), diagonal);
  std::cout << "dual quaternions: morph + skin vs skinning the morphed mesh " << d << "\n";
  ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
  return EXIT_SUCCESS;
}

/// Sparse targets, the mesh's weights, the bind pose: v + sum w_k d_k, normals renormalised.
int CheckSparse(const std::string& tempDir)
{
  Scene scene;
  scene.Sparse = true;
  scene.Animate = false;
  const std::string file = tempDir + "/morph_sparse.gltf";
  ARMATURE_CHECK(WriteScene(file, scene, 9));

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  const auto ours = Leaves(skinning->GetOutputDataObject(0));
  ARMATURE_CHECK(ours.size() == 2);
  const std::vector<float>& w = scene.Weights();
  double worstPoint = 0, worstNormal = 0;
  for (std::size_t p = 0; p < 2; ++p)
  {
    const Primitive& prim = scene.Primitives[p];
    vtkDataArray* normals = ours[p]->GetPointData()->GetNormals();
    ARMATURE_CHECK(normals && ours[p]->GetNumberOfPoints() == Vertices);
    for (int v = 0; v < Vertices; ++v)
    {
      double x[3], n[3], len = 0;
      for (int c = 0; c < 3; ++c)
      {
        x[c] = prim.Points[3 * v + c];
        n[c] = prim.Normals[3 * v + c];
        for (int k = 0; k < Targets; ++k)
        {
          x[c] += w[k] * prim.DP[k][3 * v + c];
          n[c] += prim.DN[k].empty() ? 0.0 : w[k] * prim.DN[k][3 * v + c];
        }
        len += n[c] * n[c];
      }
      double got[3];
      ours[p]->GetPoint(v, got);
      for (int c = 0; c < 3; ++c)
      {
        worstPoint = std::max(worstPoint, std::abs(got[c] - x[c]));
        worstNormal =
          std::max(worstNormal, std::abs(normals->GetComponent(v, c) - n[c] / std::sqrt(len)));
      }
    }
  }
  std::cout << "sparse targets: max error " << worstPoint << " (points), " << worstNormal
            << " (normals)\n";
  ARMATURE_CHECK(worstPoint <= 1e-5 && worstNormal <= 1e-5);

  // The deltas on the bind-pose block are the sparse values, zeros elsewhere.
  auto* bind = vtkPolyData::SafeDownCast(reader->GetMeshOutput()->GetBlock(1));
  // So are the tangent deltas. (The skinned tangents themselves are not checked: the mesh
  // stage drops glTF's 4-component TANGENT, vtkPointData::SetTangents taking 3 components only.)
  vtkDataArray* d0 = bind->GetPointData()->GetArray("MorphPosition_0");
  vtkDataArray* t0 = bind->GetPointData()->GetArray("MorphTangent_0");
  ARMATURE_CHECK(
    d0 && d0->GetNumberOfTuples() == Vertices && t0 && t0->GetNumberOfTuples() == Vertices);
  ARMATURE_CHECK(!bind->GetPointData()->GetArray("MorphTangent_1"));
  for (int i = 0; i < 3 * Vertices; ++i)
  {
    ARMATURE_CHECK(d0->GetComponent(i / 3, i % 3) == scene.Primitives[1].DP[0][i]);
    ARMATURE_CHECK(t0->GetComponent(i / 3, i % 3) == scene.Primitives[1].DT[0][i]);
  }

  // VTK 9.1 on the same file (for the record: it decodes sparse morph accessors wrongly).
  vtkNew<vtkGLTFReader> vtkReader;
  vtkReader->SetFileName(file.c_str());
  vtkReader->ApplyDeformationsToGeometryOn();
  const int warnings = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  vtkReader->Update();
  vtkObject::SetGlobalWarningDisplay(warnings);
  double diagonal = 0;
  std::cout << "vtkGLTFReader on the sparse file: distance "
            << MaxDistance(ours, Leaves(vtkReader->GetOutput()), diagonal) << " (diagonal "
            << diagonal << ")\n";
  return EXIT_SUCCESS;
}

/// The weights at time t, from the keys the test wrote (glTF's sampler definition, written
/// here independently of the reader): held outside the keys, STEP holds the earlier key,
/// LINEAR interpolates, CUBICSPLINE is the Hermite spline with tangents scaled by the interval.
std::vector<double> ReferenceWeights(const Scene& scene, double t)
{
  const std::vector<float>& times = scene.WeightTimes;
  const std::size_t n = times.size();
  const bool cubic = scene.WeightsInterpolation == "CUBICSPLINE";
  auto value = [&](std::size_t key, int k, int part) // part: 0 in, 1 value, 2 out
  { return static_cast<double>(scene.WeightKeys[(cubic ? 3 * key + part : key) * Targets + k]); };
  std::vector<double> w(Targets);
  for (int k = 0; k < Targets; ++k)
  {
    if (t <= times[0] || t >= times[n - 1])
    {
      w[k] = value(t <= times[0] ? 0 : n - 1, k, 1);
      continue;
    }
    std::size_t i = 0;
    while (!(t >= times[i] && t < times[i + 1]))
    {
      ++i;
    }
    const double dt = static_cast<double>(times[i + 1]) - times[i];
    const double s = (t - times[i]) / dt;
    if (scene.WeightsInterpolation == "STEP")
    {
      w[k] = value(i, k, 1);
    }
    else if (!cubic)
    {
      w[k] = (1 - s) * value(i, k, 1) + s * value(i + 1, k, 1);
    }
    else
    {
      const double s2 = s * s, s3 = s2 * s;
      w[k] = (2 * s3 - 3 * s2 + 1) * value(i, k, 1) + (s3 - 2 * s2 + s) * dt * value(i, k, 2) +
        (-2 * s3 + 3 * s2) * value(i + 1, k, 1) + (s3 - s2) * dt * value(i + 1, k, 0);
    }
  }
  return w;
}

/// Max distance of the skinned blocks at the bind pose (no joint channel) from v + sum w d.
double BindPoseError(const Scene& scene, vtkDataObject* skinned, const std::vector<double>& w)
{
  const auto leaves = Leaves(skinned);
  if (leaves.size() != scene.Primitives.size())
  {
    return 1e300;
  }
  double worst = 0;
  for (std::size_t p = 0; p < leaves.size(); ++p)
  {
    const Primitive& prim = scene.Primitives[p];
    for (int v = 0; v < Vertices; ++v)
    {
      double got[3];
      leaves[p]->GetPoint(v, got);
      for (int c = 0; c < 3; ++c)
      {
        double x = prim.Points[3 * v + c];
        for (int k = 0; k < Targets; ++k)
        {
          x += w[k] * prim.DP[k][3 * v + c];
        }
        worst = std::max(worst, std::abs(got[c] - x));
      }
    }
  }
  return worst;
}

/// Weights channels (STEP, LINEAR, CUBICSPLINE) at exact key times and between them, against
/// ReferenceWeights; LINEAR also against vtkGLTFReader off the keys while the skeleton moves;
/// the .vtp/.vtm pair the reader's outputs make replays the same.
int CheckWeightChannels(const std::string& tempDir)
{
  for (const char* mode : { "STEP", "LINEAR", "CUBICSPLINE" })
  {
    Scene scene;
    scene.Animate = false;
    scene.WeightsInterpolation = mode;
    const std::string file = tempDir + "/morph_weights_" + mode + ".gltf";
    ARMATURE_CHECK(WriteScene(file, scene, 21));
    vtkNew<ErrorObserver> errors;
    vtkNew<vtkGLTFCharacterReader> reader;
    errors->Observe(reader);
    reader->SetFileName(file.c_str());
    vtkNew<vtkSkinningFilter> skinning;
    errors->Observe(skinning);
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(reader->GetOutputPort(1));
    skinning->UpdateInformation();
    ARMATURE_CHECK(reader->GetNumberOfClips() == 1); // a weights-only animation is a clip
    // Exact key times (glTF: the key's value; VTK 9.1 misses some), between keys, outside.
    for (const double t : { 0.25, 1.0, 1.5, 2.0, 0.1, 0.6, 1.1, 1.77, 3.0 })
    {
      ARMATURE_CHECK(skinning->UpdateTimeStep(t));
      ARMATURE_CHECK(errors->Errors.empty());
      const double e =
        BindPoseError(scene, skinning->GetOutputDataObject(0), ReferenceWeights(scene, t));
      if (!(e <= 1e-5))
      {
        std::cerr << mode << " at t = " << t << ": error " << e << "\n";
        return EXIT_FAILURE;
      }
    }
    std::cout << mode << " weights: the reference at key times and between them\n";
  }

  // LINEAR weights and a moving skeleton, against vtkGLTFReader off the keys.
  Scene scene;
  scene.WeightsInterpolation = "LINEAR";
  const std::string file = tempDir + "/morph_weights_skinned.gltf";
  ARMATURE_CHECK(WriteScene(file, scene, 23));
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  std::vector<vtkSmartPointer<vtkPolyData>> fromGLTF;
  const double times[] = { 0.4, 1.27, 1.9 };
  for (const double t : times)
  {
    vtkNew<vtkGLTFReader> vtkReader; // fresh per time (see CheckAgainstVTK)
    vtkReader->SetFileName(file.c_str());
    vtkReader->ApplyDeformationsToGeometryOn();
    vtkReader->UpdateInformation();
    vtkReader->EnableAnimation(0);
    ARMATURE_CHECK(skinning->UpdateTimeStep(t) && vtkReader->UpdateTimeStep(t));
    ARMATURE_CHECK(errors->Errors.empty());
    double diagonal = 0;
    const auto ours = Leaves(skinning->GetOutputDataObject(0));
    const double d = MaxDistance(ours, Leaves(vtkReader->GetOutput()), diagonal);
    std::cout << "LINEAR weights, t = " << t << ": distance to vtkGLTFReader " << d << " (diagonal "
              << diagonal << ")\n";
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
    for (vtkPolyData* pd : ours)
    {
      fromGLTF.push_back(vtkSmartPointer<vtkPolyData>::New());
      fromGLTF.back()->DeepCopy(pd);
    }
  }

  // The pair on disk: the bind-pose mesh (.vtm) and the skeleton with its clips (.vtp).
  const std::string vtm = tempDir + "/morph_weights.vtm", vtp = tempDir + "/morph_weights.vtp";
  reader->SetActiveClip(-1);
  reader->Update();
  vtkNew<vtkXMLMultiBlockDataWriter> meshWriter;
  meshWriter->SetFileName(vtm.c_str());
  meshWriter->SetInputData(reader->GetMeshOutput());
  ARMATURE_CHECK(meshWriter->Write() == 1);
  vtkNew<vtkXMLPolyDataWriter> skeletonWriter;
  skeletonWriter->SetFileName(vtp.c_str());
  skeletonWriter->SetInputData(reader->GetSkeletonOutput());
  ARMATURE_CHECK(skeletonWriter->Write() == 1);
  vtkNew<vtkXMLMultiBlockDataReader> meshReader;
  meshReader->SetFileName(vtm.c_str());
  vtkNew<vtkSkeletonReader> skeletonReader;
  errors->Observe(skeletonReader);
  skeletonReader->SetFileName(vtp.c_str());
  vtkNew<vtkSkinningFilter> replay;
  errors->Observe(replay);
  replay->SetInputConnection(0, meshReader->GetOutputPort());
  replay->SetSkeletonConnection(skeletonReader->GetOutputPort());
  std::size_t next = 0;
  for (const double t : times)
  {
    ARMATURE_CHECK(replay->UpdateTimeStep(t));
    ARMATURE_CHECK(errors->Errors.empty());
    for (vtkPolyData* pd : Leaves(replay->GetOutputDataObject(0)))
    {
      vtkPolyData* expected = fromGLTF[next++];
      ARMATURE_CHECK(pd->GetNumberOfPoints() == expected->GetNumberOfPoints());
      for (vtkIdType v = 0; v < pd->GetNumberOfPoints(); ++v)
      {
        double a[3], b[3];
        pd->GetPoint(v, a);
        expected->GetPoint(v, b);
        ARMATURE_CHECK(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
      }
    }
  }
  ARMATURE_CHECK(next == fromGLTF.size());
  std::cout << "the .vtp/.vtm pair replays the glTF exactly\n";
  return EXIT_SUCCESS;
}

/// A small morphed character for the bad inputs: one joint, a mesh of `primitives` primitives
/// of 3 vertices with `targets[p]` targets each (target deltas of `deltaVertices` elements),
/// an optional weights channel of `weightValues` values over 2 keys, an optional sparse
/// target whose index is `sparseIndex`, optionally target 0's deltas as unsigned ints (the
/// bytes of the float deltas).
struct BadMorph
{
  std::vector<int> Targets = { 2 };
  int DeltaVertices = 3;
  int WeightValues = 0;
  int SparseIndex = -1;
  std::string NodeWeights;
  bool IntegerDeltas = false;

  std::string Write(const std::string& path) const
  {
    GLTFTestWriter w;
    const int pos =
      w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3", false, true);
    const int joints = w.Add(std::vector<std::uint8_t>(12, 0), GLTF_UNSIGNED_BYTE, "VEC4");
    const int weights =
      w.Add(std::vector<float>{ 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 }, GLTF_FLOAT, "VEC4");
    const int delta =
      w.Add(std::vector<float>(3 * static_cast<std::size_t>(this->DeltaVertices), 0.5f),
        GLTF_FLOAT,
        "VEC3");
    std::string primitives;
    for (std::size_t p = 0; p < this->Targets.size(); ++p)
    {
      std::string targets;
      for (int k = 0; k < this->Targets[p]; ++k)
      {
        int accessor = delta;
        if (k == 0 && this->SparseIndex >= 0)
        {
          w.Add(std::vector<std::uint32_t>{ static_cast<std::uint32_t>(this->SparseIndex) },
            GLTF_UNSIGNED_INT,
            "SCALAR");
          const int iv = static_cast<int>(w.Views.size()) - 1;
          w.Add(std::vector<float>{ 1, 2, 3 }, GLTF_FLOAT, "VEC3");
          const int vv = static_cast<int>(w.Views.size()) - 1;
          accessor =
            w.AddAccessorJson("{\"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\", "
                              "\"sparse\": {\"count\": 1, \"indices\": {\"bufferView\": " +
              Str(iv) +
              ", \"byteOffset\": 0, \"componentType\": 5125}, \"values\": {\"bufferView\": " +
              Str(vv) + ", \"byteOffset\": 0}}}");
        }
        if (k == 0 && this->IntegerDeltas)
        {
          accessor = w.AddAccessorJson("{\"bufferView\": " + Str(delta) +
            ", \"componentType\": 5125, \"count\": " + Str(this->DeltaVertices) +
            ", \"type\": \"VEC3\"}");
        }
        targets += (k ? ", " : "") + std::string("{\"POSITION\": ") + Str(accessor) + "}";
      }
      primitives += std::string(p ? ", " : "") + "{\"attributes\": {\"POSITION\": " + Str(pos) +
        ", \"JOINTS_0\": " + Str(joints) + ", \"WEIGHTS_0\": " + Str(weights) +
        "}, \"targets\": [" + targets + "]}";
    }
    w.Meshes = "{\"name\": \"m\", \"primitives\": [" + primitives + "]}";
    w.Skins = "{\"joints\": [0]}";
    w.Nodes = "{\"name\": \"bone\"}, {\"name\": \"body\", \"mesh\": 0, \"skin\": 0" +
      (this->NodeWeights.empty() ? "" : ", \"weights\": [" + this->NodeWeights + "]") + "}";
    w.SceneNodes = "0, 1";
    if (this->WeightValues > 0)
    {
      const int in = w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR", false, true);
      const int out = w.Add(std::vector<float>(static_cast<std::size_t>(this->WeightValues), 0.5f),
        GLTF_FLOAT,
        "SCALAR");
      w.Animations = "{\"samplers\": [{\"input\": " + Str(in) + ", \"output\": " + Str(out) +
        "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"weights\"}}]}";
    }
    return w.Write(path) ? path : std::string();
  }
};

/// The reader's error for `file` ("" when it reads).
std::string ReadError(const std::string& file)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  return errors->Errors;
}

int CheckBadInput(const std::string& tempDir)
{
  struct Case
  {
    const char* Name;
    BadMorph File;
    const char* Message;
  };
  std::vector<Case> cases(7);
  cases[0] = { "vertex count",
    BadMorph(),
    "morph target 0 POSITION has 2 elements but the primitive has 3 vertices" };
  cases[0].File.DeltaVertices = 2;
  cases[1] = {
    "target counts", BadMorph(), "primitive 1 has 3 morph targets but primitive 0 has 2"
  };
  cases[1].File.Targets = { 2, 3 };
  cases[2] = { "weights channel",
    BadMorph(),
    "has 5 output values for 2 key times and 2 morph targets (not a multiple of the targets)" };
  cases[2].File.WeightValues = 5;
  cases[3] = { "sparse index", BadMorph(), "(sparse) index 3 is out of range (3 elements)" };
  cases[3].File.SparseIndex = 3;
  cases[4] = { "node weights", BadMorph(), "node 1 ('body') has 3 weights for 2 morph targets" };
  cases[4].File.NodeWeights = "0.5, 0.5, 0.5";
  cases[5] = { "good", BadMorph(), "" };
  cases[5].File.WeightValues = 4;
  cases[5].File.SparseIndex = 2;
  cases[6] = { "integer deltas",
    BadMorph(),
    "morph target 0 POSITION must have FLOAT components, not UNSIGNED_INT" };
  cases[6].File.IntegerDeltas = true;
  for (const Case& c : cases)
  {
    const std::string file =
      c.File.Write(tempDir + "/morph_bad_" + std::to_string(&c - cases.data()) + ".gltf");
    ARMATURE_CHECK(!file.empty());
    const std::string e = ReadError(file);
    const bool ok = c.Message[0] ? e.find(c.Message) != std::string::npos : e.empty();
    if (!ok)
    {
      std::cerr << c.Name << ": expected '" << c.Message << "', got '" << e << "'\n";
      return EXIT_FAILURE;
    }
  }

  // The skinning filter on hand-made blocks: a delta of a target MorphWeights lacks, a NaN
  // weight, the skeleton's weights for the block's node with the wrong count.
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(cases[5].File.Write(tempDir + "/morph_good.gltf").c_str());
  reader->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> good = reader->GetMeshOutput();
  vtkSmartPointer<vtkPolyData> skeleton = reader->GetSkeletonOutput();
  auto skinWith = [&](const std::function<void(vtkPolyData*, vtkPolyData*)>& edit)
  {
    vtkNew<vtkMultiBlockDataSet> mesh;
    mesh->DeepCopy(good);
    vtkNew<vtkPolyData> bones;
    bones->DeepCopy(skeleton);
    edit(vtkPolyData::SafeDownCast(mesh->GetBlock(0)), bones);
    vtkNew<ErrorObserver> errors;
    vtkNew<vtkSkinningFilter> skinning;
    errors->Observe(skinning);
    skinning->SetInputData(0, mesh);
    skinning->SetSkeletonData(bones);
    skinning->Update();
    return errors->Errors;
  };
  ARMATURE_CHECK(skinWith([](vtkPolyData*, vtkPolyData*) {}).empty());
  std::string e = skinWith(
    [](vtkPolyData* block, vtkPolyData*)
    {
      vtkNew<vtkFloatArray> d;
      d->SetName("MorphPosition_7");
      d->SetNumberOfComponents(3);
      d->SetNumberOfTuples(block->GetNumberOfPoints());
      d->FillValue(0);
      block->GetPointData()->AddArray(d);
    });
  ARMATURE_CHECK(e.find("MorphPosition_7 is a delta of target 7 but MorphWeights has 2 targets") !=
    std::string::npos);
  e = skinWith([](vtkPolyData* block, vtkPolyData*)
    { block->GetFieldData()->GetArray("MorphWeights")->SetComponent(1, 0, std::nan("")); });
  ARMATURE_CHECK(e.find("MorphWeights value 1 is NaN or infinite") != std::string::npos);
  e = skinWith(
    [](vtkPolyData*, vtkPolyData* bones)
    {
      vtkNew<vtkDoubleArray> w;
      w->SetName("MorphWeights_body");
      w->SetNumberOfTuples(3);
      w->FillValue(1);
      bones->GetFieldData()->AddArray(w);
    });
  ARMATURE_CHECK(e.find("the skeleton's MorphWeights_body has 3 values") != std::string::npos);
  std::cout << "bad inputs: the expected errors\n";
  return EXIT_SUCCESS;
}

} // namespace

/// The block under the bind frame of CheckAgainstVTK's `world` root, skinned (its skin's bind
/// frame) or rigid (its node's bind pose), at rest (t = 0: the tip not yet turned), against
/// the glTF result computed here from the written data: points F (p + sum w dp), normals
/// L^-T (n + sum w dn) and tangents L (t + sum w dt) renormalised (w kept), F = the root's
/// transform, L its linear part. With `rigid`, the morphed and moved points are also compared
/// with vtkGLTFReader while the skeleton moves (a rigid node follows its own world transform).
int CheckBindFrameDirections(const std::string& tempDir, bool rigid)
{
  Scene scene;
  scene.NodeWeights = true;
  scene.World = true;
  scene.Rigid = rigid;
  const std::string file = tempDir + (rigid ? "/morph_rigid_world.gltf" : "/morph_world_dirs.gltf");
  ARMATURE_CHECK(WriteScene(file, scene, 11));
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
  ARMATURE_CHECK(reader->GetNumberOfPrimitives() == 2);
  ARMATURE_CHECK(
    reader->GetPrimitiveIsRigid(0) == rigid && reader->GetPrimitiveIsRigid(1) == rigid);
  ARMATURE_CHECK(reader->GetPrimitiveNumberOfMorphTargets(0) == Targets);

  // The root: rotation (0.5, 0, 0, 0.8660254) (60 degrees about x), scale (2, 1.5, 1).
  const double c = 1 - 2 * 0.25, sn = 2 * 0.5 * 0.8660254;
  const double r[3][3] = { { 1, 0, 0 }, { 0, c, -sn }, { 0, sn, c } };
  const double scale[3] = { 2, 1.5, 1 };
  auto apply = [&](const double v[3], bool inverseScale, double out[3])
  {
    for (int i = 0; i < 3; ++i)
    {
      out[i] = 0;
      for (int j = 0; j < 3; ++j)
      {
        out[i] += r[i][j] * (inverseScale ? v[j] / scale[j] : v[j] * scale[j]);
      }
    }
  };
  auto normalize = [](double v[3])
  {
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; ++i)
    {
      v[i] /= len;
    }
  };
  const std::vector<float>& w = scene.NodeWeightValues;
  std::vector<vtkPolyData*> out = Leaves(skinning->GetOutputDataObject(0));
  ARMATURE_CHECK(out.size() == 2);
  double worst[3] = { 0, 0, 0 };
  for (std::size_t b = 0; b < out.size(); ++b)
  {
    const Primitive& prim = scene.Primitives[b];
    vtkDataArray* normals = out[b]->GetPointData()->GetArray("Normals");
    vtkDataArray* tangents = out[b]->GetPointData()->GetArray("Tangents");
    ARMATURE_CHECK(normals && tangents && tangents->GetNumberOfComponents() == 4);
    for (int v = 0; v < Vertices; ++v)
    {
      double p[3], n[3], t[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = prim.Points[3 * v + k];
        n[k] = prim.Normals[3 * v + k];
        t[k] = prim.Tangents[4 * v + k];
        for (int m = 0; m < Targets; ++m)
        {
          p[k] += w[m] * prim.DP[m][3 * v + k];
          n[k] += prim.DN[m].empty() ? 0.0 : w[m] * prim.DN[m][3 * v + k];
          t[k] += prim.DT[m].empty() ? 0.0 : w[m] * prim.DT[m][3 * v + k];
        }
      }
      double ep[3], en[3], et[3];
      apply(p, false, ep);
      apply(n, true, en);
      apply(t, false, et);
      normalize(en);
      normalize(et);
      double q[3];
      out[b]->GetPoint(v, q);
      for (int k = 0; k < 3; ++k)
      {
        worst[0] = std::max(worst[0], std::abs(q[k] - ep[k]));
        worst[1] = std::max(worst[1], std::abs(normals->GetComponent(v, k) - en[k]));
        worst[2] = std::max(worst[2], std::abs(tangents->GetComponent(v, k) - et[k]));
      }
      ARMATURE_CHECK(tangents->GetComponent(v, 3) == prim.Tangents[4 * v + 3]);
    }
  }
  std::cout << (rigid ? "rigid" : "skinned")
            << " block under a bind frame, morphed at rest: points, normals, tangents off by "
            << worst[0] << ", " << worst[1] << ", " << worst[2] << "\n";
  ARMATURE_CHECK(worst[0] <= 1e-5 && worst[1] <= 1e-5 && worst[2] <= 1e-5);
  if (!rigid)
  {
    return EXIT_SUCCESS;
  }
  for (const double time : { 0.37, 1.83 })
  {
    vtkNew<vtkGLTFReader> vtkReader;
    vtkReader->SetFileName(file.c_str());
    vtkReader->ApplyDeformationsToGeometryOn();
    vtkReader->UpdateInformation();
    vtkReader->EnableAnimation(0);
    ARMATURE_CHECK(skinning->UpdateTimeStep(time));
    ARMATURE_CHECK(vtkReader->UpdateTimeStep(time));
    ARMATURE_CHECK(errors->Errors.empty());
    double diagonal = 0;
    const double d = MaxDistance(
      Leaves(skinning->GetOutputDataObject(0)), Leaves(vtkReader->GetOutput()), diagonal);
    std::cout << "rigid, t = " << time << ": distance to vtkGLTFReader " << d << " (diagonal "
              << diagonal << ")\n";
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
  }
  return EXIT_SUCCESS;
}

int TestGLTFMorphTargets(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;
  if (CheckAgainstVTK(tempDir, false) != EXIT_SUCCESS ||
    CheckAgainstVTK(tempDir, true) != EXIT_SUCCESS ||
    CheckBindFrameDirections(tempDir, false) != EXIT_SUCCESS ||
    CheckBindFrameDirections(tempDir, true) != EXIT_SUCCESS ||
    CheckSparse(tempDir) != EXIT_SUCCESS || CheckWeightChannels(tempDir) != EXIT_SUCCESS ||
    CheckBadInput(tempDir) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
