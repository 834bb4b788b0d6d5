// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Fuzzes the core validators behind every filter: Skeleton::Finalize (names, hierarchy,
// matrices), AnimationClip::Validate + ClipSampler, CheckInfluences and SkinningJob. The input
// bytes become a small skeleton, a clip and a mesh; whatever they are, validation must either
// reject them with a message or the jobs must run without reading out of bounds, and a
// validated pose must be finite.
#include "AnimationClip.h"
#include "Skeleton.h"
#include "SkinningJob.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte() { return this->Pos < this->Size ? this->Data[this->Pos++] : 0; }
  double Real()
  {
    // Mostly tame values, sometimes raw bit patterns (NaN, inf, huge, denormal).
    const std::uint8_t kind = this->Byte();
    if (kind < 200)
    {
      return (static_cast<int>(this->Byte()) - 128) / 32.0;
    }
    double d = 0;
    std::uint8_t raw[8];
    for (auto& b : raw)
    {
      b = this->Byte();
    }
    std::memcpy(&d, raw, 8);
    // Keep finite values small enough that float stores cannot overflow (a float overflow is
    // a different question from what this target asks); NaN and inf pass through.
    return std::isfinite(d) && std::abs(d) > 16 ? std::copysign(16.0, d) : d;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Pos = 0;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace armature;
  Bytes in(data, size);
  const int joints = in.Byte() % 12;
  Skeleton s;
  for (int j = 0; j < joints; ++j)
  {
    const std::uint8_t n = in.Byte();
    s.Names.push_back(n % 7 == 0 ? std::string() : "j" + std::to_string(n % 16));
    s.Parents.push_back(static_cast<int>(in.Byte() % (joints + 2)) - 1);
    Mat4 m(1.0);
    const std::uint8_t mode = in.Byte();
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < (mode & 1 ? 4 : 3); ++r)
      {
        if (mode & 2)
        {
          m[c][r] = in.Real();
        }
      }
    }
    s.RestLocal.push_back(m);
  }
  if (in.Byte() & 1)
  {
    s.PoseLocal = s.RestLocal;
    for (auto& m : s.PoseLocal)
    {
      m[3][0] += in.Real();
    }
  }
  if (!s.Finalize().empty())
  {
    return 0;
  }
  for (const Mat4& m : s.Skinning)
  {
    if (!IsFinite(m))
    {
      std::abort(); // a validated skeleton must give a finite palette
    }
  }

  // A clip over the skeleton.
  AnimationClip clip;
  const int channels = in.Byte() % 4;
  for (int c = 0; c < channels; ++c)
  {
    AnimationChannel ch;
    ch.Joint = static_cast<int>(in.Byte() % (joints + 1));
    ch.Path = static_cast<TrackPath>(in.Byte() % 3);
    ch.Mode = static_cast<Interpolation>(in.Byte() % 3);
    const int keys = in.Byte() % 5;
    const int per =
      AnimationChannel::ComponentsOf(ch.Path) * (ch.Mode == Interpolation::CubicSpline ? 3 : 1);
    double t = 0;
    for (int k = 0; k < keys; ++k)
    {
      t += in.Real();
      ch.Times.push_back(t);
    }
    const int values = keys * per + (in.Byte() % 5 == 0 ? 1 : 0);
    for (int v = 0; v < values; ++v)
    {
      ch.Values.push_back(in.Real());
    }
    clip.Channels.push_back(ch);
  }
  ClipSampler sampler;
  if (sampler.Prepare(clip, s.RestLocal).empty())
  {
    double range[2];
    clip.TimeRange(range);
    for (double t : { range[0] - 1, range[0], 0.5 * (range[0] + range[1]), range[1], range[1] + 1 })
    {
      sampler.Sample(t, s.PoseLocal);
      s.UpdatePose();
    }
  }

  // A mesh with one or two influence sets of mixed types.
  const std::size_t vertices = in.Byte() % 16;
  const int components = 1 + in.Byte() % 4;
  std::vector<std::uint8_t> j8(vertices * components);
  std::vector<std::int16_t> j16(vertices * components);
  std::vector<float> w32(vertices * components);
  std::vector<double> w64(vertices * components);
  for (std::size_t i = 0; i < vertices * static_cast<std::size_t>(components); ++i)
  {
    j8[i] = in.Byte();
    j16[i] = static_cast<std::int16_t>(static_cast<int>(in.Byte()) - 128);
    w32[i] = static_cast<float>(in.Real());
    w64[i] = in.Real();
  }
  // A fuzzed byte may shorten the first set's weights: Validate must catch the short array.
  if (in.Byte() % 8 == 0 && !w32.empty())
  {
    w32.pop_back();
  }
  InfluenceSet sets[2] = { MakeInfluenceSet(j8, w32, components),
    MakeInfluenceSet(j16, w64, components) };
  const int setCount = 1 + in.Byte() % 2;
  std::vector<float> points(3 * vertices), out(3 * vertices), normals(3 * vertices),
    outNormals(3 * vertices);
  for (std::size_t i = 0; i < 3 * vertices; ++i)
  {
    points[i] = static_cast<float>(in.Real());
    normals[i] = static_cast<float>(in.Real());
  }
  SkinningJob job;
  job.NumberOfVertices = vertices;
  job.Palette = s.Palette;
  job.Influences = Span<const InfluenceSet>(sets, setCount);
  job.Points = MakeVertexStream(points, out, 3);
  job.Normals = MakeVertexStream(normals, outNormals, 3);
  job.NormalizeWeights = in.Byte() & 1;
  // The points' box, fuzzed values, or a wrong count: the precision rule may pick the
  // single-precision kernel, which must stay in bounds too; 5 values Validate must refuse.
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  const int boundsMode = in.Byte() % 4;
  if (boundsMode != 0)
  {
    for (std::size_t v = 0; v < vertices; ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double x = points[3 * v + c];
        bounds[2 * c] = v == 0 ? x : std::min(bounds[2 * c], x);
        bounds[2 * c + 1] = v == 0 ? x : std::max(bounds[2 * c + 1], x);
      }
    }
    if (boundsMode == 3)
    {
      for (double& b : bounds)
      {
        b = in.Real();
      }
    }
    job.PointBounds = Span<const double>(bounds, boundsMode == 2 ? 5 : 6);
  }
  // Run even when the influences are invalid: the kernel must stay in bounds regardless (the
  // validating Run refuses only malformed jobs, and then must write nothing).
  const InfluenceReport report = CheckInfluences(job.Influences, vertices, s.size());
  const bool ran = job.Run();
  if (ran != job.Validate().empty())
  {
    std::abort();
  }
  (void)report;
  return 0;
}
