#include "BlendingJob.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace armature
{

namespace
{

static_assert(sizeof(JointTransform) == 10 * sizeof(double), "JointTransform is 10 doubles");

// Whether all ten numbers are finite: the exponent bits of an infinity or NaN are all ones.
// Integer tests without branches, so the loops over whole poses vectorise.
bool Finite(const JointTransform& t)
{
  constexpr std::uint64_t exponent = 0x7FF0000000000000ULL;
  std::uint64_t bits[10];
  std::memcpy(bits, &t, sizeof(bits));
  std::uint64_t bad = 0;
  for (const std::uint64_t b : bits)
  {
    bad |= static_cast<std::uint64_t>((b & exponent) == exponent);
  }
  return bad == 0;
}

// The first joint whose transform is not finite, or `joints` when all are.
std::size_t FirstNonFinite(Span<const JointTransform> poses, std::size_t joints)
{
  bool all = true;
  for (std::size_t j = 0; j < joints; ++j)
  {
    all &= Finite(poses[j]);
  }
  for (std::size_t j = 0; !all && j < joints; ++j)
  {
    if (!Finite(poses[j]))
    {
      return j;
    }
  }
  return joints;
}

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
  const std::size_t badRest = FirstNonFinite(this->Rest, joints);
  if (badRest < joints)
  {
    return "the rest pose of joint " + std::to_string(badRest) + " is not finite";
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
    const std::size_t badPose = FirstNonFinite(layer.Pose, joints);
    if (badPose < joints)
    {
      return name() + ": the pose of joint " + std::to_string(badPose) + " is not finite";
    }
    if (layer.Additive)
    {
      const std::size_t badLayerRest = FirstNonFinite(layer.Rest, joints);
      for (std::size_t j = 0; j < joints; ++j)
      {
        const JointTransform& r = layer.Rest[j];
        if (j == badLayerRest || r.Scale.x == 0.0 || r.Scale.y == 0.0 || r.Scale.z == 0.0)
        {
          return name() + ": the rest pose of joint " + std::to_string(j) +
            " is not finite or has a zero scale (an additive layer divides by it)";
        }
      }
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
      out.Translation = t / total;
      out.Scale = s / total;
      const double n = std::sqrt(Dot(q, q));
      // Opposite rotations of equal weight cancel: fall back to the reference (the first
      // layer's) rather than dividing by zero.
      out.Rotation = n > 1e-300 ? Quat(q.w / n, q.x / n, q.y / n, q.z / n) : reference;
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
      Quat m((1.0 - a) + a * d.w, a * d.x, a * d.y, a * d.z);
      const double n = std::sqrt(Dot(m, m));
      if (n > 1e-300)
      {
        out.Rotation = out.Rotation * Quat(m.w / n, m.x / n, m.y / n, m.z / n);
      }
      out.Scale *= Vec3(1.0) + a * (p.Scale / r.Scale - Vec3(1.0));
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
