# SPDX-License-Identifier: BSD-3-Clause
# The module's tests (processed by vtk_module_build): C++ tests through VTK's test driver, and
# Python tests run with VTK's own interpreter (VTKSSAO_PYTHON_EXECUTABLE).
add_subdirectory(Cxx)
if (VTKSSAO_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
