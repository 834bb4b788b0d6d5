// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "vtkBase64Utilities.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkJPEGReader.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// External image files above this size are refused (a texture is a few tens of MB at most).
constexpr std::size_t MaxImageBytes = std::size_t(1) << 28;

/// Collects a reader's error and warning messages instead of printing them.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (this->Text.empty() && data)
    {
      this->Text = static_cast<const char*>(data);
    }
    this->Failed = true;
  }
  std::string Text;
  bool Failed = false;
};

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

/// CRC-32 of PNG chunks (ISO 3309, the polynomial PNG specifies).
std::uint32_t Crc32(const unsigned char* p, std::size_t n)
{
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i)
  {
    c ^= p[i];
    for (int k = 0; k < 8; ++k)
    {
      c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
  }
  return c ^ 0xFFFFFFFFu;
}

/// Checks the chunk structure of a PNG before VTK's reader sees it: VTK 9.1's vtkPNGReader
/// crashes (libpng's error jump is not set up when reading from memory) on a PNG that ends
/// early. Every chunk must lie inside the bytes with a matching CRC, IHDR first, IEND last.
std::string CheckPNG(const std::string& bytes)
{
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = 8;
  bool first = true;
  while (at + 12 <= bytes.size())
  {
    const std::size_t length = (std::size_t(u[at]) << 24) | (std::size_t(u[at + 1]) << 16) |
      (std::size_t(u[at + 2]) << 8) | std::size_t(u[at + 3]);
    if (length > bytes.size() - at - 12)
    {
      return "it is a truncated PNG";
    }
    const std::string type = bytes.substr(at + 4, 4);
    if (first && type != "IHDR")
    {
      return "it is not a valid PNG (no IHDR chunk first)";
    }
    first = false;
    const unsigned char* crc = u + at + 8 + length;
    const std::uint32_t stored = (std::uint32_t(crc[0]) << 24) | (std::uint32_t(crc[1]) << 16) |
      (std::uint32_t(crc[2]) << 8) | std::uint32_t(crc[3]);
    if (Crc32(u + at + 4, length + 4) != stored)
    {
      return "it is a corrupt PNG (bad CRC in its " + type + " chunk)";
    }
    if (type == "IEND")
    {
      return std::string();
    }
    at += 12 + length;
  }
  return "it is a truncated PNG";
}

/// Decodes PNG or JPEG bytes (chosen by their signature); null and `why` on failure.
vtkSmartPointer<vtkImageData> Decode(const std::string& bytes, std::string& why)
{
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  vtkSmartPointer<vtkImageReader2> reader;
  if (bytes.size() >= 8 && u[0] == 0x89 && u[1] == 'P' && u[2] == 'N' && u[3] == 'G')
  {
    why = CheckPNG(bytes);
    if (!why.empty())
    {
      return nullptr;
    }
    reader = vtkSmartPointer<vtkPNGReader>::New();
  }
  else if (bytes.size() >= 3 && u[0] == 0xFF && u[1] == 0xD8 && u[2] == 0xFF)
  {
    // A JPEG ends with its EOI marker; one cut short is refused before libjpeg reads past it.
    if (bytes.size() < 4 || u[bytes.size() - 2] != 0xFF || u[bytes.size() - 1] != 0xD9)
    {
      why = "it is a truncated JPEG";
      return nullptr;
    }
    reader = vtkSmartPointer<vtkJPEGReader>::New();
  }
  else
  {
    why = "it is not a PNG or JPEG image";
    return nullptr;
  }
  vtkNew<Messages> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->AddObserver(vtkCommand::WarningEvent, messages);
  reader->SetMemoryBuffer(bytes.data());
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(bytes.size()));
  reader->Update();
  vtkImageData* out = reader->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  if (messages->Failed || dims[0] <= 0 || dims[1] <= 0 || !out->GetPointData()->GetScalars())
  {
    why = "it does not decode" + (messages->Text.empty() ? std::string() : ": " + messages->Text);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
    {
      why.pop_back();
    }
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(out);
  // The encoded bytes go with the pixels, so that a writer keeps them instead of encoding the
  // image again (a JPEG would lose more each time).
  vtkNew<vtkUnsignedCharArray> encoded;
  encoded->SetName("EncodedImage");
  encoded->SetNumberOfValues(static_cast<vtkIdType>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), encoded->GetPointer(0));
  image->GetFieldData()->AddArray(encoded);
  return image;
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
    vtkSmartPointer<vtkImageData> decoded = why.empty() ? Decode(bytes, why) : nullptr;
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
