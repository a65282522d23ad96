// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: 1000 frames with the runtime parameters changed on every frame, the window
// resized every 10 frames, the compile-time settings (sample count, output mode) every 50,
// half resolution switched every 100, and the graphics resources released every 250 (an
// OSMesa window also releases them on every resize, with a new context, which counts as a
// release). Asserts that no OpenGL error is left, that
// every frame shows the lit scene, and that GPU objects and shader programs are created only
// when they have to be: 14 objects after each release (with the hidden sides' view-z and
// depth targets of BackFaceDepth and their framebuffer), 4 more whenever half resolution needs
// its targets again (denoised and upsampled AO, their framebuffers), one occlusion and one
// composite program per settings change, at most 5 programs per switch of the resolution.
// scripts/check-memory.sh runs this test (and the misuse test) under AddressSanitizer /
// LeakSanitizer.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include VTKSSAO_GL_HEADER

#include <cstdio>
#include <cstdlib>

int TestSSAORenderPassStress(int, char*[])
{
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(ren);
  vtkNew<vtkSSAOTestingRenderPass> pass;
  ren->SetPass(pass);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(160, 120);
  window->AddRenderer(ren);

  window->Render(); // the first frame: the pass's objects in the first context
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  vtkMTimeType context = glWindow->GetContextCreationTime();

  constexpr int Frames = 1000;
  int releases = 0;
  int contextReleases = 0;
  int settingsChanges = 0;
  int resolutionSwitches = 0;
  // renders that need the half-resolution targets anew: the first, at the default resolution
  int halfAllocations = pass->GetHalfResolution() ? 1 : 0;
  int glErrors = 0;
  int darkFrames = 0;
  for (int f = 0; f < Frames; ++f)
  {
    pass->SetRadius(0.3 + 0.01 * (f % 100));
    pass->SetBias(0.001 * (f % 50));
    pass->SetIntensity(0.5 + 0.01 * (f % 150));
    pass->SetBlur(f % 3 != 0);
    if (f % 10 == 0)
    {
      window->SetSize(64 + (f * 7) % 160, 48 + (f * 11) % 120);
    }
    if (f > 0 && f % 50 == 0)
    {
      // a compile-time setting of the method in use (the sample counts)
      if (pass->GetMethod() == vtkSSAOTestingRenderPass::Hemisphere)
      {
        pass->SetKernelSize(pass->GetKernelSize() == 16 ? 24 : 16);
      }
      else
      {
        pass->SetHorizonSteps(pass->GetHorizonSteps() == 16 ? 24 : 16);
      }
      pass->SetOutputMode(1 - pass->GetOutputMode());
      ++settingsChanges;
    }
    bool allocate = false;
    if (f > 0 && f % 100 == 0)
    {
      pass->SetHalfResolution(!pass->GetHalfResolution());
      ++resolutionSwitches;
      allocate = pass->GetHalfResolution();
    }
    const bool released = f > 0 && f % 250 == 0;
    if (released)
    {
      pass->ReleaseGraphicsResources(window);
      ++releases;
      allocate = pass->GetHalfResolution();
    }
    window->Render();
    if (glWindow->GetContextCreationTime() != context)
    {
      // an OSMesa window made a new context for the resize, its renderers' objects released
      // first: a release the window did (never under X, which keeps its context), one more
      // unless the test released them in the same frame
      context = glWindow->GetContextCreationTime();
      contextReleases += released ? 0 : 1;
      allocate = pass->GetHalfResolution();
    }
    halfAllocations += allocate ? 1 : 0;
    window->MakeCurrent();
    glErrors += glGetError() != GL_NO_ERROR ? 1 : 0;
    if (f % 50 == 25)
    {
      // the scene's colours (or gray AO) are there: not a black or missing frame
      const SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
      double sum = 0.0;
      for (size_t i = 0; i < image.RGBA.size(); i += 4)
      {
        sum += image.RGBA[i] + image.RGBA[i + 1] + image.RGBA[i + 2];
      }
      darkFrames += sum / (0.75 * image.RGBA.size()) > 0.2 ? 0 : 1;
    }
  }
  const int objects = pass->GetGraphicsResourceCreationCount();
  const int builds = pass->GetShaderBuildCount();
  releases += contextReleases;
  // 3 programs at the start (occlusion, blur, composite), 5 at half resolution (with the
  // column and upsampling programs), as many again after each release; a settings change
  // rebuilds the occlusion and composite programs; a switch of the resolution rebuilds occlusion,
  // blur, composite and, when on, builds the column and upsampling programs
  const int maxBuilds = 5 * (1 + releases) + 2 * settingsChanges + 5 * resolutionSwitches;
  std::printf("%d frames: %d OpenGL errors, %d dark frames, %d GPU objects created (%d "
              "releases, %d of them by the window's new contexts), %d shader builds (at most "
              "%d)\n",
    Frames, glErrors, darkFrames, objects, releases, contextReleases, builds, maxBuilds);
  // (BackFaceDepth, the default, with the horizon method's slabs: the hidden sides' view-z
  // and depth targets and their framebuffer, 3 more after each release)
  const int perRelease = 14;
  const int expectedObjects = perRelease * (1 + releases) + 4 * halfAllocations;
  std::printf("expected GPU objects: %d (%d half-resolution allocations)\n", expectedObjects,
    halfAllocations);
  const bool ok =
    glErrors == 0 && darkFrames == 0 && objects == expectedObjects && builds <= maxBuilds;
  std::printf("result: %s\n", ok ? "ok" : "FAILED");
  std::fflush(stdout);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
