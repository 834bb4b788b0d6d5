// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGLTFCharacterReader against VTK's own vtkGLTFReader on the Khronos sample characters:
// reader (port 1) -> vtkSkinningFilter (mesh from port 0), UpdateTimeStep(t) at 20 times per
// clip (keys and between keys), points within 1e-5 of the bounding-box diagonal of VTK's
// skinned output (ApplyDeformationsToGeometry on, same time). Also: the skeleton structure
// (non-joint ancestors kept, inverse binds from the skin), TIME_STEPS / TIME_RANGE, clip
// selection by name and none, the bind-pose mesh of port 0 equal to VTK's reader at rest (in
// the skeleton's frame), and the saved skeleton replaying through vtkSkeletonReader.
#include "GLTFTestCompare.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCompositeDataIterator.h"
#include "vtkGLTFReader.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

namespace
{

using gltf_test::Diagonal;
using gltf_test::Leaves;
using gltf_test::MaxDistance;

/// 20 times over the clip: 10 key times spread over its keys and 10 times strictly between
/// consecutive keys (at uneven fractions, so not at a key and not at a midpoint).
std::vector<double> SampleTimes(const std::vector<double>& keys)
{
  std::vector<double> times;
  const std::size_t k = keys.size();
  for (int i = 0; i < 10; ++i)
  {
    times.push_back(keys[(static_cast<std::size_t>(i) * (k - 1)) / 9]);
    const std::size_t span = std::min(k - 2, (static_cast<std::size_t>(i) * (k - 1)) / 10);
    const double f = 0.13 + 0.07 * i;
    times.push_back(keys[span] + f * (keys[span + 1] - keys[span]));
  }
  return times;
}

struct Sample
{
  const char* File;
  int Joints;     // skeleton joints (skin joints + non-joint ancestors)
  int SkinJoints; // joints of skin 0
  const char* FirstJoint;
};

int CheckSample(const Sample& sample, const std::string& tempDir)
{
  const std::string path = std::string(ARMATURE_TEST_DATA_DIR) + "/" + sample.File;
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors->Observe(reader);
  reader->SetFileName(path.c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors->Observe(skinning);
  skinning->SetInputConnection(0, reader->GetOutputPort(0));
  skinning->SetSkeletonConnection(reader->GetOutputPort(1));
  skinning->UpdateInformation();
  ARMATURE_CHECK(errors->Errors.empty());
  ARMATURE_CHECK(reader->GetNumberOfClips() == 1);
  ARMATURE_CHECK(reader->GetNumberOfSkins() == 1);
  ARMATURE_CHECK(reader->GetNumberOfPrimitives() == 1);

  // TIME_STEPS: the clip's key times, on both ports and through the skinning filter.
  vtkInformation* info = skinning->GetOutputInformation(0);
  ARMATURE_CHECK(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  const int nsteps = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const std::vector<double> keys(steps, steps + nsteps);
  double range[2];
  info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
  double clipRange[2];
  reader->GetClipTimeRange(0, clipRange);
  ARMATURE_CHECK(nsteps >= 2 && range[0] == keys.front() && range[1] == keys.back());
  ARMATURE_CHECK(clipRange[0] == range[0] && clipRange[1] == range[1]);
  ARMATURE_CHECK(reader->GetOutputInformation(0)->Length(
                   vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == nsteps);

  vtkNew<vtkGLTFReader> vtkReader;
  errors->Observe(vtkReader);
  vtkReader->SetFileName(path.c_str());
  vtkReader->ApplyDeformationsToGeometryOn();
  vtkReader->UpdateInformation();
  vtkReader->EnableAnimation(0);

  double worst = 0;
  double diagonal = 0;
  for (const double t : SampleTimes(keys))
  {
    ARMATURE_CHECK(skinning->UpdateTimeStep(t));
    ARMATURE_CHECK(vtkReader->UpdateTimeStep(t));
    const auto ours = Leaves(skinning->GetOutputDataObject(0));
    const auto theirs = Leaves(vtkReader->GetOutput());
    diagonal = Diagonal(theirs);
    const double d = MaxDistance(ours, theirs);
    if (d < 0 || !(d <= 1e-5 * diagonal))
    {
      std::cerr << sample.File << " at t = " << t << ": distance " << d << " (diagonal " << diagonal
                << ")\n";
      return EXIT_FAILURE;
    }
    worst = std::max(worst, d / diagonal);
  }
  std::cout << sample.File << ": max distance to vtkGLTFReader over 20 times = " << std::scientific
            << std::setprecision(3) << worst << " of the bounding-box diagonal" << std::defaultfloat
            << "\n";

  // The skeleton: the skin's joints and their non-joint ancestors; inverse binds from the skin.
  vtkPolyData* skeleton = reader->GetSkeletonOutput();
  ARMATURE_CHECK(skeleton->GetNumberOfPoints() == sample.Joints);
  auto* names =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  ARMATURE_CHECK(names && names->GetValue(0) == sample.FirstJoint);
  ARMATURE_CHECK(skeleton->GetPointData()->GetArray("GLTFNode"));
  vtkNew<vtkIdList> skinJoints;
  reader->GetSkinJoints(0, skinJoints);
  ARMATURE_CHECK(skinJoints->GetNumberOfIds() == sample.SkinJoints);

  // The bind-pose mesh: multiblock, normals named "Normals", influences remapped in range.
  vtkMultiBlockDataSet* mesh = reader->GetMeshOutput();
  ARMATURE_CHECK(mesh && mesh->GetNumberOfBlocks() == 1);
  vtkPolyData* block = vtkPolyData::SafeDownCast(mesh->GetBlock(0));
  ARMATURE_CHECK(block && block->GetPointData()->GetArray("JOINTS_0") &&
    block->GetPointData()->GetArray("WEIGHTS_0"));
  for (int k = 0; k < 4; ++k)
  {
    double jointRange[2];
    block->GetPointData()->GetArray("JOINTS_0")->GetRange(jointRange, k);
    ARMATURE_CHECK(jointRange[0] >= 0 && jointRange[1] < sample.Joints);
  }
  if (std::string(sample.File) != "SimpleSkin.gltf")
  {
    ARMATURE_CHECK(block->GetPointData()->GetNormals() &&
      std::string(block->GetPointData()->GetNormals()->GetName()) == "Normals");
  }

  // No clip: the bind pose, as VTK's reader gives it with no animation enabled.
  {
    vtkNew<vtkGLTFReader> still;
    still->SetFileName(path.c_str());
    still->Update();
    reader->SetActiveClip(-1);
    skinning->Update();
    ARMATURE_CHECK(
      !skinning->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    const double d =
      MaxDistance(Leaves(skinning->GetOutputDataObject(0)), Leaves(still->GetOutput()));
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * diagonal);
    // The bind-pose mesh of port 0 is already where the skeleton at rest puts it (its skin's
    // bind frame: RiggedFigure's Z_UP rotation is applied), so it overlays the skeleton.
    const double raw = MaxDistance(Leaves(reader->GetMeshOutput()), Leaves(still->GetOutput()));
    if (!(raw >= 0 && raw <= 1e-5 * diagonal))
    {
      std::cerr << sample.File << ": bind-pose mesh off the rest pose by " << raw << "\n";
      return EXIT_FAILURE;
    }
  }

  // By name: the same clip as index 0 (unnamed animations are called "animation<k>").
  const std::string clipName = reader->GetClipName(0);
  reader->SetActiveClipName(clipName.c_str());
  const double tMid = 0.5 * (range[0] + range[1]);
  ARMATURE_CHECK(skinning->UpdateTimeStep(tMid));
  vtkNew<vtkPolyData> atMid;
  atMid->DeepCopy(Leaves(skinning->GetOutputDataObject(0))[0]);
  reader->SetActiveClip(0);
  ARMATURE_CHECK(reader->GetActiveClipName() == nullptr);

  // The saved skeleton replays the clip through vtkSkeletonReader.
  ARMATURE_CHECK(skinning->UpdateTimeStep(range[0]));
  const std::string saved = tempDir + "/" + sample.File + ".skeleton.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(reader->GetSkeletonOutput());
  writer->SetFileName(saved.c_str());
  ARMATURE_CHECK(writer->Write());
  vtkNew<vtkSkeletonReader> replay;
  errors->Observe(replay);
  replay->SetFileName(saved.c_str());
  vtkNew<vtkSkinningFilter> replaySkinning;
  replaySkinning->SetInputConnection(0, reader->GetOutputPort(0));
  replaySkinning->SetSkeletonConnection(replay->GetOutputPort());
  ARMATURE_CHECK(replaySkinning->UpdateTimeStep(tMid));
  const double d = MaxDistance(Leaves(replaySkinning->GetOutputDataObject(0)), { atMid.Get() });
  ARMATURE_CHECK(d >= 0 && d <= 1e-9 * diagonal);

  ARMATURE_CHECK(errors->Errors.empty());
  return EXIT_SUCCESS;
}

} // namespace

int TestGLTFCharacterReader(int argc, char* argv[])
{
  const std::string tempDirC = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string tempDir = tempDirC;

  const Sample samples[] = {
    // Z_UP and Armature are non-joint ancestors of the two bones.
    { "RiggedSimple.gltf", 4, 2, "Z_UP" },
    // Two joints at the scene root; the mesh node is not part of the skeleton.
    { "SimpleSkin.gltf", 2, 2, "node1" },
    // 19 joints under Armature under Z_UP, in an order of their own in the skin.
    { "RiggedFigure.gltf", 21, 19, "Z_UP" },
  };
  int failures = 0;
  for (const Sample& s : samples)
  {
    if (CheckSample(s, tempDir) != EXIT_SUCCESS)
    {
      std::cerr << "sample " << s.File << " failed\n";
      ++failures;
    }
  }

  vtkNew<vtkGLTFCharacterReader> reader;
  reader->Print(std::cout);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
