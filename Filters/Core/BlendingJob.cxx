// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "BlendingJob.h"

#include <algorithm>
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

namespace
{
// The 10 numbers of a transform (T, R as x, y, z, w, S): the weighted sums below run over them
// as one short loop, which the compiler turns into 2-wide vector code.
constexpr int Values = 10;
inline void ValuesOf(const JointTransform& t, double v[Values])
{
  const double values[Values] = { t.Translation.x,
    t.Translation.y,
    t.Translation.z,
    t.Rotation.x,
    t.Rotation.y,
    t.Rotation.z,
    t.Rotation.w,
    t.Scale.x,
    t.Scale.y,
    t.Scale.z };
  for (int c = 0; c < Values; ++c)
  {
    v[c] = values[c];
  }
}

// 1 or -1 without a branch: the sign depends on the data (which hemisphere a rotation lies
// in), so a branch on it mispredicts about half the time.
inline double SignOf(bool negative)
{
  return 1.0 - 2.0 * static_cast<double>(negative);
}

// What additive layer pose p over rest r adds with weight a (> 0; 0: nothing).
struct AdditiveTerm
{
  double Weight;
  bool Turns; // whether Rotation applies (the nlerp has a direction)
  Vec3 Translation;
  Quat Rotation;
  Vec3 Scale;
};
inline void AdditiveTerms(double a,
  const JointTransform& p,
  const JointTransform& r,
  AdditiveTerm& t)
{
  t.Weight = a;
  t.Translation = a * (p.Translation - r.Translation);
  // The delta in the hemisphere of the identity.
  const Quat d = glm::conjugate(r.Rotation) * p.Rotation;
  const double ad = a * SignOf(d.w < 0.0);
  const Quat m((1.0 - a) + ad * d.w, ad * d.x, ad * d.y, ad * d.z);
  const double n2 = Dot(m, m);
  t.Turns = n2 > 1e-300;
  t.Rotation = m * (1.0 / std::sqrt(t.Turns ? n2 : 1.0));
  // One division for the three ratios S / Srest.
  const double inverse = 1.0 / (r.Scale.x * r.Scale.y * r.Scale.z);
  const Vec3 ratio =
    p.Scale * inverse * Vec3(r.Scale.y * r.Scale.z, r.Scale.x * r.Scale.z, r.Scale.x * r.Scale.y);
  t.Scale = Vec3(1.0) + a * (ratio - Vec3(1.0));
}
} // namespace

bool BlendingJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
  // Blocks of joints in three passes (sums, means, additive layers): each joint's work is a
  // long chain of dependent operations (sums, square root, divisions, products), and passes
  // over independent joints let the processor overlap them.
  constexpr std::size_t Block = 32;
  double sums[Block][Values];
  double totals[Block];
  const Quat* references[Block];
  AdditiveTerm terms[Block];
  const std::size_t joints = this->Output.size();
  for (std::size_t begin = 0; begin < joints; begin += Block)
  {
    const std::size_t n = std::min(Block, joints - begin);
    // Normal layers: weighted sums of T and S, the sign-aligned weighted sum of rotations.
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t j = begin + k;
      double sum[Values] = {};
      double total = 0.0;
      const Quat* reference = nullptr; // the first normal layer's rotation with a > 0
      for (const BlendLayer& layer : this->Layers)
      {
        const double a = layer.Weight * (layer.Mask.empty() ? 1.0 : layer.Mask[j]);
        if (layer.Additive || !(a > 0.0))
        {
          continue;
        }
        const JointTransform& p = layer.Pose[j];
        reference = reference ? reference : &p.Rotation;
        const double sa = a * SignOf(Dot(p.Rotation, *reference) < 0.0);
        const double factor[Values] = { a, a, a, sa, sa, sa, sa, a, a, a };
        double v[Values];
        ValuesOf(p, v);
        for (int c = 0; c < Values; ++c)
        {
          sum[c] += factor[c] * v[c];
        }
        total += a;
      }
      for (int c = 0; c < Values; ++c)
      {
        sums[k][c] = sum[c];
      }
      totals[k] = total;
      references[k] = reference;
    }
    // The means and the normalised rotation, or the rest pose where no normal layer weighs.
    JointTransform* out = this->Output.data() + begin;
    for (std::size_t k = 0; k < n; ++k)
    {
      const double total = totals[k];
      if (total < this->Threshold)
      {
        out[k] = this->Rest[begin + k];
        continue;
      }
      const double* sum = sums[k];
      const double inverseTotal = 1.0 / total;
      out[k].Translation = Vec3(sum[0], sum[1], sum[2]) * inverseTotal;
      out[k].Scale = Vec3(sum[7], sum[8], sum[9]) * inverseTotal;
      const Quat q(sum[6], sum[3], sum[4], sum[5]);
      const double n2 = Dot(q, q);
      // Opposite rotations of equal weight cancel: fall back to the reference (the first
      // layer's) rather than dividing by zero.
      out[k].Rotation = n2 > 1e-300 ? q * (1.0 / std::sqrt(n2)) : *references[k];
    }
    // Additive layers on top, in order.
    for (const BlendLayer& layer : this->Layers)
    {
      if (!layer.Additive)
      {
        continue;
      }
      // The layer's own terms first (they do not depend on the blend so far), then applied.
      for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t j = begin + k;
        const double a = layer.Weight * (layer.Mask.empty() ? 1.0 : layer.Mask[j]);
        AdditiveTerms(a > 0.0 ? a : 0.0, layer.Pose[j], layer.Rest[j], terms[k]);
      }
      for (std::size_t k = 0; k < n; ++k)
      {
        const AdditiveTerm& t = terms[k];
        if (t.Weight > 0.0)
        {
          out[k].Translation += t.Translation;
          out[k].Rotation = t.Turns ? out[k].Rotation * t.Rotation : out[k].Rotation;
          out[k].Scale *= t.Scale;
        }
      }
    }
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
