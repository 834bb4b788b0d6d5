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

/// Checks the parts of the JSON document of `file` (a .gltf, or the JSON chunk of a .glb) that
/// VTK 9.1's vtkGLTFDocumentLoader::LoadModelMetaDataFromFile trusts, before it runs: a node
/// "matrix" that is not 16 numbers (the loader then composes a transform from TRS vectors it
/// never filled, a wild read), and node "translation", "rotation", "scale" of the wrong size
/// (which it replaces by defaults with a mere warning). Returns "" or what is wrong ("node 0
/// ('root'): matrix must be an array of 16 numbers, it has 12 values"). A document that does
/// not parse, or a GLB container it cannot find the JSON chunk of, passes: the loader reports
/// those.
std::string CheckDocumentForLoader(const std::string& file, bool glb);

/// Checks the declared byteLength of every embedded buffer (a data URI) in the loader's buffer
/// metadata (`model.BufferMetaData`, the JSON "buffers" array) against the bytes its base64
/// text can hold, before LoadModelData: VTK 9.1 allocates an embedded buffer at its declared
/// byteLength before decoding it, so a 2 GB byteLength over a few bytes of base64 would
/// allocate 2 GB. Returns "" or what is wrong ("buffer 0 declares a byteLength of 2147483647
/// but its data URI holds at most 336 bytes"). Malformed metadata passes: the loader reports it.
std::string CheckEmbeddedBufferLengths(const vtkGLTFDocumentLoader::Model& model);

/// "SCALAR", "VEC3", ... and "FLOAT", "UNSIGNED_SHORT", ... for messages.
const char* TypeName(vtkGLTFDocumentLoader::AccessorType type);
const char* ComponentTypeName(vtkGLTFDocumentLoader::ComponentType type);

} // namespace gltf
} // namespace armature

#endif
