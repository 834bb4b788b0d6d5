// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonReader
 * @brief   Reads a skeleton saved as .vtp (the Armature data contract) and plays its clips.
 *
 * The file is read during RequestInformation, so the clip stored in its field data is known
 * before any data is requested: the reader publishes that clip's TIME_STEPS and TIME_RANGE and
 * poses the skeleton at each requested UPDATE_TIME_STEP (clamped to the clip's range). Without
 * clips the file's pose is output as is, re-derived from PoseLocal. The file is re-read only when
 * its name or modification time changes. Every piece requested gets the whole skeleton
 * (CAN_HANDLE_PIECE_REQUEST), so each MPI rank has it.
 */
#ifndef vtkSkeletonReader_h
#define vtkSkeletonReader_h

#include "vtkArmatureFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class VTKARMATUREFILTERS_EXPORT vtkSkeletonReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSkeletonReader* New();
  vtkTypeMacro(vtkSkeletonReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .vtp file.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Which stored clip plays (-1: none). Default 0, the first clip if the file has any;
   * a file without clips outputs its stored pose.
   */
  vtkSetMacro(ActiveClip, int);
  vtkGetMacro(ActiveClip, int);
  ///@}

  /**
   * Number of clips stored in the file (after UpdateInformation).
   */
  int GetNumberOfClips() const;

  /**
   * Name of a stored clip (after UpdateInformation), nullptr when out of range.
   */
  const char* GetClipName(int index) const;

protected:
  vtkSkeletonReader();
  ~vtkSkeletonReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int ActiveClip = 0;

private:
  vtkSkeletonReader(const vtkSkeletonReader&) = delete;
  void operator=(const vtkSkeletonReader&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
