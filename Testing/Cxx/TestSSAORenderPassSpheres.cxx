// SPDX-License-Identifier: BSD-3-Clause
// Image test: a molecule-like cluster of spheres on a plane, composite output, defaults
// (automatic radius, kernel 16, blur on).
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkNew.h"
#include "vtkRenderer.h"

int TestSSAORenderPassSpheres(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  return SSAOTest::RenderAndCompare(argc, argv, renderer, ssao);
}
