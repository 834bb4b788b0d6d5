// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinWeightColoring
 * @brief   Adds a point scalar that shows a skinned mesh's weights: one joint's weight, or the
 *          dominant joint.
 *
 * Port 0: a mesh (any vtkDataSet) with the influence arrays of the data contract: JOINTS_0
 * (integer joint indices) and WEIGHTS_0 (float or double) with the same number of components,
 * optionally JOINTS_1/WEIGHTS_1...; they are checked with the same rules and messages as in
 * vtkSkinningFilter. Port 1 (optional): the skeleton, needed only to find a joint by name and
 * to count the joints.
 *
 * JOINT_WEIGHT mode adds "Weight" (float, in [0, 1]): the weight of the chosen joint at each
 * vertex, summed over every influence slot that names it and divided by the vertex's weight
 * sum when NormalizeWeights is on (what vtkSkinningFilter does). DOMINANT_JOINT mode adds
 * "DominantJoint" (int): the joint with the largest summed weight, -1 where all weights are
 * zero. The new array becomes the active point scalars; everything else passes through.
 *
 * The static helpers build the lookup tables to show them: a continuous weight-paint table
 * (blue 0 to red 1) and a categorical table with a distinct colour per joint, annotated with
 * the joint names, so a vtkScalarBarActor shows a legend. The same joint colours are used by
 * vtkSkeletonRepresentation when it colours bones by joint, so bones and the skin they drive
 * match.
 *
 * The filter follows the pipeline's time like any other stage (time comes from port 0).
 *
 * @sa vtkSkinWeightRepresentation vtkSkinningFilter
 */
#ifndef vtkSkinWeightColoring_h
#define vtkSkinWeightColoring_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkPassInputTypeAlgorithm.h"

class vtkIdList;
class vtkLookupTable;
class vtkStringArray;

class VTKARMATURERENDERING_EXPORT vtkSkinWeightColoring : public vtkPassInputTypeAlgorithm
{
public:
  static vtkSkinWeightColoring* New();
  vtkTypeMacro(vtkSkinWeightColoring, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    JOINT_WEIGHT = 0,
    DOMINANT_JOINT = 1
  };

  ///@{
  /**
   * What to show. Default JOINT_WEIGHT.
   */
  vtkSetClampMacro(Mode, int, JOINT_WEIGHT, DOMINANT_JOINT);
  vtkGetMacro(Mode, int);
  void SetModeToJointWeight() { this->SetMode(JOINT_WEIGHT); }
  void SetModeToDominantJoint() { this->SetMode(DOMINANT_JOINT); }
  ///@}

  ///@{
  /**
   * The joint whose weight is shown (JOINT_WEIGHT): by index, or, when JointIndex is -1 (the
   * default), by name in the skeleton's JointName array.
   */
  vtkSetMacro(JointIndex, int);
  vtkGetMacro(JointIndex, int);
  vtkSetStringMacro(JointName);
  vtkGetStringMacro(JointName);
  ///@}

  ///@{
  /**
   * Divide by each vertex's weight sum. Default on.
   */
  vtkSetMacro(NormalizeWeights, bool);
  vtkGetMacro(NormalizeWeights, bool);
  vtkBooleanMacro(NormalizeWeights, bool);
  ///@}

  ///@{
  /**
   * The skeleton (port 1, optional).
   */
  void SetSkeletonConnection(vtkAlgorithmOutput* output);
  void SetSkeletonData(vtkDataObject* skeleton);
  ///@}

  /**
   * After an update: the skeleton's joint count when one is connected, else one more than the
   * largest joint index the mesh uses.
   */
  vtkGetMacro(NumberOfJoints, int);

  /**
   * After an update: the joint whose weight was shown (JOINT_WEIGHT), -1 otherwise.
   */
  vtkGetMacro(ResolvedJoint, int);

  /**
   * A continuous weight-paint table over [0, 1]: blue, cyan, green, yellow, red.
   */
  static void BuildWeightLookupTable(vtkLookupTable* table);

  /**
   * A categorical table with one distinct colour per joint (indexed lookup over 0 ...
   * numberOfJoints - 1, annotated with the names when given, grey for -1: no weight). When
   * `shownJoints` is given, only those joints are in the table (and so in a scalar bar's
   * legend); they keep the colours they have in the full table.
   */
  static void BuildJointLookupTable(vtkLookupTable* table,
    int numberOfJoints,
    vtkStringArray* jointNames = nullptr,
    vtkIdList* shownJoints = nullptr);

  /**
   * The colour of joint `joint` in the categorical table: 20 colours chosen to be far apart,
   * then golden-angle hues.
   */
  static void GetJointColor(int joint, double rgb[3]);

protected:
  vtkSkinWeightColoring();
  ~vtkSkinWeightColoring() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = JOINT_WEIGHT;
  int JointIndex = -1;
  char* JointName = nullptr;
  bool NormalizeWeights = true;
  int NumberOfJoints = 0;
  int ResolvedJoint = -1;

private:
  vtkSkinWeightColoring(const vtkSkinWeightColoring&) = delete;
  void operator=(const vtkSkinWeightColoring&) = delete;
};

#endif
