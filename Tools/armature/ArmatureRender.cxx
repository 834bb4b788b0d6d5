// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature render`: off-screen pictures of a character, a skinned mesh or a skeleton, at one
// time of its clip or for every frame (PNG files, or an Ogg Theora movie where VTK has one).
#include "ArmatureBVHCommands.h"
#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"
#include "ArmatureDisplay.h"

#include "vtkBVHReader.h"
#include "vtkGLTFCharacterReader.h"
#include "vtkGLTFMaterial.h"
#include "vtkGLTFMaterialArrays.h"
#include "vtkSkeletonAnimationPlayer.h"
#include "vtkSkeletonGlyphFilter.h"
#include "vtkSkeletonReader.h"
#include "vtkSkeletonRepresentation.h"
#include "vtkSkinWeightColoring.h"
#include "vtkSkinWeightRepresentation.h"
#include "vtkSkinnedPolyDataMapper.h"
#include "vtkSkinningFilter.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExtractBlock.h"
#include "vtkFieldData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTrivialProducer.h"
#ifdef ARMATURE_HAVE_OGG_THEORA
#include "vtkOggTheoraWriter.h"
#endif

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace armature
{
namespace cli
{
namespace
{

const char* const RenderUsage =
  "render [FILE | MESH.vtp|.vtu|.vtm SKELETON.vtp] [--time T | --frames DIR [--fps N]]\n"
  "                       [--movie OUT.ogv] [--size WxH] [--skeleton] [--labels [all]]\n"
  "                       [--weights JOINT | --dominant] [--clip K|NAME]\n"
  "                       [--method linear|dualquat] [--gpu] [--no-materials]\n"
  "                       [--view front|side|top|iso] [--follow] -o OUT.png";

/// What is drawn: a mesh (skinned, or none) and a skeleton, and where time comes from.
struct Scene
{
  std::string Description;
  vtkSmartPointer<vtkAlgorithm> TimeSource;
  vtkSmartPointer<vtkAlgorithm> MeshSource;    ///< output 0: the skinned mesh, or null
  vtkSmartPointer<vtkSkinningFilter> Skinning; ///< the CPU skinning (MeshSource), or null
  vtkSmartPointer<vtkAlgorithm> BindMesh;      ///< the mesh before skinning, or null
  int BindMeshPort = 0;
  vtkSmartPointer<vtkAlgorithm> SkeletonSource;
  int SkeletonPort = 0;
  vtkSmartPointer<vtkGLTFCharacterReader> Reader; ///< glTF input: hide the non-skin nodes
  std::string Posed; ///< a mesh posed already (PosedMeshNote), drawn as is; "" otherwise
  /// A mesh file's blocks (before skinning), whose material and image field data draw it.
  vtkSmartPointer<vtkMultiBlockDataSet> Blocks;
  std::vector<vtkSmartPointer<vtkObject>> Keep; ///< upstream objects kept alive
};

/// The bundled character, found next to an installed binary or in the source tree.
std::string DefaultCharacter()
{
  if (const char* env = std::getenv("ARMATURE_DEFAULT_CHARACTER"))
  {
    return env;
  }
  std::vector<std::string> candidates;
#ifdef ARMATURE_RELATIVE_CHARACTER
  // Next to this binary, wherever the prefix is (Linux names the running binary in /proc).
  const std::string self = vtksys::SystemTools::GetRealPath("/proc/self/exe");
  if (!self.empty() && self != "/proc/self/exe")
  {
    candidates.push_back(vtksys::SystemTools::CollapseFullPath(
      ARMATURE_RELATIVE_CHARACTER, vtksys::SystemTools::GetFilenamePath(self)));
  }
#endif
#ifdef ARMATURE_INSTALLED_CHARACTER
  candidates.push_back(ARMATURE_INSTALLED_CHARACTER);
#endif
#ifdef ARMATURE_SOURCE_CHARACTER
  candidates.push_back(ARMATURE_SOURCE_CHARACTER);
#endif
  for (const std::string& c : candidates)
  {
    if (vtksys::SystemTools::FileExists(c, true))
    {
      return c;
    }
  }
  return std::string();
}

bool IsIndex(const std::string& s)
{
  return !s.empty() &&
    std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// Sets up `scene` from the positional arguments. Returns "" or an error.
std::string LoadScene(const std::vector<std::string>& files,
  const std::string& clip,
  bool storedPose,
  Scene& scene,
  ErrorCapture& errors)
{
  const std::string file = files.empty() ? DefaultCharacter() : files[0];
  if (file.empty())
  {
    return "no file given and the bundled character (RiggedFigure.gltf) was not found: give a "
           "FILE, or set ARMATURE_DEFAULT_CHARACTER";
  }
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    return "cannot open " + file;
  }
  const std::string ext = Extension(file);
  if (ext == ".gltf" || ext == ".glb")
  {
    if (files.size() > 1)
    {
      return "a glTF character is one file (it holds its mesh and skeleton)";
    }
    auto reader = vtkSmartPointer<vtkGLTFCharacterReader>::New();
    errors.Watch(reader);
    reader->SetFileName(file.c_str());
    if (!clip.empty())
    {
      if (clip == "none")
      {
        reader->SetActiveClip(-1);
      }
      else if (IsIndex(clip))
      {
        reader->SetActiveClip(std::atoi(clip.c_str()));
      }
      else
      {
        reader->SetActiveClipName(clip.c_str());
      }
    }
    auto skinning = vtkSmartPointer<vtkSkinningFilter>::New();
    errors.Watch(skinning);
    skinning->SetInputConnection(0, reader->GetOutputPort(0));
    skinning->SetSkeletonConnection(reader->GetOutputPort(1));
    // The bundled character by its full path: which copy was found is worth knowing.
    scene.Description =
      files.empty() ? "the bundled character " + file : vtksys::SystemTools::GetFilenameName(file);
    scene.TimeSource = skinning;
    scene.MeshSource = skinning;
    scene.Skinning = skinning;
    scene.BindMesh = reader;
    scene.SkeletonSource = reader;
    scene.SkeletonPort = 1;
    scene.Reader = reader;
    return std::string();
  }
  if (IsBVHFile(file))
  {
    if (files.size() > 1 || !clip.empty())
    {
      return "a BVH take is one skeleton with one clip: give it alone, without --clip";
    }
    auto take = vtkSmartPointer<vtkBVHReader>::New();
    errors.Watch(take);
    take->SetFileName(file.c_str());
    scene.Description = vtksys::SystemTools::GetFilenameName(file);
    scene.TimeSource = take;
    scene.SkeletonSource = take;
    return std::string();
  }
  if (ext != ".vtp" && ext != ".vtu" && ext != ".vtm")
  {
    return "unsupported file type '" + ext + "' (expected .gltf, .glb, .bvh, .vtp, .vtu or .vtm)";
  }
  // `armature convert IN OUT.vtm` writes the skeleton beside the mesh as OUT_skeleton.vtp.
  const std::string beside = file.substr(0, file.size() - ext.size()) + "_skeleton.vtp";
  if (files.size() == 1 && ext == ".vtm" && vtksys::SystemTools::FileExists(beside, true) &&
    IsSkeletonFile(beside))
  {
    return LoadScene({ file, beside }, clip, storedPose, scene, errors);
  }
  auto skeletonReader = vtkSmartPointer<vtkSkeletonReader>::New();
  errors.Watch(skeletonReader);
  if (!clip.empty())
  {
    if (!IsIndex(clip) && clip != "none")
    {
      return "--clip takes an index (or none) for a .vtp skeleton";
    }
    skeletonReader->SetActiveClip(clip == "none" ? -1 : std::atoi(clip.c_str()));
  }
  else if (storedPose)
  {
    // A skeleton file carries its pose (an IK result, a posed skeleton): one picture without
    // --time shows that pose, not its clip's first key.
    skeletonReader->SetActiveClip(-1);
  }
  if (files.size() == 1 && IsSkeletonFile(file))
  {
    skeletonReader->SetFileName(file.c_str());
    scene.Description = vtksys::SystemTools::GetFilenameName(file);
    scene.TimeSource = skeletonReader;
    scene.SkeletonSource = skeletonReader;
    return std::string();
  }
  std::string error;
  vtkSmartPointer<vtkDataObject> mesh = ReadMesh(file, error);
  if (!mesh)
  {
    return error;
  }
  scene.Posed = PosedMeshNote(mesh);
  if (!scene.Posed.empty())
  {
    // Skinned already (`armature skin`, `ik --mesh-out`): drawn as is, never skinned twice;
    // its skeleton, when given, is drawn over it in its stored pose.
    auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
    producer->SetOutput(mesh);
    scene.Description =
      vtksys::SystemTools::GetFilenameName(file) + ", posed (" + scene.Posed + ")";
    scene.TimeSource = producer;
    scene.MeshSource = producer;
    if (files.size() > 1)
    {
      if (!vtksys::SystemTools::FileExists(files[1], true) || !IsSkeletonFile(files[1]))
      {
        return files[1] + " is not a skeleton file (.vtp with a JointName array)";
      }
      skeletonReader->SetFileName(files[1].c_str());
      scene.TimeSource = skeletonReader;
      scene.SkeletonSource = skeletonReader;
    }
    return std::string();
  }
  if (files.size() == 1)
  {
    return file + " is neither a skeleton (no JointName array) nor a posed mesh (no " +
      vtkSkinningFilter::GetSkinnedAtTimeArrayName() +
      " field array); give a mesh and its skeleton";
  }
  if (!vtksys::SystemTools::FileExists(files[1], true) || !IsSkeletonFile(files[1]))
  {
    return files[1] + " is not a skeleton file (.vtp with a JointName array)";
  }
  skeletonReader->SetFileName(files[1].c_str());
  auto skinning = vtkSmartPointer<vtkSkinningFilter>::New();
  errors.Watch(skinning);
  skinning->SetInputData(0, mesh);
  skinning->SetSkeletonConnection(skeletonReader->GetOutputPort());
  scene.Description = vtksys::SystemTools::GetFilenameName(file);
  scene.TimeSource = skinning;
  scene.MeshSource = skinning;
  scene.Skinning = skinning;
  scene.BindMesh = skinning->GetInputAlgorithm(0, 0);
  scene.SkeletonSource = skeletonReader;
  scene.Blocks = vtkMultiBlockDataSet::SafeDownCast(mesh);
  return std::string();
}

/// Whether `blocks` is a flat composite of vtkPolyData blocks with glTF material field data
/// (the reader's mesh output, or a .vtm of it), drawn one actor per block.
bool HasMaterials(vtkMultiBlockDataSet* blocks)
{
  bool any = false;
  for (unsigned int b = 0; blocks && b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* block = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    if (!block)
    {
      return false;
    }
    any = any || block->GetFieldData()->GetArray("MaterialIndex") != nullptr;
  }
  return any;
}

/// Block b's name (its composite NAME), or its index.
std::string BlockName(vtkMultiBlockDataSet* blocks, unsigned int b)
{
  vtkInformation* meta = blocks->HasMetaData(b) ? blocks->GetMetaData(b) : nullptr;
  return meta && meta->Has(vtkCompositeDataSet::NAME()) ? meta->Get(vtkCompositeDataSet::NAME())
                                                        : std::to_string(b);
}

void MergeBounds(vtkDataObject* data, vtkBoundingBox& box)
{
  if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    if (ds->GetNumberOfPoints() > 0)
    {
      double b[6];
      ds->GetBounds(b);
      box.AddBounds(b);
    }
  }
  else if (auto* cd = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cd->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      MergeBounds(it->GetCurrentDataObject(), box);
    }
  }
}

/// Points the camera from `view` (front: +z, side: +x, top: +y, iso: the diagonal; "" the
/// default, front a little from the side and above) at `bounds`, framing them: the default
/// fits their bounding sphere, a named view their projected box, `fill` of the picture (a
/// standing figure seen from the top fills the picture instead of a sphere as tall as it).
void AimCamera(vtkRenderer* renderer, const std::string& view, const double bounds[6], double fill)
{
  if (view.empty())
  {
    vtkSkeletonAnimationPlayer::FrameCharacter(renderer, bounds, 0.95);
    return;
  }
  double direction[3] = { 0, 0, 1 }, up[3] = { 0, 1, 0 };
  if (view == "side")
  {
    direction[0] = 1;
    direction[2] = 0;
  }
  else if (view == "top")
  {
    direction[1] = 1;
    direction[2] = 0;
    up[1] = 0;
    up[2] = -1;
  }
  else if (view == "iso")
  {
    direction[0] = direction[1] = 1;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(direction);
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera(bounds);
  // Zoom until the box's corners fill the picture (a few steps: the perspective shifts them).
  for (int step = 0; step < 4; ++step)
  {
    double reach = 0;
    for (int corner = 0; corner < 8; ++corner)
    {
      renderer->SetWorldPoint(
        bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)], bounds[4 + ((corner >> 2) & 1)], 1);
      renderer->WorldToView();
      const double* v = renderer->GetViewPoint();
      reach = std::max({ reach, std::abs(v[0]), std::abs(v[1]) });
    }
    if (!(reach > 0) || std::abs(reach - fill) < 1e-3)
    {
      break;
    }
    camera->Zoom(fill / reach);
  }
}

/// --follow: the camera keeps its framing and moves with the figure, frame by frame.
struct Follow
{
  vtkRenderer* Renderer = nullptr;
  std::vector<std::array<double, 3>> Centers; ///< per frame, the centre of its bounds
  double FocalPoint[3] = { 0, 0, 0 }, Position[3] = { 0, 0, 0 };
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; ///< the union over the frames, for clipping

  void Aim(int frame)
  {
    if (frame < 0 || frame >= static_cast<int>(this->Centers.size()))
    {
      return;
    }
    const std::array<double, 3>& c = this->Centers[static_cast<std::size_t>(frame)];
    const std::array<double, 3>& c0 = this->Centers.front();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(this->FocalPoint[0] + c[0] - c0[0],
      this->FocalPoint[1] + c[1] - c0[1],
      this->FocalPoint[2] + c[2] - c0[2]);
    camera->SetPosition(this->Position[0] + c[0] - c0[0],
      this->Position[1] + c[1] - c0[1],
      this->Position[2] + c[2] - c0[2]);
    this->Renderer->ResetCameraClippingRange(this->Bounds);
  }
};

bool ParseSize(const std::string& text, int& w, int& h)
{
  char x = 0;
  char rest = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X') &&
    w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

} // namespace

int Render(int argc, char** argv)
{
  // `--labels all` (every joint) next to `--labels` (the major ones): the value is optional.
  std::vector<char*> words(argv, argv + argc);
  bool allLabels = false;
  for (std::size_t i = 0; i + 1 < words.size(); ++i)
  {
    if (std::string(words[i]) == "--labels" && std::string(words[i + 1]) == "all")
    {
      allLabels = true;
      words.erase(words.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
  }
  argc = static_cast<int>(words.size());
  argv = words.data();
  Arguments args;
  std::string error = args.Parse(argc,
    argv,
    { "-o",
      "--time",
      "--frames",
      "--fps",
      "--movie",
      "--size",
      "--weights",
      "--clip",
      "--method",
      "--view",
      "--scene-out" },
    { "--skeleton", "--labels", "--dominant", "--gpu", "--follow", "--no-materials" });
  if (args.Help)
  {
    return PrintUsage(RenderUsage);
  }
  const bool anyOutput = args.Has("-o") || args.Has("--frames") || args.Has("--movie");
  if (error.empty() && args.Positional.size() > 2)
  {
    error = "too many files";
  }
  if (error.empty() && !anyOutput)
  {
    error = "nothing to write: give -o OUT.png, --frames DIR or --movie OUT.ogv";
  }
  if (error.empty() && args.Has("--time") && (args.Has("--frames") || args.Has("--movie")))
  {
    error = "--time is for one picture; --frames and --movie render the whole clip";
  }
  if (error.empty() && args.Has("--weights") && args.Has("--dominant"))
  {
    error = "--weights and --dominant are exclusive";
  }
  if (error.empty() && args.Has("--gpu") && (args.Has("--weights") || args.Has("--dominant")))
  {
    error = "--gpu draws the skin itself; --weights and --dominant colour the CPU-skinned mesh";
  }
  const std::string view = args.Get("--view");
  if (error.empty() && args.Has("--view") && view != "front" && view != "side" && view != "top" &&
    view != "iso")
  {
    error = "--view expects front, side, top or iso, got '" + view + "'";
  }
  if (error.empty() && args.Has("--follow") && !(args.Has("--frames") || args.Has("--movie")))
  {
    error = "--follow moves the camera from frame to frame: give --frames DIR or --movie OUT.ogv";
  }
  int method = vtkSkinningFilter::LINEAR;
  if (error.empty() && args.Has("--method"))
  {
    ParseSkinningMethod(args.Get("--method"), method, error);
  }
  int width = 800, height = 600;
  if (error.empty() && args.Has("--size") && !ParseSize(args.Get("--size"), width, height))
  {
    error = "--size expects WxH between 16x16 and 8192x8192, got '" + args.Get("--size") + "'";
  }
  double time = 0, fps = 24;
  const bool timed = args.Has("--time");
  if (error.empty() && timed)
  {
    args.GetNumber("--time", time, error);
  }
  if (error.empty() && args.Has("--fps") && args.GetNumber("--fps", fps, error) && !(fps > 0))
  {
    error = "--fps must be positive";
  }
  if (!error.empty())
  {
    return UsageError("render", RenderUsage, error);
  }
#ifndef ARMATURE_HAVE_OGG_THEORA
  if (args.Has("--movie"))
  {
    return Fail("render", "this build has no movie writer (VTK::IOOggTheora was not found)");
  }
#endif

  // VTK aborts the process when GLX finds no display: check first, and say what to do.
  error = CheckDisplay();
  if (!error.empty())
  {
    return Fail("render", error);
  }

  ErrorCapture errors;
  Scene scene;
  const bool allFrames = args.Has("--frames") || args.Has("--movie");
  error = LoadScene(args.Positional, args.Get("--clip"), !timed && !allFrames, scene, errors);
  if (!error.empty())
  {
    return Fail("render", error);
  }
  if (!scene.Posed.empty())
  {
    // A posed mesh is one pose: nothing to sample, nothing to skin.
    const char* const timeOptions[] = { "--time", "--frames", "--movie", "--clip", "--gpu" };
    for (const char* option : timeOptions)
    {
      if (args.Has(option))
      {
        return Fail("render",
          args.Positional[0] + " is already posed (" + scene.Posed + "): it is drawn as is, so " +
            option + " does not apply; give its bind-pose mesh (or the glTF file) instead");
      }
    }
    if (!scene.SkeletonSource &&
      (args.Has("--skeleton") || args.Has("--labels") || args.Has("--weights") ||
        args.Has("--dominant")))
    {
      return Fail("render",
        "--skeleton, --labels, --weights and --dominant need the skeleton of the posed mesh: "
        "give MESH.vtp SKELETON.vtp");
    }
  }
  const bool weights = args.Has("--weights") || args.Has("--dominant");
  if (weights && !scene.MeshSource)
  {
    return Fail("render", "--weights and --dominant need a skinned mesh, not a skeleton alone");
  }
  const bool gpu = args.Has("--gpu");
  if (gpu && !scene.MeshSource)
  {
    return Fail("render", "--gpu skins a mesh: give a character or a mesh with its skeleton");
  }
  if (scene.Skinning)
  {
    scene.Skinning->SetMethod(method); // every vtkSkinningFilter of the scene
  }
  // A skeleton alone is drawn as bones; a posed mesh given with its skeleton shows both.
  const bool drawSkeleton = args.Has("--skeleton") || args.Has("--labels") || !scene.MeshSource ||
    (!scene.Posed.empty() && scene.SkeletonSource);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<vtkRenderer> renderer;
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.12, 0.13, 0.15);
  renderer->SetBackground2(0.36, 0.38, 0.43);
  renderer->UseFXAAOn();
  window->AddRenderer(renderer);

  // What the bounds of the animation are computed from (the mapper inputs).
  std::vector<vtkAlgorithm*> bounded;
  vtkNew<vtkSkinWeightRepresentation> weightDisplay;
  vtkNew<vtkDataSetSurfaceFilter> surface;
  vtkNew<vtkCompositePolyDataMapper2> meshMapper;
  vtkNew<vtkActor> mesh;
  // --gpu: the bind-pose surface (blocks merged into one polydata, the influence arrays kept)
  // drawn by vtkSkinnedPolyDataMapper with the scene's skeleton.
  vtkNew<vtkCompositeDataGeometryFilter> bindBlocks;
  vtkNew<vtkDataSetSurfaceFilter> bindSurface;
  vtkNew<vtkSkinnedPolyDataMapper> gpuMapper;
  vtkNew<vtkPolyData> bindMesh;
  const double meshOpacity = drawSkeleton ? (weights ? 0.55 : 0.35) : 1.0;
  if (scene.MeshSource && weights)
  {
    weightDisplay->SetInputConnection(scene.MeshSource->GetOutputPort(0));
    weightDisplay->SetSkeletonConnection(scene.SkeletonSource->GetOutputPort(scene.SkeletonPort));
    errors.Watch(weightDisplay->GetColoring());
    if (args.Has("--dominant"))
    {
      weightDisplay->SetColorModeToDominantJoint();
    }
    else if (IsIndex(args.Get("--weights")))
    {
      weightDisplay->SetJointIndex(std::atoi(args.Get("--weights").c_str()));
    }
    else
    {
      weightDisplay->SetJointName(args.Get("--weights").c_str());
    }
    weightDisplay->GetActor()->GetProperty()->SetOpacity(meshOpacity);
    renderer->AddViewProp(weightDisplay);
    bounded.push_back(weightDisplay->GetColoring());
  }
  else if (scene.MeshSource)
  {
    surface->SetInputConnection(scene.MeshSource->GetOutputPort(0));
    meshMapper->SetInputConnection(surface->GetOutputPort());
    meshMapper->ScalarVisibilityOff();
    mesh->SetMapper(meshMapper);
    if (gpu)
    {
      vtkAlgorithmOutput* bind = scene.BindMesh->GetOutputPort(scene.BindMeshPort);
      if (scene.Reader)
      {
        bindBlocks->SetInputConnection(bind);
        bind = bindBlocks->GetOutputPort();
      }
      bindSurface->SetInputConnection(bind);
      // The bind pose does not change with time: hand the mapper a copy, so the reader's
      // re-execution at every time step does not re-upload the mesh.
      bindSurface->Update();
      if (errors.Failed())
      {
        return Fail("render", errors.Message("cannot read the input"));
      }
      bindMesh->DeepCopy(bindSurface->GetOutput());
      gpuMapper->SetInputData(bindMesh);
      gpuMapper->SetSkeletonConnection(scene.SkeletonSource->GetOutputPort(scene.SkeletonPort));
      gpuMapper->SetMethod(method == vtkSkinningFilter::DUAL_QUATERNION
          ? vtkSkinnedPolyDataMapper::DUAL_QUATERNION
          : vtkSkinnedPolyDataMapper::LINEAR);
      gpuMapper->ScalarVisibilityOff();
      errors.Watch(gpuMapper);
      mesh->SetMapper(gpuMapper);
      scene.Description += ", skinned on the GPU";
    }
    vtkProperty* p = mesh->GetProperty();
    p->SetColor(0.85, 0.78, 0.72);
    p->SetSpecular(0.25);
    p->SetSpecularPower(20);
    p->SetOpacity(meshOpacity);
    if (meshOpacity < 1)
    {
      p->BackfaceCullingOn(); // one layer of skin over the bones
    }
    // A glTF file's materials, one actor per block (each has its own textures), unless
    // --no-materials asks for the plain look.
    // A .vtm of the reader's mesh carries the same materials, and the images in its field data.
    if ((scene.Reader || HasMaterials(scene.Blocks)) && !args.Has("--no-materials"))
    {
      if (scene.Reader)
      {
        scene.Reader->Update(0);
      }
      if (errors.Failed())
      {
        return Fail("render", errors.Message("cannot read the input"));
      }
      auto material = vtkSmartPointer<vtkGLTFMaterial>::New();
      errors.Watch(material);
      material->SetReader(scene.Reader);
      vtkMultiBlockDataSet* blocks =
        scene.Reader ? scene.Reader->GetMeshOutput() : scene.Blocks.Get();
      material->SetImages(blocks);
      scene.Keep.push_back(material);
      std::set<std::string> reported;
      for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
      {
        // The block's mapper first: Apply(block, actor) sets its colouring (COLOR_0). Each
        // block goes through vtkGLTFMaterialArrays (its material's texcoord set and tangents
        // active, as VTK 9.1 draws them).
        auto arrays = vtkSmartPointer<vtkGLTFMaterialArrays>::New();
        errors.Watch(arrays);
        auto actor = vtkSmartPointer<vtkActor>::New();
        if (gpu)
        {
          auto bind = vtkSmartPointer<vtkPolyData>::New();
          bind->DeepCopy(vtkPolyData::SafeDownCast(blocks->GetBlock(b)));
          arrays->SetInputData(bind);
          auto blockMapper = vtkSmartPointer<vtkSkinnedPolyDataMapper>::New();
          blockMapper->SetInputConnection(arrays->GetOutputPort());
          blockMapper->SetSkeletonConnection(
            scene.SkeletonSource->GetOutputPort(scene.SkeletonPort));
          blockMapper->SetMethod(gpuMapper->GetMethod());
          blockMapper->ScalarVisibilityOff();
          errors.Watch(blockMapper);
          actor->SetMapper(blockMapper);
          scene.Keep.insert(scene.Keep.end(), { bind, blockMapper });
        }
        else
        {
          auto extract = vtkSmartPointer<vtkExtractBlock>::New();
          extract->SetInputConnection(scene.MeshSource->GetOutputPort(0));
          extract->AddIndex(b + 1); // the flat index of block b
          arrays->SetInputConnection(extract->GetOutputPort());
          auto blockMapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
          blockMapper->SetInputConnection(arrays->GetOutputPort());
          blockMapper->ScalarVisibilityOff();
          actor->SetMapper(blockMapper);
          scene.Keep.insert(scene.Keep.end(), { extract, blockMapper });
        }
        scene.Keep.push_back(arrays);
        auto property = vtkSmartPointer<vtkProperty>::New();
        actor->SetProperty(property);
        material->Apply(blocks->GetBlock(b), actor);
        const std::string notes = material->GetNotes();
        for (std::size_t at = 0; !notes.empty() && at != std::string::npos;)
        {
          const std::size_t end = notes.find('\n', at);
          const std::string line = "block '" + BlockName(blocks, b) +
            "': " + notes.substr(at, end == std::string::npos ? end : end - at);
          if (reported.insert(line).second)
          {
            std::cerr << "armature render: warning: " << line << "\n";
          }
          at = end == std::string::npos ? end : end + 1;
        }
        if (meshOpacity < 1)
        {
          property->SetOpacity(std::min(property->GetOpacity(), meshOpacity));
          property->BackfaceCullingOn();
          actor->ForceOpaqueOff();
          actor->ForceTranslucentOn();
        }
        renderer->AddActor(actor);
        scene.Keep.push_back(actor);
      }
      scene.Description += ", with its materials";
    }
    else
    {
      renderer->AddActor(mesh);
    }
    bounded.push_back(surface);
  }
  vtkNew<vtkSkeletonRepresentation> skeleton;
  if (drawSkeleton)
  {
    skeleton->SetInputConnection(scene.SkeletonSource->GetOutputPort(scene.SkeletonPort));
    skeleton->SetLabelVisibility(args.Has("--labels"));
    if (!allLabels)
    {
      skeleton->GetGlyphFilter()->SetLabeledJointsToMajor(); // roots, leaves and branchings
    }
    if (scene.Reader)
    {
      scene.Reader->UpdateInformation();
      if (errors.Failed())
      {
        return Fail("render", errors.Message("cannot read the input"));
      }
      skeleton->GetGlyphFilter()->HideNonSkinJoints(scene.Reader);
    }
    errors.Watch(skeleton->GetGlyphFilter());
    renderer->AddViewProp(skeleton);
    bounded.push_back(skeleton->GetGlyphFilter());
  }
  if (meshOpacity < 1)
  {
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
  }

  vtkNew<vtkSkeletonAnimationPlayer> player;
  player->SetRenderWindow(window);
  player->SetTimeSource(scene.TimeSource);
  player->SetFrameRate(fps);
  const bool animated = player->UpdateTimeInformation();
  if (errors.Failed())
  {
    return Fail("render", errors.Message("cannot read the input"));
  }
  double range[2];
  player->GetTimeRange(range);
  if (!timed)
  {
    time = range[0];
  }
  const std::string held = timed && animated ? CheckClipTime("render", time, range) : std::string();

  // One camera for every frame: the union of the bounds of every frame shown, computed before
  // rendering, from the CPU-skinned mesh also with --gpu (exact, so both draw with the same
  // camera), seen from --view (default: the front, +z with y up as glTF characters face, a
  // little from the side and above). --follow frames the largest frame instead and moves the
  // camera with the centre of each frame's bounds.
  vtkBoundingBox box;
  const int frames = player->GetNumberOfFrames();
  std::vector<double> sampleTimes;
  if (allFrames)
  {
    for (int i = 0; i < frames; ++i)
    {
      sampleTimes.push_back(player->GetFrameTime(i));
    }
  }
  else
  {
    sampleTimes.push_back(time);
  }
  Follow follow;
  follow.Renderer = renderer;
  double extent[3] = { 0, 0, 0 }; // the largest half-size over the frames
  for (double t : sampleTimes)
  {
    vtkBoundingBox frameBox;
    for (vtkAlgorithm* a : bounded)
    {
      a->UpdateTimeStep(t);
      if (errors.Failed())
      {
        return Fail("render", errors.Message("the pipeline failed"));
      }
      MergeBounds(a->GetOutputDataObject(0), frameBox);
    }
    if (!frameBox.IsValid())
    {
      continue;
    }
    box.AddBox(frameBox);
    double c[3], l[3];
    frameBox.GetCenter(c);
    frameBox.GetLengths(l);
    follow.Centers.push_back({ c[0], c[1], c[2] });
    for (int k = 0; k < 3; ++k)
    {
      extent[k] = std::max(extent[k], l[k] / 2);
    }
  }
  if (!box.IsValid())
  {
    return Fail("render", "nothing to draw: the input is empty");
  }
  double bounds[6];
  box.GetBounds(bounds);
  const bool following = args.Has("--follow") && follow.Centers.size() == sampleTimes.size();
  const double fill = weights ? 0.7 : 0.95; // the legend takes the right of the picture
  if (following)
  {
    const std::array<double, 3>& c0 = follow.Centers.front();
    const double first[6] = { c0[0] - extent[0],
      c0[0] + extent[0],
      c0[1] - extent[1],
      c0[1] + extent[1],
      c0[2] - extent[2],
      c0[2] + extent[2] };
    AimCamera(renderer, view, first, fill);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->GetFocalPoint(follow.FocalPoint);
    camera->GetPosition(follow.Position);
    std::copy(bounds, bounds + 6, follow.Bounds);
    follow.Aim(0);
  }
  else
  {
    AimCamera(renderer, view, bounds, fill);
  }
  if (weights)
  {
    // The legend takes the right of the picture: draw the character left of centre.
    renderer->GetActiveCamera()->SetWindowCenter(0.25, 0.0);
  }

  // Long renders report progress on stderr, every tenth of the frames.
  struct Progress
  {
    int Frames;
    int Last = -1;
  } progress{ frames };
  vtkNew<vtkCallbackCommand> onProgress;
  if (allFrames)
  {
    onProgress->SetClientData(&progress);
    onProgress->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        auto* p = static_cast<Progress*>(data);
        const int frame = static_cast<vtkSkeletonAnimationPlayer*>(caller)->GetCurrentFrame() + 1;
        const int tenth = (10 * frame) / p->Frames;
        if (p->Frames >= 10 && tenth != p->Last)
        {
          p->Last = tenth;
          std::cerr << "armature render: frame " << frame << "/" << p->Frames << "\n";
        }
      });
    player->AddObserver(vtkCommand::ProgressEvent, onProgress);
  }
  vtkNew<vtkCallbackCommand> onFrame; // --follow: after frame i, aim at frame i + 1
  if (following)
  {
    onFrame->SetClientData(&follow);
    onFrame->SetCallback(
      [](vtkObject* caller, unsigned long, void* data, void*)
      {
        const int frame = static_cast<vtkSkeletonAnimationPlayer*>(caller)->GetCurrentFrame();
        static_cast<Follow*>(data)->Aim(frame + 1);
      });
    player->AddObserver(vtkCommand::ProgressEvent, onFrame);
  }
  if (args.Has("--frames"))
  {
    const std::string dir = args.Get("--frames");
    if (player->WriteFrames(dir.c_str(), "frame") < 0 || errors.Failed())
    {
      return Fail("render", errors.Message("cannot write the frames to " + dir));
    }
    std::cout << "wrote " << frames << " frames (" << HumanNumber(range[0]) << " to "
              << HumanNumber(range[1]) << " s at " << HumanNumber(fps) << " fps) of "
              << scene.Description << " to " << dir << "\n";
  }
#ifdef ARMATURE_HAVE_OGG_THEORA
  if (args.Has("--movie"))
  {
    if (following)
    {
      follow.Aim(0);
    }
    const std::string movie = args.Get("--movie");
    vtkNew<vtkOggTheoraWriter> writer;
    writer->SetFileName(movie.c_str());
    writer->SetRate(std::max(1, static_cast<int>(std::lround(fps))));
    writer->SetQuality(2);
    errors.Watch(writer);
    if (!player->WriteMovie(writer) || errors.Failed())
    {
      return Fail("render", errors.Message("cannot write the movie " + movie));
    }
    std::cout << "wrote " << frames << " frames of " << scene.Description << " to " << movie
              << "\n";
  }
#endif
  if (args.Has("-o"))
  {
    const std::string out = args.Get("-o");
    if (Extension(out) != ".png")
    {
      return Fail("render", "-o writes a PNG image: give a .png file name");
    }
    const std::string folder = vtksys::SystemTools::GetFilenamePath(out);
    if (!folder.empty() && !vtksys::SystemTools::MakeDirectory(folder))
    {
      return Fail("render", "cannot create the folder " + folder);
    }
    if (following)
    {
      follow.Aim(0);
    }
    player->SetAnimationTime(time);
    if (errors.Failed() || !player->WriteImage(out.c_str()))
    {
      return Fail("render", errors.Message("cannot write " + out));
    }
    if (args.Has("--scene-out"))
    {
      // For the tests, not in the usage: what the picture drew (the mesh and the skeleton at
      // the picture's time), so that its geometry can be compared, not only its pixels.
      const std::string dir = args.Get("--scene-out");
      vtksys::SystemTools::MakeDirectory(dir);
      if (scene.MeshSource)
      {
        vtkSmartPointer<vtkDataObject> meshOut = bounded.front()->GetOutputDataObject(0);
        if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(meshOut))
        {
          meshOut = AppendBlocks(blocks);
        }
        if (!WriteDataObject(meshOut, dir + "/mesh.vtp", error))
        {
          return Fail("render", error);
        }
      }
      if (scene.SkeletonSource &&
        !WriteDataObject(scene.SkeletonSource->GetOutputDataObject(scene.SkeletonPort),
          dir + "/skeleton.vtp",
          error))
      {
        return Fail("render", error);
      }
    }
    std::cout << "wrote " << out << " (" << scene.Description;
    if (scene.Posed.empty() && animated)
    {
      std::cout << " at t = " << HumanNumber(time) << held;
    }
    else if (scene.Posed.empty() && vtkSkeletonReader::SafeDownCast(scene.SkeletonSource))
    {
      std::cout << ", its stored pose"; // a skeleton .vtp without --time
    }
    std::cout << ")\n";
  }
  return 0;
}

} // namespace cli
} // namespace armature
