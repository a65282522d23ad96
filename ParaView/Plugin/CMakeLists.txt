# SPDX-License-Identifier: BSD-3-Clause
# The plugin: the render view vtkSSAOPVRenderView (module View/) and the pass itself (the
# project's module, ../../vtkSSAO), both wrapped for ParaView's client-server streams, and the
# view's proxy (vtkSSAOParaView.xml).
paraview_add_plugin(vtkSSAOParaView
  VERSION            "0.1"
  REQUIRED_ON_SERVER
  MODULES            vtkSSAO::vtkSSAO vtkSSAO::ParaViewView
  MODULE_FILES       "${CMAKE_CURRENT_SOURCE_DIR}/../../vtkSSAO/vtk.module"
                     "${CMAKE_CURRENT_SOURCE_DIR}/View/vtk.module"
  SERVER_MANAGER_XML vtkSSAOParaView.xml
  XML_DOCUMENTATION  OFF)
