# SPDX-License-Identifier: BSD-3-Clause
# The benchmarks: programs that print a table and write a report (docs/), never timed tests.
# SSAOBenchmark (the default scene beside VTK's vtkSSAOPass) and SSAOProfile (time per stage)
# need VTK only; SSAOAccuracyBenchmark and SSAOConvergenceBenchmark measure against the
# ray-traced reference (Testing/Reference, with Embree). They use vtkSSAOTestingRenderPass to compare
# the pass's internal settings. solid_detection_cost.py times the per-prop solid detection,
# load_cost.py what vtkssao.simple.load's checks and isolated read cost.
# Each has a smoke test (it runs and writes its report; nothing about speed is asserted).
if (VTKSSAO_BUILD_EXAMPLES)
  # Speed against VTK's own vtkSSAOPass, measured in one run.
  add_executable(SSAOBenchmark SSAOBenchmark.cxx)
  target_link_libraries(SSAOBenchmark
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAO::vtkSSAOTesting
      vtkSSAOScenes
      VTK::RenderingOpenGL2
      VTK::InteractionStyle)
  vtk_module_autoinit(TARGETS SSAOBenchmark MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

  # Where the default's frame time goes: a stage profile at several sizes, with the floor.
  add_executable(SSAOProfile SSAOProfile.cxx)
  target_link_libraries(SSAOProfile
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAO::vtkSSAOTesting
      vtkSSAOScenes
      VTK::RenderingOpenGL2
      VTK::InteractionStyle
      ${VTKSSAO_VTK_GL_TARGETS})
  vtk_module_autoinit(TARGETS SSAOProfile MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif ()

if (VTKSSAO_BUILD_EXAMPLES AND BUILD_TESTING)
  set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
  add_test(NAME vtkSSAOBenchmark-SSAOBenchmark
    COMMAND sh -c "rm -f \"$1\" && \"$0\" --size 160x90 --frames 2 --warmup 1 --report \"$1\" && grep -q 'vtkSSAORenderPass defaults' \"$1\""
            "$<TARGET_FILE:SSAOBenchmark>" "${out}/SSAOBenchmark.md")
  add_test(NAME vtkSSAOBenchmark-SSAOProfile
    COMMAND sh -c "rm -f \"$1/profile.md\" && \"$0\" --sizes 160x90 --scenes gyroid --frames 2 --warmup 1 --out \"$1\" && grep -q 'occlusion' \"$1/profile.md\""
            "$<TARGET_FILE:SSAOProfile>" "${out}")
  # Malformed, empty, zero, huge and unknown arguments: an error message and a failing exit
  # status, no report.
  add_test(NAME vtkSSAOBenchmark-SSAOProfileBadArguments
    COMMAND sh -c "for args in '--sizes 12x' '--sizes 0x10' '--sizes 20000x20000' '--sizes 64x48x2' '--sizes ,' '--scenes nosuch' '--scenes ,' '--frames'; do rm -f \"$1/bad/profile.md\"; mkdir -p \"$1/bad\"; if \"$0\" $args --out \"$1/bad\" 2>\"$1/bad/err\"; then echo \"accepted: $args\"; exit 1; fi; grep -q -e error -e usage \"$1/bad/err\" || { echo \"no message: $args\"; exit 1; }; test ! -e \"$1/bad/profile.md\" || { echo \"report written: $args\"; exit 1; }; done"
            "$<TARGET_FILE:SSAOProfile>" "${out}")
  set_tests_properties(vtkSSAOBenchmark-SSAOBenchmark vtkSSAOBenchmark-SSAOProfile
    PROPERTIES FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
  # load_cost.py on a 20k-triangle mesh, once each (no rendering)
  add_test(NAME vtkSSAOBenchmark-LoadCost
    COMMAND sh -c "rm -f \"$2\" && \"$0\" \"$1\" --triangles 20000 --repeats 1 --out \"$2\" && grep -q '| .vtk |' \"$2\""
            "${VTKSSAO_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/load_cost.py"
            "${out}/load-cost.md")
  set_tests_properties(vtkSSAOBenchmark-LoadCost PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${VTKSSAO_PYTHON_DESTINATION}:${VTKSSAO_VTK_PYTHONPATH}"
    FAIL_REGULAR_EXPRESSION "Traceback")
endif ()

if (VTKSSAO_BUILD_EXAMPLES AND TARGET vtkSSAOReference)
  # Speed against error against the reference (SSAOAccuracyBenchmark), and the convergence of
  # the ray-traced refinement to it on the same scenes (SSAOConvergenceBenchmark); the
  # measurement and the configurations they share (SSAOAccuracy.h) are compiled once.
  add_library(SSAOAccuracyCommon STATIC
    SSAOAccuracy.h SSAOAccuracyMeasure.cxx SSAOAccuracyPresets.cxx)
  target_link_libraries(SSAOAccuracyCommon
    PUBLIC
      vtkSSAO::vtkSSAO
      vtkSSAO::vtkSSAOTesting
      vtkSSAOReference
      vtkSSAOScenes
      VTK::FiltersCore
      VTK::IOImage
      VTK::InteractionStyle
      VTK::RenderingOpenGL2)
  add_executable(SSAOAccuracyBenchmark SSAOAccuracyBenchmark.cxx SSAOAccuracyReport.cxx)
  add_executable(SSAOConvergenceBenchmark SSAOConvergenceBenchmark.cxx)
  foreach (benchmark IN ITEMS SSAOAccuracyBenchmark SSAOConvergenceBenchmark)
    target_link_libraries(${benchmark} PRIVATE SSAOAccuracyCommon)
    vtk_module_autoinit(TARGETS ${benchmark}
      MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  endforeach ()
  if (BUILD_TESTING)
    # smoke run on one small scene (no convergence is asserted here: the tests do that)
    add_test(NAME vtkSSAOBenchmark-SSAOConvergenceBenchmark
      COMMAND sh -c "rm -rf \"$1\" && \"$0\" --size 96x64 --frames 4 --scenes thin-walled --out \"$1\" && grep -q 'thin-walled,4,' \"$1/convergence.csv\""
              "$<TARGET_FILE:SSAOConvergenceBenchmark>" "${CMAKE_BINARY_DIR}/Testing/Temporary/convergence")
    set_tests_properties(vtkSSAOBenchmark-SSAOConvergenceBenchmark PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
  endif ()
  if (BUILD_TESTING)
    # smoke run on one small scene (no timing or accuracy is asserted here)
    add_test(NAME vtkSSAOBenchmark-SSAOAccuracyBenchmark
      COMMAND sh -c "rm -rf \"$1\" && \"$0\" --size 96x64 --frames 2 --warmup 1 --scenes thin-walled --out \"$1\" && grep -q 'vtkSSAORenderPass kernel 16, blur' \"$1/accuracy.csv\""
              "$<TARGET_FILE:SSAOAccuracyBenchmark>" "${CMAKE_BINARY_DIR}/Testing/Temporary/accuracy")
    set_tests_properties(vtkSSAOBenchmark-SSAOAccuracyBenchmark PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
  endif ()
endif ()
