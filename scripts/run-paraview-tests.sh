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
# properties panel in the screenshot
# (a test that times out, the MPI runs' known intermittent deadlock, runs once more; a test
# that fails otherwise is not repeated)
xvfb-run -a -s "-screen 0 1200x1500x24" ctest --output-on-failure --repeat after-timeout:2 "$@"
