// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "ArmatureImageIO.h"
#include "ArmatureSkeletonIO.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

namespace armature
{
namespace gltf
{

std::string Quoted(const std::string& name)
{
  return name.empty() ? std::string() : " ('" + name + "')";
}

std::string NodeLabel(const vtkGLTFDocumentLoader::Model& model, int node)
{
  return "node " + std::to_string(node) + Quoted(model.Nodes[static_cast<std::size_t>(node)].Name);
}

std::vector<char> SceneNodes(const vtkGLTFDocumentLoader::Model& m)
{
  std::vector<char> in(m.Nodes.size(), m.Scenes.empty() ? 1 : 0);
  if (m.Scenes.empty())
  {
    return in;
  }
  const std::size_t scene =
    m.DefaultScene >= 0 && m.DefaultScene < static_cast<int>(m.Scenes.size()) ? m.DefaultScene : 0;
  std::vector<int> stack;
  for (const unsigned int root : m.Scenes[scene].Nodes)
  {
    stack.push_back(static_cast<int>(root));
  }
  while (!stack.empty())
  {
    const int node = stack.back();
    stack.pop_back();
    // Each node is visited once, so a cycle (reported by the skeleton stage) cannot loop here.
    if (node < 0 || node >= static_cast<int>(in.size()) || in[static_cast<std::size_t>(node)])
    {
      continue;
    }
    in[static_cast<std::size_t>(node)] = 1;
    for (const int c : m.Nodes[static_cast<std::size_t>(node)].Children)
    {
      stack.push_back(c);
    }
  }
  return in;
}

std::string BuildDocument(const vtkGLTFDocumentLoader::Model& model,
  bool normalizeWeights,
  Document& doc)
{
  std::string e = BuildSkeleton(model, doc);
  if (e.empty())
  {
    BuildImages(model, doc);
    for (const vtkGLTFDocumentLoader::Material& m : model.Materials)
    {
      doc.MaterialNames.push_back(m.Name);
    }
    e = BuildMeshes(model, normalizeWeights, doc);
    // The encoded images travel with the mesh (a .vtm, a pipeline without the reader).
    armature::vtk::WriteImages(doc.Images, doc.ImageNames, doc.Mesh->GetFieldData());
  }
  if (e.empty())
  {
    e = BuildClips(model, doc);
  }
  if (!e.empty())
  {
    return e;
  }
  armature::vtk::WriteSkeleton(doc.Rest, doc.Skeleton);
  vtkNew<vtkIntArray> node;
  node->SetName("GLTFNode");
  node->SetNumberOfTuples(static_cast<vtkIdType>(doc.Rest.size()));
  for (std::size_t j = 0; j < doc.Rest.size(); ++j)
  {
    node->SetValue(static_cast<vtkIdType>(j), doc.Mapping.JointNode[j]);
  }
  doc.Skeleton->GetPointData()->AddArray(node);
  armature::vtk::WriteClips(doc.Clips, doc.Skeleton->GetFieldData());
  if (!doc.MorphNodes.empty())
  {
    vtkNew<vtkStringArray> names;
    names->SetName("MorphNodes");
    vtkNew<vtkIntArray> targets;
    targets->SetName("MorphNodeTargets");
    for (std::size_t m = 0; m < doc.MorphNodes.size(); ++m)
    {
      names->InsertNextValue(doc.MorphNodes[m]);
      targets->InsertNextValue(doc.MorphNodeTargets[m]);
    }
    doc.Skeleton->GetFieldData()->AddArray(names);
    doc.Skeleton->GetFieldData()->AddArray(targets);
  }
  return std::string();
}

} // namespace gltf
} // namespace armature
