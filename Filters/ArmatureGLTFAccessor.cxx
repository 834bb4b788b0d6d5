// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFAccessor.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace armature
{
namespace gltf
{

using Loader = vtkGLTFDocumentLoader;

const char* TypeName(Loader::AccessorType type)
{
  switch (type)
  {
    case Loader::AccessorType::SCALAR:
      return "SCALAR";
    case Loader::AccessorType::VEC2:
      return "VEC2";
    case Loader::AccessorType::VEC3:
      return "VEC3";
    case Loader::AccessorType::VEC4:
      return "VEC4";
    case Loader::AccessorType::MAT2:
      return "MAT2";
    case Loader::AccessorType::MAT3:
      return "MAT3";
    case Loader::AccessorType::MAT4:
      return "MAT4";
    default:
      return "INVALID";
  }
}

const char* ComponentTypeName(Loader::ComponentType type)
{
  switch (type)
  {
    case Loader::ComponentType::BYTE:
      return "BYTE";
    case Loader::ComponentType::UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case Loader::ComponentType::SHORT:
      return "SHORT";
    case Loader::ComponentType::UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case Loader::ComponentType::UNSIGNED_INT:
      return "UNSIGNED_INT";
    case Loader::ComponentType::FLOAT:
      return "FLOAT";
    default:
      return "unknown component type";
  }
}

namespace
{

std::size_t ComponentSize(Loader::ComponentType type)
{
  switch (type)
  {
    case Loader::ComponentType::BYTE:
    case Loader::ComponentType::UNSIGNED_BYTE:
      return 1;
    case Loader::ComponentType::SHORT:
    case Loader::ComponentType::UNSIGNED_SHORT:
      return 2;
    case Loader::ComponentType::UNSIGNED_INT:
    case Loader::ComponentType::FLOAT:
      return 4;
    default:
      return 0;
  }
}

// glTF buffers are little-endian, like every platform VTK builds on here.
template <class T>
T Load(const char* p)
{
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

double Decode(const char* p, Loader::ComponentType type, bool normalized)
{
  switch (type)
  {
    case Loader::ComponentType::BYTE:
    {
      const double c = Load<std::int8_t>(p);
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case Loader::ComponentType::UNSIGNED_BYTE:
    {
      const double c = Load<std::uint8_t>(p);
      return normalized ? c / 255.0 : c;
    }
    case Loader::ComponentType::SHORT:
    {
      const double c = Load<std::int16_t>(p);
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case Loader::ComponentType::UNSIGNED_SHORT:
    {
      const double c = Load<std::uint16_t>(p);
      return normalized ? c / 65535.0 : c;
    }
    case Loader::ComponentType::UNSIGNED_INT:
    {
      const double c = Load<std::uint32_t>(p);
      return normalized ? c / 4294967295.0 : c;
    }
    default:
      return Load<float>(p);
  }
}

/// Element layout: matrix columns of 1- and 2-byte components start on 4-byte boundaries.
struct Layout
{
  std::size_t Columns = 1;
  std::size_t Rows = 1;
  std::size_t ColumnBytes = 0;
  std::size_t ElementBytes = 0;
};

Layout ElementLayout(Loader::AccessorType type, std::size_t componentSize)
{
  Layout l;
  switch (type)
  {
    case Loader::AccessorType::MAT2:
      l.Columns = l.Rows = 2;
      break;
    case Loader::AccessorType::MAT3:
      l.Columns = l.Rows = 3;
      break;
    case Loader::AccessorType::MAT4:
      l.Columns = l.Rows = 4;
      break;
    default:
      l.Rows = Loader::GetNumberOfComponentsForType(type);
      break;
  }
  l.ColumnBytes = l.Rows * componentSize;
  if (l.Columns > 1)
  {
    l.ColumnBytes = (l.ColumnBytes + 3) / 4 * 4;
  }
  l.ElementBytes = l.Columns * l.ColumnBytes;
  return l;
}

/// Checks that bufferView `view` lies inside its buffer; sets `data` and `length`.
std::string ViewBytes(const Loader::Model& model,
  int view,
  const std::string& user,
  const char*& data,
  std::size_t& length)
{
  if (view < 0 || view >= static_cast<int>(model.BufferViews.size()))
  {
    return user + " uses bufferView " + std::to_string(view) +
      ", which does not exist (the file has " + std::to_string(model.BufferViews.size()) +
      " bufferViews)";
  }
  const Loader::BufferView& bv = model.BufferViews[static_cast<std::size_t>(view)];
  const std::string label = "bufferView " + std::to_string(view);
  if (bv.Buffer < 0 || bv.Buffer >= static_cast<int>(model.Buffers.size()))
  {
    return label + " uses buffer " + std::to_string(bv.Buffer) +
      ", which does not exist or was not loaded (" + std::to_string(model.Buffers.size()) +
      " buffers loaded)";
  }
  if (bv.ByteOffset < 0 || bv.ByteLength < 0 || bv.ByteStride < 0)
  {
    return label + " has a negative byteOffset, byteLength or byteStride";
  }
  const std::vector<char>& buffer = model.Buffers[static_cast<std::size_t>(bv.Buffer)];
  const std::uint64_t end =
    static_cast<std::uint64_t>(bv.ByteOffset) + static_cast<std::uint64_t>(bv.ByteLength);
  if (end > buffer.size())
  {
    return label + " ends at byte " + std::to_string(end) + " but buffer " +
      std::to_string(bv.Buffer) + " has only " + std::to_string(buffer.size()) +
      " bytes (truncated file?)";
  }
  data = buffer.data() + bv.ByteOffset;
  length = static_cast<std::size_t>(bv.ByteLength);
  return std::string();
}

/// Decodes `count` elements starting `offset` bytes into bufferView `view` into `out`
/// (resized to count x layout values once the range is known to lie inside the view, so a
/// huge declared count costs no allocation).
std::string ReadElements(const Loader::Model& model,
  int view,
  std::uint64_t offset,
  std::uint64_t count,
  std::size_t stride,
  const Layout& layout,
  Loader::ComponentType type,
  bool normalized,
  const std::string& user,
  std::vector<double>& out)
{
  const char* data = nullptr;
  std::size_t length = 0;
  std::string e = ViewBytes(model, view, user, data, length);
  if (!e.empty())
  {
    return e;
  }
  const Loader::BufferView& bv = model.BufferViews[static_cast<std::size_t>(view)];
  if (stride == 0)
  {
    stride = bv.ByteStride > 0 ? static_cast<std::size_t>(bv.ByteStride) : layout.ElementBytes;
  }
  if (stride < layout.ElementBytes)
  {
    return user + " has elements of " + std::to_string(layout.ElementBytes) +
      " bytes but bufferView " + std::to_string(view) + " has a byteStride of " +
      std::to_string(stride);
  }
  // count < 2^31 and stride, offset < 2^32: no overflow in 64 bits.
  const std::uint64_t end =
    count == 0 ? offset : offset + (count - 1) * stride + layout.ElementBytes;
  if (count == 0 || end > length)
  {
    return user + " reads bytes " + std::to_string(offset) + " to " + std::to_string(end) +
      " of bufferView " + std::to_string(view) + ", which has " + std::to_string(length) + " bytes";
  }
  const std::size_t size = ComponentSize(type);
  out.assign(static_cast<std::size_t>(count) * layout.Columns * layout.Rows, 0.0);
  std::size_t k = 0;
  for (std::uint64_t i = 0; i < count; ++i)
  {
    const char* element = data + offset + i * stride;
    for (std::size_t c = 0; c < layout.Columns; ++c)
    {
      for (std::size_t r = 0; r < layout.Rows; ++r)
      {
        out[k++] = Decode(element + c * layout.ColumnBytes + r * size, type, normalized);
      }
    }
  }
  return std::string();
}

} // namespace

std::string ReadAccessor(const Loader::Model& model, int index, AccessorValues& out)
{
  out = AccessorValues();
  if (index < 0 || index >= static_cast<int>(model.Accessors.size()))
  {
    return "accessor " + std::to_string(index) + " does not exist (the file has " +
      std::to_string(model.Accessors.size()) + " accessors)";
  }
  const Loader::Accessor& a = model.Accessors[static_cast<std::size_t>(index)];
  const std::string label = "accessor " + std::to_string(index);
  const std::size_t size = ComponentSize(a.ComponentTypeValue);
  const int components = static_cast<int>(Loader::GetNumberOfComponentsForType(a.Type));
  if (size == 0 || components == 0)
  {
    return label + " has an unsupported type or component type";
  }
  if (a.Count < 1 || a.ByteOffset < 0)
  {
    return label + " has a count below 1 or a negative byteOffset";
  }
  if (a.Normalized && a.ComponentTypeValue == Loader::ComponentType::FLOAT)
  {
    return label + " is FLOAT but marked normalized";
  }
  const Layout layout = ElementLayout(a.Type, size);
  out.Count = static_cast<std::size_t>(a.Count);
  out.Components = components;
  out.Type = a.Type;
  out.ComponentType = a.ComponentTypeValue;
  out.Normalized = a.Normalized;

  if (a.BufferView >= 0)
  {
    std::string e = ReadElements(model,
      a.BufferView,
      static_cast<std::uint64_t>(a.ByteOffset),
      out.Count,
      0,
      layout,
      a.ComponentTypeValue,
      a.Normalized,
      label,
      out.Values);
    if (!e.empty())
    {
      out = AccessorValues();
      return e;
    }
  }
  else
  {
    // No data in the file bounds this one: cap it (256 MB of values).
    const std::uint64_t values =
      static_cast<std::uint64_t>(a.Count) * static_cast<std::uint64_t>(components);
    if (values > MaximumValuesWithoutBufferView)
    {
      out = AccessorValues();
      return label + " has no bufferView and " + std::to_string(a.Count) +
        " elements, more than the reader accepts (" +
        std::to_string(MaximumValuesWithoutBufferView) + " values)";
    }
    out.Values.assign(static_cast<std::size_t>(values), 0.0);
  }
  // Without a bufferView the accessor is zeros, possibly overridden by sparse values.
  if (a.IsSparse)
  {
    const Loader::Accessor::Sparse& s = a.SparseObject;
    const std::string sparse = label + " (sparse)";
    if (s.Count < 1 || s.Count > a.Count || s.IndicesByteOffset < 0 || s.ValuesByteOffset < 0)
    {
      out = AccessorValues();
      return sparse + " has " + std::to_string(s.Count) + " sparse values for " +
        std::to_string(a.Count) + " elements";
    }
    const Loader::ComponentType it = s.IndicesComponentType;
    if (it != Loader::ComponentType::UNSIGNED_BYTE && it != Loader::ComponentType::UNSIGNED_SHORT &&
      it != Loader::ComponentType::UNSIGNED_INT)
    {
      out = AccessorValues();
      return sparse + " has indices of type " + ComponentTypeName(it) +
        " (expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT)";
    }
    const std::size_t count = static_cast<std::size_t>(s.Count);
    std::vector<double> indices;
    std::vector<double> values;
    Layout scalar;
    scalar.ColumnBytes = scalar.ElementBytes = ComponentSize(it);
    // Sparse indices and values are tightly packed whatever the bufferView's stride.
    std::string e = ReadElements(model,
      s.IndicesBufferView,
      static_cast<std::uint64_t>(s.IndicesByteOffset),
      count,
      scalar.ElementBytes,
      scalar,
      it,
      false,
      sparse + " indices",
      indices);
    if (e.empty())
    {
      e = ReadElements(model,
        s.ValuesBufferView,
        static_cast<std::uint64_t>(s.ValuesByteOffset),
        count,
        layout.ElementBytes,
        layout,
        a.ComponentTypeValue,
        a.Normalized,
        sparse + " values",
        values);
    }
    for (std::size_t i = 0; e.empty() && i < count; ++i)
    {
      if (indices[i] >= static_cast<double>(out.Count))
      {
        e = sparse + " index " + std::to_string(static_cast<std::uint64_t>(indices[i])) +
          " is out of range (" + std::to_string(out.Count) + " elements)";
        break;
      }
      std::copy_n(
        values.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(components)),
        components,
        out.Values.begin() +
          static_cast<std::ptrdiff_t>(
            static_cast<std::size_t>(indices[i]) * static_cast<std::size_t>(components)));
    }
    if (!e.empty())
    {
      out = AccessorValues();
      return e;
    }
  }
  return std::string();
}

} // namespace gltf
} // namespace armature
