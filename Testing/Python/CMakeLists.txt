# Python test with VTK's own interpreter (/usr/bin/python3 on Debian) and the build tree's
# vtkssao package.
find_program(VTKSSAO_PYTHON_EXECUTABLE NAMES python3
  PATHS /usr/bin NO_DEFAULT_PATH)
add_test(
  NAME    vtkSSAOPython-TestSSAOPython
  COMMAND "${VTKSSAO_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSSAOPython.py"
          "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestSSAOPython.png"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(vtkSSAOPython-TestSSAOPython
  PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${VTKSSAO_PYTHON_DESTINATION}"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;Traceback")
