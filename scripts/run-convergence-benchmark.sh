#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, runs the ray-traced refinement's convergence benchmark at 640x360 on all
# the accuracy benchmark's scenes (256 still frames each) and writes the report to
# docs/convergence/ (convergence.md, convergence.csv, convergence.png). About 10 minutes on 2
# cores. Extra arguments go to the benchmark.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
out="${VTKSSAO_ROOT}/docs/convergence"
vtkssao_headless "${VTKSSAO_BUILD}/bin/SSAOConvergenceBenchmark" --size 640x360 --frames 256 \
  --out "$out" "$@"
/usr/bin/python3 "${VTKSSAO_ROOT}/scripts/plot-convergence.py" "$out"
