# SPDX-License-Identifier: BSD-3-Clause
# Python tests, run with VTK's own interpreter (/usr/bin/python3 on Debian) and the build
# tree's vtkssao package.
find_program(VTKSSAO_PYTHON_EXECUTABLE NAMES python3
  PATHS /usr/bin NO_DEFAULT_PATH)
set(baselines "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(samples "${CMAKE_BINARY_DIR}/Testing/Data/samples")
set(python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${VTKSSAO_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR}")
set(vtk_fail_regex "(\n|^)ERROR: ;ERR\\|;Traceback")

# the sample inputs (data/make_sample_data.py), made once for the tests that need them
add_test(NAME vtkSSAOPython-MakeSampleData
  COMMAND "${VTKSSAO_PYTHON_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/data/make_sample_data.py"
          "${samples}")
set_tests_properties(vtkSSAOPython-MakeSampleData PROPERTIES FIXTURES_SETUP samples)

function (vtkssao_python_test name)
  add_test(NAME "vtkSSAOPython-${name}"
    COMMAND "${VTKSSAO_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py" ${ARGN})
  set_tests_properties("vtkSSAOPython-${name}" PROPERTIES
    ENVIRONMENT "${python_env}"
    FAIL_REGULAR_EXPRESSION "${vtk_fail_regex}")
endfunction ()

vtkssao_python_test(TestSSAOPython "${baselines}/TestSSAOPython.png" "${out}")
vtkssao_python_test(TestSSAORender "${samples}" "${baselines}" "${out}")
vtkssao_python_test(TestSSAORenderErrors "${samples}" "${out}")
vtkssao_python_test(TestSSAOExamples "${CMAKE_SOURCE_DIR}/examples/Python" "${samples}"
  "${baselines}" "${out}" "$<TARGET_FILE:SSAODefaultScene>")
# hostile use of the viewer, of simple's and the renderer's sizes, and no X display (issue 20)
vtkssao_python_test(TestSSAOViewerHostile "${out}")
# the default scene of the Python package and of the C++ examples agree (no rendering)
vtkssao_python_test(TestSSAOScenes "$<TARGET_FILE:SSAODefaultScene>" "${out}")
set_tests_properties(vtkSSAOPython-TestSSAORender vtkSSAOPython-TestSSAORenderErrors
  vtkSSAOPython-TestSSAOExamples PROPERTIES FIXTURES_REQUIRED samples)
# the error test expects VTK's reader errors for the broken files: do not fail on them
set_property(TEST vtkSSAOPython-TestSSAORenderErrors PROPERTY FAIL_REGULAR_EXPRESSION "Traceback")

# install the build tree and consume it from a separate project and from Python
add_test(NAME vtkSSAOInstall-FindPackageConsumer
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../Install/TestInstall.sh" "${CMAKE_BINARY_DIR}"
          "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/Testing/Install"
          "${VTKSSAO_PYTHON_DESTINATION}" "${baselines}/TestSSAOInstall-consumer.png")
set_tests_properties(vtkSSAOInstall-FindPackageConsumer PROPERTIES
  FAIL_REGULAR_EXPRESSION "${vtk_fail_regex}")
