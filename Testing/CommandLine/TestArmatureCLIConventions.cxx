// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The conventions every `armature` command keeps, run as a user would:
// - `-h`/`--help` on every command: its usage on stdout, exit 0;
// - one exit-code rule: 2 for what the command line alone shows is wrong (`--time abc`,
//   `--target 0,1`), 1 for bad input or a runtime error;
// - a time outside the clip: a warning naming the time and the clip's range, the pose at the
//   nearer end is held (the same as at that end), and the report says so;
// - `render` without a usable X display: an error naming what to do, exit 1, never SIGABRT;
// - numbers for people with at most 6 significant digits, JSON at full precision, never "-0";
//   JSON strings escaped; no ANSI colour codes or VTK preambles on stderr.
#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkDataArray.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <charconv>
#include <locale>

using namespace armature_test;
using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

Result Armature(const std::string& args, const std::string& environment = std::string())
{
  Result r = Run(Exe, Dir, args, environment);
  // Whatever the command, stderr is the tool's own lines: no colours, no VTK preambles.
  if (r.Err.find("\x1b[") != std::string::npos || r.Err.find("ERROR: In ") != std::string::npos ||
    r.Err.find("Warning: In ") != std::string::npos)
  {
    std::cerr << "armature " << args << ": raw VTK output on stderr:\n" << r.Err << "\n";
    r.Code = -2;
  }
  return r;
}

std::string Quote(const std::string& path)
{
  return "\"" + path + "\"";
}

std::string Human(double v)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(6);
  os << v;
  return os.str();
}

std::string Shortest(double v)
{
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

vtkSmartPointer<vtkDataArray> PoseLocal(const std::string& skeleton)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(skeleton.c_str());
  reader->Update();
  vtkSmartPointer<vtkDataArray> pose = reader->GetOutput()->GetPointData()->GetArray("PoseLocal");
  return pose;
}

bool SameArrays(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    std::cerr << "the arrays differ in shape (or one is missing)\n";
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (a->GetVariantValue(i).ToDouble() != b->GetVariantValue(i).ToDouble())
    {
      std::cerr << "the arrays differ at value " << i << "\n";
      return false;
    }
  }
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureCLIConventions ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  const std::string figure = data + "/RiggedFigure.gltf";
  const std::string walk = data + "/walk.bvh";

  // --- -h and --help on every command.
  for (const std::string command : { "info", "skin", "pose", "render", "ik", "convert" })
  {
    for (const std::string flag : { "--help", "-h" })
    {
      const Result r = Armature(command + " " + flag);
      ARMATURE_CHECK(r.Code == 0);
      ARMATURE_CHECK(Contains(r.Out, "usage: armature " + command));
      ARMATURE_CHECK(r.Err.empty());
    }
  }
  Result r = Armature("--help");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "-h/--help"));
  r = Armature("pose " + Quote(walk) + " --help");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "usage: armature pose FILE.bvh"));

  // --- One exit-code rule: 2 for usage, 1 for input.
  const std::string never = Quote(Dir + "/never.vtp");
  r = Armature("skin a.vtp b.vtp -o " + never + " --time abc");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "usage: armature skin"));
  ARMATURE_CHECK(
    Contains(r.Err, "armature skin: error: --time expects a finite number, got 'abc'"));
  r = Armature("pose " + Quote(figure) + " --time abc --skeleton-out " + never);
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "armature pose: error: --time expects a finite number"));
  r = Armature("pose " + Quote(walk) + " --time abc --skeleton-out " + never);
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "armature pose: error: --time expects a finite number"));
  r = Armature("ik " + Quote(figure) + " --effector x --target 0,1 -o " + never);
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "armature ik: error: --target expects X,Y,Z"));
  r = Armature("ik " + Quote(figure) + " --effector x --target 0,1,2 --time abc -o " + never);
  ARMATURE_CHECK(r.Code == 2);
  r = Armature("render --time abc -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "armature render: error: --time expects a finite number"));
  r = Armature("info");
  ARMATURE_CHECK(r.Code == 2);
  r = Armature("info " + Quote(Dir + "/missing.vtp"));
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "armature info: error: cannot open"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.vtp"));

  // --- Times outside the clip: warned, held at the nearer end, and said so.
  vtkNew<vtkGLTFCharacterReader> gltf;
  gltf->SetFileName(figure.c_str());
  gltf->UpdateInformation();
  ARMATURE_CHECK(gltf->GetNumberOfClips() > 0);
  double clip[2];
  gltf->GetClipTimeRange(0, clip);
  const std::string atEnd = Dir + "/figure-end.vtp", late = Dir + "/figure-late.vtp";
  r = Armature(
    "pose " + Quote(figure) + " --time " + Shortest(clip[1]) + " --skeleton-out " + Quote(atEnd));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Lacks(r.Err, "warning"));
  r = Armature("pose " + Quote(figure) + " --time 99 --skeleton-out " + Quote(late));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Err,
    "armature pose: warning: time 99 is outside the clip (" + Human(clip[0]) + " to " +
      Human(clip[1]) + " s): the pose at " + Human(clip[1]) + " s is held"));
  ARMATURE_CHECK(SameArrays(PoseLocal(atEnd), PoseLocal(late)));

  vtkNew<vtkBVHReader> bvh;
  bvh->SetFileName(walk.c_str());
  bvh->UpdateInformation();
  const double duration = bvh->GetDuration();
  const std::string walkSkeleton = Dir + "/walk.vtp";
  r = Armature("pose " + Quote(walk) + " --time -1 --skeleton-out " + Quote(walkSkeleton));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Err,
    "armature pose: warning: time -1 is outside the clip (0 to " + Human(duration) +
      " s): the pose at 0 s is held"));
  // The skeleton written from the take carries it as a clip: ik and skin sample it.
  r = Armature("ik " + Quote(walkSkeleton) + " --effector LeftFoot --target 0,0,0 --time 99 -o " +
    Quote(Dir + "/walk-ik.vtp"));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Err, "armature ik: warning: time 99 is outside the clip"));
  ARMATURE_CHECK(Contains(r.Out, "at time 99, held at " + Human(duration)));

  // --- render: no X display is an error with what to do, never an abort.
  for (const std::string environment : { "env -u DISPLAY", "env DISPLAY=:4747" })
  {
    r = Armature("render -o " + Quote(Dir + "/never.png"), environment);
    ARMATURE_CHECK(r.Signal == 0);
    ARMATURE_CHECK(r.Code == 1);
    ARMATURE_CHECK(Contains(r.Err, "armature render: error: "));
    ARMATURE_CHECK(Contains(r.Err, "xvfb-run"));
    ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.png"));
  }
  ARMATURE_CHECK(Contains(r.Err, "cannot open the X display ':4747'"));
  r = Armature("render -o " + Quote(Dir + "/never.png"), "env -u DISPLAY");
  ARMATURE_CHECK(Contains(r.Err, "no X display (DISPLAY is not set)"));
  if (std::getenv("DISPLAY"))
  {
    r = Armature(
      "render " + Quote(figure) + " --time 99 --size 64x48 -o " + Quote(Dir + "/late.png"));
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(Contains(r.Err, "armature render: warning: time 99 is outside the clip"));
    ARMATURE_CHECK(Contains(r.Out, "at t = 99, held at " + Human(clip[1]) + ")"));
  }

  // --- Numbers: 6 significant digits for people, full precision in JSON, never "-0".
  r = Armature("info " + Quote(walk));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "duration " + Human(duration) + " s"));
  ARMATURE_CHECK(Human(duration) != Shortest(duration)); // the check below means something
  ARMATURE_CHECK(Lacks(r.Out, Shortest(duration)));
  r = Armature("info " + Quote(walk) + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "\"duration\": " + Shortest(duration) + ","));
  const std::string odd = Dir + "/odd.bvh";
  {
    std::ofstream f(odd);
    f << "HIERARCHY\nROOT A\"B\\C\n{\n  OFFSET -0 0 -0.0\n  CHANNELS 3 Xposition Yposition "
         "Zposition\n  End Site\n  {\n    OFFSET 0 -0 1\n  }\n}\nMOTION\nFrames: 2\n"
         "Frame Time: 0.5\n0 0 0\n-0 0 0\n";
  }
  r = Armature("info " + Quote(odd) + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "\"name\": \"A\\\"B\\\\C\""));
  ARMATURE_CHECK(Contains(r.Out, "\"offset\": [0, 0, 0]"));
  ARMATURE_CHECK(Lacks(r.Out, "-0"));
  r = Armature("info " + Quote(odd));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "offset (0, 0, 0)"));
  ARMATURE_CHECK(Lacks(r.Out, "-0"));

  // --- VTK's own warnings come through the tool's reporting: once, one line, no colours.
  std::string gltfText = Slurp(data + "/SimpleSkin.gltf");
  const std::size_t brace = gltfText.find('{');
  ARMATURE_CHECK(brace != std::string::npos);
  gltfText.insert(brace + 1, "\"extensionsUsed\": [\"EXT_armature_test\"],");
  const std::string extension = Dir + "/extension.gltf";
  {
    std::ofstream f(extension);
    f << gltfText;
  }
  r = Armature("info " + Quote(extension));
  ARMATURE_CHECK(r.Code == 0);
  const std::string warning = "armature info: warning: '" + extension +
    "': glTF extension EXT_armature_test is used in this model, but not supported by this "
    "loader. The extension will be ignored.\n";
  ARMATURE_CHECK(Contains(r.Err, warning));
  ARMATURE_CHECK(r.Err.find(warning) == r.Err.rfind(warning));
  return EXIT_SUCCESS;
}
