// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature pose ... --layer CLIP[:WEIGHT[:additive]] ... [--mask JOINT[:VALUE]]`: clips of one
// file blended as animation layers by vtkSkeletonBlend (ArmatureLayers.cxx).
#ifndef ArmatureLayers_h
#define ArmatureLayers_h

#include "vtkSmartPointer.h"

#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkSkeletonBlend;

namespace armature
{
namespace cli
{

struct Arguments;

/// One --layer and the --mask options after it.
struct LayerSpec
{
  std::string Clip; ///< an index or a name, as given
  double Weight = 1.0;
  bool Additive = false;
  std::vector<std::pair<std::string, double>> Masks; ///< joint, value (with descendants)
};

/// The --layer and --mask options in command-line order: "" or a usage error (a weight that is
/// not a finite number >= 0, a mode other than additive or normal, a mask value outside [0, 1],
/// a --mask before any --layer).
std::string ParseLayers(const Arguments& args, std::vector<LayerSpec>& layers);

/// The index of clip `text` (an index or a name) among `names`; -1 with `error` set ("--layer
/// 'run': FILE has no clip named 'run' (its clips: walk, wave)") when there is none.
int FindLayerClip(const std::string& text,
  const std::vector<std::string>& names,
  const std::string& file,
  std::string& error);

/// The blend of the layers: layer i is output port `port` of sources[i] (which plays layer i's
/// clip). A layer with masks starts masked out (0 on every joint), then each --mask sets its
/// joint and the joint's descendants, in order. Updates sources[0] to read the joint names;
/// nullptr with `error` set when that fails or a mask names a joint the skeleton lacks.
vtkSmartPointer<vtkSkeletonBlend> BlendLayers(const std::vector<LayerSpec>& layers,
  const std::vector<vtkAlgorithm*>& sources,
  int port,
  const std::string& file,
  std::string& error);

} // namespace cli
} // namespace armature

#endif
