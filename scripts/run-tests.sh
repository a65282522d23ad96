#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite headless.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
cd "${VTKSSAO_BUILD}"
vtkssao_headless ctest --output-on-failure "$@"
