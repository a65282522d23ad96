// SPDX-License-Identifier: BSD-3-Clause
// Convergence of the ray-traced refinement to the ray-traced reference, on the accuracy
// benchmark's scenes (SSAOAccuracyPresets.cxx).
//
//   SSAOConvergenceBenchmark [--size WxH] [--frames N] [--rays K] [--out DIR] [--scenes a,b]
//
// For each scene, with the radius of the accuracy benchmark (10 % of the bounding diagonal):
// - the error of vtkSSAORenderPass with progressive refinement on (everything else its
//   default) against the reference, over the same pixels as the accuracy benchmark (covered,
//   not on a silhouette), after n = 0 (the first render of the view: the interactive
//   estimator), 1, 2, 4, ..., N still frames, and the pass's own error estimate
//   (GetRefinementError) beside it;
// - times, medians of round-robin frames: plain VTK, the pass's default, the same with
//   refinement on while the camera moves (every frame a new view: the interactive frame),
//   and one still refinement frame.
// Writes DIR/convergence.csv and DIR/convergence.md; scripts/plot-convergence.py draws the
// curves.
#include "SSAOAccuracy.h"

#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtksys/SystemTools.hxx"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace SSAOAccuracy;

namespace
{
struct SceneResult
{
  std::string Name;
  std::vector<int> Frames;      // still frames n
  std::vector<Errors> Measured; // at each n
  std::vector<double> Estimate; // GetRefinementError at each n (-1: none)
  double PlainMs = 0.0;
  double DefaultMs = 0.0;
  double MovingMs = 0.0;       // refinement on, the camera moving
  double StillMs = 0.0;        // one still refinement frame
  double ReferenceNoise = 0.0; // RMS standard error of the reference
  std::size_t Triangles = 0;
  double SceneMB = 0.0; // the triangles and their hierarchy on the GPU
};

double Ms(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Run MakeRun(const Scene& scene, const Options& options, vtkSSAOTestingRenderPass* pass)
{
  Run run;
  run.Renderer = MakeSceneRenderer(scene);
  if (pass)
  {
    pass->SetRadius(BenchmarkRadius(run.Renderer));
    pass->SetOutputModeToAmbientOcclusion();
    run.Renderer->SetPass(pass);
    run.Pass = pass;
  }
  run.Window = vtkSmartPointer<vtkRenderWindow>::New();
  run.Window->SetOffScreenRendering(1);
  run.Window->SetMultiSamples(0);
  run.Window->SetSize(options.Width, options.Height);
  run.Window->AddRenderer(run.Renderer);
  run.Window->Render();
  return run;
}

SceneResult MeasureScene(const Scene& scene, const Options& options, int frames, int rays)
{
  SceneResult result;
  result.Name = scene.Name;

  // the interactive frames, round robin: plain, the default, refinement on while moving
  vtkNew<vtkSSAOTestingRenderPass> defaults;
  vtkNew<vtkSSAOTestingRenderPass> moving;
  moving->ProgressiveRefinementOn();
  moving->SetRefinementRaysPerFrame(rays);
  Run plain = MakeRun(scene, options, nullptr);
  Run byDefault = MakeRun(scene, options, defaults);
  Run move = MakeRun(scene, options, moving);
  std::vector<double> plainMs;
  std::vector<double> defaultMs;
  std::vector<double> movingMs;
  for (int f = 0; f < options.Warmup + options.Frames; ++f)
  {
    // a new view every frame for the moving run (and the same turn for the others, so that
    // all three draw the same views)
    const double turn = (f % 2 ? 0.25 : -0.25);
    for (Run* run : { &plain, &byDefault, &move })
    {
      run->Renderer->GetActiveCamera()->Azimuth(turn);
      const auto t0 = std::chrono::steady_clock::now();
      run->Window->Render();
      run->Window->WaitForCompletion();
      const double ms = Ms(t0);
      if (f >= options.Warmup)
      {
        (run == &plain ? plainMs : (run == &byDefault ? defaultMs : movingMs)).push_back(ms);
      }
    }
  }
  result.PlainMs = Median(plainMs);
  result.DefaultMs = Median(defaultMs);
  result.MovingMs = Median(movingMs);
  plain = Run();
  byDefault = Run();
  move = Run();

  // the still view: the reference, then the refinement's curve
  vtkNew<vtkSSAOTestingRenderPass> pass;
  pass->ProgressiveRefinementOn();
  pass->SetRefinementFrames(frames);
  pass->SetRefinementRaysPerFrame(rays);
  Run still = MakeRun(scene, options, pass);
  const double radius = BenchmarkRadius(still.Renderer);
  SSAOReference::Tracer tracer(still.Renderer);
  SSAOReference::Options traceOptions;
  traceOptions.Radius = radius;
  const auto t0 = std::chrono::steady_clock::now();
  const SSAOReference::Image ref = tracer.Render(options.Width, options.Height, traceOptions);
  result.Triangles = tracer.GetNumberOfTriangles();
  std::printf("  reference: %zu triangles, %.1f s\n", result.Triangles, Ms(t0) / 1000.0);
  const Masks masks = MakeMasks(ref, options.Width, options.Height);
  double noise2 = 0.0;
  long count = 0;
  for (std::size_t i = 0; i < ref.AO.size(); ++i)
  {
    if (masks.Interior[i])
    {
      noise2 += static_cast<double>(ref.StdError[i]) * ref.StdError[i];
      ++count;
    }
  }
  result.ReferenceNoise = count ? std::sqrt(noise2 / count) : 0.0;

  // n = 0: a new view (the first render after the reset shows the estimator); Grab renders
  // once more, and that render is the one measured
  std::vector<double> stillMs;
  std::vector<int> checkpoints = { 0 };
  for (int n = 1; n <= frames; n *= 2)
  {
    checkpoints.push_back(n);
  }
  if (checkpoints.back() != frames)
  {
    checkpoints.push_back(frames);
  }
  pass->ResetRefinement();
  bool first = true;
  for (int n : checkpoints)
  {
    // renders up to frame n - 1, the grab renders frame n
    while (!first && pass->GetRayTracedFrames() < n - 1)
    {
      const auto t1 = std::chrono::steady_clock::now();
      still.Window->Render();
      still.Window->WaitForCompletion();
      stillMs.push_back(Ms(t1));
    }
    first = false;
    Grab(still);
    if (pass->GetRayTracedFrames() != n)
    {
      std::fprintf(stderr, "ERROR: %s: %d traced frames where %d were expected\n",
        scene.Name.c_str(), pass->GetRayTracedFrames(), n);
      std::exit(EXIT_FAILURE);
    }
    result.Frames.push_back(n);
    result.Measured.push_back(MeasureErrors(still.AO, still.Covered, ref.AO, masks.Interior));
    result.Estimate.push_back(pass->GetRefinementError());
    std::printf("  %4d still frames: RMSE %.4f (estimate %.4f)\n", n, result.Measured.back().RMSE,
      result.Estimate.back());
    std::fflush(stdout);
  }
  result.StillMs = Median(stillMs);
  result.SceneMB = pass->GetRayTracingSceneBytes() / 1048576.0;
  return result;
}

void WriteReport(const std::vector<SceneResult>& results, const Options& options, int rays,
  std::ostream& md, std::ostream& csv)
{
  md << "# Ray-traced refinement: convergence to the ray-traced reference\n\n"
     << options.Width << "x" << options.Height
     << ", Mesa llvmpipe (CPU). vtkSSAORenderPass with ProgressiveRefinement on and everything "
        "else its default (RayTracedRefinement, "
     << rays
     << " rays per pixel and still frame), the radius R = 10 % of the scene's bounding "
        "diagonal, as the reference. RMSE of the AO factor against the reference (binary "
        "visibility within R, cosine-weighted, standard error < 0.005 per pixel) over the "
        "pixels covered in both and not on a silhouette, read back in 8 bits. Still frames "
        "n = 0 is the first render of the view: the interactive estimator. The reference's "
        "noise is part of every RMSE below; the last column gives the RMS of the standard "
        "errors it states per pixel (binomial, from its sample counts), an upper bound: its "
        "directions are stratified too, so its true error is smaller, as the RMSEs below it "
        "show.\n\n";
  md << "## RMSE after n still frames\n\n| scene |";
  for (int n : results.front().Frames)
  {
    md << " " << n << " |";
  }
  md << " falls monotonically over n >= 1 | <= 0.02 at 64, <= 0.01 at 256 | reference's "
        "stated error |\n|---|";
  for (std::size_t k = 0; k < results.front().Frames.size(); ++k)
  {
    md << "---:|";
  }
  md << "---|---|---:|\n";
  char buf[256];
  for (const SceneResult& r : results)
  {
    md << "| " << r.Name << " |";
    bool monotonic = true;
    bool bounds = true;
    for (std::size_t k = 0; k < r.Measured.size(); ++k)
    {
      std::snprintf(buf, sizeof(buf), " %.4f |", r.Measured[k].RMSE);
      md << buf;
      // (n = 0 is the estimator, beside the curve)
      monotonic = monotonic && (k < 2 || r.Measured[k].RMSE <= r.Measured[k - 1].RMSE);
      bounds = bounds && !(r.Frames[k] == 64 && r.Measured[k].RMSE > 0.02) &&
        !(r.Frames[k] == 256 && r.Measured[k].RMSE > 0.01);
      csv << r.Name << "," << r.Frames[k] << "," << r.Measured[k].RMSE << "," << r.Measured[k].Bias
          << "," << r.Estimate[k] << "\n";
    }
    std::snprintf(buf, sizeof(buf), " %s | %s | %.4f |\n", monotonic ? "yes" : "no",
      bounds ? "yes" : "no", r.ReferenceNoise);
    md << buf;
  }
  md << "\n## The pass's error estimate (GetRefinementError) after n still frames\n\n"
        "The RMS over the traced pixels of the standard error of each pixel's mean, from the "
        "spread of its frames' values.\n\n| scene |";
  for (std::size_t k = 1; k < results.front().Frames.size(); ++k)
  {
    md << " " << results.front().Frames[k] << " |";
  }
  md << "\n|---|";
  for (std::size_t k = 1; k < results.front().Frames.size(); ++k)
  {
    md << "---:|";
  }
  md << "\n";
  for (const SceneResult& r : results)
  {
    md << "| " << r.Name << " |";
    for (std::size_t k = 1; k < r.Estimate.size(); ++k)
    {
      if (r.Estimate[k] < 0.0)
      {
        md << " - |";
      }
      else
      {
        std::snprintf(buf, sizeof(buf), " %.4f |", r.Estimate[k]);
        md << buf;
      }
    }
    md << "\n";
  }
  md << "\n## Cost\n\nMedian ms per frame. Interactive frames: round robin over plain VTK, the "
        "pass's default and the pass with refinement on, the camera turned between frames "
        "(every frame a new view). A still frame traces the rays against the triangles on the "
        "CPU rasteriser's shader cores; the ratio is to the plain render of the same scene.\n\n"
        "| scene | triangles | triangles and hierarchy, MiB | plain VTK | default | default, "
        "refinement on, moving | still refinement frame | still frame / plain |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SceneResult& r : results)
  {
    std::snprintf(buf, sizeof(buf), "| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f |\n",
      r.Name.c_str(), r.Triangles, r.SceneMB, r.PlainMs, r.DefaultMs, r.MovingMs, r.StillMs,
      r.StillMs / r.PlainMs);
    md << buf;
  }
  md << "\nMemory besides the triangles: 32 bytes per pixel while refinement is on (primary hits "
        "RGBA32F, their normals RGBA16F, the sums RG32F; "
     << options.Width << "x" << options.Height << ": "
     << 32.0 * options.Width * options.Height / 1048576.0 << " MiB).\n";
  md << "\nRegenerate: `bash scripts/run-convergence-benchmark.sh`.\n";
}
}

int main(int argc, char* argv[])
{
  Options options;
  options.Out = "convergence";
  options.Frames = 10;
  int frames = 256;
  int rays = 0; // the pass's default
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc &&
      std::sscanf(argv[i + 1], "%dx%d", &options.Width, &options.Height) == 2 &&
      options.Width > 0 && options.Height > 0)
    {
      ++i;
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--rays") && i + 1 < argc)
    {
      rays = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      options.Out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--scenes") && i + 1 < argc)
    {
      options.Scenes = std::string(",") + argv[++i] + ",";
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size WxH] [--frames N] [--rays K] [--out DIR] [--scenes a,b,...]\n", argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (rays == 0)
  {
    vtkNew<vtkSSAOTestingRenderPass> pass;
    rays = pass->GetRefinementRaysPerFrame();
  }
  vtksys::SystemTools::MakeDirectory(options.Out);
  std::vector<SceneResult> results;
  for (const Scene& scene : MakeScenes())
  {
    if (!options.Scenes.empty() && options.Scenes.find("," + scene.Name + ",") == std::string::npos)
    {
      continue;
    }
    std::printf("== scene %s\n", scene.Name.c_str());
    std::fflush(stdout);
    results.push_back(MeasureScene(scene, options, frames, rays));
  }
  if (results.empty())
  {
    std::fprintf(stderr, "ERROR: no scene selected\n");
    return EXIT_FAILURE;
  }
  std::ofstream csv(options.Out + "/convergence.csv");
  csv << "scene,frames,rmse,bias,estimate\n";
  std::ostringstream md;
  WriteReport(results, options, rays, md, csv);
  std::ofstream(options.Out + "/convergence.md") << md.str();
  std::printf(
    "wrote %s/convergence.csv and %s/convergence.md\n", options.Out.c_str(), options.Out.c_str());
  return EXIT_SUCCESS;
}
