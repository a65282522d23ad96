# SPDX-License-Identifier: BSD-3-Clause
# Shared by run-default-scene.sh and run-tests.sh: install what the project needs on a fresh
# Debian 12 machine (as root), then configure and build into ./build.
set -euo pipefail

VTKSSAO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VTKSSAO_BUILD="${VTKSSAO_BUILD:-${VTKSSAO_ROOT}/build}"

# Debian 12 packages: compiler and build tools, VTK 9.1 (C++, Python), GLM, Embree (the
# ray-traced AO reference), EGL (rendering with no X server), headless X with Mesa's
# llvmpipe, numpy for the Python tests.
VTKSSAO_PACKAGES=(
  cmake g++ ninja-build
  libvtk9-dev vtk9 python3-vtk9 libpython3-dev python3-numpy python3-matplotlib
  libglm-dev libembree-dev libegl-dev
  xvfb xauth libgl1-mesa-dri
)

# The ParaView root of scripts/test-paraview.sh (never the main root: python3-paraview
# conflicts with python3-vtk9): ParaView 5.11 with its own VTK 9.2, its development files, Open
# MPI's launcher, the build tools, headless X with llvmpipe, and xwd + ImageMagick for the
# screenshot of the GUI.
VTKSSAO_PARAVIEW_PACKAGES=(
  cmake g++ ninja-build libglm-dev libegl-dev libgl-dev libopengl-dev
  paraview paraview-dev python3-paraview openmpi-bin libopenmpi-dev python3-numpy
  libfreetype-dev libglew-dev libpython3-dev
  xvfb xauth libgl1-mesa-dri x11-apps x11-utils imagemagick xdotool
)

vtkssao_install() {
  vtkssao_install_packages "${VTKSSAO_PACKAGES[@]}"
}

# Installs those of the given Debian packages that are missing (root only).
vtkssao_install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    echo "== all packages present"
    return
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing Debian packages (${missing[*]}); run this script as root to install them" >&2
    exit 1
  fi
  echo "== installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" > /dev/null
}

vtkssao_build() {
  echo "== configuring and building in ${VTKSSAO_BUILD}"
  mkdir -p "${VTKSSAO_BUILD}"
  local log="${VTKSSAO_BUILD}/configure.log"
  cmake -S "${VTKSSAO_ROOT}" -B "${VTKSSAO_BUILD}" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -Wno-dev > "${log}" 2>&1 || { cat "${log}"; exit 1; }
  cmake --build "${VTKSSAO_BUILD}" -- -j2
}

# Debian's VTK is an X11 build: render headless under Xvfb with Mesa's llvmpipe (a VTK built
# with OSMesa needs no X server: scripts/test-osmesa.sh).
vtkssao_headless() {
  xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
}

# The Debian mirror the host's apt sources use (deb822 or one-line format); empty when none.
vtkssao_debian_mirror() {
  local mirror=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    mirror=$(awk '/^URIs:/ { print $2; exit }' /etc/apt/sources.list.d/debian.sources)
  fi
  if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
    mirror=$(awk '$1 == "deb" && $2 !~ /security/ { print $2; exit }' /etc/apt/sources.list)
  fi
  echo "$mirror"
}
