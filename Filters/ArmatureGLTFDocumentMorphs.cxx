// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "ArmatureGLTFAccessor.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// The point array a target attribute becomes, or null for attributes other than POSITION,
/// NORMAL and TANGENT (glTF defines morphing for those three only).
const char* DeltaArrayPrefix(const std::string& attribute)
{
  if (attribute == "POSITION")
  {
    return "MorphPosition_";
  }
  if (attribute == "NORMAL")
  {
    return "MorphNormal_";
  }
  if (attribute == "TANGENT")
  {
    return "MorphTangent_";
  }
  return nullptr;
}

} // namespace

std::string BuildMorphTargets(const vtkGLTFDocumentLoader::Model& model,
  int nodeIndex,
  std::size_t primitive,
  const std::string& label,
  const Mat4& bindFrame,
  vtkPolyData* pd,
  PrimitiveInfo& info,
  Document& doc)
{
  const bool moved = bindFrame != Mat4(1.0);
  const glm::dmat3 linear(bindFrame);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  const Loader::Node& node = model.Nodes[static_cast<std::size_t>(nodeIndex)];
  const Loader::Mesh& mesh = model.Meshes[static_cast<std::size_t>(node.Mesh)];
  const Loader::Primitive& prim = mesh.Primitives[primitive];
  const std::size_t targets = prim.Targets.size();
  info.MorphTargets = static_cast<int>(targets);
  // glTF: every primitive of a mesh has the same number of targets (the mesh's weights are
  // shared by all of them).
  const std::size_t first = mesh.Primitives.front().Targets.size();
  if (targets != first)
  {
    return label + " has " + std::to_string(targets) + " morph targets but primitive 0 has " +
      std::to_string(first) + " (every primitive of a mesh needs the same number)";
  }
  if (targets == 0)
  {
    return std::string();
  }
  const std::size_t nv = static_cast<std::size_t>(pd->GetNumberOfPoints());
  for (std::size_t k = 0; k < targets; ++k)
  {
    for (const auto& a : prim.Targets[k].AttributeIndices)
    {
      const char* prefix = DeltaArrayPrefix(a.first);
      if (!prefix)
      {
        continue;
      }
      const std::string what = label + " morph target " + std::to_string(k) + " " + a.first;
      // ReadAccessor decodes sparse accessors itself (VTK 9.1's own extraction does not).
      AccessorValues v;
      const std::string e = ReadAccessor(model, a.second, v);
      if (!e.empty())
      {
        return what + ": " + e;
      }
      if (v.Type != Loader::AccessorType::VEC3)
      {
        return what + " must be VEC3, not " + TypeName(v.Type);
      }
      if (v.IsInteger())
      {
        // As for the primitive's own POSITION/NORMAL/TANGENT: floats only.
        return what + " must have FLOAT components, not " + ComponentTypeName(v.ComponentType) +
          (v.Normalized ? " normalized" : "") +
          " (quantized attributes, KHR_mesh_quantization, are not supported)";
      }
      if (v.Count != nv)
      {
        return what + " has " + std::to_string(v.Count) + " elements but the primitive has " +
          std::to_string(nv) + " vertices";
      }
      vtkNew<vtkFloatArray> deltas;
      deltas->SetName((prefix + std::to_string(k)).c_str());
      deltas->SetNumberOfComponents(3);
      deltas->SetNumberOfTuples(static_cast<vtkIdType>(nv));
      float* out = deltas->GetPointer(0);
      const bool position = a.first == "POSITION";
      const glm::dmat3& m = a.first == "NORMAL" ? normalMatrix : linear;
      vtkDataArray* base = position ? nullptr
        : a.first == "NORMAL"       ? pd->GetPointData()->GetNormals()
                                    : pd->GetPointData()->GetArray("Tangents");
      for (std::size_t i = 0; i < nv; ++i)
      {
        glm::dvec3 d(v.Values[3 * i], v.Values[3 * i + 1], v.Values[3 * i + 2]);
        if (moved)
        {
          d = m * d;
          if (base && base->GetNumberOfTuples() == static_cast<vtkIdType>(nv))
          {
            const vtkIdType t = static_cast<vtkIdType>(i);
            const double length = glm::length(m *
              glm::dvec3(
                base->GetComponent(t, 0), base->GetComponent(t, 1), base->GetComponent(t, 2)));
            d = length > 0 ? d / length : d;
          }
        }
        for (int c = 0; c < 3; ++c)
        {
          out[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(d[c]);
          if (!std::isfinite(out[3 * i + static_cast<std::size_t>(c)]))
          {
            return what + " of vertex " + std::to_string(i) + " is NaN or infinite";
          }
        }
      }
      pd->GetPointData()->AddArray(deltas);
    }
  }

  // Default weights: the node's, else the mesh's, else 0.
  const bool fromNode = !node.InitialWeights.empty();
  const std::vector<float>& given = fromNode ? node.InitialWeights : mesh.Weights;
  if (!given.empty() && given.size() != targets)
  {
    return (fromNode ? NodeLabel(model, nodeIndex)
                     : "mesh " + std::to_string(node.Mesh) + Quoted(mesh.Name)) +
      " has " + std::to_string(given.size()) + " weights for " + std::to_string(targets) +
      " morph targets";
  }
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("MorphWeights");
  weights->SetNumberOfTuples(static_cast<vtkIdType>(targets));
  for (std::size_t k = 0; k < targets; ++k)
  {
    const double w = given.empty() ? 0.0 : given[k];
    if (!std::isfinite(w))
    {
      return (fromNode ? NodeLabel(model, nodeIndex) : "mesh " + std::to_string(node.Mesh)) +
        " weight " + std::to_string(k) + " is NaN or infinite";
    }
    weights->SetValue(static_cast<vtkIdType>(k), w);
  }
  pd->GetFieldData()->AddArray(weights);
  const std::size_t meshIndex = static_cast<std::size_t>(node.Mesh);
  if (meshIndex < doc.MeshTargetNames.size() && doc.MeshTargetNames[meshIndex].size() == targets)
  {
    vtkNew<vtkStringArray> names;
    names->SetName("MorphTargetNames");
    for (const std::string& n : doc.MeshTargetNames[meshIndex])
    {
      names->InsertNextValue(n);
    }
    pd->GetFieldData()->AddArray(names);
  }

  // The morph node: what weights channels animate and what the skeleton's MorphWeights_<name>
  // arrays are named after. The node's name when no other node has it, else "node<index>".
  doc.MorphNodeOfNode.resize(model.Nodes.size(), -1);
  int& index = doc.MorphNodeOfNode[static_cast<std::size_t>(nodeIndex)];
  if (index < 0)
  {
    const std::size_t sameName = std::count_if(model.Nodes.begin(),
      model.Nodes.end(),
      [&node](const Loader::Node& other) { return other.Name == node.Name; });
    index = static_cast<int>(doc.MorphNodes.size());
    doc.MorphNodes.push_back(
      node.Name.empty() || sameName > 1 ? "node" + std::to_string(nodeIndex) : node.Name);
    doc.MorphNodeTargets.push_back(static_cast<int>(targets));
  }
  vtkNew<vtkStringArray> name;
  name->SetName("MorphNode");
  name->InsertNextValue(doc.MorphNodes[static_cast<std::size_t>(index)]);
  pd->GetFieldData()->AddArray(name);
  return std::string();
}

} // namespace gltf
} // namespace armature
