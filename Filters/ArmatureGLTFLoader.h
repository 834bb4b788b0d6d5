// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of vtkGLTFCharacterReader: VTK 9.1's vtkGLTFDocumentLoader run on untrusted
// files. Not wrapped.
//
// The loader parses the JSON and loads the buffers (data URIs, external files, the GLB binary
// chunk); everything else is decoded by the reader's own code (ArmatureGLTFAccessor.h says
// why). On the way, VTK 9.1's loader needs these workarounds:
// - jsoncpp, behind the loader, throws on a value of the wrong type: every loader call is
//   guarded, and an exception is a read error;
// - it trusts the sizes of node matrix / translation / rotation / scale arrays (a wild read)
//   and the byteLength of embedded buffers (allocated before decoding): both are checked
//   before it runs;
// - it would extract meshes, animations, skins and images without range checks: it is handed
//   a model without them, and they are put back after the buffers are loaded;
// - it reports through vtkErrorMacro / vtkWarningMacro with file and line prefixes: its
//   messages are collected, one line each;
// - after a GLB's binary chunk it appends an empty copy of buffer 0, shifting every further
//   buffer by one: the copy is removed.
#ifndef ArmatureGLTFLoader_h
#define ArmatureGLTFLoader_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkGLTFDocumentLoader.h"    // For vtkGLTFDocumentLoader::Model

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace armature
{
namespace gltf
{

/// Loads the JSON document and the buffers of `file` (glb: a .glb container, else a .gltf).
/// Returns "" and sets `model` (Buffers loaded; Nodes, Meshes, Skins, Animations... as the
/// JSON declares them, not extracted by the loader), appending the loader's warnings to
/// `warnings`; or returns what is wrong, without the file name ("not a valid glTF 2.0
/// document (...)", "node 0 ('root'): matrix must be an array of 16 numbers, it has 12
/// values", "buffer 0 declares a byteLength of ...", the loader's own messages), with `model`
/// reset. With `targetNames`, also the morph target names of each mesh (mesh.extras.targetNames,
/// VTK's loader skips extras; empty for a mesh without them). With `samplerFloat64`, per
/// animation and sampler the buffer views of its float64 key times and values
/// (sampler.extras.armature.inputFloat64 / outputFloat64, docs/DataContract.md): {-1, -1}
/// without them, {-2, -2} when extras.armature is there but does not hold two view indices.
/// With `nodeTRS`, per node its translation, rotation (x, y, z, w) and scale as the JSON's
/// doubles, glTF's defaults for those left out (10 values; empty when one is malformed).
VTKARMATUREFILTERS_EXPORT std::string LoadModel(const std::string& file,
  bool glb,
  std::shared_ptr<vtkGLTFDocumentLoader::Model>& model,
  std::vector<std::string>& warnings,
  std::vector<std::vector<std::string>>* targetNames = nullptr,
  std::vector<std::vector<std::array<int, 2>>>* samplerFloat64 = nullptr,
  std::vector<std::vector<double>>* nodeTRS = nullptr);

} // namespace gltf
} // namespace armature

#endif
