# SPDX-License-Identifier: BSD-3-Clause
# The testing module: vtkSSAOTestingRenderPass, the render pass with what it decides by itself
# made settable, for the tests (Testing/Cxx, Testing/Python) and the benchmarks (benchmarks/).
# Built with the tests or the benchmarks; like VTK's own Testing modules, not an API for
# applications.
vtk_module_add_module(vtkSSAO::vtkSSAOTesting
  CLASSES vtkSSAOTestingRenderPass)
