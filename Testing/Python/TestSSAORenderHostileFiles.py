# SPDX-License-Identifier: BSD-3-Clause
"""Hostile input files against the command-line renderer (issue 20, the file part), each file
generated here (hostile_meshes: a small sphere as PLY, STL, OBJ, broken on purpose).

Every broken file must give exit status 2 (never a crash: the status is not negative), a
message on stderr that names the file and the problem, and leave an existing output file
byte for byte as it was: truncated or header-only PLY files, counts larger than the file
(1,000,000 vertices with 3 present, binary and ASCII; 4,000,000,000 vertices), face indices
out of range (PLY 99999999 and -5, OBJ 99999 and 0; a legacy VTK index out of range, found
after reading), a PLY face of 2 vertices (found by the fuzz test), a binary STL of random bytes, a truncated
binary or ASCII STL, an STL declaring 1e8 triangles with 10, a truncated OBJ, NaN or infinite
coordinates, all-degenerate or collinear triangles, --color-by a missing array on a molecule,
empty or garbage PLY, OBJ and VTK files (the message says what is wrong, not VTK's
"FORWARD_DIRECTION: 0" or "unknown error"), an output that cannot be written (the message names
the user's path, not the temporary file).

Coordinates of 1e35 or 1e-38 magnitudes are refused, saying that VTK does not render them (an
image of nothing but the background, or AO from view-space positions VTK no longer resolves,
measured: see vtkssao.meshcheck.RENDER_DIAGONAL).

What must render (exit 0, an image with a foreground): coordinates of 1e32 and 1e-19
magnitudes, a PLY point cloud (vertices only, shown as points), --color-by Normals (by
magnitude) and --color-by a vector array whose magnitude varies (blue and red of coolwarm
both present). A new PNG's mode follows the umask (0644 under 022, 0600 under 077); an existing
output keeps its mode (0644, 0640).

usage: TestSSAORenderHostileFiles.py OUTPUT_DIR
"""
import math
import os
import random
import re
import shutil
import stat
import struct
import subprocess
import sys

import numpy as np

import hostile_meshes as hm
import ssao_testing

SIZE = "160x120"
KEPT = b"an existing output file, to be kept byte for byte when rendering fails\n"


def run(*args, umask=None):
    """Runs vtkssao-render with `args` (and `umask`); (status, stdout, stderr)."""
    done = subprocess.run([ssao_testing.PYTHON, "-m", "vtkssao.render", *args, "--size", SIZE],
                          capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=120,
                          preexec_fn=None if umask is None else (lambda: os.umask(umask)))
    return done.returncode, done.stdout, done.stderr


def legacy_grid(kind, nan=False):
    """A legacy VTK file (bytes) of a dataset whose points are implicit: STRUCTURED_POINTS
    (image data, 9^3 points) or RECTILINEAR_GRID (3^3); with nan, a NaN spacing or coordinate."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkRectilinearGrid
    from vtkmodules.vtkIOLegacy import vtkDataSetWriter
    if kind == "image":
        data = vtkImageData()
        data.SetDimensions(9, 9, 9)
        data.SetSpacing(float("nan") if nan else 0.25, 0.25, 0.25)
    else:
        data = vtkRectilinearGrid()
        data.SetDimensions(3, 3, 3)
        for axis, setter in enumerate((data.SetXCoordinates, data.SetYCoordinates,
                                       data.SetZCoordinates)):
            values = vtkDoubleArray()
            for v in (0.0, 1.0, float("nan") if nan and axis == 2 else 2.0):
                values.InsertNextValue(v)
            setter(values)
    writer = vtkDataSetWriter()
    writer.SetInputData(data)
    writer.WriteToOutputStringOn()
    writer.Write()
    return writer.GetOutputStdString().encode("latin-1")


def ply_ascii(header, body):
    """An ASCII PLY file (bytes) from its header lines after 'format' and its body."""
    return b"ply\nformat ascii 1.0\n" + header + b"end_header\n" + body


XYZ = b"property float x\nproperty float y\nproperty float z\n"
FACE = b"element face 1\nproperty list uchar int vertex_indices\n"
TRIANGLE = b"0 0 0\n1 0 0\n0 1 0\n"


def ply_double_list_nan():
    """A binary PLY whose face index list is of doubles, one of them NaN."""
    header = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + XYZ
              + b"element face 1\nproperty list uchar double vertex_indices\nend_header\n")
    vertices = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    return header + vertices + struct.pack("<B3d", 3, 0.0, 1.0, float("nan"))


def broken_files():
    """(case, file name, contents, extra arguments, words the message must contain)."""
    points, faces = hm.sphere()
    good = hm.ply(points, faces)
    header = good[:good.index(b"end_header\n") + len(b"end_header\n")]
    stl = hm.stl_binary(points, faces)
    text = hm.obj(points, faces)
    rng = random.Random(20)
    noise = (rng.randbytes(80) + struct.pack("<I", 2677484531) + rng.randbytes(398 * 50))
    flat = [(float(i), 2.0 * i, 0.0) for i in range(6)]  # on one line
    nan = [(float("nan"), 0.0, 0.0)] + points[1:]
    return [
        # crashes before
        ("first half of a binary PLY", "half.ply", good[:len(good) // 2], (), "truncated"),
        ("PLY header without a body", "header.ply", header, (), "but 0 bytes remain"),
        ("binary PLY: 1,000,000 vertices, 3 present", "million.ply",
         hm.ply(points[:3], [(0, 1, 2)], vertices=1000000), (), "1,000,000 'vertex'"),
        ("ASCII PLY: 1,000,000 vertices, 3 present", "million-ascii.ply",
         hm.ply(points[:3], [(0, 1, 2)], binary=False, vertices=1000000), (),
         "declares 1,000,001 elements"),
        ("PLY: element vertex 4000000000", "huge.ply", hm.ply(points, faces, vertices=4000000000),
         (), "4,000,000,000 'vertex'"),
        ("PLY face index 99999999", "index-big.ply", hm.ply(points, faces[:-1] + [(0, 1, 99999999)]),
         (), "refers to vertex 99999999"),
        ("PLY face index -5", "index-negative.ply", hm.ply(points, [(0, -5, 1)] + faces), (),
         "'face' element 0 refers to vertex -5"),
        # found by the fuzz test: vtkPolyDataNormals crashes on a polygon of 2 points
        ("PLY face of 2 vertices", "face-short.ply", hm.ply(points, faces + [(0, 1)]), (),
         "polygon 80 has 2 points, fewer than a polygon needs (3)"),
        # a reader that lets an index out of range through: checked after reading
        ("legacy VTK polygon index 99", "index-big.vtk", hm.legacy_vtk(points, [(0, 1, 99)]), (),
         "polygon 0 refers to point 99, but the mesh has 42 points"),
        # VTK's readers or surface filter crash on these (issue 38): refused by the checks, or
        # the crash isolated in a child process (simple.ISOLATED_FORMATS)
        # (VTK 9.1's reader segfaults, VTK 9.3's says so)
        ("legacy VTK polygons whose cell-array size lies", "size-lies.vtk",
         hm.legacy_vtk(points, faces[:1], size=12), (),
         ("crashed on it (SIGSEGV)", "Error reading ascii cell data")),
        ("legacy VTK declaring 3 polygons with 2 listed", "count-lies.vtk",
         hm.legacy_vtk(points, faces[:2], polygons=3), (), "declares 3 POLYGONS but holds 2"),
        # VTK's message quotes the binary data it took for a keyword (not UTF-8: a
        # TypeError in the output catcher before, exit 1; the message differs by VTK version)
        ("binary legacy VTK declaring 10 of its 42 points", "points-less.vtk",
         hm.legacy_vtk_binary(points, faces).replace(b"POINTS 42", b"POINTS 10"), (),
         "cannot read"),
        ("legacy VTK hexahedron of 4 points", "short-hex.vtk",
         hm.legacy_grid_cells(points, [(0, 1, 2, 3)], [12]), (),
         "cell 0 (VTK cell type 12) has 4 points, its type has 8"),
        ("legacy VTK quadratic tetra of 4 points", "short-quadratic.vtk",
         hm.legacy_grid_cells(points, [(0, 1, 2, 3)], [24]), (),
         "cell 0 (VTK cell type 24) has 4 points, its type has 10"),
        # (polyhedra whose face lists run short: VTK's readers read on past them, into
        # whatever memory holds, and crash, read for ever or read garbage, from run to run;
        # what must hold is the refusal: exit 2, the file named, no crash)
        ("legacy VTK polyhedron of 4 faces with 2 listed", "polyhedron.vtk",
         hm.legacy_grid_cells(points, [(4, 3, 0, 1, 2, 3, 0, 1, 3)], [42]), (), "cannot read"),
        ("legacy VTK cell type 200", "type-200.vtk",
         hm.legacy_grid_cells(points, [(0, 1, 2)], [200]), (), "not a VTK cell type"),
        ("XML hexahedron of 4 points", "short-hex.vtu", hm.vtu(points, [(0, 1, 2, 3)], [12]), (),
         "cell 0 (VTK cell type 12) has 4 points, its type has 8"),
        ("XML quadratic tetra of 4 points", "short-quadratic.vtu",
         hm.vtu(points, [(0, 1, 2, 3)], [24]), (), "its type has 10"),
        ("XML polyhedron whose face list is too short", "polyhedron.vtu",
         hm.vtu(points, [(0, 1, 2, 3)], [42], faces=("100 3 0 1 2", "5")), (), "cannot read"),
        ("XML appended points: 10^12 declared", "huge-points.vtp",
         hm.vtp(points, faces, declared_points=10 ** 12), (), "crashed on it"),
        ("XML appended points: 4e9 declared in a block of 48e9 bytes", "huge-block.vtp",
         hm.vtp(points, faces, declared_points=4 * 10 ** 9, block=48 * 10 ** 9), (),
         "crashed on it"),
        # read as 0 or NaN by VTK's readers before (issue 38)
        ("ASCII PLY coordinate 'abc'", "abc.ply",
         ply_ascii(b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   b"element face 1\nproperty list uchar int vertex_indices\n",
                   b"abc 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), (), "'abc' is not a number (x)"),
        ("PDB atom at NaN", "nan.pdb", hm.pdb(coordinate="     nan"), (),
         "1 of 3 atoms have NaN or infinite coordinates"),
        ("OBJ f 1 2 99999", "index-big.obj", text + b"f 1 2 99999\n", (),
         "index 99999 refers to no 'v'"),
        ("OBJ f 0 1 2", "index-zero.obj", text + b"f 0 1 2\n", (), "index 0 refers to no 'v'"),
        ("OBJ relative index before the first vertex", "index-relative.obj",
         b"v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 1 0\n", (),
         "relative index -3 refers to no 'v' (only 2 come before that line)"),
        # VTK's reader reads these as 0: refused by the check (issue 38)
        ("OBJ vertex 'nan'", "nan.obj", b"v nan 0 0\n" + text, (), "not a finite number"),
        ("OBJ vertex 'inf'", "inf.obj", b"v 0 inf 0\n" + text, (), "not a finite number"),
        ("OBJ vertex 1e999", "overflow.obj", b"v 1e999 0 0\n" + text, (), "beyond double range"),
        # rendered as success before
        ("binary STL of random bytes", "noise.stl", noise, (), "2,677,484,531 triangles"),
        ("truncated binary STL", "cut.stl", stl[:-25], (), "but the file has"),
        ("STL declaring 1e8 triangles with 10", "promise.stl",
         hm.stl_binary(points, faces[:10], declared=100000000), (), "100,000,000 triangles"),
        ("truncated ASCII STL", "cut-ascii.stl", hm.stl_ascii(points, faces)[:3000], (),
         "does not end with 'endsolid'"),
        ("truncated OBJ", "cut.obj", text[:text.rindex(b" ")], (), "incomplete 'f' statement"),
        ("NaN coordinates", "nan.ply", hm.ply(nan, faces), (), "NaN or infinite coordinates"),
        ("infinite coordinates", "inf.stl",
         hm.stl_binary([(float("inf"), 0.0, 0.0)] + points[1:], faces), (),
         "NaN or infinite coordinates"),
        ("all-degenerate triangles", "degenerate.ply",
         hm.ply(points, [(i, i, i + 1) for i in range(len(points) - 1)]), (),
         "no renderable area"),
        ("collinear triangles", "collinear.obj", hm.obj(flat, [(0, 1, 2), (1, 3, 5), (0, 2, 4)]),
         (), "no renderable area"),
        ("coordinates of 1e35", "huge-coordinates.ply",
         hm.ply([tuple(1e35 * x for x in p) for p in points], faces), (), "outside the 1e-20"),
        ("coordinates of 1e-38", "tiny-coordinates.ply",
         hm.ply([tuple(1e-38 * x for x in p) for p in points], faces), (), "outside the 1e-20"),
        ("--color-by a missing array on a molecule", "chain.pdb", hm.pdb(), ("--color-by", "nope"),
         "no point array 'nope'"),
        # messages
        ("empty PLY", "empty.ply", b"", (), "the file is empty"),
        ("garbage PLY", "garbage.ply", b"this is not a PLY file\n" * 4, (), "not a PLY file"),
        ("garbage OBJ", "garbage.obj", b"this is not an OBJ file\n" * 4, (), "no vertex"),
        ("garbage VTK", "garbage.vtk", b"this is not a VTK file\n" * 4, (), "vtk"),
        # VTK's PLY reader crashed on these (issue 38)
        ("PLY vertex without z", "no-z.ply",
         ply_ascii(b"element vertex 3\nproperty float x\nproperty float y\n" + FACE,
                   b"0 0\n1 0\n0 1\n3 0 1 2\n"), (), "the 'vertex' element has no 'z' property"),
        ("PLY vertex without x, y, z", "no-xyz.ply",
         ply_ascii(b"element vertex 3\nproperty float u\n" + FACE, b"0\n1\n2\n3 0 1 2\n"), (),
         "has no 'x', 'y', 'z' properties"),
        ("PLY faces before vertices", "face-first.ply",
         ply_ascii(FACE + b"element vertex 3\n" + XYZ, b"3 0 1 2\n" + TRIANGLE), (),
         "the 'face' element comes before the 'vertex' element"),
        ("PLY index list not named vertex_indices", "corners.ply",
         ply_ascii(b"element vertex 3\n" + XYZ + b"element face 1\n"
                   b"property list uchar int corners\n", TRIANGLE + b"3 0 1 2\n"), (),
         "no list named 'vertex_indices' or 'vertex_index' (its lists: 'corners')"),
        ("PLY NaN index in a double list", "nan-index.ply", ply_double_list_nan(), (),
         "refers to vertex nan"),
        ("PLY comment line of 900 kB", "long-comment.ply",
         ply_ascii(b"comment " + b"y" * 900000 + b"\nelement vertex 3\n" + XYZ + FACE,
                   TRIANGLE + b"3 0 1 2\n"), (), "reads header lines of at most 4,095"),
        # messages (issue 38)
        ("OBJ with a UTF-8 byte-order mark", "bom.obj", b"\xef\xbb\xbf" + text, (),
         "UTF-8 byte-order mark"),
        ("PLY header with a NUL byte", "nul.ply",
         ply_ascii(b"elem\x00ent vertex 3\n" + XYZ, TRIANGLE), (), "'elem\\x00ent vertex 3'"),
        # the legacy reader only warned, and the render went on with what it had (issue 38)
        ("legacy VTK declaring 5 points, holding 3", "short-points.vtk",
         b"# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 5 float\n"
         b"0 0 0\n1 0 0\n0 1 0\nPOLYGONS 1 4\n3 0 1 2\n", (),
         "Possible mismatch of datasize with declaration"),
        # implicit points (issue 38: a traceback before)
        # (errors of the legacy readers vtkGenericDataObjectReader makes inside: printed only,
        # and the read taken as a success, before)
        ("STRUCTURED_POINTS with a NaN spacing", "nan-image.vtk", legacy_grid("image", True),
         (), "Error reading spacing"),
        ("RECTILINEAR_GRID with a NaN coordinate", "nan-rectilinear.vtk",
         legacy_grid("rectilinear", True), (), "Unrecognized keyword: nan"),
    ]


def check_failures(out_dir):
    failures = []
    out = os.path.join(out_dir, "TestSSAORenderHostileFiles.png")
    for case, name, contents, extra, words in broken_files():
        path = os.path.join(out_dir, "hostile-" + name)
        with open(path, "wb") as f:
            f.write(contents)
        with open(out, "wb") as f:
            f.write(KEPT)
        status, _, stderr = run(path, "-o", out, *extra)
        with open(out, "rb") as f:
            kept = f.read() == KEPT
        problems = [what for what, bad in (
            (f"exit {status}, not 2", status != 2), ("a crash", status < 0),
            (f"no '{words}'", not any(w in stderr for w in (
                words if isinstance(words, tuple) else (words,)))),
            ("the file not named", path not in stderr),
            ("VTK's pipeline text", "FORWARD_DIRECTION" in stderr or "unknown error" in stderr),
            ("the existing output changed", not kept)) if bad]
        last = stderr.strip().splitlines()[-1] if stderr.strip() else ""
        print(f"{'FAILED' if problems else 'ok'}: {case}: exit {status}: {last}")
        if problems:
            failures.append(f"{case}: " + ", ".join(problems))
        os.remove(path)
    # an input path longer than the system takes: said so, not "no such file"
    long_path = os.path.join(out_dir, "a" * 300 + ".ply")
    status, _, stderr = run(long_path, "-o", out)
    print(f"over-long input path: exit {status}: {stderr.strip()[-80:]}")
    if status != 2 or "File name too long" not in stderr:
        failures.append(f"an over-long input path: exit {status}, not 'File name too long'")
    # the output cannot be written: the message names it, not the temporary file
    folder = os.path.join(out_dir, "TestSSAORenderHostileFiles-folder.png")
    os.makedirs(folder, exist_ok=True)
    status, _, stderr = run("-o", folder)
    print(f"output is a folder: exit {status}: {stderr.strip()}")
    if status != 2 or f"cannot write '{folder}'" not in stderr or ".vtkssao-" in stderr \
            or re.search(r"tmp\w{8}", stderr):
        failures.append("an output that cannot be written: not exit 2 naming the user's path")
    if [n for n in os.listdir(out_dir) if n.startswith(".vtkssao-")]:
        failures.append("a temporary file was left behind")
    shutil.rmtree(folder)
    return failures


def foreground(path, background=(0.32, 0.34, 0.43)):
    rgb = ssao_testing.read_png(path)
    return rgb, (np.abs(rgb - np.array(background) * 255) > 3).any(axis=2)


def vector_mesh(path):
    """A VTP sphere with a point array "velocity" of 3 components, its magnitude 0..2."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    source = vtkSphereSource()
    source.SetThetaResolution(32)
    source.SetPhiResolution(16)
    source.Update()
    mesh = source.GetOutput()
    points = np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())])
    velocity = np.zeros_like(points)
    # only z: its magnitude varies across the view, its x component is 0
    velocity[:, 2] = points[:, 0] + 1.0
    array = numpy_to_vtk(velocity, deep=1)
    array.SetName("velocity")
    mesh.GetPointData().AddArray(array)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    writer.Write()


def check_renders(out_dir):
    """What must render: extreme magnitudes, a point cloud, colouring by vectors."""
    failures = []
    points, faces = hm.sphere(12, 16)
    out = os.path.join(out_dir, "TestSSAORenderHostileFiles-render.png")
    vtp = os.path.join(out_dir, "hostile-velocity.vtp")
    vector_mesh(vtp)
    cases = {
        "coordinates of 1e32": (hm.ply([tuple(1e32 * x for x in p) for p in points], faces), ()),
        "coordinates of 1e-19": (hm.ply([tuple(1e-19 * x for x in p) for p in points], faces),
                                 ()),
        "PLY point cloud": (hm.ply(points, None), ()),
        # 900 kB of comment lines in the header (issue 38: refused before)
        "PLY with 900 kB of comments": (ply_ascii(
            b"".join(b"comment line %d of a long block of comments, 75 bytes each xx\n" % i
                     for i in range(12000)) + b"element vertex 3\n" + XYZ + FACE,
            TRIANGLE + b"3 0 1 2\n"), ()),
        # datasets with implicit points: their outer surface
        "legacy STRUCTURED_POINTS": (legacy_grid("image"), (), "vtk"),
        "legacy RECTILINEAR_GRID": (legacy_grid("rectilinear"), (), "vtk"),
        # OBJ's relative (negative) indices, each face right after its own vertices
        "OBJ relative indices": (b"".join(
            b"".join(b"v %r %r %r\n" % points[i] for i in face) + b"f -3 -2 -1\n"
            for face in faces), (), "obj"),
        # a 250-gon overlapping itself, its two lobes wound opposite ways: no polygon normal,
        # which VTK shades black (issue 38); shaded flat instead, so it must be lit
        "self-overlapping 250-gon": (hm.ply(
            [(math.sin(2 * math.pi * i / 250), math.sin(2 * math.pi * i / 250)
              * math.cos(2 * math.pi * i / 250), 0.0) for i in range(250)],
            [tuple(range(250))]), ()),
        "--color-by Normals": (hm.ply(points, faces), ("--color-by", "Normals")),
        "--color-by velocity (3 components)": (None, ("--color-by", "velocity", "--colormap",
                                                      "coolwarm", "--no-ao")),
    }
    for case, (contents, extra, *ext) in cases.items():
        path = vtp
        if contents is not None:
            path = os.path.join(out_dir, "hostile-render." + (ext[0] if ext else "ply"))
            with open(path, "wb") as f:
                f.write(contents)
        if os.path.exists(out):
            os.remove(out)
        status, stdout, stderr = run(path, "-o", out, *extra)
        print(f"{case}: exit {status}: {stdout.strip()} {stderr.strip()}")
        if status != 0 or not os.path.exists(out):
            failures.append(f"{case}: exit {status}")
            continue
        rgb, mask = foreground(out)
        print(f"  foreground {100 * mask.mean():.1f} %")
        if not mask.any():
            failures.append(f"{case}: nothing but the background")
        # lit: the default surface colour is a light grey, dark only where AO darkens it
        lit = float(rgb[mask].mean()) if mask.any() else 0.0
        print(f"  mean level of the foreground {lit:.0f}")
        if lit < 60:
            failures.append(f"{case}: a dark silhouette (mean level {lit:.0f})")
        if "velocity" in case:
            # coolwarm: low magnitudes blue, high red
            red = ((rgb[..., 0] > rgb[..., 2] + 40) & mask).sum()
            blue = ((rgb[..., 2] > rgb[..., 0] + 40) & mask).sum()
            print(f"  red pixels {red}, blue pixels {blue}")
            if red < 50 or blue < 50:
                failures.append(f"{case}: not coloured by the magnitude (one colour)")
    return failures


def check_help():
    done = subprocess.run([ssao_testing.PYTHON, "-m", "vtkssao.render", "--help"],
                          capture_output=True, text=True)
    words = " ".join(done.stdout.split())
    if "by its magnitude if it has several components" not in words:
        return ["--help does not say that --color-by colours a vector by its magnitude"]
    return []


def check_modes(out_dir):
    """A new PNG follows the umask; an existing PNG keeps its mode."""
    failures = []
    out = os.path.join(out_dir, "TestSSAORenderHostileFiles-mode.png")
    mode = lambda: stat.S_IMODE(os.stat(out).st_mode)  # noqa: E731
    for umask, expected in ((0o022, 0o644), (0o077, 0o600)):
        if os.path.exists(out):
            os.remove(out)
        status = run("-o", out, umask=umask)[0]
        print(f"new file under umask {umask:03o}: exit {status}, mode {mode():03o}")
        if status != 0 or mode() != expected:
            failures.append(f"a new PNG under umask {umask:03o} is not {expected:03o}")
    for existing in (0o644, 0o640):
        os.chmod(out, existing)
        status = run("-o", out, umask=0o077)[0]
        print(f"existing file of mode {existing:03o}: exit {status}, mode {mode():03o}")
        if status != 0 or mode() != existing:
            failures.append(f"an existing {existing:03o} PNG became {mode():03o}")
    os.remove(out)
    return failures


def check_output_links(out_dir):
    """-o a symbolic link: the image replaces the file it leads to and the link stays a link;
    -o a read-only PNG, or a link to a device: exit 2 saying why, nothing written."""
    failures = []
    real = os.path.join(out_dir, "TestSSAORenderHostileFiles-real.png")
    link = os.path.join(out_dir, "TestSSAORenderHostileFiles-link.png")
    readonly = os.path.join(out_dir, "TestSSAORenderHostileFiles-readonly.png")
    device = os.path.join(out_dir, "TestSSAORenderHostileFiles-device.png")
    for path in (real, link, readonly, device):
        if os.path.lexists(path):
            os.remove(path)  # (removing needs no write permission on the file)
    with open(real, "wb") as f:
        f.write(KEPT)
    os.symlink(os.path.basename(real), link)
    status, _, stderr = run("-o", link)
    with open(real, "rb") as f:
        png = f.read(8) == b"\x89PNG\r\n\x1a\n"
    print(f"-o a symbolic link: exit {status}, still a link {os.path.islink(link)}, "
          f"its file a PNG {png}")
    if status != 0 or not os.path.islink(link) or not png:
        failures.append(f"-o a symbolic link: exit {status}, link kept {os.path.islink(link)}, "
                        f"the file it leads to written {png}")
    with open(readonly, "wb") as f:
        f.write(KEPT)
    os.chmod(readonly, 0o444)
    status, _, stderr = run("-o", readonly)
    with open(readonly, "rb") as f:
        kept = f.read() == KEPT
    print(f"-o a read-only PNG: exit {status}: {stderr.strip()[-90:]}")
    if status != 2 or "read-only" not in stderr or not kept:
        failures.append(f"-o a read-only PNG: exit {status}, kept {kept}")
    os.chmod(readonly, 0o644)
    if os.path.exists("/dev/full"):
        os.symlink("/dev/full", device)
        status, _, stderr = run("-o", device)
        print(f"-o a link to /dev/full: exit {status}: {stderr.strip()[-90:]}")
        if status != 2 or "not a regular file" not in stderr or not os.path.islink(device):
            failures.append(f"-o a link to /dev/full: exit {status}")
    return failures


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    failures = check_failures(out_dir) + check_renders(out_dir) + check_help() \
        + check_modes(out_dir) + check_output_links(out_dir)
    return ssao_testing.report(failures)


if __name__ == "__main__":
    sys.exit(main(ssao_testing.test_args().temp))
