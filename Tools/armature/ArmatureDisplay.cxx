// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureDisplay.h"

#include "vtkRenderingOpenGLConfigure.h"

#include <cstdlib>

#if defined(VTK_USE_X) && defined(ARMATURE_HAVE_XLIB) && !defined(VTK_OPENGL_HAS_EGL) &&           \
  !defined(VTK_OPENGL_HAS_OSMESA)
#define ARMATURE_CHECK_X_DISPLAY
#include <X11/Xlib.h>
#endif

namespace armature
{
namespace cli
{

std::string CheckDisplay()
{
#ifdef ARMATURE_CHECK_X_DISPLAY
  const char* const what = ": run it under a virtual X server (xvfb-run -a armature render ...), "
                           "or build Armature against a VTK made for off-screen rendering "
                           "(EGL or OSMesa)";
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
  {
    return std::string("no X display (DISPLAY is not set), and this VTK renders through X even "
                       "off screen") +
      what;
  }
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    return std::string("cannot open the X display '") + name + "'" + what;
  }
  XCloseDisplay(display);
#endif
  return std::string();
}

} // namespace cli
} // namespace armature
