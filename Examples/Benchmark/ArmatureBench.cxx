// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Skinning and forward-kinematics benchmark (GitHub issue 6).
//
// On generated meshes (a tube of rings bent by a chain of 64 joints, float points and normals,
// glTF-style uint16 JOINTS_n / float WEIGHTS_n with 4 or 8 influences):
//  - ours: vtkSkinningFilter::UpdateTimeStep with an animated skeleton (vtkSkeletonBuilder ->
//    vtkKeyframeAnimation), a new time each step, vertices per second of the best step;
//  - ours dqs: the same pipeline with Method DUAL_QUATERNION (JSON "dqs" rows, with the linear
//    figure beside it);
//  - kernel: the bare SkinningJob over the same arrays with vtkSMPTools, as the filter runs it
//    (with the points' bounds, so under the precision rule); kernel f64: the same job held to
//    the double-precision blend (AllowSinglePrecision off), interleaved with it;
//  - vtk: vtkWeightedTransformFilter on the same mesh set up as VTK's glTF reader does (one
//    vtkTransform per joint, a "joints_0" unsigned short TransformIndexArray and a "weights_0"
//    float WeightArray with 4 or 8 components, active normals), best of a few updates;
//  - memcpy: the memory traffic of a plain memcpy of 256 MB (bytes read + bytes written per
//    second, best of 5), divided by the bytes one vertex reads and writes (72 for 4 influences:
//    24 in + 24 out for points and normals, 8 for the indices, 16 for the weights).
// Then forward kinematics (LocalToWorldJob + SkinningPaletteJob) of random 100- and 1000-joint
// skeletons (median of many runs), and the cost of one time step through the pipeline on 1M
// vertices against the bare kernel, measured interleaved step by step. And the time and peak
// memory of writing a 1M-vertex character with a 10 s clip at 60 fps as .glb (issue 16).
//
// Then morph + skin (JSON "morph"): a glTF file written here (GLTFTestWriter, external buffer)
// of N vertices (1M; --vertices N) with 16 POSITION morph targets of which 4 have a non-zero
// weight, float points and normals, skinned to two joints; ours is vtkGLTFCharacterReader ->
// vtkSkinningFilter::UpdateTimeStep (best step), against the memcpy bound for the bytes it reads
// and writes per vertex (120: base point 12 + 4 deltas 48 + normal 12 + joints 8 + weights 16
// read, point 12 + normal 12 written; the morphed point is skinned in place while in cache) and
// against VTK 9.1's vtkGLTFReader (ApplyDeformationsToGeometry) on the same file, best of a few
// UpdateTimeStep calls.
//
// Then crowds (JSON "characters", issue 20): a vtkMultiBlockDataSet of C characters of V
// vertices each (1000 x 2000 and 4000 x 500; --quick 250 x 2000 and 1000 x 500; --vertices N:
// 20 and 80 characters of N in all), every block a shallow copy of one tube mesh (the bind pose
// and influences shared, as a crowd of one model is), each posed on its own, in two forms:
// "time", one animated skeleton and a PoseTimeOffset per block (vtkSkinningFilter samples the
// clip per block), best UpdateTimeStep; "skeletons", a composite of C skeletons each given a new
// PoseLocal before the step (not timed), best Update. Against one mesh of C x V vertices
// through the same pipeline in the same run (single_mesh_mvps).
//
// Usage: armature-bench [--quick] [--json] [--vertices N] [--threads N]
//   --quick       100k and 1M vertices only, fewer repeats (well under a minute)
//   --json        one JSON object on stdout instead of the tables
//   --vertices N  one mesh size N for the skinning rows and the pipeline (smoke tests)
//   --threads N   vtkSMPTools::Initialize(N): N threads for every row (1: single-threaded)
#include "AnimationClip.h"
#include "BlendingJob.h"
#include "CrowdPoseJob.h"
#include "LocalToWorldJob.h"
#include "Skeleton.h"
#include "SkinningJob.h"
#include "SkinningPaletteJob.h"

#include "GLTFTestWriter.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkGLTFReader.h"
#include "vtkKeyframeAnimation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkUnsignedShortArray.h"
#include "vtkWeightedTransformFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Min(const std::vector<double>& v)
{
  return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}

// ---------------------------------------------------------------------------------------------
// memcpy

struct MemcpyResult
{
  double TrafficBytesPerSecond = 0; ///< read + written
  double TwoThreadTrafficBytesPerSecond = 0;
};

MemcpyResult MeasureMemcpy(int repeats)
{
  const std::size_t bytes = std::size_t(256) << 20;
  std::unique_ptr<char[]> src(new char[bytes]);
  std::unique_ptr<char[]> dst(new char[bytes]);
  std::memset(src.get(), 1, bytes);
  std::memset(dst.get(), 2, bytes);
  MemcpyResult r;
  double best = 1e30;
  for (int i = 0; i < repeats; ++i)
  {
    const auto t0 = Clock::now();
    std::memcpy(dst.get(), src.get(), bytes);
    const auto t1 = Clock::now();
    best = std::min(best, Seconds(t0, t1));
  }
  r.TrafficBytesPerSecond = 2.0 * static_cast<double>(bytes) / best;
  // For context only: two halves copied by the SMP backend at once.
  best = 1e30;
  for (int i = 0; i < repeats; ++i)
  {
    const auto t0 = Clock::now();
    vtkSMPTools::For(0,
      2,
      1,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType h = b; h < e; ++h)
        {
          std::memcpy(dst.get() + h * (bytes / 2), src.get() + h * (bytes / 2), bytes / 2);
        }
      });
    const auto t1 = Clock::now();
    best = std::min(best, Seconds(t0, t1));
  }
  r.TwoThreadTrafficBytesPerSecond = 2.0 * static_cast<double>(bytes) / best;
  return r;
}

// ---------------------------------------------------------------------------------------------
// The generated character: a tube along z bent by a chain of joints one unit apart.

constexpr int ChainJoints = 64;
constexpr int RingVertices = 256;

struct Influence
{
  std::uint16_t Joint[8];
  float Weight[8];
};

// Joint weights of a vertex at height t: the k nearest joints along the chain, smooth falloff,
// normalised; joints past the ends get weight 0 and index 0.
Influence Weigh(double t, int k)
{
  Influence r{};
  const int first = static_cast<int>(std::floor(t)) - (k / 2 - 1);
  double sum = 0;
  double w[8];
  for (int i = 0; i < k; ++i)
  {
    const int j = first + i;
    const double d = std::abs(t - j) / (k / 2.0);
    w[i] = (j < 0 || j >= ChainJoints || d >= 1) ? 0.0 : (1 - d) * (1 - d);
    sum += w[i];
  }
  for (int i = 0; i < k; ++i)
  {
    const int j = first + i;
    r.Joint[i] = static_cast<std::uint16_t>(w[i] > 0 ? j : 0);
    r.Weight[i] = static_cast<float>(w[i] / sum);
  }
  return r;
}

struct Mesh
{
  vtkIdType Vertices = 0;
  int Influences = 4;
  vtkSmartPointer<vtkPolyData> Ours; ///< points, Normals, JOINTS_0/WEIGHTS_0 (and _1)
  vtkSmartPointer<vtkPolyData> Vtk;  ///< the same points and normals, joints_0/weights_0
};

Mesh MakeMesh(vtkIdType n, int k)
{
  Mesh m;
  m.Vertices = n;
  m.Influences = k;
  vtkNew<vtkFloatArray> points;
  points->SetNumberOfComponents(3);
  points->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  const int sets = k / 4;
  vtkSmartPointer<vtkUnsignedShortArray> joints[2];
  vtkSmartPointer<vtkFloatArray> weights[2];
  for (int s = 0; s < sets; ++s)
  {
    joints[s] = vtkSmartPointer<vtkUnsignedShortArray>::New();
    joints[s]->SetName(("JOINTS_" + std::to_string(s)).c_str());
    joints[s]->SetNumberOfComponents(4);
    joints[s]->SetNumberOfTuples(n);
    weights[s] = vtkSmartPointer<vtkFloatArray>::New();
    weights[s]->SetName(("WEIGHTS_" + std::to_string(s)).c_str());
    weights[s]->SetNumberOfComponents(4);
    weights[s]->SetNumberOfTuples(n);
  }
  vtkNew<vtkUnsignedShortArray> vtkJoints;
  vtkNew<vtkFloatArray> vtkWeights;
  if (sets > 1)
  {
    vtkJoints->SetNumberOfComponents(k);
    vtkJoints->SetNumberOfTuples(n);
    vtkWeights->SetNumberOfComponents(k);
    vtkWeights->SetNumberOfTuples(n);
  }
  const vtkIdType rings = (n + RingVertices - 1) / RingVertices;
  float* p = points->GetPointer(0);
  float* q = normals->GetPointer(0);
  vtkSMPTools::For(0,
    n,
    4096,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const double a =
          2 * 3.14159265358979 * static_cast<double>(v % RingVertices) / RingVertices;
        const vtkIdType ring = v / RingVertices;
        const double t =
          (static_cast<double>(ring) + 0.5) / static_cast<double>(rings) * (ChainJoints - 1);
        p[3 * v] = static_cast<float>(std::cos(a));
        p[3 * v + 1] = static_cast<float>(std::sin(a));
        p[3 * v + 2] = static_cast<float>(t);
        q[3 * v] = static_cast<float>(std::cos(a));
        q[3 * v + 1] = static_cast<float>(std::sin(a));
        q[3 * v + 2] = 0.0f;
        const Influence inf = Weigh(t, k);
        for (int s = 0; s < sets; ++s)
        {
          std::uint16_t* j = joints[s]->GetPointer(4 * v);
          float* w = weights[s]->GetPointer(4 * v);
          for (int c = 0; c < 4; ++c)
          {
            // Set 0 takes the nearest 4 joints, set 1 the outer ones (glTF orders freely).
            const int i = sets == 1 ? c : (s == 0 ? 2 + c : (c < 2 ? c : 4 + c));
            j[c] = inf.Joint[i];
            w[c] = inf.Weight[i];
          }
          if (sets > 1)
          {
            std::copy(j, j + 4, vtkJoints->GetPointer(k * v + 4 * s));
            std::copy(w, w + 4, vtkWeights->GetPointer(k * v + 4 * s));
          }
        }
      }
    });
  vtkNew<vtkPoints> pts;
  pts->SetData(points);
  m.Ours = vtkSmartPointer<vtkPolyData>::New();
  m.Ours->SetPoints(pts);
  m.Ours->GetPointData()->SetNormals(normals);
  for (int s = 0; s < sets; ++s)
  {
    m.Ours->GetPointData()->AddArray(joints[s]);
    m.Ours->GetPointData()->AddArray(weights[s]);
  }
  // VTK's input: the same point and normal arrays; with 4 influences the same index and
  // weight memory under the names the glTF reader uses.
  m.Vtk = vtkSmartPointer<vtkPolyData>::New();
  m.Vtk->SetPoints(pts);
  m.Vtk->GetPointData()->SetNormals(normals);
  if (sets == 1)
  {
    vtkJoints->SetNumberOfComponents(4);
    vtkJoints->SetArray(joints[0]->GetPointer(0), 4 * n, 1);
    vtkWeights->SetNumberOfComponents(4);
    vtkWeights->SetArray(weights[0]->GetPointer(0), 4 * n, 1);
  }
  vtkJoints->SetName("joints_0");
  vtkWeights->SetName("weights_0");
  m.Vtk->GetPointData()->AddArray(vtkJoints);
  m.Vtk->GetPointData()->AddArray(vtkWeights);
  return m;
}

// The chain as a builder (rest pose) and its animation: every joint bends about x and y.
vtkSmartPointer<vtkSkeletonBuilder> MakeChain()
{
  auto b = vtkSmartPointer<vtkSkeletonBuilder>::New();
  for (int j = 0; j < ChainJoints; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    const std::string parent = "j" + std::to_string(j - 1);
    b->AddJoint(name.c_str(), j == 0 ? nullptr : parent.c_str(), 0, 0, j == 0 ? 0.0 : 1.0);
  }
  return b;
}

vtkSmartPointer<vtkKeyframeAnimation> MakeAnimation()
{
  auto a = vtkSmartPointer<vtkKeyframeAnimation>::New();
  for (int j = 0; j < ChainJoints; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    const double s = std::sin(0.3 * j);
    a->AddRotationKey(name.c_str(), 0.0, 0.0, 1, 0, 0);
    a->AddRotationKey(name.c_str(), 0.5, 6.0 * s, 1, 0.3, 0);
    a->AddRotationKey(name.c_str(), 1.0, -4.0, 0.2, 1, 0);
  }
  return a;
}

// The chain posed at `phase` in the core (for the bare kernel and VTK's transforms).
armature::Skeleton PosedChain(double phase)
{
  armature::Skeleton s;
  for (int j = 0; j < ChainJoints; ++j)
  {
    s.Names.push_back("j" + std::to_string(j));
    s.Parents.push_back(j - 1);
    armature::Mat4 rest(1.0);
    rest[3][2] = j == 0 ? 0.0 : 1.0;
    s.RestLocal.push_back(rest);
    const double angle = 0.1 * std::sin(phase + 0.3 * j);
    armature::Mat4 r(1.0);
    r[1][1] = std::cos(angle);
    r[1][2] = std::sin(angle);
    r[2][1] = -std::sin(angle);
    r[2][2] = std::cos(angle);
    s.PoseLocal.push_back(rest * r);
  }
  const std::string e = s.Finalize();
  if (!e.empty())
  {
    std::fprintf(stderr, "skeleton: %s\n", e.c_str());
    std::exit(1);
  }
  return s;
}

// The bare kernel over the mesh's arrays, split by vtkSMPTools as the filter splits it.
struct BareKernel
{
  std::vector<armature::InfluenceSet> Sets;
  std::vector<float> PointsOut, NormalsOut;
  armature::Skeleton Pose; // owns the palette the job spans
  armature::PreparedPalette Prepared;
  double Bounds[6];
  armature::SkinningJob Job;

  // allowSingle false: always the double-precision blend (SkinningJob::AllowSinglePrecision).
  BareKernel(const Mesh& m, armature::Skeleton pose, bool allowSingle = true)
    : Pose(std::move(pose))
  {
    Job.AllowSinglePrecision = allowSingle;
    vtkPointData* pd = m.Ours->GetPointData();
    for (int set = 0; set < m.Influences / 4; ++set)
    {
      vtkDataArray* j = pd->GetArray(("JOINTS_" + std::to_string(set)).c_str());
      vtkDataArray* w = pd->GetArray(("WEIGHTS_" + std::to_string(set)).c_str());
      armature::InfluenceSet s;
      s.JointType = armature::ScalarType::UInt16;
      s.WeightType = armature::ScalarType::Float32;
      s.Components = 4;
      s.Joints = armature::RawBytes(
        j->GetVoidPointer(0), static_cast<std::size_t>(j->GetNumberOfValues()), s.JointType);
      s.Weights = armature::RawBytes(
        w->GetVoidPointer(0), static_cast<std::size_t>(w->GetNumberOfValues()), s.WeightType);
      Sets.push_back(s);
    }
    PointsOut.assign(3 * static_cast<std::size_t>(m.Vertices), 0.0f);
    NormalsOut.assign(3 * static_cast<std::size_t>(m.Vertices), 0.0f);
    Job.NumberOfVertices = static_cast<std::size_t>(m.Vertices);
    Job.Palette = Pose.Palette;
    Job.Influences = Sets;
    const std::size_t values = 3 * static_cast<std::size_t>(m.Vertices);
    Job.Points.In = armature::RawBytes(
      m.Ours->GetPoints()->GetData()->GetVoidPointer(0), values, armature::ScalarType::Float32);
    Job.Points.Out = armature::AsWritableBytes(armature::Span<float>(PointsOut));
    Job.Normals.In = armature::RawBytes(
      pd->GetNormals()->GetVoidPointer(0), values, armature::ScalarType::Float32);
    Job.Normals.Out = armature::AsWritableBytes(armature::Span<float>(NormalsOut));
    m.Ours->GetPoints()->GetBounds(Bounds);
    Job.PointBounds = armature::Span<const double>(Bounds, 6);
    // As the filter does once per time step: validate, then lay out the palette.
    const std::string error = Job.Validate();
    if (!error.empty())
    {
      std::fprintf(stderr, "skinning job: %s\n", error.c_str());
      std::exit(1);
    }
    Job.PreparePalette(Prepared);
  }

  double Run() const
  {
    const auto t0 = Clock::now();
    const armature::SkinningJob& job = this->Job;
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(job.NumberOfVertices),
      2048,
      [&job](vtkIdType b, vtkIdType e)
      { job.Run(static_cast<std::size_t>(b), static_cast<std::size_t>(e)); });
    return Seconds(t0, Clock::now());
  }
};

struct Pipeline
{
  vtkSmartPointer<vtkSkeletonBuilder> Chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> Animation = MakeAnimation();
  vtkNew<vtkSkinningFilter> Skinning;
  int Step = 0;

  explicit Pipeline(vtkPolyData* mesh, int method = vtkSkinningFilter::LINEAR)
  {
    this->Skinning->SetMethod(method);
    this->Animation->SetInputConnection(this->Chain->GetOutputPort());
    this->Skinning->SetInputData(mesh);
    this->Skinning->SetSkeletonConnection(this->Animation->GetOutputPort());
    this->Skinning->UpdateTimeStep(0.0); // validation of the influences, first allocation
    auto* out = vtkPointSet::SafeDownCast(this->Skinning->GetOutputDataObject(0));
    if (!out || out->GetNumberOfPoints() != mesh->GetNumberOfPoints())
    {
      std::fprintf(stderr, "armature-bench: the skinning filter failed\n");
      std::exit(1);
    }
  }

  // One new time step; seconds.
  double Update()
  {
    const double t = 0.013 + 0.987 * std::fmod(0.0731 * ++this->Step, 1.0);
    const auto t0 = Clock::now();
    this->Skinning->UpdateTimeStep(t);
    return Seconds(t0, Clock::now());
  }
};

struct LbsRow
{
  vtkIdType Vertices = 0;
  int Influences = 0;
  double Ours = 0, Kernel = 0, Vtk = 0, Memcpy = 0; // M vertices / s
  double KernelDouble = 0;   // the bare kernel held to the double-precision blend, M vertices / s
  double DualQuaternion = 0; // ours with Method DUAL_QUATERNION, M vertices / s
  double VtkDifference = 0;  // max |ours - vtk| over the points
};

double BytesPerVertex(int influences)
{
  // points + normals in and out (float), uint16 indices and float weights.
  return 4.0 * 3 * 4 + influences * (2.0 + 4.0);
}

LbsRow MeasureLbs(vtkIdType n, int k, int steps, int vtkRuns, const MemcpyResult& memcpyRate)
{
  LbsRow row;
  row.Vertices = n;
  row.Influences = k;
  row.Memcpy = memcpyRate.TrafficBytesPerSecond / BytesPerVertex(k) / 1e6;
  const Mesh mesh = MakeMesh(n, k);
  const armature::Skeleton pose = PosedChain(0.7);

  // Ours through the pipeline, and the bare kernel, interleaved.
  Pipeline pipeline(mesh.Ours);
  BareKernel kernel(mesh, pose);
  BareKernel kernelDouble(mesh, pose, false);
  kernel.Run();
  kernelDouble.Run();
  std::vector<double> ours, bare, bareDouble;
  for (int i = 0; i < steps; ++i)
  {
    ours.push_back(pipeline.Update());
    bare.push_back(kernel.Run());
    bareDouble.push_back(kernelDouble.Run());
  }
  row.Ours = static_cast<double>(n) / Min(ours) / 1e6;
  row.Kernel = static_cast<double>(n) / Min(bare) / 1e6;
  row.KernelDouble = static_cast<double>(n) / Min(bareDouble) / 1e6;

  // Dual-quaternion skinning through the same pipeline (issue 10).
  {
    Pipeline dqs(mesh.Ours, vtkSkinningFilter::DUAL_QUATERNION);
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(steps));
    for (int i = 0; i < steps; ++i)
    {
      times.push_back(dqs.Update());
    }
    row.DualQuaternion = static_cast<double>(n) / Min(times) / 1e6;
  }

  // VTK, with the same pose as the bare kernel.
  vtkNew<vtkWeightedTransformFilter> vtk;
  vtk->SetInputData(mesh.Vtk);
  vtk->SetNumberOfTransforms(ChainJoints);
  std::vector<vtkSmartPointer<vtkTransform>> transforms;
  for (int j = 0; j < ChainJoints; ++j)
  {
    auto t = vtkSmartPointer<vtkTransform>::New();
    double m[16];
    armature::ToRowMajor(pose.Skinning[j], m);
    t->SetMatrix(m);
    vtk->SetTransform(t, j);
    transforms.push_back(t);
  }
  vtk->SetTransformIndexArray("joints_0");
  vtk->SetWeightArray("weights_0");
  std::vector<double> times;
  for (int i = 0; i < vtkRuns; ++i)
  {
    vtk->Modified();
    const auto t0 = Clock::now();
    vtk->Update();
    times.push_back(Seconds(t0, Clock::now()));
  }
  row.Vtk = static_cast<double>(n) / Min(times) / 1e6;
  vtkPoints* vtkOut = vtk->GetOutput()->GetPoints();
  if (!vtkOut || vtkOut->GetNumberOfPoints() != n)
  {
    std::fprintf(stderr, "armature-bench: vtkWeightedTransformFilter failed\n");
    std::exit(1);
  }
  for (vtkIdType v = 0; v < n; v += std::max<vtkIdType>(1, n / 10000))
  {
    double a[3];
    vtkOut->GetPoint(v, a);
    for (int c = 0; c < 3; ++c)
    {
      row.VtkDifference = std::max(
        row.VtkDifference, std::abs(a[c] - static_cast<double>(kernel.PointsOut[3 * v + c])));
    }
  }
  return row;
}

// ---------------------------------------------------------------------------------------------
// Forward kinematics

struct FkRow
{
  int Joints = 0;
  double Median = 0, Best = 0; // microseconds
};

FkRow MeasureFk(int joints, int runs, std::mt19937& rng)
{
  armature::Skeleton s;
  std::uniform_real_distribution<double> u(-1, 1);
  auto randomTrs = [&]()
  {
    const armature::Vec3 axis = glm::normalize(armature::Vec3(u(rng), u(rng), u(rng)) + 1e-9);
    const armature::Quat q = glm::angleAxis(3.0 * u(rng), axis);
    return armature::ComposeTRS(armature::Vec3(u(rng), u(rng), u(rng)),
      q,
      armature::Vec3(1 + 0.2 * u(rng), 1 + 0.2 * u(rng), 1 + 0.2 * u(rng)));
  };
  // Random forest with a few roots; joints in shuffled order (parents need not come first).
  std::vector<int> perm(joints);
  for (int j = 0; j < joints; ++j)
  {
    perm[j] = j;
  }
  std::shuffle(perm.begin(), perm.end(), rng);
  s.Names.resize(joints);
  s.Parents.resize(joints);
  s.RestLocal.resize(joints);
  s.PoseLocal.resize(joints);
  for (int t = 0; t < joints; ++t)
  {
    const int j = perm[t];
    s.Names[j] = "joint_" + std::to_string(t);
    s.Parents[j] = t < 3 ? -1 : perm[std::uniform_int_distribution<int>(0, t - 1)(rng)];
    s.RestLocal[j] = randomTrs();
    s.PoseLocal[j] = randomTrs();
  }
  if (!s.Finalize().empty())
  {
    std::fprintf(stderr, "FK skeleton failed\n");
    std::exit(1);
  }
  const armature::LocalToWorldJob fk{ s.Parents, s.Order, s.PoseLocal, s.PoseWorld };
  const armature::SkinningPaletteJob palette{ s.PoseWorld, s.InverseBind, s.Skinning, s.Palette };
  std::vector<double> times;
  for (int i = 0; i < runs; ++i)
  {
    const auto t0 = Clock::now();
    if (!fk.Run() || !palette.Run())
    {
      std::fprintf(
        stderr, "FK jobs failed: %s%s\n", fk.Validate().c_str(), palette.Validate().c_str());
      std::exit(1);
    }
    times.push_back(Seconds(t0, Clock::now()) * 1e6);
  }
  FkRow row;
  row.Joints = joints;
  row.Median = Median(times);
  row.Best = Min(times);
  return row;
}

// Posing a crowd on one thread (issue 20): the 64-joint chain with a clip of 3 rotation keys
// per joint, at `characters` times, ns per joint and character: each character alone
// (ClipSampler::Sample, LocalToWorldJob, SkinningPaletteJob) and CrowdPoseJob on each kernel
// its lanes have (the same bits: Core.CrowdPose.EveryKernelMatches...); best of `runs`.
struct CrowdPoseRow
{
  int Joints = 0;
  int Characters = 0;
  double Alone = 0;
  std::vector<std::pair<armature::SkinningKernel, double>> Lanes;
};

CrowdPoseRow MeasureCrowdPose(int characters, int runs)
{
  armature::Skeleton s = PosedChain(0.0);
  armature::AnimationClip clip;
  for (int j = 0; j < ChainJoints; ++j)
  {
    armature::AnimationChannel ch;
    ch.Joint = j;
    ch.Path = armature::TrackPath::Rotation;
    ch.Times = { 0.0, 0.5, 1.0 };
    const double sj = std::sin(0.3 * j);
    for (const double degrees : { 0.0, 6.0 * sj, -4.0 })
    {
      const double h = degrees * 3.14159265358979323846 / 360.0;
      ch.Values.insert(ch.Values.end(), { std::sin(h), 0.0, 0.0, std::cos(h) });
    }
    clip.Channels.push_back(ch);
  }
  armature::ClipSampler sampler;
  if (!s.Finalize().empty() || !sampler.Prepare(clip, s.RestLocal).empty())
  {
    std::fprintf(stderr, "armature-bench: the crowd pose rig failed\n");
    std::exit(1);
  }
  const std::size_t joints = s.size();
  std::vector<double> times(static_cast<std::size_t>(characters));
  for (std::size_t b = 0; b < times.size(); ++b)
  {
    times[b] = 0.618 * static_cast<double>(b) - std::floor(0.618 * static_cast<double>(b));
  }
  std::vector<armature::Affine34<double>> palettes(times.size() * joints);
  std::vector<armature::Mat4> local(joints), world(joints);
  auto best = [runs](auto&& step)
  {
    double t = 1e30;
    for (int r = 0; r < runs; ++r)
    {
      const auto t0 = Clock::now();
      step();
      t = std::min(t, Seconds(t0, Clock::now()));
    }
    return t;
  };
  const double perJoint = 1e9 / (static_cast<double>(joints) * static_cast<double>(characters));
  CrowdPoseRow row;
  row.Joints = static_cast<int>(joints);
  row.Characters = characters;
  row.Alone = perJoint *
    best(
      [&]()
      {
        for (std::size_t b = 0; b < times.size(); ++b)
        {
          sampler.Sample(times[b], local);
          armature::LocalToWorldJob{ s.Parents, s.Order, local, world }.Run();
          armature::SkinningPaletteJob{ world,
            s.InverseBind,
            {},
            armature::Span<armature::Affine34<double>>(palettes.data() + b * joints, joints) }
            .Run();
        }
      });
  for (armature::SkinningKernel k : { armature::SkinningKernel::Reference,
         armature::SkinningKernel::AVX2,
         armature::SkinningKernel::AVX512 })
  {
    if (!armature::IsSkinningKernelAvailable(k))
    {
      continue;
    }
    const armature::CrowdPoseJob job{ &s, &sampler, times, {}, palettes, k };
    std::vector<double> scratch(job.ScratchSize());
    row.Lanes.emplace_back(k, perJoint * best([&]() { job.Run(0, times.size(), scratch); }));
  }
  return row;
}

// ---------------------------------------------------------------------------------------------
// Animation layers

struct BlendRow
{
  int Joints = 0, Layers = 0;
  double Median = 0, Best = 0; // microseconds per blend
};

// BlendingJob on `joints` joints x `layers` layers, every layer masked, the last additive.
BlendRow MeasureBlend(int joints, int layers, int runs, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  const std::size_t n = static_cast<std::size_t>(joints);
  std::vector<std::vector<armature::JointTransform>> poses(static_cast<std::size_t>(layers)),
    rests(static_cast<std::size_t>(layers));
  std::vector<std::vector<double>> masks(static_cast<std::size_t>(layers));
  std::vector<armature::BlendLayer> views(static_cast<std::size_t>(layers));
  for (std::size_t l = 0; l < views.size(); ++l)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      armature::JointTransform t;
      t.Translation = armature::Vec3(u(rng), u(rng), u(rng));
      t.Rotation = glm::normalize(armature::Quat(u(rng), u(rng), u(rng), u(rng)));
      t.Scale = armature::Vec3(1 + 0.1 * u(rng));
      poses[l].push_back(t);
      t.Rotation = glm::normalize(armature::Quat(u(rng), u(rng), u(rng), u(rng)));
      rests[l].push_back(t);
      masks[l].push_back(unit(rng));
    }
    views[l].Pose = poses[l];
    views[l].Rest = rests[l];
    views[l].Mask = masks[l];
    views[l].Weight = 0.25 + 0.5 * unit(rng);
    views[l].Additive = l + 1 == views.size();
  }
  std::vector<armature::JointTransform> out(n);
  armature::BlendingJob job;
  job.Layers = views;
  job.Rest = rests[0];
  job.Output = out;
  constexpr int batch = 100; // blends per timed sample: one takes about a microsecond
  std::vector<double> times;
  for (int i = 0; i < runs; ++i)
  {
    const auto t0 = Clock::now();
    for (int b = 0; b < batch; ++b)
    {
      if (!job.Run())
      {
        std::fprintf(stderr, "blend job failed: %s\n", job.Validate().c_str());
        std::exit(1);
      }
    }
    times.push_back(Seconds(t0, Clock::now()) * 1e6 / batch);
  }
  BlendRow row;
  row.Joints = joints;
  row.Layers = layers;
  row.Median = Median(times);
  row.Best = Min(times);
  return row;
}

// ---------------------------------------------------------------------------------------------
// Crowds (issue 20): many small characters in one composite, each with its own pose

struct CrowdRow
{
  const char* Form = ""; // "time": one skeleton, PoseTimeOffset per block; "skeletons": one each
  int Characters = 0;
  vtkIdType VerticesEach = 0;
  double Ours = 0;       // M vertices / s over the whole crowd, best step
  double SingleMesh = 0; // one mesh of Characters x VerticesEach vertices, same run
};

// Best step of vtkSkinningFilter::UpdateTimeStep on one mesh of `n` vertices (4 influences).
double SingleMeshRate(vtkIdType n, int steps)
{
  const Mesh mesh = MakeMesh(n, 4);
  Pipeline p(mesh.Ours);
  double best = 1e30;
  for (int s = 0; s < steps; ++s)
  {
    best = std::min(best, p.Update());
  }
  return static_cast<double>(n) / best / 1e6;
}

// One character mesh shared by every block (a shallow copy each: the bind pose and influence
// arrays are shared, as a crowd of one model is), in a vtkMultiBlockDataSet.
vtkSmartPointer<vtkMultiBlockDataSet> MakeCrowd(vtkPolyData* character, int characters, bool timed)
{
  auto crowd = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  crowd->SetNumberOfBlocks(static_cast<unsigned int>(characters));
  for (int c = 0; c < characters; ++c)
  {
    vtkNew<vtkPolyData> block;
    block->ShallowCopy(character);
    if (timed)
    {
      vtkNew<vtkDoubleArray> offset;
      offset->SetName(vtkSkinningFilter::GetPoseTimeOffsetArrayName());
      offset->InsertNextValue(0.618 * c - std::floor(0.618 * c) - 0.5);
      block->GetFieldData()->AddArray(offset);
    }
    crowd->SetBlock(static_cast<unsigned int>(c), block);
  }
  return crowd;
}

// One skeleton with its clip, each character at its own phase (PoseTimeOffset): best step of
// UpdateTimeStep, M vertices / s.
double CrowdByTimeRate(int characters, vtkIdType each, int steps)
{
  const Mesh character = MakeMesh(each, 4);
  vtkSmartPointer<vtkMultiBlockDataSet> crowd = MakeCrowd(character.Ours, characters, true);
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> animation = MakeAnimation();
  animation->SetInputConnection(chain->GetOutputPort());
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(crowd);
  skinning->SetSkeletonConnection(animation->GetOutputPort());
  skinning->UpdateTimeStep(0.0);
  double best = 1e30;
  for (int s = 1; s <= steps; ++s)
  {
    const double t = 0.013 + 0.987 * std::fmod(0.0731 * s, 1.0);
    const auto t0 = Clock::now();
    skinning->UpdateTimeStep(t);
    best = std::min(best, Seconds(t0, Clock::now()));
  }
  return static_cast<double>(characters) * static_cast<double>(each) / best / 1e6;
}

// A composite of skeletons, one per character (a simulation's pedestrians): before each step
// every skeleton gets a new PoseLocal (untimed: the simulation's work), then the skinning
// filter's Update is timed, M vertices / s.
double CrowdBySkeletonsRate(int characters, vtkIdType each, int steps)
{
  const Mesh character = MakeMesh(each, 4);
  vtkSmartPointer<vtkMultiBlockDataSet> crowd = MakeCrowd(character.Ours, characters, false);
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkSmartPointer<vtkKeyframeAnimation> animation = MakeAnimation();
  animation->SetInputConnection(chain->GetOutputPort());
  // A few poses of the clip, handed out to the skeletons in turn.
  std::vector<vtkSmartPointer<vtkDataArray>> poses;
  for (int k = 0; k < 8; ++k)
  {
    animation->UpdateTimeStep(0.1 + 0.1 * k);
    vtkDataArray* a = animation->GetOutput()->GetPointData()->GetArray("PoseLocal");
    poses.push_back(vtkSmartPointer<vtkDataArray>::Take(a->NewInstance()));
    poses.back()->DeepCopy(a);
  }
  vtkNew<vtkMultiBlockDataSet> skeletons;
  skeletons->SetNumberOfBlocks(static_cast<unsigned int>(characters));
  std::vector<vtkSmartPointer<vtkPolyData>> blocks;
  for (int c = 0; c < characters; ++c)
  {
    blocks.push_back(vtkSmartPointer<vtkPolyData>::New());
    blocks.back()->DeepCopy(animation->GetOutput());
    skeletons->SetBlock(static_cast<unsigned int>(c), blocks.back());
  }
  auto pose = [&](int step)
  {
    for (int c = 0; c < characters; ++c)
    {
      blocks[c]->GetPointData()->AddArray(poses[static_cast<std::size_t>(c + step) % poses.size()]);
      blocks[c]->Modified();
    }
    skeletons->Modified();
  };
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputData(crowd);
  skinning->SetSkeletonData(skeletons);
  pose(0);
  skinning->Update();
  double best = 1e30;
  for (int s = 1; s <= steps; ++s)
  {
    pose(s);
    const auto t0 = Clock::now();
    skinning->Update();
    best = std::min(best, Seconds(t0, Clock::now()));
  }
  return static_cast<double>(characters) * static_cast<double>(each) / best / 1e6;
}

std::vector<CrowdRow> MeasureCrowds(const std::vector<std::pair<int, vtkIdType>>& sizes, int steps)
{
  std::vector<CrowdRow> rows;
  for (const auto& size : sizes)
  {
    const double single = SingleMeshRate(size.first * size.second, steps);
    for (const char* form : { "time", "skeletons" })
    {
      CrowdRow r;
      r.Form = form;
      r.Characters = size.first;
      r.VerticesEach = size.second;
      r.SingleMesh = single;
      r.Ours = std::string(form) == "time" ? CrowdByTimeRate(size.first, size.second, steps)
                                           : CrowdBySkeletonsRate(size.first, size.second, steps);
      rows.push_back(r);
    }
  }
  return rows;
}

// ---------------------------------------------------------------------------------------------
// Pipeline overhead

struct PipelineRow
{
  vtkIdType Vertices = 0;
  double KernelBest = 0, UpdateBest = 0, KernelMedian = 0, UpdateMedian = 0; // ms
  bool ArraysReused = false;
};

PipelineRow MeasurePipeline(vtkIdType n, int steps)
{
  PipelineRow row;
  row.Vertices = n;
  const Mesh mesh = MakeMesh(n, 4);
  Pipeline pipeline(mesh.Ours);
  BareKernel kernel(mesh, PosedChain(0.3));
  kernel.Run();
  pipeline.Update();
  auto outputPoints = [&pipeline]()
  {
    return vtkPointSet::SafeDownCast(pipeline.Skinning->GetOutputDataObject(0))
      ->GetPoints()
      ->GetData()
      ->GetVoidPointer(0);
  };
  void* points = outputPoints();
  std::vector<double> update, bare;
  for (int i = 0; i < steps; ++i)
  {
    update.push_back(pipeline.Update() * 1e3);
    bare.push_back(kernel.Run() * 1e3);
  }
  row.ArraysReused = points == outputPoints();
  row.KernelBest = Min(bare);
  row.UpdateBest = Min(update);
  row.KernelMedian = Median(bare);
  row.UpdateMedian = Median(update);
  return row;
}

// ---------------------------------------------------------------------------------------------
// Writing a character: vtkGLTFCharacterWriter on an n-vertex tube (triangles between rings,
// Normals, 4 influences) skinned to the 64-joint chain, with one 10 s clip at 60 fps (a
// rotation key per joint per frame), to a .glb; the time of Write() and the rise of the
// process's peak resident memory during it (Linux: the peak is reset through
// /proc/self/clear_refs first; -1 where that is not available).

struct WriteRow
{
  vtkIdType Vertices = 0;
  int Keys = 0;
  double Seconds = 0;
  double PeakMB = -1;
  double FileMB = 0;
};

/// A field of /proc/self/status in kB ("VmRSS", "VmHWM"), -1 when unavailable.
double StatusKB(const char* field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      return std::atof(line.c_str() + key.size());
    }
  }
  return -1;
}

WriteRow MeasureWrite(vtkIdType n)
{
  WriteRow row;
  row.Vertices = n;
  Mesh m = MakeMesh(n, 4);
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType v = 0; v + RingVertices + 1 < n; ++v)
  {
    const vtkIdType a[3] = { v, v + 1, v + RingVertices };
    const vtkIdType b[3] = { v + 1, v + RingVertices + 1, v + RingVertices };
    triangles->InsertNextCell(3, a);
    triangles->InsertNextCell(3, b);
  }
  m.Ours->SetPolys(triangles);
  vtkSmartPointer<vtkSkeletonBuilder> chain = MakeChain();
  vtkNew<vtkKeyframeAnimation> clip;
  clip->SetInputConnection(chain->GetOutputPort());
  row.Keys = 601;
  for (int j = 0; j < ChainJoints; ++j)
  {
    const std::string name = "j" + std::to_string(j);
    for (int k = 0; k < row.Keys; ++k)
    {
      clip->AddRotationKey(name.c_str(), k / 60.0, 10.0 * std::sin(0.05 * k + 0.3 * j), 1, 0.3, 0);
    }
  }
  clip->Update();
  const std::string path =
    (std::filesystem::temp_directory_path() / ("armature-bench-" + std::to_string(n) + ".glb"))
      .string();
  vtkNew<vtkGLTFCharacterWriter> writer;
  writer->SetInputConnection(clip->GetOutputPort());
  writer->SetMeshData(m.Ours);
  writer->SetFileName(path.c_str());
  {
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5";
  }
  const double before = StatusKB("VmRSS");
  const double peakBefore = StatusKB("VmHWM");
  const auto t0 = Clock::now();
  const int ok = writer->Write();
  row.Seconds = Seconds(t0, Clock::now());
  const double peak = StatusKB("VmHWM");
  if (before > 0 && peak > 0 && peakBefore <= before + 1024)
  {
    row.PeakMB = (peak - before) / 1024.0;
  }
  std::error_code ec;
  row.FileMB = static_cast<double>(std::filesystem::file_size(path, ec)) / (1024.0 * 1024.0);
  std::filesystem::remove(path, ec);
  if (!ok || ec)
  {
    std::fprintf(stderr, "armature-bench: writing %s failed\n", path.c_str());
    std::exit(1);
  }
  return row;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// morph + skin

struct MorphRow
{
  vtkIdType Vertices = 0;
  int Targets = 16, NonZero = 4;
  double Ours = 0, Vtk = 0, Memcpy = 0; // M vertices / s
  double FirstStepDifference = 0;       // max |ours - vtk| at VTK's first (correct) step
};

constexpr double MorphBytesPerVertex = 120;

vtkPolyData* FirstLeaf(vtkDataObject* d)
{
  auto* c = vtkCompositeDataSet::SafeDownCast(d);
  if (!c)
  {
    return vtkPolyData::SafeDownCast(d);
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(c->NewIterator());
  it->InitTraversal();
  return it->IsDoneWithTraversal() ? nullptr
                                   : vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
}

MorphRow MeasureMorph(vtkIdType n, int steps, int vtkRuns, const MemcpyResult& memcpyRate)
{
  using namespace armature_test;
  MorphRow row;
  row.Vertices = n;
  row.Memcpy = memcpyRate.TrafficBytesPerSecond / MorphBytesPerVertex / 1e6;
  std::mt19937 rng(15);
  std::uniform_real_distribution<float> u(-1, 1);
  const std::size_t nv = static_cast<std::size_t>(n);
  std::vector<float> points(3 * nv), normals(3 * nv), weights(4 * nv);
  std::vector<std::uint16_t> joints(4 * nv, 0);
  for (std::size_t v = 0; v < nv; ++v)
  {
    const float t = static_cast<float>(v) / static_cast<float>(nv);
    points[3 * v] = u(rng);
    points[3 * v + 1] = 2 * t;
    points[3 * v + 2] = u(rng);
    normals[3 * v] = 1;
    joints[4 * v + 1] = 1;
    weights[4 * v] = 1 - t;
    weights[4 * v + 1] = t;
  }
  GLTFTestWriter w;
  std::string attributes =
    "\"POSITION\": " + std::to_string(w.Add(points, GLTF_FLOAT, "VEC3", false, true)) +
    ", \"NORMAL\": " + std::to_string(w.Add(normals, GLTF_FLOAT, "VEC3")) +
    ", \"JOINTS_0\": " + std::to_string(w.Add(joints, GLTF_UNSIGNED_SHORT, "VEC4")) +
    ", \"WEIGHTS_0\": " + std::to_string(w.Add(weights, GLTF_FLOAT, "VEC4"));
  std::string targets, meshWeights;
  for (int k = 0; k < row.Targets; ++k)
  {
    std::vector<float> d(3 * nv);
    for (float& x : d)
    {
      x = 0.1f * u(rng);
    }
    targets += std::string(k ? ", " : "") +
      "{\"POSITION\": " + std::to_string(w.Add(d, GLTF_FLOAT, "VEC3")) + "}";
    meshWeights += std::string(k ? ", " : "") + (k % 4 == 0 ? "0.3" : "0");
  }
  w.Meshes = "{\"primitives\": [{\"attributes\": {" + attributes +
    "}, \"mode\": 0, \"targets\": [" + targets + "]}], \"weights\": [" + meshWeights + "]}";
  w.Skins = "{\"joints\": [0, 1], \"inverseBindMatrices\": " +
    std::to_string(w.Add(std::vector<float>{ 1,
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
                           1,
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
                           1 },
      GLTF_FLOAT,
      "MAT4")) +
    "}";
  w.Nodes = "{\"name\": \"root\", \"children\": [1]}, {\"name\": \"tip\", \"translation\": [0, 1, "
            "0]}, {\"name\": \"body\", \"mesh\": 0, \"skin\": 0}";
  w.SceneNodes = "0, 2";
  const int in = w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR", false, true);
  const int out =
    w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0.38268343f, 0.92387953f }, GLTF_FLOAT, "VEC4");
  w.Animations = "{\"samplers\": [{\"input\": " + std::to_string(in) +
    ", \"output\": " + std::to_string(out) +
    "}], \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": \"rotation\"}}]}";
  const char* tmp = std::getenv("TMPDIR");
  const std::string file = std::string(tmp && *tmp ? tmp : "/tmp") + "/armature-bench-morph-" +
    std::to_string(n) + ".gltf";
  if (!w.Write(file, GLTFTestWriter::Container::External))
  {
    std::fprintf(stderr, "armature-bench: cannot write %s\n", file.c_str());
    std::exit(1);
  }

  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  const double firstTime = 0.37;
  skinning->UpdateTimeStep(firstTime);
  vtkPolyData* ours = FirstLeaf(skinning->GetOutputDataObject(0));
  if (!ours || ours->GetNumberOfPoints() != n)
  {
    std::fprintf(stderr, "armature-bench: the morph + skin pipeline failed\n");
    std::exit(1);
  }
  double best = 1e300;
  for (int s = 0; s < steps; ++s)
  {
    const double t = 0.013 + 0.987 * std::fmod(0.0731 * (s + 1), 1.0);
    const auto t0 = Clock::now();
    skinning->UpdateTimeStep(t);
    best = std::min(best, Seconds(t0, Clock::now()));
  }
  row.Ours = static_cast<double>(n) / best / 1e6;

  // VTK: a fresh reader's first step is correct (later steps morph the morphed points again);
  // its deformation is timed on further steps, after the file is loaded.
  vtkNew<vtkGLTFReader> vtkReader;
  vtkReader->SetFileName(file.c_str());
  vtkReader->ApplyDeformationsToGeometryOn();
  vtkReader->UpdateInformation();
  vtkReader->EnableAnimation(0);
  vtkReader->UpdateTimeStep(firstTime);
  skinning->UpdateTimeStep(firstTime);
  ours = FirstLeaf(skinning->GetOutputDataObject(0));
  vtkPolyData* theirs = FirstLeaf(vtkReader->GetOutput());
  if (theirs && theirs->GetNumberOfPoints() == n)
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      double a[3], b[3];
      ours->GetPoint(v, a);
      theirs->GetPoint(v, b);
      for (int c = 0; c < 3; ++c)
      {
        row.FirstStepDifference = std::max(row.FirstStepDifference, std::abs(a[c] - b[c]));
      }
    }
  }
  double vtkBest = 1e300;
  for (int r = 0; r < vtkRuns; ++r)
  {
    const auto t0 = Clock::now();
    vtkReader->UpdateTimeStep(0.5 + 0.1 * r);
    vtkBest = std::min(vtkBest, Seconds(t0, Clock::now()));
  }
  row.Vtk = static_cast<double>(n) / vtkBest / 1e6;
  std::remove(file.c_str());
  std::remove((file + ".bin").c_str());
  return row;
}

int main(int argc, char* argv[])
{
  bool quick = false, json = false;
  vtkIdType only = 0;
  int threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--quick")
    {
      quick = true;
    }
    else if (a == "--json")
    {
      json = true;
    }
    else if (a == "--vertices" && i + 1 < argc)
    {
      only = std::atoll(argv[++i]);
      if (only < 16)
      {
        std::fprintf(stderr, "--vertices needs at least 16\n");
        return 2;
      }
    }
    else if (a == "--threads" && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
      if (threads < 1)
      {
        std::fprintf(stderr, "--threads needs at least 1\n");
        return 2;
      }
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--quick] [--json] [--vertices N] [--threads N]\n", argv[0]);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }

  if (threads)
  {
    vtkSMPTools::Initialize(threads);
  }

  std::vector<vtkIdType> sizes = { 100000, 1000000, 4000000 };
  if (quick)
  {
    sizes = { 100000, 1000000 };
  }
  if (only)
  {
    sizes = { only };
  }
  const int steps = quick || only ? 10 : 20; // best step of these: robust to a noisy machine
  const int vtkRuns = quick || only ? 1 : 3;
  const vtkIdType pipelineVertices = only ? only : 1000000;
  const int pipelineSteps = quick || only ? 20 : 100;
  const int fkRuns = quick || only ? 200 : 2000;

  // First, so that the memory the other rows allocate does not hide its peak.
  const WriteRow write = MeasureWrite(only ? only : 1000000);
  const MemcpyResult memcpyRate = MeasureMemcpy(5);
  if (!json)
  {
    const Mesh probe = MakeMesh(1024, 4);
    const armature::Skeleton s = PosedChain(0);
    const BareKernel k(probe, s);
    std::printf("armature-bench: %d threads (vtkSMPTools %s), skinning kernel: %s, %s "
                "precision on the chain mesh\n",
      vtkSMPTools::GetEstimatedNumberOfThreads(),
      vtkSMPTools::GetBackend(),
      armature::SkinningKernelName(k.Job.SelectedKernel()),
      k.Job.SelectedPrecision() == armature::SkinningPrecision::Single ? "single" : "double");
    std::printf("memcpy of 256 MB: %.1f GB/s copied = %.1f GB/s of traffic (two threads: %.1f GB/s "
                "of traffic)\n\n",
      memcpyRate.TrafficBytesPerSecond / 2e9,
      memcpyRate.TrafficBytesPerSecond / 1e9,
      memcpyRate.TwoThreadTrafficBytesPerSecond / 1e9);
    std::printf(
      "Linear blend skinning, float points + normals, %d joints (M vertices/s, best step)\n",
      ChainJoints);
    std::printf("%10s %3s %10s %10s %10s %10s %10s %8s %9s %12s %10s\n",
      "vertices",
      "k",
      "ours",
      "kernel",
      "kernel f64",
      "vtk",
      "memcpy",
      "ours/vtk",
      "ours/mem",
      "|ours-vtk|",
      "ours dqs");
    std::fflush(stdout);
  }

  std::vector<LbsRow> lbs;
  for (vtkIdType n : sizes)
  {
    for (int k : { 4, 8 })
    {
      lbs.push_back(MeasureLbs(n, k, steps, vtkRuns, memcpyRate));
      const LbsRow& r = lbs.back();
      if (!json)
      {
        std::printf("%10lld %3d %10.1f %10.1f %10.1f %10.2f %10.1f %7.0fx %9.2f %12.2g %10.1f\n",
          static_cast<long long>(r.Vertices),
          r.Influences,
          r.Ours,
          r.Kernel,
          r.KernelDouble,
          r.Vtk,
          r.Memcpy,
          r.Ours / r.Vtk,
          r.Ours / r.Memcpy,
          r.VtkDifference,
          r.DualQuaternion);
        std::fflush(stdout);
      }
    }
  }
  std::mt19937 rng(6);
  std::vector<FkRow> fk;
  for (int joints : { 100, 1000 })
  {
    fk.push_back(MeasureFk(joints, fkRuns, rng));
  }
  const CrowdPoseRow crowdPose = MeasureCrowdPose(quick ? 250 : 1000, fkRuns / 10 + 5);
  const BlendRow blend = MeasureBlend(100, 4, fkRuns, rng);
  const MorphRow morph = MeasureMorph(only ? only : 1000000, steps, vtkRuns + 1, memcpyRate);
  const PipelineRow pipeline = MeasurePipeline(pipelineVertices, pipelineSteps);
  // Crowds: 1000 x 2000 and 4000 x 500 vertices (--vertices N: 20 and 80 characters of N in
  // all), each form against one mesh of the same total size.
  const std::vector<std::pair<int, vtkIdType>> crowdSizes = only
    ? std::vector<std::pair<int, vtkIdType>>{ { 20, only / 20 }, { 80, only / 80 } }
    : (quick ? std::vector<std::pair<int, vtkIdType>>{ { 250, 2000 }, { 1000, 500 } }
             : std::vector<std::pair<int, vtkIdType>>{ { 1000, 2000 }, { 4000, 500 } });
  const std::vector<CrowdRow> crowds = MeasureCrowds(crowdSizes, steps);

  if (json)
  {
    std::printf("{\"threads\": %d, \"lbs\": [", vtkSMPTools::GetEstimatedNumberOfThreads());
    for (std::size_t i = 0; i < lbs.size(); ++i)
    {
      const LbsRow& r = lbs[i];
      std::printf("%s{\"vertices\": %lld, \"influences\": %d, \"ours_mvps\": %.2f, "
                  "\"vtk_mvps\": %.3f, \"memcpy_mvps\": %.2f, \"kernel_mvps\": %.2f, "
                  "\"kernel_double_mvps\": %.2f}",
        i ? ", " : "",
        static_cast<long long>(r.Vertices),
        r.Influences,
        r.Ours,
        r.Vtk,
        r.Memcpy,
        r.Kernel,
        r.KernelDouble);
    }
    std::printf("], \"dqs\": [");
    for (std::size_t i = 0; i < lbs.size(); ++i)
    {
      const LbsRow& r = lbs[i];
      std::printf("%s{\"vertices\": %lld, \"influences\": %d, \"ours_mvps\": %.2f, "
                  "\"lbs_mvps\": %.2f}",
        i ? ", " : "",
        static_cast<long long>(r.Vertices),
        r.Influences,
        r.DualQuaternion,
        r.Ours);
    }
    std::printf("], \"fk\": [");
    for (std::size_t i = 0; i < fk.size(); ++i)
    {
      std::printf(
        "%s{\"joints\": %d, \"microseconds\": %.3f}", i ? ", " : "", fk[i].Joints, fk[i].Median);
    }
    std::printf("], \"blend\": {\"joints\": %d, \"layers\": %d, \"microseconds\": %.3f}",
      blend.Joints,
      blend.Layers,
      blend.Median);
    std::printf(", \"pipeline\": {\"vertices\": %lld, \"kernel_ms\": %.3f, \"update_ms\": %.3f}",
      static_cast<long long>(pipeline.Vertices),
      pipeline.KernelBest,
      pipeline.UpdateBest);
    std::printf(", \"morph\": {\"vertices\": %lld, \"targets\": %d, \"nonzero\": %d, "
                "\"ours_mvps\": %.2f, \"vtk_mvps\": %.3f, \"memcpy_mvps\": %.2f, "
                "\"first_step_difference\": %.3g}",
      static_cast<long long>(morph.Vertices),
      morph.Targets,
      morph.NonZero,
      morph.Ours,
      morph.Vtk,
      morph.Memcpy,
      morph.FirstStepDifference);
    std::printf(", \"gltf_write\": {\"vertices\": %lld, \"keys\": %d, \"seconds\": %.3f, "
                "\"peak_mb\": %.1f, \"file_mb\": %.1f}",
      static_cast<long long>(write.Vertices),
      write.Keys,
      write.Seconds,
      write.PeakMB,
      write.FileMB);
    std::printf(", \"characters\": [");
    for (std::size_t i = 0; i < crowds.size(); ++i)
    {
      const CrowdRow& r = crowds[i];
      std::printf("%s{\"form\": \"%s\", \"characters\": %d, \"vertices_each\": %lld, "
                  "\"ours_mvps\": %.2f, \"single_mesh_mvps\": %.2f}",
        i ? ", " : "",
        r.Form,
        r.Characters,
        static_cast<long long>(r.VerticesEach),
        r.Ours,
        r.SingleMesh);
    }
    std::printf("]");
    std::printf(", \"crowd_pose\": {\"joints\": %d, \"characters\": %d, \"alone_ns\": %.2f",
      crowdPose.Joints,
      crowdPose.Characters,
      crowdPose.Alone);
    for (const auto& lane : crowdPose.Lanes)
    {
      std::printf(", \"%s_ns\": %.2f", armature::SkinningKernelName(lane.first), lane.second);
    }
    std::printf("}");
    std::printf(", \"memcpy_gbps\": %.2f}\n", memcpyRate.TrafficBytesPerSecond / 1e9);
    return 0;
  }
  std::printf("\nForward kinematics (LocalToWorldJob + SkinningPaletteJob), random forests\n");
  std::printf("%10s %14s %14s\n", "joints", "median (us)", "best (us)");
  for (const FkRow& r : fk)
  {
    std::printf("%10d %14.2f %14.2f\n", r.Joints, r.Median, r.Best);
  }
  std::printf("\nCrowd posing on one thread (%d joints x %d characters), ns per joint and "
              "character\n%10s %8.2f\n",
    crowdPose.Joints,
    crowdPose.Characters,
    "alone",
    crowdPose.Alone);
  for (const auto& lane : crowdPose.Lanes)
  {
    std::printf("%10s %8.2f\n", armature::SkinningKernelName(lane.first), lane.second);
  }
  std::printf("\nAnimation layers (BlendingJob, validated Run), %d joints x %d layers, masked, the "
              "last additive\n",
    blend.Joints,
    blend.Layers);
  std::printf("%10s %14s %14s\n", "", "median (us)", "best (us)");
  std::printf("%10s %14.2f %14.2f\n", "blend", blend.Median, blend.Best);
  std::printf("\nMorph + skin (%d float POSITION targets, %d non-zero; glTF reader -> "
              "vtkSkinningFilter), M vertices/s, best step; memcpy bound at %.0f bytes/vertex\n",
    morph.Targets,
    morph.NonZero,
    MorphBytesPerVertex);
  std::printf("%10s %10s %10s %10s %8s %9s %12s\n",
    "vertices",
    "ours",
    "vtk",
    "memcpy",
    "ours/vtk",
    "ours/mem",
    "|ours-vtk|");
  std::printf("%10lld %10.1f %10.2f %10.1f %7.0fx %9.2f %12.2g\n",
    static_cast<long long>(morph.Vertices),
    morph.Ours,
    morph.Vtk,
    morph.Memcpy,
    morph.Ours / morph.Vtk,
    morph.Ours / morph.Memcpy,
    morph.FirstStepDifference);
  std::printf(
    "\nOne time step through the pipeline (UpdateTimeStep: keyframes, FK, skinning) vs the "
    "bare kernel, %lld vertices, 4 influences, %d steps interleaved\n",
    static_cast<long long>(pipeline.Vertices),
    pipelineSteps);
  std::printf("%10s %12s %12s %8s\n", "", "best (ms)", "median (ms)", "");
  std::printf("%10s %12.3f %12.3f\n", "kernel", pipeline.KernelBest, pipeline.KernelMedian);
  std::printf("%10s %12.3f %12.3f\n", "update", pipeline.UpdateBest, pipeline.UpdateMedian);
  std::printf("%10s %12.2f %12.2f   (output arrays reused across steps: %s)\n",
    "ratio",
    pipeline.UpdateBest / pipeline.KernelBest,
    pipeline.UpdateMedian / pipeline.KernelMedian,
    pipeline.ArraysReused ? "yes" : "NO");
  std::printf("\nCrowds (vtkSkinningFilter on a composite of characters sharing one mesh, %d "
              "joints each, 4 influences), M vertices/s, best step, against one mesh of the "
              "same total size\n",
    ChainJoints);
  std::printf("%10s %11s %9s %10s %12s %8s\n",
    "form",
    "characters",
    "vertices",
    "ours",
    "single mesh",
    "ratio");
  for (const CrowdRow& r : crowds)
  {
    std::printf("%10s %11d %9lld %10.1f %12.1f %8.2f\n",
      r.Form,
      r.Characters,
      static_cast<long long>(r.VerticesEach),
      r.Ours,
      r.SingleMesh,
      r.Ours / r.SingleMesh);
  }
  std::printf("\nWriting a character (vtkGLTFCharacterWriter to .glb): %lld vertices, 4 "
              "influences, %d joints, one clip of %d keys per joint (10 s at 60 fps)\n",
    static_cast<long long>(write.Vertices),
    ChainJoints,
    write.Keys);
  std::printf("%10s %12.3f s, peak memory +%.1f MB, file %.1f MB\n",
    "write",
    write.Seconds,
    write.PeakMB,
    write.FileMB);
  return 0;
}
