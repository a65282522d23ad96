# SPDX-License-Identifier: BSD-3-Clause
"""The common case in five lines: load a mesh, show it, ambient occlusion on, camera, screenshot.

usage: /usr/bin/python3 simple_render.py MESH_FILE OUTPUT.png
"""
import sys

from vtkssao import simple

simple.load(sys.argv[1])
simple.show(color=(0.9, 0.8, 0.6))
simple.ambient_occlusion(intensity=1.5)
simple.camera(azimuth=20, elevation=-60)
simple.screenshot(sys.argv[2], size=(480, 360))
