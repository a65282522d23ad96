// SPDX-License-Identifier: BSD-3-Clause
// Stage profile and scaling benchmark: where the frame time of vtkSSAORenderPass's default goes,
// stage by stage, at several window sizes and scenes, beside plain VTK, VTK's own vtkSSAOPass
// and the floor (a null full-screen pass that reads depth and a normal and writes one channel).
//
//   SSAOProfile [--sizes WxH,WxH,...] [--scenes gyroid,molecule,creature] [--frames N]
//               [--warmup N] [--out DIR]
//
// For each scene and size, one window per configuration (plain VTK, vtkSSAOPass with its
// defaults and the same radius, vtkSSAORenderPass with nothing set), timed round-robin, each
// frame ended with glFinish; medians over `frames` rounds. Then the default once more with
// StageTiming on (every stage bounded by glFinish, timed by the wall clock and by timestamp
// queries): the median per stage. The floor is timed in a window of its own at each size.
// Writes DIR/profile.md and DIR/profile.csv; scripts/plot-profile.py draws DIR/scaling.png.
#include "SSAOScenes.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkSSAOPass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include VTKSSAO_GL_HEADER

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

std::vector<std::string> Split(const std::string& list)
{
  std::vector<std::string> items;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

// The floor: one full-screen pass over the viewport that reads a depth texture and an RG16F
// normal texture per pixel and writes one R16F channel, timed between two glFinish calls.
// The least any screen-space AO pass can cost on this machine.
class FloorPass : public vtkRenderPass
{
public:
  static FloorPass* New();
  vtkTypeMacro(FloorPass, vtkRenderPass);
  double LastMilliseconds = 0.0;

  void Render(const vtkRenderState* s) override
  {
    auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
    int w = 0;
    int h = 0;
    int x = 0;
    int y = 0;
    s->GetRenderer()->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    if (!this->Ready(renWin, w, h))
    {
      return;
    }
    vtkOpenGLState* ostate = renWin->GetState();
    ostate->PushFramebufferBindings();
    this->Target->Bind();
    this->Target->ActivateDrawBuffers(1);
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_BLEND);
    renWin->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
    this->Depth->Activate();
    this->Normal->Activate();
    this->Quad->Program->SetUniformi("depthTex", this->Depth->GetTextureUnit());
    this->Quad->Program->SetUniformi("normalTex", this->Normal->GetTextureUnit());
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    this->Quad->Render();
    glFinish();
    const auto t1 = std::chrono::steady_clock::now();
    this->LastMilliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
    this->Normal->Deactivate();
    this->Depth->Deactivate();
    ostate->PopFramebufferBindings();
    this->NumberOfRenderedProps = 0;
  }

  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Quad.reset();
    for (vtkTextureObject* tex : { this->Depth.Get(), this->Normal.Get(), this->Output.Get() })
    {
      tex->ReleaseGraphicsResources(w);
    }
    this->Target->ReleaseGraphicsResources(w);
    this->Width = 0;
  }

protected:
  FloorPass() = default;
  ~FloorPass() override = default;

  bool Ready(vtkOpenGLRenderWindow* renWin, int w, int h)
  {
    if (!this->Quad)
    {
      const std::string fs = "//VTK::System::Dec\n"
                             "in vec2 texCoord;\n"
                             "uniform sampler2D depthTex;\n"
                             "uniform sampler2D normalTex;\n"
                             "//VTK::Output::Dec\n"
                             "void main()\n"
                             "{\n"
                             "  ivec2 p = ivec2(texCoord * vec2(textureSize(depthTex, 0)));\n"
                             "  float d = texelFetch(depthTex, p, 0).r;\n"
                             "  vec2 n = texelFetch(normalTex, p, 0).rg;\n"
                             "  gl_FragData[0] = vec4(d + n.x - n.y, 0.0, 0.0, 1.0);\n"
                             "}\n";
      this->Quad.reset(new vtkOpenGLQuadHelper(
        renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    }
    if (this->Width != w || this->Height != h)
    {
      for (vtkTextureObject* tex : { this->Depth.Get(), this->Normal.Get(), this->Output.Get() })
      {
        tex->SetContext(renWin);
        tex->SetMinificationFilter(vtkTextureObject::Nearest);
        tex->SetMagnificationFilter(vtkTextureObject::Nearest);
      }
      this->Normal->SetInternalFormat(GL_RG16F);
      this->Normal->SetFormat(GL_RG);
      this->Normal->SetDataType(GL_FLOAT);
      this->Output->SetInternalFormat(GL_R16F);
      this->Output->SetFormat(GL_RED);
      this->Output->SetDataType(GL_FLOAT);
      const bool allocated = this->Depth->AllocateDepth(w, h, vtkTextureObject::Float32) &&
        this->Normal->Allocate2D(w, h, 2, VTK_FLOAT) &&
        this->Output->Allocate2D(w, h, 1, VTK_FLOAT);
      bool complete = false;
      if (allocated)
      {
        this->Target->SetContext(renWin);
        renWin->GetState()->PushFramebufferBindings();
        this->Target->Bind();
        this->Target->AddColorAttachment(0, this->Output);
        complete = this->Target->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
        renWin->GetState()->PopFramebufferBindings();
      }
      if (!complete)
      {
        std::fprintf(stderr, "error: the floor's %dx%d targets could not be made\n", w, h);
        this->Width = 0;
        return false;
      }
      this->Width = w;
      this->Height = h;
    }
    return this->Quad->Program && this->Quad->Program->GetCompiled();
  }

private:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkTextureObject> Normal;
  vtkNew<vtkTextureObject> Output;
  vtkNew<vtkOpenGLFramebufferObject> Target;
  int Width = 0;
  int Height = 0;

  FloorPass(const FloorPass&) = delete;
  void operator=(const FloorPass&) = delete;
};
vtkStandardNewMacro(FloorPass);

struct SceneSpec
{
  std::string Name;
  std::function<void(vtkRenderer*)> Build;
};

// A window as VTK makes it (multisampled where the context allows), or with
// `singleSample` none: the passes draw their geometry into single-sample targets of their
// own, so the G-buffer draw compares with a single-sample plain frame.
vtkSmartPointer<vtkRenderWindow> MakeWindow(
  const SceneSpec& scene, vtkRenderPass* pass, int w, int h, bool singleSample = false)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.32, 0.34, 0.43);
  if (scene.Build)
  {
    scene.Build(renderer);
    renderer->ResetCameraClippingRange();
  }
  renderer->SetPass(pass);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  if (singleSample)
  {
    window->SetMultiSamples(0);
  }
  window->SetSize(w, h);
  window->AddRenderer(renderer);
  return window;
}

double TimeFrame(vtkRenderWindow* window)
{
  const auto t0 = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

// One scene at one size: medians of plain, vtkSSAOPass and the default, the floor, and the
// default's stage medians (wall clock and timestamp queries).
struct Row
{
  std::string Scene;
  int Width = 0;
  int Height = 0;
  double Plain = 0.0;
  double PlainSingle = 0.0; // plain VTK in a single-sample window
  double VTK = 0.0;
  double Default = 0.0;
  double Floor = 0.0;
  double Profiled = 0.0; // frame time with StageTiming on (glFinish between stages)
  double Wall[vtkSSAOTestingRenderPass::NumberOfStages] = {};
  double GPU[vtkSSAOTestingRenderPass::NumberOfStages] = {};
};

Row Measure(const SceneSpec& scene, int w, int h, int frames, int warmup)
{
  Row row;
  row.Scene = scene.Name;
  row.Width = w;
  row.Height = h;

  vtkNew<vtkSSAOTestingRenderPass> ours;
  vtkNew<vtkSSAOTestingRenderPass> profiled;
  profiled->StageTimingOn();
  vtkNew<FloorPass> floor;
  vtkNew<vtkSSAOPass> vtkPass;
  vtkNew<vtkRenderStepsPass> steps;
  vtkPass->SetDelegatePass(steps);

  auto plainWindow = MakeWindow(scene, nullptr, w, h);
  auto plainSingleWindow = MakeWindow(scene, nullptr, w, h, true);
  auto oursWindow = MakeWindow(scene, ours, w, h);
  auto profiledWindow = MakeWindow(scene, profiled, w, h);
  auto floorWindow = MakeWindow(SceneSpec{ "floor", nullptr }, floor, w, h);
  oursWindow->Render(); // the default's radius, for VTK's pass
  const double radius = ours->GetEffectiveRadius();
  vtkPass->SetRadius(radius);
  vtkPass->SetBias(0.01 * radius / 0.5); // VTK's default bias relative to its radius
  auto vtkWindow = MakeWindow(scene, vtkPass, w, h);

  vtkRenderWindow* windows[] = { plainWindow, plainSingleWindow, vtkWindow, oursWindow,
    profiledWindow, floorWindow };
  for (vtkRenderWindow* window : windows)
  {
    for (int f = 0; f < warmup; ++f)
    {
      TimeFrame(window);
    }
  }
  std::vector<double> plain, plainSingle, vtk, def, prof, flo;
  std::vector<double> wall[vtkSSAOTestingRenderPass::NumberOfStages];
  std::vector<double> gpu[vtkSSAOTestingRenderPass::NumberOfStages];
  for (int f = 0; f < frames; ++f)
  {
    plain.push_back(TimeFrame(plainWindow));
    plainSingle.push_back(TimeFrame(plainSingleWindow));
    vtk.push_back(TimeFrame(vtkWindow));
    def.push_back(TimeFrame(oursWindow));
    prof.push_back(TimeFrame(profiledWindow));
    for (int s = 0; s < vtkSSAOTestingRenderPass::NumberOfStages; ++s)
    {
      wall[s].push_back(profiled->GetStageTime(s));
      gpu[s].push_back(profiled->GetStageTime(s, true));
    }
    TimeFrame(floorWindow);
    flo.push_back(floor->LastMilliseconds);
  }
  row.Plain = Median(plain);
  row.PlainSingle = Median(plainSingle);
  row.VTK = Median(vtk);
  row.Default = Median(def);
  row.Profiled = Median(prof);
  row.Floor = Median(flo);
  for (int s = 0; s < vtkSSAOTestingRenderPass::NumberOfStages; ++s)
  {
    row.Wall[s] = Median(wall[s]);
    row.GPU[s] = Median(gpu[s]);
  }
  return row;
}

std::string Cell(double ms)
{
  char text[32];
  if (ms < 0.0)
  {
    return "-";
  }
  std::snprintf(text, sizeof(text), "%.1f", ms);
  return text;
}

// A difference of two medians: signed (noise can make a small cost negative).
std::string Difference(double ms)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%+.1f", ms);
  return text;
}
}

int main(int argc, char* argv[])
{
  std::string sizes = "640x360,1280x720,1920x1080";
  std::string sceneList = "gyroid,molecule,creature";
  int frames = 15;
  int warmup = 3;
  std::string out = ".";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--sizes" && i + 1 < argc)
    {
      sizes = argv[++i];
    }
    else if (arg == "--scenes" && i + 1 < argc)
    {
      sceneList = argv[++i];
    }
    else if (arg == "--frames" && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--warmup" && i + 1 < argc)
    {
      warmup = std::max(0, std::atoi(argv[++i]));
    }
    else if (arg == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--sizes WxH,...] [--scenes gyroid,molecule,creature] [--frames N] "
        "[--warmup N] [--out DIR]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }

  const SceneSpec known[] = { { "gyroid", SSAOScenes::AddGyroidScene },
    { "molecule", SSAOScenes::AddMolecule }, { "creature", SSAOScenes::AddCreature },
    { "porous", SSAOScenes::AddPorousSolid }, { "terrain", SSAOScenes::AddTerrain } };
  std::vector<SceneSpec> scenes;
  for (const std::string& name : Split(sceneList))
  {
    auto it = std::find_if(
      std::begin(known), std::end(known), [&](const SceneSpec& s) { return s.Name == name; });
    if (it == std::end(known))
    {
      std::fprintf(stderr, "error: unknown scene '%s'\n", name.c_str());
      return EXIT_FAILURE;
    }
    scenes.push_back(*it);
  }
  // (the largest texture llvmpipe and most GPUs make; the pass checks its context's limit)
  constexpr int MaxSize = 16384;
  std::vector<std::pair<int, int>> sizeList;
  for (const std::string& item : Split(sizes))
  {
    int w = 0;
    int h = 0;
    char rest = '\0';
    if (std::sscanf(item.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w < 1 || h < 1 || w > MaxSize ||
      h > MaxSize)
    {
      std::fprintf(stderr, "error: --sizes wants WIDTHxHEIGHT[,...], each side 1 to %d, got '%s'\n",
        MaxSize, item.c_str());
      return EXIT_FAILURE;
    }
    sizeList.emplace_back(w, h);
  }

  if (scenes.empty() || sizeList.empty())
  {
    std::fprintf(stderr, "error: --scenes and --sizes each want at least one item\n");
    return EXIT_FAILURE;
  }
  std::vector<Row> rows;
  for (const SceneSpec& scene : scenes)
  {
    for (const auto& size : sizeList)
    {
      rows.push_back(Measure(scene, size.first, size.second, frames, warmup));
      const Row& r = rows.back();
      std::printf("%s %dx%d: plain %.1f, vtkSSAOPass %.1f, default %.1f, floor %.2f ms\n",
        r.Scene.c_str(), r.Width, r.Height, r.Plain, r.VTK, r.Default, r.Floor);
      std::fflush(stdout);
    }
  }

  const int stages = vtkSSAOTestingRenderPass::NumberOfStages;
  std::ofstream csv(out + "/profile.csv");
  csv << "scene,width,height,megapixels,plain_ms,plain_single_sample_ms,vtkssaopass_ms,"
         "default_ms,floor_ms,profiled_ms";
  for (int s = 0; s < stages; ++s)
  {
    csv << ",wall_" << s << ",gpu_" << s;
  }
  csv << "\n";
  for (const Row& r : rows)
  {
    csv << r.Scene << "," << r.Width << "," << r.Height << "," << r.Width * r.Height / 1.0e6 << ","
        << r.Plain << "," << r.PlainSingle << "," << r.VTK << "," << r.Default << "," << r.Floor
        << "," << r.Profiled;
    for (int s = 0; s < stages; ++s)
    {
      csv << "," << r.Wall[s] << "," << r.GPU[s];
    }
    csv << "\n";
  }

  std::ostringstream md;
  md << "# vtkSSAO stage profile\n\n"
     << "Mesa llvmpipe on 2 cores (a CPU rasteriser: every geometry draw costs about a plain "
        "render; on a GPU the draw is cheap). Medians over "
     << frames << " round-robin frames after " << warmup
     << " warm-up frames, each frame ended with glFinish. Windows as VTK makes them "
        "(multisampled: 8 samples on this context), as users get them; both AO passes draw "
        "their geometry into single-sample targets of their own and write only the composite "
        "into the window, so at small sizes they can be faster than plain VTK (a negative "
        "overhead: no ratio is given where vtkSSAOPass's is negative, and a negative ratio "
        "where only the default's is). *Overhead* is frame minus plain VTK. "
        "The floor is a null full-screen pass that reads depth and a normal per pixel and "
        "writes one channel; the overhead is also given as a multiple of it. vtkSSAOPass has "
        "its defaults (kernel 32, blur off) and the default's radius.\n\n"
     << "## Frame time and AO overhead\n\n"
     << "| scene | size | plain ms | plain, single-sample window, ms | vtkSSAOPass ms "
        "(overhead) | default ms (overhead) | overhead ratio to vtkSSAOPass | floor ms | "
        "default overhead / floor |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows)
  {
    char line[512];
    const double vo = r.VTK - r.Plain;
    const double dov = r.Default - r.Plain;
    // (a ratio of overheads only where vtkSSAOPass's is positive: in a multisampled window a
    // pass can be faster than plain VTK, which draws its geometry multisampled)
    char ratio[32] = "-";
    if (vo > 0.0)
    {
      std::snprintf(ratio, sizeof(ratio), "%.2f", dov / vo);
    }
    std::snprintf(line, sizeof(line),
      "| %s | %dx%d | %.1f | %.1f | %.1f (%+.1f) | %.1f (%+.1f) | %s | %.2f | %+.1f |\n",
      r.Scene.c_str(), r.Width, r.Height, r.Plain, r.PlainSingle, r.VTK, vo, r.Default, dov, ratio,
      r.Floor, r.Floor > 0 ? dov / r.Floor : 0.0);
    md << line;
  }
  md << "\n## The default's stages\n\n"
     << "Milliseconds per stage with StageTiming on (each stage bounded by glFinish): wall "
        "clock, and in parentheses the timestamp queries, which on llvmpipe leave out the "
        "vertex work done before rasterisation. A dash: the stage did not run. *G-buffer "
        "extra* is the G-buffer draw minus the plain frame in a single-sample window (both "
        "draw the same geometry into single-sample targets): the cost of the G-buffer's "
        "targets and hooks inside the geometry draw.\n\n"
     << "| scene | size |";
  for (int s = 0; s < stages; ++s)
  {
    md << " " << vtkSSAOTestingRenderPass::GetStageName(s) << " |";
  }
  md << " G-buffer extra | profiled frame |\n|---|---|";
  for (int s = 0; s < stages + 2; ++s)
  {
    md << "---:|";
  }
  md << "\n";
  for (const Row& r : rows)
  {
    md << "| " << r.Scene << " | " << r.Width << "x" << r.Height << " |";
    for (int s = 0; s < stages; ++s)
    {
      md << " " << Cell(r.Wall[s]);
      if (r.GPU[s] >= 0.0)
      {
        md << " (" << Cell(r.GPU[s]) << ")";
      }
      md << " |";
    }
    md << " " << Difference(r.Wall[vtkSSAOTestingRenderPass::GBufferStage] - r.PlainSingle) << " | "
       << Cell(r.Profiled) << " |\n";
  }
  md << "\n![ms per frame against megapixels](scaling.png)\n\n"
     << "Regenerate: `bash scripts/run-profile.sh` (writes docs/profile/).\n";
  std::ofstream report(out + "/profile.md");
  report << md.str();
  if (!report || !csv)
  {
    std::fprintf(stderr, "error: could not write %s/profile.md or profile.csv\n", out.c_str());
    return EXIT_FAILURE;
  }
  std::printf(
    "\n%s\nwrote %s/profile.md and %s/profile.csv\n", md.str().c_str(), out.c_str(), out.c_str());
  return EXIT_SUCCESS;
}
