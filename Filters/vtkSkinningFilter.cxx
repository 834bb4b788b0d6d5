// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinningFilter.h"

#include "ArmatureInfluenceIO.h"
#include "ArmatureMorphIO.h"
#include "ArmatureSkeletonIO.h"
#include "CrowdPoseJob.h"
#include "DualQuaternionSkinningJob.h"
#include "PosePaletteJob.h"
#include "SkinningJob.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSkinningFilter);

namespace
{

using armature::vtk::Contiguous;
using armature::vtk::ToScalarType;

// An output array of `like`'s type and shape, reused from the previous execution when no one
// else holds it (the pipeline released it from the old output).
vtkDataArray* OutputArray(vtkDataArray* like,
  const char* name,
  vtkSmartPointer<vtkDataArray>& cached)
{
  if (!cached || cached->GetReferenceCount() != 1 || cached->GetDataType() != like->GetDataType() ||
    cached->GetNumberOfComponents() != like->GetNumberOfComponents() ||
    cached->GetNumberOfTuples() != like->GetNumberOfTuples())
  {
    cached =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(like->GetDataType()));
    cached->SetNumberOfComponents(like->GetNumberOfComponents());
    cached->SetNumberOfTuples(like->GetNumberOfTuples());
  }
  cached->SetName(name);
  cached->Modified();
  return cached;
}

// A block's input MTime, its field data included (vtkDataObject's MTime leaves it out).
vtkMTimeType InputStamp(vtkPointSet* input)
{
  return std::max(input->GetMTime(), input->GetFieldData()->GetMTime());
}

// What a skeleton's joints are read from (its number of points, then JointName, JointParent,
// RestLocal and InverseBind with their MTimes): while it stays the same, a new pose re-reads
// PoseLocal alone, which `pose` gets when asked for. One pass over the point arrays, each
// name compared once (a crowd's skeletons are stamped at every step): the first array of a name
// is the one GetAbstractArray(name) finds.
std::array<std::pair<vtkAbstractArray*, vtkMTimeType>, 5> JointsStamp(vtkPolyData* skeleton,
  vtkAbstractArray** pose = nullptr)
{
  static const char* const names[5] = {
    "JointName", "JointParent", "RestLocal", "InverseBind", "PoseLocal"
  };
  vtkAbstractArray* found[5] = { nullptr, nullptr, nullptr, nullptr, nullptr };
  vtkPointData* pd = skeleton->GetPointData();
  const int n = pd->GetNumberOfArrays();
  for (int i = 0; i < n; ++i)
  {
    vtkAbstractArray* a = pd->GetAbstractArray(i);
    const char* name = a ? a->GetName() : nullptr;
    if (!name)
    {
      continue;
    }
    // The name's first letter picks the one name it can be.
    int k = -1;
    switch (name[0])
    {
      case 'J':
        k = std::strncmp(name, "JointN", 6) == 0 ? 0 : 1;
        break;
      case 'R':
        k = 2;
        break;
      case 'I':
        k = 3;
        break;
      case 'P':
        k = 4;
        break;
      default:
        break;
    }
    if (k >= 0 && !found[k] && std::strcmp(name, names[k]) == 0)
    {
      found[k] = a;
    }
  }
  std::array<std::pair<vtkAbstractArray*, vtkMTimeType>, 5> stamp{};
  stamp[0] = { nullptr, static_cast<vtkMTimeType>(skeleton->GetNumberOfPoints()) };
  for (int k = 0; k < 4; ++k)
  {
    stamp[k + 1] = { found[k], found[k] ? found[k]->GetMTime() : 0 };
  }
  if (pose)
  {
    *pose = found[4];
  }
  return stamp;
}

// What a skeleton's pose is read from besides its joints: the skeleton's and its point data's
// own MTimes (Modified() on either, without visiting every array as GetMTime does) and its
// PoseLocal array (JointsStamp's `pose`) with its MTime.
std::array<std::pair<const void*, vtkMTimeType>, 3> PoseStamp(vtkPolyData* skeleton,
  vtkAbstractArray* pose)
{
  vtkPointData* pd = skeleton->GetPointData();
  return { { { skeleton, skeleton->vtkObject::GetMTime() },
    { pd, pd->vtkObject::GetMTime() },
    { pose, pose ? pose->GetMTime() : 0 } } };
}

armature::VertexStream Stream(vtkDataArray* in, vtkDataArray* out)
{
  armature::VertexStream s;
  s.Components = in->GetNumberOfComponents();
  ToScalarType(in->GetDataType(), s.Type);
  s.In = armature::RawBytes(
    in->GetVoidPointer(0), static_cast<std::size_t>(in->GetNumberOfValues()), s.Type);
  s.Out = armature::RawBytes(
    out->GetVoidPointer(0), static_cast<std::size_t>(out->GetNumberOfValues()), s.Type);
  return s;
}

} // namespace

struct vtkSkinningFilter::vtkInternals
{
  // Per block (flat index): validation results, reusable output arrays, the block's own
  // skeleton and palettes (crowds), and the job of the current execution. The members read
  // or written every step come first, together: a crowd step visits every block, and after
  // the kernel has streamed the vertices through the cache each block is cold.
  struct Block
  {
    // This execution.
    unsigned int Index = 0; // flat index in the composite (0 for a single mesh)
    bool Recycled = false;  // Output is last execution's, held by nobody else: filled again
    bool Reuse = false;     // ... and its arrays and job are reused as they are
    bool Skinned = false;   // has vertices to skin (Job is valid)
    bool Morphed = false;
    bool Timed = false;      // posed from the skeleton's clip at its own time
    bool OwnPalette = false; // its own skeleton or its own time: Palette is not shared
    vtkPointSet* Input = nullptr;
    vtkMTimeType InputMTime = 0; // InputStamp(Input), taken once per execution
    vtkSmartPointer<vtkPointSet> Output;
    vtkFieldData* SkeletonFields = nullptr;
    double SkinnedAtTime = 0;
    std::size_t CrowdIndex = 0; // when Timed: its row in the crowd palettes
    std::size_t Joints = 0;     // of the skeleton that poses it
    armature::Span<const armature::Affine34<double>> Palette;
    armature::Span<const armature::Mat4> Skinning;

    // The last execution's input (and its MTime) when the block's output, its arrays and its
    // job can be reused as they are: only the palette and the SkinnedAtTime value change.
    vtkPointSet* LastInput = nullptr;
    vtkMTimeType LastInputMTime = 0;
    bool Reusable = false;
    int SkinnedAtIndex = -1; // the output's SkinnedAtTime array: its index in the field data
    vtkDataArray* SkinnedAt = nullptr;
    vtkDataArray* InNormals = nullptr;
    vtkDataArray* OutPoints = nullptr;
    vtkDataArray* OutNormals = nullptr;
    vtkDataArray* OutTangents = nullptr;
    std::size_t CheckedJoints = 0;
    std::size_t ZeroWeightVertices = 0;
    double PointBounds[6] = { 0, 0, 0, 0, 0, 0 }; // the input points' box (Job.PointBounds)
    // Its PoseTime or PoseTimeOffset as read from TimeInput at TimeMTime (ReadCrowdTime).
    enum TimeKinds : unsigned char
    {
      NoTime,
      AbsoluteTime,
      OffsetTime
    };
    TimeKinds TimeKind = NoTime;
    double TimeValue = 0;
    vtkPointSet* TimeInput = nullptr;
    vtkMTimeType TimeMTime = 0;
    armature::SkinningJob Job;
    // A palette of the block's own (its own skeleton or its own time): laid out per step.
    armature::PreparedPalette Prepared;

    // Set up when the input changes.
    std::string Where; // "block <Index>: " or "block <Index> (<name>): ", for errors
    std::string Name;  // the block's name (vtkCompositeDataSet::NAME()) that Where holds
    std::vector<std::pair<vtkDataArray*, vtkMTimeType>> CheckedArrays;
    vtkSmartPointer<vtkDataArray> Points, Normals, Tangents;
    armature::vtk::InfluenceArrays Influences;
    armature::vtk::MorphArrays Morphs;
    armature::MorphJob Morph;
    std::vector<vtkSmartPointer<vtkDataArray>> Keep;
    armature::DualQuaternionSkinningJob DualQuaternionJob;
    armature::DualQuaternionPalette DualQuaternion;

    // A composite of skeletons: this block's skeleton, read again only when it changes.
    armature::Skeleton Skeleton;
    vtkPolyData* SkeletonSource = nullptr;
    // Its joints' arrays (JointName, JointParent, RestLocal, InverseBind) and its number of
    // points when read: while they stay the same, a new pose re-reads PoseLocal alone, when
    // it changed (PoseStamp).
    std::array<std::pair<vtkAbstractArray*, vtkMTimeType>, 5> SkeletonStamp{};
    std::array<std::pair<const void*, vtkMTimeType>, 3> SkeletonPoseStamp{};
    std::vector<armature::Vec3> BindPositions;
    // Skeleton.InverseBind, shared with the blocks whose skeletons have the same (SharedRig).
    std::shared_ptr<const std::vector<armature::Mat4>> InverseBind;
  };
  std::map<unsigned int, Block> Blocks;
  std::vector<Block*> Active;       // the blocks of this execution, in traversal order
  std::vector<Block*> Previous;     // those of the last one (entries of Blocks)
  std::vector<std::size_t> Offsets; // #Active + 1: each block's first vertex in the crowd
  // Per active block, in traversal order (dense, so that serial passes over them do not visit
  // the blocks): an error of a parallel pass, a value of it.
  std::vector<std::string> Errors;
  std::vector<double> Values;             // a block's own time
  std::vector<std::size_t> Counts, Zeros; // its vertices and zero-weight vertices
  std::vector<unsigned char> Reused;      // its Reuse
  std::vector<unsigned char> Timed;       // its Timed
  std::vector<unsigned char> Whole;       // its skeleton is read whole (joints changed)
  // A composite of skeletons, LINEAR: the block's new PoseLocal (16 doubles a joint), posed
  // straight to its palette in the pass that lays the palette out (PosePending); its
  // Skeleton's PoseLocal, PoseWorld and 4x4 Skinning are then left as they were (only
  // DUAL_QUATERNION reads Skinning).
  std::vector<const double*> Poses;
  std::vector<unsigned char> Deferred; // its objects are marked modified serially (observed)
  std::vector<vtkPolyData*> Owners;    // a composite of skeletons: the block's skeleton
  std::vector<Block*> Fresh;           // the blocks set up anew this execution (not Reuse)

  // A composite of skeletons: PosePending's world poses, per thread (they stay in cache), and
  // the inverse bind matrices of the rigs the skeletons have, keyed by a hash of their bits
  // (SharedRig): the skeletons of one rig (a crowd's) read one copy.
  vtkSMPThreadLocal<std::vector<armature::Mat4>> PoseScratch;
  std::multimap<std::uint64_t, std::weak_ptr<const std::vector<armature::Mat4>>> Rigs;
  std::shared_ptr<const std::vector<armature::Mat4>> SharedRig(
    const std::vector<armature::Mat4>& inverseBind);

  // Influence arrays already checked (shared by blocks that share them), per joint count.
  std::map<std::pair<std::vector<std::pair<vtkDataArray*, vtkMTimeType>>, std::size_t>, std::size_t>
    CheckedShared;

  armature::Skeleton Skeleton;

  // Method DUAL_QUATERNION with one skeleton: the palette, built once per execution.
  armature::DualQuaternionPalette DualQuaternionPalette;
  std::vector<armature::Vec3> BindPositions;

  // One skeleton and blocks at their own times: the clip, its sampler and the palettes.
  std::vector<armature::AnimationClip> Clips;
  armature::ClipSampler Sampler;
  std::vector<double> CrowdTimes;
  std::vector<armature::Affine34<double>> CrowdPalettes;
  std::vector<armature::Mat4> CrowdSkinning;
  // LINEAR: the crowd is posed in the parallel pass that lays out the blocks' palettes, each
  // task its own blocks' characters just before their layout, while they are in cache.
  armature::CrowdPoseJob CrowdJob;
  bool CrowdDeferred = false;
  vtkSMPThreadLocal<std::vector<double>> CrowdScratch;
  void PoseCrowdOf(const std::vector<Block*>& blocks, vtkIdType first, vtkIdType last);

  // LINEAR: influence arrays used by several blocks (a crowd of one model), prepared once for
  // the single-precision blend (SkinningJob::PrepareInfluences) per arrays' stamp and joint
  // count; kept while some block uses them.
  struct SharedEntry
  {
    armature::PreparedInfluences Prepared; // Data null: not prepared (the blend does not apply)
    bool Normalize = true;
    int Users = 0;
  };
  using InfluenceKey = std::pair<std::vector<std::pair<vtkDataArray*, vtkMTimeType>>, std::size_t>;
  std::map<InfluenceKey, std::unique_ptr<SharedEntry>> SharedInfluences;
  void ShareInfluences();

  // Progress over all blocks of one execution, and whether AbortExecute stopped it.
  vtkIdType PointsTotal = 0;
  vtkIdType PointsDone = 0;
  bool Aborted = false;
  bool PieceRequest = false; // this execution makes one of several pieces: double precision

  Block& BlockAt(std::size_t k, unsigned int index);
  bool PrepareMorph(vtkSkinningFilter* self, Block& b);
  bool Prepare(vtkSkinningFilter* self, Block& b);
  bool OutputHeld(const Block& b) const;
  std::string Refresh(vtkSkinningFilter* self, Block& b, bool& deferred);
  static void Touch(Block& b);
  std::string PrepareJob(vtkSkinningFilter* self, Block& b);
  void Finish(Block& b);
  bool RunAll(vtkSkinningFilter* self);
  std::string ReadCrowdTime(Block& b, double base, bool hasBase, double& t);
  bool ReadBlockPose(Block& b,
    vtkPolyData* own,
    bool dq,
    const double*& pending,
    std::string& error);
  std::string PosePending(Block& b, vtkPolyData* own, const double* pose);
  std::string ReadBlockSkeleton(Block& b, vtkPolyData* own, bool dq);
  bool ReportFirstError(vtkSkinningFilter* self, std::size_t count);
};

// The block at flat index `index`, the k-th of this execution: the k-th of the last one when
// the structure is the same (no search in Blocks).
vtkSkinningFilter::vtkInternals::Block& vtkSkinningFilter::vtkInternals::BlockAt(std::size_t k,
  unsigned int index)
{
  if (k < this->Previous.size() && this->Previous[k]->Index == index)
  {
    return *this->Previous[k];
  }
  Block& b = this->Blocks[index];
  b.Index = index;
  return b;
}

// Reports the first of Errors[0, count) (in traversal order, as a serial loop would), naming
// its block. False when there was one.
bool vtkSkinningFilter::vtkInternals::ReportFirstError(vtkSkinningFilter* self, std::size_t count)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    if (!this->Errors[k].empty())
    {
      vtkErrorWithObjectMacro(self, << this->Active[k]->Where << this->Errors[k]);
      return false;
    }
  }
  return true;
}

// The block's morph targets, when it has some with a non-zero weight: `morph` reads the
// skinning job's input streams and writes its output arrays, and the job then skins those in
// place (Morphed true). False after an error.
bool vtkSkinningFilter::vtkInternals::PrepareMorph(vtkSkinningFilter* self, Block& b)
{
  vtkPointSet* input = b.Input;
  armature::SkinningJob& job = b.Job;
  armature::vtk::MorphArrays& arrays = b.Morphs;
  armature::MorphJob& morph = b.Morph;
  const std::string& where = b.Where;
  b.Morphed = false;
  arrays = armature::vtk::MorphArrays();
  morph = armature::MorphJob();
  const std::string e =
    armature::vtk::ReadMorphTargets(input, input->GetNumberOfPoints(), job.Points.Type, arrays);
  if (!e.empty())
  {
    vtkErrorWithObjectMacro(self, << where << e);
    return false;
  }
  // The skeleton's weights at this time for the block's morph node, when a clip animates
  // them; else the block's own MorphWeights.
  auto* node = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("MorphNode"));
  if (node && node->GetNumberOfValues() == 1 && b.SkeletonFields && !arrays.Targets.empty())
  {
    const std::string name = "MorphWeights_" + node->GetValue(0);
    if (vtkDataArray* animated = b.SkeletonFields->GetArray(name.c_str()))
    {
      if (b.Timed)
      {
        vtkErrorWithObjectMacro(self,
          << where << "the skeleton's clip animates the morph weights " << name
          << ", which are sampled at the skeleton's time only: a block posed at its own time ("
          << "PoseTime, PoseTimeOffset) cannot have animated morph targets");
        return false;
      }
      if (animated->GetNumberOfComponents() != 1 ||
        animated->GetNumberOfTuples() != static_cast<vtkIdType>(arrays.Targets.size()))
      {
        vtkErrorWithObjectMacro(self,
          << where << "the skeleton's " << name << " has " << animated->GetNumberOfTuples()
          << " values (" << animated->GetNumberOfComponents() << " components) but the mesh has "
          << arrays.Targets.size() << " morph targets");
        return false;
      }
      for (std::size_t k = 0; k < arrays.Weights.size(); ++k)
      {
        arrays.Weights[k] = animated->GetComponent(static_cast<vtkIdType>(k), 0);
      }
    }
  }
  if (std::all_of(arrays.Weights.begin(), arrays.Weights.end(), [](double w) { return w == 0; }))
  {
    return true; // nothing to add
  }
  for (const armature::VertexStream* s : { &job.Normals, &job.Tangents })
  {
    if (s->Present() && s->Type != job.Points.Type)
    {
      vtkErrorWithObjectMacro(self,
        << where
        << "morph targets need normals and tangents of the points' type (float or double)");
      return false;
    }
  }
  morph.NumberOfVertices = job.NumberOfVertices;
  morph.Type = arrays.Type;
  morph.Targets = arrays.Targets;
  morph.Weights = arrays.Weights;
  // Normals and tangents go through the morph only when a weighted target moves them; else
  // the skinning job reads them from the input as it would without morphs.
  auto moved = [&arrays](armature::ConstBytes armature::MorphTarget::*deltas)
  {
    for (std::size_t k = 0; k < arrays.Targets.size(); ++k)
    {
      if (arrays.Weights[k] != 0 && (arrays.Targets[k].*deltas).data())
      {
        return true;
      }
    }
    return false;
  };
  morph.Points = job.Points;
  if (moved(&armature::MorphTarget::Normals))
  {
    morph.Normals = job.Normals;
  }
  if (moved(&armature::MorphTarget::Tangents))
  {
    morph.Tangents = job.Tangents;
  }
  const std::string error = morph.Validate();
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << where << "morph targets: " << error);
    return false;
  }
  job.Points.In = armature::ConstBytes(job.Points.Out.data(), job.Points.Out.size());
  for (armature::VertexStream* s : { &job.Normals, &job.Tangents })
  {
    if (s->Present() && (s == &job.Normals ? morph.Normals : morph.Tangents).Present())
    {
      s->In = armature::ConstBytes(s->Out.data(), s->Out.size());
    }
  }
  b.Morphed = true;
  return true;
}

// Runs every active block's kernel (SkinningJob, DualQuaternionSkinningJob) as one range of
// vertices over all blocks, in a few serial chunks, each one parallel loop (vtkSMPTools) whose
// tasks may span several blocks: a crowd of small meshes costs one loop, not one per block.
// Progress is reported after each chunk and AbortExecute checked before the next (progress
// events are only fired from this thread). Returns false when aborted. With a morph job, each
// range is morphed into the skinning job's input buffer (the output arrays) and then skinned
// in place, while it is still in cache.
bool vtkSkinningFilter::vtkInternals::RunAll(vtkSkinningFilter* self)
{
  const vtkIdType n = static_cast<vtkIdType>(this->Offsets.back());
  // Each chunk is a separate parallel loop, with its barrier and worker wake-up, so split only
  // when someone listens to progress.
  const vtkIdType chunks = self->HasObserver(vtkCommand::ProgressEvent)
    ? std::max<vtkIdType>(1, std::min<vtkIdType>(10, n / 16384))
    : 1;
  const bool dq = self->GetMethod() == vtkSkinningFilter::DUAL_QUATERNION;
  const std::vector<Block*>& blocks = this->Active;
  const std::vector<std::size_t>& offsets = this->Offsets;
  auto skin = [dq](const Block& b, std::size_t first, std::size_t last)
  {
    if (dq)
    {
      b.DualQuaternionJob.Run(first, last);
    }
    else
    {
      b.Job.Run(first, last);
    }
  };
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    if (self->GetAbortExecute())
    {
      this->Aborted = true;
      return false;
    }
    // In groups of 8 vertices (the offsets are multiples of 8): every range a task gets
    // starts a group in its block.
    const vtkIdType groups = n / 8;
    const vtkIdType begin = groups * c / chunks * 8;
    const vtkIdType end = groups * (c + 1) / chunks * 8;
    vtkSMPTools::For(begin / 8,
      end / 8,
      256,
      [&](vtkIdType firstGroup, vtkIdType lastGroup)
      {
        std::size_t s = static_cast<std::size_t>(firstGroup) * 8;
        const std::size_t e = static_cast<std::size_t>(lastGroup) * 8;
        // The last block starting at or before s (empty blocks share their offset).
        std::size_t k = static_cast<std::size_t>(
          std::upper_bound(offsets.begin(), offsets.end(), s) - offsets.begin() - 1);
        for (; s < e && k < blocks.size(); ++k)
        {
          const Block& b = *blocks[k];
          const std::size_t lo = s - offsets[k];
          const std::size_t hi = std::min(e, offsets[k + 1]) - offsets[k];
          s = offsets[k] + hi;
          // (Run clamps hi to the block's vertices: the rest of its last group is padding.)
          if (lo >= hi)
          {
            continue;
          }
          if (!b.Morphed)
          {
            skin(b, lo, hi);
            continue;
          }
          // Morph and skin in sub-ranges small enough that the morphed vertices are still in
          // cache when they are skinned (a backend may hand out far larger ranges).
          constexpr std::size_t fused = 4096;
          for (std::size_t f = lo; f < hi; f += fused)
          {
            const std::size_t l = std::min(hi, f + fused);
            b.Morph.Run(f, l);
            skin(b, f, l);
          }
        }
      });
    this->PointsDone += end - begin;
    if (this->PointsTotal > 0)
    {
      self->UpdateProgress(static_cast<double>(this->PointsDone) / this->PointsTotal);
    }
  }
  this->Aborted = self->GetAbortExecute() != 0;
  return !this->Aborted;
}

vtkSkinningFilter::vtkSkinningFilter()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
}

vtkSkinningFilter::~vtkSkinningFilter() = default;

void vtkSkinningFilter::SetSkeletonConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSkinningFilter::SetSkeletonData(vtkDataObject* skeleton)
{
  this->SetInputData(1, skeleton);
}

int vtkSkinningFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  return 1;
}

int vtkSkinningFilter::RequestInformation(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  // The executive copies time only from port 0; the animation lives on the skeleton port.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* skeletonInfo = inputVector[1]->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (skeletonInfo)
  {
    outInfo->CopyEntry(skeletonInfo, vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    outInfo->CopyEntry(skeletonInfo, vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  }
  return 1;
}

int vtkSkinningFilter::RequestUpdateExtent(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* skeletonInfo = inputVector[1]->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  for (vtkInformation* in : { meshInfo, skeletonInfo })
  {
    if (!in)
    {
      continue;
    }
    if (outInfo->Has(SDDP::UPDATE_TIME_STEP()))
    {
      in->Set(SDDP::UPDATE_TIME_STEP(), outInfo->Get(SDDP::UPDATE_TIME_STEP()));
    }
    else
    {
      in->Remove(SDDP::UPDATE_TIME_STEP());
    }
  }
  if (meshInfo)
  {
    meshInfo->CopyEntry(outInfo, SDDP::UPDATE_PIECE_NUMBER());
    meshInfo->CopyEntry(outInfo, SDDP::UPDATE_NUMBER_OF_PIECES());
    meshInfo->CopyEntry(outInfo, SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS());
  }
  if (skeletonInfo)
  {
    // Every piece needs the whole skeleton.
    skeletonInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    skeletonInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    skeletonInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

// Whether block b's output, last execution's (Recycled), still holds the arrays this filter
// gave it and nobody else holds them: then they are reused (Reuse) when its input is unchanged.
bool vtkSkinningFilter::vtkInternals::OutputHeld(const Block& b) const
{
  auto held = [](vtkDataArray* a, int references)
  { return !a || a->GetReferenceCount() == references; };
  vtkPointSet* output = b.Output;
  vtkPoints* points = output->GetPoints();
  return b.SkinnedAt && output->GetFieldData()->GetAbstractArray(b.SkinnedAtIndex) == b.SkinnedAt &&
    b.SkinnedAt->GetReferenceCount() == 1 && points && points->GetReferenceCount() == 1 &&
    points->GetData() == b.OutPoints && held(b.Points, 2) &&
    (!b.OutNormals || held(b.Normals, 2)) && (!b.OutTangents || held(b.Tangents, 2));
}

// Block b reused (Reuse): its output's structure, passed arrays and skinned arrays stay; the
// SkinnedAtTime value and the job's palette change. Touches only block b: runs in parallel over
// the blocks. Its objects are marked modified here (Touch), unless one of them has observers of
// ModifiedEvent: their callbacks run on the calling thread, so `deferred` asks for a serial
// Touch. "" or the error.
std::string vtkSkinningFilter::vtkInternals::Refresh(vtkSkinningFilter* self,
  Block& b,
  bool& deferred)
{
  b.SkinnedAt->SetComponent(0, 0, b.SkinnedAtTime);
  deferred = false;
  for (vtkObject* o : { static_cast<vtkObject*>(b.SkinnedAt),
         static_cast<vtkObject*>(b.OutPoints),
         static_cast<vtkObject*>(b.OutNormals),
         static_cast<vtkObject*>(b.OutTangents),
         static_cast<vtkObject*>(b.Output.Get()) })
  {
    deferred = deferred || (o && o->HasObserver(vtkCommand::ModifiedEvent));
  }
  if (!deferred)
  {
    Touch(b);
  }
  return this->PrepareJob(self, b);
}

// Marks a reused block's changed objects modified: its SkinnedAtTime array, its skinned arrays
// and the block itself.
void vtkSkinningFilter::vtkInternals::Touch(Block& b)
{
  b.SkinnedAt->Modified();
  for (vtkDataArray* a : { b.OutPoints, b.OutNormals, b.OutTangents })
  {
    if (a)
    {
      a->Modified();
    }
  }
  b.Output->Modified();
}

// Sets up block b's output and skinning job (palette b.Palette, of b.Joints joints) anew; the
// kernel runs later, over all blocks at once (RunAll). False after an error (reported).
bool vtkSkinningFilter::vtkInternals::Prepare(vtkSkinningFilter* self, Block& b)
{
  vtkPointSet* input = b.Input;
  vtkPointSet* output = b.Output;
  const std::string& where = b.Where;
  b.Skinned = false;
  const char* const marker = vtkSkinningFilter::GetSkinnedAtTimeArrayName();
  if (b.Recycled)
  {
    output->Initialize(); // last execution's, which nobody else holds
  }
  b.SkinnedAt = nullptr;
  b.SkinnedAtIndex = -1;
  b.Reusable = false;
  b.Morphed = false;
  b.Keep.clear();
  b.InNormals = b.OutPoints = b.OutNormals = b.OutTangents = nullptr;
  if (input->GetFieldData()->GetAbstractArray(marker))
  {
    vtkErrorWithObjectMacro(self,
      << where << "the mesh is already posed (field array " << marker
      << "): skinning it again would pose it twice; skin its bind-pose mesh");
    return false;
  }
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkDoubleArray> skinnedAt;
  skinnedAt->SetName(marker);
  skinnedAt->InsertNextValue(b.SkinnedAtTime);
  b.SkinnedAtIndex = output->GetFieldData()->AddArray(skinnedAt);
  b.SkinnedAt = skinnedAt;

  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    return true; // Empty mesh: empty result.
  }
  vtkPointData* pd = input->GetPointData();
  std::vector<vtkSmartPointer<vtkDataArray>>& keep = b.Keep;

  armature::vtk::InfluenceArrays& influences = b.Influences;
  const std::string influenceError = armature::vtk::ReadInfluenceSets(pd, n, influences);
  if (!influenceError.empty())
  {
    vtkErrorWithObjectMacro(self, << where << influenceError);
    return false;
  }
  const std::vector<armature::InfluenceSet>& sets = influences.Sets;

  // Check the influences once per change of the arrays, not per time step, and once for all
  // the blocks that share them (a crowd of one mesh).
  if (influences.Stamp != b.CheckedArrays || b.CheckedJoints != b.Joints)
  {
    b.CheckedArrays.clear();
    auto key = std::make_pair(influences.Stamp, b.Joints);
    auto shared = this->CheckedShared.find(key);
    if (shared != this->CheckedShared.end())
    {
      b.ZeroWeightVertices = shared->second;
    }
    else
    {
      const armature::InfluenceReport report =
        armature::CheckInfluences(sets, static_cast<std::size_t>(n), b.Joints);
      if (!report.Error.empty())
      {
        vtkErrorWithObjectMacro(self, << where << report.Error);
        return false;
      }
      if (this->CheckedShared.size() > 4096)
      {
        this->CheckedShared.clear(); // arrays that come and go: keep the cache bounded
      }
      this->CheckedShared.emplace(std::move(key), report.ZeroWeightVertices);
      b.ZeroWeightVertices = report.ZeroWeightVertices;
    }
    b.CheckedArrays = influences.Stamp;
    b.CheckedJoints = b.Joints;
  }

  armature::SkinningJob& job = b.Job;
  job = armature::SkinningJob();
  job.NumberOfVertices = static_cast<std::size_t>(n);
  job.Palette = b.Palette;
  job.Influences = sets;

  vtkDataArray* inPoints = input->GetPoints()->GetData();
  if (inPoints->GetDataType() != VTK_FLOAT && inPoints->GetDataType() != VTK_DOUBLE)
  {
    // Integer points: skin in double.
    vtkSmartPointer<vtkDataArray> d =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(VTK_DOUBLE));
    d->DeepCopy(inPoints);
    keep.push_back(d);
    inPoints = d;
  }
  inPoints = Contiguous(inPoints, keep);
  b.OutPoints = OutputArray(inPoints, "Points", b.Points);
  job.Points = Stream(inPoints, b.OutPoints);

  auto vectors = [&](vtkDataArray* attribute, const char* fallback, bool tangent) -> vtkDataArray*
  {
    vtkDataArray* a = attribute ? attribute : pd->GetArray(fallback);
    if (!a || (a->GetDataType() != VTK_FLOAT && a->GetDataType() != VTK_DOUBLE))
    {
      return nullptr;
    }
    const int c = a->GetNumberOfComponents();
    return (c == 3 || (tangent && c == 4)) && a->GetNumberOfTuples() == n ? Contiguous(a, keep)
                                                                          : nullptr;
  };
  b.InNormals = vectors(pd->GetNormals(), "Normals", false);
  vtkDataArray* inTangents = vectors(pd->GetTangents(), "Tangents", true);
  if (b.InNormals)
  {
    const char* name = b.InNormals->GetName() ? b.InNormals->GetName() : "Normals";
    b.OutNormals = OutputArray(b.InNormals, name, b.Normals);
    job.Normals = Stream(b.InNormals, b.OutNormals);
  }
  if (inTangents)
  {
    const char* name = inTangents->GetName() ? inTangents->GetName() : "Tangents";
    b.OutTangents = OutputArray(inTangents, name, b.Tangents);
    job.Tangents = Stream(inTangents, b.OutTangents);
  }

  // Morph targets (glTF morphs before it skins): MorphJob writes the morphed streams into the
  // output arrays, and the skinning job reads and writes them there.
  if (!this->PrepareMorph(self, b))
  {
    return false;
  }
  input->GetPoints()->GetBounds(b.PointBounds);
  const std::string error = this->PrepareJob(self, b);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << where << error);
    return false;
  }
  return true;
}

// The part of block b's job that changes per step: its palette and the options. Touches only
// block b (it runs in parallel over reused blocks). "" or the error.
std::string vtkSkinningFilter::vtkInternals::PrepareJob(vtkSkinningFilter* self, Block& b)
{
  armature::SkinningJob& job = b.Job;
  b.Skinned = false;
  job.Palette = b.Palette;
  job.NormalizeWeights = self->GetNormalizeWeights();
  job.AllowSinglePrecision = self->GetAllowSinglePrecision() && !this->PieceRequest;
  job.Prepared = nullptr;
  // The input points' box (cached by vtkPoints, read by Prepare) lets the job choose the
  // single-precision blend under SkinningJob's precision rule; morphed points may leave it, so
  // they keep double.
  job.PointBounds =
    b.Morphed ? armature::Span<const double>() : armature::Span<const double>(b.PointBounds, 6);
  std::string error = job.Validate();
  if (!error.empty())
  {
    return error;
  }
  if (self->GetMethod() == vtkSkinningFilter::DUAL_QUATERNION)
  {
    armature::DualQuaternionSkinningJob& dq = b.DualQuaternionJob;
    dq = armature::DualQuaternionSkinningJob();
    dq.NumberOfVertices = job.NumberOfVertices;
    dq.Palette = b.OwnPalette ? &b.DualQuaternion : &this->DualQuaternionPalette;
    dq.Influences = job.Influences;
    dq.Points = job.Points;
    dq.Normals = job.Normals;
    dq.Tangents = job.Tangents;
    error = dq.Validate();
    if (!error.empty())
    {
      return "dual-quaternion skinning: " + error;
    }
  }
  // LINEAR: the palette is laid out by RequestData for every block, in parallel (its layout
  // depends on the block's kernel, precision and, in single precision, its points' centre).
  b.Skinned = true;
  return std::string();
}

// After the kernel ran: the skinned arrays into block b's output.
void vtkSkinningFilter::vtkInternals::Finish(Block& b)
{
  if (!b.Skinned)
  {
    return;
  }
  b.LastInput = b.Input;
  b.LastInputMTime = b.InputMTime;
  b.Reusable = !b.Morphed;
  if (b.Reuse)
  {
    return; // the arrays are in place
  }
  vtkPointSet* output = b.Output;
  vtkPointData* pd = b.Input->GetPointData();
  vtkNew<vtkPoints> points;
  points->SetData(b.OutPoints);
  output->SetPoints(points);
  vtkPointData* outPD = output->GetPointData();
  if (b.OutNormals)
  {
    const bool active = pd->GetNormals() == b.InNormals;
    outPD->AddArray(b.OutNormals);
    if (active || !pd->GetNormals())
    {
      outPD->SetActiveNormals(b.OutNormals->GetName());
    }
  }
  if (b.OutTangents)
  {
    outPD->AddArray(b.OutTangents);
    if (b.OutTangents->GetNumberOfComponents() == 3)
    {
      // VTK 9.1 takes only 3-component active tangents (glTF's VEC4 ones stay by name).
      outPD->SetActiveTangents(b.OutTangents->GetName());
    }
  }
}

// A block's own time, from its field array PoseTime (the time itself) or PoseTimeOffset (added
// to the skeleton's time `base`, when hasBase) into t, with b.Timed true; b.Timed false when it
// has neither. The error when the array is malformed or not finite, else "". The array is read
// again only when the block's input (b.InputMTime, its field data included) changed. Touches
// block b only: runs in parallel over the blocks.
std::string vtkSkinningFilter::vtkInternals::ReadCrowdTime(Block& b,
  double base,
  bool hasBase,
  double& t)
{
  const char* const absoluteName = vtkSkinningFilter::GetPoseTimeArrayName();
  const char* const offsetName = vtkSkinningFilter::GetPoseTimeOffsetArrayName();
  b.Timed = false;
  if (b.TimeInput != b.Input || b.TimeMTime != b.InputMTime)
  {
    b.TimeInput = nullptr;
    vtkFieldData* fd = b.Input->GetFieldData();
    vtkAbstractArray* absolute = fd->GetAbstractArray(absoluteName);
    vtkAbstractArray* offset = fd->GetAbstractArray(offsetName);
    vtkAbstractArray* a = absolute ? absolute : offset;
    auto* data = vtkDataArray::SafeDownCast(a);
    const double v = data && data->GetNumberOfTuples() == 1 && data->GetNumberOfComponents() == 1
      ? data->GetComponent(0, 0)
      : 0.0;
    if (absolute && offset)
    {
      return std::string("the block has both ") + absoluteName + " and " + offsetName +
        ": give one";
    }
    if (a && (!data || data->GetNumberOfTuples() != 1 || data->GetNumberOfComponents() != 1))
    {
      std::ostringstream e;
      e << "field array " << a->GetName()
        << " must be one numeric value (the block's time), but has " << a->GetNumberOfTuples()
        << " tuples of " << a->GetNumberOfComponents() << " components";
      return e.str();
    }
    if (a && !std::isfinite(v))
    {
      std::ostringstream e;
      e << "field array " << a->GetName() << " is " << v << ": the block's time must be finite";
      return e.str();
    }
    b.TimeKind = absolute ? Block::AbsoluteTime : (offset ? Block::OffsetTime : Block::NoTime);
    b.TimeValue = v;
    b.TimeInput = b.Input;
    b.TimeMTime = b.InputMTime;
  }
  if (b.TimeKind == Block::NoTime)
  {
    return std::string();
  }
  if (b.TimeKind == Block::OffsetTime && !hasBase)
  {
    return std::string(offsetName) +
      " is relative to the skeleton's time, but the skeleton has none and no time step was "
      "requested (UpdateTimeStep)";
  }
  t = b.TimeKind == Block::AbsoluteTime ? b.TimeValue : base + b.TimeValue;
  b.Timed = true;
  return std::string();
}

// A composite of skeletons: block b's skeleton `own`, when its joints are those read before:
// nothing to do while its pose is unchanged (PoseStamp), else its new pose: for LINEAR, a PoseLocal
// of doubles is left `pending` for PosePending; else it is read (ReadPose: PoseLocal, FK, palette),
// the error into `error`. False when the skeleton must be read whole (ReadBlockSkeleton):
// another skeleton, or its joints changed. Touches block b only: runs in parallel over the
// blocks.
bool vtkSkinningFilter::vtkInternals::ReadBlockPose(Block& b,
  vtkPolyData* own,
  bool dq,
  const double*& pending,
  std::string& error)
{
  pending = nullptr;
  const bool read = b.Skeleton.size() > 0 && (!dq || b.BindPositions.size() == b.Skeleton.size());
  vtkAbstractArray* poseArray = nullptr;
  const auto stamp = JointsStamp(own, &poseArray);
  if (!read || own != b.SkeletonSource || stamp != b.SkeletonStamp)
  {
    return false;
  }
  const auto poseStamp = PoseStamp(own, poseArray);
  if (poseStamp == b.SkeletonPoseStamp)
  {
    return true;
  }
  // The skeleton counts as read (SkeletonSource) only once its pose is: a pose left pending
  // and never posed (another block failed first) is read again at the next execution.
  b.SkeletonSource = nullptr;
  b.SkeletonPoseStamp = poseStamp;
  auto* pose = dq ? nullptr : vtkDoubleArray::SafeDownCast(poseArray);
  if (pose && pose->GetNumberOfComponents() == 16 &&
    pose->GetNumberOfTuples() == static_cast<vtkIdType>(b.Skeleton.size()))
  {
    pending = pose->GetPointer(0);
    return true;
  }
  // A pose of another type or shape (ReadPose names what is wrong), or none (the rest pose).
  const std::string e = armature::vtk::ReadPose(own, b.Skeleton);
  if (!e.empty())
  {
    error = "invalid skeleton: " + e;
    return true;
  }
  b.SkeletonSource = own;
  return true;
}

// Block b's pending pose (ReadBlockPose) of its skeleton `own` into its palette, in the pass
// that lays the palette out, while the block is in cache. "" or the error, as ReadPose names
// it. Touches block b only.
std::string vtkSkinningFilter::vtkInternals::PosePending(Block& b,
  vtkPolyData* own,
  const double* pose)
{
  armature::Skeleton& s = b.Skeleton;
  std::vector<armature::Mat4>& world = this->PoseScratch.Local();
  world.resize(s.size());
  armature::PosePaletteJob job{
    &s, armature::Span<const double>(pose, 16 * s.size()), world, s.Palette
  };
  if (b.InverseBind)
  {
    job.InverseBind = *b.InverseBind;
  }
  if (job.Run())
  {
    b.SkeletonSource = own;
    return std::string();
  }
  // ReadPose checks the pose again in index order, and names the joint at fault.
  const std::string e = armature::vtk::ReadPose(own, s);
  if (e.empty())
  {
    b.SkeletonSource = own;
    return std::string();
  }
  return "invalid skeleton: " + e;
}

// Block b's skeleton `own` read whole (and, for DUAL_QUATERNION, its bind positions). Serial:
// it reads the joints' arrays through VTK's generic accessors. "" or the error.
std::string vtkSkinningFilter::vtkInternals::ReadBlockSkeleton(Block& b, vtkPolyData* own, bool dq)
{
  b.SkeletonSource = nullptr;
  const std::string e = armature::vtk::ReadSkeleton(own, b.Skeleton);
  if (!e.empty())
  {
    return "invalid skeleton: " + e;
  }
  if (dq)
  {
    armature::BindPositions(b.Skeleton.InverseBind, b.BindPositions);
  }
  b.InverseBind = this->SharedRig(b.Skeleton.InverseBind);
  b.SkeletonSource = own;
  vtkAbstractArray* poseArray = nullptr;
  b.SkeletonStamp = JointsStamp(own, &poseArray);
  b.SkeletonPoseStamp = PoseStamp(own, poseArray);
  return std::string();
}

// The shared copy of `inverseBind`: one already held by another block when its bits are the
// same, else a new one. Serial (ReadBlockSkeleton's loop).
std::shared_ptr<const std::vector<armature::Mat4>> vtkSkinningFilter::vtkInternals::SharedRig(
  const std::vector<armature::Mat4>& inverseBind)
{
  const std::size_t bytes = inverseBind.size() * sizeof(armature::Mat4);
  std::uint64_t key = 1469598103934665603ull; // FNV-1a over the bits
  const auto* p = reinterpret_cast<const unsigned char*>(inverseBind.data());
  for (std::size_t i = 0; i < bytes; ++i)
  {
    key = (key ^ p[i]) * 1099511628211ull;
  }
  const auto range = this->Rigs.equal_range(key);
  for (auto it = range.first; it != range.second; ++it)
  {
    std::shared_ptr<const std::vector<armature::Mat4>> rig = it->second.lock();
    if (rig && rig->size() == inverseBind.size() &&
      std::memcmp(rig->data(), inverseBind.data(), bytes) == 0)
    {
      return rig;
    }
  }
  if (this->Rigs.size() > 4096)
  {
    // Rigs that come and go: forget those no block holds any more.
    for (auto it = this->Rigs.begin(); it != this->Rigs.end();)
    {
      it = it->second.expired() ? this->Rigs.erase(it) : std::next(it);
    }
  }
  auto rig = std::make_shared<const std::vector<armature::Mat4>>(inverseBind);
  this->Rigs.emplace(key, rig);
  return rig;
}

int vtkSkinningFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  vtkDataObject* skeletonObject = vtkDataObject::GetData(inputVector[1]);
  vtkPolyData* skeleton = vtkPolyData::SafeDownCast(skeletonObject);
  auto* skeletons = vtkCompositeDataSet::SafeDownCast(skeletonObject);
  vtkInternals& internals = *this->Internals;
  this->NumberOfZeroWeightVertices = 0;
  internals.CrowdDeferred = false;
  if (!skeleton && !skeletons)
  {
    vtkErrorMacro("no skeleton: connect one to port 1 (SetSkeletonConnection)");
    return 0;
  }
  auto* inSet = vtkPointSet::SafeDownCast(input);
  auto* inComposite = vtkCompositeDataSet::SafeDownCast(input);
  if (!inSet && !inComposite)
  {
    vtkErrorMacro("the mesh must be a vtkPointSet or a composite dataset of them");
    return 0;
  }
  if (skeletons && !inComposite)
  {
    vtkErrorMacro("a composite of skeletons needs a composite mesh: block i of the mesh is "
                  "posed by block i of the skeletons");
    return 0;
  }
  if (skeleton)
  {
    const std::string error = armature::vtk::ReadSkeleton(skeleton, internals.Skeleton);
    if (!error.empty())
    {
      vtkErrorMacro("invalid skeleton: " << error);
      return 0;
    }
  }
  const bool dq = this->Method == DUAL_QUATERNION;
  if (skeleton && dq)
  {
    armature::BindPositions(internals.Skeleton.InverseBind, internals.BindPositions);
    const std::string dqError =
      internals.DualQuaternionPalette.Build(internals.Skeleton.Skinning, internals.BindPositions);
    if (!dqError.empty())
    {
      vtkErrorMacro("invalid skeleton for dual-quaternion skinning: " << dqError);
      return 0;
    }
  }

  vtkInformation* skeletonData = skeletonObject->GetInformation();
  const bool hasTime = skeletonData->Has(vtkDataObject::DATA_TIME_STEP());
  const double skeletonTime = hasTime ? skeletonData->Get(vtkDataObject::DATA_TIME_STEP())
                                      : std::numeric_limits<double>::quiet_NaN();
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  internals.PieceRequest = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) &&
    outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) > 1;
  // PoseTimeOffset is relative to the skeleton's time, else to the requested one.
  const bool hasBase = hasTime || outInfo->Has(SDDP::UPDATE_TIME_STEP());
  const double base =
    hasTime ? skeletonTime : (hasBase ? outInfo->Get(SDDP::UPDATE_TIME_STEP()) : 0.0);

  // The blocks to skin, in traversal order; the others pass through. The serial passes over
  // the blocks are those that need the composites' iterators or report errors; the per-block
  // work runs in parallel passes (each touching its own block only), with the errors kept per
  // block and the first one in traversal order reported, as a serial loop would.
  std::swap(internals.Previous, internals.Active);
  internals.Active.clear();
  auto* outComposite = vtkCompositeDataSet::SafeDownCast(output);
  if (inSet)
  {
    vtkInternals::Block& b = internals.BlockAt(0, 0);
    b.Recycled = false; // the filter's own output, which the executive prepared
    b.Input = inSet;
    b.Output = vtkPointSet::SafeDownCast(output);
    b.Where.clear();
    internals.Active.push_back(&b);
  }
  else
  {
    // Block `index` (flat) of the mesh, to be skinned: its output, in the output composite.
    auto add = [&internals](
                 vtkPointSet* blockSet, unsigned int index, vtkInformation* meta) -> vtkPointSet*
    {
      vtkInternals::Block& b = internals.BlockAt(internals.Active.size(), index);
      // The last output of this block, when only this filter holds it (CopyStructure released
      // the output's), is filled again; while its input is unchanged, with its arrays as they
      // are (Reuse, decided below).
      b.Recycled = b.Output && b.Output->GetReferenceCount() == 1 &&
        b.Output->GetDataObjectType() == blockSet->GetDataObjectType();
      if (!b.Recycled)
      {
        b.Output = vtkSmartPointer<vtkPointSet>::Take(blockSet->NewInstance());
        b.Reusable = false;
      }
      b.Input = blockSet;
      // Errors name the block by its flat index and, when it has one, its name.
      const char* name = meta ? meta->Get(vtkCompositeDataSet::NAME()) : nullptr;
      if (b.Where.empty() || (name ? b.Name != name : !b.Name.empty()))
      {
        b.Name = name ? name : "";
        b.Where = "block " + std::to_string(index) + (name ? " (" + b.Name + "): " : ": ");
      }
      internals.Active.push_back(&b);
      return b.Output;
    };
    // A flat vtkMultiBlockDataSet (each child a dataset or empty: the usual crowd) is walked by
    // its children, child i at flat index i + 1, without an iterator; any other tree, or one
    // found to nest, by its iterator.
    outComposite->CopyStructure(inComposite);
    auto* inBlocks = vtkMultiBlockDataSet::SafeDownCast(inComposite);
    auto* outBlocks = vtkMultiBlockDataSet::SafeDownCast(outComposite);
    bool flat = inBlocks && outBlocks;
    const unsigned int children = flat ? inBlocks->GetNumberOfBlocks() : 0;
    for (unsigned int i = 0; flat && i < children; ++i)
    {
      vtkDataObject* block = inBlocks->GetBlock(i);
      if (auto* blockSet = vtkPointSet::SafeDownCast(block))
      {
        outBlocks->SetBlock(
          i, add(blockSet, i + 1, inBlocks->HasMetaData(i) ? inBlocks->GetMetaData(i) : nullptr));
      }
      else if (vtkCompositeDataSet::SafeDownCast(block))
      {
        flat = false;
      }
      else if (block)
      {
        outBlocks->SetBlock(i, block); // not skinnable: passed through
      }
    }
    if (!flat)
    {
      internals.Active.clear();
      outComposite->CopyStructure(inComposite);
      vtkSmartPointer<vtkCompositeDataIterator> it =
        vtkSmartPointer<vtkCompositeDataIterator>::Take(inComposite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        vtkDataObject* block = it->GetCurrentDataObject();
        auto* blockSet = vtkPointSet::SafeDownCast(block);
        // A dataset to skin, else passed through.
        outComposite->SetDataSet(it,
          blockSet ? add(blockSet,
                       it->GetCurrentFlatIndex(),
                       it->HasCurrentMetaData() ? it->GetCurrentMetaData() : nullptr)
                   : block);
      }
    }
  }
  std::vector<vtkInternals::Block*>& blocks = internals.Active;
  const std::size_t count = blocks.size();
  const vtkIdType blockCount = static_cast<vtkIdType>(count);
  std::vector<std::string>& errors = internals.Errors;
  errors.assign(count, std::string());
  internals.Values.resize(count);
  internals.Counts.resize(count);
  internals.Zeros.resize(count);
  internals.Reused.resize(count);
  internals.Timed.resize(count);
  internals.Whole.resize(count);
  internals.Poses.assign(count, nullptr);
  internals.Deferred.resize(count);
  // Whether block b is reused as it is: the same input, unchanged, and its output still as this
  // filter left it, checked against the joints that pose it now (b.Joints, set first).
  auto survey = [&internals](vtkInternals::Block& b, std::size_t k)
  {
    b.InputMTime = InputStamp(b.Input);
    b.Reuse = b.Recycled && b.Reusable && b.LastInput == b.Input &&
      b.LastInputMTime == b.InputMTime && b.CheckedJoints == b.Joints && internals.OutputHeld(b);
    internals.Reused[k] = b.Reuse;
  };

  bool ok = true;
  if (skeletons)
  {
    // Block i of the mesh is posed by the skeleton at the same place (flat index) in the
    // skeleton composite; both are traversed in increasing flat index.
    vtkSmartPointer<vtkCompositeDataIterator> sit =
      vtkSmartPointer<vtkCompositeDataIterator>::Take(skeletons->NewIterator());
    std::size_t skeletonLeaves = 0;
    for (sit->InitTraversal(); !sit->IsDoneWithTraversal(); sit->GoToNextItem())
    {
      ++skeletonLeaves;
    }
    std::vector<vtkPolyData*>& owners = internals.Owners;
    owners.assign(count, nullptr);
    sit->InitTraversal();
    for (std::size_t k = 0; k < count; ++k)
    {
      const unsigned int index = blocks[k]->Index;
      while (!sit->IsDoneWithTraversal() && sit->GetCurrentFlatIndex() < index)
      {
        sit->GoToNextItem();
      }
      owners[k] = sit->IsDoneWithTraversal() || sit->GetCurrentFlatIndex() != index
        ? nullptr
        : vtkPolyData::SafeDownCast(sit->GetCurrentDataObject());
      if (!owners[k])
      {
        vtkErrorMacro(<< blocks[k]->Where
                      << "the skeleton composite has no skeleton (vtkPolyData) at this block's "
                         "place: it must have the mesh's structure (mesh and skeletons: "
                      << count << " and " << skeletonLeaves << " leaves)");
        ok = false;
        break;
      }
    }
    if (ok)
    {
      // Each block's skeleton: its new pose (PoseLocal alone while its joints are unchanged),
      // in parallel; a skeleton whose joints changed is read whole below (Whole[k]).
      vtkSMPTools::For(0,
        blockCount,
        16,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType k = first; k < last; ++k)
          {
            vtkInternals::Block& b = *blocks[k];
            internals.Whole[k] =
              !internals.ReadBlockPose(b, owners[k], dq, internals.Poses[k], errors[k]);
            b.SkeletonFields = owners[k]->GetFieldData();
            b.SkinnedAtTime = skeletonTime;
            b.Timed = false;
            b.Joints = b.Skeleton.size();
            b.OwnPalette = true;
            b.Palette = b.Skeleton.Palette;
            b.Skinning = b.Skeleton.Skinning;
            survey(b, static_cast<std::size_t>(k));
          }
        });
      for (std::size_t k = 0; k < count; ++k)
      {
        if (internals.Whole[k])
        {
          vtkInternals::Block& b = *blocks[k];
          errors[k] = internals.ReadBlockSkeleton(b, owners[k], dq);
          b.Joints = b.Skeleton.size();
          b.Palette = b.Skeleton.Palette;
          b.Skinning = b.Skeleton.Skinning;
          survey(b, k);
        }
      }
      if (dq)
      {
        // Every block's dual-quaternion palette (a polar decomposition per joint).
        vtkSMPTools::For(0,
          blockCount,
          8,
          [&](vtkIdType first, vtkIdType last)
          {
            for (vtkIdType k = first; k < last; ++k)
            {
              if (errors[k].empty())
              {
                const std::string e = blocks[k]->DualQuaternion.Build(
                  blocks[k]->Skeleton.Skinning, blocks[k]->BindPositions);
                errors[k] = e.empty() ? e : "invalid skeleton for dual-quaternion skinning: " + e;
              }
            }
          });
      }
      ok = internals.ReportFirstError(this, count);
    }
    if (ok && count != skeletonLeaves)
    {
      vtkErrorMacro("the skeleton composite does not have the mesh's structure: "
        << skeletonLeaves << " skeletons for " << count << " mesh blocks");
      ok = false;
    }
  }
  else
  {
    // One skeleton; blocks with PoseTime or PoseTimeOffset are posed from its clip at their
    // own time (CrowdPoseJob, in parallel over the blocks). Each block's time, in parallel.
    const std::size_t joints = internals.Skeleton.size();
    vtkFieldData* skeletonFields = skeleton->GetFieldData();
    const armature::Span<const armature::Affine34<double>> palette = internals.Skeleton.Palette;
    vtkSMPTools::For(0,
      blockCount,
      32,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType k = first; k < last; ++k)
        {
          vtkInternals::Block& b = *blocks[k];
          b.Joints = joints;
          survey(b, static_cast<std::size_t>(k));
          double t = 0;
          errors[k] = internals.ReadCrowdTime(b, base, hasBase, t);
          b.SkeletonFields = skeletonFields;
          b.SkinnedAtTime = b.Timed ? t : skeletonTime;
          b.OwnPalette = b.Timed;
          b.Palette = palette;
          b.Skinning = armature::Span<const armature::Mat4>();
          b.CrowdIndex = static_cast<std::size_t>(k); // when all blocks are timed
          internals.Values[k] = t;
          internals.Timed[k] = b.Timed;
        }
      });
    ok = internals.ReportFirstError(this, count);
    internals.CrowdTimes.clear();
    for (std::size_t k = 0; ok && k < count; ++k)
    {
      if (internals.Timed[k])
      {
        if (internals.CrowdTimes.size() != k)
        {
          blocks[k]->CrowdIndex = internals.CrowdTimes.size();
        }
        internals.CrowdTimes.push_back(internals.Values[k]);
      }
    }
    if (ok && !internals.CrowdTimes.empty())
    {
      ok = this->PoseCrowd() != 0;
    }
  }

  // Set up the blocks whose input changed (serially: they read and check their arrays), then
  // every block's job and palette in parallel, then skin them all in one parallel loop over
  // their vertices.
  internals.Fresh.clear();
  for (std::size_t k = 0; ok && k < count; ++k)
  {
    if (!internals.Reused[k])
    {
      internals.Fresh.push_back(blocks[k]);
      ok = internals.Prepare(this, *blocks[k]);
    }
  }
  if (ok)
  {
    vtkSMPTools::For(0,
      blockCount,
      16,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType k = first; k < last; ++k)
        {
          vtkInternals::Block& b = *blocks[k];
          if (k == first && internals.CrowdDeferred)
          {
            internals.PoseCrowdOf(blocks, first, last);
          }
          if (internals.Poses[k])
          {
            errors[k] = internals.PosePending(b, internals.Owners[k], internals.Poses[k]);
          }
          bool deferred = false;
          if (errors[k].empty() && internals.Reused[k])
          {
            errors[k] = internals.Refresh(this, b, deferred);
          }
          internals.Deferred[k] = deferred;
          if (b.Skinned && !dq)
          {
            // The palette in its kernel's layout.
            b.Job.PreparePalette(b.Prepared);
          }
          internals.Counts[k] = b.Skinned ? b.Job.NumberOfVertices : 0;
          internals.Zeros[k] = b.Skinned ? b.ZeroWeightVertices : 0;
        }
      });
    ok = internals.ReportFirstError(this, count);
    for (std::size_t k = 0; k < count; ++k)
    {
      if (internals.Deferred[k])
      {
        vtkInternals::Touch(*blocks[k]); // observed: on this thread
      }
    }
  }
  if (ok && !dq)
  {
    internals.ShareInfluences();
  }
  // Each block's first vertex in the crowd, from a group of 8 (the kernels' unit, so that
  // shared prepared influences apply to whole groups).
  internals.Offsets.assign(1, 0);
  for (std::size_t k = 0; ok && k < count; ++k)
  {
    internals.Offsets.push_back(internals.Offsets.back() + (internals.Counts[k] + 7) / 8 * 8);
  }
  internals.PointsDone = 0;
  internals.PointsTotal = static_cast<vtkIdType>(internals.Offsets.back());
  internals.Aborted = false;
  if (ok && internals.PointsTotal > 0)
  {
    ok = internals.RunAll(this);
  }
  if (ok)
  {
    for (std::size_t k = 0; k < count; ++k)
    {
      this->NumberOfZeroWeightVertices += static_cast<vtkIdType>(internals.Zeros[k]);
    }
    for (vtkInternals::Block* b : internals.Fresh)
    {
      internals.Finish(*b); // a reused block's arrays are in place
    }
  }
  if (!ok || inSet)
  {
    for (vtkInternals::Block* b : blocks)
    {
      b->Output = nullptr; // the filter's own output is not held (nor a failed one)
      b->Reusable = false;
    }
  }
  if (internals.Aborted)
  {
    output->Initialize(); // stopped by AbortExecute: no half-skinned mesh
    return 1;
  }
  if (!ok)
  {
    output->Initialize();
    return 0;
  }
  if (this->NumberOfZeroWeightVertices > 0)
  {
    vtkWarningMacro(<< this->NumberOfZeroWeightVertices
                    << " vertices have all-zero weights and keep their rest position");
  }
  if (hasTime)
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), skeletonTime);
  }
  return 1;
}

// Points the jobs of blocks that share their influence arrays (and joint count) at one
// PreparedInfluences, prepared when first shared or when the arrays change.
void vtkSkinningFilter::vtkInternals::ShareInfluences()
{
  std::map<InfluenceKey, std::unique_ptr<SharedEntry>> used;
  std::vector<std::pair<Block*, SharedEntry*>> users;
  const Block* previous = nullptr;
  SharedEntry* entry = nullptr;
  for (Block* b : this->Active)
  {
    if (!b->Skinned || b->Job.NumberOfVertices > armature::SkinningJob::MaxSharedInfluenceVertices)
    {
      continue;
    }
    // Blocks of one model usually come one after the other: compare with the last one first.
    if (!previous || b->CheckedArrays != previous->CheckedArrays ||
      b->CheckedJoints != previous->CheckedJoints)
    {
      InfluenceKey key(b->CheckedArrays, b->CheckedJoints);
      auto it = used.find(key);
      if (it == used.end())
      {
        auto kept = this->SharedInfluences.find(key);
        std::unique_ptr<SharedEntry> e = kept != this->SharedInfluences.end()
          ? std::move(kept->second)
          : std::unique_ptr<SharedEntry>(new SharedEntry);
        e->Users = 0;
        it = used.emplace(std::move(key), std::move(e)).first;
      }
      entry = it->second.get();
    }
    previous = b;
    ++entry->Users;
    users.emplace_back(b, entry);
  }
  for (auto& user : users)
  {
    SharedEntry& e = *user.second;
    armature::SkinningJob& job = user.first->Job;
    if (e.Users < 2)
    {
      continue;
    }
    // (Again when it did not apply: PrepareInfluences returns at once while the blend cannot
    // run, and prepares as soon as it can, e.g. after AllowSinglePrecision is turned on.)
    if (!e.Prepared.Data || e.Normalize != job.NormalizeWeights)
    {
      job.PrepareInfluences(e.Prepared);
      e.Normalize = job.NormalizeWeights;
    }
    job.SharedInfluences = e.Prepared.Data ? &e.Prepared : nullptr;
  }
  this->SharedInfluences.swap(used); // drops the entries no block uses any more
}

// The characters of the timed blocks among blocks [first, last): their crowd indices are one
// run (CrowdIndex grows with the block's position), posed by one CrowdJob range.
void vtkSkinningFilter::vtkInternals::PoseCrowdOf(const std::vector<Block*>& blocks,
  vtkIdType first,
  vtkIdType last)
{
  std::size_t begin = this->CrowdTimes.size();
  std::size_t end = 0;
  for (vtkIdType k = first; k < last; ++k)
  {
    const Block& b = *blocks[static_cast<std::size_t>(k)];
    if (b.Timed)
    {
      begin = std::min(begin, b.CrowdIndex);
      end = std::max(end, b.CrowdIndex + 1);
    }
  }
  if (begin < end)
  {
    std::vector<double>& s = this->CrowdScratch.Local();
    s.resize(this->CrowdJob.ScratchSize());
    this->CrowdJob.Run(begin, end, s);
  }
}

// One skeleton, blocks at their own times: the skeleton's clip ActiveClip sampled at each
// block's time into its palette (and, for DUAL_QUATERNION, its dual-quaternion palette).
int vtkSkinningFilter::PoseCrowd()
{
  vtkInternals& internals = *this->Internals;
  vtkPolyData* skeleton = vtkPolyData::GetData(this->GetInputInformation(1, 0));
  const std::string clipError = armature::vtk::ReadClips(skeleton->GetFieldData(), internals.Clips);
  if (!clipError.empty())
  {
    vtkErrorMacro("the skeleton's clips: " << clipError);
    return 0;
  }
  if (this->ActiveClip < 0 || this->ActiveClip >= static_cast<int>(internals.Clips.size()))
  {
    vtkErrorMacro("blocks with " << GetPoseTimeArrayName() << " or " << GetPoseTimeOffsetArrayName()
                                 << " are posed from the skeleton's clip " << this->ActiveClip
                                 << " (ActiveClip), but the skeleton has " << internals.Clips.size()
                                 << " clips (ClipNames)");
    return 0;
  }
  const std::string samplerError = internals.Sampler.Prepare(
    internals.Clips[static_cast<std::size_t>(this->ActiveClip)], internals.Skeleton.RestLocal);
  if (!samplerError.empty())
  {
    vtkErrorMacro("the skeleton's clip " << this->ActiveClip << ": " << samplerError);
    return 0;
  }
  const std::size_t joints = internals.Skeleton.size();
  const std::size_t count = internals.CrowdTimes.size();
  const bool dq = this->Method == DUAL_QUATERNION;
  internals.CrowdPalettes.resize(count * joints);
  internals.CrowdSkinning.resize(dq ? count * joints : 0);
  armature::CrowdPoseJob& job = internals.CrowdJob;
  job.Skeleton = &internals.Skeleton;
  job.Sampler = &internals.Sampler;
  job.Times = internals.CrowdTimes;
  job.Palettes = internals.CrowdPalettes;
  job.Skinning = internals.CrowdSkinning;
  const std::string error = job.Validate();
  if (!error.empty())
  {
    vtkErrorMacro("posing the crowd: " << error);
    return 0;
  }
  if (dq)
  {
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(count),
      16,
      [&internals](vtkIdType b, vtkIdType e)
      {
        std::vector<double>& s = internals.CrowdScratch.Local();
        s.resize(internals.CrowdJob.ScratchSize());
        internals.CrowdJob.Run(static_cast<std::size_t>(b), static_cast<std::size_t>(e), s);
      });
  }
  else
  {
    internals.CrowdDeferred = true; // PoseCrowdOf, in the palettes' parallel pass
  }
  for (vtkInternals::Block* b : internals.Active)
  {
    if (!b->Timed)
    {
      continue;
    }
    b->Palette = armature::Span<const armature::Affine34<double>>(
      internals.CrowdPalettes.data() + b->CrowdIndex * joints, joints);
    if (dq)
    {
      b->Skinning = armature::Span<const armature::Mat4>(
        internals.CrowdSkinning.data() + b->CrowdIndex * joints, joints);
    }
  }
  if (dq)
  {
    // The blocks' dual-quaternion palettes, in parallel too (a polar decomposition per joint).
    std::vector<vtkInternals::Block*> timed;
    for (vtkInternals::Block* b : internals.Active)
    {
      if (b->Timed)
      {
        timed.push_back(b);
      }
    }
    std::vector<std::string> errors(timed.size());
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(timed.size()),
      8,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType k = first; k < last; ++k)
        {
          errors[k] = timed[k]->DualQuaternion.Build(timed[k]->Skinning, internals.BindPositions);
        }
      });
    for (std::size_t k = 0; k < timed.size(); ++k)
    {
      if (!errors[k].empty())
      {
        vtkErrorMacro(<< timed[k]->Where
                      << "invalid pose for dual-quaternion skinning: " << errors[k]);
        return 0;
      }
    }
  }
  return 1;
}

void vtkSkinningFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NormalizeWeights: " << (this->NormalizeWeights ? "On" : "Off") << "\n";
  os << indent << "AllowSinglePrecision: " << (this->AllowSinglePrecision ? "On" : "Off") << "\n";
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "ActiveClip: " << this->ActiveClip << "\n";
  os << indent << "NumberOfZeroWeightVertices: " << this->NumberOfZeroWeightVertices << "\n";
}
