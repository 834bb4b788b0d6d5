// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// A synthetic character of any size for the GPU skinning tests and benchmark: a "tentacle", a
// chain of J joints along +x (joint k at x = k * JointLength) wrapped in an open tube whose
// vertices are weighted to the joints around them (2 to 8 influences, in JOINTS_0/WEIGHTS_0 and
// JOINTS_1/WEIGHTS_1 as the data contract lays them out), with a static curl pose or a wave clip.
#ifndef ArmatureSyntheticCharacter_h
#define ArmatureSyntheticCharacter_h

#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace armature
{
namespace example
{

struct TentacleShape
{
  int Joints = 200;
  double JointLength = 1.0;
  double Radius = 0.6;
  int RingsPerJoint = 4;
  int Sides = 16;
  int Influences = 4; ///< per vertex, 2 to 8
};

inline std::string TentacleJointName(int k)
{
  return "joint" + std::to_string(k);
}

/// The chain, rest pose along +x.
inline vtkSmartPointer<vtkSkeletonBuilder> MakeTentacleSkeleton(const TentacleShape& shape)
{
  auto builder = vtkSmartPointer<vtkSkeletonBuilder>::New();
  for (int k = 0; k < shape.Joints; ++k)
  {
    const std::string parent = k > 0 ? TentacleJointName(k - 1) : std::string();
    builder->AddJoint(TentacleJointName(k).c_str(),
      k > 0 ? parent.c_str() : nullptr,
      k > 0 ? shape.JointLength : 0.0,
      0,
      0);
  }
  return builder;
}

/// A static pose: every joint turns by curlZ degrees about z and curlY about y (a helix when
/// both are set); with stretchEvery > 0, every stretchEvery-th joint is also scaled by
/// (1, stretch, stretch) across the chain and its child undoes the scale before turning, so
/// only that joint's skinning matrix is non-rigid (a bulge) and the scale does not compound.
inline void PoseTentacle(vtkSkeletonBuilder* builder,
  const TentacleShape& shape,
  double curlZ,
  double curlY,
  int stretchEvery = 0,
  double stretch = 1.0)
{
  for (int k = 1; k < shape.Joints; ++k)
  {
    double rz[3][3], ry[3][3], r[3][3];
    const double az = vtkMath::RadiansFromDegrees(curlZ);
    const double ay = vtkMath::RadiansFromDegrees(curlY);
    const double cz = std::cos(az), sz = std::sin(az), cy = std::cos(ay), sy = std::sin(ay);
    const double z[3][3] = { { cz, -sz, 0 }, { sz, cz, 0 }, { 0, 0, 1 } };
    const double y[3][3] = { { cy, 0, sy }, { 0, 1, 0 }, { -sy, 0, cy } };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        rz[i][j] = z[i][j];
        ry[i][j] = y[i][j];
      }
    }
    vtkMath::Multiply3x3(rz, ry, r);
    const bool stretched = stretchEvery > 0 && k % stretchEvery == 0;
    const bool unstretched = stretchEvery > 0 && k > 1 && (k - 1) % stretchEvery == 0;
    const double s = stretched ? stretch : 1.0;         // R * diag(1, s, s)
    const double u = unstretched ? 1.0 / stretch : 1.0; // diag(1, u, u) * R
    double m[16] = { 0 };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m[4 * i + j] = (i == 0 ? 1.0 : u) * r[i][j] * (j == 0 ? 1.0 : s);
      }
    }
    m[3] = shape.JointLength;
    m[15] = 1.0;
    builder->SetJointPoseLocal(TentacleJointName(k).c_str(), m);
  }
}

/// A wave travelling along the chain: joint k turns about z by amplitude * sin(2 pi (t / period
/// - k / wavelength)) degrees, keys every period / 8 over one period (LINEAR).
inline vtkSmartPointer<vtkKeyframeAnimation> MakeTentacleWave(vtkAlgorithmOutput* skeleton,
  const TentacleShape& shape,
  double amplitude = 6.0,
  double period = 2.0,
  double wavelength = 50)
{
  auto clip = vtkSmartPointer<vtkKeyframeAnimation>::New();
  clip->SetInputConnection(skeleton);
  clip->SetClipName("wave");
  for (int k = 1; k < shape.Joints; ++k)
  {
    for (int key = 0; key <= 8; ++key)
    {
      const double t = period * key / 8.0;
      const double a = amplitude * std::sin(2.0 * vtkMath::Pi() * (t / period - k / wavelength));
      clip->AddRotationKey(TentacleJointName(k).c_str(), t, a, 0, 0, 1);
    }
  }
  return clip;
}

/// The tube in bind pose: RingsPerJoint rings per joint, Sides vertices per ring, analytic
/// normals ("Normals", active), triangles; each vertex weighted to the Influences joints whose
/// bone centres are nearest along x, by a tent kernel, normalised.
inline vtkSmartPointer<vtkPolyData> MakeTentacleMesh(const TentacleShape& shape)
{
  const int rings = shape.Joints * shape.RingsPerJoint + 1;
  const int sides = shape.Sides;
  const vtkIdType n = static_cast<vtkIdType>(rings) * sides;
  const int influences = std::max(2, std::min(8, shape.Influences));
  const int first = std::min(4, influences);
  const int second = influences - first;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedShortArray> joints0, joints1;
  vtkNew<vtkFloatArray> weights0, weights1;
  joints0->SetName("JOINTS_0");
  weights0->SetName("WEIGHTS_0");
  joints0->SetNumberOfComponents(first);
  weights0->SetNumberOfComponents(first);
  joints0->SetNumberOfTuples(n);
  weights0->SetNumberOfTuples(n);
  if (second > 0)
  {
    joints1->SetName("JOINTS_1");
    weights1->SetName("WEIGHTS_1");
    joints1->SetNumberOfComponents(second);
    weights1->SetNumberOfComponents(second);
    joints1->SetNumberOfTuples(n);
    weights1->SetNumberOfTuples(n);
  }
  const double length = shape.Joints * shape.JointLength;
  std::vector<int> js(influences);
  std::vector<double> ws(influences);
  for (int r = 0; r < rings; ++r)
  {
    const double x = length * r / (rings - 1);
    // Bone k spans [k, k + 1) joint lengths; the nearest bone centres around u.
    const double u = x / shape.JointLength;
    const int start = static_cast<int>(std::floor(u - 0.5)) - (influences / 2 - 1);
    double sum = 0.0;
    for (int i = 0; i < influences; ++i)
    {
      const int k = start + i;
      js[i] = std::max(0, std::min(shape.Joints - 1, k));
      ws[i] = std::max(0.0, 1.0 - std::abs(u - (k + 0.5)) / (0.5 * influences));
      sum += ws[i];
    }
    for (int i = 0; i < influences; ++i)
    {
      ws[i] /= sum;
    }
    for (int s = 0; s < sides; ++s)
    {
      const double a = 2.0 * vtkMath::Pi() * s / sides;
      const vtkIdType id = static_cast<vtkIdType>(r) * sides + s;
      points->SetPoint(id, x, shape.Radius * std::cos(a), shape.Radius * std::sin(a));
      normals->SetTuple3(id, 0, std::cos(a), std::sin(a));
      for (int i = 0; i < first; ++i)
      {
        joints0->SetTypedComponent(id, i, static_cast<unsigned short>(js[i]));
        weights0->SetTypedComponent(id, i, static_cast<float>(ws[i]));
      }
      for (int i = 0; i < second; ++i)
      {
        joints1->SetTypedComponent(id, i, static_cast<unsigned short>(js[first + i]));
        weights1->SetTypedComponent(id, i, static_cast<float>(ws[first + i]));
      }
    }
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(
    2 * static_cast<vtkIdType>(rings - 1) * sides, 6 * static_cast<vtkIdType>(rings - 1) * sides);
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const vtkIdType a = static_cast<vtkIdType>(r) * sides + s;
      const vtkIdType b = static_cast<vtkIdType>(r) * sides + (s + 1) % sides;
      const vtkIdType c = a + sides, d = b + sides;
      const vtkIdType t0[3] = { a, b, d };
      const vtkIdType t1[3] = { a, d, c };
      triangles->InsertNextCell(3, t0);
      triangles->InsertNextCell(3, t1);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->AddArray(joints0);
  mesh->GetPointData()->AddArray(weights0);
  if (second > 0)
  {
    mesh->GetPointData()->AddArray(joints1);
    mesh->GetPointData()->AddArray(weights1);
  }
  return mesh;
}

} // namespace example
} // namespace armature

#endif
