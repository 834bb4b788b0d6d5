// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonRepresentation
 * @brief   A prop that draws a skeleton: bone glyphs, joint spheres and optional joint names.
 *
 * Add it to a renderer like an actor and connect it to a skeleton (the Armature data contract,
 * e.g. the output of vtkKeyframeAnimation, vtkForwardKinematics or a character reader's
 * skeleton port). Internally a vtkSkeletonGlyphFilter feeds one vtkActor (bones and joints)
 * and, from its joint output, a vtkLabeledDataMapper and a vtkActor2D (the JointName of each
 * drawn joint, off by default).
 * Because both are ordinary pipeline consumers, the skeleton follows the pipeline's time:
 * vtkSkeletonAnimationPlayer (or UpdateTimeStep on the glyph filter) moves it.
 *
 * Colours: SOLID_COLORS gives bones BoneColor and joints JointColor; COLOR_BY_JOINT gives each
 * bone and joint the colour of its joint in vtkSkinWeightColoring's categorical table, so the
 * skeleton matches a mesh coloured by dominant joint.
 *
 * @code
 * vtkNew<vtkSkeletonRepresentation> skeleton;
 * skeleton->SetInputConnection(animation->GetOutputPort());
 * skeleton->SetLabelVisibility(true);
 * renderer->AddViewProp(skeleton);
 * @endcode
 *
 * @sa vtkSkeletonGlyphFilter vtkSkinWeightRepresentation vtkSkeletonAnimationPlayer
 */
#ifndef vtkSkeletonRepresentation_h
#define vtkSkeletonRepresentation_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkNew.h"                     // For vtkNew members
#include "vtkPropAssembly.h"
#include "vtkTimeStamp.h" // For the colour build time

class vtkActor;
class vtkActor2D;
class vtkAlgorithmOutput;
class vtkLabeledDataMapper;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkSkeletonGlyphFilter;
class vtkTextProperty;

class VTKARMATURERENDERING_EXPORT vtkSkeletonRepresentation : public vtkPropAssembly
{
public:
  static vtkSkeletonRepresentation* New();
  vtkTypeMacro(vtkSkeletonRepresentation, vtkPropAssembly);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The skeleton to draw.
   */
  void SetInputConnection(vtkAlgorithmOutput* skeleton);
  void SetInputData(vtkPolyData* skeleton);
  ///@}

  enum ColorModes
  {
    SOLID_COLORS = 0,
    COLOR_BY_JOINT = 1
  };

  ///@{
  /**
   * How bones and joints are coloured. Default SOLID_COLORS.
   */
  vtkSetClampMacro(ColorMode, int, SOLID_COLORS, COLOR_BY_JOINT);
  vtkGetMacro(ColorMode, int);
  void SetColorModeToSolidColors() { this->SetColorMode(SOLID_COLORS); }
  void SetColorModeToColorByJoint() { this->SetColorMode(COLOR_BY_JOINT); }
  ///@}

  ///@{
  /**
   * Colours in SOLID_COLORS mode. Defaults: bones light ivory, joints blue.
   */
  vtkSetVector3Macro(BoneColor, double);
  vtkGetVector3Macro(BoneColor, double);
  vtkSetVector3Macro(JointColor, double);
  vtkGetVector3Macro(JointColor, double);
  ///@}

  ///@{
  /**
   * Draw each joint's name next to it. Default off.
   */
  void SetLabelVisibility(bool visible);
  bool GetLabelVisibility();
  vtkBooleanMacro(LabelVisibility, bool);
  ///@}

  /**
   * The glyph filter, to choose the bone shape and sizes.
   */
  vtkSkeletonGlyphFilter* GetGlyphFilter();

  /**
   * The actor of bones and joints (its property sets opacity, lighting...).
   */
  vtkActor* GetActor();

  ///@{
  /**
   * The joint-name labels.
   */
  vtkActor2D* GetLabelActor();
  vtkLabeledDataMapper* GetLabelMapper();
  vtkTextProperty* GetLabelTextProperty();
  ///@}

  /**
   * Refreshes the colour table before the parts render (the joint count is known only once
   * the skeleton has been updated).
   */
  int RenderOpaqueGeometry(vtkViewport* viewport) override;

protected:
  vtkSkeletonRepresentation();
  ~vtkSkeletonRepresentation() override;

  void UpdateColors();

  int ColorMode = SOLID_COLORS;
  double BoneColor[3] = { 0.92, 0.9, 0.82 };
  double JointColor[3] = { 0.25, 0.5, 0.95 };

  vtkNew<vtkSkeletonGlyphFilter> GlyphFilter;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkLookupTable> Colors;
  vtkNew<vtkLabeledDataMapper> LabelMapper;
  vtkNew<vtkActor2D> LabelActor;
  vtkTimeStamp ColorsBuildTime;
  int ColorsJointCount = -1;
  int ColorsMode = -1;

private:
  vtkSkeletonRepresentation(const vtkSkeletonRepresentation&) = delete;
  void operator=(const vtkSkeletonRepresentation&) = delete;
};

#endif
