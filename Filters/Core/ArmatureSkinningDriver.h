// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Private to Filters/Core: the block loop the SIMD skinning kernels share, included by
// ArmatureSkinningSimd.h once per instruction set, inside namespace simd::avx2 and
// simd::avx512, and by SkinningJob.cxx for its single-precision blend; each defines GroupSize
// (vertices per group), Vector (a register of GroupSize doubles, or floats), Count, Apply and
// ARMATURE_DRIVER_TARGET. No include guard on purpose.
//
// A Kernel (the linear and the dual-quaternion blends) provides
//   Prepared                          the prepared influences of one group;
//   PrepareGroup<Sets, J, W>(c, p, out) prepares the group of vertices at p;
//   Blend<Sets>(c, prepared, b)       blends one group into the 12 entries b of its 3x4
//                                     matrices; returns the mask of unweighted vertices;
//   SpecialisesSets                   whether PrepareGroup and Blend gain from Sets known at
//                                     compile time (1, 2; else 0: c.NumberOfSets);
//   Rotations                         whether every blend's linear part is a rotation (the
//                                     dual-quaternion blends of rigid palettes): Apply<true>
//                                     turns normals by it, its own cofactor.

// Prepares `groups` whole groups from p, Sets influence sets (0: c.NumberOfSets).
template <class Kernel, std::size_t Sets, class J, class W>
ARMATURE_DRIVER_TARGET void PrepareGroupsOf(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  std::size_t groups,
  typename Kernel::Prepared* out)
{
  const std::size_t sets = Sets ? Sets : c.NumberOfSets;
  for (std::size_t g = 0; g < groups; ++g)
  {
    Kernel::template PrepareGroup<Sets, J, W>(c, p.At(GroupSize * g, sets), out[g]);
  }
}

// The same, the number of sets made a compile-time constant where the kernel gains from it.
template <class Kernel, class J, class W>
ARMATURE_DRIVER_TARGET void PrepareGroups(const FastConstants& c,
  const InfluencePointers<J, W>& p,
  std::size_t groups,
  typename Kernel::Prepared* out)
{
  if constexpr (Kernel::SpecialisesSets)
  {
    switch (c.NumberOfSets)
    {
      case 1:
        PrepareGroupsOf<Kernel, 1>(c, p, groups, out);
        return;
      case 2:
        PrepareGroupsOf<Kernel, 2>(c, p, groups, out);
        return;
      default:
        break;
    }
  }
  PrepareGroupsOf<Kernel, 0>(c, p, groups, out);
}

// Prepares the influences of vertices [first, first + count), count <= BlockVertices.
template <class Kernel, class J, class W>
ARMATURE_DRIVER_TARGET void PrepareBlock(const FastConstants& c,
  const InfluenceArrays& arrays,
  std::size_t first,
  std::size_t count,
  typename Kernel::Prepared* out)
{
  const std::size_t sets = c.NumberOfSets;
  const InfluencePointers<J, W> p = InfluencePointers<J, W>::From(arrays, first, sets);
  const std::size_t full = count / GroupSize;
  PrepareGroups<Kernel>(c, p, full, out);
  const std::size_t rest = count - full * GroupSize;
  if (rest)
  {
    PaddedInfluences<GroupSize, J, W> padded;
    PrepareGroups<Kernel>(c, padded.Copy(p.At(full * GroupSize, sets), sets, rest), 1, out + full);
  }
}

// The influence-preparing step for the joint and weight types of a fast-path job.
template <class Kernel, class Job>
PrepareBlockFunction<typename Kernel::Prepared> SelectPrepareBlock(const Job& job)
{
  return WithInfluenceTypes(job,
    [](auto j, auto w)
    {
      return PrepareBlockFunction<typename Kernel::Prepared>(
        &PrepareBlock<Kernel, decltype(j), decltype(w)>);
    });
}

// Applies the blends b to `count` (< GroupSize) vertices at p through zero-padded copies of
// their streams, so that they go through the same code as whole groups.
template <bool Rotations, class T>
ARMATURE_DRIVER_TARGET void ApplyPartial(const FastConstants& c,
  const StreamPointers<T>& p,
  std::size_t count,
  const Vector b[12])
{
  T pointsIn[3 * GroupSize] = {}, pointsOut[3 * GroupSize];
  T normalsIn[3 * GroupSize] = {}, normalsOut[3 * GroupSize];
  T tangentsIn[4 * GroupSize] = {}, tangentsOut[4 * GroupSize];
  const std::size_t tc = static_cast<std::size_t>(c.TangentComponents);
  StreamPointers<T> l;
  std::copy(p.PointsIn, p.PointsIn + 3 * count, pointsIn);
  l.PointsIn = pointsIn;
  l.PointsOut = pointsOut;
  if (p.NormalsIn)
  {
    std::copy(p.NormalsIn, p.NormalsIn + 3 * count, normalsIn);
    l.NormalsIn = normalsIn;
    l.NormalsOut = normalsOut;
  }
  if (p.TangentsIn)
  {
    std::copy(p.TangentsIn, p.TangentsIn + tc * count, tangentsIn);
    l.TangentsIn = tangentsIn;
    l.TangentsOut = tangentsOut;
  }
  Apply<Rotations>(c, l, b);
  std::copy(pointsOut, pointsOut + 3 * count, p.PointsOut);
  if (p.NormalsIn)
  {
    std::copy(normalsOut, normalsOut + 3 * count, p.NormalsOut);
  }
  if (p.TangentsIn)
  {
    std::copy(tangentsOut, tangentsOut + tc * count, p.TangentsOut);
  }
}

// Skins vertices [begin, end) block by block. Sets: the number of influence sets when known
// at compile time (1, 2), else 0. cached: all the job's groups prepared beforehand (group g:
// vertices 8 g ..), read instead of preparing when begin is a group's first vertex. Returns the
// number of unweighted vertices.
template <class Kernel, std::size_t Sets, class T>
ARMATURE_DRIVER_TARGET std::size_t RunBlocks(const FastConstants& c,
  PrepareBlockFunction<typename Kernel::Prepared> prepare,
  const InfluenceArrays& arrays,
  const StreamPointers<T>& streams,
  std::size_t begin,
  std::size_t end,
  const typename Kernel::Prepared* cached = nullptr)
{
  static_assert(BlockVertices % GroupSize == 0, "whole groups per block");
  const int tc = c.TangentComponents;
  typename Kernel::Prepared prepared[BlockVertices / GroupSize];
  if (begin % GroupSize != 0)
  {
    cached = nullptr;
  }
  std::size_t zero = 0;
  for (std::size_t first = begin; first < end; first += BlockVertices)
  {
    const std::size_t count = std::min(BlockVertices, end - first);
    const typename Kernel::Prepared* groups = prepared;
    if (cached)
    {
      groups = cached + first / GroupSize;
    }
    else
    {
      prepare(c, arrays, first, count, prepared);
    }
    const std::size_t full = count / GroupSize;
    for (std::size_t g = 0; g < full; ++g)
    {
      Vector b[12];
      zero += Count(Kernel::template Blend<Sets>(c, groups[g], b));
      Apply<Kernel::Rotations>(c, streams.At(first + g * GroupSize, tc), b);
    }
    const std::size_t rest = count - full * GroupSize;
    if (rest)
    {
      Vector b[12];
      // Only the first `rest` vertices count: the others are padding (prepared here, with no
      // weight) or, in a cached group, the next range's.
      const auto mask = Kernel::template Blend<Sets>(c, groups[full], b);
      zero += Count(static_cast<decltype(mask)>(mask & ((1u << rest) - 1)));
      ApplyPartial<Kernel::Rotations>(c, streams.At(first + full * GroupSize, tc), rest, b);
    }
  }
  return zero;
}

// Skins vertices [begin, end) of a fast-path job with Kernel; the streams' type and the
// number of sets are dispatched here, the influence types by SelectPrepareBlock.
template <class Kernel, class Job>
std::size_t RunKernel(const Job& job, const FastConstants& c, std::size_t begin, std::size_t end)
{
  const PrepareBlockFunction<typename Kernel::Prepared> prepare = SelectPrepareBlock<Kernel>(job);
  const InfluenceArrays arrays = MakeInfluenceArrays(job);
  std::size_t zero = 0;
  WithRealType(job.Points.Type,
    [&](auto t)
    {
      using T = decltype(t);
      const StreamPointers<T> streams = MakeStreamPointers<T>(job);
      if constexpr (Kernel::SpecialisesSets)
      {
        switch (c.NumberOfSets)
        {
          case 1:
            zero = RunBlocks<Kernel, 1>(c, prepare, arrays, streams, begin, end);
            return;
          case 2:
            zero = RunBlocks<Kernel, 2>(c, prepare, arrays, streams, begin, end);
            return;
          default:
            break;
        }
      }
      zero = RunBlocks<Kernel, 0>(c, prepare, arrays, streams, begin, end);
    });
  return zero;
}
