// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// armature: inspect, skin and pose skeletal characters from the command line.
#include "ArmatureCLIUtilities.h"
#include "ArmatureCommands.h"

#include <cstring>
#include <iostream>

namespace
{
void Usage(std::ostream& os)
{
  os
    << "usage: armature <command> [arguments]\n"
       "\n"
       "commands:\n"
       "  info FILE [--json]\n"
       "      joints, hierarchy, clips and time range of a skeleton (.vtp), of a BVH take\n"
       "      (.bvh: channels, frames, frame time), or the influence statistics of a skinned\n"
       "      mesh (.vtp, .vtu; .vtm block by block); for a glTF character (.gltf, .glb):\n"
       "      skins, joints, clips and their time ranges, morph targets and morph-target weight\n"
       "      channels\n"
       "  skin MESH.vtp|.vtu|.vtm SKELETON.vtp -o|--mesh-out OUT.vtp|.vtu|.vtm [--time T]\n"
       "       [--no-normalize] [--method linear|dualquat]\n"
       "      skins the mesh with the skeleton (posed at time T of its stored clip), by linear\n"
       "      blending (default) or dual quaternions\n"
       "  pose FILE.gltf|.glb [--time T] [--clip K|NAME] [-o|--mesh-out MESH.vtp|.vtm]\n"
       "       [--skeleton-out S.vtp]\n"
       "       [--method linear|dualquat]\n"
       "      the character at time T of a clip (default: the first; --clip none: bind pose):\n"
       "      the skinned mesh (.vtp: primitives appended, .vtm: one block each) and/or the\n"
       "      posed skeleton\n"
       "  pose FILE.bvh -o|--skeleton-out S.vtp [--time T] [--scale S] [--up y|z] [--nearest]\n"
       "      the BVH take's skeleton at time T (slerp between frames; --nearest: the nearest\n"
       "      frame), with the take stored as a clip; --scale for units, --up z for Z-up files\n"
       "  render [FILE | MESH SKELETON.vtp] -o OUT.png [--time T | --frames DIR [--fps N]]\n"
       "         [--movie OUT.ogv] [--size WxH] [--skeleton] [--labels [all]] [--weights JOINT |\n"
       "         --dominant] [--clip K|NAME] [--method linear|dualquat] [--gpu]\n"
       "         [--no-materials] [--view front|side|top|iso] [--follow]\n"
       "      renders off screen a glTF character or scene (.gltf, .glb: every mesh, with the\n"
       "      file's colours and textures unless --no-materials), a mesh skinned by a\n"
       "      skeleton, a skeleton (.vtp: its own pose, or its clip at --time), a BVH take\n"
       "      (.bvh) or a posed mesh (drawn as is); no FILE: the bundled character (RiggedFigure,\n"
       "      CC-BY 4.0 Cesium). --skeleton draws the bones over the semi-transparent mesh,\n"
       "      --weights colours the mesh by one joint's weight, --dominant by its dominant\n"
       "      joint; --frames writes every frame (DIR/frame_NNNN.png), --movie an Ogg Theora\n"
       "      movie; --method skins by linear blending (default) or dual quaternions, --gpu\n"
       "      skins in the vertex shader (vtkSkinnedPolyDataMapper) instead of on the CPU;\n"
       "      --frames/--movie frame every frame, --follow moves the camera with the figure,\n"
       "      --view picks the side it is seen from; --labels names the major joints, --labels\n"
       "      all every joint\n"
       "  ik SKELETON.vtp|.bvh|CHARACTER.gltf|.glb --effector NAME --target X,Y,Z [--root NAME |\n"
       "     --chain-length N] [--solver ccd|fabrik|two-bone] [--iterations N] [--tolerance E]\n"
       "     [--pole X,Y,Z] [--max-step DEG] [--no-limits] [--time T] -o|--skeleton-out S.vtp\n"
       "     [--mesh-out MESH.vtp|.vtm]\n"
       "      moves the effector joint onto the target (world space) by rotating its chain (from\n"
       "      --root, default: up to the skeleton's root; two-bone: --root is the upper joint,\n"
       "      default the effector's grandparent, --pole a point the middle joint bends toward);\n"
       "      --tolerance is an absolute distance (default 1e-3); joint limit arrays are honoured\n"
       "      unless --no-limits. On a glTF character at time T (default: the clip's start), the\n"
       "      skinned mesh too (--mesh-out). Prints the distance and whether it was reached\n"
       "  retarget MOTION.bvh|.gltf|.glb|.vtp CHARACTER.gltf|.glb|.vtp -o OUT.glb|.gltf|.bvh\n"
       "           [--map FILE] [--print-map] [--clip K|NAME] [--fps N] [--root-scale K |\n"
       "           --in-place]\n"
       "      the motion drives the character: the joint map is found from the two skeletons\n"
       "      (the same names, else hips, spine, chest, neck, head and limbs from the hierarchy\n"
       "      and rest positions) or read from --map (SOURCE -> TARGET lines; --print-map writes\n"
       "      one to edit); the root travels scaled by the ratio of hip heights (--root-scale K,\n"
       "      --in-place: 0), the take turned to the character's facing; an animated glTF with\n"
       "      the character's mesh, or a BVH take, sampled at the motion's frames or --fps\n"
       "  convert IN OUT [--clip K|NAME] [--fps N] [--scale S]\n"
       "  convert MESH.vtp|.vtu|.vtm SKELETON.vtp OUT [--clip K|NAME] [--fps N]\n"
       "      a glTF character (.gltf, .glb), a BVH take (.bvh), a skeleton .vtp with clips or\n"
       "      a mesh and skeleton pair to .gltf, .glb, .bvh, .vtp (the skeleton) or .vtm (the\n"
       "      mesh, the skeleton beside it), every clip unless --clip names one; --fps: the\n"
       "      frame rate of a .bvh (or a glTF clip resampled), --scale: a BVH take's units\n"
       "\n"
       "Every command takes -h/--help (its usage on stdout). Errors and warnings go to stderr\n"
       "as 'armature <command>: error|warning: ...'; the exit code is 0 on success, 1 for bad\n"
       "input or a runtime error, 2 for a usage error (what the command line alone shows).\n";
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help") ||
    !std::strcmp(argv[1], "help"))
  {
    Usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  armature::cli::RouteVTKMessages(command);
  if (command == "info")
  {
    return armature::cli::Info(argc - 2, argv + 2);
  }
  if (command == "skin")
  {
    return armature::cli::Skin(argc - 2, argv + 2);
  }
  if (command == "pose")
  {
    return armature::cli::Pose(argc - 2, argv + 2);
  }
  if (command == "render")
  {
    return armature::cli::Render(argc - 2, argv + 2);
  }
  if (command == "ik")
  {
    return armature::cli::IK(argc - 2, argv + 2);
  }
  if (command == "retarget")
  {
    return armature::cli::Retarget(argc - 2, argv + 2);
  }
  if (command == "convert")
  {
    return armature::cli::Convert(argc - 2, argv + 2);
  }
  std::cerr << "armature: unknown command '" << command << "'\n\n";
  Usage(std::cerr);
  return 2;
}
