// SPDX-License-Identifier: BSD-3-Clause
// TestSSAORenderPassStages: the stage profile reports the stages that ran, and the occlusion
// shader compiles only the code for solids that the frame's props need, without changing any
// pixel.
// - StageTiming: per setting, exactly the stages that run have a time (>= 0), the others -1;
//   the stages' wall times add up to no more than the frame's; with StageTiming off the last
//   profile is kept; out-of-range stages give -1 and "unknown".
// - Specialised occlusion code: a view of shells (a plane, an open dome) is rendered alone,
//   then with a deep closed solid (a sphere) and with a thin one (a box 0.05 thick) hidden
//   under the plane. They are drawn, so the occlusion program with slabs, and the one with
//   thin-solid chains, are built, yet they cover no pixel: the image must be exactly the one
//   the shells-only program gave (RGBA32F read-back). Back to the shells: nothing is built.
#include "SSAOScenes.h"
#include "vtkSSAOSolidFixtures.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace
{
using SSAOTest::Check;
using Pass = vtkSSAOTestingRenderPass;

// Renders once with StageTiming on; checks that exactly the stages in `expected` ran and
// that their wall times fit in the frame's.
void CheckStages(
  vtkRenderWindow* window, Pass* ssao, const std::set<int>& expected, const std::string& what)
{
  const auto t0 = std::chrono::steady_clock::now();
  window->Render();
  const auto t1 = std::chrono::steady_clock::now();
  const double frame = std::chrono::duration<double, std::milli>(t1 - t0).count();
  bool exact = true;
  double sum = 0.0;
  for (int s = 0; s < Pass::NumberOfStages; ++s)
  {
    const double wall = ssao->GetStageTime(s);
    const double gpu = ssao->GetStageTime(s, true);
    const bool ran = expected.count(s) > 0;
    std::printf("  %s: %-20s wall %8.3f ms, queries %8.3f ms\n", what.c_str(),
      Pass::GetStageName(s), wall, gpu);
    exact =
      exact && (ran ? wall >= 0.0 && (gpu >= 0.0 || gpu == -1.0) : wall == -1.0 && gpu == -1.0);
    sum += ran ? wall : 0.0;
  }
  Check(exact, what + ": exactly the stages that ran have a time");
  Check(sum <= frame, what + ": the stages' wall times fit in the frame's");
}

// Largest difference of any channel between two read-backs of the same size (inf otherwise).
double MaxDifference(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  if (a.Width != b.Width || a.Height != b.Height || a.RGBA.size() != b.RGBA.size())
  {
    return HUGE_VAL;
  }
  double d = 0.0;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    const double e = std::fabs(static_cast<double>(a.RGBA[i]) - b.RGBA[i]);
    d = std::isnan(e) ? HUGE_VAL : std::max(d, e);
  }
  return d;
}

vtkActor* AddMesh(vtkRenderer* ren, vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  ren->AddActor(actor);
  return actor;
}
}

int TestSSAORenderPassStages(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddPlane(renderer, 6.0);
  AddMesh(renderer, SSAOSolidFixtures::OpenDome(1.0, 0.0)); // a shell standing on the plane
  // hidden under the plane (seen from above): a deep solid and a thin one
  vtkActor* sphere = AddMesh(renderer, SSAOSolidFixtures::ClosedSphere(1.0, -2.0));
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-1.0, 1.0, -1.0, 1.0, -3.05, -3.0);
  box->Update();
  vtkActor* thinBox = AddMesh(renderer, box->GetOutput());
  sphere->VisibilityOff();
  thinBox->VisibilityOff();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.8, -2.5, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetClippingRange(0.5, 20.0);

  vtkNew<Pass> ssao;
  ssao->SetRadius(0.8); // explicit: the hidden props must not change the automatic radius
  renderer->SetPass(ssao);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(240, 180);
  window->AddRenderer(renderer);

  // --- the stage profile
  Check(ssao->GetStageTime(Pass::OcclusionStage) == -1.0, "no profile before the first frame");
  ssao->StageTimingOn();
  const std::set<int> halfResolution = { Pass::GBufferStage, Pass::OcclusionStage,
    Pass::DenoiseRowsStage, Pass::DenoiseColumnStage, Pass::UpsampleStage, Pass::CompositeStage,
    Pass::AfterCompositeStage };
  CheckStages(window, ssao, halfResolution, "default (half resolution)");
  ssao->BlurOff();
  CheckStages(window, ssao,
    { Pass::GBufferStage, Pass::OcclusionStage, Pass::UpsampleStage, Pass::CompositeStage,
      Pass::AfterCompositeStage },
    "blur off at half resolution");
  ssao->BlurOn();
  ssao->HalfResolutionOff();
  CheckStages(window, ssao,
    { Pass::GBufferStage, Pass::OcclusionStage, Pass::DenoiseRowsStage, Pass::CompositeStage,
      Pass::AfterCompositeStage },
    "full resolution");
  ssao->HalfResolutionOn();
  ssao->DepthPeeledThicknessOn();
  std::set<int> peeled = halfResolution;
  peeled.insert(Pass::BackLayerStage);
  CheckStages(window, ssao, peeled, "second depth layer");
  ssao->DepthPeeledThicknessOff();
  const double kept = ssao->GetStageTime(Pass::BackLayerStage);
  ssao->StageTimingOff();
  window->Render();
  Check(ssao->GetStageTime(Pass::BackLayerStage) == kept && kept >= 0.0,
    "StageTiming off: the last profile is kept");
  Check(ssao->GetStageTime(-1) == -1.0 && ssao->GetStageTime(Pass::NumberOfStages) == -1.0 &&
      ssao->GetStageTime(Pass::NumberOfStages, true) == -1.0,
    "out-of-range stages: -1");
  std::set<std::string> names;
  for (int s = 0; s < Pass::NumberOfStages; ++s)
  {
    names.insert(Pass::GetStageName(s));
  }
  Check(names.size() == static_cast<size_t>(Pass::NumberOfStages) && !names.count("unknown") &&
      std::string(Pass::GetStageName(Pass::NumberOfStages)) == "unknown",
    "every stage has a name of its own; out of range: unknown");

  // --- the occlusion code follows the frame's solids
  const SSAOTest::FloatImage shells = SSAOTest::RenderFloat(window, renderer, ssao);
  // one hidden solid shown: one program built for it, and the shells' image exactly
  auto withHidden = [&](vtkActor* hidden, const std::string& kind, const std::string& code)
  {
    hidden->VisibilityOn();
    const int before = ssao->GetShaderBuildCount();
    const SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, renderer, ssao);
    const int built = ssao->GetShaderBuildCount() - before;
    hidden->VisibilityOff();
    std::printf("hidden %s: %d build(s), max difference %g\n", kind.c_str(), built,
      MaxDifference(shells, image));
    Check(built == 1, "a " + kind + " drawn: the occlusion program with " + code + " is built");
    Check(MaxDifference(shells, image) == 0.0,
      "a " + kind + " that covers no pixel: the image is exactly the shells'");
  };
  withHidden(sphere, "deep solid", "slabs");
  withHidden(thinBox, "thin solid", "thin-solid chains");
  const int builds = ssao->GetShaderBuildCount();
  const SSAOTest::FloatImage again = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetShaderBuildCount() == builds && MaxDifference(shells, again) == 0.0,
    "shells again: the cached program, the same image");
  Check(SSAOTest::AllFiniteInUnitRange(shells), "no NaN, every channel in [0, 1]");

  // BackFaceDepth (the default): a frame that draws a deep solid draws its hidden sides too
  ssao->StageTimingOn();
  sphere->VisibilityOn();
  std::set<int> measured = halfResolution;
  measured.insert(Pass::BackLayerStage);
  CheckStages(window, ssao, measured, "a deep solid drawn: its hidden sides");
  sphere->VisibilityOff();
  CheckStages(window, ssao, halfResolution, "shells only: no second draw");
  ssao->StageTimingOff();
  Check(SSAOTest::NoGLError(window, "stages"), "no OpenGL error left behind");
  return SSAOTest::Finish();
}
