// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureBVHCommands.h"

#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"

#include "vtkBVHReader.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <vector>

namespace armature
{
namespace cli
{

namespace
{

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> words;
  std::istringstream in(s);
  std::string w;
  while (in >> w)
  {
    words.push_back(w);
  }
  return words;
}

// Reads the take's information; false with the tool's message on failure.
bool ReadTake(vtkBVHReader* reader, const std::string& command, int& code)
{
  ErrorCapture errors;
  errors.Watch(reader);
  reader->UpdateInformation();
  if (errors.Failed() || reader->GetNumberOfJoints() == 0)
  {
    code = Fail(
      command, errors.Message("cannot read BVH file '" + std::string(reader->GetFileName()) + "'"));
    return false;
  }
  return true;
}

} // namespace

bool IsBVHFile(const std::string& path)
{
  return Extension(path) == ".bvh";
}

const char* BVHPoseUsage()
{
  return "pose FILE.bvh -o|--skeleton-out S.vtp [--time T] [--scale S] [--up y|z] "
         "[--nearest]";
}

int BVHInfo(const std::string& file, bool json)
{
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(file.c_str());
  int code = 1;
  if (!ReadTake(reader, "info", code))
  {
    return code;
  }
  const int n = reader->GetNumberOfJoints();
  std::vector<int> depth(static_cast<std::size_t>(n), 0);
  std::vector<int> roots;
  int endSites = 0;
  for (int j = 0; j < n; ++j)
  {
    const int p = reader->GetJointParent(j);
    depth[j] = p < 0 ? 0 : depth[p] + 1; // parents precede children
    if (p < 0)
    {
      roots.push_back(j);
    }
    endSites += reader->GetJointIsEndSite(j) ? 1 : 0;
  }
  const double frameTime = reader->GetFrameTime();
  const double duration = reader->GetDuration();

  if (json)
  {
    std::cout << "{\"type\": \"bvh\", \"file\": " << JsonString(file) << ", \"joints\": [";
    for (int j = 0; j < n; ++j)
    {
      double o[3];
      reader->GetJointOffset(j, o);
      std::cout << (j ? ", " : "") << "{\"index\": " << j
                << ", \"name\": " << JsonString(reader->GetJointName(j))
                << ", \"parent\": " << reader->GetJointParent(j)
                << ", \"end_site\": " << (reader->GetJointIsEndSite(j) ? "true" : "false")
                << ", \"offset\": [" << JsonNumber(o[0]) << ", " << JsonNumber(o[1]) << ", "
                << JsonNumber(o[2]) << "], \"channels\": [";
      const std::vector<std::string> channels = Split(reader->GetJointChannels(j));
      for (std::size_t c = 0; c < channels.size(); ++c)
      {
        std::cout << (c ? ", " : "") << JsonString(channels[c]);
      }
      std::cout << "]}";
    }
    std::cout << "], \"roots\": [";
    for (std::size_t r = 0; r < roots.size(); ++r)
    {
      std::cout << (r ? ", " : "") << roots[r];
    }
    std::cout << "], \"end_sites\": " << endSites
              << ", \"channels\": " << reader->GetNumberOfChannels()
              << ", \"frames\": " << reader->GetNumberOfFrames()
              << ", \"frame_time\": " << JsonNumber(frameTime)
              << ", \"frames_per_second\": " << JsonNumber(1.0 / frameTime)
              << ", \"duration\": " << JsonNumber(duration) << ", \"time_range\": [0, "
              << JsonNumber(duration) << "]}\n";
    return 0;
  }

  std::cout << file << ": BVH take, " << n << " joints (" << n - endSites << " with channels, "
            << endSites << " End Sites), " << roots.size()
            << (roots.size() == 1 ? " root, " : " roots, ") << reader->GetNumberOfChannels()
            << " channels\n";
  std::cout << "frames: " << reader->GetNumberOfFrames() << ", frame time "
            << HumanNumber(frameTime) << " s (" << HumanNumber(1.0 / frameTime)
            << " fps), duration " << HumanNumber(duration) << " s\n";
  for (int j = 0; j < n; ++j)
  {
    double o[3];
    reader->GetJointOffset(j, o);
    std::cout << "  " << std::string(2 * static_cast<std::size_t>(std::min(depth[j], 40)), ' ')
              << "[" << j << "] " << reader->GetJointName(j) << "  offset (" << HumanNumber(o[0])
              << ", " << HumanNumber(o[1]) << ", " << HumanNumber(o[2]) << ")  ";
    if (reader->GetJointIsEndSite(j))
    {
      std::cout << "End Site\n";
    }
    else
    {
      std::cout << reader->GetJointChannels(j) << "\n";
    }
  }
  std::cout << "time range: 0 to " << HumanNumber(duration) << "\n";
  return 0;
}

int BVHPose(int argc, char** argv)
{
  Arguments args;
  std::string error = args.Parse(
    argc, argv, { "-o", "--time", "--skeleton-out", "--scale", "--up" }, { "--nearest" });
  if (args.Help)
  {
    return PrintUsage(BVHPoseUsage());
  }
  if (error.empty())
  {
    error = args.Alias("-o", "--skeleton-out"); // the one output, as every command spells it
  }
  if (error.empty() && (args.Positional.size() != 1 || !IsBVHFile(args.Positional[0])))
  {
    error = "expected one input file (.bvh)";
  }
  if (error.empty() && !args.Has("--skeleton-out"))
  {
    error = "--skeleton-out is required";
  }
  double time = 0.0;
  if (error.empty() && args.Has("--time"))
  {
    args.GetNumber("--time", time, error);
  }
  double scale = 1.0;
  if (error.empty() && args.Has("--scale") && args.GetNumber("--scale", scale, error) &&
    !(scale > 0.0))
  {
    error = "--scale must be positive, got " + args.Get("--scale");
  }
  if (!error.empty())
  {
    return UsageError("pose", BVHPoseUsage(), error);
  }
  std::string up = args.Get("--up", "y");
  std::transform(up.begin(),
    up.end(),
    up.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (up != "y" && up != "z")
  {
    return UsageError(
      "pose", BVHPoseUsage(), "--up expects y or z, got '" + args.Get("--up") + "'");
  }
  const std::string out = args.Get("--skeleton-out");
  if (Extension(out) != ".vtp")
  {
    return Fail("pose", "--skeleton-out must name a .vtp file, got '" + out + "'");
  }

  vtkNew<vtkBVHReader> reader;
  reader->SetFileName(args.Positional[0].c_str());
  reader->SetScale(scale);
  reader->SetUpAxis(up == "z" ? vtkBVHReader::Z_UP : vtkBVHReader::Y_UP);
  reader->SetNearestFrame(args.Has("--nearest"));
  int code = 1;
  if (!ReadTake(reader, "pose", code))
  {
    return code;
  }
  const double take[2] = { 0.0, reader->GetDuration() };
  CheckClipTime("pose", time, take);
  ErrorCapture errors;
  errors.Watch(reader);
  if (!reader->UpdateTimeStep(time) || errors.Failed())
  {
    return Fail("pose", errors.Message("cannot pose " + args.Positional[0]));
  }
  if (!WriteDataObject(reader->GetOutput(), out, error))
  {
    return Fail("pose", error);
  }
  return 0;
}

} // namespace cli
} // namespace armature
