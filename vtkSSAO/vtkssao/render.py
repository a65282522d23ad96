"""vtkssao-render: render a mesh file with screen-space ambient occlusion to an image.

    python3 -m vtkssao.render part.stl -o part.png --azimuth 30 --elevation 20
    python3 -m vtkssao.render molecule.pdb -o molecule.png --side-by-side
    python3 -m vtkssao.render -o default.png          # the built-in default scene

Headless: offscreen rendering (run under xvfb-run with an X11 build of VTK). Exit status 0 on
success; 2 with a message on stderr for a bad option, a missing, unreadable or empty file or an
unknown format; no output file is written then (images are written atomically).
"""
import argparse
import math
import os
import sys

from . import simple
from .scenes import DEFAULT_SCENE, show_default_scene


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not WIDTHxHEIGHT, e.g. 1280x720")
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"size {w}x{h} outside 1x1 .. 16384x16384")
    return w, h


def _positive(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"{text} must be a positive finite number")
    return v


def _in_range(lo, hi, kind=float):
    def parse(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a {kind.__name__}")
        if not (lo <= v <= hi):
            raise argparse.ArgumentTypeError(f"{text} outside [{lo}, {hi}]")
        return v
    return parse


def _finite(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"{text} is not finite")
    return v


def _color(text):
    try:
        rgb = tuple(float(v) for v in text.split(","))
    except ValueError:
        rgb = ()
    if len(rgb) != 3 or not all(0.0 <= v <= 1.0 for v in rgb):
        raise argparse.ArgumentTypeError(f"'{text}' is not R,G,B with values in [0, 1]")
    return rgb


def make_parser():
    p = argparse.ArgumentParser(
        prog="vtkssao-render",
        description="Render a mesh file with screen-space ambient occlusion to a PNG image. "
                    "Formats: " + ", ".join(sorted(simple.FORMATS)) + ". Without a file, the "
                    "built-in default scene (" + DEFAULT_SCENE + ") is rendered.")
    p.add_argument("input", nargs="?", help="mesh or molecule file")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--size", type=_size, default=(1280, 720), help="WIDTHxHEIGHT (1280x720)")
    p.add_argument("--method", choices=simple.METHODS, default="hemisphere",
                   help="AO estimator: hemisphere kernel, horizon-based GTAO or visibility "
                   "bitmask (hemisphere)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--radius", type=_positive, help="AO radius in world units")
    g.add_argument("--radius-fraction", type=_in_range(1e-4, 1.0),
                   help="AO radius as a fraction of the scene's bounding diagonal (0.1)")
    p.add_argument("--kernel-size", type=_in_range(1, 256, int), default=16,
                   help="AO samples per pixel, 1..256 (16)")
    p.add_argument("--bias", type=_in_range(0.0, 0.5), default=0.025,
                   help="depth bias as a fraction of the radius, 0..0.5 (0.025)")
    p.add_argument("--intensity", type=_in_range(0.0, 10.0), default=1.0,
                   help="AO exponent, 0..10 (1)")
    p.add_argument("--no-blur", action="store_true", help="do not blur the AO")
    p.add_argument("--azimuth", type=_finite, default=0.0, help="camera azimuth, degrees")
    p.add_argument("--elevation", type=_finite, default=0.0, help="camera elevation, degrees")
    p.add_argument("--zoom", type=_positive, default=1.0, help="camera zoom factor")
    p.add_argument("--parallel", action="store_true", help="parallel (orthographic) projection")
    p.add_argument("--background", type=_color, default=(0.32, 0.34, 0.43), help="R,G,B")
    p.add_argument("--color", type=_color, default=(0.85, 0.85, 0.85), help="surface R,G,B")
    p.add_argument("--color-by", metavar="ARRAY", help="colour by this point array")
    p.add_argument("--colormap", choices=sorted(simple.COLORMAPS), default="viridis")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--ao-only", action="store_true", help="show the AO factor in gray")
    mode.add_argument("--no-ao", action="store_true", help="render without ambient occlusion")
    mode.add_argument("--side-by-side", action="store_true",
                      help="without AO on the left, with AO on the right")
    return p


def _side_by_side(left, right):
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    append = vtkImageAppend()
    append.SetAppendAxis(0)
    append.AddInputData(left)
    append.AddInputData(right)
    append.Update()
    return append.GetOutput()


def main(argv=None):
    parser = make_parser()
    args = parser.parse_args(argv)
    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        parser.error(f"output folder '{out_dir}' does not exist")
    if not args.output.lower().endswith(".png"):
        parser.error(f"output '{args.output}' must end in .png")

    simple.reset_session()
    try:
        if args.input is None:
            print(f"vtkssao-render: no input file given, rendering the built-in default scene "
                  f"({DEFAULT_SCENE})")
            show_default_scene(simple, args.color_by or "height", args.colormap)
        else:
            simple.load(args.input)
            simple.show(color=args.color, color_by=args.color_by, colormap=args.colormap)
    except (OSError, ValueError) as error:
        print(f"vtkssao-render: error: {error}", file=sys.stderr)
        return 2

    simple.background(args.background)
    if args.input is None and args.azimuth == 0.0 and args.elevation == 0.0:
        simple.camera(zoom=1.3 * args.zoom, parallel=args.parallel)  # the default scene's view
    else:
        simple.camera(args.azimuth, args.elevation, args.zoom, args.parallel)
    ssao = simple.ambient_occlusion(
        enabled=not (args.no_ao or args.side_by_side), radius=args.radius,
        radius_fraction=args.radius_fraction, kernel_size=args.kernel_size, bias=args.bias,
        intensity=args.intensity, blur=not args.no_blur, ao_only=args.ao_only,
        method=args.method)
    image = simple.capture(args.size)
    if args.side_by_side:
        simple.ambient_occlusion(enabled=True)
        image = _side_by_side(image, simple.capture(args.size))
    try:
        simple.write_png(image, args.output)
    except OSError as error:
        print(f"vtkssao-render: error: {error}", file=sys.stderr)
        return 2
    what = "without ambient occlusion" if args.no_ao else (
        "ambient occlusion factor" if args.ao_only else
        "without | with ambient occlusion" if args.side_by_side else "with ambient occlusion")
    radius = "" if args.no_ao else f", radius {ssao.GetEffectiveRadius():.4g}"
    print(f"vtkssao-render: wrote {os.path.abspath(args.output)} ({args.size[0]}x{args.size[1]}, "
          f"{what}{radius})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
