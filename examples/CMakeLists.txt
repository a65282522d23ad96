# Procedural scenes shared by the examples, the benchmark and the tests.
add_library(vtkSSAOScenes STATIC common/SSAOScenes.cxx common/SSAOScenes.h)
target_include_directories(vtkSSAOScenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
set_target_properties(vtkSSAOScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vtkSSAOScenes
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersSources
    VTK::RenderingCore)

if (VTKSSAO_BUILD_EXAMPLES)
  # The main job: the built-in default scene with ambient occlusion, written to a PNG.
  add_executable(SSAODefaultScene Cxx/SSAODefaultScene.cxx)
  target_link_libraries(SSAODefaultScene
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOScenes
      VTK::IOImage
      VTK::RenderingOpenGL2
      VTK::InteractionStyle)
  vtk_module_autoinit(TARGETS SSAODefaultScene MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

  # Speed against VTK's own vtkSSAOPass, measured in one run.
  add_executable(SSAOBenchmark Cxx/SSAOBenchmark.cxx)
  target_link_libraries(SSAOBenchmark
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOScenes
      VTK::RenderingOpenGL2
      VTK::InteractionStyle)
  vtk_module_autoinit(TARGETS SSAOBenchmark MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif ()
