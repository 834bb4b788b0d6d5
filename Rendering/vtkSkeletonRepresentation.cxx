// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonRepresentation.h"

#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkinWeightColoring.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAlgorithmOutput.h"
#include "vtkLabeledDataMapper.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkTextProperty.h"

vtkStandardNewMacro(vtkSkeletonRepresentation);

vtkSkeletonRepresentation::vtkSkeletonRepresentation()
{
  // Colour by the glyphs' cell tags through a lookup table: one actor draws bones and joints
  // in different colours, and the same table switches to per-joint colours.
  this->Mapper->SetInputConnection(this->GlyphFilter->GetOutputPort());
  this->Mapper->SetScalarModeToUseCellFieldData();
  this->Mapper->SelectColorArray("SkeletonPart");
  this->Mapper->SetColorModeToMapScalars();
  this->Mapper->SetLookupTable(this->Colors);
  this->Mapper->UseLookupTableScalarRangeOn();
  this->Mapper->ScalarVisibilityOn();
  this->Actor->SetMapper(this->Mapper);
  vtkProperty* property = this->Actor->GetProperty();
  property->SetAmbient(0.15);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.3);
  property->SetSpecularPower(20);

  // Labels come from the glyph filter's second output: the drawn joints only (no label for a
  // hidden node), at the same time step as the glyphs.
  this->LabelMapper->SetInputConnection(this->GlyphFilter->GetOutputPort(1));
  this->LabelMapper->SetLabelModeToLabelFieldData();
  this->LabelMapper->SetFieldDataName("JointName");
  vtkTextProperty* text = this->LabelMapper->GetLabelTextProperty();
  text->SetFontSize(12);
  text->SetColor(1, 1, 1);
  text->ShadowOn();
  text->BoldOff();
  text->ItalicOff();
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
  this->LabelActor->SetMapper(this->LabelMapper);
  this->LabelActor->VisibilityOff();

  this->AddPart(this->Actor);
  this->AddPart(this->LabelActor);
}

vtkSkeletonRepresentation::~vtkSkeletonRepresentation() = default;

void vtkSkeletonRepresentation::SetInputConnection(vtkAlgorithmOutput* skeleton)
{
  this->GlyphFilter->SetInputConnection(skeleton);
  this->Modified();
}

void vtkSkeletonRepresentation::SetInputData(vtkPolyData* skeleton)
{
  this->GlyphFilter->SetInputData(skeleton);
  this->Modified();
}

void vtkSkeletonRepresentation::SetLabelVisibility(bool visible)
{
  if (this->LabelActor->GetVisibility() != (visible ? 1 : 0))
  {
    this->LabelActor->SetVisibility(visible);
    this->Modified();
  }
}

bool vtkSkeletonRepresentation::GetLabelVisibility()
{
  return this->LabelActor->GetVisibility() != 0;
}

vtkSkeletonGlyphFilter* vtkSkeletonRepresentation::GetGlyphFilter()
{
  return this->GlyphFilter;
}

vtkActor* vtkSkeletonRepresentation::GetActor()
{
  return this->Actor;
}

vtkActor2D* vtkSkeletonRepresentation::GetLabelActor()
{
  return this->LabelActor;
}

vtkLabeledDataMapper* vtkSkeletonRepresentation::GetLabelMapper()
{
  return this->LabelMapper;
}

vtkTextProperty* vtkSkeletonRepresentation::GetLabelTextProperty()
{
  return this->LabelMapper->GetLabelTextProperty();
}

void vtkSkeletonRepresentation::UpdateColors()
{
  int joints = 0;
  if (this->ColorMode == COLOR_BY_JOINT && this->GlyphFilter->GetNumberOfInputConnections(0) > 0)
  {
    // Update keeps the time step the mapper asked for (it is stored in the same output
    // information), so this does not move the skeleton to another time.
    this->GlyphFilter->Update();
    if (auto* skeleton = vtkPolyData::SafeDownCast(this->GlyphFilter->GetInputDataObject(0, 0)))
    {
      joints = static_cast<int>(skeleton->GetNumberOfPoints());
    }
  }
  if (this->ColorsBuildTime > this->GetMTime() && this->ColorsJointCount == joints &&
    this->ColorsMode == this->ColorMode)
  {
    return;
  }
  if (this->ColorMode == COLOR_BY_JOINT)
  {
    vtkSkinWeightColoring::BuildJointLookupTable(this->Colors, joints);
    this->Mapper->SelectColorArray("JointId");
  }
  else
  {
    this->Colors->SetIndexedLookup(false);
    this->Colors->SetNumberOfTableValues(2);
    this->Colors->SetTableRange(vtkSkeletonGlyphFilter::BONE, vtkSkeletonGlyphFilter::JOINT);
    this->Colors->SetTableValue(vtkSkeletonGlyphFilter::BONE,
      this->BoneColor[0],
      this->BoneColor[1],
      this->BoneColor[2],
      1.0);
    this->Colors->SetTableValue(vtkSkeletonGlyphFilter::JOINT,
      this->JointColor[0],
      this->JointColor[1],
      this->JointColor[2],
      1.0);
    this->Mapper->SelectColorArray("SkeletonPart");
  }
  this->ColorsJointCount = joints;
  this->ColorsMode = this->ColorMode;
  this->ColorsBuildTime.Modified();
}

int vtkSkeletonRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  this->UpdateColors();
  return this->Superclass::RenderOpaqueGeometry(viewport);
}

void vtkSkeletonRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "ColorMode: " << (this->ColorMode == COLOR_BY_JOINT ? "COLOR_BY_JOINT" : "SOLID_COLORS")
     << "\n";
  os << indent << "BoneColor: " << this->BoneColor[0] << " " << this->BoneColor[1] << " "
     << this->BoneColor[2] << "\n";
  os << indent << "JointColor: " << this->JointColor[0] << " " << this->JointColor[1] << " "
     << this->JointColor[2] << "\n";
  os << indent << "LabelVisibility: " << this->LabelActor->GetVisibility() << "\n";
  os << indent << "GlyphFilter:\n";
  this->GlyphFilter->PrintSelf(os, indent.GetNextIndent());
}
