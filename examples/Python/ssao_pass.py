# SPDX-License-Identifier: BSD-3-Clause
"""vtkSSAORenderPass in an ordinary VTK Python pipeline: spheres on a plane, the pass attached
with renderer.SetPass, a few parameters set, the frame written to a PNG.

usage: /usr/bin/python3 ssao_pass.py OUTPUT.png
"""
import sys

import vtk

import vtkssao


def main(output):
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0.3, 0.35, 0.45)
    for i in range(5):
        sphere = vtk.vtkSphereSource()
        sphere.SetCenter(1.3 * (i - 2), 0.3 * (i % 2), 0.5)
        sphere.SetRadius(0.5)
        sphere.SetThetaResolution(40)
        sphere.SetPhiResolution(24)
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(sphere.GetOutputPort())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.9, 0.5 + 0.1 * i, 0.3)
        renderer.AddActor(actor)
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(-4, -2, 0)
    plane.SetPoint1(4, -2, 0)
    plane.SetPoint2(-4, 2, 0)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    camera = renderer.GetActiveCamera()
    camera.Elevation(-60)
    renderer.ResetCamera()
    camera.Zoom(1.4)

    ssao = vtkssao.vtkSSAORenderPass()
    ssao.SetRadiusFraction(0.08)  # 8 % of the scene's diagonal
    ssao.SetIntensity(2.0)
    renderer.SetPass(ssao)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(480, 240)
    window.AddRenderer(renderer)
    window.Render()

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"radius {ssao.GetEffectiveRadius():.4g}, wrote {output}")


if __name__ == "__main__":
    main(sys.argv[1])
