// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private bridge between encoded images (PNG, JPEG) and vtkImageData, and between a mesh
// composite's image field data (docs/DataContract.md, "glTF images") and decoded images. The
// reader, the glTF writer and Rendering's vtkGLTFMaterial decode through it, so an image that
// travels with the mesh data (a .vtm, a ParaView pipeline) decodes as the reader decoded it.
#ifndef ArmatureImageIO_h
#define ArmatureImageIO_h

#include "vtkAbstractArray.h"
#include "vtkArmatureFiltersModule.h" // for export macro
#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkFieldData;

namespace armature
{
namespace vtk
{

/// Decodes the PNG or JPEG image in `bytes` (`n` bytes, chosen by their signature) through
/// VTK's readers from memory, after checking that it is complete (VTK 9.1's vtkPNGReader
/// crashes on a truncated PNG read from memory). The image carries the bytes as its field
/// array `EncodedImage`. Returns null and sets `why` ("it is a truncated PNG") on failure.
vtkSmartPointer<vtkImageData> DecodeImage(const unsigned char* bytes,
  std::size_t n,
  std::string& why);

/// Writes a file's images into `fd` (the mesh composite's field data): `GLTFImageNames` and
/// `GLTFImageMimeTypes` (string arrays, one value per image) and `GLTFImage_<i>` (the
/// `EncodedImage` bytes of each decoded image; absent for one that cannot be used). No
/// images: nothing written.
void WriteImages(const std::vector<vtkSmartPointer<vtkImageData>>& images,
  const std::vector<std::string>& names,
  vtkFieldData* fd);

/// One image of a mesh composite's field data, decoded, with what it was decoded from.
struct FieldImage
{
  vtkSmartPointer<vtkImageData> Image; ///< null: absent or does not decode
  std::string Name;
  vtkSmartPointer<vtkAbstractArray> Source; ///< the GLTFImage_<i> array decoded
  vtkMTimeType SourceTime = 0;              ///< its MTime when decoded
};

/// Reads the images of `fd` (see WriteImages; null or without GLTFImageNames: no images) into
/// `images`, one per name, decoding only an image whose array is not the one (same object, same
/// MTime) that `images` already holds from an earlier call, so that time steps of a pipeline
/// do not decode again. Returns a warning for each image newly found not to decode, naming it
/// ("image 0 ('Texture') in the mesh's field data cannot be used (it is not a PNG or JPEG
/// image): the meshes that use it are drawn without it").
VTKARMATUREFILTERS_EXPORT std::vector<std::string> ReadImages(vtkFieldData* fd,
  std::vector<FieldImage>& images);

} // namespace vtk
} // namespace armature

#endif
