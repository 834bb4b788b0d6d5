#!/usr/bin/env bash
# Installs Armature's build and test dependencies from Debian 12's packages (as root, or with
# sudo). Safe to re-run: apt-get skips what is already installed.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libvtk9-dev python3-vtk9 libglm-dev libopenmesh-dev libeigen3-dev
  libgtest-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: everything is installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-dependencies: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
