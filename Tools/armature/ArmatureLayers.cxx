// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureLayers.h"

#include "ArmatureCommands.h"

#include "vtkSkeletonBlend.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cctype>
#include <cmath>
#include <locale>
#include <sstream>

namespace armature
{
namespace cli
{

namespace
{
/// A finite number, the whole text (C locale).
bool ParseNumber(const std::string& text, double& value)
{
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  double v = 0;
  is >> v;
  if (text.empty() || !is || !is.eof() || !std::isfinite(v))
  {
    return false;
  }
  value = v;
  return true;
}

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts(1);
  for (const char c : text)
  {
    if (c == ':')
    {
      parts.emplace_back();
    }
    else
    {
      parts.back() += c;
    }
  }
  return parts;
}
} // namespace

std::string ParseLayers(const Arguments& args, std::vector<LayerSpec>& layers)
{
  layers.clear();
  for (const auto& option : args.Sequence)
  {
    const std::vector<std::string> parts = Split(option.second);
    if (option.first == "--layer")
    {
      LayerSpec layer;
      layer.Clip = parts[0];
      if (parts.size() > 3 || layer.Clip.empty())
      {
        return "--layer expects CLIP[:WEIGHT[:additive]], got '" + option.second + "'";
      }
      if (parts.size() > 1 && (!ParseNumber(parts[1], layer.Weight) || layer.Weight < 0))
      {
        return "--layer '" + option.second + "': the weight must be a finite number >= 0, got '" +
          parts[1] + "'";
      }
      if (parts.size() > 2)
      {
        if (parts[2] != "additive" && parts[2] != "normal")
        {
          return "--layer '" + option.second + "': the mode must be additive or normal, got '" +
            parts[2] + "'";
        }
        layer.Additive = parts[2] == "additive";
      }
      layers.push_back(layer);
    }
    else if (option.first == "--mask")
    {
      if (layers.empty())
      {
        return "--mask '" + option.second +
          "' applies to the --layer before it: give a --layer first";
      }
      double value = 1.0;
      if (parts.size() > 2 || parts[0].empty() ||
        (parts.size() == 2 && (!ParseNumber(parts[1], value) || value < 0 || value > 1)))
      {
        return "--mask expects JOINT[:VALUE] with VALUE in [0, 1], got '" + option.second + "'";
      }
      layers.back().Masks.emplace_back(parts[0], value);
    }
  }
  return std::string();
}

int FindLayerClip(const std::string& text,
  const std::vector<std::string>& names,
  const std::string& file,
  std::string& error)
{
  const bool digits =
    !text.empty() && text.find_first_not_of("0123456789") == std::string::npos && text.size() <= 9;
  if (digits)
  {
    const int k = std::stoi(text);
    if (k < static_cast<int>(names.size()))
    {
      return k;
    }
    error = "--layer " + text + ": " + file + " has " + std::to_string(names.size()) + " clip(s)";
    return -1;
  }
  for (std::size_t k = 0; k < names.size(); ++k)
  {
    if (names[k] == text)
    {
      return static_cast<int>(k);
    }
  }
  error = "--layer '" + text + "': " + file + " has no clip named '" + text + "'";
  if (!names.empty())
  {
    error += " (its clips:";
    for (std::size_t k = 0; k < names.size(); ++k)
    {
      error += (k ? ", " : " ") + names[k];
    }
    error += ")";
  }
  return -1;
}

vtkSmartPointer<vtkSkeletonBlend> BlendLayers(const std::vector<LayerSpec>& layers,
  const std::vector<vtkAlgorithm*>& sources,
  int port,
  const std::string& file,
  std::string& error)
{
  auto blend = vtkSmartPointer<vtkSkeletonBlend>::New();
  for (std::size_t i = 0; i < layers.size(); ++i)
  {
    blend->AddInputConnection(sources[i]->GetOutputPort(port));
  }
  bool masked = false;
  for (const LayerSpec& layer : layers)
  {
    masked = masked || !layer.Masks.empty();
  }
  // The joints (names and roots) for the masks, from the first layer's skeleton.
  std::vector<std::string> names;
  std::vector<std::string> roots;
  if (masked)
  {
    sources[0]->Update(port);
    auto* skeleton = vtkPolyData::SafeDownCast(sources[0]->GetOutputDataObject(port));
    auto* jointNames = skeleton
      ? vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"))
      : nullptr;
    vtkDataArray* parents = skeleton ? skeleton->GetPointData()->GetArray("JointParent") : nullptr;
    if (!jointNames || !parents || parents->GetNumberOfTuples() != jointNames->GetNumberOfValues())
    {
      error = "cannot read the joints of " + file + " for --mask";
      return nullptr;
    }
    for (vtkIdType j = 0; j < jointNames->GetNumberOfValues(); ++j)
    {
      names.push_back(jointNames->GetValue(j));
      if (parents->GetComponent(j, 0) < 0)
      {
        roots.push_back(names.back());
      }
    }
  }
  for (std::size_t i = 0; i < layers.size(); ++i)
  {
    const LayerSpec& layer = layers[i];
    const int l = static_cast<int>(i);
    blend->SetLayerWeight(l, layer.Weight);
    if (layer.Additive)
    {
      blend->SetLayerModeToAdditive(l);
    }
    if (layer.Masks.empty())
    {
      continue;
    }
    for (const std::string& root : roots)
    {
      blend->SetLayerMask(l, root.c_str(), 0.0, true);
    }
    for (const auto& mask : layer.Masks)
    {
      bool known = false;
      for (const std::string& name : names)
      {
        known = known || name == mask.first;
      }
      if (!known)
      {
        error = "--mask '" + mask.first + "': " + file + " has no joint named '" + mask.first + "'";
        return nullptr;
      }
      blend->SetLayerMask(l, mask.first.c_str(), mask.second, true);
    }
  }
  return blend;
}

} // namespace cli
} // namespace armature
