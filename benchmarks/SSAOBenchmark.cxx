// SPDX-License-Identifier: BSD-3-Clause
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
// per configuration and its ratio to vtkSSAOPass with its defaults. A second table times
// the passes below at 0.5 to 4 times the radius (the screen-space footprint of the samples grows
// with it; the sample counts do not). Prints the tables and writes them as Markdown.
#include "SSAOScenes.h"
#include "vtkSSAOTestingRenderPass.h"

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
  std::string Sweep;  // radius sweep: the pass's row in the sweep table (empty: main table)
  double Scale = 1.0; // radius sweep: radius as a multiple of the scene's automatic one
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
        "usage: %s [--size WIDTHxHEIGHT] [--frames N] [--warmup N] [--report FILE.md]\n", argv[0]);
      return EXIT_FAILURE;
    }
  }

  // The same world-space radius for both passes: ours derives it from the scene bounds
  // (10 % of the diagonal), VTK's is given that value (its default 0.5 is arbitrary here).
  auto makeWindow = [&](vtkRenderPass* pass)
  {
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
  vtkNew<vtkSSAOTestingRenderPass> probe;
  makeWindow(probe)->Render();
  const double radius = probe->GetEffectiveRadius();

  auto vtkPass = [radius](int kernel, bool blur, double scale = 1.0)
  {
    auto pass = vtkSmartPointer<vtkSSAOPass>::New();
    vtkNew<vtkRenderStepsPass> steps;
    pass->SetDelegatePass(steps);
    pass->SetRadius(scale * radius);
    pass->SetBias(0.01 * scale * radius / 0.5); // VTK's default bias relative to its radius
    pass->SetKernelSize(kernel);
    pass->SetBlur(blur);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  // the product: nothing set
  auto defaultPass = []()
  { return vtkSmartPointer<vtkRenderPass>(vtkSmartPointer<vtkSSAOTestingRenderPass>::New()); };
  // the hemisphere kernel at full resolution
  auto ourPass = [](int kernel, bool blur)
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->SetMethodToHemisphere();
    pass->HalfResolutionOff();
    pass->SetKernelSize(kernel);
    pass->SetBlur(blur);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto boxPass = []()
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->SetDenoiserToBox();
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto noBlurPass = []()
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->BlurOff();
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  // a still view: once refinement has converged the AO is reused and its passes skipped (16
  // still frames of rays here: the cost of a converged frame does not depend on how many)
  auto convergedPass = []()
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->ProgressiveRefinementOn();
    pass->SetRefinementFrames(16);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto horizonPass = [](int slices, int steps, bool half = false, bool bitmask = false)
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->SetMethod(
      bitmask ? vtkSSAOTestingRenderPass::VisibilityBitmask : vtkSSAOTestingRenderPass::Horizon);
    pass->SetHorizonSlices(slices);
    pass->SetHorizonSteps(steps);
    pass->SetHalfResolution(half);
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  auto slabPass = [&horizonPass](int slices, int steps, bool half)
  {
    auto pass = horizonPass(slices, steps, half);
    vtkSSAOTestingRenderPass::SafeDownCast(pass)->SetHorizonThickness(0.5);
    return pass;
  };
  auto peeledPass = [&horizonPass](int slices, int steps)
  {
    auto pass = horizonPass(slices, steps, true);
    vtkSSAOTestingRenderPass::SafeDownCast(pass)->SetHorizonThickness(2.0);
    vtkSSAOTestingRenderPass::SafeDownCast(pass)->DepthPeeledThicknessOn();
    return pass;
  };
  auto halfPass = [](int kernel)
  {
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    pass->SetMethodToHemisphere();
    pass->SetKernelSize(kernel);
    pass->HalfResolutionOn();
    return vtkSmartPointer<vtkRenderPass>(pass);
  };
  // our passes at a multiple of the automatic radius
  auto scaled = [radius](vtkSmartPointer<vtkRenderPass> pass, double scale)
  {
    vtkSSAOTestingRenderPass::SafeDownCast(pass)->SetRadius(scale * radius);
    return pass;
  };
  std::vector<Config> configs = {
    { "plain VTK (no AO)", nullptr, nullptr, {} },
    { "vtkSSAOPass defaults (kernel 32, blur off)", vtkPass(32, false), nullptr, {} },
    { "vtkSSAOPass kernel 32, blur on", vtkPass(32, true), nullptr, {} },
    { "vtkSSAORenderPass defaults (horizon 2x16, half resolution, bilateral denoiser)",
      defaultPass(), nullptr, {} },
    { "vtkSSAORenderPass defaults, box filter", boxPass(), nullptr, {} },
    { "vtkSSAORenderPass defaults, refinement converged (still view)", convergedPass(), nullptr,
      {} },
    { "vtkSSAORenderPass defaults, blur off", noBlurPass(), nullptr, {} },
    { "vtkSSAORenderPass kernel 16, blur on", ourPass(16, true), nullptr, {} },
    { "vtkSSAORenderPass kernel 16, blur off", ourPass(16, false), nullptr, {} },
    { "vtkSSAORenderPass kernel 8, blur on", ourPass(8, true), nullptr, {} },
    { "vtkSSAORenderPass kernel 32, blur on", ourPass(32, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x3, blur on", horizonPass(2, 3), nullptr, {} },
    { "vtkSSAORenderPass horizon 3x4, blur on", horizonPass(3, 4), nullptr, {} },
    { "vtkSSAORenderPass horizon 4x8, blur on", horizonPass(4, 8), nullptr, {} },
    { "vtkSSAORenderPass kernel 16, half resolution", halfPass(16), nullptr, {} },
    { "vtkSSAORenderPass kernel 32, half resolution", halfPass(32), nullptr, {} },
    { "vtkSSAORenderPass horizon 4x8, half resolution", horizonPass(4, 8, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 4x16, half resolution", horizonPass(4, 16, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 4x32, half resolution", horizonPass(4, 32, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x16, half resolution", horizonPass(2, 16, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x32, half resolution", horizonPass(2, 32, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x64, half resolution", horizonPass(2, 64, true), nullptr, {} },
    { "vtkSSAORenderPass horizon 3x4, solid slabs 0.5", slabPass(3, 4, false), nullptr, {} },
    { "vtkSSAORenderPass horizon 2x16, solid slabs 0.5, half resolution", slabPass(2, 16, true),
      nullptr, {} },
    { "vtkSSAORenderPass horizon 2x32, solid slabs 0.5, half resolution", slabPass(2, 32, true),
      nullptr, {} },
    { "vtkSSAORenderPass horizon 2x16, depth-peeled slabs 2, half resolution", peeledPass(2, 16),
      nullptr, {} },
    { "vtkSSAORenderPass horizon 2x32, depth-peeled slabs 2, half resolution", peeledPass(2, 32),
      nullptr, {} },
    { "vtkSSAORenderPass bitmask 4x8, half resolution", horizonPass(4, 8, true, true), nullptr,
      {} },
    { "vtkSSAORenderPass bitmask 4x16, half resolution", horizonPass(4, 16, true, true), nullptr,
      {} },
  };
  const std::vector<double> sweepScales = { 0.5, 1.0, 2.0, 4.0 };
  for (double scale : sweepScales)
  {
    const std::pair<const char*, vtkSmartPointer<vtkRenderPass>> passes[] = {
      { "vtkSSAOPass defaults (kernel 32)", vtkPass(32, false, scale) },
      { "vtkSSAORenderPass defaults (horizon 2x16, half resolution)",
        scaled(defaultPass(), scale) },
      { "vtkSSAORenderPass kernel 16", scaled(ourPass(16, true), scale) },
      { "vtkSSAORenderPass horizon 4x8", scaled(horizonPass(4, 8), scale) },
      { "vtkSSAORenderPass horizon 4x8, half resolution", scaled(horizonPass(4, 8, true), scale) },
    };
    for (const auto& pass : passes)
    {
      char name[128];
      std::snprintf(name, sizeof(name), "%s, radius x%g", pass.first, scale);
      configs.push_back({ name, pass.second, nullptr, {}, pass.first, scale });
    }
  }

  std::printf("vtkSSAO benchmark: default scene, %dx%d, radius %g, %d warm-up frames, then %d "
              "round-robin rounds\n",
    width, height, radius, warmup, frames);
  for (Config& config : configs)
  {
    config.Window = makeWindow(config.Pass);
    auto* ours = vtkSSAOTestingRenderPass::SafeDownCast(config.Pass);
    for (int f = 0; f < warmup ||
         (ours && ours->GetProgressiveRefinement() && !ours->GetConverged() && f < 100);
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
    if (!config.Sweep.empty())
    {
      continue;
    }
    char row[256];
    const double m = Median(config.Times);
    std::snprintf(row, sizeof(row), "| %s | %.2f | %.2f |\n", config.Name.c_str(), m,
      reference > 0 ? m / reference : 0.0);
    table += row;
  }
  std::printf("\n%s", table.c_str());

  // radius sweep: ms/frame, and its ratio to the same pass at the scene's radius
  std::string sweep = "| pass |";
  std::string rule = "|---|";
  for (double scale : sweepScales)
  {
    char head[64];
    std::snprintf(head, sizeof(head), " R x%g |", scale);
    sweep += head;
    rule += "---:|";
  }
  sweep += "\n" + rule + "\n";
  std::vector<std::string> sweepRows;
  for (const Config& config : configs)
  {
    if (!config.Sweep.empty() &&
      std::find(sweepRows.begin(), sweepRows.end(), config.Sweep) == sweepRows.end())
    {
      sweepRows.push_back(config.Sweep);
    }
  }
  for (const std::string& name : sweepRows)
  {
    double atOne = 0.0;
    for (const Config& config : configs)
    {
      atOne = config.Sweep == name && config.Scale == 1.0 ? Median(config.Times) : atOne;
    }
    sweep += "| " + name + " |";
    for (const Config& config : configs)
    {
      if (config.Sweep == name)
      {
        char cell[64];
        const double m = Median(config.Times);
        std::snprintf(cell, sizeof(cell), " %.1f (%.2f) |", m, atOne > 0 ? m / atOne : 0.0);
        sweep += cell;
      }
    }
    sweep += "\n";
  }
  std::printf("\nradius sweep, ms/frame (ratio to the scene's radius):\n%s", sweep.c_str());

  std::ofstream out(report);
  out << "# vtkSSAO speed benchmark\n\n"
      << "Default scene (gyroid isosurface on a ground plane), " << width << "x" << height
      << ", radius " << radius << " (world units) for both passes. Median over " << frames
      << " frames per configuration, timed round-robin after " << warmup
      << " warm-up frames, each frame ended with glFinish; Mesa llvmpipe on 2 cores.\n\n"
      << table
      << "\nRadius sweep: median ms/frame at a multiple of the radius above, and in parentheses "
         "its ratio to the same pass at that radius. Every pass takes a fixed number of samples "
         "per pixel; a larger radius spreads them over more pixels (less cache reuse). The "
         "horizon method also caps R's projection at the viewport's size.\n\n"
      << sweep
      << "\nG-buffer memory at this size: vtkSSAORenderPass by default (the horizon method at "
         "half resolution) 23 bytes/pixel ("
      << 23.0 * width * height / 1048576.0
      << " MiB; 30 bytes/pixel at full resolution, 26 with "
         "the hemisphere kernel, 19 with it at half resolution, "
      << 19.0 * width * height / 1048576.0
      << " MiB), vtkSSAOPass 33 bytes/pixel as allocated (colour RGBA32F, position and normal "
         "RGB16F, AO R8, depth 32F), 35 with its position's mip levels ("
      << 35.0 * width * height / 1048576.0 << " MiB).\n\n"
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
