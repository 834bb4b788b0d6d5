# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Armature ParaView plugin on a character, as a user meets it.

usage: pvbatch TestArmatureParaViewCharacter.py PLUGIN PLUGIN_XML DATA_DIR TEMP_DIR
           -V BASELINE.png

On Testing/Data/RiggedFigure.gltf (a Z_UP node above its joints) and walk.bvh:
  - labels: every proxy of PLUGIN_XML is labelled "Armature <Words>", each word capitalised
    or an acronym, its Python name (the label without spaces) exists, and the file dialog
    lists the readers as "Armature glTF Character (*.gltf *.glb)" and "Armature BVH Motion
    Capture (*.bvh)";
  - one frame: at the bind pose (ActiveClip -1) the reader's Mesh port equals the mesh skinned
    by its Skeleton port (Skinning is the identity at rest) and holds the skin joints inside
    its bounds, tallest along the same axis as the skeleton; posed by the clip, the skinned
    mesh holds the posed joints the same way;
  - Armature Skin Weight Coloring: Weight and DominantJoint equal what JOINTS_0 / WEIGHTS_0
    give, computed here;
  - Armature Skeleton Retarget: the clip's pose retargeted onto the character's own rest
    skeleton gives the clip's world rotations; one mapping drives one joint only; its time
    steps are the source's;
  - Armature CCD IK and FABRIK IK (their goal properties come from one base proxy): every
    property is there and each solves a reachable goal of the left arm;
  - a picture: the skinned figure with Armature Skeleton Glyphs over it, saved with
    SaveScreenshot and compared with BASELINE.png (vtkImageDifference, thresholded error).
"""

import math
import os
import re
import sys
import xml.etree.ElementTree as ET

from paraview import make_name_valid, servermanager
from paraview.simple import (
    ForceTime,
    GetActiveViewOrCreate,
    LoadPlugin,
    Render,
    SaveScreenshot,
    Show,
)
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)
    return condition


args = sys.argv[1:]
BASELINE = args[args.index("-V") + 1] if "-V" in args else None
PLUGIN, PLUGIN_XML, DATA, TEMP = [a for i, a in enumerate(args)
                                  if a != "-V" and (i == 0 or args[i - 1] != "-V")][:4]
os.makedirs(TEMP, exist_ok=True)
FIGURE = os.path.join(DATA, "RiggedFigure.gltf")


def fetch_at(proxy, t, port=0):
    pinned = ForceTime(Input=servermanager.OutputPort(proxy, port), ForcedTime=t,
                       IgnorePipelineTime=1)
    pinned.UpdatePipeline(t)
    return servermanager.Fetch(pinned)


def leaves(data):
    """The vtkPolyData leaves of a dataset or composite dataset, in order."""
    if data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        out = []
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            out.append(it.GetCurrentDataObject())
            it.GoToNextItem()
        return out
    return [data]


def mesh_points(data):
    return [leaf.GetPoint(i) for leaf in leaves(data) for i in range(leaf.GetNumberOfPoints())]


def box(points):
    return [(min(p[k] for p in points), max(p[k] for p in points)) for k in range(3)]


def skin_joint_positions(skeleton, mesh):
    """Positions of the joints that some vertex of the mesh follows."""
    used = set()
    for leaf in leaves(mesh):
        joints, weights = leaf.GetPointData().GetArray("JOINTS_0"), \
            leaf.GetPointData().GetArray("WEIGHTS_0")
        for v in range(leaf.GetNumberOfPoints()):
            for k in range(joints.GetNumberOfComponents()):
                if weights.GetComponent(v, k) > 0:
                    used.add(int(joints.GetComponent(v, k)))
    return [skeleton.GetPoint(j) for j in sorted(used)]


def check_same_frame(name, mesh, skeleton):
    """The skin joints lie inside the mesh's box and both are tallest along the same axis."""
    points = mesh_points(mesh)
    joints = skin_joint_positions(skeleton, mesh)
    mb, jb = box(points), box(joints)
    diag = math.sqrt(sum((hi - lo) ** 2 for lo, hi in mb))
    slack = 0.02 * diag
    inside = all(mb[k][0] - slack <= jb[k][0] and jb[k][1] <= mb[k][1] + slack for k in range(3))
    check(inside, "%s: joints %s inside the mesh's box %s" % (name, jb, mb))
    tallest = max(range(3), key=lambda k: mb[k][1] - mb[k][0])
    check(tallest == max(range(3), key=lambda k: jb[k][1] - jb[k][0]),
          "%s: mesh and skeleton tallest along the same axis (mesh %s, joints %s)" % (name, mb, jb))
    return diag


def check_labels():
    tree = ET.parse(PLUGIN_XML)
    word = re.compile(r"^([A-Z][a-z]+(-[A-Z][a-z]+)?|[A-Z]{2,}|glTF)$")
    shown = [p for g in tree.iter("ProxyGroup") if g.get("name") in ("sources", "filters")
             for p in g.iter("SourceProxy")]
    check(len(shown) >= 16, "the menu's proxies: %d" % len(shown))
    for proxy in shown:
        label = proxy.get("label") or ""
        words = label.split(" ")
        check(len(words) >= 2 and words[0] == "Armature" and all(word.match(w) for w in words[1:]),
              "proxy %s: label '%s' reads 'Armature <Words>'" % (proxy.get("name"), label))
        check(make_name_valid(label) in globals(),
              "proxy %s: paraview.simple.%s exists" % (proxy.get("name"), make_name_valid(label)))
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    types = factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session)
    for entry in ("Armature glTF Character (*.gltf *.glb)", "Armature BVH Motion Capture (*.bvh)"):
        check(entry in types, "the file dialog lists '%s' (%s)" % (entry, types))


def check_bind_and_pose(reader):
    # Bind pose: no clip. The mesh as read equals the mesh skinned at rest.
    reader.ActiveClip = -1
    raw = fetch_at(reader, 0.0, 0)
    skeleton = fetch_at(reader, 0.0, 1)
    rest = fetch_at(ArmatureSkinning(Input=servermanager.OutputPort(reader, 0),  # noqa: F821
                                     Skeleton=servermanager.OutputPort(reader, 1)), 0.0)
    diag = check_same_frame("bind pose", raw, skeleton)
    a, b = mesh_points(raw), mesh_points(rest)
    worst = max(max(abs(p[k] - q[k]) for k in range(3)) for p, q in zip(a, b)) if a else 1e300
    check(len(a) == len(b) and len(a) > 0 and worst < 1e-5 * diag,
          "bind pose: the Mesh port is the mesh skinned at rest (off by %g)" % worst)
    # Posed by the clip: the skinned mesh around the posed skeleton.
    reader.ActiveClip = 0
    reader.UpdatePipelineInformation()
    steps = list(reader.TimestepValues)
    check(len(steps) >= 2 and steps[-1] > steps[0], "the clip's time steps: %s" % steps)
    t = 0.5 * (steps[0] + steps[-1])
    skin = ArmatureSkinning(Input=servermanager.OutputPort(reader, 0),  # noqa: F821
                            Skeleton=servermanager.OutputPort(reader, 1))
    posed = fetch_at(skin, t)
    check(max(max(abs(p[k] - q[k]) for k in range(3)) for p, q in zip(a, mesh_points(posed)))
          > 1e-3 * diag, "t=%g: the clip moves the mesh" % t)
    check_same_frame("t=%g" % t, posed, fetch_at(reader, t, 1))
    return skin, t


def check_weight_coloring(reader):
    reader.ActiveClip = -1
    mesh = leaves(fetch_at(reader, 0.0, 0))[0]
    skeleton = fetch_at(reader, 0.0, 1)
    names = skeleton.GetPointData().GetAbstractArray("JointName")
    joints, weights = mesh.GetPointData().GetArray("JOINTS_0"), mesh.GetPointData().GetArray("WEIGHTS_0")
    comps = joints.GetNumberOfComponents()

    def influences(v):
        acc = {}
        for k in range(comps):
            w = weights.GetComponent(v, k)
            if w > 0:
                j = int(joints.GetComponent(v, k))
                acc[j] = acc.get(j, 0.0) + w
        return acc

    joint = "leg_joint_L_2"
    index = next(i for i in range(names.GetNumberOfValues()) if names.GetValue(i) == joint)
    coloring = ArmatureSkinWeightColoring(Input=servermanager.OutputPort(reader, 0),  # noqa: F821
                                          Skeleton=servermanager.OutputPort(reader, 1),
                                          JointName=joint)
    got = leaves(fetch_at(coloring, 0.0))[0].GetPointData().GetArray("Weight")
    worst, peak = 0.0, 0.0
    for v in range(mesh.GetNumberOfPoints()):
        acc = influences(v)
        total = sum(acc.values())
        want = acc.get(index, 0.0) / total if total > 0 else 0.0
        peak = max(peak, want)
        worst = max(worst, abs(got.GetValue(v) - want))
    check(got is not None and worst < 1e-6 and peak > 0.5,
          "weight colouring of %s: off by %g (peak %g)" % (joint, worst, peak))
    coloring.Mode = "Dominant Joint"
    dominant = leaves(fetch_at(coloring, 0.0))[0].GetPointData().GetArray("DominantJoint")
    wrong = 0
    for v in range(mesh.GetNumberOfPoints()):
        acc = influences(v)
        best = max(acc.values()) if acc else None
        d = dominant.GetValue(v)
        if (best is None and d != -1) or (best is not None and acc.get(d, -1.0) != best):
            wrong += 1
    check(wrong == 0, "dominant joint colouring: %d vertices differ" % wrong)


def rotation(matrix_array, j):
    m = [matrix_array.GetComponent(j, k) for k in range(16)]
    return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]


def check_retarget(t):
    source = ArmatureglTFCharacterReader(FileName=FIGURE, ActiveClip=0)  # noqa: F821
    target = ArmatureglTFCharacterReader(FileName=FIGURE, ActiveClip=-1)  # noqa: F821
    retarget = ArmatureSkeletonRetarget(Input=servermanager.OutputPort(target, 1),  # noqa: F821
                                        Source=servermanager.OutputPort(source, 1))
    retarget.UpdatePipelineInformation()
    source.UpdatePipelineInformation()
    check(list(retarget.TimestepValues) == list(source.TimestepValues),
          "retarget time steps are the source's")
    posed = fetch_at(source, t, 1).GetPointData().GetArray("PoseWorld")
    rest = fetch_at(target, t, 1).GetPointData().GetArray("PoseWorld")
    out = fetch_at(retarget, t).GetPointData().GetArray("PoseWorld")
    n = posed.GetNumberOfTuples()
    worst = max(max(abs(a - b) for a, b in zip(rotation(out, j), rotation(posed, j)))
                for j in range(n))
    check(out.GetNumberOfTuples() == n and worst < 1e-6,
          "retarget onto itself: the clip's world rotations (off by %g)" % worst)
    moved = max(max(abs(a - b) for a, b in zip(rotation(posed, j), rotation(rest, j)))
                for j in range(n))
    check(moved > 0.1, "the clip turns joints away from rest (%g)" % moved)
    # One mapping: only that joint (and what hangs below it) turns; its parent stays at rest.
    retarget.Mappings = ["leg_joint_L_2", "leg_joint_L_2"]
    one = fetch_at(retarget, t)
    names = one.GetPointData().GetAbstractArray("JointName")
    out = one.GetPointData().GetArray("PoseWorld")
    by = {names.GetValue(j): j for j in range(n)}
    same = lambda a, b, j: max(abs(x - y) for x, y in zip(rotation(a, j), rotation(b, j)))
    check(same(out, posed, by["leg_joint_L_2"]) < 1e-6, "the mapped joint follows the source")
    check(same(out, rest, by["leg_joint_L_1"]) < 1e-9, "its unmapped parent stays at rest")


def check_automatic_retarget():
    """The CMU walk drives the figure through the automatic joint map: its names share
    nothing with the figure's, so without the map nothing would move."""
    take = ArmatureBVHReader(FileName=os.path.join(DATA, "walk.bvh"))  # noqa: F821
    target = ArmatureglTFCharacterReader(FileName=FIGURE, ActiveClip=-1)  # noqa: F821
    retarget = ArmatureSkeletonRetarget(Input=servermanager.OutputPort(target, 1),  # noqa: F821
                                        Source=take, AutomaticMapping=1,
                                        AlignBoneDirections=1)
    rest = fetch_at(target, 1.0, 1)
    out = fetch_at(retarget, 1.0)
    names = out.GetPointData().GetAbstractArray("JointName")
    by = {names.GetValue(j): j for j in range(names.GetNumberOfValues())}
    rp, op = rest.GetPointData().GetArray("PoseWorld"), out.GetPointData().GetArray("PoseWorld")
    turned = max(abs(a - b) for a, b in zip(rotation(op, by["leg_joint_L_2"]),
                                             rotation(rp, by["leg_joint_L_2"])))
    check(turned > 0.05, "the automatic map drives the figure's knee (%g)" % turned)


def check_iterative_ik():
    """CCD and FABRIK share their goal properties through a base proxy: both have them all, and
    both solve a reachable goal (the left hand pulled a fifth of the way to the shoulder)."""
    reader = ArmatureglTFCharacterReader(FileName=FIGURE, ActiveClip=-1)  # noqa: F821
    rest = fetch_at(reader, 0.0, 1)
    names = rest.GetPointData().GetAbstractArray("JointName")
    by = {names.GetValue(j): j for j in range(names.GetNumberOfValues())}
    hand, shoulder = rest.GetPoint(by["arm_joint_L_3"]), rest.GetPoint(by["arm_joint_L_1"])
    target = [hand[k] + 0.2 * (shoulder[k] - hand[k]) for k in range(3)]
    shared = ("Input", "TargetInput", "TargetPosition", "TargetPointId", "Tolerance",
              "UseJointLimits", "Effector", "Root", "ChainLength", "Goals", "MaximumIterations",
              "MaximumStepAngle", "TimestepValues")
    for name, extra in (("ArmatureCCDIK", ("AnalyticFinish",)), ("ArmatureFABRIKIK", ())):
        solver = globals()[name](Input=servermanager.OutputPort(reader, 1),
                                 Effector="arm_joint_L_3", Root="arm_joint_L_1",
                                 TargetPosition=target)
        have = set(solver.ListProperties())
        missing = [p for p in shared + extra if p not in have]
        check(not missing, "%s lacks %s" % (name, missing))
        miss = fetch_at(solver, 0.0).GetFieldData().GetArray("IKDistance").GetValue(0)
        check(miss < 1e-3, "%s: the hand misses the goal by %g" % (name, miss))
        # The same goal through the Goals property, with a pole in front of the figure, then
        # behind it: the hand stays on the target, the elbow turns toward each pole.
        solver.Effector = ""
        elbows = []
        for side in (1.0, -1.0):
            pole = [shoulder[0], shoulder[1] - 0.3, shoulder[2] + side]
            solver.Goals = ["arm_joint_L_3", "arm_joint_L_1"] + [str(v) for v in target + [1] + pole]
            out = fetch_at(solver, 0.0)
            miss = out.GetFieldData().GetArray("IKDistance").GetValue(0)
            check(out.GetFieldData().GetArray("IKDistance").GetNumberOfTuples() == 1 and miss < 1e-3,
                  "%s, Goals with a pole %g: the hand misses the goal by %g" % (name, side, miss))
            elbows.append(out.GetPoint(by["arm_joint_L_2"]))
        check(elbows[0][2] - elbows[1][2] > 0.05,
              "%s: the elbow follows the goal's pole (z %g, then %g)"
              % (name, elbows[0][2], elbows[1][2]))


def check_picture(skin, reader, t):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [400, 500]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.ViewTime = t
    body = Show(skin, view)
    body.ColorArrayName = ['POINTS', '']
    body.DiffuseColor = [0.8, 0.8, 0.8]
    body.Opacity = 0.35
    glyphs = ArmatureSkeletonGlyphs(Input=servermanager.OutputPort(reader, 1))  # noqa: F821
    bones = Show(glyphs, view)
    bones.ColorArrayName = ['POINTS', '']
    bones.DiffuseColor = [0.9, 0.45, 0.1]
    Render(view)  # the first render resets the camera: set it afterwards
    view.CameraPosition = [2.3, 1.3, 2.6]  # front right, a little above
    view.CameraFocalPoint = [0.0, 0.68, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.9
    Render(view)
    glyphs.UpdatePipeline(t)
    check(glyphs.GetDataInformation().GetNumberOfCells() > 100, "the glyph filter made bones")
    picture = os.path.join(TEMP, "TestArmatureParaViewCharacter.png")
    SaveScreenshot(picture, view, ImageResolution=[400, 500])
    if not check(BASELINE is not None and os.path.exists(BASELINE),
                 "baseline %s exists (this run's picture: %s)" % (BASELINE, picture)):
        return
    readers = []
    for path in (picture, BASELINE):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError()
    print("image difference (thresholded) %g" % error)
    check(error < 15.0, "picture differs from %s by %g" % (BASELINE, error))


def main():
    LoadPlugin(PLUGIN, ns=globals())
    for name in ("ArmatureSkeletonGlyphs", "ArmatureSkinWeightColoring",
                 "ArmatureSkeletonRetarget", "ArmatureglTFCharacterReader"):
        check(name in globals(), "the plugin defines %s" % name)
    if FAILURES:
        sys.exit(1)
    check_labels()
    reader = ArmatureglTFCharacterReader(FileName=FIGURE)  # noqa: F821
    skin, t = check_bind_and_pose(reader)
    check_weight_coloring(ArmatureglTFCharacterReader(FileName=FIGURE))  # noqa: F821
    check_retarget(t)
    check_automatic_retarget()
    check_iterative_ik()
    reader.ActiveClip = 0
    check_picture(skin, reader, t)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        sys.exit(1)
    print("armature paraview character: all checks passed")


main()
