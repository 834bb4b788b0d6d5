// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of vtkGLTFCharacterWriter: a glTF 2.0 document being built (its JSON and the
// layout of its one binary buffer) and the three ways to write it: a .gltf with the buffer
// embedded as a base64 data URI, a .gltf with a .bin next to it, or a .glb. Not wrapped: it
// exposes jsoncpp.
//
// Accessors are appended one buffer view each, 4-byte aligned (every glTF component type
// divides 4, so each view is aligned for its type); float64 views (AddDoubles, no accessor)
// are 8-byte aligned. A view's bytes are not held: the caller
// gives their size and a function that fills them, and Write() lays the views out, writes the
// JSON and then streams the buffer view by view in bounded chunks (BIN chunk, .bin file or
// base64), so the peak memory of a write is a chunk, not the document. Small data (key
// times, inverse binds, images) can be handed over as a vector instead. Write() writes
// temporary files in the destination's folder and renames them over the destination only
// when every byte is written, so a failed write leaves any previous file as it was.
#ifndef ArmatureGLTFBuilder_h
#define ArmatureGLTFBuilder_h

#include "vtk_jsoncpp.h" // For Json::Value

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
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
  Embedded, ///< .gltf, the buffer (and each image) as a base64 data URI
  Separate, ///< .gltf and a .bin beside it (same base name)
  Binary    ///< .glb: the JSON and the buffer in one file
};

/// Fills elements [first, first + count) of an accessor into `out` (count elements of the
/// accessor's size, packed). Write() calls it chunk after chunk, in increasing order, once.
using ElementFill = std::function<void(std::size_t first, std::size_t count, unsigned char* out)>;

class Builder
{
public:
  Builder();

  /// The document: asset, scenes, nodes, meshes, skins, animations, materials, textures,
  /// samplers... as the caller fills them; "buffers", "bufferViews", "accessors" and "images"
  /// are managed by the builder.
  Json::Value Root;

  /// A new buffer view and accessor of `count` elements of `components` values (`type`
  /// "SCALAR", "VEC2", ..., "MAT4") stored as `componentType`, filled by `fill` when the file
  /// is written; returns the accessor index. `target` 0 leaves the view's target out,
  /// `normalized` marks normalized integers, and non-empty `min` / `max` (one value per
  /// component) are written as the accessor's bounds.
  int AddStream(std::size_t count,
    int componentType,
    const char* type,
    int components,
    int target,
    bool normalized,
    ElementFill fill,
    const std::vector<double>& min = std::vector<double>(),
    const std::vector<double>& max = std::vector<double>());

  /// Appends `values` (`components` per element) as floats, kept until the file is written
  /// (small data only); `bounds` writes per-component min and max (of the stored values).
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

  /// A buffer view (no accessor: glTF has no float64 component type) of `values` as
  /// little-endian doubles, 8-byte aligned in the buffer; returns the view's index. Kept until
  /// the file is written (small data only).
  int AddDoubles(const std::vector<double>& values);

  /// An image (its encoded bytes, "image/png" or "image/jpeg", and its name, left out when
  /// empty); returns its index in "images". Write() puts it in a buffer view after the
  /// accessors' views (.glb, .bin) or in a data URI (embedded .gltf).
  int AddImage(std::string bytes, const char* mimeType, const std::string& name);

  /// Bytes of the accessors' binary data so far.
  std::size_t BinarySize() const { return this->Size; }

  /// Writes the document to `path`. Returns "" or a message naming the file and the problem
  /// (missing folder, an I/O error); on failure nothing at `path` (or its .bin) has changed.
  std::string Write(const std::string& path, Container container);

  /// The most bytes Write() fills at a time.
  static constexpr std::size_t ChunkBytes = std::size_t(1) << 20;

private:
  struct View
  {
    std::size_t Offset = 0;
    std::size_t Count = 0;
    std::size_t ElementBytes = 0;
    ElementFill Fill;
  };
  struct Image
  {
    std::string Bytes;
    std::string MimeType;
    std::string Name;
  };
  int AddView(std::size_t bytes, int target, std::size_t alignment = 4);
  /// Streams the buffer (`size` bytes: the views, zero padding between and after them).
  std::string StreamBuffer(const std::vector<View>& views,
    std::size_t size,
    const std::function<bool(const unsigned char*, std::size_t)>& emit) const;
  std::vector<View> Views;
  std::vector<Image> Images;
  std::size_t Size = 0;
};

} // namespace gltf
} // namespace armature

#endif
