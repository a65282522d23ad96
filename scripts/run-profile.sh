#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, runs the stage profile (SSAOProfile: plain VTK, vtkSSAOPass, the default
# and its stages, and the floor, at 640x360, 1280x720 and 1920x1080 on three scenes) and writes
# docs/profile/ (profile.md, profile.csv, scaling.png). A few minutes on 2 cores. Extra
# arguments go to the profiler.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
out="${VTKSSAO_ROOT}/docs/profile"
mkdir -p "$out"
vtkssao_headless "${VTKSSAO_BUILD}/bin/SSAOProfile" --out "$out" "$@"
/usr/bin/python3 "${VTKSSAO_ROOT}/scripts/plot-profile.py" "$out"
