// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinWeightTools
 * @brief   Normalises, smooths, prunes and limits a mesh's skin weights.
 *
 * Input: a vtkPolyData with JOINTS_n / WEIGHTS_n point arrays (any integer joints, float or
 * double weights, finite and non-negative). The operations run in this order, each keeping
 * every vertex's weights non-negative and summing to 1 (a vertex whose weights are all zero
 * stays so and is counted):
 *
 * 1. normalise: divide by the weight sum (always);
 * 2. smooth (SmoothingIterations > 0): w_i <- (1 - SmoothingFactor) w_i + SmoothingFactor *
 *    mean of w over the one-ring (uniform Laplacian on the polygons' edges, OpenMesh's
 *    one-rings), per joint;
 * 3. prune (PruneThreshold > 0): zero weights below PruneThreshold, keeping each vertex's
 *    largest, renormalise;
 * 4. limit: keep the MaximumInfluences largest, renormalise.
 *
 * Output: the mesh (shallow copy) with its JOINTS_* / WEIGHTS_* replaced by
 * ceil(MaximumInfluences / 4) sets of 4 components (JOINTS_s unsigned short, WEIGHTS_s float),
 * each vertex's influences sorted by decreasing weight.
 */
#ifndef vtkSkinWeightTools_h
#define vtkSkinWeightTools_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class VTKARMATUREFILTERS_EXPORT vtkSkinWeightTools : public vtkPolyDataAlgorithm
{
public:
  static vtkSkinWeightTools* New();
  vtkTypeMacro(vtkSkinWeightTools, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Laplacian smoothing steps. Default 0 (none).
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 100000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Share of the one-ring mean per step, in (0, 1]. Default 0.5.
   */
  vtkSetClampMacro(SmoothingFactor, double, 1e-6, 1.0);
  vtkGetMacro(SmoothingFactor, double);
  ///@}

  ///@{
  /**
   * Weights below this (after normalising) are removed. Default 0 (none).
   */
  vtkSetClampMacro(PruneThreshold, double, 0.0, 1.0);
  vtkGetMacro(PruneThreshold, double);
  ///@}

  ///@{
  /**
   * Influences kept per vertex. Default 4.
   */
  vtkSetClampMacro(MaximumInfluences, int, 1, 64);
  vtkGetMacro(MaximumInfluences, int);
  ///@}

  /**
   * Vertices whose weights were all zero in the last execution.
   */
  vtkGetMacro(NumberOfZeroWeightVertices, vtkIdType);

protected:
  vtkSkinWeightTools() = default;
  ~vtkSkinWeightTools() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SmoothingIterations = 0;
  double SmoothingFactor = 0.5;
  double PruneThreshold = 0.0;
  int MaximumInfluences = 4;
  vtkIdType NumberOfZeroWeightVertices = 0;

private:
  vtkSkinWeightTools(const vtkSkinWeightTools&) = delete;
  void operator=(const vtkSkinWeightTools&) = delete;
};

#endif
