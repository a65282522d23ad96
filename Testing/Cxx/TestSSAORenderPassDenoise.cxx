// SPDX-License-Identifier: BSD-3-Clause
// Denoisers: how much AO bleeds across silhouettes and how much noise is left, read back as
// floats; and an image test of both denoisers, perspective (top) and parallel projection
// (bottom), box filter (left) and cross-bilateral filter (right), AO-only output, gyroid
// scene.
//
// The reference is the estimator's own noise-free value: the mean over 64 still frames of
// progressive refinement without denoiser (each frame has new rotations). A denoiser should
// reach it; where it differs near a depth discontinuity it has mixed in the AO of the other
// side. Band: foreground pixels within 3 pixels of a depth discontinuity (a 4-neighbour
// whose view depth differs by more than 5 %, or background). The bilateral filter must be
// closer to it than the box filter and than no filter, in the band and inside. (The box
// filter is not always closer than no filter: with 16 samples the single frame's noise is
// small, and the box also blurs the AO's own detail.)
#include "SSAOScenes.h"
#include "vtkSSAODenoiseFixtures.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
using SSAOTest::Check;

// (one window for the checks and the image: Xvfb on Debian 13 sometimes refuses a process's
// fourth window)
void CheckDenoisers(vtkRenderWindow* window, vtkRenderer* renderer, const char* name)
{
  window->SetSize(300, 200);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();

  const SSAOTest::DenoiserImages images = SSAOTest::RenderDenoisers(window, renderer, ssao);
  const SSAOTest::FloatImage& raw = images.Raw;
  const SSAOTest::FloatImage& box = images.Box;
  const SSAOTest::FloatImage& bilateral = images.Bilateral;
  Check(SSAOTest::AllFiniteInUnitRange(box) && SSAOTest::AllFiniteInUnitRange(bilateral),
    "denoised AO finite and in [0, 1]");

  const SSAOTest::FloatImage limit = SSAOTest::RenderNoiseFreeAO(window, renderer, ssao);
  window->Render(); // depth of the same view for the band
  const std::vector<bool> band = SSAOTest::SilhouetteBand(window, renderer);

  const SSAOTest::BandErrors none = SSAOTest::MeasureBandErrors(raw, limit, band);
  const SSAOTest::BandErrors boxErrors = SSAOTest::MeasureBandErrors(box, limit, band);
  const SSAOTest::BandErrors bilateralErrors = SSAOTest::MeasureBandErrors(bilateral, limit, band);
  std::printf("%s: RMSE to the noise-free AO, band / interior: no denoiser %.4f / %.4f, box "
              "%.4f / %.4f, bilateral %.4f / %.4f\n",
    name, none.Band, none.Interior, boxErrors.Band, boxErrors.Interior, bilateralErrors.Band,
    bilateralErrors.Interior);
  Check(bilateralErrors.Band < boxErrors.Band, "the bilateral filter bleeds less at silhouettes");
  Check(bilateralErrors.Band < none.Band && bilateralErrors.Interior < none.Interior,
    "the bilateral filter is closer to the noise-free AO than no filter, near silhouettes and "
    "inside");
  Check(bilateralErrors.Interior < boxErrors.Interior,
    "inside too, the bilateral filter is closer to it than the box filter (which also blurs "
    "the AO's own detail)");
  window->RemoveRenderer(renderer);
}
}

int TestSSAORenderPassDenoise(int argc, char* argv[])
{
  const SSAOTest::GyroidTiles renderers = SSAOTest::MakeGyroidTiles();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  CheckDenoisers(window, renderers[0], "perspective");
  CheckDenoisers(window, renderers[2], "parallel");

  vtkNew<vtkSSAOTestingRenderPass> passes[4];
  passes[0]->SetDenoiserToBox();
  passes[2]->SetDenoiserToBox();
  SSAOTest::ShowTiles(window, renderers, { passes[0], passes[1], passes[2], passes[3] });
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
