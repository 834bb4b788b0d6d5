// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Skin-weight and dual-quaternion skinning benchmark (GitHub issue 10).
//
// Weights: a closed tube (radius 0.3) along a chain of B bones of length 1 (B = 20 by
// default), rings x sides points (50k by default), the chain's bones as the core's Bone
// segments. Times SkinWeightsJob::Run for bone heat (split by its progress reports into heat
// and visibility, assembly, factorisation and the per-joint solves) and for nearest bone,
// best of R runs.
//
// Skinning: the same tube bent by the chain (each joint rotated about two axes), 4 influences
// per vertex (uint16 joints, float weights, float points and normals), weights from the bone
// heat above. Times the bare kernels on one thread, best of R: SkinningJob (linear blend, its
// Auto kernel) and DualQuaternionSkinningJob with its palette build (per time step) timed
// separately, for a rigid chain and for one with scaled joints (the two-phase fallback).
//
// Usage: armature-weights-bench [--vertices N] [--bones B] [--repeats R] [--json]
#include "ArmatureMath.h"
#include "DualQuaternionSkinningJob.h"
#include "SkinWeights.h"
#include "SkinningJob.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using namespace armature;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

struct Tube
{
  std::vector<Vec3> Points;
  std::vector<std::int64_t> Triangles;
  std::vector<Bone> Bones;
};

Tube MakeTube(std::size_t vertices, int bones)
{
  Tube t;
  const int sides = 80;
  const int rings = std::max(2, static_cast<int>(vertices / sides));
  const double length = bones;
  for (int r = 0; r < rings; ++r)
  {
    const double x = length * r / (rings - 1);
    for (int s = 0; s < sides; ++s)
    {
      const double a = 2 * M_PI * s / sides;
      t.Points.emplace_back(x, 0.3 * std::cos(a), 0.3 * std::sin(a));
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const std::int64_t a = r * sides + s, b = r * sides + (s + 1) % sides;
      t.Triangles.insert(t.Triangles.end(), { a, b, b + sides, a, b + sides, a + sides });
    }
  }
  const auto c0 = static_cast<std::int64_t>(t.Points.size());
  t.Points.emplace_back(0, 0, 0);
  t.Points.emplace_back(length, 0, 0);
  const std::int64_t last = static_cast<std::int64_t>(rings - 1) * sides;
  for (int s = 0; s < sides; ++s)
  {
    const std::int64_t a = s, b = (s + 1) % sides;
    t.Triangles.insert(t.Triangles.end(), { c0, b, a, c0 + 1, last + a, last + b });
  }
  for (int b = 0; b < bones; ++b)
  {
    t.Bones.push_back({ b, Vec3(b, 0, 0), Vec3(b + 1, 0, 0) });
  }
  return t;
}

// Skinning matrices of the chain bent at every joint (about z and y), optionally scaled.
std::vector<Mat4> PoseChain(int bones, bool scaled)
{
  std::vector<Mat4> world(static_cast<std::size_t>(bones)),
    skinning(static_cast<std::size_t>(bones));
  Mat4 parent(1.0);
  for (int j = 0; j < bones; ++j)
  {
    Mat4 local = glm::translate(Mat4(1.0), Vec3(j == 0 ? 0.0 : 1.0, 0, 0));
    local = glm::rotate(local, 0.35 * std::sin(0.7 * j), Vec3(0, 0, 1));
    local = glm::rotate(local, 0.5 * std::cos(0.3 * j), Vec3(1, 0, 0));
    if (scaled)
    {
      local = glm::scale(local, Vec3(1.0 + 0.05 * (j % 3), 1.0, 1.0 - 0.03 * (j % 2)));
    }
    world[static_cast<std::size_t>(j)] = parent * local;
    parent = world[static_cast<std::size_t>(j)];
    // Bind pose: joint j at (j, 0, 0), unrotated.
    skinning[static_cast<std::size_t>(j)] =
      world[static_cast<std::size_t>(j)] * glm::translate(Mat4(1.0), Vec3(-j, 0, 0));
  }
  return skinning;
}

} // namespace

int main(int argc, char* argv[])
{
  std::size_t vertices = 50000;
  int bones = 20;
  int repeats = 3;
  bool json = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc)
    {
      vertices = static_cast<std::size_t>(std::atoll(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--bones") && i + 1 < argc)
    {
      bones = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--json"))
    {
      json = true;
    }
    else
    {
      std::fprintf(stderr,
        "usage: armature-weights-bench [--vertices N] [--bones B] [--repeats R] [--json]\n");
      return 2;
    }
  }
  if (bones < 1 || vertices < 160)
  {
    std::fprintf(stderr, "armature-weights-bench: need at least 1 bone and 160 vertices\n");
    return 2;
  }

  // --- Weights.
  const Tube tube = MakeTube(vertices, bones);
  SkinWeightsJob job;
  job.Points = tube.Points;
  job.Triangles = tube.Triangles;
  job.Bones = tube.Bones;
  job.NumberOfJoints = static_cast<std::size_t>(bones);
  double heatBest = 1e300, nearestBest = 1e300;
  double phases[4] = { 0, 0, 0, 0 }; // heat+visibility, assembly, factorisation, solves
  VertexWeights weights;
  SkinWeightsReport report;
  for (int r = 0; r < repeats; ++r)
  {
    Clock::time_point start = Clock::now(), marks[3] = { start, start, start };
    job.Method = SkinWeightMethod::BoneHeat;
    job.Progress = [&](double p)
    {
      const Clock::time_point now = Clock::now();
      if (p <= 0.25)
      {
        marks[0] = now;
      }
      else if (p <= 0.3)
      {
        marks[1] = now;
      }
      else if (p <= 0.5)
      {
        marks[2] = now;
      }
      return true;
    };
    const std::string error = job.Run(weights, &report);
    const Clock::time_point end = Clock::now();
    if (!error.empty())
    {
      std::fprintf(stderr, "armature-weights-bench: bone heat failed: %s\n", error.c_str());
      return 1;
    }
    const double total = Seconds(start, end);
    if (total < heatBest)
    {
      heatBest = total;
      phases[0] = Seconds(start, marks[0]);
      phases[1] = Seconds(marks[0], marks[1]);
      phases[2] = Seconds(marks[1], marks[2]);
      phases[3] = Seconds(marks[2], end);
    }
  }
  job.Progress = nullptr;
  job.Method = SkinWeightMethod::NearestBone;
  VertexWeights nearest;
  for (int r = 0; r < repeats; ++r)
  {
    const Clock::time_point start = Clock::now();
    job.Run(nearest);
    nearestBest = std::min(nearestBest, Seconds(start, Clock::now()));
  }

  // --- Skinning kernels on the tube with the bone-heat weights, one thread.
  const std::size_t nv = tube.Points.size();
  std::vector<float> points(3 * nv), normals(3 * nv), outP(3 * nv), outN(3 * nv);
  std::vector<std::uint16_t> joints(4 * nv);
  std::vector<float> w4(4 * nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    const Vec3& p = tube.Points[v];
    const double len = std::sqrt(p.y * p.y + p.z * p.z);
    for (int k = 0; k < 3; ++k)
    {
      points[3 * v + static_cast<std::size_t>(k)] = static_cast<float>(p[k]);
    }
    normals[3 * v] = 0;
    normals[3 * v + 1] = static_cast<float>(len > 0 ? p.y / len : 1);
    normals[3 * v + 2] = static_cast<float>(len > 0 ? p.z / len : 0);
    for (int k = 0; k < 4; ++k)
    {
      joints[4 * v + static_cast<std::size_t>(k)] =
        static_cast<std::uint16_t>(weights.Joints[4 * v + static_cast<std::size_t>(k)]);
      w4[4 * v + static_cast<std::size_t>(k)] =
        static_cast<float>(weights.Weights[4 * v + static_cast<std::size_t>(k)]);
    }
  }
  InfluenceSet set = MakeInfluenceSet(joints, w4, 4);
  const VertexStream ps = MakeVertexStream(points, outP, 3);
  const VertexStream ns = MakeVertexStream(normals, outN, 3);
  struct KernelRow
  {
    const char* Name;
    double VerticesPerSecond;
    double PaletteMicroseconds;
  };
  std::vector<KernelRow> rows;
  const int kernelRuns = std::max(5, repeats * 3);
  for (bool scaled : { false, true })
  {
    const std::vector<Mat4> skinning = PoseChain(bones, scaled);
    std::vector<Affine34<double>> palette;
    palette.reserve(skinning.size());
    for (const Mat4& m : skinning)
    {
      palette.push_back(ToAffine34<double>(m));
    }
    SkinningJob lbs;
    lbs.NumberOfVertices = nv;
    lbs.Palette = palette;
    lbs.Influences = Span<const InfluenceSet>(&set, 1);
    lbs.Points = ps;
    lbs.Normals = ns;
    double best = 1e300;
    for (int r = 0; r < kernelRuns; ++r)
    {
      const Clock::time_point start = Clock::now();
      lbs.Run(0, nv);
      best = std::min(best, Seconds(start, Clock::now()));
    }
    rows.push_back({ scaled ? "linear (scaled joints)" : "linear", nv / best, 0.0 });

    std::vector<Vec3> pivots;
    pivots.reserve(static_cast<std::size_t>(bones));
    for (int j = 0; j < bones; ++j)
    {
      pivots.emplace_back(j, 0, 0);
    }
    DualQuaternionPalette dq;
    double buildBest = 1e300;
    for (int r = 0; r < kernelRuns; ++r)
    {
      const Clock::time_point start = Clock::now();
      dq.Build(skinning, pivots);
      buildBest = std::min(buildBest, Seconds(start, Clock::now()));
    }
    DualQuaternionSkinningJob dqs;
    dqs.NumberOfVertices = nv;
    dqs.Palette = &dq;
    dqs.Influences = Span<const InfluenceSet>(&set, 1);
    dqs.Points = ps;
    dqs.Normals = ns;
    best = 1e300;
    for (int r = 0; r < kernelRuns; ++r)
    {
      const Clock::time_point start = Clock::now();
      dqs.Run(0, nv);
      best = std::min(best, Seconds(start, Clock::now()));
    }
    rows.push_back({ scaled ? "dual quaternion (scaled joints)" : "dual quaternion",
      nv / best,
      1e6 * buildBest });
  }

  if (json)
  {
    std::printf(
      "{\"vertices\": %zu, \"triangles\": %zu, \"bones\": %d, \"bone_heat_s\": %.4f, "
      "\"bone_heat_phases_s\": {\"heat_visibility\": %.4f, \"assembly\": %.4f, "
      "\"factorization\": %.4f, \"solves\": %.4f}, \"nearest_bone_s\": %.4f, \"kernels\": [",
      nv,
      tube.Triangles.size() / 3,
      bones,
      heatBest,
      phases[0],
      phases[1],
      phases[2],
      phases[3],
      nearestBest);
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      std::printf("%s{\"name\": \"%s\", \"mvertices_per_s\": %.2f, \"palette_us\": %.2f}",
        i ? ", " : "",
        rows[i].Name,
        rows[i].VerticesPerSecond / 1e6,
        rows[i].PaletteMicroseconds);
    }
    std::printf("]}\n");
    return 0;
  }
  std::printf("skin weights: %zu vertices, %zu triangles, %d bones (best of %d)\n",
    nv,
    tube.Triangles.size() / 3,
    bones,
    repeats);
  std::printf(
    "  bone heat     %8.3f s  (heat + visibility %.3f, assembly %.3f, factorisation %.3f, "
    "%zu solves %.3f)\n",
    heatBest,
    phases[0],
    phases[1],
    phases[2],
    report.Solves,
    phases[3]);
  std::printf("  nearest bone  %8.3f s\n", nearestBest);
  std::printf("skinning kernels, one thread, 4 influences, float points + normals (SkinningJob "
              "picks its LBS kernel; ARMATURE_SKINNING_KERNEL may force one):\n");
  for (const KernelRow& r : rows)
  {
    std::printf("  %-32s %8.1f M vertices/s", r.Name, r.VerticesPerSecond / 1e6);
    if (r.PaletteMicroseconds > 0)
    {
      std::printf("   palette build %.1f us", r.PaletteMicroseconds);
    }
    std::printf("\n");
  }
  return 0;
}
