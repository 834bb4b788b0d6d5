// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// IK filters per time step: an animated target (port 1) driving the sample arm and a skinned
// glTF character's arm over time.
//  1. A point source publishing its own TIME_STEPS drives a static arm: the IK output
//     publishes those steps, re-executes for each, and puts the hand on the point of that time.
//  2. An animated arm (vtkKeyframeAnimation) and a target with other time steps: the output
//     publishes the sorted union, and the pose and the target of one time step are solved
//     together (the effector's own animated rotation is the clip's at that time).
//  3. RiggedFigure.gltf walking (its clip) with the left hand reaching a target that circles
//     the shoulder of the same time step: vtkGLTFCharacterReader (port 1) -> IK -> skinning.
//     At every time step the hand lands on the target, the hand-shoulder offset is the one of
//     that time (both ports at the same time), and the skinned mesh matches linear blend
//     skinning recomputed here from the IK output's PoseLocal and InverseBind.
//  4. The IK output carries no clips (they no longer describe its pose), so
//     vtkGLTFCharacterWriter bakes the solved pose by default: read back, the written file
//     puts every joint where the IK output put it at each time step.
#include "vtkCCDInverseKinematics.h"
#include "vtkFABRIKInverseKinematics.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFCharacterWriter.h"
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkinningFilter.h"
#include "vtkTwoBoneInverseKinematics.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkCompositeDataIterator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef ARMATURE_TEST_DATA_DIR
#error "ARMATURE_TEST_DATA_DIR must name the Testing/Data folder"
#endif

using namespace armature_test;

namespace
{
constexpr double Pi = 3.14159265358979323846;
using V3 = std::array<double, 3>;
using SDDP = vtkStreamingDemandDrivenPipeline;

double Dist(const V3& a, const V3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// A source of one point moving on a circle of radius 5 about the origin in the xy plane,
/// a quarter turn per time unit from (5, 0, 0); it publishes the given time steps.
class MovingPoint : public vtkPolyDataAlgorithm
{
public:
  static MovingPoint* New();
  vtkTypeMacro(MovingPoint, vtkPolyDataAlgorithm);
  std::vector<double> Steps;
  int Executions = 0;
  static V3 At(double t) { return { 5 * std::cos(t * Pi / 2), 5 * std::sin(t * Pi / 2), 0.5 }; }

protected:
  MovingPoint() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    info->Set(SDDP::TIME_STEPS(), this->Steps.data(), static_cast<int>(this->Steps.size()));
    const double range[2] = { this->Steps.front(), this->Steps.back() };
    info->Set(SDDP::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t =
      info->Has(SDDP::UPDATE_TIME_STEP()) ? info->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;
    vtkPolyData* output = vtkPolyData::GetData(out);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const V3 p = At(t);
    points->InsertNextPoint(p.data());
    output->SetPoints(points);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    ++this->Executions;
    return 1;
  }
};
vtkStandardNewMacro(MovingPoint);

/// One point: the shoulder of the input skeleton (joint Joint's PoseWorld origin) plus an
/// offset that turns with time (Offset(t)). Time comes from its input.
class ShoulderTarget : public vtkPolyDataAlgorithm
{
public:
  static ShoulderTarget* New();
  vtkTypeMacro(ShoulderTarget, vtkPolyDataAlgorithm);
  int Joint = 0;
  double Radius = 1.0;
  V3 U{ 1, 0, 0 }, W{ 0, 1, 0 };
  V3 Offset(double t) const
  {
    const double a = 2 * Pi * t / 1.25;
    const double c = std::cos(a), s = 0.5 * std::sin(a);
    return { this->Radius * (c * U[0] + s * W[0]),
      this->Radius * (c * U[1] + s * W[1]),
      this->Radius * (c * U[2] + s * W[2]) };
  }

protected:
  int RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) override
  {
    vtkPolyData* skeleton = vtkPolyData::GetData(in[0]);
    vtkInformation* info = out->GetInformationObject(0);
    const double t =
      info->Has(SDDP::UPDATE_TIME_STEP()) ? info->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;
    double m[16];
    skeleton->GetPointData()->GetArray("PoseWorld")->GetTuple(this->Joint, m);
    const V3 o = this->Offset(t);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(m[3] + o[0], m[7] + o[1], m[11] + o[2]);
    vtkPolyData* output = vtkPolyData::GetData(out);
    output->SetPoints(points);
    return 1;
  }
};
vtkStandardNewMacro(ShoulderTarget);

std::vector<double> TimeSteps(vtkAlgorithm* a)
{
  vtkInformation* info = a->GetOutputInformation(0);
  std::vector<double> steps;
  if (info->Has(SDDP::TIME_STEPS()))
  {
    const double* s = info->Get(SDDP::TIME_STEPS());
    steps.assign(s, s + info->Length(SDDP::TIME_STEPS()));
  }
  return steps;
}

std::vector<M16> Matrices(vtkPolyData* s, const char* name)
{
  std::vector<M16> out;
  vtkDataArray* a = s->GetPointData()->GetArray(name);
  for (vtkIdType j = 0; a && j < a->GetNumberOfTuples(); ++j)
  {
    M16 m;
    a->GetTuple(j, m.data());
    out.push_back(m);
  }
  return out;
}

std::vector<int> Parents(vtkPolyData* s)
{
  std::vector<int> p;
  vtkDataArray* a = s->GetPointData()->GetArray("JointParent");
  for (vtkIdType j = 0; j < a->GetNumberOfTuples(); ++j)
  {
    p.push_back(static_cast<int>(a->GetComponent(j, 0)));
  }
  return p;
}

int Find(vtkPolyData* s, const std::string& name)
{
  auto* names = vtkStringArray::SafeDownCast(s->GetPointData()->GetAbstractArray("JointName"));
  for (vtkIdType j = 0; j < names->GetNumberOfValues(); ++j)
  {
    if (names->GetValue(j) == name)
    {
      return static_cast<int>(j);
    }
  }
  return -1;
}

/// Joint positions by the reference FK of the skeleton's PoseLocal.
std::vector<V3> Positions(vtkPolyData* s)
{
  const std::vector<M16> w = World(Parents(s), Matrices(s, "PoseLocal"));
  std::vector<V3> p;
  for (const M16& m : w)
  {
    p.push_back({ m[3], m[7], m[11] });
  }
  return p;
}

int TestStaticArmMovingTarget()
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  vtkNew<MovingPoint> target;
  target->Steps = { 0, 0.5, 1, 1.5, 2 };
  for (int kind = 0; kind < 3; ++kind)
  {
    vtkSmartPointer<vtkInverseKinematicsBase> ik;
    if (kind == 0)
    {
      auto ccd = vtkSmartPointer<vtkCCDInverseKinematics>::New();
      ccd->SetEffector("hand");
      ik = ccd;
    }
    else if (kind == 1)
    {
      auto fabrik = vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
      fabrik->SetEffector("hand");
      ik = fabrik;
    }
    else
    {
      auto twoBone = vtkSmartPointer<vtkTwoBoneInverseKinematics>::New();
      twoBone->SetEndJoint("hand");
      ik = twoBone;
    }
    vtkNew<ErrorObserver> errors;
    errors->Observe(ik);
    ik->SetInputConnection(arm->GetOutputPort());
    ik->SetTargetConnection(target->GetOutputPort());
    ik->SetTolerance(1e-6);
    ik->UpdateInformation();
    ARMATURE_CHECK(TimeSteps(ik) == target->Steps);
    // Steps and times between them (the source samples any time).
    for (double t : { 0.0, 0.5, 0.8, 1.5, 2.0, 0.25 })
    {
      const int before = target->Executions;
      ARMATURE_CHECK(ik->UpdateTimeStep(t));
      ARMATURE_CHECK(errors->Errors.empty());
      ARMATURE_CHECK(target->Executions == before + 1);
      vtkPolyData* out = ik->GetOutput();
      ARMATURE_CHECK(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == t);
      ARMATURE_CHECK(Dist(Positions(out)[2], MovingPoint::At(t)) <= 1e-6);
      ARMATURE_CHECK(ik->GetReached());
    }
    // The same time again: nothing re-executes.
    const int before = target->Executions;
    ik->UpdateTimeStep(0.25);
    ARMATURE_CHECK(target->Executions == before);
  }
  return EXIT_SUCCESS;
}

int TestAnimatedArmUnionOfTimes()
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);
  arm->AddJoint("finger", "hand", 1, 0, 0);
  vtkNew<vtkKeyframeAnimation> clip;
  clip->SetInputConnection(arm->GetOutputPort());
  const double times[] = { 0.0, 1.0, 2.0 };
  const double wrist[] = { 0, 60, -30 };
  for (int k = 0; k < 3; ++k)
  {
    clip->AddRotationKey("hand", times[k], wrist[k], 0, 0, 1);
    clip->AddRotationKey("forearm", times[k], 30 * k, 0, 0, 1);
  }
  vtkNew<MovingPoint> target;
  target->Steps = { 0.25, 0.75, 2.0 };
  vtkNew<vtkFABRIKInverseKinematics> ik;
  vtkNew<ErrorObserver> errors;
  errors->Observe(ik.Get());
  ik->SetInputConnection(clip->GetOutputPort());
  ik->SetTargetConnection(target->GetOutputPort());
  ik->SetEffector("hand");
  ik->SetRoot("upper_arm");
  ik->SetTolerance(1e-6);
  ik->UpdateInformation();
  const std::vector<double> expected = { 0.0, 0.25, 0.75, 1.0, 2.0 };
  ARMATURE_CHECK(TimeSteps(ik) == expected);
  double range[2];
  ik->GetOutputInformation(0)->Get(SDDP::TIME_RANGE(), range);
  ARMATURE_CHECK(range[0] == 0.0 && range[1] == 2.0);
  for (double t : expected)
  {
    ARMATURE_CHECK(ik->UpdateTimeStep(t));
    ARMATURE_CHECK(errors->Errors.empty());
    vtkPolyData* out = ik->GetOutput();
    ARMATURE_CHECK(Dist(Positions(out)[2], MovingPoint::At(t)) <= 1e-6);
    // The hand's own rotation is the clip's at t (port 0 was requested at t too).
    clip->UpdateTimeStep(t);
    const std::vector<M16> clipPose = Matrices(clip->GetOutput(), "PoseLocal");
    const std::vector<M16> ikPose = Matrices(out, "PoseLocal");
    ARMATURE_CHECK(ikPose[2] == clipPose[2] && ikPose[3] == clipPose[3]);
  }
  return EXIT_SUCCESS;
}

/// Linear blend skinning of one block recomputed from the IK output skeleton: reference FK of
/// PoseLocal times the InverseBind array. Max distance to the skinned block.
double SkinningError(vtkPolyData* bind, vtkPolyData* skinned, vtkPolyData* skeleton)
{
  const std::vector<M16> world = World(Parents(skeleton), Matrices(skeleton, "PoseLocal"));
  const std::vector<M16> inverseBind = Matrices(skeleton, "InverseBind");
  std::vector<M16> skinning(world.size());
  for (std::size_t j = 0; j < world.size(); ++j)
  {
    skinning[j] = Multiply(world[j], inverseBind[j]);
  }
  vtkDataArray* ja = bind->GetPointData()->GetArray("JOINTS_0");
  vtkDataArray* wa = bind->GetPointData()->GetArray("WEIGHTS_0");
  double worst = 0;
  for (vtkIdType v = 0; v < bind->GetNumberOfPoints(); ++v)
  {
    int joints[4];
    double weights[4];
    for (int k = 0; k < 4; ++k)
    {
      joints[k] = static_cast<int>(ja->GetComponent(v, k));
      weights[k] = wa->GetComponent(v, k);
    }
    double p[3], q[3];
    bind->GetPoint(v, p);
    skinned->GetPoint(v, q);
    const std::array<double, 3> r = SkinPoint(skinning, p, joints, weights, 4);
    worst = std::max(worst, Dist({ q[0], q[1], q[2] }, r));
  }
  return worst;
}

int TestGLTFCharacterArm(const std::string& dir)
{
  const std::string file = std::string(ARMATURE_TEST_DATA_DIR) + "/RiggedFigure.gltf";
  vtkNew<vtkGLTFCharacterReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<ErrorObserver> errors;
  errors->Observe(reader.Get());
  reader->Update(1);
  ARMATURE_CHECK(errors->Errors.empty());
  vtkPolyData* rest = reader->GetSkeletonOutput();
  const int upper = Find(rest, "arm_joint_L_1");
  const int middle = Find(rest, "arm_joint_L_2");
  const int hand = Find(rest, "arm_joint_L_3");
  ARMATURE_CHECK(upper >= 0 && middle >= 0 && hand >= 0);
  const std::vector<V3> p0 = Positions(rest);
  const double reach = Dist(p0[middle], p0[upper]) + Dist(p0[hand], p0[middle]);

  // The target circles 0.75 of the arm's reach around the shoulder, in the plane of the
  // bind-pose arm and the figure's up axis.
  vtkNew<ShoulderTarget> target;
  target->SetInputConnection(reader->GetOutputPort(1));
  target->Joint = upper;
  target->Radius = 0.75 * reach;
  const V3 arm{
    p0[hand][0] - p0[upper][0], p0[hand][1] - p0[upper][1], p0[hand][2] - p0[upper][2]
  };
  const double l = Dist(p0[hand], p0[upper]);
  target->U = { arm[0] / l, arm[1] / l, arm[2] / l };
  // Glue a perpendicular: the component of +z (the file's up, under its Z_UP node) off the arm.
  const double dz = target->U[2];
  V3 w{ -dz * target->U[0], -dz * target->U[1], 1 - dz * target->U[2] };
  const double wl = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  target->W = { w[0] / wl, w[1] / wl, w[2] / wl };

  for (int kind = 0; kind < 3; ++kind)
  {
    vtkSmartPointer<vtkInverseKinematicsBase> ik;
    if (kind == 0)
    {
      auto fabrik = vtkSmartPointer<vtkFABRIKInverseKinematics>::New();
      fabrik->SetEffector("arm_joint_L_3");
      fabrik->SetRoot("arm_joint_L_1");
      ik = fabrik;
    }
    else if (kind == 1)
    {
      auto ccd = vtkSmartPointer<vtkCCDInverseKinematics>::New();
      ccd->SetEffector("arm_joint_L_3");
      ccd->SetChainLength(2);
      ik = ccd;
    }
    else
    {
      auto twoBone = vtkSmartPointer<vtkTwoBoneInverseKinematics>::New();
      twoBone->SetEndJoint("arm_joint_L_3");
      ik = twoBone;
    }
    errors->Observe(ik);
    ik->SetInputConnection(reader->GetOutputPort(1));
    ik->SetTargetConnection(target->GetOutputPort());
    ik->SetTolerance(1e-5 * reach);
    vtkNew<vtkSkinningFilter> skinning;
    errors->Observe(skinning.Get());
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(ik->GetOutputPort());
    skinning->UpdateInformation();
    // The clip's time steps pass through IK to the skinning filter.
    vtkInformation* readerInfo = reader->GetOutputInformation(1);
    const double* rs = readerInfo->Get(SDDP::TIME_STEPS());
    const std::vector<double> readerSteps(rs, rs + readerInfo->Length(SDDP::TIME_STEPS()));
    ARMATURE_CHECK(TimeSteps(skinning) == readerSteps);

    std::vector<V3> previousHand;
    for (int k = 0; k <= 10; ++k)
    {
      const double t = 1.25 * k / 10;
      ARMATURE_CHECK(skinning->UpdateTimeStep(t));
      ARMATURE_CHECK(errors->Errors.empty());
      vtkPolyData* skeleton = ik->GetOutput();
      const std::vector<V3> p = Positions(skeleton);
      // The hand on the target, which is the shoulder of the same time plus Offset(t).
      const V3 o = target->Offset(t);
      const V3 expected{ p[upper][0] + o[0], p[upper][1] + o[1], p[upper][2] + o[2] };
      if (!(Dist(p[hand], expected) <= 1e-5 * reach) || !ik->GetReached())
      {
        std::cerr << ik->GetClassName() << " at t = " << t << ": hand " << Dist(p[hand], expected)
                  << " from the target\n";
        return EXIT_FAILURE;
      }
      // The walk moves the shoulder: the clip really is played (the pose differs from bind).
      if (k == 5)
      {
        ARMATURE_CHECK(Dist(p[upper], p0[upper]) > 1e-3 * reach || Dist(p[hand], p0[hand]) > 1e-3);
      }
      auto* mesh = vtkMultiBlockDataSet::SafeDownCast(skinning->GetOutputDataObject(0));
      auto* bind = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
      ARMATURE_CHECK(mesh && bind && mesh->GetNumberOfBlocks() == bind->GetNumberOfBlocks());
      for (unsigned int b = 0; b < bind->GetNumberOfBlocks(); ++b)
      {
        auto* bb = vtkPolyData::SafeDownCast(bind->GetBlock(b));
        auto* mb = vtkPolyData::SafeDownCast(mesh->GetBlock(b));
        ARMATURE_CHECK(bb && mb && bb->GetNumberOfPoints() == mb->GetNumberOfPoints());
        const double e = SkinningError(bb, mb, skeleton);
        if (!(e <= 1e-5 * reach))
        {
          std::cerr << "skinned mesh " << e << " off the reference at t = " << t << "\n";
          return EXIT_FAILURE;
        }
      }
    }

    // 4. No clips downstream of IK; the default writer bakes the solved pose at the input's
    // time steps, which the written file reproduces at those times.
    ARMATURE_CHECK(ik->GetOutput()->GetFieldData()->GetAbstractArray("ClipNames") == nullptr);
    const std::string out = dir + "/ik-baked-" + std::to_string(kind) + ".glb";
    vtkNew<vtkGLTFCharacterWriter> writer;
    errors->Observe(writer.Get());
    writer->SetInputConnection(ik->GetOutputPort());
    writer->SetFileName(out.c_str());
    ARMATURE_CHECK(writer->Write() == 1);
    ARMATURE_CHECK(errors->Errors.empty());
    vtkNew<vtkGLTFCharacterReader> back;
    back->SetFileName(out.c_str());
    back->UpdateInformation();
    ARMATURE_CHECK(back->GetNumberOfClips() == 1);
    for (std::size_t k = 0; k < readerSteps.size(); k += 7)
    {
      const double t = readerSteps[k];
      ik->UpdateTimeStep(t);
      const std::vector<V3> solved = Positions(ik->GetOutput());
      back->UpdateTimeStep(t);
      const std::vector<V3> written = Positions(back->GetSkeletonOutput());
      ARMATURE_CHECK(written.size() == solved.size());
      for (std::size_t j = 0; j < solved.size(); ++j)
      {
        if (!(Dist(written[j], solved[j]) <= 1e-5 * reach))
        {
          std::cerr << ik->GetClassName() << " baked: joint " << j << " at t = " << t << " is "
                    << Dist(written[j], solved[j]) << " off the solved pose\n";
          return EXIT_FAILURE;
        }
      }
    }
  }
  return EXIT_SUCCESS;
}

} // namespace

int TestInverseKinematicsAnimatedTarget(int argc, char* argv[])
{
  const std::string temp = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string dir = temp;
  int failed = 0;
  if (TestStaticArmMovingTarget() != EXIT_SUCCESS)
  {
    std::cerr << "FAILED: StaticArmMovingTarget\n";
    ++failed;
  }
  if (TestAnimatedArmUnionOfTimes() != EXIT_SUCCESS)
  {
    std::cerr << "FAILED: AnimatedArmUnionOfTimes\n";
    ++failed;
  }
  if (TestGLTFCharacterArm(dir) != EXIT_SUCCESS)
  {
    std::cerr << "FAILED: GLTFCharacterArm\n";
    ++failed;
  }
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
