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
 * Filters/Core/Retarget.h for the derivation and its assumptions (both rest poses the same
 * posture). Target joints without a source keep their rest local transform; translations and
 * scales stay at rest, except that a non-zero RootTranslationScale k moves the joints driven by
 * a source root by k times the source root's displacement from rest (so a walk moves forward;
 * k converts units, e.g. 0.01 from a centimetre take to a metre character).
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
   * W: rotation from the source's world axes to the target's, as an angle in degrees about an
   * axis (e.g. 180 about Y when the take faces the other way). Default none.
   */
  void SetSourceToTargetRotation(double angleDegrees, double x, double y, double z);
  void GetSourceToTargetRotation(double& angleDegrees, double& x, double& y, double& z) const;
  ///@}

  /**
   * Target joints driven by a source joint in the last execution.
   */
  vtkGetMacro(NumberOfMappedJoints, int);

protected:
  vtkSkeletonRetarget();
  ~vtkSkeletonRetarget() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double RootTranslationScale = 0.0;
  double SourceToTargetRotation[4] = { 0.0, 0.0, 1.0, 0.0 }; // angle (degrees), axis
  int NumberOfMappedJoints = 0;

private:
  vtkSkeletonRetarget(const vtkSkeletonRetarget&) = delete;
  void operator=(const vtkSkeletonRetarget&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
