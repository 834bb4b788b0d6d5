# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Armature ParaView plugin (headless).

usage: pvbatch TestArmatureParaView.py PLUGIN TEMP_DIR [BVH_FILE] [--require-ik]
       mpiexec -n 2 pvbatch TestArmatureParaView.py PLUGIN TEMP_DIR --mpi [--require-ik]

Loads the plugin and checks, against the closed form of a bending three-joint arm:
  - ArmatureSkeletonBuilder (joints given by name in its Joints property) ->
    ArmatureKeyframeAnimation (RotationKeys by joint name) -> ArmatureSkinning of a tube read
    by ParaView's XML reader, at two times (ForceTime pins each time);
  - the animated skeleton saved as .vtp and read back by ArmatureSkeletonReader (its clip's
    time steps) -> ArmatureSkinning: the same points at the same two times;
  - ArmatureTwoBoneIK (EndJoint "hand", TargetPosition) between the animation and the
    skinning: what any exact two-bone solution gives (--require-ik: the IK proxies must
    exist, given by ctest when Filters/ has the IK filters);
  - serially, ArmatureAimIK: the hand's axis points at a target (IKDistance);
  - serially, ArmatureSkeletonBlend crossfading the animation into a held pose
    (LayerWeightKeys): its time steps and the elbow's blended angle;
  - serially, ArmatureBVHReader on BVH_FILE: its time steps are the take's frames, and
    ArmatureRootMotion's path (port 1) has a point per frame on the ground.
With --mpi (2 ranks) the tube is a partitioned file (.pvtp, 2 pieces): each rank skins its
piece, the pieces gathered on rank 0 equal the closed form, and both ranks contributed.
"""

import math
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ForceTime,
    LoadPlugin,
    ProcessIdScalars,
    XMLPartitionedPolydataReader,
    XMLPolyDataReader,
)
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkIdTypeArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)
    return condition


PLUGIN, TEMP = sys.argv[1], sys.argv[2]
MPI = "--mpi" in sys.argv[3:]
REQUIRE_IK = "--require-ik" in sys.argv[3:]
BVH = next((a for a in sys.argv[3:] if not a.startswith("--")), None)
os.makedirs(TEMP, exist_ok=True)

# Joints (name, parent, translation) and keys (joint, time, degrees, axis): the elbow bends to
# 90 degrees and the wrist to -45 over [0, 2].
JOINTS = ["upper_arm", "", 0, 0, 0, "forearm", "upper_arm", 4, 0, 0, "hand", "forearm", 3, 0, 0]
KEYS = ["forearm", 0, 0, 0, 0, 1, "forearm", 2, 90, 0, 0, 1,
        "hand", 0, 0, 0, 0, 1, "hand", 2, -45, 0, 0, 1]
TIMES = (0.5, 1.5)
RINGS, SIDES = 33, 12


def weights_at(x):
    """(upper arm, forearm, hand) weights: linear blends over +-1 around each joint."""
    elbow = min(1.0, max(0.0, (x - 3.0) / 2.0))
    wrist = min(1.0, max(0.0, (x - 6.0) / 2.0))
    return (1.0 - elbow, elbow - wrist, wrist)


def make_tube():
    points = vtkPoints()
    points.SetDataTypeToDouble()
    joints = vtkUnsignedCharArray()
    joints.SetName("JOINTS_0")
    joints.SetNumberOfComponents(3)
    weights = vtkFloatArray()
    weights.SetName("WEIGHTS_0")
    weights.SetNumberOfComponents(3)
    ids = vtkIdTypeArray()
    ids.SetName("VertexId")
    for r in range(RINGS):
        x = 8.0 * r / (RINGS - 1)
        w = weights_at(x)
        for s in range(SIDES):
            a = 2 * math.pi * s / SIDES
            points.InsertNextPoint(x, 0.4 * math.cos(a), 0.4 * math.sin(a))
            joints.InsertNextTuple3(0, 1, 2)
            weights.InsertNextTuple3(*w)
            ids.InsertNextValue(ids.GetNumberOfTuples())
    quads = vtkCellArray()
    for r in range(RINGS - 1):
        for s in range(SIDES):
            quads.InsertNextCell(4)
            for pid in (r * SIDES + s, r * SIDES + (s + 1) % SIDES,
                        (r + 1) * SIDES + (s + 1) % SIDES, (r + 1) * SIDES + s):
                quads.InsertCellPoint(pid)
    tube = vtkPolyData()
    tube.SetPoints(points)
    tube.SetPolys(quads)
    for a in (joints, weights, ids):
        tube.GetPointData().AddArray(a)
    return tube


def write_tube(tube):
    """The tube as one .vtp, or (MPI) as a partitioned .pvtp of two pieces."""
    if not MPI:
        path = os.path.join(TEMP, "tube.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(tube)
        writer.SetFileName(path)
        check(writer.Write() == 1, "write " + path)
        return path
    from vtkmodules.vtkFiltersParallel import vtkExtractPolyDataPiece
    from vtkmodules.vtkIOParallelXML import vtkXMLPPolyDataWriter
    path = os.path.join(TEMP, "tube.pvtp")
    split = vtkExtractPolyDataPiece()
    split.SetInputData(tube)
    writer = vtkXMLPPolyDataWriter()
    writer.SetInputConnection(split.GetOutputPort())
    writer.SetFileName(path)
    writer.SetNumberOfPieces(2)
    writer.SetStartPiece(0)
    writer.SetEndPiece(1)
    writer.SetController(None)  # rank 0 writes both pieces: no collective calls
    check(writer.Write() == 1, "write " + path)
    return path


# Closed form: M_forearm = T(4) R(a) T(-4), M_hand = T(4) R(a) T(3) R(b) T(-7), about z.
def rot(v, angle):
    c, s = math.cos(angle), math.sin(angle)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])


def expected(p, t):
    a = math.radians(90.0 * t / 2.0)
    b = math.radians(-45.0 * t / 2.0)
    w = weights_at(p[0])
    fore = rot((p[0] - 4.0, p[1], p[2]), a)
    fore = (fore[0] + 4.0, fore[1], fore[2])
    hand = rot((p[0] - 7.0, p[1], p[2]), b)
    hand = rot((hand[0] + 3.0, hand[1], hand[2]), a)
    hand = (hand[0] + 4.0, hand[1], hand[2])
    return tuple(w[0] * p[k] + w[1] * fore[k] + w[2] * hand[k] for k in range(3))


def fetch_at(proxy, t):
    pinned = ForceTime(Input=proxy)
    pinned.ForcedTime = t
    pinned.IgnorePipelineTime = 1
    pinned.UpdatePipeline(t)
    data = servermanager.Fetch(pinned)
    return data


def points_by_id(data):
    ids = data.GetPointData().GetArray("VertexId")
    if not check(ids is not None, "VertexId passes through"):
        return {}
    return {int(ids.GetValue(i)): data.GetPoint(i) for i in range(data.GetNumberOfPoints())}


def check_skinned(name, proxy, tube):
    results = {}
    for t in TIMES:
        data = fetch_at(proxy, t)
        got = points_by_id(data)
        check(len(got) == tube.GetNumberOfPoints(),
              "%s t=%g: %d of %d vertices" % (name, t, len(got), tube.GetNumberOfPoints()))
        worst = 0.0
        for v, q in got.items():
            e = expected(tube.GetPoint(v), t)
            worst = max(worst, max(abs(q[k] - e[k]) for k in range(3)))
        check(worst < 1e-5, "%s t=%g: off the closed form by %g" % (name, t, worst))
        moved = max(abs(got[v][1] - tube.GetPoint(v)[1]) for v in got) if got else 0.0
        check(moved > 0.5, "%s t=%g: the arm bends (max |dy| %g)" % (name, t, moved))
        results[t] = got
    return results


def main():
    LoadPlugin(PLUGIN, ns=globals())
    check("ArmatureSkinning" in globals(), "the plugin defines ArmatureSkinning")
    tube = make_tube()
    mesh_file = write_tube(tube)
    mesh = XMLPartitionedPolydataReader(FileName=[mesh_file]) if MPI else \
        XMLPolyDataReader(FileName=[mesh_file])

    arm = ArmatureSkeletonBuilder(Joints=[str(v) for v in JOINTS])  # noqa: F821
    clip = ArmatureKeyframeAnimation(Input=arm, RotationKeys=[str(v) for v in KEYS])  # noqa: F821
    clip.UpdatePipelineInformation()
    steps = list(clip.TimestepValues)
    check(steps == [0.0, 2.0], "the animation's time steps: %s" % steps)
    skin = ArmatureSkinning(Input=mesh, Skeleton=clip)  # noqa: F821
    skin.UpdatePipelineInformation()
    check(list(skin.TimestepValues) == [0.0, 2.0],
          "the skinning filter's time steps: %s" % list(skin.TimestepValues))
    built = check_skinned("builder -> animation -> skinning", skin, tube)

    # Reader: the animated skeleton saved with its clip, read back.
    skeleton_file = os.path.join(TEMP, "arm_skeleton.vtp")
    # (Fetched from rank 0 only: every rank holds the whole skeleton.)
    skeleton = servermanager.Fetch(ForceTime(Input=clip, ForcedTime=0.0, IgnorePipelineTime=1), 0)
    check(skeleton.GetNumberOfPoints() == 3, "the skeleton has 3 joints on rank 0")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(skeleton)
    writer.SetFileName(skeleton_file)
    check(writer.Write() == 1, "write " + skeleton_file)
    reader = ArmatureSkeletonReader(FileName=skeleton_file)  # noqa: F821
    reader.UpdatePipelineInformation()
    check(list(reader.TimestepValues) == [0.0, 2.0],
          "the skeleton reader's time steps: %s" % list(reader.TimestepValues))
    skin2 = ArmatureSkinning(Input=mesh, Skeleton=reader)  # noqa: F821
    read = check_skinned("reader -> skinning", skin2, tube)
    for t in TIMES:
        check(read[t] == built[t], "t=%g: reader path equals the builder path exactly" % t)

    # IK between the animation and the skinning: the hand reaches a fixed target.
    if "ArmatureTwoBoneIK" not in globals():
        check(not REQUIRE_IK, "the plugin defines ArmatureTwoBoneIK")
    else:
        target = (3.0, 0.0, 4.0)  # 5 from the shoulder: reachable by bones of 4 and 3
        ik = ArmatureTwoBoneIK(Input=clip, EndJoint="hand", TargetPosition=list(target))  # noqa: F821
        skin3 = ArmatureSkinning(Input=mesh, Skeleton=ik)  # noqa: F821
        for t in TIMES:
            got = points_by_id(fetch_at(skin3, t))
            check(len(got) == tube.GetNumberOfPoints(), "IK t=%g: every vertex" % t)

            def centre(x):
                r = int(round(x / 8.0 * (RINGS - 1)))
                pts = [got[r * SIDES + s] for s in range(SIDES) if r * SIDES + s in got]
                return tuple(sum(p[k] for p in pts) / len(pts) for k in range(3))

            def dist(a, b):
                return math.sqrt(sum((a[k] - b[k]) ** 2 for k in range(3)))

            elbow = tuple(2.0 * v for v in centre(2.0))  # upper arm rigid up to x = 3
            check(abs(dist(elbow, (0, 0, 0)) - 4) < 1e-5 and abs(dist(elbow, target) - 3) < 1e-5,
                  "IK t=%g: the elbow %s is 4 from the shoulder and 3 from the target" % (t, elbow))
            mid = tuple(elbow[k] + 0.5 * (target[k] - elbow[k]) for k in range(3))
            check(dist(centre(5.5), mid) < 1e-5, "IK t=%g: forearm ring at %s" % (t, centre(5.5)))
            check(dist(centre(7.0), target) < 1e-5, "IK t=%g: the wrist ring reaches the target %s"
                  % (t, centre(7.0)))

    # Aim IK: the hand's x axis (along the bone) points at a target; IKDistance ~ 0.
    if not MPI and check("ArmatureAimIK" in globals(), "the plugin defines ArmatureAimIK"):
        aim = ArmatureAimIK(Input=clip, AimJoint="hand", ForwardAxis=[1, 0, 0],  # noqa: F821
                            TargetPosition=[2.0, 6.0, 1.0])
        aimed = fetch_at(aim, 1.0)
        miss = aimed.GetFieldData().GetArray("IKDistance").GetValue(0)
        check(miss < 1e-9, "aim IK: the hand's axis misses the target by %g" % miss)

    # CCD and FABRIK with a pole target: the elbow bends toward -y, the hand on its target.
    if not MPI and check("ArmatureFABRIKIK" in globals(), "the plugin defines ArmatureFABRIKIK"):
        for make in (ArmatureCCDIK, ArmatureFABRIKIK):  # noqa: F821
            chain = make(Input=clip, Effector="hand", TargetPosition=[3.0, 0.0, 4.0],
                         Tolerance=1e-6, UsePole=1, Pole=[1.5, -10.0, 2.0])
            solved = fetch_at(chain, 1.0)
            hand, elbow = solved.GetPoint(2), solved.GetPoint(1)
            check(math.sqrt((hand[0] - 3) ** 2 + hand[1] ** 2 + (hand[2] - 4) ** 2) < 1e-6,
                  "pole IK: the hand %s on the target" % (hand,))
            check(elbow[1] < -1.0, "pole IK: the elbow %s on the pole's side" % (elbow,))

    # Animation layers: the clip crossfading into a second one (the elbow held at 30 degrees)
    # over [0.5, 1.5]; at t = 1 both weigh 0.5, so the elbow is at the midpoint of its angles.
    # (Serially: fetched from every rank, the whole skeleton would come twice.)
    if not MPI and check("ArmatureSkeletonBlend" in globals(),
                         "the plugin defines ArmatureSkeletonBlend"):
        held = ArmatureKeyframeAnimation(Input=arm,  # noqa: F821
                                         RotationKeys=["forearm", "0", "30", "0", "0", "1"])
        blend = ArmatureSkeletonBlend(Input=[clip, held],  # noqa: F821
                                      LayerWeightKeys=["0", "0.5", "1", "0", "1.5", "0",
                                                       "1", "0.5", "0", "1", "1.5", "1"])
        blend.UpdatePipelineInformation()
        check(list(blend.TimestepValues) == [0.0, 0.5, 1.5, 2.0],
              "the blend's time steps: %s" % list(blend.TimestepValues))
        pose = fetch_at(blend, 1.0).GetPointData().GetArray("PoseLocal")
        m = [pose.GetComponent(1, k) for k in range(16)]
        angle = math.degrees(math.atan2(m[4], m[0]))
        check(abs(angle - (45.0 + 30.0) / 2) < 1e-9, "blend t=1: elbow at %g degrees" % angle)

    if MPI:
        # Both ranks skinned a piece: the gathered points carry process ids 0 and 1.
        ranks = ProcessIdScalars(Input=skin)
        data = fetch_at(ranks, TIMES[0])
        pids = data.GetPointData().GetArray("ProcessId")
        seen = sorted({int(pids.GetValue(i)) for i in range(pids.GetNumberOfTuples())}) if pids else []
        check(seen == [0, 1], "both ranks contributed (process ids %s)" % seen)
    elif BVH:
        bvh = ArmatureBVHReader(FileName=BVH)  # noqa: F821
        bvh.UpdatePipelineInformation()
        with open(BVH) as f:
            frames = int(next(line for line in f if line.strip().startswith("Frames:")).split()[1])
        check(len(bvh.TimestepValues) == frames,
              "BVH time steps: %d for %d frames" % (len(bvh.TimestepValues), frames))
        bvh.UpdatePipeline(0.0)
        check(bvh.GetDataInformation().GetNumberOfPoints() > 1, "the BVH skeleton has joints")
        # Root motion: the hips' ground path has a point per frame, on the ground (y = 0).
        split = ArmatureRootMotion(Input=bvh, ExtractYaw=1)  # noqa: F821
        split.UpdatePipeline(0.0)
        path = servermanager.Fetch(split, idx=1)
        check(path.GetNumberOfPoints() == frames,
              "root motion path: %d points for %d frames" % (path.GetNumberOfPoints(), frames))
        check(path.GetPointData().GetArray("Time") is not None and
              path.GetPointData().GetArray("Yaw") is not None, "the path has Time and Yaw")
        check(max(abs(path.GetPoint(i)[1]) for i in range(path.GetNumberOfPoints())) == 0.0,
              "the path lies on the ground")

    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        sys.exit(1)
    print("armature paraview: all checks passed" + (" (2 ranks)" if MPI else ""))


main()
