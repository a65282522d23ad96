#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Inside the ParaView root (scripts/test-paraview.sh benchmark runs it there, after the tests
# built the plugin): the frame times of ParaView/Benchmark/pv_benchmark.py on 1, 2 and 4 MPI
# ranks, written to docs/paraview-benchmark.md (through the folder given, the project being
# mounted read-only: the caller copies it into docs/).
set -euo pipefail
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKSSAO_BUILD:-$SRC/build}/paraview"
OUT="${1:-$BUILD}"
plugin=$(find "$BUILD/lib" -path "*/plugins/vtkSSAOParaView/vtkSSAOParaView.so" | head -n 1)
[ -n "$plugin" ] || { echo "error: build the plugin first (scripts/test-paraview.sh)" >&2; exit 1; }
source "$SRC/scripts/common.sh"
json="$BUILD/paraview-benchmark.jsonl"
rm -f "$json"
for ranks in 1 2 4; do
  vtkssao_headless "$SRC/scripts/mpiexec-local.sh" -n "$ranks" pvbatch "$SRC/ParaView/Benchmark/pv_benchmark.py" --plugin "$plugin" --json "$json" 2>&1 |
    grep -v hwloc
done
python3 "$SRC/ParaView/Benchmark/report.py" "$json" "$OUT/paraview-benchmark.md"
