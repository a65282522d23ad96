# SPDX-License-Identifier: BSD-3-Clause
"""What the per-prop solid detection costs (vtkSSAORenderPass.SolidDetection).

Times, on meshes of about 1M triangles (a closed sphere, which is classified solid and gets
its wall thickness estimated, and an open height field, a shell, whose edges alone decide):
the classification alone (vtkSSAOSurfaceClassifier.Classify, median of 3), and the frames of
the horizon method with the detection on and off in the same run: the first frame (shaders
built, and the dataset classified when the detection is on) and the median of still frames
(nothing classified: the answer is cached on the dataset's MTime). Prints the table and
writes it as Markdown.

    scripts/run-solid-detection-cost.sh            # writes docs/solids-cost.md
"""
import argparse
import statistics
import sys
import time

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer

import vtkssao
from vtkssao.vtkSSAOTesting import vtkSSAOTestingRenderPass


def sphere():
    s = vtkSphereSource()
    s.SetThetaResolution(1000)
    s.SetPhiResolution(500)
    s.Update()
    return "closed sphere", s.GetOutput()


def height_field():
    p = vtkPlaneSource()
    p.SetResolution(707, 707)
    p.Update()
    return "open height field", p.GetOutput()


def frames(mesh, detect, still, size):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    renderer = vtkRenderer()
    window.AddRenderer(renderer)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    renderer.ResetCamera()
    ssao = vtkSSAOTestingRenderPass()  # the pass, with SolidDetection settable
    ssao.SetMethodToHorizon()
    ssao.SetSolidDetection(detect)
    renderer.SetPass(ssao)
    t = time.perf_counter()
    window.Render()
    first = time.perf_counter() - t
    times = []
    for _ in range(still):
        t = time.perf_counter()
        window.Render()
        times.append(time.perf_counter() - t)
    classified = ssao.GetSolidClassificationCount()
    ssao.ReleaseGraphicsResources(window)
    return first, statistics.median(times), classified


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="Markdown file to write")
    parser.add_argument("--frames", type=int, default=10, help="still frames (median)")
    args = parser.parse_args()
    size = (640, 360)
    rows = []
    for name, mesh in (sphere(), height_field()):
        classifier = vtkssao.vtkSSAOSurfaceClassifier()
        durations = []
        for _ in range(3):
            t = time.perf_counter()
            solid = classifier.Classify(mesh)
            durations.append(time.perf_counter() - t)
        on = frames(mesh, True, args.frames, size)
        off = frames(mesh, False, args.frames, size)
        rows.append((name, mesh.GetNumberOfCells(), "solid" if solid else "shell",
                     classifier.GetThickness(), 1000 * statistics.median(durations),
                     1000 * on[0], 1000 * off[0], 1000 * on[1], 1000 * off[1], on[2]))
    header = ("| mesh | triangles | class | thickness | classification ms | first frame ms, "
              "detection on | off | still frame ms, on | off | classifications |")
    lines = [header, "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.3g} | {r[4]:.0f} | {r[5]:.0f} | "
                     f"{r[6]:.0f} | {r[7]:.1f} | {r[8]:.1f} | {r[9]} |")
    table = "\n".join(lines)
    print(table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# Cost of the per-prop solid detection\n\n"
                    "Written by `scripts/run-solid-detection-cost.sh` "
                    "(benchmarks/solid_detection_cost.py): horizon method, "
                    f"{size[0]}x{size[1]}, Mesa llvmpipe (CPU); the classification alone is the "
                    "median of 3 calls of vtkSSAOSurfaceClassifier.Classify, still frames the "
                    f"median of {args.frames}. Detection on and off are measured in the same run. "
                    "The first frame includes building the shaders; its difference between on "
                    "and off is the classification. Still frames classify nothing (the answer is "
                    "cached on the dataset's MTime), so on and off cost the same.\n\n"
                    + table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
