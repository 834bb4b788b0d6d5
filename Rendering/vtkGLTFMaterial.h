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
 * occlusion texture's strength when both use the same image, else none), each with its
 * sampler's wrap mode and mipmaps for mipmap filters. It works the same for a mapper drawing
 * the CPU-skinned block and for vtkSkinnedPolyDataMapper drawing the bind-pose block (the
 * field data and TEXCOORD_0 pass through vtkSkinningFilter).
 *
 * What VTK 9.1 cannot show is left out, and reported by GetNotes(): a texture on
 * another texcoord set than TEXCOORD_0 (a mapper draws the active texture coordinates only),
 * a normal texture (VTK needs 3-component active tangents, glTF's are 4-component), alpha
 * MASK's cutoff (drawn opaque), COLOR_0 vertex colours (PBR scalars would replace the base
 * colour, not multiply it). OPAQUE is opaque, BLEND uses the base colour's alpha.
 *
 * Textures are cached per image, so blocks sharing an image share one vtkTexture.
 */
#ifndef vtkGLTFMaterial_h
#define vtkGLTFMaterial_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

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
   * What the last Apply() left out, one line each ("" when everything is shown).
   */
  const char* GetNotes();

protected:
  vtkGLTFMaterial();
  ~vtkGLTFMaterial() override;

private:
  vtkGLTFMaterial(const vtkGLTFMaterial&) = delete;
  void operator=(const vtkGLTFMaterial&) = delete;

  /// Image `image` of the SetImages mesh's field data (decoded on first use), or null with a
  /// warning.
  vtkImageData* MeshImage(int image);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
