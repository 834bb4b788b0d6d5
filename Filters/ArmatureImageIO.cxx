// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureImageIO.h"

#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkImageReader2.h"
#include "vtkJPEGReader.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdint>

namespace armature
{
namespace vtk
{

namespace
{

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
std::string CheckPNG(const unsigned char* u, std::size_t size)
{
  std::size_t at = 8;
  bool first = true;
  while (at + 12 <= size)
  {
    const std::size_t length = (std::size_t(u[at]) << 24) | (std::size_t(u[at + 1]) << 16) |
      (std::size_t(u[at + 2]) << 8) | std::size_t(u[at + 3]);
    if (length > size - at - 12)
    {
      return "it is a truncated PNG";
    }
    const std::string type = std::string(reinterpret_cast<const char*>(u + at + 4), 4);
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

/// "image/png", "image/jpeg" or "" from the bytes' signature.
const char* MimeType(const unsigned char* u, std::size_t n)
{
  if (n >= 8 && u[0] == 0x89 && u[1] == 'P' && u[2] == 'N' && u[3] == 'G')
  {
    return "image/png";
  }
  if (n >= 3 && u[0] == 0xFF && u[1] == 0xD8 && u[2] == 0xFF)
  {
    return "image/jpeg";
  }
  return "";
}

} // namespace

vtkSmartPointer<vtkImageData> DecodeImage(const unsigned char* bytes,
  std::size_t n,
  std::string& why)
{
  const unsigned char* u = bytes;
  vtkSmartPointer<vtkImageReader2> reader;
  if (n >= 8 && u[0] == 0x89 && u[1] == 'P' && u[2] == 'N' && u[3] == 'G')
  {
    why = CheckPNG(u, n);
    if (!why.empty())
    {
      return nullptr;
    }
    reader = vtkSmartPointer<vtkPNGReader>::New();
  }
  else if (n >= 3 && u[0] == 0xFF && u[1] == 0xD8 && u[2] == 0xFF)
  {
    // A JPEG ends with its EOI marker; one cut short is refused before libjpeg reads past it.
    if (n < 4 || u[n - 2] != 0xFF || u[n - 1] != 0xD9)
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
  reader->SetMemoryBuffer(u);
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(n));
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
  encoded->SetNumberOfValues(static_cast<vtkIdType>(n));
  std::copy(u, u + n, encoded->GetPointer(0));
  image->GetFieldData()->AddArray(encoded);
  return image;
}

void WriteImages(const std::vector<vtkSmartPointer<vtkImageData>>& images,
  const std::vector<std::string>& names,
  vtkFieldData* fd)
{
  if (images.empty())
  {
    return;
  }
  vtkNew<vtkStringArray> nameArray;
  nameArray->SetName("GLTFImageNames");
  vtkNew<vtkStringArray> mimeArray;
  mimeArray->SetName("GLTFImageMimeTypes");
  for (std::size_t i = 0; i < images.size(); ++i)
  {
    nameArray->InsertNextValue(i < names.size() ? names[i] : std::string());
    vtkUnsignedCharArray* encoded = images[i]
      ? vtkUnsignedCharArray::SafeDownCast(
          images[i]->GetFieldData()->GetAbstractArray("EncodedImage"))
      : nullptr;
    const std::size_t n = encoded ? static_cast<std::size_t>(encoded->GetNumberOfValues()) : 0;
    mimeArray->InsertNextValue(n ? MimeType(encoded->GetPointer(0), n) : "");
    if (n)
    {
      vtkNew<vtkUnsignedCharArray> bytes;
      bytes->DeepCopy(encoded);
      bytes->SetName(("GLTFImage_" + std::to_string(i)).c_str());
      fd->AddArray(bytes);
    }
  }
  fd->AddArray(nameArray);
  fd->AddArray(mimeArray);
}

std::vector<std::string> ReadImages(vtkFieldData* fd, std::vector<FieldImage>& images)
{
  std::vector<std::string> warnings;
  vtkStringArray* names =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("GLTFImageNames")) : nullptr;
  const std::size_t count = names ? static_cast<std::size_t>(names->GetNumberOfValues()) : 0;
  images.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    FieldImage& image = images[i];
    image.Name = names->GetValue(static_cast<vtkIdType>(i));
    const std::string arrayName = "GLTFImage_" + std::to_string(i);
    vtkAbstractArray* array = fd->GetAbstractArray(arrayName.c_str());
    auto* bytes = vtkUnsignedCharArray::SafeDownCast(array);
    if (array == image.Source && (!array || array->GetMTime() == image.SourceTime))
    {
      continue; // decoded (or found wanting) before
    }
    image.Source = array;
    image.SourceTime = array ? array->GetMTime() : 0;
    image.Image = nullptr;
    std::string why;
    if (!array)
    {
      continue; // the file's image could not be used: the reader warned
    }
    if (!bytes || bytes->GetNumberOfComponents() != 1)
    {
      why = std::string("its array ") + arrayName + " is a " + array->GetClassName() + " with " +
        std::to_string(array->GetNumberOfComponents()) +
        " components, not a 1-component vtkUnsignedCharArray";
    }
    else
    {
      image.Image = DecodeImage(
        bytes->GetPointer(0), static_cast<std::size_t>(bytes->GetNumberOfValues()), why);
    }
    if (!image.Image)
    {
      warnings.push_back("image " + std::to_string(i) +
        (image.Name.empty() ? std::string() : " ('" + image.Name + "')") +
        " in the mesh's field data cannot be used (" + why +
        "): the meshes that use it are drawn without it");
    }
  }
  return warnings;
}

} // namespace vtk
} // namespace armature
