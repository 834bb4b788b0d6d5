// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinningFilter.h"

#include "ArmatureInfluenceIO.h"
#include "ArmatureMorphIO.h"
#include "ArmatureSkeletonIO.h"
#include "CrowdPoseJob.h"
#include "DualQuaternionSkinningJob.h"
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
#include <cmath>
#include <limits>
#include <map>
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
  // skeleton and palettes (crowds), and the job of the current execution.
  struct Block
  {
    std::vector<std::pair<vtkDataArray*, vtkMTimeType>> CheckedArrays;
    std::size_t CheckedJoints = 0;
    std::size_t ZeroWeightVertices = 0;
    vtkSmartPointer<vtkDataArray> Points, Normals, Tangents;

    // A composite of skeletons: this block's skeleton, read again only when it changes.
    armature::Skeleton Skeleton;
    vtkPolyData* SkeletonSource = nullptr;
    vtkMTimeType SkeletonMTime = 0;
    // Its joints' arrays (JointName, JointParent, RestLocal, InverseBind) when read: while they
    // stay the same, a new pose re-reads PoseLocal alone.
    std::vector<std::pair<vtkAbstractArray*, vtkMTimeType>> SkeletonStamp;
    std::vector<armature::Vec3> BindPositions;
    // A palette of the block's own (its own skeleton or its own time): laid out per step.
    armature::PreparedPalette Prepared;
    armature::DualQuaternionPalette DualQuaternion;

    // This execution.
    vtkPointSet* Input = nullptr;
    vtkSmartPointer<vtkPointSet> Output;
    std::string Where;
    unsigned int Index = 0;  // flat index in the composite (0 for a single mesh)
    bool OwnPalette = false; // its own skeleton or its own time: Palette is not shared
    vtkFieldData* SkeletonFields = nullptr;
    double SkinnedAtTime = 0;
    bool Timed = false;         // posed from the skeleton's clip at its own time
    std::size_t CrowdIndex = 0; // when Timed: its row in the crowd palettes
    std::size_t Joints = 0;     // of the skeleton that poses it
    armature::Span<const armature::Affine34<double>> Palette;
    armature::Span<const armature::Mat4> Skinning;
    armature::vtk::InfluenceArrays Influences;
    armature::vtk::MorphArrays Morphs;
    armature::MorphJob Morph;
    bool Morphed = false;
    std::vector<vtkSmartPointer<vtkDataArray>> Keep;
    armature::SkinningJob Job;
    armature::DualQuaternionSkinningJob DualQuaternionJob;
    vtkDataArray* InNormals = nullptr;
    vtkDataArray* OutPoints = nullptr;
    vtkDataArray* OutNormals = nullptr;
    vtkDataArray* OutTangents = nullptr;
    bool Skinned = false;                         // has vertices to skin (Job is valid)
    double PointBounds[6] = { 0, 0, 0, 0, 0, 0 }; // the input points' box (Job.PointBounds)

    // The last execution's input (and its MTime) when the block's output, its arrays and its
    // job can be reused as they are: only the palette and the SkinnedAtTime value change.
    vtkPointSet* LastInput = nullptr;
    vtkMTimeType LastInputMTime = 0;
    bool Reusable = false;
    bool Reuse = false; // this execution reuses them
  };
  std::map<unsigned int, Block> Blocks;
  std::vector<Block*> Active;       // the blocks of this execution, in traversal order
  std::vector<std::size_t> Offsets; // #Active + 1: each block's first vertex in the crowd
  std::vector<std::pair<vtkAbstractArray*, vtkMTimeType>> Stamp; // scratch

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

  // Progress over all blocks of one execution, and whether AbortExecute stopped it.
  vtkIdType PointsTotal = 0;
  vtkIdType PointsDone = 0;
  bool Aborted = false;
  bool PieceRequest = false; // this execution makes one of several pieces: double precision

  bool PrepareMorph(vtkSkinningFilter* self, Block& b);
  bool Prepare(vtkSkinningFilter* self, Block& b);
  bool PrepareJob(vtkSkinningFilter* self, Block& b);
  void Finish(vtkSkinningFilter* self, Block& b);
  bool RunAll(vtkSkinningFilter* self);
  bool ReadCrowdTime(vtkSkinningFilter* self, Block& b, double base, bool hasBase, double& t);
};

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
    const vtkIdType begin = n * c / chunks;
    const vtkIdType end = n * (c + 1) / chunks;
    vtkSMPTools::For(begin,
      end,
      2048,
      [&](vtkIdType first, vtkIdType last)
      {
        std::size_t s = static_cast<std::size_t>(first);
        const std::size_t e = static_cast<std::size_t>(last);
        // The last block starting at or before s (empty blocks share their offset).
        std::size_t k = static_cast<std::size_t>(
          std::upper_bound(offsets.begin(), offsets.end(), s) - offsets.begin() - 1);
        for (; s < e && k < blocks.size(); ++k)
        {
          const Block& b = *blocks[k];
          const std::size_t lo = s - offsets[k];
          const std::size_t hi = std::min(e, offsets[k + 1]) - offsets[k];
          s = offsets[k] + hi;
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

// Sets up block b's output and skinning job (palette b.Palette, of b.Joints joints); the
// kernel runs later, over all blocks at once (RunAll). False after an error.
bool vtkSkinningFilter::vtkInternals::Prepare(vtkSkinningFilter* self, Block& b)
{
  vtkPointSet* input = b.Input;
  vtkPointSet* output = b.Output;
  const std::string& where = b.Where;
  b.Skinned = false;
  const char* const marker = vtkSkinningFilter::GetSkinnedAtTimeArrayName();
  if (b.Reuse)
  {
    // The same input as last time and the output nobody else holds: its structure, passed
    // arrays and skinned arrays stay; the job gets this step's palette.
    auto held = [](vtkDataArray* a, int references)
    { return !a || a->GetReferenceCount() == references; };
    vtkPoints* points = output->GetPoints();
    vtkDataArray* at = output->GetFieldData()->GetArray(marker);
    b.Reuse = points && points->GetReferenceCount() == 1 && points->GetData() == b.OutPoints &&
      held(b.Points, 2) && (!b.OutNormals || held(b.Normals, 2)) &&
      (!b.OutTangents || held(b.Tangents, 2)) && at && at->GetReferenceCount() == 1;
    if (b.Reuse)
    {
      at->SetComponent(0, 0, b.SkinnedAtTime);
      at->Modified();
      for (vtkDataArray* a : { b.OutPoints, b.OutNormals, b.OutTangents })
      {
        if (a)
        {
          a->Modified();
        }
      }
      output->Modified();
      return this->PrepareJob(self, b);
    }
    output->Initialize();
  }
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
  output->GetFieldData()->AddArray(skinnedAt);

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
  return this->PrepareJob(self, b);
}

// The part of block b's job that changes per step: its palette and the options.
bool vtkSkinningFilter::vtkInternals::PrepareJob(vtkSkinningFilter* self, Block& b)
{
  armature::SkinningJob& job = b.Job;
  const std::string& where = b.Where;
  job.Palette = b.Palette;
  job.NormalizeWeights = self->GetNormalizeWeights();
  job.AllowSinglePrecision = self->GetAllowSinglePrecision() && !this->PieceRequest;
  job.Prepared = nullptr;
  // The input points' box (cached by vtkPoints, read by Prepare) lets the job choose the
  // single-precision blend under SkinningJob's precision rule; morphed points may leave it, so
  // they keep double.
  job.PointBounds =
    b.Morphed ? armature::Span<const double>() : armature::Span<const double>(b.PointBounds, 6);
  const std::string error = job.Validate();
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << where << error);
    return false;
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
    const std::string dqError = dq.Validate();
    if (!dqError.empty())
    {
      vtkErrorWithObjectMacro(self, << where << "dual-quaternion skinning: " << dqError);
      return false;
    }
  }
  // LINEAR: the palette is laid out by RequestData for every block, in parallel (its layout
  // depends on the block's kernel, precision and, in single precision, its points' centre).
  b.Skinned = true;
  return true;
}

// After the kernel ran: the skinned arrays into block b's output.
void vtkSkinningFilter::vtkInternals::Finish(vtkSkinningFilter* self, Block& b)
{
  if (!b.Skinned)
  {
    return;
  }
  self->NumberOfZeroWeightVertices += static_cast<vtkIdType>(b.ZeroWeightVertices);
  b.LastInput = b.Input;
  b.LastInputMTime = InputStamp(b.Input);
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
// has neither. False, with the error reported, when the array is malformed or not finite.
bool vtkSkinningFilter::vtkInternals::ReadCrowdTime(vtkSkinningFilter* self,
  Block& b,
  double base,
  bool hasBase,
  double& t)
{
  vtkFieldData* fd = b.Input->GetFieldData();
  vtkAbstractArray* absolute = fd->GetAbstractArray(vtkSkinningFilter::GetPoseTimeArrayName());
  vtkAbstractArray* offset = fd->GetAbstractArray(vtkSkinningFilter::GetPoseTimeOffsetArrayName());
  b.Timed = false;
  if (!absolute && !offset)
  {
    return true;
  }
  if (absolute && offset)
  {
    vtkErrorWithObjectMacro(self,
      << b.Where << "the block has both " << vtkSkinningFilter::GetPoseTimeArrayName() << " and "
      << vtkSkinningFilter::GetPoseTimeOffsetArrayName() << ": give one");
    return false;
  }
  vtkAbstractArray* a = absolute ? absolute : offset;
  auto* data = vtkDataArray::SafeDownCast(a);
  if (!data || data->GetNumberOfTuples() != 1 || data->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self,
      << b.Where << "field array " << a->GetName()
      << " must be one numeric value (the block's time), but has " << a->GetNumberOfTuples()
      << " tuples of " << a->GetNumberOfComponents() << " components");
    return false;
  }
  const double v = data->GetComponent(0, 0);
  if (!std::isfinite(v))
  {
    vtkErrorWithObjectMacro(self,
      << b.Where << "field array " << a->GetName() << " is " << v
      << ": the block's time must be finite");
    return false;
  }
  if (offset && !hasBase)
  {
    vtkErrorWithObjectMacro(self,
      << b.Where << vtkSkinningFilter::GetPoseTimeOffsetArrayName()
      << " is relative to the skeleton's time, but the skeleton has none and no time step was "
         "requested (UpdateTimeStep)");
    return false;
  }
  t = absolute ? v : base + v;
  b.Timed = true;
  return true;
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

  // The blocks to skin, in traversal order; the others pass through.
  internals.Active.clear();
  auto* outComposite = vtkCompositeDataSet::SafeDownCast(output);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  if (inSet)
  {
    vtkInternals::Block& b = internals.Blocks[0];
    b.Reuse = false;
    b.Input = inSet;
    b.Output = vtkPointSet::SafeDownCast(output);
    b.Where.clear();
    b.Index = 0;
    internals.Active.push_back(&b);
  }
  else
  {
    outComposite->CopyStructure(inComposite);
    it = vtkSmartPointer<vtkCompositeDataIterator>::Take(inComposite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      vtkDataObject* block = it->GetCurrentDataObject();
      auto* blockSet = vtkPointSet::SafeDownCast(block);
      if (!blockSet)
      {
        outComposite->SetDataSet(it, block); // not skinnable: passed through
        continue;
      }
      const unsigned int index = it->GetCurrentFlatIndex();
      vtkInternals::Block& b = internals.Blocks[index];
      // The last output of this block, when only this filter holds it (CopyStructure above
      // released the output's), is reused with its arrays if the input has not changed.
      b.Reuse = b.Reusable && b.Output && b.Output->GetReferenceCount() == 1 &&
        b.LastInput == blockSet && b.LastInputMTime == InputStamp(blockSet) &&
        b.Output->GetDataObjectType() == blockSet->GetDataObjectType();
      if (!b.Reuse || !b.Output)
      {
        b.Output = vtkSmartPointer<vtkPointSet>::Take(blockSet->NewInstance());
      }
      b.Input = blockSet;
      b.Where = "block " + std::to_string(index) + ": ";
      b.Index = index;
      outComposite->SetDataSet(it, b.Output);
      internals.Active.push_back(&b);
    }
  }

  bool ok = true;
  if (skeletons)
  {
    // Block i of the mesh is posed by the skeleton at the same place (flat index) in the
    // skeleton composite; both are traversed in increasing flat index.
    vtkSmartPointer<vtkCompositeDataIterator> sit =
      vtkSmartPointer<vtkCompositeDataIterator>::Take(skeletons->NewIterator());
    sit->InitTraversal();
    std::size_t meshLeaves = 0, skeletonLeaves = 0;
    std::vector<std::pair<vtkInternals::Block*, vtkPolyData*>> reposed;
    for (sit->InitTraversal(); !sit->IsDoneWithTraversal(); sit->GoToNextItem())
    {
      ++skeletonLeaves;
    }
    sit->InitTraversal();
    for (vtkInternals::Block* b : internals.Active)
    {
      ++meshLeaves;
      const unsigned int index = b->Index;
      while (!sit->IsDoneWithTraversal() && sit->GetCurrentFlatIndex() < index)
      {
        sit->GoToNextItem();
      }
      auto* own = sit->IsDoneWithTraversal() || sit->GetCurrentFlatIndex() != index
        ? nullptr
        : vtkPolyData::SafeDownCast(sit->GetCurrentDataObject());
      if (!own)
      {
        vtkErrorMacro(<< b->Where
                      << "the skeleton composite has no skeleton (vtkPolyData) at this block's "
                         "place: it must have the mesh's structure (mesh and skeletons: "
                      << internals.Active.size() << " and " << skeletonLeaves << " leaves)");
        ok = false;
        break;
      }
      if (own != b->SkeletonSource || own->GetMTime() != b->SkeletonMTime ||
        b->Skeleton.size() == 0)
      {
        vtkPointData* spd = own->GetPointData();
        std::vector<std::pair<vtkAbstractArray*, vtkMTimeType>>& stamp = internals.Stamp;
        stamp.clear();
        stamp.emplace_back(nullptr, static_cast<vtkMTimeType>(own->GetNumberOfPoints()));
        for (const char* name : { "JointName", "JointParent", "RestLocal", "InverseBind" })
        {
          vtkAbstractArray* a = spd->GetAbstractArray(name);
          stamp.emplace_back(a, a ? a->GetMTime() : 0);
        }
        // The same joints: only the pose is read again (no allocation, no re-validation).
        const bool sameJoints = own == b->SkeletonSource && stamp == b->SkeletonStamp &&
          b->Skeleton.size() > 0 && (!dq || b->BindPositions.size() == b->Skeleton.size());
        b->SkeletonSource = nullptr;
        if (sameJoints)
        {
          reposed.emplace_back(b, own); // read in parallel below
        }
        else
        {
          const std::string error = armature::vtk::ReadSkeleton(own, b->Skeleton);
          if (!error.empty())
          {
            vtkErrorMacro(<< b->Where << "invalid skeleton: " << error);
            ok = false;
            break;
          }
          if (dq)
          {
            armature::BindPositions(b->Skeleton.InverseBind, b->BindPositions);
          }
          b->SkeletonSource = own;
        }
        b->SkeletonMTime = own->GetMTime();
        b->SkeletonStamp = stamp;
      }
      b->SkeletonFields = own->GetFieldData();
      b->SkinnedAtTime = skeletonTime;
      b->Timed = false;
      b->Joints = b->Skeleton.size();
      b->OwnPalette = true;
      b->Palette = b->Skeleton.Palette;
      b->Skinning = b->Skeleton.Skinning;
    }
    // The new poses of skeletons whose joints are unchanged, and every dual-quaternion
    // palette, in parallel over the blocks (each writes its own block only).
    std::vector<std::string> errors(ok ? internals.Active.size() : 0);
    if (ok)
    {
      vtkSMPTools::For(0,
        static_cast<vtkIdType>(reposed.size()),
        16,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType k = first; k < last; ++k)
          {
            vtkInternals::Block* b = reposed[k].first;
            const std::string e = armature::vtk::ReadPose(reposed[k].second, b->Skeleton);
            errors[k] = e.empty() ? e : "invalid skeleton: " + e;
            if (e.empty())
            {
              b->SkeletonSource = reposed[k].second;
            }
          }
        });
      for (std::size_t k = 0; k < reposed.size() && ok; ++k)
      {
        if (!errors[k].empty())
        {
          vtkErrorMacro(<< reposed[k].first->Where << errors[k]);
          ok = false;
        }
      }
    }
    if (ok && dq)
    {
      std::vector<vtkInternals::Block*>& blocks = internals.Active;
      vtkSMPTools::For(0,
        static_cast<vtkIdType>(blocks.size()),
        8,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType k = first; k < last; ++k)
          {
            const std::string e = blocks[k]->DualQuaternion.Build(
              blocks[k]->Skeleton.Skinning, blocks[k]->BindPositions);
            errors[k] = e.empty() ? e : "invalid skeleton for dual-quaternion skinning: " + e;
          }
        });
      for (std::size_t k = 0; k < blocks.size() && ok; ++k)
      {
        if (!errors[k].empty())
        {
          vtkErrorMacro(<< blocks[k]->Where << errors[k]);
          ok = false;
        }
      }
    }
    if (ok && meshLeaves != skeletonLeaves)
    {
      vtkErrorMacro("the skeleton composite does not have the mesh's structure: "
        << skeletonLeaves << " skeletons for " << meshLeaves << " mesh blocks");
      ok = false;
    }
  }
  else
  {
    // One skeleton; blocks with PoseTime or PoseTimeOffset are posed from its clip at their
    // own time (CrowdPoseJob, in parallel over the blocks).
    internals.CrowdTimes.clear();
    const std::size_t joints = internals.Skeleton.size();
    for (vtkInternals::Block* b : internals.Active)
    {
      double t = 0;
      if (!internals.ReadCrowdTime(this, *b, base, hasBase, t))
      {
        ok = false;
        break;
      }
      b->SkeletonFields = skeleton->GetFieldData();
      b->Joints = joints;
      b->SkinnedAtTime = b->Timed ? t : skeletonTime;
      b->OwnPalette = b->Timed;
      b->Palette = internals.Skeleton.Palette;
      b->Skinning = armature::Span<const armature::Mat4>();
      if (b->Timed)
      {
        b->CrowdIndex = internals.CrowdTimes.size();
        internals.CrowdTimes.push_back(t);
      }
    }
    if (ok && !internals.CrowdTimes.empty())
    {
      ok = this->PoseCrowd() != 0;
    }
  }

  // Set up every block, then skin them all in one parallel loop over their vertices.
  internals.Offsets.assign(1, 0);
  for (vtkInternals::Block* b : internals.Active)
  {
    ok = ok && internals.Prepare(this, *b);
    internals.Offsets.push_back(
      internals.Offsets.back() + (b->Skinned ? b->Job.NumberOfVertices : 0));
  }
  if (ok && !dq)
  {
    // Every block's palette in its kernel's layout, in parallel.
    std::vector<vtkInternals::Block*>& blocks = internals.Active;
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(blocks.size()),
      32,
      [&blocks](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType k = first; k < last; ++k)
        {
          if (blocks[k]->Skinned)
          {
            blocks[k]->Job.PreparePalette(blocks[k]->Prepared);
          }
        }
      });
  }
  internals.PointsDone = 0;
  internals.PointsTotal = static_cast<vtkIdType>(internals.Offsets.back());
  internals.Aborted = false;
  if (ok && internals.PointsTotal > 0)
  {
    ok = internals.RunAll(this);
  }
  for (vtkInternals::Block* b : internals.Active)
  {
    if (ok)
    {
      internals.Finish(this, *b);
    }
    if (!ok || inSet)
    {
      b->Output = nullptr; // the filter's own output is not held (nor a failed one)
      b->Reusable = false;
    }
    b->Input = nullptr;
    b->SkeletonFields = nullptr;
  }
  internals.Active.clear();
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
  armature::CrowdPoseJob job;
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
  vtkSMPThreadLocal<std::vector<double>> scratch;
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(count),
    16,
    [&job, &scratch](vtkIdType b, vtkIdType e)
    {
      std::vector<double>& s = scratch.Local();
      s.resize(job.ScratchSize());
      job.Run(static_cast<std::size_t>(b), static_cast<std::size_t>(e), s);
    });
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
