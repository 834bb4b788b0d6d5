// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonGlyphFilter
 * @brief   Turns a skeleton into drawable bone and joint glyphs, the way animation tools show it.
 *
 * Input: a skeleton in the Armature data contract (one point per joint at its world position,
 * JointParent, optionally PoseWorld and RestLocal). Output: triangles with point normals,
 * ready for a vtkPolyDataMapper:
 *
 * - one bone glyph from each parent joint to each child joint: a Blender-style octahedron
 *   (OCTAHEDRAL: the widest ring at 1/10 of the bone, BoneWidth * length from the axis) or a
 *   tapered cone (TAPERED: radius BoneWidth * length at the parent, a quarter of it at the
 *   child). The octahedron's ring is aligned with the parent joint's PoseWorld axes, so a
 *   twist about the bone is visible;
 * - for each leaf joint (no children) an optional leaf bone of LeafBoneLength times its
 *   incoming bone, pointing where the incoming bone pointed in the bind pose and turning with
 *   the leaf joint's own rotation (a hand, a head, a toe: their rotation would otherwise be
 *   invisible);
 * - one sphere per joint, of radius JointRadius times the length of the joint's own bone
 *   (its longest outgoing bone, else its incoming bone).
 *
 * Output port 1: one vertex per drawn joint at its position, with the JointName (when the
 * skeleton has it) and "JointId" point arrays: what joint-name labels are placed from.
 *
 * Sizes are relative to bone lengths so that a skeleton in centimetres and one in metres look
 * the same. Cell data: "JointId" (int, the joint a glyph belongs to: a bone belongs to the
 * joint it rotates with, i.e. its parent end, which is also the joint whose skinning weights
 * move the mesh there) and "SkeletonPart" (unsigned char, BONE or JOINT), for colouring.
 *
 * The filter is an ordinary pipeline stage: it follows the pipeline's time (TIME_STEPS pass
 * through and UPDATE_TIME_STEP goes upstream), so the glyphs move with an animated skeleton.
 *
 * @sa vtkSkeletonRepresentation
 */
#ifndef vtkSkeletonGlyphFilter_h
#define vtkSkeletonGlyphFilter_h

#include "vtkArmatureRenderingModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // For the hidden joints

class vtkGLTFCharacterReader;
class vtkIdList;

class VTKARMATURERENDERING_EXPORT vtkSkeletonGlyphFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonGlyphFilter* New();
  vtkTypeMacro(vtkSkeletonGlyphFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BoneShapes
  {
    OCTAHEDRAL = 0,
    TAPERED = 1
  };

  /// Values of the "SkeletonPart" cell array.
  enum SkeletonParts
  {
    BONE = 0,
    JOINT = 1
  };

  ///@{
  /**
   * Shape of the bone glyphs. Default OCTAHEDRAL.
   */
  vtkSetClampMacro(BoneShape, int, OCTAHEDRAL, TAPERED);
  vtkGetMacro(BoneShape, int);
  void SetBoneShapeToOctahedral() { this->SetBoneShape(OCTAHEDRAL); }
  void SetBoneShapeToTapered() { this->SetBoneShape(TAPERED); }
  ///@}

  ///@{
  /**
   * Half-width of a bone glyph as a fraction of its length. Default 0.1 (Blender's).
   */
  vtkSetClampMacro(BoneWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BoneWidth, double);
  ///@}

  ///@{
  /**
   * Joint sphere radius as a fraction of the joint's bone length. Default 0.08.
   */
  vtkSetClampMacro(JointRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(JointRadius, double);
  ///@}

  ///@{
  /**
   * Whether to draw bones, joints, and leaf bones. All on by default.
   */
  vtkSetMacro(GenerateBones, bool);
  vtkGetMacro(GenerateBones, bool);
  vtkBooleanMacro(GenerateBones, bool);
  vtkSetMacro(GenerateJoints, bool);
  vtkGetMacro(GenerateJoints, bool);
  vtkBooleanMacro(GenerateJoints, bool);
  vtkSetMacro(GenerateLeafBones, bool);
  vtkGetMacro(GenerateLeafBones, bool);
  vtkBooleanMacro(GenerateLeafBones, bool);
  ///@}

  ///@{
  /**
   * Joints (point ids) drawn without their sphere and the bones they own, e.g. the non-joint
   * ancestors ("Armature", "Z_UP") that a glTF skeleton keeps for their transforms but that no
   * vertex follows. Empty by default. The list is copied. Joints whose `JointInSkin` point
   * array (written by vtkGLTFCharacterReader, kept in a skeleton saved as .vtp) is 0 are
   * hidden as well.
   */
  void SetHiddenJoints(vtkIdList* joints);
  void GetHiddenJoints(vtkIdList* joints);
  ///@}

  /**
   * Hides the joints that no skin and no rigid block of `reader` uses (the "Armature", "Z_UP"...
   * nodes the reader keeps for their transforms), so that no bone is drawn from the scene origin
   * to the hips. The nodes of rigid meshes stay visible: they are what moves the mesh.
   * Updates the reader's skeleton output. Does nothing without a reader.
   */
  void HideNonSkinJoints(vtkGLTFCharacterReader* reader);

  enum LabeledJointsModes
  {
    ALL_JOINTS = 0,
    MAJOR_JOINTS = 1
  };

  ///@{
  /**
   * Which drawn joints output 1 (the joints for labels) holds: ALL_JOINTS (default), or
   * MAJOR_JOINTS, the roots (no drawn parent), the leaves and the joints with more than one
   * child, so that labels do not pile up along fingers and spines.
   */
  vtkSetClampMacro(LabeledJoints, int, ALL_JOINTS, MAJOR_JOINTS);
  vtkGetMacro(LabeledJoints, int);
  void SetLabeledJointsToAll() { this->SetLabeledJoints(ALL_JOINTS); }
  void SetLabeledJointsToMajor() { this->SetLabeledJoints(MAJOR_JOINTS); }
  ///@}

  ///@{
  /**
   * Length of a leaf bone as a fraction of the leaf joint's incoming bone. Default 0.5.
   */
  vtkSetClampMacro(LeafBoneLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LeafBoneLength, double);
  ///@}

  ///@{
  /**
   * Sphere resolution (vtkSphereSource's theta and phi) and the number of sides of tapered
   * bones (the theta resolution). Defaults 16 and 12.
   */
  vtkSetClampMacro(ThetaResolution, int, 3, 1024);
  vtkGetMacro(ThetaResolution, int);
  vtkSetClampMacro(PhiResolution, int, 3, 1024);
  vtkGetMacro(PhiResolution, int);
  ///@}

  ///@{
  /**
   * vtkAlgorithm::DEFAULT_PRECISION (the input's point type), SINGLE_PRECISION or
   * DOUBLE_PRECISION. Default DEFAULT_PRECISION.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

protected:
  vtkSkeletonGlyphFilter();
  ~vtkSkeletonGlyphFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int BoneShape = OCTAHEDRAL;
  double BoneWidth = 0.1;
  double JointRadius = 0.08;
  bool GenerateBones = true;
  bool GenerateJoints = true;
  bool GenerateLeafBones = true;
  double LeafBoneLength = 0.5;
  int ThetaResolution = 16;
  int PhiResolution = 12;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  int LabeledJoints = ALL_JOINTS;
  std::vector<vtkIdType> HiddenJoints;

private:
  vtkSkeletonGlyphFilter(const vtkSkeletonGlyphFilter&) = delete;
  void operator=(const vtkSkeletonGlyphFilter&) = delete;
};

#endif
