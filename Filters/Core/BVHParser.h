// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A strict, fast parser of BVH (Biovision Hierarchy) motion capture files, and the evaluation
// of their poses. VTK-free: plain C++17 + GLM.
//
// Format accepted
// ---------------
//   HIERARCHY
//   ROOT <name>                     one or more ROOTs (a forest)
//   {
//     OFFSET x y z                  exactly once per joint and per End Site
//     CHANNELS n c1 ... cn          exactly once per ROOT/JOINT, n in 1..6, distinct names among
//                                   Xposition Yposition Zposition Xrotation Yrotation Zrotation
//                                   (case-sensitive, as files write them), any order
//     JOINT <name> { ... }          children, nested to any depth (parsed without recursion)
//     End Site { OFFSET x y z }     a leaf without channels
//   }
//   MOTION
//   Frames: N                       N >= 1 (a take needs at least one frame)
//   Frame Time: T                   finite, T > 0 (seconds per frame)
//   v v v ...                       exactly N * (total channel count) numbers
//
// Keywords are case-sensitive. Tokens are separated by any whitespace (spaces, tabs, CR, LF);
// CRLF or LF line endings, trailing spaces, a missing final newline and a UTF-8 byte order mark
// are accepted. A joint's name is the rest of its ROOT/JOINT line with surrounding blanks
// removed (it may contain inner spaces but no brace); names must be unique. OFFSET and CHANNELS
// may come in either order but before the closing brace. The motion section is read as one
// whitespace-separated stream of numbers: line breaks between frames do not matter, but the
// count must be exact (fewer or more values are errors). Numbers are decimal (optional sign,
// digits with an optional '.', optional exponent; ".5" and "5." are accepted); "nan", "inf",
// hexadecimal and out-of-range values are errors. Parsing does not depend on the C locale.
//
// Errors are returned as "line N: message" (N counted from 1; LF, CRLF or a lone CR end a
// line). No exception leaves the API. Memory is bounded by a small multiple of the input size
// (counts read from the file are checked against the bytes actually present before anything
// is allocated).
//
// Conventions
// -----------
// * Joints are stored in file order (depth-first pre-order), so parents precede children.
// * Each End Site becomes a joint (IsEndSite = true, no channels) named "<Parent>_End"; when
//   that name is taken (by a file joint or an earlier End Site) it becomes "<Parent>_End2",
//   "<Parent>_End3", ..., the first free one. File names are never changed.
// * Rotation channels are in degrees in the file (and in BVHDocument::Motion). For a joint
//   whose rotation channels are listed c1 c2 c3 (e.g. "Zrotation Xrotation Yrotation") the
//   local rotation is R = R_c1(a1) * R_c2(a2) * R_c3(a3) acting on column vectors: intrinsic
//   rotations applied in the listed order, the standard BVH reading (delfem2's
//   SetPose_BioVisionHierarchy multiplies the per-channel quaternions in the same order).
//   R_X, R_Y, R_Z are the right-handed elementary rotations (counter-clockwise looking down
//   the axis towards the origin).
// * Translation: PoseLocal = Translate(Offset + p) * R, where p = (Xposition, Yposition,
//   Zposition) of the joint's channels (0 for a missing one) in the parent's frame, whatever
//   the position channels' place among the rotation channels. This is the sum rule of the
//   classic BVH description ("for the root object, the translation data will be the sum of
//   the offset data and the translation data from the motion section"). delfem2 and Blender's
//   importer let the position channels replace the offset instead; both rules agree whenever
//   the OFFSET of a joint with position channels is zero, the usual case (walk.bvh's root).
// * RestLocal = Translate(Offset) (rotation identity, channel values ignored).
// * World transforms follow the library's convention: World(j) = World(Parent(j)) * Local(j).
// * Units and axes are the file's; ConvertBVH rescales or turns a Z-up take into Y-up.
#ifndef BVHParser_h
#define BVHParser_h

#include "ArmatureMath.h"
#include "ArmatureSpan.h"

#include <cstddef>
#include <string>
#include <vector>

namespace armature
{

enum class BVHChannel
{
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/// The channel's name as files write it ("Xposition", ...).
const char* BVHChannelName(BVHChannel c);

struct BVHJoint
{
  std::string Name;
  /// Index of the parent joint in BVHDocument::Joints, -1 for a ROOT. Parents precede children.
  int Parent = -1;
  /// OFFSET: the joint's origin in its parent's frame (file units).
  Vec3 Offset = Vec3(0.0);
  /// CHANNELS in file order; empty for an End Site.
  std::vector<BVHChannel> Channels;
  /// The joint's channels are values [FirstChannel, FirstChannel + Channels.size()) of a frame.
  /// For an End Site, the number of channels declared before it (an empty range).
  int FirstChannel = 0;
  bool IsEndSite = false;
};

struct BVHDocument
{
  /// #J joints, ROOTs, JOINTs and End Sites, in file order.
  std::vector<BVHJoint> Joints;
  /// N >= 1 after a successful parse.
  int NumberOfFrames = 0;
  /// Seconds per frame, > 0 after a successful parse.
  double FrameTime = 0.0;
  /// C, the sum of the joints' channel counts.
  int NumberOfChannels = 0;
  /// N x C values, row-major (frame f, channel c at f * C + c), as in the file: positions in
  /// file units, rotations in degrees.
  std::vector<double> Motion;
};

/// Parses a BVH document.
///
/// Inputs:
///   text  size bytes (need not be NUL-terminated; NUL bytes are errors)
/// Outputs:
///   out   the document; left empty (default-constructed) on failure
/// Returns "" on success, else "line N: message".
std::string ParseBVH(const char* text, std::size_t size, BVHDocument& out);

/// Reads and parses a file. Returns "" on success, "cannot open file '<path>'" or
/// "cannot read file '<path>'" when unreadable, else ParseBVH's error.
std::string ReadBVHFile(const std::string& path, BVHDocument& out);

/// Local transform of joint `joint` at frame `frame` (clamped to [0, N-1]):
/// Translate(Offset + position channels) * R_c1 * R_c2 * R_c3.
/// An out-of-range joint gives the identity; a document without motion gives the rest pose.
Mat4 BVHLocalTransform(const BVHDocument& doc, int joint, int frame);

/// Translate(Offset) of joint `joint` (identity when out of range).
Mat4 BVHRestLocalTransform(const BVHDocument& doc, int joint);

/// Duration of the take: (N - 1) * FrameTime seconds (0 when N <= 1).
double BVHDuration(const BVHDocument& doc);

/// Samples the local transforms at time `time` in seconds; frame k is at k * FrameTime, the
/// time is clamped to [0, BVHDuration]. Between frames k and k+1 (weight a in (0,1)) the
/// local translation is lerped and the local rotation slerped (shortest path) between the two
/// frames' local transforms. With nearestFrame, the nearest frame's transforms are returned
/// (ties round up) without blending.
///
/// Inputs:
///   doc        a parsed document
///   time       seconds (NaN counts as 0)
/// Outputs:
///   poseLocal  #J local transforms (Joints order)
/// Returns false, writing nothing, when poseLocal.size() != #J.
bool SampleBVH(const BVHDocument& doc, double time, bool nearestFrame, Span<Mat4> poseLocal);

/// World transforms from local ones: world[j] = world[Parent(j)] * local[j].
///
/// Inputs:
///   doc        its Joints give the parents (parents precede children)
///   poseLocal  #J local transforms
/// Outputs:
///   poseWorld  #J world transforms (may not alias poseLocal)
/// Returns false, writing nothing, when a size differs from #J.
bool BVHLocalToWorld(const BVHDocument& doc, Span<const Mat4> poseLocal, Span<Mat4> poseWorld);

/// The up axis of a file's coordinates.
enum class BVHUpAxis
{
  Y, ///< the usual BVH convention: kept as is
  Z  ///< converted to Y-up by the rotation (x, y, z) -> (x, z, -y)
};

/// Converts a document in place: offsets and position channels are multiplied by `scale`
/// (e.g. 0.01 for centimetres to metres), and, for BVHUpAxis::Z, the whole take is expressed
/// in Y-up coordinates with the rotation C: (x, y, z) -> (x, z, -y). Every local transform L
/// becomes C * S(L) * C^-1 (S scaling the translation), so every world joint position p becomes
/// C * scale * p. This is exact: the channels are renamed and negated where C maps an axis
/// onto a negative one (Yrotation a -> Zrotation -a, Zrotation a -> Yrotation a, likewise for
/// positions), so the result is again a valid BVH document. ConvertBVH(doc, 1, Y) does nothing,
/// the default keeps file units and axes.
/// Returns "" or an error (scale not finite and > 0) without changing doc.
std::string ConvertBVH(BVHDocument& doc, double scale, BVHUpAxis fileUpAxis);

} // namespace armature

#endif
