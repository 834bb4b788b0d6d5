// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// FABRIK (Aristidou & Lasenby 2011, "FABRIK: A fast, iterative solver for the Inverse
// Kinematics problem"), one or several goals.
//
// Works on world joint positions. Each iteration: a backward pass from the effectors
// (each effector placed on its target, each joint then placed at its bone length from its
// child's new position, toward its old position) and a forward pass from the fixed chain
// tops (each joint placed at its bone length from its parent, toward its backward
// position). Several goals: the chains form a tree; a sub-base (a joint where chains
// meet, or an effector that is also inside another chain) takes the average (centroid) of
// the positions its branches and its own target propose in the backward pass, and the
// forward pass runs down every branch from it.
//
// Back to rotations: each chain joint, parents first, turns by the smallest rotation
// taking its bone's current direction to the solved one (a best-fitting rotation,
// Mueller et al. 2016, when it drives several branches; about its hinge axis when
// hinge-limited; with a twist about its bone that puts a hinge-limited child's plane through
// the solved positions), then its limit is applied; forward kinematics of the result gives the
// reported distance. In the passes a cone-limited joint's bone stays inside its cone. An unlimited
// joint's new local matrix is [Q * A | T] with A = R * S its old linear part and Q that rotation in
// the parent frame, i.e. T * (Q R) * S without a decomposition round trip; limited joints go
// through DecomposeTRS / ComposeTRS.
//
// A straight chain whose line passes through the target (FABRIK cannot bend it: every
// pass keeps the joints on that line) is first bent by ~0.1 rad per bone.
//
// Positions solved by the passes are realisable by rotations alone only for single-path
// chains from a fixed top. So the conversion runs once at the end ("positional mode")
// when no chain joint is limited, MaxStepAngle is 0, no joint drives several branches and
// no chain hangs below another chain's joint; otherwise ("rigid mode") it runs after every
// iteration (with the step damping and limits), and the next iteration starts from the
// true, rigid pose. A single chain with its target beyond reach is set straight at the
// target in one step.
//
// Acceleration (positional mode): plain FABRIK crawls when the solution has nearly
// straight or nearly folded joints, where each iteration shrinks the error by only the
// squared cosine of the joint angle. When two
// successive iterations move the joints in nearly the same direction, a line search along
// that direction (Aitken step, then doubling, kept only while the goal distance falls,
// bone lengths restored by a forward pass) skips the crawl.
//
// Inputs (IKChainSolver.h, with Validate): Skeleton (#J joints, see InverseKinematics.h),
// Goals (#G), Limits (#J or empty), Settings. Output: Result; PoseLocal of the chain joints.
#ifndef FABRIKSolver_h
#define FABRIKSolver_h

#include "IKChainSolver.h"

#include <vector>

namespace armature
{

class FABRIKSolver : public IKChainSolver<FABRIKSolver>
{
public:
  /// Sizes the workspace (otherwise the first Run() does).
  void Reserve(int numJoints, int maxGoals);
  /// Solves in place. False (nothing written) on invalid input.
  bool Run();

private:
  struct Node
  {
    int Joint;
    int Depth;
    int Parent;       // node whose frame this node's parent frame hangs from, or -1
    bool Active;      // the edge from Parent is a chain bone (Parent is the parent joint)
    bool GapIdentity; // parent frame == Parent's frame
    bool Dirty;       // rotation changed, write back
    bool Anchor;      // some node's parent frame hangs from this one: World is kept
    int ChildBegin;   // active children, into Children
    int ChildCount;
    int TargetCount; // goals whose effector this is
    Vec3 TargetSum;
    double Length; // bone length from Parent (active nodes)
    Mat4 Gap;      // parent frame in Parent's frame, or in world when Parent == -1
    Mat4 World;
    Mat4 Local;              // current local transform
    ik_detail::TRS LocalTRS; // limited joints: Local decomposed
    const JointLimit* Limit;
    Quat Rest;
    Vec3 HingeAxis;  // limit axis at rest, in the parent frame
    bool ConeOnBone; // cone limit about this joint's (single) bone: the passes keep the bone in it
    Vec3 Position;   // world position: solved by the passes, then FK of the rotations
    Vec3 BackwardPosition; // where the backward pass puts the joint
    Vec3 Acc;              // backward-pass accumulation
    double Count;
    Vec3 Prev, Step, Base, Best; // acceleration (positional mode)
  };

  friend class IKChainSolver<FABRIKSolver>;
  const char* Build();
  const Mat4& ParentFrame(const Node& n, Mat4& scratch) const;
  void Passes();
  void Forward();
  Vec3 IntoCone(const Node& joint, const Vec3& direction) const;
  bool Unfold();
  bool Accelerate(bool haveStep);
  void Rigidify(bool damp);
  bool DrivesHinge(const Node& child) const;
  Quat AlignBendPlane(const Node& joint,
    const Node& child,
    const glm::dmat3& linear,
    const glm::dmat3& inv,
    const Vec3& to,
    Quat q) const;
  double GoalDistance() const;

  std::vector<Node> Nodes;
  int NodeCount = 0;
  std::vector<int> JointNode; // #J, node index or -1
  std::vector<int> Topo;      // node indices, parents first
  std::vector<int> Children;
  std::vector<int> GoalNode;  // #G effector nodes
  std::vector<Vec3> From, To; // best-fit scratch
  bool Positional = false;
};

} // namespace armature

#endif
