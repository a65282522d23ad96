# SPDX-License-Identifier: BSD-3-Clause
# The C++ tests, run through VTK's test driver, and the helpers they share.

# Test helpers, built once: linked by both test drivers here.
add_library(vtkSSAOTestUtilities STATIC
  vtkSSAODenoiseFixtures.cxx
  vtkSSAODenoiseFixtures.h
  vtkSSAOFloatCapturePass.cxx
  vtkSSAOFloatCapturePass.h
  vtkSSAOSolidFixtures.cxx
  vtkSSAOSolidFixtures.h
  vtkSSAOTestUtilities.cxx
  vtkSSAOTestUtilities.h)
set_target_properties(vtkSSAOTestUtilities PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vtkSSAOTestUtilities PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# (vtkSSAOScenes: ../Scenes, vtkSSAOReference: ../Reference, both processed before the module)
target_link_libraries(vtkSSAOTestUtilities
  PUBLIC
    vtkSSAO::vtkSSAO
    vtkSSAO::vtkSSAOTesting
    VTK::CommonCore
    VTK::RenderingCore
    VTK::RenderingOpenGL2
  PRIVATE
    vtkSSAOScenes
    VTK::CommonDataModel
    VTK::IOImage
    VTK::TestingCore
    VTK::TestingRendering
    ${VTKSSAO_VTK_GL_TARGETS})

# Image tests compare with ../Data/Baseline/<TestName>.png twice: VTK's comparison and a strict
# one (vtkSSAOTestUtilities.h). Tests marked NO_VALID assert computed properties on read-back
# pixels instead.
vtk_add_test_cxx(vtkSSAOCxxTests tests
  TestSSAORenderPassAOOnly.cxx
  TestSSAORenderPassBitmask.cxx
  TestSSAORenderPassComposite.cxx
  TestSSAORenderPassDenoise.cxx
  TestSSAORenderPassHalfResolution.cxx
  TestSSAORenderPassHorizon.cxx
  TestSSAORenderPassIsosurface.cxx
  TestSSAORenderPassMappers.cxx
  TestSSAORenderPassParallel.cxx
  TestSSAORenderPassConverge.cxx
  TestSSAORenderPassProgressive.cxx
  TestSSAORenderPassQuarterResolution.cxx
  TestSSAORenderPassResize.cxx
  TestSSAORenderPassSpheres.cxx
  TestSSAORenderPassTranslucent.cxx
  TestSSAORenderPassViewports.cxx
  TestSSAORenderPassVolumeOverlay.cxx
  TestSSAORenderPassCompose.cxx,NO_VALID
  TestSSAORenderPassCorner.cxx,NO_VALID
  TestSSAORenderPassFlatPlane.cxx,NO_VALID
  TestSSAORenderPassMisuse.cxx,NO_VALID
  TestSSAORenderPassScale.cxx,NO_VALID
  TestSSAORenderPassShaderCache.cxx,NO_VALID
  TestSSAORenderPassStages.cxx,NO_VALID
  TestSSAORenderPassStress.cxx,NO_VALID
  TestSSAORenderPassWithPasses.cxx,NO_VALID
  TestSSAORenderPassParameters.cxx,NO_VALID
  TestSSAORenderWindowClass.cxx,NO_VALID
  TestSSAOSurfaceClassifier.cxx,NO_VALID)
# vtkSSAOHeadlessRenderWindow against the X window: only where the class is (X11 builds of VTK)
get_property(_vtkssao_headless GLOBAL PROPERTY vtkssao_headless_window)
if (_vtkssao_headless)
  vtk_add_test_cxx(vtkSSAOCxxTests tests
    TestSSAOHeadlessRenderWindow.cxx,NO_VALID)
endif ()
# in the driver, registered below as variants only
list(APPEND tests TestSSAORenderPassSolids.cxx)
# (VTK's driver enables floating-point traps in debug builds; Mesa's llvmpipe, third-party
# code running inside every draw, trips them: DISABLE_FLOATING_POINT_EXCEPTIONS, as VTK does
# for tests against external libraries)
vtk_test_cxx_executable(vtkSSAOCxxTests tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
target_link_libraries(vtkSSAOCxxTests PRIVATE vtkSSAOTestUtilities vtkSSAOScenes)

# The tests against the ray-traced reference (Embree, ../Reference), in a driver of their own,
# built only where Embree is: TestSSAOReference checks the reference itself (closed forms, the
# height field); TestSSAORenderPassHardCases the pass's numerical hard cases (scale,
# translation, clipping range, grazing angles, thin walls, radii, sub-pixel features, parallel
# projection), its case list in the test, its fixtures in SSAOHardCaseFixtures.*. Registered
# also with the hemisphere kernel at full resolution: the same bounds hold.
if (VTKSSAO_HAVE_REFERENCE)
  vtk_add_test_cxx(vtkSSAOReferenceCxxTests reference_tests
    NO_DATA NO_OUTPUT NO_VALID
    TestSSAOReference.cxx
    TestSSAORenderPassHardCases.cxx)
  vtk_test_cxx_executable(vtkSSAOReferenceCxxTests reference_tests
    RENDERING_FACTORY
    DISABLE_FLOATING_POINT_EXCEPTIONS
    SSAOHardCaseFixtures.cxx
    SSAOHardCaseFixtures.h)
  target_link_libraries(vtkSSAOReferenceCxxTests
    PRIVATE vtkSSAOTestUtilities vtkSSAOScenes vtkSSAOReference VTK::FiltersGeneral)
  add_test(NAME "vtkSSAO::vtkSSAOCxx-TestSSAORenderPassHardCases-hemisphere"
    COMMAND vtkSSAOReferenceCxxTests TestSSAORenderPassHardCases --hemisphere --full-resolution)
  set_tests_properties("vtkSSAO::vtkSSAOCxx-TestSSAORenderPassHardCases-hemisphere"
    PROPERTIES
      LABELS "vtkSSAO"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instances? still around")
endif ()

# Variants of TestSSAORenderPassWithPasses (the test without argument checks hardware
# selection): image variants with their own baselines, and a numeric one.
set(_ssao_test_args
  -D "${CMAKE_BINARY_DIR}/Testing/Data"
  -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
foreach (variant IN ITEMS fxaa fxaapass tonemapping sequence peeling layers multisamples stereo)
  add_test(NAME "vtkSSAO::vtkSSAOCxx-TestSSAORenderPassWithPasses-${variant}"
    COMMAND vtkSSAOCxxTests TestSSAORenderPassWithPasses ${variant} ${_ssao_test_args}
      -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestSSAORenderPassWithPasses-${variant}.png")
endforeach ()
# Variants of TestSSAORenderPassSolids: one per kind of surface, each with its baseline.
foreach (variant IN ITEMS closed open hole nonmanifold composite override measured culled)
  add_test(NAME "vtkSSAO::vtkSSAOCxx-TestSSAORenderPassSolids-${variant}"
    COMMAND vtkSSAOCxxTests TestSSAORenderPassSolids ${variant} ${_ssao_test_args}
      -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/TestSSAORenderPassSolids-${variant}.png")
  set_tests_properties("vtkSSAO::vtkSSAOCxx-TestSSAORenderPassSolids-${variant}"
    PROPERTIES
      LABELS "vtkSSAO"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instances? still around")
endforeach ()
add_test(NAME "vtkSSAO::vtkSSAOCxx-TestSSAORenderPassWithPasses-scaled"
  COMMAND vtkSSAOCxxTests TestSSAORenderPassWithPasses scaled ${_ssao_test_args})
foreach (variant IN ITEMS fxaa fxaapass tonemapping sequence peeling layers multisamples stereo
                          scaled)
  set_tests_properties("vtkSSAO::vtkSSAOCxx-TestSSAORenderPassWithPasses-${variant}"
    PROPERTIES
      LABELS "vtkSSAO"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instances? still around")
endforeach ()
