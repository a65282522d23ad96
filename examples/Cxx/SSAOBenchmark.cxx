// Speed benchmark: plain rendering, VTK's own vtkSSAOPass and vtkSSAORenderPass on the
// built-in default scene, measured in the same run, in the same window.
//
//   SSAOBenchmark [--size WIDTHxHEIGHT] [--frames N] [--warmup N] [--report FILE.md]
//
// Each configuration renders `warmup` frames (shader compilation, texture allocation),
// then `frames` timed frames, each ended with glFinish (WaitForCompletion). The cycle over
// all configurations runs twice, the second time in reverse order, so that a slow drift of
// the machine does not favour one configuration; the table shows the median over both
// cycles and the ratio to vtkSSAOPass with its defaults. Prints a table and writes it as
// Markdown.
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
#include <functional>
#include <string>
#include <vector>

namespace
{
struct Config
{
  std::string Name;
  std::function<vtkSmartPointer<vtkRenderPass>(double radius)> MakePass; // null: plain VTK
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
  int frames = 25;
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

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.32, 0.34, 0.43);
  SSAOScenes::AddGyroidScene(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();

  // The same world-space radius for both passes: ours derives it from the scene bounds,
  // VTK's is given the same value (its default of 0.5 is arbitrary for this scene).
  vtkNew<vtkSSAORenderPass> probe;
  renderer->SetPass(probe);
  window->Render();
  const double radius = probe->GetEffectiveRadius();
  renderer->SetPass(nullptr);
  probe->ReleaseGraphicsResources(window);

  auto vtkPass = [](bool blur) {
    return [blur](double r) -> vtkSmartPointer<vtkRenderPass> {
      auto pass = vtkSmartPointer<vtkSSAOPass>::New();
      vtkNew<vtkRenderStepsPass> steps;
      pass->SetDelegatePass(steps);
      pass->SetRadius(r);
      pass->SetBias(0.01 * r / 0.5); // VTK's default bias relative to its default radius
      pass->SetBlur(blur);
      return pass;
    };
  };
  auto ourPass = [](bool blur) {
    return [blur](double) -> vtkSmartPointer<vtkRenderPass> {
      auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
      pass->SetBlur(blur);
      return pass;
    };
  };
  std::vector<Config> configs = {
    { "plain VTK (no AO)", nullptr, {} },
    { "vtkSSAOPass (defaults: kernel 32, blur off)", vtkPass(false), {} },
    { "vtkSSAOPass (kernel 32, blur on)", vtkPass(true), {} },
    { "vtkSSAORenderPass (defaults: kernel 16, blur on)", ourPass(true), {} },
    { "vtkSSAORenderPass (kernel 16, blur off)", ourPass(false), {} },
  };

  std::printf("vtkSSAO benchmark: default scene, %dx%d, %d warm-up + %d timed frames per "
              "configuration, two cycles\n",
    width, height, warmup, frames);
  for (int cycle = 0; cycle < 2; ++cycle)
  {
    for (size_t k = 0; k < configs.size(); ++k)
    {
      Config& config = configs[cycle == 0 ? k : configs.size() - 1 - k];
      vtkSmartPointer<vtkRenderPass> pass;
      if (config.MakePass)
      {
        pass = config.MakePass(radius);
      }
      renderer->SetPass(pass);
      for (int f = 0; f < warmup; ++f)
      {
        window->Render();
        window->WaitForCompletion();
      }
      for (int f = 0; f < frames; ++f)
      {
        const auto t0 = std::chrono::steady_clock::now();
        window->Render();
        window->WaitForCompletion();
        const auto t1 = std::chrono::steady_clock::now();
        config.Times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
      renderer->SetPass(nullptr);
      if (pass)
      {
        pass->ReleaseGraphicsResources(window);
      }
      std::printf("  cycle %d: %-50s median %8.2f ms\n", cycle + 1, config.Name.c_str(),
        Median(config.Times));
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
      << ", radius " << radius << " (world units) for both passes. Median over " << 2 * frames
      << " frames (two cycles of " << frames << " after " << warmup
      << " warm-up frames), each frame ended with glFinish.\n\n"
      << table;
  if (!out)
  {
    std::fprintf(stderr, "error: could not write %s\n", report.c_str());
    return EXIT_FAILURE;
  }
  std::printf("\nwrote %s\n", report.c_str());
  return EXIT_SUCCESS;
}
