#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Skin the sample arm from Python with the `armature` package.

Builds a three-joint arm (upper arm, forearm 4 long, hand 3 long), a clip that bends the elbow
to 90 degrees and the wrist to -45 over two seconds, a tube mesh weighted to the bones (a
50/50 blend across each joint), and skins the tube at a few times. Prints where the tip of the
hand (the centre of the last ring) goes; with --out DIR also writes the skeleton and the
skinned tube at each time as .vtp files (open them in ParaView).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/skin_arm.py
"""

import argparse
import math
import os

import armature
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def make_arm():
    arm = armature.vtkSkeletonBuilder()
    arm.AddJoint("upper_arm", None, 0, 0, 0)
    arm.AddJoint("forearm", "upper_arm", 4, 0, 0)  # to-parent translation (M_ip)
    arm.AddJoint("hand", "forearm", 3, 0, 0)
    clip = armature.vtkKeyframeAnimation()
    clip.SetInputConnection(arm.GetOutputPort())
    clip.SetClipName("bend")
    clip.AddRotationKey("forearm", 0.0, 0, 0, 0, 1)  # time, degrees, axis
    clip.AddRotationKey("forearm", 2.0, 90, 0, 0, 1)
    clip.AddRotationKey("hand", 0.0, 0, 0, 0, 1)
    clip.AddRotationKey("hand", 2.0, -45, 0, 0, 1)
    return arm, clip


def ring_weights(x):
    """(upper arm, forearm, hand) weights: rigid along each bone, 50/50 near each joint."""
    if abs(x - 4.0) < 0.3:
        return (0.5, 0.5, 0.0)
    if abs(x - 7.0) < 0.3:
        return (0.0, 0.5, 0.5)
    return (1.0, 0.0, 0.0) if x < 4 else ((0.0, 1.0, 0.0) if x < 7 else (0.0, 0.0, 1.0))


def make_tube(rings=17, sides=16, radius=0.4):
    points = vtkPoints()
    joints = vtkUnsignedCharArray()
    joints.SetName("JOINTS_0")
    joints.SetNumberOfComponents(4)
    weights = vtkFloatArray()
    weights.SetName("WEIGHTS_0")
    weights.SetNumberOfComponents(4)
    normals = vtkFloatArray()
    normals.SetName("Normals")
    normals.SetNumberOfComponents(3)
    for r in range(rings):
        x = 8.0 * r / (rings - 1)
        w = ring_weights(x)
        for s in range(sides):
            a = 2 * math.pi * s / sides
            points.InsertNextPoint(x, radius * math.cos(a), radius * math.sin(a))
            normals.InsertNextTuple3(0, math.cos(a), math.sin(a))
            joints.InsertNextTuple4(0, 1, 2, 0)
            weights.InsertNextTuple4(w[0], w[1], w[2], 0)
    quads = vtkCellArray()
    for r in range(rings - 1):
        for s in range(sides):
            quads.InsertNextCell(4)
            for pid in (r * sides + s, r * sides + (s + 1) % sides,
                        (r + 1) * sides + (s + 1) % sides, (r + 1) * sides + s):
                quads.InsertCellPoint(pid)
    tube = vtkPolyData()
    tube.SetPoints(points)
    tube.SetPolys(quads)
    tube.GetPointData().AddArray(joints)
    tube.GetPointData().AddArray(weights)
    tube.GetPointData().SetNormals(normals)
    return tube, sides


def write(data, path):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="write skeleton_T.vtp and skin_T.vtp files here")
    args = parser.parse_args()

    _, clip = make_arm()
    tube, sides = make_tube()
    skin = armature.vtkSkinningFilter()
    skin.SetInputData(tube)
    skin.SetSkeletonConnection(clip.GetOutputPort())
    if args.out:
        os.makedirs(args.out, exist_ok=True)

    for t in (0.0, 0.5, 1.0, 1.5, 2.0):
        skin.UpdateTimeStep(t)  # poses the skeleton at t and skins the tube with it
        out = skin.GetOutput()
        last = out.GetNumberOfPoints() - sides
        tip = [sum(out.GetPoint(last + s)[k] for s in range(sides)) / sides for k in range(3)]
        tip = [round(v, 4) + 0.0 for v in tip]  # no "-0.0000"
        print("t=%.2f tip=(%.4f, %.4f, %.4f)" % (t, tip[0], tip[1], tip[2]))
        if args.out:
            write(out, os.path.join(args.out, "skin_%.2f.vtp" % t))
            write(clip.GetOutput(), os.path.join(args.out, "skeleton_%.2f.vtp" % t))


if __name__ == "__main__":
    main()
