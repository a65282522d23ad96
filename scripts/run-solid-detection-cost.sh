#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, and times the per-prop solid detection on 1M-triangle meshes (first frame
# and still frames, detection on and off in the same run); writes docs/solids-cost.md.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
PYTHONPATH="${VTKSSAO_BUILD}/lib/python3/dist-packages" \
  vtkssao_headless /usr/bin/python3 "${VTKSSAO_ROOT}/benchmarks/solid_detection_cost.py" \
  --out "${VTKSSAO_ROOT}/docs/solids-cost.md" "$@"
