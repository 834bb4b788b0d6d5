// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between the skeleton data contract (vtkPolyData arrays) and the core.
// Not wrapped: it exposes core types. Functions that code outside the Filters library calls
// (Armature::Rendering, the tests) are exported on purpose (VTKARMATUREFILTERS_EXPORT); the
// others stay hidden inside the library.
#ifndef ArmatureSkeletonIO_h
#define ArmatureSkeletonIO_h

#include "AnimationClip.h"
#include "Skeleton.h"
#include "SkinningJob.h"

#include "vtkArmatureFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkPolyData;

namespace armature
{
namespace vtk
{

/// Reads JointName, JointParent, RestLocal and the optional InverseBind and PoseLocal point
/// arrays into `out` and finalizes it (validation, derived inverse binds, FK). Returns "" or a
/// message naming the array, the joint and the problem.
VTKARMATUREFILTERS_EXPORT std::string ReadSkeleton(vtkPolyData* skeleton, Skeleton& out);

/// Poses `out` again from `skeleton`'s PoseLocal alone (RestLocal when absent): PoseWorld,
/// Skinning and the palette are recomputed, nothing is allocated. For a skeleton `out` was
/// read from by ReadSkeleton whose joints, RestLocal and InverseBind have not changed since
/// (the caller checks). Returns "" or the message ReadSkeleton would give for the pose.
std::string ReadPose(vtkPolyData* skeleton, Skeleton& out);

/// Writes the skeleton into `out` following the data contract: one point per joint at its
/// PoseWorld origin, one line (parent, child) per non-root joint, and the point arrays
/// JointName, JointParent, RestLocal, InverseBind, PoseLocal, PoseWorld, Skinning. Other point,
/// cell and field arrays already in `out` (e.g. from a shallow copy of the input) are kept.
void WriteSkeleton(const Skeleton& skeleton, vtkPolyData* out);

/// Reads the clips stored in field data (ClipNames, ClipChannels, ClipChannelKeyOffsets,
/// ClipKeyTimes, ClipKeyValues; see docs/DataContract.md). No ClipNames array: no clips, "".
VTKARMATUREFILTERS_EXPORT std::string ReadClips(vtkFieldData* fd,
  std::vector<AnimationClip>& clips);

/// Replaces the MorphWeights_<node> arrays of `fd` with the weights that `clip`'s weights
/// channels give at `time` (clamped), one array per morph node it animates, named after the
/// node in fd's MorphNodes; does nothing without a clip. Returns "" or what is wrong.
std::string WriteMorphWeights(const AnimationClip* clip, double time, vtkFieldData* fd);

/// Replaces the clip arrays of `fd` with `clips`.
void WriteClips(const std::vector<AnimationClip>& clips, vtkFieldData* fd);

/// Poses `skeleton` (finalized) with `clip` at `time` (clamped to the clip): PoseLocal, then
/// PoseWorld and Skinning. Returns "" or why the clip cannot drive the skeleton.
std::string PoseFromClip(const AnimationClip& clip, double time, Skeleton& skeleton);

/// True for arrays of an integer element type (char ... unsigned long long, vtkIdType).
VTKARMATUREFILTERS_EXPORT bool IsIntegerArray(vtkDataArray* array);

/// The core's element type of a VTK data type; false for types the core does not take.
VTKARMATUREFILTERS_EXPORT bool ToScalarType(int vtkType, ScalarType& out);

/// `a` itself when it is contiguous (array-of-structures), else a plain copy of it, made once
/// and kept alive in `keep`: the core's jobs read raw interleaved memory.
VTKARMATUREFILTERS_EXPORT vtkDataArray* Contiguous(vtkDataArray* a,
  std::vector<vtkSmartPointer<vtkDataArray>>& keep);

/// Removes the clip arrays from `fd`.
void RemoveClips(vtkFieldData* fd);

} // namespace vtk
} // namespace armature

#endif
