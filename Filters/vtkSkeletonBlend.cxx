// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonBlend.h"

#include "ArmatureSkeletonIO.h"
#include "ArmatureTimeIO.h"
#include "BlendingJob.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSkeletonBlend);

namespace
{
struct MaskEdit
{
  std::string Joint;
  double Value = 1.0;
  bool Descendants = false;
};

struct LayerSettings
{
  double Weight = 1.0;
  std::vector<std::pair<double, double>> Keys; // (time, weight), increasing time
  int Mode = vtkSkeletonBlend::NORMAL;
  std::vector<MaskEdit> Masks;

  double WeightAt(double t) const
  {
    if (this->Keys.empty())
    {
      return this->Weight;
    }
    if (t <= this->Keys.front().first)
    {
      return this->Keys.front().second;
    }
    if (t >= this->Keys.back().first)
    {
      return this->Keys.back().second;
    }
    const auto next = std::upper_bound(this->Keys.begin(),
      this->Keys.end(),
      t,
      [](double v, const std::pair<double, double>& k) { return v < k.first; });
    const auto prev = next - 1;
    const double u = (t - prev->first) / (next->first - prev->first);
    return prev->second + u * (next->second - prev->second);
  }
};

// One input's data, decomposed for the job.
struct LayerData
{
  armature::Skeleton Skeleton;
  std::vector<armature::JointTransform> Pose, Rest;
  std::vector<double> Mask;
};

bool Decompose(const std::vector<armature::Mat4>& in,
  std::vector<armature::JointTransform>& out,
  std::size_t& badJoint)
{
  out.resize(in.size());
  for (std::size_t j = 0; j < in.size(); ++j)
  {
    if (!armature::FromMatrix(in[j], out[j]))
    {
      badJoint = j;
      return false;
    }
  }
  return true;
}
} // namespace

struct vtkSkeletonBlend::vtkInternals
{
  std::vector<LayerSettings> Layers;
  // RequestData's buffers, kept across executions (time steps) so that a blend of skeletons
  // of the same size allocates nothing after the first.
  std::vector<LayerData> Data;
  std::vector<armature::BlendLayer> Views;
  std::vector<armature::JointTransform> Blended;
  std::vector<char> Under;

  LayerSettings& At(int layer)
  {
    if (static_cast<std::size_t>(layer) >= this->Layers.size())
    {
      this->Layers.resize(static_cast<std::size_t>(layer) + 1);
    }
    return this->Layers[static_cast<std::size_t>(layer)];
  }
  const LayerSettings* Find(int layer) const
  {
    return layer >= 0 && static_cast<std::size_t>(layer) < this->Layers.size()
      ? &this->Layers[static_cast<std::size_t>(layer)]
      : nullptr;
  }
};

vtkSkeletonBlend::vtkSkeletonBlend()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkSkeletonBlend::~vtkSkeletonBlend() = default;

int vtkSkeletonBlend::GetNumberOfLayers()
{
  return this->GetNumberOfInputConnections(0);
}

void vtkSkeletonBlend::SetLayerWeight(int layer, double weight)
{
  if (layer < 0)
  {
    vtkErrorMacro("SetLayerWeight: layer index " << std::to_string(layer) << " is negative");
    return;
  }
  if (!std::isfinite(weight) || weight < 0.0)
  {
    vtkErrorMacro("SetLayerWeight: layer " << layer << " weight " << weight
                                           << " is not allowed (weights are finite and >= 0)");
    return;
  }
  LayerSettings& s = this->Internals->At(layer);
  if (s.Weight != weight)
  {
    s.Weight = weight;
    this->Modified();
  }
}

double vtkSkeletonBlend::GetLayerWeight(int layer) const
{
  const LayerSettings* s = this->Internals->Find(layer);
  return s ? s->Weight : 1.0;
}

void vtkSkeletonBlend::AddLayerWeightKey(int layer, double time, double weight)
{
  if (layer < 0)
  {
    vtkErrorMacro("AddLayerWeightKey: layer index " << std::to_string(layer) << " is negative");
    return;
  }
  if (!std::isfinite(time) || !std::isfinite(weight) || weight < 0.0)
  {
    vtkErrorMacro("AddLayerWeightKey: layer " << layer << " key (t = " << time << ", weight "
                                              << weight
                                              << ") is not allowed (finite time, weight >= 0)");
    return;
  }
  auto& keys = this->Internals->At(layer).Keys;
  auto at = std::lower_bound(keys.begin(),
    keys.end(),
    time,
    [](const std::pair<double, double>& k, double v) { return k.first < v; });
  if (at != keys.end() && at->first == time)
  {
    at->second = weight;
  }
  else
  {
    keys.insert(at, { time, weight });
  }
  this->Modified();
}

void vtkSkeletonBlend::RemoveAllLayerWeightKeys(int layer)
{
  if (layer >= 0 && static_cast<std::size_t>(layer) < this->Internals->Layers.size() &&
    !this->Internals->Layers[static_cast<std::size_t>(layer)].Keys.empty())
  {
    this->Internals->Layers[static_cast<std::size_t>(layer)].Keys.clear();
    this->Modified();
  }
}

void vtkSkeletonBlend::RemoveAllLayerWeightKeys()
{
  for (std::size_t i = 0; i < this->Internals->Layers.size(); ++i)
  {
    this->RemoveAllLayerWeightKeys(static_cast<int>(i));
  }
}

int vtkSkeletonBlend::GetNumberOfLayerWeightKeys(int layer) const
{
  const LayerSettings* s = this->Internals->Find(layer);
  return s ? static_cast<int>(s->Keys.size()) : 0;
}

double vtkSkeletonBlend::GetLayerWeightAtTime(int layer, double time) const
{
  const LayerSettings* s = this->Internals->Find(layer);
  return s ? s->WeightAt(time) : 1.0;
}

void vtkSkeletonBlend::SetLayerMode(int layer, int mode)
{
  if (layer < 0 || (mode != NORMAL && mode != ADDITIVE))
  {
    vtkErrorMacro("SetLayerMode: layer " << std::to_string(layer) << ", mode " << mode
                                         << ": the layer must be >= 0 and the mode NORMAL (0) "
                                            "or ADDITIVE (1)");
    return;
  }
  LayerSettings& s = this->Internals->At(layer);
  if (s.Mode != mode)
  {
    s.Mode = mode;
    this->Modified();
  }
}

int vtkSkeletonBlend::GetLayerMode(int layer) const
{
  const LayerSettings* s = this->Internals->Find(layer);
  return s ? s->Mode : NORMAL;
}

void vtkSkeletonBlend::SetLayerMask(int layer,
  const char* joint,
  double value,
  bool includeDescendants)
{
  if (layer < 0 || !joint || !*joint || !(value >= 0.0 && value <= 1.0))
  {
    vtkErrorMacro("SetLayerMask: layer " << std::to_string(layer) << ", joint '"
                                         << (joint ? joint : "(null)") << "', value " << value
                                         << ": needs a layer >= 0, a joint name and a value "
                                            "in [0, 1]");
    return;
  }
  this->Internals->At(layer).Masks.push_back({ joint, value, includeDescendants });
  this->Modified();
}

void vtkSkeletonBlend::RemoveAllLayerMasks(int layer)
{
  if (layer >= 0 && static_cast<std::size_t>(layer) < this->Internals->Layers.size() &&
    !this->Internals->Layers[static_cast<std::size_t>(layer)].Masks.empty())
  {
    this->Internals->Layers[static_cast<std::size_t>(layer)].Masks.clear();
    this->Modified();
  }
}

void vtkSkeletonBlend::RemoveAllLayerMasks()
{
  for (std::size_t i = 0; i < this->Internals->Layers.size(); ++i)
  {
    this->RemoveAllLayerMasks(static_cast<int>(i));
  }
}

int vtkSkeletonBlend::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkSkeletonBlend::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  std::vector<vtkInformation*> inputs;
  inputs.reserve(static_cast<std::size_t>(inputVector[0]->GetNumberOfInformationObjects()));
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    inputs.push_back(inputVector[0]->GetInformationObject(i));
  }
  std::vector<double> keyTimes;
  const int layers = inputVector[0]->GetNumberOfInformationObjects();
  for (int i = 0; i < layers; ++i)
  {
    if (const LayerSettings* s = this->Internals->Find(i))
    {
      for (const auto& k : s->Keys)
      {
        keyTimes.push_back(k.first);
      }
    }
  }
  armature::vtk::PublishTimeUnion(inputs, keyTimes, outputVector->GetInformationObject(0));
  return 1;
}

int vtkSkeletonBlend::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // Every layer at the output's time: a time filter in front of one shifts that layer alone.
  armature::vtk::RequestWholeAtTime(outputVector->GetInformationObject(0), inputVector, 1);
  return 1;
}

int vtkSkeletonBlend::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  const int count = inputVector[0]->GetNumberOfInformationObjects();
  if (count == 0)
  {
    vtkErrorMacro("no input skeleton: add one per layer with AddInputConnection");
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const double time =
    outInfo->Has(SDDP::UPDATE_TIME_STEP()) ? outInfo->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;

  std::vector<LayerData>& data = this->Internals->Data;
  std::vector<armature::BlendLayer>& layers = this->Internals->Views;
  data.resize(static_cast<std::size_t>(count));
  layers.assign(static_cast<std::size_t>(count), armature::BlendLayer());
  vtkPolyData* first = nullptr;
  for (int i = 0; i < count; ++i)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], i);
    LayerData& d = data[static_cast<std::size_t>(i)];
    if (!input)
    {
      vtkErrorMacro("layer " << i << " is not a vtkPolyData");
      return 0;
    }
    const std::string error = armature::vtk::ReadSkeleton(input, d.Skeleton);
    if (!error.empty())
    {
      vtkErrorMacro("layer " << i << ": invalid skeleton: " << error);
      return 0;
    }
    const armature::Skeleton& sk = d.Skeleton;
    if (i == 0)
    {
      first = input;
    }
    else
    {
      const armature::Skeleton& s0 = data[0].Skeleton;
      if (sk.size() != s0.size())
      {
        vtkErrorMacro("layer " << i << " has " << sk.size() << " joints, layer 0 has " << s0.size()
                               << " (layers blend joints by index)");
        return 0;
      }
      for (std::size_t j = 0; j < sk.size(); ++j)
      {
        if (sk.Names[j] != s0.Names[j])
        {
          vtkErrorMacro("layer " << i << "'s joint " << j << " is '" << sk.Names[j]
                                 << "', layer 0's is '" << s0.Names[j]
                                 << "' (layers blend joints by index)");
          return 0;
        }
      }
    }
    const LayerSettings defaults;
    const LayerSettings* settings = this->Internals->Find(i);
    if (!settings)
    {
      settings = &defaults;
    }
    std::size_t bad = 0;
    if (!Decompose(sk.PoseLocal, d.Pose, bad))
    {
      vtkErrorMacro("layer " << i << ": PoseLocal of joint " << bad << " ('" << sk.Names[bad]
                             << "') has shear or is singular: it cannot be split into T R S");
      return 0;
    }
    const bool additive = settings->Mode == ADDITIVE;
    if ((additive || i == 0) && !Decompose(sk.RestLocal, d.Rest, bad))
    {
      vtkErrorMacro("layer " << i << ": RestLocal of joint " << bad << " ('" << sk.Names[bad]
                             << "') has shear or is singular: it cannot be split into T R S");
      return 0;
    }
    // The mask: BlendMask, then the SetLayerMask edits in call order.
    vtkDataArray* maskArray = input->GetPointData()->GetArray("BlendMask");
    d.Mask.clear();
    if (maskArray || !settings->Masks.empty())
    {
      d.Mask.assign(sk.size(), 1.0);
    }
    if (maskArray)
    {
      if (maskArray->GetNumberOfComponents() != 1 ||
        maskArray->GetNumberOfTuples() != static_cast<vtkIdType>(sk.size()))
      {
        vtkErrorMacro("layer " << i << ": BlendMask has " << maskArray->GetNumberOfTuples()
                               << " tuples of " << maskArray->GetNumberOfComponents()
                               << " components; it needs 1 value per joint (" << sk.size() << ")");
        return 0;
      }
      for (std::size_t j = 0; j < sk.size(); ++j)
      {
        const double m = maskArray->GetComponent(static_cast<vtkIdType>(j), 0);
        if (!(m >= 0.0 && m <= 1.0))
        {
          vtkErrorMacro("layer " << i << ": BlendMask of joint " << j << " ('" << sk.Names[j]
                                 << "') is " << m << " (mask values are in [0, 1])");
          return 0;
        }
        d.Mask[j] = m;
      }
    }
    for (const MaskEdit& edit : settings->Masks)
    {
      const int joint = sk.Find(edit.Joint);
      if (joint < 0)
      {
        vtkErrorMacro("layer " << i << ": SetLayerMask names the joint '" << edit.Joint
                               << "', which the skeleton does not have");
        return 0;
      }
      d.Mask[static_cast<std::size_t>(joint)] = edit.Value;
      if (edit.Descendants)
      {
        // Order lists parents before children: one pass marks every descendant.
        std::vector<char>& under = this->Internals->Under;
        under.assign(sk.size(), 0);
        under[static_cast<std::size_t>(joint)] = 1;
        for (int k : sk.Order)
        {
          const int p = sk.Parents[static_cast<std::size_t>(k)];
          if (p >= 0 && under[static_cast<std::size_t>(p)])
          {
            under[static_cast<std::size_t>(k)] = 1;
            d.Mask[static_cast<std::size_t>(k)] = edit.Value;
          }
        }
      }
    }
    armature::BlendLayer& layer = layers[static_cast<std::size_t>(i)];
    layer.Pose = d.Pose;
    if (additive)
    {
      layer.Rest = d.Rest;
    }
    layer.Mask = d.Mask;
    layer.Weight = settings->WeightAt(time);
    layer.Additive = additive;
  }

  std::vector<armature::JointTransform>& blended = this->Internals->Blended;
  blended.resize(data[0].Skeleton.size());
  armature::BlendingJob job;
  job.Layers = layers;
  job.Rest = data[0].Rest;
  job.Output = blended;
  const std::string error = job.Validate();
  if (!error.empty() || !job.Run())
  {
    vtkErrorMacro("cannot blend: " << error);
    return 0;
  }
  armature::Skeleton& result = data[0].Skeleton;
  for (std::size_t j = 0; j < blended.size(); ++j)
  {
    result.PoseLocal[j] = armature::ToMatrix(blended[j]);
  }
  const std::string poseError = result.UpdatePose();
  if (!poseError.empty())
  {
    vtkErrorMacro("the blended pose is invalid: " << poseError);
    return 0;
  }
  output->ShallowCopy(first);
  armature::vtk::WriteSkeleton(result, output);
  armature::vtk::RemoveClips(output->GetFieldData());
  if (vtkDataArray* mask = output->GetPointData()->GetArray("BlendMask"))
  {
    output->GetPointData()->RemoveArray(mask->GetName());
  }
  return 1;
}

void vtkSkeletonBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const auto& layers = this->Internals->Layers;
  os << indent << "Layer settings: " << layers.size() << "\n";
  for (std::size_t i = 0; i < layers.size(); ++i)
  {
    const LayerSettings& s = layers[i];
    os << indent.GetNextIndent() << "Layer " << i << ": "
       << (s.Mode == ADDITIVE ? "additive" : "normal") << ", weight " << s.Weight << ", "
       << s.Keys.size() << " weight keys, " << s.Masks.size() << " mask edits\n";
  }
}
