#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is needed, builds, and runs the whole test suite headless.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
cd "${VTKSSAO_BUILD}"
status=0
vtkssao_headless_ctest "${VTKSSAO_BUILD}/Testing/ctest-output.log" "$@" || status=$?
exit "$status"
