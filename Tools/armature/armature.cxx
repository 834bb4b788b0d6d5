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
       "      mesh (.vtp, .vtu); for a glTF character (.gltf, .glb): skins, joints, clips and\n"
       "      their time ranges, morph targets and morph-target weight channels\n"
       "  skin MESH.vtp|.vtu SKELETON.vtp -o OUT.vtp|.vtu [--time T] [--no-normalize]\n"
       "       [--method linear|dualquat]\n"
       "      skins the mesh with the skeleton (posed at time T of its stored clip), by linear\n"
       "      blending (default) or dual quaternions\n"
       "  pose FILE.gltf|.glb [--time T] [--clip K|NAME] [-o OUT.vtp|.vtm] [--skeleton-out S.vtp]\n"
       "       [--method linear|dualquat]\n"
       "      the character at time T of a clip (default: the first; --clip none: bind pose):\n"
       "      the skinned mesh (.vtp: primitives appended, .vtm: one block each) and/or the\n"
       "      posed skeleton\n"
       "  pose FILE.bvh --skeleton-out S.vtp [--time T] [--scale S] [--up y|z] [--nearest]\n"
       "      the BVH take's skeleton at time T (slerp between frames; --nearest: the nearest\n"
       "      frame), with the take stored as a clip; --scale for units, --up z for Z-up files\n"
       "  render [FILE | MESH SKELETON.vtp] -o OUT.png [--time T | --frames DIR [--fps N]]\n"
       "         [--movie OUT.ogv] [--size WxH] [--skeleton] [--labels] [--weights JOINT |\n"
       "         --dominant] [--clip K|NAME] [--method linear|dualquat] [--gpu]\n"
       "         [--no-materials]\n"
       "      renders off screen a glTF character or scene (.gltf, .glb: every mesh, with the\n"
       "      file's colours and textures unless --no-materials), a mesh skinned by a\n"
       "      skeleton, a skeleton (.vtp: its own pose, or its clip at --time) or a BVH take\n"
       "      (.bvh); no FILE: the bundled character (RiggedFigure,\n"
       "      CC-BY 4.0 Cesium). --skeleton draws the bones over the semi-transparent mesh,\n"
       "      --weights colours the mesh by one joint's weight, --dominant by its dominant\n"
       "      joint; --frames writes every frame (DIR/frame_NNNN.png), --movie an Ogg Theora\n"
       "      movie; --method skins by linear blending (default) or dual quaternions, --gpu\n"
       "      skins in the vertex shader (vtkSkinnedPolyDataMapper) instead of on the CPU\n"
       "  ik SKELETON.vtp|.bvh|CHARACTER.gltf|.glb --effector NAME --target X,Y,Z [--root NAME |\n"
       "     --chain-length N] [--solver ccd|fabrik|two-bone] [--iterations N] [--tolerance E]\n"
       "     [--pole X,Y,Z] [--max-step DEG] [--no-limits] [--time T] -o OUT.vtp\n"
       "     [--mesh-out MESH.vtp|.vtm]\n"
       "      moves the effector joint onto the target (world space) by rotating its chain (from\n"
       "      --root, default: up to the skeleton's root; two-bone: --root is the upper joint,\n"
       "      default the effector's grandparent, --pole a point the middle joint bends toward);\n"
       "      --tolerance is an absolute distance (default 1e-3); joint limit arrays are honoured\n"
       "      unless --no-limits. On a glTF character at time T (default: the clip's start), the\n"
       "      skinned mesh too (--mesh-out). Prints the distance and whether it was reached\n"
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
  std::cerr << "armature: unknown command '" << command << "'\n\n";
  Usage(std::cerr);
  return 2;
}
