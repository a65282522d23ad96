// SPDX-License-Identifier: BSD-3-Clause
// Image test of the AO-only output mode on the gyroid scene, plus read-back checks: every
// pixel of the exact float output is finite and in [0, 1], every foreground pixel is gray
// (R = G = B) and background pixels keep the background colour.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int TestSSAORenderPassAOOnly(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  const double bg[3] = { 1.0, 0.0, 1.0 }; // magenta: never a gray level
  renderer->SetBackground(bg[0], bg[1], bg[2]);
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);

  const SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, renderer, ssao);
  if (!SSAOTest::AllFiniteInUnitRange(image))
  {
    return EXIT_FAILURE;
  }
  long foreground = 0;
  long background = 0;
  long darker = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      if (SSAOTest::IsMagentaBackground(p))
      {
        ++background;
        continue;
      }
      if (p[0] != p[1] || p[1] != p[2])
      {
        std::printf(
          "pixel (%d, %d) = (%g, %g, %g) is neither gray nor background\n", x, y, p[0], p[1], p[2]);
        return EXIT_FAILURE;
      }
      ++foreground;
      darker += p[0] < 0.9f ? 1 : 0;
    }
  }
  std::printf("foreground %ld, background %ld, foreground darker than 0.9: %ld\n", foreground,
    background, darker);
  // the gyroid's tunnels must be visibly occluded somewhere, and both regions must exist
  if (foreground < 10000 || background < 10000 || darker < 500)
  {
    std::printf("unexpected coverage or no occlusion\n");
    return EXIT_FAILURE;
  }

  renderer->SetPass(ssao);
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
