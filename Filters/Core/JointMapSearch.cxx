// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "JointMapSearch.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace armature
{

std::string CanonicalJointName(const std::string& name)
{
  std::size_t start = name.find_last_of(":|");
  start = start == std::string::npos ? 0 : start + 1;
  std::string out;
  for (std::size_t i = start; i < name.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c == ' ' || c == '_' || c == '.' || c == '-')
    {
      continue;
    }
    out.push_back(static_cast<char>(std::tolower(c)));
  }
  return out;
}

namespace
{

// Words of a name: split at separators, at lower-to-upper case changes ("leftArm"), before the
// last capital of a run of capitals followed by a lower-case letter ("LHip" -> "L", "Hip") and
// at letter/digit changes. Lower case.
std::vector<std::string> NameTokens(const std::string& name)
{
  std::vector<std::string> tokens;
  std::string current;
  auto flush = [&]()
  {
    if (!current.empty())
    {
      tokens.push_back(current);
      current.clear();
    }
  };
  for (std::size_t i = 0; i < name.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c))
    {
      flush();
      continue;
    }
    if (i > 0 && !current.empty())
    {
      const unsigned char p = static_cast<unsigned char>(name[i - 1]);
      const bool next_lower =
        i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      if ((std::islower(p) && std::isupper(c)) ||
        (std::isupper(p) && std::isupper(c) && next_lower) ||
        (std::isdigit(p) != 0) != (std::isdigit(c) != 0))
      {
        flush();
      }
    }
    current.push_back(static_cast<char>(std::tolower(c)));
  }
  flush();
  return tokens;
}

bool StartsWith(const std::string& s, const char* prefix)
{
  return s.rfind(prefix, 0) == 0;
}

bool EndsWith(const std::string& s, const char* suffix)
{
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

double Along(const Vec3& v, const Vec3& axis)
{
  return v.x * axis.x + v.y * axis.y + v.z * axis.z;
}

double Length(const Vec3& v)
{
  return std::sqrt(Along(v, v));
}

// A skeleton seen as a body: its rest positions, tree and the parts found in it.
struct Body
{
  const Skeleton* S = nullptr;
  std::vector<Vec3> P;
  std::vector<std::vector<int>> Children; ///< children that are not end markers
  std::vector<int> Size;                  ///< joints in each subtree (end markers excluded)
  std::vector<int> Height;                ///< longest path down from each joint
  int Hips = -1;
  int Chest = -1;
  const Vec3 Up{ 0.0, 1.0, 0.0 }; ///< the data contract's world is Y-up, as glTF's
  std::vector<int> Spine;         ///< joints strictly between hips and chest, top-down
  std::vector<int> Neck;          ///< the head branch's main chain, from the chest's child
  std::vector<int> Legs[2];       ///< main chains, [0] left, [1] right
  std::vector<int> Arms[2];
  double HipHeight = 0.0;
  Vec3 Forward{ 0.0 }; ///< zero when unknown

  void Build(const Skeleton& s)
  {
    this->S = &s;
    const std::size_t n = s.size();
    std::vector<Mat4> world(n);
    for (int j : s.Order)
    {
      world[j] = s.Parents[j] < 0 ? s.RestLocal[j] : world[s.Parents[j]] * s.RestLocal[j];
    }
    this->P.resize(n);
    for (std::size_t j = 0; j < n; ++j)
    {
      this->P[j] = Vec3(world[j][3]);
    }
    std::vector<int> childCount(n, 0);
    for (std::size_t j = 0; j < n; ++j)
    {
      if (s.Parents[j] >= 0)
      {
        ++childCount[s.Parents[j]];
      }
    }
    this->Children.assign(n, {});
    for (int j : s.Order)
    {
      const bool marker = childCount[j] == 0 && IsEndMarker(s.Names[j]);
      if (s.Parents[j] >= 0 && !marker)
      {
        this->Children[s.Parents[j]].push_back(j);
      }
    }
    this->Size.assign(n, 1);
    this->Height.assign(n, 0);
    for (auto it = s.Order.rbegin(); it != s.Order.rend(); ++it)
    {
      for (int c : this->Children[*it])
      {
        this->Size[*it] += this->Size[c];
        this->Height[*it] = std::max(this->Height[*it], this->Height[c] + 1);
      }
    }
  }

  static bool IsEndMarker(const std::string& name)
  {
    const std::string c = CanonicalJointName(name);
    return EndsWith(c, "end") || EndsWith(c, "nub") || EndsWith(c, "endsite");
  }

  // The main chain from `b` down: at each joint the child with the longest path below it
  // (then the larger subtree, then the farther one: never the index, so reordering the joints
  // does not change it).
  std::vector<int> MainChain(int b) const
  {
    std::vector<int> chain;
    for (int c = b; c >= 0;)
    {
      chain.push_back(c);
      int next = -1;
      for (int k : this->Children[c])
      {
        if (next < 0 || this->Better(k, next, c))
        {
          next = k;
        }
      }
      c = next;
    }
    return chain;
  }

  bool Better(int a, int b, int parent) const
  {
    if (this->Height[a] != this->Height[b])
    {
      return this->Height[a] > this->Height[b];
    }
    if (this->Size[a] != this->Size[b])
    {
      return this->Size[a] > this->Size[b];
    }
    return Length(this->P[a] - this->P[parent]) > Length(this->P[b] - this->P[parent]);
  }

  // Lowest and highest points of a subtree along `axis`, relative to `origin`.
  void Extent(int b, const Vec3& origin, const Vec3& axis, double& lo, double& hi) const
  {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    std::vector<int> stack{ b };
    while (!stack.empty())
    {
      const int j = stack.back();
      stack.pop_back();
      const double d = Along(this->P[j] - origin, axis);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      stack.insert(stack.end(), this->Children[j].begin(), this->Children[j].end());
    }
  }

  // The side of a limb from its joints' names: -1 left, +1 right, 0 unknown.
  int NamedSide(const std::vector<int>& chain) const
  {
    int votes = 0;
    for (int j : chain)
    {
      votes += JointNameSide(this->S->Names[j]);
    }
    return votes < 0 ? -1 : (votes > 0 ? 1 : 0);
  }

  // Splits two limbs into [left, right]: by their names, else by the side of `left` (a
  // direction pointing to the body's left) their tips lie on.
  void AssignSides(int a, int b, const Vec3& left, std::vector<int> (&out)[2]) const
  {
    std::vector<int> ca = this->MainChain(a), cb = this->MainChain(b);
    const int sa = this->NamedSide(ca), sb = this->NamedSide(cb);
    const bool aLeft = (sa != 0 && sb != 0 && sa != sb)
      ? sa < 0
      : Along(this->P[ca.back()] - this->P[cb.back()], left) >= 0.0;
    out[0] = aLeft ? ca : cb;
    out[1] = aLeft ? cb : ca;
  }

  // The body's left for unnamed legs: toes point forward, so left = up x forward; without toes
  // glTF's +X.
  Vec3 LeftFromToes(int a, int b) const
  {
    Vec3 forward(0.0);
    for (int leg : { a, b })
    {
      const std::vector<int> roles = this->LimbRoles(this->MainChain(leg), false);
      if (roles[3] >= 0 && roles[4] >= 0)
      {
        forward += this->P[roles[4]] - this->P[roles[3]];
      }
    }
    forward -= Along(forward, this->Up) * this->Up;
    if (Length(forward) <= 0.0)
    {
      return Vec3(1.0, 0.0, 0.0);
    }
    return glm::cross(this->Up, forward / Length(forward));
  }

  std::string Find()
  {
    const Skeleton& s = *this->S;
    int root = -1;
    for (std::size_t j = 0; j < s.size(); ++j)
    {
      if (s.Parents[j] < 0 && (root < 0 || this->Size[j] > this->Size[root]))
      {
        root = static_cast<int>(j);
      }
    }
    // Hips: the first joint with three or more branches, going down the largest subtree.
    int c = root;
    while (c >= 0 && this->Children[c].size() < 3)
    {
      int next = -1;
      for (int k : this->Children[c])
      {
        if (next < 0 || this->Size[k] > this->Size[next])
        {
          next = k;
        }
      }
      c = next;
    }
    if (c < 0)
    {
      return "no hips (no joint with a spine and two legs below it)";
    }
    this->Hips = c;
    // Spine: the largest branch; the chest: its first joint with two or more branches.
    int spineRoot = -1;
    for (int k : this->Children[this->Hips])
    {
      if (spineRoot < 0 || this->Size[k] > this->Size[spineRoot])
      {
        spineRoot = k;
      }
    }
    std::vector<int> spine;
    for (c = spineRoot; c >= 0 && this->Children[c].size() < 2;)
    {
      spine.push_back(c);
      c = this->Children[c].empty() ? -1 : this->Children[c][0];
    }
    if (c < 0)
    {
      return "no chest (the spine does not branch into arms and a neck)";
    }
    this->Chest = c;
    this->Spine = spine;
    // Legs: the two other branches of the hips reaching lowest.
    std::vector<std::pair<double, int>> legs;
    for (int k : this->Children[this->Hips])
    {
      if (k != spineRoot)
      {
        double lo, hi;
        this->Extent(k, this->P[this->Hips], this->Up, lo, hi);
        legs.emplace_back(lo, k);
      }
    }
    std::sort(legs.begin(), legs.end());
    if (legs.size() < 2 || legs[1].first >= 0.0)
    {
      return "no legs (fewer than two branches of the hips reach below them)";
    }
    this->AssignSides(legs[0].second,
      legs[1].second,
      this->LeftFromToes(legs[0].second, legs[1].second),
      this->Legs);
    this->HipHeight = -legs[0].first;
    // Neck: the chest's branch reaching farthest up; arms: the two longest others.
    int neck = -1;
    double neckTop = -std::numeric_limits<double>::infinity();
    for (int k : this->Children[this->Chest])
    {
      double lo, hi;
      this->Extent(k, this->P[this->Chest], this->Up, lo, hi);
      if (hi > neckTop)
      {
        neckTop = hi;
        neck = k;
      }
    }
    this->Neck = this->UpToBranch(this->MainChain(neck));
    // Facing: left (from the right leg to the left) crossed with up (glTF: +X left, +Y up,
    // facing +Z).
    // (The upper legs: a BVH's hip joints often sit at the hips' own position.)
    const int leftUpper = this->LimbRoles(this->Legs[0], false)[1];
    const int rightUpper = this->LimbRoles(this->Legs[1], false)[1];
    const Vec3 left =
      leftUpper >= 0 && rightUpper >= 0 ? this->P[leftUpper] - this->P[rightUpper] : Vec3(0.0);
    const Vec3 f = glm::cross(left - Along(left, this->Up) * this->Up, this->Up);
    if (Length(f) > 0.0)
    {
      this->Forward = f / Length(f);
    }
    std::vector<std::pair<double, int>> arms;
    for (int k : this->Children[this->Chest])
    {
      if (k != neck)
      {
        const std::vector<int> chain = this->MainChain(k);
        arms.emplace_back(-Length(this->P[chain.back()] - this->P[this->Chest]), k);
      }
    }
    std::sort(arms.begin(), arms.end());
    if (arms.size() >= 2)
    {
      this->AssignSides(arms[0].second,
        arms[1].second,
        Length(this->Forward) > 0.0 ? glm::cross(this->Up, this->Forward) : Vec3(1.0, 0.0, 0.0),
        this->Arms);
    }
    return "";
  }

  double Bone(int a, int b) const { return Length(this->P[b] - this->P[a]); }

  /// A joint at its parent's position (a zero-length bone).
  bool Still(int j) const
  {
    const int parent = this->S->Parents[j];
    return parent >= 0 && this->Bone(parent, j) <= 1e-9 * (1.0 + this->HipHeight);
  }

  // A chain up to its first joint (after the first two) that branches: a hand and its
  // fingers, a head and its eyes.
  std::vector<int> UpToBranch(std::vector<int> chain) const
  {
    for (std::size_t i = 2; i < chain.size(); ++i)
    {
      if (this->Children[chain[i]].size() >= 2)
      {
        chain.resize(i + 1);
        break;
      }
    }
    return chain;
  }

  // Roles of a limb's main chain: {clavicle, upper, lower, end, toe}, -1 where absent.
  // Arms end at the first joint that branches (the hand and its fingers) or at the chain's
  // end; legs at the pair of consecutive bones with the largest total length.
  std::vector<int> LimbRoles(const std::vector<int>& chain, bool arm) const
  {
    std::vector<int> roles(5, -1);
    const int n = static_cast<int>(chain.size());
    if (n < 2)
    {
      return roles;
    }
    int upper = 0;
    if (arm)
    {
      upper = std::max(0, static_cast<int>(this->UpToBranch(chain).size()) - 3);
    }
    else if (n >= 3)
    {
      double best = -1.0;
      for (int i = 0; i + 2 < n; ++i)
      {
        const double total =
          this->Bone(chain[i], chain[i + 1]) + this->Bone(chain[i + 1], chain[i + 2]);
        if (total > best * (1.0 + 1e-9))
        {
          best = total;
          upper = i;
        }
      }
    }
    roles[0] = upper >= 1 ? chain[upper - 1] : -1;
    for (int r = 1; r < 5; ++r)
    {
      const int i = upper + r - 1;
      roles[r] = i < n && (r < 4 || !arm) ? chain[i] : -1;
    }
    return roles;
  }

  // Fraction of the way from `from` to `to` (projected on the line between them: a
  // quadruped's spine is level).
  double Fraction(int j, int from, int to) const
  {
    const Vec3 d = this->P[to] - this->P[from];
    const double total = Along(d, d);
    return total > 0.0 ? Along(this->P[j] - this->P[from], d) / total : 0.0;
  }
};

void Add(JointMap& out, int source, int target, const std::string& reason)
{
  if (source < 0 || target < 0)
  {
    return;
  }
  for (const JointMapPair& p : out.Pairs)
  {
    if (p.Target == target)
    {
      return;
    }
  }
  out.Pairs.push_back({ source, target, reason });
}

// Maps the target joints of `t` to those of `s` by their fractions, in order, each source joint
// used once; a joint at its parent's position pairs with another such joint before any other.
void MapByFraction(const Body& src,
  const Body& tgt,
  const std::vector<int>& s,
  const std::vector<double>& fs,
  const std::vector<int>& t,
  const std::vector<double>& ft,
  const std::string& reason,
  JointMap& out)
{
  int last = -1;
  for (std::size_t i = 0; i < t.size(); ++i)
  {
    int best = -1;
    double bestCost = std::numeric_limits<double>::infinity();
    const bool targetStill = tgt.Still(t[i]);
    for (int k = last + 1; k < static_cast<int>(s.size()); ++k)
    {
      const double cost = std::abs(fs[k] - ft[i]) + (src.Still(s[k]) != targetStill ? 1.0 : 0.0);
      if (cost < bestCost)
      {
        bestCost = cost;
        best = k;
      }
    }
    if (best < 0)
    {
      break;
    }
    Add(out, s[best], t[i], reason);
    last = best;
  }
}

void MapStructure(const Body& src, const Body& tgt, JointMap& out)
{
  Add(out, src.Hips, tgt.Hips, "hips");
  {
    std::vector<double> fs, ft;
    for (int j : src.Spine)
    {
      fs.push_back(src.Fraction(j, src.Hips, src.Chest));
    }
    for (int j : tgt.Spine)
    {
      ft.push_back(tgt.Fraction(j, tgt.Hips, tgt.Chest));
    }
    MapByFraction(src, tgt, src.Spine, fs, tgt.Spine, ft, "spine", out);
  }
  Add(out, src.Chest, tgt.Chest, "chest");
  if (!src.Neck.empty() && !tgt.Neck.empty())
  {
    Add(out, src.Neck.front(), tgt.Neck.front(), "neck");
    if (tgt.Neck.size() > 1 && src.Neck.size() > 1)
    {
      Add(out, src.Neck.back(), tgt.Neck.back(), "head");
      const std::vector<int> si(src.Neck.begin() + 1, src.Neck.end() - 1);
      const std::vector<int> ti(tgt.Neck.begin() + 1, tgt.Neck.end() - 1);
      std::vector<double> fs, ft;
      for (int j : si)
      {
        fs.push_back(src.Fraction(j, src.Neck.front(), src.Neck.back()));
      }
      for (int j : ti)
      {
        ft.push_back(tgt.Fraction(j, tgt.Neck.front(), tgt.Neck.back()));
      }
      MapByFraction(src, tgt, si, fs, ti, ft, "neck", out);
    }
  }
  static const char* const sides[2] = { "left", "right" };
  static const char* const legRoles[5] = { "hip joint", "upper", "lower", "foot", "toe" };
  static const char* const armRoles[5] = { "clavicle", "upper", "lower", "hand", "" };
  for (int side = 0; side < 2; ++side)
  {
    for (int arm = 0; arm < 2; ++arm)
    {
      const std::vector<int>& sc = arm ? src.Arms[side] : src.Legs[side];
      const std::vector<int>& tc = arm ? tgt.Arms[side] : tgt.Legs[side];
      const std::vector<int> sr = src.LimbRoles(sc, arm != 0);
      const std::vector<int> tr = tgt.LimbRoles(tc, arm != 0);
      for (int r = 0; r < 5; ++r)
      {
        Add(out,
          sr[r],
          tr[r],
          std::string(sides[side]) + (arm ? " arm " : " leg ") + (arm ? armRoles[r] : legRoles[r]));
      }
    }
  }
  std::sort(out.Pairs.begin(),
    out.Pairs.end(),
    [](const JointMapPair& a, const JointMapPair& b) { return a.Target < b.Target; });
}

} // namespace

int JointNameSide(const std::string& name)
{
  int side = 0;
  for (const std::string& t : NameTokens(name))
  {
    if (t == "l" || StartsWith(t, "left"))
    {
      side = -1;
    }
    else if (t == "r" || StartsWith(t, "right"))
    {
      side = 1;
    }
  }
  return side;
}

std::string FindJointMap(const Skeleton& source, const Skeleton& target, JointMap& out)
{
  out = JointMap{};
  Body src, tgt;
  src.Build(source);
  tgt.Build(target);
  const std::string srcError = src.Find();
  const std::string tgtError = tgt.Find();
  if (srcError.empty() && tgtError.empty())
  {
    out.SourceHipHeight = src.HipHeight;
    out.TargetHipHeight = tgt.HipHeight;
    out.SourceHips = src.Hips;
    out.TargetHips = tgt.Hips;
    if (Length(src.Forward) > 0.0 && Length(tgt.Forward) > 0.0)
    {
      const double sin = Along(glm::cross(src.Forward, tgt.Forward), tgt.Up);
      const double cos = Along(src.Forward, tgt.Forward);
      out.FacingYawDegrees = std::atan2(sin, cos) * 180.0 / M_PI;
    }
  }

  // Way 1: the same names.
  std::vector<std::string> sourceNames(source.size());
  for (std::size_t j = 0; j < source.size(); ++j)
  {
    sourceNames[j] = CanonicalJointName(source.Names[j]);
  }
  std::size_t candidates = 0;
  std::vector<JointMapPair> byName;
  for (std::size_t t = 0; t < target.size(); ++t)
  {
    if (tgt.Children[t].empty() && Body::IsEndMarker(target.Names[t]))
    {
      continue;
    }
    ++candidates;
    const std::string name = CanonicalJointName(target.Names[t]);
    for (std::size_t s = 0; s < source.size(); ++s)
    {
      if (sourceNames[s] == name)
      {
        byName.push_back({ static_cast<int>(s), static_cast<int>(t), "name" });
        break;
      }
    }
  }
  if (candidates > 0 && byName.size() * 5 >= candidates * 4)
  {
    out.Pairs = byName;
    out.ByName = true;
    return "";
  }

  // Way 2: the body structure.
  if (!srcError.empty())
  {
    return "source skeleton: " + srcError;
  }
  if (!tgtError.empty())
  {
    return "target skeleton: " + tgtError;
  }
  MapStructure(src, tgt, out);
  return out.Pairs.empty() ? "no joint of the source matches a joint of the target" : "";
}

} // namespace armature
