// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureCommands.h"

#include "ArmatureBVHCommands.h"
#include "ArmatureCLIUtilities.h"
#include "ArmatureGLTFCommands.h"

#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

namespace armature
{
namespace cli
{

std::string Arguments::Parse(int argc,
  char** argv,
  const std::vector<std::string>& valueOptions,
  const std::vector<std::string>& flags)
{
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      this->Help = true;
    }
    else if (a.size() > 1 && a[0] == '-' &&
      !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))
    {
      if (std::find(valueOptions.begin(), valueOptions.end(), a) != valueOptions.end())
      {
        if (i + 1 >= argc)
        {
          return "option " + a + " needs a value";
        }
        this->Options[a] = argv[++i];
        this->Sequence.emplace_back(a, this->Options[a]);
      }
      else if (std::find(flags.begin(), flags.end(), a) != flags.end())
      {
        this->Options[a] = "";
      }
      else
      {
        return "unknown option " + a;
      }
    }
    else
    {
      this->Positional.push_back(a);
    }
  }
  return std::string();
}

std::string Arguments::Alias(const std::string& alias, const std::string& canonical)
{
  auto it = this->Options.find(alias);
  if (it == this->Options.end())
  {
    return std::string();
  }
  if (this->Has(canonical))
  {
    return "give " + canonical + " or " + alias + " (the same output), not both";
  }
  this->Options[canonical] = it->second;
  this->Options.erase(alias);
  return std::string();
}

std::string Arguments::Get(const std::string& option, const std::string& fallback) const
{
  auto it = this->Options.find(option);
  return it == this->Options.end() ? fallback : it->second;
}

bool Arguments::GetNumber(const std::string& option, double& value, std::string& error) const
{
  const std::string text = this->Get(option);
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  double v = 0;
  is >> v;
  if (text.empty() || !is || !is.eof() || !std::isfinite(v))
  {
    error = option + " expects a finite number, got '" + text + "'";
    return false;
  }
  value = v;
  return true;
}

int Fail(const std::string& command, const std::string& message)
{
  std::cerr << "armature " << command << ": error: " << message << "\n";
  return 1;
}

int UsageError(const std::string& command, const std::string& usage, const std::string& error)
{
  std::cerr << "usage: armature " << usage << "\n";
  if (!error.empty())
  {
    std::cerr << "armature " << command << ": error: " << error << "\n";
  }
  return 2;
}

int PrintUsage(const std::string& usage)
{
  std::cout << "usage: armature " << usage << "\n";
  return 0;
}

void Warn(const std::string& command, const std::string& message)
{
  std::cerr << "armature " << command << ": warning: " << message << "\n";
}

namespace
{

int SkeletonInfo(const std::string& file, bool json)
{
  ErrorCapture errors;
  vtkNew<vtkSkeletonReader> reader;
  errors.Watch(reader);
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  if (errors.Failed() || !reader->Update(0, nullptr))
  {
    return Fail("info", errors.Message("cannot read skeleton " + file));
  }
  vtkPolyData* s = reader->GetOutput();
  auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
  vtkDataArray* parents = s->GetPointData()->GetArray("JointParent");
  const vtkIdType n = s->GetNumberOfPoints();

  std::vector<int> parent(n);
  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (vtkIdType j = 0; j < n; ++j)
  {
    parent[j] = static_cast<int>(parents->GetComponent(j, 0));
    if (parent[j] < 0)
    {
      roots.push_back(static_cast<int>(j));
    }
    else
    {
      children[parent[j]].push_back(static_cast<int>(j));
    }
  }
  vtkInformation* info = reader->GetOutputInformation(0);
  double range[2] = { 0, 0 };
  const bool timed = info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (timed)
  {
    info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
  }
  std::vector<ClipSummary> clips = SummarizeClips(s->GetFieldData());

  if (json)
  {
    std::cout << "{\"type\": \"skeleton\", \"file\": " << JsonString(file) << ", \"joints\": [";
    for (vtkIdType j = 0; j < n; ++j)
    {
      std::cout << (j ? ", " : "") << "{\"index\": " << j
                << ", \"name\": " << JsonString(names->GetValue(j)) << ", \"parent\": " << parent[j]
                << "}";
    }
    std::cout << "], \"roots\": [";
    for (std::size_t r = 0; r < roots.size(); ++r)
    {
      std::cout << (r ? ", " : "") << roots[r];
    }
    std::cout << "], \"clips\": [";
    for (std::size_t c = 0; c < clips.size(); ++c)
    {
      std::cout << (c ? ", " : "") << "{\"name\": " << JsonString(clips[c].Name)
                << ", \"channels\": " << clips[c].Channels << ", \"keys\": " << clips[c].Keys
                << ", \"time_range\": [" << JsonNumber(clips[c].Start) << ", "
                << JsonNumber(clips[c].End) << "]}";
    }
    std::cout << "]";
    if (timed)
    {
      std::cout << ", \"time_range\": [" << JsonNumber(range[0]) << ", " << JsonNumber(range[1])
                << "]";
    }
    std::cout << "}\n";
    return 0;
  }

  std::cout << file << ": skeleton, " << n << " joints, " << roots.size()
            << (roots.size() == 1 ? " root" : " roots") << "\n";
  // Depth-first print of the hierarchy without recursion.
  std::vector<std::pair<int, int>> stack;
  for (auto r = roots.rbegin(); r != roots.rend(); ++r)
  {
    stack.emplace_back(*r, 0);
  }
  while (!stack.empty())
  {
    const auto [j, depth] = stack.back();
    stack.pop_back();
    std::cout << "  " << std::string(2 * static_cast<std::size_t>(std::min(depth, 40)), ' ') << "["
              << j << "] " << names->GetValue(j) << "\n";
    for (auto c = children[j].rbegin(); c != children[j].rend(); ++c)
    {
      stack.emplace_back(*c, depth + 1);
    }
  }
  if (clips.empty())
  {
    std::cout << "clips: none (the stored pose)\n";
  }
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    std::cout << "clip " << c << " '" << clips[c].Name << "': " << clips[c].Channels
              << " channels, " << clips[c].Keys << " keys, time " << HumanNumber(clips[c].Start)
              << " to " << HumanNumber(clips[c].End) << "\n";
  }
  if (timed)
  {
    std::cout << "time range: " << HumanNumber(range[0]) << " to " << HumanNumber(range[1]) << "\n";
  }
  return 0;
}

// The JSON members of one mesh (after "file" or a block's "name").
void MeshJson(vtkPointSet* mesh, const InfluenceStatistics& st, const std::string& posed)
{
  std::cout << ", \"points\": " << mesh->GetNumberOfPoints()
            << ", \"cells\": " << mesh->GetNumberOfCells() << ", \"influence_sets\": " << st.Sets
            << ", \"influences_per_vertex\": " << st.Components
            << ", \"max_nonzero_influences\": " << st.MaxNonZero
            << ", \"max_joint_index\": " << st.MaxJoint << ", \"weight_sum_range\": ["
            << JsonNumber(st.MinSum) << ", " << JsonNumber(st.MaxSum)
            << "], \"zero_weight_vertices\": " << st.ZeroWeight
            << ", \"has_normals\": " << (st.HasNormals ? "true" : "false")
            << ", \"posed\": " << (posed.empty() ? "false" : "true");
  if (!st.Error.empty())
  {
    std::cout << ", \"error\": " << JsonString(st.Error);
  }
}

// The text lines of one mesh, after its title line, each prefixed by `indent`.
void MeshText(const std::string& indent, const InfluenceStatistics& st, const std::string& posed)
{
  if (!posed.empty())
  {
    std::cout << indent << "posed by skinning (" << posed << "): drawn as is, not skinned again\n";
  }
  if (st.Sets == 0)
  {
    std::cout << indent << "no JOINTS_0/WEIGHTS_0 arrays: not skinned\n";
  }
  else
  {
    std::cout << indent << "influence sets: " << st.Sets << " (" << st.Components
              << " influences per vertex), at most " << st.MaxNonZero << " non-zero per vertex\n"
              << indent << "joint indices used: 0 to " << st.MaxJoint << "\n"
              << indent << "weight sums: " << HumanNumber(st.MinSum) << " to "
              << HumanNumber(st.MaxSum) << "\n"
              << indent << "vertices with all-zero weights: " << st.ZeroWeight << "\n";
  }
  if (!st.Error.empty())
  {
    std::cout << indent << "problem: " << st.Error << "\n";
  }
}

int MeshInfo(const std::string& file, bool json)
{
  std::string error;
  vtkSmartPointer<vtkDataObject> data = ReadMesh(file, error);
  if (!data)
  {
    return Fail("info", error);
  }
  if (auto* mesh = vtkPointSet::SafeDownCast(data))
  {
    const InfluenceStatistics st = ComputeInfluenceStatistics(mesh);
    const std::string posed = PosedMeshNote(mesh);
    if (json)
    {
      std::cout << "{\"type\": \"mesh\", \"file\": " << JsonString(file);
      MeshJson(mesh, st, posed);
      std::cout << "}\n";
    }
    else
    {
      std::cout << file << ": mesh (" << mesh->GetClassName() << "), " << mesh->GetNumberOfPoints()
                << " points, " << mesh->GetNumberOfCells() << " cells"
                << (st.HasNormals ? ", normals" : "") << "\n";
      MeshText("", st, posed);
    }
    return st.Error.empty() ? 0 : 1;
  }
  // A .vtm: each block (ReadMesh checked that every one is a point set).
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(data);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(blocks->NewIterator());
  std::vector<vtkPointSet*> meshes;
  std::vector<std::string> names;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    meshes.push_back(vtkPointSet::SafeDownCast(it->GetCurrentDataObject()));
    const char* name = it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME())
      ? it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME())
      : nullptr;
    names.emplace_back(name ? name : "");
  }
  bool ok = true;
  if (json)
  {
    std::cout << "{\"type\": \"multiblock mesh\", \"file\": " << JsonString(file)
              << ", \"blocks\": [";
  }
  else
  {
    std::cout << file << ": multi-block mesh, " << meshes.size() << " blocks\n";
  }
  for (std::size_t b = 0; b < meshes.size(); ++b)
  {
    const InfluenceStatistics st = ComputeInfluenceStatistics(meshes[b]);
    const std::string posed = PosedMeshNote(meshes[b]);
    ok = ok && st.Error.empty();
    if (json)
    {
      std::cout << (b ? ", " : "") << "{\"name\": " << JsonString(names[b]);
      MeshJson(meshes[b], st, posed);
      std::cout << "}";
    }
    else
    {
      std::cout << "  block " << b << (names[b].empty() ? "" : " '" + names[b] + "'") << ": "
                << meshes[b]->GetClassName() << ", " << meshes[b]->GetNumberOfPoints()
                << " points, " << meshes[b]->GetNumberOfCells() << " cells"
                << (st.HasNormals ? ", normals" : "") << "\n";
      MeshText("    ", st, posed);
    }
  }
  if (json)
  {
    std::cout << "]}\n";
  }
  return ok ? 0 : 1;
}

} // namespace

int Info(int argc, char** argv)
{
  const char* const usage = "info FILE [--json]";
  Arguments args;
  const std::string error = args.Parse(argc, argv, {}, { "--json" });
  if (args.Help)
  {
    return PrintUsage(usage);
  }
  if (!error.empty() || args.Positional.size() != 1)
  {
    return UsageError("info", usage, error.empty() ? "expected one input file" : error);
  }
  const std::string file = args.Positional[0];
  const bool json = args.Has("--json");
  const std::string ext = Extension(file);
  if (IsBVHFile(file))
  {
    return BVHInfo(file, json);
  }
  if (IsGLTFFile(file))
  {
    return GLTFInfo(file, json);
  }
  if (ext == ".vtp" && IsSkeletonFile(file))
  {
    return SkeletonInfo(file, json);
  }
  if (ext == ".vtp" || ext == ".vtu" || ext == ".vtm")
  {
    return MeshInfo(file, json);
  }
  return Fail(
    "info", "unsupported file type '" + ext + "' (expected .vtp, .vtu, .vtm, .bvh, .gltf or .glb)");
}

int Skin(int argc, char** argv)
{
  const char* const usage =
    "skin MESH.vtp|.vtu|.vtm SKELETON.vtp -o|--mesh-out OUT.vtp|.vtu|.vtm [--time T] "
    "[--no-normalize] [--method linear|dualquat]";
  Arguments args;
  std::string error =
    args.Parse(argc, argv, { "-o", "--mesh-out", "--time", "--method" }, { "--no-normalize" });
  if (args.Help)
  {
    return PrintUsage(usage);
  }
  if (error.empty())
  {
    error = args.Alias("--mesh-out", "-o"); // the posed mesh, as `ik` spells it
  }
  int method = vtkSkinningFilter::LINEAR;
  if (error.empty())
  {
    ParseSkinningMethod(args.Get("--method"), method, error);
  }
  if (error.empty() && args.Positional.size() != 2)
  {
    error = "expected a mesh and a skeleton";
  }
  if (error.empty() && !args.Has("-o"))
  {
    error = "-o OUT.vtp|.vtu|.vtm is required";
  }
  double time = 0.0;
  const bool timed = args.Has("--time");
  if (error.empty() && timed)
  {
    args.GetNumber("--time", time, error);
  }
  if (!error.empty())
  {
    return UsageError("skin", usage, error);
  }
  const std::string out = args.Get("-o");
  vtkSmartPointer<vtkDataObject> mesh = ReadMesh(args.Positional[0], error);
  if (!mesh)
  {
    return Fail("skin", error);
  }
  const std::string posed = PosedMeshNote(mesh);
  if (!posed.empty())
  {
    return Fail("skin",
      args.Positional[0] + " is already posed (" + posed +
        "): skinning it again would pose it twice; skin its bind-pose mesh (or render it as is)");
  }
  if (!CanWrite(mesh, out, error))
  {
    return Fail("skin", error);
  }

  ErrorCapture errors;
  vtkNew<vtkSkeletonReader> skeleton;
  skeleton->SetFileName(args.Positional[1].c_str());
  if (!timed)
  {
    skeleton->SetActiveClip(-1); // the skeleton's own pose; --time samples its clip
  }
  vtkNew<vtkSkinningFilter> skinning;
  errors.Watch(skeleton);
  errors.Watch(skinning);
  skinning->SetInputData(0, mesh);
  skinning->SetSkeletonConnection(skeleton->GetOutputPort());
  skinning->SetNormalizeWeights(!args.Has("--no-normalize"));
  skinning->SetMethod(method);
  if (timed)
  {
    skinning->UpdateInformation();
    CheckClipTime("skin", time, skinning->GetOutputInformation(0));
  }
  const int ok = timed ? skinning->UpdateTimeStep(time) : skinning->Update(0, nullptr);
  if (!ok || errors.Failed())
  {
    return Fail("skin", errors.Message("skinning failed"));
  }
  if (skinning->GetNumberOfZeroWeightVertices() > 0)
  {
    std::cerr << "armature skin: warning: " << skinning->GetNumberOfZeroWeightVertices()
              << " vertices have all-zero weights and keep their rest position\n";
  }
  if (!WriteDataObject(skinning->GetOutputDataObject(0), out, error))
  {
    return Fail("skin", error);
  }
  return 0;
}

} // namespace cli
} // namespace armature
