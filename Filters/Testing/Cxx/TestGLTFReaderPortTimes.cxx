// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGLTFCharacterReader's two ports are filled by one execution: whichever port is asked for,
// the skeleton comes out at that port's requested time, never at a time left over on the other
// port (vtkAlgorithm::UpdateTimeStep asks port 0 only). Oracle: a fresh reader asked once.
#include "vtkGLTFCharacterReader.h"

#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <iostream>
#include <string>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

namespace
{

const char* const Figure = ARMATURE_TEST_DATA_DIR "/RiggedFigure.gltf";

vtkPolyData* SkeletonAt(vtkGLTFCharacterReader* reader, double t)
{
  reader->UpdateInformation();
  reader->GetOutputInformation(1)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), t);
  reader->GetExecutive()->Update(1);
  return reader->GetSkeletonOutput();
}

double Difference(vtkPolyData* a, vtkPolyData* b)
{
  double worst = a->GetNumberOfPoints() == b->GetNumberOfPoints() ? 0.0 : HUGE_VAL;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints() && i < b->GetNumberOfPoints(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(a->GetPoint(i)[k] - b->GetPoint(i)[k]));
    }
  }
  return worst;
}

} // namespace

int TestGLTFReaderPortTimes(int, char*[])
{
  int failures = 0;
  for (double t : { 0.3, 0.55, 1.0 })
  {
    vtkNew<vtkGLTFCharacterReader> fresh;
    fresh->SetFileName(Figure);
    vtkNew<vtkPolyData> expected;
    expected->DeepCopy(SkeletonAt(fresh, t));

    // The skeleton port last asked for another time, then the mesh port asked for t.
    vtkNew<vtkGLTFCharacterReader> reader;
    reader->SetFileName(Figure);
    SkeletonAt(reader, 0.9);
    reader->UpdateTimeStep(t);
    const double viaMesh = Difference(reader->GetSkeletonOutput(), expected);
    const double viaSkeleton = Difference(SkeletonAt(reader, t), expected);
    vtkNew<vtkGLTFCharacterReader> other;
    other->SetFileName(Figure);
    const double moved = Difference(SkeletonAt(other, 0.9), expected);
    if (viaMesh > 1e-12 || viaSkeleton > 1e-12 || !(moved > 1e-3))
    {
      std::cerr << "t = " << t << ": the skeleton is off by " << viaMesh
                << " after a mesh request, " << viaSkeleton
                << " after a skeleton request (the pose moves by " << moved
                << " between the times)\n";
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
