// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The influence arrays (JOINTS_n / WEIGHTS_n) have one reader: every filter that reads them
// reports each broken rule with the same, complete message. vtkSkinningFilter (a mesh and a
// multiblock of one) and vtkSkinWeightTools are checked here; Rendering's
// TestSkinnedPolyDataMapperErrors and TestSkinWeightColoring check the same texts.
#include "vtkSkinWeightTools.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"

#include <functional>

using namespace armature_test;

namespace
{

struct Case
{
  const char* Name;
  std::function<void(vtkPolyData* mesh)> Break;
  const char* Message; // the complete message, after the object's "ClassName (address): "
};

// The text of the first error, without the "ERROR: In file, line\nClassName (address): "
// header vtkErrorMacro puts in front of it.
std::string FirstMessage(const std::string& errors)
{
  const std::size_t header = errors.find("): ");
  if (header == std::string::npos)
  {
    return errors;
  }
  const std::size_t begin = header + 3;
  return errors.substr(begin, errors.find('\n', begin) - begin);
}

vtkSmartPointer<vtkDataArray> Renamed(vtkPolyData* mesh, const char* from, const char* to)
{
  vtkSmartPointer<vtkDataArray> a = mesh->GetPointData()->GetArray(from);
  mesh->GetPointData()->RemoveArray(from);
  a->SetName(to);
  mesh->GetPointData()->AddArray(a);
  return a;
}

// Replaces (or adds) the point array `name` of `mesh` by one of type T, one tuple per point.
template <typename T>
void Replace(vtkPolyData* mesh, const char* name, int components, double value)
{
  vtkNew<T> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(mesh->GetNumberOfPoints());
  a->Fill(value);
  mesh->GetPointData()->AddArray(a);
}

} // namespace

int TestInfluenceArraysBadInput(int, char*[])
{
  std::mt19937 rng(5);
  const Forest f = RandomForest(rng, 6, 1);
  const Case cases[] = {
    { "no sets",
      [](vtkPolyData* m)
      {
        m->GetPointData()->RemoveArray("JOINTS_0");
        m->GetPointData()->RemoveArray("WEIGHTS_0");
        m->GetPointData()->RemoveArray("JOINTS_1");
        m->GetPointData()->RemoveArray("WEIGHTS_1");
      },
      "the mesh has no JOINTS_0/WEIGHTS_0 point arrays" },
    { "sets numbered from 1",
      [](vtkPolyData* m)
      {
        m->GetPointData()->RemoveArray("JOINTS_0");
        m->GetPointData()->RemoveArray("WEIGHTS_0");
      },
      "the mesh has JOINTS_1 but the influence sets must be numbered from 0 without gaps "
      "(found 0)" },
    { "joints without weights",
      [](vtkPolyData* m) { m->GetPointData()->RemoveArray("WEIGHTS_1"); },
      "the mesh has JOINTS_1 but no WEIGHTS_1 point array" },
    { "weights without joints",
      [](vtkPolyData* m) { m->GetPointData()->RemoveArray("JOINTS_0"); },
      "the mesh has WEIGHTS_0 but no JOINTS_0 point array" },
    { "gap",
      [](vtkPolyData* m)
      {
        Renamed(m, "JOINTS_1", "JOINTS_2");
        Renamed(m, "WEIGHTS_1", "WEIGHTS_2");
      },
      "the mesh has JOINTS_2 but the influence sets must be numbered from 0 without gaps "
      "(found 1)" },
    { "float joints",
      [](vtkPolyData* m) { Replace<vtkFloatArray>(m, "JOINTS_0", 4, 0); },
      "JOINTS_0 must be an integer array, not float" },
    { "integer weights",
      [](vtkPolyData* m) { Replace<vtkIntArray>(m, "WEIGHTS_1", 4, 1); },
      "WEIGHTS_1 must be a float or double array, not int" },
    { "component counts",
      [](vtkPolyData* m) { Replace<vtkFloatArray>(m, "WEIGHTS_0", 3, 0.3); },
      "JOINTS_0 has 4 components but WEIGHTS_0 has 3" },
    { "short array",
      [](vtkPolyData* m) { m->GetPointData()->GetArray("JOINTS_1")->SetNumberOfTuples(7); },
      "JOINTS_1/WEIGHTS_1 must have one tuple per point (40)" },
  };

  int failures = 0;
  auto expect = [&failures](const char* what, const Case& c, bool ok, const ErrorObserver& e)
  {
    const std::string got = FirstMessage(e.Errors);
    if (ok || got != c.Message)
    {
      std::cerr << c.Name << ", " << what << ": expected failure with\n  '" << c.Message
                << "'\ngot ok=" << ok << " and\n  '" << got << "'\n";
      ++failures;
    }
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, 40, 6, 2, true);
    c.Break(mesh);
    vtkSmartPointer<vtkPolyData> skeleton = MakeSkeleton(f);

    vtkNew<vtkSkinningFilter> skin;
    vtkNew<ErrorObserver> skinErrors;
    skinErrors->Observe(skin);
    skin->SetInputData(mesh);
    skin->SetSkeletonData(skeleton);
    expect("vtkSkinningFilter", c, skin->Update(0, nullptr), *skinErrors);

    // A block's message is the same, after the block it is in.
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, mesh);
    vtkNew<vtkSkinningFilter> skinBlocks;
    vtkNew<ErrorObserver> blockErrors;
    blockErrors->Observe(skinBlocks);
    skinBlocks->SetInputData(blocks);
    skinBlocks->SetSkeletonData(skeleton);
    const int blocksOk = skinBlocks->Update(0, nullptr);
    const std::string blockMessage = FirstMessage(blockErrors->Errors);
    if (blocksOk || blockMessage != std::string("block 1: ") + c.Message)
    {
      std::cerr << c.Name << ", multiblock: got ok=" << blocksOk << " and '" << blockMessage
                << "'\n";
      ++failures;
    }

    vtkNew<vtkSkinWeightTools> tools;
    vtkNew<ErrorObserver> toolErrors;
    toolErrors->Observe(tools);
    tools->SetInputData(mesh);
    expect("vtkSkinWeightTools", c, tools->Update(0, nullptr), *toolErrors);
  }

  // Arrays named like influences but with no set number are not influence sets.
  {
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(rng, 40, 6, 1, true);
    Replace<vtkIntArray>(mesh, "JOINTS_extra", 1, 0);
    vtkNew<vtkSkinningFilter> skin;
    vtkNew<ErrorObserver> errors;
    errors->Observe(skin);
    skin->SetInputData(mesh);
    skin->SetSkeletonData(MakeSkeleton(f));
    if (!skin->Update(0, nullptr) || !errors->Errors.empty())
    {
      std::cerr << "JOINTS_extra: unexpected failure: " << errors->Errors << "\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
