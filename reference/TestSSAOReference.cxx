// Validates the ray-traced AO reference against closed forms (binary visibility within R,
// cosine-weighted):
//  - an open plane: AO = 1 (no ray can be occluded);
//  - a floor point at distance d < R from a 90 degree wall: AO = 1 - (acos(a) - a sqrt(1-a^2))/pi,
//    a = d/R; AO = 1 for d >= R;
//  - a floor point under a parallel ceiling at height h < R: AO = (h/R)^2 (a ray at angle theta
//    from the normal escapes when h/cos(theta) > R, and cos^2(theta) is uniform under
//    cosine-weighted sampling).
// Tolerance: 0.015, three times the target standard error 0.005 of each estimate.
// Then images through perspective and parallel cameras: coverage, range, standard errors.
#include "SSAOReference.h"
#include "SSAOScenes.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
int passed = 0;
int failed = 0;

void Check(bool ok, const char* what, double value, double expected)
{
  std::printf("%s %s: %.5f (expected %.5f)\n", ok ? "ok    " : "FAILED", what, value, expected);
  (ok ? passed : failed)++;
}

double Estimate(const SSAOReference::Tracer& tracer, double x, double y, double z, double radius)
{
  SSAOReference::Options options;
  options.Radius = radius;
  const double p[3] = { x, y, z };
  const double n[3] = { 0, 0, 1 };
  return tracer.AmbientOcclusion(p, n, options);
}

void AddQuadAt(vtkRenderer* ren, double z, double half)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-half, -half, z);
  plane->SetPoint1(half, -half, z);
  plane->SetPoint2(-half, half, z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  ren->AddActor(actor);
}

void CheckImage(vtkRenderer* ren, double radius, bool parallel)
{
  ren->GetActiveCamera()->SetParallelProjection(parallel);
  SSAOReference::Tracer tracer(ren);
  SSAOReference::Options options;
  options.Radius = radius;
  const SSAOReference::Image image = tracer.Render(48, 36, options);
  long covered = 0;
  long occluded = 0;
  bool ok = true;
  for (std::size_t i = 0; i < image.AO.size(); ++i)
  {
    const float ao = image.AO[i];
    ok = ok && std::isfinite(ao) && ao >= 0.f && ao <= 1.f;
    if (image.Covered[i])
    {
      ++covered;
      occluded += ao < 0.8f ? 1 : 0;
      ok = ok && image.StdError[i] <= options.TargetStdError;
    }
    else
    {
      ok = ok && ao == 1.f;
    }
  }
  std::printf("%s camera: %ld of %zu pixels covered, %ld with AO < 0.8, %lld rays\n",
    parallel ? "parallel" : "perspective", covered, image.AO.size(), occluded,
    static_cast<long long>(image.Rays));
  Check(ok && covered > 0.5 * image.AO.size() && occluded > 20,
    parallel ? "parallel image: finite, in [0,1], SE <= 0.005, corner occluded"
             : "perspective image: finite, in [0,1], SE <= 0.005, corner occluded",
    static_cast<double>(covered) / image.AO.size(), 1.0);
}
}

int main()
{
  const double tolerance = 0.015;
  const double radius = 1.0;
  {
    vtkNew<vtkRenderer> ren;
    SSAOScenes::AddPlane(ren, 100.0);
    SSAOReference::Tracer tracer(ren);
    const double ao = Estimate(tracer, 0.3, -0.2, 0.0, radius);
    Check(ao == 1.0, "open plane", ao, 1.0);
  }
  {
    vtkNew<vtkRenderer> ren;
    SSAOScenes::AddCorner(ren, 100.0);
    SSAOReference::Tracer tracer(ren);
    for (double a : { 0.05, 0.2, 0.5, 0.8, 0.95, 1.2 })
    {
      const double expected =
        a < 1.0 ? 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI : 1.0;
      const double ao = Estimate(tracer, a * radius, 0.0, 0.0, radius);
      char what[64];
      std::snprintf(what, sizeof(what), "corner floor at d/R = %.2f", a);
      Check(std::fabs(ao - expected) <= tolerance, what, ao, expected);
    }
    ren->GetActiveCamera()->SetFocalPoint(1.0, 0.0, 0.5);
    ren->GetActiveCamera()->SetPosition(5.0, -1.0, 3.0);
    ren->GetActiveCamera()->SetViewUp(0, 0, 1);
    ren->GetActiveCamera()->SetParallelScale(1.5);
    CheckImage(ren, radius, false);
    CheckImage(ren, radius, true);
  }
  for (double h : { 0.3, 0.6, 0.9 })
  {
    vtkNew<vtkRenderer> ren;
    AddQuadAt(ren, 0.0, 100.0);
    AddQuadAt(ren, h * radius, 100.0);
    SSAOReference::Tracer tracer(ren);
    const double ao = Estimate(tracer, 0.0, 0.0, 0.0, radius);
    char what[64];
    std::snprintf(what, sizeof(what), "under a ceiling at h/R = %.1f", h);
    Check(std::fabs(ao - h * h) <= tolerance, what, ao, h * h);
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
