// Image test: parallel (orthographic) projection of the spheres-on-a-plane scene.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int TestSSAORenderPassParallel(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(renderer);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  vtkNew<vtkSSAORenderPass> ssao;
  renderer->SetPass(ssao);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
