// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature info` and `armature pose` on glTF characters, end to end: the Khronos samples and
// small files written here (two primitives, a morph target and morph-weight channels, a rigid
// mesh on a node without a skin, a .glb, a bare skeleton). Posed files are compared with the same
// pipeline run in-process (vtkGLTFCharacterReader -> vtkSkinningFilter); bad input exits 1
// with a message on stderr, usage errors exit 2.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkinningFilter.h"

#include "../../Filters/Testing/Cxx/GLTFTestWriter.h"
#include "../Common/ArmatureTestUtilities.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace armature_test;

namespace
{
std::string Exe;
std::string Dir;

struct Result
{
  int Code = -1;
  std::string Out, Err;
};

std::string Slurp(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Result Run(const std::string& args)
{
  const std::string out = Dir + "/stdout.txt", err = Dir + "/stderr.txt";
  const std::string cmd = "\"" + Exe + "\" " + args + " > \"" + out + "\" 2> \"" + err + "\"";
  const int status = std::system(cmd.c_str());
  Result r;
  r.Code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.Out = Slurp(out);
  r.Err = Slurp(err);
  return r;
}

bool Contains(const std::string& text, const std::string& what)
{
  if (text.find(what) == std::string::npos)
  {
    std::cerr << "expected to find '" << what << "' in:\n" << text << "\n";
    return false;
  }
  return true;
}

std::string Q(const std::string& path)
{
  return "\"" + path + "\"";
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

/// The skinned blocks of the in-process pipeline at time t (clip -1: none).
vtkSmartPointer<vtkMultiBlockDataSet> Expected(const std::string& file, double t, int clip = 0)
{
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetActiveClip(clip);
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->UpdateTimeStep(t);
  vtkSmartPointer<vtkMultiBlockDataSet> out =
    vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
  return out;
}

/// Max distance between the points of `a` and the blocks of `b` taken in order.
double Distance(vtkPolyData* a, vtkMultiBlockDataSet* b)
{
  vtkIdType offset = 0;
  double worst = 0;
  for (unsigned int k = 0; k < b->GetNumberOfBlocks(); ++k)
  {
    auto* block = vtkPolyData::SafeDownCast(b->GetBlock(k));
    for (vtkIdType v = 0; block && v < block->GetNumberOfPoints(); ++v)
    {
      if (offset + v >= a->GetNumberOfPoints())
      {
        return 1e300;
      }
      double p[3], q[3];
      a->GetPoint(offset + v, p);
      block->GetPoint(v, q);
      worst = std::max(worst,
        std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
          (p[2] - q[2]) * (p[2] - q[2])));
    }
    offset += block ? block->GetNumberOfPoints() : 0;
  }
  return offset == a->GetNumberOfPoints() ? worst : 1e300;
}

/// Two joints; mesh 0 has two skinned primitives (a morph target each), mesh 1 is on a node
/// without a skin (a rigid block, so node 3 is a third joint); animation 0 bends the tip and
/// animates the morph weight,
/// animation 1 animates the morph weight only.
GLTFTestWriter TwoPrimitives()
{
  GLTFTestWriter w;
  const int p0 =
    w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 2, 0 }, GLTF_FLOAT, "VEC3", false, true);
  const int p1 = w.Add(
    std::vector<float>{ 0, 1, 0, 1, 2, 0, 0, 2, 1, 1, 1, 1 }, GLTF_FLOAT, "VEC3", false, true);
  const int j0 = w.Add(
    std::vector<std::uint8_t>{ 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0 }, GLTF_UNSIGNED_BYTE, "VEC4");
  const int w0 =
    w.Add(std::vector<float>{ 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0 }, GLTF_FLOAT, "VEC4");
  const int j1 = w.Add(std::vector<std::uint16_t>{ 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0 },
    GLTF_UNSIGNED_SHORT,
    "VEC4");
  const int w1 = w.Add(std::vector<float>{ 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.25f, 0.75f, 0, 0 },
    GLTF_FLOAT,
    "VEC4");
  const int target = w.Add(std::vector<float>(12, 0.1f), GLTF_FLOAT, "VEC3", false, true);
  // glTF: every primitive of a mesh has as many targets (they share the mesh's weights).
  const int target0 = w.Add(std::vector<float>(9, 0.2f), GLTF_FLOAT, "VEC3", false, true);
  const int times = w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR", false, true);
  const int rot = w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 0.6f, 0.8f }, GLTF_FLOAT, "VEC4");
  const int morph = w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR");
  auto s = [](int i) { return std::to_string(i); };
  w.Nodes =
    "{\"name\": \"Bone\", \"children\": [1]}, {\"name\": \"Tip\", \"translation\": [0, 1, 0]},"
    "{\"name\": \"Body\", \"mesh\": 0, \"skin\": 0}, {\"name\": \"Prop\", \"mesh\": 1}";
  w.SceneNodes = "0, 2, 3";
  // The body's one target is named (extras.targetNames, Blender's convention); the names
  // show in `armature info`.
  w.Meshes = "{\"name\": \"body\", \"weights\": [0], \"extras\": {\"targetNames\": "
             "[\"bend \\\"out\\\"\"]}, \"primitives\": ["
             "{\"attributes\": {\"POSITION\": " +
    s(p0) + ", \"JOINTS_0\": " + s(j0) + ", \"WEIGHTS_0\": " + s(w0) +
    "}, \"targets\": [{\"POSITION\": " + s(target0) +
    "}]},"
    "{\"attributes\": {\"POSITION\": " +
    s(p1) + ", \"JOINTS_0\": " + s(j1) + ", \"WEIGHTS_0\": " + s(w1) +
    "}, \"mode\": 0, \"targets\": [{\"POSITION\": " + s(target) +
    "}]}]},"
    "{\"name\": \"prop\", \"primitives\": [{\"attributes\": {\"POSITION\": " +
    s(p0) + "}}]}";
  w.Skins = "{\"name\": \"rig\", \"joints\": [0, 1]}";
  w.Animations =
    "{\"name\": \"bend\", \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 1, \"path\": "
    "\"rotation\"}},"
    "{\"sampler\": 1, \"target\": {\"node\": 2, \"path\": \"weights\"}}], \"samplers\": ["
    "{\"input\": " +
    s(times) + ", \"output\": " + s(rot) + "}, {\"input\": " + s(times) +
    ", \"output\": " + s(morph) +
    "}]},"
    "{\"name\": \"blink\", \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 2, \"path\": "
    "\"weights\"}}],"
    " \"samplers\": [{\"input\": " +
    s(times) + ", \"output\": " + s(morph) + ", \"interpolation\": \"STEP\"}]}";
  return w;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureGLTFCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  const std::string figure = data + "/RiggedFigure.gltf";

  // --- info on a sample: hierarchy with the non-joint ancestors, skin, clip and time range.
  Result r = Run("info " + Q(figure));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(
    Contains(r.Out, "glTF character, 21 joints (1 root), 1 skin, 1 primitive, 1 clip"));
  ARMATURE_CHECK(Contains(r.Out, "[0] Z_UP * (node 0)"));
  ARMATURE_CHECK(Contains(r.Out, "[1] torso_joint_1 (node 2)"));
  ARMATURE_CHECK(Contains(r.Out, "skin 0 'Armature': 19 joints"));
  // Node 1 'Proxy' holds mesh 0 'Proxy' (material 0 'Default-effect') with skin 0.
  ARMATURE_CHECK(Contains(r.Out,
    "primitive 0 'Proxy/Proxy/0' (skinned by skin 0, node 1, mesh 0 primitive 0, material 0 "
    "'Default-effect'): 370 points, 1 influence set(s)"));
  ARMATURE_CHECK(
    Contains(r.Out, "clip 0 'animation0' (animation 0): 57 channels, 114 keys, time 0 to 1.25"));
  r = Run("info " + Q(figure) + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "{\"type\": \"gltf\", \"file\": "));
  ARMATURE_CHECK(Contains(r.Out,
    "{\"index\": 0, \"name\": \"Z_UP\", \"parent\": -1, \"node\": 0, \"skin_joint\": false}"));
  ARMATURE_CHECK(Contains(r.Out, "\"time_range\": [0, 1.25], \"morph_weight_channels\": 0}"));

  // --- Fox.glb: its material and its image (a 1024 x 1024 RGB PNG in a buffer view, as the
  // PNG header in the file says).
  r = Run("info " + Q(data + "/Fox.glb"));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "mesh 0 primitive 0, material 0 'fox_material'): 1728 points"));
  ARMATURE_CHECK(Contains(r.Out, "image 0: 1024 x 1024, 3 channel(s)"));
  r = Run("info " + Q(data + "/Fox.glb") + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(
    r.Out, "\"materials\": [\"fox_material\"], \"images\": [{\"name\": \"\", \"decoded\": true}]"));

  // --- pose a sample: the appended mesh and the skeleton at t, as the pipeline gives them.
  const std::string mesh = Dir + "/figure.vtp", skeleton = Dir + "/figure_skeleton.vtp";
  r = Run("pose " + Q(figure) + " --time 0.7 -o " + Q(mesh) + " --skeleton-out " + Q(skeleton));
  ARMATURE_CHECK(r.Code == 0 && r.Err.empty());
  ARMATURE_CHECK(Distance(ReadPolyData(mesh), Expected(figure, 0.7)) <= 1e-6);
  vtkSmartPointer<vtkPolyData> posed = ReadPolyData(skeleton);
  ARMATURE_CHECK(posed->GetNumberOfPoints() == 21 && posed->GetPointData()->GetArray("PoseWorld"));
  {
    vtkNew<vtkGLTFCharacterReader> reader;
    reader->SetFileName(figure.c_str());
    vtkNew<vtkInformationVector> requests;
    requests->SetNumberOfInformationObjects(2);
    requests->GetInformationObject(1)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 0.7);
    reader->Update(1, requests);
    double p[3], q[3];
    for (vtkIdType j = 0; j < 21; ++j)
    {
      posed->GetPoint(j, p);
      reader->GetSkeletonOutput()->GetPoint(j, q);
      ARMATURE_CHECK_NEAR(p[0], q[0], 1e-12);
      ARMATURE_CHECK_NEAR(p[1], q[1], 1e-12);
      ARMATURE_CHECK_NEAR(p[2], q[2], 1e-12);
    }
  }
  // Without --time: the clip's start; --clip none (or -1): the bind pose.
  r = Run("pose " + Q(figure) + " -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Distance(ReadPolyData(mesh), Expected(figure, 0.0)) <= 1e-6);
  r = Run("pose " + Q(figure) + " --clip none -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Distance(ReadPolyData(mesh), Expected(figure, 0.0, -1)) <= 1e-6);
  ARMATURE_CHECK(Distance(ReadPolyData(mesh), Expected(figure, 0.7, -1)) <= 1e-6);
  r = Run("pose " + Q(figure) + " --clip animation0 --time 1 -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Distance(ReadPolyData(mesh), Expected(figure, 1.0)) <= 1e-6);

  // --- two primitives: appended in reader order for .vtp, blocks for .vtm; .glb input.
  const GLTFTestWriter two = TwoPrimitives();
  const std::string twoFile = Dir + "/two.gltf", twoGLB = Dir + "/two.glb";
  ARMATURE_CHECK(two.Write(twoFile) && two.Write(twoGLB, GLTFTestWriter::Container::GLB));
  r = Run("info " + Q(twoFile));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "3 joints (2 roots), 1 skin, 3 primitives (1 rigid), 2 clips"));
  ARMATURE_CHECK(Contains(r.Out,
    "primitive 1 'Body/body/1' (skinned by skin 0, node 2, mesh 0 primitive 1, no material): 4 "
    "points, 1 influence set(s) (JOINTS_n/WEIGHTS_n), 1 morph targets ('bend \"out\"')\n"));
  ARMATURE_CHECK(Contains(r.Out,
    "primitive 2 'Prop/prop/0' (rigid on joint 2 'Prop', node 3, mesh 1 primitive 0, no "
    "material): 3 points"));
  ARMATURE_CHECK(Contains(r.Out, "[2] Prop * (node 3)"));
  ARMATURE_CHECK(Contains(r.Out,
    "clip 0 'bend' (animation 0): 2 channels, 4 keys, time 0 to 1, 1 of them morph-target "
    "weights"));
  ARMATURE_CHECK(Contains(r.Out,
    "clip 1 'blink' (animation 1): 1 channels, 2 keys, time 0 to 1, 1 of them morph-target "
    "weights"));
  r = Run("info " + Q(twoGLB) + " --json");
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out,
    "\"animations\": [{\"name\": \"bend\", \"clip\": 0, \"morph_weight_channels\": 1}, "
    "{\"name\": \"blink\", \"clip\": 1, \"morph_weight_channels\": 1}]"));
  ARMATURE_CHECK(Contains(r.Out, "\"morph_targets\": 2, \"rigid_primitives\": 1}"));
  ARMATURE_CHECK(Contains(r.Out,
    "{\"name\": \"Prop/prop/0\", \"points\": 3, \"influence_sets\": 1, \"morph_targets\": 0, "
    "\"node\": 3, \"mesh\": 1, \"primitive\": 0, \"rigid\": true, \"skin\": null, \"joint\": 2, "
    "\"material\": null, \"morph_target_names\": []}"));
  ARMATURE_CHECK(Contains(r.Out,
    "\"morph_targets\": 1, \"node\": 2, \"mesh\": 0, \"primitive\": 1, \"rigid\": false, "
    "\"skin\": 0, \"joint\": null, \"material\": null, \"morph_target_names\": "
    "[\"bend \\\"out\\\"\"]}"));

  const std::string twoVtp = Dir + "/two.vtp", twoVtm = Dir + "/two.vtm";
  r = Run("pose " + Q(twoGLB) + " --time 0.5 -o " + Q(twoVtp));
  ARMATURE_CHECK(r.Code == 0);
  vtkSmartPointer<vtkPolyData> appended = ReadPolyData(twoVtp);
  // 3 + 4 skinned points and the rigid prop's 3; 1 + 4 skinned cells and the prop's triangle.
  ARMATURE_CHECK(appended->GetNumberOfPoints() == 10 && appended->GetNumberOfCells() == 6);
  ARMATURE_CHECK(Distance(appended, Expected(twoFile, 0.5)) <= 1e-6);
  r = Run("pose " + Q(twoFile) + " --time 0.5 -o " + Q(twoVtm));
  ARMATURE_CHECK(r.Code == 0);
  {
    vtkNew<vtkXMLMultiBlockDataReader> reader;
    reader->SetFileName(twoVtm.c_str());
    reader->Update();
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
    ARMATURE_CHECK(blocks && blocks->GetNumberOfBlocks() == 3);
    ARMATURE_CHECK(Distance(appended, blocks) <= 1e-6);
  }

  // --- a bare skeleton: no mesh, so -o may be left out (and is refused when given).
  GLTFTestWriter bare;
  bare.Nodes =
    "{\"name\": \"Hip\", \"children\": [1]}, {\"name\": \"Knee\", \"translation\": [0, -1, 0]}";
  const int times = bare.Add(std::vector<float>{ 0, 2 }, GLTF_FLOAT, "SCALAR", false, true);
  const int values =
    bare.Add(std::vector<float>{ 0, 0, 0, 1, 0.6f, 0, 0, 0.8f }, GLTF_FLOAT, "VEC4");
  bare.Animations = "{\"name\": \"kick\", \"channels\": [{\"sampler\": 0, \"target\": {\"node\": "
                    "1, \"path\": \"rotation\"}}], "
                    "\"samplers\": [{\"input\": " +
    std::to_string(times) + ", \"output\": " + std::to_string(values) + "}]}";
  const std::string bareFile = Dir + "/bare.gltf";
  ARMATURE_CHECK(bare.Write(bareFile));
  r = Run("pose " + Q(bareFile) + " --time 1 --skeleton-out " + Q(skeleton));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(ReadPolyData(skeleton)->GetNumberOfPoints() == 2);
  r = Run("info " + Q(bareFile));
  ARMATURE_CHECK(r.Code == 0 && Contains(r.Out, "no mesh (a bare skeleton)"));
  r = Run("pose " + Q(bareFile) + " --time 1 -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "has no skinned mesh (a bare skeleton)"));

  // --- errors: exit 1 with a message; usage errors exit 2.
  r = Run("pose " + Q(figure) + " --clip nope -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "armature pose: error: ") &&
    Contains(r.Err, "has no clip named 'nope' (clips: 'animation0')"));
  r = Run("pose " + Q(figure) + " --clip 4 -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "--clip 4: "));
  r = Run("pose " + Q(figure) + " --time soon -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "--time expects a finite number, got 'soon'"));
  r = Run("pose " + Q(figure) + " -o " + Q(Dir + "/out.obj"));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "unsupported output file type '.obj'"));
  r = Run("pose " + Q(Dir + "/missing.gltf") + " -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "cannot open glTF file"));
  GLTFTestWriter::WriteFile(Dir + "/broken.gltf", Slurp(twoFile).substr(0, 200));
  r = Run("pose " + Q(Dir + "/broken.gltf") + " -o " + Q(mesh));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "cannot read glTF file"));
  ARMATURE_CHECK(r.Err.find("ERROR: In") == std::string::npos); // one line, no VTK dump
  r = Run("info " + Q(Dir + "/broken.gltf"));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "armature info: error: cannot read glTF file"));
  r = Run("pose " + Q(figure));
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "nothing to write"));
  r = Run("pose " + Q(figure) + " -o " + Q(mesh) + " --frobnicate");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "unknown option --frobnicate"));
  r = Run("pose");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "usage: armature pose"));
  return EXIT_SUCCESS;
}
