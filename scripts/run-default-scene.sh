#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is needed, builds, and renders the built-in default scene with ambient
# occlusion to build/ssao-default-scene.png with the command-line renderer (extra arguments go
# to it, e.g. --size 1920x1080, --ao-only, --side-by-side, or a mesh file to render instead).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
cd "${VTKSSAO_BUILD}"
PYTHONPATH="${VTKSSAO_BUILD}/lib/python3/dist-packages" \
  vtkssao_headless /usr/bin/python3 -m vtkssao.render -o "${VTKSSAO_BUILD}/ssao-default-scene.png" "$@"
