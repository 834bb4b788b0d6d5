// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkinningFilter.h"

#include "ArmatureInfluenceIO.h"
#include "ArmatureMorphIO.h"
#include "ArmatureSkeletonIO.h"
#include "DualQuaternionSkinningJob.h"
#include "SkinningJob.h"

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
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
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
  // Per block (flat index): validation results and reusable output arrays.
  struct Block
  {
    std::vector<std::pair<vtkDataArray*, vtkMTimeType>> CheckedArrays;
    std::size_t CheckedJoints = 0;
    std::size_t ZeroWeightVertices = 0;
    vtkSmartPointer<vtkDataArray> Points, Normals, Tangents;
  };
  std::map<unsigned int, Block> Blocks;

  armature::Skeleton Skeleton;
  // The skeleton's field data: its MorphWeights_<node> arrays animate the blocks' morphs.
  vtkFieldData* SkeletonFields = nullptr;
  // Method LINEAR: the palette in the SIMD kernel's layout, laid out once per block and step
  // rather than in every parallel task.
  armature::PreparedPalette LinearPalette;

  // Method DUAL_QUATERNION: the palette, built once per execution (per time step).
  armature::DualQuaternionPalette DualQuaternionPalette;
  std::vector<armature::Vec3> BindPositions;
  bool RunDualQuaternion(vtkSkinningFilter* self,
    const armature::SkinningJob& linear,
    vtkIdType n,
    const armature::MorphJob* morph);

  // Progress over all blocks of one execution, and whether AbortExecute stopped it.
  vtkIdType PointsTotal = 0;
  // The skeleton's time step of this execution (NaN without one), recorded on every block.
  double SkinnedAtTime = 0;
  vtkIdType PointsDone = 0;
  bool Aborted = false;

  template <typename Job>
  bool Run(vtkSkinningFilter* self, const Job& job, vtkIdType n, const armature::MorphJob* morph);
  bool PrepareMorph(vtkSkinningFilter* self,
    vtkPointSet* input,
    armature::SkinningJob& job,
    armature::vtk::MorphArrays& arrays,
    armature::MorphJob& morph,
    bool& morphed,
    const std::string& where);
  bool Skin(vtkSkinningFilter* self,
    vtkPointSet* input,
    vtkPointSet* output,
    Block& cache,
    const std::string& where);
};

// Runs a kernel (SkinningJob, DualQuaternionSkinningJob) in a few serial chunks, each one
// parallel (vtkSMPTools), reporting progress after each chunk and stopping before the next one
// when AbortExecute is set (progress events are only fired from this thread). Returns false
// when aborted. With a morph job, each range is morphed into the skinning job's input buffer
// (the output arrays) and then skinned in place, while it is still in cache.
template <typename Job>
bool vtkSkinningFilter::vtkInternals::Run(vtkSkinningFilter* self,
  const Job& job,
  vtkIdType n,
  const armature::MorphJob* morph)
{
  // Each chunk is a separate parallel loop, with its barrier and worker wake-up, so split only
  // when someone listens to progress.
  const vtkIdType chunks = self->HasObserver(vtkCommand::ProgressEvent)
    ? std::max<vtkIdType>(1, std::min<vtkIdType>(10, n / 16384))
    : 1;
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
      [&job, morph](vtkIdType b, vtkIdType e)
      {
        if (!morph)
        {
          job.Run(static_cast<std::size_t>(b), static_cast<std::size_t>(e));
          return;
        }
        // Morph and skin in sub-ranges small enough that the morphed vertices are still in
        // cache when they are skinned (a backend may hand out far larger ranges).
        constexpr vtkIdType fused = 4096;
        for (vtkIdType s = b; s < e; s += fused)
        {
          const std::size_t first = static_cast<std::size_t>(s);
          const std::size_t last = static_cast<std::size_t>(std::min(e, s + fused));
          morph->Run(first, last);
          job.Run(first, last);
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

// Method DUAL_QUATERNION: the same arrays as the linear job, skinned by the dual-quaternion
// kernel with the palette built in RequestData; chunked like Run for progress and abort.
bool vtkSkinningFilter::vtkInternals::RunDualQuaternion(vtkSkinningFilter* self,
  const armature::SkinningJob& linear,
  vtkIdType n,
  const armature::MorphJob* morph)
{
  armature::DualQuaternionSkinningJob job;
  job.NumberOfVertices = linear.NumberOfVertices;
  job.Palette = &this->DualQuaternionPalette;
  job.Influences = linear.Influences;
  job.Points = linear.Points;
  job.Normals = linear.Normals;
  job.Tangents = linear.Tangents;
  const std::string error = job.Validate();
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << "dual-quaternion skinning: " << error);
    return false;
  }
  return this->Run(self, job, n, morph);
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

// The block's morph targets, when it has some with a non-zero weight: `morph` reads the
// skinning job's input streams and writes its output arrays, and the job then skins those in
// place (morphed true). False after an error.
bool vtkSkinningFilter::vtkInternals::PrepareMorph(vtkSkinningFilter* self,
  vtkPointSet* input,
  armature::SkinningJob& job,
  armature::vtk::MorphArrays& arrays,
  armature::MorphJob& morph,
  bool& morphed,
  const std::string& where)
{
  morphed = false;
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
  if (node && node->GetNumberOfValues() == 1 && this->SkeletonFields && !arrays.Targets.empty())
  {
    const std::string name = "MorphWeights_" + node->GetValue(0);
    if (vtkDataArray* animated = this->SkeletonFields->GetArray(name.c_str()))
    {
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
  morphed = true;
  return true;
}

bool vtkSkinningFilter::vtkInternals::Skin(vtkSkinningFilter* self,
  vtkPointSet* input,
  vtkPointSet* output,
  Block& cache,
  const std::string& where)
{
  const char* const marker = vtkSkinningFilter::GetSkinnedAtTimeArrayName();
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
  skinnedAt->InsertNextValue(this->SkinnedAtTime);
  output->GetFieldData()->AddArray(skinnedAt);

  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    return true; // Empty mesh: empty result.
  }
  vtkPointData* pd = input->GetPointData();
  std::vector<vtkSmartPointer<vtkDataArray>> keep;

  armature::vtk::InfluenceArrays influences;
  const std::string influenceError = armature::vtk::ReadInfluenceSets(pd, n, influences);
  if (!influenceError.empty())
  {
    vtkErrorWithObjectMacro(self, << where << influenceError);
    return false;
  }
  const std::vector<armature::InfluenceSet>& sets = influences.Sets;

  // Check the influences once per change of the arrays, not per time step.
  if (influences.Stamp != cache.CheckedArrays || cache.CheckedJoints != this->Skeleton.size())
  {
    cache.CheckedArrays.clear();
    const armature::InfluenceReport report =
      armature::CheckInfluences(sets, static_cast<std::size_t>(n), this->Skeleton.size());
    if (!report.Error.empty())
    {
      vtkErrorWithObjectMacro(self, << where << report.Error);
      return false;
    }
    cache.CheckedArrays = influences.Stamp;
    cache.CheckedJoints = this->Skeleton.size();
    cache.ZeroWeightVertices = report.ZeroWeightVertices;
  }

  armature::SkinningJob job;
  job.NumberOfVertices = static_cast<std::size_t>(n);
  job.Palette = this->Skeleton.Palette;
  job.Influences = sets;
  job.NormalizeWeights = self->GetNormalizeWeights();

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
  vtkDataArray* outPoints = OutputArray(inPoints, "Points", cache.Points);
  job.Points = Stream(inPoints, outPoints);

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
  vtkDataArray* inNormals = vectors(pd->GetNormals(), "Normals", false);
  vtkDataArray* inTangents = vectors(pd->GetTangents(), "Tangents", true);
  vtkDataArray* outNormals = nullptr;
  vtkDataArray* outTangents = nullptr;
  if (inNormals)
  {
    const char* name = inNormals->GetName() ? inNormals->GetName() : "Normals";
    outNormals = OutputArray(inNormals, name, cache.Normals);
    job.Normals = Stream(inNormals, outNormals);
  }
  if (inTangents)
  {
    const char* name = inTangents->GetName() ? inTangents->GetName() : "Tangents";
    outTangents = OutputArray(inTangents, name, cache.Tangents);
    job.Tangents = Stream(inTangents, outTangents);
  }

  // Morph targets (glTF morphs before it skins): MorphJob writes the morphed streams into the
  // output arrays, and the skinning job reads and writes them there.
  armature::vtk::MorphArrays morphs;
  armature::MorphJob morph;
  bool morphed = false;
  if (!this->PrepareMorph(self, input, job, morphs, morph, morphed, where))
  {
    return false;
  }

  // The input points' box (cached by vtkPoints) lets the job choose the single-precision blend
  // under SkinningJob's precision rule; morphed points may leave it, so they keep double.
  double bounds[6];
  if (!morphed)
  {
    input->GetPoints()->GetBounds(bounds);
    job.PointBounds = armature::Span<const double>(bounds, 6);
  }

  const std::string error = job.Validate();
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << where << error);
    return false;
  }
  const armature::MorphJob* morphJob = morphed ? &morph : nullptr;
  bool ran = false;
  if (self->GetMethod() == vtkSkinningFilter::DUAL_QUATERNION)
  {
    ran = this->RunDualQuaternion(self, job, n, morphJob);
  }
  else
  {
    job.PreparePalette(this->LinearPalette);
    ran = this->Run(self, job, n, morphJob);
  }
  if (!ran)
  {
    return false; // AbortExecute: RequestData empties the output
  }

  vtkNew<vtkPoints> points;
  points->SetData(outPoints);
  output->SetPoints(points);
  vtkPointData* outPD = output->GetPointData();
  if (outNormals)
  {
    const bool active = pd->GetNormals() == inNormals;
    outPD->AddArray(outNormals);
    if (active || !pd->GetNormals())
    {
      outPD->SetActiveNormals(outNormals->GetName());
    }
  }
  if (outTangents)
  {
    outPD->AddArray(outTangents);
    if (outTangents->GetNumberOfComponents() == 3)
    {
      // VTK 9.1 takes only 3-component active tangents (glTF's VEC4 ones stay by name).
      outPD->SetActiveTangents(outTangents->GetName());
    }
  }
  self->NumberOfZeroWeightVertices += static_cast<vtkIdType>(cache.ZeroWeightVertices);
  return true;
}

int vtkSkinningFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  vtkPolyData* skeleton = vtkPolyData::GetData(inputVector[1]);
  this->NumberOfZeroWeightVertices = 0;
  if (!skeleton)
  {
    vtkErrorMacro("no skeleton: connect one to port 1 (SetSkeletonConnection)");
    return 0;
  }
  this->Internals->SkeletonFields = skeleton->GetFieldData();
  const std::string error = armature::vtk::ReadSkeleton(skeleton, this->Internals->Skeleton);
  if (!error.empty())
  {
    vtkErrorMacro("invalid skeleton: " << error);
    return 0;
  }
  if (this->Method == DUAL_QUATERNION)
  {
    armature::BindPositions(this->Internals->Skeleton.InverseBind, this->Internals->BindPositions);
    const std::string dqError = this->Internals->DualQuaternionPalette.Build(
      this->Internals->Skeleton.Skinning, this->Internals->BindPositions);
    if (!dqError.empty())
    {
      vtkErrorMacro("invalid skeleton for dual-quaternion skinning: " << dqError);
      return 0;
    }
  }

  vtkInformation* skeletonData = skeleton->GetInformation();
  this->Internals->SkinnedAtTime = skeletonData->Has(vtkDataObject::DATA_TIME_STEP())
    ? skeletonData->Get(vtkDataObject::DATA_TIME_STEP())
    : std::numeric_limits<double>::quiet_NaN();

  // Progress counts skinned points over all blocks.
  this->Internals->PointsDone = 0;
  this->Internals->PointsTotal = 0;
  this->Internals->Aborted = false;
  if (auto* inSet = vtkPointSet::SafeDownCast(input))
  {
    this->Internals->PointsTotal = inSet->GetNumberOfPoints();
  }
  else if (auto* inComposite = vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it =
      vtkSmartPointer<vtkCompositeDataIterator>::Take(inComposite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* blockSet = vtkPointSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        this->Internals->PointsTotal += blockSet->GetNumberOfPoints();
      }
    }
  }

  bool ok = true;
  if (auto* inSet = vtkPointSet::SafeDownCast(input))
  {
    ok = this->Internals->Skin(
      this, inSet, vtkPointSet::SafeDownCast(output), this->Internals->Blocks[0], "");
  }
  else if (auto* inComposite = vtkCompositeDataSet::SafeDownCast(input))
  {
    auto* outComposite = vtkCompositeDataSet::SafeDownCast(output);
    outComposite->CopyStructure(inComposite);
    vtkSmartPointer<vtkCompositeDataIterator> it =
      vtkSmartPointer<vtkCompositeDataIterator>::Take(inComposite->NewIterator());
    for (it->InitTraversal(); ok && !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      vtkDataObject* block = it->GetCurrentDataObject();
      auto* blockSet = vtkPointSet::SafeDownCast(block);
      if (!blockSet)
      {
        outComposite->SetDataSet(it, block); // not skinnable: passed through
        continue;
      }
      vtkSmartPointer<vtkPointSet> skinned =
        vtkSmartPointer<vtkPointSet>::Take(blockSet->NewInstance());
      const unsigned int index = it->GetCurrentFlatIndex();
      ok = this->Internals->Skin(this,
        blockSet,
        skinned,
        this->Internals->Blocks[index],
        "block " + std::to_string(index) + ": ");
      outComposite->SetDataSet(it, skinned);
    }
  }
  else
  {
    vtkErrorMacro("the mesh must be a vtkPointSet or a composite dataset of them");
    return 0;
  }
  if (this->Internals->Aborted)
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
  if (skeletonData->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(
      vtkDataObject::DATA_TIME_STEP(), skeletonData->Get(vtkDataObject::DATA_TIME_STEP()));
  }
  return 1;
}

void vtkSkinningFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NormalizeWeights: " << (this->NormalizeWeights ? "On" : "Off") << "\n";
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "NumberOfZeroWeightVertices: " << this->NumberOfZeroWeightVertices << "\n";
}
