// SPDX-License-Identifier: BSD-3-Clause
// Image test: the window is resized between renders (grow, shrink, change of aspect). The
// final frame must equal, pixel for pixel, a frame of a new pass in a new window of that size:
// the G-buffer follows the window and nothing of the earlier sizes survives.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>

int TestSSAORenderPassResize(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  renderer->SetPass(ssao);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  const int sizes[][2] = { { 200, 150 }, { 520, 260 }, { 160, 300 }, { 400, 300 } };
  for (const auto& size : sizes)
  {
    window->SetSize(size[0], size[1]);
    window->Render();
  }
  const SSAOTest::FloatImage resized = SSAOTest::GrabWindow(window);

  vtkNew<vtkRenderer> freshRenderer;
  freshRenderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddGyroidScene(freshRenderer);
  vtkNew<vtkSSAORenderPass> freshPass;
  freshRenderer->SetPass(freshPass);
  vtkNew<vtkRenderWindow> freshWindow;
  freshWindow->SetSize(400, 300);
  freshWindow->AddRenderer(freshRenderer);
  freshWindow->Render();
  const SSAOTest::FloatImage fresh = SSAOTest::GrabWindow(freshWindow);

  long differing = 0;
  for (size_t i = 0; i < resized.RGBA.size(); ++i)
  {
    differing += resized.RGBA[i] != fresh.RGBA[i] ? 1 : 0;
  }
  std::printf("resized window vs fresh window: %ld differing channel values\n", differing);
  if (differing != 0)
  {
    return EXIT_FAILURE;
  }
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
