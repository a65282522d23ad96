// SPDX-License-Identifier: BSD-3-Clause
// Parameters: documented defaults; NaN rejected and out-of-range values clamped, each with a
// warning; the automatic radius is 10 % of the visible bounds' diagonal; changing radius, bias,
// intensity or blur never rebuilds a shader (and does change the image), changing the kernel
// size or the output mode rebuilds exactly one; no delegate gives a warning, not a crash;
// rendering again after ReleaseGraphicsResources works; no OpenGL error is left behind.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkTestErrorObserver.h"
#include VTKSSAO_GL_HEADER

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>

namespace
{
using SSAOTest::Check;

// Sum of the red channel of the window: a cheap fingerprint of the frame.
double Fingerprint(vtkRenderWindow* window)
{
  const SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
  double sum = 0.0;
  for (size_t i = 0; i < image.RGBA.size(); i += 4)
  {
    sum += image.RGBA[i];
  }
  return sum;
}
}

int TestSSAORenderPassParameters(int, char*[])
{
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  vtkNew<vtkTest::ErrorObserver> observer;
  ssao->AddObserver(vtkCommand::WarningEvent, observer);
  ssao->AddObserver(vtkCommand::ErrorEvent, observer);

  // documented defaults
  Check(ssao->GetQuality() == vtkSSAORenderPass::Medium, "Quality defaults to Medium");
  Check(ssao->GetAutomaticRadius(), "AutomaticRadius defaults to on");
  Check(ssao->GetRadiusFraction() == 0.1, "RadiusFraction defaults to 0.1");
  Check(ssao->GetBias() == 0.025, "Bias defaults to 0.025");
  Check(ssao->GetKernelSize() == 16, "KernelSize defaults to 16");
  Check(ssao->GetIntensity() == 1.0, "Intensity defaults to 1");
  Check(ssao->GetBlur(), "Blur defaults to on");
  Check(ssao->GetOutputMode() == vtkSSAOTestingRenderPass::Composite,
    "OutputMode defaults to Composite");
  Check(ssao->GetMethod() == vtkSSAOTestingRenderPass::Horizon, "Method defaults to Horizon");
  Check(ssao->GetHorizonSlices() == 2 && ssao->GetHorizonSteps() == 16,
    "HorizonSlices and HorizonSteps default to 2 and 16");
  Check(ssao->GetDenoiser() == vtkSSAOTestingRenderPass::BilateralDenoiser,
    "Denoiser defaults to BilateralDenoiser");
  Check(ssao->GetCompositeMode() == vtkSSAOTestingRenderPass::MultiplyColor,
    "CompositeMode defaults to MultiplyColor");
  Check(ssao->GetThinOccluderCompensation() == 0.0, "ThinOccluderCompensation defaults to 0");
  Check(ssao->GetOccluderThickness() == 0.5, "OccluderThickness defaults to 0.5");
  Check(ssao->GetHorizonThickness() == 0.25, "HorizonThickness defaults to 0.25");
  Check(ssao->GetSolidDetection(), "SolidDetection defaults to on");
  Check(ssao->GetSolidClassificationCount() == 0, "no dataset classified before a render");
  Check(!ssao->GetDepthPeeledThickness(), "DepthPeeledThickness defaults to off");
  Check(ssao->GetBackFaceDepth(), "BackFaceDepth defaults to on");
  Check(ssao->GetHalfResolution(), "HalfResolution defaults to on");
  Check(ssao->GetAdaptiveResolution(), "AdaptiveResolution defaults to on");
  Check(ssao->GetAOScale() == 1 && ssao->GetProjectedRadius() == 0.0,
    "no AO grid and no projected radius before a render");
  Check(!ssao->GetProgressiveRefinement() && ssao->GetRefinementFrames() == 256 &&
      ssao->GetRefinementMethod() == vtkSSAOTestingRenderPass::RayTracedRefinement &&
      ssao->GetRefinementRaysPerFrame() == 4,
    "ProgressiveRefinement defaults to off, RefinementFrames to 256, RefinementMethod to "
    "RayTracedRefinement, RefinementRaysPerFrame to 4");
  Check(vtkRenderStepsPass::SafeDownCast(ssao->GetDelegatePass()) != nullptr,
    "the default delegate is a vtkRenderStepsPass");

  // Quality sets its row of SSAO_QUALITY_LEVELS; the default members are Medium's row
  struct Level
  {
    int Quality, Slices, Steps, Kernel;
    bool Half, Adaptive;
  };
  const Level levels[] = { { vtkSSAORenderPass::Low, 2, 8, 8, true, true },
    { vtkSSAORenderPass::Medium, 2, 16, 16, true, true },
    { vtkSSAORenderPass::High, 2, 32, 32, true, false },
    { vtkSSAORenderPass::Ultra, 4, 32, 64, false, false } };
  auto holds = [&](const Level& l)
  {
    return ssao->GetQuality() == l.Quality && ssao->GetHorizonSlices() == l.Slices &&
      ssao->GetHorizonSteps() == l.Steps && ssao->GetKernelSize() == l.Kernel &&
      ssao->GetHalfResolution() == l.Half && ssao->GetAdaptiveResolution() == l.Adaptive;
  };
  Check(holds(levels[1]), "the defaults are Quality Medium's row");
  for (const Level& l : levels)
  {
    ssao->SetQuality(l.Quality);
    Check(holds(l), "SetQuality sets its level's samples and grid");
  }
  Check(!observer->GetWarning(), "valid quality levels are taken silently");
  ssao->SetQuality(-4);
  Check(holds(levels[0]) && observer->GetWarning(), "Quality -4 -> Low, with a warning");
  observer->Clear();
  ssao->SetQuality(9);
  Check(holds(levels[3]) && observer->GetWarning(), "Quality 9 -> Ultra, with a warning");
  observer->Clear();
  ssao->SetQualityToMedium();
  Check(holds(levels[1]) && !observer->GetWarning(), "back to Medium, silently");

  // clamping and rejection, each with a warning
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case
  {
    const char* Name;
    std::function<void()> Set;
    std::function<bool()> Expect;
  };
  const Case cases[] = {
    { "Bias -1 -> 0", [&] { ssao->SetBias(-1); }, [&] { return ssao->GetBias() == 0.0; } },
    { "Bias NaN unchanged", [&] { ssao->SetBias(nan); }, [&] { return ssao->GetBias() == 0.0; } },
    { "Bias 2 -> 0.5", [&] { ssao->SetBias(2); }, [&] { return ssao->GetBias() == 0.5; } },
    { "KernelSize 0 -> 1", [&] { ssao->SetKernelSize(0); },
      [&] { return ssao->GetKernelSize() == 1; } },
    { "KernelSize 100000 -> 256", [&] { ssao->SetKernelSize(100000); },
      [&] { return ssao->GetKernelSize() == 256; } },
    { "Intensity inf -> 10", [&] { ssao->SetIntensity(inf); },
      [&] { return ssao->GetIntensity() == 10.0; } },
    { "Intensity -3 -> 0", [&] { ssao->SetIntensity(-3); },
      [&] { return ssao->GetIntensity() == 0.0; } },
    { "RadiusFraction 5 -> 1", [&] { ssao->SetRadiusFraction(5); },
      [&] { return ssao->GetRadiusFraction() == 1.0; } },
    { "RadiusFraction NaN unchanged", [&] { ssao->SetRadiusFraction(nan); },
      [&] { return ssao->GetRadiusFraction() == 1.0; } },
    { "OutputMode 7 -> AmbientOcclusion", [&] { ssao->SetOutputMode(7); },
      [&] { return ssao->GetOutputMode() == vtkSSAOTestingRenderPass::AmbientOcclusion; } },
    { "Radius NaN unchanged, stays automatic", [&] { ssao->SetRadius(nan); },
      [&] { return ssao->GetRadius() == 1.0 && ssao->GetAutomaticRadius(); } },
    { "Radius -2 -> 1e-30", [&] { ssao->SetRadius(-2); },
      [&] { return ssao->GetRadius() == 1e-30 && !ssao->GetAutomaticRadius(); } },
    { "Denoiser 5 -> Bilateral", [&] { ssao->SetDenoiser(5); },
      [&] { return ssao->GetDenoiser() == vtkSSAOTestingRenderPass::BilateralDenoiser; } },
    { "CompositeMode -1 -> MultiplyColor", [&] { ssao->SetCompositeMode(-1); },
      [&] { return ssao->GetCompositeMode() == vtkSSAOTestingRenderPass::MultiplyColor; } },
    { "AOColor (2, 0.5, -1) -> (1, 0.5, 0)", [&] { ssao->SetAOColor(2, 0.5, -1); },
      [&]
      {
        return ssao->GetAOColor()[0] == 1.0 && ssao->GetAOColor()[1] == 0.5 &&
          ssao->GetAOColor()[2] == 0.0;
      } },
    { "AOColor NaN unchanged", [&] { ssao->SetAOColor(nan, 0, 0); },
      [&] { return ssao->GetAOColor()[0] == 1.0; } },
    { "ThinOccluderCompensation 3 -> 1", [&] { ssao->SetThinOccluderCompensation(3); },
      [&] { return ssao->GetThinOccluderCompensation() == 1.0; } },
    { "OccluderThickness 0 -> 0.01", [&] { ssao->SetOccluderThickness(0); },
      [&] { return ssao->GetOccluderThickness() == 0.01; } },
    { "OccluderThickness 1e9 -> 100", [&] { ssao->SetOccluderThickness(1e9); },
      [&] { return ssao->GetOccluderThickness() == 100.0; } },
    { "OccluderThickness NaN unchanged", [&] { ssao->SetOccluderThickness(nan); },
      [&] { return ssao->GetOccluderThickness() == 100.0; } },
    { "HorizonThickness -1 -> 0", [&] { ssao->SetHorizonThickness(-1); },
      [&] { return ssao->GetHorizonThickness() == 0.0; } },
    { "HorizonThickness 1e9 -> 100", [&] { ssao->SetHorizonThickness(1e9); },
      [&] { return ssao->GetHorizonThickness() == 100.0; } },
    { "HorizonThickness NaN unchanged", [&] { ssao->SetHorizonThickness(nan); },
      [&] { return ssao->GetHorizonThickness() == 100.0; } },
    { "RefinementFrames 0 -> 1", [&] { ssao->SetRefinementFrames(0); },
      [&] { return ssao->GetRefinementFrames() == 1; } },
    { "RefinementMethod 7 -> RayTraced", [&] { ssao->SetRefinementMethod(7); },
      [&]
      { return ssao->GetRefinementMethod() == vtkSSAOTestingRenderPass::RayTracedRefinement; } },
    { "RefinementRaysPerFrame 0 -> 1", [&] { ssao->SetRefinementRaysPerFrame(0); },
      [&] { return ssao->GetRefinementRaysPerFrame() == 1; } },
    { "RefinementRaysPerFrame 1e6 -> 64", [&] { ssao->SetRefinementRaysPerFrame(1000000); },
      [&] { return ssao->GetRefinementRaysPerFrame() == 64; } },
  };
  for (const Case& c : cases)
  {
    observer->Clear();
    c.Set();
    Check(observer->GetWarning() && c.Expect(), c.Name);
    if (observer->GetWarning())
    {
      std::printf("%s: warned \"%s\"\n", c.Name, observer->GetWarningMessage().c_str());
    }
  }
  // valid values are taken silently
  observer->Clear();
  ssao->SetBias(0.025);
  ssao->SetKernelSize(16);
  ssao->SetIntensity(1.0);
  ssao->SetRadiusFraction(0.1);
  ssao->SetOutputModeToComposite();
  ssao->SetAOColor(0, 0, 0);
  ssao->SetThinOccluderCompensation(0);
  ssao->SetOccluderThickness(0.5);
  ssao->SetHorizonThickness(0);
  ssao->SetRefinementFrames(16);
  ssao->SetRadius(0.7);
  Check(!observer->GetWarning() && ssao->GetRadius() == 0.7 && !ssao->GetAutomaticRadius(),
    "valid values without warning; SetRadius turns AutomaticRadius off");
  ssao->AutomaticRadiusOn();

  // rendering: automatic radius and shader builds
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddCorner(renderer, 4.0); // bounds [0,4] x [-2,2] x [0,4]
  SSAOScenes::SetThreeQuarterView(renderer);
  renderer->SetPass(ssao);
  // full resolution first: the switch to half resolution is one of the changes below
  ssao->HalfResolutionOff();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 150);
  window->AddRenderer(renderer);
  window->Render();
  const double expectedRadius = 0.1 * std::sqrt(48.0);
  std::printf("effective radius %.9f, expected %.9f\n", ssao->GetEffectiveRadius(), expectedRadius);
  Check(std::fabs(ssao->GetEffectiveRadius() - expectedRadius) < 1e-9 * expectedRadius,
    "automatic radius is 10 % of the bounds diagonal");
  Check(ssao->GetShaderBuildCount() == 3, "one build each of occlusion, blur and composite");
  double previous = Fingerprint(window);

  struct Change
  {
    const char* Name;
    std::function<void()> Apply;
    int ExpectedBuilds;
  };
  const Change changes[] = {
    { "radius", [&] { ssao->SetRadius(1.5); }, 0 },
    { "bias", [&] { ssao->SetBias(0.2); }, 0 },
    { "intensity", [&] { ssao->SetIntensity(3.0); }, 0 },
    { "AO colour", [&] { ssao->SetAOColor(0.2, 0.1, 0.3); }, 0 },
    { "box denoiser (denoiser and composite)", [&] { ssao->SetDenoiserToBox(); }, 2 },
    { "blur off", [&] { ssao->BlurOff(); }, 0 },
    { "horizon steps", [&] { ssao->SetHorizonSteps(8); }, 1 },
    { "hemisphere method", [&] { ssao->SetMethodToHemisphere(); }, 1 },
    { "kernel size", [&] { ssao->SetKernelSize(32); }, 1 },
    { "output mode", [&] { ssao->SetOutputModeToAmbientOcclusion(); }, 1 },
    // (the AO targets change size; occlusion and composite rebuild, the blur is off, and the
    // upsampling pass is built)
    { "half resolution", [&] { ssao->HalfResolutionOn(); }, 3 },
    { "blur on at half resolution (denoiser's row and column passes)", [&] { ssao->BlurOn(); }, 2 },
  };
  for (const Change& change : changes)
  {
    const int before = ssao->GetShaderBuildCount();
    change.Apply();
    window->Render();
    const double now = Fingerprint(window);
    const int builds = ssao->GetShaderBuildCount() - before;
    std::printf("%s: %d shader build(s), image fingerprint %.3f -> %.3f\n", change.Name, builds,
      previous, now);
    Check(builds == change.ExpectedBuilds, change.Name);
    Check(now != previous, "the change shows in the image");
    previous = now;
  }
  // the same frame rendered twice is identical, and builds nothing
  const int before = ssao->GetShaderBuildCount();
  window->Render();
  Check(Fingerprint(window) == previous && ssao->GetShaderBuildCount() == before,
    "an unchanged frame renders identically without builds");

  // release and render again
  ssao->ReleaseGraphicsResources(window);
  window->Render();
  Check(Fingerprint(window) == previous, "rendering after ReleaseGraphicsResources");

  // no delegate: a warning, no crash
  observer->Clear();
  vtkSmartPointer<vtkRenderPass> delegate = ssao->GetDelegatePass();
  ssao->SetDelegatePass(nullptr);
  window->Render();
  Check(observer->GetWarning(), "a render without delegate warns");
  ssao->SetDelegatePass(delegate);
  window->Render();
  Check(Fingerprint(window) == previous, "rendering again once the delegate is back");

  window->MakeCurrent();
  const GLenum error = glGetError();
  std::printf("glGetError after all renders: 0x%x\n", error);
  Check(error == GL_NO_ERROR, "no OpenGL error left behind");

  return SSAOTest::Finish();
}
