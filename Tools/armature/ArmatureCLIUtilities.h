// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the `armature` subcommands: error capture, file I/O, summaries, and the
// one way the tool writes numbers and JSON strings.
#ifndef ArmatureCLIUtilities_h
#define ArmatureCLIUtilities_h

#include "vtkCommand.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkFieldData;
class vtkInformation;
class vtkMultiBlockDataSet;
class vtkObject;
class vtkPointSet;
class vtkPolyData;

namespace armature
{
namespace cli
{

/// Collects the error (and warning) messages of the VTK objects it watches, so the tool can
/// report them once, prefixed with its own name, instead of VTK's multi-line dumps.
class ErrorCapture
{
public:
  ErrorCapture();
  ~ErrorCapture();
  void Watch(vtkObject* object);
  bool Failed() const { return !this->Errors.empty(); }
  /// The captured errors joined by "; ", or `fallback` when there are none.
  std::string Message(const std::string& fallback) const;

private:
  class Observer;
  vtkSmartPointer<vtkCommand> Command;
  std::vector<std::string> Errors;
};

/// A number for JSON: the shortest text that reads back as the same double (full precision);
/// -0 is written 0, NaN and infinities null.
std::string JsonNumber(double value);

/// A number for people: at most 6 significant digits (4.1329199999999995 -> 4.13292), in the
/// classic locale; -0 is written 0.
std::string HumanNumber(double value);

/// `text` as a JSON string literal: quoted, with quotes, backslashes and control characters
/// escaped.
std::string JsonString(const std::string& text);

/// The polydata blocks of a multiblock (a skinned glTF character's primitives) appended into
/// one polydata, in block order; a posed mesh keeps its SkinnedAtTime field array.
vtkSmartPointer<vtkPolyData> AppendBlocks(vtkMultiBlockDataSet* blocks);

/// Where `time` lies outside `range` (a clip's start and end), warns on stderr ("armature
/// <command>: warning: time 99 is outside the clip (0 to 1.25 s): the pose at 1.25 s is held",
/// as glTF samplers hold their first and last keys) and returns the note for the command's own
/// report (", held at 1.25"); returns "" inside the range.
std::string CheckClipTime(const std::string& command, double time, const double range[2]);

/// CheckClipTime with the TIME_RANGE of a pipeline output's information; "" without one.
std::string CheckClipTime(const std::string& command, double time, vtkInformation* info);

/// Routes what VTK reports outside the observed objects (its output window and its logger)
/// through the tool's own "armature <command>: error|warning: ..." lines on stderr, without
/// VTK's file/line preambles and colour codes; debug and informational lines are dropped.
void RouteVTKMessages(const std::string& command);

/// Lower-case extension with the dot (".vtp"), "" when none.
std::string Extension(const std::string& path);

/// Where `mesh` (a point set, or a block of a composite) is already posed (it carries
/// vtkSkinningFilter's SkinnedAtTime field array), the note that says so ("field array
/// SkinnedAtTime = 0.5"); "" for a mesh in bind pose.
std::string PosedMeshNote(vtkDataObject* mesh);

/// A .vtp whose point data has a JointName array.
bool IsSkeletonFile(const std::string& path);

/// Reads a .vtp or .vtu mesh; nullptr with `error` set when it cannot.
vtkSmartPointer<vtkPointSet> ReadPointSet(const std::string& path, std::string& error);
/// Reads a mesh: a .vtp or .vtu (ReadPointSet), or a .vtm of point sets (what `pose -o X.vtm`
/// and `ik --mesh-out X.vtm` write: one block per primitive); nullptr with `error` set when it
/// cannot.
vtkSmartPointer<vtkDataObject> ReadMesh(const std::string& path, std::string& error);

/// Whether `data` can be written to `path` by its extension (.vtp: polydata, .vtu: any point
/// set, .vtm: composite).
bool CanWrite(vtkDataObject* data, const std::string& path, std::string& error);

/// Writes with the XML writer that the extension names (binary, appended, compressed).
bool WriteDataObject(vtkDataObject* data, const std::string& path, std::string& error);

struct ClipSummary
{
  std::string Name;
  int Channels = 0;
  long long Keys = 0;
  double Start = 0;
  double End = 0;
};

/// One entry per clip stored in a skeleton's field data (see docs/DataContract.md).
std::vector<ClipSummary> SummarizeClips(vtkFieldData* fd);

struct InfluenceStatistics
{
  int Sets = 0;
  int Components = 0; ///< influences per vertex over all sets
  int MaxNonZero = 0;
  long long MaxJoint = -1;
  double MinSum = 0;
  double MaxSum = 0;
  long long ZeroWeight = 0;
  bool HasNormals = false;
  std::string Error; ///< a missing WEIGHTS_n, a negative or NaN weight...
};

InfluenceStatistics ComputeInfluenceStatistics(vtkPointSet* mesh);

/// The value of a --method option ("linear", the default when empty, or "dualquat") as a
/// vtkSkinningFilter method (LINEAR, DUAL_QUATERNION). False with a message for anything else.
bool ParseSkinningMethod(const std::string& value, int& method, std::string& error);

} // namespace cli
} // namespace armature

#endif
