// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A non-owning view of contiguous elements (C++17 has no std::span).
#ifndef ArmatureSpan_h
#define ArmatureSpan_h

#include <cstddef>
#include <type_traits>
#include <vector>

namespace armature
{

template <class T>
class Span
{
public:
  constexpr Span() = default;
  constexpr Span(T* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  template <class U,
    class A,
    class = std::enable_if_t<std::is_convertible<U (*)[], T (*)[]>::value>>
  Span(std::vector<U, A>& v) // NOLINT(google-explicit-constructor): views convert implicitly
    : Data(v.data())
    , Size(v.size())
  {
  }
  template <class U,
    class A,
    class = std::enable_if_t<std::is_convertible<const U (*)[], T (*)[]>::value>>
  Span(const std::vector<U, A>& v) // NOLINT(google-explicit-constructor)
    : Data(v.data())
    , Size(v.size())
  {
  }
  template <class U, class = std::enable_if_t<std::is_convertible<U (*)[], T (*)[]>::value>>
  constexpr Span(
    const Span<U>& other) // NOLINT(google-explicit-constructor): Span<T> -> Span<const T>
    : Data(other.data())
    , Size(other.size())
  {
  }

  constexpr T* data() const { return this->Data; }
  constexpr std::size_t size() const { return this->Size; }
  constexpr bool empty() const { return this->Size == 0; }
  constexpr T& operator[](std::size_t i) const { return this->Data[i]; }
  constexpr T* begin() const { return this->Data; }
  constexpr T* end() const { return this->Data + this->Size; }
  constexpr Span subspan(std::size_t offset, std::size_t count) const
  {
    return Span(this->Data + offset, count);
  }

private:
  T* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace armature

#endif
