// Image test: the window is resized between renders (grow, shrink, change of aspect). The
// final frame must equal, pixel for pixel, a frame of a new pass in a new window of that size:
// the G-buffer follows the window and nothing of the earlier sizes survives.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}
}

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
  vtkSmartPointer<vtkImageData> resized = Grab(window);

  vtkNew<vtkRenderer> freshRenderer;
  freshRenderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddGyroidScene(freshRenderer);
  vtkNew<vtkSSAORenderPass> freshPass;
  freshRenderer->SetPass(freshPass);
  vtkNew<vtkRenderWindow> freshWindow;
  freshWindow->SetSize(400, 300);
  freshWindow->AddRenderer(freshRenderer);
  freshWindow->Render();
  vtkSmartPointer<vtkImageData> fresh = Grab(freshWindow);

  int dims[3];
  resized->GetDimensions(dims);
  long differing = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      differing += std::memcmp(resized->GetScalarPointer(x, y, 0),
                     fresh->GetScalarPointer(x, y, 0), 3) != 0
        ? 1
        : 0;
    }
  }
  std::printf("resized window vs fresh window: %ld differing pixels\n", differing);
  if (differing != 0)
  {
    return EXIT_FAILURE;
  }
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
