// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of vtkGLTFCharacterReader: bounds-checked decoding of glTF accessors from the
// buffers that vtkGLTFDocumentLoader has loaded. Not wrapped.
//
// Why not the loader's own extraction (LoadModelData on the meshes, animations and skins)?
// VTK 9.1 reads accessors without checking them against the buffer sizes (a bad offset or
// count reads out of bounds), ignores extraction failures, loads only JOINTS_0 as integers
// (JOINTS_1 goes through a float array and comes out empty) and keeps keyframes in float
// arrays. So the reader lets the loader parse the JSON and load the buffers (data URIs,
// external files, the GLB binary chunk) and decodes accessors here, every range checked first.
#ifndef ArmatureGLTFAccessor_h
#define ArmatureGLTFAccessor_h

#include "vtkGLTFDocumentLoader.h" // For vtkGLTFDocumentLoader::Model

#include <cstddef>
#include <string>
#include <vector>

namespace armature
{
namespace gltf
{

/// A decoded accessor: Count elements of Components values each, row after row (matrices in
/// glTF's column-major order). Normalized integers are converted to reals as glTF specifies
/// (c / 255, max(c / 127, -1), c / 65535, max(c / 32767, -1)); other integers keep their value.
struct AccessorValues
{
  std::vector<double> Values;
  std::size_t Count = 0;
  int Components = 0;
  vtkGLTFDocumentLoader::AccessorType Type = vtkGLTFDocumentLoader::AccessorType::INVALID;
  vtkGLTFDocumentLoader::ComponentType ComponentType = vtkGLTFDocumentLoader::ComponentType::FLOAT;
  bool Normalized = false;

  bool IsInteger() const
  {
    return this->ComponentType != vtkGLTFDocumentLoader::ComponentType::FLOAT;
  }
};

/// An accessor without a bufferView (zeros, possibly with sparse values) is bounded by no data
/// in the file: at most this many values (count x components, 256 MB of doubles).
constexpr std::size_t MaximumValuesWithoutBufferView = std::size_t(1) << 25;

/// Decodes accessor `index` of `model` (whose Buffers are loaded), sparse substitution
/// included. Returns "" or what is wrong ("accessor 7 does not exist (the file has 5
/// accessors)", "accessor 2 reads bytes 0 to 960 of bufferView 1, which has 480 bytes", a
/// buffer shorter than its bufferView, a sparse index out of range, a huge accessor without a
/// bufferView...). Every range is checked before anything is allocated for it, so a huge
/// declared count fails fast.
std::string ReadAccessor(const vtkGLTFDocumentLoader::Model& model, int index, AccessorValues& out);

/// "SCALAR", "VEC3", ... and "FLOAT", "UNSIGNED_SHORT", ... for messages.
const char* TypeName(vtkGLTFDocumentLoader::AccessorType type);
const char* ComponentTypeName(vtkGLTFDocumentLoader::ComponentType type);

} // namespace gltf
} // namespace armature

#endif
