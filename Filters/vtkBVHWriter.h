// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBVHWriter
 * @brief   Writes a skeleton and its motion (a clip, or a pose computed over time) as BVH.
 *
 * Input: a skeleton in the Armature data contract. What moves it, in order:
 * - a clip of its field data (ClipIndex, default 0, or ClipName), sampled every FrameTime
 *   seconds over the clip's time range (Bake BAKE_AUTO or BAKE_NEVER);
 * - else, or with Bake BAKE_ALWAYS, the input itself updated at each frame time over its
 *   TIME_RANGE (a pose computed upstream: IK, blending, retargeting);
 * - else its own PoseLocal, one frame.
 * FrameTime 0 (the default) takes the skeleton's "BVHFrameTime" field array (vtkBVHReader
 * records it), else the spacing of the clip's keys (or of the input's TIME_STEPS) when it is
 * uniform, else 1/30 s. Frame k is at t0 + k * FrameTime, t0 the start of the range, up to
 * the first frame at or past its end.
 *
 * Hierarchy: joints in depth-first order (children in index order), one ROOT per root joint,
 * OFFSET the translation of RestLocal, units as given (nothing is rescaled). A leaf joint
 * becomes an End Site (its OFFSET its rest translation) unless its translation moves; on a
 * skeleton read from a BVH file ("BVHChannels" point array) the End Sites are those of the
 * file. Channels: with RotationOrder SOURCE (the default), each joint keeps the channels
 * recorded in "BVHChannels" when it has three rotation channels, else gets ZXY; any other
 * RotationOrder gives every joint that order. Roots, and joints whose translation moves, get
 * Xposition Yposition Zposition first. Values: the position channels hold PoseLocal's
 * translation minus OFFSET (BVH's sum rule), the rotation channels the Euler angles of its
 * rotation in degrees, unwrapped from frame to frame, with 17 significant digits: reading the
 * file back gives every joint's world position to rounding. BVH has no scale: a PoseLocal or
 * RestLocal scale other than 1 is dropped with a warning (its children move).
 *
 * The file goes to a temporary file in the same folder and is renamed when complete.
 * Errors (vtkErrorMacro, nothing written): no file name, a missing folder, an invalid
 * skeleton, an unknown clip, a name BVH cannot hold (a brace, a line break, surrounding
 * blanks), a pose with shear.
 */
#ifndef vtkBVHWriter_h
#define vtkBVHWriter_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkWriter.h"

class VTKARMATUREFILTERS_EXPORT vtkBVHWriter : public vtkWriter
{
public:
  static vtkBVHWriter* New();
  vtkTypeMacro(vtkBVHWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum RotationOrders
  {
    SOURCE = 0,
    XYZ = 1,
    XZY = 2,
    YXZ = 3,
    YZX = 4,
    ZXY = 5,
    ZYX = 6
  };

  enum BakeModes
  {
    BAKE_AUTO = 0,
    BAKE_ALWAYS = 1,
    BAKE_NEVER = 2
  };

  ///@{
  /**
   * The .bvh file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * SOURCE (the default: each joint's recorded order, else ZXY) or one order for every joint.
   */
  vtkSetClampMacro(RotationOrder, int, SOURCE, ZYX);
  vtkGetMacro(RotationOrder, int);
  ///@}

  ///@{
  /**
   * Seconds per frame; 0 (the default) chooses as the class description says.
   */
  vtkSetClampMacro(FrameTime, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FrameTime, double);
  ///@}

  ///@{
  /**
   * The clip to write (default 0), or by name (nullptr or "": use ClipIndex).
   */
  vtkSetMacro(ClipIndex, int);
  vtkGetMacro(ClipIndex, int);
  vtkSetStringMacro(ClipName);
  vtkGetStringMacro(ClipName);
  ///@}

  ///@{
  /**
   * BAKE_AUTO, BAKE_ALWAYS or BAKE_NEVER (see the class description). Default BAKE_AUTO.
   */
  vtkSetClampMacro(Bake, int, BAKE_AUTO, BAKE_NEVER);
  vtkGetMacro(Bake, int);
  ///@}

protected:
  vtkBVHWriter();
  ~vtkBVHWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  int RotationOrder = SOURCE;
  double FrameTime = 0.0;
  int ClipIndex = 0;
  char* ClipName = nullptr;
  int Bake = BAKE_AUTO;

private:
  vtkBVHWriter(const vtkBVHWriter&) = delete;
  void operator=(const vtkBVHWriter&) = delete;
};

#endif
