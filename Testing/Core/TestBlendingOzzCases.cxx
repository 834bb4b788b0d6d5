// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// BlendingJob on the behaviours that ozz-animation documents for its own BlendingJob, case by
// case, so that a user moving from ozz knows where the two agree and where they differ.
//
// Sources (documented behaviour, read, not code taken):
//  - ozz-animation samples "blend", "partial_blend" and "additive"
//    (guillaumeblanc.github.io/ozz-animation/samples/...): normalised weighted average of the
//    layers, per-joint weights multiplied by the layer weight, the bind pose as the fall-back
//    where the accumulated weight is below a threshold, additive layers applied after the
//    normal pass with their own weights and per-joint weights.
//  - include/ozz/animation/runtime/blending_job.h (the documentation of Layer::weight,
//    Layer::joint_weights and threshold).
//  - the test cases of test/animation/runtime/blending_job_tests.cc, whose scenarios are
//    restated below in Armature's terms: Empty, Weight, JointWeights, Normalize, Threshold,
//    AdditiveWeight, AdditiveJointWeight.
//
// Every expected value is a closed form computed here, not a number copied from ozz.
//
// Where Armature differs, on purpose (each checked below):
//  - a negative layer weight or a mask value outside [0, 1] is an error (ozz clamps negative
//    weights to 0, allows per-joint weights above 1 and subtracts additive layers with negative
//    weights);
//  - below the threshold a joint takes the rest pose outright (ozz mixes the bind pose in with
//    the weight missing to the threshold, so the two agree at 0 and at or above the threshold);
//  - additive layers are relative to the layer's own rest pose (ozz expects deltas built
//    beforehand against a reference pose, e.g. by its AdditiveAnimationBuilder from the first
//    frame): with the rest pose as the reference the results are the same.
#include "BlendingJob.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace armature;

namespace
{

constexpr double Tol = 1e-12;

JointTransform Make(const Vec3& t, const Quat& r = Quat(1, 0, 0, 0), const Vec3& s = Vec3(1.0))
{
  JointTransform x;
  x.Translation = t;
  x.Rotation = r;
  x.Scale = s;
  return x;
}

Quat AxisAngle(double angle, const Vec3& axis)
{
  const Vec3 a = axis / std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), s * a.x, s * a.y, s * a.z);
}

// Rotations are equal up to sign (q and -q are the same rotation).
void ExpectSameRotation(const Quat& a, const Quat& b)
{
  const double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  EXPECT_NEAR(std::abs(dot), 1.0, Tol) << "rotations differ";
}

void ExpectVec(const Vec3& a, const Vec3& b)
{
  EXPECT_NEAR(a.x, b.x, Tol);
  EXPECT_NEAR(a.y, b.y, Tol);
  EXPECT_NEAR(a.z, b.z, Tol);
}

void ExpectTransform(const JointTransform& a, const JointTransform& b)
{
  ExpectVec(a.Translation, b.Translation);
  ExpectSameRotation(a.Rotation, b.Rotation);
  ExpectVec(a.Scale, b.Scale);
}

// Runs a blend of the given layers over `rest`.
std::vector<JointTransform> Blend(const std::vector<BlendLayer>& layers,
  const std::vector<JointTransform>& rest,
  double threshold = 1e-6)
{
  std::vector<JointTransform> out(rest.size());
  BlendingJob job;
  job.Layers = { layers.data(), layers.size() };
  job.Rest = { rest.data(), rest.size() };
  job.Threshold = threshold;
  job.Output = { out.data(), out.size() };
  EXPECT_EQ(job.Validate(), "");
  EXPECT_TRUE(job.Run());
  return out;
}

BlendLayer Layer(const std::vector<JointTransform>& pose,
  double weight,
  const std::vector<double>* mask = nullptr,
  bool additive = false,
  const std::vector<JointTransform>* rest = nullptr)
{
  BlendLayer l;
  l.Pose = { pose.data(), pose.size() };
  l.Weight = weight;
  if (mask)
  {
    l.Mask = { mask->data(), mask->size() };
  }
  l.Additive = additive;
  if (rest)
  {
    l.Rest = { rest->data(), rest->size() };
  }
  return l;
}

const std::vector<JointTransform> Rest2 = {
  Make({ 10, 14, 18 }, AxisAngle(0.3, { 0, 0, 1 }), { 1, 2, 3 }),
  Make({ 20, 28, 36 }, AxisAngle(-0.2, { 1, 0, 0 }), { 2, 4, 6 })
};

} // namespace

// ozz "Empty": no layer with weight gives the bind pose. Armature: a joint whose accumulated
// weight is 0 keeps the rest pose, every component of it.
TEST(BlendingOzzCases, ZeroWeightGivesRestPose)
{
  const std::vector<JointTransform> pose = { Make({ 1, 2, 3 }), Make({ 4, 5, 6 }) };
  const auto out = Blend({ Layer(pose, 0.0) }, Rest2);
  ExpectTransform(out[0], Rest2[0]);
  ExpectTransform(out[1], Rest2[1]);
}

// ozz "Weight": layers T and -T; weights (0, 1) give -T, (1, 1e-27) give T, (.5, .5) give 0;
// scales come from the layers, not the bind pose.
TEST(BlendingOzzCases, LayerWeights)
{
  const std::vector<JointTransform> a = { Make({ 1, 5, 9 }), Make({ 13, 17, 21 }) };
  std::vector<JointTransform> b = a;
  for (auto& x : b)
  {
    x.Translation = -x.Translation;
  }
  auto out = Blend({ Layer(a, 0.0), Layer(b, 1.0) }, Rest2);
  ExpectVec(out[0].Translation, b[0].Translation);
  ExpectVec(out[1].Translation, b[1].Translation);
  ExpectVec(out[0].Scale, Vec3(1.0));

  out = Blend({ Layer(a, 1.0), Layer(b, 1e-27) }, Rest2);
  ExpectVec(out[0].Translation, a[0].Translation);
  ExpectVec(out[1].Translation, a[1].Translation);

  out = Blend({ Layer(a, 0.5), Layer(b, 0.5) }, Rest2);
  ExpectVec(out[0].Translation, Vec3(0.0));
  ExpectVec(out[1].Translation, Vec3(0.0));
  ExpectVec(out[1].Scale, Vec3(1.0));
}

// ozz "JointWeights": per-joint weights times the layer weight; a joint that no layer
// weighs takes the bind pose, a joint that one layer weighs takes that layer.
TEST(BlendingOzzCases, PerJointWeights)
{
  const std::vector<JointTransform> a = {
    Make({ 1, 2, 3 }), Make({ 4, 5, 6 }), Make({ 7, 8, 9 }), Make({ 1, 1, 1 })
  };
  std::vector<JointTransform> b = a;
  for (auto& x : b)
  {
    x.Translation = -2.0 * x.Translation;
  }
  const std::vector<double> maskA = { 1, 1, 0, 0 };
  const std::vector<double> maskB = { 1, 0, 1, 0 };
  const std::vector<JointTransform> rest = { Rest2[0], Rest2[1], Rest2[0], Rest2[1] };
  const auto out = Blend({ Layer(a, 0.5, &maskA), Layer(b, 0.5, &maskB) }, rest);
  ExpectVec(out[0].Translation, 0.5 * (a[0].Translation + b[0].Translation));
  ExpectVec(out[1].Translation, a[1].Translation);
  ExpectVec(out[2].Translation, b[2].Translation);
  ExpectTransform(out[3], rest[3]);
}

// ozz "Normalize": weights are normalised, so (.2, .3) and (2, 3) blend alike; the result's
// rotation is a unit quaternion; opposite-sign copies of one rotation blend to that rotation.
TEST(BlendingOzzCases, WeightsAreNormalised)
{
  const Quat q0 = AxisAngle(1.2, { 1, 2, 0.5 });
  const Quat q1 = AxisAngle(-0.7, { 0, 1, 1 });
  const std::vector<JointTransform> a = { Make({ 2, 6, 10 }, q0), Make({ 1, 0, 0 }, q0) };
  const std::vector<JointTransform> b = { Make({ 3, 7, 11 }, q1), Make({ 0, 1, 0 }, -q0) };
  const auto small = Blend({ Layer(a, 0.2), Layer(b, 0.3) }, Rest2);
  const auto large = Blend({ Layer(a, 2.0), Layer(b, 3.0) }, Rest2);
  for (std::size_t j = 0; j < 2; ++j)
  {
    ExpectTransform(small[j], large[j]);
    const Quat& r = small[j].Rotation;
    EXPECT_NEAR(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z, 1.0, Tol);
  }
  ExpectVec(small[0].Translation, Vec3(2.6, 6.6, 10.6));
  // Closed form of the normalised sum in q0's hemisphere (q0 . q1 > 0 here, checked).
  ASSERT_GT(q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z, 0.0);
  Quat sum(0.4 * q0.w + 0.6 * q1.w,
    0.4 * q0.x + 0.6 * q1.x,
    0.4 * q0.y + 0.6 * q1.y,
    0.4 * q0.z + 0.6 * q1.z);
  const double n = std::sqrt(sum.w * sum.w + sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
  ExpectSameRotation(small[0].Rotation, Quat(sum.w / n, sum.x / n, sum.y / n, sum.z / n));
  ExpectSameRotation(small[1].Rotation, q0);
}

// ozz "Threshold": an accumulated weight far below the threshold gives the bind pose, one at
// or above it a normalised blend. (Between 0 and the threshold ozz mixes in the bind pose with
// the missing weight; Armature keeps the rest pose: documented above.)
TEST(BlendingOzzCases, Threshold)
{
  const std::vector<JointTransform> a = { Make({ 2, 6, 10 }), Make({ 2, 6, 10 }) };
  const std::vector<JointTransform> b = { Make({ 3, 7, 11 }), Make({ 3, 7, 11 }) };
  auto out = Blend({ Layer(a, 1e-27), Layer(b, 0.0) }, Rest2, 0.1);
  ExpectTransform(out[0], Rest2[0]);
  out = Blend({ Layer(a, 0.05), Layer(b, 0.075) }, Rest2, 0.1);
  ExpectVec(out[0].Translation, Vec3(2.6, 6.6, 10.6));
  ExpectVec(out[0].Scale, Vec3(1.0));
}

// ozz "AdditiveWeight": an additive layer with weight 0 changes nothing, with .5 adds half its
// translation, half its rotation (nlerp from identity) and scales by 1 + .5 (s - 1), with 1 the
// whole delta; a second layer carrying the inverse delta cancels the first.
TEST(BlendingOzzCases, AdditiveWeight)
{
  const Quat q = AxisAngle(M_PI / 2, { 1, 0, 0 });
  const std::vector<JointTransform> base = { Make(
    { 5, -1, 2 }, AxisAngle(0.4, { 0, 1, 0 }), { 2, 2, 2 }) };
  const std::vector<JointTransform> identity = { Make({ 0, 0, 0 }) };
  const std::vector<JointTransform> delta = { Make({ 0, 4, 8 }, q, { 12, 16, 20 }) };
  const std::vector<JointTransform> inverse = { Make(
    { 0, -4, -8 }, glm::conjugate(q), { 1.0 / 12, 1.0 / 16, 1.0 / 20 }) };
  const std::vector<JointTransform>& rest = base;

  auto out = Blend({ Layer(base, 1.0), Layer(delta, 0.0, nullptr, true, &identity) }, rest);
  ExpectTransform(out[0], base[0]);

  out = Blend({ Layer(base, 1.0), Layer(delta, 0.5, nullptr, true, &identity) }, rest);
  ExpectVec(out[0].Translation, base[0].Translation + Vec3(0, 2, 4));
  // nlerp(identity, q, .5) for a quarter turn about x is the eighth turn about x.
  ExpectSameRotation(out[0].Rotation, base[0].Rotation * AxisAngle(M_PI / 4, { 1, 0, 0 }));
  ExpectVec(out[0].Scale, base[0].Scale * Vec3(6.5, 8.5, 10.5));

  out = Blend({ Layer(base, 1.0), Layer(delta, 1.0, nullptr, true, &identity) }, rest);
  ExpectVec(out[0].Translation, base[0].Translation + delta[0].Translation);
  ExpectSameRotation(out[0].Rotation, base[0].Rotation * q);
  ExpectVec(out[0].Scale, base[0].Scale * delta[0].Scale);

  out = Blend({ Layer(base, 1.0),
                Layer(delta, 1.0, nullptr, true, &identity),
                Layer(inverse, 1.0, nullptr, true, &identity) },
    rest);
  ExpectTransform(out[0], base[0]);
}

// The additive delta relative to the layer's own rest pose equals ozz's precomputed delta
// (translation difference, rest^-1 * rotation, scale ratio) applied from the identity.
TEST(BlendingOzzCases, AdditiveRelativeToRestIsThePrecomputedDelta)
{
  const std::vector<JointTransform> base = { Make({ 1, 2, 3 }, AxisAngle(0.9, { 1, 1, 0 })) };
  const std::vector<JointTransform> layerRest = { Make(
    { 0.5, 0, 1 }, AxisAngle(0.3, { 0, 0, 1 }), { 2, 1, 4 }) };
  const std::vector<JointTransform> layerPose = { Make(
    { 1.5, -2, 4 }, AxisAngle(1.1, { 0, 1, 1 }), { 3, 2, 2 }) };
  const std::vector<JointTransform> identity = { Make({ 0, 0, 0 }) };
  const std::vector<JointTransform> precomputed = { Make(
    layerPose[0].Translation - layerRest[0].Translation,
    glm::inverse(layerRest[0].Rotation) * layerPose[0].Rotation,
    layerPose[0].Scale / layerRest[0].Scale) };
  for (double w : { 0.25, 0.6, 1.0 })
  {
    const auto viaRest =
      Blend({ Layer(base, 1.0), Layer(layerPose, w, nullptr, true, &layerRest) }, base);
    const auto viaDelta =
      Blend({ Layer(base, 1.0), Layer(precomputed, w, nullptr, true, &identity) }, base);
    ExpectTransform(viaRest[0], viaDelta[0]);
  }
}

// ozz "AdditiveJointWeight": per-joint weights scale the additive delta joint by joint
// (here 1, .5 and 0 with a layer weight of .5).
TEST(BlendingOzzCases, AdditivePerJointWeights)
{
  const Quat q = AxisAngle(M_PI / 2, { 0, 0, 1 });
  const std::vector<JointTransform> base(3, Make({ 0, 0, 0 }));
  const std::vector<JointTransform> identity(3, Make({ 0, 0, 0 }));
  const std::vector<JointTransform> delta(3, Make({ 4, 0, 8 }, q, { 9, 5, 3 }));
  const std::vector<double> mask = { 1.0, 0.5, 0.0 };
  const auto out = Blend({ Layer(base, 1.0), Layer(delta, 0.5, &mask, true, &identity) }, base);
  const double a[3] = { 0.5, 0.25, 0.0 };
  for (int j = 0; j < 3; ++j)
  {
    ExpectVec(out[j].Translation, a[j] * delta[j].Translation);
    ExpectVec(out[j].Scale, Vec3(1.0) + a[j] * (delta[j].Scale - Vec3(1.0)));
    // nlerp(identity, q, a) for a rotation about z: the angle atan2(a sin, (1 - a) + a cos).
    const double angle =
      2.0 * std::atan2(a[j] * std::sin(M_PI / 4), (1.0 - a[j]) + a[j] * std::cos(M_PI / 4));
    ExpectSameRotation(out[j].Rotation, AxisAngle(angle, { 0, 0, 1 }));
  }
}

// Where Armature refuses what ozz accepts: negative layer weights (ozz: treated as 0 for
// normal layers, a subtraction for additive ones) and mask values above 1 or below 0.
TEST(BlendingOzzCases, RefusesWhatOzzClamps)
{
  const std::vector<JointTransform> pose = { Make({ 1, 2, 3 }), Make({ 4, 5, 6 }) };
  std::vector<JointTransform> out(2);
  for (double weight : { -0.07, -1.0 })
  {
    const std::vector<BlendLayer> layers = { Layer(pose, weight) };
    BlendingJob job;
    job.Layers = { layers.data(), layers.size() };
    job.Rest = { Rest2.data(), Rest2.size() };
    job.Output = { out.data(), out.size() };
    EXPECT_NE(job.Validate().find("weight"), std::string::npos) << job.Validate();
    EXPECT_FALSE(job.Run());
  }
  for (const std::vector<double>& mask :
    { std::vector<double>{ 1.0, 2.0 }, std::vector<double>{ -1.0, 0.5 } })
  {
    const std::vector<BlendLayer> layers = { Layer(pose, 1.0, &mask) };
    BlendingJob job;
    job.Layers = { layers.data(), layers.size() };
    job.Rest = { Rest2.data(), Rest2.size() };
    job.Output = { out.data(), out.size() };
    EXPECT_NE(job.Validate().find("mask"), std::string::npos) << job.Validate();
    EXPECT_FALSE(job.Run());
  }
}
