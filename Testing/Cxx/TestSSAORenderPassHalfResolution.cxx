// HalfResolution: the occlusion computed for one pixel of each 2x2 block and upsampled by
// joint-bilateral weights. Read back as floats, for both estimators and both projections, on
// the gyroid scene at an odd viewport size (301x201: the last AO column and row cover one
// pixel):
// - every pixel finite and in [0, 1]; coverage exactly that of full resolution (the AO never
//   paints the background, nor leaves a foreground pixel unwritten);
// - accuracy against the estimator's own noise-free AO at full resolution (the mean of 64
//   still frames without denoiser, see TestSSAORenderPassDenoise), with a quarter of the
//   samples: closer to it than the full-resolution box filter (the earlier default), inside
//   and near silhouettes (3-pixel band; the box mixes the AO of both sides, as would an
//   upsampling blind to depth, over a wider footprint). Measured, not asserted: it is not as
//   close as the full-resolution bilateral filter (1.5-1.7 times its error inside: the detail
//   below two pixels that one shading point per 2x2 pixels cannot hold), and with 16 kernel
//   samples about as close as the undenoised full-resolution image.
// - graphics resources: turning it on adds exactly the denoised half-resolution target and
//   its framebuffer; progressive refinement restarts and converges as at full resolution.
// Image test: hemisphere kernel (left) and horizon method (right) at half resolution,
// perspective (top) and parallel projection (bottom), AO-only output.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using SSAOTest::Check;

bool SameCoverage(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      if (SSAOTest::IsMagentaBackground(a.At(x, y)) != SSAOTest::IsMagentaBackground(b.At(x, y)))
      {
        std::printf("  coverage differs at pixel (%d, %d)\n", x, y);
        return false;
      }
    }
  }
  return true;
}

void CheckHalfResolution(
  vtkRenderWindow* window, vtkRenderer* renderer, bool horizon, const std::string& name)
{
  window->SetSize(301, 201);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  if (horizon)
  {
    ssao->SetMethodToHorizon();
  }
  std::printf("%s:\n", name.c_str());

  // the estimator's noise-free AO at full resolution
  const SSAOTest::FloatImage limit = SSAOTest::RenderNoiseFreeAO(window, renderer, ssao);
  window->Render(); // depth of the same view for the band
  const std::vector<bool> band = SSAOTest::SilhouetteBand(window, renderer);

  ssao->BlurOff();
  const SSAOTest::FloatImage raw = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->BlurOn();
  ssao->SetDenoiserToBox();
  const SSAOTest::FloatImage box = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetDenoiserToBilateral();
  const SSAOTest::FloatImage full = SSAOTest::RenderFloat(window, renderer, ssao);
  const int resources = ssao->GetGraphicsResourceCreationCount();
  ssao->HalfResolutionOn();
  const SSAOTest::FloatImage half = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetGraphicsResourceCreationCount() == resources + 2,
    "half resolution adds one target and one framebuffer");
  Check(SSAOTest::AllFiniteInUnitRange(half), "half-resolution AO finite and in [0, 1]");
  Check(SameCoverage(full, half), "half resolution covers exactly the full-resolution pixels");

  const SSAOTest::BandErrors rawErrors = SSAOTest::MeasureBandErrors(raw, limit, band);
  const SSAOTest::BandErrors boxErrors = SSAOTest::MeasureBandErrors(box, limit, band);
  const SSAOTest::BandErrors fullErrors = SSAOTest::MeasureBandErrors(full, limit, band);
  const SSAOTest::BandErrors halfErrors = SSAOTest::MeasureBandErrors(half, limit, band);
  std::printf("  RMSE to the noise-free full-resolution AO, band / interior: no denoiser %.4f / "
              "%.4f, box %.4f / %.4f, bilateral %.4f / %.4f, half resolution %.4f / %.4f "
              "(%.2f times the bilateral's inside)\n",
    rawErrors.Band, rawErrors.Interior, boxErrors.Band, boxErrors.Interior, fullErrors.Band,
    fullErrors.Interior, halfErrors.Band, halfErrors.Interior,
    halfErrors.Interior / fullErrors.Interior);
  Check(halfErrors.Interior < boxErrors.Interior,
    "inside, closer than the full-resolution box filter");
  Check(halfErrors.Band < boxErrors.Band,
    "near silhouettes, less bleeding than the full-resolution box filter");

  // refinement at half resolution: restarts on the switch, converges in RefinementFrames
  // renders (each RenderFloat is one render with the pass)
  ssao->ProgressiveRefinementOn();
  ssao->SetRefinementFrames(8);
  SSAOTest::RenderFloat(window, renderer, ssao);
  SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetRefinementFrame() == 2, "a still view refines at half resolution");
  ssao->HalfResolutionOff();
  SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetRefinementFrame() == 1, "switching the resolution restarts the refinement");
  ssao->HalfResolutionOn();
  SSAOTest::FloatImage converged;
  int renders = 0;
  while (!ssao->GetConverged() && renders < 100)
  {
    converged = SSAOTest::RenderFloat(window, renderer, ssao);
    ++renders;
  }
  Check(renders == 8, "half-resolution refinement converges in RefinementFrames renders");
  Check(SSAOTest::AllFiniteInUnitRange(converged) && SameCoverage(full, converged),
    "converged half-resolution AO finite, in [0, 1], same coverage");
  ssao->ReleaseGraphicsResources(window);
  window->RemoveRenderer(renderer);
}
}

int TestSSAORenderPassHalfResolution(int argc, char* argv[])
{
  const SSAOTest::GyroidTiles renderers = SSAOTest::MakeGyroidTiles();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  CheckHalfResolution(window, renderers[0], false, "hemisphere, perspective");
  CheckHalfResolution(window, renderers[2], false, "hemisphere, parallel");
  CheckHalfResolution(window, renderers[0], true, "horizon, perspective");
  CheckHalfResolution(window, renderers[2], true, "horizon, parallel");

  vtkNew<vtkSSAORenderPass> passes[4];
  for (auto& pass : passes)
  {
    pass->HalfResolutionOn();
  }
  passes[1]->SetMethodToHorizon();
  passes[3]->SetMethodToHorizon();
  SSAOTest::ShowTiles(window, renderers, { passes[0], passes[1], passes[2], passes[3] });
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
