// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkBVHReader on walk.bvh (CMU, 31 joints + 7 End Sites, 344 frames) and on small hand-made
// takes: joint world positions at frames and between frames equal an independent evaluation
// written here (a naive line-based reader and explicit row-major matrices, no Armature code),
// a closed-form take, every rotation order, TIME_STEPS / TIME_RANGE / DATA_TIME_STEP, Scale and
// UpAxis, NearestFrame, line ending and whitespace variants, the stored clip replaying
// identically through vtkSkeletonReader and vtkKeyframeAnimation, re-reading a changed file.
#include "vtkBVHReader.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonReader.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;
using SDDP = vtkStreamingDemandDrivenPipeline;

namespace
{

const double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Independent evaluation: a naive line-based reader and explicit matrices.

struct NaiveJoint
{
  std::string Name;
  int Parent = -1;
  double Offset[3] = { 0, 0, 0 };
  std::vector<std::string> Channels;
  int First = 0;
};

struct NaiveBVH
{
  std::vector<NaiveJoint> Joints; // End Sites included, file order
  std::vector<std::vector<double>> Frames;
  double FrameTime = 0;
};

NaiveBVH NaiveRead(const std::string& text)
{
  NaiveBVH b;
  std::istringstream in(text);
  std::string line;
  std::vector<int> open;
  int pending = -1;
  int channels = 0;
  bool motion = false;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream ss(line);
    ss.imbue(std::locale::classic());
    std::string word;
    ss >> word;
    if (motion)
    {
      if (word == "Frames:")
      {
        continue;
      }
      if (word == "Frame")
      {
        ss >> word >> b.FrameTime;
        continue;
      }
      std::istringstream vs(line);
      vs.imbue(std::locale::classic());
      std::vector<double> row;
      double v;
      while (vs >> v)
      {
        row.push_back(v);
      }
      if (!row.empty())
      {
        b.Frames.push_back(row);
      }
    }
    else if (word == "ROOT" || word == "JOINT" || word == "End")
    {
      NaiveJoint j;
      ss >> j.Name;
      if (word == "End")
      {
        j.Name = b.Joints[static_cast<std::size_t>(open.back())].Name + "_End";
      }
      j.Parent = open.empty() ? -1 : open.back();
      b.Joints.push_back(j);
      pending = static_cast<int>(b.Joints.size()) - 1;
    }
    else if (word == "{")
    {
      open.push_back(pending);
    }
    else if (word == "}")
    {
      open.pop_back();
    }
    else if (word == "OFFSET")
    {
      NaiveJoint& j = b.Joints[static_cast<std::size_t>(open.back())];
      ss >> j.Offset[0] >> j.Offset[1] >> j.Offset[2];
    }
    else if (word == "CHANNELS")
    {
      NaiveJoint& j = b.Joints[static_cast<std::size_t>(open.back())];
      int n = 0;
      ss >> n;
      j.First = channels;
      for (int i = 0; i < n; ++i)
      {
        std::string c;
        ss >> c;
        j.Channels.push_back(c);
      }
      channels += n;
    }
    else if (word == "MOTION")
    {
      motion = true;
    }
  }
  return b;
}

M16 RotAxis(int axis, double degrees)
{
  const double a = degrees * kPi / 180;
  return Rotation(a, axis == 0 ? 1 : 0, axis == 1 ? 1 : 0, axis == 2 ? 1 : 0);
}

// Local rotation (no translation) and translation of a joint at a frame.
void NaiveLocal(const NaiveJoint& j, const std::vector<double>& row, M16& rot, double t[3])
{
  rot = Identity();
  for (int i = 0; i < 3; ++i)
  {
    t[i] = j.Offset[i];
  }
  for (std::size_t i = 0; i < j.Channels.size(); ++i)
  {
    const double v = row[static_cast<std::size_t>(j.First) + i];
    const std::string& c = j.Channels[i];
    const int axis = c[0] - 'X';
    if (c.substr(1) == "position")
    {
      t[axis] += v;
    }
    else
    {
      rot = Multiply(rot, RotAxis(axis, v));
    }
  }
}

M16 WithTranslation(M16 m, const double t[3])
{
  m[3] = t[0];
  m[7] = t[1];
  m[11] = t[2];
  return m;
}

// R0 * exp(a * log(R0^T R1)): slerp of rotation matrices without quaternions.
M16 MatrixSlerp(const M16& r0, const M16& r1, double a)
{
  M16 r0t = Identity();
  for (int i = 0; i < 3; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      r0t[4 * i + k] = r0[4 * k + i];
    }
  }
  const M16 rel = Multiply(r0t, r1);
  const double cosAngle = std::max(-1.0, std::min(1.0, (rel[0] + rel[5] + rel[10] - 1) / 2));
  const double angle = std::acos(cosAngle);
  if (angle < 1e-12)
  {
    return r0;
  }
  double axis[3] = { rel[9] - rel[6], rel[2] - rel[8], rel[4] - rel[1] };
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  return Multiply(r0, Rotation(a * angle, axis[0] / n, axis[1] / n, axis[2] / n));
}

// World joint positions at time t (clamped), lerp/slerp between frames or the nearest frame.
std::vector<std::array<double, 3>> NaivePositions(const NaiveBVH& b, double t, bool nearest)
{
  const int frames = static_cast<int>(b.Frames.size());
  double u = t / b.FrameTime;
  u = std::max(0.0, std::min(u, frames - 1.0));
  int f0 = static_cast<int>(std::floor(u));
  double a = u - f0;
  if (nearest)
  {
    f0 = static_cast<int>(std::floor(u + 0.5));
    a = 0;
  }
  f0 = std::min(f0, frames - 1);
  const int f1 = std::min(f0 + 1, frames - 1);
  std::vector<M16> world(b.Joints.size());
  std::vector<std::array<double, 3>> positions(b.Joints.size());
  for (std::size_t j = 0; j < b.Joints.size(); ++j)
  {
    M16 r0, r1;
    double t0[3], t1[3], tt[3];
    NaiveLocal(b.Joints[j], b.Frames[static_cast<std::size_t>(f0)], r0, t0);
    NaiveLocal(b.Joints[j], b.Frames[static_cast<std::size_t>(f1)], r1, t1);
    for (int i = 0; i < 3; ++i)
    {
      tt[i] = (1 - a) * t0[i] + a * t1[i];
    }
    const M16 local = WithTranslation(a > 0 ? MatrixSlerp(r0, r1, a) : r0, tt);
    const int p = b.Joints[j].Parent;
    world[j] = p < 0 ? local : Multiply(world[static_cast<std::size_t>(p)], local);
    positions[j] = { world[j][3], world[j][7], world[j][11] };
  }
  return positions;
}

std::string Slurp(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string ReplaceAll(const std::string& s, const std::string& from, const std::string& to)
{
  std::string r;
  std::size_t pos = 0, hit;
  while ((hit = s.find(from, pos)) != std::string::npos)
  {
    r += s.substr(pos, hit - pos) + to;
    pos = hit + from.size();
  }
  return r + s.substr(pos);
}

// Max |reader point - transform(naive)| over joints, where transform = scale then axes (for a
// Z-up file, (x, y, z) -> (x, z, -y)).
double MaxPositionError(vtkPolyData* out,
  const std::vector<std::array<double, 3>>& naive,
  double scale = 1.0,
  bool zUp = false)
{
  if (out->GetNumberOfPoints() != static_cast<vtkIdType>(naive.size()))
  {
    std::cerr << "joint count " << out->GetNumberOfPoints() << " != " << naive.size() << "\n";
    return 1e300;
  }
  double worst = 0;
  for (std::size_t j = 0; j < naive.size(); ++j)
  {
    double p[3];
    out->GetPoint(static_cast<vtkIdType>(j), p);
    double e[3] = { scale * naive[j][0], scale * naive[j][1], scale * naive[j][2] };
    if (zUp)
    {
      const double y = e[1];
      e[1] = e[2];
      e[2] = -y;
    }
    for (int i = 0; i < 3; ++i)
    {
      worst = std::max(worst, std::abs(p[i] - e[i]));
    }
  }
  return worst;
}

// Names and parents equal the naive reader's; the PoseWorld array agrees with the points.
bool SameHierarchy(vtkPolyData* out, const NaiveBVH& b)
{
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("JointName"));
  vtkDataArray* parents = out->GetPointData()->GetArray("JointParent");
  vtkDataArray* world = out->GetPointData()->GetArray("PoseWorld");
  if (!names || !parents || !world ||
    out->GetNumberOfPoints() != static_cast<vtkIdType>(b.Joints.size()))
  {
    std::cerr << "missing skeleton arrays or wrong joint count\n";
    return false;
  }
  for (std::size_t j = 0; j < b.Joints.size(); ++j)
  {
    const vtkIdType id = static_cast<vtkIdType>(j);
    double p[3];
    out->GetPoint(id, p);
    if (names->GetValue(id) != b.Joints[j].Name ||
      parents->GetComponent(id, 0) != b.Joints[j].Parent || world->GetComponent(id, 3) != p[0] ||
      world->GetComponent(id, 7) != p[1] || world->GetComponent(id, 11) != p[2])
    {
      std::cerr << "joint " << j << ": '" << names->GetValue(id) << "' parent "
                << parents->GetComponent(id, 0) << ", expected '" << b.Joints[j].Name << "' parent "
                << b.Joints[j].Parent << "\n";
      return false;
    }
  }
  // One line per non-root joint.
  vtkIdType bones = 0;
  for (const NaiveJoint& j : b.Joints)
  {
    bones += j.Parent >= 0 ? 1 : 0;
  }
  return out->GetNumberOfLines() == bones;
}

const char* const kTiny =
  "HIERARCHY\n"
  "ROOT Root\n"
  "{\n"
  "  OFFSET 1 2 3\n"
  "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
  "  JOINT Child\n"
  "  {\n"
  "    OFFSET 1 0 0\n"
  "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
  "    End Site\n"
  "    {\n"
  "      OFFSET 0 2 0\n"
  "    }\n"
  "  }\n"
  "}\n"
  "MOTION\n"
  "Frames: 2\n"
  "Frame Time: 0.5\n"
  "10 20 30 90 0 0 0 0 0\n"
  "0 0 0 0 0 0 90 0 0\n";

// Every rotation order, a 6-channel joint with rotations listed before positions, a joint with
// only position channels, a two-root forest, several End Sites on one joint.
const char* const kOrders =
  "HIERARCHY\n"
  "ROOT Pelvis\n"
  "{\n"
  "  OFFSET 0.5 1 -0.25\n"
  "  CHANNELS 6 Zrotation Xposition Xrotation Yposition Yrotation Zposition\n"
  "  JOINT A\n"
  "  {\n"
  "    OFFSET 0 1 0\n"
  "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
  "    JOINT B\n"
  "    {\n"
  "      OFFSET 0 1.5 0.5\n"
  "      CHANNELS 3 Zrotation Yrotation Xrotation\n"
  "      JOINT C\n"
  "      {\n"
  "        OFFSET 1 0 0\n"
  "        CHANNELS 3 Yrotation Xrotation Zrotation\n"
  "        JOINT D\n"
  "        {\n"
  "          OFFSET 0 0 1\n"
  "          CHANNELS 3 Xrotation Yrotation Zrotation\n"
  "          End Site\n"
  "          {\n"
  "            OFFSET 0.3 0.2 0.1\n"
  "          }\n"
  "        }\n"
  "      }\n"
  "    }\n"
  "  }\n"
  "  JOINT E\n"
  "  {\n"
  "    OFFSET -1 0 0\n"
  "    CHANNELS 3 Xrotation Zrotation Yrotation\n"
  "    JOINT F\n"
  "    {\n"
  "      OFFSET 0 -1 0\n"
  "      CHANNELS 3 Yrotation Zrotation Xrotation\n"
  "      End Site\n"
  "      {\n"
  "        OFFSET 0 -0.5 0\n"
  "      }\n"
  "    }\n"
  "    JOINT Slider\n"
  "    {\n"
  "      OFFSET 0 0 -1\n"
  "      CHANNELS 3 Zposition Xposition Yposition\n"
  "      End Site\n"
  "      {\n"
  "        OFFSET 0 0 -0.5\n"
  "      }\n"
  "    }\n"
  "  }\n"
  "}\n"
  "ROOT Prop\n"
  "{\n"
  "  OFFSET 3 0 0\n"
  "  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"
  "  End Site\n"
  "  {\n"
  "    OFFSET 0 1 0\n"
  "  }\n"
  "}\n"
  "MOTION\n"
  "Frames: 3\n"
  "Frame Time: 0.04\n"
  "30 0.1 -40 0.2 50 0.3 10 20 30 -60 45 15 170 -80 35 5 -25 65 "
  "-120 40 100 15 -35 55 0.5 0.25 -0.5 1 2 3 30 60 90\n"
  "-170 -0.2 80 0.4 -20 -0.1 -100 35 5 60 -45 -15 -175 70 -35 -5 25 -65 "
  "-60 10 40 -15 35 -55 -0.5 0.75 0.5 -1 0 2 10 -20 -40\n"
  "175 0 0 0 0 0 0 0 0 0 0 0 179 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 179\n";

} // namespace

int TestBVHReader(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;
  const std::string walkPath = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  const std::string walkText = Slurp(walkPath);
  ARMATURE_CHECK(!walkText.empty());
  const NaiveBVH walk = NaiveRead(walkText);
  ARMATURE_CHECK(walk.Joints.size() == 38 && walk.Frames.size() == 344);
  const double ft = walk.FrameTime;

  // --- walk.bvh: information, hierarchy, positions at frames and between frames -----------
  vtkNew<vtkBVHReader> reader;
  vtkNew<ErrorObserver> errors;
  errors->Observe(reader);
  reader->SetFileName(walkPath.c_str());
  const auto start = std::chrono::steady_clock::now();
  reader->UpdateInformation();
  const double readSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "walk.bvh read in " << readSeconds * 1e3 << " ms\n";
  ARMATURE_CHECK(errors->Errors.empty() && errors->Warnings.empty());
  ARMATURE_CHECK(reader->GetNumberOfFrames() == 344);
  ARMATURE_CHECK(reader->GetNumberOfJoints() == 38);
  ARMATURE_CHECK(reader->GetNumberOfChannels() == 96);
  ARMATURE_CHECK(reader->GetFrameTime() == 0.0083333);
  ARMATURE_CHECK_NEAR(reader->GetDuration(), 343 * 0.0083333, 1e-15);
  ARMATURE_CHECK(std::string(reader->GetJointName(0)) == "Hips");
  ARMATURE_CHECK(std::string(reader->GetJointChannels(0)) ==
    "Xposition Yposition Zposition Zrotation Yrotation Xrotation");
  ARMATURE_CHECK(std::string(reader->GetJointName(6)) == "LeftToeBase_End");
  ARMATURE_CHECK(reader->GetJointIsEndSite(6) && !reader->GetJointIsEndSite(5));
  ARMATURE_CHECK(std::string(reader->GetJointChannels(6)).empty());
  ARMATURE_CHECK(reader->GetJointParent(6) == 5 && reader->GetJointParent(0) == -1);
  ARMATURE_CHECK(reader->GetJointName(38) == nullptr && reader->GetJointParent(-1) == -2);
  double offset[3];
  ARMATURE_CHECK(
    reader->GetJointOffset(2, offset) && offset[0] == 1.65674 && offset[1] == -1.80282);

  vtkInformation* info = reader->GetOutputInformation(0);
  ARMATURE_CHECK(info->Length(SDDP::TIME_STEPS()) == 344);
  const double* steps = info->Get(SDDP::TIME_STEPS());
  for (int k = 0; k < 344; ++k)
  {
    ARMATURE_CHECK(steps[k] == k * 0.0083333);
  }
  double range[2];
  info->Get(SDDP::TIME_RANGE(), range);
  ARMATURE_CHECK(range[0] == 0 && range[1] == 343 * 0.0083333);

  // Plain Update(): frame 0.
  reader->Update();
  ARMATURE_CHECK(SameHierarchy(reader->GetOutput(), walk));
  ARMATURE_CHECK(MaxPositionError(reader->GetOutput(), NaivePositions(walk, 0, false)) < 1e-9);

  const double walkTimes[] = { 0,
    ft,
    17 * ft,
    100 * ft,
    343 * ft, // frames
    0.25 * ft,
    10.3 * ft,
    57.5 * ft,
    200.75 * ft,
    342.9 * ft, // between frames
    -1.0,
    100.0 }; // clamped
  for (double t : walkTimes)
  {
    ARMATURE_CHECK(reader->UpdateTimeStep(t));
    vtkPolyData* out = reader->GetOutput();
    ARMATURE_CHECK(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t);
    const double e = MaxPositionError(out, NaivePositions(walk, t, false));
    if (!(e < 1e-9))
    {
      std::cerr << "walk.bvh at t = " << t << ": max position error " << e << "\n";
      return EXIT_FAILURE;
    }
  }
  // Between frames the pose really is in between (not a frame).
  {
    reader->UpdateTimeStep(10.5 * ft);
    const auto f10 = NaivePositions(walk, 10 * ft, false);
    const auto f11 = NaivePositions(walk, 11 * ft, false);
    double moved = 0;
    for (std::size_t j = 0; j < f10.size(); ++j)
    {
      moved = std::max(moved, std::abs(f10[j][2] - f11[j][2]));
    }
    ARMATURE_CHECK(moved > 1e-3);
    ARMATURE_CHECK(MaxPositionError(reader->GetOutput(), f10) > 1e-4);
    ARMATURE_CHECK(MaxPositionError(reader->GetOutput(), f11) > 1e-4);
  }
  ARMATURE_CHECK(errors->Errors.empty());

  // --- NearestFrame -------------------------------------------------------------------------
  reader->NearestFrameOn();
  for (double t : { 10.3 * ft, 10.6 * ft, 0.2 * ft, 342.7 * ft, 500.0 })
  {
    ARMATURE_CHECK(reader->UpdateTimeStep(t));
    ARMATURE_CHECK(MaxPositionError(reader->GetOutput(), NaivePositions(walk, t, true)) < 1e-9);
  }
  reader->UpdateTimeStep(10.6 * ft);
  ARMATURE_CHECK(
    MaxPositionError(reader->GetOutput(), NaivePositions(walk, 11 * ft, false)) < 1e-9);
  reader->NearestFrameOff();

  // --- Scale and UpAxis ----------------------------------------------------------------------
  for (const bool zUp : { false, true })
  {
    vtkNew<vtkBVHReader> converted;
    converted->SetFileName(walkPath.c_str());
    converted->SetScale(0.01);
    zUp ? converted->SetUpAxisToZ() : converted->SetUpAxisToY();
    for (double t : { 0.0, 33 * ft, 120.4 * ft })
    {
      ARMATURE_CHECK(converted->UpdateTimeStep(t));
      ARMATURE_CHECK(MaxPositionError(
                       converted->GetOutput(), NaivePositions(walk, t, false), 0.01, zUp) < 1e-11);
    }
    converted->GetJointOffset(2, offset);
    ARMATURE_CHECK_NEAR(offset[1], zUp ? 0.0062477 : -0.0180282, 1e-15);
  }

  // --- Closed form -----------------------------------------------------------------------------
  const std::string tinyPath = tempDir + "/TestBVHReader_tiny.bvh";
  WriteText(tinyPath, kTiny);
  {
    vtkNew<vtkBVHReader> tiny;
    tiny->SetFileName(tinyPath.c_str());
    struct Expected
    {
      double Time;
      double P[3][3];
    };
    const double h = std::sqrt(0.5);
    const Expected expected[] = {
      { 0.0, { { 11, 22, 33 }, { 11, 23, 33 }, { 9, 23, 33 } } },
      { 0.5, { { 1, 2, 3 }, { 2, 2, 3 }, { 0, 2, 3 } } },
      { 0.25, { { 6, 12, 18 }, { 6 + h, 12 + h, 18 }, { 4 + h, 12 + h, 18 } } },
    };
    for (const Expected& e : expected)
    {
      ARMATURE_CHECK(tiny->UpdateTimeStep(e.Time));
      for (int j = 0; j < 3; ++j)
      {
        double p[3];
        tiny->GetOutput()->GetPoint(j, p);
        for (int i = 0; i < 3; ++i)
        {
          ARMATURE_CHECK_NEAR(p[i], e.P[j][i], 1e-12);
        }
      }
    }
  }

  // --- Rotation orders, channel orders, forests ---------------------------------------------
  const std::string ordersPath = tempDir + "/TestBVHReader_orders.bvh";
  WriteText(ordersPath, kOrders);
  {
    const NaiveBVH orders = NaiveRead(kOrders);
    vtkNew<vtkBVHReader> r;
    r->SetFileName(ordersPath.c_str());
    // Large rotations between frames (e.g. 170 -> -170 degrees) take the short way.
    for (double t : { 0.0, 0.04, 0.08, 0.01, 0.02, 0.055, 0.079, 0.5 })
    {
      ARMATURE_CHECK(r->UpdateTimeStep(t));
      ARMATURE_CHECK(SameHierarchy(r->GetOutput(), orders));
      const double e = MaxPositionError(r->GetOutput(), NaivePositions(orders, t, false));
      if (!(e < 1e-12))
      {
        std::cerr << "orders at t = " << t << ": max position error " << e << "\n";
        return EXIT_FAILURE;
      }
    }
    ARMATURE_CHECK(std::string(r->GetJointChannels(0)) ==
      "Zrotation Xposition Xrotation Yposition Yrotation Zposition");
    ARMATURE_CHECK(std::string(r->GetJointName(11)) == "Prop");
  }

  // --- Line endings and whitespace: the same take, the same output bits -----------------------
  {
    reader->UpdateTimeStep(77.3 * ft);
    vtkNew<vtkPolyData> reference;
    reference->DeepCopy(reader->GetOutput());
    const std::string lf = ReplaceAll(walkText, "\r\n", "\n");
    std::string noFinal = lf;
    while (!noFinal.empty() && (noFinal.back() == '\n' || noFinal.back() == '\r'))
    {
      noFinal.pop_back();
    }
    const std::string variants[] = {
      lf,
      ReplaceAll(lf, "\n", "\r\n"),                             // CRLF everywhere
      ReplaceAll(lf, " ", "\t"),                                // tabs as separators
      ReplaceAll(lf, "\n", " \t \n"),                           // trailing blanks
      ReplaceAll(ReplaceAll(lf, "\n", "  \r\n"), "\t", "    "), // spaces, CRLF, trailing
      noFinal,                                                  // no final newline
      "\xEF\xBB\xBF" + noFinal + "   ",                         // BOM, trailing blanks, no newline
    };
    int v = 0;
    for (const std::string& text : variants)
    {
      const std::string path = tempDir + "/TestBVHReader_variant" + std::to_string(v) + ".bvh";
      WriteText(path, text);
      vtkNew<vtkBVHReader> r;
      vtkNew<ErrorObserver> e;
      e->Observe(r);
      r->SetFileName(path.c_str());
      ARMATURE_CHECK(r->UpdateTimeStep(77.3 * ft));
      ARMATURE_CHECK(e->Errors.empty());
      vtkPolyData* out = r->GetOutput();
      ARMATURE_CHECK(out->GetNumberOfPoints() == reference->GetNumberOfPoints());
      for (vtkIdType j = 0; j < out->GetNumberOfPoints(); ++j)
      {
        double a[3], b[3];
        out->GetPoint(j, a);
        reference->GetPoint(j, b);
        if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
        {
          std::cerr << "variant " << v << " differs at joint " << j << "\n";
          return EXIT_FAILURE;
        }
      }
      ++v;
    }
  }

  // --- The stored clip replays identically ----------------------------------------------------
  {
    reader->UpdateTimeStep(0);
    vtkFieldData* fd = reader->GetOutput()->GetFieldData();
    auto* clipNames = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ClipNames"));
    ARMATURE_CHECK(
      clipNames && clipNames->GetNumberOfValues() == 1 && clipNames->GetValue(0) == "walk");
    // Hips: translation + rotation; 30 other joints: rotation; End Sites: nothing.
    ARMATURE_CHECK(fd->GetArray("ClipChannels")->GetNumberOfTuples() == 32);

    const std::string saved = tempDir + "/TestBVHReader_walk.vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(saved.c_str());
    ARMATURE_CHECK(writer->Write() == 1);

    vtkNew<vtkSkeletonReader> replay;
    replay->SetFileName(saved.c_str());
    replay->UpdateInformation();
    ARMATURE_CHECK(replay->GetNumberOfClips() == 1);
    vtkInformation* rinfo = replay->GetOutputInformation(0);
    ARMATURE_CHECK(rinfo->Length(SDDP::TIME_STEPS()) == 344);
    double rrange[2];
    rinfo->Get(SDDP::TIME_RANGE(), rrange);
    ARMATURE_CHECK(rrange[0] == range[0] && rrange[1] == range[1]);

    vtkNew<vtkKeyframeAnimation> animation;
    animation->SetInputConnection(reader->GetOutputPort());
    for (double t : { 0.0, 5 * ft, 10.3 * ft, 57.5 * ft, 200.75 * ft, 343 * ft, 2.0 })
    {
      ARMATURE_CHECK(reader->UpdateTimeStep(t));
      ARMATURE_CHECK(replay->UpdateTimeStep(t));
      ARMATURE_CHECK(animation->UpdateTimeStep(t));
      for (vtkPolyData* other : { replay->GetOutput(), animation->GetOutput() })
      {
        ARMATURE_CHECK(other->GetNumberOfPoints() == 38);
        for (vtkIdType j = 0; j < 38; ++j)
        {
          double a[3], b[3];
          reader->GetOutput()->GetPoint(j, a);
          other->GetPoint(j, b);
          for (int i = 0; i < 3; ++i)
          {
            ARMATURE_CHECK_NEAR(a[i], b[i], 1e-10);
          }
        }
      }
    }

    // StoreClip off: no clip arrays.
    reader->StoreClipOff();
    reader->UpdateTimeStep(0);
    ARMATURE_CHECK(!reader->GetOutput()->GetFieldData()->GetAbstractArray("ClipNames"));
    reader->StoreClipOn();
    reader->UpdateTimeStep(0);
    ARMATURE_CHECK(reader->GetOutput()->GetFieldData()->GetAbstractArray("ClipNames"));
  }

  // --- A changed file is re-read --------------------------------------------------------------
  {
    const std::string path = tempDir + "/TestBVHReader_changing.bvh";
    WriteText(path, kTiny);
    vtkNew<vtkBVHReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    ARMATURE_CHECK(r->GetOutput()->GetNumberOfPoints() == 3);
    WriteText(path, kOrders);
    r->Modified();
    r->Update();
    ARMATURE_CHECK(r->GetOutput()->GetNumberOfPoints() == 13);
    ARMATURE_CHECK(r->GetNumberOfFrames() == 3);
  }

  // --- PrintSelf --------------------------------------------------------------------------------
  {
    std::ostringstream os;
    reader->SetScale(2.5);
    reader->Print(os);
    const std::string s = os.str();
    for (const char* what : { "FileName: ",
           "walk.bvh",
           "Scale: 2.5",
           "UpAxis: Y_UP",
           "NearestFrame: Off",
           "StoreClip: On",
           "NumberOfFrames: 344",
           "NumberOfJoints: 38" })
    {
      if (s.find(what) == std::string::npos)
      {
        std::cerr << "PrintSelf lacks '" << what << "':\n" << s;
        return EXIT_FAILURE;
      }
    }
  }
  ARMATURE_CHECK(errors->Errors.empty());
  return EXIT_SUCCESS;
}
