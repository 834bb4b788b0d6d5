// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGLTFMaterial.h"

#include "ArmatureImageIO.h"
#include "vtkGLTFCharacterReader.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMapper.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"

#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGLTFMaterial);

struct vtkGLTFMaterial::vtkInternals
{
  vtkSmartPointer<vtkGLTFCharacterReader> Reader;
  vtkSmartPointer<vtkDataObject> Mesh;               ///< SetImages: images from its field data
  std::vector<armature::vtk::FieldImage> MeshImages; ///< decoded from Mesh
  std::set<int> Missing;                             ///< slots' images warned about
  /// (image, sRGB, wrap, mipmap) -> texture.
  std::map<std::vector<int>, vtkSmartPointer<vtkTexture>> Textures;
  std::string Notes; ///< of the last Apply
};

namespace
{

std::vector<double> Values(vtkFieldData* fd, const char* name)
{
  std::vector<double> v;
  vtkDataArray* a = fd->GetArray(name);
  if (a && a->GetNumberOfTuples() > 0)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      v.push_back(a->GetComponent(0, c));
    }
  }
  return v;
}

// The texture slots, the base colour's first (its set is the one drawn).
const char* const Slots[] = { "BaseColorTexture",
  "MetallicRoughnessTexture",
  "NormalTexture",
  "OcclusionTexture",
  "EmissiveTexture" };

// The fragment-shader code the alpha mode and COLOR_0 add (see Apply(block, actor)).
const char* const ColorTag = "//VTK::Color::Impl";
const char* const LightTag = "//VTK::Light::Impl";
const char* const TextureAlpha = "opacity = albedoSample.a;";
const char* const Bitangent = "vec3 bitangentVC = cross(normalVCVSOutput, tangentVC);";

std::string Float(double v)
{
  std::ostringstream s;
  s << std::setprecision(9) << std::showpoint << v;
  return s.str();
}

} // namespace

int vtkGLTFMaterial::GetTexCoordSet(vtkDataObject* block)
{
  vtkFieldData* fd = block ? block->GetFieldData() : nullptr;
  if (!fd)
  {
    return -1;
  }
  for (const char* slot : Slots)
  {
    const std::vector<double> s = Values(fd, slot);
    if (s.size() == 6)
    {
      return static_cast<int>(s[1]);
    }
  }
  return -1;
}

vtkGLTFMaterial::vtkGLTFMaterial()
  : Internals(new vtkInternals)
{
}

vtkGLTFMaterial::~vtkGLTFMaterial() = default;

void vtkGLTFMaterial::SetReader(vtkGLTFCharacterReader* reader)
{
  if (this->Internals->Reader != reader)
  {
    this->Internals->Reader = reader;
    this->Internals->Textures.clear();
    this->Modified();
  }
}

vtkGLTFCharacterReader* vtkGLTFMaterial::GetReader()
{
  return this->Internals->Reader;
}

void vtkGLTFMaterial::SetImages(vtkDataObject* mesh)
{
  if (this->Internals->Mesh != mesh)
  {
    this->Internals->Mesh = mesh;
    this->Internals->MeshImages.clear();
    this->Internals->Missing.clear();
    this->Internals->Textures.clear();
    this->Modified();
  }
}

vtkDataObject* vtkGLTFMaterial::GetImages()
{
  return this->Internals->Mesh;
}

vtkImageData* vtkGLTFMaterial::MeshImage(int image)
{
  vtkInternals& in = *this->Internals;
  std::vector<vtkImageData*> before;
  for (const auto& decoded : in.MeshImages)
  {
    before.push_back(decoded.Image);
  }
  for (const std::string& warning :
    armature::vtk::ReadImages(in.Mesh->GetFieldData(), in.MeshImages))
  {
    vtkWarningMacro(<< warning);
  }
  bool changed = before.size() != in.MeshImages.size();
  for (std::size_t i = 0; !changed && i < before.size(); ++i)
  {
    changed = before[i] != in.MeshImages[i].Image;
  }
  if (changed)
  {
    in.Textures.clear(); // keyed by image index: the images behind the indices changed
  }
  if (image >= 0 && image < static_cast<int>(in.MeshImages.size()))
  {
    return in.MeshImages[static_cast<std::size_t>(image)].Image;
  }
  if (in.Missing.insert(image).second)
  {
    vtkWarningMacro(<< "a texture uses image " << image << ", which the mesh's field data lacks"
                    << " (it has " << in.MeshImages.size()
                    << " images): the meshes that use it are drawn without it");
  }
  return nullptr;
}

const char* vtkGLTFMaterial::GetNotes()
{
  return this->Internals->Notes.c_str();
}

bool vtkGLTFMaterial::Apply(vtkDataObject* block, vtkProperty* property)
{
  return this->ApplyProperty(block, property, false);
}

bool vtkGLTFMaterial::Apply(vtkDataObject* block, vtkActor* actor)
{
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  if (!mapper)
  {
    this->Internals->Notes.clear();
    return false;
  }
  if (!this->ApplyProperty(block, actor->GetProperty(), true))
  {
    return false;
  }
  vtkFieldData* fd = block->GetFieldData();
  const std::vector<double> base = Values(fd, "BaseColorFactor");
  const std::vector<double> alphaMode = Values(fd, "AlphaMode");
  const std::vector<double> cutoff = Values(fd, "AlphaCutoff");
  const int mode = alphaMode.empty() ? 0 : static_cast<int>(alphaMode[0]);
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  shaders->ClearFragmentShaderReplacement(ColorTag, true);
  shaders->ClearFragmentShaderReplacement(LightTag, false);
  shaders->ClearFragmentShaderReplacement(TextureAlpha, false);
  shaders->ClearFragmentShaderReplacement(Bitangent, false);

  // The normal texture's bitangent: glTF's is cross(N, T) * w, VTK 9.1's cross(N, T). The sign
  // w gives is the orientation of the texture coordinates on the surface (w = -1 where they
  // are mirrored), which the fragment shader reads from their screen-space derivatives: the
  // bitangent is turned to where v increases, as glTF's points.
  const std::vector<double> normalSlot = Values(fd, "NormalTexture");
  if (normalSlot.size() == 6 &&
    static_cast<int>(normalSlot[1]) == vtkGLTFMaterial::GetTexCoordSet(block))
  {
    shaders->AddFragmentShaderReplacement(Bitangent,
      false,
      std::string(Bitangent) +
        "\n  { // glTF's handedness (TANGENT.w): the bitangent along increasing v\n"
        "    vec2 armDuv1 = dFdx(tcoordVCVSOutput.st), armDuv2 = dFdy(tcoordVCVSOutput.st);\n"
        "    vec3 armDp1 = dFdx(vertexVC.xyz), armDp2 = dFdy(vertexVC.xyz);\n"
        "    float armDet = armDuv1.x * armDuv2.y - armDuv1.y * armDuv2.x;\n"
        "    if (dot(bitangentVC, armDp2 * armDuv1.x - armDp1 * armDuv2.x) * armDet < 0.0)\n"
        "    {\n"
        "      bitangentVC = -bitangentVC;\n"
        "    }\n"
        "  }\n",
      false);
  }

  // COLOR_0: VTK's vertex colours replace the base colour; multiply the factor back in.
  auto* points = vtkDataSet::SafeDownCast(block);
  const bool colors = points && points->GetPointData()->GetArray("COLOR_0");
  mapper->SetScalarVisibility(colors);
  if (colors)
  {
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("COLOR_0");
    mapper->SetColorModeToDirectScalars();
    const std::string factor = "vec3(" + Float(base.size() == 4 ? base[0] : 1.0) + ", " +
      Float(base.size() == 4 ? base[1] : 1.0) + ", " + Float(base.size() == 4 ? base[2] : 1.0) +
      ")";
    shaders->AddFragmentShaderReplacement(ColorTag,
      true,
      std::string(ColorTag) + "\n  ambientColor *= " + factor + ";\n  diffuseColor *= " + factor +
        "; // glTF COLOR_0 x baseColorFactor\n",
      false);
  }

  // The alpha mode, after VTK's PBR code has written the fragment.
  if (mode != 0)
  {
    // glTF's alpha is factor x texture x COLOR_0; VTK 9.1 keeps the texture's alone.
    shaders->AddFragmentShaderReplacement(
      TextureAlpha, false, "opacity = opacity * albedoSample.a;", false);
  }
  std::string alpha;
  if (mode == 1)
  {
    alpha = "  if (gl_FragData[0].a < " + Float(cutoff.empty() ? 0.5 : cutoff[0]) +
      ") { discard; } // glTF alpha MASK\n  gl_FragData[0].a = 1.0;\n";
  }
  else if (mode == 0)
  {
    // The property's opacity (1 for OPAQUE: see-through when a caller lowers it), not the
    // texture's alpha.
    alpha = "  gl_FragData[0].a = opacityUniform; // glTF alpha OPAQUE\n";
  }
  if (!alpha.empty())
  {
    shaders->AddFragmentShaderReplacement(
      LightTag, false, std::string(LightTag) + "\n" + alpha, false);
  }
  actor->SetForceOpaque(mode != 2);
  actor->SetForceTranslucent(mode == 2);
  return true;
}

bool vtkGLTFMaterial::ApplyProperty(vtkDataObject* block, vtkProperty* property, bool withActor)
{
  vtkFieldData* fd = block ? block->GetFieldData() : nullptr;
  std::string* notes = &this->Internals->Notes;
  notes->clear();
  if (!fd || !property || !fd->GetArray("MaterialIndex"))
  {
    return false;
  }
  auto note = [notes](const std::string& line) { *notes += (notes->empty() ? "" : "\n") + line; };
  const std::vector<double> base = Values(fd, "BaseColorFactor");
  const std::vector<double> mr = Values(fd, "MetallicRoughnessFactor");
  const std::vector<double> emissive = Values(fd, "EmissiveFactor");
  const std::vector<double> alphaMode = Values(fd, "AlphaMode");
  const std::vector<double> doubleSided = Values(fd, "DoubleSided");
  const std::vector<double> occlusion = Values(fd, "OcclusionStrength");

  property->SetInterpolationToPBR();
  if (base.size() == 4)
  {
    property->SetColor(base[0], base[1], base[2]);
  }
  const int mode = alphaMode.empty() ? 0 : static_cast<int>(alphaMode[0]);
  // With an actor, MASK's alpha is the factor's too (the shader compares it to the cutoff).
  property->SetOpacity((mode == 2 || (mode == 1 && withActor)) && base.size() == 4 ? base[3] : 1.0);
  if (mode == 1 && !withActor)
  {
    note("alpha MASK is drawn opaque (its cutoff needs Apply(block, actor))");
  }
  if (mr.size() == 2)
  {
    property->SetMetallic(mr[0]);
    property->SetRoughness(mr[1]);
  }
  if (emissive.size() == 3)
  {
    property->SetEmissiveFactor(emissive[0], emissive[1], emissive[2]);
  }
  property->SetBackfaceCulling(!doubleSided.empty() && doubleSided[0] == 0);
  property->RemoveAllTextures();

  // Texture slots: (image, texcoord set, wrapS, wrapT, minFilter, magFilter). VTK 9.1 samples
  // all with the active texture coordinates: those of the set drawn (vtkGLTFMaterialArrays).
  const int drawnSet = vtkGLTFMaterial::GetTexCoordSet(block);
  auto texture = [&](const char* slot, bool srgb) -> vtkTexture*
  {
    const std::vector<double> s = Values(fd, slot);
    if (s.size() != 6)
    {
      return nullptr;
    }
    const int image = static_cast<int>(s[0]);
    if (static_cast<int>(s[1]) != drawnSet)
    {
      note(std::string(slot) + " uses TEXCOORD_" + std::to_string(static_cast<int>(s[1])) +
        ", the material is drawn with TEXCOORD_" + std::to_string(drawnSet) +
        " (its base colour's set): drawn without it (VTK 9.1 samples every texture with one "
        "set)");
      return nullptr;
    }
    vtkImageData* data = this->Internals->Reader ? this->Internals->Reader->GetImage(image)
      : this->Internals->Mesh                    ? this->MeshImage(image)
                                                 : nullptr;
    if (!data)
    {
      note(std::string(slot) + ": image " + std::to_string(image) + " is not available");
      return nullptr;
    }
    const int wrapS = static_cast<int>(s[2]);
    const int wrap = wrapS == 33071 ? vtkTexture::ClampToEdge
      : wrapS == 33648              ? vtkTexture::MirroredRepeat
                                    : vtkTexture::Repeat;
    const int minFilter = static_cast<int>(s[4]);
    const bool mipmap = minFilter == 0 || (minFilter >= 9984 && minFilter <= 9987);
    const std::vector<int> key = { image, srgb ? 1 : 0, wrap, mipmap ? 1 : 0 };
    vtkSmartPointer<vtkTexture>& t = this->Internals->Textures[key];
    if (!t)
    {
      t = vtkSmartPointer<vtkTexture>::New();
      t->SetInputData(data);
      t->SetUseSRGBColorSpace(srgb);
      t->SetWrap(wrap);
      t->SetInterpolate(static_cast<int>(s[5]) != 9728);
      t->SetMipmap(mipmap);
    }
    return t;
  };
  if (vtkTexture* t = texture("BaseColorTexture", true))
  {
    property->SetBaseColorTexture(t);
  }
  if (vtkTexture* t = texture("EmissiveTexture", true))
  {
    property->SetEmissiveTexture(t);
  }
  if (vtkTexture* t = texture("MetallicRoughnessTexture", false))
  {
    // VTK's ORM texture reads occlusion from red: used only when glTF's occlusion texture is
    // the same image (glTF's metallic-roughness texture leaves red undefined).
    const std::vector<double> mrSlot = Values(fd, "MetallicRoughnessTexture");
    const std::vector<double> oSlot = Values(fd, "OcclusionTexture");
    const bool shared = oSlot.size() == 6 && oSlot[0] == mrSlot[0] && oSlot[1] == mrSlot[1];
    property->SetOcclusionStrength(shared && !occlusion.empty() ? occlusion[0] : 0.0);
    property->SetORMTexture(t);
    // The texture's channels multiply the factors in glTF, replace them in VTK: keep the
    // factors as strengths only when they are 1 (the common case) and say so otherwise.
    if (mr.size() == 2 && (mr[0] != 1 || mr[1] != 1))
    {
      note("MetallicRoughnessTexture with factors other than 1 is drawn with the texture's "
           "values");
    }
  }
  else if (Values(fd, "OcclusionTexture").size() == 6)
  {
    note("OcclusionTexture without the same image as metallic-roughness is left out");
  }
  auto* points = vtkDataSet::SafeDownCast(block);
  if (points && points->GetPointData()->GetArray("COLOR_0") && !withActor)
  {
    note("COLOR_0 (vertex colours, which multiply the base colour) is left out (it needs "
         "Apply(block, actor))");
  }
  // Drawn where the block has 3-component active tangents (vtkGLTFMaterialArrays).
  if (vtkTexture* t = texture("NormalTexture", false))
  {
    const std::vector<double> scale = Values(fd, "NormalScale");
    property->SetNormalTexture(t);
    property->SetNormalScale(scale.empty() ? 1.0 : scale[0]);
    if (!withActor)
    {
      note("NormalTexture is drawn with VTK's bitangent cross(N, T), not glTF's cross(N, T) * w "
           "(mirrored texture coordinates need Apply(block, actor))");
    }
  }
  return true;
}

void vtkGLTFMaterial::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Reader: " << this->Internals->Reader.Get() << "\n";
  os << indent << "Images: " << this->Internals->Mesh.Get() << "\n";
  os << indent << "CachedTextures: " << this->Internals->Textures.size() << "\n";
}
