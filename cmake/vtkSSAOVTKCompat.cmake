# SPDX-License-Identifier: BSD-3-Clause
# What differs between the VTK versions the project supports (9.1 to 9.6, and ParaView's own
# VTKs), in one place; the C++ side of it is vtkSSAO/vtkSSAOCompat.h. Its macro
# vtkssao_vtk_compat(), called after find_package(VTK) or find_package(ParaView), sets:
#
# - VTKSSAO_VTK_GL_TARGETS: the targets that give direct OpenGL calls their loader and
#   headers: VTK::glad from VTK 9.4 on (VTK loads GL through glad), VTK::glew and, where it
#   exists, VTK::opengl before.
# - VTKSSAO_HEADLESS_WINDOW: whether vtkSSAOHeadlessRenderWindow (an EGL surfaceless context)
#   is built: only for a VTK before 9.4 that renders through X11. From 9.4 on VTK has X, EGL
#   and OSMesa windows in one library and falls back from X to EGL by itself
#   (VTK_DEFAULT_OPENGL_WINDOW picks one); a VTK built with OSMesa or EGL alone needs no
#   display either.
# - VTKSSAO_PYTHON_EXECUTABLE (when VTK was wrapped for Python): the interpreter VTK's Python
#   modules were built for, found from the ABI tag of vtkmodules' own extension
#   (vtkCommonCore.cpython-311-...so -> python3.11), beside VTK or in the system's folders. The
#   tests and the installed tools run it (not the first python3 on PATH, which may be another
#   interpreter without VTK).

macro (vtkssao_vtk_compat)
  if (TARGET VTK::glad)
    set(VTKSSAO_VTK_GL_TARGETS VTK::glad)
  elseif (TARGET VTK::glew)
    set(VTKSSAO_VTK_GL_TARGETS VTK::glew)
    if (TARGET VTK::opengl)
      list(APPEND VTKSSAO_VTK_GL_TARGETS VTK::opengl)
    endif ()
  else ()
    message(FATAL_ERROR "vtkSSAO: this VTK has neither VTK::glad nor VTK::glew")
  endif ()

  set(VTKSSAO_HEADLESS_WINDOW OFF)
  if (NOT TARGET VTK::glad AND TARGET VTK::RenderingOpenGL2)
    # (9.1 to 9.3 list VTK's header folder on the target; its configuration header tells
    # whether it renders through X11)
    get_target_property(_vtkssao_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
    foreach (_vtkssao_dir IN LISTS _vtkssao_gl_includes)
      if (EXISTS "${_vtkssao_dir}/vtkRenderingOpenGLConfigure.h")
        file(STRINGS "${_vtkssao_dir}/vtkRenderingOpenGLConfigure.h" _vtkssao_use_x
          REGEX "^#define VTK_USE_X$")
        if (_vtkssao_use_x)
          set(VTKSSAO_HEADLESS_WINDOW ON)
        endif ()
      endif ()
    endforeach ()
  endif ()
endmacro ()

# vtkssao_find_vtk_python(<python folder of VTK, absolute>): sets VTKSSAO_PYTHON_EXECUTABLE.
function (vtkssao_find_vtk_python vtk_pythonpath)
  if (VTKSSAO_PYTHON_EXECUTABLE)
    return ()
  endif ()
  set(names)
  file(GLOB _vtkssao_core "${vtk_pythonpath}/vtkmodules/vtkCommonCore*.so")
  foreach (_vtkssao_lib IN LISTS _vtkssao_core)
    if (_vtkssao_lib MATCHES "\\.cpython-([0-9])([0-9]+)[^/]*\\.so$")
      list(APPEND names "python${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
    endif ()
  endforeach ()
  list(APPEND names python3)
  find_program(VTKSSAO_PYTHON_EXECUTABLE NAMES ${names}
    PATHS "${VTK_PREFIX_PATH}/bin" /usr/bin /usr/local/bin NO_DEFAULT_PATH
    DOC "The Python interpreter VTK's Python modules were built for")
  if (NOT VTKSSAO_PYTHON_EXECUTABLE)
    message(FATAL_ERROR "vtkSSAO: no interpreter named ${names} for VTK's Python modules in "
      "${vtk_pythonpath}; set VTKSSAO_PYTHON_EXECUTABLE")
  endif ()
endfunction ()

# vtkssao_skip_missing_paraview_python_modules(): call before find_package(ParaView). The
# ParaView packages of Debian 13 (5.13) and 14 (6.1) name their Python modules, and those of
# ParaView's own VTK, X.so in their *-targets-*.cmake files but ship them as
# X.cpython-<ABI>.so, so find_package(ParaView) stops at the files it cannot find (a packaging
# bug). For each such module whose ABI-tagged file is there, the check is skipped
# in the caller's scope: CMake 3.28 and later skip the files of an imported target whose
# _cmake_import_check_xcframework_for_<target> names a folder. The plugin links none of them.
# Debian 13's ParaView 5.13 also links its VTK's hdf5 and netcdf modules to hdf5::hdf5,
# hdf5::hdf5_hl and NetCDF::NetCDF, which nothing its configuration runs for RemotingViews
# defines: for that package only, empty placeholders (the plugin links neither module).
function (vtkssao_skip_missing_paraview_python_modules)
  set(configs)
  foreach (prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
    file(GLOB folders LIST_DIRECTORIES true
      "${prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*"
      "${prefix}/lib/cmake/paraview-*")
    foreach (folder IN LISTS folders)
      file(GLOB_RECURSE found "${folder}/*-targets-*.cmake")
      list(APPEND configs ${found})
    endforeach ()
  endforeach ()
  list(REMOVE_DUPLICATES configs)
  foreach (config IN LISTS configs)
    if (NOT config MATCHES "^(.*)/lib/(${CMAKE_LIBRARY_ARCHITECTURE}/)?cmake/paraview-")
      continue ()
    endif ()
    set(prefix "${CMAKE_MATCH_1}")
    if (config MATCHES "/cmake/paraview-5\\.13/vtk/VTK-targets-[^/]*\\.cmake$")
      foreach (target IN ITEMS hdf5::hdf5 hdf5::hdf5_hl NetCDF::NetCDF)
        if (NOT TARGET "${target}")
          add_library("${target}" INTERFACE IMPORTED)
        endif ()
      endforeach ()
    endif ()
    file(STRINGS "${config}" checks REGEX "^list\\(APPEND _cmake_import_check_files_for_")
    foreach (check IN LISTS checks)
      if (check MATCHES "_for_([^ ]+) \"\\\${_IMPORT_PREFIX}/([^\"]+)\\.so\"")
        set(target "${CMAKE_MATCH_1}")
        set(module "${prefix}/${CMAKE_MATCH_2}")
        file(GLOB tagged "${module}.cpython-*.so")
        if (NOT EXISTS "${module}.so" AND tagged)
          set("_cmake_import_check_xcframework_for_${target}" "${CMAKE_CURRENT_SOURCE_DIR}"
            PARENT_SCOPE)
        endif ()
      endif ()
    endforeach ()
  endforeach ()
endfunction ()
