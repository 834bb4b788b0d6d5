// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// One option vocabulary (issue 18 item 5): the usage of every `armature` subcommand (its
// --help) and of the examples that take the same options spells each shared option one way,
// with the same value (`--time T`, `--size WxH`, `--frames DIR`, `--fps N`, `--skeleton-out
// S.vtp`, ...), and no old spelling (`--out`, `--size W H`) is left; the other spellings the
// tool accepts (`ik --skeleton-out`, `pose --mesh-out`, `pose FILE.bvh -o`, `skin --mesh-out`)
// write the same files as the usual ones, and giving both is a usage error; the examples' old
// spellings still work, with a warning.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace armature_test;
using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

std::string Quote(const std::string& path)
{
  return "\"" + path + "\"";
}

/// The words of a usage text, brackets and commas taken as spaces.
std::vector<std::string> Words(const std::string& usage)
{
  std::string text = usage;
  for (char& c : text)
  {
    if (c == '[' || c == ']' || c == ',')
    {
      c = ' ';
    }
  }
  std::istringstream is(text);
  std::vector<std::string> words;
  for (std::string w; is >> w;)
  {
    words.push_back(w);
  }
  return words;
}

/// Every option of a usage text with the word after it ("" when the next word is another
/// option or there is none). `-o|--mesh-out MESH.vtp` counts for both spellings.
std::vector<std::pair<std::string, std::string>> Options(const std::string& usage)
{
  const std::vector<std::string> words = Words(usage);
  std::vector<std::pair<std::string, std::string>> options;
  for (std::size_t i = 0; i < words.size(); ++i)
  {
    if (words[i].size() < 2 || words[i][0] != '-')
    {
      continue;
    }
    std::string value;
    if (i + 1 < words.size() && words[i + 1][0] != '-' && words[i + 1] != "|")
    {
      value = words[i + 1];
    }
    std::istringstream spellings(words[i]);
    for (std::string o; std::getline(spellings, o, '|');)
    {
      if (o.size() > 1 && o[0] == '-')
      {
        options.emplace_back(o, value);
      }
    }
  }
  return options;
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

/// The same points (and point count): two runs wrote the same result.
bool SamePoints(const std::string& a, const std::string& b)
{
  vtkSmartPointer<vtkPolyData> pa = ReadPolyData(a), pb = ReadPolyData(b);
  if (!pa || !pb || pa->GetNumberOfPoints() == 0 ||
    pa->GetNumberOfPoints() != pb->GetNumberOfPoints())
  {
    std::cerr << a << " and " << b << " differ in their point counts\n";
    return false;
  }
  for (vtkIdType i = 0; i < pa->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    pa->GetPoint(i, p);
    pb->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      std::cerr << a << " and " << b << " differ at point " << i << "\n";
      return false;
    }
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestArmatureCLIVocabulary ARMATURE_EXE DATA_DIR TEMP_DIR [EXAMPLE...]\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  const std::string walk = data + "/walk.bvh", figure = data + "/RiggedFigure.gltf";

  // --- Every usage: the tool's subcommands (--help, on stdout) and the examples' (--help, or
  // the usage an unknown option prints on stderr).
  std::map<std::string, std::string> usages;
  const std::vector<std::string> commands = {
    "info", "skin", "pose " + Quote(figure), "pose " + Quote(walk), "pose x.vtp", "ik", "render"
  };
  for (const std::string& command : commands)
  {
    Result r = Run(Exe, Dir, command + " --help");
    ARMATURE_CHECK(r.Code == 0 && Contains(r.Out, "usage: armature "));
    usages["armature " + command] = r.Out;
  }
  for (int i = 4; i < argc; ++i)
  {
    Result r = Run(argv[i], Dir, "--not-an-option");
    ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "usage: "));
    usages[vtksys::SystemTools::GetFilenameName(argv[i])] = r.Err.substr(r.Err.find("usage: "));
  }
  ARMATURE_CHECK(usages.size() >= 7);

  // The shared options and how each is spelled, with its value, everywhere.
  const std::map<std::string, std::set<std::string>> values = { { "--time", { "T" } },
    { "--clip", { "K|NAME", "K" } },
    { "--method", { "linear|dualquat" } },
    { "--size", { "WxH" } },
    { "--fps", { "N" } },
    { "--frames", { "DIR" } },
    { "--skeleton-out", { "S.vtp" } },
    { "--mesh-out", { "MESH.vtp|.vtm", "OUT.vtp|.vtu|.vtm" } },
    { "--movie", { "OUT.ogv" } },
    { "--json", { "" } } };
  const std::set<std::string> retired = { "--out",
    "--output",
    "--outdir",
    "--resolution",
    "--width",
    "--height",
    "--frame",
    "--framerate",
    "--rate",
    "--mesh",
    "--skeleton-file" };
  std::map<std::string, int> seen;
  for (const auto& [who, usage] : usages)
  {
    for (const auto& [option, value] : Options(usage))
    {
      if (retired.count(option))
      {
        std::cerr << who << ": the old spelling " << option << " is still in the usage\n";
        return EXIT_FAILURE;
      }
      auto rule = values.find(option);
      if (rule != values.end() && !rule->second.count(value))
      {
        std::cerr << who << ": " << option << " " << value << " is spelled another way elsewhere\n"
                  << usage;
        return EXIT_FAILURE;
      }
      if (option == "-o" && value.find('.') == std::string::npos)
      {
        std::cerr << who << ": -o names a file, not '" << value << "'\n";
        return EXIT_FAILURE;
      }
      ++seen[option];
    }
  }
  // The vocabulary is shared: these options appear in several usages.
  for (const char* shared :
    { "--time", "--size", "--frames", "--fps", "--method", "-o", "--skeleton-out", "--mesh-out" })
  {
    std::cout << shared << ": in " << seen[shared] << " usages\n";
    ARMATURE_CHECK(seen[shared] >= 2);
  }

  // --- The other spellings write what the usual ones write.
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<vtkKeyframeAnimation> wave;
  wave->SetInputConnection(arm->GetOutputPort());
  wave->AddRotationKey("forearm", 0, 0, 0, 0, 1);
  wave->AddRotationKey("forearm", 2, 120, 0, 0, 1);
  wave->Update();
  const std::string skeleton = Dir + "/arm.vtp", mesh = Dir + "/arm-mesh.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(wave->GetOutputPort());
  writer->SetFileName(skeleton.c_str());
  writer->Write();
  std::mt19937 rng(5);
  vtkSmartPointer<vtkPolyData> armMesh = MakeMesh(rng, 200, 3, 1, false);
  writer->SetInputData(armMesh);
  writer->SetFileName(mesh.c_str());
  writer->Write();

  const std::string a = Dir + "/a.vtp", b = Dir + "/b.vtp";
  const std::string ik =
    "ik " + Quote(skeleton) + " --effector hand --target 3,4,0 --solver two-bone ";
  ARMATURE_CHECK(Run(Exe, Dir, ik + "-o " + Quote(a)).Code == 0);
  ARMATURE_CHECK(Run(Exe, Dir, ik + "--skeleton-out " + Quote(b)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b));
  Result r = Run(Exe, Dir, ik + "-o " + Quote(a) + " --skeleton-out " + Quote(b));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "give -o or --skeleton-out (the same output), not both"));

  const std::string skin = "skin " + Quote(mesh) + " " + Quote(skeleton) + " --time 1 ";
  ARMATURE_CHECK(Run(Exe, Dir, skin + "-o " + Quote(a)).Code == 0);
  ARMATURE_CHECK(Run(Exe, Dir, skin + "--mesh-out " + Quote(b)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b));

  const std::string bvh = "pose " + Quote(walk) + " --time 1 ";
  ARMATURE_CHECK(Run(Exe, Dir, bvh + "--skeleton-out " + Quote(a)).Code == 0);
  ARMATURE_CHECK(Run(Exe, Dir, bvh + "-o " + Quote(b)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b));

  ARMATURE_CHECK(Run(Exe, Dir, "pose " + Quote(skeleton) + " --time 1 -o " + Quote(a)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b) == false); // a different skeleton: the check can fail
  ARMATURE_CHECK(
    Run(Exe, Dir, "pose " + Quote(skeleton) + " --time 1 --skeleton-out " + Quote(b)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b));

  const std::string gltf = "pose " + Quote(figure) + " --time 0.5 ";
  ARMATURE_CHECK(Run(Exe, Dir, gltf + "-o " + Quote(a)).Code == 0);
  ARMATURE_CHECK(Run(Exe, Dir, gltf + "--mesh-out " + Quote(b)).Code == 0);
  ARMATURE_CHECK(SamePoints(a, b));
  r = Run(Exe, Dir, gltf + "-o " + Quote(a) + " --mesh-out " + Quote(b));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "give -o or --mesh-out (the same output), not both"));

  // The examples' old spellings still work, with a warning (they render: with a display).
  if (argc >= 8 && std::getenv("DISPLAY"))
  {
    const std::string old = Dir + "/old-out", oldSize = Dir + "/old-size";
    r = Run(argv[4], Dir, "--out " + Quote(old) + " --fps 1 --size 64x48"); // arm-skinning
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Err, "warning: --out is deprecated, use --frames DIR"));
    ARMATURE_CHECK(vtksys::SystemTools::FileIsDirectory(old));
    r = Run(argv[7], Dir, Quote(walk) + " --frames " + Quote(oldSize) + " --fps 1 --size 64 48");
    ARMATURE_CHECK(r.Code == 0); // bvh-playback
    ARMATURE_CHECK(Contains(r.Err, "warning: --size W H is deprecated, use --size WxH"));
    ARMATURE_CHECK(vtksys::SystemTools::FileIsDirectory(oldSize));
  }
  return EXIT_SUCCESS;
}
