// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The inverse of BVHParser: a BVHDocument back to BVH text, and the Euler angles of a
// rotation in any BVH channel order. VTK-free: plain C++17 + GLM.
//
// FormatBVH writes what ParseBVH reads back to the same document: HIERARCHY with one ROOT per
// root joint (a forest gives several), JOINT blocks nested in file order, an End Site block for
// each joint marked IsEndSite, MOTION with "Frames:", "Frame Time:" and one line per frame.
// Every number is written with 17 significant digits, so the parsed values are the written
// doubles exactly.
#ifndef BVHWriter_h
#define BVHWriter_h

#include "ArmatureMath.h"
#include "BVHParser.h"

#include <string>

namespace armature
{

/// Euler angles of the rotation part of `m` (its upper-left 3x3, a rotation: orthonormal,
/// determinant 1) for the intrinsic order `order` (three distinct rotation channels, as listed
/// in a CHANNELS line): R = R_order[0](a0) * R_order[1](a1) * R_order[2](a2), angles in
/// degrees, the middle one in [-90, 90]. At (or near) gimbal lock the last angle is chosen
/// first and the first one solves exactly for the rest, so the angles always rebuild R to
/// rounding. Returns false when `order` is not three distinct rotation channels.
bool BVHEulerAngles(const Mat4& m, const BVHChannel order[3], double degrees[3]);

/// The BVH text of `doc`. Returns "" or why the document cannot be written: a joint whose
/// parent does not precede it or which does not follow its parent's subtree (file order is a
/// depth-first pre-order), an End Site with channels or children, a ROOT that is an End Site,
/// a name that is empty, has surrounding blanks, a brace or a line break, repeated names, no
/// frames, a frame time not finite and > 0, or a motion of the wrong size or not finite.
std::string FormatBVH(const BVHDocument& doc, std::string& text);

} // namespace armature

#endif
