// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGLTFMaterial
 * @brief   Turns a glTF mesh block's material (its field data) into VTK 9.1 PBR properties.
 *
 * vtkGLTFCharacterReader writes each block's glTF material as field arrays (see
 * docs/DataContract.md, "glTF materials") and decodes the file's images. Apply() sets a
 * vtkProperty from them: PBR interpolation, base colour and opacity from BaseColorFactor,
 * metallic and roughness, emissive factor, back-face culling unless DoubleSided, and the
 * textures (base colour and emissive in sRGB, metallic-roughness as VTK's ORM texture with the
 * occlusion texture's strength when both use the same image, else none, the normal texture
 * with its scale), each with its sampler's wrap mode and mipmaps for mipmap filters. It works
 * the same for a mapper drawing the CPU-skinned block and for vtkSkinnedPolyDataMapper drawing
 * the bind-pose block (the field data and the point arrays pass through vtkSkinningFilter).
 *
 * VTK 9.1 samples every texture with the active texture coordinates and draws a normal
 * texture only with 3-component active tangents: draw each block through
 * vtkGLTFMaterialArrays, which makes the material's texcoord set (GetTexCoordSet) and
 * 3-component tangents active. The textures drawn are those on GetTexCoordSet (the base
 * colour's set); a texture on another set is left out, and reported.
 *
 * Apply(block, actor) sets the actor's property and also what a property cannot hold, with
 * fragment-shader replacements on the actor's shader property (for any OpenGL polydata
 * mapper, vtkSkinnedPolyDataMapper included) and the mapper's colouring:
 * - alphaMode OPAQUE: drawn opaque (a texture's alpha ignored); MASK: fragments whose alpha
 *   (factor x texture x COLOR_0) is below AlphaCutoff are discarded, the others opaque; BLEND:
 *   blended with that alpha (VTK 9.1 alone takes the texture's alpha for the fragment's).
 * - COLOR_0: the mapper colours by it (direct scalars) and the fragment shader multiplies the
 *   base colour factor in, so the base colour is factor x texture x COLOR_0 as in glTF;
 * - the normal texture's handedness: glTF's bitangent is cross(N, T) * w, VTK 9.1's
 *   cross(N, T); w is the orientation of the texture coordinates on the surface (-1 where they
 *   are mirrored), so the fragment shader turns the bitangent to where v increases, reading
 *   that orientation from the texture coordinates' screen-space derivatives.
 * Apply(block, property) cannot do these: it draws MASK opaque, leaves COLOR_0 out and draws
 * a normal texture with VTK's bitangent, and says so in GetNotes().
 *
 * Textures are cached per image, so blocks sharing an image share one vtkTexture.
 */
#ifndef vtkGLTFMaterial_h
#define vtkGLTFMaterial_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkActor;
class vtkDataObject;
class vtkGLTFCharacterReader;
class vtkImageData;
class vtkProperty;

class VTKARMATURERENDERING_EXPORT vtkGLTFMaterial : public vtkObject
{
public:
  static vtkGLTFMaterial* New();
  vtkTypeMacro(vtkGLTFMaterial, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The reader whose images the texture slots refer to (nullptr: the SetImages mesh's, or no
   * textures).
   */
  void SetReader(vtkGLTFCharacterReader* reader);
  vtkGLTFCharacterReader* GetReader();

  /**
   * Without a reader, the images come from the field data of `mesh` (the reader's mesh
   * composite, or a .vtm of it: docs/DataContract.md, "glTF images"), decoded once and again
   * only when an image array changes. An image that does not decode, or a texture slot whose
   * image the field data lacks, is a warning naming it; the block is drawn without it.
   */
  void SetImages(vtkDataObject* mesh);
  vtkDataObject* GetImages();

  /**
   * Sets `property` from the material field data of `block` (a vtkPolyData block of the
   * reader's mesh output, skinned or not). Returns false, changing nothing, when the block has
   * no material field data (no MaterialIndex). GetNotes() then says what of the material
   * cannot be shown.
   */
  bool Apply(vtkDataObject* block, vtkProperty* property);

  /**
   * Apply(block, actor->GetProperty()), and the alpha mode and COLOR_0 on the actor's shader
   * property, ForceOpaque / ForceTranslucent and the colouring of its mapper (set it first;
   * scalar colouring is turned off for a block without COLOR_0). Returns false, changing
   * nothing, without material field data or without a mapper.
   */
  bool Apply(vtkDataObject* block, vtkActor* actor);

  /**
   * The texcoord set the material of `block` is drawn with: its base colour texture's, else
   * that of its first texture slot (metallic-roughness, normal, occlusion, emissive); -1 when
   * it has no texture. Textures on other sets are left out.
   */
  static int GetTexCoordSet(vtkDataObject* block);

  /**
   * What the last Apply() left out, one line each ("" when everything is shown).
   */
  const char* GetNotes();

protected:
  vtkGLTFMaterial();
  ~vtkGLTFMaterial() override;

private:
  vtkGLTFMaterial(const vtkGLTFMaterial&) = delete;
  void operator=(const vtkGLTFMaterial&) = delete;

  bool ApplyProperty(vtkDataObject* block, vtkProperty* property, bool withActor);

  /// Image `image` of the SetImages mesh's field data (decoded on first use), or null with a
  /// warning.
  vtkImageData* MeshImage(int image);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
