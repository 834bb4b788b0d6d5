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
// - a forest, a missing folder, duplicate names and non-finite poses;
// - morph targets (CheckMorphTargets): a skinned, morphed file written by hand, read, written
//   and read back keeps every morph array, the default weights, target names, morph node and
//   STEP / LINEAR / CUBICSPLINE weights channels, and morphs and skins the same at keys and
//   between them; vtkGLTFReader morphs the written file like the source; a baked pose keeps
//   the weights; different target counts or weights in one mesh and a weights channel of the
//   wrong count are errors that write nothing.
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
#include "GLTFTestCompare.h"
#include "GLTFTestWriter.h"

#include "vtkBase64Utilities.h"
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
#include "vtkStringArray.h"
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

using gltf_test::Diagonal;
using gltf_test::Leaves;
using gltf_test::MaxDistance;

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

/// A skinned mesh with morph targets, written by hand (GLTFTestWriter): joints root -> tip,
/// node "face" with mesh "face" of two triangle primitives and 4 targets each (POSITION on
/// all, NORMAL on the even ones, TANGENT on target 1), mesh weights and extras.targetNames,
/// and three animations that turn the tip (LINEAR) and animate the face's weights with STEP,
/// LINEAR and CUBICSPLINE. Returns false when the file cannot be written.
bool WriteMorphSource(const std::string& path)
{
  constexpr int targets = 4, vertices = 6;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_real_distribution<float> a(0, 1);
  GLTFTestWriter w;
  std::string primitives;
  for (int p = 0; p < 2; ++p)
  {
    std::vector<float> points, normals, tangents, weights;
    std::vector<std::uint16_t> joints;
    for (int v = 0; v < vertices; ++v)
    {
      const float n[3] = { u(rng), u(rng), 1.5f };
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c)
      {
        points.push_back(u(rng) + (c == 1 ? 1.f : 0.f));
        normals.push_back(n[c] / len);
      }
      const float tx = 0.3f * u(rng), ty = 0.3f * u(rng);
      const float tl = std::sqrt(1 + tx * tx + ty * ty);
      tangents.insert(tangents.end(), { 1 / tl, tx / tl, ty / tl, v % 2 ? 1.f : -1.f });
      const float t = a(rng);
      joints.insert(joints.end(), { 0, 1, 0, 0 });
      weights.insert(weights.end(), { 1 - t, t, 0, 0 });
    }
    std::string list;
    for (int k = 0; k < targets; ++k)
    {
      std::vector<float> dp, dn, dt;
      for (int i = 0; i < 3 * vertices; ++i)
      {
        dp.push_back(0.3f * u(rng));
        dn.push_back(0.2f * u(rng));
        dt.push_back(0.2f * u(rng));
      }
      std::string t =
        "{\"POSITION\": " + std::to_string(w.Add(dp, GLTF_FLOAT, "VEC3", false, true));
      if (k % 2 == 0)
      {
        t += ", \"NORMAL\": " + std::to_string(w.Add(dn, GLTF_FLOAT, "VEC3"));
      }
      if (k == 1)
      {
        t += ", \"TANGENT\": " + std::to_string(w.Add(dt, GLTF_FLOAT, "VEC3"));
      }
      list += (k ? ", " : "") + t + "}";
    }
    const std::vector<std::uint16_t> indices = { 0, 1, 2, 2, 3, 4, 4, 5, 0 };
    primitives += std::string(p ? ", " : "") + "{\"attributes\": {\"POSITION\": " +
      std::to_string(w.Add(points, GLTF_FLOAT, "VEC3", false, true)) +
      ", \"NORMAL\": " + std::to_string(w.Add(normals, GLTF_FLOAT, "VEC3")) +
      ", \"TANGENT\": " + std::to_string(w.Add(tangents, GLTF_FLOAT, "VEC4")) +
      ", \"JOINTS_0\": " + std::to_string(w.Add(joints, GLTF_UNSIGNED_SHORT, "VEC4")) +
      ", \"WEIGHTS_0\": " + std::to_string(w.Add(weights, GLTF_FLOAT, "VEC4")) +
      "}, \"indices\": " + std::to_string(w.Add(indices, GLTF_UNSIGNED_SHORT, "SCALAR")) +
      ", \"mode\": 4, \"targets\": [" + list + "]}";
  }
  w.Meshes = "{\"name\": \"face\", \"primitives\": [" + primitives +
    "], \"weights\": [0.25, 0, -0.5, 0.75], \"extras\": {\"targetNames\": [\"smile\", "
    "\"blink\", \"frown\", \"jaw\"]}}";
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
    1, //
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
    1 };
  w.Skins = "{\"joints\": [0, 1], \"inverseBindMatrices\": " +
    std::to_string(w.Add(ibm, GLTF_FLOAT, "MAT4")) + "}";
  w.Nodes = "{\"name\": \"root\", \"children\": [1]},\n"
            "{\"name\": \"tip\", \"translation\": [0, 1, 0]},\n"
            "{\"name\": \"face\", \"mesh\": 0, \"skin\": 0}";
  w.SceneNodes = "0, 2";
  const std::vector<float> times = { 0, 1, 2 };
  const float s1 = std::sin(0.35f), c1 = std::cos(0.35f), s2 = std::sin(0.8f), c2 = std::cos(0.8f);
  const std::vector<float> rotations = { 0, 0, 0, 1, 0, 0, s1, c1, 0, 0, s2, c2 };
  const int rin = w.Add(times, GLTF_FLOAT, "SCALAR", false, true);
  const int rout = w.Add(rotations, GLTF_FLOAT, "VEC4");
  const std::vector<float> weightTimes = { 0.25f, 1.0f, 1.5f, 2.0f };
  const int win = w.Add(weightTimes, GLTF_FLOAT, "SCALAR", false, true);
  std::string animations;
  for (const char* mode : { "STEP", "LINEAR", "CUBICSPLINE" })
  {
    const std::size_t perKey = std::string(mode) == "CUBICSPLINE" ? 3 : 1;
    std::vector<float> keys;
    for (std::size_t i = 0; i < perKey * weightTimes.size() * targets; ++i)
    {
      keys.push_back(1.5f * u(rng));
    }
    const int wout = w.Add(keys, GLTF_FLOAT, "SCALAR");
    animations += std::string(animations.empty() ? "" : ",\n") + "{\"name\": \"" + mode +
      "\", \"samplers\": [{\"input\": " + std::to_string(win) +
      ", \"output\": " + std::to_string(wout) + ", \"interpolation\": \"" + mode +
      "\"}, {\"input\": " + std::to_string(rin) + ", \"output\": " + std::to_string(rout) +
      ", \"interpolation\": \"LINEAR\"}], \"channels\": [{\"sampler\": 0, \"target\": "
      "{\"node\": 2, \"path\": \"weights\"}}, {\"sampler\": 1, \"target\": {\"node\": 1, "
      "\"path\": \"rotation\"}}]}";
  }
  w.Animations = animations;
  return w.Write(path);
}

/// A skinned, morphed character read by our reader, written by the writer and read back:
/// every morph array, the default weights, the target names and morph node, the weights
/// channels (keys, values) and the weights and skinned+morphed points at keys and between
/// them are those of the source; VTK's vtkGLTFReader morphs and skins the written file as
/// we do the source (LINEAR weights, off the keys); different target counts in one mesh and
/// a weights channel of the wrong count are errors that write nothing.
int CheckMorphTargets(const std::string& dir)
{
  // The hand-written source lies beside the validated folder (only the writer's files are in it).
  const std::string source = dir + "-morph-source.gltf";
  ARMATURE_CHECK(WriteMorphSource(source));
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(source.c_str());
  reader->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(reader->GetNumberOfClips() == 3);
  const std::string out = dir + "/morph.glb";
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshConnection(reader->GetOutputPort(0));
    writer->SetFileName(out.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  }
  vtkNew<vtkGLTFCharacterReader> back;
  errors->Observe(back);
  back->SetFileName(out.c_str());
  back->Update();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(back->GetNumberOfClips() == 3);

  // Every morph array, the default weights, the names and the morph node.
  const auto m0 = Leaves(reader->GetOutputDataObject(0));
  const auto m1 = Leaves(back->GetOutputDataObject(0));
  ARMATURE_CHECK(m0.size() == 2 && m1.size() == 2);
  int arrays = 0;
  for (std::size_t b = 0; b < 2; ++b)
  {
    for (int k = 0; k < 4; ++k)
    {
      for (const char* prefix : { "MorphPosition_", "MorphNormal_", "MorphTangent_" })
      {
        const std::string name = prefix + std::to_string(k);
        vtkDataArray* a = Array(m0[b], name.c_str());
        ARMATURE_CHECK(!a == !Array(m1[b], name.c_str()));
        if (a)
        {
          ARMATURE_CHECK(SameArray(a, Array(m1[b], name.c_str()), 0, name.c_str()));
          ++arrays;
        }
      }
    }
    vtkFieldData* f0 = m0[b]->GetFieldData();
    vtkFieldData* f1 = m1[b]->GetFieldData();
    ARMATURE_CHECK(
      SameArray(f0->GetArray("MorphWeights"), f1->GetArray("MorphWeights"), 0, "MorphWeights"));
    ARMATURE_CHECK(f1->GetArray("MorphWeights")->GetComponent(2, 0) == -0.5);
    for (const char* name : { "MorphTargetNames", "MorphNode" })
    {
      auto* s0 = vtkStringArray::SafeDownCast(f0->GetAbstractArray(name));
      auto* s1 = vtkStringArray::SafeDownCast(f1->GetAbstractArray(name));
      ARMATURE_CHECK(s0 && s1 && s0->GetNumberOfValues() == s1->GetNumberOfValues());
      for (vtkIdType i = 0; i < s0->GetNumberOfValues(); ++i)
      {
        ARMATURE_CHECK(s0->GetValue(i) == s1->GetValue(i));
      }
    }
  }
  ARMATURE_CHECK(arrays == 2 * (4 + 2 + 1));
  for (std::size_t b = 0; b < 2; ++b)
  {
    // The VEC4 tangents (the base of the TANGENT targets) are read and written too.
    vtkDataArray* t = Array(m0[b], "Tangents");
    ARMATURE_CHECK(t && t->GetNumberOfComponents() == 4);
    ARMATURE_CHECK(SameArray(t, Array(m1[b], "Tangents"), 1e-7, "Tangents"));
    ARMATURE_CHECK(SameArray(Array(m0[b], "Normals"), Array(m1[b], "Normals"), 1e-7, "Normals"));
  }

  // The clips' channels, keys and values (weights in glTF's CUBICSPLINE layout too).
  vtkFieldData* k0 = reader->GetSkeletonOutput()->GetFieldData();
  vtkFieldData* k1 = back->GetSkeletonOutput()->GetFieldData();
  for (const char* name : { "ClipChannels",
         "ClipChannelKeyOffsets",
         "ClipKeyTimes",
         "ClipKeyValues",
         "MorphNodeTargets" })
  {
    ARMATURE_CHECK(SameArray(k0->GetArray(name), k1->GetArray(name), 0, name));
  }
  auto* nodes = vtkStringArray::SafeDownCast(k1->GetAbstractArray("MorphNodes"));
  ARMATURE_CHECK(nodes && nodes->GetNumberOfValues() == 1 && nodes->GetValue(0) == "face");

  // The weights and the skinned, morphed points at keys and between them, every clip.
  vtkNew<vtkSkinningFilter> skin0, skin1;
  skin0->SetInputConnection(0, reader->GetOutputPort(0));
  skin0->SetSkeletonConnection(reader->GetOutputPort(1));
  skin1->SetInputConnection(0, back->GetOutputPort(0));
  skin1->SetSkeletonConnection(back->GetOutputPort(1));
  double worst = 0;
  for (int clip = 0; clip < 3; ++clip)
  {
    reader->SetActiveClip(clip);
    back->SetActiveClip(clip);
    for (const double t : { 0.0, 0.25, 0.4, 0.77, 1.0, 1.3, 1.5, 1.62, 1.99, 2.0 })
    {
      ARMATURE_CHECK(skin0->UpdateTimeStep(t) && skin1->UpdateTimeStep(t));
      ARMATURE_CHECK(errors->Errors.empty());
      vtkDataArray* w0 = reader->GetSkeletonOutput()->GetFieldData()->GetArray("MorphWeights_face");
      vtkDataArray* w1 = back->GetSkeletonOutput()->GetFieldData()->GetArray("MorphWeights_face");
      ARMATURE_CHECK(SameArray(w0, w1, 1e-6, "MorphWeights_face"));
      const auto p0 = Leaves(skin0->GetOutputDataObject(0));
      const auto p1 = Leaves(skin1->GetOutputDataObject(0));
      const double diagonal = Diagonal(p0);
      const double d = MaxDistance(p0, p1);
      if (d < 0 || !(d <= 1e-6 * diagonal))
      {
        std::cerr << "clip " << clip << " t = " << t << ": morphed points " << d << " apart\n";
        return EXIT_FAILURE;
      }
      worst = std::max(worst, d / diagonal);
    }
  }
  std::cout << out << ": skinned + morphed points within " << worst << " of the diagonal\n";

  // vtkGLTFReader (a fresh one per time: VTK 9.1 morphs its morphed points again on a second
  // update) on the written file against our skinning of the source, LINEAR weights.
  reader->SetActiveClip(1);
  for (const double t : { 0.37, 1.21, 1.83 })
  {
    vtkNew<vtkGLTFReader> vtkReader;
    vtkReader->SetFileName(out.c_str());
    vtkReader->ApplyDeformationsToGeometryOn();
    vtkReader->UpdateInformation();
    vtkReader->EnableAnimation(1);
    ARMATURE_CHECK(vtkReader->UpdateTimeStep(t) && skin0->UpdateTimeStep(t));
    const auto p0 = Leaves(skin0->GetOutputDataObject(0));
    const double diagonal = Diagonal(p0);
    const double d = MaxDistance(p0, Leaves(vtkReader->GetOutput()));
    std::cout << "vtkGLTFReader at t = " << t << ": " << d << " (diagonal " << diagonal << ")\n";
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
  }

  // A baked pose keeps the posed skeleton's MorphWeights_face as a LINEAR weights channel:
  // sampled at the keys of the LINEAR clip, it plays as the clip at keys and between them.
  {
    const std::string baked = dir + "/morph-baked.glb";
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshConnection(reader->GetOutputPort(0));
    writer->SetFileName(baked.c_str());
    writer->SetBake(vtkGLTFCharacterWriter::BAKE_ALWAYS);
    errors->Clear();
    ARMATURE_CHECK(writer->Write() == 1 && errors->Errors.empty());
    vtkNew<vtkGLTFCharacterReader> again;
    errors->Observe(again);
    again->SetFileName(baked.c_str());
    again->UpdateInformation();
    ARMATURE_CHECK(
      again->GetNumberOfClips() == 1 && again->GetClipNumberOfMorphWeightChannels(0) == 1);
    vtkNew<vtkSkinningFilter> skin2;
    skin2->SetInputConnection(0, again->GetOutputPort(0));
    skin2->SetSkeletonConnection(again->GetOutputPort(1));
    for (const double t : { 0.0, 0.1, 0.25, 0.6, 1.0, 1.3, 1.5, 1.8, 2.0 })
    {
      ARMATURE_CHECK(skin0->UpdateTimeStep(t) && skin2->UpdateTimeStep(t));
      ARMATURE_CHECK(errors->Errors.empty());
      ARMATURE_CHECK(
        SameArray(reader->GetSkeletonOutput()->GetFieldData()->GetArray("MorphWeights_face"),
          again->GetSkeletonOutput()->GetFieldData()->GetArray("MorphWeights_face"),
          1e-6,
          "baked MorphWeights_face"));
      const auto p0 = Leaves(skin0->GetOutputDataObject(0));
      const double d = MaxDistance(p0, Leaves(skin2->GetOutputDataObject(0)));
      ARMATURE_CHECK(d >= 0 && d <= 1e-6 * Diagonal(p0));
    }
  }

  // Tangent deltas without tangents: glTF morphs only the attributes a primitive has, so
  // they are left out (a warning) and the file stays valid.
  {
    vtkNew<vtkMultiBlockDataSet> mesh;
    mesh->DeepCopy(reader->GetOutputDataObject(0));
    for (vtkPolyData* pd : Leaves(mesh))
    {
      pd->GetPointData()->RemoveArray("Tangents");
    }
    const std::string noTangents = dir + "/morph-no-tangents.gltf";
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputConnection(0, reader->GetOutputPort(1));
    writer->SetMeshData(mesh);
    writer->SetFileName(noTangents.c_str());
    errors->Clear();
    ARMATURE_CHECK(writer->Write() == 1 && errors->Errors.empty());
    ARMATURE_CHECK(errors->Warnings.find("MorphTangent_1 is left out") != std::string::npos);
    vtkNew<vtkGLTFCharacterReader> again;
    again->SetFileName(noTangents.c_str());
    again->Update();
    const auto m2 = Leaves(again->GetOutputDataObject(0));
    ARMATURE_CHECK(m2.size() == 2 && !Array(m2[0], "MorphTangent_1") &&
      SameArray(Array(m0[0], "MorphNormal_2"), Array(m2[0], "MorphNormal_2"), 0, "normals"));
  }

  // Bad input: nothing is written.
  const std::string bad = dir + "/morph-bad.gltf";
  const auto writeBad = [&](vtkDataObject* mesh, vtkPolyData* skeleton)
  {
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(skeleton);
    writer->SetMeshData(mesh);
    writer->SetFileName(bad.c_str());
    errors->Clear();
    return writer->Write();
  };
  vtkNew<vtkPolyData> skeleton;
  skeleton->DeepCopy(reader->GetSkeletonOutput());
  {
    // Primitive 1 of "face" loses a target.
    vtkNew<vtkMultiBlockDataSet> mesh;
    mesh->DeepCopy(reader->GetOutputDataObject(0));
    auto fewer = Leaves(mesh)[1];
    vtkNew<vtkDoubleArray> three;
    three->SetName("MorphWeights");
    three->InsertNextValue(0.25);
    three->InsertNextValue(0);
    three->InsertNextValue(-0.5);
    fewer->GetFieldData()->AddArray(three);
    fewer->GetFieldData()->RemoveArray("MorphTargetNames");
    writeBad(mesh, skeleton);
    ARMATURE_CHECK(errors->HasError("has 3 morph targets but mesh block 0"));
    ARMATURE_CHECK(errors->HasError("every primitive of a mesh needs the same number"));
  }
  {
    // Primitive 1 of "face" with other default weights: a glTF mesh has one set.
    vtkNew<vtkMultiBlockDataSet> mesh;
    mesh->DeepCopy(reader->GetOutputDataObject(0));
    Leaves(mesh)[1]->GetFieldData()->GetArray("MorphWeights")->SetComponent(3, 0, 0.5);
    writeBad(mesh, skeleton);
    ARMATURE_CHECK(errors->HasError("has other default MorphWeights or another MorphNode"));
  }
  {
    // The skeleton says the face has 5 targets: its weights channels have 5 values a key.
    vtkNew<vtkPolyData> five;
    five->DeepCopy(skeleton);
    vtkFieldData* fd = five->GetFieldData();
    fd->GetArray("MorphNodeTargets")->SetComponent(0, 0, 5);
    vtkDataArray* channels = fd->GetArray("ClipChannels");
    vtkDataArray* offsets = fd->GetArray("ClipChannelKeyOffsets");
    vtkNew<vtkDoubleArray> values;
    values->SetName("ClipKeyValues");
    vtkDataArray* old = fd->GetArray("ClipKeyValues");
    vtkIdType at = 0;
    for (vtkIdType c = 0; c < channels->GetNumberOfTuples(); ++c)
    {
      const vtkIdType keys =
        static_cast<vtkIdType>(offsets->GetComponent(c + 1, 0) - offsets->GetComponent(c, 0));
      const int path = static_cast<int>(channels->GetComponent(c, 2));
      const vtkIdType per = channels->GetComponent(c, 3) == 2 ? 3 : 1;
      const vtkIdType n = per * keys * (path == 3 ? 4 : path == 1 ? 4 : 3);
      for (vtkIdType i = 0; i < n; ++i)
      {
        values->InsertNextValue(old->GetComponent(at + i, 0));
        if (path == 3 && i % 4 == 3)
        {
          values->InsertNextValue(0.5);
        }
      }
      at += n;
    }
    fd->AddArray(values);
    writeBad(reader->GetOutputDataObject(0), five);
    ARMATURE_CHECK(
      errors->HasError("has 5 weights per key but the mesh of morph node 'face' has 4"));
  }
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(bad));
  return EXIT_SUCCESS;
}

/// The JSON and BIN chunks of a .glb (empty when it is not one).
bool SplitGLB(const std::string& glb, std::string& json, std::string& bin)
{
  const auto u32 = [&glb](std::size_t at)
  {
    std::uint32_t v = 0;
    for (int b = 3; b >= 0; --b)
    {
      v = (v << 8) | static_cast<unsigned char>(glb[at + b]);
    }
    return static_cast<std::size_t>(v);
  };
  if (glb.size() < 20 || glb.compare(0, 4, "glTF") != 0 || u32(8) != glb.size())
  {
    return false;
  }
  const std::size_t jsonLength = u32(12);
  json = glb.substr(20, jsonLength);
  const std::size_t at = 20 + jsonLength;
  bin.clear();
  if (at + 8 <= glb.size())
  {
    bin = glb.substr(at + 8, u32(at));
    return at + 8 + bin.size() == glb.size();
  }
  return at == glb.size();
}

/// Streaming: the files the other checks wrote are byte for byte those the writer wrote
/// before it streamed (Testing/Data/WriterReference, written by the in-memory writer from the
/// same inputs); and a mesh of 150k vertices (its accessors several chunks each) written as
/// .glb, .gltf + .bin and embedded .gltf has one buffer: the .glb's BIN chunk, the .bin file
/// and the data URI decoded in one piece by VTK's base64 decoder are the same bytes, and the
/// JSON is the same but for the buffer's uri; our reader reads the points back.
int CheckStreaming(const std::string& dir)
{
  const std::string reference = std::string(ARMATURE_TEST_DATA_DIR) + "/WriterReference/";
  for (const char* file : { "SimpleSkin.glb",
         "SimpleSkin.gltf",
         "SimpleSkin-bin.gltf",
         "SimpleSkin-bin.bin",
         "forest.gltf",
         "morph.glb" })
  {
    const std::string expected = Slurp(reference + file);
    ARMATURE_CHECK(!expected.empty());
    if (Slurp(dir + "/" + file) != expected)
    {
      std::cerr << dir << "/" << file << " differs from " << reference << file << "\n";
      return EXIT_FAILURE;
    }
  }

  std::mt19937 rng(160);
  const Forest f = RandomForest(rng, 12, 3);
  vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f, false);
  const int n = 150000;
  vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, n, 12, 2, true);
  vtkNew<vtkCellArray> polygons;
  for (vtkIdType v = 0; v + 4 < n; v += 5)
  {
    // Quads and pentagons (fanned into 2 and 3 triangles) across the chunk boundaries.
    const vtkIdType p[5] = { v, v + 1, v + 2, v + 3, v + 4 };
    polygons->InsertNextCell(v % 2 ? 4 : 5, p);
  }
  mesh->SetVerts(nullptr);
  mesh->SetPolys(polygons);
  std::string bins[3], jsons[3];
  const char* suffixes[3] = { ".glb", "-bin.gltf", ".gltf" };
  for (int k = 0; k < 3; ++k)
  {
    const std::string out = dir + "/streamed" + suffixes[k];
    vtkNew<ErrorObserver> errors;
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(skeleton);
    writer->SetMeshData(mesh);
    writer->SetFileName(out.c_str());
    writer->SetEmbedBuffers(k != 1);
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    ARMATURE_CHECK(!vtksys::SystemTools::FileExists(out + ".armature-tmp"));
  }
  ARMATURE_CHECK(SplitGLB(Slurp(dir + "/streamed.glb"), jsons[0], bins[0]));
  bins[1] = Slurp(dir + "/streamed-bin.bin");
  jsons[1] = Slurp(dir + "/streamed-bin.gltf");
  jsons[2] = Slurp(dir + "/streamed.gltf");
  const std::string prefix = "\"uri\":\"data:application/octet-stream;base64,";
  const std::size_t uri = jsons[2].find(prefix);
  ARMATURE_CHECK(uri != std::string::npos);
  const std::size_t begin = uri + prefix.size();
  const std::size_t end = jsons[2].find('"', begin);
  ARMATURE_CHECK(end != std::string::npos);
  bins[2].assign((end - begin) / 4 * 3 + 3, '\0');
  const std::size_t decoded = vtkBase64Utilities::DecodeSafely(
    reinterpret_cast<const unsigned char*>(jsons[2].data() + begin),
    end - begin,
    reinterpret_cast<unsigned char*>(&bins[2][0]),
    bins[2].size());
  bins[2].resize(decoded);
  ARMATURE_CHECK(bins[0].size() > 6u * (1u << 20)); // several chunks of 1 MiB
  ARMATURE_CHECK(bins[0] == bins[1]);
  ARMATURE_CHECK(bins[0] == bins[2]);
  // The JSON: the same text but for the buffer's uri (and the .glb's padding spaces).
  while (!jsons[0].empty() && jsons[0].back() == ' ')
  {
    jsons[0].pop_back();
  }
  std::string withoutUri = jsons[2].substr(0, uri) + jsons[2].substr(end + 1);
  const std::string binUri = "\"uri\":\"streamed-bin.bin\"";
  std::string separate = jsons[1];
  const std::size_t at = separate.find(binUri);
  ARMATURE_CHECK(at != std::string::npos);
  separate.erase(at, binUri.size());
  ARMATURE_CHECK(separate == withoutUri);
  // The .glb has no uri at all: its buffer object is {"byteLength":N}; the others' uri
  // removal leaves a comma where it was.
  std::string glb = jsons[0];
  ARMATURE_CHECK(glb.find("\"uri\"") == std::string::npos);
  withoutUri.erase(std::remove(withoutUri.begin(), withoutUri.end(), ','), withoutUri.end());
  glb.erase(std::remove(glb.begin(), glb.end(), ','), glb.end());
  ARMATURE_CHECK(glb == withoutUri);

  vtkNew<vtkGLTFCharacterReader> back;
  back->SetFileName((dir + "/streamed.glb").c_str());
  back->NormalizeWeightsOff();
  back->Update();
  vtkPolyData* m = Leaves(back->GetMeshOutput()).at(0);
  ARMATURE_CHECK(m->GetNumberOfPoints() == n);
  ARMATURE_CHECK(
    SameArray(mesh->GetPoints()->GetData(), m->GetPoints()->GetData(), 1e-6, "points"));
  vtkIdType triangles = 0;
  for (vtkIdType c = 0; c < polygons->GetNumberOfCells(); ++c)
  {
    triangles += c % 2 ? 3 : 2;
  }
  ARMATURE_CHECK(m->GetNumberOfPolys() == triangles);
  // The last triangle of the last polygon fanned from its first point.
  vtkIdType size;
  const vtkIdType* ids;
  m->GetPolys()->GetCellAtId(triangles - 1, size, ids);
  const vtkIdType last = (polygons->GetNumberOfCells() - 1) * 5;
  ARMATURE_CHECK(size == 3 && ids[0] == last &&
    ids[2] == last + ((polygons->GetNumberOfCells() - 1) % 2 ? 3 : 4));
  for (const char* suffix : { ".glb", "-bin.gltf", "-bin.bin", ".gltf" })
  {
    // Too large to keep for the validator (run on the 150k-vertex file by hand: 0 errors).
    if (!std::getenv("ARMATURE_KEEP_STREAMED"))
    {
      vtksys::SystemTools::RemoveFile(dir + "/streamed" + suffix);
    }
  }
  return EXIT_SUCCESS;
}

} // namespace

int TestGLTFCharacterWriter(int argc, char* argv[])
{
  const std::string dir = FreshTestDirectory(argc, argv, "gltf-writer");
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
  ARMATURE_CHECK(CheckMorphTargets(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckStreaming(dir) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
