# SPDX-License-Identifier: BSD-3-Clause
"""Writes docs/paraview-benchmark.md from the JSON lines of pv_benchmark.py (any Python 3)."""
import json
import sys

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
output = sys.argv[2]
ranks = sorted({r["ranks"] for r in rows})
names = []
for r in rows:
    if r["configuration"] not in names:
        names.append(r["configuration"])
table = {(r["ranks"], r["configuration"]): r["median_ms"] for r in rows}
size = rows[0]["size"] if rows else [0, 0]
frames = rows[0]["frames"] if rows else 0
lines = [
    "# vtkSSAO in ParaView: what it costs",
    "",
    "pvbatch under mpiexec, Mesa llvmpipe on 2 cores (ranks share them: more ranks are not "
    "faster here), %dx%d, the isosurface of Wavelet 96^3 split into one piece per rank; median "
    "of %d frames per configuration after 2 warm-up frames, round robin over the configurations "
    "in the same run, the camera turning 1 degree per frame. "
    "Every geometry draw costs about a plain render on llvmpipe (cheap on a GPU)."
    % (size[0], size[1], frames),
    "",
    "| configuration | " + " | ".join("%d rank%s ms" % (n, "s" if n > 1 else "") for n in ranks) + " |",
    "|---|" + "---:|" * len(ranks),
]
for name in names:
    lines.append("| %s | " % name + " | ".join(
        "%.1f" % table[(n, name)] if (n, name) in table else "" for n in ranks) + " |")
base = "vtkSSAO view, AO off"
ao = "vtkSSAO view, defaults (AO after compositing)"
lines.append("")
lines.append("AO overhead of the vtkSSAO view (defaults minus AO off): " + ", ".join(
    "%d rank%s %.1f ms" % (n, "s" if n > 1 else "", table[(n, ao)] - table[(n, base)])
    for n in ranks if (n, ao) in table and (n, base) in table) + ".")
lines.append("")
lines.append("Regenerate: `bash scripts/test-paraview.sh benchmark` (as root).")
open(output, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
