# SPDX-License-Identifier: BSD-3-Clause
"""The renderer's image does not depend on the mesh's absolute size (the scale ladder).

One mesh (the default scene's gyroid on its ground plane, with point normals) is written as a
binary PLY at bounding diagonals of 1e-20, 1e-6, 1, 1e6, 1e20 and 1e30 (its points scaled in double
precision, stored as floats as a file of that size holds them). vtkssao-render must render each
(exit 0) to the image it renders at diagonal 1: with the default method, in parallel
projection, with the hemisphere method and the visibility bitmask (each pixel within 1 level:
the scaled positions differ from the unit ones by float rounding, about 1e-7 relative, which
moves a few values across a quantisation step), and the AO alone after 4 ray-traced still
frames (--converge 4; each pixel within one ray's share of its mean, 255 / 16 levels, and one
level of rounding, as a ray grazing an edge may see the other side of it after that rounding;
on average within half a level). The unit mesh must show occlusion, so that equal images mean something. Sizes outside
vtkssao.meshcheck.RENDER_DIAGONAL are refused (TestSSAORenderHostileFiles).

usage: TestSSAORenderScale.py -T OUTPUT_DIR
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkIOPLY import vtkPLYWriter

from vtkssao import scenes

import ssao_testing

DIAGONALS = (1e-20, 1e-6, 1.0, 1e6, 1e20, 1e30)
SIZE = "240x180"
# (name, options, largest difference at a pixel, largest mean difference), in levels
CONFIGS = (
    ("default", (), 1, 1),
    ("parallel", ("--parallel",), 1, 1),
    ("hemisphere", ("--method", "hemisphere"), 1, 1),
    ("bitmask", ("--method", "bitmask"), 1, 1),
    ("ray-traced AO", ("--ao-only", "--converge", "4"), 255 / 16 + 1, 0.5),
)


def unit_mesh():
    """The mesh (the default scene's gyroid with its ground plane, point normals) and its
    bounding diagonal."""
    surface, ground = scenes.gyroid(n=32)
    append = vtkAppendPolyData()
    append.AddInputData(surface)
    append.AddInputData(ground)
    append.Update()
    mesh = append.GetOutput()
    bounds = np.array(mesh.GetBounds())
    return mesh, float(np.linalg.norm(bounds[1::2] - bounds[::2]))


def write_scaled(mesh, scale, path):
    """`mesh` with its points times `scale` (in double precision), as a binary PLY."""
    scaled = mesh.NewInstance()
    scaled.DeepCopy(mesh)
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64) * scale
    scaled.GetPoints().SetData(numpy_to_vtk(points.astype(np.float32), deep=True))
    writer = vtkPLYWriter()
    writer.SetInputData(scaled)
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    if not writer.Write():
        raise RuntimeError(f"could not write {path}")


def render(path, out, options):
    if os.path.exists(out):
        os.remove(out)
    status, _, stderr = ssao_testing.run_tool("vtkssao.render", path, *options, "-o", out,
                                              "--size", SIZE)
    if status != 0 or not os.path.exists(out):
        return None, f"exit {status}: {stderr.strip()[-200:]}"
    return ssao_testing.read_png(out), None


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    mesh, unit_diagonal = unit_mesh()
    files = {}
    for diagonal in DIAGONALS:
        # (a hair above the diagonal: its float points must not round below 1e-20)
        path = os.path.join(out_dir, f"TestSSAORenderScale-{diagonal:g}.ply")
        write_scaled(mesh, 1.0001 * diagonal / unit_diagonal, path)
        files[diagonal] = path
    failures = []
    for name, options, pixel_limit, mean_limit in CONFIGS:
        tag = name.replace(" ", "-")
        reference, problem = render(files[1.0], os.path.join(
            out_dir, f"TestSSAORenderScale-{tag}-1.png"), options)
        if problem:
            failures.append(f"{name} at diagonal 1: {problem}")
            continue
        background = np.all(reference == reference[0, 0], axis=2)
        lit = reference[~background].min(axis=1) if (~background).any() else np.array([255])
        if background.mean() > 0.8 or lit.min() > 0.6 * 255:
            failures.append(f"{name} at diagonal 1: the mesh covers {1 - background.mean():.2f} "
                            f"of the image, darkest {lit.min()}: nothing to compare")
        for diagonal in DIAGONALS:
            if diagonal == 1.0:
                continue
            image, problem = render(files[diagonal], os.path.join(
                out_dir, f"TestSSAORenderScale-{tag}-{diagonal:g}.png"), options)
            if problem:
                failures.append(f"{name} at diagonal {diagonal:g}: {problem}")
                continue
            diff = np.abs(image - reference)
            print(f"{name} at diagonal {diagonal:g}: largest difference {diff.max()} levels, "
                  f"mean {diff.mean():.3f} (limits {pixel_limit:.3g}, {mean_limit})")
            if diff.max() > pixel_limit or diff.mean() > mean_limit:
                failures.append(f"{name} at diagonal {diagonal:g}: the image differs from "
                                f"diagonal 1's by up to {diff.max()} levels, "
                                f"{diff.mean():.3f} on average")
    return ssao_testing.report(failures)


if __name__ == "__main__":
    sys.exit(main(ssao_testing.test_args().temp))
