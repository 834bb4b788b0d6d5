// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBVHReader
 * @brief   Reads a BVH (Biovision Hierarchy) motion capture take as an animated skeleton.
 *
 * The output is a skeleton in the Armature data contract (one point per joint, one line per
 * bone, JointName, JointParent, RestLocal, InverseBind, PoseLocal, PoseWorld, Skinning), posed
 * at the requested time.
 *
 * The file is parsed by the strict core parser (Filters/Core/BVHParser.h): HIERARCHY with one
 * or more ROOTs, JOINTs and End Sites, OFFSET, CHANNELS with 1 to 6 channels in any order
 * (e.g. "Zrotation Xrotation Yrotation"), MOTION with "Frames:" (at least 1) and "Frame Time:"
 * (positive), and exactly Frames x channels numbers. LF or CRLF line endings, tabs, trailing
 * blanks and a missing final newline are accepted; anything else malformed is an error that
 * gives the file and the line ("cannot read BVH file 'walk.bvh': line 190: bad number 'x' in
 * the motion data (frame 2, channel 5)"). No output is produced then.
 *
 * Conventions:
 * - Joints in file order (parents first); names from the file; each End Site is a joint named
 *   "<Parent>_End" (made unique with a number when taken).
 * - RestLocal = Translate(OFFSET).
 * - PoseLocal at frame k = Translate(OFFSET + (Xposition, Yposition, Zposition)) *
 *   R_c1(a1) * R_c2(a2) * R_c3(a3), the rotation channels c1 c2 c3 applied in the order they
 *   are listed (angles in degrees in the file, converted), missing position channels being 0.
 * - Frame k is at time k * FrameTime, from 0: TIME_STEPS are those times and TIME_RANGE is
 *   [0, (Frames - 1) * FrameTime]. A requested UPDATE_TIME_STEP is clamped to the range;
 *   between two frames the local translation is interpolated linearly and the local rotation
 *   with a shortest-path slerp, or, with NearestFrame on, the nearest frame is shown (a time
 *   exactly half-way goes to the later frame). DATA_TIME_STEP is the requested time.
 * - Scale multiplies offsets and position channels (0.01 turns a take in centimetres into
 *   metres). UpAxis says which axis is up in the file: Y_UP (the default and the BVH norm)
 *   keeps the file's axes, Z_UP turns the take into Y-up by (x, y, z) -> (x, z, -y). With the
 *   defaults, joint positions are exactly those of the BVH definition, in file units.
 *
 * The take is also stored as a clip in the output's field data (StoreClip, on by default),
 * named after the file without its extension: per joint a LINEAR rotation channel (one
 * quaternion per frame) when it has rotation channels and a LINEAR translation channel
 * (OFFSET + position channels) when it has position channels, keys at the frame times. The
 * clip sampler slerps along the shortest path and lerps translations, so a skeleton written to
 * .vtp replays through vtkSkeletonReader (or vtkKeyframeAnimation) exactly as this reader
 * samples with NearestFrame off. NearestFrame only changes this reader's own sampling, not
 * the stored clip.
 *
 * The output also records what vtkBVHWriter needs to write the take back as it was: the point
 * array "BVHChannels" (vtkStringArray, each joint's channels in file order separated by
 * spaces, "Xposition Yposition Zposition Zrotation Xrotation Yrotation"; "" for an End Site)
 * and the field array "BVHFrameTime" (the file's seconds per frame).
 *
 * The file is read during RequestInformation and re-read only when FileName, the file's
 * modification time or size, Scale or UpAxis change.
 */
#ifndef vtkBVHReader_h
#define vtkBVHReader_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkBVHReader : public vtkPolyDataAlgorithm
{
public:
  static vtkBVHReader* New();
  vtkTypeMacro(vtkBVHReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum UpAxisType
  {
    Y_UP = 1,
    Z_UP = 2
  };

  ///@{
  /**
   * The .bvh file.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Factor applied to offsets and position channels (finite, > 0). Default 1 (file units).
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /**
   * The file's up axis: Y_UP (default, axes kept) or Z_UP (converted to Y-up).
   */
  vtkSetMacro(UpAxis, int);
  vtkGetMacro(UpAxis, int);
  void SetUpAxisToY() { this->SetUpAxis(Y_UP); }
  void SetUpAxisToZ() { this->SetUpAxis(Z_UP); }
  ///@}

  ///@{
  /**
   * Show the nearest frame instead of interpolating between frames. Default off (slerp).
   */
  vtkSetMacro(NearestFrame, bool);
  vtkGetMacro(NearestFrame, bool);
  vtkBooleanMacro(NearestFrame, bool);
  ///@}

  ///@{
  /**
   * Store the take as a clip in the output's field data. Default on.
   */
  vtkSetMacro(StoreClip, bool);
  vtkGetMacro(StoreClip, bool);
  vtkBooleanMacro(StoreClip, bool);
  ///@}

  ///@{
  /**
   * The take, after UpdateInformation (0 when no file was read).
   */
  int GetNumberOfFrames() const;
  double GetFrameTime() const;
  /** (Frames - 1) * FrameTime. */
  double GetDuration() const;
  /** Joints including End Sites. */
  int GetNumberOfJoints() const;
  /** Channels per frame over all joints. */
  int GetNumberOfChannels() const;
  ///@}

  ///@{
  /**
   * Joint `j` of the take, after UpdateInformation: name, parent (-1 for a ROOT), whether it
   * is an End Site, its channels as the file lists them ("Xposition Yposition Zposition
   * Zrotation Yrotation Xrotation", "" for an End Site) and its OFFSET (after Scale and
   * UpAxis). Out of range: nullptr, -2, false, nullptr, false.
   */
  const char* GetJointName(int j) const;
  int GetJointParent(int j) const;
  bool GetJointIsEndSite(int j) const;
  const char* GetJointChannels(int j) const;
  bool GetJointOffset(int j, double offset[3]) const;
  ///@}

protected:
  vtkBVHReader();
  ~vtkBVHReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double Scale = 1.0;
  int UpAxis = Y_UP;
  bool NearestFrame = false;
  bool StoreClip = true;

private:
  vtkBVHReader(const vtkBVHReader&) = delete;
  void operator=(const vtkBVHReader&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
