// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkinWeightRepresentation
 * @brief   A prop that draws a skinned mesh coloured by its weights, with a scalar bar.
 *
 * Connect the mesh (bind pose or skinned: vtkSkinningFilter passes JOINTS_n / WEIGHTS_n
 * through) and, optionally, the skeleton (for joint names). The mesh may be any vtkDataSet or
 * a composite of them (the glTF character reader's multiblock): a vtkSkinWeightColoring and a
 * vtkDataSetSurfaceFilter (both run block by block) feed a vtkCompositePolyDataMapper and a
 * vtkActor; a vtkScalarBarActor shows the legend:
 *
 * - JOINT_WEIGHT: the weight of one joint (JointName or JointIndex; the legend is titled
 *   with the joint name) with the continuous
 *   weight-paint table, blue (0) to red (1);
 * - DOMINANT_JOINT: the joint with the largest weight, with the categorical table (one distinct
 *   colour per joint, the legend listing joint names).
 *
 * The prop follows the pipeline's time like any mapper input (see vtkSkeletonAnimationPlayer).
 *
 * @sa vtkSkinWeightColoring vtkSkeletonRepresentation
 */
#ifndef vtkSkinWeightRepresentation_h
#define vtkSkinWeightRepresentation_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkNew.h"                     // For vtkNew members
#include "vtkPropAssembly.h"
#include "vtkTimeStamp.h" // For the colour build time

#include <string> // For the scalar bar title
#include <vector> // For the joints in the legend

class vtkActor;
class vtkAlgorithmOutput;
class vtkDataObject;
class vtkCompositePolyDataMapper;
class vtkDataSetSurfaceFilter;
class vtkLookupTable;
class vtkScalarBarActor;
class vtkSkinWeightColoring;

class VTKARMATURERENDERING_EXPORT vtkSkinWeightRepresentation : public vtkPropAssembly
{
public:
  static vtkSkinWeightRepresentation* New();
  vtkTypeMacro(vtkSkinWeightRepresentation, vtkPropAssembly);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The mesh (port 0 of the colouring filter).
   */
  void SetInputConnection(vtkAlgorithmOutput* mesh);
  void SetInputData(vtkDataObject* mesh);
  ///@}

  ///@{
  /**
   * The skeleton, optional: joint names for JointName and the legend.
   */
  void SetSkeletonConnection(vtkAlgorithmOutput* skeleton);
  void SetSkeletonData(vtkDataObject* skeleton);
  ///@}

  ///@{
  /**
   * What to show: vtkSkinWeightColoring::JOINT_WEIGHT (default) or DOMINANT_JOINT.
   */
  void SetColorMode(int mode);
  int GetColorMode();
  void SetColorModeToJointWeight();
  void SetColorModeToDominantJoint();
  ///@}

  ///@{
  /**
   * The joint whose weight is shown, by name or by index (see vtkSkinWeightColoring).
   */
  void SetJointName(const char* name);
  const char* GetJointName();
  void SetJointIndex(int index);
  int GetJointIndex();
  ///@}

  ///@{
  /**
   * Show the scalar bar. Default on.
   */
  void SetScalarBarVisibility(bool visible);
  bool GetScalarBarVisibility();
  vtkBooleanMacro(ScalarBarVisibility, bool);
  ///@}

  /**
   * The colouring filter.
   */
  vtkSkinWeightColoring* GetColoring();

  /**
   * The mesh actor (its property sets opacity, edges...).
   */
  vtkActor* GetActor();

  /**
   * The legend.
   */
  vtkScalarBarActor* GetScalarBar();

  /**
   * Refreshes the lookup table and legend before the parts render (the joint count and the
   * chosen joint are known only once the mesh has been updated).
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;

protected:
  vtkSkinWeightRepresentation();
  ~vtkSkinWeightRepresentation() override;

  void UpdateColors();

  vtkNew<vtkSkinWeightColoring> Coloring;
  vtkNew<vtkDataSetSurfaceFilter> Surface;
  vtkNew<vtkCompositePolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLookupTable> Colors;
  vtkNew<vtkScalarBarActor> ScalarBar;
  vtkTimeStamp ColorsBuildTime;
  int ColorsJointCount = -1;
  int ColorsMode = -1;
  std::string ColorsTitle;
  std::vector<vtkIdType> ColorsShown;

private:
  vtkSkinWeightRepresentation(const vtkSkinWeightRepresentation&) = delete;
  void operator=(const vtkSkinWeightRepresentation&) = delete;
};

#endif
