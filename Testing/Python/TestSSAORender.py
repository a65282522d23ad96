"""Tests of the command-line renderer (python3 -m vtkssao.render) on every input format.

For each sample file (PLY, STL, OBJ, VTP, VTU, legacy VTK, PDB) it must exit 0 and write an
image with a foreground; with AO, no pixel may be brighter than without AO (the composite only
multiplies by a factor <= 1; one level of rounding allowed) and some must be darker. Images of
the default scene, the molecule, a colour-by-array side-by-side view and the AO-only output are
compared strictly with baselines.

usage: TestSSAORender.py SAMPLES_DIR BASELINE_DIR OUTPUT_DIR
"""
import os
import sys

import numpy as np

import ssao_testing

SIZE = "320x240"


def render(out_dir, name, *args):
    out = os.path.join(out_dir, f"TestSSAORender-{name}.png")
    if os.path.exists(out):
        os.remove(out)
    status, stdout, stderr = ssao_testing.run_tool("vtkssao.render", *args, "-o", out,
                                                   "--size", SIZE)
    print(f"[{name}] exit {status}: {stdout.strip()} {stderr.strip()}")
    if status != 0 or not os.path.exists(out):
        return None
    return ssao_testing.read_png(out)


def main(samples, baselines, out_dir):
    failures = []
    background = np.array([0.32, 0.34, 0.43]) * 255
    view = ("--elevation", "-60", "--azimuth", "20")
    for ext in ("ply", "stl", "obj", "vtp", "vtu", "vtk", "pdb"):
        path = os.path.join(samples, ("helix." if ext == "pdb" else "torus.") + ext)
        # the molecule: from the side, closer
        v = ("--elevation", "-40", "--zoom", "2") if ext == "pdb" else view
        with_ao = render(out_dir, ext, path, *v)
        without = render(out_dir, ext + "-no-ao", path, *v, "--no-ao")
        if with_ao is None or without is None:
            failures.append(f"{ext}: the renderer failed")
            continue
        foreground = (np.abs(without - background).max(axis=2) > 3).mean()
        brighter = int((with_ao - without > 1).any(axis=2).sum())
        darker = int((without - with_ao > 3).any(axis=2).sum())
        print(f"[{ext}] foreground {100 * foreground:.1f} %, pixels brighter with AO {brighter}, "
              f"darker {darker}")
        if foreground < 0.05 or brighter > 0 or darker < 100:
            failures.append(f"{ext}: wrong image (foreground, or AO not only darkening)")

    checks = {
        "default": (),
        "pdb-side-by-side": (os.path.join(samples, "helix.pdb"), "--side-by-side", "--zoom", "2",
                             "--elevation", "-40"),
        "vtp-color-by": (os.path.join(samples, "torus.vtp"), "--color-by", "height",
                         "--colormap", "coolwarm", *view, "--parallel"),
        "ao-only": (os.path.join(samples, "torus.ply"), "--ao-only", *view,
                    "--background", "1,0,1", "--kernel-size", "32", "--radius", "0.4"),
    }
    for name, args in checks.items():
        image = render(out_dir, name, *args)
        if image is None:
            failures.append(f"{name}: the renderer failed")
        elif not ssao_testing.matches_baseline(
                os.path.join(baselines, f"TestSSAORender-{name}.png"), image):
            failures.append(f"{name}: differs from its baseline")
    ao_only = ssao_testing.read_png(os.path.join(out_dir, "TestSSAORender-ao-only.png"))
    magenta = (ao_only == [255, 0, 255]).all(axis=2)
    gray = (ao_only[..., 0] == ao_only[..., 1]) & (ao_only[..., 1] == ao_only[..., 2])
    if not (magenta | gray).all() or gray.mean() < 0.05:
        failures.append("ao-only: pixels neither gray nor background")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
