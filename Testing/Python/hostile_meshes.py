# SPDX-License-Identifier: BSD-3-Clause
"""Small meshes and their files, written byte by byte (no VTK writer), for the hostile-file and
fuzz tests: a valid closed mesh (a low-resolution sphere) as binary and ASCII PLY, binary and
ASCII STL, OBJ, legacy VTK polydata and unstructured grid, XML polydata (appended raw data)
and unstructured grid, and a PDB chain, with the knobs to break them (declared counts and
sizes, raw indices, cell types, coordinates)."""
import math
import struct


def sphere(rings=6, segments=8, radius=1.0):
    """(points, triangles) of a UV sphere: points as (x, y, z), triangles as point ids."""
    points = [(0.0, 0.0, radius)]
    for i in range(1, rings):
        theta = math.pi * i / rings
        for j in range(segments):
            phi = 2.0 * math.pi * j / segments
            points.append((radius * math.sin(theta) * math.cos(phi),
                           radius * math.sin(theta) * math.sin(phi), radius * math.cos(theta)))
    points.append((0.0, 0.0, -radius))
    ring = lambda i, j: 1 + (i - 1) * segments + j % segments  # noqa: E731
    triangles = [(0, ring(1, j), ring(1, j + 1)) for j in range(segments)]
    for i in range(1, rings - 1):
        for j in range(segments):
            triangles.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)))
            triangles.append((ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)))
    last = len(points) - 1
    triangles += [(ring(rings - 1, j + 1), ring(rings - 1, j), last) for j in range(segments)]
    return points, triangles


def ply(points, faces, binary=True, vertices=None, face_count=None):
    """A PLY file (bytes); `vertices` and `face_count` override the declared counts (None: the
    real ones); `faces=None` declares no face element (a point cloud)."""
    header = ["ply", "format " + ("binary_little_endian" if binary else "ascii") + " 1.0",
              f"element vertex {len(points) if vertices is None else vertices}",
              "property float x", "property float y", "property float z"]
    if faces is not None:
        header += [f"element face {len(faces) if face_count is None else face_count}",
                   "property list uchar int vertex_indices"]
    head = ("\n".join(header + ["end_header"]) + "\n").encode()
    if binary:
        body = b"".join(struct.pack("<3f", *p) for p in points)
        body += b"".join(struct.pack(f"<B{len(f)}i", len(f), *f) for f in faces or ())
    else:
        body = "".join(f"{p[0]!r} {p[1]!r} {p[2]!r}\n" for p in points).encode()
        body += "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces or ()).encode()
    return head + body


def _normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return tuple(x / length for x in n)


def stl_binary(points, faces, declared=None):
    """A binary STL (bytes); `declared` overrides the triangle count of its header."""
    body = b"".join(struct.pack("<12fH", *_normal(*(points[i] for i in f)),
                                *(x for i in f for x in points[i]), 0) for f in faces)
    count = len(faces) if declared is None else declared
    return b"binary STL of a test mesh".ljust(80, b" ") + struct.pack("<I", count) + body


def stl_ascii(points, faces):
    """An ASCII STL (bytes)."""
    lines = ["solid test"]
    for f in faces:
        lines += ["  facet normal %r %r %r" % _normal(*(points[i] for i in f)), "    outer loop"]
        lines += ["      vertex %r %r %r" % points[i] for i in f]
        lines += ["    endloop", "  endfacet"]
    return ("\n".join(lines + ["endsolid test"]) + "\n").encode()


def obj(points, faces, base=1):
    """An OBJ file (bytes); faces' ids are written + `base` (OBJ counts from 1)."""
    lines = ["# test mesh"] + ["v %r %r %r" % p for p in points]
    lines += ["f " + " ".join(str(i + base) for i in f) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def pdb(atoms=3, coordinate=None):
    """A small PDB file (bytes): a chain of carbon atoms 1.5 A apart; `coordinate` (a string
    of 8 characters) replaces the first atom's x."""
    lines = [f"ATOM  {i + 1:5d} CA   ALA A{i + 1:4d}    {1.5 * i:8.3f}{0.0:8.3f}{0.0:8.3f}"
             "  1.00  0.00           C" for i in range(atoms)]
    if coordinate is not None:
        lines[0] = lines[0][:30] + f"{coordinate:>8}" + lines[0][38:]
    return ("\n".join(lines + ["END"]) + "\n").encode()


def legacy_vtk(points, faces, polygons=None, size=None):
    """A legacy ASCII VTK polydata file (bytes); `polygons` and `size` replace the declared
    number of polygons and the size of their cell array."""
    lines = ["# vtk DataFile Version 3.0", "test mesh", "ASCII", "DATASET POLYDATA",
             f"POINTS {len(points)} float"] + ["%r %r %r" % p for p in points]
    declared = len(faces) if polygons is None else polygons
    lines += [f"POLYGONS {declared} {sum(len(f) + 1 for f in faces) if size is None else size}"]
    lines += [f"{len(f)} " + " ".join(map(str, f)) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def legacy_grid_cells(points, cells, types):
    """A legacy ASCII VTK unstructured grid (bytes): `cells` lists of point ids, `types` their
    VTK cell types."""
    lines = ["# vtk DataFile Version 3.0", "test grid", "ASCII", "DATASET UNSTRUCTURED_GRID",
             f"POINTS {len(points)} float"] + ["%r %r %r" % p for p in points]
    lines += [f"CELLS {len(cells)} {sum(len(c) + 1 for c in cells)}"]
    lines += [f"{len(c)} " + " ".join(map(str, c)) for c in cells]
    lines += [f"CELL_TYPES {len(types)}"] + [str(t) for t in types]
    return ("\n".join(lines) + "\n").encode()


def _xml_points(points):
    return ('<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">'
            + " ".join("%r %r %r" % p for p in points) + "</DataArray></Points>\n")


def vtu(points, cells, types, faces=None):
    """An XML unstructured grid, ASCII arrays (bytes); `faces` = (faces, faceoffsets) strings
    of its polyhedra's face arrays."""
    connectivity = " ".join(str(i) for c in cells for i in c)
    offsets, total = [], 0
    for c in cells:
        total += len(c)
        offsets.append(str(total))
    x = ['<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1">\n'
         f'<UnstructuredGrid>\n<Piece NumberOfPoints="{len(points)}" '
         f'NumberOfCells="{len(cells)}">\n', _xml_points(points), "<Cells>\n",
         f'<DataArray type="Int64" Name="connectivity" format="ascii">{connectivity}'
         "</DataArray>\n",
         f'<DataArray type="Int64" Name="offsets" format="ascii">{" ".join(offsets)}'
         "</DataArray>\n",
         f'<DataArray type="UInt8" Name="types" format="ascii">{" ".join(map(str, types))}'
         "</DataArray>\n"]
    if faces:
        x.append(f'<DataArray type="Int64" Name="faces" format="ascii">{faces[0]}</DataArray>\n'
                 f'<DataArray type="Int64" Name="faceoffsets" format="ascii">{faces[1]}'
                 "</DataArray>\n")
    x.append("</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    return "".join(x).encode()


def vtp(points, faces, declared_points=None, block=None):
    """An XML polydata file (bytes) whose points are appended raw data (a UInt64 block size
    before them), its polygons ASCII arrays; `declared_points` replaces NumberOfPoints and
    `block` the block's declared size in bytes."""
    values = struct.pack(f"<{3 * len(points)}f", *(c for p in points for c in p))
    payload = struct.pack("<Q", len(values) if block is None else block) + values
    connectivity = " ".join(str(i) for f in faces for i in f)
    offsets, total = [], 0
    for f in faces:
        total += len(f)
        offsets.append(str(total))
    n = len(points) if declared_points is None else declared_points
    head = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
            'header_type="UInt64">\n<PolyData>\n'
            f'<Piece NumberOfPoints="{n}" NumberOfPolys="{len(faces)}">\n'
            '<Points><DataArray type="Float32" NumberOfComponents="3" format="appended" '
            'offset="0"/></Points>\n<Polys>'
            f'<DataArray type="Int64" Name="connectivity" format="ascii">{connectivity}'
            "</DataArray>"
            f'<DataArray type="Int64" Name="offsets" format="ascii">{" ".join(offsets)}'
            "</DataArray></Polys>\n</Piece>\n</PolyData>\n"
            '<AppendedData encoding="raw">\n_')
    return head.encode() + payload + b"\n</AppendedData>\n</VTKFile>\n"


def legacy_vtk_binary(points, faces):
    """A legacy binary VTK polydata file (bytes), version 4.2 layout: big-endian float points,
    the polygons as big-endian int32 (count, ids...) records."""
    head = (f"# vtk DataFile Version 4.2\ntest mesh\nBINARY\nDATASET POLYDATA\n"
            f"POINTS {len(points)} float\n").encode()
    body = struct.pack(f">{3 * len(points)}f", *(c for p in points for c in p))
    cells = [v for f in faces for v in (len(f), *f)]
    polys = f"\nPOLYGONS {len(faces)} {len(cells)}\n".encode()
    return head + body + polys + struct.pack(f">{len(cells)}i", *cells) + b"\n"
