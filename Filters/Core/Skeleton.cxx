// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Skeleton.h"

#include "LocalToWorldJob.h"
#include "SkeletonHierarchy.h"
#include "SkinningPaletteJob.h"

#include <unordered_set>

namespace armature
{

namespace
{
std::string JointLabel(const Skeleton& s, std::size_t j)
{
  return "joint " + std::to_string(j) + " ('" + s.Names[j] + "')";
}
} // namespace

std::string Skeleton::Finalize()
{
  const std::size_t n = this->Names.size();
  if (n == 0)
  {
    return "the skeleton has no joints";
  }
  if (this->Parents.size() != n || this->RestLocal.size() != n)
  {
    return "JointName, JointParent and RestLocal must have one entry per joint";
  }
  if (!this->InverseBind.empty() && this->InverseBind.size() != n)
  {
    return "InverseBind must have one entry per joint";
  }
  if (!this->PoseLocal.empty() && this->PoseLocal.size() != n)
  {
    return "PoseLocal must have one entry per joint";
  }

  std::unordered_set<std::string> seen;
  seen.reserve(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    if (this->Names[j].empty())
    {
      return "joint " + std::to_string(j) + " has an empty name";
    }
    if (!seen.insert(this->Names[j]).second)
    {
      return "duplicate joint name '" + this->Names[j] + "' (joint " + std::to_string(j) + ")";
    }
  }

  std::string error = OrderHierarchy(this->Parents, this->Order);
  if (!error.empty())
  {
    return error;
  }

  for (std::size_t j = 0; j < n; ++j)
  {
    if (!IsFinite(this->RestLocal[j]) || !IsAffine(this->RestLocal[j]))
    {
      return "RestLocal of " + JointLabel(*this, j) + " " + CheckTransform(this->RestLocal[j]);
    }
  }

  this->PoseWorld.resize(n);
  if (this->InverseBind.empty())
  {
    // M_id = M_(p)d M_ip top-down, then inverted.
    const LocalToWorldJob rest{ this->Parents, this->Order, this->RestLocal, this->PoseWorld };
    if (!rest.Run())
    {
      return "the rest pose: " + rest.Validate();
    }
    this->InverseBind.resize(n);
    for (std::size_t j = 0; j < n; ++j)
    {
      if (!IsInvertibleAffine(this->PoseWorld[j]))
      {
        this->InverseBind.clear();
        return "the bind transform of " + JointLabel(*this, j) +
          " is singular, so its inverse bind matrix cannot be derived";
      }
      this->InverseBind[j] = AffineInverse(this->PoseWorld[j]);
    }
    this->InverseBindDerived = true;
  }
  else
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      const std::string why = CheckTransform(this->InverseBind[j]);
      if (!why.empty())
      {
        return "InverseBind of " + JointLabel(*this, j) + " " + why;
      }
    }
    this->InverseBindDerived = false;
  }

  if (this->PoseLocal.empty())
  {
    this->PoseLocal = this->RestLocal;
  }
  this->Skinning.resize(n);
  this->Palette.resize(n);
  return this->UpdatePose();
}

std::string Skeleton::UpdatePose()
{
  const std::size_t n = this->Names.size();
  for (std::size_t j = 0; j < n; ++j)
  {
    // A singular pose (a bone scaled to zero) is legitimate; NaN or projective is not.
    if (!IsFinite(this->PoseLocal[j]) || !IsAffine(this->PoseLocal[j]))
    {
      return "PoseLocal of " + JointLabel(*this, j) + " " + CheckTransform(this->PoseLocal[j]);
    }
  }
  const LocalToWorldJob fk{ this->Parents, this->Order, this->PoseLocal, this->PoseWorld };
  if (!fk.Run())
  {
    return "the pose: " + fk.Validate();
  }
  for (std::size_t j = 0; j < n; ++j)
  {
    // Finite locals can still overflow when composed down a long chain of large scales.
    if (!IsFinite(this->PoseWorld[j]))
    {
      return "PoseWorld of " + JointLabel(*this, j) +
        " overflows (the chain's scales are too large)";
    }
  }
  const SkinningPaletteJob palette{
    this->PoseWorld, this->InverseBind, this->Skinning, this->Palette
  };
  return palette.Run() ? std::string() : "the skinning palette: " + palette.Validate();
}

int Skeleton::Find(const std::string& name) const
{
  for (std::size_t j = 0; j < this->Names.size(); ++j)
  {
    if (this->Names[j] == name)
    {
      return static_cast<int>(j);
    }
  }
  return -1;
}

} // namespace armature
