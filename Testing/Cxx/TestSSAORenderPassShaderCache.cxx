// SPDX-License-Identifier: BSD-3-Clause
// TestSSAORenderPassShaderCache: an application that sweeps compile-time settings does not
// grow without bound. 1000 frames cycle through 20 shader variants (horizon steps 1..20, ten
// frames each, five times round); the pass keeps the programs of its last few settings per
// stage and gives the GL resources of the others back, so the resident memory after the
// sweep stays within a bound stated below of what it was after the first variants. A switch
// back to a recent setting builds nothing; ReleaseGraphicsResources gives every program back.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace
{
// Resident set size of this process in MiB (Linux: /proc/self/statm), -1 if unknown.
double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  if (!(statm >> size >> resident))
  {
    return -1.0;
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}
}

int TestSSAORenderPassShaderCache(int, char*[])
{
  constexpr int Variants = 20;
  constexpr int FramesPerVariant = 10;
  constexpr int Frames = 1000;
  // Each program variant holds about 2 MiB of compiled code on llvmpipe. Kept for ever (as
  // before the bounded cache), the 16 variants after the first 4 added 26.7 MiB here; with
  // at most 4 kept per stage and the others' GL programs released, 5-7.6 MiB on an idle
  // machine (what the allocator keeps of the freed code), and 9.9-12.4 MiB on Debian 13
  // (Mesa 25) while another test runs beside it, as the suite runs them two at a time. The
  // bound was 12 and is raised to 16 for that: still well below the 26.7 MiB of a cache that
  // keeps every variant, and far below a leak of the released programs (about 2 MiB for
  // each of the sweep's 80 rebuilds).
  constexpr double MaxGrowthMiB = 16.0;

  vtkNew<vtkRenderer> renderer;
  SSAOScenes::AddSpheresOnPlane(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 48);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  renderer->SetPass(ssao);

  double afterFirst = 0.0;
  for (int frame = 0; frame < Frames; ++frame)
  {
    ssao->SetHorizonSteps(1 + (frame / FramesPerVariant) % Variants);
    window->Render();
    if (frame == 4 * FramesPerVariant - 1)
    {
      // the first 4 variants: the cache is full (measured once the GL work, and with it the
      // driver's deferred release of what the frames freed, is done)
      window->WaitForCompletion();
      afterFirst = ResidentMiB();
    }
  }
  // the same quiescent point after the sweep: a few more frames of its last (cached)
  // variant, then all GL work done, so that a loaded machine (the suite runs two tests at a
  // time) does not leave released programs still held by the driver at the reading
  for (int frame = 0; frame < FramesPerVariant; ++frame)
  {
    window->Render();
  }
  window->WaitForCompletion();
  const double after = ResidentMiB();
  std::printf("resident memory: %.1f MiB after the first 4 variants, %.1f MiB after %d frames "
              "of %d variants (growth %.1f MiB, bound %.1f)\n",
    afterFirst, after, Frames, Variants, after - afterFirst, MaxGrowthMiB);
  SSAOTest::Check(afterFirst > 0.0 && after - afterFirst <= MaxGrowthMiB,
    "sweeping 20 shader variants keeps the memory bounded");

  // a switch back to one of the last settings builds nothing; an older one builds again
  const int builds = ssao->GetShaderBuildCount();
  ssao->SetHorizonSteps(19);
  window->Render();
  SSAOTest::Check(ssao->GetShaderBuildCount() == builds, "a recent setting again: no build");
  ssao->SetHorizonSteps(5);
  window->Render();
  SSAOTest::Check(ssao->GetShaderBuildCount() == builds + 1, "an older setting: built again");
  SSAOTest::Check(SSAOTest::NoGLError(window, "sweep"), "no GL error");

  renderer->SetPass(nullptr);
  ssao->ReleaseGraphicsResources(window);
  return SSAOTest::Finish();
}
