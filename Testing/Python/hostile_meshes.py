# SPDX-License-Identifier: BSD-3-Clause
"""Small meshes and their files, written byte by byte (no VTK writer), for the hostile-file and
fuzz tests: a valid closed mesh (a low-resolution sphere) as binary and ASCII PLY, binary and
ASCII STL and OBJ, with the knobs to break them (declared counts, raw indices, coordinates)."""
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
