# SPDX-License-Identifier: BSD-3-Clause
"""Writes the project's sample inputs into a folder: one procedural mesh (a torus over a
ground plate, with a point array "height") in every format the CLI reads, a small PDB molecule
(a helical protein-like backbone), and broken inputs for the error tests. Nothing is downloaded.

usage: /usr/bin/python3 make_sample_data.py OUTPUT_DIR
"""
import math
import os
import sys

from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import (vtkAppendFilter, vtkAppendPolyData, vtkCleanPolyData,
                                       vtkElevationFilter,
                                       vtkPolyDataNormals, vtkTriangleFilter)
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkPlaneSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter


def sample_mesh():
    torus = vtkParametricTorus()
    torus.SetRingRadius(1.0)
    torus.SetCrossSectionRadius(0.35)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(torus)
    source.SetUResolution(64)
    source.SetVResolution(32)
    plate = vtkPlaneSource()
    plate.SetOrigin(-2.0, -2.0, -0.36)
    plate.SetPoint1(2.0, -2.0, -0.36)
    plate.SetPoint2(-2.0, 2.0, -0.36)
    append = vtkAppendPolyData()
    append.AddInputConnection(source.GetOutputPort())
    append.AddInputConnection(plate.GetOutputPort())
    # merge the parametric seam's duplicated points, so that normals are smooth across it
    clean = vtkCleanPolyData()
    clean.SetInputConnection(append.GetOutputPort())
    clean.SetTolerance(1e-6)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(triangles.GetOutputPort())
    normals.SplittingOff()
    elevation = vtkElevationFilter()
    elevation.SetInputConnection(normals.GetOutputPort())
    elevation.SetLowPoint(0, 0, -0.36)
    elevation.SetHighPoint(0, 0, 0.35)
    elevation.Update()
    mesh = elevation.GetOutput()
    mesh.GetPointData().GetArray("Elevation").SetName("height")
    return mesh


def write(writer, data, path):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if not writer.Write():
        raise SystemExit(f"could not write {path}")


def helix_pdb(path):
    """A protein-like backbone: N, CA, C atoms 1.45 A apart along an alpha-helix-like curve
    (3.6 residues a turn, 1.5 A rise each), a carbonyl O 1.23 A outwards of every C, in PDB
    fixed columns. vtkPDBReader finds the bonds from the distances."""
    lines = []
    serial = 1
    residues = 14
    for r in range(residues):
        for k, (name, element) in enumerate((("N", "N"), ("CA", "C"), ("C", "C"))):
            t = r + k / 3.0
            phi = 2.0 * math.pi * t / 3.6
            x, y, z = 2.3 * math.cos(phi), 2.3 * math.sin(phi), 1.5 * t
            atoms = [(name, element, x, y, z)]
            if name == "C":
                atoms.append(("O", "O", 3.53 * math.cos(phi), 3.53 * math.sin(phi), z))
            for atom_name, el, ax, ay, az in atoms:
                lines.append(f"ATOM  {serial:5d} {atom_name:<4s} ALA A{r + 1:4d}    "
                             f"{ax:8.3f}{ay:8.3f}{az:8.3f}  1.00  0.00          {el:>2s}")
                serial += 1
    lines.append("END")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(out):
    os.makedirs(out, exist_ok=True)
    mesh = sample_mesh()
    write(vtkPLYWriter(), mesh, os.path.join(out, "torus.ply"))
    write(vtkSTLWriter(), mesh, os.path.join(out, "torus.stl"))
    write(vtkOBJWriter(), mesh, os.path.join(out, "torus.obj"))
    write(vtkXMLPolyDataWriter(), mesh, os.path.join(out, "torus.vtp"))
    write(vtkPolyDataWriter(), mesh, os.path.join(out, "torus.vtk"))
    grid = vtkAppendFilter()
    grid.SetInputData(mesh)
    grid.Update()
    write(vtkXMLUnstructuredGridWriter(), grid.GetOutput(), os.path.join(out, "torus.vtu"))
    helix_pdb(os.path.join(out, "helix.pdb"))
    # broken inputs for the error tests
    write(vtkPolyDataWriter(), vtkPolyData(), os.path.join(out, "empty.vtk"))
    with open(os.path.join(out, "garbage.vtp"), "w") as f:
        f.write("this is not a VTK XML file\n")
    with open(os.path.join(out, "mesh.xyz"), "w") as f:
        f.write("0 0 0\n1 0 0\n0 1 0\n")
    print(f"wrote sample data to {out}")


if __name__ == "__main__":
    main(sys.argv[1])
