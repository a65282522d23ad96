// SPDX-License-Identifier: BSD-3-Clause
// Image test: four renderers in the four quadrants of one window (viewport offsets), each with
// its own pass and settings: composite, AO-only, parallel projection, blur off. Read-back
// check: the lower-left renderer's tile equals, pixel for pixel, the same scene rendered alone
// in a window of the tile's size (the viewport offset changes nothing).
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>

int TestSSAORenderPassViewports(int argc, char* argv[])
{
  const int width = 480;
  const int height = 360;
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  const double viewports[4][4] = { { 0.0, 0.0, 0.5, 0.5 }, { 0.5, 0.0, 1.0, 0.5 },
    { 0.0, 0.5, 0.5, 1.0 }, { 0.5, 0.5, 1.0, 1.0 } };
  vtkNew<vtkSSAORenderPass> passes[4];
  vtkNew<vtkRenderer> renderers[4];
  for (int i = 0; i < 4; ++i)
  {
    vtkRenderer* ren = renderers[i];
    ren->SetViewport(viewports[i][0], viewports[i][1], viewports[i][2], viewports[i][3]);
    ren->SetBackground(0.2 + 0.1 * i, 0.3, 0.4);
    if (i % 2 == 0)
    {
      SSAOScenes::AddSpheresOnPlane(ren);
    }
    else
    {
      SSAOScenes::AddGyroidScene(ren);
    }
    ren->SetPass(passes[i]);
    window->AddRenderer(ren);
  }
  passes[1]->SetOutputModeToAmbientOcclusion();
  renderers[2]->GetActiveCamera()->ParallelProjectionOn();
  renderers[2]->ResetCamera();
  passes[3]->BlurOff();
  window->Render();
  const SSAOTest::FloatImage all = SSAOTest::GrabWindow(window);

  // the lower-left renderer alone, in a window of its tile's size
  vtkNew<vtkRenderWindow> single;
  single->SetSize(width / 2, height / 2);
  vtkNew<vtkRenderer> alone;
  alone->SetBackground(0.2, 0.3, 0.4);
  SSAOScenes::AddSpheresOnPlane(alone);
  vtkNew<vtkSSAORenderPass> pass;
  alone->SetPass(pass);
  single->AddRenderer(alone);
  single->Render();
  const SSAOTest::FloatImage tile = SSAOTest::GrabWindow(single);

  long differing = 0;
  for (int y = 0; y < tile.Height; ++y)
  {
    for (int x = 0; x < tile.Width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        differing += all.At(x, y)[c] != tile.At(x, y)[c] ? 1 : 0;
      }
    }
  }
  std::printf(
    "lower-left tile vs the same renderer alone: %ld differing channel values\n", differing);
  if (differing != 0)
  {
    return EXIT_FAILURE;
  }
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
