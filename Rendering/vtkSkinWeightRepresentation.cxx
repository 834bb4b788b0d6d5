// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinWeightRepresentation.h"

#include "vtkSkinWeightColoring.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkIdList.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkSkinWeightRepresentation);

vtkSkinWeightRepresentation::vtkSkinWeightRepresentation()
{
  this->Surface->SetInputConnection(this->Coloring->GetOutputPort());
  this->Mapper->SetInputConnection(this->Surface->GetOutputPort());
  this->Mapper->SetScalarModeToUsePointFieldData();
  this->Mapper->SelectColorArray("Weight");
  this->Mapper->SetColorModeToMapScalars();
  this->Mapper->SetLookupTable(this->Colors);
  this->Mapper->UseLookupTableScalarRangeOn();
  // Colours are interpolated after mapping: a weight of 0.5 between a red and a blue vertex
  // would otherwise be read as the green of 0.5 itself.
  this->Mapper->InterpolateScalarsBeforeMappingOn();
  this->Mapper->ScalarVisibilityOn();
  this->Actor->SetMapper(this->Mapper);

  this->ScalarBar->SetLookupTable(this->Colors);
  this->ScalarBar->SetWidth(0.18);
  this->ScalarBar->SetHeight(0.8);
  this->ScalarBar->SetMaximumWidthInPixels(120);
  this->ScalarBar->SetBarRatio(0.25);
  this->ScalarBar->SetLabelFormat("%.1f");
  this->ScalarBar->UnconstrainedFontSizeOn();
  this->ScalarBar->GetTitleTextProperty()->SetFontSize(12);
  this->ScalarBar->GetTitleTextProperty()->BoldOff();
  this->ScalarBar->GetTitleTextProperty()->ItalicOff();
  this->ScalarBar->GetLabelTextProperty()->SetFontSize(10);
  this->ScalarBar->GetLabelTextProperty()->BoldOff();
  this->ScalarBar->GetLabelTextProperty()->ItalicOff();
  this->ScalarBar->GetAnnotationTextProperty()->SetFontSize(10);
  this->ScalarBar->GetAnnotationTextProperty()->BoldOff();
  this->ScalarBar->GetAnnotationTextProperty()->ItalicOff();

  this->AddPart(this->Actor);
  this->AddPart(this->ScalarBar);
}

vtkSkinWeightRepresentation::~vtkSkinWeightRepresentation() = default;

void vtkSkinWeightRepresentation::SetInputConnection(vtkAlgorithmOutput* mesh)
{
  this->Coloring->SetInputConnection(0, mesh);
  this->Modified();
}

void vtkSkinWeightRepresentation::SetInputData(vtkDataObject* mesh)
{
  this->Coloring->SetInputData(0, mesh);
  this->Modified();
}

void vtkSkinWeightRepresentation::SetSkeletonConnection(vtkAlgorithmOutput* skeleton)
{
  this->Coloring->SetSkeletonConnection(skeleton);
  this->Modified();
}

void vtkSkinWeightRepresentation::SetSkeletonData(vtkDataObject* skeleton)
{
  this->Coloring->SetSkeletonData(skeleton);
  this->Modified();
}

void vtkSkinWeightRepresentation::SetColorMode(int mode)
{
  this->Coloring->SetMode(mode);
  this->Modified();
}

int vtkSkinWeightRepresentation::GetColorMode()
{
  return this->Coloring->GetMode();
}

void vtkSkinWeightRepresentation::SetColorModeToJointWeight()
{
  this->SetColorMode(vtkSkinWeightColoring::JOINT_WEIGHT);
}

void vtkSkinWeightRepresentation::SetColorModeToDominantJoint()
{
  this->SetColorMode(vtkSkinWeightColoring::DOMINANT_JOINT);
}

void vtkSkinWeightRepresentation::SetJointName(const char* name)
{
  this->Coloring->SetJointName(name);
  this->Modified();
}

const char* vtkSkinWeightRepresentation::GetJointName()
{
  return this->Coloring->GetJointName();
}

void vtkSkinWeightRepresentation::SetJointIndex(int index)
{
  this->Coloring->SetJointIndex(index);
  this->Modified();
}

int vtkSkinWeightRepresentation::GetJointIndex()
{
  return this->Coloring->GetJointIndex();
}

void vtkSkinWeightRepresentation::SetScalarBarVisibility(bool visible)
{
  if (this->ScalarBar->GetVisibility() != (visible ? 1 : 0))
  {
    this->ScalarBar->SetVisibility(visible);
    this->Modified();
  }
}

bool vtkSkinWeightRepresentation::GetScalarBarVisibility()
{
  return this->ScalarBar->GetVisibility() != 0;
}

vtkSkinWeightColoring* vtkSkinWeightRepresentation::GetColoring()
{
  return this->Coloring;
}

vtkActor* vtkSkinWeightRepresentation::GetActor()
{
  return this->Actor;
}

vtkScalarBarActor* vtkSkinWeightRepresentation::GetScalarBar()
{
  return this->ScalarBar;
}

void vtkSkinWeightRepresentation::UpdateColors()
{
  if (this->Coloring->GetNumberOfInputConnections(0) == 0)
  {
    return;
  }
  // Update the stage the mapper reads: the time step requested on the mapper's input (by
  // vtkSkeletonAnimationPlayer) is stored in that stage's output information, so this update
  // happens at that time. Updating the colouring filter itself would not see that request.
  this->Surface->Update();
  vtkStringArray* names = nullptr;
  if (this->Coloring->GetNumberOfInputConnections(1) > 0)
  {
    if (auto* skeleton = vtkPolyData::SafeDownCast(this->Coloring->GetInputDataObject(1, 0)))
    {
      names = vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
    }
  }
  const int mode = this->Coloring->GetMode();
  const int joints = this->Coloring->GetNumberOfJoints();
  vtkNew<vtkIdList> dominant;
  if (mode == vtkSkinWeightColoring::DOMINANT_JOINT)
  {
    std::vector<char> seen(static_cast<std::size_t>(std::max(joints, 0)), 0);
    auto collect = [&](vtkDataObject* block)
    {
      auto* ds = vtkDataSet::SafeDownCast(block);
      vtkDataArray* a = ds ? ds->GetPointData()->GetArray("DominantJoint") : nullptr;
      for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
      {
        const int j = static_cast<int>(a->GetComponent(i, 0));
        if (j >= 0 && j < joints)
        {
          seen[static_cast<std::size_t>(j)] = 1;
        }
      }
    };
    vtkDataObject* out = this->Coloring->GetOutputDataObject(0);
    if (auto* composite = vtkCompositeDataSet::SafeDownCast(out))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(composite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        collect(it->GetCurrentDataObject());
      }
    }
    else
    {
      collect(out);
    }
    for (int j = 0; j < joints; ++j)
    {
      if (seen[static_cast<std::size_t>(j)])
      {
        dominant->InsertNextId(j);
      }
    }
  }
  std::string title;
  if (mode == vtkSkinWeightColoring::JOINT_WEIGHT)
  {
    const int joint = this->Coloring->GetResolvedJoint();
    if (names && joint >= 0 && joint < names->GetNumberOfValues())
    {
      title = names->GetValue(joint);
    }
    else
    {
      title = "joint " + std::to_string(joint);
    }
  }
  else
  {
    title = "joint";
  }
  const std::vector<vtkIdType> shown(
    dominant->GetPointer(0), dominant->GetPointer(0) + dominant->GetNumberOfIds());
  if (this->ColorsBuildTime > this->GetMTime() && this->ColorsJointCount == joints &&
    this->ColorsMode == mode && this->ColorsTitle == title && this->ColorsShown == shown)
  {
    return;
  }
  if (mode == vtkSkinWeightColoring::JOINT_WEIGHT)
  {
    vtkSkinWeightColoring::BuildWeightLookupTable(this->Colors);
    this->Mapper->SelectColorArray("Weight");
    this->Mapper->InterpolateScalarsBeforeMappingOn();
    this->ScalarBar->SetNumberOfLabels(3);
    this->ScalarBar->DrawAnnotationsOff();
    // At the right edge with the numbers on its left.
    this->ScalarBar->SetPosition(0.8, 0.08);
    this->ScalarBar->SetTextPositionToPrecedeScalarBar();
    // The top label ("1.0") is centred on the bar's end, half of it above: the title keeps
    // clear of it.
    this->ScalarBar->SetVerticalTitleSeparation(
      this->ScalarBar->GetLabelTextProperty()->GetFontSize());
  }
  else
  {
    // The legend lists the joints that dominate some vertex, not every node of the skeleton.
    vtkSkinWeightColoring::BuildJointLookupTable(this->Colors, joints, names, dominant);
    this->Mapper->SelectColorArray("DominantJoint");
    // VTK maps indexed tables per vertex (no texture lookup), so a triangle between two
    // joints' regions blends their two colours; with per-joint regions that reads well.
    this->ScalarBar->DrawAnnotationsOn();
    // Joint names go right of the swatches: leave them room.
    this->ScalarBar->SetPosition(0.66, 0.08);
    this->ScalarBar->SetTextPositionToSucceedScalarBar();
    this->ScalarBar->SetVerticalTitleSeparation(0);
  }
  this->ScalarBar->SetTitle(title.c_str());
  this->ColorsJointCount = joints;
  this->ColorsMode = mode;
  this->ColorsTitle = title;
  this->ColorsShown = shown;
  this->ColorsBuildTime.Modified();
}

int vtkSkinWeightRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  this->UpdateColors();
  return this->Superclass::RenderOpaqueGeometry(viewport);
}

void vtkSkinWeightRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarBarVisibility: " << this->ScalarBar->GetVisibility() << "\n";
  os << indent << "Coloring:\n";
  this->Coloring->PrintSelf(os, indent.GetNextIndent());
}
