// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Whether `armature render` can open a render window here. Kept apart from the VTK sources:
// Xlib's macros (Status, None, Bool...) clash with VTK's headers.
#ifndef ArmatureDisplay_h
#define ArmatureDisplay_h

#include <string>

namespace armature
{
namespace cli
{

/// "" when rendering can start; otherwise what is missing and what to do. With VTK's GLX
/// render window (Debian's VTK), off-screen rendering still needs an X display, and VTK aborts
/// the process (SIGABRT) when it finds none: this checks DISPLAY and opens it first.
std::string CheckDisplay();

} // namespace cli
} // namespace armature

#endif
