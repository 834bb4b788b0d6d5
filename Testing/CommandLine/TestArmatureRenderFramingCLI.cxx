// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature render` pictures as a user meets them, checked on the written PNGs' pixels: with
// --frames every frame of the walk lies inside the picture (the camera frames the union of
// all frames' bounds) and the animation fills a good part of it; --follow keeps the walker
// near the centre of every frame while the fixed camera sees it travel; --view front, side,
// top and iso each frame the figure from its own side; `--labels all` writes more labels than
// `--labels` (the major joints); bad --view and --follow without frames are usage errors.
// Needs a display (ctest under xvfb-run).
#include "ArmatureCLITestUtilities.h"

#include "../Common/ArmatureTestUtilities.h"

#include "vtkImageData.h"
#include "vtkPNGReader.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <string>
#include <vector>

using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

std::string Quote(const std::string& path)
{
  return "\"" + path + "\"";
}

/// Where the figure is in a picture: its bright pixels. The background is a dark gradient (no
/// channel above 0.43 * 255); bones, joints and skin are lit well above it.
struct Figure
{
  int Width = 0, Height = 0;
  long long Pixels = 0; ///< pixels of the figure
  long long Border = 0; ///< of those, on the picture's outermost ring
  long long White = 0;  ///< near-white pixels (label text)
  int MinX = 1 << 30, MaxX = -1, MinY = 1 << 30, MaxY = -1;
  double CenterX = 0, CenterY = 0;
};

Figure Read(const std::string& png)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  Figure f;
  int dims[3];
  image->GetDimensions(dims);
  f.Width = dims[0];
  f.Height = dims[1];
  const int components = image->GetNumberOfScalarComponents();
  for (int y = 0; y < f.Height; ++y)
  {
    for (int x = 0; x < f.Width; ++x)
    {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const int brightest = *std::max_element(p, p + std::min(components, 3));
      const int darkest = *std::min_element(p, p + std::min(components, 3));
      if (darkest > 235)
      {
        ++f.White;
      }
      if (brightest <= 140)
      {
        continue;
      }
      ++f.Pixels;
      f.CenterX += x;
      f.CenterY += y;
      f.MinX = std::min(f.MinX, x);
      f.MaxX = std::max(f.MaxX, x);
      f.MinY = std::min(f.MinY, y);
      f.MaxY = std::max(f.MaxY, y);
      if (x == 0 || y == 0 || x == f.Width - 1 || y == f.Height - 1)
      {
        ++f.Border;
      }
    }
  }
  if (f.Pixels > 0)
  {
    f.CenterX /= static_cast<double>(f.Pixels);
    f.CenterY /= static_cast<double>(f.Pixels);
  }
  return f;
}

/// The frames a --frames run wrote, in order.
std::vector<Figure> ReadFrames(const std::string& dir)
{
  vtksys::Directory d;
  d.Load(dir);
  std::vector<std::string> names;
  for (unsigned long i = 0; i < d.GetNumberOfFiles(); ++i)
  {
    const std::string name = d.GetFile(i);
    if (name.size() > 4 && name.substr(name.size() - 4) == ".png")
    {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  std::vector<Figure> frames;
  for (const std::string& name : names)
  {
    frames.push_back(Read(dir + "/" + name));
  }
  return frames;
}

/// Every frame holds the figure and none touches the picture's edge; returns the spread of
/// the figure's centre over the frames (in pixels, along x).
int CheckInside(const std::vector<Figure>& frames, int expected, double& spread)
{
  ARMATURE_CHECK(static_cast<int>(frames.size()) == expected);
  double lo = 1e300, hi = -1e300;
  int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
  for (const Figure& f : frames)
  {
    if (f.Pixels <= 20 || f.Border != 0)
    {
      std::cerr << "frame " << (&f - frames.data()) << ": " << f.Pixels << " figure pixels, "
                << f.Border << " on the edge, x " << f.MinX << " to " << f.MaxX << ", y " << f.MinY
                << " to " << f.MaxY << "\n";
    }
    ARMATURE_CHECK(f.Pixels > 20);
    ARMATURE_CHECK(f.Border == 0);
    lo = std::min(lo, f.CenterX);
    hi = std::max(hi, f.CenterX);
    minX = std::min(minX, f.MinX);
    maxX = std::max(maxX, f.MaxX);
    minY = std::min(minY, f.MinY);
    maxY = std::max(maxY, f.MaxY);
  }
  // Framed, not lost in a corner: over the animation the figure spans most of one side.
  const Figure& first = frames.front();
  ARMATURE_CHECK(maxX - minX > first.Width / 2 || maxY - minY > first.Height / 2);
  spread = hi - lo;
  return EXIT_SUCCESS;
}

/// Runs the tool; on failure, says what it printed (the test's log shows why).
Result Render(const std::string& args)
{
  Result r = Run(Exe, Dir, args);
  if (r.Code != 0)
  {
    std::cerr << "armature " << args << ": exit " << r.Code << " (signal " << r.Signal
              << ")\nstdout: " << r.Out << "\nstderr: " << r.Err << "\n";
  }
  return r;
}

int FrameCount(const std::string& out)
{
  // "wrote N frames (...)"
  const std::string::size_type at = out.find("wrote ");
  return at == std::string::npos ? -1 : std::atoi(out.c_str() + at + 6);
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureRenderFramingCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string walk = std::string(argv[2]) + "/walk.bvh";
  Dir = argv[3];
  vtksys::SystemTools::RemoveADirectory(Dir);
  vtksys::SystemTools::MakeDirectory(Dir);

  // --- --frames: the camera frames every frame (the walker travels along the clip), from
  // the side, where the walk crosses the picture.
  const std::string fixed = Dir + "/fixed", followed = Dir + "/followed";
  Result r = Render(
    "render " + Quote(walk) + " --frames " + Quote(fixed) + " --fps 10 --size 160x120 --view side");
  ARMATURE_CHECK(r.Code == 0);
  const int frames = FrameCount(r.Out);
  ARMATURE_CHECK(frames >= 20);
  double fixedSpread = 0;
  ARMATURE_CHECK(CheckInside(ReadFrames(fixed), frames, fixedSpread) == EXIT_SUCCESS);
  std::cout << "fixed camera: the walker's centre moves " << fixedSpread << " px\n";
  ARMATURE_CHECK(fixedSpread > 40); // it walks across the picture

  // --- --follow: the camera moves with the walker; it stays near the centre, inside.
  r = Render("render " + Quote(walk) + " --frames " + Quote(followed) +
    " --fps 10 --size 160x120 --view side --follow");
  ARMATURE_CHECK(r.Code == 0);
  double followSpread = 0;
  const std::vector<Figure> followFrames = ReadFrames(followed);
  ARMATURE_CHECK(CheckInside(followFrames, frames, followSpread) == EXIT_SUCCESS);
  std::cout << "following camera: the walker's centre moves " << followSpread << " px\n";
  ARMATURE_CHECK(followSpread < fixedSpread / 3);
  for (const Figure& f : followFrames)
  {
    ARMATURE_CHECK(std::abs(f.CenterX - f.Width / 2.0) < 0.2 * f.Width);
  }

  // --- --view: each view frames the figure (inside, filling the picture), and they differ.
  std::vector<Figure> views;
  for (const char* view : { "front", "side", "top", "iso" })
  {
    const std::string png = Dir + "/view-" + view + ".png";
    r = Render(
      "render " + Quote(walk) + " --time 1 --size 160x120 --view " + view + " -o " + Quote(png));
    ARMATURE_CHECK(r.Code == 0);
    const Figure f = Read(png);
    ARMATURE_CHECK(f.Pixels > 20 && f.Border == 0);
    ARMATURE_CHECK(f.MaxX - f.MinX > f.Width / 2 || f.MaxY - f.MinY > f.Height / 2);
    views.push_back(f);
  }
  // From the front and the side the walker stands (taller than wide at this scale); from the
  // top it is seen along its height.
  const Figure &front = views[0], &top = views[2];
  const double frontAspect = double(front.MaxY - front.MinY) / (front.MaxX - front.MinX + 1);
  const double topAspect = double(top.MaxY - top.MinY) / (top.MaxX - top.MinX + 1);
  std::cout << "height/width: front " << frontAspect << ", top " << topAspect << "\n";
  ARMATURE_CHECK(frontAspect > 1.5 * topAspect);

  // --- Labels: the major joints by default, every joint with `--labels all`.
  const std::string major = Dir + "/labels.png", all = Dir + "/labels-all.png";
  r = Render("render " + Quote(walk) + " --time 1 --size 640x480 --labels -o " + Quote(major));
  ARMATURE_CHECK(r.Code == 0);
  r = Render("render " + Quote(walk) + " --time 1 --size 640x480 --labels all -o " + Quote(all));
  ARMATURE_CHECK(r.Code == 0);
  const long long majorText = Read(major).White, allText = Read(all).White;
  std::cout << "label pixels: major joints " << majorText << ", all joints " << allText << "\n";
  ARMATURE_CHECK(majorText > 0 && allText > majorText * 3 / 2);

  // --- Usage errors.
  r = Run(Exe, Dir, "render " + Quote(walk) + " --view back -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--view expects front, side, top or iso, got 'back'"));
  r = Run(Exe, Dir, "render " + Quote(walk) + " --follow -o " + Quote(Dir + "/never.png"));
  ARMATURE_CHECK(r.Code == 2);
  ARMATURE_CHECK(Contains(r.Err, "--follow moves the camera from frame to frame"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.png"));
  return EXIT_SUCCESS;
}
