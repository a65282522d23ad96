// Numerical hard cases for vtkSSAORenderPass, against the ray-traced reference
// (SSAOReference.h) with the pass's own effective radius.
//
// Every case renders AO only, reads the output back in float (vtkSSAOFloatCapturePass) and
// asserts:
//  - every pixel finite, in [0, 1]; the background pixels exactly the background colour;
//  - no missing or black frame: the pass covers the pixels the reference covers (up to the
//    silhouette band), and the covered pixels are not uniformly dark;
//  - the AO error against the reference (RMSE over pixels covered in both and away from
//    silhouettes) within the case's bound, stated relative to the same scene at unit scale.
// The cases: the scene scaled by 1e-6 and 1e6, translated 1e7 from the origin, a near/far
// ratio of 1e-6, surfaces seen 85-89 degrees away from their normal, walls thinner than the
// radius, radii 100x larger and 100x smaller than the scene, features narrower than a pixel,
// silhouettes against the background, and parallel projections with extreme scales.
#include "SSAOReference.h"
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;
// with --images DIR, each case writes DIR/<case>.png: ours | reference | 2 |error|
std::string ImageDir;
// with --half-resolution / --horizon, every case runs with HalfResolution / the horizon method
bool HalfResolution = false;
bool HorizonMethod = false;
// with --horizon-preset SxN / --thin-occluder-compensation c: the horizon method's slices x
// steps and thickness heuristic (the pass's defaults otherwise)
int HorizonSlices = 0;
int HorizonSteps = 0;
double ThinOccluderCompensation = -1.0;
// with --bitmask T: the visibility bitmask with occluder thickness T (fraction of the radius)
// instead of the horizon method, same slices and steps
double OccluderThickness = -1.0;
// with --horizon-thickness T: the horizon method's solid slabs, T (fraction of the radius)
double HorizonThickness = -1.0;
// with --depth-peeled: DepthPeeledThickness (the slabs end at the second depth layer)
bool DepthPeeled = false;

// The command line's method settings, saved on construction and restored on destruction:
// for the checks below that set their own.
struct ScopedMethodSettings
{
  const bool SavedHorizonMethod = HorizonMethod;
  const double SavedOccluderThickness = OccluderThickness;
  const double SavedHorizonThickness = HorizonThickness;
  const bool SavedDepthPeeled = DepthPeeled;
  const int SavedHorizonSlices = HorizonSlices;
  const int SavedHorizonSteps = HorizonSteps;
  ~ScopedMethodSettings()
  {
    HorizonMethod = this->SavedHorizonMethod;
    OccluderThickness = this->SavedOccluderThickness;
    HorizonThickness = this->SavedHorizonThickness;
    DepthPeeled = this->SavedDepthPeeled;
    HorizonSlices = this->SavedHorizonSlices;
    HorizonSteps = this->SavedHorizonSteps;
  }
};

// One window for all cases (one X connection, one context), each case's renderer in turn.
vtkRenderWindow* Window()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(Width, Height);
  }
  return window;
}

// Renders `ren` alone in the shared window with `pass`, read back in float.
SSAOTest::FloatImage RenderAlone(vtkRenderer* ren, vtkSSAORenderPass* pass)
{
  vtkRenderWindow* window = Window();
  pass->SetHalfResolution(HalfResolution);
  if (HorizonMethod)
  {
    pass->SetMethodToHorizon();
    if (OccluderThickness > 0.0)
    {
      pass->SetMethodToVisibilityBitmask();
      pass->SetOccluderThickness(OccluderThickness);
    }
    if (HorizonSlices > 0)
    {
      pass->SetHorizonSlices(HorizonSlices);
      pass->SetHorizonSteps(HorizonSteps);
    }
    if (ThinOccluderCompensation >= 0.0)
    {
      pass->SetThinOccluderCompensation(ThinOccluderCompensation);
    }
    if (HorizonThickness >= 0.0)
    {
      pass->SetHorizonThickness(HorizonThickness);
    }
    pass->SetDepthPeeledThickness(DepthPeeled);
  }
  window->GetRenderers()->RemoveAllItems();
  window->AddRenderer(ren);
  SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, ren, pass);
  pass->ReleaseGraphicsResources(window);
  window->RemoveRenderer(ren);
  return image;
}

struct Measure
{
  bool Valid = false;   // finite, in range, background exact, frame present and not black
  bool Compared() const { return this->Valid && this->Interior >= 100; }
  double RMSE = 0.0;    // against the reference, interior pixels
  double Bias = 0.0;    // mean signed error, interior pixels
  long Interior = 0;    // pixels compared
  double MeanAO = 0.0;  // over the pass's covered pixels
  double Radius = 0.0;  // effective radius used
  double NoAORMSE = 0.0; // of AO = 1 everywhere (plain VTK), same pixels
  long Silhouette = 0;  // covered pixels next to the background
  double SilhouetteSum2 = 0.0;
  double SilhouetteRMSE() const
  {
    return this->Silhouette ? std::sqrt(this->SilhouetteSum2 / this->Silhouette) : 0.0;
  }
};

// Replaces every actor's input by a copy transformed in double precision (the points of a
// scene 1e7 from the origin do not fit in float).
void TransformScene(vtkRenderer* ren, vtkTransform* transform)
{
  vtkActorCollection* actors = ren->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    mapper->Update();
    vtkNew<vtkPolyData> input;
    input->DeepCopy(mapper->GetInput());
    vtkNew<vtkTransformPolyDataFilter> filter;
    filter->SetInputData(input);
    filter->SetTransform(transform);
    filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    filter->Update();
    vtkNew<vtkPolyData> output;
    output->DeepCopy(filter->GetOutput());
    mapper->SetInputData(output);
  }
}

void MakeScene(vtkRenderer* ren, const std::function<void(vtkRenderer*)>& build,
  vtkTransform* transform)
{
  build(ren);
  if (transform)
  {
    TransformScene(ren, transform);
  }
  SSAOScenes::MakeAmbientWhite(ren);
  ren->SetBackground(1, 0, 1);
  ren->ResetCamera();
  SSAOScenes::SetThreeQuarterView(ren);
}

void WriteImages(const std::string& name, const SSAOTest::FloatImage& image,
  const SSAOReference::Image& ref)
{
  vtkNew<vtkImageData> out;
  out->SetDimensions(3 * Width, Height, 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* px = static_cast<unsigned char*>(out->GetScalarPointer());
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * Width + x;
      const float* p = image.At(x, y);
      const bool bg = SSAOTest::IsMagentaBackground(p);
      const float values[3] = { p[0], ref.AO[i],
        std::min(1.f, 2.f * std::fabs(p[0] - ref.AO[i])) };
      for (int k = 0; k < 3; ++k)
      {
        unsigned char* c = px + 3 * (static_cast<size_t>(y) * 3 * Width + k * Width + x);
        const bool background = k == 0 ? bg : !ref.Covered[i];
        const auto g = static_cast<unsigned char>(std::lround(255.f * values[k]));
        c[0] = background ? 255 : g;
        c[1] = background ? 0 : g;
        c[2] = background ? 255 : g;
      }
    }
  }
  std::string file = name;
  for (char& c : file)
  {
    c = std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((ImageDir + "/" + file + ".png").c_str());
  writer->SetInputData(out);
  writer->Write();
}

Measure Run(vtkRenderer* ren, vtkSSAORenderPass* pass, const std::string& name)
{
  Measure m;
  pass->SetOutputModeToAmbientOcclusion();
  const SSAOTest::FloatImage image = RenderAlone(ren, pass);
  m.Radius = pass->GetEffectiveRadius();
  if (image.Width != Width || image.Height != Height || !SSAOTest::AllFiniteInUnitRange(image))
  {
    std::printf("  no valid float image\n");
    return m;
  }

  SSAOReference::Tracer tracer(ren);
  SSAOReference::Options options;
  options.Radius = m.Radius;
  options.TargetStdError = 0.01; // adds at most 0.01 in quadrature to the RMSE
  const SSAOReference::Image ref = tracer.Render(Width, Height, options);
  if (!ImageDir.empty())
  {
    WriteImages(name, image, ref);
  }

  double bounds[6];
  ren->ComputeVisiblePropBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  long covered = 0;
  long refCovered = 0;
  long missing = 0; // covered in the reference, background in ours, away from silhouettes
  long badBackground = 0;
  double sumAO = 0.0;
  double sum = 0.0;
  double sum2 = 0.0;
  double noAOSum2 = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * Width + x;
      const float* p = image.At(x, y);
      const bool background = p[0] == 1.f && p[1] == 0.f && p[2] == 1.f;
      const bool gray = p[0] == p[1] && p[1] == p[2];
      if (!background && !gray)
      {
        ++badBackground; // neither the exact background colour nor an AO gray level
      }
      // interior: covered in the reference with all 8 neighbours less than 2 % of the scene's
      // size deeper or closer (scale-free, independent of the radius and clipping range)
      bool interior = x > 0 && y > 0 && x < Width - 1 && y < Height - 1 && ref.Covered[i];
      bool silhouette = false;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nx = std::min(std::max(x + dx, 0), Width - 1);
          const int ny = std::min(std::max(y + dy, 0), Height - 1);
          const size_t j = static_cast<size_t>(ny) * Width + nx;
          const bool near = ref.Covered[j] && ref.Covered[i] &&
            std::fabs(ref.Depth[j] - ref.Depth[i]) < 0.02 * diagonal;
          interior = interior && near;
          silhouette = silhouette || (ref.Covered[i] && !ref.Covered[j]);
        }
      }
      if (silhouette && !background)
      {
        const double e = p[0] - ref.AO[i];
        m.SilhouetteSum2 += e * e;
        ++m.Silhouette;
      }
      refCovered += ref.Covered[i] ? 1 : 0;
      if (!background)
      {
        ++covered;
        sumAO += p[0];
      }
      if (interior && background)
      {
        ++missing;
      }
      if (interior && !background)
      {
        const double e = p[0] - ref.AO[i];
        sum += e;
        sum2 += e * e;
        noAOSum2 += (1.0 - ref.AO[i]) * (1.0 - ref.AO[i]);
        ++m.Interior;
      }
    }
  }
  m.MeanAO = covered ? sumAO / covered : 0.0;
  m.RMSE = m.Interior ? std::sqrt(sum2 / m.Interior) : 0.0;
  m.Bias = m.Interior ? sum / m.Interior : 0.0;
  m.NoAORMSE = m.Interior ? std::sqrt(noAOSum2 / m.Interior) : 0.0;
  const bool present = covered > 0 && covered >= 0.95 * refCovered && missing <= refCovered / 100;
  const bool notBlack = m.MeanAO > 0.3;
  m.Valid = present && notBlack && badBackground == 0;
  std::printf("  radius %.4g, %ld covered (reference %ld, %ld missing), %ld off-background "
              "colours, mean AO %.4f, %ld compared: RMSE %.4f (no AO %.4f), bias %+.4f; %ld "
              "silhouette pixels: RMSE %.4f\n",
    m.Radius, covered, refCovered, missing, badBackground, m.MeanAO, m.Interior, m.RMSE,
    m.NoAORMSE, m.Bias, m.Silhouette, m.SilhouetteRMSE());
  return m;
}

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "ok    " : "FAILED", what.c_str());
  failures += ok ? 0 : 1;
}

// A variant of a scene: a similarity transform of its points, a clipping range, a projection.
struct Variant
{
  std::string Name;
  double Scale = 1.0;
  double Offset = 0.0;       // added to x, y and z
  double NearFarRatio = 0.0; // > 0: clipping range (ratio * far, far), far = 2 x the default
  bool Parallel = false;
};

Measure RunVariant(const std::string& sceneName, const std::function<void(vtkRenderer*)>& build,
  const Variant& v, double radiusFactor = 0.0)
{
  std::printf("%s, %s\n", sceneName.c_str(), v.Name.c_str());
  vtkNew<vtkTransform> transform;
  transform->Translate(v.Offset, v.Offset, v.Offset);
  transform->Scale(v.Scale, v.Scale, v.Scale);
  vtkNew<vtkRenderer> ren;
  MakeScene(ren, build, transform);
  vtkCamera* camera = ren->GetActiveCamera();
  if (v.Parallel)
  {
    camera->ParallelProjectionOn();
    ren->ResetCamera(); // parallel scale from the bounds: scales with the scene
  }
  if (v.NearFarRatio > 0.0)
  {
    double range[2];
    camera->GetClippingRange(range);
    camera->SetClippingRange(v.NearFarRatio * 2.0 * range[1], 2.0 * range[1]);
  }
  vtkNew<vtkSSAORenderPass> pass;
  if (radiusFactor > 0.0)
  {
    double b[6];
    ren->ComputeVisiblePropBounds(b);
    const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
      (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    pass->SetRadius(radiusFactor * diagonal);
  }
  return Run(ren, pass, sceneName + " " + v.Name);
}

// Pins narrower than a pixel on a plate, in the three-quarter view: rasterised as broken
// lines of single pixels, many with no neighbour on the same surface.
void AddPins(vtkRenderer* ren)
{
  auto add = [ren](double x0, double x1, double y0, double y1, double z0, double z1) {
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(x0, x1, y0, y1, z0, z1);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    ren->AddActor(actor);
  };
  add(-4, 4, -3, 3, -0.2, 0); // plate
  for (int i = 0; i < 12; ++i)
  {
    for (int j = 0; j < 9; ++j)
    {
      const double x = -3.3 + 0.6 * i;
      const double y = -2.4 + 0.6 * j;
      add(x - 0.01, x + 0.01, y - 0.01, y + 0.01, 0, 0.8); // 0.02 wide: 0.4 pixel
    }
  }
}
}

int main(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--images" && i + 1 < argc)
    {
      ImageDir = argv[++i];
    }
    else if (std::string(argv[i]) == "--half-resolution")
    {
      HalfResolution = true;
    }
    else if (std::string(argv[i]) == "--horizon")
    {
      HorizonMethod = true;
    }
    else if (std::string(argv[i]) == "--horizon-preset" && i + 1 < argc &&
      std::sscanf(argv[i + 1], "%dx%d", &HorizonSlices, &HorizonSteps) == 2)
    {
      ++i;
    }
    else if (std::string(argv[i]) == "--thin-occluder-compensation" && i + 1 < argc)
    {
      ThinOccluderCompensation = std::atof(argv[++i]);
    }
    else if (std::string(argv[i]) == "--horizon-thickness" && i + 1 < argc)
    {
      HorizonMethod = true;
      HorizonThickness = std::atof(argv[++i]);
    }
    else if (std::string(argv[i]) == "--depth-peeled")
    {
      HorizonMethod = true;
      DepthPeeled = true;
    }
    else if (std::string(argv[i]) == "--bitmask" && i + 1 < argc && std::atof(argv[i + 1]) > 0.0)
    {
      HorizonMethod = true;
      OccluderThickness = std::atof(argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--images DIR] [--half-resolution] [--horizon] [--horizon-preset SxN] "
        "[--thin-occluder-compensation c] [--horizon-thickness T] [--depth-peeled] "
        "[--bitmask T]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  vtkNew<vtkSSAORenderPass> defaults;
  std::printf("settings: %s, %s resolution",
    HorizonMethod ? "horizon method" : "hemisphere kernel", HalfResolution ? "half" : "full");
  if (OccluderThickness > 0.0)
  {
    std::printf(" visibility bitmask, thickness %g", OccluderThickness);
  }
  if (HorizonMethod)
  {
    std::printf(" %dx%d, thin-occluder compensation %g",
      HorizonSlices > 0 ? HorizonSlices : defaults->GetHorizonSlices(),
      HorizonSlices > 0 ? HorizonSteps : defaults->GetHorizonSteps(),
      ThinOccluderCompensation >= 0.0 ? ThinOccluderCompensation
                                      : defaults->GetThinOccluderCompensation());
    std::printf(", horizon thickness %g%s",
      HorizonThickness >= 0.0 ? HorizonThickness : defaults->GetHorizonThickness(),
      DepthPeeled ? ", depth-peeled" : "");
  }
  std::printf("\n");

  // 1. Invariance. AO is invariant under similarity transforms and does not depend on the
  // clipping range, so in every variant the error may exceed the same scene's error at unit
  // scale only by the noise of the two reference images (standard error 0.01 per pixel):
  // bound unit RMSE + 0.01. The automatic radius must scale with the scene.
  // Scenes: spheres on a plane, and walls thinner than the radius (fins 0.05 thick, radius
  // 0.59).
  struct Scene
  {
    std::string Name;
    std::function<void(vtkRenderer*)> Build;
  };
  const std::vector<Scene> scenes = { { "spheres", SSAOScenes::AddSpheresOnPlane },
    { "thin walls", SSAOScenes::AddThinWalled } };
  std::vector<Variant> variants(8);
  variants[0].Name = "scaled by 1e-6";
  variants[0].Scale = 1e-6;
  variants[1].Name = "scaled by 1e6";
  variants[1].Scale = 1e6;
  variants[2].Name = "translated by 1e7";
  variants[2].Offset = 1e7;
  variants[3].Name = "scaled by 1e-6, translated by 1";
  variants[3].Scale = 1e-6;
  variants[3].Offset = 1.0;
  variants[4].Name = "near/far 1e-6";
  variants[4].NearFarRatio = 1e-6;
  variants[5].Name = "parallel, scaled by 1e-6";
  variants[5].Scale = 1e-6;
  variants[5].Parallel = true;
  variants[6].Name = "parallel, scaled by 1e6";
  variants[6].Scale = 1e6;
  variants[6].Parallel = true;
  variants[7].Name = "parallel, near/far 1e-6";
  variants[7].NearFarRatio = 1e-6;
  variants[7].Parallel = true;
  Measure spheresUnit;
  for (const Scene& scene : scenes)
  {
    Measure unit[2];
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      Variant v;
      v.Name = parallel ? "parallel, unit scale" : "unit scale";
      v.Parallel = parallel != 0;
      unit[parallel] = RunVariant(scene.Name, scene.Build, v);
      Check(unit[parallel].Compared(), scene.Name + ", " + v.Name + ": valid frame");
    }
    if (scene.Name == "spheres")
    {
      spheresUnit = unit[0];
    }
    for (const Variant& v : variants)
    {
      const Measure& u = unit[v.Parallel ? 1 : 0];
      const Measure m = RunVariant(scene.Name, scene.Build, v);
      char what[256];
      std::snprintf(what, sizeof(what), "%s, %s: valid, RMSE %.4f <= unit-scale RMSE %.4f + 0.01",
        scene.Name.c_str(), v.Name.c_str(), m.RMSE, u.RMSE);
      Check(m.Compared() && m.RMSE <= u.RMSE + 0.01, what);
      std::snprintf(what, sizeof(what), "%s, %s: radius %.6g = %.6g x unit-scale radius",
        scene.Name.c_str(), v.Name.c_str(), m.Radius, v.Scale);
      Check(std::fabs(m.Radius / (v.Scale * u.Radius) - 1.0) < 1e-6, what);
    }
  }

  // 2. Silhouettes against the background (unit-scale spheres): no halo into the background
  // (asserted in every case: background pixels keep the exact background colour) and the
  // band of covered pixels next to the background no worse than the interior.
  Check(spheresUnit.Silhouette > 100 && spheresUnit.SilhouetteRMSE() <= spheresUnit.RMSE,
    "silhouettes: band RMSE <= interior RMSE");

  // 3. Radii 100x larger and 100x smaller than the scene (its bounds' diagonal). A radius
  // beyond the diagonal sees the same occluders, so the pass uses the diagonal; the error
  // must stay below that of no AO at all. A radius of 1 % of the scene: AO close to 1
  // everywhere, and still closer to the reference than no AO.
  {
    Variant v;
    v.Name = "radius 100 x scene";
    const Measure big = RunVariant("spheres", SSAOScenes::AddSpheresOnPlane, v, 100.0);
    Check(big.Compared() && std::fabs(big.Radius / (10.0 * spheresUnit.Radius) - 1.0) < 1e-9,
      "radius 100 x scene: valid, effective radius = scene diagonal");
    Check(big.RMSE < big.NoAORMSE, "radius 100 x scene: RMSE below that of no AO");
    v.Name = "radius scene / 100";
    const Measure small = RunVariant("spheres", SSAOScenes::AddSpheresOnPlane, v, 0.01);
    Check(small.Compared() && small.RMSE < small.NoAORMSE,
      "radius scene / 100: valid, RMSE below that of no AO");
  }

  // 4. Thin walls (fins thinner than the radius): the screen-space depth buffer sees them as
  // infinitely thick, which must not darken the gaps beyond the reference (signed bias
  // >= -0.02) and the error must stay below that of no AO.
  {
    Variant v;
    v.Name = "unit scale";
    const Measure m = RunVariant("thin walls", SSAOScenes::AddThinWalled, v);
    Check(m.Compared() && m.Bias >= -0.02 && m.RMSE < m.NoAORMSE,
      "thin walls: valid, signed bias >= -0.02, RMSE below that of no AO");
  }

  // 4b. The same thin walls with the visibility bitmask (thickness 0.5 of the radius) and the
  // horizon method, both 4 slices x 16 steps (the bitmask's documented minimum is 8 steps: with
  // fewer, its samples are too sparse to cover surfaces): the bitmask lets light through the
  // fins, so its error must be lower, and its bias must stay within the same bound (>= -0.02:
  // it must not darken the gaps beyond the reference either).
  {
    Measure horizon, bitmask;
    {
      ScopedMethodSettings saved;
      HorizonSlices = 4;
      HorizonSteps = 16;
      Variant v;
      v.Name = "unit scale, horizon method";
      HorizonMethod = true;
      OccluderThickness = -1.0;
      horizon = RunVariant("thin walls", SSAOScenes::AddThinWalled, v);
      v.Name = "unit scale, visibility bitmask";
      OccluderThickness = 0.5;
      bitmask = RunVariant("thin walls", SSAOScenes::AddThinWalled, v);
    }
    Check(horizon.Compared() && bitmask.Compared() && bitmask.RMSE < horizon.RMSE &&
        bitmask.Bias >= -0.02,
      "thin walls: the visibility bitmask's RMSE below the horizon method's, signed bias >= "
      "-0.02");
  }

  // 4c. Closed solids (the benchmark's molecule cluster), horizon method 3x4: the solid slabs
  // (HorizonThickness 0.5) add the occlusion of the atoms' hidden sides, which the search
  // drops where their visible fronts lie beyond the radius. Measured at 640x360 on the
  // benchmark: 0.097 -> 0.060; here the slabs must cut the error by at least a fifth and
  // bring the (bright) bias closer to zero, and stay invariant at 1e-6 scale (unit RMSE +
  // 0.01, as in 1.).
  {
    Measure plainHorizon, withSlabs, scaled;
    {
      ScopedMethodSettings saved;
      HorizonMethod = true;
      OccluderThickness = -1.0;
      DepthPeeled = false;
      HorizonSlices = 3;
      HorizonSteps = 4;
      Variant v;
      v.Name = "unit scale, horizon method";
      HorizonThickness = 0.0;
      plainHorizon = RunVariant("molecule", SSAOScenes::AddMolecule, v);
      v.Name = "unit scale, horizon method, solid slabs 0.5";
      HorizonThickness = 0.5;
      withSlabs = RunVariant("molecule", SSAOScenes::AddMolecule, v);
      v.Name = "scaled by 1e-6, horizon method, solid slabs 0.5";
      v.Scale = 1e-6;
      scaled = RunVariant("molecule", SSAOScenes::AddMolecule, v);
    }
    char what[256];
    std::snprintf(what, sizeof(what),
      "molecule: solid slabs RMSE %.4f <= 0.8 x without (%.4f), |bias| %.4f < %.4f",
      withSlabs.RMSE, plainHorizon.RMSE, std::fabs(withSlabs.Bias), std::fabs(plainHorizon.Bias));
    Check(plainHorizon.Compared() && withSlabs.Compared() &&
        withSlabs.RMSE <= 0.8 * plainHorizon.RMSE &&
        std::fabs(withSlabs.Bias) < std::fabs(plainHorizon.Bias),
      what);
    std::snprintf(what, sizeof(what),
      "molecule, solid slabs, scaled by 1e-6: RMSE %.4f <= unit-scale RMSE %.4f + 0.01",
      scaled.RMSE, withSlabs.RMSE);
    Check(scaled.Compared() && scaled.RMSE <= withSlabs.RMSE + 0.01, what);
  }

  // 4d. The slabs with the second depth layer (DepthPeeledThickness), horizon 3x4, slabs
  // capped at 2 R. On the thin walls they end at each wall's back face, so they must darken
  // the gaps less than constant slabs 4 times shallower (0.5 R): |bias| at most 0.7 x theirs
  // (measured -0.062 against -0.115). They cannot meet the walls' bias bound: slabs only add
  // occluders, and the horizon search already takes every front within R as infinitely deep
  // (bias -0.011 without slabs); light through thin walls is the visibility bitmask's job. On
  // the molecule they end at each atom's back and must keep the error at most 0.8 x that of
  // the horizon method without slabs, as 4c.
  {
    Measure plainMolecule, constantWalls, walls, molecule;
    {
      ScopedMethodSettings saved;
      HorizonMethod = true;
      OccluderThickness = -1.0;
      HorizonSlices = 3;
      HorizonSteps = 4;
      Variant v;
      v.Name = "unit scale, horizon method";
      HorizonThickness = 0.0;
      DepthPeeled = false;
      plainMolecule = RunVariant("molecule", SSAOScenes::AddMolecule, v);
      v.Name = "unit scale, horizon method, slabs 0.5";
      HorizonThickness = 0.5;
      constantWalls = RunVariant("thin walls", SSAOScenes::AddThinWalled, v);
      v.Name = "unit scale, horizon method, depth-peeled slabs 2";
      HorizonThickness = 2.0;
      DepthPeeled = true;
      walls = RunVariant("thin walls", SSAOScenes::AddThinWalled, v);
      molecule = RunVariant("molecule", SSAOScenes::AddMolecule, v);
    }
    char what[256];
    std::snprintf(what, sizeof(what),
      "thin walls, depth-peeled slabs 2: |bias| %.4f <= 0.7 x that of constant slabs 0.5 "
      "(%.4f); RMSE %.4f below that of no AO",
      std::fabs(walls.Bias), std::fabs(constantWalls.Bias), walls.RMSE);
    Check(constantWalls.Compared() && walls.Compared() &&
        std::fabs(walls.Bias) <= 0.7 * std::fabs(constantWalls.Bias) &&
        walls.RMSE < walls.NoAORMSE,
      what);
    std::snprintf(what, sizeof(what),
      "molecule, depth-peeled slabs: RMSE %.4f <= 0.8 x without slabs (%.4f)", molecule.RMSE,
      plainMolecule.RMSE);
    Check(plainMolecule.Compared() && molecule.Compared() &&
        molecule.RMSE <= 0.8 * plainMolecule.RMSE,
      what);
  }

  // 5. Features narrower than a pixel (0.4 pixel wide pins): valid frame, no NaN from
  // normals rebuilt on isolated pixels, error below that of no AO. And a scene shrunk to
  // a few pixels by a parallel scale 20 x the scene, and a view 1e-3 of the scene wide: valid,
  // nothing missing, error no worse than no AO.
  {
    Variant v;
    v.Name = "unit scale";
    const Measure m = RunVariant("sub-pixel pins", AddPins, v);
    Check(m.Compared() && m.RMSE < m.NoAORMSE, "sub-pixel pins: valid, RMSE below that of no AO");
  }
  for (double zoom : { 0.05, 1e3 })
  {
    std::printf("spheres, parallel, parallel scale / %g\n", zoom);
    vtkNew<vtkRenderer> ren;
    MakeScene(ren, SSAOScenes::AddSpheresOnPlane, nullptr);
    ren->GetActiveCamera()->ParallelProjectionOn();
    ren->ResetCamera();
    ren->GetActiveCamera()->Zoom(zoom);
    vtkNew<vtkSSAORenderPass> pass;
    const Measure m = Run(ren, pass, "parallel zoom " + std::to_string(zoom));
    char what[128];
    if (zoom < 1.0)
    {
      // a few pixels, none of them away from the silhouette: valid and present (above)
      std::snprintf(
        what, sizeof(what), "parallel scale x %g: valid, every pixel present", 1 / zoom);
      Check(m.Valid, what);
    }
    else
    {
      std::snprintf(what, sizeof(what), "parallel scale / %g: valid, RMSE <= RMSE of no AO", zoom);
      Check(m.Compared() && m.RMSE <= m.NoAORMSE, what);
    }
  }

  // 6. Grazing angles: an open plane seen 85-89 degrees away from its normal, perspective and
  // parallel. Closed form AO = 1; the tolerance of TestSSAORenderPassFlatPlane (>= 0.99)
  // holds at every pixel.
  for (bool parallel : { false, true })
  {
    for (double angle : { 85.0, 87.0, 89.0 })
    {
      vtkNew<vtkRenderer> ren;
      SSAOScenes::AddPlane(ren, 100.0);
      SSAOScenes::MakeAmbientWhite(ren);
      ren->SetBackground(1, 0, 1);
      vtkCamera* camera = ren->GetActiveCamera();
      const double a = vtkMath::RadiansFromDegrees(angle);
      camera->SetFocalPoint(0, 0, 0);
      camera->SetPosition(0, -10.0 * std::sin(a), 10.0 * std::cos(a));
      camera->SetViewUp(0, 0, 1);
      camera->SetParallelProjection(parallel);
      camera->SetParallelScale(2.0);
      ren->ResetCameraClippingRange();
      vtkNew<vtkSSAORenderPass> pass;
      pass->SetRadius(1.0);
      pass->SetOutputModeToAmbientOcclusion();
      const SSAOTest::FloatImage image = RenderAlone(ren, pass);
      long count = 0;
      double minimum = 1.0;
      for (int i = 0; i < Width * Height; ++i)
      {
        const float* p = &image.RGBA[4 * static_cast<size_t>(i)];
        if (!SSAOTest::IsMagentaBackground(p))
        {
          ++count;
          minimum = std::min<double>(minimum, p[0]);
        }
      }
      char what[128];
      std::snprintf(what, sizeof(what),
        "plane at %g degrees (%s): %ld pixels, min AO %.5f >= 0.99", angle,
        parallel ? "parallel" : "perspective", count, minimum);
      Check(SSAOTest::AllFiniteInUnitRange(image) && count > 500 && minimum >= 0.99, what);
    }
  }

  Window()->Finalize();
  std::printf("%d failed\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
