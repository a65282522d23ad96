# SPDX-License-Identifier: BSD-3-Clause
"""What vtkSSAO costs in ParaView: frame times of the vtkSSAO render view with ambient
occlusion on and off, in the same run (round robin), and of ParaView's own render view with its
per-renderer vtkSSAOPass (UseAmbientOcclusion), on the plugin's test scene. Run by pvbatch,
under mpiexec for several ranks; appends one JSON line per configuration to --json.

    mpiexec -n N pvbatch pv_benchmark.py --plugin PATH --json results.jsonl [--frames 15]
"""
import argparse
import json
import statistics
import time

from paraview import servermanager
from paraview.simple import (Contour, CreateView, Delete, GetActiveCamera, LoadPlugin, Render,
                             SetActiveView, Show, Wavelet)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", required=True)
parser.add_argument("--json", required=True)
parser.add_argument("--frames", type=int, default=15)
parser.add_argument("--size", type=int, nargs=2, default=[960, 540])
parser.add_argument("--only", type=int, nargs="*", help="indices of the configurations to run")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())

source = Wavelet(WholeExtent=[-48, 48, -48, 48, -48, 48])
contour = Contour(Input=source, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])


def make_view(kind, **properties):
    view = CreateView(kind)
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 0
    for name, value in properties.items():
        setattr(view, name, value)
    Show(contour, view)
    view.ResetCamera()
    return view


configurations = [
    ("ParaView render view, no AO", "RenderView", {}),
    ("ParaView render view, UseAmbientOcclusion (vtkSSAOPass per rank)", "RenderView",
     {"UseAmbientOcclusion": 1}),
    ("vtkSSAO view, AO off", "SSAORenderView", {"AmbientOcclusion": 0}),
    ("vtkSSAO view, defaults (AO after compositing)", "SSAORenderView", {}),
]
if args.only is not None:
    configurations = [configurations[i] for i in args.only]
views = []
for name, kind, properties in configurations:
    view = make_view(kind, **properties)
    SetActiveView(view)
    Render(view)
    Render(view)
    views.append((name, view))
times = {name: [] for name, _ in views}
for frame in range(args.frames):  # round robin: the machine's drift shared by all
    for name, view in views:
        SetActiveView(view)
        GetActiveCamera().Azimuth(1.0)
        start = time.perf_counter()
        Render(view)
        times[name].append(1000.0 * (time.perf_counter() - start))
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
with open(args.json, "a") as out:
    for name, _, _ in configurations:
        out.write(json.dumps({"ranks": ranks, "configuration": name, "size": args.size,
                              "median_ms": statistics.median(times[name]),
                              "frames": args.frames}) + "\n")
for name, view in views:
    print("%d ranks  %-66s %8.1f ms" % (ranks, name, statistics.median(times[name])))
    Delete(view)
