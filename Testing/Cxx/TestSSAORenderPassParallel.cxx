// SPDX-License-Identifier: BSD-3-Clause
// Image test: parallel (orthographic) projection of the spheres-on-a-plane scene.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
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
  return SSAOTest::RenderAndCompare(argc, argv, renderer, ssao);
}
