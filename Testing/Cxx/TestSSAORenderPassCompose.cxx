// SPDX-License-Identifier: BSD-3-Clause
// TestSSAORenderPassCompose: the pass composes the user's delegate, it does not rewire it.
// Rendering leaves the vtkRenderStepsPass and its camera pass as the user built them (same
// delegate, no Modified()); a change of the delegate's steps after the first frame (an empty
// opaque pass, the opaque pass back, another delegate) is followed by the next frame.
#include "vtkSSAORenderPass.h"

#include "vtkActor.h"
#include "vtkCameraPass.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkSphereSource.h"

#include "vtkSSAOTestUtilities.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
// Fraction of the window's pixels that differ from the background colour (0.2, 0.3, 0.4).
double CoveredFraction(vtkRenderWindow* window)
{
  const SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
  int covered = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      const bool background = std::abs(p[0] - 0.2f) < 0.01f && std::abs(p[1] - 0.3f) < 0.01f &&
        std::abs(p[2] - 0.4f) < 0.01f;
      covered += background ? 0 : 1;
    }
  }
  return static_cast<double>(covered) / (image.Width * image.Height);
}
}

int TestSSAORenderPassCompose(int, char*[])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.2, 0.3, 0.4);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(160, 120);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  vtkNew<vtkSSAORenderPass> ssao;
  vtkNew<vtkRenderStepsPass> steps;
  ssao->SetDelegatePass(steps);
  renderer->SetPass(ssao);
  window->Render();

  vtkCameraPass* camera = steps->GetCameraPass();
  vtkRenderPass* cameraDelegate = camera->GetDelegatePass();
  const vtkMTimeType stepsTime = steps->GetMTime();
  const vtkMTimeType cameraTime = camera->GetMTime();
  const double covered = CoveredFraction(window);
  SSAOTest::Check(
    covered > 0.05, "the sphere is drawn (" + std::to_string(covered) + " of the pixels)");
  for (int i = 0; i < 3; ++i)
  {
    window->Render();
  }
  SSAOTest::Check(camera->GetDelegatePass() == cameraDelegate,
    "the camera pass keeps the delegate the user's steps gave it");
  SSAOTest::Check(camera->GetMTime() == cameraTime && steps->GetMTime() == stepsTime,
    "rendering modifies neither the steps nor their camera pass");

  // The user empties the opaque step: the next frame shows the background only.
  vtkSmartPointer<vtkRenderPass> opaque = steps->GetOpaquePass();
  vtkNew<vtkSequencePass> nothing;
  vtkNew<vtkRenderPassCollection> none;
  nothing->SetPasses(none);
  steps->SetOpaquePass(nothing);
  window->Render();
  SSAOTest::Check(CoveredFraction(window) == 0.0, "an empty opaque step draws nothing");
  steps->SetOpaquePass(opaque);
  window->Render();
  SSAOTest::Check(CoveredFraction(window) == covered, "the opaque step back: the same image");

  // Another delegate: followed from the next frame on.
  vtkNew<vtkRenderStepsPass> other;
  other->SetOpaquePass(nothing);
  ssao->SetDelegatePass(other);
  window->Render();
  SSAOTest::Check(CoveredFraction(window) == 0.0, "another delegate is rendered");
  ssao->SetDelegatePass(steps);
  window->Render();
  SSAOTest::Check(CoveredFraction(window) == covered, "the first delegate again");
  SSAOTest::Check(SSAOTest::NoGLError(window, "composing"), "no GL error");

  renderer->SetPass(nullptr);
  ssao->ReleaseGraphicsResources(window);
  return SSAOTest::Finish();
}
