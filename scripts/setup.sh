#!/usr/bin/env bash
# Installs the Debian packages DeformCast builds, tests and runs with, on
# Debian 12 (bookworm: VTK 9.1, ParaView 5.11), Debian 13 (trixie: VTK
# 9.3.0, ParaView 5.13.2) or Debian testing (forky: VTK 9.6.2, ParaView
# 6.1.1). Idempotent: when everything is present it only checks, in well
# under a second.
set -euo pipefail

release=unknown
[ -r /etc/os-release ] && release=$(. /etc/os-release && echo "${VERSION_CODENAME:-unknown}")

packages=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev mpi-default-dev     # VTK (its CMake config needs MPI's)
  paraview-dev                    # ParaView, for Plugin/
  libglm-dev                      # CPU math that mirrors GLSL
  glslang-tools                   # offline validation of every shader
  xvfb xauth                      # an X server for VTK's render windows
  mricron-data                    # the Colin27 brain (ch2.nii.gz)
  elastix                         # registration; transformix reads fields as ITK does
  libinsighttoolkit5-dev          # ITK, for the program that writes ITK's own transform files
  libfftw3-dev                    # ... whose CMake config (ITK 5.4) links FFTW, which it does not pull in
  imagemagick                     # deformcast render --orbit/--morph-frames: animated GIF
  ffmpeg                          # ... and MP4
)
# What differs between the releases: the headless GL of the GLSL harness
# (Mesa 25.1 removed OSMesa; EGL's surfaceless platform replaces it), and
# whether python3-paraview (pvbatch's Python modules, ParaView's class
# hierarchies for the plugin's wrapping) conflicts with python3-vtk9, which
# libvtk9-dev needs: where it does, it is unpacked, not installed, into a
# folder of its own that the plugin's build and tests find.
case "$release" in
  bookworm | trixie)
    packages+=(libosmesa6-dev)
    unpack_paraview_python=true
    ;;
  forky)
    # ANTs 2.6.5 (in /usr/lib/ants): antsApplyTransforms checks the ANTs chain live.
    packages+=(libegl-dev libopengl-dev python3-paraview ants)
    unpack_paraview_python=false
    ;;
  *)
    echo "setup: Debian '$release' is not a release DeformCast knows (bookworm, trixie, forky)" >&2
    exit 2
    ;;
esac

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup ($release): installing ${missing[*]}"
  $sudo apt-get update -q
  # No recommends: paraview recommends python3-paraview, which conflicts with
  # python3-vtk9 on bookworm and trixie.
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

paraview_python=/opt/python3-paraview
if $unpack_paraview_python && [ ! -d "$paraview_python/usr/lib/python3/dist-packages/paraview" ]; then
  echo "setup ($release): unpacking python3-paraview into $paraview_python"
  download=$(mktemp -d)
  (cd "$download" && apt-get download -q python3-paraview)
  $sudo mkdir -p "$paraview_python"
  $sudo dpkg-deb -x "$download"/python3-paraview_*.deb "$paraview_python"
  rm -rf "$download"
fi
