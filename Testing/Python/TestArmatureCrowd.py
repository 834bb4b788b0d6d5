# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Python test of crowds through vtkSkinningFilter (docs/DataContract.md, "Crowds").

A three-joint arm whose elbow bends 0 -> 90 degrees over [0, 2]; a two-point character, one point
on the upper arm at (2, 0, 0) and one on the forearm at (6, 0, 0). Each block of a crowd is
posed on its own, by its PoseTime / PoseTimeOffset on one animated skeleton, or by its own
skeleton in a composite of skeletons; the forearm point is checked against the closed form
(4, 0, 0) + Rz(theta) (2, 0, 0), theta = 45 t degrees. Then a NaN time is an error.
"""

import math
import sys

import armature
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonCore import vtkUnsignedShortArray
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkPolyData

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


arm = armature.vtkSkeletonBuilder()
arm.AddJoint("upper_arm", None, 0, 0, 0)
arm.AddJoint("forearm", "upper_arm", 4, 0, 0)
arm.AddJoint("hand", "forearm", 3, 0, 0)
bend = armature.vtkKeyframeAnimation()
bend.SetInputConnection(arm.GetOutputPort())
bend.AddRotationKey("forearm", 0.0, 0, 0, 0, 1)
bend.AddRotationKey("forearm", 2.0, 90, 0, 0, 1)

character = vtkPolyData()
points = vtkPoints()
points.InsertNextPoint(2, 0, 0)
points.InsertNextPoint(6, 0, 0)
character.SetPoints(points)
joints = vtkUnsignedShortArray()
joints.SetName("JOINTS_0")
joints.SetNumberOfComponents(4)
weights = vtkFloatArray()
weights.SetName("WEIGHTS_0")
weights.SetNumberOfComponents(4)
for joint in (0, 1):
    joints.InsertNextTuple4(joint, 0, 0, 0)
    weights.InsertNextTuple4(1, 0, 0, 0)
character.GetPointData().AddArray(joints)
character.GetPointData().AddArray(weights)


def block(name=None, value=None):
    b = vtkPolyData()
    b.ShallowCopy(character)
    if name:
        a = vtkDoubleArray()
        a.SetName(name)
        a.InsertNextValue(value)
        b.GetFieldData().AddArray(a)
    return b


def expected(t):
    theta = math.radians(45 * min(max(t, 0), 2))
    return (4 + 2 * math.cos(theta), 2 * math.sin(theta), 0)


def close(p, q):
    return max(abs(a - b) for a, b in zip(p, q)) < 1e-5


# One skeleton, a time per block.
crowd = vtkMultiBlockDataSet()
timed = [("PoseTime", 0.0, 0.0), ("PoseTime", 1.0, 1.0), ("PoseTimeOffset", 1.0, 1.5),
         (None, None, 0.5), ("PoseTimeOffset", -0.5, 0.0)]
for i, (name, value, _) in enumerate(timed):
    crowd.SetBlock(i, block(name, value))
check(armature.vtkSkinningFilter.GetPoseTimeArrayName() == "PoseTime", "PoseTime's name")
skin = armature.vtkSkinningFilter()
skin.SetInputData(crowd)
skin.SetSkeletonConnection(bend.GetOutputPort())
skin.UpdateTimeStep(0.5)
out = skin.GetOutputDataObject(0)
for i, (_, _, t) in enumerate(timed):
    b = out.GetBlock(i)
    check(close(b.GetPoint(1), expected(t)),
          "time block %d: %s, expected %s" % (i, b.GetPoint(1), expected(t)))
    check(close(b.GetPoint(0), (2, 0, 0)), "time block %d: the upper arm point stays" % i)
    at = b.GetFieldData().GetArray("SkinnedAtTime").GetValue(0)
    check(abs(at - t) < 1e-12, "time block %d skinned at %g, expected %g" % (i, at, t))

# A composite of skeletons, one per block.
skeletons = vtkMultiBlockDataSet()
mesh = vtkMultiBlockDataSet()
times = [0.25, 1.75, 2.0]
for i, t in enumerate(times):
    bend.UpdateTimeStep(t)
    s = vtkPolyData()
    s.DeepCopy(bend.GetOutput())
    skeletons.SetBlock(i, s)
    mesh.SetBlock(i, block())
per = armature.vtkSkinningFilter()
per.SetInputData(mesh)
per.SetSkeletonData(skeletons)
per.Update()
out = per.GetOutputDataObject(0)
for i, t in enumerate(times):
    p = out.GetBlock(i).GetPoint(1)
    check(close(p, expected(t)), "skeleton block %d: %s, expected %s" % (i, p, expected(t)))

# A NaN time: an error naming the block and the array, no output.
errors = []
bad = vtkMultiBlockDataSet()
bad.SetBlock(0, block("PoseTime", float("nan")))
skin.SetInputData(bad)
skin.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
skin.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
skin.UpdateTimeStep(0.5)
check(len(errors) > 0, "a NaN PoseTime is an error")
check(skin.GetOutputDataObject(0).GetNumberOfPoints() == 0, "a NaN PoseTime gives no output")

if FAILURES:
    print("%d checks failed" % len(FAILURES))
    sys.exit(1)
print("crowd: all checks passed")
