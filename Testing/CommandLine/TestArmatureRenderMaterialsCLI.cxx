// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature render` shows a glTF file's materials by default, end to end: Fox.glb (textured)
// differs from its --no-materials picture and equals its --gpu picture within the regression
// threshold; a .vtm written by `armature convert Fox.glb fox.vtm` is drawn textured like the
// .glb; RiggedSimple.gltf is drawn green (its base colour factor) by default and not with
// --no-materials; a file whose image is missing and one whose texture asks for a texcoord set
// the mesh lacks are drawn untextured, exit 0, with a warning naming the image or the set; a
// base colour texture on TEXCOORD_1 is drawn (CPU and GPU alike), a texture on another set
// than the base colour's is named in a warning.
// Needs a display (ctest under xvfb-run).
#include "../../Filters/Testing/Cxx/GLTFTestWriter.h"

#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkSmartPointer.h"

#include <vtksys/SystemTools.hxx>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace armature_test;

namespace
{
std::string Exe;
std::string Dir;
constexpr double Threshold = 0.15; // vtkRegressionTestImage's

#define CHECK(cond)                                                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl;           \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

struct Result
{
  int Code = -1;
  std::string Out, Err;
};

Result Run(const std::string& args)
{
  const std::string out = Dir + "/stdout.txt", err = Dir + "/stderr.txt";
  const std::string cmd = "\"" + Exe + "\" " + args + " > \"" + out + "\" 2> \"" + err + "\"";
  const int status = std::system(cmd.c_str());
  Result r;
  r.Code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  for (auto* item : { &r.Out, &r.Err })
  {
    std::ifstream f(item == &r.Out ? out : err);
    std::stringstream s;
    s << f.rdbuf();
    *item = s.str();
  }
  std::cout << "armature " << args << ": exit " << r.Code << "\n" << r.Out << r.Err;
  return r;
}

vtkSmartPointer<vtkImageData> Read(const std::string& file)
{
  vtkNew<vtkPNGReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  vtkSmartPointer<vtkImageData> image = r->GetOutput();
  return image;
}

double Difference(const std::string& a, const std::string& b)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(Read(a));
  difference->SetImageData(Read(b));
  difference->Update();
  const double e = difference->GetThresholdedError();
  std::cout << vtksys::SystemTools::GetFilenameName(a) << " versus "
            << vtksys::SystemTools::GetFilenameName(b) << ": image error " << e << "\n";
  return e;
}

/// Pixels clearly green: G above both R and B by 30 (of 255).
int GreenPixels(const std::string& file)
{
  vtkSmartPointer<vtkImageData> image = Read(file);
  int dims[3];
  image->GetDimensions(dims);
  const int c = image->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
  int green = 0;
  for (int i = 0; i < dims[0] * dims[1]; ++i)
  {
    const int r = p[c * i], g = p[c * i + 1], b = p[c * i + 2];
    green += (g > r + 30 && g > b + 30) ? 1 : 0;
  }
  std::cout << file << ": " << green << " green pixels\n";
  return green;
}

/// A textured quad on a node without a skin: `image` is the images entry, `texCoord` the
/// base colour texture's set (the quad has TEXCOORD_0 only). With `twoSets`, the quad's
/// TEXCOORD_1 maps the image and its TEXCOORD_0 is one point of it, and the material's
/// emissive texture is on TEXCOORD_0.
bool WriteQuad(const std::string& path,
  const std::string& image,
  int texCoord,
  bool twoSets = false)
{
  GLTFTestWriter w;
  const int pos = w.Add(
    std::vector<float>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC3", false, true);
  const int uv = w.Add(std::vector<float>{ 0, 1, 1, 1, 1, 0, 0, 0 }, GLTF_FLOAT, "VEC2");
  const int flat = w.Add(std::vector<float>(8, 0.1f), GLTF_FLOAT, "VEC2");
  const int idx =
    w.Add(std::vector<std::uint16_t>{ 0, 1, 2, 0, 2, 3 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  w.Nodes = "{\"name\": \"Sign\", \"mesh\": 0}";
  const std::string sets = twoSets
    ? "\"TEXCOORD_0\": " + std::to_string(flat) + ", \"TEXCOORD_1\": " + std::to_string(uv)
    : "\"TEXCOORD_0\": " + std::to_string(uv);
  w.Meshes = "{\"primitives\": [{\"attributes\": {\"POSITION\": " + std::to_string(pos) + ", " +
    sets + "}, \"indices\": " + std::to_string(idx) + ", \"material\": 0}]}";
  w.Materials = "{\"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 0, \"texCoord\": " +
    std::to_string(texCoord) + "}}" +
    (twoSets ? ", \"emissiveTexture\": {\"index\": 0, \"texCoord\": 0}" : "") + "}";
  w.Textures = "{\"source\": 0}";
  w.Images = image;
  return w.Write(path);
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureRenderMaterialsCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::MakeDirectory(Dir);
  auto png = [](const char* name) { return "\"" + Dir + "/" + name + ".png\""; };
  auto file = [](const char* name) { return Dir + "/" + name + ".png"; };

  const std::string fox = "\"" + data + "/Fox.glb\" --clip Walk --time 0.3 --size 320x240";
  CHECK(Run("render " + fox + " -o " + png("fox")).Code == 0);
  CHECK(Run("render " + fox + " --gpu -o " + png("fox-gpu")).Code == 0);
  CHECK(Run("render " + fox + " --no-materials -o " + png("fox-plain")).Code == 0);
  CHECK(Difference(file("fox"), file("fox-plain")) > Threshold);
  CHECK(Difference(file("fox"), file("fox-gpu")) <= Threshold);
  // A .vtm of the fox (`convert`): its texture travels in the mesh's field data, drawn as the
  // .glb draws it (the skeleton found beside it; its Walk clip is clip 1).
  CHECK(Run("convert \"" + data + "/Fox.glb\" \"" + Dir + "/fox.vtm\"").Code == 0);
  CHECK(Run("render \"" + data + "/Fox.glb\" --clip 1 --time 0.3 --size 320x240 -o " +
          png("fox-by-index"))
          .Code == 0);
  Result fromVtm =
    Run("render \"" + Dir + "/fox.vtm\" --clip 1 --time 0.3 --size 320x240 -o " + png("fox-vtm"));
  CHECK(fromVtm.Code == 0 && fromVtm.Out.find("with its materials") != std::string::npos);
  CHECK(fromVtm.Err.find("warning") == std::string::npos);
  CHECK(Difference(file("fox-vtm"), file("fox-by-index")) <= Threshold);
  CHECK(Difference(file("fox-vtm"), file("fox-plain")) > Threshold);

  const std::string simple = "\"" + data + "/RiggedSimple.gltf\" --size 320x240";
  CHECK(Run("render " + simple + " -o " + png("simple")).Code == 0);
  CHECK(Run("render " + simple + " --no-materials -o " + png("simple-plain")).Code == 0);
  CHECK(GreenPixels(file("simple")) > 1000);
  CHECK(GreenPixels(file("simple-plain")) == 0);

  // Unusable textures: drawn untextured (as the quad without its texture), a warning each.
  const std::string lost = Dir + "/lost_image.gltf", set = Dir + "/missing_set.gltf";
  CHECK(WriteQuad(lost, "{\"name\": \"lost\", \"uri\": \"no_such_file.png\"}", 0));
  Result r = Run("render \"" + lost + "\" --size 160x120 -o " + png("lost"));
  CHECK(r.Code == 0);
  CHECK(r.Err.find("armature render: warning: ") != std::string::npos &&
    r.Err.find("image 0 ('lost') cannot be used (cannot open '") != std::string::npos);
  // A real image (any PNG of the tree) next to the file, on a texcoord set the quad lacks.
  CHECK(vtksys::SystemTools::CopyAFile(
    data + "/../../Rendering/Testing/Data/Baseline/TestGLTFRigidMechanism.png", Dir + "/sign.png"));
  CHECK(WriteQuad(set, "{\"name\": \"sign\", \"uri\": \"sign.png\"}", 1));
  r = Run("render \"" + set + "\" --size 160x120 -o " + png("set"));
  CHECK(r.Code == 0 &&
    r.Err.find("uses TEXCOORD_1, which the primitive does not have") != std::string::npos);
  CHECK(Difference(file("lost"), file("set")) <= Threshold);
  // The base colour on TEXCOORD_1, the emissive texture on TEXCOORD_0: drawn textured with
  // TEXCOORD_1 (unlike the untextured quad) on both paths; a warning names the emissive slot.
  const std::string two = Dir + "/two_sets.gltf";
  {
    vtkNew<vtkImageData> green;
    green->SetDimensions(4, 4, 1);
    green->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* p = static_cast<unsigned char*>(green->GetScalarPointer());
    for (int i = 0; i < 16; ++i)
    {
      p[3 * i] = 20;
      p[3 * i + 1] = 220;
      p[3 * i + 2] = 20;
    }
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(green);
    writer->SetFileName((Dir + "/green.png").c_str());
    writer->Write();
  }
  CHECK(WriteQuad(two, "{\"name\": \"green\", \"uri\": \"green.png\"}", 1, true));
  r = Run("render \"" + two + "\" --size 160x120 -o " + png("two"));
  CHECK(r.Code == 0 &&
    r.Err.find("EmissiveTexture uses TEXCOORD_0, the material is drawn with TEXCOORD_1") !=
      std::string::npos);
  CHECK(Run("render \"" + two + "\" --size 160x120 --gpu -o " + png("two-gpu")).Code == 0);
  CHECK(GreenPixels(file("two")) > 1000 && GreenPixels(file("lost")) == 0);
  CHECK(Difference(file("two"), file("two-gpu")) <= Threshold);
  return EXIT_SUCCESS;
}
