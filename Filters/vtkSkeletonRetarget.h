// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonRetarget
 * @brief   Poses a target skeleton from a source skeleton's pose, joints mapped by name.
 *
 * Port 0: the target skeleton (e.g. a glTF character's), whose rest pose, bone lengths and
 * InverseBind are kept. Port 1: the source skeleton (e.g. vtkBVHReader's output), whose
 * current pose drives the target. Both follow the Armature data contract.
 *
 * SetMapping(source, target) says which source joint drives a target joint (one source per
 * target; a source joint may drive several targets). Without any mapping, joints with the same
 * name in both skeletons are mapped. Rotations only: every driven target joint gets the
 * source joint's world rotation away from its rest pose, applied on the target's own rest
 * orientation, so differing rest orientations of the joint frames (a BVH's world-aligned frames
 * versus a glTF's bone-aligned ones) are corrected:
 *
 *   Pt_t = W * Ps_s * As_s^-1 * W^-1 * At_t,    local rotation = Pt_parent(t)^-1 * Pt_t
 *
 * (P posed and A rest world rotations, s source and t target joint, W = SourceToTarget); see
 * Filters/Core/Retarget.h for the derivation. The formula assumes both rest poses are the
 * same posture; when they are not (a CMU take's T-pose with splayed legs on an A-pose
 * character), AlignBoneDirections turns each target bone's reference direction onto the source
 * bone's rest direction first (At_t becomes B_t * At_t, B_t the shortest arc from the target's
 * rest bone to the source's), so every target bone with a single driven child then points
 * along its source bone. Target joints without a source keep their rest local transform;
 * translations and scales stay at rest, except for root motion: with a non-zero
 * RootTranslationScale k, the target tree of a joint driven by a source root (moved through its
 * topmost ancestor, so that unmapped ancestors such as a glTF armature node travel along) is
 * displaced by W * k * (source root position - reference), the reference being the source
 * root's rest position or SourceRootReference (for a BVH, whose root rests at the origin while
 * the take stands above it: pass its first-frame root position). So a walk moves forward; k
 * converts units (e.g. 0.01 from a centimetre take to a metre character).
 *
 * Output: the target skeleton with the new PoseLocal, PoseWorld, Skinning and points; its
 * other arrays pass through, except the clip arrays of its field data, removed because they no
 * longer describe the output's motion. Feed it to vtkSkinningFilter's skeleton port to move
 * the character's mesh.
 *
 * Time comes from the source port, as vtkSkinningFilter does for its skeleton port: TIME_STEPS
 * and TIME_RANGE are those of port 1, UpdateTimeStep(t) on this filter requests t from both
 * inputs, and DATA_TIME_STEP is the source's.
 */
#ifndef vtkSkeletonRetarget_h
#define vtkSkeletonRetarget_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkPolyData;

class VTKARMATUREFILTERS_EXPORT vtkSkeletonRetarget : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonRetarget* New();
  vtkTypeMacro(vtkSkeletonRetarget, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The source skeleton (port 1). The target is port 0 (SetInputConnection / SetInputData).
   */
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void SetSourceData(vtkDataObject* source);
  ///@}

  ///@{
  /**
   * The mapping table: source joint `source` drives target joint `target` (replacing the
   * target's earlier pair, if any). Null or empty names are ignored with an error.
   */
  void SetMapping(const char* source, const char* target);
  void RemoveMapping(const char* target);
  void RemoveAllMappings();
  int GetNumberOfMappings() const;
  const char* GetMappingSource(int i) const;
  const char* GetMappingTarget(int i) const;
  ///@}

  ///@{
  /**
   * k: factor on the source root's displacement applied to the joints it drives. Default 0
   * (rotations only).
   */
  vtkSetMacro(RootTranslationScale, double);
  vtkGetMacro(RootTranslationScale, double);
  ///@}

  ///@{
  /**
   * The source root position that corresponds to the target's rest position (source units),
   * used when UseSourceRootReference is on. Default off: the source root's rest position.
   */
  vtkSetVector3Macro(SourceRootReference, double);
  vtkGetVector3Macro(SourceRootReference, double);
  vtkSetMacro(UseSourceRootReference, bool);
  vtkGetMacro(UseSourceRootReference, bool);
  vtkBooleanMacro(UseSourceRootReference, bool);
  ///@}

  ///@{
  /**
   * W: rotation from the source's world axes to the target's, as an angle in degrees about an
   * axis (e.g. 180 about Y when the take faces the other way). Default none.
   */
  void SetSourceToTargetRotation(double angleDegrees, double x, double y, double z);
  void GetSourceToTargetRotation(double& angleDegrees, double& x, double& y, double& z) const;
  ///@}

  ///@{
  /**
   * Correct differing rest postures by aligning the rest bone directions (see above).
   * Default off.
   */
  vtkSetMacro(AlignBoneDirections, bool);
  vtkGetMacro(AlignBoneDirections, bool);
  vtkBooleanMacro(AlignBoneDirections, bool);
  ///@}

  ///@{
  /**
   * Find the mapping table from the two skeletons when none is set (SetMapping): joints with
   * the same names when the skeletons share a convention, else the body's structure (hips,
   * spine, chest, neck, head, and each limb's clavicle, upper, lower, hand or foot and toe,
   * from the hierarchy and the rest positions, sides from the names). See
   * Filters/Core/JointMapSearch.h. Default off: joints with equal names.
   */
  vtkSetMacro(AutomaticMapping, bool);
  vtkGetMacro(AutomaticMapping, bool);
  vtkBooleanMacro(AutomaticMapping, bool);
  ///@}

  /**
   * Fills the mapping table (replacing it) with the automatic map of `source` onto `target`
   * (skeletons of the data contract), so that it can be printed, edited or saved, and measures
   * both skeletons' hip heights and the yaw between their facings. Returns false, with an error
   * naming the skeleton and what is missing (no hips, no legs, nothing in common), and leaves
   * the table unchanged when no map is found.
   */
  bool ComputeAutomaticMapping(vtkPolyData* source, vtkPolyData* target);

  /**
   * Why pair i of the table was chosen ("name", "hips", "left arm upper"...), or "" for pairs
   * set by SetMapping.
   */
  const char* GetMappingReason(int i) const;

  ///@{
  /**
   * From the last ComputeAutomaticMapping (or automatic execution): the hips' height above
   * the lowest leg joint in each skeleton's units (0 when no legs were found; the ratio
   * target / source is the factor for RootTranslationScale that keeps the feet on the ground),
   * and the rotation about the up axis, in degrees, from the source's facing to the target's.
   */
  vtkGetMacro(SourceHipHeight, double);
  vtkGetMacro(TargetHipHeight, double);
  vtkGetMacro(FacingYaw, double);
  ///@}

  /**
   * Target joints driven by a source joint in the last execution.
   */
  vtkGetMacro(NumberOfMappedJoints, int);

  /**
   * Target joints whose bone direction was aligned in the last execution.
   */
  vtkGetMacro(NumberOfAlignedJoints, int);

protected:
  vtkSkeletonRetarget();
  ~vtkSkeletonRetarget() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double RootTranslationScale = 0.0;
  double SourceRootReference[3] = { 0.0, 0.0, 0.0 };
  bool UseSourceRootReference = false;
  double SourceToTargetRotation[4] = { 0.0, 0.0, 1.0, 0.0 }; // angle (degrees), axis
  bool AlignBoneDirections = false;
  bool AutomaticMapping = false;
  double SourceHipHeight = 0.0;
  double TargetHipHeight = 0.0;
  double FacingYaw = 0.0;
  int NumberOfMappedJoints = 0;
  int NumberOfAlignedJoints = 0;

private:
  vtkSkeletonRetarget(const vtkSkeletonRetarget&) = delete;
  void operator=(const vtkSkeletonRetarget&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
