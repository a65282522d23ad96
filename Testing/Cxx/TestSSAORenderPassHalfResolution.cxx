// SPDX-License-Identifier: BSD-3-Clause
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
// - thin features in an occluded corner (one-pixel lines without normals, pins one to two
//   pixels wide): their mean AO within 0.1 of full resolution's, no pixel brighter than the
//   full-resolution AO within the upsampling's reach (see CheckThinFeatures).
// Image test: hemisphere kernel (left) and horizon method (right) at half resolution,
// perspective (top) and parallel projection (bottom), AO-only output.
#include "SSAOScenes.h"
#include "vtkSSAODenoiseFixtures.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCylinderSource.h"
#include "vtkFloatArray.h"
#include "vtkLineSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using SSAOTest::Check;
using SSAOTest::SameCoverage;

void CheckHalfResolution(
  vtkRenderWindow* window, vtkRenderer* renderer, bool horizon, const std::string& name)
{
  window->SetSize(301, 201);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  ssao->SetMethod(
    horizon ? vtkSSAOTestingRenderPass::Horizon : vtkSSAOTestingRenderPass::Hemisphere);
  ssao->HalfResolutionOff(); // full resolution first, the reference for half resolution
  // 3 x 4 samples (of 16 for the hemisphere): rotation noise the denoisers must remove
  // dominates the raw AO, as the comparisons below with the full-resolution box filter
  // assume (at the default 2 x 16 the box filter's interior error is already at the level of
  // half resolution's lost detail: 0.052 against 0.053 in parallel projection)
  ssao->SetHorizonSlices(3);
  ssao->SetHorizonSteps(4);
  std::printf("%s:\n", name.c_str());

  // the estimator's noise-free AO at full resolution
  const SSAOTest::FloatImage limit = SSAOTest::RenderNoiseFreeAO(window, renderer, ssao);
  window->Render(); // depth of the same view for the band
  const std::vector<bool> band = SSAOTest::SilhouetteBand(window, renderer);

  const SSAOTest::DenoiserImages images = SSAOTest::RenderDenoisers(window, renderer, ssao);
  const SSAOTest::FloatImage& raw = images.Raw;
  const SSAOTest::FloatImage& box = images.Box;
  const SSAOTest::FloatImage& full = images.Bilateral;
  const int resources = ssao->GetGraphicsResourceCreationCount();
  ssao->HalfResolutionOn();
  const SSAOTest::FloatImage half = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetGraphicsResourceCreationCount() == resources + 4,
    "half resolution adds two targets and two framebuffers (denoised, upsampled)");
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
  Check(
    halfErrors.Interior < boxErrors.Interior, "inside, closer than the full-resolution box filter");
  Check(halfErrors.Band < boxErrors.Band,
    "near silhouettes, less bleeding than the full-resolution box filter");

  // refinement at half resolution: restarts on the switch, converges in RefinementFrames
  // renders (each RenderFloat is one render with the pass)
  ssao->ProgressiveRefinementOn();
  ssao->SetRefinementMethodToEstimator();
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

// Thin features in the occluded corner of a floor and a wall, at half resolution, against full
// resolution: one-pixel lines lying on the floor (unlit: normals from depth, the floor's, so
// the upsampling blends them with the floor), and pins one to two pixels wide standing on it
// (their own normals: no lattice point of the floor or wall agrees with them, and where none of
// a pixel's lattice points is on the pin it takes the value of the one closest to its tangent
// plane). Each feature's mean AO must stay within 0.1 of the full-resolution value (not read as
// unoccluded).
void CheckThinFeatures(vtkRenderWindow* window, bool pins)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  SSAOScenes::AddCorner(renderer, 4.0);
  std::vector<vtkSmartPointer<vtkActor>> features;
  auto addFeature = [&](vtkAlgorithmOutput* port)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(port);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(1);
    actor->SetVisibility(false);
    renderer->AddActor(actor);
    features.emplace_back(actor);
  };
  for (int i = 0; i < 6; ++i)
  {
    if (!pins)
    {
      // along the wall, within 0.4 R of it, slightly slanted (every sub-pixel position)
      vtkNew<vtkLineSource> line;
      const double x = 0.05 + 0.06 * i;
      line->SetPoint1(x, -1.5, 0.01);
      line->SetPoint2(x + 0.03, 1.5, 0.01);
      addFeature(line->GetOutputPort());
      continue;
    }
    for (int j = 0; j < 8; ++j)
    {
      // 0.012 (0.8 pixel) to 0.022 wide, 0.3 R high, within 0.4 R of the wall; the
      // source's axis is y, turned upright
      vtkNew<vtkCylinderSource> pin;
      pin->SetRadius(0.006 + 0.001 * i);
      pin->SetHeight(0.3);
      pin->SetResolution(12);
      vtkNew<vtkTransform> place;
      place->Translate(0.06 + 0.06 * i, -1.2 + 0.3 * j + 0.04 * i, 0.15);
      place->RotateX(90.0);
      vtkNew<vtkTransformFilter> placed;
      placed->SetInputConnection(pin->GetOutputPort());
      placed->SetTransform(place);
      addFeature(placed->GetOutputPort());
    }
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(1.0, 0.0, 0.4);
  camera->SetPosition(6.0, -0.8, 3.5);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(40);
  renderer->ResetCameraClippingRange();
  window->SetSize(301, 201);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  ssao->SetRadius(1.0);

  // the features' pixels: where the depth changes when they are shown
  auto depth = [&]()
  {
    window->Render();
    vtkNew<vtkFloatArray> z;
    window->GetZbufferData(0, 0, 300, 200, z);
    return std::vector<float>(z->GetPointer(0), z->GetPointer(0) + 301 * 201);
  };
  const std::vector<float> cornerDepth = depth();
  for (vtkActor* feature : features)
  {
    feature->SetVisibility(true);
  }
  const std::vector<float> featureDepth = depth();

  ssao->HalfResolutionOff();
  const SSAOTest::FloatImage full = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->HalfResolutionOn();
  const SSAOTest::FloatImage half = SSAOTest::RenderFloat(window, renderer, ssao);
  double sums[2] = { 0.0, 0.0 };
  long count = 0;
  long brighter = 0;
  for (int y = 0; y < 201; ++y)
  {
    for (int x = 0; x < 301; ++x)
    {
      const size_t i = static_cast<size_t>(y) * 301 + x;
      if (featureDepth[i] < cornerDepth[i] && !SSAOTest::IsMagentaBackground(full.At(x, y)))
      {
        sums[0] += full.At(x, y)[0];
        sums[1] += half.At(x, y)[0];
        ++count;
        // the upsampling takes values of shading points within 5 pixels (its fallback ring):
        // none brighter than the full-resolution AO there, up to the estimates' noise, which
        // on a feature too thin for the denoiser to average is the raw estimate's: two of its
        // 16 kernel samples (0.125)
        float around = 0.f;
        for (int dy = -5; dy <= 5; ++dy)
        {
          for (int dx = -5; dx <= 5; ++dx)
          {
            const int nx = std::min(std::max(x + dx, 0), 300);
            const int ny = std::min(std::max(y + dy, 0), 200);
            const float* q = full.At(nx, ny);
            around = SSAOTest::IsMagentaBackground(q) ? around : std::max(around, q[0]);
          }
        }
        brighter += half.At(x, y)[0] > around + 0.125f ? 1 : 0;
      }
    }
  }
  std::printf("  pixels brighter than the full-resolution AO within 5 pixels: %ld\n", brighter);
  const double meanFull = count ? sums[0] / count : 0.0;
  const double meanHalf = count ? sums[1] / count : 0.0;
  const std::string name = pins ? "thin pins" : "one-pixel lines";
  std::printf("%s: %ld pixels, mean AO full resolution %.4f, half %.4f\n", name.c_str(), count,
    meanFull, meanHalf);
  Check(count > 300, name + " cover pixels");
  Check(SSAOTest::AllFiniteInUnitRange(half), name + ": half-resolution AO finite, in [0, 1]");
  Check(meanFull < 0.9 && std::fabs(meanHalf - meanFull) <= 0.1,
    name + " keep their occlusion at half resolution, on average");
  Check(brighter == 0, name + ": no pixel brighter than the occlusion around it");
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
  CheckThinFeatures(window, false);
  CheckThinFeatures(window, true);

  vtkNew<vtkSSAOTestingRenderPass> passes[4];
  for (auto& pass : passes)
  {
    pass->HalfResolutionOn();
  }
  // the hemisphere kernel on the left, the horizon method (the default) on the right
  passes[0]->SetMethodToHemisphere();
  passes[2]->SetMethodToHemisphere();
  SSAOTest::ShowTiles(window, renderers, { passes[0], passes[1], passes[2], passes[3] });
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
