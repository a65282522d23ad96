# SPDX-License-Identifier: BSD-3-Clause
"""Fuzz test of the readers behind the command-line renderer (issues 20 and 38): 1100 mutated
variants of small valid files, 100 of each: binary and ASCII PLY, binary and ASCII STL and OBJ
of a small mesh (hostile_meshes.sphere), legacy VTK polydata (ASCII and binary) and
unstructured grid, XML
unstructured grid (ASCII arrays) and polydata (appended raw points) and a PDB chain:
truncations, byte changes (anywhere, or in the data after a header) and inflated counts (PLY
element counts, the binary STL's triangle count, OBJ face indices, ASCII STL facets cut short,
legacy POINTS/POLYGONS/CELLS/CELL_TYPES counts and sizes, XML Number* attributes, array values
and the appended block's size, PDB serial numbers), made by a seeded generator, so every run
tests the same files.

None may crash, hang or end as success with a blank image:
1. every variant is loaded and shown (simple.load, simple.show: the readers, the checks, the
   isolated read of simple.ISOLATED_FORMATS, the surface and normals filters) in a worker
   process, a batch of variants each, with a time limit per variant (a crash or a hang is
   blamed on the variant it happened in, and the rest of the batch goes on in a new worker);
   each ends loaded or refused with ValueError/OSError (any other exception is a failure);
2. the full command-line renderer (python3 -m vtkssao.render, 96x72) runs for up to RENDERS
   distinct meshes that loaded (variants that load the same points and cells render the same),
   taken in turn from each format, with a time limit each: exit 0 with an image that has a
   foreground, or exit 2 with a message.

Runtime, measured under ctest on 2 shared cores (Debian 12, Xvfb, llvmpipe): 101 s; phase 1
(1000 variants) 66 s, 40 s of it two XML variants whose read VTK does not end (stopped by
the isolated read's time limit), phase 2 (60 renders) 35 s. What it found: a binary PLY whose
vertex count was raised by one read as faces of 0 points, on which vtkPolyDataNormals
segfaulted (meshcheck.check_mesh refuses polygons of fewer than 3 points); in the legacy and
XML readers, 11 segfaults, 3 aborts and 2 reads that do not end, on which load() now says so.

usage: TestSSAORenderFuzz.py OUTPUT_DIR
"""
import hashlib
import os
import random
import re
import select
import struct
import subprocess
import sys
import time
import traceback

import hostile_meshes as hm

SEED = 20
VARIANTS_PER_BASE = 100
# seconds a variant may take to load and show: more than simple's limit of an isolated read
# of a small file (READ_TIME_LIMIT), which ends the reads VTK does not end
LOAD_LIMIT = 40.0
# the most distinct loaded meshes rendered by the CLI (phase 2), taken in turn from each format
RENDERS = 60
RENDER_LIMIT = 60.0  # seconds a render may take
SIZE = "96x72"
BACKGROUND = (0.32, 0.34, 0.43)


def bases():
    """The valid files mutated: (name, contents, where the data after a header starts)."""
    points, faces = hm.sphere()
    binary_ply = hm.ply(points, faces)
    ascii_ply = hm.ply(points, faces, binary=False)
    header = lambda data: data.index(b"end_header\n") + len(b"end_header\n")  # noqa: E731
    legacy = hm.legacy_vtk(points, faces)
    binary = hm.legacy_vtk_binary(points, faces)
    # a grid of tetrahedra and a hexahedron, for the unstructured-grid readers
    cells = [(0, 1, 2, 3), (1, 2, 3, 4), (2, 3, 4, 5), (0, 1, 2, 3, 4, 5, 6, 7)]
    types = [10, 10, 10, 12]
    grid = hm.legacy_grid_cells(points, cells, types)
    xml_grid = hm.vtu(points, cells, types)
    xml_poly = hm.vtp(points, faces)
    molecule = hm.pdb(atoms=12)
    data = lambda text, tag: text.index(tag) + len(tag)  # noqa: E731
    return [("binary.ply", binary_ply, header(binary_ply)),
            ("ascii.ply", ascii_ply, header(ascii_ply)),
            ("binary.stl", hm.stl_binary(points, faces), 84),
            ("ascii.stl", hm.stl_ascii(points, faces), 0),
            ("mesh.obj", hm.obj(points, faces), 0),
            ("polydata.vtk", legacy, data(legacy, b"float\n")),
            ("binary.vtk", binary, data(binary, b"float\n")),
            ("grid.vtk", grid, data(grid, b"float\n")),
            ("grid.vtu", xml_grid, data(xml_grid, b"<Points>")),
            ("appended.vtp", xml_poly, data(xml_poly, RAW)),
            ("chain.pdb", molecule, 0)]


# Where an XML file's appended raw data start
RAW = b'encoding="raw">\n_'
# The numbers inflate() may change, by format: declared counts and sizes, and ids.
COUNTS = {".vtk": rb"(?:POINTS|POLYGONS|CELLS|CELL_TYPES) (\d+)|(?:POLYGONS|CELLS) \d+ (\d+)",
          ".vtu": rb'Number\w+="(\d+)"|format="ascii">(\d+)',
          ".vtp": rb'Number\w+="(\d+)"|format="ascii">(\d+)',
          ".pdb": rb"ATOM  ( *\d+)"}


def inflate(rng, name, data):
    """`data` with a count or an index made larger (or otherwise wrong)."""
    big = rng.choice((1, 2, 10, 1000, 10 ** 6, 2 ** 31 - 1, 2 ** 32 - 1, 4 * 10 ** 9))
    if name.endswith(".ply"):
        counts = list(re.finditer(rb"element (\w+) (\d+)", data))
        found = rng.choice(counts)
        value = rng.choice((int(found.group(2)) + big, 0, big))
        return data[:found.start(2)] + str(value).encode() + data[found.end(2):]
    ext = os.path.splitext(name)[1]
    if ext == ".vtp" and rng.random() < 0.3:
        at = data.index(RAW) + len(RAW)  # the appended block's declared size in bytes (UInt64)
        return data[:at] + struct.pack("<Q", rng.choice((big, 2 ** 63, 0))) + data[at + 8:]
    if ext in COUNTS:
        found = rng.choice(list(re.finditer(COUNTS[ext], data)))
        group = 1 if found.group(1) is not None else 2
        value = rng.choice((int(found.group(group)) + big, 0, big))
        return data[:found.start(group)] + str(value).encode() + data[found.end(group):]
    if name == "binary.stl":
        return data[:80] + struct.pack("<I", (len(data) - 84) // 50 + big & 0xFFFFFFFF) + data[84:]
    if name == "ascii.stl":
        cut = data.index(b"endsolid")
        return data[:cut] + b"  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n" \
            + data[cut:] * rng.randint(0, 1)
    faces = list(re.finditer(rb"(?m)^f( \d+)+", data))
    found = rng.choice(faces)
    index = rng.choice(list(re.finditer(rb"\d+", found.group(0))))
    value = rng.choice((big, 0, -big))
    start = found.start() + index.start()
    return data[:start] + str(value).encode() + data[found.start() + index.end():]


def mutate(rng, name, data, body):
    """One variant of `data`: (kind of mutation, contents)."""
    kind = rng.choice(("truncate", "truncate", "flip", "flip body", "flip body", "inflate",
                       "inflate"))
    if kind == "truncate":
        return kind, data[:rng.randrange(1, len(data))]
    if kind.startswith("flip"):
        mutated = bytearray(data)
        start = body if kind == "flip body" else 0
        for _ in range(rng.randint(1, 4)):
            at = rng.randrange(start, len(data))
            mutated[at] = rng.randrange(256) if rng.random() < 0.5 else mutated[at] ^ (
                1 << rng.randrange(8))
        return kind, bytes(mutated)
    return kind, inflate(rng, name, data)


def variants(out_dir):
    """Writes the variants; [(path, description)]."""
    rng = random.Random(SEED)
    folder = os.path.join(out_dir, "TestSSAORenderFuzz")
    os.makedirs(folder, exist_ok=True)
    made = []
    for name, data, body in bases():
        for i in range(VARIANTS_PER_BASE):
            kind, contents = mutate(rng, name, data, body)
            path = os.path.join(folder, f"{i:03d}-{name}")
            with open(path, "wb") as f:
                f.write(contents)
            made.append((path, f"{os.path.basename(path)} ({kind})"))
    return made


def digest(data):
    """A hash of what was loaded: points and cells (and cell types) of a mesh, atoms of a
    molecule."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkMolecule, vtkPolyData
    if isinstance(data, vtkMolecule):
        parts = [vtk_to_numpy(data.GetAtomicPositionArray().GetData()),
                 vtk_to_numpy(data.GetAtomicNumberArray())]
    elif isinstance(data, vtkPolyData):
        parts = [vtk_to_numpy(data.GetPoints().GetData())] + [
            vtk_to_numpy(cells.GetConnectivityArray())
            for cells in (data.GetVerts(), data.GetLines(), data.GetPolys(), data.GetStrips())]
    else:
        parts = [vtk_to_numpy(data.GetPoints().GetData()),
                 vtk_to_numpy(data.GetCells().GetConnectivityArray()),
                 vtk_to_numpy(data.GetCellTypesArray())]
    h = hashlib.sha1()
    for part in parts:
        h.update(part.tobytes() + b"|")
    return h.hexdigest()


def worker(paths):
    """Loads and shows each file; prints "start PATH", then "ok PATH HASH" (a hash of the
    points and cells), "refused PATH message" or "bug PATH exception" for each."""
    from vtkssao import simple
    for path in paths:
        print("start", path, flush=True)
        try:
            simple.reset_session()
            data = simple.load(path)
            simple.show()
            print("ok", path, digest(data), flush=True)
        except (OSError, ValueError) as error:
            print("refused", path, str(error).replace("\n", " "), flush=True)
        except Exception:  # noqa: BLE001  (anything else is a bug of the checks)
            print("bug", path, traceback.format_exc().replace("\n", " | "), flush=True)


def load_all(paths):
    """Phase 1: {path: ("ok", hash) | ("refused", message) | ("bug" | "crash" | "hang", text)}."""
    import ssao_testing
    results = {}
    todo = list(paths)
    while todo:
        proc = subprocess.Popen([ssao_testing.PYTHON, __file__, "--worker", *todo],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                stdin=subprocess.DEVNULL, text=True)
        current = None
        while True:
            ready, _, _ = select.select([proc.stdout], [], [], LOAD_LIMIT)
            if not ready:
                proc.kill()
                results[current or todo[0]] = ("hang", f"over {LOAD_LIMIT} s")
                break
            line = proc.stdout.readline()
            if not line:
                break
            word, path, *rest = line.rstrip("\n").split(" ", 2)
            if word == "start":
                current = path
            else:
                results[path] = (word, rest[0] if rest else "")
                current = None
        status = proc.wait()
        if current is not None and current not in results:
            results[current] = ("crash", f"worker exit {status}")
        todo = [p for p in todo if p not in results]
    return results


def has_foreground(path):
    import numpy as np
    import ssao_testing
    rgb = ssao_testing.read_png(path)
    return bool((np.abs(rgb - np.array(BACKGROUND) * 255) > 3).any())


def render_all(paths, out_dir):
    """Phase 2: the CLI on each path; [failure]."""
    import ssao_testing
    failures = []
    out = os.path.join(out_dir, "TestSSAORenderFuzz.png")
    for path in paths:
        if os.path.exists(out):
            os.remove(out)
        try:
            done = subprocess.run([ssao_testing.PYTHON, "-m", "vtkssao.render", path, "-o", out,
                                   "--size", SIZE], capture_output=True, text=True,
                                  stdin=subprocess.DEVNULL, timeout=RENDER_LIMIT)
        except subprocess.TimeoutExpired:
            failures.append(f"{path}: the render hangs (over {RENDER_LIMIT} s)")
            continue
        name = os.path.basename(path)
        if done.returncode == 0:
            if not os.path.exists(out) or not has_foreground(out):
                failures.append(f"{name}: exit 0 with a blank image")
        elif done.returncode != 2 or "vtkssao-render: error:" not in done.stderr:
            failures.append(f"{name}: exit {done.returncode} "
                            f"({'a crash' if done.returncode < 0 else 'not 2 with a message'})")
        # the message of a failure (VTK's warnings of a success are not shown)
        last = done.stderr.strip().splitlines()[-1] if done.returncode and done.stderr.strip() \
            else ""
        print(f"render {name}: exit {done.returncode} {last[:160]}")
    return failures


def main(out_dir):
    import ssao_testing
    began = time.monotonic()
    made = variants(out_dir)
    results = load_all([path for path, _ in made])
    failures, counts, distinct = [], {}, {}
    for path, description in made:
        word, text = results[path]
        counts[word] = counts.get(word, 0) + 1
        print(f"load {description}: {word} {text[:160]}")
        if word in ("bug", "crash", "hang"):
            failures.append(f"{description}: {word}: {text}")
        elif word == "ok":
            distinct.setdefault(text, path)
    loaded = time.monotonic()
    print(f"phase 1: {len(made)} variants in {loaded - began:.1f} s: "
          + ", ".join(f"{n} {w}" for w, n in sorted(counts.items()))
          + f"; {len(distinct)} distinct meshes loaded")
    # (in turn from each format, in the variants' order: the same ones every run)
    by_format = {}
    for path in sorted(distinct.values()):
        by_format.setdefault(os.path.basename(path).split("-", 1)[-1], []).append(path)
    chosen = [paths[i] for i in range(max(map(len, by_format.values()), default=0))
              for paths in by_format.values() if i < len(paths)][:RENDERS]
    failures += render_all(chosen, out_dir)
    print(f"phase 2: {len(chosen)} renders in {time.monotonic() - loaded:.1f} s; "
          f"total {time.monotonic() - began:.1f} s")
    return ssao_testing.report(failures)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--worker"]:
        worker(sys.argv[2:])
    else:
        import ssao_testing
        sys.exit(main(ssao_testing.test_args().temp))
