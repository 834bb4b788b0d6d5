// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// BlendingJob against an independent reference of the blending semantics (written with plain
// arrays, its own quaternion algebra), closed forms, and its validation.
#include "BlendingJob.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace armature;

namespace
{

// Reference quaternions: {x, y, z, w}.
using Q = std::array<double, 4>;
using V = std::array<double, 3>;

struct RefTransform
{
  V T;
  Q R;
  V S;
};

Q Mul(const Q& a, const Q& b)
{
  return { a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2] };
}

Q Normalized(const Q& q)
{
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return { q[0] / n, q[1] / n, q[2] / n, q[3] / n };
}

struct RefLayer
{
  std::vector<RefTransform> Pose, Rest;
  std::vector<double> Mask;
  double Weight;
  bool Additive;
};

// The semantics of issue 17, written from the text.
std::vector<RefTransform> ReferenceBlend(const std::vector<RefLayer>& layers,
  const std::vector<RefTransform>& rest)
{
  std::vector<RefTransform> out(rest.size());
  for (std::size_t j = 0; j < rest.size(); ++j)
  {
    auto alpha = [&](const RefLayer& l) { return l.Weight * (l.Mask.empty() ? 1.0 : l.Mask[j]); };
    double total = 0.0;
    for (const RefLayer& l : layers)
    {
      total += l.Additive ? 0.0 : alpha(l);
    }
    RefTransform r = rest[j];
    if (total >= 1e-6)
    {
      const Q* first = nullptr;
      V t{ 0, 0, 0 }, s{ 0, 0, 0 };
      Q q{ 0, 0, 0, 0 };
      for (const RefLayer& l : layers)
      {
        const double a = alpha(l);
        if (l.Additive || !(a > 0.0))
        {
          continue;
        }
        const RefTransform& p = l.Pose[j];
        if (!first)
        {
          first = &p.R;
        }
        double dot = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          dot += p.R[k] * (*first)[k];
        }
        const double sign = dot < 0.0 ? -1.0 : 1.0;
        for (int k = 0; k < 3; ++k)
        {
          t[k] += a * p.T[k];
          s[k] += a * p.S[k];
        }
        for (int k = 0; k < 4; ++k)
        {
          q[k] += sign * a * p.R[k];
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        r.T[k] = t[k] / total;
        r.S[k] = s[k] / total;
      }
      r.R = Normalized(q);
    }
    for (const RefLayer& l : layers)
    {
      const double a = alpha(l);
      if (!l.Additive || !(a > 0.0))
      {
        continue;
      }
      const RefTransform& p = l.Pose[j];
      const RefTransform& b = l.Rest[j];
      const Q inv{ -b.R[0], -b.R[1], -b.R[2], b.R[3] };
      Q d = Mul(inv, p.R);
      if (d[3] < 0.0)
      {
        d = { -d[0], -d[1], -d[2], -d[3] };
      }
      const Q identity{ 0, 0, 0, 1 };
      Q m;
      for (int k = 0; k < 4; ++k)
      {
        m[k] = (1.0 - a) * identity[k] + a * d[k];
      }
      r.R = Mul(r.R, Normalized(m));
      for (int k = 0; k < 3; ++k)
      {
        r.T[k] += a * (p.T[k] - b.T[k]);
        r.S[k] *= 1.0 + a * (p.S[k] / b.S[k] - 1.0);
      }
    }
    out[j] = r;
  }
  return out;
}

RefTransform RandomTransform(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> scale(0.5, 2.0);
  RefTransform t;
  t.T = { 3 * u(rng), 3 * u(rng), 3 * u(rng) };
  t.R = Normalized({ u(rng), u(rng), u(rng), u(rng) });
  t.S = { scale(rng), scale(rng), scale(rng) };
  return t;
}

JointTransform ToJob(const RefTransform& t)
{
  JointTransform j;
  j.Translation = Vec3(t.T[0], t.T[1], t.T[2]);
  j.Rotation = Quat(t.R[3], t.R[0], t.R[1], t.R[2]);
  j.Scale = Vec3(t.S[0], t.S[1], t.S[2]);
  return j;
}

void ExpectSame(const JointTransform& got, const RefTransform& want, double tol)
{
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(got.Translation[k], want.T[k], tol);
    EXPECT_NEAR(got.Scale[k], want.S[k], tol);
  }
  // q and -q are the same rotation.
  const double g[4] = { got.Rotation.x, got.Rotation.y, got.Rotation.z, got.Rotation.w };
  double same = 0.0, opposite = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    same = std::max(same, std::abs(g[k] - want.R[k]));
    opposite = std::max(opposite, std::abs(g[k] + want.R[k]));
  }
  EXPECT_LE(std::min(same, opposite), tol);
}

// The job's views over a reference setup.
struct JobSetup
{
  std::vector<std::vector<JointTransform>> Poses, Rests;
  std::vector<BlendLayer> Layers;
  std::vector<JointTransform> Rest, Output;

  JobSetup(const std::vector<RefLayer>& layers, const std::vector<RefTransform>& rest)
  {
    for (const RefLayer& l : layers)
    {
      Poses.emplace_back();
      Rests.emplace_back();
      for (const RefTransform& t : l.Pose)
      {
        Poses.back().push_back(ToJob(t));
      }
      for (const RefTransform& t : l.Rest)
      {
        Rests.back().push_back(ToJob(t));
      }
    }
    for (std::size_t i = 0; i < layers.size(); ++i)
    {
      BlendLayer b;
      b.Pose = Poses[i];
      b.Rest = Rests[i];
      b.Mask = layers[i].Mask;
      b.Weight = layers[i].Weight;
      b.Additive = layers[i].Additive;
      Layers.push_back(b);
    }
    for (const RefTransform& t : rest)
    {
      Rest.push_back(ToJob(t));
    }
    Output.resize(rest.size());
  }
  BlendingJob Job()
  {
    BlendingJob job;
    job.Layers = Layers;
    job.Rest = Rest;
    job.Output = Output;
    return job;
  }
};

} // namespace

TEST(Blend, RandomForestsAgainstReference)
{
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int round = 0; round < 300; ++round)
  {
    const std::size_t joints = 1 + rng() % 60;
    const std::size_t count = 1 + rng() % 5;
    std::vector<RefTransform> rest(joints);
    for (auto& t : rest)
    {
      t = RandomTransform(rng);
    }
    std::vector<RefLayer> layers(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      RefLayer& l = layers[i];
      l.Additive = i > 0 && u(rng) < 0.3;
      // Zero weights, weights above 1, and fractional ones all occur.
      const double pick = u(rng);
      l.Weight = pick < 0.15 ? 0.0 : (pick < 0.3 ? 1.0 + u(rng) : u(rng));
      for (std::size_t j = 0; j < joints; ++j)
      {
        l.Pose.push_back(RandomTransform(rng));
        if (l.Additive)
        {
          l.Rest.push_back(RandomTransform(rng));
        }
      }
      if (u(rng) < 0.5)
      {
        for (std::size_t j = 0; j < joints; ++j)
        {
          const double m = u(rng);
          l.Mask.push_back(m < 0.2 ? 0.0 : (m > 0.8 ? 1.0 : m));
        }
      }
    }
    const auto want = ReferenceBlend(layers, rest);
    JobSetup setup(layers, rest);
    BlendingJob job = setup.Job();
    ASSERT_EQ(job.Validate(), "");
    ASSERT_TRUE(job.Run());
    for (std::size_t j = 0; j < joints; ++j)
    {
      ExpectSame(setup.Output[j], want[j], 1e-12);
    }
  }
}

TEST(Blend, ClosedForms)
{
  // Two layers rotating 0 and 90 degrees about z, half each: 45 degrees (nlerp of two
  // rotations of equal weight is their exact midpoint); translations and scales average.
  const double h = std::sqrt(0.5);
  std::vector<JointTransform> a(1), b(1), rest(1), out(1);
  a[0].Translation = Vec3(2, 0, 0);
  b[0].Translation = Vec3(0, 4, 0);
  b[0].Rotation = Quat(h, 0, 0, h);
  b[0].Scale = Vec3(3, 1, 1);
  std::vector<BlendLayer> layers(2);
  layers[0].Pose = a;
  layers[0].Weight = 0.25;
  layers[1].Pose = b;
  layers[1].Weight = 0.25;
  BlendingJob job;
  job.Layers = layers;
  job.Rest = rest;
  job.Output = out;
  ASSERT_TRUE(job.Run());
  const double angle = 2.0 * std::atan2(out[0].Rotation.z, out[0].Rotation.w);
  EXPECT_NEAR(angle, M_PI / 4, 1e-15);
  EXPECT_NEAR(out[0].Translation.x, 1.0, 1e-15);
  EXPECT_NEAR(out[0].Translation.y, 2.0, 1e-15);
  EXPECT_NEAR(out[0].Scale.x, 2.0, 1e-15);

  // The same rotation given as -q blends as q (hemisphere alignment), not towards identity.
  b[0].Rotation = Quat(-h, 0, 0, -h);
  a[0].Rotation = Quat(h, 0, 0, h);
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(std::abs(out[0].Rotation.z), h, 1e-15);
  EXPECT_NEAR(std::abs(out[0].Rotation.w), h, 1e-15);

  // No weight: the rest pose.
  rest[0].Translation = Vec3(7, 8, 9);
  layers[0].Weight = 0.0;
  layers[1].Weight = 5e-7;
  ASSERT_TRUE(job.Run());
  EXPECT_EQ(out[0].Translation, Vec3(7, 8, 9));

  // An additive layer at weight 1 applies its whole delta from its own rest pose; at weight 0
  // nothing; a layer equal to its rest pose changes nothing at any weight.
  layers[0].Weight = 1.0;
  a[0] = JointTransform();
  a[0].Translation = Vec3(1, 1, 1);
  std::vector<JointTransform> addPose(1), addRest(1);
  addRest[0].Translation = Vec3(0, 0, 1);
  addRest[0].Scale = Vec3(2, 2, 2);
  addPose[0].Translation = Vec3(0, 3, 1);
  addPose[0].Rotation = Quat(h, h, 0, 0); // 90 degrees about x
  addPose[0].Scale = Vec3(4, 2, 1);
  layers[1].Pose = addPose;
  layers[1].Rest = addRest;
  layers[1].Additive = true;
  layers[1].Weight = 1.0;
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(out[0].Translation.y, 4.0, 1e-15);
  EXPECT_NEAR(out[0].Rotation.x, h, 1e-15);
  EXPECT_NEAR(out[0].Scale.x, 2.0, 1e-15);
  EXPECT_NEAR(out[0].Scale.z, 0.5, 1e-15);
  layers[1].Weight = 0.0;
  ASSERT_TRUE(job.Run());
  EXPECT_EQ(out[0].Translation, Vec3(1, 1, 1));
  layers[1].Pose = addRest;
  layers[1].Weight = 0.7;
  ASSERT_TRUE(job.Run());
  EXPECT_NEAR(out[0].Translation.x, 1.0, 1e-15);
  EXPECT_NEAR(out[0].Rotation.w, 1.0, 1e-15);
  EXPECT_NEAR(out[0].Scale.y, 1.0, 1e-15);
}

TEST(Blend, MasksSelectJoints)
{
  // Layer 1 masked to joint 1 only: joint 0 is layer 0's, joint 1 is the even mix.
  std::vector<JointTransform> a(2), b(2), rest(2), out(2);
  b[0].Translation = Vec3(10, 0, 0);
  b[1].Translation = Vec3(10, 0, 0);
  const std::vector<double> mask{ 0.0, 1.0 };
  std::vector<BlendLayer> layers(2);
  layers[0].Pose = a;
  layers[1].Pose = b;
  layers[1].Mask = mask;
  BlendingJob job;
  job.Layers = layers;
  job.Rest = rest;
  job.Output = out;
  ASSERT_TRUE(job.Run());
  EXPECT_EQ(out[0].Translation.x, 0.0);
  EXPECT_EQ(out[1].Translation.x, 5.0);
}

TEST(Blend, ValidationErrors)
{
  std::vector<JointTransform> pose(3), rest(3), out(3), shortPose(2);
  out[0].Translation = Vec3(42, 0, 0);
  std::vector<BlendLayer> layers(1);
  layers[0].Pose = pose;
  BlendingJob job;
  job.Layers = layers;
  job.Rest = rest;
  job.Output = out;
  EXPECT_EQ(job.Validate(), "");

  auto expectError = [&](const std::string& part)
  {
    job.Layers = layers;
    const std::string error = job.Validate();
    EXPECT_NE(error.find(part), std::string::npos) << error;
    EXPECT_FALSE(job.Run());
    EXPECT_EQ(out[0].Translation.x, 42.0) << "a failed Run writes nothing";
  };
  layers[0].Weight = -0.5;
  expectError("layer 0 has the weight -0.5");
  layers[0].Weight = std::nan("");
  expectError("weights must be finite and non-negative");
  layers[0].Weight = 1.0;
  const std::vector<double> badMask{ 0.0, 1.5, 1.0 };
  layers[0].Mask = badMask;
  expectError("layer 0's mask value of joint 1 is 1.5");
  const std::vector<double> shortMask{ 1.0 };
  layers[0].Mask = shortMask;
  expectError("layer 0's mask has 1 values for 3 joints");
  layers[0].Mask = {};
  layers[0].Pose = shortPose;
  expectError("layer 0 has 2 joints, the blend has 3");
  layers[0].Pose = pose;
  layers[0].Additive = true;
  expectError("layer 0 is additive but its rest pose has 0 joints");
  layers[0].Additive = false;

  // A non-finite joint is not a job error (its source validates values): it stays in its own
  // output, every other joint is blended as usual.
  pose[1].Translation.y = std::nan("");
  pose[2].Translation.x = 3.0;
  job.Layers = layers;
  ASSERT_TRUE(job.Run());
  EXPECT_TRUE(std::isnan(out[1].Translation.y));
  EXPECT_EQ(out[0].Translation, Vec3(0.0));
  EXPECT_EQ(out[2].Translation, Vec3(3, 0, 0));
}
