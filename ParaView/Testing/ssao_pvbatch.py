# SPDX-License-Identifier: BSD-3-Clause
"""Renders the plugin's test scene with vtkSSAO's ParaView view and saves a screenshot.

Run by pvbatch (one rank or several under mpiexec: the source is then split into one piece
per rank), or by pvpython connected to a pvserver (--server host:port). The scene: the
isosurface of ParaView's Wavelet source, whose blobs cross the pieces' boundaries, seen at an
angle, so that per-rank AO would leave seams.

    pvbatch ssao_pvbatch.py --plugin PATH --output out.png [--ao-only] [--per-rank]
"""
import argparse
import sys

from paraview import servermanager
from paraview.simple import (Connect, Contour, CreateView, Delete, GetActiveCamera,
                             GetSettingsProxy, LoadPlugin, Render, SaveScreenshot, Show,
                             Wavelet)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", required=True, help="the plugin's shared library")
    parser.add_argument("--output", required=True, help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=[400, 300])
    parser.add_argument("--ao-only", action="store_true", help="write the AO factor in grey")
    parser.add_argument("--per-rank", action="store_true",
                        help="AO of each rank's own piece (the seams this view avoids)")
    parser.add_argument("--no-ao", action="store_true", help="ambient occlusion off")
    parser.add_argument("--server", help="host:port of a pvserver to render on")
    parser.add_argument("--check-properties", action="store_true",
                        help="check the view's AO properties against the pass's defaults")
    parser.add_argument("--hostile", action="store_true",
                        help="set every AO property out of range first: the pass must clamp "
                             "(with warnings) and still render the AO")
    args = parser.parse_args()

    if args.server:
        host, port = args.server.rsplit(":", 1)
        Connect(host, int(port))
        # the server's image reaches the client losslessly (the default LZ4 configuration
        # reduces the colour space: up to 0.19 off per channel)
        GetSettingsProxy("RenderViewSettings").CompressorConfig = "vtkLZ4Compressor 0 0"
    LoadPlugin(args.plugin, remote=False, ns=globals())
    if args.server:
        LoadPlugin(args.plugin, remote=True, ns=globals())

    view = CreateView("SSAORenderView")
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 0
    # one background colour of its own on every ParaView: not the colour palette's (ParaView
    # 6 changed the default palette), where the view has one (5.10 on)
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    if hasattr(view, "BackgroundColorMode"):
        view.BackgroundColorMode = "Single Color"
    view.Background = [0.32, 0.34, 0.43]
    if args.check_properties:
        return check_properties(view)
    view.AmbientOcclusion = 0 if args.no_ao else 1
    view.AOOutputMode = 1 if args.ao_only else 0
    view.AOPerRank = 1 if args.per_rank else 0
    if args.hostile:
        # out of range, negative, NaN and huge: the pass clamps or refuses each, with a warning
        view.AOMethod = 9
        view.AORadiusFraction = -1.0
        view.AORadius = float("nan")
        view.AOIntensity = 1e9
        view.AOBias = -3.0
        view.AOQuality = 12
        view.AOHorizonSlices = 1000
        view.AOHorizonSteps = -5
        view.AOKernelSize = 0
        view.AOOutputMode = 7
    # ParaView's remote-rendering threshold would render small data on the client: always
    # render where the data is, so that the compositing path is the one tested
    view.RemoteRenderThreshold = 0

    source = Wavelet(WholeExtent=[-24, 24, -24, 24, -24, 24])
    contour = Contour(Input=source, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
    display = Show(contour, view)
    display.Representation = "Surface"
    display.DiffuseColor = [0.9, 0.85, 0.75]
    display.AmbientColor = [0.9, 0.85, 0.75]
    display.ColorArrayName = [None, ""]
    view.ResetCamera()
    camera = GetActiveCamera()
    camera.Elevation(35)
    camera.Azimuth(30)
    camera.Dolly(1.6)
    view.ResetCameraClippingRange() if hasattr(view, "ResetCameraClippingRange") else None
    Render(view)
    SaveScreenshot(args.output, view, ImageResolution=args.size)
    print("wrote", args.output, "ranks:", servermanager.ActiveConnection.GetNumberOfDataPartitions())
    if args.hostile and not check_rendered(args.output, view.Background):
        Delete(view)
        return 1
    # the view goes while its window can still be made current (at the interpreter's exit the
    # window's display is closed before the proxies are deleted)
    Delete(view)
    return 0


def check_rendered(path, background):
    """The image shows the scene, shaded (not black, not one colour), and no NaN-black holes."""
    import numpy
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3] / 255.0
    covered = numpy.abs(rgb - numpy.array(background)).max(axis=1) > 0.02
    shade = rgb[covered].mean(axis=1)
    ok = covered.mean() > 0.1 and shade.mean() > 0.2 and shade.std() > 0.02 and \
        (shade < 0.01).mean() < 0.01
    print("hostile settings: %.1f %% of the pixels covered, mean %.3f, spread %.3f, black %.2f %%: %s"
          % (100 * covered.mean(), shade.mean(), shade.std(), 100 * (shade < 0.01).mean(),
             "ok" if ok else "FAILED"))
    return ok


def check_properties(view):
    """The XML's defaults and ranges are the pass's (AOSettingsTableInfo)."""
    names = ["AOMethod", "AOAutomaticRadius", "AORadiusFraction", "AORadius", "AOIntensity",
             "AOBias", "AOQuality", "AOBlur", "AOOutputMode", "AOHorizonSlices",
             "AOHorizonSteps", "AOKernelSize", "AOHalfResolution"]
    view.UpdatePropertyInformation()
    table = list(view.GetProperty("AOSettingsTableInfo"))
    if len(table) != 3 * len(names):
        print("AOSettingsTableInfo has %d values, expected %d" % (len(table), 3 * len(names)))
        return 1
    failures = 0
    for i, name in enumerate(names):
        default, low, high = table[3 * i:3 * i + 3]
        prop = view.GetProperty(name)
        value = prop.SMProperty.GetElement(0)
        if abs(float(value) - default) > 1e-12 * max(1.0, abs(default)):
            print("%s: XML default %s, the pass's %s" % (name, value, default))
            failures += 1
        domain = prop.SMProperty.FindDomain("vtkSMDoubleRangeDomain") or \
            prop.SMProperty.FindDomain("vtkSMIntRangeDomain")
        if domain is not None:
            xml_low, xml_high = domain.GetMinimum(0), domain.GetMaximum(0)
            if abs(xml_low - low) > 1e-12 * max(1.0, abs(low)) or \
                    abs(xml_high - high) > 1e-12 * max(1.0, abs(high)):
                print("%s: XML range [%s, %s], the pass's [%s, %s]"
                      % (name, xml_low, xml_high, low, high))
                failures += 1
        enum = prop.SMProperty.FindDomain("vtkSMEnumerationDomain")
        if enum is not None:
            values = [enum.GetEntryValue(k) for k in range(enum.GetNumberOfEntries())]
            if min(values) != low or max(values) != high:
                print("%s: XML entries %s, the pass's range [%s, %s]" % (name, values, low, high))
                failures += 1
        print("%-18s default %-8g range [%g, %g]" % (name, default, low, high))
    for name in ["AmbientOcclusion", "AOPerRank"]:
        if view.GetProperty(name) is None:
            print("no property", name)
            failures += 1
    print("property check:", "ok" if failures == 0 else "%d mismatches" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    # (a SystemExit on success would skip pvbatch's MPI finalisation on rank 0)
    status = main()
    if status:
        sys.exit(status)
