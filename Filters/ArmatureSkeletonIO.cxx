// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureSkeletonIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstring>

namespace armature
{
namespace vtk
{

namespace
{

std::string ReadMatrices(vtkPolyData* skeleton,
  const char* name,
  bool required,
  std::vector<Mat4>& out)
{
  vtkAbstractArray* abstract = skeleton->GetPointData()->GetAbstractArray(name);
  if (!abstract)
  {
    out.clear();
    return required ? std::string("the skeleton has no ") + name + " point array" : std::string();
  }
  vtkDataArray* a = vtkDataArray::SafeDownCast(abstract);
  if (!a)
  {
    out.clear();
    return std::string(name) + " must be a numeric array";
  }
  if (a->GetNumberOfComponents() != 16)
  {
    out.clear();
    return std::string(name) + " must have 16 components (a row-major 4x4 matrix), not " +
      std::to_string(a->GetNumberOfComponents());
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  if (a->GetNumberOfTuples() != n)
  {
    out.clear();
    return std::string(name) + " has " + std::to_string(a->GetNumberOfTuples()) + " tuples for " +
      std::to_string(n) + " joints";
  }
  // Every entry is overwritten below: a vector of the right size (a crowd's skeletons re-read
  // each step) is neither reallocated nor first reset to identities.
  out.resize(static_cast<std::size_t>(n));
  if (auto* doubles = vtkDoubleArray::FastDownCast(a))
  {
    // The usual case (the data contract writes doubles): straight from the array's memory,
    // no virtual GetTuple per joint.
    const double* m = doubles->GetPointer(0);
    for (vtkIdType j = 0; j < n; ++j)
    {
      out[j] = FromRowMajor(m + 16 * j);
    }
    return std::string();
  }
  double m[16];
  for (vtkIdType j = 0; j < n; ++j)
  {
    a->GetTuple(j, m);
    out[j] = FromRowMajor(m);
  }
  return std::string();
}

vtkSmartPointer<vtkDoubleArray> MatrixArray(const char* name, const std::vector<Mat4>& ms)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(16);
  a->SetNumberOfTuples(static_cast<vtkIdType>(ms.size()));
  double* p = a->GetPointer(0);
  for (std::size_t j = 0; j < ms.size(); ++j)
  {
    ToRowMajor(ms[j], p + 16 * j);
  }
  return a;
}

} // namespace

std::string ReadSkeleton(vtkPolyData* skeleton, Skeleton& out)
{
  out = Skeleton();
  if (!skeleton)
  {
    return "no skeleton";
  }
  const vtkIdType n = skeleton->GetNumberOfPoints();
  if (n == 0)
  {
    return "the skeleton has no joints";
  }
  vtkPointData* pd = skeleton->GetPointData();

  vtkAbstractArray* namesAbstract = pd->GetAbstractArray("JointName");
  if (!namesAbstract)
  {
    return "the skeleton has no JointName point array";
  }
  vtkStringArray* names = vtkStringArray::SafeDownCast(namesAbstract);
  if (!names)
  {
    return "JointName must be a vtkStringArray";
  }
  if (names->GetNumberOfComponents() != 1 || names->GetNumberOfTuples() != n)
  {
    return "JointName must have one string per joint (" + std::to_string(n) + ")";
  }

  vtkAbstractArray* parentsAbstract = pd->GetAbstractArray("JointParent");
  if (!parentsAbstract)
  {
    return "the skeleton has no JointParent point array";
  }
  vtkDataArray* parents = vtkDataArray::SafeDownCast(parentsAbstract);
  if (!parents || !IsIntegerArray(parents))
  {
    return "JointParent must be an integer array";
  }
  if (parents->GetNumberOfComponents() != 1 || parents->GetNumberOfTuples() != n)
  {
    return "JointParent must have one component and one value per joint (" + std::to_string(n) +
      ")";
  }

  out.Names.resize(static_cast<std::size_t>(n));
  out.Parents.resize(static_cast<std::size_t>(n));
  for (vtkIdType j = 0; j < n; ++j)
  {
    out.Names[j] = names->GetValue(j);
    const double p = parents->GetComponent(j, 0);
    // Anything outside int range is dangling anyway; keep it visible as such.
    out.Parents[j] = (p < -2147483647.0 || p > 2147483647.0) ? -2 : static_cast<int>(p);
  }

  std::string e = ReadMatrices(skeleton, "RestLocal", true, out.RestLocal);
  if (e.empty())
  {
    e = ReadMatrices(skeleton, "InverseBind", false, out.InverseBind);
  }
  if (e.empty())
  {
    e = ReadMatrices(skeleton, "PoseLocal", false, out.PoseLocal);
  }
  if (e.empty())
  {
    e = out.Finalize();
  }
  return e;
}

void WriteSkeleton(const Skeleton& s, vtkPolyData* out)
{
  const vtkIdType n = static_cast<vtkIdType>(s.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(n, 2 * n);
  for (vtkIdType j = 0; j < n; ++j)
  {
    const Vec3 o(s.PoseWorld[j][3]);
    points->SetPoint(j, o.x, o.y, o.z);
    if (s.Parents[j] >= 0)
    {
      const vtkIdType line[2] = { s.Parents[j], j };
      lines->InsertNextCell(2, line);
    }
  }
  out->SetPoints(points);
  out->SetVerts(nullptr);
  out->SetPolys(nullptr);
  out->SetStrips(nullptr);
  out->SetLines(lines);
  // Cell data of the input no longer matches the rebuilt lines.
  out->GetCellData()->Initialize();

  vtkPointData* pd = out->GetPointData();
  vtkNew<vtkStringArray> names;
  names->SetName("JointName");
  names->SetNumberOfValues(n);
  vtkNew<vtkIntArray> parents;
  parents->SetName("JointParent");
  parents->SetNumberOfValues(n);
  for (vtkIdType j = 0; j < n; ++j)
  {
    names->SetValue(j, s.Names[j]);
    parents->SetValue(j, s.Parents[j]);
  }
  pd->AddArray(names);
  pd->AddArray(parents);
  pd->AddArray(MatrixArray("RestLocal", s.RestLocal));
  pd->AddArray(MatrixArray("InverseBind", s.InverseBind));
  pd->AddArray(MatrixArray("PoseLocal", s.PoseLocal));
  pd->AddArray(MatrixArray("PoseWorld", s.PoseWorld));
  pd->AddArray(MatrixArray("Skinning", s.Skinning));
}

std::string ReadPose(vtkPolyData* skeleton, Skeleton& out)
{
  if (!skeleton || skeleton->GetNumberOfPoints() != static_cast<vtkIdType>(out.size()))
  {
    return "the skeleton's joints changed";
  }
  // ReadMatrices overwrites the vector in place: its size is kept, so nothing is allocated.
  std::string e = ReadMatrices(skeleton, "PoseLocal", false, out.PoseLocal);
  if (!e.empty())
  {
    return e;
  }
  if (out.PoseLocal.empty())
  {
    out.PoseLocal = out.RestLocal;
  }
  return out.UpdatePose();
}

std::string PoseFromClip(const AnimationClip& clip, double time, Skeleton& skeleton)
{
  ClipSampler sampler;
  std::string error = sampler.Prepare(clip, skeleton.RestLocal);
  if (!error.empty())
  {
    return error;
  }
  sampler.Sample(time, skeleton.PoseLocal);
  return skeleton.UpdatePose();
}

bool IsIntegerArray(vtkDataArray* array)
{
  switch (array ? array->GetDataType() : VTK_VOID)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

std::string ReadClips(vtkFieldData* fd, std::vector<AnimationClip>& clips)
{
  clips.clear();
  if (!fd)
  {
    return std::string();
  }
  vtkStringArray* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("ClipNames"));
  if (!names)
  {
    return fd->GetAbstractArray("ClipNames") ? "ClipNames must be a vtkStringArray" : "";
  }
  vtkDataArray* channels = fd->GetArray("ClipChannels");
  vtkDataArray* offsets = fd->GetArray("ClipChannelKeyOffsets");
  vtkDataArray* times = fd->GetArray("ClipKeyTimes");
  vtkDataArray* values = fd->GetArray("ClipKeyValues");
  if (!channels || !offsets || !times || !values)
  {
    return "the skeleton's field data has ClipNames but lacks one of ClipChannels, "
           "ClipChannelKeyOffsets, ClipKeyTimes, ClipKeyValues";
  }
  if (channels->GetNumberOfComponents() != 4)
  {
    return "ClipChannels must have 4 components (clip, joint, path, interpolation)";
  }
  const vtkIdType nc = channels->GetNumberOfTuples();
  if (offsets->GetNumberOfComponents() != 1 || offsets->GetNumberOfTuples() != nc + 1)
  {
    return "ClipChannelKeyOffsets must have one value per channel plus one";
  }
  if (times->GetNumberOfComponents() != 1 || values->GetNumberOfComponents() != 1)
  {
    return "ClipKeyTimes and ClipKeyValues must have one component";
  }
  clips.resize(static_cast<std::size_t>(names->GetNumberOfValues()));
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    clips[c].Name = names->GetValue(static_cast<vtkIdType>(c));
  }
  const vtkIdType nt = times->GetNumberOfTuples();
  const vtkIdType nv = values->GetNumberOfTuples();
  // Weights channels: their values per key are the targets of their morph node.
  vtkDataArray* morphTargets = fd->GetArray("MorphNodeTargets");
  vtkIdType valueCursor = 0;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    double tuple[4];
    channels->GetTuple(c, tuple);
    for (double x : tuple)
    {
      if (!(std::abs(x) < 2147483647.0) || x != std::floor(x))
      {
        return "ClipChannels tuple " + std::to_string(c) + " is not integral";
      }
    }
    const int clip = static_cast<int>(tuple[0]);
    if (clip < 0 || clip >= static_cast<int>(clips.size()))
    {
      return "ClipChannels tuple " + std::to_string(c) + " refers to clip " + std::to_string(clip) +
        " of " + std::to_string(clips.size());
    }
    const int path = static_cast<int>(tuple[2]);
    const int mode = static_cast<int>(tuple[3]);
    if (path < 0 || path > 3 || mode < 0 || mode > 2)
    {
      return "ClipChannels tuple " + std::to_string(c) +
        " has an unknown path (0 T, 1 R, 2 S, 3 weights) or interpolation (0 STEP, 1 LINEAR, 2 "
        "CUBICSPLINE)";
    }
    AnimationChannel ch;
    ch.Joint = static_cast<int>(tuple[1]);
    ch.Path = static_cast<TrackPath>(path);
    ch.Mode = static_cast<Interpolation>(mode);
    if (ch.Path == TrackPath::Weights)
    {
      if (!morphTargets || ch.Joint < 0 || ch.Joint >= morphTargets->GetNumberOfTuples())
      {
        return "ClipChannels tuple " + std::to_string(c) + " animates the weights of morph node " +
          std::to_string(ch.Joint) + " but MorphNodeTargets has " +
          std::to_string(morphTargets ? morphTargets->GetNumberOfTuples() : 0) + " morph nodes";
      }
      const double targets = morphTargets->GetComponent(ch.Joint, 0);
      if (!(targets >= 1 && targets < 1e6) || targets != std::floor(targets))
      {
        return "MorphNodeTargets value " + std::to_string(ch.Joint) +
          " is not a positive number of targets";
      }
      ch.Components = static_cast<int>(targets);
    }
    const double b = offsets->GetComponent(c, 0);
    const double e = offsets->GetComponent(c + 1, 0);
    if (!(b >= 0 && e >= b && e <= static_cast<double>(nt)))
    {
      return "ClipChannelKeyOffsets are not increasing within ClipKeyTimes at channel " +
        std::to_string(c);
    }
    const vtkIdType kb = static_cast<vtkIdType>(b);
    const vtkIdType ke = static_cast<vtkIdType>(e);
    const vtkIdType perKey = ch.ValueComponents() * (ch.Mode == Interpolation::CubicSpline ? 3 : 1);
    const vtkIdType count = (ke - kb) * perKey;
    if (valueCursor + count > nv)
    {
      return "ClipKeyValues is too short for channel " + std::to_string(c);
    }
    ch.Times.resize(static_cast<std::size_t>(ke - kb));
    for (vtkIdType k = kb; k < ke; ++k)
    {
      ch.Times[k - kb] = times->GetComponent(k, 0);
    }
    ch.Values.resize(static_cast<std::size_t>(count));
    for (vtkIdType i = 0; i < count; ++i)
    {
      ch.Values[i] = values->GetComponent(valueCursor + i, 0);
    }
    valueCursor += count;
    clips[clip].Channels.push_back(std::move(ch));
  }
  if (valueCursor != nv)
  {
    return "ClipKeyValues has " + std::to_string(nv - valueCursor) + " values beyond its channels";
  }
  return std::string();
}

std::string WriteMorphWeights(const AnimationClip* clip, double time, vtkFieldData* fd)
{
  if (!clip)
  {
    return std::string();
  }
  for (int a = fd->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    const char* name = fd->GetArrayName(a);
    if (name && std::strncmp(name, "MorphWeights_", 13) == 0)
    {
      fd->RemoveArray(a);
    }
  }
  auto* nodes = vtkStringArray::SafeDownCast(fd->GetAbstractArray("MorphNodes"));
  std::vector<double> values;
  for (const AnimationChannel& ch : clip->Channels)
  {
    if (ch.Path != TrackPath::Weights)
    {
      continue;
    }
    if (!nodes || ch.Joint < 0 || ch.Joint >= nodes->GetNumberOfValues())
    {
      return "a weights channel animates morph node " + std::to_string(ch.Joint) +
        " but MorphNodes has " + std::to_string(nodes ? nodes->GetNumberOfValues() : 0) + " names";
    }
    values.resize(static_cast<std::size_t>(ch.Components));
    SampleTrack(ch.View(), time, values.data());
    vtkNew<vtkDoubleArray> weights;
    weights->SetName(("MorphWeights_" + nodes->GetValue(ch.Joint)).c_str());
    weights->SetNumberOfTuples(ch.Components);
    std::copy(values.begin(), values.end(), weights->GetPointer(0));
    fd->AddArray(weights);
  }
  return std::string();
}

void RemoveClips(vtkFieldData* fd)
{
  for (const char* name :
    { "ClipNames", "ClipChannels", "ClipChannelKeyOffsets", "ClipKeyTimes", "ClipKeyValues" })
  {
    fd->RemoveArray(name);
  }
}

void WriteClips(const std::vector<AnimationClip>& clips, vtkFieldData* fd)
{
  RemoveClips(fd);
  if (clips.empty())
  {
    return;
  }
  vtkNew<vtkStringArray> names;
  names->SetName("ClipNames");
  vtkNew<vtkIntArray> channels;
  channels->SetName("ClipChannels");
  channels->SetNumberOfComponents(4);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetName("ClipChannelKeyOffsets");
  vtkNew<vtkDoubleArray> times;
  times->SetName("ClipKeyTimes");
  vtkNew<vtkDoubleArray> values;
  values->SetName("ClipKeyValues");
  offsets->InsertNextValue(0);
  for (std::size_t c = 0; c < clips.size(); ++c)
  {
    names->InsertNextValue(clips[c].Name);
    for (const AnimationChannel& ch : clips[c].Channels)
    {
      const int tuple[4] = {
        static_cast<int>(c), ch.Joint, static_cast<int>(ch.Path), static_cast<int>(ch.Mode)
      };
      channels->InsertNextTypedTuple(tuple);
      for (double t : ch.Times)
      {
        times->InsertNextValue(t);
      }
      for (double v : ch.Values)
      {
        values->InsertNextValue(v);
      }
      offsets->InsertNextValue(times->GetNumberOfTuples());
    }
  }
  fd->AddArray(names);
  fd->AddArray(channels);
  fd->AddArray(offsets);
  fd->AddArray(times);
  fd->AddArray(values);
}

bool ToScalarType(int vtkType, ScalarType& out)
{
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      out = ScalarType::Int8;
      return true;
    case VTK_UNSIGNED_CHAR:
      out = ScalarType::UInt8;
      return true;
    case VTK_SHORT:
      out = ScalarType::Int16;
      return true;
    case VTK_UNSIGNED_SHORT:
      out = ScalarType::UInt16;
      return true;
    case VTK_INT:
      out = ScalarType::Int32;
      return true;
    case VTK_UNSIGNED_INT:
      out = ScalarType::UInt32;
      return true;
    case VTK_LONG:
    case VTK_LONG_LONG:
    case VTK_ID_TYPE:
      out = sizeof(long) == 8 || vtkType != VTK_LONG ? ScalarType::Int64 : ScalarType::Int32;
      return true;
    case VTK_UNSIGNED_LONG:
    case VTK_UNSIGNED_LONG_LONG:
      out = sizeof(unsigned long) == 8 || vtkType != VTK_UNSIGNED_LONG ? ScalarType::UInt64
                                                                       : ScalarType::UInt32;
      return true;
    case VTK_FLOAT:
      out = ScalarType::Float32;
      return true;
    case VTK_DOUBLE:
      out = ScalarType::Float64;
      return true;
    default:
      return false;
  }
}

vtkDataArray* Contiguous(vtkDataArray* a, std::vector<vtkSmartPointer<vtkDataArray>>& keep)
{
  if (a->HasStandardMemoryLayout())
  {
    return a;
  }
  vtkSmartPointer<vtkDataArray> copy =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(a->GetDataType()));
  copy->DeepCopy(a);
  keep.push_back(copy);
  return copy;
}

} // namespace vtk
} // namespace armature
