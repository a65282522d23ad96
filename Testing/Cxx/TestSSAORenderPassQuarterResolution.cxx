// SPDX-License-Identifier: BSD-3-Clause
// AdaptiveResolution: where R projects to at least 4 x SSAO_AO_PIXELS_PER_RADIUS pixels (a
// close-up of the gyroid scene here), the AO grid is a quarter of the viewport's resolution
// along each axis, one shading point per 4x4 pixels, upsampled from the lattice by bilinear
// times joint-bilateral weights. Read back as floats, for both estimators and both
// projections, at an odd viewport size (603x401: the last AO column covers three pixels, the
// last row one):
// - the choice: a quarter grid above the threshold, half with AdaptiveResolution off, and
//   the hysteresis (a zoom between SSAO_RESOLUTION_HYSTERESIS times the threshold and the
//   threshold keeps the grid the last frame had); the switch resizes the targets and makes
//   no new object;
// - every pixel finite and in [0, 1]; coverage exactly that of full resolution;
// - accuracy against the estimator's own noise-free AO at full resolution (the mean of 64
//   still frames without denoiser): closer to it than the full-resolution box filter, inside
//   and near silhouettes (3-pixel band), as half resolution is (TestSSAORenderPassHalfResolution).
//   Measured, not asserted: 1.3-1.5 times half resolution's error inside (the detail below
//   four pixels that one shading point per 4x4 pixels cannot hold; against the ray-traced
//   reference at 1920x1080 the default's RMSE changes far less, docs/findings.md, "Adaptive
//   resolution").
// Image test: the horizon method (the default) at quarter resolution, AO-only output.
#include "vtkSSAODenoiseFixtures.h"
#include "vtkSSAOSharedConstants.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using SSAOTest::Check;
using SSAOTest::SameCoverage;

constexpr int Width = 603;
constexpr int Height = 401;

// Zooms the camera so that R projects to `pixels` (ProjectedRadius scales with the zoom) and
// renders one frame; returns the AO grid's scale.
int RenderAtProjectedRadius(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao, double pixels)
{
  renderer->GetActiveCamera()->Zoom(pixels / ssao->GetProjectedRadius());
  SSAOTest::RenderFloat(window, renderer, ssao);
  std::printf(
    "  R projects to %.1f pixels: AO grid 1/%d\n", ssao->GetProjectedRadius(), ssao->GetAOScale());
  return ssao->GetAOScale();
}

void CheckQuarterResolution(
  vtkRenderWindow* window, vtkRenderer* renderer, bool horizon, const std::string& name)
{
  window->SetSize(Width, Height);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  ssao->SetMethod(
    horizon ? vtkSSAOTestingRenderPass::Horizon : vtkSSAOTestingRenderPass::Hemisphere);
  // 3 x 4 samples (of 16 for the hemisphere), as TestSSAORenderPassHalfResolution: rotation
  // noise that the denoisers must remove dominates the raw AO
  ssao->SetHorizonSlices(3);
  ssao->SetHorizonSteps(4);
  std::printf("%s:\n", name.c_str());

  // a close-up: R projects to 1.25 times the threshold
  const double threshold = 4.0 * SSAO_AO_PIXELS_PER_RADIUS;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double saved[2] = { camera->GetViewAngle(), camera->GetParallelScale() };
  SSAOTest::RenderFloat(window, renderer, ssao);
  Check(RenderAtProjectedRadius(window, renderer, ssao, 1.25 * threshold) == 4,
    "above the threshold, the AO grid is a quarter of the viewport's");
  ssao->HalfResolutionOff();
  const SSAOTest::FloatImage limit = SSAOTest::RenderNoiseFreeAO(window, renderer, ssao);
  window->Render(); // depth of the same view for the band
  const std::vector<bool> band = SSAOTest::SilhouetteBand(window, renderer);
  const SSAOTest::DenoiserImages images = SSAOTest::RenderDenoisers(window, renderer, ssao);
  Check(ssao->GetAOScale() == 1, "HalfResolution off: full resolution");

  ssao->HalfResolutionOn();
  ssao->AdaptiveResolutionOff();
  const SSAOTest::FloatImage half = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetAOScale() == 2, "AdaptiveResolution off: half resolution");
  const int resources = ssao->GetGraphicsResourceCreationCount();
  ssao->AdaptiveResolutionOn();
  const SSAOTest::FloatImage quarter = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetAOScale() == 4, "AdaptiveResolution on: quarter resolution");
  Check(ssao->GetGraphicsResourceCreationCount() == resources,
    "the switch to a quarter grid resizes the AO targets, makes no new object");
  Check(SSAOTest::AllFiniteInUnitRange(quarter), "quarter-resolution AO finite and in [0, 1]");
  Check(SameCoverage(images.Bilateral, quarter),
    "quarter resolution covers exactly the full-resolution pixels");

  const SSAOTest::BandErrors boxErrors = SSAOTest::MeasureBandErrors(images.Box, limit, band);
  const SSAOTest::BandErrors fullErrors =
    SSAOTest::MeasureBandErrors(images.Bilateral, limit, band);
  const SSAOTest::BandErrors halfErrors = SSAOTest::MeasureBandErrors(half, limit, band);
  const SSAOTest::BandErrors quarterErrors = SSAOTest::MeasureBandErrors(quarter, limit, band);
  std::printf("  RMSE to the noise-free full-resolution AO, band / interior: box %.4f / %.4f, "
              "bilateral %.4f / %.4f, half resolution %.4f / %.4f, quarter resolution %.4f / "
              "%.4f (%.2f times half resolution's inside)\n",
    boxErrors.Band, boxErrors.Interior, fullErrors.Band, fullErrors.Interior, halfErrors.Band,
    halfErrors.Interior, quarterErrors.Band, quarterErrors.Interior,
    quarterErrors.Interior / halfErrors.Interior);
  Check(quarterErrors.Interior < boxErrors.Interior,
    "inside, closer than the full-resolution box filter");
  Check(quarterErrors.Band < boxErrors.Band,
    "near silhouettes, less bleeding than the full-resolution box filter");

  // hysteresis: between SSAO_RESOLUTION_HYSTERESIS x threshold and the threshold the grid
  // stays what it was
  const double between = 0.5 * (1.0 + SSAO_RESOLUTION_HYSTERESIS) * threshold;
  Check(RenderAtProjectedRadius(window, renderer, ssao, between) == 4,
    "zoomed out to just below the threshold: still a quarter grid");
  Check(RenderAtProjectedRadius(
          window, renderer, ssao, 0.9 * SSAO_RESOLUTION_HYSTERESIS * threshold) == 2,
    "below the hysteresis: half resolution");
  Check(RenderAtProjectedRadius(window, renderer, ssao, between) == 2,
    "zoomed in to just below the threshold: still half resolution");
  Check(SSAOTest::NoGLError(window, name.c_str()), "no GL error left behind");
  camera->SetViewAngle(saved[0]);
  camera->SetParallelScale(saved[1]);
  ssao->ReleaseGraphicsResources(window);
  window->RemoveRenderer(renderer);
}
}

int TestSSAORenderPassQuarterResolution(int argc, char* argv[])
{
  const SSAOTest::GyroidTiles renderers = SSAOTest::MakeGyroidTiles();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  CheckQuarterResolution(window, renderers[0], false, "hemisphere, perspective");
  CheckQuarterResolution(window, renderers[2], false, "hemisphere, parallel");
  CheckQuarterResolution(window, renderers[0], true, "horizon, perspective");
  CheckQuarterResolution(window, renderers[2], true, "horizon, parallel");

  // the image: the default pass on a close-up at 1.25 times the threshold
  vtkRenderer* renderer = renderers[1];
  window->SetSize(Width, Height);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  renderer->SetPass(ssao);
  window->Render();
  renderer->GetActiveCamera()->Zoom(
    1.25 * 4.0 * SSAO_AO_PIXELS_PER_RADIUS / ssao->GetProjectedRadius());
  window->Render();
  Check(ssao->GetAOScale() == 4, "the image's close-up is at quarter resolution");
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
