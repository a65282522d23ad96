// SPDX-License-Identifier: BSD-3-Clause
// Numeric tests of the ray-traced refinement (vtkSSAORenderPass::RayTracedRefinement, what
// ProgressiveRefinement does by default): while the view stays still, the AO converges to
// the ray-traced AO, binary cosine-weighted visibility within R, whose closed forms are
// (radius R = 1):
//  - an open plane: exactly 1 (nothing lies above it), at every pixel and frame;
//  - the floor of a 90 degree corner at distance d from the wall: 1 - (acos(a) -
//    a sqrt(1 - a^2)) / pi, a = d / R < 1, and 1 beyond R (as TestSSAORenderPassCorner);
//  - the floor under a ceiling at height h < R: the rays that reach the ceiling within R are
//    those with cos(theta) > h / R, whose cosine-weighted share is 1 - (h/R)^2, so AO = (h/R)^2;
//    the ceiling lies behind the camera, where no screen-space estimator sees it.
// Each closed form within 0.01 after 256 still frames, read back exactly (3x3 means against
// the closed form at each pixel's own floor point). Also: the refinement restarts on a change
// of the camera, a prop, its data or the window's size, and rebuilds the triangles' hierarchy
// only for a change of the props or their data; still frames after convergence change
// nothing; the leaves of a composite dataset are traced; the mean does not drift over 1000
// still frames; the error estimate falls; a view with an opaque prop the tracer cannot hold
// (sphere impostors) is refined by the estimator instead; no GL error; and a converged frame
// of the gyroid scene against its baseline.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using SSAOTest::Check;

namespace
{
// The renderer in the window while in scope.
struct InWindow
{
  InWindow(vtkRenderWindow* window, vtkRenderer* renderer)
    : Window(window)
    , Renderer(renderer)
  {
    window->AddRenderer(renderer);
  }
  ~InWindow() { this->Window->RemoveRenderer(this->Renderer); }
  vtkRenderWindow* Window;
  vtkRenderer* Renderer;
};

// Renders the still view until the refinement holds `frames` traced frames (the first render
// of a view shows the estimator).
SSAOTest::FloatImage Converge(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao, int frames)
{
  ssao->SetRefinementFrames(frames);
  ssao->ResetRefinement();
  SSAOTest::FloatImage image;
  int k = 0;
  do
  {
    image = SSAOTest::RenderFloat(window, renderer, ssao);
  } while (++k <= frames + 2 && !(ssao->GetConverged() && ssao->GetRayTracedFrames() > 0));
  if (ssao->GetRayTracedFrames() != frames)
  {
    std::printf("%d traced frames where %d were expected\n", ssao->GetRayTracedFrames(), frames);
  }
  return image;
}

// The point of the plane z = 0 that pixel (x, y)'s centre shows.
bool FloorPoint(vtkRenderer* renderer, int x, int y, double point[3])
{
  double ends[2][4];
  for (int k = 0; k < 2; ++k)
  {
    renderer->SetDisplayPoint(x + 0.5, y + 0.5, k);
    renderer->DisplayToWorld();
    renderer->GetWorldPoint(ends[k]);
    for (int c = 0; c < 3; ++c)
    {
      ends[k][c] /= ends[k][3];
    }
  }
  const double dz = ends[1][2] - ends[0][2];
  if (std::fabs(dz) < 1e-12)
  {
    return false;
  }
  const double t = -ends[0][2] / dz;
  for (int c = 0; c < 3; ++c)
  {
    point[c] = ends[0][c] + t * (ends[1][c] - ends[0][c]);
  }
  return true;
}

double CornerAO(double d)
{
  return d < 1.0 ? 1.0 - (std::acos(d) - d * std::sqrt(1.0 - d * d)) / M_PI : 1.0;
}

double MeanAO(const SSAOTest::FloatImage& image)
{
  double sum = 0.0;
  long n = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      if (!SSAOTest::IsMagentaBackground(image.At(x, y)))
      {
        sum += image.At(x, y)[0];
        ++n;
      }
    }
  }
  return n ? sum / n : -1.0;
}

void CheckPlane(vtkRenderWindow* window, vtkSSAOTestingRenderPass* ssao)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  SSAOScenes::AddPlane(renderer, 4.0);
  InWindow inWindow(window, renderer);
  for (bool parallel : { false, true })
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -6.9, 4.0); // 60 degrees from the normal
    camera->SetViewUp(0, 0, 1);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(3.0);
    renderer->ResetCameraClippingRange();
    const SSAOTest::FloatImage image = Converge(window, renderer, ssao, 16);
    long covered = 0;
    long exact = 0;
    for (int y = 0; y < image.Height; ++y)
    {
      for (int x = 0; x < image.Width; ++x)
      {
        const float* p = image.At(x, y);
        if (!SSAOTest::IsMagentaBackground(p))
        {
          ++covered;
          exact += p[0] == 1.f ? 1 : 0;
        }
      }
    }
    std::printf("open plane, %s: %ld of %ld covered pixels exactly 1 after %d traced frames\n",
      parallel ? "parallel" : "perspective", exact, covered, ssao->GetRayTracedFrames());
    Check(covered > 1000 && exact == covered && ssao->GetRayTracedFrames() == 16,
      "an open plane stays exactly 1");
  }
}

void CheckCorner(vtkRenderWindow* window, vtkSSAOTestingRenderPass* ssao)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  SSAOScenes::AddCorner(renderer, 4.0);
  InWindow inWindow(window, renderer);
  for (bool parallel : { false, true })
  {
    SSAOScenes::SetCornerView(renderer, parallel);
    const SSAOTest::FloatImage image = Converge(window, renderer, ssao, 256);
    double worst = 0.0;
    double worstD = 0.0;
    int points = 0;
    for (double d = 0.05; d <= 2.5; d += 0.05)
    {
      const double world[3] = { d, 0.0, 0.0 };
      double pixel[2];
      SSAOTest::WorldToPixel(renderer, world, pixel);
      const int px = static_cast<int>(pixel[0]);
      const int py = static_cast<int>(pixel[1]);
      double measured = 0.0;
      double expected = 0.0;
      for (int j = -1; j <= 1; ++j)
      {
        for (int i = -1; i <= 1; ++i)
        {
          double floor[3];
          FloorPoint(renderer, px + i, py + j, floor);
          measured += image.At(px + i, py + j)[0] / 9.0;
          expected += CornerAO(floor[0]) / 9.0;
        }
      }
      if (std::fabs(measured - expected) > worst)
      {
        worst = std::fabs(measured - expected);
        worstD = d;
      }
      ++points;
    }
    std::printf("corner, %s: largest deviation from the closed form over %d floor points "
                "%.4f (at d = %.2f R), after %d traced frames\n",
      parallel ? "parallel" : "perspective", points, worst, worstD, ssao->GetRayTracedFrames());
    Check(worst <= 0.01 && ssao->GetRayTracedFrames() == 256,
      "the corner's closed form within 0.01 after 256 still frames");
    Check(SSAOTest::AllFiniteInUnitRange(image), "the converged AO is finite and in [0, 1]");
  }
}

// Floor and ceiling planes (z = 0 and z = h), the camera between them looking down.
void AddCeilingScene(vtkRenderer* renderer, double h)
{
  for (double z : { 0.0, h })
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-10.0, -10.0, z);
    plane->SetPoint1(10.0, -10.0, z);
    plane->SetPoint2(-10.0, 10.0, z);
    plane->SetResolution(20, 20);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 0.6 * h);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(60.0);
  camera->SetClippingRange(0.05 * h, 2.0 * h);
}

void CheckCeiling(vtkRenderWindow* window, vtkSSAOTestingRenderPass* ssao)
{
  const double h = 0.5;
  const double expected = h * h; // (h / R)^2, R = 1
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  AddCeilingScene(renderer, h);
  InWindow inWindow(window, renderer);
  const SSAOTest::FloatImage estimate = SSAOTest::RenderFloat(window, renderer, ssao);
  std::printf(
    "ceiling: the estimator's mean %.4f (the ceiling is behind the camera)\n", MeanAO(estimate));
  const SSAOTest::FloatImage image = Converge(window, renderer, ssao, 256);
  double worst = 0.0;
  for (int y = 1; y < image.Height - 1; ++y)
  {
    for (int x = 1; x < image.Width - 1; ++x)
    {
      double sum = 0.0;
      for (int j = -1; j <= 1; ++j)
      {
        for (int i = -1; i <= 1; ++i)
        {
          sum += image.At(x + i, y + j)[0];
        }
      }
      worst = std::max(worst, std::fabs(sum / 9.0 - expected));
    }
  }
  const double mean = MeanAO(image);
  std::printf("ceiling at h = %.2f R: mean %.4f (expected %.4f), largest 3x3 deviation %.4f, "
              "after %d traced frames\n",
    h, mean, expected, worst, ssao->GetRayTracedFrames());
  Check(worst <= 0.01 && std::fabs(mean - expected) <= 0.003,
    "the floor under a ceiling converges to (h/R)^2 within 0.01");
}

void CheckRestarts(vtkRenderWindow* window, vtkSSAOTestingRenderPass* ssao)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  SSAOScenes::AddCorner(renderer, 4.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(1.0, 0.0, 0.3);
  renderer->AddActor(actor);
  SSAOScenes::SetThreeQuarterView(renderer);
  InWindow inWindow(window, renderer);
  ssao->SetRefinementFrames(8);
  ssao->ResetRefinement();
  const int builds = ssao->GetRayTracingSceneBuildCount();
  auto stillFrames = [&](int n)
  {
    for (int i = 0; i < n; ++i)
    {
      SSAOTest::RenderFloat(window, renderer, ssao);
    }
    std::printf("  %d render(s): %d traced frames (refinement frame %d), %d builds, %lld "
                "triangles\n",
      n, ssao->GetRayTracedFrames(), ssao->GetRefinementFrame(),
      ssao->GetRayTracingSceneBuildCount() - builds,
      static_cast<long long>(ssao->GetRayTracedTriangles()));
    return ssao->GetRayTracedFrames();
  };
  stillFrames(1); // the first render resets the clipping range: a new view
  ssao->ResetRefinement();
  Check(stillFrames(1) == 0, "the first render of a view shows the estimator");
  Check(stillFrames(3) == 3 && ssao->GetRayTracingSceneBuildCount() == builds + 1 &&
      ssao->GetRayTracedTriangles() == 4 + 32,
    "the still frames after it are traced; the hierarchy is built once (4 + 32 triangles)");
  const double e3 = ssao->GetRefinementError();
  stillFrames(5);
  const SSAOTest::FloatImage converged = SSAOTest::RenderFloat(window, renderer, ssao);
  const double e8 = ssao->GetRefinementError();
  std::printf("error estimate after 3 and 8 still frames: %.4f %.4f\n", e3, e8);
  Check(e3 > 0.0 && e8 > 0.0 && e8 < e3, "the error estimate falls with the frames");
  Check(ssao->GetConverged() && ssao->GetRayTracedFrames() == 8, "converged after 8");
  bool same = true;
  for (int i = 0; i < 20; ++i)
  {
    const SSAOTest::FloatImage again = SSAOTest::RenderFloat(window, renderer, ssao);
    same = same && again.RGBA == converged.RGBA;
  }
  Check(
    same && ssao->GetRayTracedFrames() == 8 && ssao->GetRayTracingSceneBuildCount() == builds + 1,
    "still frames after convergence change nothing and build nothing");

  renderer->GetActiveCamera()->Azimuth(1.0);
  Check(stillFrames(1) == 0 && stillFrames(2) == 2 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 1,
    "moving the camera restarts, without a new hierarchy");
  actor->GetProperty()->SetColor(0.3, 0.5, 0.7);
  Check(stillFrames(1) == 0 && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 1,
    "a prop's colour restarts, without a new hierarchy");
  actor->SetPosition(1.0, 0.0, 0.4);
  Check(stillFrames(1) == 0 && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 2,
    "moving a prop restarts, with a new hierarchy");
  plane->SetResolution(2, 2);
  Check(stillFrames(1) == 0 && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 3 && ssao->GetRayTracedTriangles() == 4 + 8,
    "a change of a prop's data restarts, with a new hierarchy");
  // An OSMesa window makes a new context on every resize, an X window never (as in
  // TestSSAORenderPassStress): the pass's objects go with the old context, and the hierarchy
  // is made again in the new one.
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  const vtkMTimeType context = glWindow->GetContextCreationTime();
  window->SetSize(window->GetSize()[0] - 20, window->GetSize()[1]);
  const bool restarted = stillFrames(1) == 0;
  const int newContext = glWindow->GetContextCreationTime() != context ? 1 : 0;
  Check(restarted && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 3 + newContext,
    "resizing restarts, without a new hierarchy (unless in a new context)");
  window->SetSize(window->GetSize()[0] + 20, window->GetSize()[1]);
  ssao->ReleaseGraphicsResources(window);
  Check(stillFrames(1) == 0 && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 4 + newContext,
    "after ReleaseGraphicsResources the hierarchy is made again");
  actor->VisibilityOff();
  Check(stillFrames(1) == 0 && stillFrames(1) == 1 &&
      ssao->GetRayTracingSceneBuildCount() == builds + 5 + newContext &&
      ssao->GetRayTracedTriangles() == 4,
    "hiding a prop takes its triangles out");
  actor->VisibilityOn();

  // sphere impostors: not triangles the tracer can hold; the estimator refines the view
  vtkNew<vtkSphereSource> centres;
  centres->SetRadius(0.0);
  centres->SetCenter(1.5, 0.5, 0.5);
  vtkNew<vtkOpenGLSphereMapper> impostors;
  impostors->SetInputConnection(centres->GetOutputPort());
  impostors->SetRadius(0.2);
  vtkNew<vtkActor> spheres;
  spheres->SetMapper(impostors);
  renderer->AddActor(spheres);
  Check(stillFrames(4) == 0 && ssao->GetRefinementFrame() >= 3,
    "a view with sphere impostors is refined by the estimator");
  renderer->RemoveActor(spheres);
  Check(stillFrames(2) == 1, "without them it is traced again");
  Check(SSAOTest::NoGLError(window, "ray-traced refinement"), "no GL error");
}

// A composite dataset: every leaf's triangles are traced.
void CheckComposite(vtkRenderWindow* window, vtkSSAOTestingRenderPass* ssao)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  for (unsigned int b = 0; b < 2; ++b)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(b + 1, b + 1); // 2 and 8 triangles
    plane->SetCenter(0.0, 0.0, 0.5 * b);
    plane->Update();
    blocks->SetBlock(b, plane->GetOutput());
  }
  vtkNew<vtkCompositePolyDataMapper> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  SSAOScenes::SetThreeQuarterView(renderer);
  InWindow inWindow(window, renderer);
  Converge(window, renderer, ssao, 2);
  std::printf("composite dataset: %d traced frames, %lld triangles\n", ssao->GetRayTracedFrames(),
    static_cast<long long>(ssao->GetRayTracedTriangles()));
  Check(ssao->GetRayTracedFrames() == 2 && ssao->GetRayTracedTriangles() == 10,
    "the leaves of a composite dataset are traced");
}

void CheckDrift(vtkSSAOTestingRenderPass* ssao)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 0.0, 1.0);
  AddCeilingScene(renderer, 0.5);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(48, 36);
  window->AddRenderer(renderer);
  ssao->SetRefinementRaysPerFrame(1);
  ssao->SetRefinementFrames(1000);
  ssao->ResetRefinement();
  double at250 = -1.0;
  SSAOTest::FloatImage image;
  int k = 0;
  do
  {
    image = SSAOTest::RenderFloat(window, renderer, ssao);
    if (ssao->GetRayTracedFrames() == 250)
    {
      at250 = MeanAO(image);
    }
  } while (++k <= 1002 && !(ssao->GetConverged() && ssao->GetRayTracedFrames() > 0));
  const double at1000 = MeanAO(image);
  std::printf("ceiling, 1 ray per frame: mean after 250 still frames %.5f, after 1000 %.5f "
              "(expected 0.25)\n",
    at250, at1000);
  Check(ssao->GetRayTracedFrames() == 1000 && std::fabs(at1000 - at250) <= 0.002 &&
      std::fabs(at1000 - 0.25) <= 0.002,
    "no drift of the mean over 1000 still frames");
  ssao->SetRefinementRaysPerFrame(4);
  ssao->ReleaseGraphicsResources(window);
}
}

int TestSSAORenderPassConverge(int argc, char* argv[])
{
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  ssao->SetRadius(1.0);
  ssao->ProgressiveRefinementOn();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  CheckPlane(window, ssao);
  CheckCorner(window, ssao);
  CheckCeiling(window, ssao);
  CheckRestarts(window, ssao);
  CheckComposite(window, ssao);
  CheckDrift(ssao);
  ssao->ReleaseGraphicsResources(window);

  // image test: a converged frame of the gyroid scene, composited
  vtkNew<vtkRenderer> renderer;
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkSSAOTestingRenderPass> pass;
  pass->ProgressiveRefinementOn();
  pass->SetRefinementFrames(64);
  renderer->SetPass(pass);
  vtkNew<vtkRenderWindow> imageWindow;
  imageWindow->SetSize(400, 300);
  imageWindow->AddRenderer(renderer);
  int renders = 0;
  while (!pass->GetConverged() && renders < 80)
  {
    imageWindow->Render();
    ++renders;
  }
  std::printf("gyroid: %d traced frames after %d renders, %lld triangles\n",
    pass->GetRayTracedFrames(), renders, static_cast<long long>(pass->GetRayTracedTriangles()));
  Check(pass->GetConverged() && pass->GetRayTracedFrames() == 64, "the gyroid view converges");
  const int result = SSAOTest::CompareWithBaseline(argc, argv, imageWindow);
  return SSAOTest::Finish(result);
}
