// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: the AO does not depend on the scene's absolute size. AO is scale-invariant
// (the radius follows the bounds), so one scene (a plane, a sphere resting on it and a box,
// bounding diagonal 5.7) scaled by 1e-20, 1e-6, 1e6, 1e20 and 1e30 (its points multiplied in
// double precision, its unit normals kept), seen by the camera scaled with it, must give the
// image it gives at size 1: for the three methods, in perspective and parallel projection,
// with the estimator's and the ray-traced refinement (8 still frames), in AO-only output and
// composited. Before the pass computed in units of its radius (vtkSSAOFrame::Unit) the
// horizon method, the bitmask and both refinements rendered the AO black from a size of 1e19
// (squares of lengths overflow float) and over-occluded from 1e-15 down (they underflow).
// Read back at 8 bits: at every pixel within 1 level of size 1's (one rounding: the scaled
// positions differ from size 1's by float rounding of about 1e-7 relative, which moves a few
// values across a quantisation step), the background at the same pixels, and the scene at
// size 1 must show occlusion (some AO pixel below 0.6) so that equal images mean something.
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAORenderPass.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
const double Scales[] = { 1e-20, 1e-6, 1e6, 1e20, 1e30 };

// The scene at size 1, with point normals.
vtkSmartPointer<vtkPolyData> UnitScene()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, -2, 0);
  plane->SetPoint1(2, -2, 0);
  plane->SetPoint2(-2, 2, 0);
  plane->SetResolution(20, 20);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, 0.5);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkCubeSource> box;
  box->SetCenter(1.0, 0.2, 0.4);
  box->SetXLength(0.6);
  box->SetYLength(0.6);
  box->SetZLength(0.8);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkAppendPolyData> append;
  append->AddInputConnection(plane->GetOutputPort());
  append->AddInputConnection(sphere->GetOutputPort());
  append->AddInputConnection(triangles->GetOutputPort());
  append->Update();
  vtkSmartPointer<vtkPolyData> scene = vtkSmartPointer<vtkPolyData>::New();
  scene->DeepCopy(append->GetOutput());
  return scene;
}

// The scene scaled by s: points multiplied in double precision (then stored as floats, as a
// file of that size holds them), the unit normals as they are.
vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* unit, double s)
{
  vtkSmartPointer<vtkPolyData> scene = vtkSmartPointer<vtkPolyData>::New();
  scene->DeepCopy(unit);
  vtkPoints* points = scene->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, s * p[0], s * p[1], s * p[2]);
  }
  points->Modified();
  return scene;
}

struct Config
{
  std::string Name;
  int Method;
  int Refinement; // -1: none, else the RefinementMethod
  bool Parallel;
  bool Composite;
};

SSAOTest::FloatImage Render(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkPolyDataMapper* mapper, vtkPolyData* unit, double s, const Config& config)
{
  vtkSmartPointer<vtkPolyData> scene =
    s == 1.0 ? vtkSmartPointer<vtkPolyData>(unit) : Scaled(unit, s);
  mapper->SetInputData(scene);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(1.0 * s, -3.0 * s, 2.5 * s);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelProjection(config.Parallel);
  renderer->ResetCamera();
  // (scaled with the scene: VTK's own ResetCameraClippingRange of a parallel projection
  // clips small scenes away, with or without the pass)
  camera->SetClippingRange(6.0 * s, 18.0 * s);
  const int frames = config.Refinement >= 0 ? 8 : 1;
  for (int i = 0; i < frames; ++i)
  {
    window->Render();
  }
  return SSAOTest::GrabWindow(window);
}

void CheckConfig(vtkRenderWindow* window, vtkRenderer* renderer, vtkPolyDataMapper* mapper,
  vtkPolyData* unit, const Config& config)
{
  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetMethod(config.Method);
  if (!config.Composite)
  {
    ssao->SetOutputModeToAmbientOcclusion();
  }
  if (config.Refinement >= 0)
  {
    ssao->ProgressiveRefinementOn();
    ssao->SetRefinementMethod(config.Refinement);
    ssao->SetRefinementFrames(8);
  }
  renderer->SetPass(ssao);
  const SSAOTest::FloatImage reference = Render(window, renderer, mapper, unit, 1.0, config);
  int foreground = 0;
  float darkest = 1.f;
  for (int y = 0; y < reference.Height; ++y)
  {
    for (int x = 0; x < reference.Width; ++x)
    {
      const float* p = reference.At(x, y);
      if (!SSAOTest::IsMagentaBackground(p))
      {
        ++foreground;
        darkest = std::min(darkest, p[0]);
      }
    }
  }
  const int pixels = reference.Width * reference.Height;
  SSAOTest::Check(foreground > pixels / 5,
    config.Name + ": the scene covers over a fifth of the image at size 1 (" +
      std::to_string(foreground) + " of " + std::to_string(pixels) + " pixels)");
  if (!config.Composite)
  {
    SSAOTest::Check(darkest < 0.6f,
      config.Name + ": the scene shows occlusion at size 1 (darkest AO " + std::to_string(darkest) +
        ")");
  }
  for (double s : Scales)
  {
    const SSAOTest::FloatImage image = Render(window, renderer, mapper, unit, s, config);
    float worst = 0.f;
    int differing = 0;
    for (std::size_t i = 0; i < image.RGBA.size(); ++i)
    {
      const float d = std::fabs(image.RGBA[i] - reference.RGBA[i]);
      worst = std::max(worst, d);
      differing += d > 0.f ? 1 : 0;
    }
    char what[256];
    std::snprintf(what, sizeof(what),
      "%s at size %g: the same image as at size 1 (largest difference %.0f levels, %d "
      "channel values differ)",
      config.Name.c_str(), s, worst * 255.f, differing);
    SSAOTest::Check(worst <= 1.5f / 255.f && SSAOTest::SameCoverage(image, reference), what);
  }
  renderer->SetPass(nullptr);
  ssao->ReleaseGraphicsResources(window);
  SSAOTest::Check(SSAOTest::NoGLError(window, config.Name.c_str()), config.Name + ": no GL error");
}
}

int TestSSAORenderPassScale(int, char*[])
{
  vtkSmartPointer<vtkPolyData> unit = UnitScene();
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 0.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(240, 180);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  const Config configs[] = {
    { "horizon", vtkSSAORenderPass::Horizon, -1, false, false },
    { "horizon, parallel", vtkSSAORenderPass::Horizon, -1, true, false },
    { "horizon, composited", vtkSSAORenderPass::Horizon, -1, false, true },
    { "hemisphere", vtkSSAORenderPass::Hemisphere, -1, false, false },
    { "visibility bitmask", vtkSSAORenderPass::VisibilityBitmask, -1, false, false },
    { "horizon, estimator refinement", vtkSSAORenderPass::Horizon,
      vtkSSAORenderPass::EstimatorRefinement, false, false },
    { "horizon, ray-traced refinement", vtkSSAORenderPass::Horizon,
      vtkSSAORenderPass::RayTracedRefinement, false, false },
    { "horizon, ray-traced refinement, parallel", vtkSSAORenderPass::Horizon,
      vtkSSAORenderPass::RayTracedRefinement, true, false },
  };
  for (const Config& config : configs)
  {
    CheckConfig(window, renderer, mapper, unit, config);
  }
  return SSAOTest::Finish();
}
