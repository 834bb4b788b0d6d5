// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature info FILE.bvh [--json]` and `armature pose FILE.bvh --time T --skeleton-out S.vtp`
// end to end on walk.bvh: the summary and JSON name the hierarchy, channels, frames and frame
// time; the written skeleton equals vtkBVHReader's output at T (also with --scale, --up z and
// --nearest) and replays the take through vtkSkeletonReader; bad input exits 1 with the
// reader's message, usage errors exit 2.
#include "ArmatureCLITestUtilities.h"
#include "vtkBVHReader.h"
#include "vtkSkeletonReader.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace armature_test;

using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

Result Run(const std::string& args)
{
  return armature_cli_test::Run(Exe, Dir, args);
}

// Max |a - b| over the points, or 1e300 when the counts differ.
double MaxDifference(vtkPolyData* a, vtkPolyData* b)
{
  if (!a || !b || a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPoints() == 0)
  {
    return 1e300;
  }
  double worst = 0;
  for (vtkIdType j = 0; j < a->GetNumberOfPoints(); ++j)
  {
    double p[3], q[3];
    a->GetPoint(j, p);
    b->GetPoint(j, q);
    for (int i = 0; i < 3; ++i)
    {
      worst = std::max(worst, std::abs(p[i] - q[i]));
    }
  }
  return worst;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureBVHCLI ARMATURE_EXE WALK_BVH TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string walk = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);

  // --- info
  Result r = Run("info \"" + walk + "\"");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(
    Contains(r.Out, "BVH take, 38 joints (31 with channels, 7 End Sites), 1 root, 96 channels"));
  ARMATURE_CHECK(Contains(r.Out, "frames: 344, frame time 0.0083333 s"));
  ARMATURE_CHECK(Contains(r.Out,
    "  [0] Hips  offset (0, 0, 0)  Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"));
  ARMATURE_CHECK(
    Contains(r.Out, "              [6] LeftToeBase_End  offset (0, 0, 1.11249)  End Site\n"));
  ARMATURE_CHECK(Contains(r.Out, "duration 2.85832 s\n")); // for people: 6 significant digits
  ARMATURE_CHECK(Contains(r.Out, "time range: 0 to 2.85832\n"));
  r = Run("info \"" + walk + "\" --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "{\"type\": \"bvh\", \"file\": "));
  ARMATURE_CHECK(Contains(r.Out,
    "{\"index\": 6, \"name\": \"LeftToeBase_End\", \"parent\": 5, \"end_site\": true, "
    "\"offset\": [0, 0, 1.11249], \"channels\": []}"));
  ARMATURE_CHECK(Contains(r.Out, "\"channels\": [\"Zrotation\", \"Yrotation\", \"Xrotation\"]"));
  ARMATURE_CHECK(Contains(r.Out,
    "\"roots\": [0], \"end_sites\": 7, \"channels\": 96, \"frames\": 344, "
    "\"frame_time\": 0.0083333"));
  ARMATURE_CHECK(Contains(r.Out, "\"time_range\": [0, 2.8583219]}"));

  // --- pose: the file equals the reader's output at T.
  struct PoseCase
  {
    std::string Options;
    double Time;
    double Scale;
    bool ZUp;
    bool Nearest;
  };
  const PoseCase cases[] = {
    { "--time 1.2", 1.2, 1, false, false },
    { "--time 0.3", 0.3, 1, false, false },
    { "", 0.0, 1, false, false },
    { "--time 0.30417 --nearest", 0.30417, 1, false, true },
    { "--time 2 --scale 0.01 --up z", 2.0, 0.01, true, false },
    { "--up Y --time 0.5 --scale 2.54", 0.5, 2.54, false, false },
  };
  int index = 0;
  for (const PoseCase& c : cases)
  {
    const std::string out = Dir + "/bvh-pose" + std::to_string(index++) + ".vtp";
    r = Run("pose \"" + walk + "\" " + c.Options + " --skeleton-out \"" + out + "\"");
    ARMATURE_CHECK(r.Code == 0);
    ARMATURE_CHECK(r.Err.empty());
    vtkNew<vtkXMLPolyDataReader> file;
    file->SetFileName(out.c_str());
    file->Update();
    vtkNew<vtkBVHReader> reader;
    reader->SetFileName(walk.c_str());
    reader->SetScale(c.Scale);
    reader->SetUpAxis(c.ZUp ? vtkBVHReader::Z_UP : vtkBVHReader::Y_UP);
    reader->SetNearestFrame(c.Nearest);
    reader->UpdateTimeStep(c.Time);
    const double e = MaxDifference(file->GetOutput(), reader->GetOutput());
    if (e != 0)
    {
      std::cerr << "pose " << c.Options << ": max difference " << e << "\n";
      return EXIT_FAILURE;
    }
  }
  // The written skeleton carries the take: it replays through vtkSkeletonReader.
  {
    vtkNew<vtkSkeletonReader> replay;
    replay->SetFileName((Dir + "/bvh-pose0.vtp").c_str());
    replay->UpdateTimeStep(0.77);
    vtkNew<vtkBVHReader> reader;
    reader->SetFileName(walk.c_str());
    reader->UpdateTimeStep(0.77);
    ARMATURE_CHECK(MaxDifference(replay->GetOutput(), reader->GetOutput()) < 1e-10);
  }
  // Outside the take: a warning, the nearest end.
  r = Run("pose \"" + walk + "\" --time 9 --skeleton-out \"" + Dir + "/bvh-late.vtp\"");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(
    r.Err, "warning: time 9 is outside the clip (0 to 2.85832 s): the pose at 2.85832 s is held"));

  // --- Bad input: exit 1 with the reader's message; usage errors exit 2.
  const std::string bad = Dir + "/bvh-bad.bvh";
  {
    std::ofstream f(bad, std::ios::binary);
    f << "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Qrotation\n}\n";
  }
  r = Run("info \"" + bad + "\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "armature info: error: cannot read BVH file"));
  ARMATURE_CHECK(Contains(r.Err, "line 5: unknown channel name 'Qrotation' in ROOT 'A'"));
  ARMATURE_CHECK(r.Err.find("ERROR: In") == std::string::npos);
  r = Run("pose \"" + bad + "\" --time 0 --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "armature pose: error: cannot read BVH file"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/bvh-never.vtp"));
  r = Run("pose \"" + Dir + "/missing.bvh\" --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "cannot open BVH file"));
  r = Run("pose \"" + walk + "\" --time soon --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--time expects a finite number, got 'soon'"));
  r = Run("pose \"" + walk + "\" --up x --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--up expects y or z, got 'x'"));
  r = Run("pose \"" + walk + "\" --scale -1 --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--scale must be positive"));
  r = Run("pose \"" + walk + "\" --skeleton-out \"" + Dir + "/bvh-never.obj\"");
  ARMATURE_CHECK(r.Code == 1);
  ARMATURE_CHECK(Contains(r.Err, "--skeleton-out must name a .vtp file"));
  r = Run("pose \"" + walk + "\" --time 1");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--skeleton-out is required"));
  r = Run("pose \"" + walk + "\" --bogus --skeleton-out \"" + Dir + "/bvh-never.vtp\"");
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "unknown option --bogus"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/bvh-never.vtp"));
  return EXIT_SUCCESS;
}
