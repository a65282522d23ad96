# SPDX-License-Identifier: BSD-3-Clause
"""Checks of mesh files and meshes that VTK's readers and filters do not make, so that a broken
file is refused with a message instead of crashing the process or rendering a partial mesh.

Before reading (check_file): the counts a file declares must match its size. A binary PLY's
elements (its header parsed here, list lengths walked) must fill the body exactly; an ASCII
PLY must have one line per declared element, each with the declared number of values; a binary
STL must be 84 + 50 x (its triangle count) bytes; an ASCII STL must have three vertices a
facet and end with `endsolid`, a binary STL finite vertices; every statement of an OBJ must be complete (three coordinates
a vertex, three corners a face, no dangling `/`) and refer to vertices, texture coordinates
and normals that exist. OBJ declares no counts: a cut at a line boundary cannot be told from a
complete file; a cut inside a statement is found.

After reading (check_mesh): every cell's point ids must lie in [0, number of points), its
offsets be consistent and its size enough for its kind (3 points a polygon), every point must be finite (NaN or infinite coordinates are an error,
not dropped), and a polygonal mesh with nothing but polygons must have a renderable area
(a total area above AREA_FRACTION of its bounding diagonal squared: less would cover under a
pixel of a 1000-pixel image). Extreme but finite sizes render, with the same AO image,
from 1e-20 to 1e33 (bounding diagonal, RENDER_DIAGONAL); beyond, VTK's single-precision
camera math shows nothing or loses its positions, so such a mesh is refused, saying so. Each check raises ValueError("cannot read 'path': problem").
"""
import math
import os
import re
import struct

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPointSet, vtkPolyData, vtkUnstructuredGrid

# A mesh of only polygons whose total area is at most this fraction of its bounding diagonal
# squared has no renderable area.
AREA_FRACTION = 1e-6

# PLY scalar types: numpy type (without byte order) by name, both spellings.
PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
             "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
             "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
             "float64": "f8"}
# The bounding diagonals VTK's rendering shows with AO as at any other size. Measured on VTK
# 9.1 and 9.6 (llvmpipe) with a sphere, a box and a plane scaled by 10^k: below a diagonal of
# about 3e-21 VTK draws nothing (its camera and projection in single precision); above about
# 2e34 its view-space positions (and clip w) lose all precision although its lit colour still
# shows, so that the AO, which reads them, breaks up; in between the pass computes in units of
# its radius and the AO image is the same at every size (TestSSAORenderPassScale). Meshes
# outside, with a margin, are refused, saying so.
RENDER_DIAGONAL = (1e-20, 1e33)
# VTK's cell types of a fixed number of points (vtkCellType.h): vertex, line, triangle, pixel,
# quad, tetra, voxel, hexahedron, wedge, pyramid, pentagonal and hexagonal prism, and the
# quadratic, biquadratic and triquadratic cells
CELL_POINTS = {0: 0, 1: 1, 3: 2, 5: 3, 8: 4, 9: 4, 10: 4, 11: 8, 12: 8, 13: 6, 14: 5, 15: 10,
               16: 12, 21: 3, 22: 6, 23: 8, 24: 10, 25: 20, 26: 15, 27: 13, 28: 9, 29: 27,
               30: 6, 31: 12, 32: 18, 33: 24, 34: 7, 35: 4, 37: 19}
# and of a variable number, with the fewest each needs: poly-vertex, poly-line, triangle
# strip, polygon, convex point set, polyhedron, and the Lagrange and Bezier cells
POLYHEDRON = 42
CELL_FEWEST = {2: 1, 4: 2, 6: 3, 7: 3, 41: 1, POLYHEDRON: 4, 68: 2, 69: 3, 70: 4, 71: 4, 72: 6,
               73: 8, 74: 2, 75: 3, 76: 4, 77: 4, 78: 6, 79: 8}
# A number in an ASCII PLY's data (NaN and infinity are read as such: check_mesh refuses them
# in the coordinates)
PLY_NUMBER = re.compile(rb"[-+]?((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|nan|inf|infinity)", re.I)
# The list properties holding vertex indices (of the faces), as VTK's reader names them.
PLY_INDEX_LISTS = ("vertex_indices", "vertex_index")
# A binary STL's facet record: normal, three vertices, attribute byte count.
STL_FACET = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", 9), ("attributes", "<u2")])
# The longest PLY header read.
PLY_HEADER_LIMIT = 1 << 20
# VTK's PLY reader reads header lines in 4096-byte buffers: a longer line is read as two, and
# its tail as an unknown keyword (the read fails with no reason given)
PLY_LINE_LIMIT = 4095


def _fail(where, problem):
    # (a file's bytes quoted in the problem: NUL and other control characters made visible)
    problem = "".join(c if c.isprintable() else f"\\x{ord(c):02x}" for c in problem)
    raise ValueError(f"{where}: {problem}")


def check_file(path):
    """Checks the file at `path`: not empty and, for PLY, STL and OBJ, its declared counts;
    raises ValueError naming the file and the problem."""
    where = f"cannot read '{path}'"
    size = os.path.getsize(path)
    if size == 0:
        _fail(where, "the file is empty")
    check = {".ply": _check_ply, ".stl": _check_stl, ".obj": _check_obj}.get(
        os.path.splitext(path)[1].lower())
    if check is not None:
        with open(path, "rb") as f:
            if f.read(3) == b"\xef\xbb\xbf":
                _fail(where, "the file starts with a UTF-8 byte-order mark, which VTK's reader "
                             "takes as part of the first line (its first statement would be "
                             "lost): remove the mark")
            f.seek(0)
            check(where, f, size)


# --- PLY ---------------------------------------------------------------------------------

def _ply_header(where, f):
    """(format, elements, body offset) of a PLY file; elements are (name, count, properties),
    a property ("name", type) or ("name", count type, index type) for a list, types as numpy
    type codes without byte order."""
    head = f.read(PLY_HEADER_LIMIT)
    if not head.startswith(b"ply") or head[3:4] not in (b"\n", b"\r"):
        _fail(where, "not a PLY file (it does not start with 'ply')")
    end = re.search(rb"(?m)^end_header[ \t]*\r?\n", head)
    if end is None:
        _fail(where, "the PLY header has no 'end_header' line")
    fmt, elements = None, []
    for number, raw in enumerate(head[:end.start()].split(b"\n")[1:], 2):
        words = raw.decode("latin-1").split()
        at = f"PLY header line {number}"
        if len(raw.rstrip(b"\r")) > PLY_LINE_LIMIT:
            _fail(where, f"{at} is {len(raw):,} bytes long: VTK's PLY reader reads header "
                         f"lines of at most {PLY_LINE_LIMIT:,} (split a long comment into "
                         "lines)")
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format" and len(words) == 3 and fmt is None:
            if words[1] not in ("ascii", "binary_little_endian", "binary_big_endian"):
                _fail(where, f"{at}: unknown format '{words[1]}'")
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3:
            if not words[2].isdigit():
                _fail(where, f"{at}: element '{words[1]}' has no valid count '{words[2]}'")
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            types = words[2:4] if words[1:2] == ["list"] and len(words) == 5 else words[1:2]
            if len(words) != 3 + 2 * (words[1] == "list") or \
                    any(t not in PLY_TYPES for t in types):
                _fail(where, f"{at}: invalid property '{' '.join(words[1:])}'")
            elements[-1][2].append((words[-1], *(PLY_TYPES[t] for t in types)))
        else:
            _fail(where, f"{at}: unexpected '{' '.join(words)}'")
    if fmt is None:
        _fail(where, "the PLY header has no 'format' line")
    return fmt, elements, end.end()


def _check_ply_layout(where, elements):
    """What VTK's PLY reader assumes of the elements and crashes without: the vertices have
    scalar x, y and z; they come before the faces; a face's index list is one the reader
    knows (PLY_INDEX_LISTS)."""
    names = [name for name, _, _ in elements]
    for name, count, props in elements:
        scalars = {p[0] for p in props if len(p) == 2}
        if name == "vertex":
            missing = [axis for axis in ("x", "y", "z") if axis not in scalars]
            if missing:
                _fail(where, f"the 'vertex' element has no {', '.join(repr(m) for m in missing)} "
                             "propert" + ("y" if len(missing) == 1 else "ies")
                             + " (x, y and z are needed)")
        if name == "face":
            if "vertex" in names and names.index("face") < names.index("vertex"):
                _fail(where, "the 'face' element comes before the 'vertex' element: VTK's reader "
                             "needs the vertices first")
            lists = [p[0] for p in props if len(p) == 3]
            if count and not any(p in PLY_INDEX_LISTS for p in lists):
                _fail(where, "the 'face' element has no list named " + " or ".join(
                    repr(p) for p in PLY_INDEX_LISTS)
                    + (f" (its lists: {', '.join(repr(p) for p in lists)})" if lists else ""))


def _check_ply(where, f, size):
    fmt, elements, body = _ply_header(where, f)
    _check_ply_layout(where, elements)
    # the declared vertices, which the faces' indices must refer to (VTK's reader does not
    # check them and crashes on some)
    vertices = next((count for name, count, _ in elements if name == "vertex"), 0)
    if fmt == "ascii":
        f.seek(body)
        _check_ply_ascii(where, elements, f.read(), vertices)
        return
    order = "<" if fmt == "binary_little_endian" else ">"
    offset = body
    data = None
    for name, count, props in elements:
        fixed = sum(np.dtype(p[1]).itemsize for p in props)  # scalars and list counts
        if offset + count * fixed > size:
            _fail(where, f"the header declares {count:,} '{name}' elements, at least "
                         f"{count * fixed:,} bytes, but {size - offset:,} bytes remain")
        if count and any(len(p) == 3 for p in props):
            if data is None:
                f.seek(0)
                data = f.read()
            offset = _walk_ply_lists(where, data, offset, (name, count, props), order,
                                     vertices)
        else:
            offset += count * fixed
    if offset != size:
        _fail(where, f"the header declares {offset - body:,} bytes of data but "
                     f"{size - body:,} follow it" + (" (truncated)" if offset > size else ""))


def _check_indices(where, name, index, ids, vertices):
    """Fails unless the vertex ids `ids` of `name` element `index` (or of all from `index`
    on, in order) lie in [0, vertices)."""
    bad = np.flatnonzero(~((ids >= 0) & (ids < vertices)))  # (NaN too, in a float list)
    if bad.size:
        v = ids[bad[0]]
        shown = int(v) if np.isfinite(v) and float(v).is_integer() else float(v)
        _fail(where, f"'{name}' element {index:,} refers to vertex {shown}, but "
                     f"the header declares {vertices:,} vertices (0..{vertices - 1})")


def _ply_record(data, offset, props, order):
    """The lists (property, length, offset of the values) and the size of the binary record
    of `props` at `offset`; the size is None when the record does not fit in `data`."""
    start, lists = offset, []
    for prop in props:
        kind = np.dtype(order + prop[1])
        if len(prop) == 3:
            if offset + kind.itemsize > len(data):
                return lists, None
            n = int(np.frombuffer(data, kind, 1, offset)[0])
            lists.append((prop, n, offset + kind.itemsize))
            offset += kind.itemsize + max(n, 0) * np.dtype(prop[2]).itemsize
        else:
            offset += kind.itemsize
    return lists, (offset - start if offset <= len(data) else None)


def _walk_ply_lists(where, data, offset, element, order, vertices):
    """The offset after an element's binary records holding lists, checking the lengths (not
    negative) and the vertex indices: all records of the first one's size when their lengths
    agree (checked with numpy), else walked record by record."""
    name, count, props = element
    lists, stride = _ply_record(data, offset, props, order)
    if stride is not None and all(n >= 0 for _, n, _ in lists) and \
            offset + count * stride <= len(data):
        block = np.frombuffer(data, np.uint8, count * stride, offset).reshape(count, stride)
        columns = lambda at, kind, n: np.ascontiguousarray(  # noqa: E731
            block[:, at - offset:at - offset + n * kind.itemsize]).view(kind)
        if all((columns(at - np.dtype(prop[1]).itemsize, np.dtype(order + prop[1]), 1) == n)
               .all() for prop, n, at in lists):
            for prop, n, at in lists:
                if prop[0] in PLY_INDEX_LISTS:
                    ids = columns(at, np.dtype(order + prop[2]), n).reshape(count, n)
                    rows = np.flatnonzero((~((ids >= 0) & (ids < vertices))).any(axis=1))
                    if rows.size:
                        _check_indices(where, name, rows[0], ids[rows[0]], vertices)
            return offset + count * stride
    for index in range(count):
        lists, stride = _ply_record(data, offset, props, order)
        if stride is None:
            _fail(where, f"the file ends inside '{name}' element {index:,} of {count:,} "
                         "(truncated)")
        for prop, n, at in lists:
            if n < 0:
                _fail(where, f"'{name}' element {index:,} has a list of negative length")
            if prop[0] in PLY_INDEX_LISTS:
                _check_indices(where, name, index,
                               np.frombuffer(data, np.dtype(order + prop[2]), n, at), vertices)
        offset += stride
    return offset


def _check_ply_ascii(where, elements, body, vertices):
    lines = body.rstrip().split(b"\n") if body.strip() else []
    declared = sum(count for _, count, _ in elements)
    if len(lines) != declared:
        _fail(where, f"the header declares {declared:,} elements (one a line) but "
                     f"{len(lines):,} lines follow it" + (" (truncated)" if len(lines) < declared
                                                           else ""))
    number = 0
    for name, count, props in elements:
        for index in range(count):
            words = lines[number].split()
            number += 1
            at = 0
            for prop in props:
                if len(prop) == 2:
                    # a scalar: a number (VTK's reader reads any other word as 0)
                    if at < len(words) and not PLY_NUMBER.fullmatch(words[at]):
                        _fail(where, f"'{name}' element {index:,} (line {number:,} of the data): "
                                     f"{words[at][:40].decode(errors='replace')!r} is not a "
                                     f"number ({prop[0]})")
                    at += 1
                    continue
                values = words[at + 1:at + 1 + int(words[at])] \
                    if at < len(words) and words[at].isdigit() else None
                if values is None or len(values) != int(words[at]) or \
                        not all(re.fullmatch(rb"-?\d+", v) for v in values):
                    at = -1
                    break
                if prop[0] in PLY_INDEX_LISTS:
                    _check_indices(where, name, index, np.array([int(v) for v in values]),
                                   vertices)
                at += 1 + len(values)
            if at != len(words):
                _fail(where, f"'{name}' element {index:,} (line {number:,} of the data) does not "
                             "have the values its properties declare")


# --- STL ---------------------------------------------------------------------------------

def _looks_binary(head):
    """True when more than 5 % of `head`'s bytes are not text (as VTK's STL reader decides)."""
    text = set(range(32, 127)) | {9, 10, 13}
    return sum(b not in text for b in head) > 0.05 * len(head)


def _check_stl(where, f, size):
    head = f.read(256)
    if _looks_binary(head):
        if size < 84:
            _fail(where, f"a binary STL has an 84-byte header, the file has {size} bytes")
        count = struct.unpack("<I", head[80:84])[0]
        if 84 + 50 * count != size:
            _fail(where, f"the binary STL header declares {count:,} triangles "
                         f"({84 + 50 * count:,} bytes) but the file has {size:,} bytes")
        # non-finite vertices: said here, before VTK's reader (which reads them as they are
        # up to VTK 9.3, and from 9.4 on refuses the facet's normal computed from them first)
        f.seek(84)
        facets = np.fromfile(f, dtype=STL_FACET, count=count)
        bad = np.flatnonzero(~np.isfinite(facets["vertices"]).all(axis=1))
        if bad.size:
            _fail(where, f"{bad.size:,} of {count:,} triangles have NaN or infinite "
                         f"coordinates (the first is triangle {bad[0]})")
        return
    f.seek(0)
    text = f.read()
    if not re.match(rb"\s*solid\b", text):
        _fail(where, "not an STL file (neither binary nor starting with 'solid')")
    if not re.search(rb"(?m)^\s*endsolid\b[^\n]*\s*\Z", text):
        _fail(where, "the ASCII STL does not end with 'endsolid' (truncated)")
    counts = {word: len(re.findall(rb"(?m)^\s*" + word + rb"\b", text))
              for word in (b"facet", b"endfacet", b"outer", b"endloop", b"vertex")}
    facets = counts[b"facet"]
    if any(counts[w] != facets for w in (b"endfacet", b"outer", b"endloop")) or \
            counts[b"vertex"] != 3 * facets:
        _fail(where, f"the ASCII STL has {facets:,} facets but {counts[b'vertex']:,} vertices "
                     f"and {counts[b'endfacet']:,} 'endfacet' (3 vertices and one 'endfacet' "
                     "a facet)")


# --- OBJ ---------------------------------------------------------------------------------

# a face corner: v, v/vt, v//vn or v/vt/vn
OBJ_CORNER = re.compile(rb"(-?\d+)(?:/(-?\d+)|/(-?\d+)?/(-?\d+))?")
OBJ_ELEMENTS = {b"f": 3, b"l": 2, b"p": 1}  # fewest corners
OBJ_ATTRIBUTES = {b"v": (3, 7), b"vn": (3, 3), b"vt": (1, 3)}  # numbers of values


def _obj_valid(lines):
    """The common OBJ quickly: True when every statement is 'v', 'vt' or 'vn' with as many
    finite numbers as it takes, or an 'f', 'l' or 'p' of enough corners of plain positive
    indices ('v', 'v/vt', 'v//vn', 'v/vt/vn'), all of existing vertices, texture coordinates
    and normals; False when anything else is there (then _check_obj's full check decides and
    says what is wrong)."""
    counts = {b"v": 0, b"vt": 0, b"vn": 0}
    highest = [0, 0, 0]  # of the v, vt and vn indices
    isfinite = math.isfinite
    for line in lines:
        words = line.split()
        if not words:
            continue
        key = words[0]
        if key in counts:
            lo, hi = OBJ_ATTRIBUTES[key]
            if not lo <= len(words) - 1 <= hi:
                return False
            try:
                if not all(isfinite(float(w)) for w in words[1:]):
                    return False
            except ValueError:
                return False
            counts[key] += 1
        elif key in OBJ_ELEMENTS:
            if len(words) <= OBJ_ELEMENTS[key]:
                return False
            for corner in words[1:]:
                parts = corner.split(b"/")
                if len(parts) > 3 or not parts[0].isdigit():
                    return False
                for k, part in enumerate(parts):
                    if part:
                        if not part.isdigit():
                            return False
                        i = int(part)
                        if i < 1:
                            return False
                        if i > highest[k]:
                            highest[k] = i
                if not parts[-1]:  # 'v/', 'v/vt/', 'v//' (as OBJ_CORNER refuses them)
                    return False
    return counts[b"v"] > 0 and highest[0] <= counts[b"v"] and highest[1] <= counts[b"vt"] \
        and highest[2] <= counts[b"vn"]


def _check_obj(where, f, size):
    lines = f.read().split(b"\n")
    if _obj_valid(lines):
        return
    counts = dict.fromkeys(OBJ_ATTRIBUTES, 0)
    used = []  # (line, kind, index)
    for number, line in enumerate(lines, 1):
        words = line.split()
        if not words or words[0] not in OBJ_ATTRIBUTES and words[0] not in OBJ_ELEMENTS:
            continue
        key, values = words[0], words[1:]
        if key in OBJ_ATTRIBUTES:
            lo, hi = OBJ_ATTRIBUTES[key]
            try:
                parsed = [float(v) for v in values]
            except ValueError:
                values = parsed = []
            if not lo <= len(values) <= hi:
                _fail(where, f"line {number:,}: '{key.decode()}' needs {lo} to {hi} numbers: "
                             f"'{line.strip().decode('latin-1')[:60]}'")
            # (float() takes "nan" and "inf", and VTK's reader would read them as 0)
            if not all(math.isfinite(x) for x in parsed):
                _fail(where, f"line {number:,}: '{key.decode()}' has a value that is not a finite "
                             f"number (NaN, infinite, or beyond double range): "
                             f"'{line.strip().decode('latin-1')[:60]}'")
            counts[key] += 1
            continue
        corners = [OBJ_CORNER.fullmatch(v) for v in values]
        if len(corners) < OBJ_ELEMENTS[key] or not all(corners):
            _fail(where, f"line {number:,}: an incomplete '{key.decode()}' statement: "
                         f"'{line.strip().decode('latin-1')[:60]}'")
        for corner in corners:
            v, vt, vt2, vn = corner.groups()
            for kind, index in ((b"v", v), (b"vt", vt or vt2), (b"vn", vn)):
                if index is not None:
                    # a negative index counts back from the last one of its kind so far (OBJ's
                    # relative indices, which VTK's reader resolves the same way)
                    i = int(index)
                    used.append((number, kind, i, i if i >= 0 else counts[kind] + 1 + i,
                                 counts[kind]))
    if counts[b"v"] == 0:
        _fail(where, "no vertex ('v' statement): not an OBJ mesh")
    for number, kind, index, resolved, before in used:
        if index < 0 and resolved < 1:
            _fail(where, f"line {number:,}: relative index {index} refers to no "
                         f"'{kind.decode()}' (only {before:,} come before that line)")
        if not 1 <= resolved <= counts[kind]:
            _fail(where, f"line {number:,}: index {index} refers to no '{kind.decode()}' (the "
                         f"file has {counts[kind]:,}, numbered from 1)")


# --- meshes ------------------------------------------------------------------------------

def _cell_arrays(data):
    """(kind of cell, vtkCellArray, fewest points a cell) of a vtkPolyData or
    vtkUnstructuredGrid (VTK's filters crash on a polygon of fewer than 3 points)."""
    if isinstance(data, vtkPolyData):
        return (("vertex", data.GetVerts(), 1), ("line", data.GetLines(), 2),
                ("polygon", data.GetPolys(), 3), ("triangle strip", data.GetStrips(), 3))
    if isinstance(data, vtkUnstructuredGrid) and data.GetCells() is not None:
        return (("cell", data.GetCells(), 1),)
    return ()


def _connectivity(cells):
    return (vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64),
            vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64))


def check_mesh(data, where):
    """Checks a vtkDataSet's points (finite) and cells (point ids in range, offsets
    consistent, some renderable area); raises ValueError as `where`: problem (e.g. where = "cannot read 'x.ply'")."""
    n = data.GetNumberOfPoints()
    diagonal = 0.0
    if n and isinstance(data, vtkPointSet) and data.GetPoints() is not None:
        coords = vtk_to_numpy(data.GetPoints().GetData())
        bad = np.flatnonzero(~np.isfinite(coords).all(axis=1))
        if bad.size:
            _fail(where, f"{bad.size:,} of {n:,} points have NaN or infinite coordinates "
                         f"(the first is point {bad[0]}; VTK reads these files' coordinates "
                         f"in single precision, so values beyond about 3.4e38 are infinite "
                         f"too)")
        diagonal = float(np.linalg.norm(coords.max(axis=0).astype(np.float64)
                                        - coords.min(axis=0)))
    elif n:
        # implicit points (image data, rectilinear grids): their origin, spacing or axis
        # coordinates, through the bounds
        bounds = np.array(data.GetBounds(), dtype=np.float64)
        if not np.isfinite(bounds).all():
            _fail(where, "its points have NaN or infinite coordinates (origin, spacing or axis "
                         "coordinates)")
        diagonal = float(np.linalg.norm(bounds[1::2] - bounds[::2]))
    if diagonal and not RENDER_DIAGONAL[0] <= diagonal <= RENDER_DIAGONAL[1]:
        _fail(where, f"its size (bounding diagonal {diagonal:.3g}) is outside the "
                     f"{RENDER_DIAGONAL[0]:g} .. {RENDER_DIAGONAL[1]:g} that VTK renders "
                     "(single precision): scale the mesh")
    for kind, cells, fewest in _cell_arrays(data):
        offsets, ids = _connectivity(cells)
        if offsets.size == 0:
            continue
        if offsets[0] != 0 or offsets[-1] != ids.size or (np.diff(offsets) < 0).any():
            _fail(where, f"inconsistent {kind} offsets")
        short = np.flatnonzero(np.diff(offsets) < fewest)
        if short.size:
            _fail(where, f"{kind} {short[0]:,} has {np.diff(offsets)[short[0]]} points, fewer "
                         f"than a {kind} needs ({fewest})")
        bad = np.flatnonzero((ids < 0) | (ids >= n))
        if bad.size:
            cell = int(np.searchsorted(offsets, bad[0], side="right")) - 1
            _fail(where, f"{kind} {cell:,} refers to point {ids[bad[0]]}, but the mesh has "
                         f"{n:,} points (0..{n - 1})")
    if isinstance(data, vtkUnstructuredGrid) and data.GetCells() is not None:
        _check_cell_types(data, where)
    if isinstance(data, vtkPolyData) and data.GetNumberOfVerts() + data.GetNumberOfLines() == 0 \
            and data.GetNumberOfPolys() + data.GetNumberOfStrips() > 0:
        _check_area(data, where)


# A legacy VTK file's declared counts of points and cells (its keyword lines)
LEGACY_COUNTS = re.compile(
    rb"(?m)^[ \t]*(POINTS|VERTICES|LINES|POLYGONS|TRIANGLE_STRIPS|CELLS|CELL_TYPES)[ \t]+(\d+)")


def check_legacy_counts(path, data, where):
    """An ASCII legacy VTK file's declared counts against what VTK's reader made of it: the
    reader takes a cell array by its size, so a POLYGONS or CELLS count larger than the cells
    listed reads without a warning (binary files are checked by their sizes: VTK warns of
    short data, which load() refuses). Raises ValueError as `where`: problem."""
    with open(path, "rb") as f:
        head = f.read(1024).split(b"\n")
        if len(head) < 4 or head[2].strip().upper() != b"ASCII":
            return
        f.seek(0)
        text = f.read()
    read = {b"POINTS": data.GetNumberOfPoints()}
    if isinstance(data, vtkPolyData):
        read.update({b"VERTICES": data.GetNumberOfVerts(), b"LINES": data.GetNumberOfLines(),
                     b"POLYGONS": data.GetNumberOfPolys(),
                     b"TRIANGLE_STRIPS": data.GetNumberOfStrips()})
    elif isinstance(data, vtkUnstructuredGrid):
        read.update({b"CELLS": data.GetNumberOfCells(), b"CELL_TYPES": data.GetNumberOfCells()})
    # (from version 5 on, VTK 9's, a cell array is declared by its offsets, one more than its
    # cells, then its connectivity)
    version = re.search(rb"Version (\d+)", head[0])
    offsets = 1 if version and int(version.group(1)) >= 5 else 0
    seen = set()
    for found in LEGACY_COUNTS.finditer(text):
        keyword, declared = found.group(1), int(found.group(2))
        if keyword in seen or keyword not in read:
            continue
        seen.add(keyword)
        if offsets and keyword not in (b"POINTS", b"CELL_TYPES") and declared > 0:
            declared -= offsets
        if declared != read[keyword]:
            _fail(where, f"it declares {declared:,} {keyword.decode()} but holds "
                         f"{read[keyword]:,} (truncated or broken)")


def check_molecule(molecule, where):
    """A vtkMolecule's atoms: finite coordinates (VTK's PDB reader reads "nan" as NaN and
    draws nothing for it), within RENDER_DIAGONAL; raises ValueError as `where`: problem."""
    n = molecule.GetNumberOfAtoms()
    positions = molecule.GetAtomicPositionArray()
    if not n or positions is None:
        return
    coords = vtk_to_numpy(positions.GetData()).astype(np.float64)
    bad = np.flatnonzero(~np.isfinite(coords).all(axis=1))
    if bad.size:
        _fail(where, f"{bad.size:,} of {n:,} atoms have NaN or infinite coordinates (the first "
                     f"is atom {bad[0]})")
    diagonal = float(np.linalg.norm(coords.max(axis=0) - coords.min(axis=0)))
    if diagonal and not RENDER_DIAGONAL[0] <= diagonal <= RENDER_DIAGONAL[1]:
        _fail(where, f"its size (bounding diagonal {diagonal:.3g}) is outside the "
                     f"{RENDER_DIAGONAL[0]:g} .. {RENDER_DIAGONAL[1]:g} that VTK renders")


def _check_cell_types(grid, where):
    """An unstructured grid's cells: each of a type VTK knows, with the number of points that
    type has (VTK's surface filter crashes on a hexahedron of 4 points), and its polyhedra's
    faces referring to points that exist."""
    types = vtk_to_numpy(grid.GetCellTypesArray()).astype(np.int64)
    offsets, ids = _connectivity(grid.GetCells())
    sizes = np.diff(offsets)
    known = np.zeros(256, dtype=bool)
    known[list(CELL_POINTS) + list(CELL_FEWEST)] = True
    unknown = np.flatnonzero((types < 0) | (types > 255) | ~known[np.clip(types, 0, 255)])
    if unknown.size:
        _fail(where, f"cell {unknown[0]:,} is of type {types[unknown[0]]}, not a VTK cell type")
    for kind, count in CELL_POINTS.items():
        wrong = np.flatnonzero((types == kind) & (sizes != count))
        if wrong.size:
            _fail(where, f"cell {wrong[0]:,} (VTK cell type {kind}) has {sizes[wrong[0]]} points, "
                         f"its type has {count}")
    for kind, fewest in CELL_FEWEST.items():
        wrong = np.flatnonzero((types == kind) & (sizes < fewest))
        if wrong.size:
            _fail(where, f"cell {wrong[0]:,} (VTK cell type {kind}) has {sizes[wrong[0]]} points, "
                         f"fewer than its type needs ({fewest})")
    if (types == POLYHEDRON).any():
        _check_polyhedra(grid, types, where)


def _check_polyhedra(grid, types, where):
    """The face stream of each polyhedron: at least 4 faces of at least 3 points each, within
    the stream, of points that exist (VTK 9.1 to 9.3: GetFaces, a stream per cell; later
    versions: GetPolyhedronFaces, a cell array of faces)."""
    n = grid.GetNumberOfPoints()
    if hasattr(grid, "GetPolyhedronFaces"):
        faces = grid.GetPolyhedronFaces()
        if faces is None:
            _fail(where, "its polyhedra have no faces")
        face_offsets, face_ids = _connectivity(faces)
        if (np.diff(face_offsets) < 3).any() or ((face_ids < 0) | (face_ids >= n)).any():
            _fail(where, "a polyhedron face has fewer than 3 points or refers to a point that "
                         "does not exist")
        return
    stream = grid.GetFaces()
    locations = grid.GetFaceLocations()
    if stream is None or locations is None:
        _fail(where, "its polyhedra have no faces")
    stream = vtk_to_numpy(stream).astype(np.int64)
    locations = vtk_to_numpy(locations).astype(np.int64)
    for cell in np.flatnonzero(types == POLYHEDRON):
        at = int(locations[cell]) if cell < locations.size else -1
        if not 0 <= at < stream.size or stream[at] < 4:
            _fail(where, f"polyhedron {cell:,} has no valid face list")
        at += 1
        for _ in range(int(stream[at - 1])):
            count = int(stream[at]) if at < stream.size else -1
            face = stream[at + 1:at + 1 + count]
            if count < 3 or at + 1 + count > stream.size or ((face < 0) | (face >= n)).any():
                _fail(where, f"polyhedron {cell:,} has a face of fewer than 3 points, past the "
                             "end of its face list, or of points that do not exist")
            at += 1 + count


def _triangles(offsets, ids, strips):
    """Corner point ids (3 arrays) of the fans of polygons, or of the triangles of strips."""
    sizes = np.diff(offsets)
    cell = np.repeat(np.arange(sizes.size), sizes)
    local = np.arange(ids.size) - offsets[:-1][cell]
    inner = np.flatnonzero((local >= (2 if strips else 1)) & (local <= sizes[cell] - 2 + strips))
    if strips:
        return ids[inner - 2], ids[inner - 1], ids[inner]
    return ids[offsets[:-1][cell[inner]]], ids[inner], ids[inner + 1]


def _check_area(data, where):
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    diagonal2 = float(((points.max(axis=0) - points.min(axis=0)) ** 2).sum())
    area = 0.0
    for cells, strips in ((data.GetPolys(), False), (data.GetStrips(), True)):
        a, b, c = _triangles(*_connectivity(cells), strips)
        area += 0.5 * float(np.linalg.norm(np.cross(points[b] - points[a],
                                                    points[c] - points[a]), axis=1).sum())
    if not area > AREA_FRACTION * diagonal2:
        _fail(where, f"no renderable area: the {data.GetNumberOfCells():,} polygons are "
                     "degenerate (collinear or repeated points)")
