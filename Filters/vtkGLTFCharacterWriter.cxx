// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGLTFCharacterWriter.h"

#include "ArmatureGLTFBuilder.h"
#include "ArmatureImageIO.h"
#include "ArmatureInfluenceIO.h"
#include "ArmatureSkeletonIO.h"
#include "ArmatureTimeIO.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

vtkStandardNewMacro(vtkGLTFCharacterWriter);

namespace
{

using armature::AnimationChannel;
using armature::AnimationClip;
using armature::Interpolation;
using armature::Mat4;
using armature::Quat;
using armature::TrackPath;
using armature::Vec3;
namespace gltf = armature::gltf;

const char* const PathNames[4] = { "translation", "rotation", "scale", "weights" };
const char* const ModeNames[3] = { "STEP", "LINEAR", "CUBICSPLINE" };

/// Whether every double of `exact` is its float in `stored` (then float32 loses nothing).
bool RoundsExactly(const std::vector<double>& exact, const std::vector<float>& stored)
{
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    if (static_cast<double>(stored[i]) != exact[i])
    {
      return false;
    }
  }
  return true;
}

std::vector<float> ColumnMajor(const Mat4& m)
{
  std::vector<float> out(16);
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      out[4 * c + r] = static_cast<float>(m[c][r]);
    }
  }
  return out;
}

Json::Value JsonArray(const double* v, int n)
{
  Json::Value a(Json::arrayValue);
  for (int i = 0; i < n; ++i)
  {
    a.append(v[i]);
  }
  return a;
}

/// One block of the mesh input with the name it had (empty when none).
struct Block
{
  vtkPolyData* Data = nullptr;
  std::string Name;
};

/// The mesh's glTF name and the block's primitive index from a "<mesh>/<k>" block name.
void SplitBlockName(const std::string& name, std::size_t block, std::string& mesh, int& primitive)
{
  const std::size_t slash = name.rfind('/');
  if (slash != std::string::npos && slash + 1 < name.size() &&
    name.find_first_not_of("0123456789", slash + 1) == std::string::npos)
  {
    mesh = name.substr(0, slash);
    primitive = std::stoi(name.substr(slash + 1));
    return;
  }
  mesh = name.empty() ? "mesh" + std::to_string(block) : name;
  primitive = -1;
}

/// The active array of an attribute, else the array named `name`, with `components`
/// components (any of them when the list is empty).
vtkDataArray* FindAttribute(vtkDataArray* active, vtkPointData* pd, const char* name)
{
  if (active)
  {
    return active;
  }
  return pd->GetArray(name);
}

class DocumentWriter
{
public:
  gltf::Builder Doc;
  std::string Error;
  std::vector<std::string> Warnings;

  /// Nodes and the skin; returns the root nodes of the scene.
  bool AddSkeleton(const armature::Skeleton& sk, Json::Value& sceneNodes)
  {
    const std::size_t n = sk.size();
    Json::Value& nodes = this->Doc.Root["nodes"];
    nodes = Json::Value(Json::arrayValue);
    std::vector<int> roots;
    for (std::size_t j = 0; j < n; ++j)
    {
      Json::Value node;
      node["name"] = sk.Names[j];
      Vec3 t, s;
      Quat r;
      if (armature::DecomposeTRS(sk.RestLocal[j], t, r, s))
      {
        r = glm::normalize(r);
        double q[4];
        armature::QuatToXYZW(r, q);
        if (t != Vec3(0.0))
        {
          node["translation"] = JsonArray(&t[0], 3);
        }
        if (q[0] != 0 || q[1] != 0 || q[2] != 0 || q[3] != 1)
        {
          node["rotation"] = JsonArray(q, 4);
        }
        if (s != Vec3(1.0))
        {
          node["scale"] = JsonArray(&s[0], 3);
        }
      }
      else
      {
        this->Matrix[j] = true;
        Json::Value m(Json::arrayValue);
        for (int c = 0; c < 4; ++c)
        {
          for (int r4 = 0; r4 < 4; ++r4)
          {
            m.append(sk.RestLocal[j][c][r4]);
          }
        }
        node["matrix"] = m;
      }
      nodes.append(node);
    }
    for (std::size_t j = 0; j < n; ++j)
    {
      if (sk.Parents[j] < 0)
      {
        roots.push_back(static_cast<int>(j));
      }
      else
      {
        nodes[sk.Parents[j]]["children"].append(static_cast<int>(j));
      }
    }
    if (roots.size() == 1)
    {
      sceneNodes.append(roots[0]);
    }
    else
    {
      // glTF wants the joints of a skin under one root node.
      Json::Value top;
      for (int r : roots)
      {
        top["children"].append(r);
      }
      nodes.append(top);
      sceneNodes.append(static_cast<int>(n));
    }
    std::vector<float> ibm;
    ibm.reserve(16 * n);
    Json::Value skin;
    for (std::size_t j = 0; j < n; ++j)
    {
      const std::vector<float> m = ColumnMajor(sk.InverseBind[j]);
      const std::vector<float> rest = ColumnMajor(sk.RestLocal[j]);
      // Finite doubles beyond FLT_MAX (a BVH OFFSET of 1e39) would be written as infinity
      // (or as a node translation no reader can hold in a float).
      for (std::size_t k = 0; k < 16; ++k)
      {
        if (!std::isfinite(m[k]) || !std::isfinite(rest[k]))
        {
          this->Error = "joint " + std::to_string(j) + " ('" + sk.Names[j] +
            "'): its rest transform or inverse bind has an entry beyond the float range glTF "
            "stores";
          return false;
        }
      }
      ibm.insert(ibm.end(), m.begin(), m.end());
      skin["joints"].append(static_cast<int>(j));
    }
    skin["inverseBindMatrices"] = this->Doc.AddFloats(ibm, "MAT4", 16, 0, false);
    this->Doc.Root["skins"].append(skin);
    return true;
  }

  std::vector<bool> Matrix;

  /// One primitive (the JSON object) from a block, or false with Error set. Every array is
  /// checked here; the accessors' bytes are produced from the block when the file is written.
  bool AddPrimitive(vtkPolyData* pd,
    const std::string& label,
    std::size_t joints,
    Json::Value& primitive,
    bool& skinned)
  {
    const vtkIdType np = pd->GetNumberOfPoints();
    if (pd->GetNumberOfVerts() || pd->GetNumberOfLines() || pd->GetNumberOfStrips())
    {
      this->Error = label + " has vertex, line or strip cells; only polygons are written";
      return false;
    }
    std::size_t triangles = 0;
    {
      auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
      {
        vtkIdType size;
        const vtkIdType* ids;
        it->GetCurrentCell(size, ids);
        if (size < 3)
        {
          this->Error = label + " polygon " + std::to_string(it->GetCurrentCellId()) + " has " +
            std::to_string(size) + " points";
          return false;
        }
        triangles += static_cast<std::size_t>(size - 2);
      }
    }
    if (triangles == 0)
    {
      this->Error = label + " has no polygons";
      return false;
    }
    const int indexType =
      np <= 65535 ? gltf::COMPONENT_UNSIGNED_SHORT : gltf::COMPONENT_UNSIGNED_INT;
    primitive["indices"] = this->Doc.AddStream(3 * triangles,
      indexType,
      "SCALAR",
      1,
      gltf::TARGET_ELEMENT_ARRAY_BUFFER,
      false,
      FanIndices(pd->GetPolys(), indexType == gltf::COMPONENT_UNSIGNED_SHORT ? 2 : 4));
    primitive["mode"] = 4;
    Json::Value& attributes = primitive["attributes"];

    for (vtkIdType v = 0; v < np; ++v)
    {
      double p[3];
      pd->GetPoint(v, p);
      for (int c = 0; c < 3; ++c)
      {
        if (!std::isfinite(p[c]))
        {
          this->Error = label + " point " + std::to_string(v) + " is not finite";
          return false;
        }
      }
    }
    attributes["POSITION"] = this->AddFloatStream(np,
      3,
      "VEC3",
      true,
      [pd](vtkIdType v, float* out)
      {
        double p[3];
        pd->GetPoint(v, p);
        for (int c = 0; c < 3; ++c)
        {
          out[c] = static_cast<float>(p[c]);
        }
      });

    vtkPointData* point = pd->GetPointData();
    if (vtkDataArray* normals = FindAttribute(point->GetNormals(), point, "Normals"))
    {
      if (this->UnitVectors(normals, label, "normals", 3))
      {
        attributes["NORMAL"] = this->AddFloatStream(np, 3, "VEC3", false, UnitVector(normals, 3));
      }
    }
    if (vtkDataArray* tangents = FindAttribute(point->GetTangents(), point, "Tangents"))
    {
      if (this->UnitVectors(tangents, label, "tangents", 4))
      {
        attributes["TANGENT"] = this->AddFloatStream(np, 4, "VEC4", false, UnitVector(tangents, 4));
      }
    }
    for (int t = 0;; ++t)
    {
      const std::string name = "TEXCOORD_" + std::to_string(t);
      vtkDataArray* a = point->GetArray(name.c_str());
      if (!a && t == 0)
      {
        a = point->GetTCoords();
      }
      if (!a || a->GetNumberOfComponents() != 2)
      {
        break;
      }
      if (!this->Finite(a, label, name))
      {
        return false;
      }
      // The data contract's (u, 1 - v) (VTK's texture origin, as vtkGLTFCharacterReader gives
      // them) back to glTF's v, whose origin is the image's top-left corner.
      attributes[name] = this->AddFloatStream(np,
        2,
        "VEC2",
        false,
        [a](vtkIdType v, float* out)
        {
          out[0] = static_cast<float>(a->GetComponent(v, 0));
          out[1] = 1.0f - static_cast<float>(a->GetComponent(v, 1));
        });
    }
    vtkDataArray* color = point->GetArray("COLOR_0");
    if (!color)
    {
      color = point->GetScalars();
    }
    if (color && color->GetName() && std::string(color->GetName()).rfind("JOINTS_", 0) == 0)
    {
      color = nullptr;
    }
    if (color && (color->GetNumberOfComponents() == 3 || color->GetNumberOfComponents() == 4))
    {
      this->AddColor(color, label, attributes);
    }

    skinned = point->GetArray("JOINTS_0") || point->GetArray("WEIGHTS_0");
    if (skinned)
    {
      return this->AddInfluences(pd, label, joints, attributes);
    }
    return true;
  }

  /// A float accessor of `n` elements of `nc` components, each produced by `tuple` (called
  /// once more per element for `bounds`, the min and max of the stored values).
  int AddFloatStream(vtkIdType n,
    int nc,
    const char* type,
    bool bounds,
    const std::function<void(vtkIdType, float*)>& tuple)
  {
    std::vector<double> lo, hi;
    if (bounds && n > 0)
    {
      // Floats widen to double exactly: the bounds are the floats' own.
      lo.assign(static_cast<std::size_t>(nc), std::numeric_limits<float>::max());
      hi.assign(static_cast<std::size_t>(nc), -std::numeric_limits<float>::max());
      float x[4];
      for (vtkIdType v = 0; v < n; ++v)
      {
        tuple(v, x);
        for (int c = 0; c < nc; ++c)
        {
          lo[c] = std::min(lo[c], static_cast<double>(x[c]));
          hi[c] = std::max(hi[c], static_cast<double>(x[c]));
        }
      }
    }
    const std::size_t bytes = sizeof(float) * static_cast<std::size_t>(nc);
    return this->Doc.AddStream(
      static_cast<std::size_t>(n),
      gltf::COMPONENT_FLOAT,
      type,
      nc,
      gltf::TARGET_ARRAY_BUFFER,
      false,
      [tuple, bytes](std::size_t first, std::size_t count, unsigned char* out)
      {
        float x[4];
        for (std::size_t i = 0; i < count; ++i, out += bytes)
        {
          tuple(static_cast<vtkIdType>(first) + static_cast<vtkIdType>(i), x);
          std::memcpy(out, x, bytes);
        }
      },
      lo,
      hi);
  }

  /// The triangle fans of `polys` as glTF indices of `size` bytes, produced in order.
  static gltf::ElementFill FanIndices(vtkCellArray* polys, int size)
  {
    struct State
    {
      vtkSmartPointer<vtkCellArrayIterator> It;
      vtkIdType Size = 0;
      const vtkIdType* Ids = nullptr;
      vtkIdType K = 1;
      int Corner = 0;
    };
    auto state = std::make_shared<State>();
    state->It = vtk::TakeSmartPointer(polys->NewIterator());
    state->It->GoToFirstCell();
    state->It->GetCurrentCell(state->Size, state->Ids);
    return [state, size](std::size_t, std::size_t count, unsigned char* out)
    {
      State& s = *state;
      for (std::size_t i = 0; i < count; ++i, out += size)
      {
        const vtkIdType id = s.Corner == 0 ? s.Ids[0] : s.Ids[s.K + s.Corner - 1];
        if (size == 2)
        {
          const std::uint16_t x = static_cast<std::uint16_t>(id);
          std::memcpy(out, &x, 2);
        }
        else
        {
          const std::uint32_t x = static_cast<std::uint32_t>(id);
          std::memcpy(out, &x, 4);
        }
        if (++s.Corner == 3)
        {
          s.Corner = 0;
          if (++s.K + 1 >= s.Size)
          {
            s.K = 1;
            s.It->GoToNextCell();
            if (!s.It->IsDoneWithTraversal())
            {
              s.It->GetCurrentCell(s.Size, s.Ids);
            }
          }
        }
      }
    };
  }

  /// False with Error set when a value of `a` is not finite.
  bool Finite(vtkDataArray* a, const std::string& label, const std::string& name)
  {
    const int nc = a->GetNumberOfComponents();
    for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
    {
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(a->GetComponent(v, c)))
        {
          this->Error = label + " " + name + " of point " + std::to_string(v) + " is not finite";
          return false;
        }
      }
    }
    return true;
  }

  /// Each tuple of `a` as a float 3-vector, unchanged (morph deltas).
  static std::function<void(vtkIdType, float*)> Vector3(vtkDataArray* a)
  {
    return [a](vtkIdType v, float* out)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[c] = static_cast<float>(a->GetComponent(v, c));
      }
    };
  }

  /// Each tuple of `a` as a unit 3-vector (and a w of +-1 for `out` 4).
  static std::function<void(vtkIdType, float*)> UnitVector(vtkDataArray* a, int out)
  {
    return [a, out](vtkIdType v, float* f)
    {
      const int nc = a->GetNumberOfComponents();
      double x[4] = { 0, 0, 0, 1 };
      for (int c = 0; c < nc; ++c)
      {
        x[c] = a->GetComponent(v, c);
      }
      const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      for (int c = 0; c < 3; ++c)
      {
        f[c] = static_cast<float>(x[c] / len);
      }
      if (out == 4)
      {
        f[3] = x[3] < 0 ? -1.0f : 1.0f;
      }
    };
  }

  /// Whether `a` can be written as unit vectors (`out` components); false (with a warning,
  /// the attribute left out) when a vector is zero or not finite.
  bool UnitVectors(vtkDataArray* a, const std::string& label, const char* what, int out)
  {
    const int nc = a->GetNumberOfComponents();
    if (nc != 3 && !(out == 4 && nc == 4))
    {
      this->Warnings.push_back(
        label + " " + what + " have " + std::to_string(nc) + " components; left out");
      return false;
    }
    const vtkIdType n = a->GetNumberOfTuples();
    for (vtkIdType v = 0; v < n; ++v)
    {
      double x[4] = { 0, 0, 0, 1 };
      for (int c = 0; c < nc; ++c)
      {
        x[c] = a->GetComponent(v, c);
      }
      const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      if (!(len > 0) || !std::isfinite(len) || !std::isfinite(x[3]))
      {
        this->Warnings.push_back(label + " " + what + " of point " + std::to_string(v) +
          " is zero or not finite; the " + what + " are left out");
        return false;
      }
    }
    return true;
  }

  void AddColor(vtkDataArray* color, const std::string& label, Json::Value& attributes)
  {
    const int nc = color->GetNumberOfComponents();
    const char* type = nc == 3 ? "VEC3" : "VEC4";
    const vtkIdType n = color->GetNumberOfTuples();
    if (color->GetDataType() == VTK_UNSIGNED_CHAR)
    {
      attributes["COLOR_0"] = this->Doc.AddStream(static_cast<std::size_t>(n),
        gltf::COMPONENT_UNSIGNED_BYTE,
        type,
        nc,
        gltf::TARGET_ARRAY_BUFFER,
        true,
        [color, nc](std::size_t first, std::size_t count, unsigned char* out)
        {
          for (std::size_t i = 0; i < count; ++i)
          {
            for (int c = 0; c < nc; ++c)
            {
              *out++ = static_cast<unsigned char>(
                static_cast<std::uint32_t>(color->GetComponent(first + i, c)));
            }
          }
        });
      return;
    }
    for (vtkIdType v = 0; v < n; ++v)
    {
      for (int c = 0; c < nc; ++c)
      {
        const double x = color->GetComponent(v, c);
        if (!(x >= 0 && x <= 1))
        {
          this->Warnings.push_back(label + " colour of point " + std::to_string(v) +
            " is outside [0, 1]; COLOR_0 is left out");
          return;
        }
      }
    }
    attributes["COLOR_0"] = this->AddFloatStream(n,
      nc,
      type,
      false,
      [color, nc](vtkIdType v, float* out)
      {
        for (int c = 0; c < nc; ++c)
        {
          out[c] = static_cast<float>(color->GetComponent(v, c));
        }
      });
  }

  /// A vertex's influences over all sets: zero weights dropped, a repeated joint's weights
  /// added, sorted by decreasing weight. With `error`, the weights and joints are checked
  /// (false with *error set); without, they are known to be valid.
  static bool Gather(const armature::vtk::InfluenceArrays& arrays,
    vtkIdType v,
    std::size_t joints,
    std::vector<std::pair<int, double>>& list,
    const std::string& label,
    std::string* error)
  {
    list.clear();
    for (std::size_t s = 0; s < arrays.Joints.size(); ++s)
    {
      vtkDataArray* ja = arrays.Joints[s];
      vtkDataArray* wa = arrays.Weights[s];
      for (int c = 0; c < wa->GetNumberOfComponents(); ++c)
      {
        const double w = wa->GetComponent(v, c);
        if (error && (!std::isfinite(w) || w < 0))
        {
          std::ostringstream m;
          m << label << " WEIGHTS_" << s << " of point " << v << " is " << w
            << " (weights must be finite and non-negative)";
          *error = m.str();
          return false;
        }
        if (w == 0)
        {
          continue;
        }
        const double j = ja->GetComponent(v, c);
        if (error && !(j >= 0 && j < static_cast<double>(joints)))
        {
          std::ostringstream m;
          m << label << " JOINTS_" << s << " of point " << v << " is " << j
            << ", outside the skeleton's " << joints << " joints";
          *error = m.str();
          return false;
        }
        const int joint = static_cast<int>(j);
        auto same = std::find_if(list.begin(),
          list.end(),
          [joint](const std::pair<int, double>& p) { return p.first == joint; });
        if (same != list.end())
        {
          same->second += w;
        }
        else
        {
          list.emplace_back(joint, w);
        }
      }
    }
    if (error && list.empty())
    {
      *error = label + " point " + std::to_string(v) +
        " has no influence (all its weights are 0); glTF requires weights summing to 1";
      return false;
    }
    std::sort(list.begin(),
      list.end(),
      [](const std::pair<int, double>& a, const std::pair<int, double>& b)
      { return a.second > b.second || (a.second == b.second && a.first < b.first); });
    return true;
  }

  /// All of a vertex's influences gathered, merged, sorted, normalised; sets of 4.
  bool AddInfluences(vtkPolyData* pd,
    const std::string& label,
    std::size_t joints,
    Json::Value& attributes)
  {
    const vtkIdType np = pd->GetNumberOfPoints();
    armature::vtk::InfluenceArrays arrays;
    std::string e = armature::vtk::ReadInfluenceSets(pd->GetPointData(), np, arrays);
    if (!e.empty())
    {
      this->Error = label + ": " + e;
      return false;
    }
    std::vector<std::pair<int, double>> list;
    std::size_t widest = 1;
    for (vtkIdType v = 0; v < np; ++v)
    {
      if (!Gather(arrays, v, joints, list, label, &this->Error))
      {
        return false;
      }
      widest = std::max(widest, list.size());
    }
    const std::size_t sets = (widest + 3) / 4;
    const int jointType =
      joints <= 256 ? gltf::COMPONENT_UNSIGNED_BYTE : gltf::COMPONENT_UNSIGNED_SHORT;
    // Set s of a vertex: its joints and its weights divided by their sum, the float rounding
    // of the sum going to the largest weight, so the stored sum is 1.
    const auto set = [arrays, joints](vtkIdType v,
                       std::size_t s,
                       std::vector<std::pair<int, double>>& influences,
                       std::uint32_t j[4],
                       float w[4])
    {
      Gather(arrays, v, joints, influences, std::string(), nullptr);
      double sum = 0;
      for (const auto& p : influences)
      {
        sum += p.second;
      }
      double stored = 0;
      float first = 0;
      std::fill(j, j + 4, 0u);
      std::fill(w, w + 4, 0.0f);
      for (std::size_t k = 0; k < influences.size(); ++k)
      {
        const float x = static_cast<float>(influences[k].second / sum);
        stored += x;
        if (k == 0)
        {
          first = x;
        }
        if (k / 4 == s)
        {
          j[k % 4] = static_cast<std::uint32_t>(influences[k].first);
          w[k % 4] = x;
        }
      }
      if (s == 0)
      {
        w[0] = static_cast<float>(first + (1.0 - stored));
      }
    };
    const std::size_t jointBytes = jointType == gltf::COMPONENT_UNSIGNED_BYTE ? 1 : 2;
    for (std::size_t s = 0; s < sets; ++s)
    {
      attributes["JOINTS_" + std::to_string(s)] = this->Doc.AddStream(static_cast<std::size_t>(np),
        jointType,
        "VEC4",
        4,
        gltf::TARGET_ARRAY_BUFFER,
        false,
        [set, s, jointBytes](std::size_t first, std::size_t count, unsigned char* out)
        {
          std::vector<std::pair<int, double>> influences;
          std::uint32_t j[4];
          float w[4];
          for (std::size_t i = 0; i < count; ++i)
          {
            set(static_cast<vtkIdType>(first) + static_cast<vtkIdType>(i), s, influences, j, w);
            for (int c = 0; c < 4; ++c, out += jointBytes)
            {
              if (jointBytes == 1)
              {
                *out = static_cast<std::uint8_t>(j[c]);
              }
              else
              {
                const std::uint16_t x = static_cast<std::uint16_t>(j[c]);
                std::memcpy(out, &x, 2);
              }
            }
          }
        });
      attributes["WEIGHTS_" + std::to_string(s)] = this->Doc.AddStream(static_cast<std::size_t>(np),
        gltf::COMPONENT_FLOAT,
        "VEC4",
        4,
        gltf::TARGET_ARRAY_BUFFER,
        false,
        [set, s](std::size_t first, std::size_t count, unsigned char* out)
        {
          std::vector<std::pair<int, double>> influences;
          std::uint32_t j[4];
          float w[4];
          for (std::size_t i = 0; i < count; ++i, out += sizeof(w))
          {
            set(static_cast<vtkIdType>(first) + static_cast<vtkIdType>(i), s, influences, j, w);
            std::memcpy(out, w, sizeof(w));
          }
        });
    }
    return true;
  }

  /// The images texture slots refer to (the writer's), their names, and the glTF image of
  /// each that is written.
  std::vector<vtkImageData*> Images;
  std::vector<std::string> ImageNames;
  std::map<int, int> WrittenImages;
  std::map<std::array<int, 4>, int> Samplers;
  std::map<std::pair<int, int>, int> Textures;
  std::map<std::string, int> Materials;

  /// The glTF image of image k (encoded on first use), or -1 with Error set.
  int Image(int k)
  {
    const auto found = this->WrittenImages.find(k);
    if (found != this->WrittenImages.end())
    {
      return found->second;
    }
    vtkImageData* image = this->Images[static_cast<std::size_t>(k)];
    const std::string what = "image " + std::to_string(k) +
      (this->ImageNames[k].empty() ? std::string() : " ('" + this->ImageNames[k] + "')");
    std::string bytes;
    const char* mime = "image/png";
    if (auto* encoded = vtkUnsignedCharArray::SafeDownCast(
          image->GetFieldData()->GetAbstractArray("EncodedImage")))
    {
      const unsigned char* u = encoded->GetPointer(0);
      const vtkIdType n = encoded->GetNumberOfValues();
      if (n >= 8 && u[0] == 0x89 && u[1] == 'P' && u[2] == 'N' && u[3] == 'G')
      {
        bytes.assign(reinterpret_cast<const char*>(u), static_cast<std::size_t>(n));
      }
      else if (n >= 3 && u[0] == 0xFF && u[1] == 0xD8 && u[2] == 0xFF)
      {
        bytes.assign(reinterpret_cast<const char*>(u), static_cast<std::size_t>(n));
        mime = "image/jpeg";
      }
    }
    if (bytes.empty())
    {
      int dims[3];
      image->GetDimensions(dims);
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      const int type = scalars ? scalars->GetDataType() : VTK_VOID;
      const int nc = scalars ? scalars->GetNumberOfComponents() : 0;
      if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1 || !scalars ||
        (type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT) || nc < 1 || nc > 4)
      {
        std::ostringstream m;
        m << what << " cannot be encoded as PNG: it is " << dims[0] << " x " << dims[1] << " x "
          << dims[2] << " with "
          << (scalars ? std::to_string(nc) + " components of " + scalars->GetDataTypeAsString()
                      : std::string("no scalars"))
          << " (PNG takes a 2D image of 1 to 4 unsigned char or unsigned short components)";
        this->Error = m.str();
        return -1;
      }
      vtkNew<vtkPNGWriter> png;
      png->SetInputData(image);
      png->WriteToMemoryOn();
      png->Write();
      vtkUnsignedCharArray* result = png->GetResult();
      if (!result || result->GetNumberOfValues() == 0)
      {
        this->Error = what + " cannot be encoded as PNG (vtkPNGWriter failed)";
        return -1;
      }
      bytes.assign(reinterpret_cast<const char*>(result->GetPointer(0)),
        static_cast<std::size_t>(result->GetNumberOfValues()));
    }
    const int index = this->Doc.AddImage(std::move(bytes), mime, this->ImageNames[k]);
    this->WrittenImages.emplace(k, index);
    return index;
  }

  /// The glTF texture of image k (already checked) with a sampler, or -1 with Error set.
  int Texture(int k, int wrapS, int wrapT, int minFilter, int magFilter)
  {
    const int image = this->Image(k);
    if (image < 0)
    {
      return -1;
    }
    int sampler = -1;
    // glTF's defaults (REPEAT, the filters left to the renderer) need no sampler: the reader
    // gives them for a texture without one.
    if (wrapS != 10497 || wrapT != 10497 || minFilter != 0 || magFilter != 0)
    {
      const std::array<int, 4> key = { wrapS, wrapT, minFilter, magFilter };
      const auto found = this->Samplers.find(key);
      if (found != this->Samplers.end())
      {
        sampler = found->second;
      }
      else
      {
        Json::Value s(Json::objectValue);
        s["wrapS"] = wrapS;
        s["wrapT"] = wrapT;
        if (minFilter)
        {
          s["minFilter"] = minFilter;
        }
        if (magFilter)
        {
          s["magFilter"] = magFilter;
        }
        Json::Value& samplers = this->Doc.Root["samplers"];
        samplers.append(s);
        sampler = static_cast<int>(samplers.size()) - 1;
        this->Samplers.emplace(key, sampler);
      }
    }
    const auto key = std::make_pair(image, sampler);
    const auto found = this->Textures.find(key);
    if (found != this->Textures.end())
    {
      return found->second;
    }
    Json::Value t(Json::objectValue);
    t["source"] = image;
    if (sampler >= 0)
    {
      t["sampler"] = sampler;
    }
    Json::Value& textures = this->Doc.Root["textures"];
    textures.append(t);
    this->Textures.emplace(key, static_cast<int>(textures.size()) - 1);
    return static_cast<int>(textures.size()) - 1;
  }

  /// Component c of the first tuple of field array `name`, else `fallback`.
  static double FieldValue(vtkFieldData* fd, const char* name, int c, double fallback)
  {
    vtkDataArray* a = fd->GetArray(name);
    return a && a->GetNumberOfTuples() > 0 && c < a->GetNumberOfComponents() ? a->GetComponent(0, c)
                                                                             : fallback;
  }

  /// A factor of the material in [lo, hi], else `fallback` with a warning.
  double Factor(vtkFieldData* fd,
    const char* name,
    int c,
    double fallback,
    double lo,
    double hi,
    const std::string& label)
  {
    const double v = FieldValue(fd, name, c, fallback);
    if (std::isfinite(v) && v >= lo && v <= hi)
    {
      return v;
    }
    this->Warnings.push_back(label + " " + name + "[" + std::to_string(c) + "] is " +
      std::to_string(v) + ", outside glTF's range; " + std::to_string(fallback) + " is written");
    return fallback;
  }

  /// The block's material (its field data) as the primitive's "material"; false with Error
  /// set (an image that cannot be encoded).
  bool AddMaterial(vtkPolyData* pd, const std::string& label, Json::Value& primitive)
  {
    vtkFieldData* fd = pd->GetFieldData();
    static const char* const Arrays[] = { "MaterialName",
      "BaseColorFactor",
      "MetallicRoughnessFactor",
      "EmissiveFactor",
      "AlphaMode",
      "AlphaCutoff",
      "DoubleSided",
      "NormalScale",
      "OcclusionStrength",
      "BaseColorTexture",
      "MetallicRoughnessTexture",
      "NormalTexture",
      "OcclusionTexture",
      "EmissiveTexture" };
    bool any = false;
    for (const char* name : Arrays)
    {
      any = any || fd->GetAbstractArray(name);
    }
    vtkDataArray* index = fd->GetArray("MaterialIndex");
    if (index ? !(index->GetNumberOfTuples() > 0 && index->GetComponent(0, 0) >= 0) : !any)
    {
      return true;
    }
    Json::Value m(Json::objectValue);
    auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MaterialName"));
    if (name && name->GetNumberOfValues() > 0 && !name->GetValue(0).empty())
    {
      m["name"] = name->GetValue(0);
    }
    Json::Value pbr(Json::objectValue);
    double base[4];
    for (int c = 0; c < 4; ++c)
    {
      base[c] = this->Factor(fd, "BaseColorFactor", c, 1, 0, 1, label);
    }
    if (base[0] != 1 || base[1] != 1 || base[2] != 1 || base[3] != 1)
    {
      pbr["baseColorFactor"] = JsonArray(base, 4);
    }
    const double metallic = this->Factor(fd, "MetallicRoughnessFactor", 0, 1, 0, 1, label);
    const double roughness = this->Factor(fd, "MetallicRoughnessFactor", 1, 1, 0, 1, label);
    if (metallic != 1)
    {
      pbr["metallicFactor"] = metallic;
    }
    if (roughness != 1)
    {
      pbr["roughnessFactor"] = roughness;
    }
    double emissive[3];
    for (int c = 0; c < 3; ++c)
    {
      emissive[c] = this->Factor(fd, "EmissiveFactor", c, 0, 0, 1, label);
    }
    if (emissive[0] != 0 || emissive[1] != 0 || emissive[2] != 0)
    {
      m["emissiveFactor"] = JsonArray(emissive, 3);
    }
    const int alphaMode = static_cast<int>(FieldValue(fd, "AlphaMode", 0, 0));
    if (alphaMode == 1)
    {
      m["alphaMode"] = "MASK";
      const double cutoff = this->Factor(fd, "AlphaCutoff", 0, 0.5, 0, 1e30, label);
      if (cutoff != 0.5)
      {
        m["alphaCutoff"] = cutoff;
      }
    }
    else if (alphaMode == 2)
    {
      m["alphaMode"] = "BLEND";
    }
    if (FieldValue(fd, "DoubleSided", 0, 0) != 0)
    {
      m["doubleSided"] = true;
    }
    const struct
    {
      const char* Name;
      const char* Json;
    } slots[] = { { "BaseColorTexture", "baseColorTexture" },
      { "MetallicRoughnessTexture", "metallicRoughnessTexture" },
      { "NormalTexture", "normalTexture" },
      { "OcclusionTexture", "occlusionTexture" },
      { "EmissiveTexture", "emissiveTexture" } };
    for (const auto& slot : slots)
    {
      vtkDataArray* a = fd->GetArray(slot.Name);
      if (!a)
      {
        continue;
      }
      const std::string where = label + " " + slot.Name;
      if (a->GetNumberOfTuples() < 1 || a->GetNumberOfComponents() != 6)
      {
        this->Warnings.push_back(where + " has " + std::to_string(a->GetNumberOfComponents()) +
          " components (6 expected: image, texcoord set, wrapS, wrapT, minFilter, magFilter); "
          "the texture is left out");
        continue;
      }
      int v[6];
      for (int c = 0; c < 6; ++c)
      {
        v[c] = static_cast<int>(a->GetComponent(0, c));
      }
      if (v[0] < 0 || v[0] >= static_cast<int>(this->Images.size()) ||
        !this->Images[static_cast<std::size_t>(v[0])])
      {
        this->Warnings.push_back(where + " uses image " + std::to_string(v[0]) +
          ", which the writer was not given (it has " + std::to_string(this->Images.size()) +
          " images, from AddImage or else the mesh's field data); the texture is left out");
        continue;
      }
      const std::string set = "TEXCOORD_" + std::to_string(v[1]);
      if (v[1] < 0 || !primitive["attributes"].isMember(set))
      {
        this->Warnings.push_back(
          where + " uses " + set + ", which the block does not have; the texture is left out");
        continue;
      }
      const auto wrap = [&](int& w, const char* what)
      {
        if (w != 33071 && w != 33648 && w != 10497)
        {
          this->Warnings.push_back(where + " " + what + " " + std::to_string(w) +
            " is not a glTF wrap mode; REPEAT (10497) is written");
          w = 10497;
        }
      };
      const auto filter = [&](int& f, bool min, const char* what)
      {
        const bool ok = f == 0 || f == 9728 || f == 9729 || (min && f >= 9984 && f <= 9987);
        if (!ok)
        {
          this->Warnings.push_back(where + " " + what + " " + std::to_string(f) +
            " is not a glTF filter; it is left to the renderer");
          f = 0;
        }
      };
      wrap(v[2], "wrapS");
      wrap(v[3], "wrapT");
      filter(v[4], true, "minFilter");
      filter(v[5], false, "magFilter");
      const int texture = this->Texture(v[0], v[2], v[3], v[4], v[5]);
      if (texture < 0)
      {
        this->Error = label + " " + slot.Name + ": " + this->Error;
        return false;
      }
      Json::Value info(Json::objectValue);
      info["index"] = texture;
      if (v[1] != 0)
      {
        info["texCoord"] = v[1];
      }
      const std::string json = slot.Json;
      if (json == "normalTexture")
      {
        const double scale = FieldValue(fd, "NormalScale", 0, 1);
        if (std::isfinite(scale) && scale != 1)
        {
          info["scale"] = scale;
        }
      }
      else if (json == "occlusionTexture")
      {
        const double strength = this->Factor(fd, "OcclusionStrength", 0, 1, 0, 1, label);
        if (strength != 1)
        {
          info["strength"] = strength;
        }
      }
      if (json == "baseColorTexture" || json == "metallicRoughnessTexture")
      {
        pbr[json] = info;
      }
      else
      {
        m[json] = info;
      }
    }
    if (!pbr.empty())
    {
      m["pbrMetallicRoughness"] = pbr;
    }
    Json::StreamWriterBuilder writer;
    writer["indentation"] = "";
    const std::string key = Json::writeString(writer, m);
    const auto found = this->Materials.find(key);
    if (found != this->Materials.end())
    {
      primitive["material"] = found->second;
      return true;
    }
    Json::Value& materials = this->Doc.Root["materials"];
    materials.append(m);
    const int at = static_cast<int>(materials.size()) - 1;
    this->Materials.emplace(key, at);
    primitive["material"] = at;
    return true;
  }

  /// A block's morph targets (it has #T when it has the field array MorphWeights): each
  /// target's POSITION, NORMAL and TANGENT deltas (MorphPosition_k, MorphNormal_k,
  /// MorphTangent_k) as float VEC3 accessors (POSITION with min and max), a target with none
  /// of them a zero POSITION (glTF wants an attribute); `weights` the default weights and
  /// `names` the MorphTargetNames (empty when absent). False with Error set.
  bool AddTargets(vtkPolyData* pd,
    const std::string& label,
    Json::Value& primitive,
    std::vector<double>& weights,
    std::vector<std::string>& names,
    std::string& morphNode)
  {
    weights.clear();
    names.clear();
    morphNode.clear();
    vtkFieldData* fd = pd->GetFieldData();
    vtkDataArray* w = fd->GetArray("MorphWeights");
    if (!w)
    {
      return true;
    }
    if (w->GetNumberOfComponents() != 1)
    {
      this->Error = label + " MorphWeights has " + std::to_string(w->GetNumberOfComponents()) +
        " components (1 expected)";
      return false;
    }
    const vtkIdType targets = w->GetNumberOfTuples();
    for (vtkIdType k = 0; k < targets; ++k)
    {
      weights.push_back(w->GetComponent(k, 0));
      if (!std::isfinite(weights.back()))
      {
        this->Error = label + " MorphWeights value " + std::to_string(k) + " is not finite";
        return false;
      }
    }
    if (auto* n = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MorphTargetNames")))
    {
      if (n->GetNumberOfValues() != targets)
      {
        this->Error = label + " has " + std::to_string(n->GetNumberOfValues()) +
          " MorphTargetNames for " + std::to_string(targets) + " morph targets";
        return false;
      }
      for (vtkIdType k = 0; k < targets; ++k)
      {
        names.push_back(n->GetValue(k));
      }
    }
    if (auto* node = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MorphNode")))
    {
      if (node->GetNumberOfValues() > 0)
      {
        morphNode = node->GetValue(0);
      }
    }
    if (targets == 0)
    {
      return true;
    }
    const vtkIdType np = pd->GetNumberOfPoints();
    Json::Value& list = primitive["targets"];
    list = Json::Value(Json::arrayValue);
    for (vtkIdType k = 0; k < targets; ++k)
    {
      Json::Value target(Json::objectValue);
      static const char* const Prefix[3] = { "MorphPosition_", "MorphNormal_", "MorphTangent_" };
      static const char* const Attribute[3] = { "POSITION", "NORMAL", "TANGENT" };
      for (int a = 0; a < 3; ++a)
      {
        const std::string name = Prefix[a] + std::to_string(k);
        vtkDataArray* d = pd->GetPointData()->GetArray(name.c_str());
        if (!d)
        {
          continue;
        }
        if (a > 0 && !primitive["attributes"].isMember(Attribute[a]))
        {
          // glTF morphs only the attributes the primitive has.
          this->Warnings.push_back(label + " has " + name + " but no " +
            (a == 1 ? "normals" : "tangents") + " written; " + name + " is left out");
          continue;
        }
        if (d->GetNumberOfComponents() != 3 || d->GetNumberOfTuples() != np)
        {
          this->Error = label + " " + name + " has " + std::to_string(d->GetNumberOfTuples()) +
            " tuples of " + std::to_string(d->GetNumberOfComponents()) + " components (" +
            std::to_string(np) + " of 3 expected)";
          return false;
        }
        if (!this->Finite(d, label, name))
        {
          return false;
        }
        target[Attribute[a]] = this->AddFloatStream(np, 3, "VEC3", a == 0, Vector3(d));
      }
      if (target.empty())
      {
        target["POSITION"] = this->AddFloatStream(
          np, 3, "VEC3", true, [](vtkIdType, float* out) { std::fill(out, out + 3, 0.0f); });
      }
      list.append(target);
    }
    return true;
  }

  /// Morph nodes (the skeleton's MorphNodes) -> the written node carrying their mesh, and
  /// that mesh's number of targets.
  std::vector<std::string> MorphNodeNames;
  std::map<std::string, std::pair<int, std::size_t>> MorphNodeOf;

  /// A clip as one animation; false with Error set.
  bool AddClip(const AnimationClip& clip, const armature::Skeleton& sk)
  {
    if (clip.Channels.empty())
    {
      this->Warnings.push_back("clip '" + clip.Name + "' has no channels; left out");
      return true;
    }
    Json::Value animation;
    animation["name"] = clip.Name;
    std::map<std::vector<double>, int> inputs;
    // The float64 copy of each input accessor's key times (-1: they are floats exactly).
    std::map<int, int> inputDoubles;
    for (std::size_t c = 0; c < clip.Channels.size(); ++c)
    {
      const AnimationChannel& ch = clip.Channels[c];
      const bool morph = ch.Path == TrackPath::Weights;
      const std::string morphName =
        morph && ch.Joint >= 0 && static_cast<std::size_t>(ch.Joint) < this->MorphNodeNames.size()
        ? this->MorphNodeNames[static_cast<std::size_t>(ch.Joint)]
        : std::string();
      const std::string label = "clip '" + clip.Name + "' channel " + std::to_string(c) + " (" +
        PathNames[static_cast<int>(ch.Path)] + " of " +
        (morph ? "morph node '" + morphName : "joint '" + sk.Names[ch.Joint]) + "')";
      int targetNode = ch.Joint;
      if (morph)
      {
        if (morphName.empty() && this->MorphNodeNames.size() <= static_cast<std::size_t>(ch.Joint))
        {
          this->Error = label + ": the skeleton's MorphNodes has no name " +
            std::to_string(ch.Joint) + " (it has " + std::to_string(this->MorphNodeNames.size()) +
            ")";
          return false;
        }
        const auto found = this->MorphNodeOf.find(morphName);
        if (found == this->MorphNodeOf.end())
        {
          this->Warnings.push_back(
            label + ": no mesh block has this MorphNode; the channel is left out");
          continue;
        }
        if (static_cast<std::size_t>(ch.Components) != found->second.second)
        {
          this->Error = label + " has " + std::to_string(ch.Components) +
            " weights per key but the mesh of morph node '" + morphName + "' has " +
            std::to_string(found->second.second) + " morph targets";
          return false;
        }
        targetNode = found->second.first;
      }
      else if (this->Matrix[ch.Joint])
      {
        this->Error = label + ": the joint's RestLocal has shear, which glTF cannot animate";
        return false;
      }
      auto found = inputs.find(ch.Times);
      int input = 0;
      if (found != inputs.end())
      {
        input = found->second;
      }
      else
      {
        std::vector<float> times(ch.Times.size());
        for (std::size_t k = 0; k < times.size(); ++k)
        {
          times[k] = static_cast<float>(ch.Times[k]);
          if (!(ch.Times[k] >= 0))
          {
            this->Error = label + " has a key at t = " + std::to_string(ch.Times[k]) +
              "; glTF key times must not be negative";
            return false;
          }
          if (!std::isfinite(times[k]))
          {
            this->Error = label + " has a key at t = " + std::to_string(ch.Times[k]) +
              ", beyond the float range glTF stores";
            return false;
          }
          if (k && !(times[k] > times[k - 1]))
          {
            this->Error = label + " has keys too close to stay increasing in float (t = " +
              std::to_string(ch.Times[k]) + ")";
            return false;
          }
        }
        input = this->Doc.AddFloats(times, "SCALAR", 1, 0, true);
        inputs.emplace(ch.Times, input);
        inputDoubles.emplace(
          input, RoundsExactly(ch.Times, times) ? -1 : this->Doc.AddDoubles(ch.Times));
      }
      const int nc = ch.ValueComponents();
      std::vector<float> values(ch.Values.begin(), ch.Values.end());
      std::vector<double> exact(ch.Values); // what the floats round
      for (std::size_t i = 0; i < values.size(); ++i)
      {
        // A double beyond FLT_MAX (a BVH offset of 1e39) would be written as infinity, which
        // the validator and every reader, this one included, refuse.
        if (!std::isfinite(values[i]))
        {
          std::ostringstream what;
          const std::size_t perKey =
            static_cast<std::size_t>(nc) * (ch.Mode == Interpolation::CubicSpline ? 3 : 1);
          what << label << " key " << i / perKey << " has the value " << ch.Values[i]
               << ", beyond the float range glTF stores";
          this->Error = what.str();
          return false;
        }
      }
      if (ch.Path == TrackPath::Rotation)
      {
        const std::size_t stride = ch.Mode == Interpolation::CubicSpline ? 3 : 1;
        const std::size_t first = ch.Mode == Interpolation::CubicSpline ? 1 : 0;
        for (std::size_t k = first; 4 * k < values.size(); k += stride)
        {
          const double* q = &ch.Values[4 * k];
          const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
          // Keys within 1e-3 of unit length (an exporter's rounding, well inside the
          // validator's 0.00674) are kept as they are, so the clip round-trips exactly and
          // plays the same in readers that interpolate the stored values.
          if (std::abs(len - 1.0) <= 1e-3)
          {
            continue;
          }
          for (int i = 0; i < 4; ++i)
          {
            exact[4 * k + i] = q[i] / len;
            values[4 * k + i] = static_cast<float>(exact[4 * k + i]);
          }
        }
      }
      Json::Value sampler;
      sampler["input"] = input;
      // Weights: one scalar per target and key (CUBICSPLINE: the in-tangents, values and
      // out-tangents of a key one after the other, the contract's layout and glTF's).
      sampler["output"] = morph
        ? this->Doc.AddFloats(values, "SCALAR", 1, 0, false)
        : this->Doc.AddFloats(values, nc == 4 ? "VEC4" : "VEC3", nc, 0, false);
      sampler["interpolation"] = ModeNames[static_cast<int>(ch.Mode)];
      // Float32 keys lose a double's precision (a BVH take would come back 1e-7 of its size
      // off): keys that do not survive float32 are also stored as doubles, in buffer views
      // the sampler's extras name (docs/DataContract.md); vtkGLTFCharacterReader reads them.
      const int timesDoubles = inputDoubles[input];
      const bool valuesExact = RoundsExactly(exact, values);
      if (timesDoubles >= 0 || !valuesExact)
      {
        Json::Value& extra = sampler["extras"]["armature"];
        if (timesDoubles < 0)
        {
          inputDoubles[input] = this->Doc.AddDoubles(ch.Times);
        }
        extra["inputFloat64"] = inputDoubles[input];
        extra["outputFloat64"] = this->Doc.AddDoubles(exact);
      }
      Json::Value& samplers = animation["samplers"];
      samplers.append(sampler);
      Json::Value channel;
      channel["sampler"] = static_cast<int>(samplers.size()) - 1;
      channel["target"]["node"] = targetNode;
      channel["target"]["path"] = PathNames[static_cast<int>(ch.Path)];
      animation["channels"].append(channel);
    }
    if (animation["channels"].empty())
    {
      this->Warnings.push_back("clip '" + clip.Name + "' has no channel left; left out");
      return true;
    }
    this->Doc.Root["animations"].append(animation);
    return true;
  }
};

/// Samples `source`'s output `port` at `times` into one LINEAR clip of every joint property
/// that moves (away from its rest value), and of the weights of each of `morphNodes` whose
/// MorphWeights_<node> the posed skeleton has at every time.
std::string BakeClip(vtkAlgorithm* source,
  int port,
  const char* name,
  const std::vector<double>& times,
  const armature::Skeleton& sk,
  const std::vector<std::string>& morphNodes,
  std::vector<AnimationClip>& clips)
{
  const std::size_t n = sk.size();
  // Per joint and time: T, R, S of PoseLocal.
  std::vector<std::vector<Vec3>> t(n), s(n);
  std::vector<std::vector<Quat>> r(n);
  // Per morph node (the skeleton's MorphNodes): its MorphWeights_<node> at each time, while
  // the posed skeleton has that array at every time with the same number of weights.
  std::vector<std::vector<double>> morph(morphNodes.size());
  std::vector<bool> morphKept(morphNodes.size(), true);
  for (std::size_t step = 0; step < times.size(); ++step)
  {
    const double time = times[step];
    if (!armature::vtk::UpdatePortAtTime(source, port, time)) // the skeleton's own port
    {
      return "the input failed to update at t = " + std::to_string(time);
    }
    auto* pose = vtkPolyData::SafeDownCast(source->GetOutputDataObject(port));
    armature::Skeleton at;
    std::string e = pose ? armature::vtk::ReadSkeleton(pose, at) : "no skeleton";
    if (e.empty() && at.Names != sk.Names)
    {
      e = "the joints changed";
    }
    if (!e.empty())
    {
      return "baking at t = " + std::to_string(time) + ": " + e;
    }
    for (std::size_t m = 0; m < morphNodes.size(); ++m)
    {
      vtkDataArray* w = pose->GetFieldData()->GetArray(("MorphWeights_" + morphNodes[m]).c_str());
      const std::size_t count = w ? static_cast<std::size_t>(w->GetNumberOfTuples()) : 0;
      if (!w || count == 0 || morph[m].size() != step * count)
      {
        morphKept[m] = false;
        continue;
      }
      for (std::size_t k = 0; k < count; ++k)
      {
        morph[m].push_back(w->GetComponent(static_cast<vtkIdType>(k), 0));
      }
    }
    for (std::size_t j = 0; j < n; ++j)
    {
      Vec3 tj, sj;
      Quat rj;
      if (!armature::DecomposeTRS(at.PoseLocal[j], tj, rj, sj))
      {
        return "baking at t = " + std::to_string(time) + ": PoseLocal of joint " +
          std::to_string(j) + " ('" + sk.Names[j] + "') has shear or is singular (no T R S)";
      }
      rj = glm::normalize(rj);
      if (!r[j].empty() && glm::dot(r[j].back(), rj) < 0)
      {
        rj = -rj;
      }
      t[j].push_back(tj);
      r[j].push_back(rj);
      s[j].push_back(sj);
    }
  }
  AnimationClip clip;
  clip.Name = name ? name : "";
  for (std::size_t j = 0; j < n; ++j)
  {
    Vec3 t0, s0;
    Quat r0;
    const bool rest = armature::DecomposeTRS(sk.RestLocal[j], t0, r0, s0);
    const double scale = 1e-12 * (1.0 + glm::length(t0));
    const auto add = [&](TrackPath path, const std::vector<double>& values)
    {
      AnimationChannel ch;
      ch.Joint = static_cast<int>(j);
      ch.Path = path;
      ch.Mode = Interpolation::Linear;
      ch.Times = times;
      ch.Values = values;
      clip.Channels.push_back(std::move(ch));
    };
    bool moves = !rest;
    std::vector<double> v;
    for (const Vec3& x : t[j])
    {
      moves = moves || glm::length(x - t0) > scale;
      v.insert(v.end(), { x.x, x.y, x.z });
    }
    if (moves)
    {
      add(TrackPath::Translation, v);
    }
    moves = !rest;
    v.clear();
    for (const Quat& q : r[j])
    {
      moves = moves || std::abs(std::abs(glm::dot(q, glm::normalize(r0))) - 1.0) > 1e-12;
      v.insert(v.end(), { q.x, q.y, q.z, q.w });
    }
    if (moves)
    {
      add(TrackPath::Rotation, v);
    }
    moves = !rest;
    v.clear();
    for (const Vec3& x : s[j])
    {
      moves = moves || glm::length(x - s0) > 1e-12 * glm::length(s0);
      v.insert(v.end(), { x.x, x.y, x.z });
    }
    if (moves)
    {
      add(TrackPath::Scale, v);
    }
  }
  for (std::size_t m = 0; m < morphNodes.size(); ++m)
  {
    if (morphKept[m] && !morph[m].empty())
    {
      AnimationChannel ch;
      ch.Joint = static_cast<int>(m);
      ch.Path = TrackPath::Weights;
      ch.Components = static_cast<int>(morph[m].size() / times.size());
      ch.Mode = Interpolation::Linear;
      ch.Times = times;
      ch.Values = morph[m];
      clip.Channels.push_back(std::move(ch));
    }
  }
  if (clip.Channels.empty())
  {
    // Nothing moves: one rotation key keeps the clip (and its time range) in the file.
    AnimationChannel ch;
    ch.Joint = 0;
    ch.Path = TrackPath::Rotation;
    ch.Mode = Interpolation::Linear;
    ch.Times = times;
    for (const Quat& q : r[0])
    {
      ch.Values.insert(ch.Values.end(), { q.x, q.y, q.z, q.w });
    }
    clip.Channels.push_back(std::move(ch));
  }
  clips.clear();
  clips.push_back(std::move(clip));
  return std::string();
}

} // namespace

//------------------------------------------------------------------------------
vtkGLTFCharacterWriter::vtkGLTFCharacterWriter()
{
  this->SetNumberOfInputPorts(2);
  this->SetBakedClipName("baked");
}

//------------------------------------------------------------------------------
vtkGLTFCharacterWriter::~vtkGLTFCharacterWriter()
{
  this->SetFileName(nullptr);
  this->SetBakedClipName(nullptr);
  this->SetClipName(nullptr);
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::SetMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::SetMeshData(vtkDataObject* mesh)
{
  this->SetInputDataInternal(1, mesh);
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::AddImage(vtkImageData* image, const char* name)
{
  this->Images.emplace_back(image);
  this->ImageNames.emplace_back(name ? name : "");
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::RemoveAllImages()
{
  if (!this->Images.empty())
  {
    this->Images.clear();
    this->ImageNames.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkGLTFCharacterWriter::GetNumberOfImages() const
{
  return static_cast<int>(this->Images.size());
}

//------------------------------------------------------------------------------
vtkImageData* vtkGLTFCharacterWriter::GetImage(int index) const
{
  return index >= 0 && index < this->GetNumberOfImages()
    ? this->Images[static_cast<std::size_t>(index)].Get()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkGLTFCharacterWriter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& image : this->Images)
  {
    if (image)
    {
      t = std::max(t, image->GetMTime());
    }
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkGLTFCharacterWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName.");
    return;
  }
  const std::string path = this->FileName;
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
  armature::Skeleton sk;
  std::string e = input ? armature::vtk::ReadSkeleton(input, sk) : "no skeleton on port 0";
  if (e.empty() && sk.size() == 0)
  {
    e = "the skeleton has no joints";
  }
  if (!e.empty())
  {
    vtkErrorMacro("Cannot write " << path << ": skeleton: " << e);
    return;
  }
  std::vector<AnimationClip> clips;
  e = armature::vtk::ReadClips(input->GetFieldData(), clips);
  for (std::size_t c = 0; e.empty() && c < clips.size(); ++c)
  {
    e = clips[c].Validate(sk.size());
    if (!e.empty())
    {
      e = "clip '" + clips[c].Name + "': " + e;
    }
  }
  if (e.empty() && this->ClipName && *this->ClipName)
  {
    const auto named = std::find_if(clips.begin(),
      clips.end(),
      [this](const AnimationClip& c) { return c.Name == this->ClipName; });
    if (named == clips.end())
    {
      e = "no clip named '" + std::string(this->ClipName) + "' (the skeleton has " +
        std::to_string(clips.size()) + ")";
    }
    else
    {
      clips = { *named };
    }
  }
  else if (e.empty() && this->ClipIndex >= 0)
  {
    if (this->ClipIndex >= static_cast<int>(clips.size()))
    {
      e = "no clip " + std::to_string(this->ClipIndex) + " (the skeleton has " +
        std::to_string(clips.size()) + ")";
    }
    else
    {
      clips = { clips[this->ClipIndex] };
    }
  }
  if (!e.empty())
  {
    vtkErrorMacro("Cannot write " << path << ": " << e);
    return;
  }

  std::vector<std::string> morphNodes;
  if (auto* names =
        vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("MorphNodes")))
  {
    for (vtkIdType m = 0; m < names->GetNumberOfValues(); ++m)
    {
      morphNodes.push_back(names->GetValue(m));
    }
  }

  // A pose computed upstream is baked by sampling the input over time.
  vtkInformation* inInfo = this->GetInputInformation(0, 0);
  const bool hasSteps = inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const bool hasRange = inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  const bool bake = this->Bake == BAKE_ALWAYS ||
    (this->Bake == BAKE_AUTO && clips.empty() && (hasSteps || (hasRange && this->SampleRate > 0)));
  if (bake)
  {
    std::vector<double> times;
    if (this->SampleRate > 0 && hasRange)
    {
      double range[2];
      inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
      const double dt = 1.0 / this->SampleRate;
      for (long k = 0;; ++k)
      {
        const double t = range[0] + k * dt;
        if (t >= range[1] - 1e-9 * dt)
        {
          break;
        }
        times.push_back(t);
      }
      times.push_back(range[1]);
    }
    else if (hasSteps)
    {
      const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      times.assign(steps, steps + inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
    }
    if (times.empty())
    {
      vtkErrorMacro("Cannot write " << path
                                    << ": baking needs an input with TIME_STEPS (or a TIME_RANGE "
                                       "and a SampleRate); this one has neither");
      return;
    }
    int port = 0;
    vtkAlgorithm* source = this->GetInputAlgorithm(0, 0, port);
    e = BakeClip(source, port, this->BakedClipName, times, sk, morphNodes, clips);
    if (!e.empty())
    {
      vtkErrorMacro("Cannot write " << path << ": " << e);
      return;
    }
  }

  DocumentWriter w;
  w.Matrix.assign(sk.size(), false);
  Json::Value sceneNodes(Json::arrayValue);
  if (!w.AddSkeleton(sk, sceneNodes))
  {
    vtkErrorMacro("Cannot write " << path << ": " << w.Error);
    return;
  }

  // The mesh blocks, grouped into meshes by their "<mesh>/<k>" names.
  std::vector<Block> blocks;
  vtkDataObject* mesh =
    this->GetNumberOfInputConnections(1) ? this->GetInputDataObject(1, 0) : nullptr;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(mesh))
  {
    auto it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      Block b;
      b.Data = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      if (!b.Data)
      {
        vtkErrorMacro("Cannot write " << path << ": mesh block " << blocks.size() << " is a "
                                      << it->GetCurrentDataObject()->GetClassName()
                                      << ", not a vtkPolyData");
        return;
      }
      if (it->HasCurrentMetaData() && it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
      {
        b.Name = it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME());
      }
      blocks.push_back(b);
    }
  }
  else if (mesh)
  {
    Block b;
    b.Data = vtkPolyData::SafeDownCast(mesh);
    if (!b.Data)
    {
      vtkErrorMacro("Cannot write " << path << ": the mesh is a " << mesh->GetClassName()
                                    << ", not a vtkPolyData or a composite of them");
      return;
    }
    blocks.push_back(b);
  }
  w.MorphNodeNames = morphNodes;
  for (std::size_t k = 0; k < this->Images.size(); ++k)
  {
    w.Images.push_back(this->Images[k]);
    w.ImageNames.push_back(this->ImageNames[k]);
  }
  // Without AddImage, the images the mesh carries in its field data (the reader's, through a
  // .vtm or a pipeline that does not reach the reader).
  std::vector<armature::vtk::FieldImage> meshImages;
  if (this->Images.empty() && mesh)
  {
    for (const std::string& warning : armature::vtk::ReadImages(mesh->GetFieldData(), meshImages))
    {
      w.Warnings.push_back(warning);
    }
    for (const armature::vtk::FieldImage& image : meshImages)
    {
      w.Images.push_back(image.Image);
      w.ImageNames.push_back(image.Name);
    }
  }
  std::string previous;
  bool previousSkinned = false;
  // The current glTF mesh's morph targets: what its first block had, and that block's label.
  std::vector<double> meshWeights;
  std::vector<std::string> meshTargetNames;
  std::string meshMorphNode, meshFirstLabel;
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    if (blocks[b].Data->GetNumberOfPoints() == 0)
    {
      w.Warnings.push_back("mesh block " + std::to_string(b) + " is empty; left out");
      continue;
    }
    std::string meshName;
    int primitiveIndex;
    SplitBlockName(blocks[b].Name, b, meshName, primitiveIndex);
    const std::string label = "mesh block " + std::to_string(b) +
      (blocks[b].Name.empty() ? std::string() : " ('" + blocks[b].Name + "')");
    Json::Value primitive;
    bool skinned = false;
    std::vector<double> weights;
    std::vector<std::string> targetNames;
    std::string morphNode;
    if (!w.AddPrimitive(blocks[b].Data, label, sk.size(), primitive, skinned) ||
      !w.AddTargets(blocks[b].Data, label, primitive, weights, targetNames, morphNode) ||
      !w.AddMaterial(blocks[b].Data, label, primitive))
    {
      vtkErrorMacro("Cannot write " << path << ": " << w.Error);
      return;
    }
    Json::Value& meshes = w.Doc.Root["meshes"];
    if (primitiveIndex > 0 && meshName == previous && skinned == previousSkinned)
    {
      // glTF: the primitives of a mesh share its weights, so they have the same targets.
      if (weights.size() != meshWeights.size())
      {
        vtkErrorMacro("Cannot write "
          << path << ": " << label << " has " << weights.size() << " morph targets but "
          << meshFirstLabel << " of the same glTF mesh '" << meshName << "' has "
          << meshWeights.size() << " (every primitive of a mesh needs the same number)");
        return;
      }
      if (weights != meshWeights || morphNode != meshMorphNode)
      {
        vtkErrorMacro("Cannot write " << path << ": " << label
                                      << " has other default MorphWeights or another MorphNode "
                                         "than "
                                      << meshFirstLabel << " of the same glTF mesh '" << meshName
                                      << "' (a glTF mesh has one set of weights)");
        return;
      }
      meshes[meshes.size() - 1]["primitives"].append(primitive);
      continue;
    }
    Json::Value m;
    m["name"] = meshName;
    m["primitives"].append(primitive);
    if (!weights.empty())
    {
      m["weights"] = JsonArray(weights.data(), static_cast<int>(weights.size()));
      if (!targetNames.empty())
      {
        for (const std::string& name : targetNames)
        {
          m["extras"]["targetNames"].append(name);
        }
      }
    }
    meshes.append(m);
    Json::Value node;
    // The node is named after the block's morph node, so that it reads back as the same one.
    node["name"] = morphNode.empty() ? meshName : morphNode;
    meshWeights = weights;
    meshTargetNames = targetNames;
    meshMorphNode = morphNode;
    meshFirstLabel = label;
    node["mesh"] = static_cast<int>(meshes.size()) - 1;
    if (skinned)
    {
      node["skin"] = 0;
    }
    Json::Value& nodes = w.Doc.Root["nodes"];
    nodes.append(node);
    sceneNodes.append(static_cast<int>(nodes.size()) - 1);
    if (!morphNode.empty() && !weights.empty())
    {
      w.MorphNodeOf[morphNode] = { static_cast<int>(nodes.size()) - 1, weights.size() };
    }
    previous = meshName;
    previousSkinned = skinned;
  }

  for (const AnimationClip& clip : clips)
  {
    if (!w.AddClip(clip, sk))
    {
      vtkErrorMacro("Cannot write " << path << ": " << w.Error);
      return;
    }
  }
  for (const std::string& warning : w.Warnings)
  {
    vtkWarningMacro(<< path << ": " << warning);
  }

  w.Doc.Root["scene"] = 0;
  w.Doc.Root["scenes"][0]["nodes"] = sceneNodes;
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  const bool glb = this->FileType == GLB || (this->FileType == AUTO && ext == ".glb");
  const gltf::Container container = glb
    ? gltf::Container::Binary
    : (this->EmbedBuffers ? gltf::Container::Embedded : gltf::Container::Separate);
  e = w.Doc.Write(path, container);
  if (!e.empty())
  {
    vtkErrorMacro("Cannot write " << path << ": " << e);
  }
}

//------------------------------------------------------------------------------
void vtkGLTFCharacterWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileType: " << this->FileType << "\n";
  os << indent << "EmbedBuffers: " << this->EmbedBuffers << "\n";
  os << indent << "SampleRate: " << this->SampleRate << "\n";
  os << indent << "Bake: " << this->Bake << "\n";
  os << indent << "ClipIndex: " << this->ClipIndex << "\n";
  os << indent << "ClipName: " << (this->ClipName ? this->ClipName : "(none)") << "\n";
  os << indent << "Images: " << this->Images.size() << "\n";
  os << indent << "BakedClipName: " << (this->BakedClipName ? this->BakedClipName : "(none)")
     << "\n";
}
