# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Python test of the wrapped `armature` package (run by ctest with Debian's /usr/bin/python3).

Pipeline: vtkSkeletonBuilder -> vtkKeyframeAnimation -> .vtp on disk -> vtkSkeletonReader
(publishes the clip's time) -> vtkSkinningFilter (mesh built here from VTK arrays) at two
times, checked against the closed form of a rigid two-bone arm. Also: time steps seen
downstream, the whole skeleton delivered to every piece, progress events and AbortExecute
from a Python observer.

With IK: the same reader -> vtkTwoBoneInverseKinematics (the hand reaching a fixed target)
-> vtkSkinningFilter at two times, checked against what any exact two-bone solution must give
(the hand at the target, the elbow 4 from the shoulder and 3 from the target, the rings rigid
on their bones). --require-ik (given by ctest when Filters/ has the IK filters) makes a
missing IK filter a failure rather than a skip.

usage: TestArmaturePipeline.py TEMP_DIR [--require-ik]
"""

import math
import os
import sys

import armature
from vtkmodules.vtkCommonCore import (
    vtkCommand,
    vtkFloatArray,
    vtkIdTypeArray,
    vtkPoints,
    vtkUnsignedShortArray,
)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def close(a, b, tol=1e-5):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


ELBOW_X = 4.0
CLIP_END = 2.0  # forearm from 0 to 90 degrees about z over [0, 2]


def make_skeleton_file(path):
    """Upper arm (root), forearm (4 along x) and hand (3 along x), the elbow clip, on disk."""
    arm = armature.vtkSkeletonBuilder()
    check(arm.AddJoint("upper_arm", None, 0, 0, 0) == 0, "AddJoint returns index 0")
    check(arm.AddJoint("forearm", "upper_arm", ELBOW_X, 0, 0) == 1, "AddJoint returns index 1")
    check(arm.AddJoint("hand", "forearm", 3, 0, 0) == 2, "AddJoint returns index 2")
    check(arm.FindJoint("hand") == 2, "FindJoint('hand') == 2")
    clip = armature.vtkKeyframeAnimation()
    clip.SetInputConnection(arm.GetOutputPort())
    clip.SetClipName("bend")
    check(clip.AddRotationKey("forearm", 0.0, 0, 0, 0, 1), "AddRotationKey at 0")
    check(clip.AddRotationKey("forearm", CLIP_END, 90, 0, 0, 1), "AddRotationKey at 2")
    clip.UpdateTimeStep(0.0)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(clip.GetOutputPort())
    writer.SetFileName(path)
    check(writer.Write() == 1, "writing " + path)


def make_mesh():
    """Points along the arm: rigid to the upper arm (x < 3.5), blended 50/50 at the elbow
    (x = 4), rigid to the forearm (x > 4.5), rigid to the hand (x > 7). Four influences per
    vertex in unsigned short / float arrays, as a glTF mesh has them."""
    xs = [0.5, 2.0, 3.0, 4.0, 5.0, 6.5, 7.5, 8.0]
    points = vtkPoints()
    points.SetDataTypeToDouble()
    joints = vtkUnsignedShortArray()
    joints.SetName("JOINTS_0")
    joints.SetNumberOfComponents(4)
    weights = vtkFloatArray()
    weights.SetName("WEIGHTS_0")
    weights.SetNumberOfComponents(4)
    normals = vtkFloatArray()
    normals.SetName("Normals")
    normals.SetNumberOfComponents(3)
    ids = vtkIdTypeArray()
    ids.SetName("VertexId")
    expected_weights = []
    for x in xs:
        for y, z in ((0.5, 0.0), (0.0, 0.5), (-0.5, 0.0), (0.0, -0.5)):
            points.InsertNextPoint(x, y, z)
            if x < 3.5:
                w = (1.0, 0.0, 0.0)
            elif x < 4.5:
                w = (0.5, 0.5, 0.0)
            elif x < 7.0:
                w = (0.0, 1.0, 0.0)
            else:
                w = (0.0, 0.0, 1.0)
            expected_weights.append(w)
            # Garbage joint index on the zero-weight fourth influence: must be ignored.
            joints.InsertNextTuple4(0, 1, 2, 999)
            weights.InsertNextTuple4(w[0], w[1], w[2], 0.0)
            length = math.hypot(y, z)
            normals.InsertNextTuple3(0.0, y / length, z / length)
            ids.InsertNextValue(ids.GetNumberOfTuples())
    lines = vtkCellArray()
    n = points.GetNumberOfPoints()
    for i in range(0, n - 4, 4):
        lines.InsertNextCell(2)
        lines.InsertCellPoint(i)
        lines.InsertCellPoint(i + 4)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetLines(lines)
    pd = mesh.GetPointData()
    pd.AddArray(joints)
    pd.AddArray(weights)
    pd.SetNormals(normals)
    pd.AddArray(ids)
    return mesh, expected_weights


def rotate_about_elbow(p, angle):
    c, s = math.cos(angle), math.sin(angle)
    x, y, z = p[0] - ELBOW_X, p[1], p[2]
    return (ELBOW_X + c * x - s * y, s * x + c * y, z)


def rotate(v, angle):
    c, s = math.cos(angle), math.sin(angle)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])


def expected_point(p, w, angle):
    moved = rotate_about_elbow(p, angle)
    a = w[0]  # share of the upper arm (fixed); the forearm and hand follow the elbow
    return tuple(a * p[k] + (1 - a) * moved[k] for k in range(3))


def test_pipeline(temp):
    path = os.path.join(temp, "arm_skeleton.vtp")
    make_skeleton_file(path)
    reader = armature.vtkSkeletonReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    check(reader.GetNumberOfClips() == 1, "the file has one clip")
    check(reader.GetClipName(0) == "bend", "the clip is named 'bend', got %r" % reader.GetClipName(0))

    mesh, weights = make_mesh()
    skin = armature.vtkSkinningFilter()
    skin.SetInputData(mesh)
    skin.SetSkeletonConnection(reader.GetOutputPort())
    skin.UpdateInformation()
    out_info = skin.GetOutputInformation(0)
    check(out_info.Has(SDDP.TIME_STEPS()), "the skinning filter publishes TIME_STEPS")
    steps = [out_info.Get(SDDP.TIME_STEPS(), i) for i in range(out_info.Length(SDDP.TIME_STEPS()))]
    check(close(steps, [0.0, CLIP_END], 1e-12) and len(steps) == 2, "time steps %s" % steps)

    rest = [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]
    for t in (0.5, 1.5):
        angle = math.radians(90.0 * t / CLIP_END)
        skin.UpdateTimeStep(t)
        out = skin.GetOutput()
        check(out.GetNumberOfPoints() == len(rest), "t=%g: point count" % t)
        data_time = out.GetInformation().Get(out.DATA_TIME_STEP())
        check(abs(data_time - t) < 1e-12, "t=%g: DATA_TIME_STEP %s" % (t, data_time))
        worst = 0.0
        for i, p in enumerate(rest):
            e = expected_point(p, weights[i], angle)
            q = out.GetPoint(i)
            worst = max(worst, max(abs(q[k] - e[k]) for k in range(3)))
        check(worst < 1e-9, "t=%g: skinned points off the closed form by %g" % (t, worst))
        # A rigid forearm vertex's normal turns with the forearm.
        n_out = out.GetPointData().GetNormals()
        check(n_out is not None, "t=%g: normals present" % t)
        i = 4 * 4  # first vertex at x = 5 (forearm), normal (0, 1, 0)
        check(close(n_out.GetTuple3(i), rotate((0.0, 1.0, 0.0), angle), 1e-6),
              "t=%g: normal %s" % (t, n_out.GetTuple3(i)))
        check(out.GetPointData().GetArray("VertexId") is not None, "other arrays pass through")
        check(skin.GetNumberOfZeroWeightVertices() == 0, "no zero-weight vertices")
    # The input is never modified.
    check(mesh.GetPoint(20) == rest[20], "the input mesh is unchanged")

    # Pieces: whatever piece is asked for, the skeleton port gets the whole skeleton.
    skin.UpdatePiece(1, 2, 0)
    skeleton_in = skin.GetInputDataObject(1, 0)
    check(skeleton_in.GetNumberOfPoints() == 3, "piece 1/2: whole skeleton (3 joints) on port 1")
    reader.UpdatePiece(1, 2, 0)
    check(reader.GetOutput().GetNumberOfPoints() == 3,
          "the skeleton reader outputs the whole skeleton for piece 1 of 2")


def ring_centres(data, count=4):
    """Centre of each ring of `count` points (the mesh's points come in rings around x)."""
    n = data.GetNumberOfPoints()
    return [tuple(sum(data.GetPoint(r + i)[k] for i in range(count)) / count for k in range(3))
            for r in range(0, n, count)]


def dist(a, b):
    return math.sqrt(sum((a[k] - b[k]) ** 2 for k in range(3)))


def test_ik(temp, require):
    if not hasattr(armature, "vtkTwoBoneInverseKinematics"):
        check(not require, "armature.vtkTwoBoneInverseKinematics is missing")
        print("IK filters not built: reader -> IK -> skinning skipped")
        return
    target = (3.0, 0.0, 4.0)  # 5 from the shoulder: reachable by bones of 4 and 3
    reader = armature.vtkSkeletonReader()
    reader.SetFileName(os.path.join(temp, "arm_skeleton.vtp"))
    ik = armature.vtkTwoBoneInverseKinematics()
    ik.SetInputConnection(reader.GetOutputPort())
    ik.SetEndJoint("hand")
    ik.SetTarget(*target)
    mesh, _ = make_mesh()
    skin = armature.vtkSkinningFilter()
    skin.SetInputData(mesh)
    skin.SetSkeletonConnection(ik.GetOutputPort())
    plain = armature.vtkSkinningFilter()
    plain.SetInputData(mesh)
    plain.SetSkeletonConnection(reader.GetOutputPort())
    xs = [0.5, 2.0, 3.0, 4.0, 5.0, 6.5, 7.5, 8.0]
    for t in (0.5, 1.5):
        skin.UpdateTimeStep(t)
        plain.UpdateTimeStep(t)
        reached = ik.GetOutput().GetFieldData().GetArray("IKReached")
        check(reached is not None and reached.GetValue(0) == 1, "t=%g: IKReached" % t)
        c = dict(zip(xs, ring_centres(skin.GetOutput())))
        elbow = tuple(2.0 * v for v in c[2.0])  # upper arm rigid: x = 2 is half way to the elbow
        check(abs(dist(elbow, (0, 0, 0)) - 4.0) < 1e-9, "t=%g: |elbow| = 4, got %s" % (t, elbow))
        check(abs(dist(elbow, target) - 3.0) < 1e-9, "t=%g: |target - elbow| = 3" % t)
        check(dist(c[4.0], elbow) < 1e-9, "t=%g: the 50/50 ring sits at the elbow" % t)
        on_forearm = tuple(elbow[k] + (target[k] - elbow[k]) / 3.0 for k in range(3))
        check(dist(c[5.0], on_forearm) < 1e-9, "t=%g: forearm ring %s" % (t, c[5.0]))
        past_wrist = tuple(target[k] + (target[k] - elbow[k]) / 6.0 for k in range(3))
        check(dist(c[7.5], past_wrist) < 1e-9, "t=%g: hand ring %s, target %s" % (t, c[7.5], past_wrist))
        # IK changed the pose: without it the hand ring is elsewhere.
        c_plain = dict(zip(xs, ring_centres(plain.GetOutput())))
        check(dist(c_plain[7.5], past_wrist) > 0.5, "t=%g: the IK moved the hand" % t)

    # The iterative solvers share their goal API (vtkIterativeInverseKinematics).
    for name, iterations in (("vtkCCDInverseKinematics", 200), ("vtkFABRIKInverseKinematics", 50)):
        solver = getattr(armature, name)()
        check(isinstance(solver, armature.vtkIterativeInverseKinematics),
              name + " derives from vtkIterativeInverseKinematics")
        check(solver.GetMaximumIterations() == iterations,
              "%s: %d iterations by default, got %d" % (name, iterations, solver.GetMaximumIterations()))
        solver.SetInputConnection(reader.GetOutputPort())
        check(solver.AddGoal("hand", "", *target) == 0, name + ": AddGoal returns the goal's index")
        check(solver.GetNumberOfGoals() == 1, name + ": one goal added")
        solver.UpdateTimeStep(0.5)
        reached = solver.GetOutput().GetFieldData().GetArray("IKReached")
        check(reached is not None and reached.GetValue(0) == 1, name + ": IKReached")
        solver.RemoveAllGoals()
        check(solver.GetNumberOfGoals() == 0, name + ": RemoveAllGoals")
        # AddGoalWithPole: the goal and its pole in one call (the ParaView Goals property).
        elbows = []
        for side in (1.0, -1.0):
            solver.RemoveAllGoals()
            check(solver.AddGoalWithPole("hand", "", *target, 1, 1.5, 10.0 * side, 2.0) == 0,
                  name + ": AddGoalWithPole returns the goal's index")
            solver.SetTolerance(1e-6)
            solver.UpdateTimeStep(0.5)
            out = solver.GetOutput()
            check(dist(out.GetPoint(2), target) < 1e-6, "%s, goal pole %g: hand on the target" % (name, side))
            elbows.append(out.GetPoint(1)[1] * side)
        check(min(elbows) > 1.0, "%s: the elbow on each goal pole's side (%s)" % (name, elbows))
        solver.RemoveAllGoals()
        # A pole target: the elbow bends toward +y, then -y; the hand stays on the target.
        solver.SetEffector("hand")
        solver.SetTarget(*target)
        solver.SetTolerance(1e-6)
        solver.UsePoleOn()
        for side in (1.0, -1.0):
            solver.SetPole(1.5, 10.0 * side, 2.0)
            solver.UpdateTimeStep(0.5)
            out = solver.GetOutput()
            check(dist(out.GetPoint(2), target) < 1e-6, "%s, pole %g: hand on the target" % (name, side))
            check(out.GetPoint(1)[1] * side > 1.0,
                  "%s, pole %g: elbow %s on the pole's side" % (name, side, out.GetPoint(1)))


def test_progress_and_abort():
    """ProgressEvent values rise and end at 1; AbortExecute from an observer stops the run."""
    arm = armature.vtkSkeletonBuilder()
    arm.AddJoint("root", None, 0, 0, 0)
    arm.AddJoint("tip", "root", 1, 0, 0)
    arm.SetJointRotation("tip", 30, 0, 0, 1)
    n = 400000
    points = vtkPoints()
    points.SetDataTypeToFloat()
    points.SetNumberOfPoints(n)
    joints = vtkUnsignedShortArray()
    joints.SetName("JOINTS_0")
    joints.SetNumberOfComponents(1)
    joints.SetNumberOfTuples(n)
    weights = vtkFloatArray()
    weights.SetName("WEIGHTS_0")
    weights.SetNumberOfComponents(1)
    weights.SetNumberOfTuples(n)
    for i in range(n):
        points.SetPoint(i, 1.0 + i * 1e-6, 0.0, 0.0)
        joints.SetValue(i, 1)
        weights.SetValue(i, 1.0)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.GetPointData().AddArray(joints)
    mesh.GetPointData().AddArray(weights)

    skin = armature.vtkSkinningFilter()
    skin.SetInputData(mesh)
    skin.SetSkeletonConnection(arm.GetOutputPort())
    seen = []
    skin.AddObserver(vtkCommand.ProgressEvent, lambda obj, ev: seen.append(obj.GetProgress()))
    skin.Update()
    inner = [p for p in seen if 0.0 < p < 1.0]
    check(len(inner) >= 3, "progress reported during the run: %s" % seen)
    check(all(b >= a for a, b in zip(seen, seen[1:])), "progress never decreases: %s" % seen)
    check(seen and seen[-1] == 1.0, "progress ends at 1: %s" % seen[-1:])
    check(skin.GetOutput().GetNumberOfPoints() == n, "the full mesh is skinned")

    # Abort at the first progress report past 0: the filter stops without crashing, the
    # output is empty rather than half skinned, and the next update runs to completion.
    aborted = armature.vtkSkinningFilter()
    aborted.SetInputData(mesh)
    aborted.SetSkeletonConnection(arm.GetOutputPort())
    calls = []

    def abort(obj, ev):
        calls.append(obj.GetProgress())
        if 0.0 < obj.GetProgress() < 1.0:
            obj.SetAbortExecute(1)

    tag = aborted.AddObserver(vtkCommand.ProgressEvent, abort)
    aborted.Update()
    inner = [p for p in calls if 0.0 < p < 1.0]
    check(len(inner) == 1, "the run stopped at the first report after the abort: %s" % calls)
    check(aborted.GetOutput().GetNumberOfPoints() == 0,
          "an aborted run leaves an empty output, got %d points"
          % aborted.GetOutput().GetNumberOfPoints())
    aborted.RemoveObserver(tag)
    aborted.Modified()
    aborted.Update()
    out = aborted.GetOutput()
    check(out.GetNumberOfPoints() == n, "the next run completes")
    expected = (math.cos(math.radians(30)), math.sin(math.radians(30)), 0.0)
    # Vertex 0 sits at the tip joint's origin plus 0 along its bone: (1, 0, 0) rotated about
    # the tip joint (at x = 1) stays at (1, 0, 0); vertex n-1 is 0.4 along the bone.
    last = out.GetPoint(n - 1)
    d = (n - 1) * 1e-6
    check(close(last, (1.0 + d * expected[0], d * expected[1], 0.0), 1e-5),
          "last vertex %s" % (last,))


def main():
    temp = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(temp, exist_ok=True)
    check(armature.__version__.count(".") == 2, "armature.__version__ = %s" % armature.__version__)
    check(hasattr(armature, "vtkSkinningFilter") and hasattr(armature, "vtkSkeletonReader"),
          "the package re-exports the wrapped classes")
    test_pipeline(temp)
    test_ik(temp, "--require-ik" in sys.argv[2:])
    test_progress_and_abort()
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
