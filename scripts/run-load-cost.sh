#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, and times vtkssao.simple.load on a 2M-triangle mesh in every mesh format
# (VTK's reader alone, load() with its checks and isolated read); writes docs/load-cost.md.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
PYTHONPATH="${VTKSSAO_BUILD}/lib/python3/dist-packages" \
  vtkssao_headless /usr/bin/python3 "${VTKSSAO_ROOT}/benchmarks/load_cost.py" \
  --out "${VTKSSAO_ROOT}/docs/load-cost.md" "$@"
