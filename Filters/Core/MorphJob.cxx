// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "MorphJob.h"

#include "SkinningJobCommon.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace armature
{

namespace
{

// Vertices per block: the block's sums (3 doubles a vertex) stay in L1 while every active
// target's deltas stream through them.
constexpr std::size_t BlockVertices = 256;

enum class Delta
{
  Positions,
  Normals,
  Tangents
};

const ConstBytes& DeltasOf(const MorphTarget& t, Delta d)
{
  return d == Delta::Positions ? t.Positions : (d == Delta::Normals ? t.Normals : t.Tangents);
}

bool Present(const ConstBytes& b)
{
  return b.data() != nullptr || !b.empty();
}

// Morphs one stream of vertices [begin, end): In (stride `stride`, 3 or 4) plus the weighted
// deltas (stride 3) into Out; a fourth component is copied.
template <class T>
void MorphStream(const MorphJob& job,
  const VertexStream& s,
  Delta which,
  std::size_t begin,
  std::size_t end)
{
  const std::size_t stride = static_cast<std::size_t>(s.Components);
  const T* in = reinterpret_cast<const T*>(s.In.data());
  T* out = reinterpret_cast<T*>(s.Out.data());
  const std::size_t targets = job.Targets.size();
  double sum[3 * BlockVertices];
  for (std::size_t first = begin; first < end; first += BlockVertices)
  {
    const std::size_t n = std::min(BlockVertices, end - first);
    const T* src = in + stride * first;
    if (stride == 3)
    {
      for (std::size_t i = 0; i < 3 * n; ++i)
      {
        sum[i] = static_cast<double>(src[i]);
      }
    }
    else
    {
      for (std::size_t v = 0; v < n; ++v)
      {
        for (std::size_t c = 0; c < 3; ++c)
        {
          sum[3 * v + c] = static_cast<double>(src[stride * v + c]);
        }
      }
    }
    for (std::size_t k = 0; k < targets; ++k)
    {
      const double w = job.Weights[k];
      const ConstBytes& bytes = DeltasOf(job.Targets[k], which);
      if (w == 0 || !bytes.data())
      {
        continue;
      }
      const T* d = reinterpret_cast<const T*>(bytes.data()) + 3 * first;
      for (std::size_t i = 0; i < 3 * n; ++i)
      {
        sum[i] += w * static_cast<double>(d[i]);
      }
    }
    T* dst = out + stride * first;
    if (stride == 3)
    {
      for (std::size_t i = 0; i < 3 * n; ++i)
      {
        dst[i] = static_cast<T>(sum[i]);
      }
    }
    else
    {
      for (std::size_t v = 0; v < n; ++v)
      {
        const T w = src[stride * v + 3]; // read before writing: In may be Out
        for (std::size_t c = 0; c < 3; ++c)
        {
          dst[stride * v + c] = static_cast<T>(sum[3 * v + c]);
        }
        dst[stride * v + 3] = w;
      }
    }
  }
}

template <class T>
void MorphRange(const MorphJob& job, std::size_t begin, std::size_t end)
{
  MorphStream<T>(job, job.Points, Delta::Positions, begin, end);
  if (job.Normals.Present())
  {
    MorphStream<T>(job, job.Normals, Delta::Normals, begin, end);
  }
  if (job.Tangents.Present())
  {
    MorphStream<T>(job, job.Tangents, Delta::Tangents, begin, end);
  }
}

} // namespace

std::string MorphJob::Validate() const
{
  if (this->Type != ScalarType::Float32 && this->Type != ScalarType::Float64)
  {
    return "Type must be Float32 or Float64";
  }
  struct Named
  {
    const VertexStream& Stream;
    const char* What;
    bool Tangent;
    bool Optional;
  };
  const Named streams[] = { { this->Points, "Points", false, false },
    { this->Normals, "Normals", false, true },
    { this->Tangents, "Tangents", true, true } };
  for (const Named& s : streams)
  {
    if (s.Optional && !s.Stream.Present())
    {
      continue;
    }
    std::string e = skinning::CheckStream(s.Stream, s.What, s.Tangent);
    if (e.empty() && s.Stream.Type != this->Type)
    {
      e = std::string(s.What) + " must be of the job's Type";
    }
    if (e.empty())
    {
      e = skinning::CheckStreamSize(s.Stream, s.What, this->NumberOfVertices);
    }
    if (!e.empty())
    {
      return e;
    }
  }
  if (this->Weights.size() != this->Targets.size())
  {
    return "Weights has " + std::to_string(this->Weights.size()) + " entries for " +
      std::to_string(this->Targets.size()) + " Targets";
  }
  if (!this->Weights.data() && !this->Weights.empty())
  {
    return "Weights is null";
  }
  if (!this->Targets.data() && !this->Targets.empty())
  {
    return "Targets is null";
  }
  for (std::size_t k = 0; k < this->Targets.size(); ++k)
  {
    const std::string target = "Targets[" + std::to_string(k) + "].";
    if (!std::isfinite(this->Weights[k]))
    {
      return "Weights[" + std::to_string(k) + "] is NaN or infinite";
    }
    const MorphTarget& t = this->Targets[k];
    const std::pair<const ConstBytes&, const char*> deltas[] = {
      { t.Positions, "Positions" }, { t.Normals, "Normals" }, { t.Tangents, "Tangents" }
    };
    for (const auto& d : deltas)
    {
      if (!Present(d.first))
      {
        continue;
      }
      std::string e =
        CheckRawArray(d.first, this->NumberOfVertices, 3, this->Type, target + d.second);
      if (!e.empty())
      {
        return e;
      }
    }
  }
  return std::string();
}

void MorphJob::Run(std::size_t begin, std::size_t end) const
{
  assert(this->Validate().empty());
  end = std::min(end, this->NumberOfVertices);
  if (begin >= end)
  {
    return;
  }
  if (this->Type == ScalarType::Float32)
  {
    MorphRange<float>(*this, begin, end);
  }
  else
  {
    MorphRange<double>(*this, begin, end);
  }
}

bool MorphJob::Run() const
{
  if (!this->Validate().empty())
  {
    return false;
  }
  this->Run(0, this->NumberOfVertices);
  return true;
}

} // namespace armature
