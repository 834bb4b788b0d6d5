// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "CCDSolver.h"

#include "TwoBoneSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armature
{

using namespace ik_detail;

void CCDSolver::Reserve(int numJoints, int maxGoals)
{
  numJoints = numJoints > 0 ? numJoints : 0;
  maxGoals = maxGoals > 0 ? maxGoals : 0;
  if (static_cast<int>(this->JointNode.size()) < numJoints)
  {
    this->JointNode.resize(numJoints, -1);
    this->Nodes.resize(numJoints);
  }
  const std::size_t entries = static_cast<std::size_t>(numJoints) * maxGoals;
  if (this->ChainNodes.size() < entries)
  {
    this->ChainNodes.resize(entries);
    this->ChainTargets.resize(entries);
  }
  if (static_cast<int>(this->Chains.size()) < maxGoals)
  {
    this->Chains.resize(maxGoals);
  }
}

// Gathers the chains and decomposes their joints. Returns nullptr, or why not (workspace
// reset) when a matrix does not decompose or a frame is unusable.
const char* CCDSolver::Build()
{
  const int numGoals = static_cast<int>(this->Goals.size());
  const Span<const int> parents = this->Skeleton.Parents;
  int entries = 0;
  for (int gi = 0; gi < numGoals; ++gi)
  {
    const IKGoal& g = this->Goals[gi];
    int length = 0;
    CheckPath(parents, g.Root, g.Effector, length);
    Chain& c = this->Chains[gi];
    c.Begin = entries;
    c.Count = length;
    c.EndT = Vec3(this->Skeleton.PoseLocal[g.Effector][3]);
    if (!IsFinite(c.EndT))
    {
      this->Unbuild();
      return "an effector translation is not finite";
    }
    int slot = entries + length - 1;
    for (int j = parents[g.Effector];; j = parents[j], --slot)
    {
      int node = this->JointNode[j];
      if (node < 0)
      {
        node = this->NodeCount++;
        this->JointNode[j] = node;
        Node& nd = this->Nodes[node];
        nd.Joint = j;
        nd.Users = 0;
        nd.Dirty = false;
        nd.Limit = LimitOf(this->Limits, j);
        if (!Decompose(this->Skeleton.PoseLocal[j], nd.LocalTRS))
        {
          this->Unbuild();
          return "a chain pose matrix does not decompose into T * R * S";
        }
        if (nd.Limit)
        {
          TRS rest;
          if (!Decompose(this->Skeleton.RestLocal[j], rest))
          {
            this->Unbuild();
            return "a limited joint's rest matrix does not decompose into T * R * S";
          }
          nd.Rest = rest.R;
          nd.HingeAxis = rest.R * glm::normalize(nd.Limit->Axis);
        }
      }
      ++this->Nodes[node].Users;
      this->ChainNodes[slot] = node;
      if (j == g.Root)
      {
        break;
      }
    }
    entries += length;
  }
  for (int gi = 0; gi < numGoals; ++gi)
  {
    Chain& c = this->Chains[gi];
    c.Tail = this->AnalyticFinish && this->Settings.MaxStepAngle == 0.0 && c.Count >= 2 &&
      this->Nodes[this->ChainNodes[c.Begin + c.Count - 1]].Users == 1 &&
      this->Nodes[this->ChainNodes[c.Begin + c.Count - 2]].Users == 1;
    c.Reach = c.Tail && !this->Nodes[this->ChainNodes[c.Begin + c.Count - 1]].Limit &&
      !this->Nodes[this->ChainNodes[c.Begin + c.Count - 2]].Limit;
    Mat4 frame;
    if (!ParentWorld(this->Skeleton, this->Goals[gi].Root, frame) || !IsUsableFrame(frame))
    {
      this->Unbuild();
      return "the world transform above a chain root is not finite and invertible";
    }
  }
  return nullptr;
}

// The effector in the chain root's parent frame, from the current node rotations.
Vec3 CCDSolver::ForwardEnd(const Chain& c) const
{
  Vec3 e = c.EndT;
  for (int i = c.Count - 1; i >= 0; --i)
  {
    e = ToParent(this->Nodes[this->ChainNodes[c.Begin + i]].LocalTRS, e);
  }
  return e;
}

namespace
{
/// The smallest rotation about o that brings the point b to a distance from t within
/// [dMin, dMax] (law of cosines in the plane of o, b, t); identity when it already is, the
/// nearest achievable distance when it cannot be.
Quat ReachRotation(const Vec3& o, const Vec3& b, const Vec3& t, double dMin, double dMax)
{
  const Vec3 v = b - o;
  const Vec3 w = t - o;
  const double r = glm::length(v);
  const double d = glm::length(w);
  if (!(r > 1e-300) || !(d > 1e-300))
  {
    return Quat(1.0, 0.0, 0.0, 0.0);
  }
  const double c0 = glm::dot(v, w) / (r * d);
  const double cFar = (r * r + d * d - dMax * dMax) / (2.0 * r * d);  // cos psi at dMax
  const double cNear = (r * r + d * d - dMin * dMin) / (2.0 * r * d); // cos psi at dMin
  double c;
  if (c0 < cFar)
  {
    c = std::min(cFar, 1.0);
  }
  else if (c0 > cNear)
  {
    c = std::max(cNear, -1.0);
  }
  else
  {
    return Quat(1.0, 0.0, 0.0, 0.0);
  }
  // Turning v about v x w by a positive angle moves it toward w.
  Vec3 axis = glm::cross(v, w);
  const double an = glm::length(axis);
  const double angle = std::atan2(an, glm::dot(v, w)) - std::acos(c);
  axis = an > 1e-12 * r * d ? axis / an : AnyPerpendicular(v);
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis.x * s, axis.y * s, axis.z * s);
}

double MeanScale(const Vec3& s)
{
  return (std::abs(s.x) + std::abs(s.y) + std::abs(s.z)) / 3.0;
}
} // namespace

// Turns joint nd by q (damped, limited) and marks it for write-back.
void CCDSolver::Turn(Node& nd, const Quat& q) const
{
  const double maxStep = this->Settings.MaxStepAngle;
  const Quat step =
    maxStep > 0.0 ? ClampRotationAngle(q, std::cos(0.5 * maxStep), std::sin(0.5 * maxStep)) : q;
  nd.LocalTRS.R = glm::normalize(step * nd.LocalTRS.R);
  if (nd.Limit)
  {
    nd.LocalTRS.R = ApplyLimit(*nd.Limit, nd.Rest, nd.LocalTRS.R);
  }
  nd.Dirty = true;
}

Vec3 CCDSolver::SolveTail(const Chain& c, const Vec3& target)
{
  Node& upper = this->Nodes[this->ChainNodes[c.Begin + c.Count - 2]];
  Node& middle = this->Nodes[this->ChainNodes[c.Begin + c.Count - 1]];
  TwoBoneProblem p;
  p.Upper = upper.LocalTRS;
  p.Middle = middle.LocalTRS;
  p.EndT = c.EndT;
  p.Target = target;
  p.UpperLimit = upper.Limit;
  p.UpperRest = upper.Rest;
  p.MiddleLimit = middle.Limit;
  p.MiddleRest = middle.Rest;
  const Vec3 e = SolveTwoBone(p);
  upper.LocalTRS.R = p.Upper.R;
  middle.LocalTRS.R = p.Middle.R;
  upper.Dirty = middle.Dirty = true;
  return e;
}

// One iteration over a chain; targetInFrame is the target in the root's parent frame.
// Returns the effector in that frame afterwards.
Vec3 CCDSolver::Sweep(const Chain& c, const Vec3& targetInFrame, bool reach)
{
  const int* chain = this->ChainNodes.data() + c.Begin;
  Vec3* targets = this->ChainTargets.data() + c.Begin;
  Node* nodes = this->Nodes.data();
  const int k = c.Count;

  // Downward: the target in every joint's parent frame (valid until that joint's parent
  // turns, which the upward sweep does only afterwards).
  Vec3 t = targetInFrame;
  for (int i = 0; i < k; ++i)
  {
    targets[i] = t;
    t = FromParent(nodes[chain[i]].LocalTRS, t);
  }

  if (reach)
  {
    // Reach mode: the joints above the analytic pair move the pair's base b (the upper
    // joint's origin) until the target is within the pair's reach [|l_u - l_f|, l_u + l_f]
    // from b; then the pair lands the effector on the target exactly.
    const Node& upper = nodes[chain[k - 2]];
    const Node& middle = nodes[chain[k - 1]];
    const double lu = glm::length(upper.LocalTRS.S * middle.LocalTRS.T);
    const double lf =
      glm::length(upper.LocalTRS.S * (middle.LocalTRS.R * (middle.LocalTRS.S * c.EndT)));
    const double dMax = lu + lf;
    const double dMin = std::abs(lu - lf);
    Vec3 b = upper.LocalTRS.T; // in the frame of chain[k - 3]
    double scale = 1.0;        // lengths in the pair's frame -> the visited joint's parent frame
    for (int i = k - 3; i >= 0; --i)
    {
      Node& nd = nodes[chain[i]];
      scale *= MeanScale(nd.LocalTRS.S);
      this->Turn(nd,
        ReachRotation(
          nd.LocalTRS.T, ToParent(nd.LocalTRS, b), targets[i], dMin * scale, dMax * scale));
      b = ToParent(nd.LocalTRS, b);
    }
    // The target in the pair's frame after those turns, the analytic pair, and the
    // effector back up to the root's parent frame.
    t = targetInFrame;
    for (int i = 0; i < k - 2; ++i)
    {
      t = FromParent(nodes[chain[i]].LocalTRS, t);
    }
    Vec3 e = this->SolveTail(c, t);
    for (int i = k - 3; i >= 0; --i)
    {
      e = ToParent(nodes[chain[i]].LocalTRS, e);
    }
    return e;
  }

  // Classic CCD from the effector's parent up, optionally after the analytic pair.
  Vec3 e = c.EndT; // the effector in the frame of the joint being visited
  int i = k - 1;
  if (c.Tail)
  {
    e = this->SolveTail(c, targets[k - 2]);
    i -= 2;
  }
  for (; i >= 0; --i)
  {
    Node& nd = nodes[chain[i]];
    const Vec3 toEnd = nd.LocalTRS.R * (nd.LocalTRS.S * e);
    const Vec3 toTarget = targets[i] - nd.LocalTRS.T;
    this->Turn(nd,
      (nd.Limit && nd.Limit->Kind == JointLimit::Hinge)
        ? HingeRotation(nd.HingeAxis, toEnd, toTarget)
        : MinimalRotation(toEnd, toTarget));
    e = ToParent(nd.LocalTRS, e);
  }
  return e;
}

void CCDSolver::WriteBack(const Chain& c)
{
  for (int i = 0; i < c.Count; ++i)
  {
    Node& nd = this->Nodes[this->ChainNodes[c.Begin + i]];
    if (nd.Dirty)
    {
      this->Skeleton.PoseLocal[nd.Joint] = ComposeTRS(nd.LocalTRS.T, nd.LocalTRS.R, nd.LocalTRS.S);
      nd.Dirty = false;
    }
  }
}

bool CCDSolver::Run()
{
  if (!this->Begin())
  {
    return false;
  }
  const int numGoals = static_cast<int>(this->Goals.size());
  const IKSettings& settings = this->Settings;

  // Start inside the limits, whatever the incoming pose.
  for (int i = 0; i < this->NodeCount; ++i)
  {
    Node& nd = this->Nodes[i];
    if (nd.Limit)
    {
      nd.LocalTRS.R = ApplyLimit(*nd.Limit, nd.Rest, nd.LocalTRS.R);
      nd.Dirty = true;
    }
  }

  // Reach mode until an iteration fails to improve (it then cannot: e.g. scale makes the
  // reach estimate inexact); classic CCD, with the analytic pair, from then on.
  bool reach = true;
  int iterations = 0;
  if (numGoals == 1)
  {
    // One chain: its frame F is fixed, so the distance is tracked in F without FK.
    const Chain& c = this->Chains[0];
    const IKGoal& g = this->Goals[0];
    Mat4 frame;
    ParentWorld(this->Skeleton, g.Root, frame);
    const glm::dmat3 linear(frame);
    const Vec3 target = TransformPoint(AffineInverse(frame), g.Target);
    double distance = glm::length(linear * (this->ForwardEnd(c) - target));
    while (iterations < settings.MaxIterations && distance > settings.Tolerance)
    {
      const bool useReach = reach && c.Reach;
      const double before = distance;
      distance = glm::length(linear * (this->Sweep(c, target, useReach) - target));
      ++iterations;
      if (useReach && !(distance < before * (1.0 - 1e-9)))
      {
        reach = false;
      }
    }
    this->WriteBack(c);
  }
  else if (numGoals > 1)
  {
    for (int gi = 0; gi < numGoals; ++gi)
    {
      this->WriteBack(this->Chains[gi]);
    }
    double before = std::numeric_limits<double>::infinity();
    for (;;)
    {
      double worst = 0.0;
      for (int gi = 0; gi < numGoals; ++gi)
      {
        worst = std::max(worst, EffectorDistance(this->Skeleton, this->Goals[gi]));
      }
      if (worst <= settings.Tolerance || iterations >= settings.MaxIterations)
      {
        break;
      }
      if (iterations > 0 && !(worst < before * (1.0 - 1e-9)))
      {
        reach = false;
      }
      before = worst;
      for (int gi = 0; gi < numGoals; ++gi)
      {
        const IKGoal& g = this->Goals[gi];
        const Chain& c = this->Chains[gi];
        Mat4 frame;
        ParentWorld(this->Skeleton, g.Root, frame);
        this->Sweep(c, TransformPoint(AffineInverse(frame), g.Target), reach && c.Reach);
        this->WriteBack(c);
      }
      ++iterations;
    }
  }

  this->ApplyPoles();
  // Honest result: fresh FK of what was written.
  double worst = 0.0;
  for (int gi = 0; gi < numGoals; ++gi)
  {
    worst = std::max(worst, EffectorDistance(this->Skeleton, this->Goals[gi]));
  }
  this->Unbuild();
  this->Result.Iterations = iterations;
  this->Result.Distance = worst;
  this->Result.Reached = worst <= settings.Tolerance;
  return true;
}

} // namespace armature
