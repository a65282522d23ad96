// SPDX-License-Identifier: BSD-3-Clause
// What stands behind a prop's surface, decided per prop (SolidDetection) or set with the
// SOLID() key. One variant per case, each with its baseline (AO only, magenta background),
// and numeric checks on the exact read-back AO of the horizon method with its default
// slabs (I), of the same without slabs (HorizonThickness 0, I0) and with every prop solid
// (SolidDetection off):
//  - closed: a closed sphere on a plane is solid: its slabs darken the plane around it
//    (I < I0 on >= 100 pixels, by up to >= 0.05) and never brighten (slabs only add occluders
//    and the denoiser's weights do not depend on the AO); still frames classify nothing,
//    modifying the sphere's source classifies it again, changing HorizonThickness does not;
//  - open, hole, nonmanifold: a dome on the plane, a sphere with a hole at the bottom, a sphere
//  with a fin
//    inside: shells, I == I0 exactly, while every-prop-solid would have darkened (the case
//    is not shell-like by accident);
//  - composite: the four in one vtkMultiBlockDataSet (vtkSSAOCompositeMapper): one
//    block is not solid, so the prop is a shell, I == I0;
//  - override: SOLID() = 0 on the closed sphere and SOLID() = 1 on the sphere with the hole
//    give exactly the image of the two swapped without keys;
//  - measured: the slabs of a closed sphere end at its hidden side, measured in the G-buffer's
//    draw (BackFaceDepth, the default): the image differs from the assumed slabs' (BackFaceDepth
//    off) on >= 100 pixels; the same sphere wound inward (its hidden side front-facing) gives
//    the same image to within 2e-3 (rasterisation's rounding), and so does the sphere mirrored in
//    its data and mirrored back by its actor's matrix (the winding seen on screen turned twice), to
//    within 1e-4 (the matrices' rounding); the pass reads the winding, so a sign error in either
//    rule shows.
//  - culled: the G-buffer draw culls a detected closed solid's hidden side where it can never
//    show; the same sphere keyed SOLID() 1 (never culled) gives exactly the same composite
//    and AO, seen from outside, with the property culling its front faces (its inside shown),
//    from a camera inside it, and beside an image slice seen from behind (a draw without the
//    pass's hooks, which must not inherit the culling).
#include "vtkSSAOSolidFixtures.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "SSAOScenes.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkSSAOCompat.h" // for vtkSSAOCompositeMapper
#include VTKSSAO_COMPOSITE_MAPPER_HEADER
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using SSAOTest::Check;
namespace Fix = SSAOSolidFixtures;

namespace
{
constexpr int Width = 320;
constexpr int Height = 240;

vtkActor* AddMesh(vtkRenderer* ren, vtkDataObject* data, double dx, int solidKey = -1)
{
  vtkNew<vtkActor> actor;
  if (vtkMultiBlockDataSet::SafeDownCast(data))
  {
    vtkNew<vtkSSAOCompositeMapper> mapper;
    mapper->SetInputDataObject(data);
    actor->SetMapper(mapper);
  }
  else
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputDataObject(data);
    actor->SetMapper(mapper);
  }
  actor->SetPosition(dx, 0.0, 0.0);
  actor->GetProperty()->SetColor(0.9, 0.8, 0.7);
  if (solidKey >= 0)
  {
    vtkNew<vtkInformation> keys;
    keys->Set(vtkSSAOTestingRenderPass::SOLID(), solidKey);
    actor->SetPropertyKeys(keys);
  }
  ren->AddActor(actor);
  return actor;
}

void SetView(vtkRenderer* ren)
{
  ren->SetBackground(1.0, 0.0, 1.0);
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0.6);
  camera->SetPosition(2.0, -6.0, 4.5);
  camera->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  camera->Zoom(1.9);
  ren->ResetCameraClippingRange();
}

struct Difference
{
  long Darker = 0; // pixels darker by more than a grey level
  float MaxDarker = 0.f;
  float MaxBrighter = 0.f;
};

Difference Compare(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  Difference d;
  for (size_t i = 0; i + 3 < a.RGBA.size(); i += 4)
  {
    const float delta = b.RGBA[i] - a.RGBA[i]; // > 0: a darker than b
    d.Darker += delta > 1.f / 255.f ? 1 : 0;
    d.MaxDarker = std::max(d.MaxDarker, delta);
    d.MaxBrighter = std::max(d.MaxBrighter, -delta);
  }
  return d;
}

// The default pass (AO only), without slabs, and with every prop solid.
struct Renders
{
  SSAOTest::FloatImage Default, NoSlabs, AllSolid;
};

Renders RenderThree(vtkRenderWindow* window, vtkRenderer* ren, vtkSSAOTestingRenderPass* pass)
{
  Renders r;
  r.Default = SSAOTest::RenderFloat(window, ren, pass);
  vtkNew<vtkSSAOTestingRenderPass> noSlabs;
  noSlabs->SetOutputModeToAmbientOcclusion();
  noSlabs->SetMethodToHorizon();
  noSlabs->SetHorizonThickness(0.0);
  r.NoSlabs = SSAOTest::RenderFloat(window, ren, noSlabs);
  noSlabs->ReleaseGraphicsResources(window);
  vtkNew<vtkSSAOTestingRenderPass> allSolid;
  allSolid->SetOutputModeToAmbientOcclusion();
  allSolid->SetMethodToHorizon();
  allSolid->SetSolidDetection(false);
  r.AllSolid = SSAOTest::RenderFloat(window, ren, allSolid);
  allSolid->ReleaseGraphicsResources(window);
  return r;
}

// Largest absolute difference of the two images' AO.
float MaxDifference(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  const Difference d = Compare(a, b);
  return std::max(d.MaxDarker, d.MaxBrighter);
}

// BackFaceDepth: the closed sphere on the plane, as it is, wound inward, and mirrored twice.
void CheckMeasured(vtkRenderWindow* window, vtkRenderer* ren, vtkSSAOTestingRenderPass* pass)
{
  SSAOScenes::AddPlane(ren, 4.0);
  vtkActor* sphere = AddMesh(ren, Fix::ClosedSphere(), 0.0);
  SetView(ren);
  const SSAOTest::FloatImage measured = SSAOTest::RenderFloat(window, ren, pass);
  Check(SSAOTest::AllFiniteInUnitRange(measured), "measured: finite, in [0, 1]");
  pass->SetBackFaceDepth(false);
  const SSAOTest::FloatImage assumed = SSAOTest::RenderFloat(window, ren, pass);
  pass->SetBackFaceDepth(true);
  const Difference d = Compare(measured, assumed);
  std::printf("measured against assumed slabs: %ld darker, max darker %.5f, max brighter %.5f\n",
    d.Darker, d.MaxDarker, d.MaxBrighter);
  Check(d.Darker >= 100 && d.MaxDarker >= 0.05,
    "measured: the sphere's slabs reach its hidden side, deeper than the assumed ones");

  // wound inward, normals too (what VTK shades like the original): the hidden side is the
  // front-facing one
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(Fix::ClosedSphere());
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  reverse->Update();
  vtkSmartPointer<vtkPolyData> original =
    vtkPolyData::SafeDownCast(sphere->GetMapper()->GetInputDataObject(0, 0));
  vtkPolyDataMapper::SafeDownCast(sphere->GetMapper())->SetInputData(reverse->GetOutput());
  const SSAOTest::FloatImage inward = SSAOTest::RenderFloat(window, ren, pass);
  std::printf(
    "inward-wound against outward: max difference %.6f\n", MaxDifference(inward, measured));
  // (not bit for bit: the reversed triangles are interpolated from their vertices in another
  // order, which moves depth and normals by float rounding, 0.0005 here; a hidden side taken
  // for the visible one would measure no depth and differ as the assumed slabs do, by 0.4)
  Check(
    MaxDifference(inward, measured) <= 2e-3f, "measured: an inward-wound solid, the same image");

  // mirrored in x by the data (wound inward as the classifier sees it) and back by the actor
  vtkNew<vtkTransform> mirror;
  mirror->Scale(-1.0, 1.0, 1.0);
  vtkNew<vtkTransformFilter> mirrored;
  mirrored->SetInputData(original);
  mirrored->SetTransform(mirror);
  mirrored->Update();
  vtkPolyDataMapper::SafeDownCast(sphere->GetMapper())->SetInputData(mirrored->GetPolyDataOutput());
  sphere->SetScale(-1.0, 1.0, 1.0);
  const SSAOTest::FloatImage twice = SSAOTest::RenderFloat(window, ren, pass);
  std::printf(
    "mirrored twice against the original: max difference %.6f\n", MaxDifference(twice, measured));
  Check(MaxDifference(twice, measured) <= 1e-4f,
    "measured: mirrored by the data and by the actor's matrix, the same image");
  sphere->SetScale(1.0, 1.0, 1.0);
  vtkPolyDataMapper::SafeDownCast(sphere->GetMapper())->SetInputData(original);
}

// Largest difference of any channel between two read-backs (inf where they do not match).
float MaxChannelDifference(const SSAOTest::FloatImage& a, const SSAOTest::FloatImage& b)
{
  if (a.Width != b.Width || a.Height != b.Height || a.RGBA.size() != b.RGBA.size())
  {
    return HUGE_VALF;
  }
  float d = 0.f;
  for (size_t i = 0; i < a.RGBA.size(); ++i)
  {
    const float e = std::fabs(a.RGBA[i] - b.RGBA[i]);
    d = std::isnan(e) ? HUGE_VALF : std::max(d, e);
  }
  return d;
}

// The closed sphere on the plane, detected (its hidden side culled where it never shows) and
// keyed SOLID() 1 (never culled), in four situations; the image must not change.
void CheckCulled(vtkRenderWindow* window, vtkRenderer* ren, vtkSSAOTestingRenderPass* pass)
{
  SSAOScenes::AddPlane(ren, 4.0);
  vtkActor* sphere = AddMesh(ren, Fix::ClosedSphere(), 0.0);
  SetView(ren);
  vtkNew<vtkSSAOTestingRenderPass> composite; // the composite, colour included, as users get it
  vtkNew<vtkInformation> solid;
  solid->Set(vtkSSAOTestingRenderPass::SOLID(), 1);
  auto same = [&](const std::string& what)
  {
    for (vtkSSAOTestingRenderPass* p : { pass, composite.GetPointer() })
    {
      sphere->SetPropertyKeys(nullptr);
      const SSAOTest::FloatImage detected = SSAOTest::RenderFloat(window, ren, p);
      sphere->SetPropertyKeys(solid);
      const SSAOTest::FloatImage keyed = SSAOTest::RenderFloat(window, ren, p);
      sphere->SetPropertyKeys(nullptr);
      const bool ao = p == pass;
      std::printf("culled, %s (%s): max difference to the keyed solid %g\n", what.c_str(),
        ao ? "AO" : "composite", MaxChannelDifference(detected, keyed));
      Check(SSAOTest::AllFiniteInUnitRange(detected), "culled, " + what + ": finite, in [0, 1]");
      Check(MaxChannelDifference(detected, keyed) == 0.f,
        "culled, " + what + (ao ? ", AO" : ", composite") + ": exactly the unculled solid's image");
    }
  };
  same("seen from outside");
  sphere->GetProperty()->FrontfaceCullingOn();
  same("its front faces culled by its property");
  sphere->GetProperty()->FrontfaceCullingOff();
  vtkCamera* camera = ren->GetActiveCamera();
  const vtkNew<vtkCamera> outside;
  outside->DeepCopy(camera);
  camera->SetPosition(0.2, -0.3, 1.1); // inside the unit sphere centred at (0, 0, 1)
  camera->SetFocalPoint(0.0, 1.0, 0.9);
  camera->SetClippingRange(0.01, 20.0);
  same("the camera inside it");
  camera->DeepCopy(outside);
  // an image slice behind the sphere, seen from its back (its quad wound clockwise on screen)
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 1);
  image->SetSpacing(0.5, 0.5, 1.0);
  image->SetOrigin(-2.0, -2.0, 0.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::fill_n(static_cast<unsigned char*>(image->GetScalarPointer()), 64, 200);
  vtkNew<vtkImageActor> slice;
  slice->GetMapper()->SetInputData(image);
  slice->SetOrientation(90.0, 0.0, 0.0); // upright, in the x-z plane
  slice->SetPosition(0.0, 2.5, 0.0);     // behind the sphere from the camera
  slice->SetScale(-1.0, 1.0, 1.0);       // seen from its back
  ren->AddActor(slice);
  same("beside an image slice seen from behind");
}

void CheckShell(const Renders& r, const std::string& what)
{
  const Difference d = Compare(r.Default, r.NoSlabs);
  std::printf("%s against no slabs: %ld darker, max darker %.5f, max brighter %.5f\n", what.c_str(),
    d.Darker, d.MaxDarker, d.MaxBrighter);
  Check(
    d.MaxDarker == 0.f && d.MaxBrighter == 0.f, what + ": a shell, exactly the AO without slabs");
  const Difference all = Compare(r.AllSolid, r.NoSlabs);
  std::printf("%s, every prop solid, against no slabs: %ld darker\n", what.c_str(), all.Darker);
  Check(all.Darker >= 100, what + ": as a solid it would have been darker (the case can tell)");
}
}

int TestSSAORenderPassSolids(int argc, char* argv[])
{
  const std::string variant = argc > 1 && argv[1][0] != '-' ? argv[1] : "closed";
  std::printf("variant '%s'\n", variant.c_str());
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Width, Height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  vtkNew<vtkSSAOTestingRenderPass> pass;
  pass->SetOutputModeToAmbientOcclusion();
  pass->SetMethodToHorizon();

  if (variant == "measured")
  {
    CheckMeasured(window, ren, pass);
  }
  else if (variant == "culled")
  {
    CheckCulled(window, ren, pass);
  }
  else if (variant == "override")
  {
    SSAOScenes::AddPlane(ren, 4.0);
    AddMesh(ren, Fix::ClosedSphere(), -1.5, 0);
    AddMesh(ren, Fix::SphereWithHole(), 1.5, 1);
    SetView(ren);
    const Renders keyed = RenderThree(window, ren, pass);
    vtkNew<vtkRenderer> swapped;
    SSAOScenes::AddPlane(swapped, 4.0);
    AddMesh(swapped, Fix::SphereWithHole(), -1.5);
    AddMesh(swapped, Fix::ClosedSphere(), 1.5);
    SetView(swapped);
    window->RemoveRenderer(ren);
    window->AddRenderer(swapped);
    vtkNew<vtkSSAOTestingRenderPass> other;
    other->SetOutputModeToAmbientOcclusion();
    other->SetMethodToHorizon();
    const SSAOTest::FloatImage plain = SSAOTest::RenderFloat(window, swapped, other);
    other->ReleaseGraphicsResources(window);
    window->RemoveRenderer(swapped);
    window->AddRenderer(ren);
    const Difference d = Compare(keyed.Default, plain);
    std::printf("keys against the swapped meshes: max darker %.5f, max brighter %.5f\n",
      d.MaxDarker, d.MaxBrighter);
    // To 5e-3, not exactly: the keyed mesh's hole (a missing cap) leaves its hidden side
    // unmeasured along the eye rays through it, and a slab there keeps the assumed depth
    // (0.25 R, often too short to come within R) where the closed sphere's ends at its
    // measured hidden side and hides its chord (0.0024 brighter at most; the images were equal
    // while any slab that reached within R only raised the horizon to its entry).
    Check(d.MaxDarker <= 5e-3f && d.MaxBrighter <= 5e-3f,
      "SOLID() 0 / 1: the detected shell / solid of the swapped meshes");
    Check(Compare(keyed.Default, keyed.NoSlabs).Darker >= 100, "SOLID() 1: slabs");
  }
  else
  {
    SSAOScenes::AddPlane(ren, variant == "composite" ? 7.0 : 4.0);
    vtkNew<vtkSphereSource> source; // closed: a pipeline, to modify it below
    source->SetRadius(1.0);
    source->SetCenter(0.0, 0.0, 1.0);
    source->SetThetaResolution(32);
    source->SetPhiResolution(16);
    if (variant == "closed")
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.9, 0.8, 0.7);
      ren->AddActor(actor);
    }
    else if (variant == "open")
    {
      AddMesh(ren, Fix::OpenDome(1.0, 0.0), 0.0); // resting on the plane
    }
    else if (variant == "hole")
    {
      AddMesh(ren, Fix::SphereWithHole(), 0.0);
    }
    else if (variant == "nonmanifold")
    {
      AddMesh(ren, Fix::NonManifoldSphere(), 0.0);
    }
    else if (variant == "composite")
    {
      AddMesh(ren, Fix::OneOfEach(), 0.0);
    }
    else
    {
      std::printf("unknown variant\n");
      return EXIT_FAILURE;
    }
    SetView(ren);
    const Renders r = RenderThree(window, ren, pass);
    Check(SSAOTest::AllFiniteInUnitRange(r.Default), variant + ": finite, in [0, 1]");
    if (variant == "closed")
    {
      const Difference d = Compare(r.Default, r.NoSlabs);
      std::printf("closed against no slabs: %ld darker, max darker %.5f, max brighter %.5f\n",
        d.Darker, d.MaxDarker, d.MaxBrighter);
      Check(d.Darker >= 100 && d.MaxDarker >= 0.05, "closed: solid, its slabs darken the plane");
      Check(d.MaxBrighter <= 1e-5f, "closed: slabs never brighten");
      // the cache: the plane and the sphere were classified once; still frames add nothing
      const int first = pass->GetSolidClassificationCount();
      const double thickness = pass->GetHorizonThickness();
      SSAOTest::RenderFloat(window, ren, pass);
      pass->SetHorizonThickness(0.4);
      SSAOTest::RenderFloat(window, ren, pass);
      std::printf("classifications: %d after the first frame, %d after two more\n", first,
        pass->GetSolidClassificationCount());
      Check(first == 2 && pass->GetSolidClassificationCount() == 2,
        "closed: two datasets classified once, still frames and uniforms classify nothing");
      source->SetRadius(0.9);
      SSAOTest::RenderFloat(window, ren, pass);
      SSAOTest::RenderFloat(window, ren, pass);
      Check(pass->GetSolidClassificationCount() == 3,
        "closed: a modified dataset is classified again, once");
      pass->SetHorizonThickness(thickness); // the baseline below: the default slabs
      source->SetRadius(1.0);
    }
    else
    {
      CheckShell(r, variant);
    }
  }
  Check(SSAOTest::NoGLError(window, "after the frames"), variant + ": no GL error");
  ren->SetPass(pass);
  window->Render();
  const int image = SSAOTest::CompareWithBaseline(argc, argv, window);
  pass->ReleaseGraphicsResources(window);
  return SSAOTest::Finish(image);
}
