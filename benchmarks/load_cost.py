# SPDX-License-Identifier: BSD-3-Clause
"""What vtkssao.simple.load's checks and its isolated read cost on valid files.

For one mesh of about 2M triangles (a sphere, 1M points), written as binary PLY, binary STL,
OBJ, XML polydata (.vtp, binary appended), XML unstructured grid (.vtu) and binary legacy VTK
(.vtk), times (median of 3, wall clock, in one run): VTK's reader alone (Update), load() as
users get it (meshcheck's checks before and after the read; for simple.ISOLATED_FORMATS also
the read in a forked child process first), and for those formats load() without the
isolated read. Prints the table and writes it as Markdown.

    scripts/run-load-cost.sh            # writes docs/load-cost.md
"""
import argparse
import importlib
import os
import statistics
import sys
import tempfile
import time

from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

from vtkssao import simple


def mesh(triangles):
    """A sphere of about `triangles` triangles."""
    n = max(8, int((triangles / 2) ** 0.5))
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(n)
    sphere.SetPhiResolution(n)
    tri = vtkTriangleFilter()
    tri.SetInputConnection(sphere.GetOutputPort())
    tri.Update()
    return tri.GetOutput()


def write_all(data, folder):
    """The mesh in each format: [(format, path)]."""
    grid = vtkAppendFilter()
    grid.AddInputData(data)
    grid.Update()
    files = []
    for ext, writer, source in ((".ply", vtkPLYWriter(), data), (".stl", vtkSTLWriter(), data),
                                (".obj", vtkOBJWriter(), data),
                                (".vtp", vtkXMLPolyDataWriter(), data),
                                (".vtu", vtkXMLUnstructuredGridWriter(), grid.GetOutput()),
                                (".vtk", vtkPolyDataWriter(), data)):
        path = os.path.join(folder, "mesh" + ext)
        writer.SetInputData(source)
        writer.SetFileName(path)
        if hasattr(writer, "SetFileTypeToBinary"):
            writer.SetFileTypeToBinary()
        if hasattr(writer, "SetDataModeToAppended"):
            writer.SetDataModeToAppended()
            writer.EncodeAppendedDataOff()
        writer.Write()
        files.append((ext, path))
    return files


def median_time(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def reader_alone(path):
    module, name, _, _ = simple.READERS[os.path.splitext(path)[1]]
    reader = getattr(importlib.import_module(module), name)()
    reader.SetFileName(path)
    reader.Update()


def load_without_isolation(path):
    isolated = simple.ISOLATED_FORMATS
    simple.ISOLATED_FORMATS = ()
    try:
        simple.load(path)
    finally:
        simple.ISOLATED_FORMATS = isolated


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="Markdown file to write")
    parser.add_argument("--triangles", type=int, default=2000000, help="triangles of the mesh")
    parser.add_argument("--repeats", type=int, default=3, help="runs of each (median)")
    args = parser.parse_args()
    data = mesh(args.triangles)
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for ext, path in write_all(data, folder):
            size = os.path.getsize(path) / 1e6
            alone = median_time(lambda: reader_alone(path), args.repeats)
            load = median_time(lambda: simple.load(path), args.repeats)
            plain = median_time(lambda: load_without_isolation(path), args.repeats) \
                if ext in simple.ISOLATED_FORMATS else None
            rows.append((ext, size, alone, load, plain))
            simple.reset_session()
    header = ("| format | MB | VTK's reader alone (s) | load() (s) | load() without the "
              "isolated read (s) | load() / reader |")
    lines = [header, "|---|---:|---:|---:|---:|---:|"]
    for ext, size, alone, load, plain in rows:
        lines.append(f"| {ext} | {size:.0f} | {alone:.2f} | {load:.2f} | "
                     f"{'-' if plain is None else f'{plain:.2f}'} | {load / alone:.2f} |")
    table = "\n".join(lines)
    print(f"{data.GetNumberOfCells():,} triangles, {data.GetNumberOfPoints():,} points")
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# What loading a file costs\n\n"
                    "Written by `scripts/run-load-cost.sh` (benchmarks/load_cost.py): one sphere "
                    f"of {data.GetNumberOfCells():,} triangles ({data.GetNumberOfPoints():,} "
                    "points) in each format vtkssao reads meshes from, median of "
                    f"{args.repeats} wall-clock runs of each on this machine (2 cores, no "
                    "rendering). *VTK's reader alone* is its Update(); *load()* is "
                    "`vtkssao.simple.load` as the tools call it: meshcheck's checks before "
                    "the read (PLY, STL, OBJ: the file's own counts and sizes) and after it "
                    "(cells, points, area), and for the formats in "
                    "`simple.ISOLATED_FORMATS` the read and the surface filter in a forked "
                    "child process first, so that a crash of VTK's reader becomes an error "
                    "naming the file; the last column but one is load() with that read "
                    "switched off.\n\n" + table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
