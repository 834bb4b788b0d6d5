// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinnedPolyDataMapper.h"

#include "ArmatureInfluenceIO.h"
#include "ArmatureSkeletonIO.h"
#include "CrowdPoseJob.h"
#include "DualQuaternionSkinningJob.h"
#include "SkinningJob.h"
#include "vtkSkinningFilter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSkinnedPolyDataMapper);

namespace
{

// Uniform vectors left to VTK's own vertex-shader uniforms (matrices, clip planes...).
constexpr int ReservedUniformVectors = 64;

struct Box
{
  double Min[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double Max[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool Empty() const { return this->Min[0] > this->Max[0]; }
  void Add(const double p[3])
  {
    for (int i = 0; i < 3; ++i)
    {
      this->Min[i] = std::min(this->Min[i], p[i]);
      this->Max[i] = std::max(this->Max[i], p[i]);
    }
  }
  void Add(const Box& b)
  {
    if (!b.Empty())
    {
      this->Add(b.Min);
      this->Add(b.Max);
    }
  }
  double HalfDiagonal() const
  {
    const double dx = this->Max[0] - this->Min[0], dy = this->Max[1] - this->Min[1],
                 dz = this->Max[2] - this->Min[2];
    return 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  // The box of the 8 corners moved by a row-major 3x4 matrix.
  Box Moved(const double* m) const
  {
    Box r;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { (c & 1) ? this->Max[0] : this->Min[0],
        (c & 2) ? this->Max[1] : this->Min[1],
        (c & 4) ? this->Max[2] : this->Min[2] };
      double q[3];
      for (int row = 0; row < 3; ++row)
      {
        q[row] = m[4 * row] * p[0] + m[4 * row + 1] * p[1] + m[4 * row + 2] * p[2] + m[4 * row + 3];
      }
      r.Add(q);
    }
    return r;
  }
};

} // namespace

struct vtkSkinnedPolyDataMapper::vtkInternals
{
  // Skeleton and palette of the current pose.
  armature::Skeleton Skeleton;
  vtkPolyData* SkeletonData = nullptr; // identity and MTime of what Skeleton was read from
  vtkMTimeType SkeletonMTime = 0;
  armature::DualQuaternionPalette DualQuaternions;
  std::vector<armature::Vec3> BindPositions;
  std::vector<float> Palette; // VectorsPerJoint vec4 per joint (and per instance)

  // Crowds: the instances' times, their clip, poses and palettes.
  vtkSmartPointer<vtkDataArray> InstanceTimes;
  vtkMTimeType InstanceStamp = 0; // the times' MTime the palettes were built for
  std::size_t Instances = 1;
  std::vector<armature::AnimationClip> Clips;
  armature::ClipSampler Sampler;
  std::vector<double> Times;
  std::vector<armature::Affine34<double>> InstancePalettes;
  std::vector<armature::Mat4> InstanceSkinning;
  std::vector<float> InstancePalette; // scratch
  // Makes instance i's pose the skeleton's (Palette, Skinning) for BuildPalette and the bounds.
  void UseInstance(std::size_t i)
  {
    const std::size_t joints = this->Skeleton.size();
    std::copy_n(
      this->InstancePalettes.begin() + i * joints, joints, this->Skeleton.Palette.begin());
    std::copy_n(
      this->InstanceSkinning.begin() + i * joints, joints, this->Skeleton.Skinning.begin());
  }

  // The mesh's influences, checked once per change of the arrays.
  std::vector<std::pair<vtkDataArray*, vtkMTimeType>> CheckedArrays;
  vtkMTimeType CheckedPointsMTime = 0;
  std::size_t CheckedJoints = 0;
  std::vector<Box> JointBoxes; // bind-pose vertices each joint influences
  Box RestBox;                 // vertices without weights
  // Bind-pose boxes of the vertices each pair of joints shares ((a << 32) | b, a < b), for the
  // dual-quaternion bounds.
  std::vector<std::pair<std::uint64_t, Box>> PairBoxes;
  double MinWeightSum = 1.0, MaxWeightSum = 1.0;

  // GPU state.
  std::string ShaderKey;
  vtkTimeStamp ShaderKeyTime;
  vtkNew<vtkTextureObject> PaletteTexture;
  vtkNew<vtkOpenGLBufferObject> PaletteBuffer;
  std::size_t TextureVectors = 0;

  // The last error and the inputs' state it was reported for (reported once, not at every
  // bounds request and render while nothing changes).
  std::string LastError;
  vtkMTimeType LastErrorStamp = 0;

  // The small members of the sections above, together so that the struct packs.
  int PaletteMethod = -1;
  int VectorsPerJoint = 3; // vec4 per joint in Palette
  int CurrentInstance = 0;
  int NumberOfSets = 0;
  int Components[2] = { 0, 0 };
  int MappedSets = 0;          // JOINTS_s/WEIGHTS_s mapped to vertex attributes
  int MaxUniformVectors = 256; // GL 3.2's minimum (1024 components), queried at render
  int Storage = vtkSkinnedPolyDataMapper::AUTOMATIC;
  bool PaletteValid = false;
  bool MeshValid = false;
  bool TextureActive = false;

  std::size_t NumberOfVectors() const { return this->Palette.size() / 4; }

  std::string CheckMesh(vtkPolyData* mesh, vtkIdType& zeroWeights);
  std::string BuildPalette(int method);
  void SkinnedBounds(int method, bool normalize, double bounds[6]) const;
  std::string VertexShaderDeclarations(bool normalize, int method) const;
};

// Reads and validates the influence arrays (ReadInfluenceSets and CheckInfluences, as
// vtkSkinningFilter does, plus the GPU's limit of two sets of at most four components) and
// gathers the per-joint bind-pose boxes for the bounds.
std::string vtkSkinnedPolyDataMapper::vtkInternals::CheckMesh(vtkPolyData* mesh,
  vtkIdType& zeroWeights)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkPointData* pd = mesh->GetPointData();
  armature::vtk::InfluenceArrays read;
  std::string readError = armature::vtk::ReadInfluenceSets(pd, n, read);
  if (!readError.empty())
  {
    return readError;
  }
  const std::vector<armature::InfluenceSet>& sets = read.Sets;
  int influences = 0;
  for (const armature::InfluenceSet& set : sets)
  {
    influences += set.Components;
  }
  if (sets.size() > 2 || sets[0].Components > 4 || (sets.size() == 2 && sets[1].Components > 4))
  {
    return "the mesh has " + std::to_string(influences) + " influences per vertex in " +
      std::to_string(sets.size()) + " sets (JOINTS_0 has " + std::to_string(sets[0].Components) +
      " components); the GPU skins at most 8, in at most two sets of at most 4 components: " +
      "limit them with vtkSkinWeightTools (MaximumInfluences) or skin with vtkSkinningFilter";
  }

  // A posed mesh (vtkSkinningFilter's output) skinned again would move twice.
  if (mesh->GetFieldData()->GetAbstractArray(vtkSkinningFilter::GetSkinnedAtTimeArrayName()))
  {
    return std::string("the mesh is already posed (") +
      vtkSkinningFilter::GetSkinnedAtTimeArrayName() +
      " field array: vtkSkinningFilter's output); give the mapper the bind-pose mesh, or draw "
      "the posed one with vtkPolyDataMapper";
  }

  // Morph targets (docs/DataContract.md) are applied on the CPU only.
  vtkDataArray* morphWeights = mesh->GetFieldData()->GetArray("MorphWeights");
  bool morphDeltas = false;
  for (int a = 0; a < pd->GetNumberOfArrays() && !morphDeltas; ++a)
  {
    const char* name = pd->GetArrayName(a);
    morphDeltas = name &&
      (std::strncmp(name, "MorphPosition_", 14) == 0 ||
        std::strncmp(name, "MorphNormal_", 12) == 0 ||
        std::strncmp(name, "MorphTangent_", 13) == 0);
  }
  if ((morphWeights && morphWeights->GetNumberOfTuples() > 0) || morphDeltas)
  {
    return "the mesh has morph targets (" +
      (morphWeights ? std::to_string(morphWeights->GetNumberOfTuples()) + " in MorphWeights"
                    : std::string("MorphPosition_k / MorphNormal_k / MorphTangent_k arrays")) +
      "); the GPU mapper does not apply morph targets (its limit is 0): skin the mesh with "
      "vtkSkinningFilter, which morphs and then skins";
  }

  const vtkMTimeType pointsTime = mesh->GetPoints() ? mesh->GetPoints()->GetMTime() : 0;
  if (this->MeshValid && read.Stamp == this->CheckedArrays &&
    pointsTime == this->CheckedPointsMTime && this->CheckedJoints == this->Skeleton.size())
  {
    return std::string(); // unchanged since the last check
  }
  this->MeshValid = false;
  const armature::InfluenceReport report =
    armature::CheckInfluences(sets, static_cast<std::size_t>(n), this->Skeleton.size());
  if (!report.Error.empty())
  {
    return report.Error;
  }
  zeroWeights = static_cast<vtkIdType>(report.ZeroWeightVertices);

  // Bind-pose boxes per joint, the rest box of unweighted vertices, the weight sums' range.
  this->JointBoxes.assign(this->Skeleton.size(), Box());
  this->RestBox = Box();
  this->MinWeightSum = VTK_DOUBLE_MAX;
  this->MaxWeightSum = 0.0;
  std::unordered_map<std::uint64_t, Box> pairs;
  std::uint64_t lastKey = ~std::uint64_t(0);
  Box* lastBox = nullptr;
  std::vector<double> joints(8), weights(8);
  std::array<std::uint32_t, 8> distinct{};
  for (vtkIdType v = 0; v < n; ++v)
  {
    double p[3];
    mesh->GetPoint(v, p);
    double sum = 0.0;
    int count = 0;
    for (std::size_t s = 0; s < sets.size(); ++s)
    {
      read.Joints[s]->GetTuple(v, joints.data());
      read.Weights[s]->GetTuple(v, weights.data());
      for (int k = 0; k < sets[s].Components; ++k)
      {
        if (weights[k] != 0.0)
        {
          const auto j = static_cast<std::uint32_t>(joints[k]);
          this->JointBoxes[j].Add(p);
          sum += weights[k];
          if (std::find(distinct.begin(), distinct.begin() + count, j) == distinct.begin() + count)
          {
            distinct[count++] = j;
          }
        }
      }
    }
    for (int a = 0; a < count; ++a)
    {
      for (int b = a + 1; b < count; ++b)
      {
        const std::uint32_t lo = std::min(distinct[a], distinct[b]);
        const std::uint32_t hi = std::max(distinct[a], distinct[b]);
        const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | hi;
        if (key != lastKey)
        {
          lastKey = key;
          lastBox = &pairs[key]; // unordered_map: references stay valid
        }
        lastBox->Add(p);
      }
    }
    if (sum == 0.0)
    {
      this->RestBox.Add(p);
    }
    else
    {
      this->MinWeightSum = std::min(this->MinWeightSum, sum);
      this->MaxWeightSum = std::max(this->MaxWeightSum, sum);
    }
  }
  if (this->MinWeightSum > this->MaxWeightSum)
  {
    this->MinWeightSum = this->MaxWeightSum = 1.0;
  }
  this->PairBoxes.assign(pairs.begin(), pairs.end());
  this->NumberOfSets = static_cast<int>(sets.size());
  this->Components[0] = sets[0].Components;
  this->Components[1] = sets.size() > 1 ? sets[1].Components : 0;
  this->CheckedArrays = read.Stamp;
  this->CheckedPointsMTime = pointsTime;
  this->CheckedJoints = this->Skeleton.size();
  this->MeshValid = true;
  return std::string();
}

// The palette as vec4s: LINEAR 3 per joint (the rows of S_j); DUAL_QUATERNION 8 per joint
// (real part, dual part, the rows of S_j for single-joint vertices, the rows of the stretch K_j).
std::string vtkSkinnedPolyDataMapper::vtkInternals::BuildPalette(int method)
{
  const std::size_t joints = this->Skeleton.size();
  if (method == vtkSkinnedPolyDataMapper::DUAL_QUATERNION)
  {
    armature::BindPositions(this->Skeleton.InverseBind, this->BindPositions);
    const std::string error =
      this->DualQuaternions.Build(this->Skeleton.Skinning, this->BindPositions);
    if (!error.empty())
    {
      return "invalid skeleton for dual-quaternion skinning: " + error;
    }
    this->VectorsPerJoint = 8;
    this->Palette.resize(joints * 8 * 4);
    for (std::size_t j = 0; j < joints; ++j)
    {
      const armature::DualQuaternionJoint& dq = this->DualQuaternions.Joints[j];
      float* out = this->Palette.data() + j * 32;
      for (int i = 0; i < 4; ++i)
      {
        out[i] = static_cast<float>(dq.Real[i]);
        out[4 + i] = static_cast<float>(dq.Dual[i]);
      }
      for (int i = 0; i < 12; ++i)
      {
        out[8 + i] = static_cast<float>(dq.Matrix.m[i]);
        out[20 + i] = static_cast<float>(dq.Stretch.m[i]);
      }
    }
  }
  else
  {
    this->VectorsPerJoint = 3;
    this->Palette.resize(joints * 3 * 4);
    for (std::size_t j = 0; j < joints; ++j)
    {
      for (int i = 0; i < 12; ++i)
      {
        this->Palette[j * 12 + i] = static_cast<float>(this->Skeleton.Palette[j].m[i]);
      }
    }
  }
  return std::string();
}

void vtkSkinnedPolyDataMapper::vtkInternals::SkinnedBounds(int method,
  bool normalize,
  double bounds[6]) const
{
  const std::size_t joints = std::min(this->JointBoxes.size(), this->Skeleton.size());
  // Dual quaternions: a vertex of two rigid joints a, b moves along the screw motion between
  // its images S_a v and S_b v, which stays within half their distance of the segment joining
  // them. That distance is convex in v, so its largest value over the shared vertices' box is
  // at a corner: pad both joints' moved boxes by half of it. With more influences this is an
  // estimate; joints with scale or shear also get their moved box's half-diagonal.
  std::vector<double> pad;
  if (method == vtkSkinnedPolyDataMapper::DUAL_QUATERNION)
  {
    pad.assign(joints, 0.0);
    for (const auto& pair : this->PairBoxes)
    {
      const std::size_t a = static_cast<std::size_t>(pair.first >> 32);
      const std::size_t b = static_cast<std::size_t>(pair.first & 0xffffffffu);
      if (a >= joints || b >= joints)
      {
        continue;
      }
      const double* ma = this->Skeleton.Palette[a].m;
      const double* mb = this->Skeleton.Palette[b].m;
      const Box& box = pair.second;
      double chord = 0.0;
      for (int c = 0; c < 8; ++c)
      {
        const double p[3] = { (c & 1) ? box.Max[0] : box.Min[0],
          (c & 2) ? box.Max[1] : box.Min[1],
          (c & 4) ? box.Max[2] : box.Min[2] };
        double d2 = 0.0;
        for (int row = 0; row < 3; ++row)
        {
          const double d = (ma[4 * row] - mb[4 * row]) * p[0] +
            (ma[4 * row + 1] - mb[4 * row + 1]) * p[1] +
            (ma[4 * row + 2] - mb[4 * row + 2]) * p[2] + (ma[4 * row + 3] - mb[4 * row + 3]);
          d2 += d * d;
        }
        chord = std::max(chord, std::sqrt(d2));
      }
      pad[a] = std::max(pad[a], 0.5 * chord);
      pad[b] = std::max(pad[b], 0.5 * chord);
    }
  }
  Box hull;
  for (std::size_t j = 0; j < joints; ++j)
  {
    const Box& bind = this->JointBoxes[j];
    if (bind.Empty())
    {
      continue;
    }
    Box moved = bind.Moved(this->Skeleton.Palette[j].m);
    if (method == vtkSkinnedPolyDataMapper::DUAL_QUATERNION)
    {
      double p = pad[j];
      if (j < this->DualQuaternions.Joints.size() && !this->DualQuaternions.Joints[j].Rigid)
      {
        p = std::max(p, moved.HalfDiagonal());
      }
      for (int i = 0; i < 3; ++i)
      {
        moved.Min[i] -= p;
        moved.Max[i] += p;
      }
    }
    hull.Add(moved);
  }
  Box all;
  if (method == vtkSkinnedPolyDataMapper::LINEAR && !normalize && !hull.Empty())
  {
    // sum w_i S_i v = s * (a convex combination), s between the extreme weight sums.
    for (const double s : { this->MinWeightSum, this->MaxWeightSum })
    {
      double a[3], b[3];
      for (int i = 0; i < 3; ++i)
      {
        a[i] = s * hull.Min[i];
        b[i] = s * hull.Max[i];
      }
      all.Add(a);
      all.Add(b);
    }
  }
  else
  {
    all.Add(hull);
  }
  all.Add(this->RestBox);
  if (all.Empty())
  {
    vtkMath::UninitializeBounds(bounds);
    return;
  }
  for (int i = 0; i < 3; ++i)
  {
    bounds[2 * i] = all.Min[i];
    bounds[2 * i + 1] = all.Max[i];
  }
}

// GLSL declared before the vertex shader's main(): the influence attributes, the palette and
// the blend for the method. The blend returns the three rows of the vertex's 3x4 matrix.
std::string vtkSkinnedPolyDataMapper::vtkInternals::VertexShaderDeclarations(bool normalize,
  int method) const
{
  std::ostringstream s;
  s << "//ARMATURE::Skinning::Dec\n";
  for (int set = 0; set < this->NumberOfSets; ++set)
  {
    s << "in vec4 armJoints" << set << ";\nin vec4 armWeights" << set << ";\n";
  }
  s << "uniform int armNumberOfJoints;\n"
    << "uniform int armPaletteOffset;\n"    // the instance's first vector (one draw each)
    << "uniform int armInstanceVectors;\n"; // vectors per instance (instanced draws)
  if (this->Storage == vtkSkinnedPolyDataMapper::UNIFORMS)
  {
    s << "uniform vec4 armPalette[" << this->NumberOfVectors() << "];\n"
      << "vec4 armFetch(int i) { return armPalette[armPaletteOffset + gl_InstanceID * "
         "armInstanceVectors + i]; }\n";
  }
  else
  {
    s << "uniform samplerBuffer armPaletteTexture;\n"
      << "vec4 armFetch(int i) { return texelFetch(armPaletteTexture, armPaletteOffset + "
         "gl_InstanceID * armInstanceVectors + i); }\n";
  }
  // Unused components of a set (fewer than 4) read as 0, except w which reads as 1: mask it.
  auto mask = [](int components)
  {
    std::ostringstream m;
    m << "vec4(" << (components > 0 ? 1 : 0) << ".0, " << (components > 1 ? 1 : 0) << ".0, "
      << (components > 2 ? 1 : 0) << ".0, " << (components > 3 ? 1 : 0) << ".0)";
    return m.str();
  };
  if (method == vtkSkinnedPolyDataMapper::DUAL_QUATERNION)
  {
    s << "void armAdd(vec4 j, vec4 w, inout int first, inout bool several, inout vec4 r0,\n"
         "  inout vec4 real, inout vec4 dual, inout vec4 k0, inout vec4 k1, inout vec4 k2,\n"
         "  inout float wsum)\n"
         "{\n"
         "  for (int k = 0; k < 4; ++k)\n"
         "  {\n"
         "    float wk = w[k];\n"
         "    int jk = int(j[k] + 0.5);\n"
         "    if (wk == 0.0 || jk < 0 || jk >= armNumberOfJoints) { continue; }\n"
         "    int base = 8 * jk;\n"
         "    vec4 r = armFetch(base);\n"
         "    if (first < 0) { first = jk; r0 = r; }\n"
         "    else if (jk != first) { several = true; }\n"
         "    float sw = dot(r0, r) < 0.0 ? -wk : wk;\n"
         "    real += sw * r;\n"
         "    dual += sw * armFetch(base + 1);\n"
         "    k0 += wk * armFetch(base + 5);\n"
         "    k1 += wk * armFetch(base + 6);\n"
         "    k2 += wk * armFetch(base + 7);\n"
         "    wsum += wk;\n"
         "  }\n"
         "}\n"
         "void armBlend(out vec4 b0, out vec4 b1, out vec4 b2)\n"
         "{\n"
         "  int first = -1;\n"
         "  bool several = false;\n"
         "  vec4 r0 = vec4(0.0), real = vec4(0.0), dual = vec4(0.0);\n"
         "  vec4 k0 = vec4(0.0), k1 = vec4(0.0), k2 = vec4(0.0);\n"
         "  float wsum = 0.0;\n";
    for (int set = 0; set < this->NumberOfSets; ++set)
    {
      s << "  armAdd(armJoints" << set << ", armWeights" << set << " * "
        << mask(this->Components[set]) << ", first, several, r0, real, dual, k0, k1, k2, wsum);\n";
    }
    s << "  if (first < 0)\n"
         "  {\n"
         "    b0 = vec4(1.0, 0.0, 0.0, 0.0); b1 = vec4(0.0, 1.0, 0.0, 0.0);\n"
         "    b2 = vec4(0.0, 0.0, 1.0, 0.0);\n"
         "    return;\n"
         "  }\n"
         "  if (!several)\n"
         "  {\n"
         "    b0 = armFetch(8 * first + 2); b1 = armFetch(8 * first + 3);\n"
         "    b2 = armFetch(8 * first + 4);\n"
         "    return;\n"
         "  }\n"
         "  float inv = inversesqrt(dot(real, real));\n"
         "  vec4 q = real * inv;\n"
         "  vec4 e = dual * inv;\n"
         "  float x = q.x, y = q.y, z = q.z, w = q.w;\n"
         "  vec3 t = 2.0 * (w * e.xyz - e.w * q.xyz + cross(q.xyz, e.xyz));\n"
         "  vec3 m0 = vec3(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * "
         "y));\n"
         "  vec3 m1 = vec3(2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * "
         "x));\n"
         "  vec3 m2 = vec3(2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * "
         "y));\n"
         "  float is = 1.0 / wsum;\n"
         "  b0 = (m0.x * k0 + m0.y * k1 + m0.z * k2) * is + vec4(0.0, 0.0, 0.0, t.x);\n"
         "  b1 = (m1.x * k0 + m1.y * k1 + m1.z * k2) * is + vec4(0.0, 0.0, 0.0, t.y);\n"
         "  b2 = (m2.x * k0 + m2.y * k1 + m2.z * k2) * is + vec4(0.0, 0.0, 0.0, t.z);\n"
         "}\n";
  }
  else
  {
    s << "void armAdd(vec4 j, vec4 w, inout vec4 b0, inout vec4 b1, inout vec4 b2,\n"
         "  inout float wsum)\n"
         "{\n"
         "  for (int k = 0; k < 4; ++k)\n"
         "  {\n"
         "    float wk = w[k];\n"
         "    int jk = int(j[k] + 0.5);\n"
         "    if (wk == 0.0 || jk < 0 || jk >= armNumberOfJoints) { continue; }\n"
         "    int base = 3 * jk;\n"
         "    b0 += wk * armFetch(base);\n"
         "    b1 += wk * armFetch(base + 1);\n"
         "    b2 += wk * armFetch(base + 2);\n"
         "    wsum += wk;\n"
         "  }\n"
         "}\n"
         "void armBlend(out vec4 b0, out vec4 b1, out vec4 b2)\n"
         "{\n"
         "  b0 = vec4(0.0); b1 = vec4(0.0); b2 = vec4(0.0);\n"
         "  float wsum = 0.0;\n";
    for (int set = 0; set < this->NumberOfSets; ++set)
    {
      s << "  armAdd(armJoints" << set << ", armWeights" << set << " * "
        << mask(this->Components[set]) << ", b0, b1, b2, wsum);\n";
    }
    s << "  if (wsum <= 0.0)\n"
         "  {\n"
         "    b0 = vec4(1.0, 0.0, 0.0, 0.0); b1 = vec4(0.0, 1.0, 0.0, 0.0);\n"
         "    b2 = vec4(0.0, 0.0, 1.0, 0.0);\n"
         "    return;\n"
         "  }\n";
    if (normalize)
    {
      s << "  float is = 1.0 / wsum;\n"
           "  b0 *= is; b1 *= is; b2 *= is;\n";
    }
    s << "}\n";
  }
  // Position, normal (cofactor of the linear part, sign kept for mirrors) and tangent.
  s << "vec4 armSkinPoint(vec4 b0, vec4 b1, vec4 b2)\n"
       "{\n"
       "  vec4 p = vec4(vertexMC.xyz, 1.0);\n"
       "  return vec4(dot(b0, p), dot(b1, p), dot(b2, p), 1.0);\n"
       "}\n"
       "vec3 armSkinNormal(vec4 b0, vec4 b1, vec4 b2, vec3 n)\n"
       "{\n"
       "  vec3 c0 = vec3(b0.x, b1.x, b2.x);\n"
       "  vec3 c1 = vec3(b0.y, b1.y, b2.y);\n"
       "  vec3 c2 = vec3(b0.z, b1.z, b2.z);\n"
       "  vec3 a = cross(c1, c2);\n"
       "  vec3 b = cross(c2, c0);\n"
       "  vec3 c = cross(c0, c1);\n"
       "  float sgn = dot(c0, a) < 0.0 ? -1.0 : 1.0;\n"
       "  vec3 r = sgn * (a * n.x + b * n.y + c * n.z);\n"
       "  float len = length(r);\n"
       "  return len > 0.0 ? r / len : r;\n"
       "}\n"
       "vec3 armSkinTangent(vec4 b0, vec4 b1, vec4 b2, vec3 t)\n"
       "{\n"
       "  vec3 r = vec3(dot(b0.xyz, t), dot(b1.xyz, t), dot(b2.xyz, t));\n"
       "  float len = length(r);\n"
       "  return len > 0.0 ? r / len : r;\n"
       "}\n";
  return s.str();
}

vtkSkinnedPolyDataMapper::vtkSkinnedPolyDataMapper()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->ShiftScaleMethod = vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE;
}

vtkSkinnedPolyDataMapper::~vtkSkinnedPolyDataMapper() = default;

void vtkSkinnedPolyDataMapper::SetSkeletonConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSkinnedPolyDataMapper::SetSkeletonData(vtkPolyData* skeleton)
{
  this->SetInputDataInternal(1, skeleton);
}

vtkIdType vtkSkinnedPolyDataMapper::GetNumberOfJoints() const
{
  return static_cast<vtkIdType>(this->Internals->Skeleton.size());
}

void vtkSkinnedPolyDataMapper::SetVBOShiftScaleMethod(int method)
{
  if (method != vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE)
  {
    vtkWarningMacro("the VBO shift and scale stays disabled: the joint palette acts on the "
                    "mesh's own coordinates");
  }
}

int vtkSkinnedPolyDataMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    // Optional for the executive, so that a missing skeleton is our error, naming the port.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

bool vtkSkinnedPolyDataMapper::ReportError(const std::string& message)
{
  vtkInternals& in = *this->Internals;
  vtkMTimeType stamp = this->GetMTime();
  for (int port = 0; port < 2; ++port)
  {
    if (this->GetNumberOfInputConnections(port) > 0)
    {
      if (vtkDataObject* data = this->GetInputDataObject(port, 0))
      {
        stamp = std::max(stamp, data->GetMTime());
      }
    }
  }
  if (message != in.LastError || stamp != in.LastErrorStamp)
  {
    in.LastError = message;
    in.LastErrorStamp = stamp;
    vtkErrorMacro(<< message);
  }
  return false;
}

bool vtkSkinnedPolyDataMapper::PreparePose()
{
  vtkInternals& in = *this->Internals;
  in.PaletteValid = false;
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return this->ReportError("no mesh: connect one to port 0");
  }
  if (this->GetNumberOfInputConnections(1) == 0)
  {
    return this->ReportError("no skeleton: connect one to port 1 (SetSkeletonConnection)");
  }
  if (!this->Static)
  {
    // The mesh at the time requested of it, then the skeleton at the same time (whole).
    vtkAlgorithmOutput* meshConnection = this->GetInputConnection(0, 0);
    meshConnection->GetProducer()->Update(meshConnection->GetIndex());
    vtkAlgorithmOutput* connection = this->GetInputConnection(1, 0);
    vtkAlgorithm* producer = connection->GetProducer();
    const int port = connection->GetIndex();
    producer->UpdateInformation();
    vtkInformation* request = producer->GetOutputInformation(port);
    vtkInformation* meshInfo = this->GetInputInformation(0, 0);
    if (meshInfo && meshInfo->Has(SDDP::UPDATE_TIME_STEP()))
    {
      request->Set(SDDP::UPDATE_TIME_STEP(), meshInfo->Get(SDDP::UPDATE_TIME_STEP()));
    }
    else
    {
      request->Remove(SDDP::UPDATE_TIME_STEP());
    }
    request->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    request->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    request->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    producer->Update(port);
  }
  vtkPolyData* mesh = this->GetInput();
  if (!mesh)
  {
    return this->ReportError("the mesh (port 0) is not a vtkPolyData");
  }
  auto* skeleton = vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0));
  if (!skeleton)
  {
    return this->ReportError("the skeleton (port 1) is not a vtkPolyData");
  }
  if (skeleton != in.SkeletonData || skeleton->GetMTime() != in.SkeletonMTime ||
    in.PaletteMethod != this->Method)
  {
    in.SkeletonData = nullptr;
    const std::string error = armature::vtk::ReadSkeleton(skeleton, in.Skeleton);
    if (!error.empty())
    {
      return this->ReportError("invalid skeleton: " + error);
    }
    const std::string paletteError = in.BuildPalette(this->Method);
    if (!paletteError.empty())
    {
      return this->ReportError(paletteError);
    }
    in.SkeletonData = skeleton;
    in.SkeletonMTime = skeleton->GetMTime();
    in.PaletteMethod = this->Method;
    in.InstanceStamp = 0; // the instances' palettes follow
  }
  vtkDataArray* times = in.InstanceTimes;
  const vtkIdType instances = times ? times->GetNumberOfTuples() : 0;
  if (instances == 0)
  {
    if (in.Instances > 1)
    {
      // Back to one instance: the skeleton's own palette.
      in.Instances = 1;
      const std::string paletteError = in.BuildPalette(this->Method);
      if (!paletteError.empty())
      {
        in.SkeletonData = nullptr;
        return this->ReportError(paletteError);
      }
    }
  }
  else if (in.InstanceStamp == 0 || in.InstanceStamp != times->GetMTime())
  {
    in.Instances = 1;
    in.Times.resize(static_cast<std::size_t>(instances));
    for (vtkIdType i = 0; i < instances; ++i)
    {
      in.Times[i] = times->GetComponent(i, 0);
      if (times->GetNumberOfComponents() != 1 || !std::isfinite(in.Times[i]))
      {
        in.SkeletonData = nullptr;
        std::ostringstream message;
        message << "InstanceTimes must hold one finite value per instance; instance " << i << " is "
                << in.Times[i] << " (" << times->GetNumberOfComponents() << " components)";
        return this->ReportError(message.str());
      }
    }
    const std::string clipError = armature::vtk::ReadClips(skeleton->GetFieldData(), in.Clips);
    if (!clipError.empty() || this->ActiveClip >= static_cast<int>(in.Clips.size()))
    {
      in.SkeletonData = nullptr;
      std::ostringstream message;
      message << "instances are posed from the skeleton's clip " << this->ActiveClip
              << " (ActiveClip), but the skeleton has " << in.Clips.size() << " clips"
              << (clipError.empty() ? "" : ": " + clipError);
      return this->ReportError(message.str());
    }
    const std::string samplerError = in.Sampler.Prepare(
      in.Clips[static_cast<std::size_t>(this->ActiveClip)], in.Skeleton.RestLocal);
    const std::size_t joints = in.Skeleton.size();
    in.InstancePalettes.resize(joints * in.Times.size());
    in.InstanceSkinning.resize(joints * in.Times.size());
    const armature::CrowdPoseJob job{
      &in.Skeleton, &in.Sampler, in.Times, in.InstanceSkinning, in.InstancePalettes
    };
    if (!samplerError.empty() || !job.Run())
    {
      in.SkeletonData = nullptr;
      return this->ReportError(
        "the instances' poses: " + (samplerError.empty() ? job.Validate() : samplerError));
    }
    // Every instance's palette in the method's layout, one after the other.
    const std::vector<armature::Affine34<double>> palette = in.Skeleton.Palette;
    const std::vector<armature::Mat4> skinning = in.Skeleton.Skinning;
    in.InstancePalette.clear();
    for (std::size_t i = 0; i < in.Times.size(); ++i)
    {
      in.UseInstance(i);
      const std::string paletteError = in.BuildPalette(this->Method);
      if (!paletteError.empty())
      {
        in.Skeleton.Palette = palette;
        in.Skeleton.Skinning = skinning;
        in.SkeletonData = nullptr;
        return this->ReportError("instance " + std::to_string(i) + ": " + paletteError);
      }
      in.InstancePalette.insert(in.InstancePalette.end(), in.Palette.begin(), in.Palette.end());
    }
    in.Skeleton.Palette = palette;
    in.Skeleton.Skinning = skinning;
    in.Palette.swap(in.InstancePalette);
    in.Instances = in.Times.size();
    in.InstanceStamp = times->GetMTime();
  }
  if (mesh->GetNumberOfPoints() == 0)
  {
    return false; // nothing to draw, not an error
  }
  vtkIdType zero = -1;
  const std::string meshError = in.CheckMesh(mesh, zero);
  if (!meshError.empty())
  {
    return this->ReportError(meshError);
  }
  if (zero >= 0)
  {
    this->NumberOfZeroWeightVertices = zero;
    if (zero > 0)
    {
      vtkWarningMacro(<< zero << " vertices have all-zero weights and keep their rest position");
    }
  }
  // Influence attributes: one vec4 pair per set, re-mapped only when the sets change.
  if (in.MappedSets != in.NumberOfSets)
  {
    for (int s = 0; s < 2; ++s)
    {
      const std::string j = "armJoints" + std::to_string(s);
      const std::string w = "armWeights" + std::to_string(s);
      if (s < in.NumberOfSets)
      {
        this->MapDataArrayToVertexAttribute(j.c_str(),
          ("JOINTS_" + std::to_string(s)).c_str(),
          vtkDataObject::FIELD_ASSOCIATION_POINTS,
          -1);
        this->MapDataArrayToVertexAttribute(w.c_str(),
          ("WEIGHTS_" + std::to_string(s)).c_str(),
          vtkDataObject::FIELD_ASSOCIATION_POINTS,
          -1);
      }
      else
      {
        this->RemoveVertexAttributeMapping(j.c_str());
        this->RemoveVertexAttributeMapping(w.c_str());
      }
    }
    in.MappedSets = in.NumberOfSets;
  }
  in.PaletteValid = true;
  in.LastError.clear();
  return true;
}

void vtkSkinnedPolyDataMapper::ComputeBounds()
{
  this->Superclass::ComputeBounds(); // the bind pose, when the pose cannot be computed
  if (!this->GetInput() || this->GetInput()->GetNumberOfPoints() == 0 || !this->PreparePose())
  {
    return;
  }
  vtkInternals& in = *this->Internals;
  in.SkinnedBounds(this->Method, this->NormalizeWeights, this->Bounds);
  if (in.Instances > 1)
  {
    // The union of the instances' bounds.
    const std::vector<armature::Affine34<double>> palette = in.Skeleton.Palette;
    const std::vector<armature::Mat4> skinning = in.Skeleton.Skinning;
    vtkMath::UninitializeBounds(this->Bounds);
    for (std::size_t i = 0; i < in.Instances; ++i)
    {
      double b[6];
      in.UseInstance(i);
      in.SkinnedBounds(this->Method, this->NormalizeWeights, b);
      for (int k = 0; k < 3; ++k)
      {
        this->Bounds[2 * k] = i == 0 ? b[2 * k] : std::min(this->Bounds[2 * k], b[2 * k]);
        this->Bounds[2 * k + 1] =
          i == 0 ? b[2 * k + 1] : std::max(this->Bounds[2 * k + 1], b[2 * k + 1]);
      }
    }
    in.Skeleton.Palette = palette;
    in.Skeleton.Skinning = skinning;
  }
}

void vtkSkinnedPolyDataMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& in = *this->Internals;
  const int instances = in.PaletteValid ? static_cast<int>(in.Instances) : 1;
  this->NumberOfInstancesDrawn = instances;
  in.CurrentInstance = 0;
  vtkProperty* property = act->GetProperty();
  if (instances > 1 && !ren->GetSelector() && !property->GetEdgeVisibility() &&
    !property->GetVertexVisibility())
  {
    // Surfaces, lines and points: each primitive's shaders set up once, then one instanced
    // draw of the shared buffers (gl_InstanceID picks each instance's palette), as
    // vtkOpenGLGlyph3DHelper draws its glyphs.
    const int representation = property->GetRepresentation();
    for (int i = PrimitiveStart; i <= PrimitiveTriStrips; ++i)
    {
      this->DrawingVertices = false;
      this->DrawingSelection = false;
      if (this->Primitives[i].IBO->IndexCount)
      {
        this->UpdateShaders(this->Primitives[i], ren, act);
        const GLenum mode = this->GetOpenGLMode(representation, i);
        this->Primitives[i].IBO->Bind();
        glDrawElementsInstanced(mode,
          static_cast<GLsizei>(this->Primitives[i].IBO->IndexCount),
          GL_UNSIGNED_INT,
          nullptr,
          instances);
        this->Primitives[i].IBO->Release();
      }
    }
    return;
  }
  // Otherwise (picking, edges, vertices) VTK's own draw once per instance, each with its
  // palette offset.
  for (int i = 0; i < instances; ++i)
  {
    in.CurrentInstance = i;
    this->Superclass::RenderPieceDraw(ren, act);
  }
  in.CurrentInstance = 0;
}

void vtkSkinnedPolyDataMapper::SetInstanceTimes(vtkDataArray* times)
{
  if (this->Internals->InstanceTimes != times)
  {
    this->Internals->InstanceTimes = times;
    this->Internals->InstanceStamp = 0;
    this->Modified(); // the times' own changes are seen at each render, without re-uploads
  }
}

vtkDataArray* vtkSkinnedPolyDataMapper::GetInstanceTimes()
{
  return this->Internals->InstanceTimes;
}

void vtkSkinnedPolyDataMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& in = *this->Internals;
  if (!this->PreparePose())
  {
    return; // the error is reported; nothing (or an empty mesh) to draw
  }
  // The implementation's uniform limit (the context is current while rendering).
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  if (components >= 1024)
  {
    in.MaxUniformVectors = components / 4;
  }
  const int joints = static_cast<int>(in.Skeleton.size());
  const bool fits =
    static_cast<int>(in.NumberOfVectors()) + ReservedUniformVectors <= in.MaxUniformVectors;
  int storage = this->PaletteStorage;
  if (storage == AUTOMATIC)
  {
    storage = fits && joints <= this->MaximumUniformJoints ? UNIFORMS : TEXTURE_BUFFER;
  }
  else if (storage == UNIFORMS && !fits)
  {
    std::ostringstream message;
    message << "the palette of " << joints << " joints needs " << in.NumberOfVectors()
            << " uniform vectors, more than the " << in.MaxUniformVectors
            << " this OpenGL has (less " << ReservedUniformVectors
            << " for VTK): use TEXTURE_BUFFER or AUTOMATIC";
    in.PaletteValid = false;
    this->ReportError(message.str());
    return;
  }
  if (storage == TEXTURE_BUFFER)
  {
    GLint texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    if (texels > 0 && in.NumberOfVectors() > static_cast<std::size_t>(texels))
    {
      std::ostringstream message;
      message << "the palette of " << joints << " joints needs " << in.NumberOfVectors()
              << " texels, more than the " << texels << " of this OpenGL's texture buffers";
      in.PaletteValid = false;
      this->ReportError(message.str());
      return;
    }
  }
  in.Storage = storage;
  std::ostringstream key;
  key << this->Method << ' ' << storage << ' ' << (storage == UNIFORMS ? in.NumberOfVectors() : 0)
      << ' ' << in.NumberOfSets << ' ' << in.Components[0] << ' ' << in.Components[1] << ' '
      << this->NormalizeWeights;
  if (key.str() != in.ShaderKey)
  {
    in.ShaderKey = key.str();
    in.ShaderKeyTime.Modified();
  }
  this->PaletteStorageInUse = storage;
  this->Superclass::RenderPiece(ren, act);
}

void vtkSkinnedPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::RenderPieceStart(ren, act);
  vtkInternals& in = *this->Internals;
  if (in.Storage != TEXTURE_BUFFER)
  {
    return;
  }
  // The palette as a buffer texture of RGBA32F texels, re-uploaded every frame.
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  in.PaletteTexture->SetContext(window);
  in.PaletteBuffer->Upload(in.Palette, vtkOpenGLBufferObject::TextureBuffer);
  if (in.TextureVectors != in.NumberOfVectors() || !in.PaletteTexture->GetHandle())
  {
    in.PaletteTexture->CreateTextureBuffer(
      static_cast<unsigned int>(in.NumberOfVectors()), 4, VTK_FLOAT, in.PaletteBuffer);
    in.TextureVectors = in.NumberOfVectors();
  }
  in.PaletteTexture->Activate();
  in.TextureActive = true;
}

void vtkSkinnedPolyDataMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& in = *this->Internals;
  if (in.TextureActive)
  {
    in.PaletteTexture->Deactivate();
    in.TextureActive = false;
  }
  this->Superclass::RenderPieceFinish(ren, act);
}

void vtkSkinnedPolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->PaletteTexture->ReleaseGraphicsResources(window);
  this->Internals->PaletteBuffer->ReleaseGraphicsResources();
  this->Internals->TextureVectors = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

bool vtkSkinnedPolyDataMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  // The superclass first, always: it also records the light complexity the shaders are built
  // for (skipping it would build unlit shaders).
  const bool superclass = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  return superclass || cellBO.ShaderSourceTime < this->Internals->ShaderKeyTime;
}

void vtkSkinnedPolyDataMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
  vtkRenderer* ren,
  vtkActor* act)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  vtkInternals& in = *this->Internals;
  if (!in.PaletteValid || in.NumberOfSets == 0)
  {
    return;
  }
  vtkShader* vertexShader = shaders[vtkShader::Vertex];
  std::string source = vertexShader->GetSource();
  const std::size_t mainAt = source.find("void main()");
  const std::size_t bodyAt = mainAt == std::string::npos ? mainAt : source.find('{', mainAt);
  if (bodyAt == std::string::npos)
  {
    vtkErrorMacro("unexpected vertex shader template: no main() to skin in");
    return;
  }
  // In main(), locals named like VTK's attributes shadow them, so every later use of
  // vertexMC / normalMC / tangentMC (positions, clipping, lighting) sees the skinned values.
  std::string body = "\n  //ARMATURE::Skinning::Impl\n"
                     "  vec4 armB0, armB1, armB2;\n"
                     "  armBlend(armB0, armB1, armB2);\n";
  if (source.find("in vec3 normalMC;") != std::string::npos)
  {
    body += "  vec3 armNormal = armSkinNormal(armB0, armB1, armB2, normalMC);\n";
  }
  if (source.find("in vec3 tangentMC;") != std::string::npos)
  {
    body += "  vec3 armTangent = armSkinTangent(armB0, armB1, armB2, tangentMC);\n";
  }
  body += "  vec4 armVertex = armSkinPoint(armB0, armB1, armB2);\n"
          "  vec4 vertexMC = armVertex;\n";
  if (source.find("in vec3 normalMC;") != std::string::npos)
  {
    body += "  vec3 normalMC = armNormal;\n";
  }
  if (source.find("in vec3 tangentMC;") != std::string::npos)
  {
    body += "  vec3 tangentMC = armTangent;\n";
  }
  source.insert(bodyAt + 1, body);
  source.insert(mainAt, in.VertexShaderDeclarations(this->NormalizeWeights, this->Method));
  vertexShader->SetSource(source);
}

void vtkSkinnedPolyDataMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO,
  vtkRenderer* ren,
  vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkInternals& in = *this->Internals;
  vtkShaderProgram* program = cellBO.Program;
  if (!program || !in.PaletteValid)
  {
    return;
  }
  program->SetUniformi("armNumberOfJoints", static_cast<int>(in.Skeleton.size()));
  const int vectors = in.VectorsPerJoint * static_cast<int>(in.Skeleton.size());
  program->SetUniformi("armPaletteOffset", in.CurrentInstance * vectors);
  program->SetUniformi("armInstanceVectors", vectors);
  if (in.Storage == UNIFORMS)
  {
    program->SetUniform4fv("armPalette", static_cast<int>(in.NumberOfVectors()), in.Palette.data());
  }
  else if (in.TextureActive)
  {
    program->SetUniformi("armPaletteTexture", in.PaletteTexture->GetTextureUnit());
  }
}

void vtkSkinnedPolyDataMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  ++this->NumberOfMeshUploads;
  this->Superclass::BuildBufferObjects(ren, act);
}

void vtkSkinnedPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto storage = [](int s)
  { return s == UNIFORMS ? "Uniforms" : (s == TEXTURE_BUFFER ? "TextureBuffer" : "Automatic"); };
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "NormalizeWeights: " << (this->NormalizeWeights ? "On" : "Off") << "\n";
  os << indent << "PaletteStorage: " << storage(this->PaletteStorage) << "\n";
  os << indent << "MaximumUniformJoints: " << this->MaximumUniformJoints << "\n";
  os << indent << "PaletteStorageInUse: " << storage(this->PaletteStorageInUse) << "\n";
  os << indent << "NumberOfJoints: " << this->GetNumberOfJoints() << "\n";
  os << indent << "NumberOfZeroWeightVertices: " << this->NumberOfZeroWeightVertices << "\n";
  os << indent << "NumberOfMeshUploads: " << this->NumberOfMeshUploads << "\n";
  os << indent << "InstanceTimes: " << this->Internals->InstanceTimes.Get() << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "NumberOfInstancesDrawn: " << this->NumberOfInstancesDrawn << "\n";
}
