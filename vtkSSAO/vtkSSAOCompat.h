// SPDX-License-Identifier: BSD-3-Clause
/**
 * What differs between the VTK versions vtkSSAO supports (9.1 to 9.6, and ParaView's own
 * VTKs), in one place: macros only, no heavy include. Its CMake side is
 * cmake/vtkSSAOVTKCompat.cmake.
 *
 * - VTK_ABI_NAMESPACE_BEGIN / VTK_ABI_NAMESPACE_END: VTK 9.3 and later wrap their classes in
 *   a configurable ABI namespace (vtkABINamespace.h); vtkSSAO's declarations of VTK classes
 *   go inside it. Before 9.3 they expand to nothing.
 * - VTKSSAO_GL_HEADER: the header of VTK's OpenGL loader, for `#include VTKSSAO_GL_HEADER`:
 *   vtk_glad.h from VTK 9.4 on (GL through glad), vtk_glew.h before.
 * - VTKSSAO_VTK_WINDOW_AT_RUN_TIME: 1 from VTK 9.4 on, where the X, EGL and OSMesa windows
 *   are in one library and vtkRenderWindow::New() picks one at run time (the class named by
 *   VTK_DEFAULT_OPENGL_WINDOW, else X where a display opens, else EGL); 0 before, where the
 *   build configuration decides alone.
 * - vtkSSAOCompositeMapper, VTKSSAO_COMPOSITE_MAPPER_HEADER: the OpenGL composite polydata
 *   mapper: vtkCompositePolyDataMapper from VTK 9.3 on (which replaced
 *   vtkCompositePolyDataMapper2, deprecated in 9.3 and since removed), vtkCompositePolyDataMapper2
 *   before.
 */
#ifndef vtkSSAOCompat_h
#define vtkSSAOCompat_h

#include "vtkVersionMacros.h"

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#include "vtkABINamespace.h"
#endif
#ifndef VTK_ABI_NAMESPACE_BEGIN
#define VTK_ABI_NAMESPACE_BEGIN
#define VTK_ABI_NAMESPACE_END
#endif

// glad replaced GLEW during the 9.3 development cycle: its header tells, not the version
#if defined(__has_include)
#if __has_include("vtk_glad.h")
#define VTKSSAO_GL_HEADER "vtk_glad.h"
#endif
#endif
#ifndef VTKSSAO_GL_HEADER
#define VTKSSAO_GL_HEADER "vtk_glew.h"
#endif

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#define VTKSSAO_VTK_WINDOW_AT_RUN_TIME 1
#else
#define VTKSSAO_VTK_WINDOW_AT_RUN_TIME 0
#endif

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#define VTKSSAO_COMPOSITE_MAPPER_HEADER "vtkCompositePolyDataMapper.h"
VTK_ABI_NAMESPACE_BEGIN
class vtkCompositePolyDataMapper;
using vtkSSAOCompositeMapper = vtkCompositePolyDataMapper;
VTK_ABI_NAMESPACE_END
#else
#define VTKSSAO_COMPOSITE_MAPPER_HEADER "vtkCompositePolyDataMapper2.h"
class vtkCompositePolyDataMapper2;
using vtkSSAOCompositeMapper = vtkCompositePolyDataMapper2;
#endif

#endif
// VTK-HeaderTest-Exclude: vtkSSAOCompat.h
