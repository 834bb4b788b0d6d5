// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "ArmatureGLTFAccessor.h"

#include "vtkMatrix4x4.h"

#include <algorithm>
#include <cmath>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// Rest, Mapping and Skins of a Document from the model's nodes and skins.
class SkeletonBuilder
{
public:
  SkeletonBuilder(const Loader::Model& model, Document& doc)
    : Model(model)
    , Doc(doc)
  {
  }

  std::string Build()
  {
    const Loader::Model& m = this->Model;
    if (m.Nodes.empty())
    {
      return "the file has no nodes, so there is no skeleton";
    }
    std::vector<armature::GLTFNode> nodes(m.Nodes.size());
    const std::vector<char> inScene = SceneNodes(m);
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      nodes[i].Name = m.Nodes[i].Name;
      nodes[i].Children = m.Nodes[i].Children;
      // A mesh without a skin is rigidly attached to its node (the meshes stage checks indices).
      nodes[i].RigidMesh = inScene[i] && m.Nodes[i].Mesh >= 0 && m.Nodes[i].Skin < 0;
      std::string e = this->NodeLocal(static_cast<int>(i), nodes[i].Local);
      if (!e.empty())
      {
        return e;
      }
    }
    std::vector<armature::GLTFSkin> skins(m.Skins.size());
    for (std::size_t s = 0; s < skins.size(); ++s)
    {
      const Loader::Skin& skin = m.Skins[s];
      skins[s].Name = skin.Name;
      skins[s].Joints = skin.Joints;
      if (skin.InverseBindMatricesAccessorId >= 0)
      {
        const std::string label = "skin " + std::to_string(s) + Quoted(skin.Name);
        AccessorValues ibm;
        std::string e = ReadAccessor(m, skin.InverseBindMatricesAccessorId, ibm);
        if (!e.empty())
        {
          return label + " inverseBindMatrices: " + e;
        }
        if (ibm.Type != Loader::AccessorType::MAT4 || ibm.IsInteger())
        {
          return label + " inverseBindMatrices must be a FLOAT MAT4 accessor, not " +
            ComponentTypeName(ibm.ComponentType) + " " + TypeName(ibm.Type);
        }
        if (ibm.Count != skin.Joints.size())
        {
          return label + " has " + std::to_string(ibm.Count) + " inverse bind matrices for " +
            std::to_string(skin.Joints.size()) + " joints";
        }
        skins[s].InverseBind.resize(ibm.Count);
        for (std::size_t k = 0; k < ibm.Count; ++k)
        {
          skins[s].InverseBind[k] = armature::FromGLTFMatrix(&ibm.Values[16 * k]);
        }
      }
    }
    std::string e = armature::MapGLTFSkeleton(nodes, skins, this->Doc.Mapping);
    if (!e.empty())
    {
      return e;
    }
    // The mesh is moved into each skin's bind frame (BuildMeshes) and the inverse binds are
    // rebased to match, so that the bind-pose mesh overlays the skeleton at rest; the mapping
    // is rebuilt from the rebased skins (a node shared by two skins may now need two joints).
    this->Doc.BindFrames = armature::ComputeGLTFBindFrames(nodes, skins);
    if (std::any_of(this->Doc.BindFrames.begin(),
          this->Doc.BindFrames.end(),
          [](const armature::GLTFBindFrame& f) { return f.Frame != armature::Mat4(1.0); }))
    {
      armature::RebaseGLTFSkins(skins, this->Doc.BindFrames);
      e = armature::MapGLTFSkeleton(nodes, skins, this->Doc.Mapping);
      if (!e.empty())
      {
        return e;
      }
    }
    armature::Skeleton& rest = this->Doc.Rest;
    rest.Names = this->Doc.Mapping.Names;
    rest.Parents = this->Doc.Mapping.Parents;
    rest.RestLocal = this->Doc.Mapping.RestLocal;
    rest.InverseBind = this->Doc.Mapping.InverseBind;
    e = rest.Finalize();
    if (!e.empty())
    {
      return "the skeleton is invalid: " + e;
    }
    for (std::size_t s = 0; s < skins.size(); ++s)
    {
      this->Doc.Skins.push_back({ skins[s].Name, this->Doc.Mapping.SkinJoints[s] });
    }
    return std::string();
  }

private:
  std::string NodeLocal(int index, armature::Mat4& local) const
  {
    const Loader::Node& node = this->Model.Nodes[static_cast<std::size_t>(index)];
    if (!node.TRSLoaded)
    {
      // The loader stores node.matrix transposed into vtkMatrix4x4's row-major order.
      local = node.Matrix ? armature::FromRowMajor(node.Matrix->GetData()) : armature::Mat4(1.0);
      return std::string();
    }
    // The JSON's doubles when the reader has them (VTK's loader rounds them to float): a
    // written BVH take's offsets come back exactly.
    const std::vector<double>* exact = static_cast<std::size_t>(index) < this->Doc.NodeTRS.size() &&
        this->Doc.NodeTRS[static_cast<std::size_t>(index)].size() == 10
      ? &this->Doc.NodeTRS[static_cast<std::size_t>(index)]
      : nullptr;
    // get(v, n, fallback, i, at): component i of v (n values, else fallback), as the JSON's
    // double exact[at + i] when it is there.
    auto get =
      [&](
        const std::vector<float>& v, std::size_t n, double fallback, std::size_t i, std::size_t at)
    {
      if (v.size() != n)
      {
        return fallback;
      }
      return exact && static_cast<float>((*exact)[at + i]) == v[i] ? (*exact)[at + i]
                                                                   : static_cast<double>(v[i]);
    };
    const armature::Vec3 t(get(node.InitialTranslation, 3, 0, 0, 0),
      get(node.InitialTranslation, 3, 0, 1, 0),
      get(node.InitialTranslation, 3, 0, 2, 0));
    const armature::Vec3 s(get(node.InitialScale, 3, 1, 0, 7),
      get(node.InitialScale, 3, 1, 1, 7),
      get(node.InitialScale, 3, 1, 2, 7));
    const double q[4] = { get(node.InitialRotation, 4, 0, 0, 3),
      get(node.InitialRotation, 4, 0, 1, 3),
      get(node.InitialRotation, 4, 0, 2, 3),
      get(node.InitialRotation, 4, 1, 3, 3) };
    armature::Quat r = armature::QuatFromXYZW(q);
    const double len = glm::length(r);
    if (!(len > 1e-12) || !std::isfinite(len))
    {
      return NodeLabel(this->Model, index) + " has a zero or non-finite rotation quaternion";
    }
    // glTF requires unit quaternions; normalising absorbs the rounding of 32-bit storage.
    local = armature::ComposeTRS(t, r / len, s);
    return std::string();
  }

  const Loader::Model& Model;
  Document& Doc;
};

} // namespace

std::string BuildSkeleton(const vtkGLTFDocumentLoader::Model& model, Document& doc)
{
  return SkeletonBuilder(model, doc).Build();
}

} // namespace gltf
} // namespace armature
