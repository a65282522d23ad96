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
# screenshot of the GUI; netbase for /etc/hosts (the client/server test connects to localhost;
# a minbase root without recommends has no such file).
VTKSSAO_PARAVIEW_PACKAGES=(
  cmake g++ ninja-build libglm-dev libegl-dev libgl-dev libopengl-dev
  paraview paraview-dev python3-paraview openmpi-bin libopenmpi-dev python3-numpy
  libfreetype-dev libglew-dev libpython3-dev netbase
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
# with OSMesa needs no X server: scripts/test-osmesa.sh). -noreset: by default Xvfb resets
# itself whenever its last client disconnects, and a client that connects during that reset is
# dropped before its setup is answered (VTK: "bad X server connection", then abort). Tests
# run one after another open and close the display all the time, so that window is hit.
# VTKSSAO_XVFB_SCREEN sets the screen (the ParaView GUI's screenshot needs a tall one).
vtkssao_headless() {
  xvfb-run -a -s "-noreset -screen 0 ${VTKSSAO_XVFB_SCREEN:-1280x1024x24}" "$@"
}

# ctest under one Xvfb (arguments go to ctest), its output also in the log file given first.
# If a client was refused all the same ("bad X server connection"), the tests that failed, and
# only they, run once more: that says nothing about the code under test, and a test that failed
# for another reason fails again (llvmpipe renders deterministically).
# With VTKSSAO_NO_X=1, for a VTK that renders without a display by itself (VTK >= 9.4 falls
# back from X to EGL), no X server at all: DISPLAY unset, and the tests that check the window
# class fail unless it is vtkEGLRenderWindow.
vtkssao_headless_ctest() {
  local log="$1"
  shift
  mkdir -p "$(dirname "$log")"
  if [ "${VTKSSAO_NO_X:-0}" = 1 ]; then
    env -u DISPLAY -u XAUTHORITY VTKSSAO_EXPECTED_RENDER_WINDOW=vtkEGLRenderWindow \
      ctest --output-on-failure "$@" 2>&1 | tee "$log"
    return "${PIPESTATUS[0]}"
  fi
  local status=0
  vtkssao_headless ctest --output-on-failure "$@" 2>&1 | tee "$log" || status=${PIPESTATUS[0]}
  if [ "$status" -ne 0 ] && grep -q "bad X server connection" "$log"; then
    echo "== the X server refused a connection; running the failed tests once more"
    status=0
    vtkssao_headless ctest --output-on-failure --rerun-failed || status=$?
  fi
  return "$status"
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
