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

std::size_t ComponentBytes(int componentType)
{
  switch (componentType)
  {
    case COMPONENT_UNSIGNED_BYTE:
      return 1;
    case COMPONENT_UNSIGNED_SHORT:
      return 2;
    default:
      return 4;
  }
}

std::size_t Aligned(std::size_t n, std::size_t alignment = 4)
{
  return (n + alignment - 1) / alignment * alignment;
}

std::string Base64(const unsigned char* data, std::size_t n)
{
  std::string encoded((n + 2) / 3 * 4 + 4, '\0');
  const unsigned long k = vtkBase64Utilities::Encode(
    data, static_cast<unsigned long>(n), reinterpret_cast<unsigned char*>(&encoded[0]));
  encoded.resize(k);
  return encoded;
}

/// Base64 of a byte stream given in pieces: whole triplets are encoded as they come, the
/// 0 to 2 bytes left over wait for the next piece (or Finish, which pads them).
class Base64Stream
{
public:
  explicit Base64Stream(std::ostream& out)
    : Out(out)
  {
  }
  bool Put(const unsigned char* data, std::size_t n)
  {
    while (n > 0 && this->Carry.size() % 3 != 0)
    {
      this->Carry.push_back(*data++);
      --n;
    }
    if (this->Carry.size() == 3)
    {
      this->Emit(this->Carry.data(), 3);
      this->Carry.clear();
    }
    const std::size_t whole = n / 3 * 3;
    if (whole)
    {
      this->Emit(data, whole);
    }
    this->Carry.insert(this->Carry.end(), data + whole, data + n);
    return static_cast<bool>(this->Out);
  }
  bool Finish()
  {
    if (!this->Carry.empty())
    {
      this->Emit(this->Carry.data(), this->Carry.size());
      this->Carry.clear();
    }
    return static_cast<bool>(this->Out);
  }

private:
  void Emit(const unsigned char* data, std::size_t n)
  {
    const std::string e = Base64(data, n);
    this->Out.write(e.data(), static_cast<std::streamsize>(e.size()));
  }
  std::ostream& Out;
  std::vector<unsigned char> Carry;
};

} // namespace

Builder::Builder()
{
  this->Root["asset"]["version"] = "2.0";
  this->Root["asset"]["generator"] = "Armature vtkGLTFCharacterWriter";
}

int Builder::AddView(std::size_t bytes, int target, std::size_t alignment)
{
  const std::size_t offset = Aligned(this->Size, alignment);
  this->Size = offset + bytes;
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

int Builder::AddStream(std::size_t count,
  int componentType,
  const char* type,
  int components,
  int target,
  bool normalized,
  ElementFill fill,
  const std::vector<double>& min,
  const std::vector<double>& max)
{
  View v;
  v.Count = count;
  v.ElementBytes = ComponentBytes(componentType) * static_cast<std::size_t>(components);
  v.Fill = std::move(fill);
  const int index = this->AddView(count * v.ElementBytes, target);
  v.Offset = this->Size - count * v.ElementBytes;
  this->Views.push_back(std::move(v));
  Json::Value accessor;
  accessor["bufferView"] = index;
  accessor["componentType"] = componentType;
  accessor["count"] = static_cast<Json::UInt64>(count);
  accessor["type"] = type;
  if (normalized)
  {
    accessor["normalized"] = true;
  }
  if (!min.empty() && !max.empty())
  {
    Json::Value lo(Json::arrayValue), hi(Json::arrayValue);
    for (std::size_t c = 0; c < min.size() && c < max.size(); ++c)
    {
      lo.append(min[c]);
      hi.append(max[c]);
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  Json::Value& accessors = this->Root["accessors"];
  accessors.append(accessor);
  return static_cast<int>(accessors.size()) - 1;
}

int Builder::AddDoubles(const std::vector<double>& values)
{
  const std::size_t bytes = values.size() * sizeof(double);
  const int index = this->AddView(bytes, 0, 8);
  View v;
  v.Offset = this->Size - bytes;
  v.Count = values.size();
  v.ElementBytes = sizeof(double);
  auto kept = std::make_shared<const std::vector<double>>(values);
  v.Fill = [kept](std::size_t first, std::size_t count, unsigned char* out)
  {
    // Little-endian IEEE 754 doubles, whatever the host's byte order.
    for (std::size_t i = 0; i < count; ++i)
    {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &(*kept)[first + i], sizeof(bits));
      for (int b = 0; b < 8; ++b)
      {
        out[8 * i + static_cast<std::size_t>(b)] = static_cast<unsigned char>(bits >> (8 * b));
      }
    }
  };
  this->Views.push_back(std::move(v));
  return index;
}

int Builder::AddFloats(const std::vector<float>& values,
  const char* type,
  int components,
  int target,
  bool bounds)
{
  std::vector<double> lo, hi;
  if (bounds && !values.empty())
  {
    for (int c = 0; c < components; ++c)
    {
      float a = std::numeric_limits<float>::max(), b = -std::numeric_limits<float>::max();
      for (std::size_t i = c; i < values.size(); i += components)
      {
        a = std::min(a, values[i]);
        b = std::max(b, values[i]);
      }
      // A float printed with 17 significant digits reads back as the same float.
      lo.push_back(static_cast<double>(a));
      hi.push_back(static_cast<double>(b));
    }
  }
  auto kept = std::make_shared<const std::vector<float>>(values);
  const std::size_t nc = static_cast<std::size_t>(components);
  return this->AddStream(
    values.size() / nc,
    COMPONENT_FLOAT,
    type,
    components,
    target,
    false,
    [kept, nc](std::size_t first, std::size_t count, unsigned char* out)
    { std::memcpy(out, kept->data() + first * nc, count * nc * sizeof(float)); },
    lo,
    hi);
}

int Builder::AddUnsigned(const std::vector<std::uint32_t>& values,
  int componentType,
  const char* type,
  int components,
  int target,
  bool normalized)
{
  if (componentType != COMPONENT_UNSIGNED_BYTE && componentType != COMPONENT_UNSIGNED_SHORT)
  {
    componentType = COMPONENT_UNSIGNED_INT;
  }
  auto kept = std::make_shared<const std::vector<std::uint32_t>>(values);
  const std::size_t nc = static_cast<std::size_t>(components);
  const std::size_t size = ComponentBytes(componentType);
  return this->AddStream(values.size() / nc,
    componentType,
    type,
    components,
    target,
    normalized,
    [kept, nc, size](std::size_t first, std::size_t count, unsigned char* out)
    {
      for (std::size_t i = first * nc; i < (first + count) * nc; ++i, out += size)
      {
        const std::uint32_t v = (*kept)[i];
        if (size == 1)
        {
          *out = static_cast<std::uint8_t>(v);
        }
        else if (size == 2)
        {
          const std::uint16_t s = static_cast<std::uint16_t>(v);
          std::memcpy(out, &s, 2);
        }
        else
        {
          std::memcpy(out, &v, 4);
        }
      }
    });
}

int Builder::AddImage(std::string bytes, const char* mimeType, const std::string& name)
{
  Image image;
  image.Bytes = std::move(bytes);
  image.MimeType = mimeType;
  image.Name = name;
  this->Images.push_back(std::move(image));
  return static_cast<int>(this->Images.size()) - 1;
}

std::string Builder::StreamBuffer(const std::vector<View>& views,
  std::size_t size,
  const std::function<bool(const unsigned char*, std::size_t)>& emit) const
{
  static const unsigned char Zeros[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  std::vector<unsigned char> chunk;
  std::size_t at = 0;
  for (const View& v : views)
  {
    if (!emit(Zeros, v.Offset - at))
    {
      return "write error";
    }
    const std::size_t per =
      std::max<std::size_t>(1, ChunkBytes / std::max<std::size_t>(1, v.ElementBytes));
    chunk.resize(std::min(per, v.Count) * v.ElementBytes);
    for (std::size_t first = 0; first < v.Count; first += per)
    {
      const std::size_t n = std::min(per, v.Count - first);
      v.Fill(first, n, chunk.data());
      if (!emit(chunk.data(), n * v.ElementBytes))
      {
        return "write error";
      }
    }
    at = v.Offset + v.Count * v.ElementBytes;
  }
  if (!emit(Zeros, size - at))
  {
    return "write error";
  }
  return std::string();
}

std::string Builder::Write(const std::string& path, Container container)
{
  Json::Value root = this->Root;
  std::vector<View> views = this->Views;
  std::size_t size = this->Size;
  for (const Image& image : this->Images)
  {
    Json::Value json;
    if (!image.Name.empty())
    {
      json["name"] = image.Name;
    }
    if (container == Container::Embedded)
    {
      json["uri"] = "data:" + image.MimeType + ";base64," +
        Base64(reinterpret_cast<const unsigned char*>(image.Bytes.data()), image.Bytes.size());
    }
    else
    {
      View v;
      v.Offset = Aligned(size);
      v.Count = image.Bytes.size();
      v.ElementBytes = 1;
      const std::string* bytes = &image.Bytes;
      v.Fill = [bytes](std::size_t first, std::size_t count, unsigned char* out)
      { std::memcpy(out, bytes->data() + first, count); };
      Json::Value view;
      view["buffer"] = 0;
      view["byteOffset"] = static_cast<Json::UInt64>(v.Offset);
      view["byteLength"] = static_cast<Json::UInt64>(v.Count);
      root["bufferViews"].append(view);
      size = v.Offset + v.Count;
      views.push_back(std::move(v));
      json["bufferView"] = static_cast<int>(root["bufferViews"].size()) - 1;
      json["mimeType"] = image.MimeType;
    }
    root["images"].append(json);
  }
  size = Aligned(size);

  Json::StreamWriterBuilder writer;
  writer["indentation"] = "";
  writer["precision"] = 17;
  std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  const std::string binPath = (folder.empty() ? std::string() : folder + "/") +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(path) + ".bin";
  // The embedded buffer's data URI is streamed in place of this value.
  const std::string placeholder = "data:application/octet-stream;base64,@armature-buffer@";
  if (size > 0)
  {
    Json::Value buffer;
    buffer["byteLength"] = static_cast<Json::UInt64>(size);
    if (container == Container::Embedded)
    {
      buffer["uri"] = placeholder;
    }
    else if (container == Container::Separate)
    {
      buffer["uri"] = vtksys::SystemTools::GetFilenameName(binPath);
    }
    root["buffers"].append(buffer);
  }
  std::string json = Json::writeString(writer, root);

  const auto stream = [this, &views, size, &binPath](std::ostream& out)
  {
    const std::string e = this->StreamBuffer(views,
      size,
      [&out](const unsigned char* p, std::size_t n)
      {
        out.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n));
        return static_cast<bool>(out);
      });
    return e.empty() ? e : "cannot write '" + binPath + "' (disk full?)";
  };
  if (container == Container::Separate)
  {
    std::vector<std::pair<std::string, vtk::FileProducer>> files;
    if (size > 0)
    {
      // The .bin first: the .gltf that names it replaces the old one last.
      files.emplace_back(binPath, stream);
    }
    files.emplace_back(path,
      [&json](std::ostream& out)
      {
        out.write(json.data(), static_cast<std::streamsize>(json.size()));
        return std::string();
      });
    return vtk::WriteFilesStreaming(files);
  }
  if (container == Container::Embedded)
  {
    Json::Value marker;
    marker["uri"] = placeholder;
    std::string key = Json::writeString(writer, marker);
    key = key.substr(1, key.size() - 2); // "uri":"data:...@armature-buffer@"
    const std::size_t at = size > 0 ? json.find(key) : std::string::npos;
    return vtk::WriteFilesStreaming({ { path,
      [&](std::ostream& out) -> std::string
      {
        if (at == std::string::npos)
        {
          out.write(json.data(), static_cast<std::streamsize>(json.size()));
          return std::string();
        }
        // Up to and with the URI's "base64," then the buffer, then the rest of the JSON.
        const std::size_t data = at + key.size() - std::strlen("@armature-buffer@") - 1;
        out.write(json.data(), static_cast<std::streamsize>(data));
        Base64Stream encoder(out);
        const std::string e = this->StreamBuffer(views,
          size,
          [&encoder](const unsigned char* p, std::size_t n) { return encoder.Put(p, n); });
        if (!e.empty() || !encoder.Finish())
        {
          return "cannot write '" + path + "' (disk full?)";
        }
        const std::size_t rest = at + key.size() - 1;
        out.write(json.data() + rest, static_cast<std::streamsize>(json.size() - rest));
        return std::string();
      } } });
  }
  while (json.size() % 4)
  {
    json.push_back(' ');
  }
  const std::size_t total = 12 + 8 + json.size() + (size == 0 ? 0 : 8 + size);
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
  PutU32(binHeader, static_cast<std::uint32_t>(size));
  PutU32(binHeader, 0x004E4942u); // "BIN\0"
  return vtk::WriteFilesStreaming({ { path,
    [&](std::ostream& out) -> std::string
    {
      out.write(header.data(), static_cast<std::streamsize>(header.size()));
      out.write(json.data(), static_cast<std::streamsize>(json.size()));
      if (size > 0)
      {
        out.write(binHeader.data(), static_cast<std::streamsize>(binHeader.size()));
        if (!this
               ->StreamBuffer(views,
                 size,
                 [&out](const unsigned char* p, std::size_t n)
                 {
                   out.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n));
                   return static_cast<bool>(out);
                 })
               .empty())
        {
          return "cannot write '" + path + "' (disk full?)";
        }
      }
      return std::string();
    } } });
}

} // namespace gltf
} // namespace armature
