# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Python test of vtkSkeletonBlend from the wrapped `armature` package.

Two layers on a three-joint arm (the elbow bending 0 -> 90 degrees over [0, 2], and a pose
holding it at 30), crossfaded over [0.5, 1.5] with AddLayerWeightKey; an additive layer turning
the shoulder, masked to the shoulder with SetLayerMask; and a layer shifted by one second with
VTK's vtkTemporalShiftScale. Each checked against the closed form of the blend.
"""

import math
import sys

import armature
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersHybrid import vtkTemporalShiftScale

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def angle_z(skeleton, joint):
    pose = skeleton.GetPointData().GetArray("PoseLocal")
    return math.degrees(math.atan2(pose.GetComponent(joint, 4), pose.GetComponent(joint, 0)))


def nlerp_z(a, wa, b, wb):
    """The angle of the normalised weighted sum of two rotations about z (degrees)."""
    s = wa * math.sin(math.radians(a) / 2) + wb * math.sin(math.radians(b) / 2)
    c = wa * math.cos(math.radians(a) / 2) + wb * math.cos(math.radians(b) / 2)
    return math.degrees(2 * math.atan2(s, c))


arm = armature.vtkSkeletonBuilder()
arm.AddJoint("upper_arm", None, 0, 0, 0)
arm.AddJoint("forearm", "upper_arm", 4, 0, 0)
arm.AddJoint("hand", "forearm", 3, 0, 0)

bend = armature.vtkKeyframeAnimation()
bend.SetInputConnection(arm.GetOutputPort())
bend.AddRotationKey("forearm", 0.0, 0, 0, 0, 1)
bend.AddRotationKey("forearm", 2.0, 90, 0, 0, 1)
held = armature.vtkKeyframeAnimation()
held.SetInputConnection(arm.GetOutputPort())
held.AddRotationKey("forearm", 0.0, 30, 0, 0, 1)

blend = armature.vtkSkeletonBlend()
blend.AddInputConnection(bend.GetOutputPort())
blend.AddInputConnection(held.GetOutputPort())
for layer, (w0, w1) in enumerate(((1.0, 0.0), (0.0, 1.0))):
    blend.AddLayerWeightKey(layer, 0.5, w0)
    blend.AddLayerWeightKey(layer, 1.5, w1)

blend.UpdateInformation()
steps = blend.GetOutputInformation(0).Get(SDDP.TIME_STEPS())
check(list(steps) == [0.0, 0.5, 1.5, 2.0], "time steps %s" % (steps,))
for t in (0.25, 0.75, 1.0, 1.25, 1.75):
    blend.UpdateTimeStep(t)
    w1 = min(max(t - 0.5, 0.0), 1.0)
    want = nlerp_z(min(t, 2.0) * 45.0, 1.0 - w1, 30.0, w1)
    got = angle_z(blend.GetOutput(), 1)
    check(abs(got - want) < 1e-9, "t=%g: elbow %.12f, expected %.12f" % (t, got, want))

# Additive: +90 degrees at the shoulder at weight 0.5 (45 degrees), the elbow masked out.
turn = armature.vtkKeyframeAnimation()
turn.SetInputConnection(arm.GetOutputPort())
turn.AddRotationKey("upper_arm", 0.0, 90, 0, 0, 1)
turn.AddRotationKey("forearm", 0.0, 20, 0, 0, 1)
blend.AddInputConnection(turn.GetOutputPort())
blend.SetLayerModeToAdditive(2)
blend.SetLayerWeight(2, 0.5)
blend.SetLayerMask(2, "forearm", 0.0, True)
blend.UpdateTimeStep(1.0)
out = blend.GetOutput()
check(abs(angle_z(out, 0) - 45.0) < 1e-9, "additive shoulder %g" % angle_z(out, 0))
check(abs(angle_z(out, 1) - nlerp_z(45.0, 0.5, 30.0, 0.5)) < 1e-9,
      "masked elbow %g" % angle_z(out, 1))

# A layer shifted by 1 s: the blend of it alone at t is the clip at t - 1.
shift = vtkTemporalShiftScale()
shift.SetInputConnection(bend.GetOutputPort())
shift.SetPreShift(1.0)
shifted = armature.vtkSkeletonBlend()
shifted.AddInputConnection(shift.GetOutputPort())
shifted.UpdateTimeStep(2.0)
check(abs(angle_z(shifted.GetOutput(), 1) - 45.0) < 1e-9,
      "shifted layer at t=2: %g" % angle_z(shifted.GetOutput(), 1))

if FAILURES:
    print("%d failure(s)" % len(FAILURES))
    sys.exit(1)
print("blend: all checks passed")
