#!/usr/bin/env bash
# Installs the Debian 12 packages DeformCast builds, tests and runs with.
# Idempotent: when everything is present it only checks, in well under a
# second.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev mpi-default-dev     # VTK 9.1 (its CMake config needs MPI's)
  paraview-dev                    # ParaView 5.11's VTK 9.2, for Plugin/
  libglm-dev                      # CPU math that mirrors GLSL
  glslang-tools                   # offline validation of every shader
  libosmesa6-dev                  # headless GL for the GLSL harness
  xvfb xauth                      # an X server for VTK's render windows
  mricron-data                    # the Colin27 brain (ch2.nii.gz)
  elastix                         # registration; transformix reads fields as ITK does
  imagemagick                     # deformcast render --orbit/--morph-frames: animated GIF (ffmpeg: MP4)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
echo "setup: installing ${missing[*]}"
$sudo apt-get update -q
# No recommends: paraview recommends python3-paraview, which conflicts with
# python3-vtk9, a dependency of libvtk9-dev.
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
