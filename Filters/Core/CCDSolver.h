// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Cyclic coordinate descent IK, one or several goals.
//
// Per iteration and goal, joints are visited from the effector's parent up to the chain
// root; each turns by the smallest rotation that points its joint-to-effector vector at
// the target (a hinge-limited joint turns about its hinge axis by the best angle, a
// cone-limited one is clamped after the turn).
//
// Frames, not world matrices: the sweep works in local frames. A downward pass carries the
// target from the chain root's parent frame F into each joint's parent frame (one inverse
// local transform per joint); the upward sweep carries the effector position up one frame
// per joint as it rotates the joints. Each iteration is O(chain length) with no 4x4 matrix
// in the loop, and the parent frames of the joints still to visit stay valid because CCD
// changes them only after their children.
//
// Convergence aids (plain CCD crawls on long chains near full extension):
//  * Analytic finish (AnalyticFinish, on by default): the two joints nearest the effector
//    are solved each iteration by the two-bone law-of-cosines step (TwoBoneSolver.h)
//    instead of two CCD steps. The CCD steps above them only have to bring the target
//    within the reach of the last two bones; the end then lands on it exactly, and the
//    next sweep leaves a reached chain untouched. Used when MaxStepAngle is 0 and the two
//    joints belong to no other goal's chain.
//  * MaxStepAngle > 0 damps every joint turn (the analytic finish is then off).
//
// Several goals: each iteration sweeps the goals' chains in turn (shared joints are pulled
// by each goal in turn, the classic multi-chain CCD), writing PoseLocal after each chain so
// the next goal's frame F is current; Distance is the max over goals of the fresh-FK
// distance.
//
// Inputs (IKChainSolver.h, with Validate): Skeleton (#J joints, see InverseKinematics.h),
// Goals (#G), Limits (#J or empty), Settings. Output: Result; PoseLocal of the chain joints.
#ifndef CCDSolver_h
#define CCDSolver_h

#include "IKChainSolver.h"

#include <vector>

namespace armature
{

class CCDSolver : public IKChainSolver<CCDSolver>
{
public:
  /// Solve the last two chain joints analytically each iteration (see above).
  bool AnalyticFinish = true;

  /// Sizes the workspace (otherwise the first Run() does).
  void Reserve(int numJoints, int maxGoals);
  /// Solves in place. False (nothing written) on invalid input.
  bool Run();

private:
  struct Node
  {
    int Joint;
    ik_detail::TRS LocalTRS; // the joint's PoseLocal, decomposed
    const JointLimit* Limit;
    Quat Rest;      // rest rotation (limited joints)
    Vec3 HingeAxis; // hinge axis in the parent frame: Rest * Axis
    int Users;      // number of goal chains through the joint
    bool Dirty;     // rotation changed, write back
  };
  struct Chain
  {
    int Begin; // into ChainNodes, root first
    int Count;
    bool Tail;  // analytic finish on the last two joints
    bool Reach; // reach mode possible (Tail, and the last two joints unlimited)
    Vec3 EndT;  // effector translation in its parent's frame
  };

  friend class IKChainSolver<CCDSolver>;
  const char* Build();
  Vec3 ForwardEnd(const Chain& c) const;
  Vec3 Sweep(const Chain& c, const Vec3& targetInFrame, bool reach);
  Vec3 SolveTail(const Chain& c, const Vec3& target);
  void Turn(Node& nd, const Quat& q) const;
  void WriteBack(const Chain& c);

  std::vector<Node> Nodes;
  int NodeCount = 0;
  std::vector<int> JointNode; // #J, node index or -1
  std::vector<int> ChainNodes;
  std::vector<Vec3> ChainTargets; // parallel to ChainNodes: target in that joint's parent frame
  std::vector<Chain> Chains;
};

} // namespace armature

#endif
