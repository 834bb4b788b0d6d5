// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureJob.h"

namespace armature
{

std::string CheckRawArray(ConstBytes bytes,
  std::size_t count,
  int components,
  ScalarType type,
  const std::string& what)
{
  if (!bytes.data() && !bytes.empty())
  {
    return what + " is null but has a size of " + std::to_string(bytes.size()) + " bytes";
  }
  const std::size_t needed =
    count * static_cast<std::size_t>(components < 0 ? 0 : components) * ScalarSize(type);
  if (bytes.size() < needed)
  {
    return what + " has " + std::to_string(bytes.size()) + " bytes but needs " +
      std::to_string(needed) + " (" + std::to_string(count) + " x " + std::to_string(components) +
      " x " + std::to_string(ScalarSize(type)) + ")";
  }
  return std::string();
}

std::string CheckSpanSize(const void* data,
  std::size_t size,
  std::size_t count,
  const std::string& what)
{
  if (!data && size != 0)
  {
    return what + " is null but has a size of " + std::to_string(size);
  }
  if (size != count)
  {
    return what + " has " + std::to_string(size) + " entries but needs " + std::to_string(count);
  }
  return std::string();
}

} // namespace armature
