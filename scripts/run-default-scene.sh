#!/usr/bin/env bash
# Installs what is needed, builds, and renders the built-in default scene with ambient
# occlusion to build/ssao-default-scene.png (extra arguments go to the example, e.g.
# --size 1920x1080, --ao-only, --output FILE.png).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
cd "${VTKSSAO_BUILD}"
vtkssao_headless "${VTKSSAO_BUILD}/bin/SSAODefaultScene" "$@"
