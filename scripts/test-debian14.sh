#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds vtkSSAO against Debian 14 (forky)'s VTK 9.6 and runs the whole test suite there with
# no X server at all (VTK 9.6 falls back from X to EGL by itself: VTKSSAO_NO_X,
# scripts/common.sh), then builds the ParaView plugin against its ParaView 6.1 (which uses that
# same VTK) and runs the plugin's tests under Xvfb, in a Debian 14 root made with debootstrap.
# Run as root on a Debian machine:
#
#   bash scripts/test-debian14.sh            # make (or reuse) the root, build, test
#   bash scripts/test-debian14.sh -R Corner  # the same, arguments go to ctest
#   bash scripts/test-debian14.sh prepare    # only make the root and install its packages
#
# The root lives in ${VTKSSAO_DEBIAN14_ROOT:-/var/tmp/vtkssao-debian14}, a folder this script
# owns: it is reused when present (delete it to start over). The project is bind-mounted
# read-only at /vtkssao inside it and built in /build there (scripts/debootstrap-root.sh).
set -euo pipefail
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$SRC/scripts/debootstrap-root.sh"
vtkssao_root_tests forky "${VTKSSAO_DEBIAN14_ROOT:-/var/tmp/vtkssao-debian14}" "$SRC" \
  "VTKSSAO_PACKAGES VTKSSAO_PARAVIEW_PACKAGES" "vtk-no-x paraview" "$@"
