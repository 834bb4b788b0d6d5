// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonBlend
 * @brief   Blends several posed skeletons (animation layers) into one pose per time step.
 *
 * Input port 0 is repeatable: one skeleton (Armature data contract) per layer, added with
 * AddInputConnection / AddInputData, all with the same joints by index (an input whose
 * JointName differs from input 0's is an error naming the first mismatch). Each input is asked
 * for the time requested of the output, so a vtkTemporalShiftScale in front of an input
 * offsets, scales or (Periodic) loops that layer alone.
 *
 * Each layer i has a weight w_i(t) (SetLayerWeight, or a piecewise-linear function of pipeline
 * time given by AddLayerWeightKey, held outside its keys: a crossfade), a mode (normal, the
 * default, or additive) and a per-joint mask m_ij in [0, 1]: the layer's optional point array
 * `BlendMask` (1 component), then the values set by SetLayerMask, else 1. With a_ij = w_i(t)
 * m_ij and local transforms decomposed into T R S:
 *
 * - normal layers: with A_j = sum of a_ij over normal layers, a joint with A_j < 1e-6 keeps
 *   input 0's RestLocal; otherwise T and S are the a-weighted means, and the rotation is the
 *   normalised a-weighted sum of the layers' quaternions, each in the hemisphere of the first
 *   normal layer's with a_kj > 0;
 * - additive layers, applied afterwards in input order, add a_ij times their difference from
 *   their own RestLocal: T += a (T_i - T_rest), q = q nlerp(1, q_rest^-1 q_i, a),
 *   S = S (1 + a (S_i / S_rest - 1)).
 *
 * The output is input 0's skeleton with PoseLocal = T R S and every array of the data contract
 * recomputed (PoseWorld, Skinning, joint points, bones). Its time steps and range are the union
 * of the inputs' and of the weight keys'. Clip arrays are not passed on: the output's pose is
 * the blend, not any one stored clip.
 */
#ifndef vtkSkeletonBlend_h
#define vtkSkeletonBlend_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkSkeletonBlend : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonBlend* New();
  vtkTypeMacro(vtkSkeletonBlend, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LayerMode
  {
    NORMAL = 0,
    ADDITIVE = 1
  };

  /**
   * Number of layers: the connections on input port 0.
   */
  int GetNumberOfLayers();

  ///@{
  /**
   * The constant weight of a layer (default 1), used while it has no weight keys. A negative
   * or non-finite weight is an error and is not set.
   */
  void SetLayerWeight(int layer, double weight);
  double GetLayerWeight(int layer) const;
  ///@}

  ///@{
  /**
   * Weight keys: with at least one key, the layer's weight is the piecewise-linear function
   * through them, held constant before the first and after the last. A key at a time that
   * already has one replaces it. Negative or non-finite values are errors and are not added.
   */
  void AddLayerWeightKey(int layer, double time, double weight);
  void RemoveAllLayerWeightKeys(int layer);
  void RemoveAllLayerWeightKeys(); // every layer's
  int GetNumberOfLayerWeightKeys(int layer) const;
  ///@}

  /**
   * The weight of `layer` at pipeline time `time` (its keys, else its constant weight).
   */
  double GetLayerWeightAtTime(int layer, double time) const;

  ///@{
  /**
   * NORMAL (default) or ADDITIVE.
   */
  void SetLayerMode(int layer, int mode);
  int GetLayerMode(int layer) const;
  void SetLayerModeToNormal(int layer) { this->SetLayerMode(layer, NORMAL); }
  void SetLayerModeToAdditive(int layer) { this->SetLayerMode(layer, ADDITIVE); }
  ///@}

  ///@{
  /**
   * Sets the mask value (0..1) of the joint named `joint` on `layer`, and of all its
   * descendants when `includeDescendants`; applied in call order over the layer's BlendMask
   * array (or 1). An unknown joint name is reported when the filter runs.
   */
  void SetLayerMask(int layer, const char* joint, double value, bool includeDescendants);
  void RemoveAllLayerMasks(int layer);
  void RemoveAllLayerMasks(); // every layer's
  ///@}

protected:
  vtkSkeletonBlend();
  ~vtkSkeletonBlend() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSkeletonBlend(const vtkSkeletonBlend&) = delete;
  void operator=(const vtkSkeletonBlend&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
