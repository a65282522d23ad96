#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the vtkSSAO ParaView plugin against Debian 12's ParaView 5.11 (its own VTK 9.2) and
# runs its tests: pvbatch, pvbatch under MPI on 1, 2 and 4 ranks, pvserver with a pvpython
# client, the GUI. ParaView cannot share the main root (python3-paraview conflicts with
# python3-vtk9), so it lives in a Debian 12 root of its own made with debootstrap. As root:
#
#   bash scripts/test-paraview.sh            # make (or reuse) the root, build, test
#   bash scripts/test-paraview.sh -R MPI     # the same, arguments go to ctest
#   bash scripts/test-paraview.sh prepare    # only make the root and install its packages
#   bash scripts/test-paraview.sh benchmark  # after a test run: the frame times on 1, 2, 4
#                                            # ranks, written to docs/paraview-benchmark.md
#
# The root lives in ${VTKSSAO_PARAVIEW_ROOT:-/var/tmp/vtkssao-paraview}, a folder this script
# owns: it is reused when present (delete it to start over). The project is bind-mounted
# read-only at /vtkssao inside it and built in /build there (scripts/debootstrap-root.sh).
# MPI runs on shared memory and loopback only.
set -euo pipefail

ROOT="${VTKSSAO_PARAVIEW_ROOT:-/var/tmp/vtkssao-paraview}"
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$SRC/scripts/debootstrap-root.sh"
vtkssao_root_begin bookworm "$ROOT" "$SRC" "$@"
in_root() { vtkssao_in_root "$ROOT" "$@"; }

echo "== packages in the root (scripts/common.sh's ParaView list)"
in_root bash -c 'source /vtkssao/scripts/common.sh &&
  vtkssao_install_packages "${VTKSSAO_PARAVIEW_PACKAGES[@]}"'
in_root bash -c 'dpkg-query -W -f "   \${Package} \${Version}\n" paraview-dev openmpi-bin cmake'
if [ "$VTKSSAO_ROOT_STAGE" = "prepare" ]; then
  echo "== root ready after $(( $(date +%s) - VTKSSAO_ROOT_START )) s"
  exit 0
fi

if [ "${VTKSSAO_ROOT_ARGS[0]:-}" = "benchmark" ]; then
  echo "== the ParaView benchmark"
  in_root bash /vtkssao/scripts/run-paraview-benchmark.sh /build/paraview
  cp "$ROOT/build/paraview/paraview-benchmark.md" "$SRC/docs/paraview-benchmark.md"
  echo "== wrote docs/paraview-benchmark.md"
  exit 0
fi

echo "== build the plugin and test it"
status=0
in_root bash /vtkssao/scripts/run-paraview-tests.sh "${VTKSSAO_ROOT_ARGS[@]}" || status=$?
echo "== ParaView run finished after $(( $(date +%s) - VTKSSAO_ROOT_START )) s with status $status"
exit $status
