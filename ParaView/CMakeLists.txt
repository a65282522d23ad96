# SPDX-License-Identifier: BSD-3-Clause
# vtkSSAO's ParaView plugin: a project of its own, built against ParaView's own VTK (ParaView
# 5.11 ships VTK 9.2) with find_package(ParaView), the module vtkSSAO::vtkSSAO compiled into
# the plugin from ../vtkSSAO. scripts/test-paraview.sh builds and tests it in a ParaView root.
cmake_minimum_required(VERSION 3.12)
project(vtkSSAOParaView LANGUAGES C CXX)

include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/vtkSSAOBuildSettings.cmake")

# ParaView's VTK exports VTK::Python, linked to Python3::Module, whether or not the components
# asked for need it: find Python first so that the target exists.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# (vtkssao_skip_missing_paraview_python_modules: Debian 13's and 14's ParaView packages; the rest of
# what differs between (ParaView's) VTK versions after find_package)
include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/vtkSSAOVTKCompat.cmake")
vtkssao_skip_missing_paraview_python_modules()
find_package(ParaView 5.10 REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)
vtkssao_vtk_compat()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  vtkssao_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS              ${vtkssao_plugins})

if (BUILD_TESTING)
  include(CTest)
  add_subdirectory(Testing)
endif ()
