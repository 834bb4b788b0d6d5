// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureGLTFDocument.h"

#include "ArmatureGLTFAccessor.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace armature
{
namespace gltf
{

namespace
{

using Loader = vtkGLTFDocumentLoader;

/// Mesh and Primitives of a Document: one block per (mesh node of the default scene,
/// primitive of its mesh), in node order, then primitive order. A node with a skin gives
/// skinned blocks (influences mapped onto the skeleton); a node without one gives rigid blocks,
/// skinned with weight 1 to the node's joint (see BuildRigidInfluence).
class MeshBuilder
{
public:
  MeshBuilder(const Loader::Model& model, bool normalize, Document& doc)
    : Model(model)
    , Normalize(normalize)
    , Doc(doc)
  {
  }

  std::string Build()
  {
    const Loader::Model& m = this->Model;
    const std::vector<char> inScene = SceneNodes(m);
    std::set<std::string> usedNodeNames;
    for (std::size_t n = 0; n < m.Nodes.size(); ++n)
    {
      const Loader::Node& node = m.Nodes[n];
      if (!inScene[n] || node.Mesh < 0)
      {
        continue;
      }
      const std::string label = NodeLabel(this->Model, static_cast<int>(n));
      if (node.Mesh >= static_cast<int>(m.Meshes.size()))
      {
        return label + " uses mesh " + std::to_string(node.Mesh) +
          ", which does not exist (the file has " + std::to_string(m.Meshes.size()) + " meshes)";
      }
      if (node.Skin >= static_cast<int>(m.Skins.size()))
      {
        return label + " uses skin " + std::to_string(node.Skin) +
          ", which does not exist (the file has " + std::to_string(m.Skins.size()) + " skins)";
      }
      // Block names: "<node>/<mesh>/<primitive>"; a node name used by an earlier mesh node
      // gets ".node<index>", so names are unique.
      std::string nodeName = node.Name.empty() ? "node" + std::to_string(n) : node.Name;
      if (!usedNodeNames.insert(nodeName).second)
      {
        nodeName += ".node" + std::to_string(n);
        usedNodeNames.insert(nodeName);
      }
      const Loader::Mesh& mesh = m.Meshes[static_cast<std::size_t>(node.Mesh)];
      const std::string meshName =
        mesh.Name.empty() ? "mesh" + std::to_string(node.Mesh) : mesh.Name;
      for (std::size_t p = 0; p < mesh.Primitives.size(); ++p)
      {
        vtkNew<vtkPolyData> block;
        PrimitiveInfo info;
        info.Name = nodeName + "/" + meshName + "/" + std::to_string(p);
        info.Node = static_cast<int>(n);
        info.Mesh = node.Mesh;
        info.Primitive = static_cast<int>(p);
        info.Skin = node.Skin;
        info.Material = mesh.Primitives[p].Material;
        const std::string primitiveLabel = "mesh " + std::to_string(node.Mesh) + Quoted(mesh.Name) +
          " primitive " + std::to_string(p);
        std::string e =
          this->BuildPrimitive(mesh.Primitives[p], node.Skin, primitiveLabel, block, info);
        if (!e.empty())
        {
          return e;
        }
        BuildMaterial(m, this->Doc, info.Material, "block '" + info.Name + "'", block);
        // A skinned block moves into its skin's bind frame; a rigid block, whose points are in
        // its node's frame, into its joint's bind pose M_id = inverseBind^-1, so that skinning
        // gives M_ia M_id^-1 M_id v = M_ia v, the node's animated world transform.
        armature::Mat4 frame(1.0);
        if (node.Skin >= 0)
        {
          frame = this->Doc.BindFrames[static_cast<std::size_t>(node.Skin)].Frame;
        }
        else
        {
          info.Joint = this->Doc.Mapping.NodeJoints[n].front();
          frame = armature::AffineInverse(
            this->Doc.Rest.InverseBind[static_cast<std::size_t>(info.Joint)]);
        }
        // Before the move: the deltas follow the frame by the normals and tangents at rest.
        e = BuildMorphTargets(
          m, static_cast<int>(n), p, primitiveLabel, frame, block, info, this->Doc);
        if (e.empty())
        {
          e = node.Skin >= 0
            ? MoveToBindFrame(block, frame, primitiveLabel, false)
            : MoveToBindFrame(block, frame, primitiveLabel + " (on " + label + ")", true);
        }
        if (!e.empty())
        {
          return e;
        }
        if (node.Skin < 0)
        {
          info.Sets = 1;
          BuildRigidInfluence(info.Joint, this->Doc.Mapping.Names.size(), block);
        }
        const unsigned int b = this->Doc.Mesh->GetNumberOfBlocks();
        this->Doc.Mesh->SetBlock(b, block);
        this->Doc.Mesh->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), info.Name.c_str());
        this->Doc.Primitives.push_back(info);
      }
    }
    return std::string();
  }

private:
  /// Moves a block into its skin's bind frame (GLTFBindFrame.h), or a rigid block into its
  /// bind pose: positions by the frame, normals by its inverse transpose and tangents (x, y, z;
  /// w kept) by its linear part, both renormalised. Every position or direction attribute of a
  /// block goes through here (the morph deltas through BuildMorphTargets).
  static std::string MoveToBindFrame(vtkPolyData* pd,
    const armature::Mat4& frame,
    const std::string& label,
    bool rigid)
  {
    if (frame == armature::Mat4(1.0))
    {
      return std::string();
    }
    vtkPoints* points = pd->GetPoints();
    for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
    {
      double p[3];
      points->GetPoint(v, p);
      const glm::dvec4 q = frame * glm::dvec4(p[0], p[1], p[2], 1.0);
      for (int c = 0; c < 3; ++c)
      {
        if (!std::isfinite(static_cast<float>(q[c])))
        {
          return rigid
            ? label + " vertex " + std::to_string(v) + " is NaN or infinite in the bind pose"
            : label + " POSITION of vertex " + std::to_string(v) +
              " is not finite once moved into its skin's bind frame";
        }
      }
      points->SetPoint(v, q.x, q.y, q.z);
    }
    const glm::dmat3 linear(frame);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    auto turn = [](vtkDataArray* a, const glm::dmat3& m)
    {
      for (vtkIdType v = 0; a && v < a->GetNumberOfTuples(); ++v)
      {
        const glm::dvec3 d =
          m * glm::dvec3(a->GetComponent(v, 0), a->GetComponent(v, 1), a->GetComponent(v, 2));
        const double length = glm::length(d);
        for (int c = 0; c < 3 && length > 0; ++c)
        {
          a->SetComponent(v, c, d[c] / length);
        }
      }
    };
    turn(pd->GetPointData()->GetNormals(), normalMatrix);
    // TANGENT is the named "Tangents" array (VTK 9.1's active tangents take 3 components).
    vtkDataArray* tangents = pd->GetPointData()->GetTangents();
    turn(tangents ? tangents : pd->GetPointData()->GetArray("Tangents"), linear);
    return std::string();
  }

  static vtkSmartPointer<vtkDataArray> ToArray(const AccessorValues& v, const std::string& name)
  {
    vtkSmartPointer<vtkDataArray> a;
    if (!v.IsInteger() || v.Normalized)
    {
      a = vtkSmartPointer<vtkFloatArray>::New();
    }
    else
    {
      switch (v.ComponentType)
      {
        case Loader::ComponentType::BYTE:
          a.TakeReference(vtkDataArray::CreateDataArray(VTK_SIGNED_CHAR));
          break;
        case Loader::ComponentType::UNSIGNED_BYTE:
          a.TakeReference(vtkDataArray::CreateDataArray(VTK_UNSIGNED_CHAR));
          break;
        case Loader::ComponentType::SHORT:
          a.TakeReference(vtkDataArray::CreateDataArray(VTK_SHORT));
          break;
        case Loader::ComponentType::UNSIGNED_SHORT:
          a.TakeReference(vtkDataArray::CreateDataArray(VTK_UNSIGNED_SHORT));
          break;
        default:
          a.TakeReference(vtkDataArray::CreateDataArray(VTK_UNSIGNED_INT));
          break;
      }
    }
    a->SetName(name.c_str());
    a->SetNumberOfComponents(v.Components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.Count));
    if (auto* f = vtkFloatArray::SafeDownCast(a))
    {
      std::transform(v.Values.begin(),
        v.Values.end(),
        f->GetPointer(0),
        [](double x) { return static_cast<float>(x); });
      return a;
    }
    for (std::size_t i = 0; i < v.Values.size(); ++i)
    {
      a->SetComponent(static_cast<vtkIdType>(i / static_cast<std::size_t>(v.Components)),
        static_cast<int>(i % static_cast<std::size_t>(v.Components)),
        v.Values[i]);
    }
    return a;
  }

  std::string BuildCells(const Loader::Primitive& prim,
    std::size_t vertices,
    const std::string& label,
    vtkPolyData* pd) const
  {
    std::vector<vtkIdType> index;
    if (prim.IndicesId >= 0)
    {
      AccessorValues v;
      const std::string e = ReadAccessor(this->Model, prim.IndicesId, v);
      if (!e.empty())
      {
        return label + " indices: " + e;
      }
      if (v.Type != Loader::AccessorType::SCALAR || !v.IsInteger() || v.Normalized ||
        v.ComponentType == Loader::ComponentType::BYTE ||
        v.ComponentType == Loader::ComponentType::SHORT)
      {
        return label + " indices must be unsigned integer SCALARs";
      }
      index.resize(v.Count);
      for (std::size_t i = 0; i < v.Count; ++i)
      {
        if (v.Values[i] >= static_cast<double>(vertices))
        {
          return label + " index " + std::to_string(i) + " is " +
            std::to_string(static_cast<long long>(v.Values[i])) + " but the primitive has " +
            std::to_string(vertices) + " vertices";
        }
        index[i] = static_cast<vtkIdType>(v.Values[i]);
      }
    }
    else
    {
      index.resize(vertices);
      for (std::size_t i = 0; i < vertices; ++i)
      {
        index[i] = static_cast<vtkIdType>(i);
      }
    }
    const vtkIdType count = static_cast<vtkIdType>(index.size());
    // Indices that make no whole line or triangle are left out, as every viewer does; say so.
    const vtkIdType per = prim.Mode == 4 ? 3 : prim.Mode == 1 ? 2 : 1;
    if (count % per != 0)
    {
      this->Doc.Warnings.push_back(label + " has " + std::to_string(count) + " " +
        (prim.IndicesId >= 0 ? "indices" : "vertices") + " for " +
        (per == 3 ? "TRIANGLES" : "LINES") + ", not a multiple of " + std::to_string(per) +
        ": the last " + std::to_string(count % per) + " are left out");
    }
    vtkNew<vtkCellArray> cells;
    switch (prim.Mode)
    {
      case 0: // POINTS
        for (vtkIdType i = 0; i < count; ++i)
        {
          cells->InsertNextCell(1, &index[static_cast<std::size_t>(i)]);
        }
        pd->SetVerts(cells);
        break;
      case 1: // LINES
        for (vtkIdType i = 0; i + 1 < count; i += 2)
        {
          cells->InsertNextCell(2, &index[static_cast<std::size_t>(i)]);
        }
        pd->SetLines(cells);
        break;
      case 2: // LINE_LOOP: one closed polyline
      case 3: // LINE_STRIP
        if (prim.Mode == 2 && count > 0)
        {
          index.push_back(index.front());
        }
        if (index.size() >= 2)
        {
          cells->InsertNextCell(static_cast<vtkIdType>(index.size()), index.data());
        }
        pd->SetLines(cells);
        break;
      case 4: // TRIANGLES
        for (vtkIdType i = 0; i + 2 < count; i += 3)
        {
          cells->InsertNextCell(3, &index[static_cast<std::size_t>(i)]);
        }
        pd->SetPolys(cells);
        break;
      case 5: // TRIANGLE_STRIP, as triangles (what the writer, the skinning and the
              // rendering take): glTF's triangle i is (v_i, v_i+1, v_i+2) for even i and
              // (v_i+1, v_i, v_i+2) for odd i; the degenerate ones that join strips are left out
        for (vtkIdType i = 0; i + 2 < count; ++i)
        {
          const std::size_t k = static_cast<std::size_t>(i);
          const vtkIdType tri[3] = {
            index[k + (i % 2 ? 1 : 0)], index[k + (i % 2 ? 0 : 1)], index[k + 2]
          };
          if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2])
          {
            cells->InsertNextCell(3, tri);
          }
        }
        pd->SetPolys(cells);
        break;
      case 6: // TRIANGLE_FAN
        for (vtkIdType i = 1; i + 1 < count; ++i)
        {
          const vtkIdType tri[3] = {
            index[0], index[static_cast<std::size_t>(i)], index[static_cast<std::size_t>(i + 1)]
          };
          cells->InsertNextCell(3, tri);
        }
        pd->SetPolys(cells);
        break;
      default:
        return label + " has unsupported mode " + std::to_string(prim.Mode);
    }
    return std::string();
  }

  std::string BuildPrimitive(const Loader::Primitive& prim,
    int skinIndex,
    const std::string& label,
    vtkPolyData* pd,
    PrimitiveInfo& info)
  {
    const Loader::Model& m = this->Model;
    const auto position = prim.AttributeIndices.find("POSITION");
    if (position == prim.AttributeIndices.end())
    {
      return label + " has no POSITION attribute";
    }
    std::map<std::string, AccessorValues> attributes;
    for (const auto& a : prim.AttributeIndices)
    {
      std::string e = ReadAccessor(m, a.second, attributes[a.first]);
      if (!e.empty())
      {
        return label + " attribute " + a.first + ": " + e;
      }
    }
    const AccessorValues& pos = attributes["POSITION"];
    if (pos.Type != Loader::AccessorType::VEC3)
    {
      return label + " POSITION must be VEC3, not " + TypeName(pos.Type);
    }
    // glTF 2.0 stores POSITION, NORMAL and TANGENT as floats (other types only with
    // KHR_mesh_quantization, which this reader does not support): integers read as they are
    // would be garbage (the float bytes of a position as an unsigned int are ~1e9).
    for (const char* name : { "POSITION", "NORMAL", "TANGENT" })
    {
      const auto found = attributes.find(name);
      if (found != attributes.end() && found->second.IsInteger())
      {
        return label + " " + name + " must have FLOAT components, not " +
          ComponentTypeName(found->second.ComponentType) +
          (found->second.Normalized ? " normalized" : "") +
          " (quantized attributes, KHR_mesh_quantization, are not supported)";
      }
    }
    const std::size_t nv = pos.Count;
    for (const auto& a : attributes)
    {
      if (a.second.Count != nv)
      {
        return label + " attribute " + a.first + " has " + std::to_string(a.second.Count) +
          " elements but POSITION has " + std::to_string(nv);
      }
    }
    info.Points = static_cast<vtkIdType>(nv);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(nv));
    for (std::size_t v = 0; v < nv; ++v)
    {
      const double* p = &pos.Values[3 * v];
      // Finite as stored in the float points too (a double beyond FLT_MAX would become inf).
      for (int c = 0; c < 3; ++c)
      {
        if (!std::isfinite(static_cast<float>(p[c])))
        {
          return label + " POSITION of vertex " + std::to_string(v) + " is NaN or infinite";
        }
      }
      points->SetPoint(static_cast<vtkIdType>(v), p);
    }
    pd->SetPoints(points);
    std::string e = this->BuildCells(prim, nv, label, pd);
    if (!e.empty())
    {
      return e;
    }

    if (skinIndex >= 0)
    {
      e = this->BuildInfluences(attributes, skinIndex, label, pd, info);
      if (!e.empty())
      {
        return e;
      }
    }

    vtkPointData* out = pd->GetPointData();
    for (const auto& a : attributes)
    {
      const std::string& name = a.first;
      if (name == "POSITION" || name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0)
      {
        continue;
      }
      if (name == "NORMAL")
      {
        if (a.second.Type != Loader::AccessorType::VEC3)
        {
          return label + " NORMAL must be VEC3";
        }
        out->SetNormals(ToArray(a.second, "Normals"));
      }
      else if (name == "TANGENT")
      {
        if (a.second.Type != Loader::AccessorType::VEC4)
        {
          return label + " TANGENT must be VEC4";
        }
        // A named array: VTK 9.1 refuses 4-component active tangents (vtkDataSetAttributes
        // accepts 3 only) and would drop it; the data contract finds it by name.
        out->AddArray(ToArray(a.second, "Tangents"));
      }
      else if (name.rfind("TEXCOORD_", 0) == 0)
      {
        if (a.second.Type != Loader::AccessorType::VEC2)
        {
          return label + " " + name + " must be VEC2, not " + TypeName(a.second.Type);
        }
        // glTF's (0, 0) is the image's top-left corner, VTK's (as its image readers load
        // rows) the bottom-left: t = 1 - v, as vtkGLTFReader gives them.
        vtkSmartPointer<vtkDataArray> uv = ToArray(a.second, name);
        for (vtkIdType v = 0; v < uv->GetNumberOfTuples(); ++v)
        {
          uv->SetComponent(v, 1, 1.0 - uv->GetComponent(v, 1));
        }
        if (name == "TEXCOORD_0")
        {
          out->SetTCoords(uv);
        }
        else
        {
          out->AddArray(uv);
        }
      }
      else if (name == "COLOR_0")
      {
        out->SetScalars(ToArray(a.second, name));
      }
      else
      {
        out->AddArray(ToArray(a.second, name));
      }
    }
    return std::string();
  }

  std::string BuildInfluences(std::map<std::string, AccessorValues>& attributes,
    int skinIndex,
    const std::string& label,
    vtkPolyData* pd,
    PrimitiveInfo& info)
  {
    int sets = 0;
    for (const auto& a : attributes)
    {
      for (const char* prefix : { "JOINTS_", "WEIGHTS_" })
      {
        const std::size_t len = std::char_traits<char>::length(prefix);
        if (a.first.compare(0, len, prefix) == 0)
        {
          const std::string digits = a.first.substr(len);
          if (!digits.empty() && digits.size() < 4 &&
            std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
          {
            sets = std::max(sets, std::stoi(digits) + 1);
          }
        }
      }
    }
    info.Sets = sets;
    if (sets == 0)
    {
      this->Doc.Warnings.push_back(label +
        " belongs to a skinned mesh but has no JOINTS_0/WEIGHTS_0; "
        "it will not move");
      return std::string();
    }
    const std::vector<int>& skinJoints =
      this->Doc.Mapping.SkinJoints[static_cast<std::size_t>(skinIndex)];
    const std::size_t nv = attributes["POSITION"].Count;
    const std::size_t numberOfJoints = this->Doc.Mapping.Names.size();
    std::vector<double> sums(nv, 0.0);
    std::vector<vtkSmartPointer<vtkDataArray>> joints(static_cast<std::size_t>(sets));
    std::vector<vtkSmartPointer<vtkFloatArray>> weights(static_cast<std::size_t>(sets));
    std::vector<std::vector<double>> weightValues(static_cast<std::size_t>(sets));
    for (int s = 0; s < sets; ++s)
    {
      const std::string jn = "JOINTS_" + std::to_string(s);
      const std::string wn = "WEIGHTS_" + std::to_string(s);
      if (!attributes.count(jn) || !attributes.count(wn))
      {
        return label + " has " +
          (attributes.count(jn) ? jn + " without " + wn : wn + " without " + jn) +
          " (every influence set needs both)";
      }
      const AccessorValues& ja = attributes[jn];
      const AccessorValues& wa = attributes[wn];
      if (ja.Type != Loader::AccessorType::VEC4 || wa.Type != Loader::AccessorType::VEC4)
      {
        return label + " " + jn + " and " + wn + " must be VEC4";
      }
      if (!ja.IsInteger() || ja.Normalized || ja.ComponentType == Loader::ComponentType::BYTE ||
        ja.ComponentType == Loader::ComponentType::SHORT)
      {
        return label + " " + jn + " must be UNSIGNED_BYTE or UNSIGNED_SHORT, not " +
          ComponentTypeName(ja.ComponentType) + (ja.Normalized ? " normalized" : "");
      }
      if (wa.IsInteger() && !wa.Normalized)
      {
        this->Doc.Warnings.push_back(label + " " + wn + " stores " +
          ComponentTypeName(wa.ComponentType) +
          " weights without 'normalized': they are used as they are (glTF requires normalized "
          "integers)");
      }
      if (numberOfJoints <= 65536)
      {
        joints[static_cast<std::size_t>(s)] = vtkSmartPointer<vtkUnsignedShortArray>::New();
      }
      else
      {
        joints[static_cast<std::size_t>(s)] = vtkSmartPointer<vtkIntArray>::New();
      }
      vtkDataArray* jOut = joints[static_cast<std::size_t>(s)];
      jOut->SetName(jn.c_str());
      jOut->SetNumberOfComponents(4);
      jOut->SetNumberOfTuples(static_cast<vtkIdType>(nv));
      for (std::size_t v = 0; v < nv; ++v)
      {
        for (int k = 0; k < 4; ++k)
        {
          const double w = wa.Values[4 * v + static_cast<std::size_t>(k)];
          const double j = ja.Values[4 * v + static_cast<std::size_t>(k)];
          if (!std::isfinite(w) || w < 0)
          {
            return label + " vertex " + std::to_string(v) + " has weight " + std::to_string(w) +
              " in " + wn + " (weights must be finite and non-negative)";
          }
          const bool inSkin = j < static_cast<double>(skinJoints.size());
          if (w > 0 && !inSkin)
          {
            return label + " vertex " + std::to_string(v) + " " + jn + " refers to joint " +
              std::to_string(static_cast<long long>(j)) + " but skin " + std::to_string(skinIndex) +
              " has " + std::to_string(skinJoints.size()) + " joints";
          }
          // A zero weight's joint is never read; map it to a valid index all the same.
          jOut->SetComponent(
            static_cast<vtkIdType>(v), k, inSkin ? skinJoints[static_cast<std::size_t>(j)] : 0);
          sums[v] += w;
        }
      }
      weightValues[static_cast<std::size_t>(s)] = wa.Values;
    }
    for (int s = 0; s < sets; ++s)
    {
      std::vector<double>& w = weightValues[static_cast<std::size_t>(s)];
      vtkNew<vtkFloatArray> wOut;
      wOut->SetName(("WEIGHTS_" + std::to_string(s)).c_str());
      wOut->SetNumberOfComponents(4);
      wOut->SetNumberOfTuples(static_cast<vtkIdType>(nv));
      for (std::size_t v = 0; v < nv; ++v)
      {
        const double sum = sums[v];
        const bool rescale = this->Normalize && sum != 0 && sum != 1;
        for (int k = 0; k < 4; ++k)
        {
          const double value = w[4 * v + static_cast<std::size_t>(k)];
          wOut->SetValue(
            static_cast<vtkIdType>(4 * v) + k, static_cast<float>(rescale ? value / sum : value));
        }
      }
      pd->GetPointData()->AddArray(joints[static_cast<std::size_t>(s)]);
      pd->GetPointData()->AddArray(wOut);
    }
    return std::string();
  }

  const Loader::Model& Model;
  bool Normalize;
  Document& Doc;
};

} // namespace

std::string BuildMeshes(const vtkGLTFDocumentLoader::Model& model,
  bool normalizeWeights,
  Document& doc)
{
  return MeshBuilder(model, normalizeWeights, doc).Build();
}

} // namespace gltf
} // namespace armature
