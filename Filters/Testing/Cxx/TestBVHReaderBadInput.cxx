// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Malformed BVH input through vtkBVHReader: each case is an error (vtkErrorMacro, observed on
// the reader and its executive) whose message names the file and the problem, Update fails,
// the output is empty (also when the reader had read a good take before), and nothing
// crashes. Bad reader settings (Scale, UpAxis, no FileName) likewise.
#include "vtkBVHReader.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

// s with the first occurrence of `from` replaced.
std::string ReplaceAllOnce(std::string s, const std::string& from, const std::string& to)
{
  const std::size_t hit = s.find(from);
  return hit == std::string::npos ? s : s.replace(hit, from.size(), to);
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream f(path, std::ios::binary);
  f << text;
}

const std::string kHeader =
  "HIERARCHY\n"
  "ROOT Hips\n"
  "{\n"
  "  OFFSET 0 0 0\n"
  "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
  "  JOINT Spine\n"
  "  {\n"
  "    OFFSET 0 1 0\n"
  "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
  "    End Site\n"
  "    {\n"
  "      OFFSET 0 1 0\n"
  "    }\n"
  "  }\n"
  "}\n";

const std::string kGood = kHeader +
  "MOTION\nFrames: 2\nFrame Time: 0.1\n"
  "0 1 2 3 4 5 6 7 8\n"
  "1 2 3 4 5 6 7 8 9\n";

} // namespace

int TestBVHReaderBadInput(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;

  std::string garbage;
  {
    std::mt19937 rng(8);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 4096; ++i)
    {
      garbage += static_cast<char>(byte(rng));
    }
  }

  struct Case
  {
    const char* Name;
    std::string Text;
    std::vector<std::string> Expected; // substrings of the error
  };
  const std::vector<Case> cases = {
    { "missing MOTION", kHeader, { "missing MOTION section" } },
    { "fewer motion values",
      kHeader +
        "MOTION\nFrames: 2\nFrame Time: 0.1\n0 1 2 3 4 5 6 7 8\n1.0000000 2.0000000 3.0000000\n",
      { "line 20",
        "expected 18 motion values (2 frames x 9 channels), found 12",
        "fewer motion values than Frames x channels" } },
    { "far fewer motion values",
      kHeader + "MOTION\nFrames: 2000\nFrame Time: 0.1\n0 1 2 3 4 5 6 7 8\n",
      { "expected 18000 motion values (2000 frames x 9 channels), found 9" } },
    { "more motion values", kGood + "10\n", { "more motion values than Frames x channels" } },
    { "bad number",
      kHeader + "MOTION\nFrames: 2\nFrame Time: 0.1\n0 1 2 3 4 5 6 7 8\n1 2 3 4 x5 6 7 8 9\n",
      { "line 20", "bad number 'x5' in the motion data (frame 1, channel 4)" } },
    { "nan in motion",
      kHeader + "MOTION\nFrames: 1\nFrame Time: 0.1\n0 1 2 nan 4 5 6 7 8\n",
      { "bad number 'nan'" } },
    { "comma decimal",
      kHeader + "MOTION\nFrames: 1\nFrame Time: 0.1\n0 1 2 3,5 4 5 6 7 8\n",
      { "bad number '3,5'" } },
    { "bad offset",
      ReplaceAllOnce(kHeader, "OFFSET 0 1 0", "OFFSET 0 1e 0") + "MOTION\n",
      { "line 8", "OFFSET of JOINT 'Spine' needs 3 numbers, found '1e' (bad number)" } },
    { "unknown channel",
      ReplaceAllOnce(kGood, "Xrotation Yrotation\n  JOINT", "Xrotation Wrotation\n  JOINT"),
      { "line 5", "unknown channel name 'Wrotation' in ROOT 'Hips'" } },
    { "lower-case channel",
      ReplaceAllOnce(
        kGood, "Zrotation Xrotation Yrotation\n    End", "zrotation Xrotation Yrotation\n    End"),
      { "unknown channel name 'zrotation'" } },
    { "channel count",
      ReplaceAllOnce(kGood, "CHANNELS 3", "CHANNELS 7"),
      { "CHANNELS count must be 1 to 6, found '7'" } },
    { "0 frames",
      kHeader + "MOTION\nFrames: 0\nFrame Time: 0.1\n",
      { "line 17", "Frames: 0, a take needs at least one frame" } },
    { "negative frames",
      kHeader + "MOTION\nFrames: -3\nFrame Time: 0.1\n",
      { "Frames: must be a positive integer, found '-3'" } },
    { "negative frame time",
      kHeader + "MOTION\nFrames: 1\nFrame Time: -0.1\n0 1 2 3 4 5 6 7 8\n",
      { "line 18", "Frame Time: must be positive, found '-0.1'" } },
    { "zero frame time",
      kHeader + "MOTION\nFrames: 1\nFrame Time: 0\n0 1 2 3 4 5 6 7 8\n",
      { "Frame Time: must be positive" } },
    { "bad frame time",
      kHeader + "MOTION\nFrames: 1\nFrame Time: fast\n0 1 2 3 4 5 6 7 8\n",
      { "Frame Time: bad number 'fast'" } },
    { "no Frame Time",
      kHeader + "MOTION\nFrames: 1\n0 1 2 3 4 5 6 7 8\n",
      { "expected 'Frame Time:'" } },
    { "unbalanced braces",
      kHeader.substr(0, kHeader.size() - 2) + "MOTION\nFrames: 1\nFrame Time: 1\n0\n",
      { "MOTION inside ROOT 'Hips' (unbalanced braces: 1 still open)" } },
    { "duplicate joint",
      ReplaceAllOnce(kGood, "JOINT Spine", "JOINT Hips"),
      { "duplicate joint name 'Hips'" } },
    { "missing offset",
      ReplaceAllOnce(kGood, "    OFFSET 0 1 0\n", ""),
      { "JOINT 'Spine' has no OFFSET" } },
    { "no HIERARCHY", "ROOT Hips\n{\n}\n", { "line 1", "expected HIERARCHY, found 'ROOT'" } },
    { "empty file", "", { "line 1: empty input, expected HIERARCHY" } },
    { "blank file", " \r\n\t\n", { "empty input, expected HIERARCHY" } },
    { "binary garbage", garbage, { "expected HIERARCHY, found '" } },
    { "NUL bytes",
      std::string("HIERARCHY\n\0\0\0", 13),
      { "expected ROOT, found '\\x00\\x00\\x00'" } },
    { "truncated", kGood.substr(0, kGood.size() / 2), { "cannot read BVH file" } },
  };

  int failures = 0;
  int index = 0;
  for (const Case& c : cases)
  {
    const std::string path = tempDir + "/TestBVHReaderBadInput_" + std::to_string(index++) + ".bvh";
    WriteText(path, c.Text);
    vtkNew<vtkBVHReader> reader;
    vtkNew<ErrorObserver> errors;
    errors->Observe(reader);
    reader->SetFileName(path.c_str());
    const int ok = reader->Update(0, nullptr);
    bool pass = !ok && errors->HasError("cannot read BVH file '" + path + "': ");
    for (const std::string& e : c.Expected)
    {
      pass = pass && errors->HasError(e);
    }
    pass = pass && reader->GetOutput()->GetNumberOfPoints() == 0 &&
      reader->GetNumberOfJoints() == 0 &&
      !reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    if (!pass)
    {
      std::cerr << "case '" << c.Name << "' failed: ok=" << ok << " errors:\n"
                << errors->Errors << "\n";
      ++failures;
    }
  }

  // Files that cannot be read at all, and bad settings.
  {
    struct Setting
    {
      const char* Name;
      std::function<void(vtkBVHReader*)> Set;
      const char* Expected;
    };
    const std::string good = tempDir + "/TestBVHReaderBadInput_good.bvh";
    WriteText(good, kGood);
    const std::string missing = tempDir + "/TestBVHReaderBadInput_missing.bvh";
    std::remove(missing.c_str());
    const Setting settings[] = {
      { "missing file",
        [&](vtkBVHReader* r) { r->SetFileName(missing.c_str()); },
        "cannot open BVH file" },
      { "directory",
        [&](vtkBVHReader* r) { r->SetFileName(tempDir.c_str()); },
        "cannot read BVH file" },
      { "no file name", [&](vtkBVHReader* r) { r->SetFileName(nullptr); }, "no FileName set" },
      { "empty file name", [&](vtkBVHReader* r) { r->SetFileName(""); }, "no FileName set" },
      { "zero scale",
        [&](vtkBVHReader* r) { r->SetScale(0); },
        "Scale must be finite and positive" },
      { "NaN scale",
        [&](vtkBVHReader* r) { r->SetScale(std::nan("")); },
        "Scale must be finite and positive" },
      { "X up",
        [&](vtkBVHReader* r) { r->SetUpAxis(0); },
        "UpAxis must be Y_UP (1) or Z_UP (2), not 0" },
    };
    for (const Setting& s : settings)
    {
      // Each starts from a reader that has read a good take: the failure leaves no stale output.
      vtkNew<vtkBVHReader> reader;
      vtkNew<ErrorObserver> errors;
      errors->Observe(reader);
      reader->SetFileName(good.c_str());
      if (!reader->Update(0, nullptr) || reader->GetOutput()->GetNumberOfPoints() != 3 ||
        !errors->Errors.empty())
      {
        std::cerr << "setting '" << s.Name << "': the good take failed: " << errors->Errors << "\n";
        ++failures;
        continue;
      }
      s.Set(reader);
      const int ok = reader->Update(0, nullptr);
      const bool pass =
        !ok && errors->HasError(s.Expected) && reader->GetOutput()->GetNumberOfPoints() == 0;
      if (!pass)
      {
        std::cerr << "setting '" << s.Name << "' failed: ok=" << ok
                  << " points=" << reader->GetOutput()->GetNumberOfPoints() << " errors:\n"
                  << errors->Errors << "\n";
        ++failures;
      }
    }
  }

  // A good file after a bad one: the reader recovers.
  {
    const std::string path = tempDir + "/TestBVHReaderBadInput_recover.bvh";
    WriteText(path, kHeader);
    vtkNew<vtkBVHReader> reader;
    vtkNew<ErrorObserver> errors;
    errors->Observe(reader);
    reader->SetFileName(path.c_str());
    const int bad = reader->Update(0, nullptr);
    WriteText(path, kGood);
    reader->Modified();
    errors->Clear();
    const int good = reader->Update(0, nullptr);
    if (bad || !good || !errors->Errors.empty() || reader->GetOutput()->GetNumberOfPoints() != 3)
    {
      std::cerr << "recovery failed: " << errors->Errors << "\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
