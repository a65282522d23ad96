# SPDX-License-Identifier: BSD-3-Clause
"""vtkssao-render: render a mesh file with screen-space ambient occlusion to an image.

    python3 -m vtkssao.render part.stl -o part.png --azimuth 30 --elevation 20
    python3 -m vtkssao.render molecule.pdb -o molecule.png --side-by-side
    python3 -m vtkssao.render -o default.png          # the built-in default scene

Headless: offscreen rendering (run under xvfb-run with an X11 build of VTK). Exit status 0 on
success; 2 with a message on stderr naming the file and the problem for a bad option, a
missing, unreadable or empty file, an unknown format, or a broken file. Broken is (see
vtkssao.meshcheck): a file whose declared size does not match its contents (a PLY header's
element counts, a binary STL's triangle count; an ASCII STL or an OBJ cut inside a statement)
is an error, never rendered as the part that was read; so are cells referring to points that
do not exist, NaN or infinite coordinates (an error, not dropped), a mesh with no renderable
area (all triangles degenerate or collinear), and an image that shows nothing but the
background. Meshes of any size from 1e-20 to 1e33 (bounding diagonal) render the same AO image. A PLY of vertices only is a
point cloud, rendered as points. --color-by colours an array of several components (e.g.
Normals) by its magnitude; it is an error for a molecule (coloured by element), as for a
mesh without the array. Also 2: no X display for an X11 build of VTK (checked before VTK
would abort), a --size beyond the OpenGL context's limit (asked with one 8x8 frame before
rendering at that size), or ambient occlusion asked for (the default, --ao-only,
--side-by-side) but rendered without (e.g. its G-buffer could not be allocated at that size).
On failure no output is written and an existing one is left as it was (images are written
atomically); a new image's mode follows the umask, an existing image keeps its mode.
"""
import argparse
import math
import os
import sys
import warnings

from . import simple
from .scenes import DEFAULT_SCENE, DEFAULT_SCENE_ZOOM, HEIGHT, show_default_scene
from .vtkSSAO import vtkSSAORenderPass


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not WIDTHxHEIGHT, e.g. 1280x720")
    try:
        return simple.check_size((w, h))
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error))


def _positive(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if not (v > 0 and math.isfinite(v)):
        raise argparse.ArgumentTypeError(f"{text} must be a positive finite number")
    return v


def _in_range(lo, hi, kind=float):
    """A parser of a `kind` in [lo, hi]."""
    def parse(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a {kind.__name__}")
        if not (lo <= v <= hi):
            raise argparse.ArgumentTypeError(f"{text} outside [{lo}, {hi}]")
        return v
    return parse


def _both(first, second):
    """A parser that applies `first`, then `second` to the same text."""
    def parse(text):
        first(text)
        return second(text)
    return parse


def _add_pass_option(parser, ssao, option, name, text, kind=float, default=None, first=None):
    """Adds `option`, which sets the pass's parameter `name`, to `parser`. Its range and its
    default come from the pass `ssao` (Get<name>MinValue, Get<name>MaxValue, Get<name>): the
    option refuses values outside the range (after the check `first`, if given) and its help
    reads "text, MIN..MAX (DEFAULT)"; `default` words the "(DEFAULT)" instead. The option's
    value is None when not given: the pass's own default then applies."""
    lo = kind(getattr(ssao, f"Get{name}MinValue")())
    hi = kind(getattr(ssao, f"Get{name}MaxValue")())
    if default is None:
        default = f"{getattr(ssao, f'Get{name}')():g}"
    check = _in_range(lo, hi, kind)
    parser.add_argument(option, type=check if first is None else _both(first, check),
                        help=f"{text}, {lo:g}..{hi:g} ({default})")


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


def _rgb(color):
    return ",".join(f"{v:g}" for v in color)


def make_parser():
    p = argparse.ArgumentParser(
        prog="vtkssao-render",
        description="Render a mesh file with screen-space ambient occlusion to a PNG image. "
                    "Formats: " + ", ".join(sorted(simple.FORMATS)) + ". Without a file, the "
                    "built-in default scene (" + DEFAULT_SCENE + ") is rendered.",
        epilog="Exit status 0 when the image is written; 2 with a message otherwise: a bad "
               "option, or a missing, unreadable, empty or broken file (a file whose declared "
               "size does not match is an error, not a partial mesh), or an image of nothing "
               "but the background. See the module's docstring (pydoc vtkssao.render).")
    p.add_argument("input", nargs="?", help="mesh or molecule file")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--size", type=_size, default=(1280, 720),
                   help="WIDTHxHEIGHT, each at most the OpenGL context's limit for textures, "
                   "renderbuffers and viewports (1280x720)")
    ssao = vtkSSAORenderPass()  # a fresh pass: its ranges and defaults, for checks and help
    p.add_argument("--method", choices=simple.METHODS,
                   help="AO estimator: hemisphere kernel, horizon-based GTAO or visibility "
                   f"bitmask ({simple.METHODS[ssao.GetMethod()]})")
    g = p.add_mutually_exclusive_group()
    _add_pass_option(g, ssao, "--radius", "Radius", "AO radius in world units",
                     default="default: automatic, see --radius-fraction", first=_positive)
    _add_pass_option(g, ssao, "--radius-fraction", "RadiusFraction",
                     "AO radius as a fraction of the scene's bounding diagonal")
    p.add_argument("--quality", choices=simple.QUALITIES,
                   help="samples and resolution of the AO estimator "
                   f"({simple.QUALITIES[ssao.GetQuality()]})")
    p.add_argument("--kernel-size", type=_in_range(1, 256, int), metavar="N",
                   help="deprecated, use --quality: the level with at least N hemisphere "
                   "samples, 1..256")
    _add_pass_option(p, ssao, "--bias", "Bias", "depth bias as a fraction of the radius")
    _add_pass_option(p, ssao, "--intensity", "Intensity", "AO exponent")
    p.add_argument("--no-blur", action="store_true",
                   help=f"do not blur the AO (blur {'on' if ssao.GetBlur() else 'off'})")
    p.add_argument("--converge", nargs="?", metavar="N", const=True,
                   type=_in_range(ssao.GetRefinementFramesMinValue(),
                                  ssao.GetRefinementFramesMaxValue(), int),
                   help="refine the still view until its AO converges to the ray-traced AO "
                        "of the real geometry: N frames of rays against the triangles "
                        f"({ssao.GetRefinementFrames()}); slower, for final images")
    p.add_argument("--azimuth", type=_finite, default=0.0, help="camera azimuth, degrees")
    p.add_argument("--elevation", type=_finite, default=0.0, help="camera elevation, degrees")
    p.add_argument("--zoom", type=_positive, default=1.0, help="camera zoom factor")
    p.add_argument("--parallel", action="store_true", help="parallel (orthographic) projection")
    p.add_argument("--background", type=_color, default=simple.BACKGROUND,
                   help=f"R,G,B ({_rgb(simple.BACKGROUND)})")
    p.add_argument("--color", type=_color, default=simple.SURFACE_COLOR,
                   help=f"surface R,G,B ({_rgb(simple.SURFACE_COLOR)})")
    p.add_argument("--color-by", metavar="ARRAY",
                   help="colour by this point array (by its magnitude if it has several "
                        "components, e.g. Normals); not for molecules")
    p.add_argument("--colormap", choices=sorted(simple.COLORMAPS), default=simple.COLORMAP,
                   help=f"({simple.COLORMAP})")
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


def check_output(parser, path):
    """Ends the program through `parser`.error (exit status 2) unless `path` names a .png
    file in an existing folder."""
    out_dir = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(out_dir):
        parser.error(f"output folder '{out_dir}' does not exist")
    if not path.lower().endswith(".png"):
        parser.error(f"output '{path}' must end in .png")


def _shows_nothing(image, background):
    """True when every pixel of the RGB vtkImageData `image` has the `background` colour
    (within one level). Reads the pixels in place, a block of rows at a time: no copy of a
    large image (a 16384 x 16384 one is 805 MB)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    level = np.round(np.array(background, dtype=float) * 255)
    lo = np.clip(level - 1, 0, 255).astype(np.uint8)
    hi = np.clip(level + 1, 0, 255).astype(np.uint8)
    block = 1 << 20
    for start in range(0, len(pixels), block):
        rgb = pixels[start:start + block, :3]
        if not ((rgb >= lo) & (rgb <= hi)).all():
            return False
    return True


def _join_dashed_values(parser, argv):
    """argparse reads a value that begins with '-' and is not a plain negative number as the
    next option: `--size -5x10` and `--background -0,-0,-0` would fail with "expected one
    argument". Such a value after an option that takes one is joined to it (`--size=-5x10`),
    so that the option's own check accepts it or says what is wrong with it."""
    takes_value = {option for action in parser._actions  # (argparse has no public list)
                   if action.option_strings and action.nargs is None
                   and not isinstance(action.const, bool) for option in action.option_strings}
    joined, i = [], 0
    while i < len(argv):
        if (argv[i] in takes_value and i + 1 < len(argv) and argv[i + 1].startswith("-")
                and argv[i + 1] not in parser._option_string_actions):
            joined.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            joined.append(argv[i])
            i += 1
    return joined


def main(argv=None):
    parser = make_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(_join_dashed_values(parser, argv))
    check_output(parser, args.output)

    simple.reset_session()
    try:
        simple.get_view()  # the window first: no X display is said before a file is read
        if args.input is None:
            print(f"vtkssao-render: no input file given, rendering the built-in default scene "
                  f"({DEFAULT_SCENE})")
            show_default_scene(simple, args.color_by or HEIGHT, args.colormap)
        else:
            simple.load(args.input)
            try:
                simple.show(color=args.color, color_by=args.color_by, colormap=args.colormap)
            except ValueError as error:
                raise ValueError(f"'{args.input}': {error}") from None
    except (OSError, ValueError) as error:
        print(f"vtkssao-render: error: {error}", file=sys.stderr)
        return 2
    if args.kernel_size is not None:
        print("vtkssao-render: warning: --kernel-size is deprecated and will be removed in the "
              "next release: use --quality", file=sys.stderr)

    simple.background(args.background)
    if args.input is None and args.azimuth == 0.0 and args.elevation == 0.0:
        # the default scene's view
        simple.camera(zoom=DEFAULT_SCENE_ZOOM * args.zoom, parallel=args.parallel)
    else:
        simple.camera(args.azimuth, args.elevation, args.zoom, args.parallel)
    # None for what the user did not set: the pass keeps its own default. (--kernel-size was
    # warned about above: simple's DeprecationWarning for the same alias is not shown twice.)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        ssao = simple.ambient_occlusion(
            enabled=not (args.no_ao or args.side_by_side), radius=args.radius,
            radius_fraction=args.radius_fraction, bias=args.bias,
            intensity=args.intensity, blur=False if args.no_blur else None,
            ao_only=True if args.ao_only else None, method=args.method,
            quality=args.quality, kernel_size=args.kernel_size)
    try:
        image = simple.capture(args.size, args.converge)
        if args.side_by_side:
            simple.ambient_occlusion(enabled=True)
            image = _side_by_side(image, simple.capture(args.size, args.converge))
    except ValueError as error:  # a size beyond the OpenGL context's limit
        print(f"vtkssao-render: error: {error}; '{args.output}' not written", file=sys.stderr)
        return 2
    if not args.no_ao and not ssao.GetLastRenderHadOcclusion():
        print(f"vtkssao-render: error: ambient occlusion could not be rendered at "
              f"{args.size[0]}x{args.size[1]} (the pass's message above says why); "
              f"'{args.output}' not written", file=sys.stderr)
        return 2
    if _shows_nothing(image, args.background):
        print("vtkssao-render: error: the image of "
              + (f"'{args.input}'" if args.input else "the default scene")
              + " shows nothing but the background (is the mesh in view?); not written",
              file=sys.stderr)
        return 2
    try:
        simple.write_png(image, args.output)
    except OSError as error:
        print(f"vtkssao-render: error: {error}", file=sys.stderr)
        return 2
    what = "without ambient occlusion" if args.no_ao else (
        "ambient occlusion factor" if args.ao_only else
        "without | with ambient occlusion" if args.side_by_side else "with ambient occlusion")
    radius = "" if args.no_ao else f", radius {ssao.GetEffectiveRadius():.4g}"
    if args.converge and not args.no_ao:
        radius += (f", refined by {ssao.GetRayTracedFrames()} frames of rays"
                   if ssao.GetRayTracedFrames() else
                   f", refined by {ssao.GetRefinementFrame()} estimator frames")
    print(f"vtkssao-render: wrote {os.path.abspath(args.output)} ({args.size[0]}x{args.size[1]}, "
          f"{what}{radius})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
