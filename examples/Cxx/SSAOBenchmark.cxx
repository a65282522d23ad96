// Speed benchmark: plain rendering, VTK's own vtkSSAOPass and vtkSSAORenderPass on the
// built-in default scene, measured in the same run, in the same window.
//
//   SSAOBenchmark [--size WIDTHxHEIGHT] [--frames N] [--warmup N] [--report FILE.md]
//
// Every configuration has its own window, renderer, copy of the scene and pass, created once,
// so that no shader is rebuilt while timing. After `warmup` frames each (shader compilation,
// texture allocation), the configurations are timed round-robin, one frame each in turn, for
// `frames` rounds: a slow drift or a burst of load on this shared machine then hits all of
// them alike. Each frame ends with glFinish (WaitForCompletion). The table shows the median
// per configuration and its ratio to vtkSSAOPass with its defaults. Prints a table and writes
// it as Markdown.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"

#include "vtkNew.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOPass.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
struct Config
{
  std::string Name;
  vtkSmartPointer<vtkRenderPass> Pass; // null: plain VTK
  vtkSmartPointer<vtkRenderWindow> Window;
  std::vector<double> Times;
};

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}
}

int main(int argc, char* argv[])
{
  int width = 1280;
  int height = 720;
  int frames = 30;
  int warmup = 5;
  std::string report = "ssao-benchmark.md";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
      {
        std::fprintf(stderr, "error: --size wants WIDTHxHEIGHT\n");
        return EXIT_FAILURE;
      }
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--warmup") && i + 1 < argc)
    {
      warmup = std::max(0, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--report") && i + 1 < argc)
    {
      report = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size WIDTHxHEIGHT] [--frames N] [--warmup N] [--report FILE.md]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }

  // The same world-space radius for both passes: ours derives it from the scene bounds
  // (10 % of the diagonal), VTK's is given that value (its default 0.5 is arbitrary here).
  auto makeWindow = [&](vtkRenderPass* pass) {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    SSAOScenes::AddGyroidScene(renderer);
    renderer->SetPass(pass);
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetSize(width, height);
    window->AddRenderer(renderer);
    return window;
  };
  vtkNew<vtkSSAORenderPass> probe;
  makeWindow(probe)->Render();
  const double radius = probe->GetEffectiveRadius();

  auto vtkPass = [radius](int kernel, bool blur) {
    auto pass = vtkSmartPointer<vtkSSAOPass>::New();
    vtkNew<vtkRenderStepsPass> steps;
    pass->SetDelegatePass(steps);
    pass->SetRadius(radius);
    pass->SetBias(0.01 * radius / 0.5); // VTK's default bias relative to its default radius
    pass->SetKernelSize(kernel);
    pass->SetBlur(blur);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto ourPass = [](int kernel, bool blur) {
    auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
    pass->SetKernelSize(kernel);
    pass->SetBlur(blur);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto boxPass = []() {
    auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
    pass->SetDenoiserToBox();
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  // a still view: after 16 refinement frames the AO is reused and its pass skipped
  auto convergedPass = []() {
    auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
    pass->ProgressiveRefinementOn();
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto horizonPass = [](int slices, int steps) {
    auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
    pass->SetMethodToHorizon();
    pass->SetHorizonSlices(slices);
    pass->SetHorizonSteps(steps);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  std::vector<Config> configs = {
    { "plain VTK (no AO)", nullptr, nullptr, {} },
    { "vtkSSAOPass defaults (kernel 32, blur off)", vtkPass(32, false), nullptr, {} },
    { "vtkSSAOPass kernel 32, blur on", vtkPass(32, true), nullptr, {} },
    { "vtkSSAORenderPass defaults (kernel 16, bilateral denoiser)", ourPass(16, true), nullptr,
      {} },
    { "vtkSSAORenderPass kernel 16, box filter", boxPass(), nullptr, {} },
    { "vtkSSAORenderPass defaults, refinement converged (still view)", convergedPass(), nullptr,
      {} },
    { "vtkSSAORenderPass kernel 16, blur off", ourPass(16, false), nullptr, {} },
    { "vtkSSAORenderPass kernel 8, blur on", ourPass(8, true), nullptr, {} },
    { "vtkSSAORenderPass kernel 32, blur on", ourPass(32, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x3, blur on", horizonPass(2, 3), nullptr, {} },
    { "vtkSSAORenderPass horizon 3x4 (its default), blur on", horizonPass(3, 4), nullptr, {} },
    { "vtkSSAORenderPass horizon 4x8, blur on", horizonPass(4, 8), nullptr, {} },
  };

  std::printf("vtkSSAO benchmark: default scene, %dx%d, radius %g, %d warm-up frames, then %d "
              "round-robin rounds\n",
    width, height, radius, warmup, frames);
  for (Config& config : configs)
  {
    config.Window = makeWindow(config.Pass);
    auto* ours = vtkSSAORenderPass::SafeDownCast(config.Pass);
    for (int f = 0; f < warmup || (ours && ours->GetProgressiveRefinement() &&
                                    !ours->GetConverged() && f < 100);
         ++f)
    {
      config.Window->Render();
      config.Window->WaitForCompletion();
    }
    std::printf("  warmed up: %s\n", config.Name.c_str());
    std::fflush(stdout);
  }
  for (int f = 0; f < frames; ++f)
  {
    for (Config& config : configs)
    {
      const auto t0 = std::chrono::steady_clock::now();
      config.Window->Render();
      config.Window->WaitForCompletion();
      const auto t1 = std::chrono::steady_clock::now();
      config.Times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    if ((f + 1) % 5 == 0)
    {
      std::printf("  round %d of %d\n", f + 1, frames);
      std::fflush(stdout);
    }
  }

  const double reference = Median(configs[1].Times);
  std::string table = "| configuration | median ms/frame | ratio to vtkSSAOPass defaults |\n"
                      "|---|---:|---:|\n";
  for (const Config& config : configs)
  {
    char row[256];
    const double m = Median(config.Times);
    std::snprintf(row, sizeof(row), "| %s | %.2f | %.2f |\n", config.Name.c_str(), m,
      reference > 0 ? m / reference : 0.0);
    table += row;
  }
  std::printf("\n%s", table.c_str());

  std::ofstream out(report);
  out << "# vtkSSAO speed benchmark\n\n"
      << "Default scene (gyroid isosurface on a ground plane), " << width << "x" << height
      << ", radius " << radius << " (world units) for both passes. Median over " << frames
      << " frames per configuration, timed round-robin after " << warmup
      << " warm-up frames, each frame ended with glFinish; Mesa llvmpipe on 2 cores.\n\n"
      << table
      << "\nG-buffer memory at this size: vtkSSAORenderPass 26 bytes/pixel ("
      << 26.0 * width * height / 1048576.0 << " MiB), vtkSSAOPass 37 bytes/pixel ("
      << 37.0 * width * height / 1048576.0 << " MiB).\n\n"
      << "Regenerate: `cd build && xvfb-run -a -s \"-screen 0 1280x1024x24\" "
         "bin/SSAOBenchmark --report ../docs/benchmark.md` (after `bash scripts/run-tests.sh`).\n";
  if (!out)
  {
    std::fprintf(stderr, "error: could not write %s\n", report.c_str());
    return EXIT_FAILURE;
  }
  std::printf("\nwrote %s\n", report.c_str());
  return EXIT_SUCCESS;
}
