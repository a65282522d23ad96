# SPDX-License-Identifier: BSD-3-Clause
"""Plots the convergence of the ray-traced refinement (SSAOConvergenceBenchmark): RMSE against
the reference over the still frames, one line per scene (log-log), each scene's first frame
(the interactive estimator, n = 0) as a marker at the left, the acceptance bounds (0.02 after
64 frames, 0.01 after 256) as dashes, and the pass's own error estimate dotted.

usage: /usr/bin/python3 scripts/plot-convergence.py DIR   (reads DIR/convergence.csv, writes
DIR/convergence.png)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "convergence.csv"))))
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    fig, ax = plt.subplots(figsize=(8, 5.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, scene in enumerate(scenes):
        mine = [r for r in rows if r["scene"] == scene]
        color = colors[k % len(colors)]
        curve = [(int(r["frames"]), float(r["rmse"])) for r in mine if int(r["frames"]) > 0]
        ax.plot([n for n, _ in curve], [e for _, e in curve], "-o", color=color, markersize=3,
                label=scene)
        estimate = [(int(r["frames"]), float(r["estimate"])) for r in mine
                    if float(r["estimate"]) > 0]
        ax.plot([n for n, _ in estimate], [e for _, e in estimate], ":", color=color,
                linewidth=1)
        first = [float(r["rmse"]) for r in mine if int(r["frames"]) == 0]
        if first:
            ax.plot([0.7], first, marker="s", color=color, markersize=5)
    ax.plot([64], [0.02], "k_", markersize=18, markeredgewidth=2)
    ax.plot([256], [0.01], "k_", markersize=18, markeredgewidth=2)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("still frames (squares at the left: the first render, the interactive "
                  "estimator)")
    ax.set_ylabel("RMSE against the ray-traced reference")
    ax.set_title("Ray-traced refinement (dotted: the pass's own error estimate; bars: the "
                 "bounds)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    out = os.path.join(folder, "convergence.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
