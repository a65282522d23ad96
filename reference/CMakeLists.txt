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
    vtkSSAO::vtkSSAOTesting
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
      vtkSSAO::vtkSSAOTesting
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
