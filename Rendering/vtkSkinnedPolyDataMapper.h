// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinnedPolyDataMapper
 * @brief   Skins a mesh in the vertex shader: the GPU counterpart of vtkSkinningFilter.
 *
 * Port 0: the mesh in bind pose (vtkPolyData) with the influence arrays of the data contract,
 * JOINTS_0/WEIGHTS_0 and optionally JOINTS_1/WEIGHTS_1 (1 to 4 components each, so at most 8
 * influences per vertex). Port 1: the skeleton (Armature data contract), connected with
 * SetSkeletonConnection or SetSkeletonData.
 *
 * The bind-pose points, normals and the influence arrays are uploaded once, as vertex
 * attributes (again only when the mesh changes). At every render the skeleton is updated at the
 * time requested of the mesh (UPDATE_TIME_STEP of port 0, which vtkSkeletonAnimationPlayer
 * sets), its joint palette is rebuilt exactly as vtkSkinningFilter builds it, and uploaded:
 *
 * - as a uniform array when the skeleton has at most MaximumUniformJoints joints and the
 *   OpenGL implementation's GL_MAX_VERTEX_UNIFORM_COMPONENTS leaves room for it;
 * - otherwise as a texture buffer (samplerBuffer, RGBA32F texels read with texelFetch), which
 *   holds skeletons of any practical size (thousands of joints).
 *
 * PaletteStorage forces either path. The vertex shader (VTK's own, through shader
 * replacements) blends each vertex's matrix and transforms the position, the normal (by the
 * blend's cofactor, renormalised) and the tangent, with the CPU filter's semantics:
 *
 * - LINEAR: B = sum w_i S_i, divided by the weight sum when NormalizeWeights is on;
 * - DUAL_QUATERNION: Kavan's dual-quaternion blend in the hemisphere of the first influence,
 *   with the two-phase fallback for joints with scale or shear (their stretch about the bind
 *   position blended linearly, applied first); single-joint vertices get their joint's matrix.
 *
 * Vertices whose weights are all zero keep their rest position (counted, one warning). The GPU
 * computes in single precision where the CPU filter uses double: positions agree to about 1e-6
 * of the mesh size, invisible at any rendering resolution.
 *
 * Bounds follow the pose: each joint's box of the bind-pose vertices it influences is moved by
 * its skinning matrix and the boxes are merged (plus the rest positions of unweighted vertices).
 * For LINEAR with normalised weights every skinned vertex is a convex combination of its
 * joints' images, so the box contains the mesh; without normalisation the box is scaled by the
 * extreme weight sums. DUAL_QUATERNION moves a vertex along the screw motion between its
 * joints' images instead of averaging them: each joint's moved box is padded by half the
 * largest distance between its image and another joint's image of the vertices they share
 * (taken at the corners of their shared bind-pose box), which contains that motion for
 * vertices of two rigid joints; with more influences, and for joints with scale or shear
 * (padded by their moved box's half-diagonal as well), it is an estimate, checked against the
 * CPU result in the tests.
 *
 * Bad input is an error naming the array, the vertex or the joint, and nothing is drawn: no
 * skeleton connected, an invalid skeleton, missing or mismatched JOINTS_n/WEIGHTS_n, joint
 * indices out of range, negative or NaN weights. More than 8 influences (a third set, or a set
 * with more than 4 components) is an error too: the mapper never drops influences silently;
 * limit them with vtkSkinWeightTools::SetMaximumInfluences or skin with vtkSkinningFilter.
 *
 * Crowds: with InstanceTimes set (one value per instance), the mesh is uploaded once and drawn
 * once per instance, instance i posed by the skeleton's clip ActiveClip at InstanceTimes[i]
 * (as vtkSkinningFilter poses a block that carries PoseTime). All the instances' palettes go
 * to one buffer (uniforms while they fit, else the texture buffer); each primitive is drawn
 * once for all of them (glDrawElementsInstanced, gl_InstanceID picking the palette), or once
 * per instance with an offset uniform when picking or drawing edges or vertices. The bounds are
 * the union of the instances' bounds.
 *
 * The VBO shift and scale of vtkOpenGLPolyDataMapper is disabled: the palette acts on the
 * mesh's own coordinates.
 *
 * @sa vtkSkinningFilter vtkSkeletonAnimationPlayer
 */
#ifndef vtkSkinnedPolyDataMapper_h
#define vtkSkinnedPolyDataMapper_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkOpenGLPolyDataMapper.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkAlgorithmOutput;
class vtkDataArray;
class vtkPolyData;

class VTKARMATURERENDERING_EXPORT vtkSkinnedPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkSkinnedPolyDataMapper* New();
  vtkTypeMacro(vtkSkinnedPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The skeleton (port 1).
   */
  void SetSkeletonConnection(vtkAlgorithmOutput* output);
  void SetSkeletonData(vtkPolyData* skeleton);
  ///@}

  enum Methods
  {
    LINEAR = 0,
    DUAL_QUATERNION = 1
  };

  ///@{
  /**
   * LINEAR (default) or DUAL_QUATERNION, as vtkSkinningFilter::SetMethod.
   */
  vtkSetClampMacro(Method, int, LINEAR, DUAL_QUATERNION);
  vtkGetMacro(Method, int);
  void SetMethodToLinear() { this->SetMethod(LINEAR); }
  void SetMethodToDualQuaternion() { this->SetMethod(DUAL_QUATERNION); }
  const char* GetMethodAsString() const
  {
    return this->Method == DUAL_QUATERNION ? "DualQuaternion" : "Linear";
  }
  ///@}

  ///@{
  /**
   * Divide each vertex's linear blend by its weight sum. Default on (LINEAR only, as in
   * vtkSkinningFilter).
   */
  vtkSetMacro(NormalizeWeights, bool);
  vtkGetMacro(NormalizeWeights, bool);
  vtkBooleanMacro(NormalizeWeights, bool);
  ///@}

  enum PaletteStorages
  {
    AUTOMATIC = 0,
    UNIFORMS = 1,
    TEXTURE_BUFFER = 2
  };

  ///@{
  /**
   * Where the joint palette goes: AUTOMATIC (default: uniforms up to MaximumUniformJoints
   * joints when the implementation's uniform limit allows, a texture buffer past that),
   * UNIFORMS (an error when the palette does not fit) or TEXTURE_BUFFER.
   */
  vtkSetClampMacro(PaletteStorage, int, AUTOMATIC, TEXTURE_BUFFER);
  vtkGetMacro(PaletteStorage, int);
  void SetPaletteStorageToAutomatic() { this->SetPaletteStorage(AUTOMATIC); }
  void SetPaletteStorageToUniforms() { this->SetPaletteStorage(UNIFORMS); }
  void SetPaletteStorageToTextureBuffer() { this->SetPaletteStorage(TEXTURE_BUFFER); }
  ///@}

  ///@{
  /**
   * The largest skeleton AUTOMATIC puts in uniforms. Default 256.
   */
  vtkSetClampMacro(MaximumUniformJoints, int, 1, 4096);
  vtkGetMacro(MaximumUniformJoints, int);
  ///@}

  ///@{
  /**
   * Crowd drawing (see the class notes): one instance per value, posed at that time by the
   * skeleton's clip ActiveClip. None (the default) or an empty array: one instance, the
   * skeleton as it arrives. Values must be finite (an error names the instance).
   */
  void SetInstanceTimes(vtkDataArray* times);
  vtkDataArray* GetInstanceTimes();
  vtkSetClampMacro(ActiveClip, int, 0, VTK_INT_MAX);
  vtkGetMacro(ActiveClip, int);
  ///@}

  /**
   * Instances drawn by the last render (1 without InstanceTimes).
   */
  vtkGetMacro(NumberOfInstancesDrawn, int);

  /**
   * The storage the last render used: UNIFORMS or TEXTURE_BUFFER, AUTOMATIC before the first
   * successful render.
   */
  vtkGetMacro(PaletteStorageInUse, int);

  /**
   * Vertices whose weights are all zero (kept at rest), counted when the mesh was checked.
   */
  vtkGetMacro(NumberOfZeroWeightVertices, vtkIdType);

  /**
   * How many times the mesh (points, normals, influences) was uploaded to vertex buffers:
   * once, and again only when the mesh, the actor or a setting of the mapper changes (VTK
   * rebuilds its buffers on any Modified), however often the pose does.
   */
  vtkGetMacro(NumberOfMeshUploads, int);

  /**
   * Joints of the skeleton last used (0 before the first render or bounds request).
   */
  vtkIdType GetNumberOfJoints() const;

  /**
   * Influences the GPU blends per vertex at most: two sets of four.
   */
  static int GetMaximumNumberOfInfluences() { return 8; }

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * Ignored (with a warning) unless it disables the shift and scale: see the class notes.
   */
  void SetVBOShiftScaleMethod(int method) override;

protected:
  vtkSkinnedPolyDataMapper();
  ~vtkSkinnedPolyDataMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void ComputeBounds() override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders,
    vtkRenderer* ren,
    vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;

  int Method = LINEAR;
  bool NormalizeWeights = true;
  int PaletteStorage = AUTOMATIC;
  int MaximumUniformJoints = 256;
  int PaletteStorageInUse = AUTOMATIC;
  vtkIdType NumberOfZeroWeightVertices = 0;
  int NumberOfMeshUploads = 0;
  int ActiveClip = 0;
  int NumberOfInstancesDrawn = 0;

private:
  vtkSkinnedPolyDataMapper(const vtkSkinnedPolyDataMapper&) = delete;
  void operator=(const vtkSkinnedPolyDataMapper&) = delete;

  /// Updates the skeleton at the mesh's requested time, checks the mesh and builds the
  /// palette for the current method. False (after an error) when nothing can be drawn.
  bool PreparePose();

  /// vtkErrorMacro(message), once while the inputs stay the same. Returns false.
  bool ReportError(const std::string& message);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
