// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "LocalToWorldJob.h"

#include "AffineKernels.h"

#include <algorithm>
#include <string>

namespace armature
{

Mat4 AffineMultiply(const Mat4& a, const Mat4& b)
{
  Mat4 r;
  for (int col = 0; col < 4; ++col)
  {
    const glm::dvec4& bc = b[col];
    r[col] = a[0] * bc.x + a[1] * bc.y + a[2] * bc.z;
  }
  r[3] += a[3];
  // Keep the bottom row exact.
  r[0][3] = r[1][3] = r[2][3] = 0.0;
  r[3][3] = 1.0;
  return r;
}

namespace
{

template <class Kernel>
void RunLocalToWorld(const LocalToWorldJob& job)
{
  const int* parents = job.Parents.data();
  const Mat4* local = job.Local.data();
  Mat4* world = job.World.data();
  for (const int j : job.Order)
  {
    const int p = parents[j];
    if (p < 0)
    {
      world[j] = local[j];
    }
    else
    {
      Kernel::Multiply(world[p], local[j], world[j]);
    }
  }
}

} // namespace

std::string LocalToWorldJob::Validate() const
{
  const std::size_t n = this->Parents.size();
  std::string e = CheckSpan(this->Order, n, "Order");
  if (e.empty())
  {
    e = CheckSpan(this->Local, n, "Local");
  }
  if (e.empty())
  {
    e = CheckSpan(this->World, n, "World");
  }
  if (e.empty() && !this->Parents.data() && n > 0)
  {
    e = "Parents is null but has a size of " + std::to_string(n);
  }
  if (!e.empty())
  {
    return e + " (one entry per joint, " + std::to_string(n) + " parents)";
  }
  if (this->World.data() == this->Local.data() && n > 0)
  {
    return "World must not alias Local";
  }
  // Run indexes World by Order and by Parents: both must stay in range. A branch-free pass
  // (it vectorises) keeps this cheap next to Run's matrix products; the reason is looked
  // for only when it finds one.
  // Any int index is below a count past INT_MAX.
  const auto joints = static_cast<unsigned>(std::min<std::size_t>(n, 0x80000000u));
  unsigned bad = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    bad |= static_cast<unsigned>(static_cast<unsigned>(this->Order[i]) >= joints);
    bad |= static_cast<unsigned>(static_cast<unsigned>(this->Parents[i]) + 1u > joints);
  }
  for (std::size_t i = 0; bad && i < n; ++i)
  {
    if (this->Order[i] < 0 || static_cast<unsigned>(this->Order[i]) >= joints)
    {
      return "Order[" + std::to_string(i) + "] = " + std::to_string(this->Order[i]) +
        " is not a joint index";
    }
    if (this->Parents[i] < -1 ||
      (this->Parents[i] >= 0 && static_cast<unsigned>(this->Parents[i]) >= joints))
    {
      return "Parents[" + std::to_string(i) + "] = " + std::to_string(this->Parents[i]) +
        " is neither -1 nor a joint index";
    }
  }
  return std::string();
}

bool LocalToWorldJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
#if ARMATURE_FK_X86
  if (affine::UseAvx())
  {
    RunLocalToWorld<affine::AvxKernel>(*this);
    return true;
  }
#endif
  RunLocalToWorld<affine::GenericKernel>(*this);
  return true;
}

} // namespace armature
