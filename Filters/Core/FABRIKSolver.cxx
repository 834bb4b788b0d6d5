// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "FABRIKSolver.h"

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace armature
{

using namespace ik_detail;

namespace
{
/// v normalized; the normalized fallback when v vanishes; any unit vector when both do.
inline Vec3 Direction(const Vec3& v, const Vec3& fallback)
{
  const double n2 = glm::dot(v, v);
  if (n2 > 1e-280)
  {
    return v * (1.0 / std::sqrt(n2));
  }
  const double f2 = glm::dot(fallback, fallback);
  if (f2 > 1e-280)
  {
    return fallback * (1.0 / std::sqrt(f2));
  }
  return Vec3(1.0, 0.0, 0.0);
}

/// Signed angle of the hinge rotation that takes a to b about the unit axis (their
/// projections onto the plane perpendicular to it).
double HingeAngle(const Vec3& axis, const Vec3& a, const Vec3& b)
{
  const Vec3 ap = a - glm::dot(a, axis) * axis;
  const Vec3 bp = b - glm::dot(b, axis) * axis;
  return std::atan2(glm::dot(axis, glm::cross(ap, bp)), glm::dot(ap, bp));
}

/// How far the hinge angle lies outside [lo, hi] (0 inside).
double Outside(double angle, double lo, double hi)
{
  return std::max({ 0.0, lo - angle, angle - hi });
}
} // namespace

void FABRIKSolver::Reserve(int numJoints, int maxGoals)
{
  numJoints = numJoints > 0 ? numJoints : 0;
  maxGoals = maxGoals > 0 ? maxGoals : 0;
  if (static_cast<int>(this->JointNode.size()) < numJoints)
  {
    this->JointNode.resize(numJoints, -1);
    this->Nodes.resize(numJoints);
    this->Topo.resize(numJoints);
    this->Children.resize(numJoints);
    this->From.resize(numJoints);
    this->To.resize(numJoints);
  }
  if (static_cast<int>(this->GoalNode.size()) < maxGoals)
  {
    this->GoalNode.resize(maxGoals);
  }
}

// The world transform of n's parent frame; scratch holds it when it must be computed.
const Mat4& FABRIKSolver::ParentFrame(const Node& n, Mat4& scratch) const
{
  if (n.Parent < 0)
  {
    return n.Gap;
  }
  const Mat4& w = this->Nodes[n.Parent].World;
  if (n.GapIdentity)
  {
    return w;
  }
  scratch = AffineMultiply(w, n.Gap);
  return scratch;
}

// Gathers the goal tree, decomposes the rotating joints and runs FK over the tree.
// Returns nullptr, or why not (workspace reset).
const char* FABRIKSolver::Build()
{
  const Span<const int> parents = this->Skeleton.Parents;
  const Span<Mat4> pose = this->Skeleton.PoseLocal;
  const int numGoals = static_cast<int>(this->Goals.size());
  const int numJoints = static_cast<int>(parents.size());
  this->NodeCount = 0;
  for (int gi = 0; gi < numGoals; ++gi)
  {
    const IKGoal& g = this->Goals[gi];
    int length = 0;
    CheckPath(parents, g.Root, g.Effector, length);
    int depth = 0;
    for (int j = parents[g.Root]; j >= 0 && depth <= numJoints; j = parents[j])
    {
      ++depth;
    }
    depth += length; // the effector's depth
    for (int j = g.Effector;; j = parents[j], --depth)
    {
      int node = this->JointNode[j];
      if (node < 0)
      {
        node = this->NodeCount++;
        this->JointNode[j] = node;
        Node& nd = this->Nodes[node];
        nd.Joint = j;
        nd.Depth = depth;
        nd.Parent = -1;
        nd.Active = false;
        nd.GapIdentity = false;
        nd.Dirty = false;
        nd.ChildCount = 0;
        nd.TargetCount = 0;
        nd.TargetSum = Vec3(0.0);
        nd.Limit = nullptr;
        nd.ConeOnBone = false;
        nd.Anchor = false;
        nd.Local = pose[j];
      }
      Node& nd = this->Nodes[node];
      if (j == g.Effector)
      {
        nd.TargetSum += g.Target;
        ++nd.TargetCount;
        this->GoalNode[gi] = node;
      }
      if (j == g.Root)
      {
        break;
      }
      nd.Active = true;
    }
  }
  const int count = this->NodeCount;
  int* topo = this->Topo.data();
  for (int i = 0; i < count; ++i)
  {
    topo[i] = numGoals == 1 ? count - 1 - i : i; // one chain was gathered effector first
  }
  if (numGoals > 1)
  {
    std::sort(topo,
      topo + count,
      [this](int a, int b) { return this->Nodes[a].Depth < this->Nodes[b].Depth; });
  }

  // Where each node's parent frame hangs from.
  for (int i = 0; i < count; ++i)
  {
    Node& nd = this->Nodes[i];
    if (!IsFinite(Vec3(nd.Local[3])))
    {
      this->Unbuild();
      return "a chain translation is not finite";
    }
    if (nd.Active)
    {
      nd.Parent = this->JointNode[parents[nd.Joint]];
      nd.GapIdentity = true;
      ++this->Nodes[nd.Parent].ChildCount;
      continue;
    }
    Mat4 gap(1.0);
    int k = parents[nd.Joint];
    for (int steps = 0; k >= 0 && this->JointNode[k] < 0 && steps <= numJoints; ++steps)
    {
      gap = AffineMultiply(pose[k], gap);
      k = parents[k];
    }
    if (!IsUsableFrame(gap))
    {
      this->Unbuild();
      return "the world transform above a chain root is not finite and invertible";
    }
    nd.Gap = gap;
    nd.Parent = k >= 0 ? this->JointNode[k] : -1;
    nd.GapIdentity = k >= 0 && k == parents[nd.Joint];
  }
  int begin = 0;
  for (int i = 0; i < count; ++i)
  {
    Node& nd = this->Nodes[i];
    nd.ChildBegin = begin;
    begin += nd.ChildCount;
    nd.ChildCount = 0;
  }
  bool positional = this->Settings.MaxStepAngle == 0.0;
  for (int t = 0; t < count; ++t)
  {
    const int i = topo[t];
    Node& nd = this->Nodes[i];
    if (nd.Active)
    {
      Node& parent = this->Nodes[nd.Parent];
      this->Children[parent.ChildBegin + parent.ChildCount++] = i;
    }
    else if (nd.Parent >= 0)
    {
      positional = false; // hangs below a joint another chain moves
    }
    if (nd.Parent >= 0)
    {
      this->Nodes[nd.Parent].Anchor = true;
    }
  }
  for (int i = 0; i < count; ++i)
  {
    Node& nd = this->Nodes[i];
    if (nd.ChildCount == 0)
    {
      continue;
    }
    if (nd.ChildCount > 1)
    {
      positional = false;
    }
    if (!IsTRS(nd.Local))
    {
      this->Unbuild();
      return "a chain pose matrix does not decompose into T * R * S";
    }
    nd.Limit = LimitOf(this->Limits, nd.Joint);
    if (nd.Limit)
    {
      TRS rest;
      if (!Decompose(nd.Local, nd.LocalTRS) || !Decompose(this->Skeleton.RestLocal[nd.Joint], rest))
      {
        this->Unbuild();
        return "a limited joint's rest matrix does not decompose into T * R * S";
      }
      nd.Rest = rest.R;
      nd.HingeAxis = rest.R * glm::normalize(nd.Limit->Axis);
      if (nd.Limit->Kind == JointLimit::Cone && nd.ChildCount == 1)
      {
        // The cone bounds this bone's direction when its axis is the bone at rest.
        const Node& child = this->Nodes[this->Children[nd.ChildBegin]];
        const Vec3 bone = rest.R * (rest.S * Vec3(child.Local[3]));
        const double length = glm::length(bone);
        nd.ConeOnBone = length > 0.0 && glm::dot(bone, nd.HingeAxis) > (1.0 - 1e-9) * length;
      }
      // Start inside the limits, whatever the incoming pose.
      nd.LocalTRS.R = ApplyLimit(*nd.Limit, nd.Rest, nd.LocalTRS.R);
      nd.Local = ComposeTRS(nd.LocalTRS.T, nd.LocalTRS.R, nd.LocalTRS.S);
      nd.Dirty = true;
      positional = false;
    }
  }
  this->Positional = positional;

  // FK over the tree; bone lengths.
  for (int t = 0; t < count; ++t)
  {
    Node& nd = this->Nodes[topo[t]];
    Mat4 scratch;
    const Mat4& frame = this->ParentFrame(nd, scratch);
    if (nd.Anchor)
    {
      nd.World = AffineMultiply(frame, nd.Local);
      nd.Position = Vec3(nd.World[3]);
    }
    else
    {
      nd.Position = TransformPoint(frame, Vec3(nd.Local[3]));
    }
    nd.Length = nd.Active ? glm::length(nd.Position - this->Nodes[nd.Parent].Position) : 0.0;
  }
  return nullptr;
}

// One backward and one forward pass over the tree.
void FABRIKSolver::Passes()
{
  Node* nodes = this->Nodes.data();
  const int* topo = this->Topo.data();
  const int count = this->NodeCount;
  for (int t = 0; t < count; ++t)
  {
    Node& nd = nodes[topo[t]];
    nd.Acc = nd.TargetSum;
    nd.Count = nd.TargetCount;
  }
  // Backward: children first; a sub-base averages what its branches (and target) propose.
  for (int t = count - 1; t >= 0; --t)
  {
    Node& nd = nodes[topo[t]];
    nd.BackwardPosition =
      nd.Count > 0.0 ? (nd.Count == 1.0 ? nd.Acc : nd.Acc / nd.Count) : nd.Position;
    if (nd.Active)
    {
      Node& parent = nodes[nd.Parent];
      parent.Acc += nd.BackwardPosition +
        nd.Length * Direction(parent.Position - nd.BackwardPosition, parent.Position - nd.Position);
      parent.Count += 1.0;
    }
  }
  // Forward: tops stay where their (unmoved) parent frames put them.
  this->Forward();
}

// Turns the rotating joints toward the solved Positions (parents first), applies damping and
// limits, and runs FK: Position becomes the true pose.
void FABRIKSolver::Rigidify(bool damp)
{
  Node* nodes = this->Nodes.data();
  const int* topo = this->Topo.data();
  const int count = this->NodeCount;
  const double maxStep = this->Settings.MaxStepAngle;
  const bool clampStep = damp && maxStep > 0.0;
  const double cosHalf = std::cos(0.5 * maxStep);
  const double sinHalf = std::sin(0.5 * maxStep);
  for (int t = 0; t < count; ++t)
  {
    Node& nd = nodes[topo[t]];
    Mat4 scratch;
    const Mat4& frame = this->ParentFrame(nd, scratch);
    const Vec3 origin = TransformPoint(frame, Vec3(nd.Local[3]));
    if (nd.ChildCount == 1 && !nd.Limit && !clampStep &&
      !this->DrivesHinge(nodes[this->Children[nd.ChildBegin]]))
    {
      // The common case, kept short (it is a dependency chain down the tree): the target
      // direction in the parent frame only needs the adjugate of the frame, and the
      // rotation is built as a matrix.
      const Node& child = nodes[this->Children[nd.ChildBegin]];
      const glm::dmat3 linear(nd.Local); // R * S
      const Vec3 c0(frame[0]), c1(frame[1]), c2(frame[2]);
      const Vec3 x01 = glm::cross(c0, c1), x12 = glm::cross(c1, c2), x20 = glm::cross(c2, c0);
      const Vec3 r = child.Position - origin;
      Vec3 to(glm::dot(x12, r), glm::dot(x20, r), glm::dot(x01, r)); // det(M) M^-1 r
      if (glm::dot(c0, x12) < 0.0)
      {
        to = -to;
      }
      const glm::dmat3 turned = MinimalRotationMatrix(linear * Vec3(child.Local[3]), to) * linear;
      nd.Local[0] = glm::dvec4(turned[0], 0.0);
      nd.Local[1] = glm::dvec4(turned[1], 0.0);
      nd.Local[2] = glm::dvec4(turned[2], 0.0);
      nd.Dirty = true;
      nd.World = Mat4(glm::dmat3(frame) * turned); // it has a child: its frame is needed
      nd.World[3] = glm::dvec4(origin, 1.0);
      nd.Position = origin;
      continue;
    }
    else if (nd.ChildCount > 0)
    {
      const glm::dmat3 linear(nd.Local); // R * S
      const glm::dmat3 inv = glm::inverse(glm::dmat3(frame));
      Quat q;
      if (nd.ChildCount == 1)
      {
        const Node& child = nodes[this->Children[nd.ChildBegin]];
        const Vec3 from = linear * Vec3(child.Local[3]);
        const Vec3 to = inv * (child.Position - origin);
        q = (nd.Limit && nd.Limit->Kind == JointLimit::Hinge)
          ? HingeRotation(nd.HingeAxis, from, to)
          : MinimalRotation(from, to);
        if (!(nd.Limit && nd.Limit->Kind == JointLimit::Hinge) && this->DrivesHinge(child))
        {
          q = this->AlignBendPlane(nd, child, linear, inv, to, q);
        }
      }
      else
      {
        for (int c = 0; c < nd.ChildCount; ++c)
        {
          const Node& child = nodes[this->Children[nd.ChildBegin + c]];
          this->From[c] = linear * Vec3(child.Local[3]);
          this->To[c] = inv * (child.Position - origin);
        }
        q = BestFitRotation(
          this->From.data(), this->To.data(), nd.ChildCount, Quat(1.0, 0.0, 0.0, 0.0));
      }
      if (clampStep)
      {
        q = ClampRotationAngle(q, cosHalf, sinHalf);
      }
      if (nd.Limit)
      {
        nd.LocalTRS.R = ApplyLimit(*nd.Limit, nd.Rest, glm::normalize(q * nd.LocalTRS.R));
        nd.Local = ComposeTRS(nd.LocalTRS.T, nd.LocalTRS.R, nd.LocalTRS.S);
      }
      else
      {
        // T * (q R) * S without re-decomposing: only the rotation changes.
        const glm::dmat3 turned = glm::mat3_cast(q) * linear;
        nd.Local[0] = glm::dvec4(turned[0], 0.0);
        nd.Local[1] = glm::dvec4(turned[1], 0.0);
        nd.Local[2] = glm::dvec4(turned[2], 0.0);
      }
      nd.Dirty = true;
    }
    if (nd.Anchor)
    {
      nd.World = AffineMultiply(frame, nd.Local);
    }
    nd.Position = origin;
  }
}

// The unit bone direction nearest to `direction` that `joint`'s cone limit allows (the cone
// about its rest axis, placed by its current parent frame). Orientational constraints in the
// passes (Aristidou and Lasenby, section 5): without them the passes solve positions the
// limits later undo, and the solver stalls at the cone's edge.
Vec3 FABRIKSolver::IntoCone(const Node& joint, const Vec3& direction) const
{
  Mat4 scratch;
  const Vec3 axis =
    Direction(glm::dmat3(this->ParentFrame(joint, scratch)) * joint.HingeAxis, direction);
  const double half = joint.Limit->ConeHalfAngle;
  const double c = glm::dot(direction, axis);
  if (c >= std::cos(half))
  {
    return direction;
  }
  Vec3 side = direction - c * axis;
  const double n = glm::length(side);
  // Straight against the axis: any side will do.
  side = n > 1e-12
    ? side / n
    : Direction(glm::cross(axis, Vec3(0.0, 0.0, 1.0)), glm::cross(axis, Vec3(1.0, 0.0, 0.0)));
  return std::cos(half) * axis + std::sin(half) * side;
}

// Whether `child` is a hinge-limited chain joint with one chain child: its parent must then
// also twist to put the hinge's plane through the solved positions (see AlignBendPlane).
bool FABRIKSolver::DrivesHinge(const Node& child) const
{
  return child.Limit && child.Limit->Kind == JointLimit::Hinge && child.ChildCount == 1;
}

// The rotation q (in the parent frame of the joint above the hinge `child`; `linear` its
// R * S, `inv` the inverse of its parent frame's linear part, `to` its solved bone direction)
// takes its bone onto the solved direction by the smallest rotation, which never twists the
// bone: a hinge below it could then only bend in its starting plane, and FABRIK's positions
// (solved freely) would be out of its reach. So q is followed by the twist about `to` that
// brings the hinge axis perpendicular to the solved bend plane (bone, child bone), with the
// sign that keeps the hinge angle it then needs, and the joint's own cone and twist, inside
// (or nearest) their limits.
Quat FABRIKSolver::AlignBendPlane(const Node& joint,
  const Node& child,
  const glm::dmat3& linear,
  const glm::dmat3& inv,
  const Vec3& to,
  Quat q) const
{
  const Node& grandchild = this->Nodes[this->Children[child.ChildBegin]];
  const Vec3 next =
    inv * (grandchild.Position - child.Position); // solved direction of the child's bone
  const Vec3 d = Direction(to, to);
  Vec3 normal = glm::cross(d, next);
  const double n = glm::length(normal);
  if (!(n > 1e-9 * glm::length(next)))
  {
    return q; // straight: every plane contains it
  }
  normal /= n;
  const Vec3 axis = Direction(q * (linear * child.HingeAxis), Vec3(0.0));
  // The child bone's current direction, carried by q; the child's current hinge angle.
  const glm::dmat3 childLinear(child.Local);
  const Vec3 bone = q * (linear * (childLinear * Vec3(grandchild.Local[3])));
  const Quat relative = glm::inverse(child.Rest) * child.LocalTRS.R;
  const double angle = TwistAngle(relative, glm::normalize(child.Limit->Axis));
  Quat best = q;
  double bestCost = 0.0;
  bool found = false;
  for (const double sign : { 1.0, -1.0 })
  {
    const Quat twist = HingeRotation(d, axis, sign * normal);
    const Vec3 a = twist * axis;
    double needed = angle + HingeAngle(a, twist * bone, next);
    needed = std::remainder(needed, 2.0 * 3.14159265358979323846);
    double cost = Outside(needed, child.Limit->MinAngle, child.Limit->MaxAngle);
    if (joint.Limit && joint.Limit->Kind == JointLimit::Cone)
    {
      // What the joint's own cone and twist limits would take back.
      const Quat rel = glm::inverse(joint.Rest) * glm::normalize(twist * q * joint.LocalTRS.R);
      const Vec3 coneAxis = glm::normalize(joint.Limit->Axis);
      cost += Outside(TwistAngle(rel, coneAxis), joint.Limit->TwistMin, joint.Limit->TwistMax) +
        std::max(0.0, SwingAngle(rel, coneAxis) - joint.Limit->ConeHalfAngle);
    }
    // Ties (both inside): the smaller twist.
    const double tieBreak = 1e-3 * (1.0 - std::abs(twist.w));
    if (!found || cost + tieBreak < bestCost)
    {
      best = twist * q;
      bestCost = cost + tieBreak;
      found = true;
    }
  }
  return glm::normalize(best);
}

// Forward pass alone: every active node placed at its bone length from its parent toward
// its BackwardPosition. Restores the bone lengths of any set of backward positions.
void FABRIKSolver::Forward()
{
  Node* nodes = this->Nodes.data();
  const int* topo = this->Topo.data();
  for (int t = 0; t < this->NodeCount; ++t)
  {
    Node& nd = nodes[topo[t]];
    if (nd.Active)
    {
      const Node& parent = nodes[nd.Parent];
      const Vec3& base = parent.Position;
      const Vec3 direction = Direction(nd.BackwardPosition - base, nd.Position - base);
      nd.Position =
        base + nd.Length * (parent.ConeOnBone ? this->IntoCone(parent, direction) : direction);
    }
  }
}

// Extrapolation for the slow regimes of FABRIK (chains nearly straight or folded, where an
// iteration is an alternating projection between nearly tangent spheres and the error
// shrinks by only cos^2 of the joint angle). When two successive iterations moved the
// joints along nearly the same direction, search along that direction: first the Aitken
// step rho / (1 - rho) (rho the ratio of the step sizes; a plain step when rho ~ 1), then
// doubling while the goal distance keeps falling; the best length-restored candidate is
// kept. Returns whether the displacement of this iteration was kept as the next reference.
bool FABRIKSolver::Accelerate(bool haveStep)
{
  Node* nodes = this->Nodes.data();
  const int count = this->NodeCount;
  if (!haveStep)
  {
    for (int i = 0; i < count; ++i)
    {
      nodes[i].Step = nodes[i].Position - nodes[i].Prev;
    }
    return true;
  }
  double dd = 0.0, dp = 0.0, pp = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const Vec3 step = nodes[i].Position - nodes[i].Prev;
    dd += glm::dot(step, step);
    dp += glm::dot(step, nodes[i].Step);
    pp += glm::dot(nodes[i].Step, nodes[i].Step);
  }
  if (!(dd > 0.0) || !(pp > 0.0) || dp < 0.99 * std::sqrt(dd * pp) || dd < 0.04 * pp)
  {
    for (int i = 0; i < count; ++i)
    {
      nodes[i].Step = nodes[i].Position - nodes[i].Prev;
    }
    return true;
  }
  const double rho = std::sqrt(dd / pp);
  double best = this->GoalDistance();
  for (int i = 0; i < count; ++i)
  {
    nodes[i].Base = nodes[i].Position;
    nodes[i].Best = nodes[i].Position;
  }
  double f = rho < 0.95 ? rho / (1.0 - rho) : 1.0;
  for (int trial = 0; trial < 8; ++trial, f *= 2.0)
  {
    for (int i = 0; i < count; ++i)
    {
      nodes[i].BackwardPosition = nodes[i].Base + f * (nodes[i].Base - nodes[i].Prev);
      nodes[i].Position = nodes[i].Base;
    }
    this->Forward();
    const double d = this->GoalDistance();
    if (!(d < best))
    {
      break;
    }
    best = d;
    for (int i = 0; i < count; ++i)
    {
      nodes[i].Best = nodes[i].Position;
    }
  }
  for (int i = 0; i < count; ++i)
  {
    nodes[i].Position = nodes[i].Best;
  }
  return false;
}

// FABRIK cannot bend a straight chain whose line passes through the target: every pass
// keeps the joints on that line. Such a start (single goal) is bent slightly off the line
// first, every bone tilted by about 0.1 rad toward one perpendicular.
bool FABRIKSolver::Unfold()
{
  Node* nodes = this->Nodes.data();
  const int* topo = this->Topo.data();
  const Vec3 top = nodes[topo[0]].Position;
  const Vec3 line = this->Goals[0].Target - top;
  const double lineLength = glm::length(line);
  if (this->NodeCount < 2 || !(lineLength > 0.0))
  {
    return false;
  }
  const Vec3 dir = line / lineLength;
  for (int t = 1; t < this->NodeCount; ++t)
  {
    const Node& nd = nodes[topo[t]];
    const Vec3 bone = nd.Position - nodes[nd.Parent].Position;
    if (glm::length(glm::cross(bone, dir)) > 1e-9 * nd.Length)
    {
      return false; // not collinear: FABRIK bends it as usual
    }
  }
  const Vec3 side = AnyPerpendicular(dir);
  for (int t = 1; t < this->NodeCount; ++t)
  {
    Node& nd = nodes[topo[t]];
    nd.BackwardPosition = nd.Position + (0.1 * t) * nd.Length * side;
  }
  this->Forward();
  return true;
}

double FABRIKSolver::GoalDistance() const
{
  double worst = 0.0;
  for (std::size_t g = 0; g < this->Goals.size(); ++g)
  {
    worst =
      std::max(worst, glm::length(this->Nodes[this->GoalNode[g]].Position - this->Goals[g].Target));
  }
  return worst;
}

bool FABRIKSolver::Run()
{
  if (!this->Begin())
  {
    return false;
  }
  const int numGoals = static_cast<int>(this->Goals.size());
  const IKSettings& settings = this->Settings;
  const bool unfolded = numGoals == 1 && settings.MaxIterations > 0 &&
    this->GoalDistance() > settings.Tolerance && this->Unfold();
  int iterations = 0;
  if (this->Positional)
  {
    bool moved = false;
    if (numGoals == 1 && settings.MaxIterations > 0 && this->NodeCount > 1)
    {
      // Out of reach: the optimum is the straight chain at the target, FABRIK's limit.
      const Node& top = this->Nodes[this->Topo[0]];
      double reach = 0.0;
      for (int t = 1; t < this->NodeCount; ++t)
      {
        reach += this->Nodes[this->Topo[t]].Length;
      }
      const Vec3 toTarget = this->Goals[0].Target - top.Position;
      if (glm::length(toTarget) > reach && this->GoalDistance() > settings.Tolerance)
      {
        const Vec3 dir = Direction(toTarget, toTarget);
        for (int t = 1; t < this->NodeCount; ++t)
        {
          Node& nd = this->Nodes[this->Topo[t]];
          nd.Position = this->Nodes[nd.Parent].Position + nd.Length * dir;
        }
        iterations = 1;
        moved = true;
      }
    }
    bool haveStep = false;
    while (!moved && iterations<settings.MaxIterations&& this->GoalDistance()> settings.Tolerance)
    {
      for (int i = 0; i < this->NodeCount; ++i)
      {
        this->Nodes[i].Prev = this->Nodes[i].Position;
      }
      this->Passes();
      ++iterations;
      haveStep = this->Accelerate(haveStep);
    }
    if (iterations > 0 || unfolded)
    {
      this->Rigidify(false);
    }
  }
  else
  {
    while (iterations<settings.MaxIterations&& this->GoalDistance()> settings.Tolerance)
    {
      this->Passes();
      this->Rigidify(true);
      ++iterations;
    }
  }

  // Position is now FK of the final rotations (Rigidify, or Build when nothing moved).
  double distance = this->GoalDistance();
  const Span<Mat4> pose = this->Skeleton.PoseLocal;
  for (int i = 0; i < this->NodeCount; ++i)
  {
    const Node& nd = this->Nodes[i];
    if (nd.Dirty)
    {
      pose[nd.Joint] = nd.Local;
    }
  }
  if (AnyPole(this->Goals))
  {
    // The twists keep the effectors on their lines up to rounding: measure again.
    this->ApplyPoles();
    distance = 0.0;
    for (const IKGoal& g : this->Goals)
    {
      distance = std::max(distance, EffectorDistance(this->Skeleton, g));
    }
  }
  this->Unbuild();
  this->Result.Iterations = iterations;
  this->Result.Distance = distance;
  this->Result.Reached = distance <= settings.Tolerance;
  return true;
}

} // namespace armature
