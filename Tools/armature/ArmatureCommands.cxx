#include "ArmatureCommands.h"

#include "ArmatureBVHCommands.h"
#include "ArmatureCLIUtilities.h"
#include "ArmatureGLTFCommands.h"

#include "vtkSkeletonReader.h"
#include "vtkSkinningFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkInformation.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace armature
{
namespace cli
{

std::string Arguments::Parse(int argc, char** argv, const std::vector<std::string>& valueOptions,
  const std::vector<std::string>& flags)
{
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))
    {
      if (std::find(valueOptions.begin(), valueOptions.end(), a) != valueOptions.end())
      {
        if (i + 1 >= argc)
        {
          return "option " + a + " needs a value";
        }
        this->Options[a] = argv[++i];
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

namespace
{

void PrintJsonString(std::ostream& os, const std::string& s)
{
  os << '"';
  for (const char c : s)
  {
    switch (c)
    {
      case '"':
        os << "\\\"";
        break;
      case '\\':
        os << "\\\\";
        break;
      case '\n':
        os << "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          os << "\\u00" << "0123456789abcdef"[(c >> 4) & 0xf] << "0123456789abcdef"[c & 0xf];
        }
        else
        {
          os << c;
        }
    }
  }
  os << '"';
}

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
    std::cout << "{\"type\": \"skeleton\", \"file\": ";
    PrintJsonString(std::cout, file);
    std::cout << ", \"joints\": [";
    for (vtkIdType j = 0; j < n; ++j)
    {
      std::cout << (j ? ", " : "") << "{\"index\": " << j << ", \"name\": ";
      PrintJsonString(std::cout, names->GetValue(j));
      std::cout << ", \"parent\": " << parent[j] << "}";
    }
    std::cout << "], \"roots\": [";
    for (std::size_t r = 0; r < roots.size(); ++r)
    {
      std::cout << (r ? ", " : "") << roots[r];
    }
    std::cout << "], \"clips\": [";
    for (std::size_t c = 0; c < clips.size(); ++c)
    {
      std::cout << (c ? ", " : "") << "{\"name\": ";
      PrintJsonString(std::cout, clips[c].Name);
      std::cout << ", \"channels\": " << clips[c].Channels << ", \"keys\": " << clips[c].Keys
                << ", \"time_range\": [" << clips[c].Start << ", " << clips[c].End << "]}";
    }
    std::cout << "]";
    if (timed)
    {
      std::cout << ", \"time_range\": [" << range[0] << ", " << range[1] << "]";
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
    std::cout << "  " << std::string(2 * static_cast<std::size_t>(std::min(depth, 40)), ' ') << "[" << j
              << "] " << names->GetValue(j) << "\n";
    for (auto c = children[j].rbegin(); c != children[j].rend(); ++c)
    {
      stack.emplace_back(*c, depth + 1);
    }
  }
  if (clips.empty())
  {
    std::cout << "clips: none (bind pose)\n";
  }
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    std::cout << "clip " << c << " '" << clips[c].Name << "': " << clips[c].Channels
              << " channels, " << clips[c].Keys << " keys, time " << clips[c].Start << " to "
              << clips[c].End << "\n";
  }
  if (timed)
  {
    std::cout << "time range: " << range[0] << " to " << range[1] << "\n";
  }
  return 0;
}

int MeshInfo(const std::string& file, bool json)
{
  std::string error;
  vtkSmartPointer<vtkPointSet> mesh = ReadPointSet(file, error);
  if (!mesh)
  {
    return Fail("info", error);
  }
  const InfluenceStatistics st = ComputeInfluenceStatistics(mesh);
  if (json)
  {
    std::cout << "{\"type\": \"mesh\", \"file\": ";
    PrintJsonString(std::cout, file);
    std::cout << ", \"points\": " << mesh->GetNumberOfPoints() << ", \"cells\": "
              << mesh->GetNumberOfCells() << ", \"influence_sets\": " << st.Sets
              << ", \"influences_per_vertex\": " << st.Components
              << ", \"max_nonzero_influences\": " << st.MaxNonZero
              << ", \"max_joint_index\": " << st.MaxJoint << ", \"weight_sum_range\": ["
              << st.MinSum << ", " << st.MaxSum << "], \"zero_weight_vertices\": " << st.ZeroWeight
              << ", \"has_normals\": " << (st.HasNormals ? "true" : "false");
    if (!st.Error.empty())
    {
      std::cout << ", \"error\": ";
      PrintJsonString(std::cout, st.Error);
    }
    std::cout << "}\n";
  }
  else
  {
    std::cout << file << ": mesh (" << mesh->GetClassName() << "), " << mesh->GetNumberOfPoints()
              << " points, " << mesh->GetNumberOfCells() << " cells"
              << (st.HasNormals ? ", normals" : "") << "\n";
    if (st.Sets == 0)
    {
      std::cout << "no JOINTS_0/WEIGHTS_0 arrays: not skinned\n";
    }
    else
    {
      std::cout << "influence sets: " << st.Sets << " (" << st.Components
                << " influences per vertex), at most " << st.MaxNonZero
                << " non-zero per vertex\n"
                << "joint indices used: 0 to " << st.MaxJoint << "\n"
                << "weight sums: " << st.MinSum << " to " << st.MaxSum << "\n"
                << "vertices with all-zero weights: " << st.ZeroWeight << "\n";
    }
    if (!st.Error.empty())
    {
      std::cout << "problem: " << st.Error << "\n";
    }
  }
  return st.Error.empty() ? 0 : 1;
}

} // namespace

int Info(int argc, char** argv)
{
  Arguments args;
  std::string error = args.Parse(argc, argv, {}, { "--json" });
  if (!error.empty() || args.Positional.size() != 1)
  {
    std::cerr << "usage: armature info FILE [--json]\n";
    if (!error.empty())
    {
      std::cerr << "armature info: error: " << error << "\n";
    }
    return 2;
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
  if (ext == ".vtp" || ext == ".vtu")
  {
    return MeshInfo(file, json);
  }
  return Fail("info", "unsupported file type '" + ext + "' (expected .vtp, .vtu, .bvh, .gltf or .glb)");
}

int Skin(int argc, char** argv)
{
  Arguments args;
  std::string error =
    args.Parse(argc, argv, { "-o", "--time", "--method" }, { "--no-normalize" });
  int method = vtkSkinningFilter::LINEAR;
  if (error.empty())
  {
    ParseSkinningMethod(args.Get("--method"), method, error);
  }
  if (!error.empty() || args.Positional.size() != 2 || !args.Has("-o"))
  {
    std::cerr << "usage: armature skin MESH.vtp|.vtu SKELETON.vtp -o OUT.vtp|.vtu [--time T] "
                 "[--no-normalize] [--method linear|dualquat]\n";
    if (!error.empty())
    {
      std::cerr << "armature skin: error: " << error << "\n";
    }
    return 2;
  }
  double time = 0.0;
  const bool timed = args.Has("--time");
  if (timed && !args.GetNumber("--time", time, error))
  {
    return Fail("skin", error);
  }
  const std::string out = args.Get("-o");
  vtkSmartPointer<vtkPointSet> mesh = ReadPointSet(args.Positional[0], error);
  if (!mesh)
  {
    return Fail("skin", error);
  }
  if (!CanWrite(mesh, out, error))
  {
    return Fail("skin", error);
  }

  ErrorCapture errors;
  vtkNew<vtkSkeletonReader> skeleton;
  skeleton->SetFileName(args.Positional[1].c_str());
  vtkNew<vtkSkinningFilter> skinning;
  errors.Watch(skeleton);
  errors.Watch(skinning);
  skinning->SetInputData(0, mesh);
  skinning->SetSkeletonConnection(skeleton->GetOutputPort());
  skinning->SetNormalizeWeights(!args.Has("--no-normalize"));
  skinning->SetMethod(method);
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
