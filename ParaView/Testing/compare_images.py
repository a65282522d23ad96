# SPDX-License-Identifier: BSD-3-Clause
"""Compares PNG images written by the plugin's tests (run by pvpython: ParaView's VTK and numpy).

    compare_images.py same A B [--max-mean M] [--max-fraction F]
        A and B agree: the mean absolute difference (0-1 per channel) at most M, and at most
        a fraction F of the pixels differ by more than 2/255 (the image tests' strict bound).
    compare_images.py differ A B --min-pixels N
        A and B disagree: at least N pixels differ by more than 0.05 (the per-rank seams).
"""
import argparse
import sys

import numpy
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise SystemExit("cannot read %s" % path)
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)[:, :3] / 255.0
    return image.GetDimensions(), pixels


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("mode", choices=["same", "differ"])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--max-mean", type=float, default=0.001)
    parser.add_argument("--max-fraction", type=float, default=0.001)
    parser.add_argument("--min-pixels", type=int, default=100)
    args = parser.parse_args()
    size_a, a = read(args.a)
    size_b, b = read(args.b)
    if size_a != size_b:
        print("sizes differ: %s and %s" % (size_a, size_b))
        return 1
    difference = numpy.abs(a - b).max(axis=1)
    mean = float(numpy.abs(a - b).mean())
    over_strict = int((difference > 2.0 / 255.0).sum())
    over_seam = int((difference > 0.05).sum())
    print("%s vs %s: largest %.4f, mean %.6f, pixels over 2/255: %d of %d, over 0.05: %d"
          % (args.a, args.b, difference.max(), mean, over_strict, difference.size, over_seam))
    if args.mode == "same":
        ok = mean <= args.max_mean and over_strict <= args.max_fraction * difference.size
    else:
        ok = over_seam >= args.min_pixels
    print("ok" if ok else "FAILED (%s)" % args.mode)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
