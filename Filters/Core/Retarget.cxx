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

} // namespace

std::string Retargeter::Prepare(const Skeleton& source,
  const Skeleton& target,
  const std::vector<std::pair<std::string, std::string>>& mapping,
  const RetargetOptions& options)
{
  this->SourceOf.clear();
  if (!std::isfinite(options.RootTranslationScale))
  {
    return "RootTranslationScale must be finite";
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
  this->SourcePoseWorld.assign(ns, Quat(1.0, 0.0, 0.0, 0.0));
  this->TargetPoseWorld.assign(nt, Quat(1.0, 0.0, 0.0, 0.0));
  this->TargetWorld.assign(nt, Mat4(1.0));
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
        wInverse * this->TargetRestWorld[u];
      local = glm::normalize(glm::conjugate(parentWorld) * world);
      if (k != 0.0 && this->SourceParents[su] < 0)
      {
        // World displacement of the source root, into the target parent's frame.
        const Vec3 d = w * (k * (Vec3(sourcePoseLocal[su][3]) - this->SourceRestTranslation[su]));
        const glm::dmat3 parentLinear =
          p < 0 ? glm::dmat3(1.0) : glm::dmat3(this->TargetWorld[static_cast<std::size_t>(p)]);
        translation += glm::inverse(parentLinear) * d;
      }
    }
    this->TargetPoseWorld[u] = parentWorld * local;
    // Undriven joints keep their rest matrix exactly.
    this->TargetLocal[u] =
      s >= 0 ? ComposeTRS(translation, local, this->TargetS[u]) : this->TargetRestLocal[u];
    this->TargetWorld[u] = p < 0
      ? this->TargetLocal[u]
      : this->TargetWorld[static_cast<std::size_t>(p)] * this->TargetLocal[u];
  }
  for (std::size_t j = 0; j < nt; ++j)
  {
    targetPoseLocal[j] = this->TargetLocal[j];
  }
  return std::string();
}

} // namespace armature
