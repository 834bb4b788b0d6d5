// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// IK benchmark: convergence and speed of the two-bone, CCD and FABRIK solvers on random
// reachable targets.
//
// For each chain length (2, 5, 10, 20, 50 bones) and trial: a chain with random bone
// lengths in [0.5, 1.5], random bone directions and random rest rotations; the target is
// the effector of a random pose of the chain (so it is reachable); the solve starts from the
// rest pose with a tolerance of 1e-3 of the chain length (CCD: at most 200 iterations,
// FABRIK: 50). "CCD-plain" is CCDSolver with AnalyticFinish off (textbook CCD), listed to
// show what the analytic finish and reach mode buy; the goals apply to "CCD". Reported per solver:
// share converged, mean iterations and mean microseconds per solve (setup and write-back included;
// the pose reset between repeats is timed separately and subtracted; per trial the fastest of 3
// timed batches counts, as the machine may be shared).
//
// Exit code 1 when a goal is missed (--ignore-timing: a convergence goal; the smoke test's mode,
// as speed on a shared or sanitized build is not a test result).
// Usage: armature-ik-bench [--quick] [--json] [--ignore-timing] [--trials N] [--seed S]
#include "CCDSolver.h"
#include "FABRIKSolver.h"
#include "InverseKinematics.h"
#include "TwoBoneSolver.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace armature;
using Clock = std::chrono::steady_clock;

struct Problem
{
  std::vector<int> Parents;
  std::vector<int> Order;
  std::vector<Mat4> Rest;
  Vec3 Target;
  double Length = 0.0;
};

Quat RandomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(Quat(n(rng), n(rng), n(rng), n(rng)));
}

Vec3 RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;)
  {
    const Vec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-3)
    {
      return glm::normalize(v);
    }
  }
}

Problem MakeProblem(int bones, std::mt19937& rng)
{
  std::uniform_real_distribution<double> len(0.5, 1.5);
  Problem p;
  for (int j = 0; j <= bones; ++j)
  {
    p.Parents.push_back(j - 1);
    p.Order.push_back(j);
    Mat4 local = glm::mat4_cast(RandomRotation(rng));
    if (j > 0)
    {
      const double l = len(rng);
      p.Length += l;
      local = glm::translate(Mat4(1.0), RandomUnit(rng) * l) * local;
    }
    p.Rest.push_back(local);
  }
  // Reachable target: FK of a random pose.
  Mat4 world(1.0);
  for (int j = 0; j <= bones; ++j)
  {
    const Mat4 posed = j < bones
      ? glm::translate(Mat4(1.0), Vec3(p.Rest[j][3])) * glm::mat4_cast(RandomRotation(rng))
      : p.Rest[j];
    world = world * posed;
  }
  p.Target = Vec3(world[3]);
  return p;
}

struct Row
{
  int Bones;
  const char* Solver;
  int MaxIterations;
  int Trials = 0;
  int Converged = 0;
  double Iterations = 0.0;
  double Microseconds = 0.0;
};

enum Kind
{
  TwoBone,
  CCD,
  CCDPlain, // CCD without the analytic finish and reach mode, for comparison
  FABRIK
};

// Solves one problem from its rest pose; returns the result.
struct Runner
{
  TwoBoneSolver Two;
  CCDSolver Ccd;
  FABRIKSolver Fab;
  IKGoal Goal;

  IKResult Solve(Kind kind, Problem& p, std::vector<Mat4>& pose, int maxIterations)
  {
    IKSkeleton s;
    s.Parents = p.Parents;
    s.Order = p.Order;
    s.PoseLocal = pose;
    s.RestLocal = p.Rest;
    IKSettings settings;
    settings.Tolerance = 1e-3 * p.Length;
    settings.MaxIterations = maxIterations;
    const int effector = static_cast<int>(p.Parents.size()) - 1;
    this->Goal = IKGoal{ effector, 0, p.Target };
    if (kind == TwoBone)
    {
      this->Two.Skeleton = s;
      this->Two.Upper = effector - 2;
      this->Two.Middle = effector - 1;
      this->Two.End = effector;
      this->Two.Target = p.Target;
      this->Two.Settings = settings;
      this->Two.Run();
      return this->Two.Result;
    }
    if (kind == CCD || kind == CCDPlain)
    {
      this->Ccd.AnalyticFinish = kind == CCD;
      this->Ccd.Skeleton = s;
      this->Ccd.Goals = Span<const IKGoal>(&this->Goal, 1);
      this->Ccd.Settings = settings;
      this->Ccd.Run();
      return this->Ccd.Result;
    }
    this->Fab.Skeleton = s;
    this->Fab.Goals = Span<const IKGoal>(&this->Goal, 1);
    this->Fab.Settings = settings;
    this->Fab.Run();
    return this->Fab.Result;
  }
};

double Seconds(Clock::duration d)
{
  return std::chrono::duration<double>(d).count();
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false, json = false, ignoreTiming = false;
  int trials = 2000;
  unsigned seed = 20240601u;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--json"))
    {
      json = true;
    }
    else if (!std::strcmp(argv[i], "--ignore-timing"))
    {
      ignoreTiming = true;
    }
    else if (!std::strcmp(argv[i], "--trials") && i + 1 < argc)
    {
      trials = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
    {
      seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--quick] [--json] [--ignore-timing] [--trials N] [--seed S]\n",
        argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    trials = std::min(trials, 200);
  }
  const int repeats = quick ? 4 : 10; // timed solves per batch

  const int lengths[] = { 2, 5, 10, 20, 50 };
  std::vector<Row> rows;
  Runner runner;
  for (int bones : lengths)
  {
    std::mt19937 rng(seed + static_cast<unsigned>(bones));
    std::vector<Problem> problems;
    problems.reserve(static_cast<std::size_t>(trials));
    for (int t = 0; t < trials; ++t)
    {
      problems.push_back(MakeProblem(bones, rng));
    }
    std::vector<Kind> kinds = { CCD, CCDPlain, FABRIK };
    if (bones == 2)
    {
      kinds.insert(kinds.begin(), TwoBone);
    }
    for (Kind kind : kinds)
    {
      const char* names[] = { "two-bone", "CCD", "CCD-plain", "FABRIK" };
      Row row{ bones, names[kind], kind == TwoBone ? 1 : (kind == FABRIK ? 50 : 200) };
      std::vector<Mat4> pose;
      double solveSeconds = 0.0, resetSeconds = 0.0;
      for (Problem& p : problems)
      {
        pose = p.Rest;
        const IKResult r = runner.Solve(kind, p, pose, row.MaxIterations);
        ++row.Trials;
        row.Converged += r.Reached;
        row.Iterations += r.Iterations;

        // Per trial: the fastest of a few timed batches, so that a preemption by another
        // process (this machine is shared) does not count as solver time.
        double solveBest = 1e300, resetBest = 1e300;
        for (int batch = 0; batch < 3; ++batch)
        {
          const Clock::time_point t0 = Clock::now();
          for (int k = 0; k < repeats; ++k)
          {
            std::copy(p.Rest.begin(), p.Rest.end(), pose.begin());
            runner.Solve(kind, p, pose, row.MaxIterations);
          }
          const Clock::time_point t1 = Clock::now();
          for (int k = 0; k < repeats; ++k)
          {
            std::copy(p.Rest.begin(), p.Rest.end(), pose.begin());
            // Keep the copy from being optimized away.
            asm volatile("" : : "r"(pose.data()) : "memory");
          }
          const Clock::time_point t2 = Clock::now();
          solveBest = std::min(solveBest, Seconds(t1 - t0));
          resetBest = std::min(resetBest, Seconds(t2 - t1));
        }
        solveSeconds += solveBest;
        resetSeconds += resetBest;
      }
      row.Iterations /= row.Trials;
      row.Microseconds =
        std::max(0.0, solveSeconds - resetSeconds) * 1e6 / (double(row.Trials) * repeats);
      rows.push_back(row);
    }
  }

  // Goals of the IK core.
  struct Goal
  {
    std::string What;
    bool Met;
    std::string Measured;
    bool Timed = false; // a speed goal: noise on a shared machine, ignored by --ignore-timing
  };
  std::vector<Goal> goals;
  char buf[256];
  for (const Row& r : rows)
  {
    const double share = double(r.Converged) / r.Trials;
    if (!std::strcmp(r.Solver, "CCD") && r.Bones <= 10)
    {
      std::snprintf(buf, sizeof buf, "%.2f%%", 100.0 * share);
      goals.push_back({ "CCD " + std::to_string(r.Bones) + " bones: >= 99% within 200 iterations",
        share >= 0.99,
        buf });
    }
    if (!std::strcmp(r.Solver, "CCD") && r.Bones == 10)
    {
      std::snprintf(buf, sizeof buf, "%.3f us", r.Microseconds);
      goals.push_back({ "CCD 10 bones: < 10 us per solve", r.Microseconds < 10.0, buf, true });
    }
    if (!std::strcmp(r.Solver, "FABRIK"))
    {
      std::snprintf(buf, sizeof buf, "%.2f%%, mean %.2f iterations", 100.0 * share, r.Iterations);
      goals.push_back(
        { "FABRIK " + std::to_string(r.Bones) + " bones: >= 99% within 50 iterations, mean < 10",
          share >= 0.99 && r.Iterations < 10.0,
          buf });
    }
    if (!std::strcmp(r.Solver, "FABRIK") && r.Bones == 10)
    {
      std::snprintf(buf, sizeof buf, "%.3f us", r.Microseconds);
      goals.push_back({ "FABRIK 10 bones: < 2 us per solve", r.Microseconds < 2.0, buf, true });
    }
  }

  if (json)
  {
    std::printf("{\n  \"trials\": %d,\n  \"timed_solves_per_batch\": %d,\n  \"seed\": %u,\n",
      trials,
      repeats,
      seed);
    std::printf("  \"tolerance_relative_to_chain_length\": 1e-3,\n  \"results\": [\n");
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      const Row& r = rows[i];
      std::printf("    {\"bones\": %d, \"solver\": \"%s\", \"max_iterations\": %d, "
                  "\"converged\": %.6f, \"mean_iterations\": %.4f, \"mean_us\": %.4f}%s\n",
        r.Bones,
        r.Solver,
        r.MaxIterations,
        double(r.Converged) / r.Trials,
        r.Iterations,
        r.Microseconds,
        i + 1 < rows.size() ? "," : "");
    }
    std::printf("  ],\n  \"goals\": [\n");
    for (std::size_t i = 0; i < goals.size(); ++i)
    {
      std::printf("    {\"goal\": \"%s\", \"met\": %s, \"measured\": \"%s\"}%s\n",
        goals[i].What.c_str(),
        goals[i].Met ? "true" : "false",
        goals[i].Measured.c_str(),
        i + 1 < goals.size() ? "," : "");
    }
    std::printf("  ]\n}\n");
  }
  else
  {
    std::printf("IK benchmark: %d random reachable targets per chain length, tolerance 1e-3 of "
                "the chain length, fastest of 3 batches of %d timed solves per target\n\n",
      trials,
      repeats);
    std::printf("%6s  %-9s %9s %11s %10s %10s\n",
      "bones",
      "solver",
      "max iter",
      "converged",
      "mean iter",
      "mean us");
    for (const Row& r : rows)
    {
      std::printf("%6d  %-9s %9d %10.2f%% %10.2f %10.3f\n",
        r.Bones,
        r.Solver,
        r.MaxIterations,
        100.0 * r.Converged / r.Trials,
        r.Iterations,
        r.Microseconds);
    }
    std::printf("\nGoals:\n");
    for (const Goal& g : goals)
    {
      std::printf(
        "  [%s] %s (%s)\n", g.Met ? "met" : "NOT MET", g.What.c_str(), g.Measured.c_str());
    }
  }
  bool all = true;
  for (const Goal& g : goals)
  {
    all = all && (g.Met || (g.Timed && ignoreTiming));
  }
  return all ? 0 : 1;
}
