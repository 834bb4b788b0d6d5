# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Armature ParaView plugin on a scene with a rigid and a morphed mesh.

usage: pvbatch TestArmatureParaViewScene.py PLUGIN TEMP_DIR

Writes TEMP_DIR/scene.gltf: node "Prop" holds a triangle (a mesh without a skin: rigidly
attached to its node), turned 90 degrees about z and moved by (2, 0, 0) over the clip's second
(LINEAR translation and rotation channels); node "Face" holds a quad with two morph targets
(named "lift" and "shift" in extras.targetNames) whose weights go from (0, 0) to (1, 0.5)
(a LINEAR weights channel). Through the plugin (Armature glTF Character Reader -> Armature
Skinning):
  - the Mesh port has the two blocks, named after node and mesh, in the file's node order, the
    face's with its MorphTargetNames;
  - at t = 0 the skinned blocks are the file's positions; at t = 0.25 and 0.6 (off the key
    times) the triangle has turned and moved and the quad has morphed, each to 1e-5 of the
    scene's diagonal of the closed form (slerp of the two rotations, lerp of the translation
    and of the weights) and of VTK's own vtkGLTFReader (ApplyDeformationsToGeometry, a fresh
    reader per time) run outside ParaView's pipeline.
"""

import base64
import json
import math
import os
import struct
import sys

from paraview import servermanager
from paraview.simple import ForceTime, LoadPlugin
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
from vtkmodules.vtkIOGeometry import vtkGLTFReader

FAILURES = []


def check(condition, message):
    print("ok  " if condition else "FAIL:", message)
    if not condition:
        FAILURES.append(message)
    return condition


PLUGIN, TEMP = sys.argv[1:3]
os.makedirs(TEMP, exist_ok=True)
SCENE = os.path.join(TEMP, "scene.gltf")

TRIANGLE = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
QUAD = [(3.0, 0.0, 0.0), (4.0, 0.0, 0.0), (4.0, 1.0, 0.0), (3.0, 1.0, 0.0)]
LIFT = [(0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, 0.0)]  # target 0
SHIFT = [(0.0, 0.5, 0.0)] * 4  # target 1
S45 = math.sin(math.pi / 4)


def write_scene(path):
    blob = bytearray()
    views, accessors = [], []

    def add(fmt, values, component, kind, count, bounds=None):
        while len(blob) % 4:
            blob.append(0)
        offset = len(blob)
        blob.extend(struct.pack("<%d%s" % (len(values), fmt), *values))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset})
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count,
                    "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    def vec3(points):
        flat = [c for p in points for c in p]
        return add("f", flat, 5126, "VEC3", len(points),
                   ([min(p[k] for p in points) for k in range(3)],
                    [max(p[k] for p in points) for k in range(3)]))

    tri = vec3(TRIANGLE)
    quad = vec3(QUAD)
    lift, shift = vec3(LIFT), vec3(SHIFT)
    quad_indices = add("H", [0, 1, 2, 0, 2, 3], 5123, "SCALAR", 6)
    times = add("f", [0.0, 1.0], 5126, "SCALAR", 2, ([0.0], [1.0]))
    moves = add("f", [0, 0, 0, 2, 0, 0], 5126, "VEC3", 2)
    turns = add("f", [0, 0, 0, 1, 0, 0, S45, S45], 5126, "VEC4", 2)
    weights = add("f", [0, 0, 1, 0.5], 5126, "SCALAR", 4)
    while len(blob) % 4:
        blob.append(0)
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "Prop", "mesh": 0}, {"name": "Face", "mesh": 1}],
        "meshes": [
            {"name": "prop", "primitives": [{"attributes": {"POSITION": tri}}]},
            {"name": "face", "weights": [0, 0], "extras": {"targetNames": ["lift", "shift"]},
             "primitives": [{"attributes": {"POSITION": quad}, "indices": quad_indices,
                             "targets": [{"POSITION": lift}, {"POSITION": shift}]}]},
        ],
        "animations": [{
            "name": "move",
            "channels": [
                {"sampler": 0, "target": {"node": 0, "path": "translation"}},
                {"sampler": 1, "target": {"node": 0, "path": "rotation"}},
                {"sampler": 2, "target": {"node": 1, "path": "weights"}},
            ],
            "samplers": [
                {"input": times, "output": moves, "interpolation": "LINEAR"},
                {"input": times, "output": turns, "interpolation": "LINEAR"},
                {"input": times, "output": weights, "interpolation": "LINEAR"},
            ],
        }],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(bytes(blob)).decode("ascii")}],
    }
    with open(path, "w") as f:
        json.dump(document, f)


def expected(t):
    """The closed form at time t: the turned and moved triangle, the morphed quad."""
    angle = 0.5 * math.pi * t  # slerp from the identity to 90 degrees about z
    c, s = math.cos(angle), math.sin(angle)
    prop = [(c * x - s * y + 2 * t, s * x + c * y, z) for x, y, z in TRIANGLE]
    w0, w1 = t, 0.5 * t
    face = [tuple(QUAD[i][k] + w0 * LIFT[i][k] + w1 * SHIFT[i][k] for k in range(3))
            for i in range(4)]
    return prop, face


def leaves(data):
    """(name, vtkPolyData) of the leaves of a composite dataset, in order."""
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        meta = it.GetCurrentMetaData()
        name = meta.Get(vtkCompositeDataSet.NAME()) if meta.Has(vtkCompositeDataSet.NAME()) \
            else ""
        out.append((name, it.GetCurrentDataObject()))
        it.GoToNextItem()
    return out


def points(leaf):
    return [leaf.GetPoint(i) for i in range(leaf.GetNumberOfPoints())]


def distance(a, b):
    if len(a) != len(b) or not a:
        return 1e300
    return max(math.dist(p, q) for p, q in zip(a, b))


def fetch_at(output_port, t):
    pinned = ForceTime(Input=output_port, ForcedTime=t, IgnorePipelineTime=1)
    pinned.UpdatePipeline(t)
    return servermanager.Fetch(pinned)


def vtk_reader_at(t):
    """VTK's own reader, outside ParaView's pipeline: (triangle, quad) at t (a fresh reader per
    time: VTK morphs its morphed points again on further time steps of one reader)."""
    reader = vtkGLTFReader()
    reader.SetFileName(SCENE)
    reader.ApplyDeformationsToGeometryOn()
    reader.UpdateInformation()
    reader.EnableAnimation(0)
    reader.UpdateTimeStep(t)
    found = {3: None, 4: None}
    for _, leaf in leaves(reader.GetOutput()):
        if leaf.IsA("vtkPolyData") and leaf.GetNumberOfPoints() in found:
            found[leaf.GetNumberOfPoints()] = points(leaf)
    return found[3], found[4]


def main():
    write_scene(SCENE)
    LoadPlugin(PLUGIN, ns=globals())
    reader = ArmatureglTFCharacterReader(FileName=SCENE)  # noqa: F821
    reader.ActiveClip = 0
    reader.UpdatePipelineInformation()
    steps = list(reader.TimestepValues)
    check(steps and steps[0] == 0 and steps[-1] == 1,
          "the clip's time steps %s span [0, 1]" % steps)

    bind = leaves(fetch_at(servermanager.OutputPort(reader, 0), 0.0))
    names = [name for name, _ in bind]
    check(names == ["Prop/prop/0", "Face/face/0"], "the Mesh port's blocks: %s" % names)
    if len(bind) != 2:
        return
    target_names = bind[1][1].GetFieldData().GetAbstractArray("MorphTargetNames")
    check(target_names is not None and target_names.GetNumberOfValues() == 2
          and [target_names.GetValue(i) for i in range(2)] == ["lift", "shift"],
          "the face block's MorphTargetNames are lift, shift")
    check(bind[1][1].GetPointData().GetArray("MorphPosition_1") is not None,
          "the face block carries its morph deltas")

    skin = ArmatureSkinning(Input=servermanager.OutputPort(reader, 0),  # noqa: F821
                            Skeleton=servermanager.OutputPort(reader, 1))
    diagonal = math.dist((0, 0, 0), (4, 1, 1))
    for t in (0.0, 0.25, 0.6):
        posed = leaves(fetch_at(servermanager.OutputPort(skin, 0), t))
        if not check(len(posed) == 2, "t=%g: two skinned blocks" % t):
            continue
        prop, face = points(posed[0][1]), points(posed[1][1])
        want_prop, want_face = expected(t)
        d_prop, d_face = distance(prop, want_prop), distance(face, want_face)
        check(d_prop <= 1e-5 * diagonal,
              "t=%g: the rigid triangle follows its node (off the closed form by %g)" % (t, d_prop))
        check(d_face <= 1e-5 * diagonal,
              "t=%g: the quad is morphed (off the closed form by %g)" % (t, d_face))
        if t > 0:
            check(distance(prop, TRIANGLE) > 0.1 and distance(face, QUAD) > 0.1,
                  "t=%g: both blocks moved from the file's positions" % t)
            vtk_prop, vtk_face = vtk_reader_at(t)
            check(vtk_prop is not None and distance(prop, vtk_prop) <= 1e-5 * diagonal,
                  "t=%g: the triangle as vtkGLTFReader moves it (off by %g)"
                  % (t, distance(prop, vtk_prop or [])))
            check(vtk_face is not None and distance(face, vtk_face) <= 1e-5 * diagonal,
                  "t=%g: the quad as vtkGLTFReader morphs it (off by %g)"
                  % (t, distance(face, vtk_face or [])))


main()
if FAILURES:
    print("%d check(s) failed" % len(FAILURES))
    sys.exit(1)
print("armature paraview scene: all checks passed")
