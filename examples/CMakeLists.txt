# SPDX-License-Identifier: BSD-3-Clause
# Procedural scenes shared by the examples, the benchmark and the tests.
add_library(vtkSSAOScenes STATIC common/SSAOScenes.cxx common/SSAOScenes.h)
target_include_directories(vtkSSAOScenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
set_target_properties(vtkSSAOScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
# (vtkSSAO::vtkSSAO for vtkSSAOCompat.h's ABI namespace macros)
target_link_libraries(vtkSSAOScenes
  PUBLIC
    vtkSSAO::vtkSSAO
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::ImagingHybrid
    VTK::RenderingCore)

if (VTKSSAO_BUILD_EXAMPLES)
  # The main job: the built-in default scene with ambient occlusion, written to a PNG.
  add_executable(SSAODefaultScene Cxx/SSAODefaultScene.cxx)
  target_link_libraries(SSAODefaultScene
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOScenes
      VTK::IOImage
      VTK::IOXML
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

  # Where the default's frame time goes: a stage profile at several sizes, with the floor.
  add_executable(SSAOProfile Cxx/SSAOProfile.cxx)
  target_link_libraries(SSAOProfile
    PRIVATE
      vtkSSAO::vtkSSAO
      vtkSSAOScenes
      VTK::RenderingOpenGL2
      VTK::InteractionStyle
      ${VTKSSAO_VTK_GL_TARGETS})
  vtk_module_autoinit(TARGETS SSAOProfile MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif ()

if (VTKSSAO_BUILD_EXAMPLES AND BUILD_TESTING)
  # Smoke runs: the main job and the benchmark must keep working (no timing is asserted).
  # Each must exit 0 and write its output.
  set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
  add_test(NAME vtkSSAOExample-SSAODefaultScene
    COMMAND sh -c "rm -f \"$1\" && \"$0\" --size 320x180 --output \"$1\" && test -s \"$1\""
            "$<TARGET_FILE:SSAODefaultScene>" "${out}/SSAODefaultScene.png")
  add_test(NAME vtkSSAOExample-SSAOBenchmark
    COMMAND sh -c "rm -f \"$1\" && \"$0\" --size 160x90 --frames 2 --warmup 1 --report \"$1\" && grep -q 'vtkSSAORenderPass defaults' \"$1\""
            "$<TARGET_FILE:SSAOBenchmark>" "${out}/SSAOBenchmark.md")
  add_test(NAME vtkSSAOExample-SSAOProfile
    COMMAND sh -c "rm -f \"$1/profile.md\" && \"$0\" --sizes 160x90 --scenes gyroid --frames 2 --warmup 1 --out \"$1\" && grep -q 'occlusion' \"$1/profile.md\""
            "$<TARGET_FILE:SSAOProfile>" "${out}")
  # Malformed, empty, zero, huge and unknown arguments: an error message and a failing exit
  # status, no report.
  add_test(NAME vtkSSAOExample-SSAOProfileBadArguments
    COMMAND sh -c "for args in '--sizes 12x' '--sizes 0x10' '--sizes 20000x20000' '--sizes 64x48x2' '--sizes ,' '--scenes nosuch' '--scenes ,' '--frames'; do rm -f \"$1/bad/profile.md\"; mkdir -p \"$1/bad\"; if \"$0\" $args --out \"$1/bad\" 2>\"$1/bad/err\"; then echo \"accepted: $args\"; exit 1; fi; grep -q -e error -e usage \"$1/bad/err\" || { echo \"no message: $args\"; exit 1; }; test ! -e \"$1/bad/profile.md\" || { echo \"report written: $args\"; exit 1; }; done"
            "$<TARGET_FILE:SSAOProfile>" "${out}")
  set_tests_properties(vtkSSAOExample-SSAODefaultScene vtkSSAOExample-SSAOBenchmark
    vtkSSAOExample-SSAOProfile
    PROPERTIES FAIL_REGULAR_EXPRESSION "ERR\\|;(\n|^)ERROR: ")
endif ()
