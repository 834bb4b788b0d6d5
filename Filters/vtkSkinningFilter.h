// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinningFilter
 * @brief   Linear blend or dual-quaternion skinning of a mesh by a skeleton, per time step.
 *
 * Port 0: the mesh, any vtkPointSet (polydata, unstructured grid...) or a composite dataset of
 * them (skinned block by block), in bind pose, with point arrays JOINTS_0 (integer, joint
 * indices into the skeleton) and WEIGHTS_0 (float or double) with the same number of
 * components (4 in glTF), and optionally JOINTS_1/WEIGHTS_1... for more influences.
 * Port 1: the skeleton (Armature data contract). PoseWorld and Skinning are always recomputed
 * from its PoseLocal, so an edited PoseLocal takes effect.
 *
 * Crowds (docs/DataContract.md, "Crowds"): a composite mesh is skinned in one parallel loop
 * over all its blocks' vertices, and each block can have its own pose, in either of two forms:
 *  - port 1 is a composite of skeletons with the mesh's structure: the block at flat index i
 *    is posed by the skeleton at flat index i (each pedestrian of a simulation its own);
 *  - port 1 is one skeleton with clips, and a block carries the field array PoseTime (its own
 *    time) or PoseTimeOffset (added to the skeleton's time step, else the requested one): the
 *    skeleton's clip ActiveClip is sampled there for that block (one rig at many phases).
 *    Blocks without either are posed by the skeleton as it is.
 * Blocks that share their influence arrays are checked once for all of them.
 *
 * Output: the mesh with skinned points v_a = sum_i w_i M_ia M_id^-1 v_d (same precision as the
 * input points), normals transformed by the blended matrix's inverse-transpose (its cofactor,
 * exact also when the blend is not rigid) and renormalised, tangents transformed by its linear
 * part and renormalised (w kept), every other array passed through and the topology shared.
 * The input is never modified.
 *
 * Every skinned output block (each vtkPointSet, alone or in a composite) carries the field
 * array `SkinnedAtTime` (GetSkinnedAtTimeArrayName(); one double): the skeleton's time step it
 * was posed at (a block with PoseTime or PoseTimeOffset: its own time), NaN when the skeleton
 * had none. A mesh that carries it is already posed: it is
 * refused as input (an error naming the array), so a mesh is never skinned twice; skin its bind
 * pose instead.
 *
 * Weights are normalised to sum to 1 when NormalizeWeights is on (the default, as VTK's glTF
 * reader does). A vertex whose weights are all zero keeps its rest position; such vertices
 * are counted in one warning per execution. Bad input (missing or mismatched arrays, joint
 * indices out of range, negative or NaN weights, an invalid skeleton) is an error that names
 * the vertex, array or joint.
 *
 * Time comes from the skeleton port: TIME_STEPS and TIME_RANGE are those of port 1, and
 * `UpdateTimeStep(t)` on this filter poses the skeleton at t and skins the mesh with it. The
 * skeleton is always requested whole, while pieces requested downstream go to the mesh port.
 *
 * The kernel runs with vtkSMPTools on raw float/double points; validation of the weights runs
 * once per change of the influence arrays, and output arrays are reused across time steps
 * when nothing else holds them.
 *
 * Large meshes are skinned in up to 10 consecutive chunks of vertices (each one parallel):
 * ProgressEvent reports the share of points done (over all blocks) after each chunk, and
 * AbortExecute, checked before each chunk, stops the execution with an empty output (not an
 * error; the next update runs again).
 */
#ifndef vtkSkinningFilter_h
#define vtkSkinningFilter_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPassInputTypeAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkPointSet;

class VTKARMATUREFILTERS_EXPORT vtkSkinningFilter : public vtkPassInputTypeAlgorithm
{
public:
  static vtkSkinningFilter* New();
  vtkTypeMacro(vtkSkinningFilter, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The skeleton (port 1).
   */
  void SetSkeletonConnection(vtkAlgorithmOutput* output);
  void SetSkeletonData(vtkDataObject* skeleton);
  ///@}

  ///@{
  /**
   * Divide each vertex's blend by its weight sum. Default on.
   */
  vtkSetMacro(NormalizeWeights, bool);
  vtkGetMacro(NormalizeWeights, bool);
  vtkBooleanMacro(NormalizeWeights, bool);
  ///@}

  ///@{
  /**
   * Let linear blending of float points run in single precision where SkinningJob's precision
   * rule keeps the error within 1e-6 of the points' bounding-box diagonal (the rule depends on
   * that box). Default on. A piece request (UPDATE_NUMBER_OF_PIECES > 1) always blends in
   * double: each piece sees only its own box, and double makes the gathered pieces equal, bit
   * for bit, a serial run with this off.
   */
  vtkSetMacro(AllowSinglePrecision, bool);
  vtkGetMacro(AllowSinglePrecision, bool);
  vtkBooleanMacro(AllowSinglePrecision, bool);
  ///@}

  /**
   * Vertices whose weights were all zero in the last execution (kept at rest).
   */
  vtkGetMacro(NumberOfZeroWeightVertices, vtkIdType);

  ///@{
  /**
   * Blocks with PoseTime or PoseTimeOffset are posed from the skeleton's clip of this index
   * (its ClipNames order). Default 0.
   */
  vtkSetClampMacro(ActiveClip, int, 0, VTK_INT_MAX);
  vtkGetMacro(ActiveClip, int);
  ///@}

  /**
   * "PoseTime": a mesh block's field array (one finite value) giving the time at which the
   * skeleton's clip poses that block.
   */
  static const char* GetPoseTimeArrayName() { return "PoseTime"; }

  /**
   * "PoseTimeOffset": a mesh block's field array (one finite value) added to the skeleton's
   * time step (else the requested time) to pose that block from the skeleton's clip.
   */
  static const char* GetPoseTimeOffsetArrayName() { return "PoseTimeOffset"; }

  /**
   * "SkinnedAtTime": the field array that marks a posed (skinned) mesh.
   */
  static const char* GetSkinnedAtTimeArrayName() { return "SkinnedAtTime"; }

  enum Methods
  {
    LINEAR = 0,
    DUAL_QUATERNION = 1
  };

  ///@{
  /**
   * LINEAR (default): linear blend skinning, as above. DUAL_QUATERNION: dual-quaternion
   * skinning (Kavan et al. 2008): the joints' rigid parts are blended as unit dual quaternions
   * in the hemisphere of each vertex's first influence, so twisting and bending joints keep
   * their volume; normals are rotated by the blended rotation. Joints with scale or shear use
   * Kavan's two-phase fallback: each skinning matrix is split as S = [R|t] K (R the rotation
   * nearest to S, K the residual stretch about the joint's bind position), the K are blended
   * linearly, then the dual quaternions are applied. Single-joint vertices get exactly their
   * joint's matrix (as with LINEAR). A dual-quaternion blend is normalised by construction, so
   * NormalizeWeights applies to LINEAR only.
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

protected:
  vtkSkinningFilter();
  ~vtkSkinningFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool NormalizeWeights = true;
  bool AllowSinglePrecision = true;
  vtkIdType NumberOfZeroWeightVertices = 0;
  int Method = LINEAR;
  int ActiveClip = 0;

private:
  vtkSkinningFilter(const vtkSkinningFilter&) = delete;
  void operator=(const vtkSkinningFilter&) = delete;

  int PoseCrowd();

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
