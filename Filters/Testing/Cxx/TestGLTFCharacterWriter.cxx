// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGLTFCharacterWriter on the Khronos sample characters (read by vtkGLTFCharacterReader,
// written as .gltf with an embedded buffer, .gltf + .bin and .glb):
// - VTK 9.1's own vtkGLTFReader skins the written file as it skins the source, at 20 times
//   of every clip (keys and between keys), within 1e-5 of the bounding-box diagonal;
// - our reader reads back the same joint names, parents, inverse binds, clips (key times and
//   values, and the pose at times between keys) and mesh arrays;
// - a pose baked from the input's time steps (Bake ALWAYS on the reader; by default on a
//   vtkSkeletonBlend, which drops the clips; and at a SampleRate) skins like the source;
// - sloppy weights (sums other than 1, repeated joints, unsorted, two sets) come out merged,
//   sorted and summing to 1, against an independent normalisation; normals and tangents
//   renormalised (tangents checked through vtkGLTFReader), two texture coordinate sets and
//   byte colours kept;
// - STEP, LINEAR and CUBICSPLINE channels keep their interpolation and pose as the source does
//   through vtkSkeletonReader, at keys and between them;
// - a forest, a missing folder, duplicate names and non-finite poses.
// Every file it writes lands in <temp>/gltf-writer, which the ctest
// Armature::Validator-GLTFCharacterWriter then runs the Khronos glTF-Validator on (0 errors).
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkSkeletonBlend.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestReference.h"
#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDoubleArray.h"
#include "vtkGLTFReader.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

namespace
{

std::vector<vtkPolyData*> Leaves(vtkDataObject* data)
{
  std::vector<vtkPolyData*> leaves;
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    leaves.push_back(pd);
    return leaves;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    return leaves;
  }
  auto it = vtk::TakeSmartPointer(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
    {
      leaves.push_back(pd);
    }
  }
  return leaves;
}

double Diagonal(const std::vector<vtkPolyData*>& leaves)
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (vtkPolyData* pd : leaves)
  {
    double b[6];
    pd->GetBounds(b);
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], b[2 * c]);
      hi[c] = std::max(hi[c], b[2 * c + 1]);
    }
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// Max point distance between corresponding leaves; -1 when the structure differs.
double MaxDistance(const std::vector<vtkPolyData*>& a, const std::vector<vtkPolyData*>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return -1;
  }
  double worst = 0;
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
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    }
  }
  return worst;
}

/// 10 key times spread over the keys and 10 times strictly between consecutive keys.
std::vector<double> SampleTimes(const std::vector<double>& keys)
{
  std::vector<double> times;
  const std::size_t k = keys.size();
  for (int i = 0; i < 10; ++i)
  {
    times.push_back(keys[(static_cast<std::size_t>(i) * (k - 1)) / 9]);
    const std::size_t span = std::min(k - 2, (static_cast<std::size_t>(i) * (k - 1)) / 10);
    times.push_back(keys[span] + (0.13 + 0.07 * i) * (keys[span + 1] - keys[span]));
  }
  return times;
}

std::vector<double> KeyTimes(vtkAlgorithm* a)
{
  a->UpdateInformation();
  vtkInformation* info = a->GetOutputInformation(0);
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(
    steps, steps + info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
}

/// vtkGLTFReader's skinned output of `written` against that of `source`, clip 0.
bool SkinsLikeSource(const std::string& source,
  const std::string& written,
  const std::vector<double>& times)
{
  vtkNew<vtkGLTFReader> a, b;
  for (vtkGLTFReader* r : { a.Get(), b.Get() })
  {
    r->SetFileName(r == a.Get() ? source.c_str() : written.c_str());
    r->ApplyDeformationsToGeometryOn();
    r->UpdateInformation();
    if (r->GetNumberOfAnimations() < 1)
    {
      std::cerr << "no animation in " << r->GetFileName() << "\n";
      return false;
    }
    r->EnableAnimation(0);
  }
  double worst = 0;
  for (const double t : times)
  {
    a->UpdateTimeStep(t);
    b->UpdateTimeStep(t);
    const auto pa = Leaves(a->GetOutput());
    const auto pb = Leaves(b->GetOutput());
    const double diagonal = Diagonal(pa);
    const double d = MaxDistance(pa, pb);
    if (d < 0 || !(d <= 1e-5 * diagonal))
    {
      std::cerr << written << " at t = " << t << ": vtkGLTFReader distance " << d << " (diagonal "
                << diagonal << ")\n";
      return false;
    }
    worst = std::max(worst, d / diagonal);
  }
  std::cout << written << ": max distance to the source in vtkGLTFReader = " << worst
            << " of the diagonal\n";
  return true;
}

vtkDataArray* Array(vtkPolyData* pd, const char* name)
{
  return pd->GetPointData()->GetArray(name);
}

/// Every component of `a` and `b` within tol (same shape).
bool SameArray(vtkDataArray* a, vtkDataArray* b, double tol, const char* what)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    std::cerr << what << ": missing or different shape\n";
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      if (!(std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)) <= tol))
      {
        std::cerr << what << " differs at " << i << "," << c << ": " << a->GetComponent(i, c)
                  << " vs " << b->GetComponent(i, c) << "\n";
        return false;
      }
    }
  }
  return true;
}

/// A vertex's influences as joint -> weight (zero weights dropped, repeats summed).
std::map<int, double> Influences(vtkPolyData* pd, vtkIdType v)
{
  std::map<int, double> m;
  for (int s = 0;; ++s)
  {
    vtkDataArray* j = Array(pd, ("JOINTS_" + std::to_string(s)).c_str());
    vtkDataArray* w = Array(pd, ("WEIGHTS_" + std::to_string(s)).c_str());
    if (!j || !w)
    {
      return m;
    }
    for (int c = 0; c < w->GetNumberOfComponents(); ++c)
    {
      if (w->GetComponent(v, c) != 0)
      {
        m[static_cast<int>(j->GetComponent(v, c))] += w->GetComponent(v, c);
      }
    }
  }
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Round trip of one sample through each container.
int CheckSample(const char* file, const std::string& dir)
{
  const std::string source = std::string(ARMATURE_TEST_DATA_DIR) + "/" + file;
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(source.c_str());
  reader->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  const std::vector<double> times = SampleTimes(KeyTimes(reader));
  // SimpleSkin's rotation keys are 1.5e-4 off unit length ((0, 0, 0.707, 0.707)): a baked
  // pose holds the unit quaternions our sampler interpolates, which VTK's reader, slerping
  // the stored values, follows only at the keys. Its baked files are compared at the keys.
  const bool sloppyRotations = std::string(file) == "SimpleSkin.gltf";
  const std::vector<double> bakedTimes = sloppyRotations ? KeyTimes(reader) : times;
  const std::string stem = vtksys::SystemTools::GetFilenameWithoutLastExtension(file);
  for (const char* suffix : { ".gltf", "-bin.gltf", ".glb" })
  {
    const std::string out = dir + "/" + stem + suffix;
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshConnection(reader->GetOutputPort(0));
    writer->SetFileName(out.c_str());
    writer->SetEmbedBuffers(std::string(suffix) != "-bin.gltf");
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    if (std::string(suffix) == ".glb")
    {
      ARMATURE_CHECK(Slurp(out).compare(0, 4, "glTF") == 0);
    }
    if (std::string(suffix) == "-bin.gltf")
    {
      ARMATURE_CHECK(vtksys::SystemTools::FileExists(dir + "/" + stem + "-bin.bin"));
    }
    ARMATURE_CHECK(SkinsLikeSource(source, out, times));

    // Our reader: the skeleton, the clips and the mesh arrays come back.
    vtkNew<vtkGLTFCharacterReader> back;
    errors->Observe(back);
    back->SetFileName(out.c_str());
    back->Update();
    ARMATURE_CHECK(errors->Errors.empty());
    ARMATURE_CHECK(back->GetNumberOfClips() == reader->GetNumberOfClips());
    ARMATURE_CHECK(std::string(back->GetClipName(0)) == reader->GetClipName(0));
    ARMATURE_CHECK(back->GetClipNumberOfChannels(0) == reader->GetClipNumberOfChannels(0));
    vtkPolyData* s0 = reader->GetSkeletonOutput();
    vtkPolyData* s1 = back->GetSkeletonOutput();
    ARMATURE_CHECK(s0->GetNumberOfPoints() == s1->GetNumberOfPoints());
    auto* n0 = vtkStringArray::SafeDownCast(s0->GetPointData()->GetAbstractArray("JointName"));
    auto* n1 = vtkStringArray::SafeDownCast(s1->GetPointData()->GetAbstractArray("JointName"));
    for (vtkIdType j = 0; j < s0->GetNumberOfPoints(); ++j)
    {
      ARMATURE_CHECK(n0->GetValue(j) == n1->GetValue(j));
    }
    ARMATURE_CHECK(SameArray(Array(s0, "JointParent"), Array(s1, "JointParent"), 0, "JointParent"));
    ARMATURE_CHECK(
      SameArray(Array(s0, "InverseBind"), Array(s1, "InverseBind"), 1e-5, "InverseBind"));
    ARMATURE_CHECK(SameArray(Array(s0, "RestLocal"), Array(s1, "RestLocal"), 1e-6, "RestLocal"));
    // The clip arrays: key times and values (float precision).
    auto* fd0 = s0->GetFieldData();
    auto* fd1 = s1->GetFieldData();
    ARMATURE_CHECK(
      SameArray(fd0->GetArray("ClipChannels"), fd1->GetArray("ClipChannels"), 0, "ClipChannels"));
    ARMATURE_CHECK(SameArray(fd0->GetArray("ClipChannelKeyOffsets"),
      fd1->GetArray("ClipChannelKeyOffsets"),
      0,
      "ClipChannelKeyOffsets"));
    ARMATURE_CHECK(SameArray(
      fd0->GetArray("ClipKeyTimes"), fd1->GetArray("ClipKeyTimes"), 1e-6, "ClipKeyTimes"));
    ARMATURE_CHECK(SameArray(
      fd0->GetArray("ClipKeyValues"), fd1->GetArray("ClipKeyValues"), 1e-6, "ClipKeyValues"));
    // The pose at key times and between them.
    for (const double t : times)
    {
      reader->UpdateTimeStep(t);
      back->UpdateTimeStep(t);
      ARMATURE_CHECK(SameArray(Array(reader->GetSkeletonOutput(), "PoseWorld"),
        Array(back->GetSkeletonOutput(), "PoseWorld"),
        1e-5,
        "PoseWorld"));
    }
    // The mesh arrays (points to 1e-6: the reader moves the bind-pose mesh into the
    // skeleton's frame, an identity up to rounding for what the writer wrote).
    const auto m0 = Leaves(reader->GetMeshOutput());
    const auto m1 = Leaves(back->GetMeshOutput());
    ARMATURE_CHECK(m0.size() == m1.size());
    for (std::size_t b = 0; b < m0.size(); ++b)
    {
      ARMATURE_CHECK(m0[b]->GetNumberOfPoints() == m1[b]->GetNumberOfPoints());
      ARMATURE_CHECK(m0[b]->GetNumberOfCells() == m1[b]->GetNumberOfCells());
      ARMATURE_CHECK(
        SameArray(m0[b]->GetPoints()->GetData(), m1[b]->GetPoints()->GetData(), 1e-6, "points"));
      for (const char* name : { "Normals", "Tangents", "TEXCOORD_0", "COLOR_0" })
      {
        ARMATURE_CHECK(!Array(m0[b], name) == !Array(m1[b], name));
        if (Array(m0[b], name))
        {
          ARMATURE_CHECK(SameArray(Array(m0[b], name), Array(m1[b], name), 1e-6, name));
        }
      }
      for (vtkIdType v = 0; v < m0[b]->GetNumberOfPoints(); ++v)
      {
        const auto i0 = Influences(m0[b], v), i1 = Influences(m1[b], v);
        ARMATURE_CHECK(i0.size() == i1.size());
        for (const auto& p : i0)
        {
          ARMATURE_CHECK(i1.count(p.first) && std::abs(i1.at(p.first) - p.second) <= 1e-6);
        }
      }
    }
    reader->UpdateTimeStep(times[0]);
  }

  // A pose baked from the input's time steps skins like the clip it samples.
  {
    const std::string out = dir + "/" + stem + "-baked.glb";
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshConnection(reader->GetOutputPort(0));
    writer->SetFileName(out.c_str());
    writer->SetBake(vtkGLTFCharacterWriter::BAKE_ALWAYS);
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    // Sampled at the union of the key times, LINEAR T, S and slerp reproduce the LINEAR
    // source between the keys too.
    const std::vector<double> keys = KeyTimes(reader);
    ARMATURE_CHECK(SkinsLikeSource(source, out, bakedTimes));
    vtkNew<vtkGLTFCharacterReader> back;
    back->SetFileName(out.c_str());
    back->UpdateInformation();
    ARMATURE_CHECK(back->GetNumberOfClips() == 1 && std::string(back->GetClipName(0)) == "baked");
    ARMATURE_CHECK(KeyTimes(back).size() == keys.size());
  }

  // A computed pose (a blend of one layer: no clip arrays, the layer's TIME_STEPS) is baked
  // by default; with a SampleRate, at that rate over the time range.
  for (const double rate : { 0.0, 30.0 })
  {
    vtkNew<vtkSkeletonBlend> blend;
    blend->AddInputConnection(reader->GetOutputPort(1));
    const std::string out = dir + "/" + stem + (rate > 0 ? "-blend-30fps.gltf" : "-blend.gltf");
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, blend->GetOutputPort());
    writer->SetMeshConnection(reader->GetOutputPort(0));
    writer->SetFileName(out.c_str());
    writer->SetSampleRate(rate);
    writer->SetBakedClipName("blended");
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    const std::vector<double> keys = KeyTimes(reader);
    vtkNew<vtkGLTFCharacterReader> back;
    back->SetFileName(out.c_str());
    back->UpdateInformation();
    ARMATURE_CHECK(back->GetNumberOfClips() == 1 && std::string(back->GetClipName(0)) == "blended");
    const std::vector<double> baked = KeyTimes(back);
    if (rate > 0)
    {
      // range[0], range[0] + 1/30, ... below the end, then the end itself.
      const double span = keys.back() - keys.front();
      const std::size_t expected = static_cast<std::size_t>(std::ceil(span * rate - 1e-9)) + 1;
      ARMATURE_CHECK(baked.size() == expected);
      ARMATURE_CHECK_NEAR(baked[1] - baked[0], 1.0 / rate, 1e-6);
      ARMATURE_CHECK(SkinsLikeSource(source, out, keys));
    }
    else
    {
      ARMATURE_CHECK(baked.size() == keys.size());
      ARMATURE_CHECK(SkinsLikeSource(source, out, bakedTimes));
    }
  }
  return EXIT_SUCCESS;
}

/// A random forest (three roots) with a triangle mesh whose weights are sloppy.
int CheckSloppyWeightsAndForest(const std::string& dir)
{
  std::mt19937 rng(16);
  const Forest f = RandomForest(rng, 12, 3);
  vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f, false);
  vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, 60, 12, 2, true);
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType v = 0; v + 2 < 60; v += 3)
  {
    const vtkIdType t[3] = { v, v + 1, v + 2 };
    triangles->InsertNextCell(3, t);
  }
  mesh->SetVerts(nullptr);
  mesh->SetPolys(triangles);
  // Repeated joints and a zero weight on vertex 0; sums far from 1 everywhere.
  vtkDataArray* j0 = Array(mesh, "JOINTS_0");
  vtkDataArray* w0 = Array(mesh, "WEIGHTS_0");
  j0->SetComponent(0, 1, j0->GetComponent(0, 0));
  w0->SetComponent(0, 2, 0.0);
  j0->SetComponent(0, 2, 999); // ignored: its weight is 0

  // The other attributes: normals and tangents not of unit length (written normalised),
  // two texture coordinate sets and byte colours.
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  vtkNew<vtkDoubleArray> normals, tangents, uv0, uv1;
  vtkNew<vtkUnsignedCharArray> colors;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(4);
  uv0->SetName("TEXCOORD_0");
  uv0->SetNumberOfComponents(2);
  uv1->SetName("TEXCOORD_1");
  uv1->SetNumberOfComponents(2);
  colors->SetName("COLOR_0");
  colors->SetNumberOfComponents(4);
  for (int v = 0; v < 60; ++v)
  {
    normals->InsertNextTuple3(u(rng) + 2, u(rng), u(rng));
    tangents->InsertNextTuple4(u(rng), u(rng) + 2, u(rng), v % 2 ? 1.0 : -1.0);
    uv0->InsertNextTuple2(unit(rng), unit(rng));
    uv1->InsertNextTuple2(unit(rng), unit(rng));
    colors->InsertNextTuple4(v, 2 * v, 255 - v, 128);
  }
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->AddArray(tangents); // VTK 9.1 takes 3-component active tangents only
  mesh->GetPointData()->SetTCoords(uv0);
  mesh->GetPointData()->AddArray(uv1);
  mesh->GetPointData()->SetScalars(colors);

  const std::string out = dir + "/forest.gltf";
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputData(skeleton);
  writer->SetMeshData(mesh);
  writer->SetFileName(out.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());

  vtkNew<vtkGLTFCharacterReader> back;
  errors->Observe(back);
  back->SetFileName(out.c_str());
  back->NormalizeWeightsOff();
  back->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  // The reader keeps the added root above the forest as a non-joint ancestor.
  vtkPolyData* s = back->GetSkeletonOutput();
  auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
  ARMATURE_CHECK(names);
  for (std::size_t j = 0; j < f.Names.size(); ++j)
  {
    ARMATURE_CHECK(names->LookupValue(f.Names[j]) >= 0);
  }
  vtkPolyData* m = Leaves(back->GetMeshOutput()).at(0);
  ARMATURE_CHECK(m->GetNumberOfPoints() == 60);
  ARMATURE_CHECK(m->GetNumberOfCells() == 20);
  ARMATURE_CHECK(
    SameArray(mesh->GetPoints()->GetData(), m->GetPoints()->GetData(), 1e-6, "points"));
  vtkDataArray* n1 = Array(m, "Normals");
  // Tangents through VTK's reader (ours sets 4-component tangents as the active ones, which
  // VTK 9.1 refuses; VTK's reader keeps x, y, z as "TANGENT").
  vtkNew<vtkGLTFReader> vtkReader;
  vtkReader->SetFileName(out.c_str());
  vtkReader->Update();
  const auto vtkLeaves = Leaves(vtkReader->GetOutput());
  ARMATURE_CHECK(vtkLeaves.size() == 1);
  vtkDataArray* t1 = Array(vtkLeaves[0], "TANGENT");
  ARMATURE_CHECK(n1 && t1 && t1->GetNumberOfTuples() == 60);
  ARMATURE_CHECK(SameArray(uv0, Array(m, "TEXCOORD_0"), 1e-7, "TEXCOORD_0"));
  ARMATURE_CHECK(SameArray(uv1, Array(m, "TEXCOORD_1"), 1e-7, "TEXCOORD_1"));
  vtkDataArray* c1 = Array(m, "COLOR_0");
  ARMATURE_CHECK(c1 && c1->GetNumberOfComponents() == 4);
  // Byte colours come back as bytes or as their normalised value.
  const double colorScale = c1->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 : 1.0 / 255.0;
  for (vtkIdType v = 0; v < 60; ++v)
  {
    double a[3], b[3], ta[4], tb[4];
    normals->GetTuple(v, a);
    n1->GetTuple(v, b);
    tangents->GetTuple(v, ta);
    t1->GetTuple(v, tb);
    const double na = vtkMath::Norm(a), nt = vtkMath::Norm(ta);
    for (int c = 0; c < 3; ++c)
    {
      ARMATURE_CHECK_NEAR(b[c], a[c] / na, 1e-6);
      ARMATURE_CHECK_NEAR(tb[c], ta[c] / nt, 1e-6);
    }
    for (int c = 0; c < 4; ++c)
    {
      ARMATURE_CHECK_NEAR(c1->GetComponent(v, c), colors->GetComponent(v, c) * colorScale, 1e-6);
    }
  }
  for (vtkIdType v = 0; v < 60; ++v)
  {
    // The independent oracle: the source's influences by joint name, divided by their sum.
    std::map<std::string, double> expected;
    double sum = 0;
    for (const auto& p : Influences(mesh, v))
    {
      expected[f.Names[p.first]] += p.second;
      sum += p.second;
    }
    std::vector<double> weights;
    double stored = 0;
    for (int set = 0;; ++set)
    {
      vtkDataArray* j = Array(m, ("JOINTS_" + std::to_string(set)).c_str());
      vtkDataArray* w = Array(m, ("WEIGHTS_" + std::to_string(set)).c_str());
      if (!j)
      {
        break;
      }
      for (int c = 0; c < 4; ++c)
      {
        const double x = w->GetComponent(v, c);
        weights.push_back(x);
        stored += x;
        if (x != 0)
        {
          const std::string name = names->GetValue(static_cast<vtkIdType>(j->GetComponent(v, c)));
          ARMATURE_CHECK(expected.count(name));
          ARMATURE_CHECK_NEAR(x, expected[name] / sum, 1e-6);
          expected.erase(name);
        }
      }
    }
    ARMATURE_CHECK(expected.empty());
    ARMATURE_CHECK_NEAR(stored, 1.0, 1e-6);
    ARMATURE_CHECK(std::is_sorted(weights.rbegin(), weights.rend()));
  }
  return EXIT_SUCCESS;
}

int CheckBadInput(const std::string& dir)
{
  std::mt19937 rng(3);
  const Forest f = RandomForest(rng, 4, 1);
  vtkNew<ErrorObserver> errors;
  const auto write = [&](vtkPolyData* skeleton, const std::string& path)
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(skeleton);
    writer->SetFileName(path.c_str());
    errors->Clear();
    return writer->Write();
  };
  const std::string good = dir + "/bad-input.gltf";
  ARMATURE_CHECK(write(MakeSkeleton(f, false), good) == 1 && errors->Errors.empty());
  const std::string before = Slurp(good);

  // Missing folder.
  write(MakeSkeleton(f, false), dir + "/no such folder/x.gltf");
  ARMATURE_CHECK(errors->HasError("does not exist"));

  // Duplicate and empty names: an error, and the existing file is untouched.
  Forest dup = f;
  dup.Names[2] = dup.Names[1];
  write(MakeSkeleton(dup, false), good);
  ARMATURE_CHECK(errors->HasError("duplicate joint name"));
  Forest empty = f;
  empty.Names[3] = "";
  write(MakeSkeleton(empty, false), good);
  ARMATURE_CHECK(errors->HasError("empty name"));

  // A non-finite pose.
  Forest nan = f;
  nan.PoseLocal = nan.RestLocal;
  nan.PoseLocal[1][3] = std::nan("");
  write(MakeSkeleton(nan, true), good);
  ARMATURE_CHECK(errors->HasError("PoseLocal"));

  // An unknown clip.
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(MakeSkeleton(f, false));
    writer->SetClipName("nope");
    writer->SetFileName(good.c_str());
    errors->Clear();
    writer->Write();
    ARMATURE_CHECK(errors->HasError("no clip named 'nope' (the skeleton has 0)"));
  }

  // A vertex without influence (all weights 0): glTF has no unskinned vertex in a skin.
  {
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, 3, 4, 1, true);
    vtkNew<vtkCellArray> triangle;
    const vtkIdType t[3] = { 0, 1, 2 };
    triangle->InsertNextCell(3, t);
    mesh->SetVerts(nullptr);
    mesh->SetPolys(triangle);
    for (int c = 0; c < 4; ++c)
    {
      Array(mesh, "WEIGHTS_0")->SetComponent(1, c, 0.0);
    }
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(MakeSkeleton(f, false));
    writer->SetMeshData(mesh);
    writer->SetFileName(good.c_str());
    errors->Clear();
    writer->Write();
    ARMATURE_CHECK(errors->HasError("point 1 has no influence"));
  }
  ARMATURE_CHECK(Slurp(good) == before);
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(good + ".armature-tmp"));
  return EXIT_SUCCESS;
}

/// Clips with STEP, LINEAR and CUBICSPLINE channels, written into the field data by hand (the
/// data contract's layout), keep their interpolation: the written file's clips read back with
/// the same channels and keys, and pose the skeleton as vtkSkeletonReader poses the source at
/// keys and between them.
int CheckInterpolations(const std::string& dir)
{
  vtkNew<vtkSkeletonBuilder> builder;
  builder->AddJoint("root", nullptr, 0, 0, 0);
  builder->AddJoint("spine", "root", 0, 1, 0);
  builder->AddJoint("neck", "spine", 0, 1, 0);
  builder->AddJoint("head", "neck", 0.2, 0.5, 0);
  builder->Update();
  vtkNew<vtkPolyData> skeleton;
  skeleton->DeepCopy(builder->GetOutput());
  vtkFieldData* fd = skeleton->GetFieldData();
  vtkNew<vtkStringArray> names;
  names->SetName("ClipNames");
  names->InsertNextValue("steps");
  names->InsertNextValue("spline");
  vtkNew<vtkIntArray> channels;
  channels->SetName("ClipChannels");
  channels->SetNumberOfComponents(4);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetName("ClipChannelKeyOffsets");
  vtkNew<vtkDoubleArray> times, values;
  times->SetName("ClipKeyTimes");
  values->SetName("ClipKeyValues");
  offsets->InsertNextValue(0);
  const auto channel = [&](int clip,
                         int joint,
                         int path,
                         int mode,
                         const std::vector<double>& t,
                         const std::vector<double>& v)
  {
    channels->InsertNextTuple4(clip, joint, path, mode);
    for (double x : t)
    {
      times->InsertNextValue(x);
    }
    offsets->InsertNextValue(times->GetNumberOfTuples());
    for (double x : v)
    {
      values->InsertNextValue(x);
    }
  };
  const double h = std::sqrt(0.5);
  // Clip 0: STEP rotations of the spine (unit quaternions about z), LINEAR scale of the neck.
  channel(0, 1, 1, 0, { 0.0, 0.5, 1.0 }, { 0, 0, 0, 1, 0, 0, h, h, 0, 0, 1, 0 });
  channel(0, 2, 2, 1, { 0.0, 1.0 }, { 1, 1, 1, 2, 1, 0.5 });
  // Clip 1: CUBICSPLINE translation of the head (in-tangent, value, out-tangent per key) and a
  // CUBICSPLINE rotation of the neck.
  channel(1,
    3,
    0,
    2,
    { 0.0, 0.4, 1.2 },
    { 0,
      0,
      0,
      0.2,
      0.5,
      0,
      1,
      0,
      0,
      /**/ -1,
      2,
      0,
      0.8,
      0.6,
      0.1,
      0.5,
      0,
      1,
      /**/ 0,
      0,
      0,
      0.2,
      0.5,
      0.3,
      0,
      0,
      0 });
  channel(1,
    2,
    1,
    2,
    { 0.0, 1.0 },
    { 0, 0, 0, 0, 0, 0, 0, 1, 0.3, 0, 0, 0, /**/ 0, 0.2, 0, 0, 0, h, 0, h, 0, 0, 0, 0 });
  for (vtkAbstractArray* a :
    std::initializer_list<vtkAbstractArray*>{ names, channels, offsets, times, values })
  {
    fd->AddArray(a);
  }
  const std::string source = dir + "/interpolations-source.vtp";
  vtkNew<vtkXMLPolyDataWriter> xml;
  xml->SetInputData(skeleton);
  xml->SetFileName(source.c_str());
  ARMATURE_CHECK(xml->Write() == 1);
  const std::string out = dir + "/interpolations.glb";
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputData(skeleton);
  writer->SetFileName(out.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());

  vtkNew<vtkGLTFCharacterReader> back;
  errors->Observe(back);
  back->SetFileName(out.c_str());
  back->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(back->GetNumberOfClips() == 2);
  vtkFieldData* fd1 = back->GetSkeletonOutput()->GetFieldData();
  ARMATURE_CHECK(SameArray(channels, fd1->GetArray("ClipChannels"), 0, "ClipChannels"));
  ARMATURE_CHECK(SameArray(offsets, fd1->GetArray("ClipChannelKeyOffsets"), 0, "offsets"));
  ARMATURE_CHECK(SameArray(times, fd1->GetArray("ClipKeyTimes"), 1e-7, "ClipKeyTimes"));
  ARMATURE_CHECK(SameArray(values, fd1->GetArray("ClipKeyValues"), 1e-7, "ClipKeyValues"));
  vtkNew<vtkSkeletonReader> played;
  played->SetFileName(source.c_str());
  for (int clip = 0; clip < 2; ++clip)
  {
    played->SetActiveClip(clip);
    back->SetActiveClip(clip);
    for (const double t : { 0.0, 0.2, 0.45, 0.5, 0.7, 0.93, 1.0, 1.1, 1.2 })
    {
      ARMATURE_CHECK(played->UpdateTimeStep(t));
      ARMATURE_CHECK(back->UpdateTimeStep(t));
      ARMATURE_CHECK(SameArray(Array(played->GetOutput(), "PoseWorld"),
        Array(back->GetSkeletonOutput(), "PoseWorld"),
        1e-6,
        "PoseWorld"));
    }
  }
  return EXIT_SUCCESS;
}

} // namespace

int TestGLTFCharacterWriter(int argc, char* argv[])
{
  char* temp = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string dir = std::string(temp) + "/gltf-writer";
  delete[] temp;
  vtksys::SystemTools::RemoveADirectory(dir);
  vtksys::SystemTools::MakeDirectory(dir);
  for (const char* file : { "RiggedSimple.gltf", "RiggedFigure.gltf", "SimpleSkin.gltf" })
  {
    if (CheckSample(file, dir) != EXIT_SUCCESS)
    {
      std::cerr << "failed on " << file << "\n";
      return EXIT_FAILURE;
    }
  }
  ARMATURE_CHECK(CheckSloppyWeightsAndForest(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckInterpolations(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckBadInput(dir) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
