#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the vtkSSAO ParaView plugin against Debian 12's ParaView 5.11 (its own VTK 9.2), or
# with VTKSSAO_PARAVIEW_SUITE=trixie against Debian 13's ParaView 5.13, and runs its tests:
# pvbatch, pvbatch under MPI on 1, 2 and 4 ranks, pvserver with a pvpython client, the GUI.
# ParaView 5.11 and 5.13 cannot share a root with the project's own VTK (python3-paraview
# conflicts with python3-vtk9 there; Debian 14's ParaView 6.1 can: scripts/test-debian14.sh),
# so each lives in a root of its own made with debootstrap. As root:
#
#   bash scripts/test-paraview.sh            # make (or reuse) the root, build, test
#   bash scripts/test-paraview.sh -R MPI     # the same, arguments go to ctest
#   bash scripts/test-paraview.sh prepare    # only make the root and install its packages
#   bash scripts/test-paraview.sh benchmark  # after a test run: the frame times on 1, 2, 4
#                                            # ranks, written to docs/paraview-benchmark.md
#
# The root lives in ${VTKSSAO_PARAVIEW_ROOT:-/var/tmp/vtkssao-paraview} (Debian 13's:
# /var/tmp/vtkssao-paraview-trixie), a folder this script owns: it is reused when present
# (delete it to start over). The project is bind-mounted read-only at /vtkssao inside it and
# built in /build there (scripts/debootstrap-root.sh).
# MPI runs on shared memory and loopback only.
set -euo pipefail
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$SRC/scripts/debootstrap-root.sh"
SUITE="${VTKSSAO_PARAVIEW_SUITE:-bookworm}"
default_root=/var/tmp/vtkssao-paraview
[ "$SUITE" = bookworm ] || default_root="$default_root-$SUITE"
ROOT="${VTKSSAO_PARAVIEW_ROOT:-$default_root}"

if [ "${1:-}" = "benchmark" ]; then
  vtkssao_root_begin "$SUITE" "$ROOT" "$SRC"
  echo "== the ParaView benchmark"
  vtkssao_in_root "$ROOT" bash /vtkssao/scripts/run-paraview-benchmark.sh /build/paraview
  cp "$ROOT/build/paraview/paraview-benchmark.md" "$SRC/docs/paraview-benchmark.md"
  echo "== wrote docs/paraview-benchmark.md"
  exit 0
fi
vtkssao_root_tests "$SUITE" "$ROOT" "$SRC" VTKSSAO_PARAVIEW_PACKAGES paraview "$@"
