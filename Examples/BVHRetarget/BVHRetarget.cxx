// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// armature-bvh-retarget: a BVH take (CMU skeleton) drives a glTF character's skeleton
// through a table of joint names, and the character's skin follows.
//
//   armature-bvh-retarget [TAKE.bvh] [CHARACTER.gltf] [--frames DIR] [--fps N] [--size WxH]
//                         [--in-place] [--print]
//
// Defaults: Testing/Data/walk.bvh on Testing/Data/RiggedFigure.gltf. Interactive by default;
// --frames DIR renders every frame off-screen into DIR/frame_NNNN.png; --print lists the
// mapping with both skeletons' rest positions and exits.
//
// Pipeline:
//
//   vtkBVHReader (Scale: the character's leg length / the take's) --------------+ port 1
//   vtkGLTFCharacterReader port 1 (bind pose) -> vtkSkeletonRetarget port 0 <---+
//                                                   |  mapping table, rotations only,
//                                                   |  AlignBoneDirections, root moves
//   vtkGLTFCharacterReader port 0 (mesh) -> vtkSkinningFilter port 0            |
//                                           vtkSkinningFilter port 1 <----------+
//
// Rotations only: every mapped joint of the character gets the CMU joint's rotation away from
// its rest pose, corrected for the different rest orientations of the joint frames (a BVH's
// are aligned with the world, a glTF's with its bones) and, with AlignBoneDirections, for the
// different rest postures (the CMU rest is a T-pose with the legs splayed by about 20 degrees;
// RiggedFigure's arms hang down). Bone lengths stay the character's. The take is scaled to the
// character's size so that the root's displacement from the take's first frame carries over
// (RootTranslationScale 1, SourceRootReference the first frame's hips; --in-place: 0, walking
// on the spot). The take's facing direction (its toes) is turned onto
// the character's (SourceToTargetRotation about the vertical).
//
// The source skeleton is drawn beside the character, at the same scale.
#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkeletonRetarget.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataArray.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{

// CMU skeleton (walk.bvh and the rest of the CMU database in cgspeed's BVH conversion) ->
// RiggedFigure.gltf (Khronos glTF sample). Joints left out follow their parents: the CMU
// LHipJoint/RHipJoint, LowerBack, Neck1, shoulders (clavicles), fingers and thumbs have no
// counterpart in the figure.
const char* const kMapping[][2] = {
  { "Hips", "torso_joint_1" },
  { "Spine", "torso_joint_2" },
  { "Spine1", "torso_joint_3" },
  { "Neck", "neck_joint_1" },
  { "Head", "neck_joint_2" },
  { "LeftUpLeg", "leg_joint_L_1" },
  { "LeftLeg", "leg_joint_L_2" },
  { "LeftFoot", "leg_joint_L_3" },
  { "LeftToeBase", "leg_joint_L_5" },
  { "RightUpLeg", "leg_joint_R_1" },
  { "RightLeg", "leg_joint_R_2" },
  { "RightFoot", "leg_joint_R_3" },
  { "RightToeBase", "leg_joint_R_5" },
  { "LeftArm", "arm_joint_L_1" },
  { "LeftForeArm", "arm_joint_L_2" },
  { "LeftHand", "arm_joint_L_3" },
  { "RightArm", "arm_joint_R_1" },
  { "RightForeArm", "arm_joint_R_2" },
  { "RightHand", "arm_joint_R_3" },
};

using P3 = std::array<double, 3>;

// World rest positions of a skeleton from its RestLocal (row-major) and JointParent arrays.
std::map<std::string, P3> RestPositions(vtkPolyData* skeleton)
{
  vtkPointData* pd = skeleton->GetPointData();
  auto* names = vtkStringArray::SafeDownCast(pd->GetAbstractArray("JointName"));
  vtkDataArray* parents = pd->GetArray("JointParent");
  vtkDataArray* rest = pd->GetArray("RestLocal");
  const vtkIdType n = skeleton->GetNumberOfPoints();
  std::vector<std::array<double, 16>> world(n);
  std::vector<char> done(n, 0);
  std::map<std::string, P3> positions;
  if (!names || !parents || !rest)
  {
    return positions;
  }
  for (vtkIdType j = 0; j < n; ++j)
  {
    std::vector<vtkIdType> chain;
    for (vtkIdType k = j; k >= 0 && !done[k];
         k = static_cast<vtkIdType>(parents->GetComponent(k, 0)))
    {
      chain.push_back(k);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    {
      std::array<double, 16> local;
      rest->GetTuple(*it, local.data());
      const vtkIdType p = static_cast<vtkIdType>(parents->GetComponent(*it, 0));
      if (p < 0)
      {
        world[*it] = local;
      }
      else
      {
        for (int r = 0; r < 4; ++r)
        {
          for (int c = 0; c < 4; ++c)
          {
            double s = 0;
            for (int k = 0; k < 4; ++k)
            {
              s += world[p][4 * r + k] * local[4 * k + c];
            }
            world[*it][4 * r + c] = s;
          }
        }
      }
      done[*it] = 1;
    }
    positions[names->GetValue(j)] = { world[j][3], world[j][7], world[j][11] };
  }
  return positions;
}

double MinY(const std::map<std::string, P3>& p)
{
  double y = VTK_DOUBLE_MAX;
  for (const auto& kv : p)
  {
    y = std::min(y, kv.second[1]);
  }
  return y;
}

P3 Sub(const P3& a, const P3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double Length(const P3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// Leg length: hip to knee to ankle, the mean of both sides.
double LegLength(const std::map<std::string, P3>& p,
  const char* hipL,
  const char* kneeL,
  const char* ankleL,
  const char* hipR,
  const char* kneeR,
  const char* ankleR)
{
  auto bone = [&](const char* a, const char* b)
  {
    auto i = p.find(a), k = p.find(b);
    return i != p.end() && k != p.end() ? Length(Sub(k->second, i->second)) : 0.0;
  };
  return 0.5 * (bone(hipL, kneeL) + bone(kneeL, ankleL) + bone(hipR, kneeR) + bone(kneeR, ankleR));
}

// Heading (degrees about +Y) of the horizontal direction from ankle to toe, both feet.
double Heading(const std::map<std::string, P3>& p,
  const char* ankleL,
  const char* toeL,
  const char* ankleR,
  const char* toeR)
{
  P3 d = { 0, 0, 0 };
  for (const auto& pair : { std::make_pair(ankleL, toeL), std::make_pair(ankleR, toeR) })
  {
    auto a = p.find(pair.first), t = p.find(pair.second);
    if (a != p.end() && t != p.end())
    {
      const P3 v = Sub(t->second, a->second);
      d[0] += v[0];
      d[2] += v[2];
    }
  }
  return std::atan2(d[0], d[2]) * 180.0 / 3.14159265358979323846;
}

int Usage()
{
  std::cerr << "usage: armature-bvh-retarget [TAKE.bvh] [CHARACTER.gltf] [--frames DIR] [--fps N] "
               "[--size WxH] [--in-place] [--print]\n";
  return 2;
}

bool Number(const char* text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end && end != text && *end == '\0' && std::isfinite(value);
}

} // namespace

int main(int argc, char* argv[])
{
  std::string take = ARMATURE_DATA_DIR "/walk.bvh";
  std::string character = ARMATURE_DATA_DIR "/RiggedFigure.gltf";
  std::string framesDir;
  double fps = 30, width = 1100, height = 700;
  bool inPlace = false, print = false;
  int positional = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
    {
      framesDir = argv[++i];
    }
    else if ((a == "--fps" && i + 1 < argc && Number(argv[i + 1], fps) && fps > 0) ||
      (a == "--size" && i + 1 < argc && std::sscanf(argv[i + 1], "%lfx%lf", &width, &height) == 2))
    {
      ++i;
    }
    else if (a == "--size" && i + 2 < argc && Number(argv[i + 1], width) &&
      Number(argv[i + 2], height))
    {
      // The armature tool's spelling is --size WxH: the old one still works.
      std::cerr << "armature-bvh-retarget: warning: --size W H is deprecated, use --size WxH\n";
      i += 2;
    }
    else if (a == "--in-place")
    {
      inPlace = true;
    }
    else if (a == "--print")
    {
      print = true;
    }
    else if (!a.empty() && a[0] != '-' && positional < 2)
    {
      (positional++ == 0 ? take : character) = a;
    }
    else
    {
      return Usage();
    }
  }

  // The character, in its bind pose (no clip: the take drives it).
  vtkNew<vtkGLTFCharacterReader> gltf;
  gltf->SetFileName(character.c_str());
  gltf->SetActiveClip(-1);
  gltf->Update();
  vtkPolyData* targetSkeleton = gltf->GetSkeletonOutput();
  if (!targetSkeleton || targetSkeleton->GetNumberOfPoints() == 0)
  {
    return EXIT_FAILURE; // the reader reported why
  }

  // The take, first in file units to measure it, then scaled to the character.
  vtkNew<vtkBVHReader> bvh;
  bvh->SetFileName(take.c_str());
  bvh->Update();
  if (bvh->GetNumberOfJoints() == 0)
  {
    return EXIT_FAILURE;
  }
  const auto sourceRest = RestPositions(bvh->GetOutput());
  const auto targetRest = RestPositions(targetSkeleton);
  const double sourceLeg = LegLength(
    sourceRest, "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot");
  const double targetLeg = LegLength(targetRest,
    "leg_joint_L_1",
    "leg_joint_L_2",
    "leg_joint_L_3",
    "leg_joint_R_1",
    "leg_joint_R_2",
    "leg_joint_R_3");
  const double scale = sourceLeg > 0 && targetLeg > 0 ? targetLeg / sourceLeg : 1.0;
  const double sourceHeading =
    Heading(sourceRest, "LeftFoot", "LeftToeBase", "RightFoot", "RightToeBase");
  const double targetHeading =
    Heading(targetRest, "leg_joint_L_3", "leg_joint_L_5", "leg_joint_R_3", "leg_joint_R_5");
  bvh->SetScale(scale);

  if (print)
  {
    std::cout << "scale " << scale << " (leg " << sourceLeg << " -> " << targetLeg << "), heading "
              << sourceHeading << " -> " << targetHeading << " degrees\n";
    for (const auto& m : kMapping)
    {
      auto s = sourceRest.find(m[0]);
      auto t = targetRest.find(m[1]);
      std::cout << m[0] << " -> " << m[1];
      if (s != sourceRest.end() && t != targetRest.end())
      {
        std::cout << "   (" << s->second[0] * scale << ", " << s->second[1] * scale << ", "
                  << s->second[2] * scale << ")   (" << t->second[0] << ", " << t->second[1] << ", "
                  << t->second[2] << ")";
      }
      else
      {
        std::cout << "   MISSING";
      }
      std::cout << "\n";
    }
    return EXIT_SUCCESS;
  }

  vtkNew<vtkSkeletonRetarget> retarget;
  retarget->SetInputConnection(0, gltf->GetOutputPort(1));
  retarget->SetSourceConnection(bvh->GetOutputPort());
  for (const auto& m : kMapping)
  {
    retarget->SetMapping(m[0], m[1]);
  }
  retarget->AlignBoneDirectionsOn();
  retarget->SetSourceToTargetRotation(targetHeading - sourceHeading, 0, 1, 0);
  // Root motion: the take's hips at its first frame correspond to the character's rest hips.
  bvh->UpdateTimeStep(0);
  double firstHips[3];
  bvh->GetOutput()->GetPoint(0, firstHips);
  retarget->SetSourceRootReference(firstHips);
  retarget->UseSourceRootReferenceOn();
  retarget->SetRootTranslationScale(inPlace ? 0.0 : 1.0);

  vtkNew<vtkSkinningFilter> skinning;
  skinning->SetInputConnection(0, gltf->GetOutputPort(0));
  skinning->SetSkeletonConnection(retarget->GetOutputPort());

  // The character: skin (semi-transparent) over its retargeted skeleton.
  vtkNew<vtkCompositePolyDataMapper2> skinMapper;
  skinMapper->SetInputConnection(skinning->GetOutputPort());
  skinMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> skin;
  skin->SetMapper(skinMapper);
  skin->GetProperty()->SetColor(0.85, 0.72, 0.6);
  skin->GetProperty()->SetOpacity(0.55);
  skin->GetProperty()->BackfaceCullingOn();
  vtkNew<vtkSkeletonRepresentation> targetBones;
  targetBones->SetInputConnection(retarget->GetOutputPort());
  targetBones->SetColorModeToColorByJoint();

  // The take's own skeleton beside it, same scale, turned like the character.
  const double side = 2.5 * targetLeg;
  vtkNew<vtkTransform> besides;
  besides->Translate(side, 0, 0);
  besides->RotateY(targetHeading - sourceHeading);
  besides->Translate(-firstHips[0], 0, -firstHips[2]); // start beside the character
  vtkNew<vtkTransformFilter> moved;
  moved->SetInputConnection(bvh->GetOutputPort());
  moved->SetTransform(besides);
  vtkNew<vtkSkeletonRepresentation> sourceBones;
  sourceBones->SetInputConnection(moved->GetOutputPort());

  // Floor at the character's feet.
  const double floorY = MinY(targetRest);
  vtkNew<vtkPlaneSource> floorSource;
  floorSource->SetOrigin(-3 * targetLeg, floorY, -4 * targetLeg);
  floorSource->SetPoint1(side + 3 * targetLeg, floorY, -4 * targetLeg);
  floorSource->SetPoint2(-3 * targetLeg, floorY, 6 * targetLeg);
  floorSource->SetResolution(16, 16);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floorSource->GetOutputPort());
  vtkNew<vtkActor> floor;
  floor->SetMapper(floorMapper);
  floor->GetProperty()->SetRepresentationToWireframe();
  floor->GetProperty()->SetColor(0.45, 0.5, 0.55);
  floor->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(targetBones);
  renderer->AddActor(skin);
  renderer->AddViewProp(sourceBones);
  renderer->AddActor(floor);
  renderer->SetBackground(0.12, 0.13, 0.16);
  renderer->SetBackground2(0.3, 0.33, 0.38);
  renderer->GradientBackgroundOn();
  renderer->SetUseDepthPeeling(1);
  vtkCamera* camera = renderer->GetActiveCamera();
  // Frame the walk: where the hips go over the take (as the character will, turned by W).
  double lastHips[3];
  bvh->UpdateTimeStep(bvh->GetDuration());
  bvh->GetOutput()->GetPoint(0, lastHips);
  const double turn = (targetHeading - sourceHeading) * 3.14159265358979323846 / 180.0;
  // (With --in-place the character stays, but the take's skeleton beside it still walks.)
  const double dx = lastHips[0] - firstHips[0];
  const double dz = lastHips[2] - firstHips[2];
  const double walkX = std::cos(turn) * dx + std::sin(turn) * dz;
  const double walkZ = -std::sin(turn) * dx + std::cos(turn) * dz;
  const double extent = std::max({ std::abs(walkX), std::abs(walkZ), side, 2 * targetLeg });
  const double focus[3] = { (side + walkX) / 2, floorY + 1.1 * targetLeg, walkZ / 2 };
  camera->SetFocalPoint(focus);
  camera->SetPosition(focus[0] + 1.1 * extent, focus[1] + 0.45 * extent, focus[2] + 1.6 * extent);
  camera->SetViewUp(0, 1, 0);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(static_cast<int>(width), static_cast<int>(height));
  window->SetAlphaBitPlanes(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->SetWindowName("BVHRetarget");
  renderer->ResetCameraClippingRange();

  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetTimeSource(retarget);
  player->SetFrameRate(fps);

  if (!framesDir.empty())
  {
    window->SetOffScreenRendering(1);
    const int written = player->WriteFrames(framesDir.c_str(), "frame");
    if (written < 0)
    {
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << written << " frames to " << framesDir << "\n";
    return EXIT_SUCCESS;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  player->GoToFrame(0);
  player->Play();
  interactor->Start();
  return EXIT_SUCCESS;
}
