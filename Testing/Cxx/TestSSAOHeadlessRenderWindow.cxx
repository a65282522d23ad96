// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: vtkSSAOHeadlessRenderWindow (an EGL surfaceless context, for a VTK built for
// X11 only) renders what the X window renders. The spheres-on-a-plane scene with the pass,
// composited and AO only, is read back from an X window (vtkRenderWindow::New()) and from the
// headless window: the pixels must be equal (the same llvmpipe renders both; 8-bit read-back,
// so no tolerance). Then: no OpenGL error, and the window's life: Finalize() and render again,
// a second headless window at the same time, a resize, ReleaseGraphicsResources, a new
// context made while the pass's renderer is out of the window (the pass must notice: its
// programs went with the old context); each frame is checked against the X window's.
// Built only where the class is (X11 builds).
#include "SSAOScenes.h"
#include "vtkSSAOHeadlessRenderWindow.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
// Renders the scene in `window` (size w x h) and returns the window's colour buffer.
SSAOTest::FloatImage RenderScene(vtkRenderWindow* window, int w, int h, bool aoOnly)
{
  vtkNew<vtkRenderer> renderer;
  SSAOScenes::AddSpheresOnPlane(renderer);
  SSAOScenes::SetThreeQuarterView(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  if (aoOnly)
  {
    ssao->SetOutputModeToAmbientOcclusion();
  }
  renderer->SetPass(ssao);
  window->SetMultiSamples(0);
  window->SetSize(w, h);
  window->AddRenderer(renderer);
  window->Render();
  SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
  window->RemoveRenderer(renderer);
  return image;
}

bool Equal(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b, const char* what)
{
  if (a.Width != b.Width || a.Height != b.Height)
  {
    std::printf("%s: sizes %dx%d and %dx%d\n", what, a.Width, a.Height, b.Width, b.Height);
    return false;
  }
  size_t differing = 0;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    differing += a.RGBA[i] != b.RGBA[i] ? 1 : 0;
  }
  std::printf("%s: %zu of %zu channel values differ\n", what, differing, a.RGBA.size());
  return differing == 0;
}
}

int TestSSAOHeadlessRenderWindow(int, char*[])
{
  const int w = 240;
  const int h = 180;
  vtkSmartPointer<vtkRenderWindow> xWindow = vtkSmartPointer<vtkRenderWindow>::New();
  const SSAOTest::FloatImage xComposite = RenderScene(xWindow, w, h, false);
  const SSAOTest::FloatImage xAO = RenderScene(xWindow, w, h, true);
  xWindow = nullptr;

  vtkNew<vtkSSAOHeadlessRenderWindow> window;
  const bool made = window->CreateContext();
  std::printf("EGL context: %s\n", made ? "made" : window->GetContextError());
  SSAOTest::Check(made, "the headless window makes an EGL surfaceless context");
  if (!made)
  {
    return SSAOTest::Finish();
  }
  SSAOTest::Check(std::string(window->GetContextError()).empty(), "no context error after it");
  SSAOTest::Check(Equal(RenderScene(window, w, h, false), xComposite, "composite"),
    "composited: the same pixels as the X window");
  SSAOTest::Check(Equal(RenderScene(window, w, h, true), xAO, "AO only"),
    "AO only: the same pixels as the X window");
  SSAOTest::Check(SSAOTest::NoGLError(window, "the headless frames"), "no OpenGL error");

  // Finalize releases the context; the next frame makes a new one
  window->Finalize();
  SSAOTest::Check(!window->IsCurrent(), "no context current after Finalize()");
  SSAOTest::Check(Equal(RenderScene(window, w, h, false), xComposite, "after Finalize"),
    "renders again after Finalize(), the same pixels");

  // two headless windows at once, each with its own context
  vtkNew<vtkSSAOHeadlessRenderWindow> second;
  SSAOTest::Check(Equal(RenderScene(second, w, h, true), xAO, "second window"),
    "a second headless window renders the same pixels");
  SSAOTest::Check(
    Equal(RenderScene(window, w, h, true), xAO, "first window again"), "the first one still does");
  SSAOTest::Check(SSAOTest::NoGLError(second, "the second window"), "no OpenGL error");

  // a resize and back, and ReleaseGraphicsResources in between
  const SSAOTest::FloatImage small = RenderScene(window, 120, 90, true);
  SSAOTest::Check(small.Width == 120 && small.Height == 90, "the resized frame is 120x90");
  window->ReleaseGraphicsResources(window);
  SSAOTest::Check(Equal(RenderScene(window, w, h, true), xAO, "after resize and release"),
    "after a resize and ReleaseGraphicsResources, the same pixels");
  SSAOTest::Check(SSAOTest::NoGLError(window, "the last frame"), "no OpenGL error at the end");

  // a new context while the pass's renderer is out of the window (as an OSMesa window makes
  // one on every resize): the pass is not told, notices, and builds its programs anew
  vtkNew<vtkRenderer> renderer;
  SSAOScenes::AddSpheresOnPlane(renderer);
  SSAOScenes::SetThreeQuarterView(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  renderer->SetPass(ssao);
  window->SetSize(w, h);
  window->AddRenderer(renderer);
  window->Render();
  // a fresh pass's first frame builds one program per stage it runs; a new context must make
  // it build them all again (not only those whose settings changed)
  const int builds = ssao->GetShaderBuildCount();
  renderer->SetPass(nullptr); // else leaving the window releases the renderer's pass
  window->RemoveRenderer(renderer);
  window->Finalize();
  window->Render();
  renderer->SetPass(ssao);
  window->AddRenderer(renderer);
  window->Render();
  SSAOTest::Check(Equal(SSAOTest::GrabWindow(window), xComposite, "after an unseen new context"),
    "a new context made while the renderer was out: the same pixels");
  std::printf("program builds: %d in the first frame, %d after the new context\n", builds,
    ssao->GetShaderBuildCount() - builds);
  SSAOTest::Check(builds > 0 && ssao->GetShaderBuildCount() - builds >= builds,
    "a new context made while the renderer was out: every program is built anew");
  SSAOTest::Check(SSAOTest::NoGLError(window, "the new context"), "no OpenGL error after it");
  window->RemoveRenderer(renderer);
  return SSAOTest::Finish();
}
