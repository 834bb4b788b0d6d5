// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target of the glTF reader path: arbitrary bytes, written to a private temporary
// folder as in.glb (when they start with the GLB magic "glTF") or in.gltf, go through
// vtkGLTFCharacterReader: vtkGLTFDocumentLoader's JSON parsing and buffer loading (data URIs,
// the GLB binary chunk, external files), then the reader's bounds-checked accessor decoding
// (ArmatureGLTFAccessor), the skeleton mapping, the influences and the clips, posed at three
// times. Whatever the bytes, the reader either fails with an error that names the file, or its
// outputs keep the data contract: a valid, finite skeleton, finite points, cells that index
// the points, joint indices inside the skeleton and finite non-negative weights. A broken
// invariant aborts.
//
// Built as a libFuzzer target in a fuzz build (ARMATURE_BUILD_FUZZERS), and as a replay
// program over Testing/Fuzz/corpus/gltf in every other build (Armature.Fuzz.*.Corpus).
#include "vtkGLTFCharacterReader.h"

#include "ArmatureSkeletonIO.h"
#include "Skeleton.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace
{

void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "FuzzGLTFCharacterReader: invariant broken: %s\n", what);
    std::abort();
  }
}

/// Swallows the messages of objects nobody observes (the executive's "returned failure").
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
};
vtkStandardNewMacro(QuietOutputWindow);

class Errors : public vtkCommand
{
public:
  static Errors* New() { return new Errors; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      this->Text += data ? static_cast<const char*>(data) : "(null)";
      this->Text += "\n";
    }
  }
  std::string Text;
};

std::string Folder;

void CheckMesh(vtkPolyData* pd, std::size_t joints)
{
  Check(pd != nullptr, "mesh block is a vtkPolyData");
  const vtkIdType n = pd->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    Check(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]), "finite points");
  }
  for (vtkCellArray* cells : { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    const vtkIdType m = cells->GetNumberOfConnectivityIds();
    for (vtkIdType k = 0; k < m; ++k)
    {
      const double id = cells->GetConnectivityArray()->GetComponent(k, 0);
      Check(id >= 0 && id < n, "cells index the points");
    }
  }
  vtkPointData* pointData = pd->GetPointData();
  for (int s = 0;; ++s)
  {
    vtkDataArray* j = pointData->GetArray(("JOINTS_" + std::to_string(s)).c_str());
    vtkDataArray* w = pointData->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
    Check((j == nullptr) == (w == nullptr), "JOINTS_n and WEIGHTS_n come in pairs");
    if (!j)
    {
      break;
    }
    Check(j->GetNumberOfTuples() == n && w->GetNumberOfTuples() == n, "one influence per point");
    Check(j->GetNumberOfComponents() == w->GetNumberOfComponents(), "matching components");
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < j->GetNumberOfComponents(); ++c)
      {
        const double ji = j->GetComponent(i, c);
        const double wi = w->GetComponent(i, c);
        Check(ji >= 0 && ji < static_cast<double>(joints), "joint index inside the skeleton");
        Check(std::isfinite(wi) && wi >= 0, "finite non-negative weight");
      }
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkNew<QuietOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/armature-fuzz-gltf-XXXXXX";
  if (!mkdtemp(&pattern[0]))
  {
    std::perror("mkdtemp");
    std::abort();
  }
  Folder = pattern;
  // Removed at exit when empty (the last input is deleted after each run).
  std::atexit([] { rmdir(Folder.c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string file = Folder + (glb ? "/in.glb" : "/in.gltf");
  {
    std::FILE* f = std::fopen(file.c_str(), "wb");
    Check(f != nullptr, "can write the temporary file");
    Check(size == 0 || std::fwrite(data, 1, size, f) == size, "can write the input");
    std::fclose(f);
  }

  vtkNew<vtkGLTFCharacterReader> reader;
  vtkNew<Errors> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  const bool ok = reader->Update(1, nullptr) && reader->Update(0, nullptr);
  if (!ok)
  {
    Check(errors->Text.find(file) != std::string::npos, "a failed read names the file");
  }
  else
  {
    Check(errors->Text.empty(), "a successful read reports no error");
    vtkPolyData* skeleton = reader->GetSkeletonOutput();
    armature::Skeleton s;
    Check(armature::vtk::ReadSkeleton(skeleton, s).empty(), "the skeleton output is valid");
    vtkMultiBlockDataSet* mesh = reader->GetMeshOutput();
    for (unsigned int b = 0; b < mesh->GetNumberOfBlocks(); ++b)
    {
      CheckMesh(vtkPolyData::SafeDownCast(mesh->GetBlock(b)), s.size());
    }
    // Pose every clip at its start, middle and past its end.
    for (int c = 0; c < reader->GetNumberOfClips(); ++c)
    {
      double range[2];
      reader->GetClipTimeRange(c, range);
      Check(std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1],
        "a finite clip time range");
      reader->SetActiveClip(c);
      for (const double t : { range[0], 0.5 * (range[0] + range[1]), range[1] + 1.0 })
      {
        Check(reader->UpdateTimeStep(t) != 0, "a loaded clip poses at any time");
        armature::Skeleton posed;
        Check(armature::vtk::ReadSkeleton(reader->GetSkeletonOutput(), posed).empty(),
          "the posed skeleton is valid");
      }
    }
  }
  std::remove(file.c_str());
  return 0;
}
