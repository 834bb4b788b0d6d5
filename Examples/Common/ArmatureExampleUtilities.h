// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// What every example does the same way: read `--out DIR [--fps N] [--size WxH]`, then either
// write the animation's frames as PNGs off screen (headless, for tests and CI) or play it in an
// interactive window. Header-only: example code, not library API.
#ifndef ArmatureExampleUtilities_h
#define ArmatureExampleUtilities_h

#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonGlyphFilter.h"

#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkIdList.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace armature
{
namespace example
{

struct ExampleOptions
{
  std::string File;         ///< the optional positional argument (examples that read a file)
  std::string OutDirectory; ///< empty: interactive window
  double FrameRate = 12.0;
  int Width = 800;
  int Height = 400;
};

/// Parses the options shared by the examples (and one optional file when `fileArgument`
/// names it for the usage text). Prints the usage and returns false on error
/// or --help (`exitCode` says which).
inline bool ParseExampleOptions(int argc,
  char** argv,
  const char* name,
  const char* what,
  ExampleOptions& options,
  int& exitCode,
  const char* fileArgument = nullptr)
{
  const bool takesFile = fileArgument != nullptr;
  auto usage = [&](std::ostream& os)
  {
    os << "usage: " << name << (takesFile ? std::string(" [") + fileArgument + "]" : std::string())
       << " [--frames DIR] [--fps N] [--size WxH]\n"
       << what << "\n"
       << "  --frames DIR  write every frame as DIR/" << name
       << "_NNNN.png off screen (no window)\n"
          "  --fps N     frames per second of the clip to show or write (default "
       << options.FrameRate << ")\n"
       << "  --size WxH  window size (default " << options.Width << "x" << options.Height << ")\n";
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "-h" || a == "--help")
    {
      usage(std::cout);
      exitCode = 0;
      return false;
    }
    if ((a == "--frames" || a == "--out") && hasValue)
    {
      if (a == "--out")
      {
        // The armature tool's spelling is --frames DIR: the old one still works.
        std::cerr << name << ": warning: --out is deprecated, use --frames DIR\n";
      }
      options.OutDirectory = argv[++i];
    }
    else if (a == "--fps" && hasValue)
    {
      options.FrameRate = std::atof(argv[++i]);
    }
    else if (a == "--size" && hasValue &&
      std::sscanf(argv[++i], "%dx%d", &options.Width, &options.Height) == 2)
    {
    }
    else if (takesFile && options.File.empty() && !a.empty() && a[0] != '-')
    {
      options.File = a;
    }
    else
    {
      std::cerr << name << ": error: bad argument '" << a << "'\n";
      usage(std::cerr);
      exitCode = 2;
      return false;
    }
  }
  if (!(options.FrameRate > 0) || options.Width < 16 || options.Height < 16)
  {
    std::cerr << name << ": error: --fps must be positive and --size at least 16x16\n";
    exitCode = 2;
    return false;
  }
  return true;
}

/// A small caption in a viewport's top-left corner.
inline void AddCaption(vtkRenderer* renderer, const char* text)
{
  vtkNew<vtkTextActor> caption;
  caption->SetInput(text);
  caption->GetTextProperty()->SetFontSize(16);
  caption->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  caption->SetPosition(10, 10);
  renderer->AddViewProp(caption);
}

/// Writes the frames (with --out) or plays the clip interactively. Returns the exit code.
inline int RunExample(const char* name,
  vtkRenderWindow* window,
  const ExampleOptions& options,
  vtkAlgorithm* timeSource = nullptr)
{
  window->SetSize(options.Width, options.Height);
  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetTimeSource(timeSource);
  player->SetFrameRate(options.FrameRate);
  if (!options.OutDirectory.empty())
  {
    // Off screen: no window opens, but an X display (or Xvfb) is still needed by GLX.
    window->SetOffScreenRendering(1);
    const int frames = player->WriteFrames(options.OutDirectory.c_str(), name);
    if (frames < 0)
    {
      std::cerr << name << ": error: could not write the frames to " << options.OutDirectory
                << "\n";
      return 1;
    }
    std::cout << name << ": wrote " << frames << " frames to " << options.OutDirectory << "\n";
    return 0;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  window->SetWindowName(name);
  interactor->Initialize();
  player->Play(); // loops the clip in real time while the view stays interactive
  interactor->Start();
  return 0;
}

} // namespace example
} // namespace armature

#endif
