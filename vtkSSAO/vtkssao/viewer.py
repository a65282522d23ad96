# SPDX-License-Identifier: BSD-3-Clause
"""vtkssao-view: an interactive window on a mesh file (or the default scene) with ambient
occlusion, for users with a display.

    python3 -m vtkssao.viewer [FILE]

Keys (--help lists them with their steps): a AO on/off, m next AO method, o AO factor only /
composite, + and - radius, b blur on/off, i and I intensity, k next quality level (low,
medium, high, ultra, then low again), r reset the camera, q quit (VTK's
default). A text line shows the settings of the frame on screen (the radius the pass used for
it) and the time of the frame before it.

While the view is still, the window refines it when idle (progressive refinement, ray traced
against the real geometry: vtkSSAORenderPass RayTracedRefinement) up to the pass's
RefinementFrames, and the text line shows how many frames of rays the image holds; any
interaction shows the interactive estimator again at once.

For scripted use (tests, screenshots): --keys "a + o" presses those keys in order after the
first frame (a key that is not one of the keys above, or q, ends the program with exit status
2 before anything is shown); --screenshot FILE.png then writes the window and exits without an
event loop (exit status 2 with a message, and an existing FILE.png left as it was, when the
folder does not exist, the name does not end in .png or the file cannot be written). --keys
without --screenshot presses the keys, prints the settings line and leaves the window open for
interaction. Exit status 2 also for a file that cannot be shown and, with an X11 build of VTK,
for no X display (said before VTK would abort).
"""
import argparse
import sys

from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor, vtkTextActor
from vtkmodules.vtkRenderingUI import vtkGenericRenderWindowInteractor

from . import simple
from .render import check_output
from .scenes import DEFAULT_SCENE, DEFAULT_SCENE_ZOOM, show_default_scene
from .vtkSSAO import vtkSSAORenderPass

RADIUS_STEP = 1.25  # the factor + and - scale the radius by
INTENSITY_STEP = 0.25  # what i and I add and subtract
# The keys press() handles, by the names --keys takes ("+" and "plus", "-" and "minus" are the
# same key; the interactor reports the names).
KEYS = ("a", "m", "o", "+", "plus", "-", "minus", "b", "i", "I", "k", "r")


class Viewer:
    """The window, its interactor and the settings line. Every setting it shows or changes is
    read from the pass (and the renderer: AO is on while the pass is the renderer's)."""

    def __init__(self, path=None, size=(1000, 700), interactive=True, refine=None):
        """`refine`: refine the still view when idle (see idle()); None: when interactive."""
        simple.reset_session()
        # the window first: no X display is said before a file is read. Scripted use
        # (--screenshot) renders without a display where VTK can (simple.new_render_window).
        try:
            simple.get_view(interactive)
        except simple.DisplayError as error:
            if interactive:
                raise simple.DisplayError(f"{error}; the interactive viewer needs a display, "
                                          "--screenshot FILE.png renders without") from None
            raise
        if path is None:
            print(f"vtkssao-view: no input file given, showing the built-in default scene "
                  f"({DEFAULT_SCENE})")
            show_default_scene(simple)
            simple.camera(zoom=DEFAULT_SCENE_ZOOM)
        else:
            simple.load(path)
            simple.show()
            simple.camera()
        self.view = simple.get_view()
        self.view.window.SetSize(*size)
        self.text = vtkTextActor()
        self.text.GetTextProperty().SetFontSize(15)
        self.text.GetTextProperty().SetColor(1.0, 1.0, 1.0)
        # a dark box behind the line keeps it readable over the white AO-only image
        self.text.GetTextProperty().SetBackgroundColor(0.0, 0.0, 0.0)
        self.text.GetTextProperty().SetBackgroundOpacity(0.6)
        self.text.SetDisplayPosition(8, 8)
        self.view.renderer.AddViewProp(self.text)
        # scripted use presses keys through an interactor that needs no window system
        self.interactor = (vtkRenderWindowInteractor() if interactive
                           else vtkGenericRenderWindowInteractor())
        self.interactor.SetRenderWindow(self.view.window)
        self.interactor.AddObserver("KeyPressEvent", self.on_key, 1.0)
        self.refine = interactive if refine is None else bool(refine)
        self.view.ssao.SetProgressiveRefinement(self.refine)
        self.interactor.AddObserver("TimerEvent", self.on_timer)

    @property
    def ao(self):
        """True while ambient occlusion is on: the pass is the renderer's."""
        return self.view.renderer.GetPass() is self.view.ssao

    def radius(self):
        """The radius the settings line shows and + and - scale: the one the pass used for the
        last frame (automatic, or the one set but at most the scene's diagonal); while AO is
        off, the pass does not render and the one set is shown (the automatic one is that of
        the last frame with AO)."""
        ssao = self.view.ssao
        if self.ao or ssao.GetAutomaticRadius():
            return ssao.GetEffectiveRadius()
        return ssao.GetRadius()

    def update_text(self):
        """Sets the settings line from the pass, after a frame: its radius (see radius()) and
        the renderer's time for it."""
        ssao = self.view.ssao
        mode = "AO only" if ssao.GetOutputMode() == vtkSSAORenderPass.AmbientOcclusion \
            else "composite"
        radius = f"radius {self.radius():.3g}" + (" (auto)" if ssao.GetAutomaticRadius() else "")
        seconds = self.view.renderer.GetLastRenderTimeInSeconds()
        ms = f"{1000.0 * seconds:.1f} ms" if seconds >= 0.0 else "no frame yet"
        refined = ""
        if self.ao and ssao.GetProgressiveRefinement() and ssao.GetRayTracedFrames() > 0:
            refined = f"refined {ssao.GetRayTracedFrames()}/{ssao.GetRefinementFrames()} | "
        self.text.SetInput(
            f"AO {'on' if self.ao else 'off'} | {simple.METHODS[ssao.GetMethod()]} | {radius} | "
            f"intensity {ssao.GetIntensity():.2f} | {_samples(ssao)} | "
            f"blur {'on' if ssao.GetBlur() else 'off'} | {mode} | {refined}{ms}")

    def press(self, key):
        """Applies `key` (one of KEYS) to the pass, renderer or camera; False for another key.
        The settings line follows with the next frame (see frame())."""
        ssao = self.view.ssao
        if key == "a":
            self.view.renderer.SetPass(None if self.ao else ssao)
        elif key == "m":
            lo, hi = ssao.GetMethodMinValue(), ssao.GetMethodMaxValue()
            ssao.SetMethod(lo + (ssao.GetMethod() - lo + 1) % (hi - lo + 1))
        elif key == "o":
            ssao.SetOutputMode(vtkSSAORenderPass.Composite
                               if ssao.GetOutputMode() == vtkSSAORenderPass.AmbientOcclusion
                               else vtkSSAORenderPass.AmbientOcclusion)
        elif key in ("plus", "+", "minus", "-"):
            factor = RADIUS_STEP if key in ("plus", "+") else 1 / RADIUS_STEP
            ssao.SetRadius(_clamp(self.radius() * factor, ssao.GetRadiusMinValue(),
                                  ssao.GetRadiusMaxValue()))
        elif key == "b":
            ssao.SetBlur(not ssao.GetBlur())
        elif key in ("i", "I"):
            step = INTENSITY_STEP if key == "i" else -INTENSITY_STEP
            ssao.SetIntensity(_clamp(ssao.GetIntensity() + step, ssao.GetIntensityMinValue(),
                                     ssao.GetIntensityMaxValue()))
        elif key == "k":
            lo, hi = ssao.GetQualityMinValue(), ssao.GetQualityMaxValue()
            ssao.SetQuality(lo + (ssao.GetQuality() - lo + 1) % (hi - lo + 1))
        elif key == "r":
            self.view.renderer.ResetCamera()  # as VTK's interactor style does on r
        else:
            return False
        return True

    def frame(self):
        """Renders with the current settings, then shows that frame's settings line (what the
        pass computed for it, e.g. the automatic radius) in a second render."""
        self.view.window.Render()
        self.update_text()
        self.view.window.Render()

    def play(self, keys):
        """The first frame, then `keys` (each one of KEYS) pressed in order, each after a
        frame (+ and - scale the radius of the frame before); the settings line then shows
        the last frame's. Returns the line."""
        for key in keys:
            self.view.window.Render()
            self.press(key)
        self.frame()
        return self.text.GetInput()

    def idle(self):
        """One more refinement frame of the still view, with its settings line; False when
        there is nothing to refine (AO or refinement off, or converged). The text is not a
        prop of the AO: changing it does not restart the refinement."""
        ssao = self.view.ssao
        if not (self.ao and ssao.GetProgressiveRefinement() and not ssao.GetConverged()):
            return False
        self.view.window.Render()
        self.update_text()
        return True

    def on_key(self, caller, event):
        if self.press(caller.GetKeySym()):
            self.frame()

    def on_timer(self, caller, event):
        if self.idle() and self.view.ssao.GetConverged():
            self.view.window.Render()  # the settings line of the converged frame

    def start(self, keys=()):
        """Opens the window, presses `keys` (see play()) and runs the event loop; with keys,
        first prints the settings line they lead to."""
        self.interactor.Initialize()
        if self.refine:
            self.interactor.CreateRepeatingTimer(10)  # idle(): refine between events
        line = self.play(keys)
        if keys:
            print(f"vtkssao-view: pressed '{' '.join(keys)}': {line}", flush=True)
        self.interactor.Start()


def _samples(ssao):
    """The quality level, as the settings line shows it."""
    return f"quality {simple.QUALITIES[ssao.GetQuality()]}"


def keys_help():
    """The keys and what they do, with this module's steps."""
    return (f"keys: a AO on/off | m next AO method | o AO factor only / composite | "
            f"+ radius x {RADIUS_STEP:g} | - radius / {RADIUS_STEP:g} | b blur on/off | "
            f"i intensity + {INTENSITY_STEP:g} | I intensity - {INTENSITY_STEP:g} | "
            f"k next quality ({', '.join(simple.QUALITIES)}) | r reset the camera | "
            f"q quit")


def _clamp(value, lo, hi):
    return min(max(value, lo), hi)


def main(argv=None):
    p = argparse.ArgumentParser(prog="vtkssao-view", description=__doc__.split("\n\n")[0],
                                epilog=keys_help())
    p.add_argument("input", nargs="?", help="mesh or molecule file (default: built-in scene)")
    p.add_argument("--keys", default="", help="keys to press after the first frame, "
                   "space-separated, of " + " ".join(KEYS) + " (another is refused); without "
                   "--screenshot the window then stays open (scripted use)")
    p.add_argument("--screenshot", help="write the window to this PNG and exit (scripted use)")
    args = p.parse_args(argv)
    keys = args.keys.split()
    unknown = [key for key in keys if key not in KEYS]
    if unknown:
        p.error(f"unknown key(s) in --keys: {' '.join(unknown)} (known: {' '.join(KEYS)})")
    if args.screenshot:
        check_output(p, args.screenshot)
    try:
        viewer = Viewer(args.input, interactive=not args.screenshot)
    except (OSError, ValueError) as error:
        print(f"vtkssao-view: error: {error}", file=sys.stderr)
        return 2
    if not args.screenshot:
        viewer.start(keys)
        return 0
    viewer.view.window.SetOffScreenRendering(1)
    text = viewer.play(keys)
    # the frame-time field varies from run to run: fix it for a comparable image
    viewer.text.SetInput(text[:text.rfind("|")] + "| frame time")
    try:
        simple.write_png(simple.capture(), args.screenshot)
    except OSError as error:
        print(f"vtkssao-view: error: {error}", file=sys.stderr)
        return 2
    print(f"vtkssao-view: pressed '{args.keys}', wrote {args.screenshot}: {text}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
