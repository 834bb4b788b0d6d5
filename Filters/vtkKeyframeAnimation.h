// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkKeyframeAnimation
 * @brief   Poses a skeleton at the requested time from keyframe tracks.
 *
 * Input and output: skeletons in the Armature data contract. The clip that drives the pose is
 * either the one built on this filter (AddChannel / AddKey, joints named) or, when this filter
 * has no channels, the clip number ActiveClip stored in the input's field data (as written by
 * this filter, the glTF and BVH readers, or read back from a .vtp file by vtkSkeletonReader).
 * A stored clip follows the pipeline's time only when the upstream source publishes its
 * TIME_RANGE (vtkSkeletonReader and the character readers do); otherwise the executive would
 * never re-run this filter for a new time, so the input pose passes through with a warning.
 *
 * Each channel animates the translation, rotation (quaternion x, y, z, w) or scale of one
 * joint with STEP, LINEAR (slerp along the shortest path for rotations) or CUBICSPLINE
 * (glTF's Hermite spline) interpolation. Properties without a channel keep their rest values.
 * The filter publishes TIME_STEPS (the union of key times) and TIME_RANGE for its own clip,
 * samples exactly at any requested UPDATE_TIME_STEP (clamped to the range) and sets
 * DATA_TIME_STEP. Its own clip is written into the output's field data, so the animated
 * skeleton saved as .vtp plays the same when read back.
 */
#ifndef vtkKeyframeAnimation_h
#define vtkKeyframeAnimation_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkKeyframeAnimation : public vtkPolyDataAlgorithm
{
public:
  static vtkKeyframeAnimation* New();
  vtkTypeMacro(vtkKeyframeAnimation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Path
  {
    TRANSLATION = 0,
    ROTATION = 1,
    SCALE = 2
  };
  enum InterpolationMode
  {
    STEP = 0,
    LINEAR = 1,
    CUBICSPLINE = 2
  };

  /**
   * Add a channel for one property (TRANSLATION, ROTATION, SCALE) of the joint named `joint`.
   * Returns the channel id used by AddKey, or -1 on a bad argument.
   */
  int AddChannel(const char* joint, int path, int interpolation);

  /**
   * Append a key to a STEP or LINEAR channel: 3 values (translation, scale) or 4 (rotation
   * quaternion x, y, z, w). Keys must come in increasing time.
   */
  bool AddKey(int channel, double time, const double* value);

  /**
   * Append a key to a CUBICSPLINE channel: in-tangent, value and out-tangent (glTF layout).
   */
  bool AddCubicKey(int channel,
    double time,
    const double* inTangent,
    const double* value,
    const double* outTangent);

  ///@{
  /**
   * Conveniences: a LINEAR key on the joint's translation / rotation channel (created on first
   * use). The rotation is given as an angle in degrees about an axis.
   */
  bool AddTranslationKey(const char* joint, double time, double x, double y, double z);
  bool AddRotationKey(const char* joint,
    double time,
    double angleDegrees,
    double ax,
    double ay,
    double az);
  ///@}

  /**
   * Remove every channel of this filter (the input's stored clip then drives the pose).
   */
  void RemoveAllChannels();
  int GetNumberOfChannels() const;

  ///@{
  /**
   * Name of this filter's clip (stored with it in the output). Default "clip".
   */
  vtkSetStringMacro(ClipName);
  vtkGetStringMacro(ClipName);
  ///@}

  ///@{
  /**
   * When this filter has no channels: which clip stored in the input plays. -1 plays none
   * (the input's pose passes through). Default 0: the first stored clip, if any.
   */
  vtkSetMacro(ActiveClip, int);
  vtkGetMacro(ActiveClip, int);
  ///@}

protected:
  vtkKeyframeAnimation();
  ~vtkKeyframeAnimation() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* ClipName = nullptr;
  int ActiveClip = 0;

private:
  vtkKeyframeAnimation(const vtkKeyframeAnimation&) = delete;
  void operator=(const vtkKeyframeAnimation&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
