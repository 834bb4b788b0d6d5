// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGLTFMaterialArrays.h"

#include "vtkGLTFMaterial.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSmartPointer.h"

#include <string>

vtkStandardNewMacro(vtkGLTFMaterialArrays);

int vtkGLTFMaterialArrays::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  vtkFieldData* fd = input->GetFieldData();
  if (!fd || !fd->GetArray("MaterialIndex"))
  {
    return 1;
  }
  std::string warning;
  const std::string block = fd->GetAbstractArray("MaterialName")
    ? "material '" + fd->GetAbstractArray("MaterialName")->GetVariantValue(0).ToString() + "'"
    : "the material";
  vtkPointData* pd = output->GetPointData();
  const int set = vtkGLTFMaterial::GetTexCoordSet(input);
  if (set >= 0)
  {
    const std::string name = "TEXCOORD_" + std::to_string(set);
    if (pd->GetArray(name.c_str()))
    {
      pd->SetActiveTCoords(name.c_str());
    }
    else
    {
      warning += block + ": its textures use " + name + ", which the block does not have\n";
    }
  }
  vtkDataArray* normalTexture = fd->GetArray("NormalTexture");
  if (normalTexture && normalTexture->GetNumberOfComponents() == 6 &&
    static_cast<int>(normalTexture->GetComponent(0, 1)) == set && output->GetNumberOfPoints() > 0)
  {
    vtkDataArray* tangents = pd->GetArray("Tangents");
    const vtkIdType n = output->GetNumberOfPoints();
    if (tangents && tangents->GetNumberOfTuples() == n &&
      (tangents->GetNumberOfComponents() == 3 || tangents->GetNumberOfComponents() == 4))
    {
      vtkNew<vtkFloatArray> xyz;
      xyz->SetName(vtkGLTFMaterialArrays::GetTangentsArrayName());
      xyz->SetNumberOfComponents(3);
      xyz->SetNumberOfTuples(n);
      // w is not needed: it is the orientation of the texture coordinates on the surface,
      // which vtkGLTFMaterial::Apply(block, actor) has the fragment shader read.
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          xyz->SetTypedComponent(i, c, static_cast<float>(tangents->GetComponent(i, c)));
        }
      }
      pd->SetTangents(xyz);
    }
    else if (this->GenerateTangents && pd->GetNormals() && pd->GetTCoords() &&
      output->GetNumberOfPolys() > 0)
    {
      vtkNew<vtkPolyDataTangents> generate;
      generate->SetInputData(output);
      generate->ComputePointTangentsOn();
      generate->ComputeCellTangentsOff();
      generate->Update();
      vtkDataArray* made = generate->GetOutput()->GetPointData()->GetTangents();
      if (made && made->GetNumberOfTuples() == n)
      {
        vtkSmartPointer<vtkDataArray> copy =
          vtkSmartPointer<vtkDataArray>::Take(made->NewInstance());
        copy->DeepCopy(made);
        copy->SetName(vtkGLTFMaterialArrays::GetTangentsArrayName());
        pd->SetTangents(copy);
        warning += block + ": a normal texture without TANGENT; tangents generated from the " +
          "normals and " + "TEXCOORD_" + std::to_string(set) + "\n";
      }
    }
    if (!pd->GetTangents())
    {
      warning += block +
        ": its normal texture is not drawn (no TANGENT, and no normals, texture coordinates "
        "and polygons to generate them from)\n";
    }
  }
  if (!warning.empty() && warning != this->LastWarning)
  {
    warning.pop_back();
    vtkWarningMacro(<< warning);
    warning += "\n";
  }
  this->LastWarning = warning;
  return 1;
}

void vtkGLTFMaterialArrays::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GenerateTangents: " << (this->GenerateTangents ? "On" : "Off") << "\n";
}
