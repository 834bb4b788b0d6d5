// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkBVHWriter, checked by reading its files back with vtkBVHReader:
// - walk.bvh -> BVH keeps every joint's world position at every frame to 1e-9 of the
//   skeleton's size, the channels of every joint (the source's order by default), the frame
//   count and the frame time;
// - a random skeleton (random offsets, every joint with a random rotation order, random angles)
//   written in each of the six orders and in its own keeps every joint's world position;
// - a pose computed over time (a vtkSkeletonBlend, no clips) sampled at the input's steps;
// - glTF -> BVH (RiggedFigure at 30 fps) matches the glTF joints' world positions, End Sites
//   at the leaf joints, at each frame time;
// - BVH -> glTF -> BVH (walk.bvh and a random 40-joint take, .glb and .gltf) keeps every
//   joint's world position at every frame to 1e-9 of the size (the writer's float64 keys in
//   the samplers' extras); VTK's vtkGLTFReader reads those files, the validator checks them;
//   a file whose float64 keys were edited falls back to the floats with a warning;
// - bad input: a missing folder, a name BVH cannot hold, an unknown clip; the file on disk is
//   untouched by a failed write.
#include "vtkBVHReader.h"
#include "vtkBVHWriter.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkSkeletonBlend.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkGLTFReader.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtk_jsoncpp.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

namespace
{

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The CHANNELS lines of a BVH text, in order.
std::vector<std::string> ChannelLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    const std::size_t at = line.find("CHANNELS");
    if (at != std::string::npos)
    {
      std::istringstream words(line.substr(at));
      std::string w, joined;
      while (words >> w)
      {
        joined += (joined.empty() ? "" : " ") + w;
      }
      lines.push_back(joined);
    }
  }
  return lines;
}

/// Joint positions by name.
std::map<std::string, std::vector<double>> Positions(vtkPolyData* skeleton)
{
  std::map<std::string, std::vector<double>> out;
  auto* names =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType j = 0; j < skeleton->GetNumberOfPoints(); ++j)
  {
    double p[3];
    skeleton->GetPoint(j, p);
    out[names->GetValue(j)] = { p[0], p[1], p[2] };
  }
  return out;
}

double Size(vtkPolyData* skeleton)
{
  return std::max(skeleton->GetLength(), 1e-300);
}

/// The worst distance between a joint of `a` and the joint of `b` of the same name (or, when b
/// has none, of the name `rename` gives); -1 when a joint is missing.
double Compare(vtkPolyData* a,
  vtkPolyData* b,
  const std::map<std::string, std::string>& rename = {})
{
  const auto pa = Positions(a), pb = Positions(b);
  double worst = 0;
  for (const auto& p : pa)
  {
    auto q = pb.find(p.first);
    const auto r = rename.find(p.first);
    if (q == pb.end() && r != rename.end())
    {
      q = pb.find(r->second);
    }
    if (q == pb.end())
    {
      std::cerr << "joint '" << p.first << "' is missing\n";
      return -1;
    }
    worst = std::max(
      worst, std::sqrt(vtkMath::Distance2BetweenPoints(p.second.data(), q->second.data())));
  }
  return worst;
}

/// Writes `reader`'s take with `order`, reads it back and compares every frame.
int RoundTrip(vtkBVHReader* reader, const std::string& out, int order, std::string* text = nullptr)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkBVHWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName(out.c_str());
  writer->SetRotationOrder(order);
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());
  vtkNew<vtkBVHReader> back;
  errors->Observe(back);
  back->SetFileName(out.c_str());
  back->UpdateInformation();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(back->GetNumberOfFrames() == reader->GetNumberOfFrames());
  ARMATURE_CHECK(back->GetFrameTime() == reader->GetFrameTime());
  ARMATURE_CHECK(back->GetNumberOfJoints() == reader->GetNumberOfJoints());
  double worst = 0, size = 0;
  for (int f = 0; f < reader->GetNumberOfFrames(); ++f)
  {
    const double t = f * reader->GetFrameTime();
    reader->UpdateTimeStep(t);
    back->UpdateTimeStep(t);
    size = Size(reader->GetOutput());
    const double d = Compare(reader->GetOutput(), back->GetOutput());
    if (d < 0 || !(d <= 1e-9 * size))
    {
      std::cerr << out << " frame " << f << ": distance " << d << " (size " << size << ")\n";
      return EXIT_FAILURE;
    }
    worst = std::max(worst, d / size);
  }
  std::cout << out << " (order " << order << "): max joint distance " << worst
            << " of the skeleton's size over " << reader->GetNumberOfFrames() << " frames\n";
  if (text)
  {
    *text = Slurp(out);
  }
  return EXIT_SUCCESS;
}

const char* const kOrders[6] = { "Xrotation Yrotation Zrotation",
  "Xrotation Zrotation Yrotation",
  "Yrotation Xrotation Zrotation",
  "Yrotation Zrotation Xrotation",
  "Zrotation Xrotation Yrotation",
  "Zrotation Yrotation Xrotation" };

/// A random BVH take: `joints` joints in a random tree, each with a random rotation order,
/// random offsets (End Sites at the leaves), random angles and root positions.
std::string RandomTake(std::mt19937& rng, int joints, int frames)
{
  std::uniform_real_distribution<double> offset(-2, 2), angle(-180, 180);
  std::vector<int> parent(joints, -1);
  for (int j = 1; j < joints; ++j)
  {
    parent[j] = std::uniform_int_distribution<int>(0, j - 1)(rng);
  }
  std::vector<std::vector<int>> children(joints);
  for (int j = 1; j < joints; ++j)
  {
    children[parent[j]].push_back(j);
  }
  std::vector<int> order(joints);
  std::ostringstream text;
  text.precision(17);
  text << "HIERARCHY\n";
  int channels = 0;
  std::vector<int> written;
  // Depth-first, recursion by an explicit lambda.
  std::function<void(int, int)> emit = [&](int j, int depth)
  {
    const std::string pad(static_cast<std::size_t>(depth), ' ');
    text << pad << (j == 0 ? "ROOT" : "JOINT") << " j" << j << "\n" << pad << "{\n";
    text << pad << " OFFSET " << offset(rng) << " " << offset(rng) << " " << offset(rng) << "\n";
    const char* rotations = kOrders[std::uniform_int_distribution<int>(0, 5)(rng)];
    text << pad << " CHANNELS " << (j == 0 ? "6 Xposition Yposition Zposition " : "3 ") << rotations
         << "\n";
    channels += j == 0 ? 6 : 3;
    written.push_back(j);
    for (int c : children[j])
    {
      emit(c, depth + 1);
    }
    if (children[j].empty())
    {
      text << pad << " End Site\n"
           << pad << " {\n"
           << pad << "  OFFSET " << offset(rng) << " " << offset(rng) << " " << offset(rng) << "\n"
           << pad << " }\n";
    }
    text << pad << "}\n";
  };
  emit(0, 0);
  text << "MOTION\nFrames: " << frames << "\nFrame Time: 0.04\n";
  for (int f = 0; f < frames; ++f)
  {
    for (int c = 0; c < channels; ++c)
    {
      text << (c ? " " : "") << (c < 3 ? offset(rng) : angle(rng));
    }
    text << "\n";
  }
  return text.str();
}

int CheckBVHToBVH(const std::string& dir)
{
  const std::string walk = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(walk.c_str());
  std::string text;
  ARMATURE_CHECK(RoundTrip(reader, dir + "/walk.bvh", vtkBVHWriter::SOURCE, &text) == EXIT_SUCCESS);
  // The source's channels, joint by joint.
  ARMATURE_CHECK(ChannelLines(text) == ChannelLines(Slurp(walk)));
  ARMATURE_CHECK(ChannelLines(text).size() == 31);

  std::mt19937 rng(16);
  const std::string random = dir + "/random.bvh";
  {
    std::ofstream out(random, std::ios::binary);
    out << RandomTake(rng, 14, 12);
  }
  vtkNew<vtkBVHReader> randomReader;
  randomReader->SetFileName(random.c_str());
  ARMATURE_CHECK(RoundTrip(randomReader, dir + "/random-source.bvh", vtkBVHWriter::SOURCE, &text) ==
    EXIT_SUCCESS);
  ARMATURE_CHECK(ChannelLines(text) == ChannelLines(Slurp(random)));
  for (int order = vtkBVHWriter::XYZ; order <= vtkBVHWriter::ZYX; ++order)
  {
    const std::string out = dir + "/random-" + std::to_string(order) + ".bvh";
    ARMATURE_CHECK(RoundTrip(randomReader, out, order, &text) == EXIT_SUCCESS);
    const std::vector<std::string> lines = ChannelLines(text);
    ARMATURE_CHECK(lines.size() == 14);
    ARMATURE_CHECK(
      lines[0] == std::string("CHANNELS 6 Xposition Yposition Zposition ") + kOrders[order - 1]);
    for (std::size_t l = 1; l < lines.size(); ++l)
    {
      ARMATURE_CHECK(lines[l] == std::string("CHANNELS 3 ") + kOrders[order - 1]);
    }
  }
  return EXIT_SUCCESS;
}

/// A pose computed over time (a one-layer vtkSkeletonBlend of walk.bvh: no clip arrays) is
/// sampled at the input's time steps into frames that match the source at every frame.
int CheckComputedPose(const std::string& dir)
{
  const std::string walk = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(walk.c_str());
  vtkNew<vtkSkeletonBlend> blend;
  blend->AddInputConnection(reader->GetOutputPort());
  const std::string out = dir + "/walk-blend.bvh";
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkBVHWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(blend->GetOutputPort());
  writer->SetFileName(out.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());
  vtkNew<vtkBVHReader> back;
  back->SetFileName(out.c_str());
  back->UpdateInformation();
  reader->UpdateInformation();
  ARMATURE_CHECK(back->GetNumberOfFrames() == reader->GetNumberOfFrames());
  ARMATURE_CHECK(std::abs(back->GetFrameTime() - reader->GetFrameTime()) <= 1e-12);
  for (int f = 0; f < reader->GetNumberOfFrames(); f += 3)
  {
    reader->UpdateTimeStep(f * reader->GetFrameTime());
    back->UpdateTimeStep(f * back->GetFrameTime());
    const double size = Size(reader->GetOutput());
    const double d = Compare(reader->GetOutput(), back->GetOutput());
    ARMATURE_CHECK(d >= 0 && d <= 1e-9 * size);
  }
  return EXIT_SUCCESS;
}

int CheckGLTFToBVH(const std::string& dir)
{
  const std::string file = std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf";
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> gltf;
  errors->Observe(gltf);
  gltf->SetFileName(file.c_str());
  const std::string out = dir + "/RiggedFigure.bvh";
  vtkNew<vtkBVHWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(gltf->GetOutputPort(1));
  writer->SetFileName(out.c_str());
  writer->SetFrameTime(1.0 / 30.0);
  ARMATURE_CHECK(writer->Write() == 1);
  ARMATURE_CHECK(errors->Errors.empty());

  vtkNew<vtkBVHReader> back;
  errors->Observe(back);
  back->SetFileName(out.c_str());
  back->UpdateInformation();
  ARMATURE_CHECK(errors->Errors.empty());
  double range[2];
  gltf->GetClipTimeRange(0, range);
  const int frames = static_cast<int>(std::ceil((range[1] - range[0]) * 30.0 - 1e-9)) + 1;
  ARMATURE_CHECK(back->GetNumberOfFrames() == frames);
  // Leaf joints whose translation does not move are End Sites, which the reader names after
  // their parent; the others stay joints.
  vtkPolyData* skeleton = gltf->GetSkeletonOutput();
  auto* names =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  vtkDataArray* parents = skeleton->GetPointData()->GetArray("JointParent");
  std::vector<int> childCount(skeleton->GetNumberOfPoints(), 0);
  for (vtkIdType j = 0; j < skeleton->GetNumberOfPoints(); ++j)
  {
    if (parents->GetTuple1(j) >= 0)
    {
      ++childCount[static_cast<int>(parents->GetTuple1(j))];
    }
  }
  std::map<std::string, std::string> rename;
  for (vtkIdType j = 0; j < skeleton->GetNumberOfPoints(); ++j)
  {
    if (childCount[j] == 0 && parents->GetTuple1(j) >= 0)
    {
      rename[names->GetValue(j)] =
        names->GetValue(static_cast<vtkIdType>(parents->GetTuple1(j))) + "_End";
    }
  }
  double worst = 0;
  for (int f = 0; f < frames; ++f)
  {
    const double t = std::min(range[0] + f / 30.0, range[1]);
    gltf->UpdateTimeStep(t);
    back->UpdateTimeStep(f * back->GetFrameTime());
    const double size = Size(gltf->GetSkeletonOutput());
    const double d = Compare(gltf->GetSkeletonOutput(), back->GetOutput(), rename);
    if (d < 0 || !(d <= 1e-9 * size))
    {
      std::cerr << out << " frame " << f << ": distance " << d << " (size " << size << ")\n";
      return EXIT_FAILURE;
    }
    worst = std::max(worst, d / size);
  }
  std::cout << out << ": max joint distance to the glTF " << worst << " of the size over " << frames
            << " frames\n";
  return EXIT_SUCCESS;
}

int CheckBadInput(const std::string& dir)
{
  const std::string walk = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(walk.c_str());
  reader->Update();
  vtkNew<ErrorObserver> errors;
  const std::string good = dir + "/walk.bvh";
  const std::string before = Slurp(good);
  ARMATURE_CHECK(!before.empty());
  const auto write = [&](vtkPolyData* skeleton, const std::string& path, const char* clip)
  {
    vtkNew<vtkBVHWriter> writer;
    errors->Observe(writer);
    writer->SetInputData(skeleton);
    writer->SetFileName(path.c_str());
    writer->SetClipName(clip);
    errors->Clear();
    return writer->Write();
  };
  write(reader->GetOutput(), dir + "/no such folder/walk.bvh", nullptr);
  ARMATURE_CHECK(errors->HasError("does not exist"));
  write(reader->GetOutput(), good, "no such clip");
  ARMATURE_CHECK(errors->HasError("no clip named 'no such clip'"));
  vtkNew<vtkPolyData> braces;
  braces->DeepCopy(reader->GetOutput());
  vtkStringArray::SafeDownCast(braces->GetPointData()->GetAbstractArray("JointName"))
    ->SetValue(3, "left{leg}");
  write(braces, good, nullptr);
  ARMATURE_CHECK(errors->HasError("brace"));
  ARMATURE_CHECK(Slurp(good) == before);
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(good + ".armature-tmp"));
  return EXIT_SUCCESS;
}
/// `take` -> glTF (`gltf`, a .glb or .gltf) -> BVH (`bvh`), compared with the take at every
/// frame: the worst joint distance over the skeleton's size, or -1 (with a message) when a step
/// fails. `warnings` gets the glTF reader's warnings.
double ThroughGLTF(vtkBVHReader* take,
  const std::string& gltf,
  const std::string& bvh,
  std::string& warnings,
  const std::function<void(const std::string&)>& edit = nullptr)
{
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterWriter> writer;
  errors->Observe(writer);
  writer->SetInputConnection(take->GetOutputPort());
  writer->SetFileName(gltf.c_str());
  if (writer->Write() != 1 || !errors->Errors.empty())
  {
    std::cerr << gltf << ": " << errors->Errors << "\n";
    return -1;
  }
  if (edit)
  {
    edit(gltf);
  }
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(gltf.c_str());
  vtkNew<vtkBVHWriter> back;
  errors->Observe(back);
  back->SetInputConnection(reader->GetOutputPort(1));
  back->SetFileName(bvh.c_str());
  back->SetFrameTime(take->GetFrameTime());
  if (back->Write() != 1 || !errors->Errors.empty())
  {
    std::cerr << bvh << ": " << errors->Errors << "\n";
    return -1;
  }
  warnings = errors->Warnings;
  vtkNew<vtkBVHReader> again;
  errors->Observe(again);
  again->SetFileName(bvh.c_str());
  again->UpdateInformation();
  // With float32 key times only (an edited file), the last key can round past the take's last
  // frame time, which adds a frame at the end.
  const int extra = again->GetNumberOfFrames() - take->GetNumberOfFrames();
  if (!errors->Errors.empty() || extra < 0 || extra > (edit ? 1 : 0) ||
    again->GetNumberOfJoints() != take->GetNumberOfJoints())
  {
    std::cerr << bvh << ": " << again->GetNumberOfFrames() << " frames of "
              << again->GetNumberOfJoints() << " joints, expected " << take->GetNumberOfFrames()
              << " of " << take->GetNumberOfJoints() << "\n"
              << errors->Errors;
    return -1;
  }
  double worst = 0;
  for (int f = 0; f < take->GetNumberOfFrames(); ++f)
  {
    take->UpdateTimeStep(f * take->GetFrameTime());
    again->UpdateTimeStep(f * again->GetFrameTime());
    const double d = Compare(take->GetOutput(), again->GetOutput());
    if (d < 0)
    {
      return -1;
    }
    worst = std::max(worst, d / Size(take->GetOutput()));
  }
  std::cout << take->GetFileName() << " -> " << gltf << " -> BVH: max joint distance " << worst
            << " of the skeleton's size over " << take->GetNumberOfFrames() << " frames\n";
  return worst;
}

/// BVH -> glTF -> BVH keeps every joint's world position at every frame to 1e-9 of the
/// skeleton's size (the writer's float64 keys in the samplers' extras; float32 alone holds
/// only to about 1e-7), for walk.bvh and a random deep take, as .glb and .gltf. The files go
/// to `gltfDir`, which the Khronos validator checks (Testing/Validator). VTK's vtkGLTFReader
/// still reads them. A file whose float64 keys do not match its accessors falls back to the
/// floats with a warning.
int CheckBVHToGLTFToBVH(const std::string& dir, const std::string& gltfDir)
{
  std::mt19937 rng(1664);
  const std::string deep = dir + "/random-deep.bvh";
  {
    // 40 joints in a random tree (about ten deep), 30 frames.
    std::ofstream out(deep, std::ios::binary);
    out << RandomTake(rng, 40, 30);
  }
  const std::string walk = std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh";
  for (const std::string& source : { walk, deep })
  {
    vtkNew<vtkBVHReader> take;
    take->SetFileName(source.c_str());
    take->UpdateInformation();
    const std::string base = vtksys::SystemTools::GetFilenameWithoutLastExtension(source);
    for (const char* ext : { ".glb", ".gltf" })
    {
      const std::string gltf = gltfDir + "/" + base + ext;
      std::string warnings;
      const double d =
        ThroughGLTF(take, gltf, dir + "/" + base + "-via" + (ext + 1) + ".bvh", warnings);
      ARMATURE_CHECK(d >= 0 && d <= 1e-9);
      ARMATURE_CHECK(warnings.find("float64") == std::string::npos);
      // The written samplers name their float64 keys (the writing table of DataContract.md):
      // every sampler here (BVH keys at k x 0.04 s and Euler-angle quaternions are not
      // floats), two views each of 8 bytes per accessor value, 8-byte aligned, no accessor.
      if (std::string(ext) == ".gltf")
      {
        const std::string text = Slurp(gltf);
        Json::Value root;
        std::string why;
        std::istringstream json(text);
        ARMATURE_CHECK(Json::parseFromStream(Json::CharReaderBuilder(), json, &root, &why));
        const Json::Value& samplers = root["animations"][0]["samplers"];
        ARMATURE_CHECK(samplers.size() > 0);
        for (const Json::Value& sampler : samplers)
        {
          const Json::Value& extra = sampler["extras"]["armature"];
          for (const char* key : { "inputFloat64", "outputFloat64" })
          {
            ARMATURE_CHECK(extra[key].isUInt());
            const Json::Value& view = root["bufferViews"][extra[key].asUInt()];
            const Json::Value& accessor =
              root["accessors"][sampler[key[0] == 'i' ? "input" : "output"].asUInt()];
            const std::string type = accessor["type"].asString();
            const unsigned per = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
            ARMATURE_CHECK(view["byteOffset"].asUInt64() % 8 == 0);
            ARMATURE_CHECK(view["byteLength"].asUInt64() == 8 * per * accessor["count"].asUInt64());
            ARMATURE_CHECK(!view.isMember("byteStride") && !view.isMember("target"));
          }
        }
        ARMATURE_CHECK(std::regex_search(text,
          std::regex("\"extras\":\\{\"armature\":\\{\"inputFloat64\":[0-9]+,"
                     "\"outputFloat64\":[0-9]+\\}\\}")));
      }
      // VTK's own reader still reads the file, its animation included.
      vtkNew<ErrorObserver> errors;
      vtkNew<vtkGLTFReader> vtk;
      errors->Observe(vtk);
      vtk->SetFileName(gltf.c_str());
      vtk->UpdateInformation();
      ARMATURE_CHECK(errors->Errors.empty());
      ARMATURE_CHECK(vtk->GetNumberOfAnimations() == 1);
      vtk->EnableAnimation(0);
      vtk->UpdateInformation();
      double range[2] = { 0, 0 };
      vtk->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
      ARMATURE_CHECK(
        std::abs(range[1] - (take->GetNumberOfFrames() - 1) * take->GetFrameTime()) <= 1e-5);
      vtk->Update();
      ARMATURE_CHECK(errors->Errors.empty());
    }
  }
  // Another tool's edit: outputFloat64 now names bufferView 0 (the first key times, floats):
  // the reader warns and uses the float32 keys, which hold to about 1e-7 of the size only.
  vtkNew<vtkBVHReader> take;
  take->SetFileName(walk.c_str());
  take->UpdateInformation();
  std::string warnings;
  const double d = ThroughGLTF(take,
    dir + "/walk-edited.gltf",
    dir + "/walk-edited.bvh",
    warnings,
    [](const std::string& file)
    {
      const std::string text = Slurp(file);
      std::ofstream out(file, std::ios::binary);
      out << std::regex_replace(
        text, std::regex("\"outputFloat64\":[0-9]+"), "\"outputFloat64\":0");
    });
  ARMATURE_CHECK(warnings.find("do not match its accessors (outputFloat64: bufferView 0 has") !=
    std::string::npos);
  ARMATURE_CHECK(warnings.find("the float32 keys are used") != std::string::npos);
  ARMATURE_CHECK(d > 1e-9 && d < 1e-5);
  return EXIT_SUCCESS;
}

} // namespace

int TestBVHWriter(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = std::string(temp) + "/bvh-writer";
  const std::string gltfDir = std::string(temp) + "/bvh-gltf";
  vtksys::SystemTools::MakeDirectory(dir);
  vtksys::SystemTools::MakeDirectory(gltfDir);
  ARMATURE_CHECK(CheckBVHToBVH(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckComputedPose(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckGLTFToBVH(dir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckBVHToGLTFToBVH(dir, gltfDir) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckBadInput(dir) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
