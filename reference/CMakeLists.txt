# Ray-traced AO reference (Embree 3), outside the vtkSSAO module: the pass does not depend on
# it. Without Embree 3 (e.g. Debian 13 ships Embree 4) it is not built.
find_package(embree 3 QUIET)
if (NOT embree_FOUND)
  message(STATUS "Embree 3 not found: the ray-traced AO reference (reference/) is not built")
  return ()
endif ()
find_package(Threads REQUIRED)

add_library(vtkSSAOReference STATIC SSAOReference.cxx SSAOReference.h)
target_include_directories(vtkSSAOReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkSSAOReference
  PUBLIC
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
  target_link_libraries(TestSSAOReference PRIVATE vtkSSAOReference vtkSSAOScenes)
  add_test(NAME vtkSSAOReference-TestSSAOReference COMMAND TestSSAOReference)
endif ()
