// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGLTFCharacterReader
 * @brief   Reads a skinned glTF 2.0 character (.gltf, .glb): bind-pose mesh, skeleton, clips.
 *
 * Output port 0: the mesh in bind pose, always a vtkMultiBlockDataSet with one vtkPolyData
 * block per (mesh node of the default scene, primitive of its mesh): node index order, then
 * primitive order, so a mesh instanced on several nodes gives blocks for each. Block names are
 * "<node name>/<mesh name>/<primitive index>" ("node<i>" / "mesh<i>" for empty names; a node
 * name already used by an earlier mesh node gets ".node<i>" appended, so names are unique).
 * A node with a skin gives skinned blocks. A node without one gives rigid blocks: the mesh is
 * rigidly attached to its node, which is a joint of the skeleton, so the block has one
 * influence set (JOINTS_0 = that joint, WEIGHTS_0 = 1) and its points, normals and tangents
 * are in the bind pose M_id v (M_id the joint's bind transform, the inverse of its
 * InverseBind: the node's rest world transform, or the skin's bind pose when a skin uses the
 * node as a joint too); skinning then moves it by the node's animated world transform, exactly
 * like glTF. Each block has float points,
 * "Normals" (active normals), "Tangents" (4 components, w the bitangent sign; a named array, as
 * VTK 9.1's active tangents take 3 components only), "TEXCOORD_n" as (u, 1 - v), VTK's texture
 * origin (the first active), "COLOR_n" (the first active scalars), any custom attribute under its
 * glTF name, and every JOINTS_n / WEIGHTS_n set: JOINTS_n as unsigned short (int beyond 65535
 * joints) indices into the skeleton of port 1, WEIGHTS_n as float, normalized-integer weights
 * decoded as glTF specifies (a rigid mesh's own JOINTS_n / WEIGHTS_n, meaningless without a skin,
 * are dropped). The mesh is in the skeleton's frame: each skin's vertices are moved by its bind
 * frame B (what the node transforms at rest put above the bind space, such as RiggedFigure's
 * Z_UP rotation; see GLTFBindFrame.h), normals and tangents turned with it, and the skin's
 * inverse bind matrices are rebased onto it, so the skinned result is glTF's while the
 * bind-pose mesh overlays the skeleton at rest (Skinning is the identity there, as the data
 * contract has it). Port 0 is always multiblock so that its type does not depend on the file;
 * vtkSkinningFilter skins it block by block and vtkCompositePolyDataMapper2 renders it.
 *
 * Output port 1: the skeleton in the Armature data contract (JointName, JointParent, RestLocal,
 * InverseBind, PoseLocal, PoseWorld, Skinning, plus "GLTFNode", the node index of each joint),
 * posed by the active clip at the UPDATE_TIME_STEP requested on port 1. Its joints are the
 * nodes that the skins use, the nodes of rigid meshes, plus their ancestors, so PoseWorld is
 * each node's glTF
 * world transform and skinning port 0 with port 1 gives glTF's
 * jointGlobal * inverseBind * v; the transform of the skinned mesh's own node is ignored, as
 * glTF requires (see GLTFSkeletonMapping.h for the details, including skins that share nodes
 * with different inverse bind matrices). All clips are stored in the skeleton's field data, so
 * the saved .vtp replays with vtkSkeletonReader.
 *
 * Clips are the glTF animations that move at least one skeleton joint (a rigid mesh's node
 * included) or the morph-target weights of a mesh that has targets. The active
 * clip is chosen by index (ActiveClip, default 0, -1: none, bind pose) or by name
 * (SetActiveClipName). Its key times (the union over its channels) are published as
 * TIME_STEPS and its extent as TIME_RANGE on both ports; any time in between is sampled
 * exactly (STEP; LINEAR, with shortest-path slerp for rotations; CUBICSPLINE with glTF's
 * tangent scaling) and times outside are clamped. Morph-target weight channels are clip
 * channels too (path 3 over the skeleton's MorphNodes): the posed skeleton carries the weights
 * at the requested time as MorphWeights_<node>, which vtkSkinningFilter applies to the deltas
 * of the mesh blocks (MorphPosition_k / MorphNormal_k / MorphTangent_k) before it skins; see
 * the data contract.
 *
 * The file is parsed by VTK's vtkGLTFDocumentLoader (JSON, data URIs, external buffers, GLB
 * chunks); accessors are decoded and range-checked by the reader itself. Malformed files
 * (truncated, bad indices, joint indices beyond their skin, wrong inverse bind matrix counts,
 * NaN keyframes, animations without channels...) give one error naming the problem, and no
 * output. The file is re-read only when its name, modification time or NormalizeWeights
 * changes.
 *
 * Pipeline: reader port 1 -> [IK...] -> vtkSkinningFilter port 1, reader port 0 ->
 * vtkSkinningFilter port 0; `UpdateTimeStep(t)` on the skinning filter gives the character at
 * time t.
 */
#ifndef vtkGLTFCharacterReader_h
#define vtkGLTFCharacterReader_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkDataObjectAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkIdList;
class vtkImageData;
class vtkMultiBlockDataSet;
class vtkPolyData;

class VTKARMATUREFILTERS_EXPORT vtkGLTFCharacterReader : public vtkDataObjectAlgorithm
{
public:
  static vtkGLTFCharacterReader* New();
  vtkTypeMacro(vtkGLTFCharacterReader, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .gltf or .glb file.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Index of the clip that poses the skeleton (-1: none, the bind pose). Default 0; a file
   * without clips gives the bind pose for 0 too. Setting an index clears ActiveClipName.
   */
  virtual void SetActiveClip(int index);
  vtkGetMacro(ActiveClip, int);
  ///@}

  ///@{
  /**
   * Choose the active clip by name instead (nullptr or "": use ActiveClip). An unknown name
   * is an error of the next update.
   */
  virtual void SetActiveClipName(const char* name);
  vtkGetStringMacro(ActiveClipName);
  ///@}

  ///@{
  /**
   * Divide each vertex's weights (over all its WEIGHTS_n sets) by their sum when it is not 0
   * or 1, as VTK's glTF loader does for WEIGHTS_0. Default on.
   */
  vtkSetMacro(NormalizeWeights, bool);
  vtkGetMacro(NormalizeWeights, bool);
  vtkBooleanMacro(NormalizeWeights, bool);
  ///@}

  /**
   * The mesh (port 0) and the skeleton (port 1) after an update.
   */
  vtkMultiBlockDataSet* GetMeshOutput();
  vtkPolyData* GetSkeletonOutput();

  ///@{
  /**
   * The clips of the file (after UpdateInformation). Out-of-range indices give nullptr, 0 or
   * an empty range.
   */
  int GetNumberOfClips() const;
  const char* GetClipName(int index) const;
  /** Index of a clip by name, -1 when none has it. */
  int FindClip(const char* name) const;
  void GetClipTimeRange(int index, double range[2]) const;
  /** Number of joint channels (one per animated node property). */
  int GetClipNumberOfChannels(int index) const;
  /** Number of morph-target weight channels of the clip's animation. */
  int GetClipNumberOfMorphWeightChannels(int index) const;
  /** Index of the clip's animation in the file. */
  int GetClipAnimationIndex(int index) const;
  ///@}

  ///@{
  /**
   * Animations in the file, clips or not, and their morph-target weight channels (after
   * UpdateInformation).
   */
  int GetNumberOfAnimations() const;
  const char* GetAnimationName(int index) const;
  int GetAnimationNumberOfMorphWeightChannels(int index) const;
  ///@}

  ///@{
  /**
   * The skins of the file (after UpdateInformation): name and the skeleton joint of each skin
   * joint (in skin order, the order JOINTS_n values refer to).
   */
  int GetNumberOfSkins() const;
  const char* GetSkinName(int index) const;
  void GetSkinJoints(int index, vtkIdList* joints) const;
  ///@}

  ///@{
  /**
   * The primitives of port 0 (after UpdateInformation): block name, vertex count, number of
   * influence sets (JOINTS_n / WEIGHTS_n pairs) and of morph targets.
   */
  int GetNumberOfPrimitives() const;
  const char* GetPrimitiveName(int index) const;
  vtkIdType GetPrimitiveNumberOfPoints(int index) const;
  int GetPrimitiveNumberOfInfluenceSets(int index) const;
  int GetPrimitiveNumberOfMorphTargets(int index) const;
  ///@}

  /**
   * The name of morph target `target` of primitive `index` (after UpdateInformation): its
   * mesh's `extras.targetNames` entry, as Blender writes them, or "" when the mesh has no
   * name per target, and out of range (the block's MorphTargetNames field array holds the
   * same names).
   */
  const char* GetPrimitiveMorphTargetName(int index, int target) const;

  ///@{
  /**
   * Where block `index` of port 0 comes from (after UpdateInformation; -1 / false out of
   * range): its glTF node, mesh, primitive index within the mesh, skin (-1 for a rigid block)
   * and material (-1: none, glTF's default material). A rigid block (a mesh on a node without
   * a skin) is skinned with weight 1 to GetPrimitiveJoint, the joint of its node (-1 for a
   * skinned block).
   */
  int GetPrimitiveNode(int index) const;
  int GetPrimitiveMesh(int index) const;
  int GetPrimitiveIndexInMesh(int index) const;
  int GetPrimitiveSkin(int index) const;
  bool GetPrimitiveIsRigid(int index) const;
  int GetPrimitiveJoint(int index) const;
  int GetPrimitiveMaterial(int index) const;
  ///@}

  ///@{
  /**
   * The materials of the file (after UpdateInformation): their number and names (nullptr out
   * of range). Each block's material is in its field data (GetPrimitiveMaterial gives its
   * index).
   */
  int GetNumberOfMaterials() const;
  const char* GetMaterialName(int index) const;
  ///@}

  ///@{
  /**
   * The images of the file (after UpdateInformation), decoded through VTK's PNG and JPEG
   * readers whether embedded (data URI), in a buffer view (.glb) or in a file next to the
   * .gltf. The texture slots of the blocks' material field data refer to them by index.
   * GetImage gives nullptr out of range and for an image that cannot be used (missing,
   * undecodable: a warning names it when the file is read, and the blocks that use it are
   * drawn without it). The images are shared, not copied: do not modify them. The mesh
   * output carries the same images, still encoded, in its field data (GLTFImage_<i>,
   * GLTFImageNames, GLTFImageMimeTypes: docs/DataContract.md, "glTF images"), so that they
   * travel with the mesh where the reader object does not (a .vtm, ParaView's Save Data).
   */
  int GetNumberOfImages() const;
  const char* GetImageName(int index) const;
  vtkImageData* GetImage(int index) const;
  ///@}

protected:
  vtkGLTFCharacterReader();
  ~vtkGLTFCharacterReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int ActiveClip = 0;
  char* ActiveClipName = nullptr;
  bool NormalizeWeights = true;

private:
  vtkGLTFCharacterReader(const vtkGLTFCharacterReader&) = delete;
  void operator=(const vtkGLTFCharacterReader&) = delete;

  /// Reads the file into the internals when needed. False (error reported) on failure.
  bool Load();
  /// The clip to play (-1: none) or -2 with an error reported.
  int ResolveActiveClip();

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
