// SPDX-License-Identifier: BSD-3-Clause
// Image test: a mesh with concavities (gyroid isosurface over a ground plane, the default
// scene), composite output with a gradient background.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkNew.h"
#include "vtkRenderer.h"

int TestSSAORenderPassIsosurface(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->SetBackground2(0.08, 0.08, 0.12);
  renderer->GradientBackgroundOn();
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  return SSAOTest::RenderAndCompare(argc, argv, renderer, ssao);
}
