// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// STEP, LINEAR and CUBICSPLINE clips of a glTF file written here, sampled through
// vtkGLTFCharacterReader + vtkSkinningFilter, against the closed-form glTF sampling computed
// independently below (step: the last key at or before t; linear: lerp, shortest-path slerp;
// cubic: glTF's Hermite spline with tangents scaled by the key interval, quaternions
// renormalised; times outside the keys clamped). Also: TIME_STEPS is the union of the clip's
// key times and TIME_RANGE its extent, and the embedded, external-.bin and .glb containers of
// the same document read identically.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestWriter.h"

#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

enum class Mode
{
  Step,
  Linear,
  Cubic
};

/// One channel as written to the file (values as the floats stored).
struct Channel
{
  int Node;
  const char* Path; // "translation", "rotation", "scale"
  Mode Interp;
  std::vector<float> Times;
  std::vector<float> Values; // K x C, or K x 3 x C for Cubic
};

int ComponentsOf(const Channel& c)
{
  return std::string(c.Path) == "rotation" ? 4 : 3;
}

void Normalize(std::vector<double>& q)
{
  double n = 0;
  for (double x : q)
  {
    n += x * x;
  }
  n = std::sqrt(n);
  for (double& x : q)
  {
    x /= n;
  }
}

/// The glTF sampling of one channel at time t, written from the specification.
std::vector<double> SampleClosedForm(const Channel& ch, double t)
{
  const int c = ComponentsOf(ch);
  const bool rotation = c == 4;
  const std::size_t k = ch.Times.size();
  const std::size_t stride = static_cast<std::size_t>(c) * (ch.Interp == Mode::Cubic ? 3 : 1);
  const std::size_t valueAt = ch.Interp == Mode::Cubic ? static_cast<std::size_t>(c) : 0;
  auto key = [&](std::size_t i)
  {
    std::vector<double> v(static_cast<std::size_t>(c));
    for (int j = 0; j < c; ++j)
    {
      v[static_cast<std::size_t>(j)] =
        ch.Values[i * stride + valueAt + static_cast<std::size_t>(j)];
    }
    return v;
  };
  std::vector<double> out;
  if (t <= ch.Times[0])
  {
    out = key(0);
  }
  else if (t >= ch.Times[k - 1])
  {
    out = key(k - 1);
  }
  else
  {
    std::size_t i = 0;
    while (!(t < ch.Times[i + 1]))
    {
      ++i;
    }
    const double t0 = ch.Times[i], t1 = ch.Times[i + 1], dt = t1 - t0, u = (t - t0) / dt;
    const std::vector<double> a = key(i), b = key(i + 1);
    out.resize(static_cast<std::size_t>(c));
    if (ch.Interp == Mode::Step)
    {
      out = a;
    }
    else if (ch.Interp == Mode::Linear && !rotation)
    {
      for (int j = 0; j < c; ++j)
      {
        out[j] = (1 - u) * a[j] + u * b[j];
      }
    }
    else if (ch.Interp == Mode::Linear)
    {
      double d = 0;
      for (int j = 0; j < 4; ++j)
      {
        d += a[j] * b[j];
      }
      const double sign = d < 0 ? -1 : 1; // shortest path
      const double theta = std::acos(std::min(1.0, std::abs(d)));
      const double wa = std::sin((1 - u) * theta) / std::sin(theta);
      const double wb = sign * std::sin(u * theta) / std::sin(theta);
      for (int j = 0; j < 4; ++j)
      {
        out[j] = wa * a[j] + wb * b[j];
      }
    }
    else
    {
      const double u2 = u * u, u3 = u2 * u;
      for (int j = 0; j < c; ++j)
      {
        const double outTangent = ch.Values[i * stride + 2 * c + j];
        const double inTangent = ch.Values[(i + 1) * stride + j];
        out[j] = (2 * u3 - 3 * u2 + 1) * a[j] + (u3 - 2 * u2 + u) * dt * outTangent +
          (-2 * u3 + 3 * u2) * b[j] + (u3 - u2) * dt * inTangent;
      }
    }
  }
  if (rotation)
  {
    Normalize(out);
  }
  return out;
}

M16 FromTRS(const std::vector<double>& t,
  const std::vector<double>& q,
  const std::vector<double>& s)
{
  const double x = q[0], y = q[1], z = q[2], w = q[3];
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
  return Multiply(Multiply(Translation(t[0], t[1], t[2]), r), Scale(s[0], s[1], s[2]));
}

// The character: Root (translation 0 0.5 0) -> Arm (translation 0 1 0, a small rest rotation);
// a mesh node with a translation of its own, which glTF says skinning ignores.
struct Rest
{
  std::vector<double> T, R, S;
};
const Rest rests[2] = { { { 0, 0.5, 0 }, { 0, 0, 0, 1 }, { 1, 1, 1 } },
  { { 0, 1, 0 }, { 0, 0.6, 0, 0.8 }, { 1, 1, 1 } } };
const double vertices[4][3] = { { 1, 0.5, 0 }, { 1, 1.5, 0 }, { 0, 2.5, 1 }, { 1, 1, 0.25 } };
const float weights[4][4] = { { 1, 0, 0, 0 },
  { 0, 1, 0, 0 },
  { 0.25f, 0.75f, 0, 0 },
  { 0.5f, 0.5f, 0, 0 } };

/// Skinned vertices of the closed form at time t.
std::vector<std::array<double, 3>> Expected(const std::vector<Channel>& clip, double t)
{
  std::vector<double> T[2], R[2], S[2];
  for (int j = 0; j < 2; ++j)
  {
    T[j] = rests[j].T;
    R[j] = rests[j].R;
    S[j] = rests[j].S;
  }
  for (const Channel& ch : clip)
  {
    const std::vector<double> v = SampleClosedForm(ch, t);
    const std::string path = ch.Path;
    (path == "translation" ? T : path == "rotation" ? R : S)[ch.Node] = v;
  }
  const M16 world0 = FromTRS(T[0], R[0], S[0]);
  const M16 world1 = Multiply(world0, FromTRS(T[1], R[1], S[1]));
  const M16 bind0 = FromTRS(rests[0].T, rests[0].R, rests[0].S);
  const M16 bind1 = Multiply(bind0, FromTRS(rests[1].T, rests[1].R, rests[1].S));
  const std::vector<M16> skinning = { Multiply(world0, Inverse(bind0)),
    Multiply(world1, Inverse(bind1)) };
  std::vector<std::array<double, 3>> out;
  for (int v = 0; v < 4; ++v)
  {
    const int joints[2] = { 0, 1 };
    const double w[2] = { weights[v][0], weights[v][1] };
    out.push_back(SkinPoint(skinning, vertices[v], joints, w, 2));
  }
  return out;
}

std::string ChannelsJson(const std::vector<Channel>& clip, GLTFTestWriter& w, const char* name)
{
  std::string channels, samplers;
  for (std::size_t c = 0; c < clip.size(); ++c)
  {
    const Channel& ch = clip[c];
    const int in = w.Add(ch.Times, GLTF_FLOAT, "SCALAR", false, true);
    const int out = w.Add(ch.Values, GLTF_FLOAT, ComponentsOf(ch) == 4 ? "VEC4" : "VEC3");
    const char* interp = ch.Interp == Mode::Step ? "STEP"
      : ch.Interp == Mode::Linear                ? "LINEAR"
                                                 : "CUBICSPLINE";
    channels += std::string(c ? ", " : "") + "{\"sampler\": " + std::to_string(c) +
      ", \"target\": {\"node\": " + std::to_string(ch.Node) + ", \"path\": \"" + ch.Path + "\"}}";
    samplers += std::string(c ? ", " : "") + "{\"input\": " + std::to_string(in) +
      ", \"output\": " + std::to_string(out) + ", \"interpolation\": \"" + interp + "\"}";
  }
  return std::string("{\"name\": \"") + name + "\", \"channels\": [" + channels +
    "], \"samplers\": [" + samplers + "]}";
}

} // namespace

int TestGLTFInterpolation(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;

  const float h = std::sqrt(0.5f);
  const std::vector<std::vector<Channel>> clips = {
    // STEP on all three paths, with key times of their own.
    { { 1, "translation", Mode::Step, { 0, 1, 2 }, { 0, 1, 0, 0.5f, 1, 0, 0, 2, 0.25f } },
      { 1, "rotation", Mode::Step, { 0.5f, 1.5f }, { 0, 0, h, h, h, 0, 0, h } },
      { 0, "scale", Mode::Step, { 0, 3 }, { 1, 1, 1, 2, 0.5f, 1 } } },
    // LINEAR, with a rotation pair on opposite hemispheres (shortest path needed).
    { { 1, "rotation", Mode::Linear, { 0, 1, 2 }, { 0, 0, 0, 1, 0, 0, h, h, 0, -h, 0, -h } },
      { 0, "translation", Mode::Linear, { 0.25f, 1.75f }, { 0, 0.5f, 0, 1, 0.5f, -1 } } },
    // CUBICSPLINE: in-tangent, value, out-tangent per key; tangents scaled by the interval.
    { { 1,
        "rotation",
        Mode::Cubic,
        { 0, 1, 2.5f },
        { 0,
          0,
          0,
          0,
          /**/ 0,
          0,
          0,
          1,
          /**/ 0.5f,
          0,
          0.25f,
          0, //
          0.2f,
          0.1f,
          0,
          0,
          /**/ 0,
          0,
          h,
          h,
          /**/ -0.3f,
          0.2f,
          0.1f,
          0, //
          0,
          0,
          0,
          0,
          /**/ h,
          0,
          0,
          h,
          /**/ 0,
          0,
          0,
          0 } },
      { 0,
        "translation",
        Mode::Cubic,
        { 0, 2 },
        { 0,
          0,
          0,
          /**/ 0,
          0.5f,
          0,
          /**/ 1,
          0,
          0, //
          0,
          2,
          -1,
          /**/ 1,
          1,
          0.5f,
          /**/ 0,
          0,
          0 } },
      { 0,
        "scale",
        Mode::Cubic,
        { 0.5f, 1.5f },
        { 0,
          0,
          0,
          /**/ 1,
          1,
          1,
          /**/ 0.5f,
          0,
          0, //
          0,
          0,
          1,
          /**/ 1.5f,
          1,
          2,
          /**/ 0,
          0,
          0 } } },
  };
  const char* names[] = { "steps", "linear", "cubic" };

  GLTFTestWriter w;
  std::vector<float> positions;
  std::vector<std::uint8_t> joints;
  std::vector<float> weightValues;
  for (int v = 0; v < 4; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      positions.push_back(static_cast<float>(vertices[v][c]));
    }
    for (int c = 0; c < 4; ++c)
    {
      joints.push_back(static_cast<std::uint8_t>(c == 1 ? 1 : 0));
      weightValues.push_back(weights[v][c]);
    }
  }
  const int pos = w.Add(positions, GLTF_FLOAT, "VEC3", false, true);
  const int jnt = w.Add(joints, GLTF_UNSIGNED_BYTE, "VEC4");
  const int wgt = w.Add(weightValues, GLTF_FLOAT, "VEC4");
  const int idx =
    w.Add(std::vector<std::uint16_t>{ 0, 1, 2, 1, 3, 2 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  w.Nodes = "{\"name\": \"Root\", \"translation\": [0, 0.5, 0], \"children\": [1]},\n"
            "{\"name\": \"Arm\", \"translation\": [0, 1, 0], \"rotation\": [0, 0.6, 0, 0.8]},\n"
            "{\"name\": \"Body\", \"mesh\": 0, \"skin\": 0, \"translation\": [5, 5, 5]}";
  w.SceneNodes = "0, 2";
  w.Meshes =
    "{\"name\": \"body\", \"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(pos) +
    ", \"JOINTS_0\": " + std::to_string(jnt) + ", \"WEIGHTS_0\": " + std::to_string(wgt) +
    "}, \"indices\": " + std::to_string(idx) + "}]}";
  // Inverse binds: the mesh is modelled in world space around the rest pose.
  const M16 bind0 = FromTRS(rests[0].T, rests[0].R, rests[0].S);
  const M16 bind1 = Multiply(bind0, FromTRS(rests[1].T, rests[1].R, rests[1].S));
  std::vector<float> ibm = ColumnMajor(Inverse(bind0));
  const std::vector<float> ibm1 = ColumnMajor(Inverse(bind1));
  ibm.insert(ibm.end(), ibm1.begin(), ibm1.end());
  w.Skins = "{\"joints\": [0, 1], \"inverseBindMatrices\": " +
    std::to_string(w.Add(ibm, GLTF_FLOAT, "MAT4")) + "}";
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    w.Animations += (c ? ",\n" : "") + ChannelsJson(clips[c], w, names[c]);
  }

  const std::string files[4] = { tempDir + "/interpolation.gltf",
    tempDir + "/interpolation_external.gltf",
    tempDir + "/interpolation.glb",
    tempDir + "/interpolation_two_buffers.glb" };
  ARMATURE_CHECK(w.Write(files[0], GLTFTestWriter::Container::Embedded));
  ARMATURE_CHECK(w.Write(files[1], GLTFTestWriter::Container::External));
  ARMATURE_CHECK(w.Write(files[2], GLTFTestWriter::Container::GLB));
  {
    // A .glb whose data is in a second, external buffer (VTK 9.1's loader shifts the buffers
    // after the GLB chunk; the reader undoes that).
    std::string json = w.Json(std::string());
    const std::string one = "\"buffers\": [{\"byteLength\": " + std::to_string(w.Bin.size()) + "}";
    ARMATURE_CHECK(json.find(one) != std::string::npos);
    json.replace(json.find(one),
      one.size(),
      one + ", {\"byteLength\": " + std::to_string(w.Bin.size()) +
        ", \"uri\": \"interpolation_two_buffers.bin\"}");
    for (std::size_t at = json.find("{\"buffer\": 0,"); at != std::string::npos;
         at = json.find("{\"buffer\": 0,", at))
    {
      json.replace(at, 13, "{\"buffer\": 1,");
    }
    ARMATURE_CHECK(GLTFTestWriter::WriteFile(tempDir + "/interpolation_two_buffers.bin", w.Bin));
    ARMATURE_CHECK(GLTFTestWriter::WriteFile(files[3], w.GLB(json)));
  }

  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(files[0].c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));

  int failures = 0;
  double worst = 0;
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    reader->SetActiveClipName(names[c]);
    skinning->UpdateInformation();
    ARMATURE_CHECK(errors->Errors.empty());
    ARMATURE_CHECK(reader->GetNumberOfClips() == 3 && reader->GetNumberOfAnimations() == 3);

    // TIME_STEPS: the union of the channels' key times; TIME_RANGE: their extent.
    std::vector<double> keys;
    for (const Channel& ch : clips[c])
    {
      keys.insert(keys.end(), ch.Times.begin(), ch.Times.end());
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    vtkInformation* info = skinning->GetOutputInformation(0);
    const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    ARMATURE_CHECK(std::vector<double>(steps, steps + n) == keys);
    const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    ARMATURE_CHECK(range[0] == keys.front() && range[1] == keys.back());

    // Keys, between keys (uneven fractions), and clamped times outside the clip.
    std::vector<double> times = { keys.front() - 0.5, keys.back() + 10 };
    for (std::size_t k = 0; k < keys.size(); ++k)
    {
      times.push_back(keys[k]);
      if (k + 1 < keys.size())
      {
        for (const double f : { 0.01, 0.3, 0.5, 0.77, 0.999 })
        {
          times.push_back(keys[k] + f * (keys[k + 1] - keys[k]));
        }
      }
    }
    for (const double t : times)
    {
      ARMATURE_CHECK(skinning->UpdateTimeStep(t));
      auto* out = vtkPolyData::SafeDownCast(
        vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBlock(0));
      ARMATURE_CHECK(out && out->GetNumberOfPoints() == 4);
      const auto expected = Expected(clips[c], t);
      for (int v = 0; v < 4; ++v)
      {
        double p[3];
        out->GetPoint(v, p);
        const double e = std::sqrt((p[0] - expected[v][0]) * (p[0] - expected[v][0]) +
          (p[1] - expected[v][1]) * (p[1] - expected[v][1]) +
          (p[2] - expected[v][2]) * (p[2] - expected[v][2]));
        worst = std::max(worst, e);
        if (!(e <= 2e-6))
        {
          std::cerr << "clip '" << names[c] << "' t = " << t << " vertex " << v << ": got (" << p[0]
                    << ", " << p[1] << ", " << p[2] << "), expected (" << expected[v][0] << ", "
                    << expected[v][1] << ", " << expected[v][2] << ")\n";
          ++failures;
        }
      }
    }
  }
  std::cout << "max distance to the closed form: " << worst << "\n";

  // The three containers of one document read the same.
  reader->SetActiveClipName("cubic");
  ARMATURE_CHECK(skinning->UpdateTimeStep(1.3));
  vtkNew<vtkPolyData> embedded;
  embedded->DeepCopy(
    vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBlock(0));
  for (int f = 1; f < 4; ++f)
  {
    reader->SetFileName(files[f].c_str());
    ARMATURE_CHECK(skinning->UpdateTimeStep(1.3));
    auto* out = vtkPolyData::SafeDownCast(
      vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0))->GetBlock(0));
    ARMATURE_CHECK(out && out->GetNumberOfPoints() == 4 && out->GetNumberOfCells() == 2);
    for (vtkIdType v = 0; v < 4; ++v)
    {
      double p[3], q[3];
      out->GetPoint(v, p);
      embedded->GetPoint(v, q);
      ARMATURE_CHECK(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]);
    }
  }
  ARMATURE_CHECK(errors->Errors.empty());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
