// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinWeightColoring.h"

#include "ArmatureInfluenceIO.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSkinWeightColoring);

vtkSkinWeightColoring::vtkSkinWeightColoring()
{
  this->SetNumberOfInputPorts(2);
}

vtkSkinWeightColoring::~vtkSkinWeightColoring()
{
  this->SetJointName(nullptr);
}

void vtkSkinWeightColoring::SetSkeletonConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSkinWeightColoring::SetSkeletonData(vtkDataObject* skeleton)
{
  this->SetInputData(1, skeleton);
}

int vtkSkinWeightColoring::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkSkinWeightColoring::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  vtkPolyData* skeleton = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1])
    : nullptr;
  this->ResolvedJoint = -1;
  this->NumberOfJoints = 0;
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkPointData* pd = input->GetPointData();

  armature::vtk::InfluenceArrays read;
  const std::string readError = armature::vtk::ReadInfluenceSets(pd, n, read);
  if (!readError.empty())
  {
    vtkErrorMacro(<< readError);
    return 0;
  }
  std::vector<std::pair<vtkDataArray*, vtkDataArray*>> sets;
  for (std::size_t s = 0; s < read.Sets.size(); ++s)
  {
    sets.emplace_back(read.Joints[s], read.Weights[s]);
  }

  // Count the joints: the skeleton's, else the largest index used.
  int maxJoint = -1;
  for (const auto& set : sets)
  {
    for (int c = 0; c < set.first->GetNumberOfComponents(); ++c)
    {
      double range[2];
      set.first->GetRange(range, c);
      maxJoint = std::max(maxJoint, static_cast<int>(range[1]));
    }
  }
  this->NumberOfJoints = skeleton ? static_cast<int>(skeleton->GetNumberOfPoints()) : maxJoint + 1;

  int chosen = -1;
  if (this->Mode == JOINT_WEIGHT)
  {
    if (this->JointIndex >= 0)
    {
      chosen = this->JointIndex;
      if (skeleton && chosen >= this->NumberOfJoints)
      {
        vtkErrorMacro(<< "joint " << chosen << " is out of range: the skeleton has "
                      << this->NumberOfJoints << " joints");
        return 0;
      }
    }
    else if (this->JointName && *this->JointName)
    {
      auto* names = skeleton
        ? vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"))
        : nullptr;
      if (!names)
      {
        vtkErrorMacro(<< "joint '" << this->JointName
                      << "' is given by name but no skeleton with a JointName array is connected");
        return 0;
      }
      const vtkIdType found = names->LookupValue(this->JointName);
      if (found < 0)
      {
        vtkErrorMacro(<< "the skeleton has no joint named '" << this->JointName << "'");
        return 0;
      }
      chosen = static_cast<int>(found);
    }
    else
    {
      vtkErrorMacro(<< "no joint chosen: set JointIndex or JointName");
      return 0;
    }
    this->ResolvedJoint = chosen;
  }

  vtkSmartPointer<vtkDataArray> result;
  vtkFloatArray* weightOut = nullptr;
  vtkIntArray* dominantOut = nullptr;
  if (this->Mode == JOINT_WEIGHT)
  {
    result = vtkSmartPointer<vtkFloatArray>::New();
    result->SetName("Weight");
    weightOut = vtkFloatArray::SafeDownCast(result);
  }
  else
  {
    result = vtkSmartPointer<vtkIntArray>::New();
    result->SetName("DominantJoint");
    dominantOut = vtkIntArray::SafeDownCast(result);
  }
  result->SetNumberOfTuples(n);

  // Per vertex: sum the weights per joint (a joint may fill several slots), then read off.
  std::vector<std::pair<int, double>> perJoint;
  std::vector<double> jt, wt;
  for (vtkIdType v = 0; v < n; ++v)
  {
    perJoint.clear();
    double total = 0;
    for (const auto& set : sets)
    {
      const int k = set.first->GetNumberOfComponents();
      jt.resize(k);
      wt.resize(k);
      set.first->GetTuple(v, jt.data());
      set.second->GetTuple(v, wt.data());
      for (int c = 0; c < k; ++c)
      {
        const double w = wt[c];
        if (!(w >= 0) || !std::isfinite(w))
        {
          vtkErrorMacro(<< "vertex " << v << " has weight " << w << " in WEIGHTS_"
                        << (&set - sets.data()) << ", expected a finite value >= 0");
          return 0;
        }
        if (w == 0)
        {
          continue;
        }
        const int j = static_cast<int>(jt[c]);
        total += w;
        bool merged = false;
        for (auto& entry : perJoint)
        {
          if (entry.first == j)
          {
            entry.second += w;
            merged = true;
          }
        }
        if (!merged)
        {
          perJoint.emplace_back(j, w);
        }
      }
    }
    if (weightOut)
    {
      double w = 0;
      for (const auto& entry : perJoint)
      {
        if (entry.first == chosen)
        {
          w = entry.second;
        }
      }
      if (this->NormalizeWeights && total > 0)
      {
        w /= total;
      }
      weightOut->SetValue(v, static_cast<float>(w));
    }
    else
    {
      int best = -1;
      double bestWeight = 0;
      for (const auto& entry : perJoint)
      {
        // Ties go to the lower joint index so the picture does not depend on slot order.
        if (entry.second > bestWeight || (entry.second == bestWeight && entry.first < best))
        {
          best = entry.first;
          bestWeight = entry.second;
        }
      }
      dominantOut->SetValue(v, best);
    }
    if (v % 4096 == 0)
    {
      this->UpdateProgress(static_cast<double>(v) / static_cast<double>(n));
      if (this->GetAbortExecute())
      {
        break;
      }
    }
  }
  output->GetPointData()->AddArray(result);
  output->GetPointData()->SetActiveScalars(result->GetName());
  return 1;
}

void vtkSkinWeightColoring::BuildWeightLookupTable(vtkLookupTable* table)
{
  if (!table)
  {
    return;
  }
  table->SetIndexedLookup(false);
  table->SetNumberOfTableValues(256);
  table->SetTableRange(0.0, 1.0);
  table->SetHueRange(2.0 / 3.0, 0.0);
  table->SetSaturationRange(1.0, 1.0);
  table->SetValueRange(1.0, 1.0);
  table->SetAlphaRange(1.0, 1.0);
  table->ForceBuild();
}

void vtkSkinWeightColoring::GetJointColor(int joint, double rgb[3])
{
  // Kelly's colours of maximum contrast (without white, black and the grey that marks "no
  // weight"), in his order, which keeps consecutive joints far apart.
  static const unsigned int palette[] = { 0xF3C300,
    0x875692,
    0xF38400,
    0xA1CAF1,
    0xBE0032,
    0xC2B280,
    0x008856,
    0xE68FAC,
    0x0067A5,
    0xF99379,
    0x604E97,
    0xF6A600,
    0xB3446C,
    0xDCD300,
    0x882D17,
    0x8DB600,
    0x654522,
    0xE25822,
    0x2B3D26,
    0x40E0D0 };
  const int count = static_cast<int>(sizeof(palette) / sizeof(palette[0]));
  if (joint >= 0 && joint < count)
  {
    rgb[0] = ((palette[joint] >> 16) & 0xff) / 255.0;
    rgb[1] = ((palette[joint] >> 8) & 0xff) / 255.0;
    rgb[2] = (palette[joint] & 0xff) / 255.0;
    return;
  }
  if (joint < 0)
  {
    rgb[0] = rgb[1] = rgb[2] = 0.5;
    return;
  }
  // Beyond the palette: hues a golden angle apart, alternating value for more separation.
  const double hue = std::fmod(0.1 + 0.618033988749895 * (joint - count), 1.0);
  const double value = (joint % 2) ? 0.75 : 0.95;
  vtkMath::HSVToRGB(hue, 0.75, value, rgb, rgb + 1, rgb + 2);
}

void vtkSkinWeightColoring::BuildJointLookupTable(vtkLookupTable* table,
  int numberOfJoints,
  vtkStringArray* jointNames,
  vtkIdList* shownJoints)
{
  if (!table)
  {
    return;
  }
  std::vector<int> joints;
  if (shownJoints)
  {
    for (vtkIdType i = 0; i < shownJoints->GetNumberOfIds(); ++i)
    {
      const vtkIdType j = shownJoints->GetId(i);
      if (j >= 0 && j < numberOfJoints)
      {
        joints.push_back(static_cast<int>(j));
      }
    }
    std::sort(joints.begin(), joints.end());
    joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
  }
  else
  {
    for (int j = 0; j < numberOfJoints; ++j)
    {
      joints.push_back(j);
    }
  }
  if (joints.empty())
  {
    joints.push_back(0); // a table needs one entry
  }
  const int n = static_cast<int>(joints.size());
  table->ResetAnnotations();
  table->SetIndexedLookup(true);
  table->SetNumberOfTableValues(n);
  table->SetTableRange(joints.front(), joints.back());
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  for (int k = 0; k < n; ++k)
  {
    const int j = joints[k];
    double rgb[3];
    vtkSkinWeightColoring::GetJointColor(j, rgb);
    // With indexed lookup, the k-th annotated value takes the k-th table colour.
    table->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
    const std::string label = (jointNames && j < jointNames->GetNumberOfValues())
      ? jointNames->GetValue(j)
      : "joint " + std::to_string(j);
    table->SetAnnotation(vtkVariant(j), label);
  }
  table->BuildSpecialColors();
}

void vtkSkinWeightColoring::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == DOMINANT_JOINT ? "DOMINANT_JOINT" : "JOINT_WEIGHT")
     << "\n";
  os << indent << "JointIndex: " << this->JointIndex << "\n";
  os << indent << "JointName: " << (this->JointName ? this->JointName : "(none)") << "\n";
  os << indent << "NormalizeWeights: " << this->NormalizeWeights << "\n";
  os << indent << "NumberOfJoints: " << this->NumberOfJoints << "\n";
  os << indent << "ResolvedJoint: " << this->ResolvedJoint << "\n";
}
