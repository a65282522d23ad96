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
