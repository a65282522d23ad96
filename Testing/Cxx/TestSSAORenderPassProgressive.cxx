// SPDX-License-Identifier: BSD-3-Clause
// Progressive refinement: frame counting, convergence and what restarts it, read back as
// floats; and an image test of the converged AO (horizon method 2 x 3 without denoiser, so
// that only the accumulation removes the noise, AO-only output, gyroid scene), reached by an
// application's render loop (render until GetConverged()).
//
// Convergence is measured against the same estimator's limit: the running mean over 128
// still frames. The error of k frames against it must fall with k, and after 16 frames be at
// most 60 % of the single frame's (for independent frames it would be 1/sqrt(16) = 25 %),
// and the image's mean AO must stay where the first 16 frames put it.
// Error against the ray-traced ground truth is the accuracy benchmark's business
// (docs/accuracy).
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using SSAOTest::Check;

// Root mean square and mean of the gray level's difference a - b between two AO-only images,
// over the pixels that are foreground in both.
struct Difference
{
  double RMSE = 0.0;
  double Mean = 0.0;
};

Difference Compare(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  double sum = 0.0;
  double sum2 = 0.0;
  long n = 0;
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      const float* pa = a.At(x, y);
      const float* pb = b.At(x, y);
      if (SSAOTest::IsMagentaBackground(pa) || SSAOTest::IsMagentaBackground(pb))
      {
        continue;
      }
      const double d = pa[0] - pb[0];
      sum += d;
      sum2 += d * d;
      ++n;
    }
  }
  Difference result;
  if (n)
  {
    result.RMSE = std::sqrt(sum2 / n);
    result.Mean = sum / n;
  }
  return result;
}

double RMSE(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  return Compare(a, b).RMSE;
}

bool Identical(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  return a.Width == b.Width && a.Height == b.Height && a.RGBA == b.RGBA;
}

// Convergence of one configuration of the pass towards its own 128-frame limit.
void CheckConvergence(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao, const char* name)
{
  ssao->ProgressiveRefinementOn();
  ssao->SetRefinementFrames(16);
  ssao->ResetRefinement();
  SSAOTest::FloatImage frames[17];
  for (int k = 1; k <= 16; ++k)
  {
    frames[k] = SSAOTest::RenderFloat(window, renderer, ssao);
    if (ssao->GetRefinementFrame() != k)
    {
      std::printf("%s: frame %d reports %d\n", name, k, ssao->GetRefinementFrame());
      Check(false, "the refinement frame counts the still renders");
      return;
    }
  }
  Check(ssao->GetConverged(), "converged after RefinementFrames renders");
  const SSAOTest::FloatImage again = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetRefinementFrame() == 16 && Identical(again, frames[16]),
    "a converged view renders identically");

  ssao->SetRefinementFrames(128);
  Check(!ssao->GetConverged(), "raising RefinementFrames continues the refinement");
  SSAOTest::FloatImage limit;
  for (int k = 17; k <= 128; ++k)
  {
    limit = SSAOTest::RenderFloat(window, renderer, ssao);
  }
  Check(ssao->GetRefinementFrame() == 128 && ssao->GetConverged(), "128 frames accumulated");
  const double e1 = RMSE(frames[1], limit);
  const double e2 = RMSE(frames[2], limit);
  const double e4 = RMSE(frames[4], limit);
  const double e8 = RMSE(frames[8], limit);
  const double e16 = RMSE(frames[16], limit);
  std::printf("%s: RMSE to the 128-frame mean after 1, 2, 4, 8, 16 frames: %.4f %.4f %.4f %.4f "
              "%.4f (16/1 = %.2f)\n",
    name, e1, e2, e4, e8, e16, e16 / e1);
  Check(e1 > 0.01, "a single frame is noisy (otherwise the test measures nothing)");
  Check(e2 < e1 && e4 < e2 && e8 < e4 && e16 < e8, "the error falls with every doubling");
  Check(e16 <= 0.6 * e1, "16 frames: at most 60 % of the single frame's error");
  // Frames 17-128 have the same expectation as frames 1-16, so the image's mean must not move
  // (by 1e-4 here); a running mean kept in 16-bit floats drifted darker by 0.010-0.014.
  const double drift = Compare(limit, frames[16]).Mean;
  std::printf("%s: mean AO after 128 frames - after 16: %+.5f\n", name, drift);
  Check(std::fabs(drift) <= 1e-3, "the running mean does not drift with the frame count");
  Check(SSAOTest::AllFiniteInUnitRange(limit), "the converged AO is finite and in [0, 1]");
}
}

int TestSSAORenderPassProgressive(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  // the hemisphere kernel at full resolution first, the horizon method after it: the
  // accumulation's mechanics, with each estimator's own noise
  ssao->SetMethodToHemisphere();
  ssao->HalfResolutionOff();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->AddRenderer(renderer);

  // off by default: every frame is the first
  Check(!ssao->GetProgressiveRefinement() && ssao->GetRefinementFrames() == 256 &&
      ssao->GetRefinementMethod() == vtkSSAOTestingRenderPass::RayTracedRefinement,
    "ProgressiveRefinement defaults to off, RefinementFrames to 256, RefinementMethod to "
    "RayTracedRefinement");
  // this test: the refinement by the estimator's rotations (TestSSAORenderPassConverge: the
  // ray-traced one)
  ssao->SetRefinementMethodToEstimator();
  const SSAOTest::FloatImage first = SSAOTest::RenderFloat(window, renderer, ssao);
  const SSAOTest::FloatImage second = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetRefinementFrame() == 1 && !ssao->GetConverged() && Identical(first, second),
    "without refinement a still view renders frame 1 again, identically");
  Check(ssao->GetGraphicsResourceCreationCount() == 11, "no refinement target without refinement");

  // hemisphere kernel without denoiser: what the accumulation alone achieves
  ssao->BlurOff();
  CheckConvergence(window, renderer, ssao, "hemisphere 16, no denoiser");
  Check(ssao->GetGraphicsResourceCreationCount() == 13,
    "two refinement targets: the history and a 32-bit raw AO target (6 bytes/pixel more)");

  // horizon method, no denoiser: the accumulation alone removes the rotation noise
  ssao->SetMethodToHorizon();
  ssao->SetHorizonSlices(2);
  ssao->SetHorizonSteps(3);
  CheckConvergence(window, renderer, ssao, "horizon 2x3, no denoiser");

  // what restarts the accumulation, and what does not
  ssao->SetRefinementFrames(16);
  ssao->ResetRefinement();
  auto stillFrames = [&](int n)
  {
    for (int i = 0; i < n; ++i)
    {
      SSAOTest::RenderFloat(window, renderer, ssao);
    }
    return ssao->GetRefinementFrame();
  };
  Check(stillFrames(4) == 4, "4 still frames");
  ssao->SetIntensity(1.5);
  Check(stillFrames(1) == 5, "changing the intensity (applied after the mean) continues");
  ssao->SetIntensity(1.0);
  renderer->GetActiveCamera()->Azimuth(0.5);
  Check(stillFrames(1) == 1, "moving the camera restarts");
  Check(stillFrames(3) == 4, "and the new view refines");
  vtkActor* actor = renderer->GetActors()->GetLastActor();
  actor->GetProperty()->SetColor(0.2, 0.3, 0.4);
  Check(stillFrames(1) == 1, "modifying a prop restarts");
  stillFrames(3);
  actor->SetPosition(0.0, 0.0, 0.01);
  Check(stillFrames(1) == 1, "moving a prop restarts");
  stillFrames(3);
  ssao->SetRadius(ssao->GetEffectiveRadius() * 1.1);
  Check(stillFrames(1) == 1, "changing the radius restarts");
  stillFrames(3);
  window->SetSize(280, 300);
  Check(stillFrames(1) == 1, "resizing restarts");
  stillFrames(3);
  ssao->ReleaseGraphicsResources(window);
  Check(stillFrames(1) == 1, "releasing the graphics resources restarts");
  ssao->ProgressiveRefinementOff();
  Check(stillFrames(2) == 1, "turning refinement off: every frame is the first");

  // image test: the converged horizon 2x3 AO, no denoiser
  actor->SetPosition(0.0, 0.0, 0.0);
  window->SetSize(300, 300);
  ssao->AutomaticRadiusOn();
  ssao->ProgressiveRefinementOn();
  renderer->SetPass(ssao);
  int renders = 0;
  while (!ssao->GetConverged() && renders < 100)
  {
    window->Render();
    ++renders;
  }
  std::printf("render loop: converged after %d renders\n", renders);
  Check(ssao->GetConverged() && ssao->GetRefinementFrame() == 16 && renders <= 18,
    "an application's render loop converges in 16 frames (and one or two for the clipping "
    "range's first reset)");
  // a capture renders the view again: still converged, nothing restarts
  const SSAOTest::FloatImage captured = SSAOTest::GrabWindow(window);
  Check(ssao->GetRefinementFrame() == 16 && SSAOTest::GrabWindow(window).RGBA == captured.RGBA,
    "a window capture (vtkWindowToImageFilter) neither restarts nor changes the converged AO");
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
