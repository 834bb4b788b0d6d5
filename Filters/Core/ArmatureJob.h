// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The job contract of the VTK-free core, and the raw-array types its jobs share.
//
// Every job in Filters/Core (LocalToWorldJob, SkinningPaletteJob, PosePaletteJob, SkinningJob,
// DualQuaternionSkinningJob, MorphJob, SkinWeightsJob, BlendingJob, the IK solvers including
// AimSolver) follows one contract, as ozz-animation's jobs do:
//
//  - A job is a plain struct: its inputs, outputs and options are public members. Arrays are
//    spans that carry their sizes: Span<T> for typed arrays, and, for arrays whose element type
//    is chosen at run time (vertex streams, glTF JOINTS_n / WEIGHTS_n), a byte span with a
//    ScalarType and a component count. A job owns no data; an IK solver owns a reusable
//    workspace.
//  - `std::string Validate() const` returns "" when the job can run, else the first reason,
//    naming the member at fault. It checks all that Run relies on to stay inside its arrays:
//    every span's size against the count it must hold (#J entries; #V x components x element
//    size bytes for a raw array, so a short array is caught), null data with a non-zero size,
//    element types and component counts. It reads descriptors and index arrays of #J entries,
//    never per-vertex values: joint indices and weights that are out of range or not finite
//    cannot make Run leave its arrays (a bad index is skipped), and CheckInfluences reports
//    them.
//  - Whole jobs validate in Run: `bool Run()` (SkinWeightsJob: a Run that returns the error)
//    fails, writing nothing, exactly when Validate() reports an error.
//  - Range jobs (SkinningJob, DualQuaternionSkinningJob, MorphJob) split #V vertices across
//    threads. `Run(begin, end) const` is their hot loop, called once per chunk: it does not
//    call Validate (the caller validates once per step, as the VTK filters do before their
//    parallel loop) and keeps one cheap precondition, the range clamped to [0, #V), so a
//    validated job never leaves its spans whatever range it is given. Debug builds (NDEBUG
//    undefined) assert Validate() there too. `bool Run(std::size_t* zeroWeightVertices)`
//    is the entry point for untrusted input: it validates, then skins [0, #V) on the calling
//    thread (MorphJob: `bool Run()`).
#ifndef ArmatureJob_h
#define ArmatureJob_h

#include "ArmatureSpan.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

namespace armature
{

/// Element type of a raw array handed to the core.
enum class ScalarType : std::uint8_t
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// Bytes per element of a ScalarType.
constexpr std::size_t ScalarSize(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int8:
    case ScalarType::UInt8:
      return 1;
    case ScalarType::Int16:
    case ScalarType::UInt16:
      return 2;
    case ScalarType::Int32:
    case ScalarType::UInt32:
    case ScalarType::Float32:
      return 4;
    default:
      return 8;
  }
}

/// The ScalarType of a C++ arithmetic type.
template <class T>
constexpr ScalarType ScalarTypeOf()
{
  using U = std::remove_cv_t<T>;
  static_assert(std::is_arithmetic<U>::value && !std::is_same<U, bool>::value,
    "raw arrays hold integers or floating-point numbers");
  if (std::is_floating_point<U>::value)
  {
    return sizeof(U) == 4 ? ScalarType::Float32 : ScalarType::Float64;
  }
  const bool s = std::is_signed<U>::value;
  switch (sizeof(U))
  {
    case 1:
      return s ? ScalarType::Int8 : ScalarType::UInt8;
    case 2:
      return s ? ScalarType::Int16 : ScalarType::UInt16;
    case 4:
      return s ? ScalarType::Int32 : ScalarType::UInt32;
    default:
      return s ? ScalarType::Int64 : ScalarType::UInt64;
  }
}

/// A raw array as bytes: its data and its size in bytes.
using ConstBytes = Span<const std::byte>;
using MutableBytes = Span<std::byte>;

/// `values` elements of `type` at `data` (a vtkDataArray: GetVoidPointer(0) and
/// GetNumberOfValues(), i.e. tuples x components).
inline ConstBytes RawBytes(const void* data, std::size_t values, ScalarType type)
{
  return ConstBytes(static_cast<const std::byte*>(data), values * ScalarSize(type));
}
inline MutableBytes RawBytes(void* data, std::size_t values, ScalarType type)
{
  return MutableBytes(static_cast<std::byte*>(data), values * ScalarSize(type));
}

/// The bytes of a typed span.
template <class T>
ConstBytes AsBytes(Span<const T> s)
{
  return ConstBytes(reinterpret_cast<const std::byte*>(s.data()), s.size() * sizeof(T));
}
template <class T, class = std::enable_if_t<!std::is_const<T>::value>>
MutableBytes AsWritableBytes(Span<T> s)
{
  return MutableBytes(reinterpret_cast<std::byte*>(s.data()), s.size() * sizeof(T));
}

/// Whether `bytes` holds `count` x `components` elements of `type` (more is allowed): the test
/// of CheckRawArray without its message, for validations that run every step and build the
/// message only for an array that fails.
inline bool RawArrayFits(ConstBytes bytes, std::size_t count, int components, ScalarType type)
{
  const std::size_t needed =
    count * static_cast<std::size_t>(components < 0 ? 0 : components) * ScalarSize(type);
  return (bytes.data() || bytes.empty()) && bytes.size() >= needed;
}

/// "" when `bytes` holds `count` x `components` elements of `type` (more is allowed), else
/// the reason, naming `what`: null data with a non-zero size, or too few bytes.
std::string CheckRawArray(ConstBytes bytes,
  std::size_t count,
  int components,
  ScalarType type,
  const std::string& what);

/// "" when a typed span holds `count` entries (exactly), else the reason, naming `what`.
std::string CheckSpanSize(const void* data,
  std::size_t size,
  std::size_t count,
  const std::string& what);

template <class T>
std::string CheckSpan(Span<T> s, std::size_t count, const std::string& what)
{
  return CheckSpanSize(s.data(), s.size(), count, what);
}

} // namespace armature

#endif
