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
  imagemagick                     # deformcast render --orbit/--morph-frames: animated GIF
  ffmpeg                          # ... and MP4
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  # No recommends: paraview recommends python3-paraview, which conflicts with
  # python3-vtk9, a dependency of libvtk9-dev.
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# python3-paraview (pvbatch's Python modules, ParaView's class hierarchies
# for the plugin's wrapping) conflicts with python3-vtk9 in dpkg: unpacked,
# not installed, into a folder of its own that the plugin's build and
# tests name (PYTHONPATH=$paraview_python/usr/lib/python3/dist-packages).
paraview_python=/opt/python3-paraview
if [ ! -d "$paraview_python/usr/lib/python3/dist-packages/paraview" ]; then
  echo "setup: unpacking python3-paraview into $paraview_python"
  download=$(mktemp -d)
  (cd "$download" && apt-get download -q python3-paraview)
  $sudo mkdir -p "$paraview_python"
  $sudo dpkg-deb -x "$download"/python3-paraview_*.deb "$paraview_python"
  rm -rf "$download"
fi
