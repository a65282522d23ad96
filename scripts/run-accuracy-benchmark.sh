#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs, builds, runs the speed-against-error benchmark at 640x360 on all scenes and writes
# the report to docs/accuracy/ (accuracy.md, accuracy.csv, side-by-side images, plots).
# A few minutes on 2 cores. Extra arguments go to the benchmark.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vtkssao_install
vtkssao_build
out="${VTKSSAO_ROOT}/docs/accuracy"
vtkssao_headless "${VTKSSAO_BUILD}/bin/SSAOAccuracyBenchmark" --size 640x360 --frames 20 \
  --warmup 3 --out "$out" "$@"
/usr/bin/python3 "${VTKSSAO_ROOT}/scripts/plot-accuracy.py" "$out"
