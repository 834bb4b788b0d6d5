// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkSkeletonGlyphFilter on the sample arm: glyph counts and tags, sizes relative to bone
// length, the leaf bone turning with the wrist, the octahedron's ring following a twist,
// the tapered shape, time following through the pipeline, and bad input. RiggedFigure's
// skeleton saved as .vtp (as `armature pose --skeleton-out` does) and read back draws no bone
// from its non-joint nodes (Z_UP, Armature: a bone from the origin to the hips), exactly like
// the reader's skeleton with HideNonSkinJoints.
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonReader.h"

#include "../../../Examples/Common/ArmatureSampleArm.h"
#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

using namespace armature_test;

namespace
{
vtkIdType SphereTriangles(int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  return s->GetOutput()->GetNumberOfPolys();
}

vtkIdType SpherePoints(int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  s->Update();
  return s->GetOutput()->GetNumberOfPoints();
}

vtkIdType CountPart(vtkPolyData* glyphs, int part, int joint = -1)
{
  auto* parts = vtkDataArray::SafeDownCast(glyphs->GetCellData()->GetArray("SkeletonPart"));
  auto* joints = vtkDataArray::SafeDownCast(glyphs->GetCellData()->GetArray("JointId"));
  vtkIdType n = 0;
  for (vtkIdType c = 0; c < glyphs->GetNumberOfCells(); ++c)
  {
    if (parts->GetComponent(c, 0) == part && (joint < 0 || joints->GetComponent(c, 0) == joint))
    {
      ++n;
    }
  }
  return n;
}

/// Largest distance from `centre` over the points of the cells tagged (part, joint).
double Extent(vtkPolyData* glyphs, int part, int joint, const double centre[3])
{
  auto* parts = glyphs->GetCellData()->GetArray("SkeletonPart");
  auto* joints = glyphs->GetCellData()->GetArray("JointId");
  double r = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < glyphs->GetNumberOfCells(); ++c)
  {
    if (parts->GetComponent(c, 0) != part || joints->GetComponent(c, 0) != joint)
    {
      continue;
    }
    glyphs->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double p[3];
      glyphs->GetPoint(ids->GetId(i), p);
      r = std::max(r, std::sqrt(vtkMath::Distance2BetweenPoints(p, centre)));
    }
  }
  return r;
}
} // namespace

int TestSkeletonGlyphFilter(int argc, char* argv[])
{
  auto arm = armature::example::MakeArmSkeleton();
  vtkNew<vtkSkeletonGlyphFilter> glyphs;
  glyphs->SetInputConnection(arm->GetOutputPort());
  glyphs->Update();
  vtkPolyData* out = glyphs->GetOutput();

  // Two bones (upper arm, forearm) and the hand's leaf bone, 8 facets each, 3 spheres.
  const vtkIdType sphere = SphereTriangles(16, 12);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE) == 3 * 8);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::JOINT) == 3 * sphere);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE, 0) == 8);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE, 2) == 8);
  ARMATURE_CHECK(out->GetPointData()->GetNormals() != nullptr);
  // Octahedra are flat shaded (3 points per facet); spheres keep vtkSphereSource's points.
  ARMATURE_CHECK(out->GetNumberOfPoints() == 3 * 8 * 3 + 3 * SpherePoints(16, 12));

  // Sizes follow the bones: sphere radius 0.08 x own bone (4, 3 and the 1.5 leaf bone),
  // the upper arm's ring reaches 0.1 x 4 from the axis.
  const double shoulder[3] = { 0, 0, 0 }, elbow[3] = { 4, 0, 0 }, wrist[3] = { 7, 0, 0 };
  ARMATURE_CHECK_NEAR(Extent(out, vtkSkeletonGlyphFilter::JOINT, 0, shoulder), 0.32, 1e-6);
  ARMATURE_CHECK_NEAR(Extent(out, vtkSkeletonGlyphFilter::JOINT, 1, elbow), 0.24, 1e-6);
  ARMATURE_CHECK_NEAR(Extent(out, vtkSkeletonGlyphFilter::JOINT, 2, wrist), 0.12, 1e-6);
  double bounds[6];
  out->GetBounds(bounds);
  ARMATURE_CHECK_NEAR(bounds[0], -0.32, 0.01); // the sphere's rings miss its equator
  ARMATURE_CHECK_NEAR(bounds[1], 8.5, 1e-6);   // leaf bone: half of the forearm's 3
  ARMATURE_CHECK_NEAR(bounds[3], 0.4, 1e-6);   // the upper arm's ring

  // Scale invariance: the same arm in centimetres gives the same glyphs, 100 times larger.
  vtkNew<vtkSkeletonBuilder> big;
  big->AddJoint("upper_arm", nullptr, 0, 0, 0);
  big->AddJoint("forearm", "upper_arm", 400, 0, 0);
  big->AddJoint("hand", "forearm", 300, 0, 0);
  glyphs->SetInputConnection(big->GetOutputPort());
  glyphs->Update();
  double bigBounds[6];
  glyphs->GetOutput()->GetBounds(bigBounds);
  for (int i = 0; i < 6; ++i)
  {
    ARMATURE_CHECK_NEAR(bigBounds[i], 100 * bounds[i], 1e-4);
  }
  glyphs->SetInputConnection(arm->GetOutputPort());

  // Bending the wrist 90 degrees turns the leaf bone from +x to +y; the hand joint stays put.
  arm->SetJointRotation("hand", 90, 0, 0, 1);
  glyphs->SetJointRadius(0);
  glyphs->Update();
  out = glyphs->GetOutput();
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::JOINT) == 0);
  out->GetBounds(bounds);
  ARMATURE_CHECK_NEAR(bounds[1], 7.0 + 0.1 * 1.5, 1e-9);
  ARMATURE_CHECK_NEAR(bounds[3], 1.5, 1e-9);
  arm->ResetPose();

  // Twisting the upper arm 45 degrees about its own axis turns its ring: the ring corner
  // at 0.1 x length moves from (0.4, 0.4, 0) to (0.4, 0.4 cos 45, 0.4 sin 45).
  arm->SetJointRotation("upper_arm", 45, 1, 0, 0);
  glyphs->GenerateLeafBonesOff();
  glyphs->Update();
  out = glyphs->GetOutput();
  bool found = false;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const double s = 0.4 * std::sqrt(0.5);
    found = found ||
      (std::abs(p[0] - 0.4) < 1e-6 && std::abs(p[1] - s) < 1e-6 && std::abs(p[2] - s) < 1e-6);
  }
  ARMATURE_CHECK(found);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE) == 2 * 8);
  arm->ResetPose();
  glyphs->GenerateLeafBonesOn();
  glyphs->SetJointRadius(0.08);

  // Tapered bones: 4 triangles per side (two on the side, one per cap).
  glyphs->SetBoneShapeToTapered();
  glyphs->SetThetaResolution(10);
  glyphs->GenerateJointsOff();
  glyphs->Update();
  ARMATURE_CHECK(CountPart(glyphs->GetOutput(), vtkSkeletonGlyphFilter::BONE) == 3 * 4 * 10);
  glyphs->GetOutput()->GetBounds(bounds);
  ARMATURE_CHECK_NEAR(bounds[3], 0.4, 1e-6);
  ARMATURE_CHECK_NEAR(bounds[1], 8.5, 1e-9);
  glyphs->SetBoneShapeToOctahedral();
  glyphs->SetThetaResolution(16);
  glyphs->GenerateJointsOn();

  // Time: the glyphs of an animated arm follow UPDATE_TIME_STEP, and the clip's time steps
  // pass through to the glyph output.
  auto animation = armature::example::MakeArmAnimation(arm->GetOutputPort());
  glyphs->SetInputConnection(animation->GetOutputPort());
  glyphs->UpdateInformation();
  vtkInformation* info = glyphs->GetOutputInformation(0);
  ARMATURE_CHECK(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ARMATURE_CHECK(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 5);
  glyphs->UpdateTimeStep(0.0);
  glyphs->GetOutput()->GetBounds(bounds);
  ARMATURE_CHECK_NEAR(bounds[1], 8.5, 1e-6);
  glyphs->UpdateTimeStep(1.0); // elbow at 110 degrees: the forearm points back over the arm
  glyphs->GetOutput()->GetBounds(bounds);
  ARMATURE_CHECK(bounds[1] < 4.5);
  ARMATURE_CHECK(bounds[3] > 2.5);
  ARMATURE_CHECK_NEAR(
    glyphs->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0, 0);

  // Hidden joints draw neither their sphere nor the bones they own.
  vtkNew<vtkIdList> hide;
  hide->InsertNextId(0);
  hide->InsertNextId(0);
  glyphs->SetInputConnection(arm->GetOutputPort());
  glyphs->SetHiddenJoints(hide);
  glyphs->Update();
  out = glyphs->GetOutput();
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE, 0) == 0);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::JOINT, 0) == 0);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::BONE) == 2 * 8);
  ARMATURE_CHECK(CountPart(out, vtkSkeletonGlyphFilter::JOINT) == 2 * sphere);
  // Port 1, the joints for labels: the drawn ones only, with their names.
  vtkPolyData* labelPoints = glyphs->GetOutput(1);
  ARMATURE_CHECK(labelPoints->GetNumberOfPoints() == 2 && labelPoints->GetNumberOfVerts() == 2);
  auto* labelNames =
    vtkStringArray::SafeDownCast(labelPoints->GetPointData()->GetAbstractArray("JointName"));
  ARMATURE_CHECK(labelNames && labelNames->GetValue(0) == "forearm");
  ARMATURE_CHECK(labelPoints->GetPointData()->GetArray("JointId")->GetComponent(1, 0) == 2);
  vtkNew<vtkIdList> got;
  glyphs->GetHiddenJoints(got);
  ARMATURE_CHECK(got->GetNumberOfIds() == 1 && got->GetId(0) == 0);
  glyphs->SetHiddenJoints(nullptr);

  // Bad input: a parent out of range is an error that names the joint.
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(arm->GetOutput());
  bad->GetPointData()->GetArray("JointParent")->SetComponent(2, 0, 7);
  vtkNew<vtkSkeletonGlyphFilter> badGlyphs;
  badGlyphs->SetInputData(bad);
  vtkNew<ErrorObserver> observer;
  observer->Observe(badGlyphs.GetPointer());
  badGlyphs->Update();
  ARMATURE_CHECK(observer->HasError("joint 2 has parent 7"));

  // An empty skeleton gives empty glyphs, no error.
  vtkNew<vtkPolyData> empty;
  badGlyphs->SetInputData(empty);
  observer->Clear();
  badGlyphs->Update();
  ARMATURE_CHECK(observer->Errors.empty());
  ARMATURE_CHECK(badGlyphs->GetOutput()->GetNumberOfPoints() == 0);

  // A skeleton given by lines only (no JointParent) draws the same bones.
  vtkNew<vtkPolyData> linesOnly;
  linesOnly->SetPoints(arm->GetOutput()->GetPoints());
  linesOnly->SetLines(arm->GetOutput()->GetLines());
  badGlyphs->SetInputData(linesOnly);
  badGlyphs->Update();
  ARMATURE_CHECK(CountPart(badGlyphs->GetOutput(), vtkSkeletonGlyphFilter::BONE) == 3 * 8);

  // A glTF skeleton saved as .vtp: the joints no skin uses are still hidden (JointInSkin).
  vtkNew<vtkGLTFCharacterReader> figure;
  figure->SetFileName((std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf").c_str());
  figure->Update(1);
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string saved = std::string(temp) + "/TestSkeletonGlyphFilter_figure.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(figure->GetOutputPort(1));
  writer->SetFileName(saved.c_str());
  ARMATURE_CHECK(writer->Write() == 1);
  vtkNew<vtkSkeletonReader> reread;
  reread->SetFileName(saved.c_str());
  vtkNew<vtkSkeletonGlyphFilter> fromFile, fromReader;
  fromFile->SetInputConnection(reread->GetOutputPort());
  fromFile->Update();
  fromReader->SetInputConnection(figure->GetOutputPort(1));
  fromReader->HideNonSkinJoints(figure);
  fromReader->Update();
  // The independent oracle: the reader's own skin joint lists.
  std::set<vtkIdType> skinJoints;
  vtkNew<vtkIdList> ids;
  for (int k = 0; k < figure->GetNumberOfSkins(); ++k)
  {
    figure->GetSkinJoints(k, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      skinJoints.insert(ids->GetId(i));
    }
  }
  const vtkIdType figureJoints = figure->GetSkeletonOutput()->GetNumberOfPoints();
  ARMATURE_CHECK(!skinJoints.empty() && static_cast<vtkIdType>(skinJoints.size()) < figureJoints);
  vtkDataArray* owners = fromFile->GetOutput()->GetCellData()->GetArray("JointId");
  ARMATURE_CHECK(owners && owners->GetNumberOfTuples() > 0);
  for (vtkIdType c = 0; c < owners->GetNumberOfTuples(); ++c)
  {
    ARMATURE_CHECK(skinJoints.count(static_cast<vtkIdType>(owners->GetComponent(c, 0))) == 1);
  }
  ARMATURE_CHECK(
    fromFile->GetOutput()->GetNumberOfCells() == fromReader->GetOutput()->GetNumberOfCells());
  ARMATURE_CHECK(
    fromFile->GetOutput(1)->GetNumberOfPoints() == static_cast<vtkIdType>(skinJoints.size()));

  // Labels for the major joints only: roots among the drawn joints, leaves, branchings.
  vtkPolyData* figureSkeleton = figure->GetSkeletonOutput();
  vtkDataArray* parents = figureSkeleton->GetPointData()->GetArray("JointParent");
  std::vector<int> childCount(static_cast<std::size_t>(figureJoints), 0);
  for (vtkIdType j = 0; j < figureJoints; ++j)
  {
    const int p = static_cast<int>(parents->GetComponent(j, 0));
    if (p >= 0)
    {
      ++childCount[static_cast<std::size_t>(p)];
    }
  }
  std::set<vtkIdType> major;
  for (vtkIdType j : skinJoints)
  {
    const int p = static_cast<int>(parents->GetComponent(j, 0));
    if (p < 0 || skinJoints.count(p) == 0 || childCount[static_cast<std::size_t>(j)] != 1)
    {
      major.insert(j);
    }
  }
  ARMATURE_CHECK(!major.empty() && major.size() < skinJoints.size());
  fromFile->SetLabeledJointsToMajor();
  fromFile->Update();
  vtkPolyData* labeled = fromFile->GetOutput(1);
  ARMATURE_CHECK(labeled->GetNumberOfPoints() == static_cast<vtkIdType>(major.size()));
  for (vtkIdType i = 0; i < labeled->GetNumberOfPoints(); ++i)
  {
    ARMATURE_CHECK(major.count(static_cast<vtkIdType>(
                     labeled->GetPointData()->GetArray("JointId")->GetComponent(i, 0))) == 1);
  }
  ARMATURE_CHECK(fromFile->GetOutput()->GetNumberOfCells() ==
    fromReader->GetOutput()->GetNumberOfCells()); // the glyphs are all still drawn

  glyphs->Print(std::cout);
  return EXIT_SUCCESS;
}
