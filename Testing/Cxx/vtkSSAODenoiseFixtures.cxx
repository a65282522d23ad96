// SPDX-License-Identifier: BSD-3-Clause
// The denoiser tests' fixtures declared in vtkSSAODenoiseFixtures.h: noise-free AO by
// progressive refinement, one frame per denoiser, the silhouette band from the depth buffer,
// band and interior errors, and the gyroid tiles.
#include "vtkSSAODenoiseFixtures.h"

#include "SSAOScenes.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace SSAOTest
{
//------------------------------------------------------------------------------
std::vector<bool> SilhouetteBand(vtkRenderWindow* window, vtkRenderer* renderer)
{
  const int w = window->GetSize()[0];
  const int h = window->GetSize()[1];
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

BandErrors MeasureBandErrors(
  const FloatImage& image, const FloatImage& limit, const std::vector<bool>& band)
{
  double sums[2] = { 0.0, 0.0 };
  long counts[2] = { 0, 0 };
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      const float* q = limit.At(x, y);
      if (IsMagentaBackground(p) || IsMagentaBackground(q))
      {
        continue;
      }
      const int k = band[static_cast<size_t>(y) * image.Width + x] ? 0 : 1;
      const double d = p[0] - q[0];
      sums[k] += d * d;
      ++counts[k];
    }
  }
  BandErrors e;
  e.Band = counts[0] ? std::sqrt(sums[0] / counts[0]) : 0.0;
  e.Interior = counts[1] ? std::sqrt(sums[1] / counts[1]) : 0.0;
  std::printf("  band pixels %ld, interior pixels %ld\n", counts[0], counts[1]);
  return e;
}

//------------------------------------------------------------------------------
GyroidTiles MakeGyroidTiles()
{
  GyroidTiles tiles;
  for (int i = 0; i < 4; ++i)
  {
    tiles[i] = vtkSmartPointer<vtkRenderer>::New();
    tiles[i]->SetBackground(1.0, 0.0, 1.0);
    SSAOScenes::AddGyroidScene(tiles[i]);
    if (i >= 2)
    {
      tiles[i]->GetActiveCamera()->ParallelProjectionOn();
      tiles[i]->ResetCamera();
    }
  }
  return tiles;
}

void ShowTiles(vtkRenderWindow* window, const GyroidTiles& tiles,
  const std::array<vtkSSAOTestingRenderPass*, 4>& passes)
{
  window->SetSize(600, 400);
  for (int i = 0; i < 4; ++i)
  {
    const double x = 0.5 * (i % 2);
    const double y = i < 2 ? 0.5 : 0.0;
    tiles[i]->SetViewport(x, y, x + 0.5, y + 0.5);
    passes[i]->SetOutputModeToAmbientOcclusion();
    tiles[i]->SetPass(passes[i]);
    window->AddRenderer(tiles[i]);
  }
  window->Render();
}

//------------------------------------------------------------------------------
FloatImage RenderNoiseFreeAO(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao)
{
  const bool blur = ssao->GetBlur();
  const bool refinement = ssao->GetProgressiveRefinement();
  const int frames = ssao->GetRefinementFrames();
  const int method = ssao->GetRefinementMethod();
  ssao->BlurOff();
  ssao->ProgressiveRefinementOn();
  ssao->SetRefinementMethodToEstimator(); // the estimator's own expectation
  ssao->SetRefinementFrames(64);
  ssao->ResetRefinement();
  FloatImage limit;
  while (!ssao->GetConverged())
  {
    limit = RenderFloat(window, renderer, ssao);
  }
  ssao->SetBlur(blur);
  ssao->SetProgressiveRefinement(refinement);
  ssao->SetRefinementFrames(frames);
  ssao->SetRefinementMethod(method);
  return limit;
}

//------------------------------------------------------------------------------
DenoiserImages RenderDenoisers(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao)
{
  DenoiserImages images;
  ssao->BlurOff();
  images.Raw = RenderFloat(window, renderer, ssao);
  ssao->BlurOn();
  ssao->SetDenoiserToBox();
  images.Box = RenderFloat(window, renderer, ssao);
  ssao->SetDenoiserToBilateral();
  images.Bilateral = RenderFloat(window, renderer, ssao);
  return images;
}
}
