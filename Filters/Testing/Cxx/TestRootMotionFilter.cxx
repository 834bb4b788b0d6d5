// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRootMotion on walk.bvh: the path follows the hips over the take, the in-place skeleton
// keeps the hips over the first frame's ground position (height and limbs still move), APPLY
// with that path restores the take at every time tested, and bad input gets its error.
#include "vtkBVHReader.h"
#include "vtkRootMotion.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdlib>
#include <string>

using namespace armature_test;

int TestRootMotionFilter(int, char*[])
{
  vtkNew<vtkBVHReader> reader;
  reader->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/walk.bvh").c_str());
  reader->UpdateInformation();
  const int frames = reader->GetNumberOfFrames();
  const double dt = reader->GetFrameTime();
  ARMATURE_CHECK(frames == 344);

  vtkNew<vtkRootMotion> extract;
  extract->SetInputConnection(reader->GetOutputPort());
  extract->ExtractYawOn();
  extract->UpdateTimeStep(0.0);
  vtkPolyData* path = extract->GetPathOutput();
  ARMATURE_CHECK(path->GetNumberOfPoints() == frames);
  ARMATURE_CHECK(path->GetNumberOfLines() == 1);
  vtkDataArray* times = path->GetPointData()->GetArray("Time");
  ARMATURE_CHECK(times && path->GetPointData()->GetArray("Yaw"));
  // The take walks about 59 units along +z; the path is on the ground (y = 0).
  double first[3], last[3];
  path->GetPoint(0, first);
  path->GetPoint(frames - 1, last);
  ARMATURE_CHECK(last[2] - first[2] > 50.0);
  ARMATURE_CHECK(first[1] == 0.0 && last[1] == 0.0);
  ARMATURE_CHECK_NEAR(times->GetTuple1(120), 120 * dt, 1e-9);

  vtkNew<vtkRootMotion> apply;
  apply->SetInputConnection(extract->GetOutputPort());
  apply->SetPathConnection(extract->GetOutputPort(1));
  apply->SetModeToApply();
  for (const int frame : { 0, 57, 120, 121, 343 })
  {
    const double t = frame * dt + (frame == 121 ? 0.3 * dt : 0.0); // one time between frames
    reader->UpdateTimeStep(t);
    extract->UpdateTimeStep(t);
    apply->UpdateTimeStep(t);
    vtkPolyData* walk = reader->GetOutput();
    vtkPolyData* inPlace = extract->GetOutput();
    vtkPolyData* back = apply->GetOutput();
    ARMATURE_CHECK(inPlace->GetNumberOfPoints() == walk->GetNumberOfPoints());
    double w[3], p[3], b[3];
    walk->GetPoint(0, w);
    inPlace->GetPoint(0, p);
    // In place: the hips over the first frame's ground position, at the take's height.
    ARMATURE_CHECK_NEAR(p[0], first[0], 1e-9);
    ARMATURE_CHECK_NEAR(p[2], first[2], 1e-9);
    ARMATURE_CHECK_NEAR(p[1], w[1], 1e-9);
    // Applied back: every joint where the take has it.
    for (vtkIdType j = 0; j < walk->GetNumberOfPoints(); ++j)
    {
      walk->GetPoint(j, w);
      back->GetPoint(j, b);
      for (int k = 0; k < 3; ++k)
      {
        ARMATURE_CHECK_NEAR(b[k], w[k], 1e-9);
      }
    }
  }

  vtkNew<ErrorObserver> errors;
  errors->Observe(extract);
  extract->SetRootJoint("Pelvis");
  extract->Update();
  ARMATURE_CHECK(errors->HasError("RootJoint 'Pelvis' is not a joint of the skeleton"));
  ARMATURE_CHECK(extract->GetOutput()->GetNumberOfPoints() == 0);
  extract->SetRootJoint(nullptr);
  extract->SetActiveClip(3);
  extract->Update();
  ARMATURE_CHECK(errors->HasError("ActiveClip is 3 but the skeleton stores 1 clips"));

  vtkNew<vtkRootMotion> noPath;
  errors->Observe(noPath);
  noPath->SetInputConnection(reader->GetOutputPort());
  noPath->SetModeToApply();
  noPath->Update();
  ARMATURE_CHECK(errors->HasError("APPLY needs a path on input port 1"));
  vtkNew<vtkPolyData> badPath;
  badPath->DeepCopy(path);
  badPath->GetPointData()->RemoveArray("Time");
  noPath->SetPathData(badPath);
  noPath->Update();
  ARMATURE_CHECK(errors->HasError("the path needs a 1-component point array 'Time'"));
  return EXIT_SUCCESS;
}
