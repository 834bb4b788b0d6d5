// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// `armature info FILE.gltf|.glb [--json]`: what vtkGLTFCharacterReader makes of a glTF
// character: the skeleton (hierarchy, skin joints, rigid mesh nodes and the ancestors kept with
// them), the skins, every block of the mesh output (skinned or rigid, its node, mesh, skin or
// joint, material, morph targets), the materials and images, the clips with their time ranges,
// and the morph-target weight channels.
#include "ArmatureGLTFCommands.h"

#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"

#include "vtkGLTFCharacterReader.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <iostream>
#include <set>
#include <utility>
#include <vector>

namespace armature
{
namespace cli
{

namespace
{

struct Joint
{
  std::string Name;
  int Parent = -1;
  int Node = -1;
  bool InSkin = false;
  std::vector<int> Children;
};

/// A glTF index for JSON: the number, or null for -1.
std::string OrNull(int index)
{
  return index < 0 ? std::string("null") : std::to_string(index);
}

} // namespace

bool IsGLTFFile(const std::string& path)
{
  const std::string ext = Extension(path);
  return ext == ".gltf" || ext == ".glb";
}

int GLTFInfo(const std::string& file, bool json)
{
  ErrorCapture errors;
  vtkNew<vtkGLTFCharacterReader> reader;
  errors.Watch(reader);
  errors.Watch(reader->GetExecutive());
  reader->SetFileName(file.c_str());
  reader->SetActiveClip(-1); // the rest pose is enough to list the joints
  if (!reader->Update(1, nullptr) || errors.Failed())
  {
    return Fail("info", errors.Message("cannot read glTF file " + file));
  }
  vtkPolyData* skeleton = reader->GetSkeletonOutput();
  auto* names =
    vtkStringArray::SafeDownCast(skeleton->GetPointData()->GetAbstractArray("JointName"));
  vtkDataArray* parents = skeleton->GetPointData()->GetArray("JointParent");
  vtkDataArray* nodes = skeleton->GetPointData()->GetArray("GLTFNode");
  const int n = static_cast<int>(skeleton->GetNumberOfPoints());
  std::vector<Joint> joints(static_cast<std::size_t>(n));
  std::vector<int> roots;
  for (int j = 0; j < n; ++j)
  {
    Joint& joint = joints[static_cast<std::size_t>(j)];
    joint.Name = names->GetValue(j);
    joint.Parent = static_cast<int>(parents->GetComponent(j, 0));
    joint.Node = nodes ? static_cast<int>(nodes->GetComponent(j, 0)) : -1;
  }
  for (int j = 0; j < n; ++j)
  {
    const int p = joints[static_cast<std::size_t>(j)].Parent;
    (p < 0 ? roots : joints[static_cast<std::size_t>(p)].Children).push_back(j);
  }
  const int skins = reader->GetNumberOfSkins();
  std::vector<std::vector<int>> skinJoints(static_cast<std::size_t>(skins));
  for (int s = 0; s < skins; ++s)
  {
    vtkNew<vtkIdList> ids;
    reader->GetSkinJoints(s, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const int j = static_cast<int>(ids->GetId(k));
      skinJoints[static_cast<std::size_t>(s)].push_back(j);
      if (j >= 0 && j < n)
      {
        joints[static_cast<std::size_t>(j)].InSkin = true;
      }
    }
  }
  const std::vector<ClipSummary> clipKeys = SummarizeClips(skeleton->GetFieldData());
  const int clips = reader->GetNumberOfClips();
  const int animations = reader->GetNumberOfAnimations();
  std::vector<int> clipOfAnimation(static_cast<std::size_t>(animations), -1);
  for (int c = 0; c < clips; ++c)
  {
    const int a = reader->GetClipAnimationIndex(c);
    if (a >= 0 && a < animations)
    {
      clipOfAnimation[static_cast<std::size_t>(a)] = c;
    }
  }
  const int primitives = reader->GetNumberOfPrimitives();
  int morphTargets = 0;
  int rigid = 0;
  for (int p = 0; p < primitives; ++p)
  {
    morphTargets += reader->GetPrimitiveNumberOfMorphTargets(p);
    rigid += reader->GetPrimitiveIsRigid(p) ? 1 : 0;
  }

  if (json)
  {
    std::cout << "{\"type\": \"gltf\", \"file\": " << JsonString(file) << ", \"joints\": [";
    for (int j = 0; j < n; ++j)
    {
      const Joint& joint = joints[static_cast<std::size_t>(j)];
      std::cout << (j ? ", " : "") << "{\"index\": " << j
                << ", \"name\": " << JsonString(joint.Name) << ", \"parent\": " << joint.Parent
                << ", \"node\": " << joint.Node
                << ", \"skin_joint\": " << (joint.InSkin ? "true" : "false") << "}";
    }
    std::cout << "], \"roots\": [";
    for (std::size_t r = 0; r < roots.size(); ++r)
    {
      std::cout << (r ? ", " : "") << roots[r];
    }
    std::cout << "], \"skins\": [";
    for (int s = 0; s < skins; ++s)
    {
      std::cout << (s ? ", " : "") << "{\"name\": " << JsonString(reader->GetSkinName(s))
                << ", \"joints\": [";
      const auto& sj = skinJoints[static_cast<std::size_t>(s)];
      for (std::size_t k = 0; k < sj.size(); ++k)
      {
        std::cout << (k ? ", " : "") << sj[k];
      }
      std::cout << "]}";
    }
    std::cout << "], \"primitives\": [";
    for (int p = 0; p < primitives; ++p)
    {
      std::cout << (p ? ", " : "") << "{\"name\": " << JsonString(reader->GetPrimitiveName(p))
                << ", \"points\": " << reader->GetPrimitiveNumberOfPoints(p)
                << ", \"influence_sets\": " << reader->GetPrimitiveNumberOfInfluenceSets(p)
                << ", \"morph_targets\": " << reader->GetPrimitiveNumberOfMorphTargets(p)
                << ", \"node\": " << reader->GetPrimitiveNode(p)
                << ", \"mesh\": " << reader->GetPrimitiveMesh(p)
                << ", \"primitive\": " << reader->GetPrimitiveIndexInMesh(p)
                << ", \"rigid\": " << (reader->GetPrimitiveIsRigid(p) ? "true" : "false")
                << ", \"skin\": " << OrNull(reader->GetPrimitiveSkin(p))
                << ", \"joint\": " << OrNull(reader->GetPrimitiveJoint(p))
                << ", \"material\": " << OrNull(reader->GetPrimitiveMaterial(p))
                << ", \"morph_target_names\": [";
      for (int t = 0; t < reader->GetPrimitiveNumberOfMorphTargets(p); ++t)
      {
        const std::string name = reader->GetPrimitiveMorphTargetName(p, t);
        std::cout << (t ? ", " : "") << (name.empty() ? "null" : JsonString(name));
      }
      std::cout << "]}";
    }
    std::cout << "], \"clips\": [";
    for (int c = 0; c < clips; ++c)
    {
      double range[2];
      reader->GetClipTimeRange(c, range);
      const long long keys =
        c < static_cast<int>(clipKeys.size()) ? clipKeys[static_cast<std::size_t>(c)].Keys : 0;
      std::cout << (c ? ", " : "") << "{\"name\": " << JsonString(reader->GetClipName(c))
                << ", \"animation\": " << reader->GetClipAnimationIndex(c)
                << ", \"channels\": " << reader->GetClipNumberOfChannels(c)
                << ", \"keys\": " << keys << ", \"time_range\": [" << JsonNumber(range[0]) << ", "
                << JsonNumber(range[1])
                << "], \"morph_weight_channels\": " << reader->GetClipNumberOfMorphWeightChannels(c)
                << "}";
    }
    std::cout << "], \"animations\": [";
    for (int a = 0; a < animations; ++a)
    {
      const int clip = clipOfAnimation[static_cast<std::size_t>(a)];
      std::cout << (a ? ", " : "") << "{\"name\": " << JsonString(reader->GetAnimationName(a))
                << ", \"clip\": " << (clip < 0 ? std::string("null") : std::to_string(clip))
                << ", \"morph_weight_channels\": "
                << reader->GetAnimationNumberOfMorphWeightChannels(a) << "}";
    }
    std::cout << "], \"materials\": [";
    for (int m = 0; m < reader->GetNumberOfMaterials(); ++m)
    {
      std::cout << (m ? ", " : "") << JsonString(reader->GetMaterialName(m));
    }
    std::cout << "], \"images\": [";
    for (int i = 0; i < reader->GetNumberOfImages(); ++i)
    {
      std::cout << (i ? ", " : "") << "{\"name\": " << JsonString(reader->GetImageName(i))
                << ", \"decoded\": " << (reader->GetImage(i) ? "true" : "false") << "}";
    }
    std::cout << "], \"morph_targets\": " << morphTargets << ", \"rigid_primitives\": " << rigid
              << "}\n";
    return 0;
  }

  std::cout << file << ": glTF character, " << n << " joints (" << roots.size()
            << (roots.size() == 1 ? " root" : " roots") << "), " << skins
            << (skins == 1 ? " skin, " : " skins, ") << primitives
            << (primitives == 1 ? " primitive" : " primitives")
            << (rigid > 0 ? " (" + std::to_string(rigid) + " rigid), " : std::string(", ")) << clips
            << (clips == 1 ? " clip" : " clips") << "\n";
  std::cout << "joints (* not used by a skin: a rigid mesh's node or an ancestor that joints "
               "depend on):\n";
  std::vector<std::pair<int, int>> stack;
  for (auto r = roots.rbegin(); r != roots.rend(); ++r)
  {
    stack.emplace_back(*r, 0);
  }
  while (!stack.empty())
  {
    const auto [j, depth] = stack.back();
    stack.pop_back();
    const Joint& joint = joints[static_cast<std::size_t>(j)];
    std::cout << "  " << std::string(2 * static_cast<std::size_t>(std::min(depth, 40)), ' ') << "["
              << j << "] " << joint.Name << (skins > 0 && !joint.InSkin ? " *" : "") << " (node "
              << joint.Node << ")\n";
    for (auto c = joint.Children.rbegin(); c != joint.Children.rend(); ++c)
    {
      stack.emplace_back(*c, depth + 1);
    }
  }
  for (int s = 0; s < skins; ++s)
  {
    const std::string name = reader->GetSkinName(s);
    std::cout << "skin " << s << (name.empty() ? "" : " '" + name + "'") << ": "
              << skinJoints[static_cast<std::size_t>(s)].size() << " joints\n";
  }
  for (int p = 0; p < primitives; ++p)
  {
    std::cout << "primitive " << p << " '" << reader->GetPrimitiveName(p) << "' (";
    const int node = reader->GetPrimitiveNode(p);
    if (reader->GetPrimitiveIsRigid(p))
    {
      const int joint = reader->GetPrimitiveJoint(p);
      std::cout << "rigid on joint " << joint << " '"
                << (joint >= 0 && joint < n ? joints[static_cast<std::size_t>(joint)].Name : "")
                << "', node " << node;
    }
    else
    {
      std::cout << "skinned by skin " << reader->GetPrimitiveSkin(p) << ", node " << node;
    }
    const int material = reader->GetPrimitiveMaterial(p);
    std::cout << ", mesh " << reader->GetPrimitiveMesh(p) << " primitive "
              << reader->GetPrimitiveIndexInMesh(p) << ", "
              << (material >= 0 ? "material " + std::to_string(material) : "no material")
              << (material >= 0 && reader->GetMaterialName(material) &&
                       *reader->GetMaterialName(material)
                     ? " '" + std::string(reader->GetMaterialName(material)) + "'"
                     : std::string())
              << "): " << reader->GetPrimitiveNumberOfPoints(p) << " points, "
              << reader->GetPrimitiveNumberOfInfluenceSets(p)
              << " influence set(s) (JOINTS_n/WEIGHTS_n)";
    if (reader->GetPrimitiveNumberOfMorphTargets(p) > 0)
    {
      std::cout << ", " << reader->GetPrimitiveNumberOfMorphTargets(p) << " morph targets";
      // Their names (mesh.extras.targetNames), when the mesh has one per target.
      std::string names;
      for (int t = 0; t < reader->GetPrimitiveNumberOfMorphTargets(p); ++t)
      {
        const std::string name = reader->GetPrimitiveMorphTargetName(p, t);
        names += (t ? ", '" : "'") + name + "'";
      }
      if (*reader->GetPrimitiveMorphTargetName(p, 0))
      {
        std::cout << " (" << names << ")";
      }
    }
    std::cout << "\n";
  }
  if (primitives == 0)
  {
    std::cout << "no mesh (a bare skeleton)\n";
  }
  for (int i = 0; i < reader->GetNumberOfImages(); ++i)
  {
    const std::string name = reader->GetImageName(i);
    std::cout << "image " << i << (name.empty() ? "" : " '" + name + "'") << ": ";
    if (vtkImageData* image = reader->GetImage(i))
    {
      int dims[3];
      image->GetDimensions(dims);
      std::cout << dims[0] << " x " << dims[1] << ", " << image->GetNumberOfScalarComponents()
                << " channel(s)\n";
    }
    else
    {
      std::cout << "cannot be used (see the warning)\n";
    }
  }
  if (clips == 0)
  {
    std::cout << "clips: none (bind pose)\n";
  }
  for (int c = 0; c < clips; ++c)
  {
    double range[2];
    reader->GetClipTimeRange(c, range);
    const long long keys =
      c < static_cast<int>(clipKeys.size()) ? clipKeys[static_cast<std::size_t>(c)].Keys : 0;
    std::cout << "clip " << c << " '" << reader->GetClipName(c) << "' (animation "
              << reader->GetClipAnimationIndex(c) << "): " << reader->GetClipNumberOfChannels(c)
              << " channels, " << keys << " keys, time " << HumanNumber(range[0]) << " to "
              << HumanNumber(range[1]);
    if (reader->GetClipNumberOfMorphWeightChannels(c) > 0)
    {
      std::cout << ", " << reader->GetClipNumberOfMorphWeightChannels(c)
                << " of them morph-target weights";
    }
    std::cout << "\n";
  }
  for (int a = 0; a < animations; ++a)
  {
    if (clipOfAnimation[static_cast<std::size_t>(a)] < 0)
    {
      std::cout << "animation " << a << " '" << reader->GetAnimationName(a)
                << "': " << reader->GetAnimationNumberOfMorphWeightChannels(a)
                << " morph-target weight channel(s), no joint channels: not a clip\n";
    }
  }
  if (morphTargets > 0)
  {
    std::cout << "morph targets: " << morphTargets << " (applied by the skinning filter)\n";
  }
  return 0;
}

} // namespace cli
} // namespace armature
