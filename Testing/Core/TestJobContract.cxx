// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// The job contract (ArmatureJob.h): Validate catches every malformed span before Run reads it,
// the validating Run refuses such jobs without writing, and Run(begin, end) stays in range.
#include "DualQuaternionSkinningJob.h"
#include "LocalToWorldJob.h"
#include "SkinningJob.h"
#include "SkinningPaletteJob.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

using namespace armature;

namespace
{

constexpr float Guard = 12345.0f;

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

// Two vertices on joint 0 of a one-joint identity palette, with normals.
struct Fixture
{
  std::vector<Affine34<double>> Palette = std::vector<Affine34<double>>(1);
  std::vector<std::uint16_t> Joints = { 0, 0, 0, 0, 0, 0, 0, 0 };
  std::vector<float> Weights = { 1, 0, 0, 0, 1, 0, 0, 0 };
  std::vector<float> Points = { 1, 2, 3, 4, 5, 6 };
  std::vector<float> Normals = { 0, 0, 1, 0, 1, 0 };
  std::vector<float> PointsOut = std::vector<float>(6, Guard);
  std::vector<float> NormalsOut = std::vector<float>(6, Guard);
  InfluenceSet Set;
  SkinningJob Job;

  Fixture()
  {
    for (int i = 0; i < 12; ++i)
    {
      this->Palette[0].m[i] = (i == 0 || i == 5 || i == 10) ? 1.0 : 0.0;
    }
    this->Set = MakeInfluenceSet(this->Joints, this->Weights, 4);
    this->Job.NumberOfVertices = 2;
    this->Job.Palette = this->Palette;
    this->Job.Influences = Span<const InfluenceSet>(&this->Set, 1);
    this->Job.Points = MakeVertexStream(this->Points, this->PointsOut, 3);
    this->Job.Normals = MakeVertexStream(this->Normals, this->NormalsOut, 3);
  }

  // Validate's message for the job as it is, after checking that the validating Run agrees
  // with it and that a refused job wrote nothing.
  std::string Error() const
  {
    const std::string error = this->Job.Validate();
    std::size_t zero = 99;
    EXPECT_EQ(this->Job.Run(&zero), error.empty()) << error;
    if (!error.empty())
    {
      EXPECT_EQ(zero, 99u) << "a refused job reports nothing";
      for (float x : this->PointsOut)
      {
        EXPECT_EQ(x, Guard) << "a refused job writes nothing";
      }
    }
    return error;
  }
};

} // namespace

TEST(JobContract, WellFormedJobRuns)
{
  Fixture f;
  EXPECT_EQ(f.Error(), "");
  EXPECT_EQ(f.PointsOut, f.Points);
  EXPECT_EQ(f.NormalsOut, f.Normals);
}

TEST(JobContract, ShortPointsSpan)
{
  Fixture f;
  f.Job.Points.In = ConstBytes(f.Job.Points.In.data(), f.Job.Points.In.size() - 1);
  const std::string e = f.Error();
  EXPECT_TRUE(Contains(e, "input points has 23 bytes but needs 24")) << e;

  Fixture g;
  g.Job.Points.Out = MutableBytes(g.Job.Points.Out.data(), 12); // one vertex of two
  EXPECT_TRUE(Contains(g.Error(), "output points has 12 bytes but needs 24")) << g.Error();

  Fixture h;
  h.Job.NumberOfVertices = 3; // the arrays hold two
  EXPECT_TRUE(Contains(h.Error(), "needs 36")) << h.Error();
}

TEST(JobContract, ShortNormalsSpan)
{
  Fixture f;
  f.Job.Normals.Out = MutableBytes(f.Job.Normals.Out.data(), 20);
  EXPECT_TRUE(Contains(f.Error(), "output normals has 20 bytes")) << f.Error();
}

TEST(JobContract, ShortInfluenceSpan)
{
  Fixture f;
  f.Set.Joints = ConstBytes(f.Set.Joints.data(), 15); // 8 uint16 indices need 16 bytes
  std::string e = f.Error();
  EXPECT_TRUE(Contains(e, "joint indices of influence set 0 has 15 bytes but needs 16")) << e;
  EXPECT_TRUE(Contains(CheckInfluences(f.Job.Influences, 2, 1).Error, "needs 16"))
    << "CheckInfluences must not read past a short array either";

  Fixture g;
  g.Set.Weights = ConstBytes(g.Set.Weights.data(), 16); // one vertex's weights of two
  e = g.Error();
  EXPECT_TRUE(Contains(e, "weights of influence set 0 has 16 bytes but needs 32")) << e;

  // The same checks guard the dual-quaternion job (they are one rule).
  DualQuaternionPalette palette;
  ASSERT_EQ(palette.Build(std::vector<Mat4>(1, Mat4(1.0)), {}), "");
  DualQuaternionSkinningJob dqs;
  dqs.NumberOfVertices = 2;
  dqs.Palette = &palette;
  dqs.Influences = g.Job.Influences;
  dqs.Points = g.Job.Points;
  EXPECT_TRUE(Contains(dqs.Validate(), "needs 32")) << dqs.Validate();
  EXPECT_FALSE(dqs.Run());
  g.Set.Weights = MakeInfluenceSet(g.Joints, g.Weights, 4).Weights;
  EXPECT_EQ(dqs.Validate(), "");
  std::size_t zero = 99;
  EXPECT_TRUE(dqs.Run(&zero));
  EXPECT_EQ(zero, 0u);
  EXPECT_EQ(g.PointsOut, g.Points);
}

TEST(JobContract, ShortPalette)
{
  // The palette jobs: every span one entry per joint.
  std::vector<Mat4> world(3, Mat4(1.0)), inverseBind(3, Mat4(1.0)), skinning(3);
  std::vector<Affine34<double>> palette(2); // one short
  Affine34<double> untouched;
  untouched.m[0] = 7.0;
  palette.assign(2, untouched);
  const SkinningPaletteJob job{ world, inverseBind, skinning, palette };
  EXPECT_TRUE(Contains(job.Validate(), "Palette has 2 entries but needs 3")) << job.Validate();
  EXPECT_FALSE(job.Run());
  EXPECT_EQ(palette[0].m[0], 7.0) << "a refused job writes nothing";

  std::vector<int> parents = { -1, 0, 1 }, order = { 0, 1, 2 };
  std::vector<Mat4> local(3, Mat4(1.0)), shortWorld(2);
  const LocalToWorldJob fk{ parents, order, local, shortWorld };
  EXPECT_TRUE(Contains(fk.Validate(), "World has 2 entries but needs 3")) << fk.Validate();
  EXPECT_FALSE(fk.Run());

  // The skinning job: a palette with no data.
  Fixture f;
  f.Job.Palette = Span<const Affine34<double>>();
  EXPECT_TRUE(Contains(f.Error(), "palette is empty")) << f.Error();
}

TEST(JobContract, WrongComponentCount)
{
  Fixture f;
  f.Job.Points.Components = 2;
  EXPECT_TRUE(Contains(f.Error(), "points must have 3 components")) << f.Error();

  Fixture g;
  g.Job.Tangents = MakeVertexStream(g.Normals, g.NormalsOut, 5);
  g.Job.Normals = VertexStream();
  EXPECT_TRUE(Contains(g.Error(), "tangents must have 3 or 4 components")) << g.Error();

  Fixture h;
  h.Set.Components = 0;
  EXPECT_TRUE(Contains(h.Error(), "influence set 0 has no components")) << h.Error();

  // More components than the arrays hold: a size error, not an overrun.
  Fixture k;
  k.Set.Components = 5;
  EXPECT_TRUE(Contains(k.Error(), "has 16 bytes but needs 20")) << k.Error();
}

TEST(JobContract, NullWithNonZeroCount)
{
  Fixture f;
  f.Job.Points.In = ConstBytes(nullptr, 24);
  EXPECT_TRUE(Contains(f.Error(), "input points is null but has a size of 24 bytes")) << f.Error();

  Fixture g;
  g.Set.Joints = ConstBytes(nullptr, 16);
  EXPECT_TRUE(Contains(g.Error(), "joint indices of influence set 0 is null")) << g.Error();

  Fixture h;
  h.Job.Palette = Span<const Affine34<double>>(nullptr, 3);
  EXPECT_TRUE(Contains(h.Error(), "palette is null but has 3 joints")) << h.Error();

  Fixture k;
  k.Job.Influences = Span<const InfluenceSet>(nullptr, 2);
  EXPECT_TRUE(Contains(k.Error(), "influence sets are null")) << k.Error();

  // An optional stream given a size without data is an error, not "absent".
  Fixture n;
  n.Job.Normals.In = ConstBytes(nullptr, 24);
  EXPECT_TRUE(Contains(n.Error(), "input normals is null")) << n.Error();

  std::vector<int> order = { 0 };
  std::vector<Mat4> local(1), world(1);
  const LocalToWorldJob fk{ Span<const int>(nullptr, 1), order, local, world };
  EXPECT_TRUE(Contains(fk.Validate(), "Parents is null")) << fk.Validate();
  EXPECT_FALSE(fk.Run());
}

TEST(JobContract, IndexArraysOutOfRange)
{
  std::vector<int> parents = { -1, 0 }, order = { 0, 2 };
  std::vector<Mat4> local(2, Mat4(1.0)), world(2);
  LocalToWorldJob fk{ parents, order, local, world };
  EXPECT_TRUE(Contains(fk.Validate(), "Order[1] = 2 is not a joint index")) << fk.Validate();
  EXPECT_FALSE(fk.Run());
  order = { 0, 1 };
  parents = { -1, 5 };
  EXPECT_TRUE(Contains(fk.Validate(), "Parents[1] = 5")) << fk.Validate();
  parents = { -1, 0 };
  EXPECT_EQ(fk.Validate(), "");
  EXPECT_TRUE(fk.Run());
}

TEST(JobContract, RangeIsClampedToTheVertexCount)
{
  // A range past #V skins only #V vertices: the outputs past the spans stay untouched.
  Fixture f;
  f.PointsOut.assign(9, Guard); // room for a third vertex that the job does not have
  f.Job.Points.Out = AsWritableBytes(Span<float>(f.PointsOut));
  ASSERT_EQ(f.Job.Validate(), "");
  EXPECT_EQ(f.Job.Run(0, 1000), 0u);
  EXPECT_EQ(f.Job.Run(5, 1000), 0u);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(f.PointsOut[i], f.Points[i]);
  }
  for (int i = 6; i < 9; ++i)
  {
    EXPECT_EQ(f.PointsOut[i], Guard);
  }
}

TEST(JobContract, RawBytesFromValueCounts)
{
  const std::uint16_t joints[8] = {};
  const ConstBytes b = RawBytes(joints, 8, ScalarType::UInt16);
  EXPECT_EQ(b.size(), 16u);
  EXPECT_EQ(static_cast<const void*>(b.data()), static_cast<const void*>(joints));
  EXPECT_EQ(ScalarTypeOf<std::int8_t>(), ScalarType::Int8);
  EXPECT_EQ(ScalarTypeOf<std::uint32_t>(), ScalarType::UInt32);
  EXPECT_EQ(ScalarTypeOf<double>(), ScalarType::Float64);
  EXPECT_EQ(ScalarSize(ScalarType::Int64), 8u);
}
