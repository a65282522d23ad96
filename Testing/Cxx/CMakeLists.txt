# C++ tests, run through VTK's test driver. Image tests compare with
# ../Data/Baseline/<TestName>.png twice: VTK's comparison and a strict one
# (vtkSSAOTestUtilities.h). Tests marked NO_VALID assert computed properties on read-back
# pixels instead.
vtk_add_test_cxx(vtkSSAOCxxTests tests
  TestSSAORenderPassAOOnly.cxx
  TestSSAORenderPassIsosurface.cxx
  TestSSAORenderPassMappers.cxx
  TestSSAORenderPassParallel.cxx
  TestSSAORenderPassResize.cxx
  TestSSAORenderPassSpheres.cxx
  TestSSAORenderPassTranslucent.cxx
  TestSSAORenderPassViewports.cxx
  TestSSAORenderPassVolumeOverlay.cxx
  TestSSAORenderPassCorner.cxx,NO_VALID
  TestSSAORenderPassFlatPlane.cxx,NO_VALID
  TestSSAORenderPassMisuse.cxx,NO_VALID
  TestSSAORenderPassParameters.cxx,NO_VALID)
vtk_test_cxx_executable(vtkSSAOCxxTests tests
  RENDERING_FACTORY
  vtkSSAOFloatCapturePass.cxx
  vtkSSAOTestUtilities.cxx)
target_link_libraries(vtkSSAOCxxTests PRIVATE vtkSSAOScenes)
