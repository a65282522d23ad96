# SPDX-License-Identifier: BSD-3-Clause
"""vtkssao-view: an interactive window on a mesh file (or the default scene) with ambient
occlusion, for users with a display.

    python3 -m vtkssao.viewer [FILE]

Keys (--help lists them with their steps): a AO on/off, m next AO method, o AO factor only /
composite, + and - radius, b blur on/off, i and I intensity, k next kernel size, r reset the
camera, q quit (VTK's default). A text line shows the settings and the last frame's time.

For scripted use (tests, screenshots): --keys "a + o" presses those keys in order after the
first frame, --screenshot FILE.png writes the window and exits without an event loop.
"""
import argparse
import sys

from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor, vtkTextActor

from . import simple
from .scenes import DEFAULT_SCENE, DEFAULT_SCENE_ZOOM, show_default_scene
from .vtkSSAO import vtkSSAORenderPass

KERNEL_SIZES = (8, 16, 32, 64)  # what k steps through
RADIUS_STEP = 1.25  # the factor + and - scale the radius by
INTENSITY_STEP = 0.25  # what i and I add and subtract


class Viewer:
    """The window, its interactor and the settings line. Every setting it shows or changes is
    read from the pass (and the renderer: AO is on while the pass is the renderer's)."""

    def __init__(self, path=None, size=(1000, 700)):
        simple.reset_session()
        simple.get_view()  # the window first: no X display is said before a file is read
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
        self.interactor = vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.view.window)
        self.interactor.AddObserver("KeyPressEvent", self.on_key, 1.0)
        self.update_text()

    @property
    def ao(self):
        """True while ambient occlusion is on: the pass is the renderer's."""
        return self.view.renderer.GetPass() is self.view.ssao

    def update_text(self):
        ssao = self.view.ssao
        mode = "AO only" if ssao.GetOutputMode() == vtkSSAORenderPass.AmbientOcclusion \
            else "composite"
        radius = (f"radius {ssao.GetEffectiveRadius():.3g}" if not ssao.GetAutomaticRadius()
                  else f"radius {ssao.GetEffectiveRadius():.3g} (auto)")
        ms = 1000.0 * self.view.renderer.GetLastRenderTimeInSeconds()
        self.text.SetInput(
            f"AO {'on' if self.ao else 'off'} | {simple.METHODS[ssao.GetMethod()]} | {radius} | "
            f"intensity {ssao.GetIntensity():.2f} | kernel {ssao.GetKernelSize()} | "
            f"blur {'on' if ssao.GetBlur() else 'off'} | {mode} | {ms:.1f} ms")

    def press(self, key):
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
            ssao.SetRadius(_clamp(ssao.GetEffectiveRadius() * factor, ssao.GetRadiusMinValue(),
                                  ssao.GetRadiusMaxValue()))
        elif key == "b":
            ssao.SetBlur(not ssao.GetBlur())
        elif key in ("i", "I"):
            step = INTENSITY_STEP if key == "i" else -INTENSITY_STEP
            ssao.SetIntensity(_clamp(ssao.GetIntensity() + step, ssao.GetIntensityMinValue(),
                                     ssao.GetIntensityMaxValue()))
        elif key == "k":
            i = KERNEL_SIZES.index(ssao.GetKernelSize()) if ssao.GetKernelSize() in KERNEL_SIZES \
                else 0
            ssao.SetKernelSize(KERNEL_SIZES[(i + 1) % len(KERNEL_SIZES)])
        else:
            return False
        self.update_text()
        return True

    def on_key(self, caller, event):
        if self.press(caller.GetKeySym()):
            self.view.window.Render()
            self.update_text()  # now with this frame's time
            self.view.window.Render()

    def start(self):
        self.interactor.Initialize()
        self.view.window.Render()
        self.update_text()
        self.view.window.Render()
        self.interactor.Start()


def keys_help():
    """The keys and what they do, with this module's steps."""
    sizes = ", ".join(str(k) for k in KERNEL_SIZES)
    return (f"keys: a AO on/off | m next AO method | o AO factor only / composite | "
            f"+ radius x {RADIUS_STEP:g} | - radius / {RADIUS_STEP:g} | b blur on/off | "
            f"i intensity + {INTENSITY_STEP:g} | I intensity - {INTENSITY_STEP:g} | "
            f"k next kernel size ({sizes}) | r reset the camera | q quit")


def _clamp(value, lo, hi):
    return min(max(value, lo), hi)


def main(argv=None):
    p = argparse.ArgumentParser(prog="vtkssao-view", description=__doc__.split("\n\n")[0],
                                epilog=keys_help())
    p.add_argument("input", nargs="?", help="mesh or molecule file (default: built-in scene)")
    p.add_argument("--keys", default="", help="keys to press after the first frame, "
                   "space-separated (scripted use)")
    p.add_argument("--screenshot", help="write the window to this PNG and exit (scripted use)")
    args = p.parse_args(argv)
    try:
        viewer = Viewer(args.input)
    except (OSError, ValueError) as error:
        print(f"vtkssao-view: error: {error}", file=sys.stderr)
        return 2
    if args.screenshot:
        viewer.view.window.SetOffScreenRendering(1)
        viewer.view.window.Render()
        for key in args.keys.split():
            viewer.press(key)
            viewer.view.window.Render()
        # the frame-time field varies from run to run: fix it for a comparable image
        text = viewer.text.GetInput()
        viewer.text.SetInput(text[:text.rfind("|")] + "| frame time")
        simple.write_png(simple.capture(), args.screenshot)
        print(f"vtkssao-view: pressed '{args.keys}', wrote {args.screenshot}: {text}")
        return 0
    viewer.start()
    return 0


if __name__ == "__main__":
    sys.exit(main())
