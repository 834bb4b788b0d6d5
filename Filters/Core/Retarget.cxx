// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "Retarget.h"

#include <cmath>
#include <unordered_map>

namespace armature
{

namespace
{

std::string Label(const Skeleton& s, std::size_t j)
{
  return "joint " + std::to_string(j) + " ('" + s.Names[j] + "')";
}

// Rest local TRS of every joint and rest world rotations, top-down.
std::string RestFrames(const Skeleton& s,
  const char* which,
  std::vector<Vec3>& t,
  std::vector<Quat>& r,
  std::vector<Vec3>& scale,
  std::vector<Quat>& world)
{
  const std::size_t n = s.size();
  if (n == 0 || s.Parents.size() != n || s.RestLocal.size() != n || s.Order.size() != n)
  {
    return std::string("the ") + which + " skeleton is empty or not finalized";
  }
  t.resize(n);
  r.resize(n);
  scale.resize(n);
  world.resize(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    if (!DecomposeTRS(s.RestLocal[j], t[j], r[j], scale[j]))
    {
      return std::string("the RestLocal of ") + which + " " + Label(s, j) +
        " has shear or a zero scale (no rotation to retarget)";
    }
  }
  for (const int j : s.Order)
  {
    const int p = s.Parents[static_cast<std::size_t>(j)];
    world[static_cast<std::size_t>(j)] = p < 0
      ? r[static_cast<std::size_t>(j)]
      : world[static_cast<std::size_t>(p)] * r[static_cast<std::size_t>(j)];
  }
  return std::string();
}

// World rest positions, top-down, and the diagonal of their bounding box.
std::vector<Vec3> RestPositions(const Skeleton& s, double& size)
{
  std::vector<Mat4> world(s.size());
  std::vector<Vec3> p(s.size());
  Vec3 lo(0.0), hi(0.0);
  bool first = true;
  for (const int j : s.Order)
  {
    const std::size_t u = static_cast<std::size_t>(j);
    const int parent = s.Parents[u];
    world[u] =
      parent < 0 ? s.RestLocal[u] : world[static_cast<std::size_t>(parent)] * s.RestLocal[u];
    p[u] = Vec3(world[u][3]);
    lo = first ? p[u] : glm::min(lo, p[u]);
    hi = first ? p[u] : glm::max(hi, p[u]);
    first = false;
  }
  size = glm::length(hi - lo);
  return p;
}

// The shortest-arc rotation taking direction a onto direction b (both non-zero).
Quat ShortestArc(Vec3 a, Vec3 b)
{
  a = glm::normalize(a);
  b = glm::normalize(b);
  const double d = glm::dot(a, b);
  if (d < -1.0 + 1e-12)
  {
    // Half a turn about any axis perpendicular to a.
    Vec3 axis = glm::cross(a, Vec3(1.0, 0.0, 0.0));
    if (glm::length(axis) < 1e-6)
    {
      axis = glm::cross(a, Vec3(0.0, 1.0, 0.0));
    }
    axis = glm::normalize(axis);
    return Quat(0.0, axis.x, axis.y, axis.z);
  }
  const Vec3 c = glm::cross(a, b);
  return glm::normalize(Quat(1.0 + d, c.x, c.y, c.z));
}

} // namespace

std::string Retargeter::Prepare(const Skeleton& source,
  const Skeleton& target,
  const std::vector<std::pair<std::string, std::string>>& mapping,
  const RetargetOptions& options)
{
  this->SourceOf.clear();
  this->AlignedJoints = 0;
  if (!std::isfinite(options.RootTranslationScale))
  {
    return "RootTranslationScale must be finite";
  }
  if (options.UseSourceRootReference &&
    !(std::isfinite(options.SourceRootReference.x) &&
      std::isfinite(options.SourceRootReference.y) && std::isfinite(options.SourceRootReference.z)))
  {
    return "SourceRootReference must be finite";
  }
  const Quat& w = options.SourceToTarget;
  const double wn = std::sqrt(w.w * w.w + w.x * w.x + w.y * w.y + w.z * w.z);
  if (!(wn > 0.0) || !std::isfinite(wn))
  {
    return "SourceToTarget must be a non-zero finite quaternion";
  }
  this->Options = options;
  this->Options.SourceToTarget = w / wn;

  std::vector<Vec3> st, ss;
  std::vector<Quat> sr, sworld;
  std::string error = RestFrames(source, "source", st, sr, ss, sworld);
  if (error.empty())
  {
    error = RestFrames(
      target, "target", this->TargetT, this->TargetR, this->TargetS, this->TargetRestWorld);
  }
  if (!error.empty())
  {
    return error;
  }

  const std::size_t ns = source.size();
  const std::size_t nt = target.size();
  std::unordered_map<std::string, int> sourceIndex, targetIndex;
  for (std::size_t j = 0; j < ns; ++j)
  {
    sourceIndex.emplace(source.Names[j], static_cast<int>(j));
  }
  for (std::size_t j = 0; j < nt; ++j)
  {
    targetIndex.emplace(target.Names[j], static_cast<int>(j));
  }
  std::vector<int> sourceOf(nt, -1);
  std::size_t mapped = 0;
  if (mapping.empty())
  {
    for (std::size_t j = 0; j < nt; ++j)
    {
      auto it = sourceIndex.find(target.Names[j]);
      if (it != sourceIndex.end())
      {
        sourceOf[j] = it->second;
        ++mapped;
      }
    }
    if (mapped == 0)
    {
      return "the mapping is empty and no joint name is common to both skeletons";
    }
  }
  for (const auto& pair : mapping)
  {
    auto s = sourceIndex.find(pair.first);
    if (s == sourceIndex.end())
    {
      return "mapping '" + pair.first + "' -> '" + pair.second + "': no joint '" + pair.first +
        "' in the source skeleton";
    }
    auto t = targetIndex.find(pair.second);
    if (t == targetIndex.end())
    {
      return "mapping '" + pair.first + "' -> '" + pair.second + "': no joint '" + pair.second +
        "' in the target skeleton";
    }
    int& slot = sourceOf[static_cast<std::size_t>(t->second)];
    if (slot >= 0)
    {
      return "target joint '" + pair.second + "' is mapped twice (from '" +
        source.Names[static_cast<std::size_t>(slot)] + "' and '" + pair.first + "')";
    }
    slot = s->second;
    ++mapped;
  }

  this->SourceParents = source.Parents;
  this->SourceOrder = source.Order;
  this->SourceRestWorldInverse.resize(ns);
  this->SourceRestTranslation = st;
  for (std::size_t j = 0; j < ns; ++j)
  {
    this->SourceRestWorldInverse[j] = glm::conjugate(glm::normalize(sworld[j]));
  }
  this->TargetParents = target.Parents;
  this->TargetOrder = target.Order;
  this->TargetRestLocal = target.RestLocal;
  this->SourceOf = std::move(sourceOf);

  // Reference rotations B * At (B: rest bone directions aligned, identity when off).
  this->TargetReference = this->TargetRestWorld;
  this->AlignedJoints = 0;
  if (options.AlignBoneDirections)
  {
    double sourceSize = 0.0, targetSize = 0.0;
    const std::vector<Vec3> ps = RestPositions(source, sourceSize);
    const std::vector<Vec3> pt = RestPositions(target, targetSize);
    const double sourceEps = 1e-9 * (sourceSize > 0.0 ? sourceSize : 1.0);
    const double targetEps = 1e-9 * (targetSize > 0.0 ? targetSize : 1.0);
    std::vector<std::vector<int>> children(nt);
    for (std::size_t j = 0; j < nt; ++j)
    {
      if (target.Parents[j] >= 0)
      {
        children[static_cast<std::size_t>(target.Parents[j])].push_back(static_cast<int>(j));
      }
    }
    std::vector<int> stack, found;
    for (std::size_t t = 0; t < nt; ++t)
    {
      const int s = this->SourceOf[t];
      if (s < 0)
      {
        continue;
      }
      // The nearest driven descendants of t.
      found.clear();
      stack.assign(children[t].rbegin(), children[t].rend());
      while (!stack.empty() && found.size() < 2)
      {
        const int c = stack.back();
        stack.pop_back();
        if (this->SourceOf[static_cast<std::size_t>(c)] >= 0)
        {
          found.push_back(c);
        }
        else
        {
          stack.insert(stack.end(),
            children[static_cast<std::size_t>(c)].rbegin(),
            children[static_cast<std::size_t>(c)].rend());
        }
      }
      if (found.size() != 1)
      {
        continue;
      }
      const std::size_t tc = static_cast<std::size_t>(found[0]);
      const std::size_t sc = static_cast<std::size_t>(this->SourceOf[tc]);
      const Vec3 bt = pt[tc] - pt[t];
      const Vec3 bs = this->Options.SourceToTarget * (ps[sc] - ps[static_cast<std::size_t>(s)]);
      if (glm::length(bt) > targetEps && glm::length(bs) > sourceEps)
      {
        this->TargetReference[t] = ShortestArc(bt, bs) * this->TargetRestWorld[t];
        ++this->AlignedJoints;
      }
    }
  }
  this->SourcePoseWorld.assign(ns, Quat(1.0, 0.0, 0.0, 0.0));
  this->TargetPoseWorld.assign(nt, Quat(1.0, 0.0, 0.0, 0.0));
  this->RootMotion.clear();
  // In mapping order (or joint order for the default mapping): source roots and the top of the
  // target tree they drive, each target tree once.
  std::vector<int> drivenInOrder;
  if (mapping.empty())
  {
    for (std::size_t t = 0; t < nt; ++t)
    {
      drivenInOrder.push_back(this->SourceOf[t] >= 0 ? static_cast<int>(t) : -1);
    }
  }
  else
  {
    for (const auto& pair : mapping)
    {
      drivenInOrder.push_back(targetIndex[pair.second]);
    }
  }
  for (const int t : drivenInOrder)
  {
    if (t < 0)
    {
      continue;
    }
    const int s = this->SourceOf[static_cast<std::size_t>(t)];
    if (s < 0 || source.Parents[static_cast<std::size_t>(s)] >= 0)
    {
      continue;
    }
    int top = t;
    while (target.Parents[static_cast<std::size_t>(top)] >= 0)
    {
      top = target.Parents[static_cast<std::size_t>(top)];
    }
    bool taken = false;
    for (const auto& m : this->RootMotion)
    {
      taken = taken || m.second == top;
    }
    if (!taken)
    {
      this->RootMotion.emplace_back(s, top);
    }
  }
  this->TargetLocal.assign(nt, Mat4(1.0));
  return std::string();
}

std::size_t Retargeter::GetNumberOfMappedJoints() const
{
  std::size_t n = 0;
  for (const int s : this->SourceOf)
  {
    n += s >= 0 ? 1 : 0;
  }
  return n;
}

std::string Retargeter::Apply(Span<const Mat4> sourcePoseLocal, Span<Mat4> targetPoseLocal)
{
  const std::size_t ns = this->SourceParents.size();
  const std::size_t nt = this->TargetParents.size();
  if (this->SourceOf.size() != nt || nt == 0)
  {
    return "the retargeter is not prepared";
  }
  if (sourcePoseLocal.size() != ns || targetPoseLocal.size() != nt)
  {
    return "pose sizes differ from the prepared skeletons";
  }
  // Source posed world rotations.
  for (const int j : this->SourceOrder)
  {
    const std::size_t u = static_cast<std::size_t>(j);
    Vec3 t, s;
    Quat q;
    if (!DecomposeTRS(sourcePoseLocal[u], t, q, s))
    {
      return "the pose of source joint " + std::to_string(j) +
        " has shear, a zero scale or a non-finite entry";
    }
    const int p = this->SourceParents[u];
    this->SourcePoseWorld[u] = p < 0 ? q : this->SourcePoseWorld[static_cast<std::size_t>(p)] * q;
  }
  const Quat w = this->Options.SourceToTarget;
  const Quat wInverse = glm::conjugate(w);
  const double k = this->Options.RootTranslationScale;
  // Target, top-down.
  for (const int j : this->TargetOrder)
  {
    const std::size_t u = static_cast<std::size_t>(j);
    const int p = this->TargetParents[u];
    const Quat parentWorld =
      p < 0 ? Quat(1.0, 0.0, 0.0, 0.0) : this->TargetPoseWorld[static_cast<std::size_t>(p)];
    const int s = this->SourceOf[u];
    Quat local = this->TargetR[u];
    Vec3 translation = this->TargetT[u];
    if (s >= 0)
    {
      const std::size_t su = static_cast<std::size_t>(s);
      const Quat world = w * this->SourcePoseWorld[su] * this->SourceRestWorldInverse[su] *
        wInverse * this->TargetReference[u];
      local = glm::normalize(glm::conjugate(parentWorld) * world);
    }
    this->TargetPoseWorld[u] = parentWorld * local;
    // Undriven joints keep their rest matrix exactly.
    this->TargetLocal[u] =
      s >= 0 ? ComposeTRS(translation, local, this->TargetS[u]) : this->TargetRestLocal[u];
  }
  // Root motion: a target root's local transform is its world transform, so its translation
  // takes the world displacement as is.
  if (k != 0.0)
  {
    for (const auto& m : this->RootMotion)
    {
      const std::size_t r = static_cast<std::size_t>(m.first);
      // A source root's local translation is its world position.
      const Vec3 reference = this->Options.UseSourceRootReference
        ? this->Options.SourceRootReference
        : this->SourceRestTranslation[r];
      const Vec3 d = w * (k * (Vec3(sourcePoseLocal[r][3]) - reference));
      Mat4& top = this->TargetLocal[static_cast<std::size_t>(m.second)];
      top[3] += glm::dvec4(d, 0.0);
    }
  }
  for (std::size_t j = 0; j < nt; ++j)
  {
    targetPoseLocal[j] = this->TargetLocal[j];
  }
  return std::string();
}

} // namespace armature
