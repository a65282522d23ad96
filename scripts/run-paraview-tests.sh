#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Inside the ParaView root (scripts/test-paraview.sh runs it there): configures and builds the
# plugin (ParaView/) into ${VTKSSAO_BUILD}/paraview and runs its ctest suite under one Xvfb;
# arguments go to ctest.
set -euo pipefail
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKSSAO_BUILD:-$SRC/build}/paraview"
mkdir -p "$BUILD"
echo "== configuring and building the plugin in $BUILD"
cmake -S "$SRC/ParaView" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -Wno-dev \
  > "$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
cmake --build "$BUILD" -- -j2
cd "$BUILD"
# one X display for every test (ParaView/Testing/CMakeLists.txt), tall enough for the GUI's
# properties panel in the screenshot (scripts/common.sh: the display, a refused client)
# (a test that times out, the MPI runs' known intermittent deadlock, runs up to twice more; a
# test that fails otherwise is not repeated)
source "$SRC/scripts/common.sh"
VTKSSAO_XVFB_SCREEN=1200x1500x24 vtkssao_headless_ctest "$BUILD/Testing/ctest-output.log" \
  --repeat after-timeout:3 "$@"
