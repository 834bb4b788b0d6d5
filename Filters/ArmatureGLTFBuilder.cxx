// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFBuilder.h"

#include "ArmatureFileIO.h"

#include "vtkBase64Utilities.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstring>
#include <limits>

namespace armature
{
namespace gltf
{

namespace
{

void PutU32(std::vector<char>& out, std::uint32_t v)
{
  for (int b = 0; b < 4; ++b)
  {
    out.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
  }
}

} // namespace

Builder::Builder()
{
  this->Root["asset"]["version"] = "2.0";
  this->Root["asset"]["generator"] = "Armature vtkGLTFCharacterWriter";
}

int Builder::AddView(const void* data, std::size_t bytes, int target)
{
  while (this->Bin.size() % 4)
  {
    this->Bin.push_back(0);
  }
  const std::size_t offset = this->Bin.size();
  this->Bin.resize(offset + bytes);
  if (bytes)
  {
    std::memcpy(this->Bin.data() + offset, data, bytes);
  }
  Json::Value view;
  view["buffer"] = 0;
  view["byteOffset"] = static_cast<Json::UInt64>(offset);
  view["byteLength"] = static_cast<Json::UInt64>(bytes);
  if (target)
  {
    view["target"] = target;
  }
  Json::Value& views = this->Root["bufferViews"];
  views.append(view);
  return static_cast<int>(views.size()) - 1;
}

int Builder::AddFloats(const std::vector<float>& values,
  const char* type,
  int components,
  int target,
  bool bounds)
{
  Json::Value accessor;
  accessor["bufferView"] = this->AddView(values.data(), values.size() * sizeof(float), target);
  accessor["componentType"] = COMPONENT_FLOAT;
  accessor["count"] = static_cast<Json::UInt64>(values.size() / components);
  accessor["type"] = type;
  if (bounds && !values.empty())
  {
    Json::Value lo(Json::arrayValue), hi(Json::arrayValue);
    for (int c = 0; c < components; ++c)
    {
      float a = std::numeric_limits<float>::max(), b = -std::numeric_limits<float>::max();
      for (std::size_t i = c; i < values.size(); i += components)
      {
        a = std::min(a, values[i]);
        b = std::max(b, values[i]);
      }
      // A float printed with 9 significant digits reads back as the same float.
      lo.append(static_cast<double>(a));
      hi.append(static_cast<double>(b));
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  Json::Value& accessors = this->Root["accessors"];
  accessors.append(accessor);
  return static_cast<int>(accessors.size()) - 1;
}

int Builder::AddUnsigned(const std::vector<std::uint32_t>& values,
  int componentType,
  const char* type,
  int components,
  int target,
  bool normalized)
{
  int view = 0;
  if (componentType == COMPONENT_UNSIGNED_BYTE)
  {
    std::vector<std::uint8_t> v(values.begin(), values.end());
    view = this->AddView(v.data(), v.size(), target);
  }
  else if (componentType == COMPONENT_UNSIGNED_SHORT)
  {
    std::vector<std::uint16_t> v(values.begin(), values.end());
    view = this->AddView(v.data(), v.size() * sizeof(std::uint16_t), target);
  }
  else
  {
    componentType = COMPONENT_UNSIGNED_INT;
    view = this->AddView(values.data(), values.size() * sizeof(std::uint32_t), target);
  }
  Json::Value accessor;
  accessor["bufferView"] = view;
  accessor["componentType"] = componentType;
  accessor["count"] = static_cast<Json::UInt64>(values.size() / components);
  accessor["type"] = type;
  if (normalized)
  {
    accessor["normalized"] = true;
  }
  Json::Value& accessors = this->Root["accessors"];
  accessors.append(accessor);
  return static_cast<int>(accessors.size()) - 1;
}

std::string Builder::Write(const std::string& path, Container container)
{
  while (this->Bin.size() % 4)
  {
    this->Bin.push_back(0);
  }
  Json::Value root = this->Root;
  Json::Value buffer;
  buffer["byteLength"] = static_cast<Json::UInt64>(this->Bin.size());
  std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  const std::string binPath = (folder.empty() ? std::string() : folder + "/") +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".bin";
  if (container == Container::Embedded)
  {
    std::string encoded(this->Bin.size() / 3 * 4 + 8, '\0');
    const unsigned long n = vtkBase64Utilities::Encode(this->Bin.data(),
      static_cast<unsigned long>(this->Bin.size()),
      reinterpret_cast<unsigned char*>(&encoded[0]));
    encoded.resize(n);
    buffer["uri"] = "data:application/octet-stream;base64," + encoded;
  }
  else if (container == Container::Separate)
  {
    buffer["uri"] = vtksys::SystemTools::GetFilenameName(binPath);
  }
  if (!this->Bin.empty())
  {
    root["buffers"].append(buffer);
  }

  Json::StreamWriterBuilder writer;
  writer["indentation"] = "";
  writer["precision"] = 17;
  std::string json = Json::writeString(writer, root);
  const char* bin = reinterpret_cast<const char*>(this->Bin.data());
  if (container != Container::Binary)
  {
    std::vector<std::pair<std::string, vtk::FilePieces>> files;
    if (container == Container::Separate)
    {
      // The .bin first: the .gltf that names it replaces the old one last.
      files.push_back({ binPath, { { bin, this->Bin.size() } } });
    }
    files.push_back({ path, { { json.data(), json.size() } } });
    return vtk::WriteFilesReplacing(files);
  }
  while (json.size() % 4)
  {
    json.push_back(' ');
  }
  const std::size_t total = 12 + 8 + json.size() + (this->Bin.empty() ? 0 : 8 + this->Bin.size());
  if (total > std::numeric_limits<std::uint32_t>::max())
  {
    return "'" + path + "' would exceed the 4 GiB limit of a .glb file";
  }
  std::vector<char> header;
  PutU32(header, 0x46546C67u); // "glTF"
  PutU32(header, 2u);
  PutU32(header, static_cast<std::uint32_t>(total));
  PutU32(header, static_cast<std::uint32_t>(json.size()));
  PutU32(header, 0x4E4F534Au); // "JSON"
  std::vector<char> binHeader;
  PutU32(binHeader, static_cast<std::uint32_t>(this->Bin.size()));
  PutU32(binHeader, 0x004E4942u); // "BIN\0"
  vtk::FilePieces pieces = { { header.data(), header.size() }, { json.data(), json.size() } };
  if (!this->Bin.empty())
  {
    pieces.emplace_back(binHeader.data(), binHeader.size());
    pieces.emplace_back(bin, this->Bin.size());
  }
  return vtk::WriteFilesReplacing({ { path, pieces } });
}

} // namespace gltf
} // namespace armature
