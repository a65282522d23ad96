// Speed against error: plain VTK, VTK's vtkSSAOPass (kernel 16/32/64/128, blur off/on) and
// vtkSSAORenderPass quality settings, on procedural scenes, against the ray-traced reference
// (reference/SSAOReference.h) with the same radius.
//
//   SSAOAccuracyBenchmark [--size WxH] [--frames N] [--warmup N] [--out DIR] [--scenes a,b]
//
// For each scene and configuration: median ms/frame over N frames after the warm-up (all
// configurations of a scene in one window-per-configuration run, timed round-robin), and the
// AO-only error against the reference over pixels covered in both and not on a silhouette
// (RMSE, mean signed bias, 95th percentile of the absolute error). VTK's pass is read through
// its composite with every actor white, ambient 1, diffuse 0, specular 0, where the colour
// equals its AO factor. Writes DIR/accuracy.csv, DIR/accuracy.md and, per scene,
// DIR/<scene>.png: vtkSSAORenderPass | vtkSSAOPass | reference | |error| of ours (black 0,
// white >= 0.5). scripts/plot-accuracy.py draws the error-against-time plots from the CSV.
#include "SSAOReference.h"
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"

#include "vtkCamera.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOPass.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkPointData.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  std::string Name;
  std::function<void(vtkRenderer*)> Build;
  bool Parallel;
};

struct Config
{
  std::string Name;
  std::string Family; // plain, vtkSSAOPass, vtkSSAORenderPass, vtkSSAORenderPass horizon
  int Kernel;         // kernel size; slices for the horizon method
  bool Blur;
  int Steps = 0;      // horizon method: steps per side of a slice
  bool Box = false;   // vtkSSAORenderPass: box filter instead of the bilateral denoiser
  bool Half = false;  // vtkSSAORenderPass: HalfResolution
  bool Bitmask = false; // horizon family: the VisibilityBitmask method
  double Slabs = 0.0;   // horizon method: HorizonThickness (solid slabs), 0 = off
  bool Peeled = false;  // horizon method: DepthPeeledThickness (slabs end at the layer behind)
  std::string Label() const
  {
    return this->Steps ? std::to_string(this->Kernel) + "x" + std::to_string(this->Steps)
                       : std::to_string(this->Kernel);
  }
};

struct Run
{
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderPass> Pass;
  std::vector<double> Times;
  std::vector<float> AO;      // gray level / 255 per pixel
  std::vector<bool> Covered;  // not the magenta background
};

// RMSE and mean signed error of `ao` against the reference `ref` over the pixels where `mask`
// and `covered` hold. With per-pixel standard errors `noise` (an estimate's own noise,
// independent of its error, adds its square to the expected squared error), the mean squared
// standard error is subtracted: the RMSE of the noise-free estimate.
struct Errors
{
  double RMSE = 0.0;
  double Bias = 0.0;
};

template <class Covered>
Errors MeasureErrors(const std::vector<float>& ao, const Covered& covered,
  const std::vector<float>& ref, const std::vector<bool>& mask,
  const std::vector<float>* noise = nullptr)
{
  double sum = 0.0;
  double sum2 = 0.0;
  double noise2 = 0.0;
  long count = 0;
  for (size_t i = 0; i < ref.size(); ++i)
  {
    if (mask[i] && covered[i])
    {
      const double e = ao[i] - ref[i];
      sum += e;
      sum2 += e * e;
      noise2 += noise ? static_cast<double>((*noise)[i]) * (*noise)[i] : 0.0;
      ++count;
    }
  }
  Errors errors;
  if (count)
  {
    errors.RMSE = std::sqrt(std::max(0.0, (sum2 - noise2) / count));
    errors.Bias = sum / count;
  }
  return errors;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

void Grab(Run& run)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(run.Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  const size_t n = static_cast<size_t>(image->GetNumberOfPoints());
  run.AO.resize(n);
  run.Covered.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    const unsigned char* c = p + 3 * i;
    run.Covered[i] = !(c[0] == 255 && c[1] == 0 && c[2] == 255);
    run.AO[i] = c[1] / 255.f; // gray: R = G = B
  }
}

// The scene's renderer as every configuration sees it: magenta background, white actors
// lit by ambient light only (their colour is the AO factor), the scene's projection.
vtkSmartPointer<vtkRenderer> MakeSceneRenderer(const Scene& scene)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1.0, 0.0, 1.0);
  scene.Build(renderer);
  SSAOScenes::MakeAmbientWhite(renderer);
  renderer->GetActiveCamera()->SetParallelProjection(scene.Parallel);
  renderer->ResetCameraClippingRange();
  return renderer;
}

vtkSmartPointer<vtkImageData> GrayImage(const std::vector<float>& values,
  const std::vector<bool>& covered, int w, int h, bool errorMap)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < values.size(); ++i)
  {
    if (!covered[i])
    {
      p[3 * i] = 255;
      p[3 * i + 1] = 0;
      p[3 * i + 2] = 255;
      continue;
    }
    const float v = errorMap ? std::min(1.f, 2.f * values[i]) : values[i];
    const auto g = static_cast<unsigned char>(std::lround(255.f * std::max(0.f, std::min(1.f, v))));
    p[3 * i] = p[3 * i + 1] = p[3 * i + 2] = g;
  }
  return image;
}

// The parts of a comma-separated list.
std::vector<std::string> SplitList(const std::string& list)
{
  std::vector<std::string> parts;
  std::stringstream stream(list);
  std::string part;
  while (std::getline(stream, part, ','))
  {
    parts.push_back(part);
  }
  return parts;
}
}

int main(int argc, char* argv[])
{
  int width = 640;
  int height = 360;
  int frames = 20;
  int warmup = 3;
  std::string out = "accuracy";
  std::string only;
  std::string onlyConfigs;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc &&
      std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2 && width > 0 && height > 0)
    {
      ++i;
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--warmup") && i + 1 < argc)
    {
      warmup = std::max(0, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--scenes") && i + 1 < argc)
    {
      only = std::string(",") + argv[++i] + ",";
    }
    else if (!std::strcmp(argv[i], "--configs") && i + 1 < argc)
    {
      onlyConfigs = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size WxH] [--frames N] [--warmup N] [--out DIR] [--scenes a,b,...]"
        " [--configs a,b,...]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  vtksys::SystemTools::MakeDirectory(out);

  const std::vector<Scene> scenes = {
    { "molecule", SSAOScenes::AddMolecule, false },
    { "isosurface", SSAOScenes::AddGyroidScene, false },
    { "terrain", SSAOScenes::AddTerrain, false },
    { "porous", SSAOScenes::AddPorousSolid, false },
    { "thin-walled", SSAOScenes::AddThinWalled, false },
    { "isosurface-parallel", SSAOScenes::AddGyroidScene, true },
  };
  std::vector<Config> configs = { { "plain VTK (no AO)", "plain", 0, false } };
  for (int k : { 16, 32, 64, 128 })
  {
    for (bool blur : { false, true })
    {
      configs.push_back({ "vtkSSAOPass kernel " + std::to_string(k) + (blur ? ", blur" : ""),
        "vtkSSAOPass", k, blur });
    }
  }
  for (int k : { 8, 16, 32, 64 })
  {
    configs.push_back({ "vtkSSAORenderPass kernel " + std::to_string(k) + ", blur",
      "vtkSSAORenderPass", k, true });
  }
  configs.push_back({ "vtkSSAORenderPass kernel 16, no blur", "vtkSSAORenderPass", 16, false });
  {
    Config c{ "vtkSSAORenderPass kernel 16, box filter", "vtkSSAORenderPass box", 16, true };
    c.Box = true;
    configs.push_back(c);
  }
  // horizon method (GTAO) presets, slices x steps, at full and at half resolution (one
  // shading point per 2x2 pixels, joint-bilateral upsampling), and the hemisphere kernel at
  // half resolution
  using Preset = std::pair<int, int>;
  for (bool half : { false, true })
  {
    const std::vector<Preset> presets = half
      ? std::vector<Preset>{ { 32, 0 }, { 3, 4 }, { 4, 8 }, { 4, 16 }, { 4, 32 }, { 2, 16 },
          { 2, 32 }, { 2, 64 } }
      : std::vector<Preset>{ { 2, 3 }, { 3, 4 }, { 4, 8 } };
    for (const Preset& preset : presets)
    {
      const bool horizon = preset.second > 0;
      Config c{ horizon ? "vtkSSAORenderPass horizon " + std::to_string(preset.first) + "x" +
            std::to_string(preset.second) + ", blur"
                        : "vtkSSAORenderPass kernel " + std::to_string(preset.first) + ", blur",
        std::string("vtkSSAORenderPass") + (horizon ? " horizon" : "") + (half ? " half" : ""),
        preset.first, true };
      c.Name += half ? ", half resolution" : "";
      c.Steps = preset.second;
      c.Half = half;
      configs.push_back(c);
    }
  }
  // the visibility bitmask (horizon slices, thickness-limited occluders), at half resolution
  for (int steps : { 8, 16, 32 })
  {
    Config c{ "vtkSSAORenderPass bitmask 4x" + std::to_string(steps) + ", blur, half resolution",
      "vtkSSAORenderPass bitmask half", 4, true };
    c.Steps = steps;
    c.Half = true;
    c.Bitmask = true;
    configs.push_back(c);
  }
  // the horizon method with solid slabs T R deep behind every sample (HorizonThickness): not
  // a height field, and for scenes of closed solids
  struct SlabPreset
  {
    int Slices, Steps;
    bool Half;
    double Thickness;
    bool Peeled;
  };
  // (with the second depth layer the thickness only caps the measured depth)
  for (const SlabPreset& preset : std::vector<SlabPreset>{ { 3, 4, false, 1.0, false },
         { 3, 4, true, 0.5, false }, { 3, 4, true, 1.0, false }, { 2, 16, true, 0.5, false },
         { 2, 32, true, 0.5, false }, { 3, 4, true, 1.0, true }, { 2, 16, true, 2.0, true },
         { 2, 32, true, 2.0, true } })
  {
    const bool half = preset.Half;
    char slabs[48];
    std::snprintf(slabs, sizeof(slabs), ", slabs %g%s", preset.Thickness,
      preset.Peeled ? " peeled" : "");
    Config c{ "vtkSSAORenderPass horizon " + std::to_string(preset.Slices) + "x" +
        std::to_string(preset.Steps) + slabs + ", blur" + (half ? ", half resolution" : ""),
      std::string("vtkSSAORenderPass ") + (preset.Peeled ? "peeled" : "slabs") +
        (half ? " half" : ""),
      preset.Slices, true };
    c.Steps = preset.Steps;
    c.Half = half;
    c.Slabs = preset.Thickness;
    c.Peeled = preset.Peeled;
    configs.push_back(c);
  }
  if (!onlyConfigs.empty())
  {
    // keep plain VTK (the read-out check), vtkSSAOPass (the criteria) and the configurations
    // whose names contain one of the parts
    std::vector<Config> kept;
    for (const Config& c : configs)
    {
      bool keep = c.Family == "plain" || c.Family == "vtkSSAOPass";
      for (const std::string& part : SplitList(onlyConfigs))
      {
        keep = keep || c.Name.find(part) != std::string::npos;
      }
      if (keep)
      {
        kept.push_back(c);
      }
    }
    configs = kept;
  }

  std::ofstream csv(out + "/accuracy.csv");
  csv << "scene,configuration,family,kernel,blur,median_ms,rmse,bias,p95,pixels,band_rmse\n";
  std::ofstream progressiveCsv(out + "/progressive.csv");
  progressiveCsv << "scene,configuration,frames,rmse,bias\n";
  std::ofstream heightFieldCsv(out + "/heightfield.csv");
  heightFieldCsv << "scene,rmse,bias\n";
  std::ostringstream md;
  md << "# Speed against error: vtkSSAORenderPass and VTK's vtkSSAOPass\n\n"
     << width << "x" << height << ", median of " << frames << " frames after " << warmup
     << " warm-up frames (round-robin, one window per configuration), Mesa llvmpipe. Error of "
        "the AO factor against the ray-traced reference (binary visibility within R, cosine-"
        "weighted, standard error < 0.005 per pixel) with the same radius R = 10 % of the "
        "scene's bounding diagonal, over pixels covered in both and not on a silhouette. The "
        "silhouette-band RMSE is taken over the covered pixels within 3 pixels of a depth "
        "discontinuity or the coverage's edge (where a blur bleeds). vtkSSAORenderPass "
        "configurations use the bilateral denoiser unless marked \"box filter\". The "
        "height-field AO is the same ray-traced AO for the height field of the visible "
        "surface (a ray is occluded where it passes behind a visible point within R): what an "
        "estimator that reads one depth layer as a height field would compute without "
        "sampling error, so its error is that of the height-field assumption.\n";

  for (const Scene& scene : scenes)
  {
    if (!only.empty() && only.find("," + scene.Name + ",") == std::string::npos)
    {
      continue;
    }
    std::printf("== scene %s\n", scene.Name.c_str());
    std::fflush(stdout);
    std::vector<Run> runs(configs.size());
    double radius = 1.0;
    for (size_t c = 0; c < configs.size(); ++c)
    {
      Run& run = runs[c];
      run.Renderer = MakeSceneRenderer(scene);
      double b[6];
      run.Renderer->ComputeVisiblePropBounds(b);
      radius = 0.1 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                       (b[5] - b[4]) * (b[5] - b[4]));
      const Config& config = configs[c];
      if (config.Family == "vtkSSAOPass")
      {
        vtkNew<vtkSSAOPass> pass;
        vtkNew<vtkRenderStepsPass> steps;
        pass->SetDelegatePass(steps);
        pass->SetRadius(radius);
        pass->SetBias(0.01 * radius / 0.5); // its default bias relative to its default radius
        pass->SetKernelSize(config.Kernel);
        pass->SetBlur(config.Blur);
        run.Pass = pass;
      }
      else if (config.Family.rfind("vtkSSAORenderPass", 0) == 0)
      {
        vtkNew<vtkSSAORenderPass> pass;
        pass->SetRadius(radius);
        if (config.Steps)
        {
          pass->SetMethod(config.Bitmask ? vtkSSAORenderPass::VisibilityBitmask
                                         : vtkSSAORenderPass::Horizon);
          pass->SetHorizonSlices(config.Kernel);
          pass->SetHorizonSteps(config.Steps);
          pass->SetHorizonThickness(config.Slabs);
          pass->SetDepthPeeledThickness(config.Peeled);
        }
        else
        {
          pass->SetKernelSize(config.Kernel);
        }
        pass->SetBlur(config.Blur);
        if (config.Box)
        {
          pass->SetDenoiserToBox();
        }
        pass->SetHalfResolution(config.Half);
        pass->SetOutputModeToAmbientOcclusion();
        run.Pass = pass;
      }
      run.Renderer->SetPass(run.Pass);
      run.Window = vtkSmartPointer<vtkRenderWindow>::New();
      run.Window->SetOffScreenRendering(1);
      run.Window->SetMultiSamples(0);
      run.Window->SetSize(width, height);
      run.Window->AddRenderer(run.Renderer);
      for (int f = 0; f < warmup + 1; ++f)
      {
        run.Window->Render();
        run.Window->WaitForCompletion();
      }
      Grab(run);
    }
    for (int f = 0; f < frames; ++f)
    {
      for (Run& run : runs)
      {
        const auto t0 = std::chrono::steady_clock::now();
        run.Window->Render();
        run.Window->WaitForCompletion();
        const auto t1 = std::chrono::steady_clock::now();
        run.Times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
    }
    std::printf("  timed %d rounds of %zu configurations; tracing the reference\n", frames,
      configs.size());
    std::fflush(stdout);

    SSAOReference::Tracer tracer(runs[0].Renderer);
    SSAOReference::Options options;
    options.Radius = radius;
    const auto t0 = std::chrono::steady_clock::now();
    const SSAOReference::Image ref = tracer.Render(width, height, options);
    const double traceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  reference: %zu triangles, %lld rays, %.1f s\n", tracer.GetNumberOfTriangles(),
      static_cast<long long>(ref.Rays), traceSeconds);
    // Height-field AO: the same AO for the height field of the visible surface, the
    // assumption of the horizon method, without sampling error. Standard error 0.01 per pixel
    // (the marching costs more than a ray cast); its noise is taken out of its RMSE below.
    SSAOReference::Options heightFieldOptions = options;
    heightFieldOptions.TargetStdError = 0.01;
    const auto t1 = std::chrono::steady_clock::now();
    const SSAOReference::Image heightField =
      tracer.RenderHeightField(width, height, heightFieldOptions);
    std::printf("  height-field AO: %lld rays, %.1f s\n",
      static_cast<long long>(heightField.Rays),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());

    // pixels to compare: covered in the reference, not within one pixel of a silhouette
    const size_t n = ref.AO.size();
    std::vector<bool> interior(n, false);
    for (int y = 1; y < height - 1; ++y)
    {
      for (int x = 1; x < width - 1; ++x)
      {
        const size_t i = static_cast<size_t>(y) * width + x;
        bool ok = ref.Covered[i] != 0;
        for (int dy = -1; dy <= 1 && ok; ++dy)
        {
          for (int dx = -1; dx <= 1 && ok; ++dx)
          {
            const size_t j = i + dy * width + dx;
            ok = ref.Covered[j] && std::fabs(ref.Depth[j] - ref.Depth[i]) < 0.05 * ref.Depth[i];
          }
        }
        interior[i] = ok;
      }
    }
    // silhouette band: covered pixels within 3 pixels of a covered pixel that is not interior
    // (a depth discontinuity or the edge of the coverage)
    std::vector<bool> band(n, false);
    for (int y = 0; y < height; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        const size_t i = static_cast<size_t>(y) * width + x;
        if (!ref.Covered[i])
        {
          continue;
        }
        for (int dy = -3; dy <= 3 && !band[i]; ++dy)
        {
          for (int dx = -3; dx <= 3 && !band[i]; ++dx)
          {
            const int nx = x + dx;
            const int ny = y + dy;
            if (nx > 0 && ny > 0 && nx < width - 1 && ny < height - 1)
            {
              const size_t j = static_cast<size_t>(ny) * width + nx;
              band[i] = ref.Covered[j] && !interior[j];
            }
          }
        }
      }
    }

    // the height-field AO over the compared pixels, its own noise taken out
    const Errors heightFieldErrors =
      MeasureErrors(heightField.AO, heightField.Covered, ref.AO, interior, &heightField.StdError);
    heightFieldCsv << scene.Name << "," << heightFieldErrors.RMSE << "," << heightFieldErrors.Bias
                   << "\n";

    const Run& vtk32 = runs[3]; // vtkSSAOPass kernel 32, blur off (its default)
    md << "\n## " << scene.Name << (scene.Parallel ? " (parallel projection)" : "")
       << "\n\nRadius " << radius << "; reference " << tracer.GetNumberOfTriangles()
       << " triangles, " << ref.Rays << " rays.\n\n"
       << "| configuration | median ms/frame | RMSE | mean signed bias | P95 abs error | "
          "silhouette-band RMSE |\n"
       << "|---|---:|---:|---:|---:|---:|\n";
    std::vector<double> rmses(configs.size(), 0.0);
    std::vector<double> medians(configs.size(), 0.0);
    for (size_t c = 0; c < configs.size(); ++c)
    {
      const Run& run = runs[c];
      const bool plain = configs[c].Family == "plain";
      std::vector<double> errors;
      double sum2 = 0.0;
      double sum = 0.0;
      for (size_t i = 0; i < n; ++i)
      {
        if (!interior[i] || !run.Covered[i])
        {
          continue;
        }
        const double e = (plain ? 1.0 : run.AO[i]) - ref.AO[i];
        errors.push_back(std::fabs(e));
        sum += e;
        sum2 += e * e;
      }
      const double count = std::max<size_t>(1, errors.size());
      std::sort(errors.begin(), errors.end());
      const double p95 = errors.empty() ? 0.0 : errors[static_cast<size_t>(0.95 * (errors.size() - 1))];
      const double rmse = std::sqrt(sum2 / count);
      const double bias = sum / count;
      const double ms = Median(run.Times);
      double bandSum2 = 0.0;
      long bandCount = 0;
      for (size_t i = 0; i < n; ++i)
      {
        if (band[i] && run.Covered[i])
        {
          const double e = (plain ? 1.0 : run.AO[i]) - ref.AO[i];
          bandSum2 += e * e;
          ++bandCount;
        }
      }
      const double bandRmse = bandCount ? std::sqrt(bandSum2 / bandCount) : 0.0;
      rmses[c] = rmse;
      medians[c] = ms;
      char row[512];
      std::snprintf(row, sizeof(row), "| %s | %.2f | %.4f | %+.4f | %.4f | %.4f |\n",
        configs[c].Name.c_str(), ms, rmse, bias, p95, bandRmse);
      md << row;
      csv << scene.Name << ",\"" << configs[c].Name << "\"," << configs[c].Family << ","
          << configs[c].Label() << "," << (configs[c].Blur ? 1 : 0) << "," << ms << "," << rmse
          << "," << bias << "," << p95 << "," << errors.size() << "," << bandRmse << "\n";
      std::printf("  %-40s %8.2f ms  RMSE %.4f  bias %+.4f  P95 %.4f  band %.4f\n",
        configs[c].Name.c_str(), ms, rmse, bias, p95, bandRmse);
    }
    std::fflush(stdout);

    // The speed-against-error criteria of this scene, from the table above: (1) a
    // configuration of ours more accurate than vtkSSAOPass's most accurate one, in no more
    // time than vtkSSAOPass at its default (kernel 32, no blur); (2) at that time, our lowest
    // error against vtkSSAOPass's default error.
    {
      double bestVtk = 1e30;
      std::string bestVtkName;
      for (size_t c = 0; c < configs.size(); ++c)
      {
        if (configs[c].Family == "vtkSSAOPass" && rmses[c] < bestVtk)
        {
          bestVtk = rmses[c];
          bestVtkName = configs[c].Name;
        }
      }
      const double budget = medians[3]; // vtkSSAOPass kernel 32, blur off
      std::string winners;
      double bestOurs = 1e30;
      std::string bestOursName = "none";
      for (size_t c = 0; c < configs.size(); ++c)
      {
        if (configs[c].Family.rfind("vtkSSAORenderPass", 0) != 0 || medians[c] > budget)
        {
          continue;
        }
        if (rmses[c] < bestVtk)
        {
          winners += (winners.empty() ? "" : "; ") + configs[c].Name;
        }
        if (rmses[c] < bestOurs)
        {
          bestOurs = rmses[c];
          bestOursName = configs[c].Name;
        }
      }
      char line[1024];
      std::snprintf(line, sizeof(line),
        "Criteria: vtkSSAOPass's lowest RMSE %.4f (%s); its default time %.2f ms. Ours within "
        "that time and below that RMSE: %s. Our lowest RMSE within that time: %.4f (%s), "
        "%.2f of vtkSSAOPass's default RMSE %.4f.\n",
        bestVtk, bestVtkName.c_str(), budget, winners.empty() ? "none" : winners.c_str(),
        bestOurs < 1e30 ? bestOurs : 0.0, bestOursName.c_str(),
        bestOurs < 1e30 ? bestOurs / rmses[3] : 0.0, rmses[3]);
      md << "\n" << line;
      std::printf("  %s", line);

      // the height-field assumption's own error, beside our most accurate horizon setting
      double bestHorizon = 1e30;
      for (size_t c = 0; c < configs.size(); ++c)
      {
        if (configs[c].Family.rfind("vtkSSAORenderPass horizon", 0) == 0)
        {
          bestHorizon = std::min(bestHorizon, rmses[c]);
        }
      }
      std::snprintf(line, sizeof(line),
        "Height-field AO (ray-traced for the height field of the visible surface, no sampling "
        "error): RMSE %.4f, bias %+.4f; half of vtkSSAOPass's default RMSE is %.4f; our most "
        "accurate horizon configuration %.4f.\n",
        heightFieldErrors.RMSE, heightFieldErrors.Bias, 0.5 * rmses[3], bestHorizon);
      md << "\n" << line;
      std::printf("  %s", line);
    }

    // Read-out check. The AO factor of a pass is read as the colour of white actors with
    // ambient 1, diffuse 0, specular 0: plain VTK must then read exactly 1 on every covered
    // pixel, and VTK's pass 1 where the reference finds nothing within the radius.
    {
      long plainCovered = 0;
      long plainNotOne = 0;
      for (size_t i = 0; i < n; ++i)
      {
        if (runs[0].Covered[i])
        {
          ++plainCovered;
          plainNotOne += runs[0].AO[i] != 1.f ? 1 : 0;
        }
      }
      long unoccluded = 0;
      long readsOne = 0;
      for (size_t i = 0; i < n; ++i)
      {
        if (interior[i] && ref.AO[i] == 1.f && vtk32.Covered[i])
        {
          ++unoccluded;
          readsOne += vtk32.AO[i] >= 254.f / 255.f ? 1 : 0;
        }
      }
      char line[512];
      std::snprintf(line, sizeof(line),
        "Read-out check: plain VTK reads 1 on %ld of %ld covered pixels; where the reference "
        "is unoccluded (%ld pixels), vtkSSAOPass kernel 32 reads >= 254/255 on %.1f %%.\n",
        plainCovered - plainNotOne, plainCovered, unoccluded,
        unoccluded ? 100.0 * readsOne / unoccluded : 0.0);
      md << "\n" << line;
      std::printf("  %s", line);
      if (plainNotOne != 0 || plainCovered == 0)
      {
        std::fprintf(stderr, "ERROR: the AO read-out is broken: plain VTK does not read 1\n");
        return EXIT_FAILURE;
      }
    }

    // Progressive refinement: the same view rendered again and again, error after k frames.
    md << "\nProgressive refinement (still view, RMSE after k frames):\n\n"
       << "| configuration | 1 | 2 | 4 | 8 | 16 | 32 | 64 | 16 / 1 |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    // (slices, steps) of the horizon method, or (0, kernel size) of the hemisphere kernel,
    // with the denoiser and without it: accumulated frames are an alternative to the spatial
    // filter, which trades noise for blur
    struct RefinedPreset
    {
      int Slices;
      int Samples;
      bool Blur;
    };
    for (const RefinedPreset& preset : { RefinedPreset{ 0, 16, true }, RefinedPreset{ 2, 3, true },
           RefinedPreset{ 3, 4, true }, RefinedPreset{ 4, 8, true }, RefinedPreset{ 0, 16, false },
           RefinedPreset{ 3, 4, false } })
    {
      Run run;
      run.Renderer = MakeSceneRenderer(scene);
      vtkNew<vtkSSAORenderPass> pass;
      pass->SetRadius(radius);
      pass->SetBlur(preset.Blur);
      std::string name;
      if (preset.Slices == 0)
      {
        pass->SetKernelSize(preset.Samples);
        name = "vtkSSAORenderPass kernel " + std::to_string(preset.Samples);
      }
      else
      {
        pass->SetMethodToHorizon();
        pass->SetHorizonSlices(preset.Slices);
        pass->SetHorizonSteps(preset.Samples);
        name = "vtkSSAORenderPass horizon " + std::to_string(preset.Slices) + "x" +
          std::to_string(preset.Samples);
      }
      name += preset.Blur ? ", blur" : ", no blur";
      pass->SetOutputModeToAmbientOcclusion();
      pass->ProgressiveRefinementOn();
      pass->SetRefinementFrames(64);
      run.Renderer->SetPass(pass);
      run.Window = vtkSmartPointer<vtkRenderWindow>::New();
      run.Window->SetOffScreenRendering(1);
      run.Window->SetMultiSamples(0);
      run.Window->SetSize(width, height);
      run.Window->AddRenderer(run.Renderer);
      // one render settles the camera's clipping range; the count starts after it
      run.Window->Render();
      pass->ResetRefinement();
      md << "| " << name;
      double first = 0.0;
      double at16 = 0.0;
      int rendered = 0;
      for (int k : { 1, 2, 4, 8, 16, 32, 64 })
      {
        // Grab renders once more (vtkWindowToImageFilter): that render is frame k
        while (rendered < 4 * 64 && (rendered == 0 ? k > 1 : pass->GetRefinementFrame() < k - 1))
        {
          run.Window->Render();
          ++rendered;
        }
        Grab(run);
        ++rendered;
        const Errors errors = MeasureErrors(run.AO, run.Covered, ref.AO, interior);
        const double rmse = errors.RMSE;
        first = k == 1 ? rmse : first;
        at16 = k == 16 ? rmse : at16;
        char cell[64];
        std::snprintf(cell, sizeof(cell), " | %.4f", rmse);
        md << cell;
        progressiveCsv << scene.Name << ",\"" << name << "\"," << pass->GetRefinementFrame() << ","
                       << rmse << "," << errors.Bias << "\n";
      }
      char ratio[64];
      std::snprintf(ratio, sizeof(ratio), " | %.2f |\n", first > 0.0 ? at16 / first : 0.0);
      md << ratio;
      std::printf("  progressive %-32s RMSE after 1 / 16 frames %.4f / %.4f\n", name.c_str(),
        first, at16);
    }

    // side by side: ours (kernel 16, blur) | VTK's (kernel 32, its default) | reference |
    // |ours - reference|
    size_t oursIndex = 0;
    for (size_t c = 0; c < configs.size(); ++c)
    {
      oursIndex = configs[c].Name == "vtkSSAORenderPass kernel 16, blur" ? c : oursIndex;
    }
    const Run& ours = runs[oursIndex];
    std::vector<bool> refCovered(n);
    std::vector<float> error(n);
    for (size_t i = 0; i < n; ++i)
    {
      refCovered[i] = ref.Covered[i] != 0;
      error[i] = std::fabs(ours.AO[i] - ref.AO[i]);
    }
    vtkNew<vtkImageAppend> append;
    append->SetAppendAxis(0);
    append->AddInputData(GrayImage(ours.AO, ours.Covered, width, height, false));
    append->AddInputData(GrayImage(vtk32.AO, vtk32.Covered, width, height, false));
    append->AddInputData(GrayImage(ref.AO, refCovered, width, height, false));
    std::vector<bool> heightFieldCovered(heightField.Covered.begin(), heightField.Covered.end());
    append->AddInputData(GrayImage(heightField.AO, heightFieldCovered, width, height, false));
    append->AddInputData(GrayImage(error, refCovered, width, height, true));
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((out + "/" + scene.Name + ".png").c_str());
    writer->SetInputConnection(append->GetOutputPort());
    writer->Write();
    md << "\n![" << scene.Name << "](" << scene.Name
       << ".png)\n\nvtkSSAORenderPass kernel 16 | vtkSSAOPass kernel 32 | reference | "
          "height-field AO | |ours - reference| (white >= 0.5)\n";
  }
  std::ofstream(out + "/accuracy.md") << md.str();
  std::printf("wrote %s/accuracy.csv, %s/progressive.csv, %s/heightfield.csv, %s/accuracy.md "
              "and the side-by-side images\n",
    out.c_str(), out.c_str(), out.c_str(), out.c_str());
  return EXIT_SUCCESS;
}
