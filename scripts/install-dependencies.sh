#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Installs Armature's build and test dependencies from Debian 12's packages (as root, or with
# sudo). Safe to re-run: apt-get skips what is already installed.
#
#   --paraview (or ARMATURE_WITH_PARAVIEW=1): also the ParaView 5.11 SDK (paraview-dev, about
#   100 MB to download, 1 GB installed) for the plugin, and ParaView's Python package for its
#   pvbatch tests. That package, python3-paraview, conflicts with python3-vtk9 (both ship
#   /usr/lib/python3/dist-packages/vtkmodules; installing it removes python3-vtk9 and
#   libvtk9-dev), so it is not installed: its files are unpacked into
#   /opt/armature/python3-paraview, which only the plugin tests put on PYTHONPATH.
#
# The Khronos glTF-Validator (npm package gltf-validator, pinned below) is installed with npm
# into /opt/armature/gltf-validator (ARMATURE_GLTF_VALIDATOR_PREFIX to change it); the tests
# that validate written glTF files run it with node and are registered only when CMake finds
# node and that package.
set -euo pipefail
with_paraview="${ARMATURE_WITH_PARAVIEW:-0}"
for arg in "$@"; do
  case "$arg" in
    --paraview) with_paraview=1 ;;
    *) echo "usage: $0 [--paraview]" >&2; exit 2 ;;
  esac
done
packages=(
  cmake g++ make pkg-config
  libvtk9-dev python3-vtk9 libglm-dev libopenmesh-dev libeigen3-dev
  libgtest-dev libbenchmark-dev
  openmpi-bin
  xvfb xauth libgl1-mesa-dri
)
if [ "$with_paraview" = 1 ]; then
  packages+=(paraview-dev)
fi
# node and npm for the glTF-Validator: Debian's, unless a node is already on PATH.
command -v node > /dev/null || packages+=(nodejs)
command -v npm > /dev/null || packages+=(npm)
gltf_validator_version=2.0.0-dev.3.10
gltf_validator_prefix="${ARMATURE_GLTF_VALIDATOR_PREFIX:-/opt/armature/gltf-validator}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

# ParaView's Python package next to python3-vtk9: unpacked, not installed (see above).
unpack_paraview_python() {
  local dest=/opt/armature/python3-paraview version tmp
  version="$(dpkg-query -W -f='${Version}' paraview)"
  if [ -f "$dest/usr/lib/python3/dist-packages/paraview/simple.py" ] &&
     [ "$(cat "$dest/VERSION" 2>/dev/null)" = "$version" ]; then
    return
  fi
  echo "install-dependencies: unpacking python3-paraview $version into $dest"
  tmp="$(mktemp -d)"
  chmod 755 "$tmp"
  (cd "$tmp" && { apt-get download -q "python3-paraview=$version" ||
    { $SUDO apt-get update -q && apt-get download -q "python3-paraview=$version"; }; })
  $SUDO rm -rf "$dest"
  $SUDO mkdir -p "$dest"
  $SUDO dpkg-deb -x "$tmp"/python3-paraview_*.deb "$dest"
  echo "$version" | $SUDO tee "$dest/VERSION" > /dev/null
  rm -rf "$tmp"
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: everything is installed"
else
  echo "install-dependencies: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
if [ "$with_paraview" = 1 ]; then
  unpack_paraview_python
fi
# The glTF-Validator at the pinned version, into its own prefix (not the build tree: a clean
# clone's configure finds it there).
installed_validator="$(sed -n 's/^ *"version": *"\(.*\)",*$/\1/p' \
  "$gltf_validator_prefix/node_modules/gltf-validator/package.json" 2>/dev/null | head -n 1)"
if [ "$installed_validator" = "$gltf_validator_version" ]; then
  echo "install-dependencies: gltf-validator $gltf_validator_version is installed"
else
  echo "install-dependencies: installing gltf-validator $gltf_validator_version into $gltf_validator_prefix"
  $SUDO mkdir -p "$gltf_validator_prefix"
  $SUDO npm install --prefix "$gltf_validator_prefix" --no-audit --no-fund \
    "gltf-validator@$gltf_validator_version"
fi
