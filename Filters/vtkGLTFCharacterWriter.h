// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGLTFCharacterWriter
 * @brief   Writes a skeleton, its clips and optionally its skinned mesh as glTF 2.0.
 *
 * Input port 0 (required): a skeleton in the Armature data contract. Input port 1
 * (optional): its bind-pose mesh, a vtkPolyData or a composite dataset of them (what
 * vtkGLTFCharacterReader's port 0 gives), whose JOINTS_n index the skeleton's joints.
 *
 * The file: one node per joint, named after it (JointName), in the hierarchy of JointParent,
 * with the translation, rotation and scale of RestLocal (a matrix when RestLocal has shear);
 * when the skeleton is a forest, one unnamed root node above its roots (glTF wants the joints
 * of a skin under one root). One skin over all the joints, in joint order, with InverseBind as
 * its inverseBindMatrices, so JOINTS_n values are written as they are. One mesh node per mesh
 * block, at the root of the scene: blocks named "<mesh>/<k>" (the reader's names) become
 * primitive k of mesh <mesh>, other blocks one mesh each. A block's polygons are written as
 * triangles (fanned), with POSITION (min and max), NORMAL (the active normals or "Normals",
 * renormalised), TANGENT (the active tangents or "Tangents"; w = 1 when 3 components),
 * TEXCOORD_n (arrays of that name, else the active texture coordinates as TEXCOORD_0),
 * COLOR_0 (an array of that name or the active scalars, 3 or 4 components in [0, 1]) and the
 * influences: all of a vertex's JOINTS_n / WEIGHTS_n sets gathered, zero weights dropped,
 * repeated joints merged, sorted by decreasing weight, divided by their sum and written as
 * ceil(k / 4) sets of 4 (unsigned byte or short joints, float weights), each vertex's
 * weights summing to 1 as glTF requires.
 *
 * Morph targets: a block with the field array MorphWeights (#T default weights) gets #T
 * targets, target k holding the POSITION, NORMAL and TANGENT deltas of its point arrays
 * MorphPosition_k, MorphNormal_k, MorphTangent_k (float VEC3; POSITION with min and max; a
 * target with none of them a zero POSITION; normal or tangent deltas of a block written
 * without normals or tangents are left out with a warning, as glTF morphs only attributes the
 * primitive has). The mesh gets the block's MorphWeights as its "weights" and its
 * MorphTargetNames as extras.targetNames (Blender's convention), and its node is named after
 * the block's MorphNode, so the file reads back with the same morph node. Every block of one
 * glTF mesh must have the same number of targets, default weights and MorphNode.
 *
 * Animation: every clip of the skeleton's field data (or the one ClipIndex or ClipName
 * selects) becomes one glTF animation of the same name, each channel keeping its interpolation
 * (STEP, LINEAR, CUBICSPLINE) and keys. A weights channel (path 3, over the skeleton's
 * MorphNodes) becomes a "weights" channel on the mesh node of the blocks whose MorphNode it
 * names, one scalar per target and key (CUBICSPLINE: in-tangents, values, out-tangents of a
 * key, glTF's layout); it is left out with a warning when no block has that MorphNode. A skeleton
 * without clips whose input publishes TIME_STEPS (a pose computed upstream: IK, blending,
 * retargeting) is baked into one clip named BakedClipName: the input is updated at each of its time
 * steps, or every 1 / SampleRate seconds over its TIME_RANGE when SampleRate is positive, and each
 * joint's PoseLocal becomes LINEAR translation, rotation and scale keys (a channel whose value
 * never changes is left out), and the posed skeleton's MorphWeights_<node> arrays (present at every
 * time) LINEAR weights keys. Bake selects: BAKE_AUTO (the default, as just described), BAKE_ALWAYS
 * (bake even when the skeleton carries clips, e.g. to resample a clip at SampleRate), BAKE_NEVER
 * (the clips, or the rest pose only).
 *
 * Materials: a block's material field data (vtkGLTFCharacterReader's: MaterialIndex,
 * MaterialName, BaseColorFactor, MetallicRoughnessFactor, EmissiveFactor, AlphaMode,
 * AlphaCutoff, DoubleSided, NormalScale, OcclusionStrength and the texture slots
 * BaseColorTexture, MetallicRoughnessTexture, NormalTexture, OcclusionTexture, EmissiveTexture
 * of (image, texcoord set, wrapS, wrapT, minFilter, magFilter)) becomes the primitive's glTF
 * material; MaterialIndex -1 (the reader's "no material") or no material arrays at all write
 * none. Identical materials, samplers and textures are written once. A slot's image is one of
 * the images added with AddImage, written in a buffer view (.glb, .bin) or as a data URI
 * (embedded .gltf). A slot whose image was not given (or is nullptr), or whose texcoord set
 * the written primitive lacks, is left out with a warning, as is a factor outside glTF's
 * range (the default is written); an image that cannot be encoded as PNG (not 2D, or other
 * than 1 to 4 components of unsigned char or short) is an error.
 *
 * Format: FileType AUTO (the default) writes .glb when the file name ends in ".glb" (any
 * case), else .gltf; GLTF and GLB force one. A .gltf embeds its buffer as a base64 data URI
 * unless EmbedBuffers is off, then the buffer goes to "<name>.bin" beside it. The file is
 * written to a temporary file in the same folder and renamed, so a failure never leaves half
 * a file and an existing file is replaced only by a complete one.
 *
 * Errors (vtkErrorMacro, nothing written): no file name, a missing folder, an invalid
 * skeleton (ReadSkeleton's message: duplicate or empty names, bad parents, non-finite
 * transforms), a non-finite PoseLocal while baking, an invalid clip, key times below 0 (glTF
 * forbids them) or too close to stay increasing in float, a mesh block that is not polydata,
 * has cells other than polygons, or influences that are negative, non-finite, out of the
 * skeleton's range or all zero for a vertex (glTF has no unskinned vertex in a skinned mesh),
 * blocks of one glTF mesh with different numbers of morph targets (or other default weights or
 * MorphNode), morph arrays of the wrong shape or non-finite, MorphTargetNames of another count,
 * a weights channel whose number of weights per key is not its mesh's number of targets, an
 * image that cannot be encoded.
 *
 * The buffer is not held in memory: the accessors are laid out (and checked) first, then the
 * JSON is written and the binary data streamed accessor by accessor in chunks of 1 MiB, so a
 * write needs about the memory of the clips and images, not that of the file.
 */
#ifndef vtkGLTFCharacterWriter_h
#define vtkGLTFCharacterWriter_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkWriter.h"

#include "vtkSmartPointer.h" // For the images

#include <string> // For the image names
#include <vector> // For the images

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkImageData;

class VTKARMATUREFILTERS_EXPORT vtkGLTFCharacterWriter : public vtkWriter
{
public:
  static vtkGLTFCharacterWriter* New();
  vtkTypeMacro(vtkGLTFCharacterWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FileTypes
  {
    AUTO = 0,
    GLTF = 1,
    GLB = 2
  };

  enum BakeModes
  {
    BAKE_AUTO = 0,
    BAKE_ALWAYS = 1,
    BAKE_NEVER = 2
  };

  ///@{
  /**
   * The .gltf or .glb file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * AUTO (by the file name's extension), GLTF or GLB. Default AUTO.
   */
  vtkSetClampMacro(FileType, int, AUTO, GLB);
  vtkGetMacro(FileType, int);
  ///@}

  ///@{
  /**
   * For .gltf: embed the buffer as a data URI (default on) or write "<name>.bin" beside it.
   */
  vtkSetMacro(EmbedBuffers, bool);
  vtkGetMacro(EmbedBuffers, bool);
  vtkBooleanMacro(EmbedBuffers, bool);
  ///@}

  ///@{
  /**
   * When the pose is baked: 0 (the default) samples the input's TIME_STEPS; a positive rate
   * samples its TIME_RANGE every 1 / rate seconds (and at its end).
   */
  vtkSetClampMacro(SampleRate, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleRate, double);
  ///@}

  ///@{
  /**
   * BAKE_AUTO, BAKE_ALWAYS or BAKE_NEVER (see the class description). Default BAKE_AUTO.
   */
  vtkSetClampMacro(Bake, int, BAKE_AUTO, BAKE_NEVER);
  vtkGetMacro(Bake, int);
  ///@}

  ///@{
  /**
   * The name of the baked clip. Default "baked".
   */
  vtkSetStringMacro(BakedClipName);
  vtkGetStringMacro(BakedClipName);
  ///@}

  ///@{
  /**
   * Which clips to write: ClipIndex -1 (the default) writes every clip, k >= 0 only clip k;
   * ClipName (when not empty) only the clip of that name. An unknown clip is an error.
   */
  vtkSetMacro(ClipIndex, int);
  vtkGetMacro(ClipIndex, int);
  vtkSetStringMacro(ClipName);
  vtkGetStringMacro(ClipName);
  ///@}

  ///@{
  /**
   * The mesh (input port 1, optional).
   */
  void SetMeshConnection(vtkAlgorithmOutput* output);
  void SetMeshData(vtkDataObject* mesh);
  ///@}

  ///@{
  /**
   * The images the blocks' texture slots index (image k of a slot is the k-th image added;
   * vtkGLTFCharacterReader's GetImage(k) in the same order, nullptr included, keeps the
   * indices): AddImage appends one with an optional name. Only the images a written texture
   * uses are written, as their "EncodedImage" bytes when they are PNG or JPEG (what the
   * reader keeps), else encoded as PNG. The images are not copied: do not modify them before
   * Write(). Without AddImage the writer takes the images its mesh input carries in its field
   * data (the reader's mesh composite or a .vtm of it: docs/DataContract.md, "glTF images");
   * AddImage keeps priority.
   */
  void AddImage(vtkImageData* image, const char* name = nullptr);
  void RemoveAllImages();
  int GetNumberOfImages() const;
  vtkImageData* GetImage(int index) const;
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkGLTFCharacterWriter();
  ~vtkGLTFCharacterWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  int FileType = AUTO;
  bool EmbedBuffers = true;
  double SampleRate = 0.0;
  int Bake = BAKE_AUTO;
  char* BakedClipName = nullptr;
  int ClipIndex = -1;
  char* ClipName = nullptr;
  std::vector<vtkSmartPointer<vtkImageData>> Images;
  std::vector<std::string> ImageNames;

private:
  vtkGLTFCharacterWriter(const vtkGLTFCharacterWriter&) = delete;
  void operator=(const vtkGLTFCharacterWriter&) = delete;
};

#endif
