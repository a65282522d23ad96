// SPDX-License-Identifier: BSD-3-Clause
// Image test of the horizon method (GTAO) in AO-only mode on the gyroid scene: perspective
// (left) and parallel projection (right), each renderer with its own pass, default preset
// (3 slices x 4 steps). Read-back checks on the exact float output of each: every pixel
// finite and in [0, 1], foreground gray, background the background colour, occlusion
// present in the tunnels, and the ground plane unoccluded (>= 0.99) where nothing lies within
// the radius (1.8): at (4.5, -4.5), 2.1 from the gyroid's bounding box.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
using SSAOTest::Check;

// The read-back checks of one projection.
// (one window for all the checks and the image: Xvfb on Debian 13 sometimes refuses a
// process's fourth window)
void CheckProjection(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao, const char* name)
{
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  const SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, renderer, ssao);
  const double open[3] = { 4.5, -4.5, -0.01 };
  double pixel[2];
  SSAOTest::WorldToPixel(renderer, open, pixel);
  window->RemoveRenderer(renderer);
  const std::string projection = name;
  Check(SSAOTest::AllFiniteInUnitRange(image), projection + ": every pixel finite and in [0, 1]");
  long foreground = 0;
  long darker = 0;
  bool gray = true;
  for (int y = 0; y < image.Height && gray; ++y)
  {
    for (int x = 0; x < image.Width && gray; ++x)
    {
      const float* p = image.At(x, y);
      if (SSAOTest::IsMagentaBackground(p))
      {
        continue;
      }
      if (p[0] != p[1] || p[1] != p[2])
      {
        std::printf("%s: pixel (%d, %d) is neither gray nor background\n", name, x, y);
        gray = false;
      }
      ++foreground;
      darker += p[0] < 0.8f ? 1 : 0;
    }
  }
  Check(gray, projection + ": every pixel gray or the background colour");
  const int px = static_cast<int>(pixel[0]);
  const int py = static_cast<int>(pixel[1]);
  float openMin = 0.f;
  if (px >= 2 && py >= 2 && px < image.Width - 2 && py < image.Height - 2)
  {
    openMin = 1.f;
    for (int j = -2; j <= 2; ++j)
    {
      for (int i = -2; i <= 2; ++i)
      {
        openMin = std::min(openMin, image.At(px + i, py + j)[0]);
      }
    }
  }
  std::printf("%s: foreground %ld, darker than 0.8: %ld, open plane at pixel (%d, %d): %.4f\n",
    name, foreground, darker, px, py, openMin);
  Check(foreground > 10000 && darker > 500,
    projection + ": more than 10000 foreground pixels, more than 500 darker than 0.8");
  Check(openMin >= 0.99f, projection + ": the open plane unoccluded (>= 0.99)");
}
}

int TestSSAORenderPassHorizon(int argc, char* argv[])
{
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  vtkNew<vtkSSAOTestingRenderPass> leftPass;
  vtkNew<vtkSSAOTestingRenderPass> rightPass;
  for (vtkRenderer* ren : { left.Get(), right.Get() })
  {
    ren->SetBackground(1.0, 0.0, 1.0);
    SSAOScenes::AddGyroidScene(ren);
  }
  right->GetActiveCamera()->ParallelProjectionOn();
  right->ResetCamera();
  for (vtkSSAOTestingRenderPass* pass : { leftPass.Get(), rightPass.Get() })
  {
    pass->SetMethodToHorizon();
    pass->SetOutputModeToAmbientOcclusion();
  }
  vtkNew<vtkRenderWindow> window;
  CheckProjection(window, left, leftPass, "perspective");
  CheckProjection(window, right, rightPass, "parallel");

  // thickness heuristic: a uniform (no build), and it only ever removes occlusion (with
  // c = 1 a horizon keeps only the last sample, never more than the maximum)
  {
    window->SetSize(300, 300);
    window->AddRenderer(left);
    const SSAOTest::FloatImage thick = SSAOTest::RenderFloat(window, left, leftPass);
    const int builds = leftPass->GetShaderBuildCount();
    leftPass->SetThinOccluderCompensation(1.0);
    const SSAOTest::FloatImage thin = SSAOTest::RenderFloat(window, left, leftPass);
    leftPass->SetThinOccluderCompensation(0.0);
    window->RemoveRenderer(left);
    double sumThick = 0.0;
    double sumThin = 0.0;
    long darker = 0;
    long foreground = 0;
    for (size_t i = 0; i < thick.RGBA.size(); i += 4)
    {
      if (!SSAOTest::IsMagentaBackground(&thick.RGBA[i]))
      {
        ++foreground;
        sumThick += thick.RGBA[i];
        sumThin += thin.RGBA[i];
        darker += thin.RGBA[i] < thick.RGBA[i] - 1e-3f ? 1 : 0;
      }
    }
    std::printf("thin occluder compensation 0 / 1: mean AO %.4f / %.4f, pixels darker with 1: "
                "%ld, shader builds %d\n",
      sumThick / std::max(1L, foreground), sumThin / std::max(1L, foreground), darker,
      leftPass->GetShaderBuildCount() - builds);
    Check(leftPass->GetShaderBuildCount() == builds,
      "thin occluder compensation: a uniform, no shader build");
    Check(sumThin > sumThick + 1.0 && darker == 0,
      "thin occluder compensation 1: brighter, no pixel darker than with 0");
  }

  const int result =
    SSAOTest::CompareSideBySide(argc, argv, window, left, leftPass, right, rightPass);
  return SSAOTest::Finish(result);
}
