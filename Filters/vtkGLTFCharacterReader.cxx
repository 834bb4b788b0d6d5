#include "vtkGLTFCharacterReader.h"

#include "ArmatureGLTFAccessor.h"
#include "ArmatureSkeletonIO.h"
#include "GLTFSkeletonMapping.h"
#include "KeyframeTrack.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkIdList.h"
#include "vtkImageData.h" // Model::Images holds vtkImageData (copied when stashing)
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedShortArray.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkGLTFCharacterReader);

namespace
{

using Loader = vtkGLTFDocumentLoader;
using armature::gltf::AccessorValues;
using armature::gltf::ReadAccessor;

/// Collects the loader's error and warning messages, so they are reported once, through the
/// reader, instead of going to the output window.
class LoaderMessages : public vtkCommand
{
public:
  static LoaderMessages* New() { return new LoaderMessages; }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string text = data ? static_cast<const char*>(data) : "";
    // Keep the message only: drop "ERROR: In <file>, line N\n<class> (0x...): ".
    const std::size_t line = text.find('\n');
    const std::size_t prefix = text.find("): ", line == std::string::npos ? 0 : line);
    if (prefix != std::string::npos)
    {
      text = text.substr(prefix + 3);
    }
    // One line: JSON parse errors come as "* Line 1, Column 2\n  Syntax error: ...".
    std::string oneLine;
    for (const char c : text)
    {
      const char d = c == '\n' || c == '\r' || c == '\t' ? ' ' : c;
      if (!(d == ' ' && (oneLine.empty() || oneLine.back() == ' ')))
      {
        oneLine += d;
      }
    }
    while (!oneLine.empty() && oneLine.back() == ' ')
    {
      oneLine.pop_back();
    }
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(oneLine);
  }

  std::string Joined() const
  {
    std::string all;
    for (const std::string& e : this->Errors)
    {
      all += (all.empty() ? "" : "; ") + e;
    }
    return all;
  }
};

struct PrimitiveInfo
{
  std::string Name;
  vtkIdType Points = 0;
  int Sets = 0;
  int MorphTargets = 0;
};

struct AnimationInfo
{
  std::string Name;
  int MorphChannels = 0;
};

struct ClipInfo
{
  int Animation = 0;
  int MorphChannels = 0;
};

struct SkinInfo
{
  std::string Name;
  std::vector<int> Joints;
};

/// Everything read from one file; built completely before it replaces the cached document, so
/// a failed read leaves nothing half-loaded.
struct Document
{
  vtkNew<vtkMultiBlockDataSet> Mesh;
  vtkNew<vtkPolyData> Skeleton; // the rest pose, GLTFNode array and the clips in field data
  armature::Skeleton Rest;
  std::vector<armature::AnimationClip> Clips;
  std::vector<ClipInfo> ClipInfos;
  std::vector<AnimationInfo> Animations;
  std::vector<SkinInfo> Skins;
  std::vector<PrimitiveInfo> Primitives;
  int UnskinnedMeshNodes = 0;
  std::vector<std::string> Warnings;
};

std::string Quoted(const std::string& name)
{
  return name.empty() ? std::string() : " ('" + name + "')";
}

/// Builds a Document from a loaded model.
class DocumentBuilder
{
public:
  DocumentBuilder(const Loader::Model& model, bool normalize, Document& doc)
    : Model(model)
    , Normalize(normalize)
    , Doc(doc)
  {
  }

  std::string Build()
  {
    std::string e = this->BuildSkeleton();
    if (e.empty())
    {
      e = this->BuildMeshes();
    }
    if (e.empty())
    {
      e = this->BuildClips();
    }
    return e;
  }

private:
  const Loader::Model& Model;
  bool Normalize;
  Document& Doc;
  armature::GLTFSkeletonMapping Mapping;

  std::string NodeLabel(int node) const
  {
    return "node " + std::to_string(node) +
      Quoted(this->Model.Nodes[static_cast<std::size_t>(node)].Name);
  }

  std::string NodeLocal(int index, armature::Mat4& local) const
  {
    const Loader::Node& node = this->Model.Nodes[static_cast<std::size_t>(index)];
    if (!node.TRSLoaded)
    {
      // The loader stores node.matrix transposed into vtkMatrix4x4's row-major order.
      local = node.Matrix ? armature::FromRowMajor(node.Matrix->GetData()) : armature::Mat4(1.0);
      return std::string();
    }
    auto get = [](const std::vector<float>& v, std::size_t n, double fallback, std::size_t i)
    { return v.size() == n ? static_cast<double>(v[i]) : fallback; };
    const armature::Vec3 t(get(node.InitialTranslation, 3, 0, 0),
      get(node.InitialTranslation, 3, 0, 1),
      get(node.InitialTranslation, 3, 0, 2));
    const armature::Vec3 s(get(node.InitialScale, 3, 1, 0),
      get(node.InitialScale, 3, 1, 1),
      get(node.InitialScale, 3, 1, 2));
    const double q[4] = { get(node.InitialRotation, 4, 0, 0),
      get(node.InitialRotation, 4, 0, 1),
      get(node.InitialRotation, 4, 0, 2),
      get(node.InitialRotation, 4, 1, 3) };
    armature::Quat r = armature::QuatFromXYZW(q);
    const double len = glm::length(r);
    if (!(len > 1e-12) || !std::isfinite(len))
    {
      return this->NodeLabel(index) + " has a zero or non-finite rotation quaternion";
    }
    // glTF requires unit quaternions; normalising absorbs the rounding of 32-bit storage.
    local = armature::ComposeTRS(t, r / len, s);
    return std::string();
  }

  std::string BuildSkeleton()
  {
    const Loader::Model& m = this->Model;
    if (m.Nodes.empty())
    {
      return "the file has no nodes, so there is no skeleton";
    }
    std::vector<armature::GLTFNode> nodes(m.Nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      nodes[i].Name = m.Nodes[i].Name;
      nodes[i].Children = m.Nodes[i].Children;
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
            armature::gltf::ComponentTypeName(ibm.ComponentType) + " " +
            armature::gltf::TypeName(ibm.Type);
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
    std::string e = armature::MapGLTFSkeleton(nodes, skins, this->Mapping);
    if (!e.empty())
    {
      return e;
    }
    armature::Skeleton& rest = this->Doc.Rest;
    rest.Names = this->Mapping.Names;
    rest.Parents = this->Mapping.Parents;
    rest.RestLocal = this->Mapping.RestLocal;
    rest.InverseBind = this->Mapping.InverseBind;
    e = rest.Finalize();
    if (!e.empty())
    {
      return "the skeleton is invalid: " + e;
    }
    for (std::size_t s = 0; s < skins.size(); ++s)
    {
      this->Doc.Skins.push_back({ skins[s].Name, this->Mapping.SkinJoints[s] });
    }
    armature::vtk::WriteSkeleton(rest, this->Doc.Skeleton);
    vtkNew<vtkIntArray> node;
    node->SetName("GLTFNode");
    node->SetNumberOfTuples(static_cast<vtkIdType>(rest.size()));
    for (std::size_t j = 0; j < rest.size(); ++j)
    {
      node->SetValue(static_cast<vtkIdType>(j), this->Mapping.JointNode[j]);
    }
    this->Doc.Skeleton->GetPointData()->AddArray(node);
    return std::string();
  }

  /// Nodes reachable from the default scene (all nodes when the file has no scene).
  std::vector<char> SceneNodes() const
  {
    const Loader::Model& m = this->Model;
    std::vector<char> in(m.Nodes.size(), m.Scenes.empty() ? 1 : 0);
    if (m.Scenes.empty())
    {
      return in;
    }
    const std::size_t scene =
      m.DefaultScene >= 0 && m.DefaultScene < static_cast<int>(m.Scenes.size()) ? m.DefaultScene
                                                                                : 0;
    std::vector<int> stack;
    for (const unsigned int root : m.Scenes[scene].Nodes)
    {
      stack.push_back(static_cast<int>(root));
    }
    while (!stack.empty())
    {
      const int node = stack.back();
      stack.pop_back();
      // The hierarchy was checked (no cycle, one parent), so each node is reached once.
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

  std::string BuildMeshes()
  {
    const Loader::Model& m = this->Model;
    const std::vector<char> inScene = this->SceneNodes();
    for (std::size_t n = 0; n < m.Nodes.size(); ++n)
    {
      const Loader::Node& node = m.Nodes[n];
      if (!inScene[n] || node.Mesh < 0)
      {
        continue;
      }
      const std::string label = this->NodeLabel(static_cast<int>(n));
      if (node.Mesh >= static_cast<int>(m.Meshes.size()))
      {
        return label + " uses mesh " + std::to_string(node.Mesh) +
          ", which does not exist (the file has " + std::to_string(m.Meshes.size()) + " meshes)";
      }
      if (node.Skin < 0)
      {
        ++this->Doc.UnskinnedMeshNodes;
        continue;
      }
      if (node.Skin >= static_cast<int>(m.Skins.size()))
      {
        return label + " uses skin " + std::to_string(node.Skin) +
          ", which does not exist (the file has " + std::to_string(m.Skins.size()) + " skins)";
      }
      const Loader::Mesh& mesh = m.Meshes[static_cast<std::size_t>(node.Mesh)];
      for (std::size_t p = 0; p < mesh.Primitives.size(); ++p)
      {
        vtkNew<vtkPolyData> block;
        PrimitiveInfo info;
        info.Name = (mesh.Name.empty() ? "mesh" + std::to_string(node.Mesh) : mesh.Name) + "/" +
          std::to_string(p);
        std::string e = this->BuildPrimitive(mesh.Primitives[p],
          node.Skin,
          "mesh " + std::to_string(node.Mesh) + Quoted(mesh.Name) + " primitive " +
            std::to_string(p),
          block,
          info);
        if (!e.empty())
        {
          return e;
        }
        const unsigned int b = this->Doc.Mesh->GetNumberOfBlocks();
        this->Doc.Mesh->SetBlock(b, block);
        this->Doc.Mesh->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), info.Name.c_str());
        this->Doc.Primitives.push_back(info);
      }
    }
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
      case 5: // TRIANGLE_STRIP
        if (count >= 3)
        {
          cells->InsertNextCell(count, index.data());
        }
        pd->SetStrips(cells);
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
      return label + " POSITION must be VEC3, not " + armature::gltf::TypeName(pos.Type);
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
    info.MorphTargets = static_cast<int>(prim.Targets.size());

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

    e = this->BuildInfluences(attributes, skinIndex, label, pd, info);
    if (!e.empty())
    {
      return e;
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
        out->SetTangents(ToArray(a.second, "Tangents"));
      }
      else if (name == "TEXCOORD_0")
      {
        out->SetTCoords(ToArray(a.second, name));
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
      this->Mapping.SkinJoints[static_cast<std::size_t>(skinIndex)];
    const std::size_t nv = attributes["POSITION"].Count;
    const std::size_t numberOfJoints = this->Mapping.Names.size();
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
          armature::gltf::ComponentTypeName(ja.ComponentType) +
          (ja.Normalized ? " normalized" : "");
      }
      if (wa.IsInteger() && !wa.Normalized)
      {
        this->Doc.Warnings.push_back(label + " " + wn + " stores " +
          armature::gltf::ComponentTypeName(wa.ComponentType) +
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

  std::string BuildChannel(const Loader::Animation& animation,
    std::size_t c,
    const std::string& label,
    armature::AnimationClip& clip,
    int& morphChannels)
  {
    const Loader::Model& m = this->Model;
    const Loader::Animation::Channel& ch = animation.Channels[c];
    if (ch.Sampler < 0 || ch.Sampler >= static_cast<int>(animation.Samplers.size()))
    {
      return label + " uses sampler " + std::to_string(ch.Sampler) + ", which does not exist (" +
        std::to_string(animation.Samplers.size()) + " samplers)";
    }
    if (ch.TargetPath == Loader::Animation::Channel::PathType::WEIGHTS)
    {
      ++morphChannels; // morph targets are not applied (yet)
      return std::string();
    }
    if (ch.TargetNode < 0)
    {
      return std::string(); // glTF: a channel without a target node is ignored
    }
    if (ch.TargetNode >= static_cast<int>(m.Nodes.size()))
    {
      return label + " targets node " + std::to_string(ch.TargetNode) +
        ", which does not exist (the file has " + std::to_string(m.Nodes.size()) + " nodes)";
    }
    const std::vector<int>& targets =
      this->Mapping.NodeJoints[static_cast<std::size_t>(ch.TargetNode)];
    if (targets.empty())
    {
      return std::string(); // a node outside the skeleton cannot move the character
    }
    armature::AnimationChannel channel;
    const char* pathName = "rotation";
    int components = 4;
    switch (ch.TargetPath)
    {
      case Loader::Animation::Channel::PathType::TRANSLATION:
        channel.Path = armature::TrackPath::Translation;
        pathName = "translation";
        components = 3;
        break;
      case Loader::Animation::Channel::PathType::SCALE:
        channel.Path = armature::TrackPath::Scale;
        pathName = "scale";
        components = 3;
        break;
      default:
        channel.Path = armature::TrackPath::Rotation;
        break;
    }
    const Loader::Animation::Sampler& sampler =
      animation.Samplers[static_cast<std::size_t>(ch.Sampler)];
    switch (sampler.Interpolation)
    {
      case Loader::Animation::Sampler::InterpolationMode::STEP:
        channel.Mode = armature::Interpolation::Step;
        break;
      case Loader::Animation::Sampler::InterpolationMode::CUBICSPLINE:
        channel.Mode = armature::Interpolation::CubicSpline;
        break;
      default:
        channel.Mode = armature::Interpolation::Linear;
        break;
    }
    const std::string what =
      label + " (" + pathName + " of " + this->NodeLabel(ch.TargetNode) + ")";
    AccessorValues input;
    AccessorValues output;
    std::string e = ReadAccessor(m, static_cast<int>(sampler.Input), input);
    if (!e.empty())
    {
      return what + " input: " + e;
    }
    e = ReadAccessor(m, static_cast<int>(sampler.Output), output);
    if (!e.empty())
    {
      return what + " output: " + e;
    }
    if (input.Type != Loader::AccessorType::SCALAR || input.IsInteger())
    {
      return what + " input must be FLOAT SCALAR key times";
    }
    if (output.Components != components || output.Type == Loader::AccessorType::MAT2)
    {
      return what + " output must be VEC" + std::to_string(components) + ", not " +
        armature::gltf::TypeName(output.Type);
    }
    const std::size_t perKey = channel.Mode == armature::Interpolation::CubicSpline ? 3 : 1;
    if (output.Count != perKey * input.Count)
    {
      return what + " has " + std::to_string(input.Count) + " key times but " +
        std::to_string(output.Count) + " output values (expected " +
        std::to_string(perKey * input.Count) + ")";
    }
    channel.Times = input.Values;
    channel.Values = output.Values;
    // Rotation keys are kept as stored: SampleTrack slerps them and normalises the result,
    // which is what VTK's reader does too. (Normalising the keys first would differ by up to
    // the keys' deviation from unit length, 2e-4 in SimpleSkin.gltf.)
    e = armature::ValidateTrack(channel.View());
    if (!e.empty())
    {
      return what + ": " + e;
    }
    for (const int joint : targets)
    {
      channel.Joint = joint;
      clip.Channels.push_back(channel);
    }
    return std::string();
  }

  std::string BuildClips()
  {
    const Loader::Model& m = this->Model;
    for (std::size_t a = 0; a < m.Animations.size(); ++a)
    {
      const Loader::Animation& animation = m.Animations[a];
      const std::string label = "animation " + std::to_string(a) + Quoted(animation.Name);
      AnimationInfo info;
      info.Name = animation.Name.empty() ? "animation" + std::to_string(a) : animation.Name;
      if (animation.Channels.empty())
      {
        return label + " has no channels";
      }
      armature::AnimationClip clip;
      clip.Name = info.Name;
      for (std::size_t c = 0; c < animation.Channels.size(); ++c)
      {
        std::string e = this->BuildChannel(
          animation, c, label + " channel " + std::to_string(c), clip, info.MorphChannels);
        if (!e.empty())
        {
          return e;
        }
      }
      this->Doc.Animations.push_back(info);
      if (clip.Channels.empty())
      {
        continue; // morph weights only, or nodes outside the skeleton: nothing to pose
      }
      armature::ClipSampler check;
      const std::string e = check.Prepare(clip, this->Doc.Rest.RestLocal);
      if (!e.empty())
      {
        return label + ": " + e;
      }
      this->Doc.Clips.push_back(std::move(clip));
      this->Doc.ClipInfos.push_back({ static_cast<int>(a), info.MorphChannels });
    }
    armature::vtk::WriteClips(this->Doc.Clips, this->Doc.Skeleton->GetFieldData());
    return std::string();
  }
};

} // namespace

struct vtkGLTFCharacterReader::vtkInternals
{
  std::string LoadedFile;
  long LoadedTime = -1;
  bool LoadedNormalize = true;
  std::unique_ptr<Document> Doc;
  int PlayingClip = -1;
};

vtkGLTFCharacterReader::vtkGLTFCharacterReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkGLTFCharacterReader::~vtkGLTFCharacterReader()
{
  this->SetFileName(nullptr);
  delete[] this->ActiveClipName;
}

void vtkGLTFCharacterReader::SetActiveClip(int index)
{
  if (this->ActiveClip != index || this->ActiveClipName)
  {
    this->ActiveClip = index;
    delete[] this->ActiveClipName;
    this->ActiveClipName = nullptr;
    this->Modified();
  }
}

void vtkGLTFCharacterReader::SetActiveClipName(const char* name)
{
  const bool none = !name || !*name;
  if (none && !this->ActiveClipName)
  {
    return;
  }
  if (!none && this->ActiveClipName && std::string(name) == this->ActiveClipName)
  {
    return;
  }
  delete[] this->ActiveClipName;
  this->ActiveClipName = nullptr;
  if (!none)
  {
    const std::size_t n = std::char_traits<char>::length(name);
    this->ActiveClipName = new char[n + 1];
    std::copy(name, name + n + 1, this->ActiveClipName);
  }
  this->Modified();
}

int vtkGLTFCharacterReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkMultiBlockDataSet" : "vtkPolyData");
  return 1;
}

vtkMultiBlockDataSet* vtkGLTFCharacterReader::GetMeshOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkGLTFCharacterReader::GetSkeletonOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

bool vtkGLTFCharacterReader::Load()
{
  vtkInternals& in = *this->Internals;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return false;
  }
  const std::string file = this->FileName;
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    vtkErrorMacro("cannot open glTF file '" << file << "'");
    in.Doc.reset();
    in.LoadedFile.clear();
    return false;
  }
  const long mtime = vtksys::SystemTools::ModifiedTime(file);
  if (in.Doc && in.LoadedFile == file && in.LoadedTime == mtime &&
    in.LoadedNormalize == this->NormalizeWeights)
  {
    return true;
  }
  in.Doc.reset();
  in.LoadedFile.clear();

  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(file));
  if (ext != ".gltf" && ext != ".glb")
  {
    vtkErrorMacro("'" << file << "' is not a glTF file (expected the extension .gltf or .glb)");
    return false;
  }

  vtkNew<vtkGLTFDocumentLoader> loader;
  vtkNew<LoaderMessages> messages;
  loader->AddObserver(vtkCommand::ErrorEvent, messages);
  loader->AddObserver(vtkCommand::WarningEvent, messages);
  auto fail = [&](const std::string& what)
  {
    vtkErrorMacro("cannot read glTF file '" << file << "': " << what);
    return false;
  };
  // VTK's loader reads the JSON with jsoncpp, whose accessors throw on a value of the wrong
  // type (a document that is an array, "nodes" an object, a count given as a string...):
  // every loader call is guarded, and an exception is a read error.
  std::string thrown;
  auto guarded = [&thrown](auto&& call) -> bool
  {
    try
    {
      return call();
    }
    catch (const std::exception& e)
    {
      thrown = e.what();
    }
    catch (...)
    {
      thrown = "unknown exception";
    }
    return false;
  };
  auto notGLTF = [&thrown]()
  { return "not a valid glTF 2.0 document (" + thrown + ")"; };
  std::string documentError;
  if (!guarded(
        [&]
        {
          documentError = armature::gltf::CheckDocumentForLoader(file, ext == ".glb");
          return true;
        }))
  {
    return fail(notGLTF());
  }
  if (!documentError.empty())
  {
    return fail(documentError);
  }
  if (!guarded([&] { return loader->LoadModelMetaDataFromFile(file); }) ||
    !messages->Errors.empty())
  {
    return fail(!thrown.empty()     ? notGLTF()
        : messages->Errors.empty() ? "not a valid glTF 2.0 document"
                                   : messages->Joined());
  }
  std::shared_ptr<Loader::Model> model = loader->GetInternalModel();
  if (!model)
  {
    return fail("the loader returned no model");
  }
  // Let the loader load the buffers only (see ArmatureGLTFAccessor.h for why): its own
  // extraction of meshes, animations, skins and images is skipped by handing it a model
  // without them, and they are put back afterwards.
  std::vector<Loader::Mesh> meshes;
  std::vector<Loader::Animation> animations;
  std::vector<Loader::Skin> skins;
  std::vector<Loader::Image> images;
  meshes.swap(model->Meshes);
  animations.swap(model->Animations);
  skins.swap(model->Skins);
  images.swap(model->Images);
  std::vector<char> glb;
  if (ext == ".glb" && !guarded([&] { return loader->LoadFileBuffer(file, glb); }))
  {
    return fail(!thrown.empty()     ? notGLTF()
        : messages->Errors.empty() ? "no binary chunk"
                                   : messages->Joined());
  }
  std::string bufferError;
  if (!guarded(
        [&]
        {
          bufferError = armature::gltf::CheckEmbeddedBufferLengths(*model);
          return true;
        }))
  {
    return fail(notGLTF());
  }
  if (!bufferError.empty())
  {
    return fail(bufferError);
  }
  const bool loaded = guarded([&] { return loader->LoadModelData(glb); });
  if (!thrown.empty())
  {
    return fail(notGLTF());
  }
  if (!glb.empty() && model->Buffers.size() >= 2 && model->Buffers[1].empty())
  {
    // VTK 9.1 stores the GLB chunk as buffer 0 and then appends an empty copy of the JSON's
    // buffer 0 (which has no uri), shifting every further buffer by one. Buffers have at
    // least one byte in glTF, so an empty one is that copy.
    model->Buffers.erase(model->Buffers.begin() + 1);
  }
  meshes.swap(model->Meshes);
  animations.swap(model->Animations);
  skins.swap(model->Skins);
  images.swap(model->Images);
  if (!loaded || !messages->Errors.empty())
  {
    // The loader's message names the buffer but not the usual cause.
    const std::string why = messages->Joined();
    return fail(why.empty()                           ? "cannot load its buffers"
        : why.find("buffer.uri") != std::string::npos ? why +
          " (an external buffer file is missing, or its size differs from the declared "
          "byteLength)"
                                                      : why);
  }
  for (const std::string& w : messages->Warnings)
  {
    vtkWarningMacro("'" << file << "': " << w);
  }

  std::unique_ptr<Document> doc(new Document);
  DocumentBuilder builder(*model, this->NormalizeWeights, *doc);
  const std::string error = builder.Build();
  if (!error.empty())
  {
    return fail(error);
  }
  for (const std::string& w : doc->Warnings)
  {
    vtkWarningMacro("'" << file << "': " << w);
  }
  if (doc->UnskinnedMeshNodes > 0)
  {
    vtkWarningMacro("'" << file << "': " << doc->UnskinnedMeshNodes
                        << " mesh node(s) without a skin are not part of the output (only skinned "
                           "meshes are read)");
  }
  in.Doc = std::move(doc);
  in.LoadedFile = file;
  in.LoadedTime = mtime;
  in.LoadedNormalize = this->NormalizeWeights;
  return true;
}

int vtkGLTFCharacterReader::ResolveActiveClip()
{
  const Document& doc = *this->Internals->Doc;
  const int n = static_cast<int>(doc.Clips.size());
  if (this->ActiveClipName)
  {
    const int found = this->FindClip(this->ActiveClipName);
    if (found < 0)
    {
      std::string names;
      for (const auto& c : doc.Clips)
      {
        names += (names.empty() ? "'" : ", '") + c.Name + "'";
      }
      vtkErrorMacro("'" << this->FileName << "' has no clip named '" << this->ActiveClipName
                        << "' (clips: " << (names.empty() ? "none" : names) << ")");
      return -2;
    }
    return found;
  }
  if (this->ActiveClip < -1 || (this->ActiveClip >= n && !(this->ActiveClip == 0 && n == 0)))
  {
    vtkErrorMacro("ActiveClip is " << this->ActiveClip << " but '" << this->FileName << "' has "
                                   << n << " clip(s)");
    return -2;
  }
  return this->ActiveClip < n ? this->ActiveClip : -1;
}

int vtkGLTFCharacterReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  const int clip = this->ResolveActiveClip();
  if (clip < -1)
  {
    return 0;
  }
  this->Internals->PlayingClip = clip;
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
    if (clip >= 0)
    {
      const armature::AnimationClip& c =
        this->Internals->Doc->Clips[static_cast<std::size_t>(clip)];
      const std::vector<double> times = c.KeyTimes();
      double range[2];
      c.TimeRange(range);
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(),
        times.data(),
        static_cast<int>(times.size()));
      outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    }
  }
  return 1;
}

int vtkGLTFCharacterReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* meshInfo = outputVector->GetInformationObject(0);
  vtkInformation* skeletonInfo = outputVector->GetInformationObject(1);
  vtkMultiBlockDataSet* mesh = vtkMultiBlockDataSet::GetData(meshInfo);
  vtkPolyData* skeleton = vtkPolyData::GetData(skeletonInfo);
  const Document* doc = this->Internals->Doc.get();
  if (!doc || !mesh || !skeleton)
  {
    vtkErrorMacro("no glTF file loaded");
    return 0;
  }
  const auto timeKey = vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP();

  // Port 0: the bind-pose mesh, shared with the cache (downstream filters do not modify it).
  mesh->ShallowCopy(doc->Mesh);
  mesh->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  if (meshInfo->Has(timeKey))
  {
    // Same mesh at every time; stamping the request keeps the executive from re-running.
    mesh->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), meshInfo->Get(timeKey));
  }

  // Port 1: the skeleton posed at its requested time.
  armature::Skeleton pose = doc->Rest;
  skeleton->ShallowCopy(doc->Skeleton);
  skeleton->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
  const int clip = this->Internals->PlayingClip;
  if (clip >= 0 && clip < static_cast<int>(doc->Clips.size()))
  {
    const armature::AnimationClip& c = doc->Clips[static_cast<std::size_t>(clip)];
    double range[2];
    c.TimeRange(range);
    const double time = skeletonInfo->Has(timeKey) ? skeletonInfo->Get(timeKey)
      : meshInfo->Has(timeKey)                     ? meshInfo->Get(timeKey)
                                                   : range[0];
    const std::string error = armature::vtk::PoseFromClip(c, time, pose);
    if (!error.empty())
    {
      vtkErrorMacro("'" << this->FileName << "': " << error);
      return 0;
    }
    skeleton->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  }
  armature::vtk::WriteSkeleton(pose, skeleton);
  return 1;
}

int vtkGLTFCharacterReader::GetNumberOfClips() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Clips.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetClipName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Clips.size())
    ? doc->Clips[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

int vtkGLTFCharacterReader::FindClip(const char* name) const
{
  const Document* doc = this->Internals->Doc.get();
  for (int c = 0; doc && name && c < static_cast<int>(doc->Clips.size()); ++c)
  {
    if (doc->Clips[static_cast<std::size_t>(c)].Name == name)
    {
      return c;
    }
  }
  return -1;
}

void vtkGLTFCharacterReader::GetClipTimeRange(int index, double range[2]) const
{
  range[0] = range[1] = 0.0;
  const Document* doc = this->Internals->Doc.get();
  if (doc && index >= 0 && index < static_cast<int>(doc->Clips.size()))
  {
    doc->Clips[static_cast<std::size_t>(index)].TimeRange(range);
  }
}

int vtkGLTFCharacterReader::GetClipNumberOfChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Clips.size())
    ? static_cast<int>(doc->Clips[static_cast<std::size_t>(index)].Channels.size())
    : 0;
}

int vtkGLTFCharacterReader::GetClipNumberOfMorphWeightChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->ClipInfos.size())
    ? doc->ClipInfos[static_cast<std::size_t>(index)].MorphChannels
    : 0;
}

int vtkGLTFCharacterReader::GetClipAnimationIndex(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->ClipInfos.size())
    ? doc->ClipInfos[static_cast<std::size_t>(index)].Animation
    : -1;
}

int vtkGLTFCharacterReader::GetNumberOfAnimations() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Animations.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetAnimationName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Animations.size())
    ? doc->Animations[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

int vtkGLTFCharacterReader::GetAnimationNumberOfMorphWeightChannels(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Animations.size())
    ? doc->Animations[static_cast<std::size_t>(index)].MorphChannels
    : 0;
}

int vtkGLTFCharacterReader::GetNumberOfSkins() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Skins.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetSkinName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Skins.size())
    ? doc->Skins[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

void vtkGLTFCharacterReader::GetSkinJoints(int index, vtkIdList* joints) const
{
  if (!joints)
  {
    return;
  }
  joints->Reset();
  const Document* doc = this->Internals->Doc.get();
  if (doc && index >= 0 && index < static_cast<int>(doc->Skins.size()))
  {
    for (const int j : doc->Skins[static_cast<std::size_t>(index)].Joints)
    {
      joints->InsertNextId(j);
    }
  }
}

int vtkGLTFCharacterReader::GetNumberOfPrimitives() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? static_cast<int>(doc->Primitives.size()) : 0;
}

const char* vtkGLTFCharacterReader::GetPrimitiveName(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Name.c_str()
    : nullptr;
}

vtkIdType vtkGLTFCharacterReader::GetPrimitiveNumberOfPoints(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Points
    : 0;
}

int vtkGLTFCharacterReader::GetPrimitiveNumberOfInfluenceSets(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].Sets
    : 0;
}

int vtkGLTFCharacterReader::GetPrimitiveNumberOfMorphTargets(int index) const
{
  const Document* doc = this->Internals->Doc.get();
  return doc && index >= 0 && index < static_cast<int>(doc->Primitives.size())
    ? doc->Primitives[static_cast<std::size_t>(index)].MorphTargets
    : 0;
}

int vtkGLTFCharacterReader::GetNumberOfUnskinnedMeshNodes() const
{
  const Document* doc = this->Internals->Doc.get();
  return doc ? doc->UnskinnedMeshNodes : 0;
}

void vtkGLTFCharacterReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "ActiveClipName: " << (this->ActiveClipName ? this->ActiveClipName : "(none)")
     << "\n";
  os << indent << "NormalizeWeights: " << (this->NormalizeWeights ? "On" : "Off") << "\n";
  os << indent << "NumberOfClips: " << this->GetNumberOfClips() << "\n";
  os << indent << "NumberOfAnimations: " << this->GetNumberOfAnimations() << "\n";
  os << indent << "NumberOfSkins: " << this->GetNumberOfSkins() << "\n";
  os << indent << "NumberOfPrimitives: " << this->GetNumberOfPrimitives() << "\n";
  os << indent
     << "NumberOfJoints: " << (this->Internals->Doc ? this->Internals->Doc->Rest.size() : 0)
     << "\n";
}
