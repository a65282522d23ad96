#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds vtkSSAO against Debian 13 (trixie)'s VTK 9.3 and runs the whole test suite there,
# headless, in a Debian 13 root made with debootstrap. Run as root on a Debian machine:
#
#   bash scripts/test-debian13.sh            # make (or reuse) the root, build, test
#   bash scripts/test-debian13.sh -R Corner  # the same, arguments go to ctest
#   bash scripts/test-debian13.sh prepare    # only make the root and install its packages
#
# The root lives in ${VTKSSAO_DEBIAN13_ROOT:-/var/tmp/vtkssao-debian13}, a folder this script
# owns: it is reused when present (delete it to start over). The project is bind-mounted
# read-only at /vtkssao inside it and built in /build there (scripts/debootstrap-root.sh).
set -euo pipefail
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$SRC/scripts/debootstrap-root.sh"
vtkssao_root_tests trixie "${VTKSSAO_DEBIAN13_ROOT:-/var/tmp/vtkssao-debian13}" "$SRC" \
  VTKSSAO_PACKAGES vtk "$@"
