# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Python test of the writers from the wrapped `armature` package.

A three-joint arm whose elbow bends 0 -> 90 degrees over [0, 2] (vtkKeyframeAnimation) is
written as .glb by vtkGLTFCharacterWriter and as .bvh at 0.5 s per frame by vtkBVHWriter, then
read back by vtkGLTFCharacterReader and vtkBVHReader: the clip, the frames and the hand's
position against the closed form (4 + 3 cos a, 3 sin a, 0) with a = 45 t degrees. A write into
a missing folder reports an error and writes nothing.
"""

import math
import os
import sys
import tempfile

import armature
from vtkmodules.vtkCommonCore import vtkCommand

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def hand(skeleton, name="hand"):
    names = skeleton.GetPointData().GetAbstractArray("JointName")
    for j in range(skeleton.GetNumberOfPoints()):
        if names.GetValue(j) == name:
            return skeleton.GetPoint(j)
    return None


def expected(t):
    a = math.radians(45.0 * min(max(t, 0.0), 2.0))
    return (4 + 3 * math.cos(a), 3 * math.sin(a), 0.0)


arm = armature.vtkSkeletonBuilder()
arm.AddJoint("upper_arm", None, 0, 0, 0)
arm.AddJoint("forearm", "upper_arm", 4, 0, 0)
arm.AddJoint("hand", "forearm", 3, 0, 0)
bend = armature.vtkKeyframeAnimation()
bend.SetInputConnection(arm.GetOutputPort())
bend.AddRotationKey("forearm", 0.0, 0, 0, 0, 1)
bend.AddRotationKey("forearm", 2.0, 90, 0, 0, 1)

folder = tempfile.mkdtemp(prefix="armature-writers-")
glb = os.path.join(folder, "arm.glb")
writer = armature.vtkGLTFCharacterWriter()
writer.SetInputConnection(bend.GetOutputPort())
writer.SetFileName(glb)
check(writer.Write() == 1 and os.path.exists(glb), "the .glb was not written")
with open(glb, "rb") as f:
    check(f.read(4) == b"glTF", "not a .glb file")

reader = armature.vtkGLTFCharacterReader()
reader.SetFileName(glb)
reader.UpdateInformation()
check(reader.GetNumberOfClips() == 1, "clips: %d" % reader.GetNumberOfClips())
for t in (0.0, 0.7, 1.0, 2.0):
    reader.UpdateTimeStep(t)
    p = hand(reader.GetSkeletonOutput())
    want = expected(t)
    check(p is not None and max(abs(p[i] - want[i]) for i in range(3)) < 1e-5,
          "glTF t=%g: hand %s, expected %s" % (t, p, want))

bvh = os.path.join(folder, "arm.bvh")
bvhWriter = armature.vtkBVHWriter()
bvhWriter.SetInputConnection(bend.GetOutputPort())
bvhWriter.SetFileName(bvh)
bvhWriter.SetFrameTime(0.5)
check(bvhWriter.Write() == 1, "the .bvh was not written")
take = armature.vtkBVHReader()
take.SetFileName(bvh)
take.UpdateInformation()
check(take.GetNumberOfFrames() == 5, "frames: %d" % take.GetNumberOfFrames())
for f in range(5):
    take.UpdateTimeStep(0.5 * f)
    # The hand, a leaf, is an End Site, which BVH readers name after its parent.
    p = hand(take.GetOutput(), "forearm_End")
    want = expected(0.5 * f)
    check(p is not None and max(abs(p[i] - want[i]) for i in range(3)) < 1e-9,
          "BVH frame %d: hand %s, expected %s" % (f, p, want))

errors = []
bad = armature.vtkGLTFCharacterWriter()
bad.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: errors.append(event))
bad.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, event: None)
bad.SetInputConnection(bend.GetOutputPort())
missing = os.path.join(folder, "no such folder", "arm.glb")
bad.SetFileName(missing)
bad.Write()
check(errors and not os.path.exists(missing), "no error for a missing folder")

for name in os.listdir(folder):
    os.remove(os.path.join(folder, name))
os.rmdir(folder)
if FAILURES:
    sys.exit(1)
print("writers: all checks passed")
