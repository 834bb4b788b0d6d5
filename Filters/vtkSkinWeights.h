// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinWeights
 * @brief   Computes skin weights (JOINTS_n / WEIGHTS_n) for a mesh from a skeleton.
 *
 * Port 0: the mesh in bind pose, a vtkPolyData whose polygons (fanned into triangles) and
 * triangle strips give the surface (vertices and lines are ignored by the solve, their points
 * still get weights). Port 1: the skeleton (Armature data contract).
 *
 * Bones: one segment from each joint to each of its children, owned by the joint (its
 * transform moves it), at the bind positions (the origins of inverse(InverseBind), i.e.
 * PoseWorld at rest when the inverse binds are derived). A leaf joint owns a segment along its
 * parent's direction, LeafBoneFraction times the parent bone's length (0: a point bone, as is
 * a root without children).
 *
 * Methods:
 * - NEAREST_BONE (fast): w_j = (1 - x)^2, x = min(1, (d_j / d - 1) / Falloff), where d_j is the
 *   vertex's distance to joint j's bones and d the smallest d_j: 1 for the nearest joint, 0
 *   for joints (1 + Falloff) times as far. Relative, so thin parts blend over short lengths.
 * - BONE_HEAT (the default; Baran and Popovic 2007): per joint, (L + A H) w_j = A H p_j on the
 *   mesh's cotangent Laplacian L (A: vertex areas), with heat H = HeatConstant / d^2 from the
 *   nearest bone visible from the vertex (Visibility; a vertex that sees none gets its weights
 *   from its neighbours). OpenMesh gives the connectivity and Eigen's sparse Cholesky the
 *   solves (one factorisation, one solve per joint). Triangles OpenMesh refuses (non-manifold,
 *   degenerate) are left out of the solve with a warning.
 *
 * Then the MaximumInfluences largest weights of each vertex are kept, sorted by decreasing
 * weight and renormalised to sum to 1. Output: the mesh (shallow copy) with any previous
 * JOINTS_* / WEIGHTS_* replaced by ceil(MaximumInfluences / 4) sets of 4 components:
 * JOINTS_s unsigned short (unsigned int beyond 65535 joints) and WEIGHTS_s float.
 *
 * Progress is reported through UpdateProgress and AbortExecute is honoured between steps of
 * the solve (an aborted execution outputs an empty mesh). To post-process weights (prune,
 * limit, smooth) use vtkSkinWeightTools.
 */
#ifndef vtkSkinWeights_h
#define vtkSkinWeights_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKARMATUREFILTERS_EXPORT vtkSkinWeights : public vtkPolyDataAlgorithm
{
public:
  static vtkSkinWeights* New();
  vtkTypeMacro(vtkSkinWeights, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The skeleton (port 1).
   */
  void SetSkeletonConnection(vtkAlgorithmOutput* output);
  void SetSkeletonData(vtkDataObject* skeleton);
  ///@}

  enum Methods
  {
    NEAREST_BONE = 0,
    BONE_HEAT = 1
  };

  ///@{
  /**
   * NEAREST_BONE or BONE_HEAT (default).
   */
  vtkSetClampMacro(Method, int, NEAREST_BONE, BONE_HEAT);
  vtkGetMacro(Method, int);
  void SetMethodToNearestBone() { this->SetMethod(NEAREST_BONE); }
  void SetMethodToBoneHeat() { this->SetMethod(BONE_HEAT); }
  const char* GetMethodAsString() const;
  ///@}

  ///@{
  /**
   * Influences kept per vertex. Default 4 (one glTF set).
   */
  vtkSetClampMacro(MaximumInfluences, int, 1, 64);
  vtkGetMacro(MaximumInfluences, int);
  ///@}

  ///@{
  /**
   * NEAREST_BONE: how far (relative to the nearest bone's distance) other joints still get
   * weight. Default 1: joints up to twice as far as the nearest.
   */
  vtkSetClampMacro(Falloff, double, 1e-6, 1e6);
  vtkGetMacro(Falloff, double);
  ///@}

  ///@{
  /**
   * BONE_HEAT: the heat constant c of H = c / d^2. Default 1 (the paper's); larger keeps the
   * weights closer to the nearest bone's.
   */
  vtkSetClampMacro(HeatConstant, double, 1e-6, 1e6);
  vtkGetMacro(HeatConstant, double);
  ///@}

  ///@{
  /**
   * BONE_HEAT: heat only from bones visible from the vertex. Default on.
   */
  vtkSetMacro(Visibility, bool);
  vtkGetMacro(Visibility, bool);
  vtkBooleanMacro(Visibility, bool);
  ///@}

  ///@{
  /**
   * Length of a leaf joint's bone, as a fraction of its parent bone's. Default 0.5.
   */
  vtkSetClampMacro(LeafBoneFraction, double, 0.0, 100.0);
  vtkGetMacro(LeafBoneFraction, double);
  ///@}

  ///@{
  /**
   * What the last execution met: triangles left out of the solve (non-manifold or
   * degenerate), vertices that saw no bone (weights from their neighbours), linear solves.
   */
  vtkGetMacro(NumberOfRejectedTriangles, vtkIdType);
  vtkGetMacro(NumberOfVerticesWithoutVisibleBone, vtkIdType);
  vtkGetMacro(NumberOfSolves, vtkIdType);
  ///@}

protected:
  vtkSkinWeights();
  ~vtkSkinWeights() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = BONE_HEAT;
  int MaximumInfluences = 4;
  double Falloff = 1.0;
  double HeatConstant = 1.0;
  bool Visibility = true;
  double LeafBoneFraction = 0.5;
  vtkIdType NumberOfRejectedTriangles = 0;
  vtkIdType NumberOfVerticesWithoutVisibleBone = 0;
  vtkIdType NumberOfSolves = 0;

private:
  vtkSkinWeights(const vtkSkinWeights&) = delete;
  void operator=(const vtkSkinWeights&) = delete;
};

#endif
