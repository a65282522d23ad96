# SPDX-License-Identifier: BSD-3-Clause
"""Several views at once on MPI ranks (pvbatch under mpiexec): ParaView's render view with and
without its own AO and two vtkSSAO views (AO off and on), rendered in turn while the camera
turns. Every render is collective: a rank that skipped or added compositing would hang here
(the test's timeout). Prints "multi-view ok".

    mpiexec -n 2 pvbatch multi_view.py PLUGIN
"""
import sys

from paraview.simple import (Contour, CreateView, Delete, GetActiveCamera, LoadPlugin, Render,
                             SetActiveView, Show, Wavelet)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
contour = Contour(Input=Wavelet(WholeExtent=[-48, 48, -48, 48, -48, 48]),
                  ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
views = []
for kind, properties in [("RenderView", {}), ("RenderView", {"UseAmbientOcclusion": 1}),
                         ("SSAORenderView", {"AmbientOcclusion": 0}), ("SSAORenderView", {})]:
    view = CreateView(kind)
    view.ViewSize = [480, 270]
    for name, value in properties.items():
        setattr(view, name, value)
    Show(contour, view)
    view.ResetCamera()
    views.append(view)
for frame in range(6):
    for view in views:
        SetActiveView(view)
        GetActiveCamera().Azimuth(1.0)
        Render(view)
print("multi-view ok")
for view in views:
    Delete(view)
