// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private helper of vtkGLTFCharacterReader: builds what the reader outputs (the skeleton, the
// mesh blocks and the clips) from a glTF model whose buffers ArmatureGLTFLoader has loaded.
// Not wrapped: it exposes core types.
//
// The build runs in stages, one file each, every stage reading what the previous ones built:
//   ArmatureGLTFDocumentSkeleton.cxx  nodes and skins -> the skeleton (GLTFSkeletonMapping)
//   ArmatureGLTFDocumentMeshes.cxx    mesh nodes of the default scene -> one vtkPolyData block
//                                     per (node, primitive), influences mapped onto the
//                                     skeleton; ArmatureGLTFDocumentRigid.cxx gives a mesh
//                                     without a skin its one influence (weight 1, its node)
//   ArmatureGLTFDocumentMorphs.cxx    (part of the mesh stage) morph target deltas and weights
//   ArmatureGLTFDocumentImages.cxx    images -> vtkImageData (PNG, JPEG through VTK's readers)
//   ArmatureGLTFDocumentMaterials.cxx a block's material -> its field data (from the meshes
//                                     stage)
//   ArmatureGLTFDocumentClips.cxx     animations -> clips of the skeleton's joints
// and BuildDocument (ArmatureGLTFDocument.cxx) writes the skeleton and its clips into the
// data contract once every stage has succeeded. Every accessor goes through ReadAccessor
// (ArmatureGLTFAccessor.h), so each stage checks decoded values, never raw bytes.
#ifndef ArmatureGLTFDocument_h
#define ArmatureGLTFDocument_h

#include "AnimationClip.h"
#include "GLTFBindFrame.h"
#include "GLTFSkeletonMapping.h"
#include "Skeleton.h"

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkGLTFDocumentLoader.h"    // For vtkGLTFDocumentLoader::Model
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

namespace armature
{
namespace gltf
{

/// One block of the mesh output: one primitive of the mesh of one node.
struct PrimitiveInfo
{
  std::string Name; ///< the block name, "<node name>/<mesh name>/<primitive index>"
  int Node = -1;
  int Mesh = -1;
  int Primitive = -1; ///< index in the mesh's primitives
  int Skin = -1;      ///< the node's skin, -1 for a rigid block
  int Joint = -1;     ///< a rigid block's joint (its node's), -1 for a skinned block
  int Material = -1;  ///< glTF material index, -1 for none (glTF's default material)
  vtkIdType Points = 0;
  int Sets = 0;         ///< JOINTS_n / WEIGHTS_n pairs
  int MorphTargets = 0; ///< the primitive's morph targets (deltas on the block)
};

/// One animation of the file, a clip or not.
struct AnimationInfo
{
  std::string Name;
  int MorphChannels = 0;
};

/// What a clip came from.
struct ClipInfo
{
  int Animation = 0; ///< index of its animation in the file
  int MorphChannels = 0;
};

struct SkinInfo
{
  std::string Name;
  std::vector<int> Joints; ///< the skeleton joint of each skin joint, in skin order
};

/// Everything read from one file; built completely before it replaces the reader's cached
/// document, so a failed read leaves nothing half-loaded.
struct Document
{
  vtkNew<vtkMultiBlockDataSet> Mesh;
  vtkNew<vtkPolyData> Skeleton; ///< the rest pose, GLTFNode array and the clips in field data
  armature::Skeleton Rest;
  GLTFSkeletonMapping Mapping; ///< nodes and skins onto the joints of Rest
  /// Per skin: the frame its bind-pose mesh is moved into and its inverse binds rebased onto
  /// (GLTFBindFrame.h), so that the mesh blocks and the skeleton at rest overlay.
  std::vector<GLTFBindFrame> BindFrames;
  std::vector<AnimationClip> Clips;
  std::vector<ClipInfo> ClipInfos; ///< one per clip
  std::vector<AnimationInfo> Animations;
  std::vector<SkinInfo> Skins;
  std::vector<PrimitiveInfo> Primitives; ///< one per block of Mesh
  /// The file's images, decoded (PNG or JPEG; null for one that cannot be used), and names.
  std::vector<vtkSmartPointer<vtkImageData>> Images;
  std::vector<std::string> ImageNames;
  std::vector<std::string> MaterialNames; ///< one per material of the file
  /// Mesh nodes with morph targets, in block order: their names (the blocks' MorphNode), their
  /// number of targets, and each glTF node's index among them (-1: none).
  std::vector<std::string> MorphNodes;
  std::vector<int> MorphNodeTargets;
  std::vector<int> MorphNodeOfNode;
  /// Per mesh, its morph target names (LoadModel's targetNames), set before BuildDocument;
  /// a mesh's names become its blocks' MorphTargetNames when there is one per target.
  std::vector<std::vector<std::string>> MeshTargetNames;
  /// Per animation and sampler, the buffer views of its float64 keys (LoadModel's
  /// samplerFloat64), set before BuildDocument; used in place of the float32 accessors when
  /// they agree with them.
  std::vector<std::vector<std::array<int, 2>>> SamplerFloat64;
  /// Per node, its translation, rotation and scale as the JSON's doubles (LoadModel's
  /// nodeTRS), set before BuildDocument; used in place of the loader's floats.
  std::vector<std::vector<double>> NodeTRS;
  std::vector<std::string> Warnings; ///< for the reader to report, one line each
};

/// Builds `doc` (a fresh Document) from `model`, whose Buffers are loaded. With
/// normalizeWeights, each vertex's weights (over all its sets) are divided by their sum when
/// it is not 0 or 1. Returns "" or the first problem, naming the node, skin, mesh primitive
/// or animation channel ("skin 0 ('rig') has 1 inverse bind matrices for 2 joints"); after a
/// failure `doc` is partly built and must be discarded.
VTKARMATUREFILTERS_EXPORT std::string BuildDocument(const vtkGLTFDocumentLoader::Model& model,
  bool normalizeWeights,
  Document& doc);

/// The stages of BuildDocument, in their order; each returns "" or what is wrong.
/// Rest, Mapping, BindFrames and Skins from the nodes and skins.
std::string BuildSkeleton(const vtkGLTFDocumentLoader::Model& model, Document& doc);
/// Images and ImageNames: every image of the file decoded (embedded data URI, buffer view or
/// external file next to the .gltf), a warning naming each one that cannot be used.
void BuildImages(const vtkGLTFDocumentLoader::Model& model, Document& doc);
/// Writes material `material` of a primitive (-1: glTF's default material) as field data of
/// `block` (docs/DataContract.md, "glTF materials"), after BuildImages and after the block's
/// point arrays exist: a texture slot is written only when its texture, its decoded image and
/// its TEXCOORD_n set exist, else a warning naming the slot (the block is drawn without it).
void BuildMaterial(const vtkGLTFDocumentLoader::Model& model,
  Document& doc,
  int material,
  const std::string& label,
  vtkPolyData* block);
/// Mesh and Primitives (and warnings), after BuildSkeleton and BuildImages. Each skinned
/// block's positions, normals and tangents are moved into its skin's bind frame, each rigid
/// block's into its joint's bind pose (inverseBind^-1).
std::string BuildMeshes(const vtkGLTFDocumentLoader::Model& model,
  bool normalizeWeights,
  Document& doc);
/// Gives `block`, a rigid block already in its bind pose, its one influence set on joint
/// `joint` (JOINTS_0 = joint, WEIGHTS_0 = 1; unsigned short indices, int beyond 65536
/// joints).
void BuildRigidInfluence(int joint, std::size_t numberOfJoints, vtkPolyData* block);
/// Part of BuildMeshes (ArmatureGLTFDocumentMorphs.cxx): the morph targets of primitive
/// `primitive` of the mesh on node `node`, whose block `pd` has its points: the deltas as
/// point arrays MorphPosition_k / MorphNormal_k / MorphTangent_k, the default weights (the
/// node's, else the mesh's, else 0) as the field array MorphWeights and the node's name in
/// the morph nodes (doc.MorphNodes) as MorphNode; sets info.MorphTargets. Runs before the
/// block is moved into its `bindFrame` (its skin's bind frame, or a rigid block's bind pose),
/// and moves the deltas with it: positions by its linear part L, normals by L^-T and tangents
/// by L, each scaled per vertex as the block's renormalised normal or tangent is, so the
/// morphed direction is the moved one.
std::string BuildMorphTargets(const vtkGLTFDocumentLoader::Model& model,
  int node,
  std::size_t primitive,
  const std::string& label,
  const Mat4& bindFrame,
  vtkPolyData* pd,
  PrimitiveInfo& info,
  Document& doc);
/// Clips, ClipInfos and Animations, after BuildSkeleton.
std::string BuildClips(const vtkGLTFDocumentLoader::Model& model, Document& doc);

/// Per node: 1 when it is reachable from the default scene (every node when the file has no
/// scene). Out-of-range child indices are skipped and each node is visited once.
std::vector<char> SceneNodes(const vtkGLTFDocumentLoader::Model& model);

/// " ('name')", or "" for an empty name: how messages name glTF objects.
std::string Quoted(const std::string& name);
/// "node 3 ('hand')" for messages; `node` is a valid node index.
std::string NodeLabel(const vtkGLTFDocumentLoader::Model& model, int node);

} // namespace gltf
} // namespace armature

#endif
