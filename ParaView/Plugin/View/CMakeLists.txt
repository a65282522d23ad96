# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(vtkSSAO::ParaViewView
  CLASSES vtkSSAOPVRenderView)
