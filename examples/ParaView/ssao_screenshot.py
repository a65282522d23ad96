# SPDX-License-Identifier: BSD-3-Clause
"""vtkSSAO in ParaView from Python: load a mesh, show it in the vtkSSAO render view, save a
screenshot. Runs with pvpython or pvbatch (also under mpiexec: the AO is that of the whole
data on any number of ranks).

    pvpython ssao_screenshot.py [mesh.stl|.vtp|.ply|...] [--plugin PATH] [--output ao.png]

Without --plugin the plugin must already be loaded (PV_PLUGIN_PATH pointing at its folder);
without a mesh file ParaView's Wavelet source is contoured instead.
"""
import argparse

from paraview.simple import (Contour, CreateView, Delete, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot, Show, Wavelet)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("mesh", nargs="?", help="a file ParaView reads; default: an isosurface")
parser.add_argument("--plugin", help="vtkSSAOParaView.so (else loaded from PV_PLUGIN_PATH)")
parser.add_argument("--output", default="ao.png")
args = parser.parse_args()

if args.plugin:
    LoadPlugin(args.plugin, remote=False, ns=globals())
view = CreateView("SSAORenderView")  # the vtkSSAO render view: ambient occlusion on
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
# every setting has its default; for instance:
# view.AORadiusFraction = 0.05   # radius: 5 % of the data's bounding diagonal
# view.AOIntensity = 1.5

if args.mesh:
    data = OpenDataFile(args.mesh)
else:
    data = Contour(Input=Wavelet(), ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
display = Show(data, view)
display.ColorArrayName = [None, ""]
view.ResetCamera()
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[800, 600])
print("wrote", args.output)
Delete(view)
