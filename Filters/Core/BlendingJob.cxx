// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BlendingJob.h"

#include <cmath>

namespace armature
{

namespace
{

double Dot(const Quat& a, const Quat& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

} // namespace

std::string BlendingJob::Validate() const
{
  const std::size_t joints = this->Output.size();
  if (this->Rest.size() != joints)
  {
    return "the rest pose has " + std::to_string(this->Rest.size()) + " joints for an output of " +
      std::to_string(joints);
  }
  if (!(this->Threshold >= 0.0) || !std::isfinite(this->Threshold))
  {
    return "the weight threshold must be finite and non-negative";
  }
  for (std::size_t i = 0; i < this->Layers.size(); ++i)
  {
    const BlendLayer& layer = this->Layers[i];
    // Built only for a message: Validate runs in every Run and must not allocate.
    auto name = [i] { return "layer " + std::to_string(i); };
    if (layer.Pose.size() != joints)
    {
      return name() + " has " + std::to_string(layer.Pose.size()) + " joints, the blend has " +
        std::to_string(joints);
    }
    if (!std::isfinite(layer.Weight) || layer.Weight < 0.0)
    {
      return name() + " has the weight " + std::to_string(layer.Weight) +
        " (weights must be finite and non-negative)";
    }
    if (!layer.Mask.empty() && layer.Mask.size() != joints)
    {
      return name() + "'s mask has " + std::to_string(layer.Mask.size()) + " values for " +
        std::to_string(joints) + " joints";
    }
    // One pass without branches (NaN fails both comparisons), then the culprit if any.
    bool inRange = true;
    for (const double m : layer.Mask)
    {
      inRange &= (m >= 0.0) & (m <= 1.0);
    }
    for (std::size_t j = 0; !inRange && j < layer.Mask.size(); ++j)
    {
      if (!(layer.Mask[j] >= 0.0 && layer.Mask[j] <= 1.0))
      {
        return name() + "'s mask value of joint " + std::to_string(j) + " is " +
          std::to_string(layer.Mask[j]) + " (must be in [0, 1])";
      }
    }
    if (layer.Additive && layer.Rest.size() != joints)
    {
      return name() + " is additive but its rest pose has " + std::to_string(layer.Rest.size()) +
        " joints for " + std::to_string(joints);
    }
  }
  return {};
}

bool BlendingJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
  const std::size_t joints = this->Output.size();
  const std::size_t layers = this->Layers.size();
  for (std::size_t j = 0; j < joints; ++j)
  {
    // Normal layers: weighted means of T and S, the sign-aligned weighted sum of rotations.
    Vec3 t(0.0);
    Vec3 s(0.0);
    Quat q(0.0, 0.0, 0.0, 0.0);
    double total = 0.0;
    bool haveReference = false;
    Quat reference(1.0, 0.0, 0.0, 0.0);
    for (std::size_t i = 0; i < layers; ++i)
    {
      const BlendLayer& layer = this->Layers[i];
      const double a = layer.Weight * (layer.Mask.empty() ? 1.0 : layer.Mask[j]);
      if (layer.Additive || a <= 0.0)
      {
        continue;
      }
      const JointTransform& p = layer.Pose[j];
      if (!haveReference)
      {
        reference = p.Rotation;
        haveReference = true;
      }
      const double sa = Dot(p.Rotation, reference) < 0.0 ? -a : a;
      t += a * p.Translation;
      s += a * p.Scale;
      q.x += sa * p.Rotation.x;
      q.y += sa * p.Rotation.y;
      q.z += sa * p.Rotation.z;
      q.w += sa * p.Rotation.w;
      total += a;
    }
    JointTransform out;
    if (total < this->Threshold)
    {
      out = this->Rest[j];
    }
    else
    {
      const double inverseTotal = 1.0 / total;
      out.Translation = t * inverseTotal;
      out.Scale = s * inverseTotal;
      const double n2 = Dot(q, q);
      // Opposite rotations of equal weight cancel: fall back to the reference (the first
      // layer's) rather than dividing by zero.
      out.Rotation = n2 > 1e-300 ? q * (1.0 / std::sqrt(n2)) : reference;
    }
    // Additive layers on top, in order.
    for (std::size_t i = 0; i < layers; ++i)
    {
      const BlendLayer& layer = this->Layers[i];
      const double a = layer.Weight * (layer.Mask.empty() ? 1.0 : layer.Mask[j]);
      if (!layer.Additive || a <= 0.0)
      {
        continue;
      }
      const JointTransform& p = layer.Pose[j];
      const JointTransform& r = layer.Rest[j];
      out.Translation += a * (p.Translation - r.Translation);
      Quat d = glm::conjugate(r.Rotation) * p.Rotation;
      if (d.w < 0.0)
      {
        d = -d;
      }
      const Quat m((1.0 - a) + a * d.w, a * d.x, a * d.y, a * d.z);
      const double n2 = Dot(m, m);
      if (n2 > 1e-300)
      {
        out.Rotation = out.Rotation * (m * (1.0 / std::sqrt(n2)));
      }
      // One division for the three ratios S / Srest.
      const double inverse = 1.0 / (r.Scale.x * r.Scale.y * r.Scale.z);
      const Vec3 ratio = p.Scale * inverse *
        Vec3(r.Scale.y * r.Scale.z, r.Scale.x * r.Scale.z, r.Scale.x * r.Scale.y);
      out.Scale *= Vec3(1.0) + a * (ratio - Vec3(1.0));
    }
    this->Output[j] = out;
  }
  return true;
}

Mat4 ToMatrix(const JointTransform& t)
{
  return ComposeTRS(t.Translation, t.Rotation, t.Scale);
}

bool FromMatrix(const Mat4& m, JointTransform& out)
{
  return DecomposeTRS(m, out.Translation, out.Rotation, out.Scale);
}

} // namespace armature
