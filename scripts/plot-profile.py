# SPDX-License-Identifier: BSD-3-Clause
"""Plots the stage profile of SSAOProfile: milliseconds per frame against megapixels for
plain VTK (in VTK's default, multisampled window and in a single-sample one), VTK's vtkSSAOPass, vtkSSAORenderPass's default and the floor (a null full-screen
pass), one panel per scene, written to DIR/scaling.png.

usage: /usr/bin/python3 scripts/plot-profile.py DIR   (reads DIR/profile.csv)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SERIES = [("plain_ms", "plain VTK", "gray", "x"),
          ("plain_single_sample_ms", "plain VTK, single-sample window", "silver", "+"),
          ("vtkssaopass_ms", "vtkSSAOPass (kernel 32)", "tab:red", "s"),
          ("default_ms", "vtkSSAORenderPass default", "tab:blue", "o"),
          ("floor_ms", "floor (null full-screen pass)", "black", "v")]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "profile.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    fig, axes = plt.subplots(1, len(scenes), figsize=(5 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        mine = sorted((r for r in rows if r["scene"] == scene), key=lambda r: float(r["megapixels"]))
        mp = [float(r["megapixels"]) for r in mine]
        for key, label, colour, marker in SERIES:
            ax.plot(mp, [float(r[key]) for r in mine], marker=marker, color=colour, label=label)
        ax.set_title(scene)
        ax.set_xlabel("megapixels")
        ax.set_ylabel("ms per frame (llvmpipe, 2 cores)")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=100)
    print("wrote", os.path.join(out, "scaling.png"))


if __name__ == "__main__":
    main()
