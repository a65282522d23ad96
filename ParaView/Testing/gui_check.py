# SPDX-License-Identifier: BSD-3-Clause
"""Run by the ParaView GUI (paraview --script=gui_check.py, or --test-script with --exit): the
plugin loads (VTKSSAO_PLUGIN, or already loaded with --plugins / PV_PLUGIN_PATH), and the
vtkSSAO render view replaces the start-up view in the layout with the test scene shown, its
ambient-occlusion properties present. With VTKSSAO_GUI_CHECK_OUTPUT set, writes "ok" or the
missing properties there (the GUI's exit status does not carry a script's failure)."""
import os
import traceback

from paraview.simple import (AssignViewToLayout, Contour, CreateLayout, CreateView, Delete,
                             GetActiveView, GetLayout, LoadPlugin, Render, SetActiveSource,
                             SetActiveView, Show, Wavelet)

def check():
    plugin = os.environ.get("VTKSSAO_PLUGIN")
    if plugin:
        LoadPlugin(plugin, remote=False, ns=globals())
    startup = GetActiveView()
    layout = GetLayout(startup) if startup else None
    if startup:
        Delete(startup)
    view = CreateView("SSAORenderView")
    AssignViewToLayout(view=view, layout=layout or CreateLayout("vtkSSAO"), hint=0)
    SetActiveView(view)
    view.OrientationAxesVisibility = 0
    source = Wavelet(WholeExtent=[-24, 24, -24, 24, -24, 24])
    contour = Contour(Input=source, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
    display = Show(contour, view)
    display.DiffuseColor = [0.9, 0.85, 0.75]
    display.ColorArrayName = [None, ""]
    view.ResetCamera()
    view.CameraPosition = [view.CameraPosition[0] * 0.6 + 20, view.CameraPosition[1] + 25,
                           view.CameraPosition[2] * 0.6]
    Render(view)
    # nothing selected: the properties panel shows the view's properties alone
    SetActiveSource(None)
    missing = [name for name in ("AmbientOcclusion", "AOMethod", "AOAutomaticRadius",
                                 "AORadiusFraction", "AORadius", "AOIntensity", "AOOutputMode")
               if view.GetProperty(name) is None]
    return "ok" if not missing else "missing: " + " ".join(missing)


try:
    result = check()
except Exception:  # the GUI shows a script's errors only in its output window
    result = "error: " + traceback.format_exc()
print("vtkSSAO GUI check:", result)
if os.environ.get("VTKSSAO_GUI_CHECK_OUTPUT"):
    with open(os.environ["VTKSSAO_GUI_CHECK_OUTPUT"], "w") as f:
        f.write(result + "\n")
