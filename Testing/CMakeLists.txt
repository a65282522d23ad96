add_subdirectory(Cxx)
if (VTKSSAO_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
