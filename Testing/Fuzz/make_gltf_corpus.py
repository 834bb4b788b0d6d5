#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the hand-made part of the glTF seed corpus (Testing/Fuzz/corpus/gltf): a tiny valid
character as .gltf and .glb, and malformed variants of it (truncated, huge counts and lengths,
bad accessors and views, bad GLB headers, type confusion in the JSON). The Khronos samples
from Testing/Data are copied next to them. Run from anywhere; it rewrites the folder's
generated files (names starting with "gen_"). Inputs the fuzzer found crashing are kept next to
them as crash_*.gltf (regression inputs, replayed by Armature.Fuzz.FuzzGLTFCharacterReader.Corpus),
and files written by the reader tests as test_*.gltf (e.g. test_rigid_character.gltf, meshes on
nodes without a skin, from TestGLTFRigidMeshes); this script leaves both alone."""
import base64
import copy
import json
import os
import shutil
import struct

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "corpus", "gltf")
data = os.path.join(here, "..", "Data")


def tiny():
    """The character of Filters/Testing/Cxx/TestGLTFBadInput.cxx: 3 vertices, 2 joints, a clip."""
    f = lambda *v: struct.pack("<%df" % len(v), *v)
    parts = [
        f(0, 0, 0, 1, 0, 0, 0, 1, 0),  # 0 POSITION
        bytes([0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0]),  # 1 JOINTS_0
        f(1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0),  # 2 WEIGHTS_0
        struct.pack("<3H", 0, 1, 2) + b"\0\0",  # 3 indices (padded)
        f(*([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] * 2)),  # 4 inverse binds
        f(0, 1),  # 5 key times
        f(0, 0, 0, 1, 0, 0, 0.6, 0.8),  # 6 rotations
    ]
    lengths = [36, 12, 48, 6, 128, 8, 32]
    views, offset, binary = [], 0, b""
    for p, n in zip(parts, lengths):
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": n})
        binary += p
        offset += len(p)
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "a", "children": [1]},
            {"name": "b", "translation": [0, 1, 0]},
            {"name": "m", "mesh": 0, "skin": 0},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2},
                                    "indices": 3}]}],
        "skins": [{"joints": [0, 1], "inverseBindMatrices": 4}],
        "animations": [{"name": "wave",
                        "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                        "samplers": [{"input": 5, "output": 6}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"},
            {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR",
             "min": [0], "max": [1]},
            {"bufferView": 6, "componentType": 5126, "count": 2, "type": "VEC4"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(binary)}],
    }
    return doc, binary


def embedded(doc, binary):
    d = copy.deepcopy(doc)
    d["buffers"][0]["uri"] = ("data:application/octet-stream;base64," +
                              base64.b64encode(binary).decode())
    return json.dumps(d).encode()


def glb(doc, binary, json_pad=b" ", total=None, bin_length=None):
    j = json.dumps(doc).encode()
    j += json_pad * ((4 - len(j) % 4) % 4)
    b = binary + b"\0" * ((4 - len(binary) % 4) % 4)
    body = (struct.pack("<I", len(j)) + b"JSON" + j +
            struct.pack("<I", len(b) if bin_length is None else bin_length) + b"BIN\0" + b)
    length = 12 + len(body) if total is None else total
    return b"glTF" + struct.pack("<II", 2, length) + body


def edit(doc, fn):
    d = copy.deepcopy(doc)
    fn(d)
    return d


def main():
    os.makedirs(out, exist_ok=True)
    for name in os.listdir(out):
        if name.startswith("gen_"):
            os.remove(os.path.join(out, name))
    for sample in ("RiggedFigure.gltf", "RiggedSimple.gltf", "SimpleSkin.gltf"):
        shutil.copyfile(os.path.join(data, sample), os.path.join(out, "sample_" + sample))
        os.chmod(os.path.join(out, "sample_" + sample), 0o644)

    doc, binary = tiny()
    files = {}
    files["gen_valid.gltf"] = embedded(doc, binary)
    files["gen_valid.glb"] = glb(doc, binary)
    files["gen_truncated.gltf"] = files["gen_valid.gltf"][: len(files["gen_valid.gltf"]) * 6 // 10]
    files["gen_truncated.glb"] = files["gen_valid.glb"][: len(files["gen_valid.glb"]) * 7 // 10]
    files["gen_glb_header_only.glb"] = files["gen_valid.glb"][:12]
    files["gen_glb_huge_total.glb"] = glb(doc, binary, total=0x7FFFFFF0)
    files["gen_glb_huge_bin_chunk.glb"] = glb(doc, binary, bin_length=0x7FFFFFF0)
    files["gen_glb_version1.glb"] = b"glTF" + struct.pack("<I", 1) + files["gen_valid.glb"][8:]
    files["gen_glb_no_bin.glb"] = glb(edit(doc, lambda d: None), b"")[: 12 + 8 +
                                                                      len(json.dumps(doc)) + 3]

    def huge_count(d):
        d["accessors"][0]["count"] = 2147483647

    def huge_sparse(d):
        d["accessors"][2]["sparse"] = {"count": 2147483647,
                                      "indices": {"bufferView": 3, "componentType": 5123},
                                      "values": {"bufferView": 2}}

    def zero_accessor_huge(d):
        del d["accessors"][0]["bufferView"]
        d["accessors"][0]["count"] = 2000000000

    def huge_buffer(d):
        d["buffers"][0]["byteLength"] = 2147483647

    def huge_view(d):
        d["bufferViews"][0]["byteLength"] = 2147483647
        d["bufferViews"][0]["byteOffset"] = 2147483000

    def negative(d):
        d["accessors"][1]["byteOffset"] = -8
        d["bufferViews"][2]["byteStride"] = -4
        d["meshes"][0]["primitives"][0]["indices"] = -2

    def stride(d):
        d["bufferViews"][0]["byteStride"] = 3

    def bad_types(d):
        d["accessors"][0]["type"] = "MAT5"
        d["accessors"][1]["componentType"] = 9999

    def bad_children(d):
        d["nodes"][0]["children"] = [1, 7, -3]
        d["scenes"][0]["nodes"] = [0, 2, 99]

    def bad_skin(d):
        d["skins"][0]["joints"] = [-1, 0]
        d["nodes"][2]["skin"] = -7

    def bad_sampler(d):
        d["animations"][0]["samplers"][0]["input"] = -1
        d["animations"][0]["channels"][0]["target"]["node"] = 1000

    def type_confusion(d):
        d["nodes"] = {"name": "not an array"}
        d["accessors"][0]["count"] = "three"
        d["scene"] = "0"

    def wrong_json_types(d):
        d["accessors"][0]["count"] = 3.5
        d["bufferViews"][0]["buffer"] = [0]
        d["meshes"][0]["primitives"][0]["mode"] = 77

    def external(d):
        d["buffers"][0]["uri"] = "in.bin"

    def external_dev_zero(d):
        d["buffers"][0]["uri"] = "/dev/zero"
        d["buffers"][0]["byteLength"] = 2000000000

    def shared_node(d):
        d["nodes"][1]["children"] = [0]

    def morph(d):
        d["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 0}, {"POSITION": 42}]
        d["meshes"][0]["weights"] = [0.5]

    def cubic(d):
        d["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE"

    def sparse_ok(d):
        d["accessors"][0]["sparse"] = {"count": 1,
                                      "indices": {"bufferView": 3, "componentType": 5123},
                                      "values": {"bufferView": 0}}

    for name, fn in [("huge_count", huge_count), ("huge_sparse", huge_sparse),
                     ("zero_accessor_huge", zero_accessor_huge), ("huge_buffer", huge_buffer),
                     ("huge_view", huge_view), ("negative", negative), ("stride", stride),
                     ("bad_types", bad_types), ("bad_children", bad_children),
                     ("bad_skin", bad_skin), ("bad_sampler", bad_sampler),
                     ("wrong_json_types", wrong_json_types), ("shared_node", shared_node),
                     ("morph", morph), ("cubic", cubic), ("sparse", sparse_ok)]:
        files["gen_%s.gltf" % name] = embedded(edit(doc, fn), binary)
    files["gen_type_confusion.gltf"] = json.dumps(edit(doc, type_confusion)).encode()
    files["gen_external_missing.gltf"] = json.dumps(edit(doc, external)).encode()
    files["gen_external_dev_zero.gltf"] = json.dumps(edit(doc, external_dev_zero)).encode()
    files["gen_huge_count.glb"] = glb(edit(doc, huge_count), binary)
    files["gen_huge_buffer.glb"] = glb(edit(doc, huge_buffer), binary)
    files["gen_empty.gltf"] = b""
    files["gen_null.gltf"] = b"null"
    files["gen_array.gltf"] = b"[]"
    files["gen_object.gltf"] = b"{}"
    files["gen_no_asset.gltf"] = b'{"nodes": [{}]}'
    files["gen_garbage.gltf"] = bytes(range(256))
    for name, content in files.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(content)
    print("wrote %d files to %s" % (len(files) + 3, out))


main()
