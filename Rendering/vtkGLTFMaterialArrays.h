// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGLTFMaterialArrays
 * @brief   Makes the point arrays a glTF block's material draws with active, as VTK 9.1 needs.
 *
 * VTK 9.1's mapper samples every texture with the active texture coordinates and draws a
 * normal texture only with 3-component active tangents. For each vtkPolyData block with glTF
 * material field data (docs/DataContract.md), the output is the block with:
 *
 * - the texture coordinates `TEXCOORD_s` active, s = vtkGLTFMaterial::GetTexCoordSet (the base
 *   colour texture's set; vtkGLTFMaterial::Apply leaves out textures on other sets and says
 *   so);
 * - when the material has a normal texture, 3-component active tangents `TangentsXYZ`: the xyz
 *   of the block's `Tangents` (glTF's TANGENT, 4 components; skinned by vtkSkinningFilter on
 *   the CPU path, skinned in the vertex shader by vtkSkinnedPolyDataMapper), or, without them,
 *   tangents generated from the normals and the texture coordinates (vtkPolyDataTangents, as
 *   glTF asks of a client when TANGENT is absent; a warning) when GenerateTangents is on.
 *   The handedness w is drawn by vtkGLTFMaterial::Apply(block, actor) (VTK 9.1 alone builds
 *   the bitangent as cross(N, T), glTF as cross(N, T) * w). Without tangents, normals or
 *   texture coordinates the normal texture is not drawn (a warning).
 *
 * Blocks without material field data pass unchanged. Place it after vtkSkinningFilter (CPU
 * path) or before vtkSkinnedPolyDataMapper (GPU path); composite inputs are processed block by
 * block. Warnings are reported once while they stay the same.
 *
 * @sa vtkGLTFMaterial vtkGLTFCharacterReader
 */
#ifndef vtkGLTFMaterialArrays_h
#define vtkGLTFMaterialArrays_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class VTKARMATURERENDERING_EXPORT vtkGLTFMaterialArrays : public vtkPolyDataAlgorithm
{
public:
  static vtkGLTFMaterialArrays* New();
  vtkTypeMacro(vtkGLTFMaterialArrays, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Generate tangents for a normal texture when the block has none. Default on.
   */
  vtkSetMacro(GenerateTangents, bool);
  vtkGetMacro(GenerateTangents, bool);
  vtkBooleanMacro(GenerateTangents, bool);
  ///@}

  /**
   * The name of the 3-component active tangents the filter adds: "TangentsXYZ".
   */
  static const char* GetTangentsArrayName() { return "TangentsXYZ"; }

protected:
  vtkGLTFMaterialArrays() = default;
  ~vtkGLTFMaterialArrays() override = default;

  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool GenerateTangents = true;

private:
  vtkGLTFMaterialArrays(const vtkGLTFMaterialArrays&) = delete;
  void operator=(const vtkGLTFMaterialArrays&) = delete;

  std::string LastWarning; // reported once while it stays the same
};

#endif
