# SPDX-License-Identifier: BSD-3-Clause
"""vtkssao: screen-space ambient occlusion for VTK.

    import vtkssao
    renderer.SetPass(vtkssao.vtkSSAORenderPass())
"""
# the wrapped module depends on VTK's OpenGL2 rendering module; import it first
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkSSAO import vtkSSAORenderPass, vtkSSAOSurfaceClassifier  # noqa: F401

__all__ = ["vtkSSAORenderPass", "vtkSSAOSurfaceClassifier"]

# Rendering with no X server on a VTK built for X11 only (an EGL surfaceless context); absent
# where VTK renders headless by itself (OSMesa or EGL builds of VTK).
try:
    from .vtkSSAO import vtkSSAOHeadlessRenderWindow  # noqa: F401
    __all__.append("vtkSSAOHeadlessRenderWindow")
except ImportError:
    pass

# SPDX identifier of the licence (the text: LICENSE, installed as share/doc/vtkSSAO/LICENSE);
# the install test checks it against the CMake package's vtkSSAO_LICENSE.
__license__ = "BSD-3-Clause"
