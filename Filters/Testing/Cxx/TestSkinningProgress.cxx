// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Progress and abort of vtkSkinningFilter: ProgressEvent values rise and end at 1 (also over
// the blocks of a composite mesh, and with dual-quaternion skinning), and AbortExecute set
// from a progress observer stops the execution with an empty output, after which the next
// update runs to completion.
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    ++failures;
    std::cerr << "FAIL: " << what << "\n";
  }
}

// n points along x from 1, rigid to joint 1 (the tip).
vtkSmartPointer<vtkPolyData> MakeLine(vtkIdType n)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedShortArray> joints;
  joints->SetName("JOINTS_0");
  joints->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> weights;
  weights->SetName("WEIGHTS_0");
  weights->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, 1.0 + 1e-6 * i, 0, 0);
    joints->SetValue(i, 1);
    weights->SetValue(i, 1.f);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->GetPointData()->AddArray(joints);
  mesh->GetPointData()->AddArray(weights);
  return mesh;
}

struct Recorder
{
  std::vector<double> Values;
  bool AbortInside = false;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* recorder = static_cast<Recorder*>(clientData);
  const double progress = *static_cast<double*>(callData);
  recorder->Values.push_back(progress);
  if (recorder->AbortInside && progress > 0 && progress < 1)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

std::size_t Inner(const std::vector<double>& v)
{
  std::size_t n = 0;
  for (double p : v)
  {
    n += p > 0 && p < 1 ? 1 : 0;
  }
  return n;
}

bool NonDecreasing(const std::vector<double>& v)
{
  for (std::size_t i = 1; i < v.size(); ++i)
  {
    if (v[i] < v[i - 1])
    {
      return false;
    }
  }
  return true;
}
} // namespace

int TestSkinningProgress(int, char*[])
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("root", nullptr, 0, 0, 0);
  arm->AddJoint("tip", "root", 1, 0, 0);
  arm->SetJointRotation("tip", 90, 0, 0, 1);

  const vtkIdType n = 300000;
  vtkSmartPointer<vtkPolyData> line = MakeLine(n);

  // 1. Progress on a large mesh.
  Recorder progress;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(OnProgress);
  callback->SetClientData(&progress);
  vtkNew<vtkSkinningFilter> skin;
  skin->SetInputData(line);
  skin->SetSkeletonConnection(arm->GetOutputPort());
  const unsigned long tag = skin->AddObserver(vtkCommand::ProgressEvent, callback);
  skin->Update();
  Check(Inner(progress.Values) >= 3,
    "progress reported during the run (" + std::to_string(Inner(progress.Values)) + " values)");
  Check(NonDecreasing(progress.Values), "progress never decreases");
  Check(!progress.Values.empty() && progress.Values.back() == 1.0, "progress ends at 1");
  auto* out = vtkPolyData::SafeDownCast(skin->GetOutput());
  Check(out && out->GetNumberOfPoints() == n, "the whole mesh is skinned");
  if (out && out->GetNumberOfPoints() == n)
  {
    double p[3];
    out->GetPoint(n - 1, p); // (1 + d, 0, 0) turned 90 degrees about the tip at x = 1
    const double d = 1e-6 * (n - 1);
    Check(std::abs(p[0] - 1) < 1e-5 && std::abs(p[1] - d) < 1e-5, "the last vertex turned");
  }

  // 2. Abort from the observer at the first report past 0.
  Recorder aborting;
  aborting.AbortInside = true;
  callback->SetClientData(&aborting);
  skin->Modified();
  skin->Update();
  Check(Inner(aborting.Values) == 1,
    "the run stops at the first report after the abort (" + std::to_string(Inner(aborting.Values)) +
      " reports)");
  out = vtkPolyData::SafeDownCast(skin->GetOutput());
  Check(out && out->GetNumberOfPoints() == 0, "an aborted run leaves an empty output");
  skin->RemoveObserver(tag);
  skin->Modified();
  skin->Update();
  out = vtkPolyData::SafeDownCast(skin->GetOutput());
  Check(out && out->GetNumberOfPoints() == n, "the next update runs to completion");

  // 3. Dual-quaternion skinning reports progress and aborts the same way.
  Recorder dq;
  dq.AbortInside = true;
  callback->SetClientData(&dq);
  skin->AddObserver(vtkCommand::ProgressEvent, callback);
  skin->SetMethodToDualQuaternion();
  skin->Update();
  Check(Inner(dq.Values) == 1, "dual quaternion: stops at the first report after the abort");
  out = vtkPolyData::SafeDownCast(skin->GetOutput());
  Check(out && out->GetNumberOfPoints() == 0, "dual quaternion: aborted run, empty output");
  dq.Values.clear();
  dq.AbortInside = false;
  skin->Modified();
  skin->Update();
  Check(Inner(dq.Values) >= 3 && NonDecreasing(dq.Values) && dq.Values.back() == 1.0,
    "dual quaternion: progress rises to 1");
  out = vtkPolyData::SafeDownCast(skin->GetOutput());
  Check(out && out->GetNumberOfPoints() == n, "dual quaternion: the whole mesh is skinned");

  // 4. A composite mesh: progress counts the points of all blocks.
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, MakeLine(200000));
  blocks->SetBlock(1, MakeLine(200000));
  Recorder composite;
  callback->SetClientData(&composite);
  vtkNew<vtkSkinningFilter> skinBlocks;
  skinBlocks->SetInputData(blocks);
  skinBlocks->SetSkeletonConnection(arm->GetOutputPort());
  skinBlocks->AddObserver(vtkCommand::ProgressEvent, callback);
  skinBlocks->Update();
  bool firstHalf = false, secondHalf = false;
  for (double p : composite.Values)
  {
    firstHalf = firstHalf || (p > 0 && p <= 0.5);
    secondHalf = secondHalf || (p > 0.5 && p < 1);
  }
  Check(firstHalf && secondHalf, "composite: progress in both halves (one per block)");
  Check(NonDecreasing(composite.Values), "composite: progress never decreases");
  Check(!composite.Values.empty() && composite.Values.back() == 1.0, "composite: ends at 1");

  if (failures)
  {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  return 0;
}
