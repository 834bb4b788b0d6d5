// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Malformed glTF files, written to the test's temporary folder: every one gives one clear
// error from vtkGLTFCharacterReader (asserted by substring), no output and no crash, and the
// reader reads a good file afterwards.
#include "vtkGLTFCharacterReader.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "GLTFTestWriter.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{

/// The data of a small valid character; cases change a part of it.
struct Character
{
  std::vector<float> Positions = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  std::vector<std::uint8_t> Joints = { 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0 };
  std::vector<float> Weights = { 1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0 };
  std::vector<std::uint16_t> Indices = { 0, 1, 2 };
  int InverseBinds = 2;
  std::vector<float> Times = { 0, 1 };
  std::vector<float> Rotations = { 0, 0, 0, 1, 0, 0, 0.6f, 0.8f };
  /// Applied to the writer after the valid document is set up (JSON edits).
  std::function<void(GLTFTestWriter&)> Edit;

  GLTFTestWriter Writer() const
  {
    GLTFTestWriter w;
    const int pos = w.Add(this->Positions, GLTF_FLOAT, "VEC3", false, true); // 0
    const int jnt = w.Add(this->Joints, GLTF_UNSIGNED_BYTE, "VEC4");         // 1
    const int wgt = w.Add(this->Weights, GLTF_FLOAT, "VEC4");                // 2
    const int idx = w.Add(this->Indices, GLTF_UNSIGNED_SHORT, "SCALAR");     // 3
    std::vector<float> ibm;
    for (int k = 0; k < this->InverseBinds; ++k)
    {
      const std::vector<float> m = ColumnMajor(Identity());
      ibm.insert(ibm.end(), m.begin(), m.end());
    }
    const int inv = w.Add(ibm, GLTF_FLOAT, "MAT4");                       // 4
    const int in = w.Add(this->Times, GLTF_FLOAT, "SCALAR", false, true); // 5
    const int out = w.Add(this->Rotations, GLTF_FLOAT, "VEC4");           // 6
    w.Nodes =
      "{\"name\": \"a\", \"children\": [1]}, {\"name\": \"b\", \"translation\": [0, 1, 0]}, "
      "{\"name\": \"m\", \"mesh\": 0, \"skin\": 0}";
    w.SceneNodes = "0, 2";
    w.Meshes = "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(pos) +
      ", \"JOINTS_0\": " + std::to_string(jnt) + ", \"WEIGHTS_0\": " + std::to_string(wgt) +
      "}, \"indices\": " + std::to_string(idx) + "}]}";
    w.Skins = "{\"joints\": [0, 1], \"inverseBindMatrices\": " + std::to_string(inv) + "}";
    w.Animations = "{\"name\": \"wave\", \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, "
                   "\"path\": \"rotation\"}}], \"samplers\": [{\"input\": " +
      std::to_string(in) + ", \"output\": " + std::to_string(out) + "}]}";
    if (this->Edit)
    {
      this->Edit(w);
    }
    return w;
  }
};

void Replace(std::string& s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  if (at != std::string::npos)
  {
    s.replace(at, from.size(), to);
  }
}

struct Case
{
  const char* Name;
  /// Writes the file(s) for the case and returns the path to read.
  std::function<std::string(const std::string& dir)> Make;
  const char* Expected;
};

std::string WriteCharacter(const std::string& path,
  const Character& c,
  GLTFTestWriter::Container container = GLTFTestWriter::Container::Embedded)
{
  c.Writer().Write(path, container);
  return path;
}

/// The GLB at `path` with its second chunk's length (the BIN chunk's) made `shorter` bytes
/// shorter than it is, so that its chunks no longer fill the length the header declares.
std::string ShortenBinChunk(const std::string& path, std::uint32_t shorter)
{
  std::ifstream in(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  auto u32 = [&all](std::size_t at)
  {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k)
    {
      v = (v << 8) | static_cast<unsigned char>(all[at + static_cast<std::size_t>(k)]);
    }
    return v;
  };
  const std::size_t bin = 20 + u32(12);
  const std::uint32_t length = u32(bin) - shorter;
  for (int k = 0; k < 4; ++k)
  {
    all[bin + static_cast<std::size_t>(k)] = static_cast<char>((length >> (8 * k)) & 0xFFu);
  }
  GLTFTestWriter::WriteFile(path, all);
  return path;
}

std::string Truncate(const std::string& path, double fraction)
{
  std::ifstream in(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  GLTFTestWriter::WriteFile(path, all.substr(0, static_cast<std::size_t>(all.size() * fraction)));
  return path;
}

/// Replaces the first `from` in the file at `path` by `to` (edits of the document's root).
std::string EditFile(const std::string& path, const std::string& from, const std::string& to)
{
  std::ifstream in(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  Replace(all, from, to);
  GLTFTestWriter::WriteFile(path, all);
  return path;
}

} // namespace

int TestGLTFBadInput(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = std::string(tempDirC) + "/";
  const float nan = std::numeric_limits<float>::quiet_NaN();

  auto edited = [](std::function<void(Character&)> change)
  {
    Character c;
    change(c);
    return c;
  };
  auto json = [](std::function<void(GLTFTestWriter&)> edit)
  {
    Character c;
    c.Edit = edit;
    return c;
  };

  const Case cases[] = {
    { "missing file",
      [](const std::string& d) { return d + "no_such_file.gltf"; },
      "cannot open glTF file" },
    { "wrong extension",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "bad.txt", "{}");
        return d + "bad.txt";
      },
      "is not a glTF file" },
    { "not JSON",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "garbage.gltf", "\x01\x02 not json {{{");
        return d + "garbage.gltf";
      },
      "cannot read glTF file" },
    { "empty .gltf",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "empty.gltf", "");
        return d + "empty.gltf";
      },
      "empty.gltf': * Line 1, Column 1 Syntax error" },
    { "empty .glb",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "empty.glb", "");
        return d + "empty.glb";
      },
      "empty.glb': Invalid binary glTF file" },
    { "binary garbage",
      [](const std::string& d)
      {
        std::string bytes;
        for (int i = 0; i < 4096; ++i)
        {
          bytes += static_cast<char>((i * 131 + 7) % 256);
        }
        GLTFTestWriter::WriteFile(d + "binary.gltf", bytes);
        return d + "binary.gltf";
      },
      "binary.gltf': * Line 1, Column 1 Syntax error" },
    { "binary garbage after a GLB magic",
      [](const std::string& d)
      {
        std::string bytes = "glTF";
        for (int i = 0; i < 4096; ++i)
        {
          bytes += static_cast<char>((i * 251 + 3) % 256);
        }
        GLTFTestWriter::WriteFile(d + "binary.glb", bytes);
        return d + "binary.glb";
      },
      "binary.glb': Invalid binary glTF file" },
    { "huge buffer byteLength",
      [&](const std::string& d)
      {
        // An embedded buffer declaring 2 GB: nothing that size may be allocated.
        GLTFTestWriter w = Character().Writer();
        GLTFTestWriter::WriteFile(
          d + "huge_buffer.gltf", w.Json(GLTFTestWriter::DataUri(w.Bin), 2147483647LL));
        return d + "huge_buffer.gltf";
      },
      "buffer 0 declares a byteLength of 2147483647 but its data URI holds at most" },
    { "truncated .gltf",
      [](const std::string& d)
      { return Truncate(WriteCharacter(d + "truncated.gltf", Character()), 0.6); },
      "cannot read glTF file" },
    { "GLB chunks leaving 4 bytes, too few for a chunk header",
      [](const std::string& d)
      {
        // VTK 9.1's loader would read on without end, its memory growing (found by the fuzzer).
        return ShortenBinChunk(
          WriteCharacter(d + "short_chunk.glb", Character(), GLTFTestWriter::Container::GLB), 4);
      },
      "short_chunk.glb': GLB chunk 2 starts at byte" },
    { "GLB chunks leaving 4 bytes (the message)",
      [](const std::string& d)
      {
        return ShortenBinChunk(
          WriteCharacter(d + "short_chunk2.glb", Character(), GLTFTestWriter::Container::GLB), 4);
      },
      "only 4 bytes are left, too few for a chunk header (8)" },
    { "a GLB chunk past the header's length",
      [](const std::string& d)
      {
        // The BIN chunk 16 bytes longer than the file the header declares.
        return ShortenBinChunk(
          WriteCharacter(d + "long_chunk.glb", Character(), GLTFTestWriter::Container::GLB),
          static_cast<std::uint32_t>(-16));
      },
      "long_chunk.glb': GLB chunk 1 starts at byte 1508 of the 1788 the header declares and is 288 "
      "bytes long, past that length" },
    { "truncated .glb",
      [](const std::string& d)
      {
        return Truncate(
          WriteCharacter(d + "truncated.glb", Character(), GLTFTestWriter::Container::GLB), 0.7);
      },
      "cannot read glTF file" },
    { "truncated external buffer",
      [](const std::string& d)
      {
        const std::string path =
          WriteCharacter(d + "short_bin.gltf", Character(), GLTFTestWriter::Container::External);
        Truncate(path + ".bin", 0.5);
        return path;
      },
      "buffer file" },
    { "buffer shorter than its views",
      [&](const std::string& d)
      {
        GLTFTestWriter w = Character().Writer();
        const std::string bin = w.Bin.substr(0, w.Bin.size() / 2);
        GLTFTestWriter::WriteFile(d + "short_uri.gltf",
          w.Json(GLTFTestWriter::DataUri(bin), static_cast<long long>(bin.size())));
        return d + "short_uri.gltf";
      },
      "(truncated file?)" },
    { "bad accessor index",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_accessor.gltf",
          json(
            [](GLTFTestWriter& w) { Replace(w.Meshes, "\"POSITION\": 0", "\"POSITION\": 99"); }));
      },
      "accessor 99 does not exist (the file has 7 accessors)" },
    { "accessor beyond its bufferView",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "long_accessor.gltf",
          json(
            [](GLTFTestWriter& w) { Replace(w.Accessors[2], "\"count\": 3", "\"count\": 3000"); }));
      },
      "accessor 2 reads bytes 0 to 48000 of bufferView 2, which has 48 bytes" },
    { "bad bufferView index",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_view.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Accessors[0], "\"bufferView\": 0", "\"bufferView\": 12"); }));
      },
      "uses bufferView 12, which does not exist" },
    { "joint index beyond the skin",
      [&](const std::string& d) {
        return WriteCharacter(d + "bad_joint.gltf", edited([](Character& c) { c.Joints[4] = 5; }));
      },
      "vertex 1 JOINTS_0 refers to joint 5 but skin 0 has 2 joints" },
    { "skin joint not a node",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_skin_joint.gltf",
          json([](GLTFTestWriter& w) { Replace(w.Skins, "[0, 1]", "[0, 42]"); }));
      },
      "skin 0 joint 1 is node 42 but the file has 3 nodes" },
    { "wrong count of inverse bind matrices",
      [&](const std::string& d)
      {
        return WriteCharacter(
          d + "bad_ibm_count.gltf", edited([](Character& c) { c.InverseBinds = 1; }));
      },
      "skin 0 has 1 inverse bind matrices for 2 joints" },
    { "singular inverse bind matrix",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "singular_ibm.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              std::vector<float> zero(32, 0.0f);
              zero[15] = zero[31] = 1;
              Replace(w.Skins,
                "\"inverseBindMatrices\": 4",
                "\"inverseBindMatrices\": " + std::to_string(w.Add(zero, GLTF_FLOAT, "MAT4")));
            }));
      },
      "inverse bind matrix 0 of skin 0 is singular" },
    { "NaN in keyframes",
      [&](const std::string& d) {
        return WriteCharacter(
          d + "nan_key.gltf", edited([&](Character& c) { c.Rotations[5] = nan; }));
      },
      "animation 0 ('wave') channel 0 (rotation of node 1 ('b')): key 1 has a NaN or infinite "
      "value" },
    { "NaN key time",
      [&](const std::string& d) {
        return WriteCharacter(d + "nan_time.gltf", edited([&](Character& c) { c.Times[1] = nan; }));
      },
      "key 1 has a non-finite time" },
    { "negative key time (read, then refused by the writer)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "negative_time.gltf",
          edited(
            [&](Character& c) {
              c.Times = { -1, 1 };
            }));
      },
      "animation 0 ('wave') channel 0 (rotation of node 1 ('b')): key 0 is at t = -1; glTF key "
      "times must not be negative" },
    { "POSITION of unsigned ints (the float bytes read as integers: positions near 1e9)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "position_uint.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              const int uint = w.AddAccessorJson(
                "{\"bufferView\": 0, \"componentType\": 5125, \"count\": 3, \"type\": \"VEC3\"}");
              Replace(w.Meshes, "\"POSITION\": 0", "\"POSITION\": " + std::to_string(uint));
            }));
      },
      "mesh 0 primitive 0 POSITION must have FLOAT components, not UNSIGNED_INT (quantized "
      "attributes, KHR_mesh_quantization, are not supported)" },
    { "NORMAL of normalized shorts (KHR_mesh_quantization)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "normal_short.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              const int shorts = w.AddAccessorJson("{\"bufferView\": 0, \"componentType\": 5122, "
                                                   "\"normalized\": true, \"count\": 3, "
                                                   "\"type\": \"VEC3\"}");
              Replace(w.Meshes,
                "\"POSITION\": 0",
                "\"POSITION\": 0, \"NORMAL\": " + std::to_string(shorts));
            }));
      },
      "mesh 0 primitive 0 NORMAL must have FLOAT components, not SHORT normalized" },
    { "a required extension the reader does not support (Draco)",
      [&](const std::string& d)
      {
        return EditFile(WriteCharacter(d + "draco.gltf", Character()),
          "{\"asset\": ",
          "{\"extensionsRequired\": [\"KHR_draco_mesh_compression\"], "
          "\"extensionsUsed\": [\"KHR_draco_mesh_compression\"], \"asset\": ");
      },
      "the file requires the glTF extension KHR_draco_mesh_compression, which this reader does "
      "not support" },
    { "default scene that does not exist (it was ignored)",
      [&](const std::string& d)
      {
        return EditFile(
          WriteCharacter(d + "bad_scene.gltf", Character()), "\"scene\": 0", "\"scene\": 3");
      },
      "the document's default scene uses scene 3, which does not exist (the file has 1 scenes)" },
    { "scene root node that does not exist (it was ignored)",
      [&](const std::string& d)
      {
        return WriteCharacter(
          d + "bad_scene_root.gltf", json([](GLTFTestWriter& w) { w.SceneNodes = "0, 2, 11"; }));
      },
      "scene 0 root 2 uses node 11, which does not exist (the file has 3 nodes)" },
    { "skin skeleton root that does not exist (it was ignored)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_skin_skeleton.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Skins, "\"joints\"", "\"skeleton\": 5, \"joints\""); }));
      },
      "skin 0 skeleton uses node 5, which does not exist (the file has 3 nodes)" },
    { "channel target node -1 (the channel was dropped, the clip lost)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "negative_target.gltf",
          json([](GLTFTestWriter& w) { Replace(w.Animations, "\"node\": 1", "\"node\": -1"); }));
      },
      "animation 0 channel 0 uses node -1, which does not exist (the file has 3 nodes)" },
    { "node with both a matrix and a translation (the translation was ignored)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "matrix_and_trs.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              Replace(w.Nodes,
                "\"translation\": [0, 1, 0]",
                "\"translation\": [0, 1, 0], \"matrix\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, "
                "0, 0, 1]");
            }));
      },
      "node 1 ('b'): a matrix and translation, rotation or scale together (glTF allows one or "
      "the other)" },
    { "key times not increasing",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "times_down.gltf",
          edited(
            [](Character& c) {
              c.Times = { 1, 0.5f };
            }));
      },
      "key times are not strictly increasing at key 1" },
    { "a clip with no channels",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "no_channels.gltf",
          json([](GLTFTestWriter& w)
            { w.Animations += ", {\"name\": \"empty\", \"channels\": [], \"samplers\": []}"; }));
      },
      "animation 1 ('empty') has no channels" },
    { "sampler that does not exist",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_sampler.gltf",
          json(
            [](GLTFTestWriter& w) { Replace(w.Animations, "\"sampler\": 0", "\"sampler\": 3"); }));
      },
      "channel 0 uses sampler 3, which does not exist (1 samplers)" },
    { "fewer outputs than key times",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "few_outputs.gltf",
          edited(
            [](Character& c) {
              c.Times = { 0, 1, 2 };
            }));
      },
      "has 3 key times but 2 output values (expected 3)" },
    { "node hierarchy cycle",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "cycle.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              Replace(w.Nodes, "\"translation\": [0, 1, 0]", "\"children\": [0]");
              w.SceneNodes = "2";
            }));
      },
      "the node hierarchy has a cycle" },
    { "index beyond the vertices",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_index.gltf",
          edited(
            [](Character& c) {
              c.Indices = { 0, 1, 7 };
            }));
      },
      "index 2 is 7 but the primitive has 3 vertices" },
    { "NaN weight",
      [&](const std::string& d)
      {
        return WriteCharacter(
          d + "nan_weight.gltf", edited([&](Character& c) { c.Weights[9] = nan; }));
      },
      "vertex 2 has weight nan in WEIGHTS_0" },
    { "JOINTS_1 without WEIGHTS_1",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "lonely_joints.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Meshes, "\"JOINTS_0\": 1", "\"JOINTS_0\": 1, \"JOINTS_1\": 1"); }));
      },
      "has JOINTS_1 without WEIGHTS_1" },
    { "float joint indices",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "float_joints.gltf",
          json([](GLTFTestWriter& w) { Replace(w.Meshes, "\"JOINTS_0\": 1", "\"JOINTS_0\": 2"); }));
      },
      "JOINTS_0 must be UNSIGNED_BYTE or UNSIGNED_SHORT, not FLOAT" },
    { "NaN position",
      [&](const std::string& d)
      {
        return WriteCharacter(
          d + "nan_position.gltf", edited([&](Character& c) { c.Positions[4] = nan; }));
      },
      "mesh 0 primitive 0 POSITION of vertex 1 is NaN or infinite" },
    { "rigid mesh whose bind pose leaves the float range",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "rigid_overflow.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              w.Nodes += ", {\"name\": \"big\", \"scale\": [1e20, 1e20, 1e20], \"children\": "
                         "[4]}, {\"name\": \"prop\", \"scale\": [1e20, 1e20, 1e20], "
                         "\"mesh\": 0}";
              w.SceneNodes = "0, 2, 3";
            }));
      },
      "mesh 0 primitive 0 (on node 4 ('prop')) vertex 1 is NaN or infinite in the bind pose" },
    { "position beyond the float range in its skin's bind frame",
      [&](const std::string& d)
      {
        Character c;
        c.Positions[3] = 100;
        c.Edit = [](GLTFTestWriter& w)
        {
          Replace(w.Nodes,
            "{\"name\": \"a\", \"children\": [1]}",
            "{\"name\": \"a\", \"children\": [1], \"scale\": [1e37, 1e37, 1e37]}");
        };
        return WriteCharacter(d + "huge_bind_frame.gltf", c);
      },
      "mesh 0 primitive 0 POSITION of vertex 1 is not finite once moved into its skin's bind "
      "frame" },
    { "huge accessor count (fails before allocating)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "huge_count.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Accessors[0], "\"count\": 3", "\"count\": 2147483647"); }));
      },
      "accessor 0 reads bytes 0 to 25769803764 of bufferView 0, which has 36 bytes" },
    { "huge accessor without a bufferView",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "huge_zeros.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              Replace(w.Accessors[0],
                "\"bufferView\": 0, \"componentType\": 5126, \"count\": 3",
                "\"componentType\": 5126, \"count\": 2000000000");
            }));
      },
      "accessor 0 has no bufferView and 2000000000 elements, more than the reader accepts" },
    { "node matrix of 12 numbers (VTK's loader would read TRS vectors it never filled)",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "short_matrix.gltf",
          json(
            [](GLTFTestWriter& w)
            {
              Replace(w.Nodes,
                "{\"name\": \"a\", ",
                "{\"name\": \"a\", \"matrix\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0], ");
            }));
      },
      "node 0 ('a'): matrix must be an array of 16 numbers, it has 12 values" },
    { "node translation of 2 numbers",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "short_translation.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Nodes, "\"translation\": [0, 1, 0]", "\"translation\": [0, 1]"); }));
      },
      "node 1 ('b'): translation must be an array of 3 numbers, it has 2 values" },
    { "node rotation with a string",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "string_rotation.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Nodes, "\"translation\": [0, 1, 0]", "\"rotation\": [0, 0, \"0\", 1]"); }));
      },
      "node 1 ('b'): rotation must be an array of 4 numbers, value 2 is not a number" },
    { "a JSON array instead of an object (jsoncpp throws inside VTK's loader)",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "array.gltf", "[]");
        return d + "array.gltf";
      },
      "array.gltf': not a valid glTF 2.0 document (in Json::Value::" },
    { "type confusion inside the document (nodes an object, a count a string)",
      [](const std::string& d)
      {
        GLTFTestWriter::WriteFile(d + "confused.gltf",
          "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": {\"name\": \"x\"}, "
          "\"accessors\": [{\"count\": \"three\", \"componentType\": 5126, \"type\": \"VEC3\"}]}");
        return d + "confused.gltf";
      },
      "confused.gltf': not a valid glTF 2.0 document (in Json::Value::" },
    { "mesh that does not exist",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_mesh.gltf",
          json([](GLTFTestWriter& w) { Replace(w.Nodes, "\"mesh\": 0", "\"mesh\": 7"); }));
      },
      "node 2 ('m') uses mesh 7, which does not exist (the file has 1 meshes)" },
    { "TEXCOORD_0 that is not VEC2",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "uv_vec3.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Meshes, "\"JOINTS_0\": 1", "\"TEXCOORD_0\": 0, \"JOINTS_0\": 1"); }));
      },
      "mesh 0 primitive 0 TEXCOORD_0 must be VEC2, not VEC3" },
    { "rigid mesh that does not exist",
      [&](const std::string& d)
      {
        return WriteCharacter(d + "bad_rigid_mesh.gltf",
          json([](GLTFTestWriter& w)
            { Replace(w.Nodes, "\"mesh\": 0, \"skin\": 0", "\"mesh\": 9"); }));
      },
      "node 2 ('m') uses mesh 9, which does not exist (the file has 1 meshes)" },
  };

  int failures = 0;
  vtkNew<vtkGLTFCharacterReader> reader;
  vtkNew<ErrorObserver> errors;
  errors->Observe(reader);
  for (const Case& c : cases)
  {
    errors->Clear();
    const std::string path = c.Make(dir);
    reader->SetFileName(path.c_str());
    const int ok = reader->Update(1, nullptr) && reader->Update(0, nullptr);
    const bool pass = !ok && errors->HasError(c.Expected);
    if (!pass)
    {
      std::cerr << "case '" << c.Name << "' failed: ok=" << ok << ", expected an error with '"
                << c.Expected << "', got: " << errors->Errors << "\n";
      ++failures;
    }
    else
    {
      // Report the message: the tests double as a catalogue of the reader's errors.
      const std::string& e = errors->Errors;
      const std::size_t at = e.find("): ");
      const std::size_t start = at == std::string::npos ? 0 : at + 3;
      std::cout << c.Name << ": " << e.substr(start, e.find('\n', start) - start) << "\n";
    }
  }

  // Selection errors on a good file, then the good file reads.
  const std::string good = WriteCharacter(dir + "good.gltf", Character());
  reader->SetFileName(good.c_str());
  errors->Clear();
  reader->SetActiveClipName("nope");
  ARMATURE_CHECK(
    !reader->Update(1, nullptr) && errors->HasError("has no clip named 'nope' (clips: 'wave')"));
  errors->Clear();
  reader->SetActiveClip(5);
  ARMATURE_CHECK(!reader->Update(1, nullptr) && errors->HasError("ActiveClip is 5 but"));
  errors->Clear();
  reader->SetActiveClip(0);
  ARMATURE_CHECK(reader->Update(1, nullptr) && reader->Update(0, nullptr));
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(reader->GetSkeletonOutput()->GetNumberOfPoints() == 2);
  ARMATURE_CHECK(reader->GetMeshOutput()->GetNumberOfBlocks() == 1);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
