// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The part the multi-goal chain solvers (CCDSolver, FABRIKSolver) share: their inputs and
// result, Validate, the start of Run and the reset of the workspace's joint-to-node map.
//
// A solver derives from IKChainSolver<itself>, befriends it and provides
//   void Reserve(int numJoints, int maxGoals);  sizes the workspace;
//   const char* Build();   sets the workspace up from the inputs (which CheckGoals accepted):
//                          nullptr, or why Run must refuse, after Unbuild();
//   std::vector<Node> Nodes; int NodeCount; std::vector<int> JointNode;
//                          the chain joints' nodes (Node::Joint, its joint) and the map from
//                          joint to node (-1: on no chain), which Unbuild() resets.
// Pole targets (IKGoal::UsePole): after the iterations, ApplyPoles() twists each such goal's
// chain root about the line from the root's origin to the effector (so the effector, on that
// line, stays where the solve put it) until the chain's bend, the mean offset from that line
// of the chain joints below the root, points toward the pole (ik_detail::PoleTwist, the
// two-bone solver's plane math). Worked in the root's parent frame, so exact for similarity
// frames above the chain. No twist when the chain has one joint, lies straight along the
// line, or the pole is on the line; none either when another goal's effector hangs below the
// root (the twist would move it). A limited root turns only as far toward the pole as its
// limit allows.
//
// Validate() runs the solver's own Build on a scratch solver, so it reports exactly what Run
// refuses, and Run's results never depend on whether Validate was called.
#ifndef IKChainSolver_h
#define IKChainSolver_h

#include "InverseKinematics.h"

#include <string>

namespace armature
{
namespace ik_detail
{
/// The pole twists of IKChainSolver::ApplyPoles on skeleton.PoseLocal (inputs that
/// CheckGoals accepted; a chain root whose matrices do not decompose is left alone).
void ApplyPoles(const IKSkeleton& skeleton,
  Span<const IKGoal> goals,
  Span<const JointLimit> limits);
/// Whether some goal has a pole.
bool AnyPole(Span<const IKGoal> goals);
/// The distance from goal g's effector (forward kinematics of PoseLocal) to its target.
double EffectorDistance(const IKSkeleton& skeleton, const IKGoal& g);
} // namespace ik_detail

template <typename Solver>
class IKChainSolver
{
public:
  // Inputs.
  IKSkeleton Skeleton;
  Span<const IKGoal> Goals;
  Span<const JointLimit> Limits; // #J or empty
  IKSettings Settings;

  // Output of the last successful Run().
  IKResult Result;

  /// "" or why Run() would fail.
  std::string Validate() const
  {
    std::string why = this->CheckInputs();
    if (!why.empty())
    {
      return why;
    }
    // The setup on a scratch solver: the same checks Run() makes, without writing. Assigning
    // through the base copies the inputs, not the workspace.
    Solver probe;
    static_cast<IKChainSolver&>(probe) = *this;
    const char* reason = probe.SetUp();
    probe.Unbuild();
    return reason ? std::string(reason) : std::string();
  }

protected:
  /// The start of Run(): the input checks, then the workspace sized and set up. False when
  /// Run must refuse (nothing written).
  bool Begin() { return this->CheckInputs().empty() && !this->SetUp(); }

  /// The pole twists (see the top of this file), on PoseLocal; the end of Run().
  void ApplyPoles() { ik_detail::ApplyPoles(this->Skeleton, this->Goals, this->Limits); }

  /// Forgets the nodes of the last setup (O(nodes), not O(joints)).
  void Unbuild()
  {
    Solver& self = static_cast<Solver&>(*this);
    for (int i = 0; i < self.NodeCount; ++i)
    {
      self.JointNode[self.Nodes[i].Joint] = -1;
    }
    self.NodeCount = 0;
  }

private:
  std::string CheckInputs() const
  {
    return ik_detail::CheckGoals(this->Skeleton, this->Goals, this->Limits, this->Settings);
  }

  // Sizes the workspace and builds it: Build()'s answer.
  const char* SetUp()
  {
    Solver& self = static_cast<Solver&>(*this);
    self.Reserve(
      static_cast<int>(this->Skeleton.Parents.size()), static_cast<int>(this->Goals.size()));
    return self.Build();
  }
};

} // namespace armature

#endif
