// SPDX-License-Identifier: BSD-3-Clause
// TestSSAORenderPassShaderCache: an application that sweeps compile-time settings does not
// grow without bound. 1000 frames cycle through 20 shader variants (horizon steps 1..20, ten
// frames each, five times round); the pass keeps the programs of its last few settings per
// stage and gives the GL resources of the others back, so the resident memory after the
// sweep stays within a bound stated below of what it was after the first variants. A switch
// back to a recent setting builds nothing; ReleaseGraphicsResources gives every program back.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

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
  // at most 4 kept per stage and the others' GL programs released, 7.6 MiB (what the
  // allocator keeps of the freed code). The bound lies between the two.
  constexpr double MaxGrowthMiB = 12.0;

  vtkNew<vtkRenderer> renderer;
  SSAOScenes::AddSpheresOnPlane(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(64, 48);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  vtkNew<vtkSSAORenderPass> ssao;
  renderer->SetPass(ssao);

  double afterFirst = 0.0;
  for (int frame = 0; frame < Frames; ++frame)
  {
    ssao->SetHorizonSteps(1 + (frame / FramesPerVariant) % Variants);
    window->Render();
    if (frame == 4 * FramesPerVariant - 1)
    {
      afterFirst = ResidentMiB(); // the first 4 variants: the cache is full
    }
  }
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
