// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkKeyframeAnimation: published time, exact sampling between keys, STEP / CUBICSPLINE,
// clamping, and a clip that survives a .vtp round trip through vtkSkeletonReader.
#include "vtkKeyframeAnimation.h"
#include "vtkSkeletonBuilder.h"
#include "vtkSkeletonReader.h"

#include "../../../Testing/Common/ArmatureTestUtilities.h"

#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdlib>
#include <string>

using namespace armature_test;

namespace
{
// The hand joint of the sample arm with the elbow at `deg` degrees about z.
void HandAt(double deg, double p[3])
{
  const double a = deg * M_PI / 180;
  p[0] = 4 + 3 * std::cos(a);
  p[1] = 3 * std::sin(a);
  p[2] = 0;
}
} // namespace

int TestKeyframeAnimation(int argc, char* argv[])
{
  vtkNew<vtkSkeletonBuilder> arm;
  arm->AddJoint("upper_arm", nullptr, 0, 0, 0);
  arm->AddJoint("forearm", "upper_arm", 4, 0, 0);
  arm->AddJoint("hand", "forearm", 3, 0, 0);

  vtkNew<vtkKeyframeAnimation> anim;
  anim->SetInputConnection(arm->GetOutputPort());
  anim->SetClipName("wave");
  ARMATURE_CHECK(anim->AddRotationKey("forearm", 0.0, 0, 0, 0, 1));
  ARMATURE_CHECK(anim->AddRotationKey("forearm", 1.0, 90, 0, 0, 1));
  ARMATURE_CHECK(anim->AddRotationKey("forearm", 3.0, 170, 0, 0, 1));
  // A STEP translation channel on the upper arm.
  const int step =
    anim->AddChannel("upper_arm", vtkKeyframeAnimation::TRANSLATION, vtkKeyframeAnimation::STEP);
  const double t0[3] = { 0, 0, 0 }, t1[3] = { 0, 0, 5 };
  ARMATURE_CHECK(anim->AddKey(step, 0.0, t0));
  ARMATURE_CHECK(anim->AddKey(step, 2.0, t1));

  anim->UpdateInformation();
  vtkInformation* info = anim->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  // The union of the channels' key times {0, 1, 3} and {0, 2}.
  ARMATURE_CHECK(info->Length(SDDP::TIME_STEPS()) == 4);
  const double* steps = info->Get(SDDP::TIME_STEPS());
  ARMATURE_CHECK(steps[0] == 0 && steps[1] == 1 && steps[2] == 2 && steps[3] == 3);
  double range[2];
  info->Get(SDDP::TIME_RANGE(), range);
  ARMATURE_CHECK(range[0] == 0 && range[1] == 3);

  struct Sample
  {
    double Time, Degrees, Z;
  };
  // Between keys the slerp angle is linear in time; the STEP channel holds its key.
  const Sample samples[] = { { 0.25, 22.5, 0 },
    { 0.5, 45, 0 },
    { 1.0, 90, 0 },
    { 2.0, 130, 5 },
    { 2.5, 150, 5 },
    { 3.0, 170, 5 },
    { -1.0, 0, 0 },
    { 10.0, 170, 5 } };
  for (const Sample& s : samples)
  {
    ARMATURE_CHECK(anim->UpdateTimeStep(s.Time));
    vtkPolyData* out = anim->GetOutput();
    double p[3], e[3];
    out->GetPoint(2, p);
    HandAt(s.Degrees, e);
    ARMATURE_CHECK_NEAR(p[0], e[0], 1e-12);
    ARMATURE_CHECK_NEAR(p[1], e[1], 1e-12);
    ARMATURE_CHECK_NEAR(p[2], s.Z, 0);
    ARMATURE_CHECK(out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == s.Time);
  }

  // CUBICSPLINE: translation of the hand along y with tangents (glTF Hermite).
  vtkNew<vtkKeyframeAnimation> cubic;
  cubic->SetInputConnection(arm->GetOutputPort());
  const int c =
    cubic->AddChannel("hand", vtkKeyframeAnimation::TRANSLATION, vtkKeyframeAnimation::CUBICSPLINE);
  const double in0[3] = { 0, 0, 0 }, v0[3] = { 3, 0, 0 }, out0[3] = { 0, 2, 0 };
  const double in1[3] = { 0, -1, 0 }, v1[3] = { 3, 1, 0 }, out1[3] = { 0, 0, 0 };
  ARMATURE_CHECK(cubic->AddCubicKey(c, 1.0, in0, v0, out0));
  ARMATURE_CHECK(cubic->AddCubicKey(c, 3.0, in1, v1, out1));
  for (double t : { 1.0, 1.7, 2.0, 2.9 })
  {
    ARMATURE_CHECK(cubic->UpdateTimeStep(t));
    double p[3];
    cubic->GetOutput()->GetPoint(2, p);
    const double s = (t - 1) / 2, dt = 2;
    const double y = (2 * s * s * s - 3 * s * s + 1) * 0 + (s * s * s - 2 * s * s + s) * dt * 2 +
      (-2 * s * s * s + 3 * s * s) * 1 + (s * s * s - s * s) * dt * -1;
    ARMATURE_CHECK_NEAR(p[0], 7.0, 1e-14);
    ARMATURE_CHECK_NEAR(p[1], y, 1e-14);
  }

  // Round trip: save the animated skeleton, read it back, it plays the same.
  const std::string tempDir = armature_test::TestTemporaryDirectory(argc, argv);
  const std::string file = std::string(tempDir) + "/TestKeyframeAnimation.vtp";
  anim->UpdateTimeStep(0.5);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(anim->GetOutputPort());
  writer->SetFileName(file.c_str());
  ARMATURE_CHECK(writer->Write() == 1);

  vtkNew<vtkSkeletonReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  ARMATURE_CHECK(reader->GetNumberOfClips() == 1);
  ARMATURE_CHECK(std::string(reader->GetClipName(0)) == "wave");
  vtkInformation* rinfo = reader->GetOutputInformation(0);
  ARMATURE_CHECK(rinfo->Length(SDDP::TIME_STEPS()) == info->Length(SDDP::TIME_STEPS()));
  for (const Sample& s : samples)
  {
    ARMATURE_CHECK(reader->UpdateTimeStep(s.Time));
    ARMATURE_CHECK(anim->UpdateTimeStep(s.Time));
    ARMATURE_CHECK(
      reader->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == s.Time);
    for (vtkIdType j = 0; j < 3; ++j)
    {
      double a[3], b[3];
      reader->GetOutput()->GetPoint(j, a);
      anim->GetOutput()->GetPoint(j, b);
      for (int k = 0; k < 3; ++k)
      {
        ARMATURE_CHECK_NEAR(a[k], b[k], 0);
      }
    }
  }

  // A vtkKeyframeAnimation with no channels plays the clip stored in its input when the source
  // publishes the clip's time (vtkSkeletonReader does), at every requested time.
  vtkNew<vtkKeyframeAnimation> replay;
  replay->SetInputConnection(reader->GetOutputPort());
  for (const Sample& s : samples)
  {
    ARMATURE_CHECK(replay->UpdateTimeStep(s.Time));
    double p[3], e[3];
    replay->GetOutput()->GetPoint(2, p);
    HandAt(s.Degrees, e);
    ARMATURE_CHECK_NEAR(p[0], e[0], 1e-12);
    ARMATURE_CHECK_NEAR(p[2], s.Z, 0);
  }
  // Behind a plain XML reader: it publishes the file's TimeValue (0.5) as its only time step,
  // which is enough for the pipeline to re-run the clip at each requested time.
  vtkNew<vtkKeyframeAnimation> replayPlain;
  vtkNew<vtkXMLPolyDataReader> plain;
  plain->SetFileName(file.c_str());
  replayPlain->SetInputConnection(plain->GetOutputPort());
  for (const Sample& s : samples)
  {
    ARMATURE_CHECK(replayPlain->UpdateTimeStep(s.Time));
    double p[3], e[3];
    replayPlain->GetOutput()->GetPoint(2, p);
    HandAt(s.Degrees, e);
    ARMATURE_CHECK_NEAR(p[0], e[0], 1e-12);
  }
  // A source without any time information cannot drive the clip: the filter says so.
  vtkNew<vtkPolyData> untimed;
  untimed->DeepCopy(plain->GetOutput());
  vtkNew<vtkKeyframeAnimation> stale;
  vtkNew<ErrorObserver> warnings;
  warnings->Observe(stale);
  stale->SetInputData(untimed);
  ARMATURE_CHECK(stale->UpdateTimeStep(2.5));
  ARMATURE_CHECK(warnings->Warnings.find("publishes no TIME_RANGE") != std::string::npos);

  // Errors: a channel for a joint the skeleton lacks.
  vtkNew<ErrorObserver> errors;
  vtkNew<vtkKeyframeAnimation> bad;
  errors->Observe(bad);
  bad->SetInputConnection(arm->GetOutputPort());
  bad->AddTranslationKey("tail", 0, 0, 0, 0);
  bad->Update();
  ARMATURE_CHECK(errors->HasError("joint 'tail'"));
  errors->Clear();
  ARMATURE_CHECK(bad->AddChannel("hand", 7, 1) == -1);
  ARMATURE_CHECK(errors->HasError("AddChannel"));
  return EXIT_SUCCESS;
}
