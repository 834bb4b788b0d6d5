# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""File > Save Data of the Armature plugin under pvbatch: the glTF character and BVH writer
proxies. A skeleton read by the plugin's readers is offered both writers (and polydata that is
no skeleton neither), SaveData writes through them, and the files read back with the plugin's
readers give the source's joint names, clips, durations and joint positions (1e-5 of the
skeleton's size from a glTF source, 1e-9 from walk.bvh to BVH and to glTF, whose float64 key
copies the reader uses); Fox.glb's mesh keeps its texture
(the PNG bytes the mesh carries in its field data). The written .glb files go through
the Khronos glTF-Validator when the test is given node, validate.js and the validator's
node_modules (--validator NODE SCRIPT MODULES).

Usage: pvbatch TestArmatureParaViewWriters.py PLUGIN DATA TEMP [--validator NODE JS MODULES]
"""
import math
import os
import subprocess
import sys

from paraview import servermanager
from paraview.simple import ForceTime, LoadPlugin, ProgrammableSource, SaveData, Sphere
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)
    return condition


args = sys.argv[1:]
VALIDATOR = None
if "--validator" in args:
    i = args.index("--validator")
    VALIDATOR = args[i + 1:i + 4]
    args = args[:i] + args[i + 4:]
PLUGIN, DATA, TEMP = args[:3]
os.makedirs(TEMP, exist_ok=True)
FIGURE = os.path.join(DATA, "RiggedFigure.gltf")
WALK = os.path.join(DATA, "walk.bvh")


def fetch_at(proxy, t, port=0):
    pinned = ForceTime(Input=servermanager.OutputPort(proxy, port), ForcedTime=t,
                       IgnorePipelineTime=1)
    pinned.UpdatePipeline(t)
    return servermanager.Fetch(pinned)


def joints(skeleton):
    """{joint name: world position}, and the names in order."""
    names = skeleton.GetPointData().GetAbstractArray("JointName")
    order = [names.GetValue(j) for j in range(names.GetNumberOfValues())]
    return {n: skeleton.GetPoint(j) for j, n in enumerate(order)}, order


def clip_names(skeleton):
    names = skeleton.GetFieldData().GetAbstractArray("ClipNames")
    return [names.GetValue(k) for k in range(names.GetNumberOfValues())] if names else []


def size(skeleton):
    b = skeleton.GetBounds()
    return math.sqrt(sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)))


def writer_for(filename, proxy, port):
    """The XML name of the writer File > Save Data picks for that file and output port."""
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
    if factory.GetNumberOfRegisteredPrototypes() == 0:
        factory.UpdateAvailableWriters()
    writer = factory.CreateWriter(filename, proxy.SMProxy, port)
    if writer is None:
        return None
    name = writer.GetXMLName()
    writer.UnRegister(None)
    return name


def file_types(types):
    """{description: set of extensions} of a file dialog's filter, "A(*.a *.b );;B(*.c )"."""
    out = {}
    for entry in types.split(";;"):
        label, _, pattern = entry.partition("(")
        out[label.strip()] = {e.strip().lstrip("*.") for e in pattern.rstrip(")").split()}
    return out


def select_clip(proxy, k):
    """ActiveClip k on a reader that has the property (the BVH reader has one clip)."""
    if "ActiveClip" in proxy.ListProperties():
        proxy.ActiveClip = k


def check_factory():
    """The Save Data dialog's types for a skeleton, and what a sphere is offered."""
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
    factory.UpdateAvailableWriters()
    reader = ArmatureBVHReader(FileName=WALK)  # noqa: F821
    reader.UpdatePipeline()
    types = factory.GetSupportedFileTypes(reader.SMProxy, 0)
    offered = file_types(types)
    for label, extensions in (("Armature glTF Character", {"gltf", "glb"}),
                              ("Armature BVH", {"bvh"})):
        check(offered.get(label) == extensions,
              "Save Data offers '%s' %s for a skeleton (%s)" % (label, extensions, types))
    for name, want in (("x.glb", "ArmatureGLTFCharacterWriter"),
                       ("x.gltf", "ArmatureGLTFCharacterWriter"),
                       ("x.bvh", "ArmatureBVHWriter")):
        got = writer_for(name, reader, 0)
        check(got == want, "%s of a skeleton is written by %s (got %s)" % (name, want, got))
    sphere = Sphere()
    sphere.UpdatePipeline()
    types = factory.GetSupportedFileTypes(sphere.SMProxy, 0)
    check("Armature" not in types, "a sphere (no skeleton) is not offered the Armature writers "
          "(%s)" % types)
    figure = ArmatureglTFCharacterReader(FileName=FIGURE)  # noqa: F821
    figure.UpdatePipeline()
    types = factory.GetSupportedFileTypes(figure.SMProxy, 0)
    check("Armature" not in types, "the character's mesh port is not offered the skeleton "
          "writers (%s)" % types)


def compare_skeletons(label, source, source_port, copy, copy_port, tolerance, times):
    """Joint names, clip names, each clip's time range and world positions at `times` of each
    clip (fractions of its range)."""
    select_clip(source, 0)
    select_clip(copy, 0)
    first = fetch_at(source, 0.0, source_port)
    want, want_order = joints(first)
    got, got_order = joints(fetch_at(copy, 0.0, copy_port))
    check(got_order == want_order, "%s: joint names %s, want %s" % (label, got_order, want_order))
    clips = clip_names(first)
    check(len(clips) > 0, "%s: the source has clips" % label)
    check(clip_names(fetch_at(copy, 0.0, copy_port)) == clips,
          "%s: clips %s, want %s" % (label, clip_names(fetch_at(copy, 0.0, copy_port)), clips))
    scale = size(first)
    check(scale > 0, "%s: the skeleton has a size" % label)
    worst, moved = 0.0, 0.0
    for k in range(len(clips)):
        select_clip(source, k)
        select_clip(copy, k)
        source.UpdatePipelineInformation()
        copy.UpdatePipelineInformation()
        a, b = list(source.TimestepValues), list(copy.TimestepValues)
        if not check(len(a) >= 2 and len(b) >= 2, "%s clip %d: time steps" % (label, k)):
            continue
        check(abs(a[0] - b[0]) < 1e-6 and abs(a[-1] - b[-1]) < 1e-6,
              "%s clip %d: time range [%g, %g], want [%g, %g]" % (label, k, b[0], b[-1], a[0],
                                                                  a[-1]))
        for f in times:
            t = a[0] + f * (a[-1] - a[0])
            want, _ = joints(fetch_at(source, t, source_port))
            got, _ = joints(fetch_at(copy, t, copy_port))
            if f == times[0]:
                start = want
            moved = max([moved] + [max(abs(p[i] - start[n][i]) for i in range(3))
                                   for n, p in want.items()])
            for name, p in want.items():
                q = got.get(name)
                off = max(abs(p[i] - q[i]) for i in range(3)) if q else 1e300
                worst = max(worst, off)
    check(moved > 1e-2 * scale, "%s: the clips move the joints (%g)" % (label, moved))
    check(worst <= tolerance * scale,
          "%s: joint positions off by %g (%g of the size, allowed %g)" % (label, worst,
                                                                          worst / scale,
                                                                          tolerance))
    print("%s: %d joints, %d clip(s), worst joint offset %g of the size" %
          (label, len(want_order), len(clips), worst / scale))


def mesh_points(data):
    out = []
    it = data.NewIterator() if data.IsA("vtkCompositeDataSet") else None
    leaves = []
    if it:
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            leaves.append(it.GetCurrentDataObject())
            it.GoToNextItem()
    else:
        leaves = [data]
    for leaf in leaves:
        out.extend(leaf.GetPoint(i) for i in range(leaf.GetNumberOfPoints()))
    return out


def validate(path):
    if VALIDATOR is None:
        print("glTF-Validator not given: %s not validated" % path)
        return
    node, script, modules = VALIDATOR
    env = dict(os.environ, NODE_PATH=modules)
    run = subprocess.run([node, script, path], env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True)
    print(run.stdout.strip())
    check(run.returncode == 0, "glTF-Validator on %s: exit %d" % (path, run.returncode))


def check_gltf():
    """RiggedFigure.gltf (skeleton and mesh) to .glb and .gltf and back."""
    source = ArmatureglTFCharacterReader(FileName=FIGURE)  # noqa: F821
    times = (0.0, 0.3, 0.55, 1.0)
    glb = os.path.join(TEMP, "figure.glb")
    for old in (glb, os.path.join(TEMP, "figure.gltf")):
        if os.path.exists(old):
            os.remove(old)
    SaveData(glb, proxy=servermanager.OutputPort(source, 1),
             Mesh=servermanager.OutputPort(source, 0))
    if not check(os.path.exists(glb), "SaveData wrote %s" % glb):
        return
    with open(glb, "rb") as f:
        check(f.read(4) == b"glTF", "%s is binary glTF" % glb)
    copy = ArmatureglTFCharacterReader(FileName=glb)  # noqa: F821
    compare_skeletons("RiggedFigure -> .glb", source, 1, copy, 1, 1e-5, times)
    source.ActiveClip = -1
    copy.ActiveClip = -1
    a, b = mesh_points(fetch_at(source, 0.0, 0)), mesh_points(fetch_at(copy, 0.0, 0))
    scale = size(fetch_at(source, 0.0, 1))
    worst = max(max(abs(p[k] - q[k]) for k in range(3)) for p, q in zip(a, b)) if a else 1e300
    check(len(a) == len(b) and len(a) > 0 and worst < 1e-5 * scale,
          "the .glb's mesh: %d points (want %d), off by %g" % (len(b), len(a), worst))
    validate(glb)

    # Without the mesh, embedded .gltf: skeleton and clips only.
    gltf = os.path.join(TEMP, "figure.gltf")
    SaveData(gltf, proxy=servermanager.OutputPort(source, 1))
    if check(os.path.exists(gltf), "SaveData wrote %s" % gltf):
        with open(gltf) as f:
            check(f.read(1) == "{", "%s is JSON glTF" % gltf)
        copy = ArmatureglTFCharacterReader(FileName=gltf)  # noqa: F821
        compare_skeletons("RiggedFigure -> .gltf (no mesh)", source, 1, copy, 1, 1e-5, times)
        copy.ActiveClip = -1
        check(len(mesh_points(fetch_at(copy, 0.0, 0))) == 0, "no mesh written without Mesh")
        validate(gltf)
    # EmbedBuffers off: the buffer beside the .gltf (from a reader of its own: the one above
    # has had its ActiveClip changed back and forth).
    source = ArmatureglTFCharacterReader(FileName=FIGURE)  # noqa: F821
    apart = os.path.join(TEMP, "figure_apart.gltf")
    if os.path.exists(apart + ".bin"):
        os.remove(apart + ".bin")
    for old in (apart, os.path.join(TEMP, "figure_apart.bin")):
        if os.path.exists(old):
            os.remove(old)
    SaveData(apart, proxy=servermanager.OutputPort(source, 1),
             Mesh=servermanager.OutputPort(source, 0), EmbedBuffers=0)
    beside = [f for f in os.listdir(TEMP) if f.startswith("figure_apart") and f.endswith(".bin")]
    check(os.path.exists(apart) and beside, "EmbedBuffers off: %s and a .bin beside it (%s)"
          % (apart, beside))
    if beside:
        copy = ArmatureglTFCharacterReader(FileName=apart)  # noqa: F821
        compare_skeletons("RiggedFigure -> .gltf + .bin", source, 1, copy, 1, 1e-5, times)


def image_bytes(mesh, name="GLTFImage_0"):
    """The bytes of a mesh composite's image field array, or None."""
    array = mesh.GetFieldData().GetAbstractArray(name) if mesh else None
    return bytes(array.GetValue(i) for i in range(array.GetNumberOfValues())) if array else None


def first_block(mesh):
    it = mesh.NewIterator()
    it.InitTraversal()
    return it.GetCurrentDataObject() if not it.IsDoneWithTraversal() else None


def check_textured():
    """Fox.glb's mesh and skeleton saved as .glb: the texture comes with it (the images travel
    in the mesh's field data), its PNG bytes unchanged, without a warning."""
    source = ArmatureglTFCharacterReader(FileName=os.path.join(DATA, "Fox.glb"))  # noqa: F821
    out = os.path.join(TEMP, "fox.glb")
    if os.path.exists(out):
        os.remove(out)
    previous = vtkOutputWindow.GetInstance()
    log = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(log)
    try:
        SaveData(out, proxy=servermanager.OutputPort(source, 1),
                 Mesh=servermanager.OutputPort(source, 0))
    finally:
        vtkOutputWindow.SetInstance(previous)
    check("left out" not in log.GetOutput(),
          "Fox.glb -> .glb: no texture left out (%s)" % log.GetOutput().strip())
    if not check(os.path.exists(out), "SaveData wrote %s" % out):
        return
    copy = ArmatureglTFCharacterReader(FileName=out)  # noqa: F821
    a, b = fetch_at(source, 0.0, 0), fetch_at(copy, 0.0, 0)
    png = image_bytes(a)
    check(png is not None and png[1:4] == b"PNG", "the reader's mesh carries Fox's PNG bytes")
    check(image_bytes(b) == png, "the written .glb holds the same PNG bytes")
    block = first_block(b)
    check(block is not None and block.GetFieldData().GetArray("BaseColorTexture") is not None,
          "the written fox's block has its base colour texture")
    print("Fox.glb -> .glb through Save Data: %d PNG bytes kept" % len(png or b""))
    validate(out)


def check_bvh():
    """walk.bvh to .bvh and to .glb (1e-9: the glTF carries float64 copies of its keys)."""
    source = ArmatureBVHReader(FileName=WALK)  # noqa: F821
    out = os.path.join(TEMP, "walk.bvh")
    if os.path.exists(out):
        os.remove(out)
    SaveData(out, proxy=source)
    if check(os.path.exists(out), "SaveData wrote %s" % out):
        with open(out) as f:
            check(f.readline().strip() == "HIERARCHY", "%s is BVH" % out)
        copy = ArmatureBVHReader(FileName=out)  # noqa: F821
        source.UpdatePipelineInformation()
        copy.UpdatePipelineInformation()
        a, b = list(source.TimestepValues), list(copy.TimestepValues)
        check(len(a) == len(b), "BVH -> BVH: %d frames, want %d" % (len(b), len(a)))
        compare_skeletons("walk.bvh -> .bvh", source, 0, copy, 0, 1e-9,
                          (0.0, 0.1, 0.25, 0.5, 0.77, 1.0))
    # The writer's properties reach it: another rotation order, the same motion.
    os.makedirs(os.path.join(TEMP, "xyz"), exist_ok=True)
    xyz = os.path.join(TEMP, "xyz", "walk.bvh")  # the reader names the clip after the file
    SaveData(xyz, proxy=source, RotationOrder="XYZ")
    if check(os.path.exists(xyz), "SaveData wrote %s" % xyz):
        with open(xyz) as f:
            channels = [line.split()[-3:] for line in f if line.strip().startswith("CHANNELS")]
        check(channels and all(c == ["Xrotation", "Yrotation", "Zrotation"] for c in channels),
              "RotationOrder XYZ: every joint's rotation channels are X Y Z (%s)" % channels[:2])
        copy = ArmatureBVHReader(FileName=xyz)  # noqa: F821
        compare_skeletons("walk.bvh -> XYZ .bvh", source, 0, copy, 0, 1e-9, (0.0, 0.25, 0.5, 1.0))
    glb = os.path.join(TEMP, "walk.glb")
    if os.path.exists(glb):
        os.remove(glb)
    SaveData(glb, proxy=source)
    if check(os.path.exists(glb), "SaveData wrote %s" % glb):
        copy = ArmatureglTFCharacterReader(FileName=glb)  # noqa: F821
        compare_skeletons("walk.bvh -> .glb", source, 0, copy, 1, 1e-9, (0.0, 0.33, 0.5, 1.0))
        validate(glb)


def check_baked():
    """A pose computed in the pipeline (walk.bvh retargeted onto the figure) baked into one clip
    named BakedClipName (Bake "Always"; the retarget drops the figure's own clips, so the
    default would bake too, and "Never" writes no clip): the retarget's time range, and at its
    time steps the retarget's joint positions."""
    take = ArmatureBVHReader(FileName=WALK)  # noqa: F821
    figure = ArmatureglTFCharacterReader(FileName=FIGURE, ActiveClip=-1)  # noqa: F821
    retarget = ArmatureSkeletonRetarget(Input=servermanager.OutputPort(figure, 1),  # noqa: F821
                                        Source=take, AutomaticMapping=1, AlignBoneDirections=1)
    out = os.path.join(TEMP, "retargeted.glb")
    if os.path.exists(out):
        os.remove(out)
    SaveData(out, proxy=retarget, Bake="Always", BakedClipName="walk")
    if not check(os.path.exists(out), "SaveData wrote %s" % out):
        return
    copy = ArmatureglTFCharacterReader(FileName=out, ActiveClip=0)  # noqa: F821
    retarget.UpdatePipelineInformation()
    copy.UpdatePipelineInformation()
    steps, got_steps = list(retarget.TimestepValues), list(copy.TimestepValues)
    check(len(steps) >= 2 and len(got_steps) >= 2 and abs(steps[0] - got_steps[0]) < 1e-6
          and abs(steps[-1] - got_steps[-1]) < 1e-6,
          "baked: time range %s, want the retarget's %s" % (got_steps[::len(got_steps) - 1],
                                                            steps[::len(steps) - 1]))
    first = fetch_at(copy, steps[0], 1)
    check(clip_names(first) == ["walk"], "baked: one clip 'walk' (%s)" % clip_names(first))
    scale = size(fetch_at(figure, 0.0, 1))
    worst, moved, start = 0.0, 0.0, None
    for t in (steps[0], steps[len(steps) // 3], steps[len(steps) // 2], steps[-1]):
        want, order = joints(fetch_at(retarget, t))
        got, _ = joints(fetch_at(copy, t, 1))
        start = start or want
        for name, p in want.items():
            q = got.get(name)
            worst = max(worst, max(abs(p[i] - q[i]) for i in range(3)) if q else 1e300)
            moved = max(moved, max(abs(p[i] - start[name][i]) for i in range(3)))
    check(moved > 1e-2 * scale, "baked: the retargeted walk moves the joints (%g)" % moved)
    check(worst < 1e-5 * scale, "baked: joint positions off by %g of the size" % (worst / scale))
    print("retargeted walk baked: %d keys, worst joint offset %g of the size" %
          (len(got_steps), worst / scale))
    validate(out)


NOT_A_SKELETON = """
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
out = self.GetPolyDataOutput()
points = vtkPoints()
points.InsertNextPoint(0, 0, 0)
out.SetPoints(points)
matrix = vtkDoubleArray()
matrix.SetName("RestLocal")
matrix.SetNumberOfComponents(16)
matrix.InsertNextTuple([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
out.GetPointData().AddArray(matrix)
"""


def check_not_a_skeleton():
    """Polydata with a matrix array but no JointName passes ParaView's domain; the writers
    refuse it naming JointName, and an existing file of that name is left as it was."""
    source = ProgrammableSource(OutputDataSetType="vtkPolyData", Script=NOT_A_SKELETON)
    source.UpdatePipeline()
    previous = vtkOutputWindow.GetInstance()  # the Python reference keeps it alive
    try:
        for name in ("kept.glb", "kept.bvh"):
            path = os.path.join(TEMP, name)
            with open(path, "wb") as f:
                f.write(b"kept")
            log = vtkStringOutputWindow()
            vtkOutputWindow.SetInstance(log)
            SaveData(path, proxy=source)
            vtkOutputWindow.SetInstance(previous)
            with open(path, "rb") as f:
                check(f.read() == b"kept", "%s: a refused write leaves the file as it was" % name)
            check("JointName" in log.GetOutput(),
                  "%s: the writer names the missing JointName (%s)" % (name, log.GetOutput()))
    finally:
        vtkOutputWindow.SetInstance(previous)


def main():
    LoadPlugin(PLUGIN, ns=globals())
    check_factory()
    check_gltf()
    check_textured()
    check_bvh()
    check_baked()
    check_not_a_skeleton()
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        sys.exit(1)
    print("armature paraview writers: all checks passed")


main()
