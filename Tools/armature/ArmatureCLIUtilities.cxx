// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureCLIUtilities.h"

#include "vtkAlgorithm.h"
#include "vtkAppendPolyData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSkinningFilter.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLDataSetWriter.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <locale>
#include <sstream>

namespace armature
{
namespace cli
{

namespace
{
/// A VTK message without its "ERROR: In file, line N\nvtkClass (0x...): " preamble and its
/// trailing newlines; "" for the executive's echo of an error already reported.
std::string CleanVTKMessage(std::string message)
{
  const bool preamble =
    (message.compare(0, 10, "ERROR: In ") == 0 || message.compare(0, 12, "Warning: In ") == 0 ||
      message.compare(0, 19, "Generic Warning: In") == 0) &&
    message.find('\n') != std::string::npos;
  if (preamble)
  {
    message = message.substr(message.find('\n') + 1);
  }
  const std::size_t prefix = message.find("): ");
  if (prefix < 80) // npos when absent
  {
    message = message.substr(prefix + 3);
  }
  if (message.find("returned failure for request") != std::string::npos)
  {
    return std::string();
  }
  while (
    !message.empty() && (message.back() == '\n' || message.back() == ' ' || message.back() == '\r'))
  {
    message.pop_back();
  }
  return message;
}
} // namespace

class ErrorCapture::Observer : public vtkCommand
{
public:
  static Observer* New() { return new Observer; }
  std::vector<std::string>* Errors = nullptr;
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    if (event != vtkCommand::ErrorEvent || !callData || !this->Errors)
    {
      return;
    }
    const std::string message = CleanVTKMessage(static_cast<const char*>(callData));
    if (!message.empty())
    {
      this->Errors->push_back(message);
    }
  }
};

ErrorCapture::ErrorCapture()
{
  vtkNew<Observer> observer;
  observer->Errors = &this->Errors;
  this->Command = observer.Get();
}

ErrorCapture::~ErrorCapture()
{
  // The watched objects may outlive the capture: their observer then records nothing.
  static_cast<Observer*>(this->Command.Get())->Errors = nullptr;
}

void ErrorCapture::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
}

std::string ErrorCapture::Message(const std::string& fallback) const
{
  if (this->Errors.empty())
  {
    return fallback;
  }
  std::string all;
  for (const std::string& e : this->Errors)
  {
    all += (all.empty() ? "" : "; ") + e;
  }
  return all;
}

std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null"; // JSON has no NaN or infinity
  }
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value + 0.0); // + 0.0: no "-0"
  return std::string(buffer, r.ptr);
}

std::string HumanNumber(double value)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(6);
  os << value + 0.0;
  return os.str();
}

std::string JsonString(const std::string& text)
{
  static const char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (u < 0x20)
    {
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

vtkSmartPointer<vtkPolyData> AppendBlocks(vtkMultiBlockDataSet* blocks)
{
  vtkNew<vtkAppendPolyData> append;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(blocks->NewIterator());
  vtkAbstractArray* posed = nullptr;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
    {
      append->AddInputData(pd);
      if (!posed)
      {
        posed =
          pd->GetFieldData()->GetAbstractArray(vtkSkinningFilter::GetSkinnedAtTimeArrayName());
      }
    }
  }
  append->Update();
  vtkSmartPointer<vtkPolyData> out = append->GetOutput();
  if (posed)
  {
    // vtkAppendPolyData drops field data: the appended mesh is still posed, and says so.
    out->GetFieldData()->AddArray(posed);
  }
  return out;
}

std::string CheckClipTime(const std::string& command, double time, const double range[2])
{
  if (!(time < range[0] || time > range[1]))
  {
    return std::string();
  }
  const std::string held = HumanNumber(time < range[0] ? range[0] : range[1]);
  std::cerr << "armature " << command << ": warning: time " << HumanNumber(time)
            << " is outside the clip (" << HumanNumber(range[0]) << " to " << HumanNumber(range[1])
            << " s): the pose at " << held << " s is held\n";
  return ", held at " + held;
}

std::string CheckClipTime(const std::string& command, double time, vtkInformation* info)
{
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::TIME_RANGE()))
  {
    return std::string();
  }
  double range[2];
  info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range);
  return CheckClipTime(command, time, range);
}

namespace
{
/// The command that RouteVTKMessages reports for; a plain array so that it outlives every
/// static destructor that might still log.
char RoutedCommand[32] = "";

/// The last message the logger reported: VTK 9.1 hands each vtkErrorMacro/vtkWarningMacro
/// message to the logger and then to the output window, and the tool prints it once.
std::string LastLogged;

void ReportVTK(const char* kind, const char* text, bool logged)
{
  const std::string message = CleanVTKMessage(text ? text : "");
  if (message.empty())
  {
    return;
  }
  if (!logged && message == LastLogged)
  {
    LastLogged.clear();
    return;
  }
  LastLogged = logged ? message : std::string();
  std::cerr << "armature " << RoutedCommand << ": " << kind << ": " << message << "\n";
}

/// VTK's output window for the tool: one "armature <command>: error|warning: ..." line each.
class CLIOutputWindow : public vtkOutputWindow
{
public:
  static CLIOutputWindow* New();
  vtkTypeMacro(CLIOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { ReportVTK("warning", text, false); }
  void DisplayErrorText(const char* text) override { ReportVTK("error", text, false); }
  void DisplayWarningText(const char* text) override { ReportVTK("warning", text, false); }
  void DisplayGenericWarningText(const char* text) override { ReportVTK("warning", text, false); }
  void DisplayDebugText(const char*) override {}

protected:
  CLIOutputWindow() = default;
  ~CLIOutputWindow() override = default;

private:
  CLIOutputWindow(const CLIOutputWindow&) = delete;
  void operator=(const CLIOutputWindow&) = delete;
};
vtkStandardNewMacro(CLIOutputWindow);

/// vtkLogger's callback: warnings and errors as the tool's own lines, the rest dropped.
void LogToCLI(void*, const vtkLogger::Message& message)
{
  if (message.verbosity <= vtkLogger::VERBOSITY_ERROR)
  {
    ReportVTK("error", message.message, true);
  }
  else if (message.verbosity == vtkLogger::VERBOSITY_WARNING)
  {
    ReportVTK("warning", message.message, true);
  }
}
} // namespace

void RouteVTKMessages(const std::string& command)
{
  std::snprintf(RoutedCommand, sizeof(RoutedCommand), "%s", command.c_str());
  vtkNew<CLIOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  // The logger writes to stderr itself (with preambles and ANSI colours): silence that and
  // take its warnings and errors through the same reporting instead.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkLogger::AddCallback("armature", LogToCLI, nullptr, vtkLogger::VERBOSITY_WARNING);
}

std::string Extension(const std::string& path)
{
  std::string ext = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

namespace
{
template <class Reader>
vtkSmartPointer<vtkPointSet> Read(const std::string& path, std::string& error)
{
  vtkNew<Reader> reader;
  ErrorCapture errors;
  errors.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.Failed() || reader->GetErrorCode() != 0 || !reader->GetOutput())
  {
    error = "cannot read " + path + ": " + errors.Message("not a valid VTK XML file");
    return nullptr;
  }
  vtkSmartPointer<vtkPointSet> out = reader->GetOutput();
  return out;
}
} // namespace

vtkSmartPointer<vtkPointSet> ReadPointSet(const std::string& path, std::string& error)
{
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  const std::string ext = Extension(path);
  if (ext == ".vtp")
  {
    return Read<vtkXMLPolyDataReader>(path, error);
  }
  if (ext == ".vtu")
  {
    return Read<vtkXMLUnstructuredGridReader>(path, error);
  }
  error = "unsupported mesh file type '" + ext + "' for " + path + " (expected .vtp or .vtu)";
  return nullptr;
}

vtkSmartPointer<vtkDataObject> ReadMesh(const std::string& path, std::string& error)
{
  if (Extension(path) != ".vtm")
  {
    return ReadPointSet(path, error);
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  ErrorCapture errors;
  errors.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (errors.Failed() || reader->GetErrorCode() != 0 || !blocks)
  {
    error = "cannot read " + path + ": " + errors.Message("not a valid VTK XML multiblock file");
    return nullptr;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(blocks->NewIterator());
  vtkIdType points = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* block = vtkPointSet::SafeDownCast(it->GetCurrentDataObject());
    if (!block)
    {
      error = path + ": block " + std::to_string(it->GetCurrentFlatIndex()) +
        " is not a mesh (polydata or unstructured grid)";
      return nullptr;
    }
    points += block->GetNumberOfPoints();
  }
  if (points == 0)
  {
    error = path + " holds no mesh (no points in any block)";
    return nullptr;
  }
  vtkSmartPointer<vtkDataObject> out = blocks;
  return out;
}

std::string PosedMeshNote(vtkDataObject* mesh)
{
  const char* const name = vtkSkinningFilter::GetSkinnedAtTimeArrayName();
  vtkDataArray* marker = nullptr;
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(mesh))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !marker && !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        marker = ds->GetFieldData()->GetArray(name);
      }
    }
  }
  else if (mesh)
  {
    marker = mesh->GetFieldData()->GetArray(name);
  }
  if (!marker)
  {
    return std::string();
  }
  const double t = marker->GetNumberOfTuples() > 0 ? marker->GetTuple1(0) : std::nan("");
  return std::string("field array ") + name + " = " +
    (std::isnan(t) ? std::string("NaN, a pose without time") : HumanNumber(t));
}

bool IsSkeletonFile(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPointSet> data = ReadPointSet(path, error);
  return data && data->GetPointData()->GetAbstractArray("JointName");
}

bool CanWrite(vtkDataObject* data, const std::string& path, std::string& error)
{
  const std::string ext = Extension(path);
  if (ext == ".vtp" && !vtkPolyData::SafeDownCast(data))
  {
    error = "cannot write a " + std::string(data->GetClassName()) + " to " + path +
      (vtkCompositeDataSet::SafeDownCast(data) ? " (use .vtm)" : " (use .vtu)");
    return false;
  }
  if (ext == ".vtu" && !vtkPointSet::SafeDownCast(data))
  {
    error = "cannot write a " + std::string(data->GetClassName()) + " to " + path;
    return false;
  }
  if (ext == ".vtm" && !vtkCompositeDataSet::SafeDownCast(data))
  {
    error = "cannot write a " + std::string(data->GetClassName()) + " to " + path + " (use .vtp)";
    return false;
  }
  if (ext != ".vtp" && ext != ".vtu" && ext != ".vtm")
  {
    error = "unsupported output file type '" + ext + "' (expected .vtp, .vtu or .vtm)";
    return false;
  }
  return true;
}

bool WriteDataObject(vtkDataObject* data, const std::string& path, std::string& error)
{
  if (!CanWrite(data, path, error))
  {
    return false;
  }
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkXMLWriter> writer;
  if (ext == ".vtp")
  {
    writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  }
  else if (ext == ".vtu")
  {
    vtkSmartPointer<vtkDataObject> grid = data;
    if (!vtkUnstructuredGrid::SafeDownCast(data))
    {
      // A polydata written as .vtu: the dataset writer picks the right format by type, so
      // use the unstructured writer only for grids and the generic one otherwise.
      writer = vtkSmartPointer<vtkXMLDataSetWriter>::New();
    }
    else
    {
      writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    }
  }
  else
  {
    writer = vtkSmartPointer<vtkXMLMultiBlockDataWriter>::New();
  }
  ErrorCapture errors;
  errors.Watch(writer);
  writer->SetInputDataObject(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  if (!writer->Write() || errors.Failed())
  {
    error = "cannot write " + path + ": " + errors.Message("write failed");
    return false;
  }
  return true;
}

std::vector<ClipSummary> SummarizeClips(vtkFieldData* fd)
{
  std::vector<ClipSummary> clips;
  auto* names = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray("ClipNames") : nullptr);
  vtkDataArray* channels = fd ? fd->GetArray("ClipChannels") : nullptr;
  vtkDataArray* offsets = fd ? fd->GetArray("ClipChannelKeyOffsets") : nullptr;
  vtkDataArray* times = fd ? fd->GetArray("ClipKeyTimes") : nullptr;
  if (!names || !channels || !offsets || !times)
  {
    return clips;
  }
  clips.resize(static_cast<std::size_t>(names->GetNumberOfValues()));
  std::vector<bool> first(clips.size(), true);
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    clips[c].Name = names->GetValue(static_cast<vtkIdType>(c));
  }
  for (vtkIdType ch = 0; ch < channels->GetNumberOfTuples(); ++ch)
  {
    const auto clip = static_cast<std::size_t>(channels->GetComponent(ch, 0));
    const auto b = static_cast<vtkIdType>(offsets->GetComponent(ch, 0));
    const auto e = static_cast<vtkIdType>(offsets->GetComponent(ch + 1, 0));
    if (clip >= clips.size() || e <= b)
    {
      continue;
    }
    ClipSummary& s = clips[clip];
    ++s.Channels;
    s.Keys += e - b;
    const double t0 = times->GetComponent(b, 0);
    const double t1 = times->GetComponent(e - 1, 0);
    s.Start = first[clip] ? t0 : std::min(s.Start, t0);
    s.End = first[clip] ? t1 : std::max(s.End, t1);
    first[clip] = false;
  }
  return clips;
}

InfluenceStatistics ComputeInfluenceStatistics(vtkPointSet* mesh)
{
  InfluenceStatistics st;
  vtkPointData* pd = mesh->GetPointData();
  st.HasNormals = pd->GetNormals() || pd->GetArray("Normals");
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> sums(static_cast<std::size_t>(n), 0.0);
  std::vector<int> nonZero(static_cast<std::size_t>(n), 0);
  for (int s = 0;; ++s)
  {
    vtkDataArray* j = pd->GetArray(("JOINTS_" + std::to_string(s)).c_str());
    vtkDataArray* w = pd->GetArray(("WEIGHTS_" + std::to_string(s)).c_str());
    if (!j && !w)
    {
      break;
    }
    if (!j || !w || j->GetNumberOfComponents() != w->GetNumberOfComponents() ||
      j->GetNumberOfTuples() != n || w->GetNumberOfTuples() != n)
    {
      st.Error = "JOINTS_" + std::to_string(s) + "/WEIGHTS_" + std::to_string(s) +
        " are missing one of the pair or do not match in shape";
      break;
    }
    ++st.Sets;
    const int c = j->GetNumberOfComponents();
    st.Components += c;
    for (vtkIdType v = 0; v < n; ++v)
    {
      for (int k = 0; k < c; ++k)
      {
        const double weight = w->GetComponent(v, k);
        if (!std::isfinite(weight) || weight < 0)
        {
          if (st.Error.empty())
          {
            st.Error = "vertex " + std::to_string(v) + " has weight " + std::to_string(weight);
          }
          continue;
        }
        if (weight != 0)
        {
          sums[v] += weight;
          ++nonZero[v];
          st.MaxJoint = std::max(st.MaxJoint, static_cast<long long>(j->GetComponent(v, k)));
        }
      }
    }
  }
  if (st.Sets > 0 && n > 0)
  {
    st.MinSum = *std::min_element(sums.begin(), sums.end());
    st.MaxSum = *std::max_element(sums.begin(), sums.end());
    st.MaxNonZero = *std::max_element(nonZero.begin(), nonZero.end());
    st.ZeroWeight = std::count(sums.begin(), sums.end(), 0.0);
  }
  return st;
}

bool ParseSkinningMethod(const std::string& value, int& method, std::string& error)
{
  if (value.empty() || value == "linear")
  {
    method = vtkSkinningFilter::LINEAR;
    return true;
  }
  if (value == "dualquat")
  {
    method = vtkSkinningFilter::DUAL_QUATERNION;
    return true;
  }
  error = "--method must be linear or dualquat, not '" + value + "'";
  return false;
}

} // namespace cli
} // namespace armature
