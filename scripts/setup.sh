#!/usr/bin/env bash
# Installs every Debian 12 package sfb needs to build, test and benchmark. Idempotent: runs
# `apt-get update` once per machine (marker in /var/lib/sfb), then installs what is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  libomp-dev          # LLVM's OpenMP runtime, which the GCC build links (cmake/SfbDependencies.cmake)
  libeigen3-dev
  libhdf5-dev hdf5-tools
  zlib1g-dev          # the plots' PNG writer (apps/common/png_file.cpp)
  libopencv-dev
  libfftw3-dev
  libvtk9-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev
  paraview            # pvbatch: the tests read the .xdmf2 sidecars with ParaView's own reader
  xvfb                # sfb-export --png: Debian's VTK renders through X only (no OSMesa/EGL)
  libgl1-mesa-dri     # Mesa's llvmpipe: the software OpenGL behind Xvfb's GLX
  snakemake           # parameter sweeps (workflows/Snakefile)
  slurm-wlm munge     # the sweep test's single-node Slurm cluster (started and stopped by it)
  python3             # tests/support/drag_reference.py
)

# ParaView's Python modules (python3-paraview) conflict with python3-vtk9, which libvtk9-dev
# needs, so they are unpacked beside the system instead of installed (tests set PYTHONPATH).
paraview_python=/opt/sfb/paraview-python
unpack_paraview_python() {
  [ -d "$paraview_python/usr/lib/python3/dist-packages/paraview" ] && return 0
  local tmp
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download -qq python3-paraview >/dev/null 2>&1) || {
    echo "setup: could not fetch python3-paraview; the ParaView read-back test will be skipped"
    rm -rf "$tmp"
    return 0
  }
  $SUDO mkdir -p "$paraview_python"
  $SUDO dpkg-deb -x "$tmp"/python3-paraview_*.deb "$paraview_python"
  rm -rf "$tmp"
  echo "setup: ParaView Python modules unpacked in $paraview_python"
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
apt_update_once() {
  local marker=/var/lib/sfb/apt-updated
  [ -f "$marker" ] && return 0
  $SUDO apt-get update -qq
  $SUDO mkdir -p /var/lib/sfb && $SUDO touch "$marker"
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  apt_update_once
  echo "setup: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
if [ ! -d "$paraview_python/usr/lib/python3/dist-packages/paraview" ]; then
  apt_update_once
  unpack_paraview_python
fi
echo "setup: done"
