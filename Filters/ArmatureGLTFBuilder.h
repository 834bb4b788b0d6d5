// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of vtkGLTFCharacterWriter: a glTF 2.0 document being built (its JSON and its
// one binary buffer) and the three ways to write it: a .gltf with the buffer embedded as a
// base64 data URI, a .gltf with a .bin next to it, or a .glb. Not wrapped: it exposes jsoncpp.
//
// Accessors are appended one buffer view each, 4-byte aligned (every glTF component type
// divides 4, so each view is aligned for its type). Write() writes temporary files in the
// destination's folder and renames them over the destination only when every byte is written,
// so a failed write leaves any previous file as it was.
#ifndef ArmatureGLTFBuilder_h
#define ArmatureGLTFBuilder_h

#include "vtk_jsoncpp.h" // For Json::Value

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace armature
{
namespace gltf
{

enum : int
{
  COMPONENT_UNSIGNED_BYTE = 5121,
  COMPONENT_UNSIGNED_SHORT = 5123,
  COMPONENT_UNSIGNED_INT = 5125,
  COMPONENT_FLOAT = 5126,
  TARGET_ARRAY_BUFFER = 34962,
  TARGET_ELEMENT_ARRAY_BUFFER = 34963
};

/// How Write() lays the buffer out.
enum class Container
{
  Embedded, ///< .gltf, the buffer as a base64 data URI
  Separate, ///< .gltf and a .bin beside it (same base name)
  Binary    ///< .glb: the JSON and the buffer in one file
};

class Builder
{
public:
  Builder();

  /// The document: asset, scenes, nodes, meshes, skins, animations... as the caller fills
  /// them; "buffers", "bufferViews" and "accessors" are managed by the builder.
  Json::Value Root;

  /// Appends `count` elements of `components` values each (`type` "SCALAR", "VEC2", ...,
  /// "MAT4") as a new buffer view and accessor; returns the accessor index. `target` 0 leaves
  /// the view's target out. `bounds` writes per-component min and max (of the stored values).
  int AddFloats(const std::vector<float>& values,
    const char* type,
    int components,
    int target,
    bool bounds);
  /// The same for unsigned integers stored as `componentType` (UNSIGNED_BYTE, _SHORT, _INT);
  /// values must fit the type. `normalized` marks normalized integers.
  int AddUnsigned(const std::vector<std::uint32_t>& values,
    int componentType,
    const char* type,
    int components,
    int target,
    bool normalized);

  /// Bytes of binary data so far.
  std::size_t BinarySize() const { return this->Bin.size(); }

  /// Writes the document to `path`. Returns "" or a message naming the file and the problem
  /// (missing folder, an I/O error); on failure nothing at `path` (or its .bin) has changed.
  std::string Write(const std::string& path, Container container);

private:
  int AddView(const void* data, std::size_t bytes, int target);
  std::vector<unsigned char> Bin;
};

} // namespace gltf
} // namespace armature

#endif
