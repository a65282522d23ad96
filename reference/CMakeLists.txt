# SPDX-License-Identifier: BSD-3-Clause
# Ray-traced AO reference (Embree 4 or 3), outside the vtkSSAO module: the pass does not
# depend on it. Without Embree it is not built. API differences: SSAOEmbree.h.
find_package(embree 4 QUIET)
if (NOT embree_FOUND)
  find_package(embree 3 QUIET)
endif ()
if (NOT embree_FOUND)
  message(STATUS "Embree not found: the ray-traced AO reference (reference/) is not built")
  return ()
endif ()
string(REGEX MATCH "^[0-9]+" VTKSSAO_EMBREE_VERSION "${embree_VERSION}")
message(STATUS "Ray-traced AO reference with Embree ${embree_VERSION}")
find_package(Threads REQUIRED)

add_library(vtkSSAOReference STATIC SSAOReference.cxx SSAOReference.h SSAOEmbree.h)
target_compile_definitions(vtkSSAOReference PRIVATE "VTKSSAO_EMBREE_VERSION=${VTKSSAO_EMBREE_VERSION}")
target_include_directories(vtkSSAOReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkSSAOReference
  PUBLIC
    vtkSSAO::vtkSSAO
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::RenderingCore
  PRIVATE
    embree
    glm::glm
    Threads::Threads)

if (BUILD_TESTING)
  add_executable(TestSSAOReference TestSSAOReference.cxx)
  # (vtkSSAOTestUtilities, for Check and Finish: Testing/Cxx/CMakeLists.txt)
  target_link_libraries(TestSSAOReference
    PRIVATE vtkSSAOReference vtkSSAOScenes vtkSSAOTestUtilities)
  add_test(NAME vtkSSAOReference-TestSSAOReference COMMAND TestSSAOReference)

  # Numerical hard cases of the pass against this reference (needs a display, like the
  # module's tests): scale, translation, clipping range, grazing angles, thin walls, radii,
  # sub-pixel features, parallel projection.
  # The case list in TestSSAORenderPassHardCases.cxx, its fixtures in SSAOHardCaseFixtures.*.
  add_executable(TestSSAORenderPassHardCases
    TestSSAORenderPassHardCases.cxx
    SSAOHardCaseFixtures.cxx
    SSAOHardCaseFixtures.h)
  target_link_libraries(TestSSAORenderPassHardCases
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOReference
      vtkSSAOScenes
      vtkSSAOTestUtilities
      VTK::FiltersGeneral
      VTK::RenderingOpenGL2
      VTK::IOImage)
  vtk_module_autoinit(TARGETS TestSSAORenderPassHardCases MODULES VTK::RenderingOpenGL2)
  # the cases with the pass's defaults (the horizon method at half resolution), and with the
  # hemisphere kernel at full resolution: the same bounds hold
  add_test(NAME vtkSSAOReference-TestSSAORenderPassHardCases COMMAND TestSSAORenderPassHardCases)
  add_test(NAME vtkSSAOReference-TestSSAORenderPassHardCases-hemisphere
    COMMAND TestSSAORenderPassHardCases --hemisphere --full-resolution)
endif ()

if (VTKSSAO_BUILD_EXAMPLES)
  # Speed against error, against this reference (examples/Cxx/SSAOAccuracyBenchmark.cxx; its
  # parts: SSAOAccuracy.h).
  set(_ssao_accuracy_dir "${CMAKE_SOURCE_DIR}/examples/Cxx")
  add_executable(SSAOAccuracyBenchmark
    "${_ssao_accuracy_dir}/SSAOAccuracy.h"
    "${_ssao_accuracy_dir}/SSAOAccuracyBenchmark.cxx"
    "${_ssao_accuracy_dir}/SSAOAccuracyMeasure.cxx"
    "${_ssao_accuracy_dir}/SSAOAccuracyPresets.cxx"
    "${_ssao_accuracy_dir}/SSAOAccuracyReport.cxx")
  target_link_libraries(SSAOAccuracyBenchmark
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOReference
      vtkSSAOScenes
      VTK::FiltersCore
      VTK::IOImage
      VTK::InteractionStyle
      VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS SSAOAccuracyBenchmark
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  # Convergence of the ray-traced refinement to this reference, on the same scenes
  # (examples/Cxx/SSAOConvergenceBenchmark.cxx).
  add_executable(SSAOConvergenceBenchmark
    "${_ssao_accuracy_dir}/SSAOAccuracy.h"
    "${_ssao_accuracy_dir}/SSAOConvergenceBenchmark.cxx"
    "${_ssao_accuracy_dir}/SSAOAccuracyMeasure.cxx"
    "${_ssao_accuracy_dir}/SSAOAccuracyPresets.cxx")
  target_link_libraries(SSAOConvergenceBenchmark
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOReference
      vtkSSAOScenes
      VTK::FiltersCore
      VTK::IOImage
      VTK::InteractionStyle
      VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS SSAOConvergenceBenchmark
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  if (BUILD_TESTING)
    # smoke run on one small scene (no convergence is asserted here: the tests do that)
    add_test(NAME vtkSSAOExample-SSAOConvergenceBenchmark
      COMMAND sh -c "rm -rf \"$1\" && \"$0\" --size 96x64 --frames 4 --scenes thin-walled --out \"$1\" && grep -q 'thin-walled,4,' \"$1/convergence.csv\""
              "$<TARGET_FILE:SSAOConvergenceBenchmark>" "${CMAKE_BINARY_DIR}/Testing/Temporary/convergence")
    set_tests_properties(vtkSSAOExample-SSAOConvergenceBenchmark PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
  endif ()
  if (BUILD_TESTING)
    # smoke run on one small scene (no timing or accuracy is asserted here)
    add_test(NAME vtkSSAOExample-SSAOAccuracyBenchmark
      COMMAND sh -c "rm -rf \"$1\" && \"$0\" --size 96x64 --frames 2 --warmup 1 --scenes thin-walled --out \"$1\" && grep -q 'vtkSSAORenderPass kernel 16, blur' \"$1/accuracy.csv\""
              "$<TARGET_FILE:SSAOAccuracyBenchmark>" "${CMAKE_BINARY_DIR}/Testing/Temporary/accuracy")
    set_tests_properties(vtkSSAOExample-SSAOAccuracyBenchmark PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
  endif ()
endif ()
