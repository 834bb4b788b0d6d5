// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// What VTK 9.1 does not draw of a glTF material by itself, drawn through vtkGLTFMaterialArrays
// and vtkGLTFMaterial::Apply(block, actor), on a GLTFTestWriter file of eight rigid quads in
// four columns, lit by one directional light from the right (+x), above (+y) and the front,
// seen along -z (parallel projection):
//
// - first column, top: a normal texture (left half of the texture tilted towards +u, right
//   half towards -u) on a quad whose node turns 180 degrees about z (animated, drawn at
//   t = 1): its skinned tangents run along -x, so the texture's right half is on the left of
//   the picture, facing the light, and brighter than the right of the picture (unskinned
//   tangents: the reverse; no normal texture: both alike);
// - first column, bottom: alpha MASK (cutoff 0.5): a leaf (an ellipse of alpha 1) in a texture
//   of alpha 0, with a column of alpha 0.8 on the left (kept) and one of alpha 0.4 on the right
//   (discarded): the background shows where alpha is below the cutoff;
// - second column, top: the base colour texture (a 4 x 4 black and white checker) on
//   TEXCOORD_1, the emissive texture on TEXCOORD_0, which is constant: the checker shows
//   (TEXCOORD_0 would give one colour), the emissive texture is left out and named in the
//   notes;
// - second column, bottom: COLOR_0 red, green, blue, white at the corners times
//   baseColorFactor (1, 0.5, 1): red, green and blue dominate at their corners, and the white
//   corner is magenta (the factor halves green);
// - third column: a texture whose left half has alpha 1 and right half 0.5, under
//   baseColorFactor alpha 0.5: BLEND (top) blends the glass with alpha 0.5 and 0.25 over the
//   background, OPAQUE (bottom) ignores the alpha (both halves the colour the blend uses);
// - fourth column, top: mirrored texture coordinates (u along -x, TANGENT -x with w = -1) under
//   a normal texture whose upper half tilts towards +v: glTF's bitangent cross(N, T) * w is
//   +y, so the upper half faces the light (VTK's cross(N, T) alone: the lower half);
// - fourth column, bottom: a normal texture without TANGENT: tangents generated, the left half
//   (tilted towards +u) brighter.
//
// Each quad is drawn skinned on the CPU (vtkSkinningFilter -> vtkExtractBlock ->
// vtkGLTFMaterialArrays -> vtkCompositePolyDataMapper2) and on the GPU (vtkGLTFMaterialArrays
// -> vtkSkinnedPolyDataMapper on the bind-pose block); the pixel checks run on both pictures,
// the GPU picture must equal the CPU one within the regression threshold, and is compared to
// the baseline. vtkGLTFMaterialArrays alone: tangents generated when TANGENT is absent, glTF's
// 4-component tangents as their xyz, the texcoord set made active, its warnings.
#include "ArmatureGPUSkinningTest.h"

#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFMaterial.h"
#include "vtkGLTFMaterialArrays.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "../../../Filters/Testing/Cxx/GLTFTestImages.h"
#include "../../../Filters/Testing/Cxx/GLTFTestWriter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDoubleArray.h"
#include "vtkExtractBlock.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace gltf_test;

namespace
{
using armature_test::GLTF_FLOAT;
using armature_test::GLTF_UNSIGNED_BYTE;
using armature_test::GLTF_UNSIGNED_SHORT;
using armature_test::GLTFTestWriter;

constexpr int Width = 800, Height = 400; // window pixels
constexpr double Scale = 1.25;           // parallel scale: the window spans y in [-1.25, 1.25]
constexpr double CentreX = 1.2;          // and x in CentreX +- 2.5
const double Background[3] = { 0.1, 0.1, 0.15 };

/// A w x h image whose pixels are f(x, y) (x right, y up from the bottom row, VTK's order).
vtkSmartPointer<vtkImageData> Image(int w,
  int h,
  int components,
  const std::function<std::vector<int>(int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const std::vector<int> v = f(x, y);
      for (int c = 0; c < components; ++c)
      {
        p[(y * w + x) * components + c] = static_cast<unsigned char>(v[c]);
      }
    }
  }
  return image;
}

/// The six quads' file (see the top of the file).
GLTFTestWriter Quads()
{
  GLTFTestWriter w;
  auto s = [](int i) { return std::to_string(i); };
  const int pos =
    w.Add(std::vector<float>{ -0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0 },
      GLTF_FLOAT,
      "VEC3",
      false,
      true);
  const int nrm =
    w.Add(std::vector<float>{ 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC3");
  const int tan =
    w.Add(std::vector<float>{ 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1 }, GLTF_FLOAT, "VEC4");
  // glTF's v runs down the image: the bottom-left corner has v = 1.
  const int uv = w.Add(std::vector<float>{ 0, 1, 1, 1, 1, 0, 0, 0 }, GLTF_FLOAT, "VEC2");
  // Mirrored: u runs along -x, so TANGENT is -x with w = -1 (the bitangent stays +y).
  const int mirrorUV = w.Add(std::vector<float>{ 1, 1, 0, 1, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC2");
  const int mirrorTangent =
    w.Add(std::vector<float>{ -1, 0, 0, -1, -1, 0, 0, -1, -1, 0, 0, -1, -1, 0, 0, -1 },
      GLTF_FLOAT,
      "VEC4");
  const int flat =
    w.Add(std::vector<float>{ 0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f }, GLTF_FLOAT, "VEC2");
  const int color =
    w.Add(std::vector<float>{ 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1 }, GLTF_FLOAT, "VEC4");
  const int idx =
    w.Add(std::vector<std::uint16_t>{ 0, 1, 2, 0, 2, 3 }, GLTF_UNSIGNED_SHORT, "SCALAR");
  const int times = w.Add(std::vector<float>{ 0, 1 }, GLTF_FLOAT, "SCALAR", false, true);
  const int turn = w.Add(std::vector<float>{ 0, 0, 0, 1, 0, 0, 1, 0 }, GLTF_FLOAT, "VEC4");

  auto view = [&w](const std::string& bytes)
  {
    w.Add(std::vector<char>(bytes.begin(), bytes.end()), GLTF_UNSIGNED_BYTE, "SCALAR");
    return std::to_string(w.Views.size() - 1);
  };
  // The texture images, in the PNG's row order (top row first): Image() fills VTK's bottom-up
  // rows, which vtkPNGWriter writes top row first, as glTF reads them.
  vtkSmartPointer<vtkImageData> normals = Image(8,
    8,
    3,
    [](int x, int) {
      return x < 4 ? std::vector<int>{ 204, 128, 230 } : std::vector<int>{ 51, 128, 230 };
    });
  vtkSmartPointer<vtkImageData> checker = Image(4,
    4,
    3,
    [](int x, int y) {
      return (x + y) % 2 ? std::vector<int>{ 255, 255, 255 } : std::vector<int>{ 0, 0, 0 };
    });
  vtkSmartPointer<vtkImageData> leaf = Image(16,
    16,
    4,
    [](int x, int y)
    {
      const double dx = (x + 0.5 - 8) / 5.0, dy = (y + 0.5 - 8) / 7.0;
      const int alpha = dx * dx + dy * dy <= 1 ? 255 : (x < 2 ? 204 : (x >= 14 ? 102 : 0));
      return std::vector<int>{ 40, 170, 40, alpha };
    });
  vtkSmartPointer<vtkImageData> glass = Image(2,
    1,
    4,
    [](int x, int) {
      return std::vector<int>{ 255, 255, 255, x == 0 ? 255 : 128 };
    });
  vtkSmartPointer<vtkImageData> normalsV = Image(8,
    8,
    3,
    [](int, int y) {
      return y >= 4 ? std::vector<int>{ 128, 204, 230 } : std::vector<int>{ 128, 51, 230 };
    });
  w.Images = "{\"name\": \"normals\", \"mimeType\": \"image/png\", \"bufferView\": " +
    view(PNGBytes(normals)) +
    "}, {\"name\": \"checker\", \"mimeType\": \"image/png\", \"bufferView\": " +
    view(PNGBytes(checker)) +
    "}, {\"name\": \"leaf\", \"mimeType\": \"image/png\", \"bufferView\": " + view(PNGBytes(leaf)) +
    "}, {\"name\": \"glass\", \"mimeType\": \"image/png\", \"bufferView\": " +
    view(PNGBytes(glass)) +
    "}, {\"name\": \"normals along v\", \"mimeType\": \"image/png\", \"bufferView\": " +
    view(PNGBytes(normalsV)) + "}";
  w.Samplers = "{\"minFilter\": 9728, \"magFilter\": 9728, \"wrapS\": 33071, \"wrapT\": 33071}";
  w.Textures = "{\"source\": 0, \"sampler\": 0}, {\"source\": 1, \"sampler\": 0}, "
               "{\"source\": 2, \"sampler\": 0}, {\"source\": 3, \"sampler\": 0}, "
               "{\"source\": 4, \"sampler\": 0}";
  w.Materials =
    "{\"name\": \"bumps\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.8, 0.8, 0.8, 1], "
    "\"metallicFactor\": 0, \"roughnessFactor\": 0.6}, \"normalTexture\": {\"index\": 0}},"
    "{\"name\": \"checker\", \"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 1, "
    "\"texCoord\": 1}, \"metallicFactor\": 0, \"roughnessFactor\": 0.6}, \"emissiveTexture\": "
    "{\"index\": 1, \"texCoord\": 0}},"
    "{\"name\": \"leaf\", \"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 2}, "
    "\"metallicFactor\": 0, \"roughnessFactor\": 0.6}, \"alphaMode\": \"MASK\", "
    "\"alphaCutoff\": 0.5},"
    "{\"name\": \"colors\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [1, 0.5, 1, 1], "
    "\"metallicFactor\": 0, \"roughnessFactor\": 0.6}},"
    "{\"name\": \"glass\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.9, 0.6, 0.2, "
    "0.5], \"baseColorTexture\": {\"index\": 3}, \"metallicFactor\": 0, \"roughnessFactor\": "
    "0.6}, \"alphaMode\": \"BLEND\"},"
    "{\"name\": \"glass, opaque\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.9, 0.6, "
    "0.2, 0.5], \"baseColorTexture\": {\"index\": 3}, \"metallicFactor\": 0, "
    "\"roughnessFactor\": 0.6}},"
    "{\"name\": \"mirror\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.8, 0.8, 0.8, 1], "
    "\"metallicFactor\": 0, \"roughnessFactor\": 0.6}, \"normalTexture\": {\"index\": 4}},"
    "{\"name\": \"generated\", \"pbrMetallicRoughness\": {\"baseColorFactor\": [0.8, 0.8, 0.8, "
    "1], \"metallicFactor\": 0, \"roughnessFactor\": 0.6}, \"normalTexture\": {\"index\": 0}}";
  const std::string common = "\"POSITION\": " + s(pos) + ", \"NORMAL\": " + s(nrm);
  w.Meshes = "{\"name\": \"bumps\", \"primitives\": [{\"attributes\": {" + common +
    ", \"TANGENT\": " + s(tan) + ", \"TEXCOORD_0\": " + s(uv) + "}, \"indices\": " + s(idx) +
    ", \"material\": 0}]},"
    "{\"name\": \"checker\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TEXCOORD_0\": " + s(flat) + ", \"TEXCOORD_1\": " + s(uv) +
    "}, \"indices\": " + s(idx) +
    ", \"material\": 1}]},"
    "{\"name\": \"leaf\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TEXCOORD_0\": " + s(uv) + "}, \"indices\": " + s(idx) +
    ", \"material\": 2}]},"
    "{\"name\": \"colors\", \"primitives\": [{\"attributes\": {" +
    common + ", \"COLOR_0\": " + s(color) + "}, \"indices\": " + s(idx) +
    ", \"material\": 3}]},"
    "{\"name\": \"glass\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TEXCOORD_0\": " + s(uv) + "}, \"indices\": " + s(idx) +
    ", \"material\": 4}]},"
    "{\"name\": \"opaque\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TEXCOORD_0\": " + s(uv) + "}, \"indices\": " + s(idx) +
    ", \"material\": 5}]},"
    "{\"name\": \"mirror\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TANGENT\": " + s(mirrorTangent) + ", \"TEXCOORD_0\": " + s(mirrorUV) +
    "}, \"indices\": " + s(idx) +
    ", \"material\": 6}]},"
    "{\"name\": \"generated\", \"primitives\": [{\"attributes\": {" +
    common + ", \"TEXCOORD_0\": " + s(uv) + "}, \"indices\": " + s(idx) + ", \"material\": 7}]}";
  w.Nodes = "{\"name\": \"Bumps\", \"mesh\": 0, \"translation\": [-0.6, 0.6, 0]},"
            "{\"name\": \"Checker\", \"mesh\": 1, \"translation\": [0.6, 0.6, 0]},"
            "{\"name\": \"Leaf\", \"mesh\": 2, \"translation\": [-0.6, -0.6, 0]},"
            "{\"name\": \"Colors\", \"mesh\": 3, \"translation\": [0.6, -0.6, 0]},"
            "{\"name\": \"Glass\", \"mesh\": 4, \"translation\": [1.8, 0.6, 0]},"
            "{\"name\": \"Opaque\", \"mesh\": 5, \"translation\": [1.8, -0.6, 0]},"
            "{\"name\": \"Mirror\", \"mesh\": 6, \"translation\": [3.0, 0.6, 0]},"
            "{\"name\": \"Generated\", \"mesh\": 7, \"translation\": [3.0, -0.6, 0]}";
  w.SceneNodes = "0, 1, 2, 3, 4, 5, 6, 7";
  w.Animations = "{\"name\": \"turn\", \"channels\": [{\"sampler\": 0, \"target\": {\"node\": 0, "
                 "\"path\": \"rotation\"}}], \"samplers\": [{\"input\": " +
    s(times) + ", \"output\": " + s(turn) + ", \"interpolation\": \"LINEAR\"}]}";
  return w;
}

/// The RGB of the picture at world point (x, y) (0..1).
std::vector<double> Pixel(vtkImageData* image, double x, double y)
{
  const double halfWidth = Scale * Width / Height;
  const int px = static_cast<int>((x - CentreX + halfWidth) / (2 * halfWidth) * Width);
  const int py = static_cast<int>((y + Scale) / (2 * Scale) * Height);
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(px, py, 0));
  return { p[0] / 255.0, p[1] / 255.0, p[2] / 255.0 };
}

double Luminance(const std::vector<double>& c)
{
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

bool IsBackground(const std::vector<double>& c)
{
  return std::abs(c[0] - Background[0]) < 0.01 && std::abs(c[1] - Background[1]) < 0.01 &&
    std::abs(c[2] - Background[2]) < 0.01;
}

bool Check(bool ok, const char* what, const std::vector<double>& a, const std::vector<double>& b)
{
  std::printf("%s %s: (%.3f %.3f %.3f) (%.3f %.3f %.3f)\n",
    ok ? "ok  " : "FAIL:",
    what,
    a[0],
    a[1],
    a[2],
    b[0],
    b[1],
    b[2]);
  return ok;
}

/// The pixel checks of the six quads (see the top of the file) on one picture.
bool CheckPicture(vtkImageData* image, const char* path)
{
  std::printf("-- %s picture\n", path);
  bool ok = true;
  // Normal texture: the left of the quad faces the light.
  const std::vector<double> left = Pixel(image, -0.6 - 0.25, 0.6);
  const std::vector<double> right = Pixel(image, -0.6 + 0.25, 0.6);
  ok &=
    Check(Luminance(left) > 1.5 * Luminance(right), "normal texture: left brighter", left, right);
  // TEXCOORD_1: the checker's cells alternate (centres of cells (0, 0) and (1, 0)).
  const std::vector<double> cell0 = Pixel(image, 0.6 - 0.375, 0.6 - 0.375);
  const std::vector<double> cell1 = Pixel(image, 0.6 - 0.125, 0.6 - 0.375);
  const std::vector<double> cell2 = Pixel(image, 0.6 - 0.125, 0.6 - 0.125);
  ok &= Check(Luminance(cell1) > 3 * Luminance(cell0) + 0.05 &&
      Luminance(cell1) > 3 * Luminance(cell2) + 0.05,
    "TEXCOORD_1 checker",
    cell0,
    cell1);
  // MASK: the leaf and the kept column show, the dropped column and the rest are background.
  const std::vector<double> leafCentre = Pixel(image, -0.6, -0.6);
  const std::vector<double> kept = Pixel(image, -0.6 - 0.45, -0.6 - 0.4);
  const std::vector<double> dropped = Pixel(image, -0.6 + 0.45, -0.6 - 0.4);
  const std::vector<double> corner = Pixel(image, -0.6 - 0.3, -0.6 - 0.45);
  ok &= Check(!IsBackground(leafCentre) && leafCentre[1] > 2 * leafCentre[0],
    "MASK leaf shows",
    leafCentre,
    kept);
  ok &= Check(!IsBackground(kept), "MASK alpha 0.8 kept", kept, dropped);
  ok &= Check(IsBackground(dropped) && IsBackground(corner),
    "MASK alpha 0.4 and 0 discarded",
    dropped,
    corner);
  // COLOR_0 x (1, 0.5, 1): corners at (-0.4, -0.4) of the quad (red), (0.4, -0.4) green,
  // (0.4, 0.4) blue, (-0.4, 0.4) white -> magenta.
  const std::vector<double> red = Pixel(image, 0.6 - 0.42, -0.6 - 0.42);
  const std::vector<double> green = Pixel(image, 0.6 + 0.42, -0.6 - 0.42);
  const std::vector<double> blue = Pixel(image, 0.6 + 0.42, -0.6 + 0.42);
  const std::vector<double> white = Pixel(image, 0.6 - 0.42, -0.6 + 0.42);
  ok &= Check(red[0] > 1.5 * red[1] && red[0] > 1.5 * red[2], "COLOR_0 red corner", red, green);
  ok &= Check(
    green[1] > 1.5 * green[0] && green[1] > 1.5 * green[2], "COLOR_0 green corner", green, blue);
  ok &=
    Check(blue[2] > 1.5 * blue[0] && blue[2] > 1.5 * blue[1], "COLOR_0 blue corner", blue, white);
  ok &= Check(white[0] > 1.15 * white[1] && white[2] > 1.15 * white[1],
    "COLOR_0 white x factor is magenta",
    white,
    red);
  // OPAQUE ignores the texture's alpha: both halves alike (the colour c of the glass). BLEND
  // blends with factor x texture alpha: 0.5 on the left, 0.25 on the right.
  const std::vector<double> c = Pixel(image, 1.8 - 0.25, -0.6);
  const std::vector<double> c2 = Pixel(image, 1.8 + 0.25, -0.6);
  bool same = true;
  for (int k = 0; k < 3; ++k)
  {
    same &= std::abs(c[k] - c2[k]) < 0.02;
  }
  ok &= Check(same && !IsBackground(c), "OPAQUE ignores the texture's alpha", c, c2);
  const std::vector<double> half = Pixel(image, 1.8 - 0.25, 0.6);
  const std::vector<double> quarter = Pixel(image, 1.8 + 0.25, 0.6);
  bool blended = true;
  for (int k = 0; k < 3; ++k)
  {
    blended &= std::abs(half[k] - (0.5 * c[k] + 0.5 * Background[k])) < 0.025 &&
      std::abs(quarter[k] - (0.25 * c[k] + 0.75 * Background[k])) < 0.025;
  }
  ok &= Check(blended, "BLEND alpha 0.5 x 1 and 0.5 x 0.5", half, quarter);
  // Mirrored texture coordinates (w = -1): the texture's upper half, tilted towards +v, faces
  // the light (up, +y) as glTF's bitangent says (VTK's cross(N, T) would point down).
  const std::vector<double> top = Pixel(image, 3.0, 0.6 + 0.25);
  const std::vector<double> bottom = Pixel(image, 3.0, 0.6 - 0.25);
  ok &=
    Check(Luminance(top) > 1.5 * Luminance(bottom), "w = -1: the upper half brighter", top, bottom);
  // Generated tangents (no TANGENT): as the first quad unturned, the left half brighter.
  const std::vector<double> genLeft = Pixel(image, 3.0 - 0.25, -0.6);
  const std::vector<double> genRight = Pixel(image, 3.0 + 0.25, -0.6);
  ok &= Check(Luminance(genLeft) > 1.5 * Luminance(genRight),
    "generated tangents: the left half brighter",
    genLeft,
    genRight);
  return ok;
}

vtkSmartPointer<vtkPolyData> Quad()
{
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  quad->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  quad->SetPolys(polys);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> uv0, uv1;
  uv0->SetName("TEXCOORD_0");
  uv1->SetName("TEXCOORD_1");
  uv0->SetNumberOfComponents(2);
  uv1->SetNumberOfComponents(2);
  for (int i = 0; i < 4; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    normals->InsertNextTuple3(0, 0, 1);
    uv0->InsertNextTuple2(p[0], p[1]);
    uv1->InsertNextTuple2(p[1], p[0]); // u along y: tangents along +y
  }
  quad->GetPointData()->SetNormals(normals);
  quad->GetPointData()->AddArray(uv0);
  quad->GetPointData()->AddArray(uv1);
  quad->GetPointData()->SetActiveTCoords("TEXCOORD_0");
  vtkNew<vtkDoubleArray> index;
  index->SetName("MaterialIndex");
  index->InsertNextValue(0);
  quad->GetFieldData()->AddArray(index);
  return quad;
}

void AddSlot(vtkPolyData* block, const char* slot, int set)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(slot);
  a->SetNumberOfComponents(6);
  const double v[6] = { 0, static_cast<double>(set), 10497, 10497, 0, 0 };
  a->InsertNextTuple(v);
  block->GetFieldData()->AddArray(a);
}

/// vtkGLTFMaterialArrays on hand-made blocks.
bool CheckArrays()
{
  bool ok = true;
  armature_test::ErrorCounter errors;
  // TEXCOORD_1 for all textures, a normal texture, no TANGENT: tangents generated along +y
  // (the direction of increasing u on TEXCOORD_1).
  vtkSmartPointer<vtkPolyData> quad = Quad();
  AddSlot(quad, "BaseColorTexture", 1);
  AddSlot(quad, "NormalTexture", 1);
  vtkNew<vtkGLTFMaterialArrays> arrays;
  errors.Watch(arrays);
  std::string warnings;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warnings);
  onWarning->SetCallback([](vtkObject*, unsigned long, void* client, void* message)
    { *static_cast<std::string*>(client) += static_cast<const char*>(message); });
  arrays->AddObserver(vtkCommand::WarningEvent, onWarning);
  auto warned = [&warnings](const char* what)
  {
    const bool found = warnings.find(what) != std::string::npos;
    if (!found)
    {
      std::printf("FAIL: no warning '%s' in '%s'\n", what, warnings.c_str());
    }
    warnings.clear();
    return found;
  };
  arrays->SetInputData(quad);
  arrays->Update();
  vtkPolyData* out = arrays->GetOutput();
  vtkDataArray* tcoords = out->GetPointData()->GetTCoords();
  vtkDataArray* tangents = out->GetPointData()->GetTangents();
  if (!tcoords || std::string(tcoords->GetName()) != "TEXCOORD_1" || !tangents ||
    tangents->GetNumberOfComponents() != 3 ||
    std::string(tangents->GetName()) != vtkGLTFMaterialArrays::GetTangentsArrayName())
  {
    std::printf("FAIL: TEXCOORD_1 not active or no 3-component tangents generated\n");
    return false;
  }
  for (vtkIdType i = 0; i < 4; ++i)
  {
    double t[3];
    tangents->GetTuple(i, t);
    if (std::abs(t[0]) > 1e-6 || std::abs(t[1] - 1) > 1e-6 || std::abs(t[2]) > 1e-6)
    {
      std::printf("FAIL: generated tangent %lld is (%g, %g, %g), expected (0, 1, 0)\n",
        static_cast<long long>(i),
        t[0],
        t[1],
        t[2]);
      ok = false;
    }
  }
  ok &= warned("a normal texture without TANGENT; tangents generated from the normals and "
               "TEXCOORD_1");
  // The input is unchanged (its TEXCOORD_0 stays active, no tangents).
  ok &= quad->GetPointData()->GetTCoords() == quad->GetPointData()->GetArray("TEXCOORD_0") &&
    !quad->GetPointData()->GetTangents();
  // glTF's 4-component tangents: xyz, whatever w; the sign is not lost silently (a warning).
  vtkNew<vtkFloatArray> gltf;
  gltf->SetName("Tangents");
  gltf->SetNumberOfComponents(4);
  for (int i = 0; i < 4; ++i)
  {
    gltf->InsertNextTuple4(0.6, 0.8, 0, i < 2 ? 1 : -1);
  }
  quad->GetPointData()->AddArray(gltf);
  arrays->GenerateTangentsOff();
  arrays->Modified();
  arrays->Update();
  tangents = arrays->GetOutput()->GetPointData()->GetTangents();
  double t[3] = { 0, 0, 0 };
  if (tangents)
  {
    tangents->GetTuple(3, t);
  }
  ok &= tangents && tangents->GetNumberOfComponents() == 3 && std::abs(t[0] - 0.6) < 1e-6 &&
    std::abs(t[1] - 0.8) < 1e-6 && t[2] == 0;
  ok &= warnings.empty(); // w is the texture's orientation, which the shader reads
  // Without tangents, normals or texcoords to make them, and GenerateTangents off: none.
  quad->GetPointData()->RemoveArray("Tangents");
  arrays->Modified();
  arrays->Update();
  ok &= !arrays->GetOutput()->GetPointData()->GetTangents();
  ok &= warned("its normal texture is not drawn");
  // A texcoord set the block lacks: a warning, the active texture coordinates kept.
  vtkSmartPointer<vtkPolyData> other = Quad();
  AddSlot(other, "BaseColorTexture", 2);
  arrays->SetInputData(other);
  arrays->Update();
  ok &= warned("its textures use TEXCOORD_2, which the block does not have") &&
    arrays->GetOutput()->GetPointData()->GetTCoords() ==
      other->GetPointData()->GetArray("TEXCOORD_0");
  ok &= errors.Errors == 0;
  if (!ok)
  {
    std::printf("FAIL: vtkGLTFMaterialArrays on hand-made blocks\n");
  }
  return ok;
}
} // namespace

int TestGLTFMaterialFeatures(int argc, char* argv[])
{
  if (!CheckArrays())
  {
    return 1;
  }
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string file = std::string(temp) + "/material_features.gltf";
  if (!Quads().Write(file))
  {
    std::printf("FAIL: cannot write %s\n", file.c_str());
    return 1;
  }
  armature_test::ErrorCounter errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  errors.Watch(reader);
  reader->Update(0);
  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  errors.Watch(skinning);
  vtkNew<vtkGLTFMaterial> material;
  material->SetReader(reader);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Width, Height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(Background[0], Background[1], Background[2]);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(1, 1, 1.2);
  light->SetFocalPoint(0, 0, 0);
  light->SetIntensity(3.0);
  renderer->AddLight(light);
  window->AddRenderer(renderer);

  armature_test::Comparison comparison;
  std::vector<vtkSmartPointer<vtkObject>> keep;
  bool ok = true;
  vtkMultiBlockDataSet* blocks = reader->GetMeshOutput();
  if (blocks->GetNumberOfBlocks() != 8)
  {
    std::printf("FAIL: %u blocks, expected 8\n", blocks->GetNumberOfBlocks());
    return 1;
  }
  for (unsigned int b = 0; b < 8; ++b)
  {
    auto extract = vtkSmartPointer<vtkExtractBlock>::New();
    extract->SetInputConnection(skinning->GetOutputPort());
    extract->AddIndex(b + 1); // flat index of block b
    auto cpuArrays = vtkSmartPointer<vtkGLTFMaterialArrays>::New();
    cpuArrays->SetInputConnection(extract->GetOutputPort());
    auto cpuMapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
    cpuMapper->SetInputConnection(cpuArrays->GetOutputPort());
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(vtkPolyData::SafeDownCast(blocks->GetBlock(b)));
    auto gpuArrays = vtkSmartPointer<vtkGLTFMaterialArrays>::New();
    gpuArrays->SetInputData(mesh);
    auto gpuMapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
    gpuMapper->SetInputConnection(gpuArrays->GetOutputPort());
    gpuMapper->SetSkeletonConnection(reader->GetOutputPort(1));
    for (vtkObject* o : std::vector<vtkObject*>{ cpuArrays, gpuArrays, gpuMapper })
    {
      errors.Watch(o);
    }
    auto cpu = vtkSmartPointer<vtkActor>::New();
    cpu->SetMapper(cpuMapper);
    auto gpu = vtkSmartPointer<vtkActor>::New();
    gpu->SetMapper(gpuMapper);
    std::string notes[2];
    vtkActor* actors[2] = { cpu, gpu };
    for (int k = 0; k < 2; ++k)
    {
      if (!material->Apply(blocks->GetBlock(b), actors[k]))
      {
        std::printf("FAIL: block %u has no material\n", b);
        return 1;
      }
      notes[k] = material->GetNotes();
    }
    std::printf("block %u: %s\n", b, notes[0].empty() ? "all shown" : notes[0].c_str());
    const bool expectNote = b == 1;
    if (notes[0] != notes[1] ||
      (notes[0].find("EmissiveTexture uses TEXCOORD_0, the material is drawn with TEXCOORD_1") !=
        std::string::npos) != expectNote ||
      (!expectNote && !notes[0].empty()))
    {
      std::printf("FAIL: unexpected notes for block %u\n", b);
      ok = false;
    }
    renderer->AddActor(cpu);
    renderer->AddActor(gpu);
    comparison.CPU.push_back(cpu);
    comparison.GPU.push_back(gpu);
    keep.insert(
      keep.end(), { extract, cpuArrays, cpuMapper, mesh, gpuArrays, gpuMapper, cpu, gpu });
  }
  const double time = 1.0;
  skinning->UpdateTimeStep(time);
  vtkSkeletonAnimationPlayer::SetRendererTime(renderer, time);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(Scale);
  camera->SetPosition(CentreX, 0, 10);
  camera->SetFocalPoint(CentreX, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange(-2, 4, -2, 2, -1, 1);

  comparison.Show(false);
  vtkSmartPointer<vtkImageData> cpuPicture = armature_test::Snapshot(window);
  ok &= CheckPicture(cpuPicture, "CPU");
  comparison.Show(true);
  vtkSmartPointer<vtkImageData> gpuPicture = armature_test::Snapshot(window);
  ok &= CheckPicture(gpuPicture, "GPU");
  if (!(comparison.Error(window, "material features") <= armature_test::RegressionThreshold))
  {
    std::printf("FAIL: the GPU picture differs from the CPU picture\n");
    ok = false;
  }
  if (errors.Errors != 0)
  {
    std::printf("FAIL: %d errors\n", errors.Errors);
    ok = false;
  }
  int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return (ok && result) ? 0 : 1;
}
