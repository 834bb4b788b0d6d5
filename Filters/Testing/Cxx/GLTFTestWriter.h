// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Writes small glTF 2.0 files for the reader tests: binary data appended accessor by accessor,
// the JSON of nodes, meshes, skins and animations given by the test as text. One document can
// be written with an embedded (base64 data URI) buffer, an external .bin file, or as .glb.
#ifndef GLTFTestWriter_h
#define GLTFTestWriter_h

#include "vtkBase64Utilities.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace armature_test
{

enum : int
{
  GLTF_BYTE = 5120,
  GLTF_UNSIGNED_BYTE = 5121,
  GLTF_SHORT = 5122,
  GLTF_UNSIGNED_SHORT = 5123,
  GLTF_UNSIGNED_INT = 5125,
  GLTF_FLOAT = 5126
};

class GLTFTestWriter
{
public:
  /// JSON arrays (without the brackets) of the document's objects.
  std::string Nodes;
  std::string Meshes;
  std::string Skins;
  std::string Animations;
  /// Materials, textures, images and samplers, as JSON arrays without the brackets.
  std::string Materials;
  std::string Textures;
  std::string Images;
  std::string Samplers;
  /// Root nodes of scene 0 ("0, 1").
  std::string SceneNodes = "0";

  /// Appends raw values as one bufferView + accessor; returns the accessor index. With
  /// withBounds, writes min/max per component (required for animation inputs).
  template <class T>
  int Add(const std::vector<T>& values,
    int componentType,
    const char* type,
    bool normalized = false,
    bool withBounds = false)
  {
    while (this->Bin.size() % 4)
    {
      this->Bin.push_back('\0');
    }
    const std::size_t offset = this->Bin.size();
    const std::size_t bytes = values.size() * sizeof(T);
    this->Bin.resize(offset + bytes);
    if (bytes)
    {
      std::memcpy(&this->Bin[offset], values.data(), bytes);
    }
    const int components = Components(type);
    std::ostringstream view;
    view << "{\"buffer\": 0, \"byteOffset\": " << offset << ", \"byteLength\": " << bytes << "}";
    this->Views.push_back(view.str());
    std::ostringstream acc;
    acc.precision(17);
    acc << "{\"bufferView\": " << this->Views.size() - 1 << ", \"componentType\": " << componentType
        << ", \"count\": " << values.size() / components << ", \"type\": \"" << type << "\""
        << (normalized ? ", \"normalized\": true" : "");
    if (withBounds && !values.empty())
    {
      std::vector<double> lo(components, 1e300), hi(components, -1e300);
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        const double v = static_cast<double>(values[i]);
        lo[i % components] = std::min(lo[i % components], v);
        hi[i % components] = std::max(hi[i % components], v);
      }
      acc << ", \"min\": [";
      for (int c = 0; c < components; ++c)
      {
        acc << (c ? ", " : "") << lo[c];
      }
      acc << "], \"max\": [";
      for (int c = 0; c < components; ++c)
      {
        acc << (c ? ", " : "") << hi[c];
      }
      acc << "]";
    }
    acc << "}";
    this->Accessors.push_back(acc.str());
    return static_cast<int>(this->Accessors.size()) - 1;
  }

  /// Adds an accessor given as JSON (for malformed ones); returns its index.
  int AddAccessorJson(const std::string& json)
  {
    this->Accessors.push_back(json);
    return static_cast<int>(this->Accessors.size()) - 1;
  }

  std::string Bin;
  std::vector<std::string> Views;
  std::vector<std::string> Accessors;

  enum class Container
  {
    Embedded,
    External,
    GLB
  };

  /// The JSON document; `bufferUri` empty: no uri (GLB), else the uri of buffer 0. A
  /// declaredLength >= 0 replaces the buffer's byteLength.
  std::string Json(const std::string& bufferUri, long long declaredLength = -1) const
  {
    std::ostringstream j;
    j << "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": ["
      << this->SceneNodes << "]}],\n\"nodes\": [" << this->Nodes << "]";
    if (!this->Meshes.empty())
    {
      j << ",\n\"meshes\": [" << this->Meshes << "]";
    }
    if (!this->Skins.empty())
    {
      j << ",\n\"skins\": [" << this->Skins << "]";
    }
    if (!this->Animations.empty())
    {
      j << ",\n\"animations\": [" << this->Animations << "]";
    }
    const std::pair<const char*, const std::string*> more[] = { { "materials", &this->Materials },
      { "textures", &this->Textures },
      { "images", &this->Images },
      { "samplers", &this->Samplers } };
    for (const auto& m : more)
    {
      if (!m.second->empty())
      {
        j << ",\n\"" << m.first << "\": [" << *m.second << "]";
      }
    }
    j << ",\n\"accessors\": [" << Join(this->Accessors) << "],\n\"bufferViews\": ["
      << Join(this->Views) << "],\n\"buffers\": [{\"byteLength\": "
      << (declaredLength >= 0 ? declaredLength : static_cast<long long>(this->Bin.size()));
    if (!bufferUri.empty())
    {
      j << ", \"uri\": \"" << bufferUri << "\"";
    }
    j << "}]}\n";
    return j.str();
  }

  /// Writes `path` (.gltf or .glb by container); an external buffer goes next to it as
  /// <path>.bin. Returns false when a file cannot be written.
  bool Write(const std::string& path, Container container = Container::Embedded) const
  {
    if (container == Container::Embedded)
    {
      return WriteFile(path, this->Json(DataUri(this->Bin)));
    }
    if (container == Container::External)
    {
      const std::string bin = path + ".bin";
      const std::size_t slash = bin.find_last_of("/\\");
      return WriteFile(bin, this->Bin) &&
        WriteFile(path, this->Json(slash == std::string::npos ? bin : bin.substr(slash + 1)));
    }
    return WriteFile(path, this->GLB(this->Json(std::string())));
  }

  /// A .glb container of `json` and the binary data.
  std::string GLB(std::string json) const
  {
    while (json.size() % 4)
    {
      json.push_back(' ');
    }
    std::string bin = this->Bin;
    while (bin.size() % 4)
    {
      bin.push_back('\0');
    }
    std::string out;
    auto u32 = [&out](std::uint32_t v)
    {
      for (int i = 0; i < 4; ++i)
      {
        out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
      }
    };
    out += "glTF";
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(json.size()));
    u32(0x4E4F534A); // JSON
    out += json;
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942); // BIN
    out += bin;
    return out;
  }

  static std::string DataUri(const std::string& bytes)
  {
    std::vector<unsigned char> encoded(bytes.size() * 4 / 3 + 8);
    const unsigned long n = vtkBase64Utilities::Encode(
      reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), encoded.data());
    return "data:application/octet-stream;base64," +
      std::string(reinterpret_cast<const char*>(encoded.data()), n);
  }

  static bool WriteFile(const std::string& path, const std::string& text)
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
    return static_cast<bool>(out);
  }

  static int Components(const std::string& type)
  {
    return type == "SCALAR" ? 1
      : type == "VEC2"      ? 2
      : type == "VEC3"      ? 3
      : type == "VEC4"      ? 4
      : type == "MAT4"      ? 16
                            : 1;
  }

  static std::string Join(const std::vector<std::string>& items)
  {
    std::string all;
    for (const std::string& s : items)
    {
      all += (all.empty() ? "" : ",\n") + s;
    }
    return all;
  }
};

/// Column-major 16 floats of a row-major M16 (glTF's matrix order).
template <class M>
std::vector<float> ColumnMajor(const M& m)
{
  std::vector<float> out(16);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * c + r] = static_cast<float>(m[4 * r + c]);
    }
  }
  return out;
}

} // namespace armature_test

#endif
