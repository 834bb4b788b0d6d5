// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature convert` end to end: RiggedFigure.gltf -> .glb (our reader reads back the same
// joints posed alike at the clip's times and the same mesh), walk.bvh -> .gltf -> .bvh (the
// joints' world positions of the source at every frame, in the file's units; --scale 0.01
// scales them), a mesh + skeleton pair (.vtm + _skeleton.vtp) back to glTF, --clip on a .vtp
// output, Fox.glb's material and texture kept (same pixels); exit codes 2 for usage and 1 for
// input, and no file left by a failure. The glTF files it writes are validated by
// Armature::Validator-Convert (Testing/Validator).
#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkSkeletonReader.h"

#include "../Common/ArmatureTestUtilities.h"
#include "ArmatureCLITestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace armature_test;
using namespace armature_cli_test;

namespace
{
std::string Exe;
std::string Dir;

Result Armature(const std::string& args)
{
  return Run(Exe, Dir, args);
}

std::string Quote(const std::string& s)
{
  return "\"" + s + "\"";
}

/// Worst distance between same-named joints of two skeletons (b's positions divided by
/// `scale`); -1 when a joint of `a` is missing from `b`.
double JointDistance(vtkPolyData* a, vtkPolyData* b, double scale = 1.0)
{
  auto* na = vtkStringArray::SafeDownCast(a->GetPointData()->GetAbstractArray("JointName"));
  auto* nb = vtkStringArray::SafeDownCast(b->GetPointData()->GetAbstractArray("JointName"));
  if (!na || !nb)
  {
    return -1;
  }
  double worst = 0;
  for (vtkIdType j = 0; j < a->GetNumberOfPoints(); ++j)
  {
    const vtkIdType k = nb->LookupValue(na->GetValue(j));
    if (k < 0)
    {
      std::cerr << "joint '" << na->GetValue(j) << "' is missing\n";
      return -1;
    }
    double p[3], q[3];
    a->GetPoint(j, p);
    b->GetPoint(k, q);
    for (double& x : q)
    {
      x /= scale;
    }
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

int CheckGLTF(const std::string& data)
{
  const std::string figure = data + "/RiggedFigure.gltf";
  const std::string glb = Dir + "/figure.glb";
  Result r = Armature("convert " + Quote(figure) + " " + Quote(glb));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "wrote " + glb));
  vtkNew<vtkGLTFCharacterReader> source, back;
  source->SetFileName(figure.c_str());
  back->SetFileName(glb.c_str());
  source->UpdateInformation();
  back->UpdateInformation();
  ARMATURE_CHECK(back->GetNumberOfClips() == 1 && back->GetNumberOfPrimitives() == 1);
  ARMATURE_CHECK(std::string(back->GetClipName(0)) == source->GetClipName(0));
  double range[2];
  source->GetClipTimeRange(0, range);
  for (int i = 0; i <= 8; ++i)
  {
    const double t = range[0] + i * (range[1] - range[0]) / 8;
    source->UpdateTimeStep(t);
    back->UpdateTimeStep(t);
    const double size = source->GetSkeletonOutput()->GetLength();
    const double d = JointDistance(source->GetSkeletonOutput(), back->GetSkeletonOutput());
    ARMATURE_CHECK(d >= 0 && d <= 1e-5 * size);
  }
  ARMATURE_CHECK(back->GetPrimitiveNumberOfPoints(0) == source->GetPrimitiveNumberOfPoints(0));

  // The mesh and skeleton as VTK files, then that pair back to glTF.
  const std::string vtm = Dir + "/figure.vtm";
  r = Armature("convert " + Quote(figure) + " " + Quote(vtm));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(Contains(r.Out, "wrote " + Dir + "/figure_skeleton.vtp"));
  const std::string pair = Dir + "/figure-pair.gltf";
  r = Armature(
    "convert " + Quote(vtm) + " " + Quote(Dir + "/figure_skeleton.vtp") + " " + Quote(pair));
  ARMATURE_CHECK(r.Code == 0);
  vtkNew<vtkGLTFCharacterReader> fromPair;
  fromPair->SetFileName(pair.c_str());
  fromPair->UpdateInformation();
  ARMATURE_CHECK(fromPair->GetNumberOfClips() == 1 && fromPair->GetNumberOfPrimitives() == 1);
  source->UpdateTimeStep(range[1]);
  fromPair->UpdateTimeStep(range[1]);
  ARMATURE_CHECK(JointDistance(source->GetSkeletonOutput(), fromPair->GetSkeletonOutput()) <=
    1e-5 * source->GetSkeletonOutput()->GetLength());
  return EXIT_SUCCESS;
}

int CheckBVH(const std::string& data)
{
  const std::string walk = data + "/walk.bvh";
  const std::string gltf = Dir + "/walk.gltf";
  const std::string bvh = Dir + "/walk-again.bvh";
  const std::string scaled = Dir + "/walk-metres.glb";
  ARMATURE_CHECK(Armature("convert " + Quote(walk) + " " + Quote(gltf)).Code == 0);
  // The frame time comes back from the glTF clip's (float) key spacing.
  ARMATURE_CHECK(Armature("convert " + Quote(gltf) + " " + Quote(bvh)).Code == 0);
  const std::string at30 = Dir + "/walk-30fps.bvh";
  ARMATURE_CHECK(Armature("convert " + Quote(gltf) + " " + Quote(at30) + " --fps 30").Code == 0);
  ARMATURE_CHECK(
    Armature("convert " + Quote(walk) + " " + Quote(scaled) + " --scale 0.01").Code == 0);
  vtkNew<vtkBVHReader> source, again;
  source->SetFileName(walk.c_str());
  again->SetFileName(bvh.c_str());
  vtkNew<vtkGLTFCharacterReader> asGLTF, asMetres;
  asGLTF->SetFileName(gltf.c_str());
  asMetres->SetFileName(scaled.c_str());
  source->UpdateInformation();
  again->UpdateInformation();
  ARMATURE_CHECK(again->GetNumberOfFrames() == source->GetNumberOfFrames());
  ARMATURE_CHECK(std::abs(again->GetFrameTime() - source->GetFrameTime()) <= 1e-9);
  vtkNew<vtkBVHReader> thirty;
  thirty->SetFileName(at30.c_str());
  thirty->UpdateInformation();
  const double span = (source->GetNumberOfFrames() - 1) * source->GetFrameTime();
  ARMATURE_CHECK(thirty->GetFrameTime() == 1.0 / 30.0);
  ARMATURE_CHECK(thirty->GetNumberOfFrames() == static_cast<int>(std::ceil(span * 30 - 1e-6)) + 1);
  for (int f = 0; f < source->GetNumberOfFrames(); f += 7)
  {
    const double t = f * source->GetFrameTime();
    source->UpdateTimeStep(t);
    again->UpdateTimeStep(f * again->GetFrameTime());
    asGLTF->UpdateTimeStep(t);
    asMetres->UpdateTimeStep(t);
    // Float keys in the glTF: 1e-5 of the skeleton's size. Units kept (centimetres here).
    const double size = source->GetOutput()->GetLength();
    ARMATURE_CHECK(size > 10);
    const double toGLTF = JointDistance(source->GetOutput(), asGLTF->GetSkeletonOutput());
    const double toBVH = JointDistance(source->GetOutput(), again->GetOutput());
    const double toMetres = JointDistance(source->GetOutput(), asMetres->GetSkeletonOutput(), 0.01);
    if (!(toGLTF >= 0 && toGLTF <= 1e-5 * size && toBVH >= 0 && toBVH <= 1e-5 * size &&
          toMetres >= 0 && toMetres <= 1e-5 * size))
    {
      std::cerr << "frame " << f << ": " << toGLTF << " " << toBVH << " " << toMetres << " (size "
                << size << ")\n";
      return EXIT_FAILURE;
    }
  }

  // --clip on a .vtp output keeps that clip (the take's, named after the file).
  const std::string vtp = Dir + "/walk.vtp";
  ARMATURE_CHECK(Armature("convert " + Quote(walk) + " " + Quote(vtp) + " --clip walk").Code == 0);
  vtkNew<vtkSkeletonReader> skeleton;
  skeleton->SetFileName(vtp.c_str());
  skeleton->UpdateInformation();
  ARMATURE_CHECK(skeleton->GetNumberOfClips() == 1);
  return EXIT_SUCCESS;
}

int CheckErrors(const std::string& data)
{
  const std::string figure = Quote(data + "/RiggedFigure.gltf");
  const std::string never = Dir + "/never.glb";
  Result r = Armature("convert");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "usage: armature convert"));
  r = Armature("convert " + figure + " " + Quote(never) + " --fps -3");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "--fps must be positive"));
  r = Armature("convert " + figure + " " + Quote(never) + " --scale 2");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "--scale applies to a .bvh input"));
  r = Armature("convert " + figure + " " + Quote(Dir + "/never.vtp") + " --fps 30");
  ARMATURE_CHECK(r.Code == 2 && Contains(r.Err, "--fps applies to a .bvh, .gltf or .glb output"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(Dir + "/never.vtp"));
  r = Armature("convert " + figure + " " + Quote(Dir + "/never.obj"));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "unsupported output file type '.obj'"));
  r = Armature("convert " + Quote(Dir + "/missing.gltf") + " " + Quote(never));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "armature convert: error: "));
  r = Armature("convert " + figure + " " + Quote(never) + " --clip nope");
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "--clip nope: "));
  r = Armature("convert " + figure + " " + Quote(Dir + "/no such folder/x.glb"));
  ARMATURE_CHECK(r.Code == 1 && Contains(r.Err, "does not exist"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(never));
  // A BVH value beyond the float range (finite as the take's double) was written to glTF as
  // infinity: a file the validator and the reader refuse. Now an error, and no file.
  const std::string huge = Dir + "/huge_offset.bvh";
  {
    std::ofstream bvh(huge);
    bvh << "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition "
           "Zposition Zrotation Xrotation Yrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n"
           "}\nMOTION\nFrames: 2\nFrame Time: 0.5\n0 0 0 0 0 0\n1e39 0 0 0 0 0\n";
  }
  r = Armature("convert " + Quote(huge) + " " + Quote(never));
  ARMATURE_CHECK(
    r.Code == 1 && Contains(r.Err, "key 1 has the value 1e+39, beyond the float range"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(never));
  // The same for an OFFSET: the node's translation was written as 1e39, which no reader
  // holds in a float (armature could not read the file back).
  const std::string far = Dir + "/huge_rest.bvh";
  {
    std::ofstream bvh(far);
    bvh << "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation "
           "Yrotation\n  JOINT spine\n  {\n    OFFSET 0 1e39 0\n    CHANNELS 3 Zrotation "
           "Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\n"
           "MOTION\nFrames: 1\nFrame Time: 0.5\n0 0 0 0 0 0\n";
  }
  r = Armature("convert " + Quote(far) + " " + Quote(never));
  ARMATURE_CHECK(r.Code == 1 &&
    Contains(r.Err, "joint 1 ('spine'): its rest transform or inverse bind has an entry beyond"));
  ARMATURE_CHECK(!vtksys::SystemTools::FileExists(never));
  r = Armature("convert --help");
  ARMATURE_CHECK(r.Code == 0 && Contains(r.Out, "usage: armature convert"));
  return EXIT_SUCCESS;
}

} // namespace

/// Fox.glb (a textured character) to an embedded .gltf, and to a .vtm and from it to .glb:
/// the material and its texture come with it, the image's pixels the same, without a warning.
int CheckTextured(const std::string& data)
{
  const std::string fox = data + "/Fox.glb";
  const std::string out = Dir + "/fox.gltf";
  Result r = Armature("convert " + Quote(fox) + " " + Quote(out));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(!Contains(r.Err, "left out"));
  vtkNew<vtkGLTFCharacterReader> source, back;
  source->SetFileName(fox.c_str());
  back->SetFileName(out.c_str());
  source->Update();
  back->Update();
  ARMATURE_CHECK(back->GetNumberOfImages() == 1 && back->GetNumberOfMaterials() == 1);
  ARMATURE_CHECK(std::string(back->GetMaterialName(0)) == source->GetMaterialName(0));
  vtkImageData* a = source->GetImage(0);
  vtkImageData* b = back->GetImage(0);
  ARMATURE_CHECK(a && b);
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  ARMATURE_CHECK(pa->GetNumberOfValues() == pb->GetNumberOfValues());
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    ARMATURE_CHECK(pa->GetVariantValue(i) == pb->GetVariantValue(i));
  }
  auto* block = vtkPolyData::SafeDownCast(back->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(block && block->GetFieldData()->GetArray("BaseColorTexture"));

  // Through a .vtm (the images travel in the mesh's field data) and back to .glb: the same
  // texture, its pixels equal (the .glb is validated with the other converted files).
  const std::string vtm = Dir + "/fox-textured.vtm";
  const std::string glb = Dir + "/fox-from-vtm.glb";
  r = Armature("convert " + Quote(fox) + " " + Quote(vtm));
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(vtksys::SystemTools::FileExists(Dir + "/fox-textured_skeleton.vtp"));
  r = Armature("convert " + Quote(vtm) + " " + Quote(glb)); // its skeleton found beside it
  ARMATURE_CHECK(r.Code == 0);
  ARMATURE_CHECK(!Contains(r.Err, "left out") && !Contains(r.Err, "warning"));
  vtkNew<vtkGLTFCharacterReader> fromVtm;
  fromVtm->SetFileName(glb.c_str());
  fromVtm->Update();
  ARMATURE_CHECK(fromVtm->GetNumberOfImages() == 1 && fromVtm->GetNumberOfMaterials() == 1);
  vtkImageData* c = fromVtm->GetImage(0);
  ARMATURE_CHECK(c);
  vtkDataArray* pc = c->GetPointData()->GetScalars();
  ARMATURE_CHECK(pa->GetNumberOfValues() == pc->GetNumberOfValues());
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    ARMATURE_CHECK(pa->GetVariantValue(i) == pc->GetVariantValue(i));
  }
  block = vtkPolyData::SafeDownCast(fromVtm->GetMeshOutput()->GetBlock(0));
  ARMATURE_CHECK(block && block->GetFieldData()->GetArray("BaseColorTexture"));
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: TestArmatureConvertCLI ARMATURE_EXE DATA_DIR TEMP_DIR\n";
    return 2;
  }
  Exe = argv[1];
  const std::string data = argv[2];
  Dir = argv[3];
  vtksys::SystemTools::RemoveADirectory(Dir);
  vtksys::SystemTools::MakeDirectory(Dir);
  ARMATURE_CHECK(CheckGLTF(data) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckTextured(data) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckBVH(data) == EXIT_SUCCESS);
  ARMATURE_CHECK(CheckErrors(data) == EXIT_SUCCESS);
  std::cout << "convert: all checks passed\n";
  return EXIT_SUCCESS;
}
