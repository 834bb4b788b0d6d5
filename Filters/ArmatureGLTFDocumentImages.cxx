// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"
#include "ArmatureImageIO.h"

#include "vtkBase64Utilities.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <vtksys/SystemTools.hxx>

#include <fstream>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// External image files above this size are refused (a texture is a few tens of MB at most).
constexpr std::size_t MaxImageBytes = std::size_t(1) << 28;

/// The image's encoded bytes, or "" and `why`.
std::string ImageBytes(const Loader::Model& m, const Loader::Image& image, std::string& why)
{
  if (image.BufferView >= 0)
  {
    if (image.BufferView >= static_cast<int>(m.BufferViews.size()))
    {
      why = "its bufferView " + std::to_string(image.BufferView) + " does not exist";
      return std::string();
    }
    const Loader::BufferView& view = m.BufferViews[static_cast<std::size_t>(image.BufferView)];
    if (view.Buffer < 0 || view.Buffer >= static_cast<int>(m.Buffers.size()))
    {
      why = "its bufferView's buffer " + std::to_string(view.Buffer) + " does not exist";
      return std::string();
    }
    const std::vector<char>& buffer = m.Buffers[static_cast<std::size_t>(view.Buffer)];
    if (view.ByteOffset < 0 || view.ByteLength <= 0 ||
      static_cast<std::size_t>(view.ByteOffset) + static_cast<std::size_t>(view.ByteLength) >
        buffer.size())
    {
      why = "its bufferView " + std::to_string(image.BufferView) + " lies outside its buffer";
      return std::string();
    }
    return std::string(buffer.data() + view.ByteOffset, static_cast<std::size_t>(view.ByteLength));
  }
  const std::string& uri = image.Uri;
  if (uri.empty())
  {
    why = "it has neither a uri nor a bufferView";
    return std::string();
  }
  if (uri.compare(0, 5, "data:") == 0)
  {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
    {
      why = "its data URI is not base64";
      return std::string();
    }
    const std::size_t encoded = uri.size() - comma - 1;
    std::string bytes(encoded * 3 / 4 + 3, '\0');
    const std::size_t n = vtkBase64Utilities::DecodeSafely(
      reinterpret_cast<const unsigned char*>(uri.data() + comma + 1),
      encoded,
      reinterpret_cast<unsigned char*>(&bytes[0]),
      bytes.size());
    bytes.resize(n);
    if (n == 0)
    {
      why = "its data URI does not decode";
    }
    return bytes;
  }
  // A relative path from the .gltf file's folder (percent-encoded spaces decoded).
  std::string path = uri;
  for (std::size_t at = path.find("%20"); at != std::string::npos; at = path.find("%20", at))
  {
    path.replace(at, 3, " ");
  }
  if (!vtksys::SystemTools::FileIsFullPath(path))
  {
    path = vtksys::SystemTools::GetFilenamePath(m.FileName) + "/" + path;
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
  {
    why = "cannot open '" + path + "'";
    return std::string();
  }
  const std::streamoff size = in.tellg();
  if (size <= 0 || static_cast<std::size_t>(size) > MaxImageBytes)
  {
    why = "'" + path + "' is empty or larger than the reader accepts";
    return std::string();
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(&bytes[0], size);
  if (!in)
  {
    why = "cannot read '" + path + "'";
    return std::string();
  }
  return bytes;
}

} // namespace

void BuildImages(const vtkGLTFDocumentLoader::Model& model, Document& doc)
{
  for (std::size_t i = 0; i < model.Images.size(); ++i)
  {
    const Loader::Image& image = model.Images[i];
    doc.ImageNames.push_back(image.Name);
    std::string why;
    const std::string bytes = ImageBytes(model, image, why);
    vtkSmartPointer<vtkImageData> decoded = why.empty()
      ? armature::vtk::DecodeImage(
          reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), why)
      : nullptr;
    if (!decoded)
    {
      doc.Warnings.push_back("image " + std::to_string(i) + Quoted(image.Name) +
        " cannot be used (" + why + "): the meshes that use it are drawn without it");
    }
    doc.Images.push_back(decoded);
  }
}

} // namespace gltf
} // namespace armature
