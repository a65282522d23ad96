// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: the floor of a 90 degree concave corner. Read back exactly in AO-only mode
// along the floor line perpendicular to the wall, at distances d from the wall, radius R = 1:
//  - near the wall the floor is darker than open floor: AO(0.1 R) < AO(2 R) - 0.15;
//  - AO is monotonically non-decreasing with d, up to 0.02 of residual rotation noise
//    left by the 4x4 blur (one grey level is 0.004; the raw 16-sample estimate moves in
//    steps of 1/16 before the blur averages 16 rotations);
//  - beyond the radius (d >= 1.25 R) no sample can reach the wall: AO >= 0.98.
// Both for a perspective and a parallel camera, at full and at half resolution; all pixels
// finite and within [0, 1].
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
constexpr double HorizonTolerance = 0.05;
// Raised at half resolution, where the AO is resolved on a 2-pixel lattice and denoised over
// 8x8 pixels instead of 4x4: next to the wall the filter's footprint is one-sided (the wall's
// pixels get no weight), so it averages floor points farther out, and the closed form rises
// there with slope 2 sqrt(1 - a^2) / pi = 0.64 per R. Two more pixels of one-sided footprint
// (0.03 R in this view) add 0.64 x 0.03 = 0.02, plus the lattice's pixel: 0.075. (Measured:
// 0.065 at d = 0.05 R, 0.04 from d = 0.1 R on.)
constexpr double HalfResolutionHorizonTolerance = 0.075;

bool CheckCorner(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao, bool parallel)
{
  SSAOScenes::SetCornerView(renderer, parallel);

  const SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, renderer, ssao);
  if (!SSAOTest::AllFiniteInUnitRange(image))
  {
    return false;
  }
  std::vector<double> distances;
  std::vector<double> values;
  for (double d = 0.05; d <= 2.5; d += 0.05)
  {
    const double world[3] = { d, 0.0, 0.0 };
    double pixel[2];
    SSAOTest::WorldToPixel(renderer, world, pixel);
    const int px = static_cast<int>(pixel[0]);
    const int py = static_cast<int>(pixel[1]);
    if (px < 1 || py < 1 || px >= image.Width - 1 || py >= image.Height - 1)
    {
      std::printf("floor point at d = %g is outside the image\n", d);
      return false;
    }
    double sum = 0.0;
    for (int j = -1; j <= 1; ++j)
    {
      for (int i = -1; i <= 1; ++i)
      {
        sum += image.At(px + i, py + j)[0];
      }
    }
    distances.push_back(d);
    values.push_back(sum / 9.0);
  }
  bool ok = true;
  std::printf("%s camera, AO along the floor (d: AO):", parallel ? "parallel" : "perspective");
  for (size_t k = 0; k < values.size(); ++k)
  {
    std::printf("%s%.2f: %.3f", k % 8 ? "  " : "\n  ", distances[k], values[k]);
    if (k > 0 && values[k] < values[k - 1] - 0.02)
    {
      ok = false;
    }
    if (distances[k] >= 1.25 && values[k] < 0.98)
    {
      ok = false;
    }
  }
  std::printf("\n");
  if (ssao->GetMethod() == vtkSSAOTestingRenderPass::Horizon)
  {
    // The horizon method computes the cosine-weighted visibility within R itself, so it must
    // follow the closed form of the ray-traced reference (TestSSAOReference):
    // AO(d) = 1 - (acos(a) - a sqrt(1 - a^2)) / pi, a = d / R < 1, and 1 beyond R.
    double worst = 0.0;
    for (size_t k = 0; k < values.size(); ++k)
    {
      const double a = distances[k];
      const double expected =
        a < 1.0 ? 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI : 1.0;
      worst = std::max(worst, std::fabs(values[k] - expected));
    }
    const double tolerance =
      ssao->GetHalfResolution() ? HalfResolutionHorizonTolerance : HorizonTolerance;
    std::printf("largest deviation from the closed form: %.4f (allowed %.3f)\n", worst, tolerance);
    ok = ok && worst <= tolerance;
  }
  const double nearWall = values[1];                 // d = 0.1
  const double open = values[values.size() * 4 / 5]; // d = 2.0
  std::printf("near the wall %.3f, open floor %.3f\n", nearWall, open);
  if (!(nearWall < open - 0.15))
  {
    ok = false;
  }
  if (!ok)
  {
    std::printf("the corner's AO profile is wrong\n");
  }
  return ok;
}
}

int TestSSAORenderPassCorner(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  SSAOScenes::AddCorner(renderer, 4.0);
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  ssao->SetRadius(1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  const bool perspective = CheckCorner(window, renderer, ssao, false);
  const bool parallel = CheckCorner(window, renderer, ssao, true);
  std::printf("horizon method:\n");
  ssao->SetMethodToHorizon();
  ssao->SetHorizonSlices(4);
  ssao->SetHorizonSteps(32);
  const bool horizonPerspective = CheckCorner(window, renderer, ssao, false);
  const bool horizonParallel = CheckCorner(window, renderer, ssao, true);
  // the visibility bitmask, the same samples: the walls are solid (their depth behind the
  // visible face exceeds the thickness only where the rays have already crossed that face),
  // so the thickness must not let light through
  std::printf("visibility bitmask, thickness 0.5:\n");
  ssao->SetMethodToVisibilityBitmask();
  const bool bitmaskPerspective = CheckCorner(window, renderer, ssao, false);
  const bool bitmaskParallel = CheckCorner(window, renderer, ssao, true);
  ssao->SetMethodToHorizon();
  // the horizon method's solid slabs: the walls really are solid, so the slab behind a wall
  // point beyond R enters R only where the rays towards it have already crossed the wall
  // within R; the closed form must still hold (the slab adds nothing the wall does not hide)
  std::printf("horizon method, solid slabs 0.5:\n");
  ssao->SetHorizonThickness(0.5);
  const bool slabPerspective = CheckCorner(window, renderer, ssao, false);
  const bool slabParallel = CheckCorner(window, renderer, ssao, true);
  ssao->SetHorizonThickness(0.0);
  // the same profiles at half resolution (the 3x3 means straddle lattice and interpolated
  // pixels)
  std::printf("half resolution, horizon method:\n");
  ssao->HalfResolutionOn();
  const bool halfHorizonPerspective = CheckCorner(window, renderer, ssao, false);
  const bool halfHorizonParallel = CheckCorner(window, renderer, ssao, true);
  // DepthOnly: the G-buffer from depth alone (normals rebuilt from it, as after ParaView's IceT
  // compositing), the default method at half resolution: the same closed form and tolerance
  std::printf("depth only, half resolution, horizon method:\n");
  ssao->DepthOnlyOn();
  const bool depthOnlyPerspective = CheckCorner(window, renderer, ssao, false);
  const bool depthOnlyParallel = CheckCorner(window, renderer, ssao, true);
  ssao->DepthOnlyOff();
  // SceneBounds: a radius fraction of given bounds, not of the renderer's props (a rank's
  // piece): twice the diagonal, twice the radius
  ssao->SetRadiusFraction(0.1);
  ssao->AutomaticRadiusOn();
  ssao->SetSceneBounds(0.0, 3.0, 0.0, 4.0, 0.0, 0.0); // diagonal 5
  SSAOTest::RenderFloat(window, renderer, ssao);
  const double boundsRadiusValue = ssao->GetEffectiveRadius();
  const bool boundsRadius = std::fabs(boundsRadiusValue - 0.5) < 1e-9;
  ssao->SetSceneBounds(0.0, 6.0, 0.0, 8.0, 0.0, 0.0); // diagonal 10
  SSAOTest::RenderFloat(window, renderer, ssao);
  const bool boundsRadiusTwice = std::fabs(ssao->GetEffectiveRadius() - 1.0) < 1e-9;
  std::printf("radius from SceneBounds: %g (expected 0.5), %g (expected 1)\n", boundsRadiusValue,
    ssao->GetEffectiveRadius());
  // NaN bounds count as uninitialised: the renderer's props' bounds again, as with none
  ssao->SetSceneBounds(1.0, -1.0, 1.0, -1.0, 1.0, -1.0);
  SSAOTest::RenderFloat(window, renderer, ssao);
  const double propsRadius = ssao->GetEffectiveRadius();
  ssao->SetSceneBounds(0.0, std::nan(""), 0.0, 8.0, 0.0, 0.0);
  SSAOTest::RenderFloat(window, renderer, ssao);
  const bool nanBounds = ssao->GetEffectiveRadius() == propsRadius && propsRadius != 1.0;
  std::printf("radius with NaN bounds: %g (the props' bounds give %g)\n",
    ssao->GetEffectiveRadius(), propsRadius);
  ssao->SetSceneBounds(1.0, -1.0, 1.0, -1.0, 1.0, -1.0);
  ssao->SetRadius(1.0);
  std::printf("half resolution, hemisphere method:\n");
  ssao->SetMethodToHemisphere();
  const bool halfHemispherePerspective = CheckCorner(window, renderer, ssao, false);
  const bool halfHemisphereParallel = CheckCorner(window, renderer, ssao, true);
  return perspective && parallel && horizonPerspective && horizonParallel && bitmaskPerspective &&
      bitmaskParallel && slabPerspective && slabParallel && depthOnlyPerspective &&
      depthOnlyParallel && boundsRadius && boundsRadiusTwice && nanBounds &&
      halfHorizonPerspective && halfHorizonParallel && halfHemispherePerspective &&
      halfHemisphereParallel
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}
