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
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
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

// Pixels within 3 pixels of a depth discontinuity, from the window's depth buffer.
std::vector<bool> SilhouetteBand(vtkRenderWindow* window, vtkRenderer* renderer, int w, int h)
{
  vtkNew<vtkFloatArray> zbuffer;
  window->GetZbufferData(0, 0, w - 1, h - 1, zbuffer);
  double range[2];
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->GetClippingRange(range);
  const bool parallel = camera->GetParallelProjection() != 0;
  std::vector<double> depth(static_cast<size_t>(w) * h);
  std::vector<bool> background(depth.size());
  for (size_t i = 0; i < depth.size(); ++i)
  {
    const double d = zbuffer->GetValue(static_cast<vtkIdType>(i));
    background[i] = d >= 1.0;
    depth[i] = parallel ? range[0] + d * (range[1] - range[0])
                        : range[0] * range[1] / (range[1] - d * (range[1] - range[0]));
  }
  std::vector<bool> edge(depth.size(), false);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (background[i])
      {
        continue;
      }
      for (const auto& o : { std::make_pair(1, 0), std::make_pair(-1, 0), std::make_pair(0, 1),
             std::make_pair(0, -1) })
      {
        const int nx = x + o.first;
        const int ny = y + o.second;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h)
        {
          continue;
        }
        const size_t j = static_cast<size_t>(ny) * w + nx;
        edge[i] = edge[i] || background[j] || std::fabs(depth[j] - depth[i]) > 0.05 * depth[i];
      }
    }
  }
  std::vector<bool> band(depth.size(), false);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      bool near = false;
      for (int dy = -3; dy <= 3 && !near; ++dy)
      {
        for (int dx = -3; dx <= 3 && !near; ++dx)
        {
          const int nx = x + dx;
          const int ny = y + dy;
          near = nx >= 0 && ny >= 0 && nx < w && ny < h && edge[static_cast<size_t>(ny) * w + nx];
        }
      }
      band[static_cast<size_t>(y) * w + x] = near;
    }
  }
  return band;
}

struct Errors
{
  double Band = 0.0;
  double Interior = 0.0;
};

Errors Measure(const SSAOTest::FloatImage& image, const SSAOTest::FloatImage& limit,
  const std::vector<bool>& band)
{
  double sums[2] = { 0.0, 0.0 };
  long counts[2] = { 0, 0 };
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      const float* q = limit.At(x, y);
      if (SSAOTest::IsMagentaBackground(p) || SSAOTest::IsMagentaBackground(q))
      {
        continue;
      }
      const int k = band[static_cast<size_t>(y) * image.Width + x] ? 0 : 1;
      const double d = p[0] - q[0];
      sums[k] += d * d;
      ++counts[k];
    }
  }
  Errors e;
  e.Band = counts[0] ? std::sqrt(sums[0] / counts[0]) : 0.0;
  e.Interior = counts[1] ? std::sqrt(sums[1] / counts[1]) : 0.0;
  std::printf("  band pixels %ld, interior pixels %ld\n", counts[0], counts[1]);
  return e;
}

// (one window for the checks and the image: Xvfb on Debian 13 sometimes refuses a process's
// fourth window)
void CheckDenoisers(vtkRenderWindow* window, vtkRenderer* renderer, const char* name)
{
  window->SetSize(300, 200);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();

  ssao->BlurOff();
  const SSAOTest::FloatImage raw = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->BlurOn();
  ssao->SetDenoiserToBox();
  const SSAOTest::FloatImage box = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetDenoiserToBilateral();
  const SSAOTest::FloatImage bilateral = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(SSAOTest::AllFiniteInUnitRange(box) && SSAOTest::AllFiniteInUnitRange(bilateral),
    "denoised AO finite and in [0, 1]");

  ssao->BlurOff();
  ssao->ProgressiveRefinementOn();
  ssao->SetRefinementFrames(64);
  SSAOTest::FloatImage limit;
  while (!ssao->GetConverged())
  {
    limit = SSAOTest::RenderFloat(window, renderer, ssao);
  }
  window->Render(); // depth of the same view for the band
  const std::vector<bool> band = SilhouetteBand(window, renderer, 300, 200);

  const Errors none = Measure(raw, limit, band);
  const Errors boxErrors = Measure(box, limit, band);
  const Errors bilateralErrors = Measure(bilateral, limit, band);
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
  vtkNew<vtkRenderer> renderers[4];
  vtkNew<vtkSSAORenderPass> passes[4];
  for (int i = 0; i < 4; ++i)
  {
    renderers[i]->SetBackground(1.0, 0.0, 1.0);
    SSAOScenes::AddGyroidScene(renderers[i]);
    if (i >= 2)
    {
      renderers[i]->GetActiveCamera()->ParallelProjectionOn();
      renderers[i]->ResetCamera();
    }
  }
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  CheckDenoisers(window, renderers[0], "perspective");
  CheckDenoisers(window, renderers[2], "parallel");

  window->SetSize(600, 400);
  for (int i = 0; i < 4; ++i)
  {
    const double x = 0.5 * (i % 2);
    const double y = i < 2 ? 0.5 : 0.0;
    renderers[i]->SetViewport(x, y, x + 0.5, y + 0.5);
    passes[i]->SetOutputModeToAmbientOcclusion();
    if (i % 2 == 0)
    {
      passes[i]->SetDenoiserToBox();
    }
    renderers[i]->SetPass(passes[i]);
    window->AddRenderer(renderers[i]);
  }
  window->Render();
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
