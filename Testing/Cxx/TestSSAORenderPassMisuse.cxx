// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: misuse and faults. Each case must give a clear warning or error where one is
// due, a sensible frame (read back and checked), no OpenGL error left behind, and no crash:
// no delegate, a delegate that renders nothing, an empty renderer, a 1x1 window and a
// zero-size viewport, a resize on every frame for 200 frames, NaN / Inf / negative
// parameters, sample counts 0 and huge, switching method, sample counts and output mode on
// every frame, ReleaseGraphicsResources then rendering again (also from a mapper's observer
// during the render), the pass inside its own delegate, moving the pass to another
// renderer and window, destroying the window before the pass, resizing or destroying a window
// while the pass's renderer is not in it, one pass shared by two renderers and by two windows
// (each view refined on its own, GetConverged() when all are). And resources: GPU objects are
// created once and reused (counted through GetGraphicsResourceCreationCount and
// GetShaderBuildCount), never per frame or per resize.
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSequencePass.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

namespace
{
using SSAOTest::Check;
using SSAOTest::NoGLError;

// fraction of pixels of the window equal (within 2 levels) to the colour c
double Fraction(vtkRenderWindow* window, const double c[3])
{
  const SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
  long count = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      count += std::fabs(p[0] - c[0]) < 2.5 / 255 && std::fabs(p[1] - c[1]) < 2.5 / 255 &&
          std::fabs(p[2] - c[2]) < 2.5 / 255
        ? 1
        : 0;
    }
  }
  return image.Width * image.Height ? static_cast<double>(count) / (image.Width * image.Height)
                                    : 0.0;
}

// mean gray level of the window
double Mean(vtkRenderWindow* window)
{
  const SSAOTest::FloatImage image = SSAOTest::GrabWindow(window);
  double sum = 0.0;
  for (size_t i = 0; i < image.RGBA.size(); i += 4)
  {
    sum += (image.RGBA[i] + image.RGBA[i + 1] + image.RGBA[i + 2]) / 3.0;
  }
  return image.RGBA.empty() ? 0.0 : sum / (image.RGBA.size() / 4);
}

const double Background[3] = { 0.3, 0.35, 0.45 };

// The 160x120 off-screen window most cases share (one X connection and GL context for the
// whole test: X servers are the flaky part of a long series of windows), showing only `ren`,
// which renders through `pass`.
vtkSmartPointer<vtkRenderWindow>& SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  return window;
}

vtkSmartPointer<vtkRenderWindow> MakeWindow(vtkRenderer* ren, vtkRenderPass* pass)
{
  vtkSmartPointer<vtkRenderWindow>& window = SharedWindow();
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
  }
  window->GetRenderers()->RemoveAllItems();
  window->SetSize(160, 120);
  ren->SetPass(pass);
  window->AddRenderer(ren);
  return window;
}

// A 160x120 off-screen window of its own showing `ren`, rendered once.
vtkSmartPointer<vtkRenderWindow> OwnWindow(vtkRenderer* ren)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(160, 120);
  window->AddRenderer(ren);
  window->Render();
  return window;
}

vtkSmartPointer<vtkRenderer> SceneRenderer()
{
  auto ren = vtkSmartPointer<vtkRenderer>::New();
  ren->SetBackground(Background[0], Background[1], Background[2]);
  SSAOScenes::AddSpheresOnPlane(ren);
  return ren;
}
}

int TestSSAORenderPassMisuse(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> observer;

  // --- no delegate: a warning, the background
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::WarningEvent, observer);
    pass->SetDelegatePass(nullptr);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    observer->Clear();
    window->Render();
    Check(observer->GetWarning() && Fraction(window, Background) == 1.0 &&
        NoGLError(window, "without delegate"),
      "no delegate: warning, background frame, no GL error");
  }

  // --- the pass as its own delegate, or another vtkSSAORenderPass as the delegate: refused
  // with an error, the delegate unchanged; the frame has ambient occlusion
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    vtkNew<vtkSSAOTestingRenderPass> inner;
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    vtkRenderPass* delegate = pass->GetDelegatePass();
    observer->Clear();
    pass->SetDelegatePass(pass);
    const bool self = observer->GetError() && pass->GetDelegatePass() == delegate;
    observer->Clear();
    pass->SetDelegatePass(inner);
    const bool nested = observer->GetError() && pass->GetDelegatePass() == delegate;
    Check(self && nested, "itself or another vtkSSAORenderPass as delegate: refused, unchanged");
    Check(!pass->GetLastRenderHadOcclusion() && pass->GetMaximumViewportSize() == 0,
      "before the first render: no occlusion, no known limit");
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    observer->Clear();
    window->Render();
    Check(!observer->GetError() && pass->GetLastRenderHadOcclusion() &&
        pass->GetMaximumViewportSize() >= 160 && Mean(window) > 0.2 &&
        NoGLError(window, "refused delegates"),
      "then a frame with ambient occlusion (LastRenderHadOcclusion), no GL error");
  }

  // --- a vtkSSAORenderPass nested deeper in another's delegate (in a sequence): an error, a
  // lit frame with the outer pass's ambient occlusion, no GL error, no crash
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> outer;
    vtkNew<vtkSSAOTestingRenderPass> inner;
    inner->AddObserver(vtkCommand::ErrorEvent, observer);
    vtkNew<vtkSequencePass> sequence;
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(inner);
    sequence->SetPasses(passes);
    outer->SetDelegatePass(sequence);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, outer);
    observer->Clear();
    window->Render();
    window->Render();
    Check(observer->GetError() && !inner->GetLastRenderHadOcclusion() &&
        outer->GetLastRenderHadOcclusion() && Mean(window) > 0.2 &&
        NoGLError(window, "nested pass"),
      "a vtkSSAORenderPass nested in another's delegate: error, the outer one's AO, no GL "
      "error");
  }

  // --- the pass inside its own delegate (a sequence of the scene's steps and the pass itself):
  // the inner render is refused with an error, not a recursion; the frame has the pass's AO
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkSequencePass> sequence;
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(steps);
    passes->AddItem(pass);
    sequence->SetPasses(passes);
    pass->SetDelegatePass(sequence);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    observer->Clear();
    window->Render();
    window->Render();
    Check(observer->GetError() && pass->GetLastRenderHadOcclusion() && Mean(window) > 0.2 &&
        NoGLError(window, "pass inside its own delegate"),
      "the pass inside its own delegate: error, a frame with its AO, no recursion, no GL "
      "error");
    passes->RemoveAllItems(); // (the pass held itself through the sequence)
  }

  // --- a delegate that renders nothing; an empty renderer: the background, no warning
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::WarningEvent, observer);
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    vtkNew<vtkSequencePass> nothing;
    vtkNew<vtkRenderPassCollection> none;
    nothing->SetPasses(none);
    pass->SetDelegatePass(nothing);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    observer->Clear();
    window->Render();
    Check(!observer->GetWarning() && !observer->GetError() && Fraction(window, Background) == 1.0 &&
        NoGLError(window, "empty delegate"),
      "delegate rendering nothing: background frame, no message, no GL error");

    vtkNew<vtkRenderer> empty;
    empty->SetBackground(Background[0], Background[1], Background[2]);
    vtkNew<vtkSSAOTestingRenderPass> pass2;
    empty->SetPass(pass2);
    window->RemoveRenderer(ren);
    window->AddRenderer(empty);
    window->Render();
    Check(Fraction(window, Background) == 1.0 && NoGLError(window, "empty renderer"),
      "empty renderer: background frame, no GL error");
  }

  // --- tiny windows, a resize on every frame; resources created once
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    ren->SetPass(pass);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    observer->Clear();
    window->SetSize(1, 1);
    window->Render();
    Check(!observer->GetError() && NoGLError(window, "1x1"), "1x1 window: no error");
    // a zero-size viewport (X11 refuses a 0x0 window itself)
    window->SetSize(160, 120);
    ren->SetViewport(0.5, 0.5, 0.5, 0.5);
    window->Render();
    Check(
      !observer->GetError() && NoGLError(window, "0x0"), "zero-size viewport: no error, no crash");
    ren->SetViewport(0, 0, 1, 1);

    window->SetSize(200, 150);
    window->Render();
    const int created = pass->GetGraphicsResourceCreationCount();
    const int builds = pass->GetShaderBuildCount();
    for (int i = 0; i < 100; ++i)
    {
      window->Render();
    }
    Check(
      pass->GetGraphicsResourceCreationCount() == created && pass->GetShaderBuildCount() == builds,
      "100 frames: no GPU object created, no shader built");
    // A resize keeps the context of an X window: nothing is created then. An OSMesa window
    // makes a new context on every resize, and releases its renderers' objects first: the
    // pass creates and builds what it needs in each new context, the same each time, and
    // nothing in a context it has rendered in already.
    auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
    vtkMTimeType context = glWindow->GetContextCreationTime();
    int newContexts = 0;
    int perContext[2] = { -1, -1 }; // objects and builds in a new context
    bool ok = true;
    bool onlyInNewContexts = true;
    for (int i = 0; i < 200; ++i)
    {
      const int createdBefore = pass->GetGraphicsResourceCreationCount();
      const int buildsBefore = pass->GetShaderBuildCount();
      window->SetSize(50 + (i * 37) % 251, 40 + (i * 53) % 197);
      window->Render();
      ok = ok && NoGLError(window, "resizing");
      const int made[2] = { pass->GetGraphicsResourceCreationCount() - createdBefore,
        pass->GetShaderBuildCount() - buildsBefore };
      if (glWindow->GetContextCreationTime() == context)
      {
        onlyInNewContexts = onlyInNewContexts && made[0] == 0 && made[1] == 0;
        continue;
      }
      context = glWindow->GetContextCreationTime();
      ++newContexts;
      for (int k = 0; k < 2; ++k)
      {
        perContext[k] = perContext[k] < 0 ? made[k] : perContext[k];
        onlyInNewContexts = onlyInNewContexts && made[k] == perContext[k];
      }
    }
    std::printf("  GPU objects created: %d, shader builds: %d, in %d new contexts (%d "
                "objects and %d builds in each)\n",
      pass->GetGraphicsResourceCreationCount() - created, pass->GetShaderBuildCount() - builds,
      newContexts, perContext[0], perContext[1]);
    Check(ok && !observer->GetError() && onlyInNewContexts,
      "200 frames, each at a new size: no error, no GPU object created, no shader built, but "
      "in a new context (the same there each time)");
    window->SetSize(200, 150);
    window->Render();
    Check(Mean(window) > 0.2, "after the resizes: a lit frame");
  }

  // --- bad parameters: a warning each, a sensible frame
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::WarningEvent, observer);
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Bad
    {
      const char* Name;
      std::function<void()> Apply;
    };
    const Bad bad[] = { { "radius NaN", [&] { pass->SetRadius(nan); } },
      { "radius +Inf", [&] { pass->SetRadius(inf); } },
      { "radius -1", [&] { pass->SetRadius(-1.0); } },
      { "radius fraction -Inf", [&] { pass->SetRadiusFraction(-inf); } },
      { "bias NaN", [&] { pass->SetBias(nan); } }, { "bias -1", [&] { pass->SetBias(-1.0); } },
      { "intensity +Inf", [&] { pass->SetIntensity(inf); } },
      { "intensity -2", [&] { pass->SetIntensity(-2.0); } },
      { "kernel size 0", [&] { pass->SetKernelSize(0); } },
      { "kernel size 1e9", [&] { pass->SetKernelSize(1000000000); } },
      { "output mode 7", [&] { pass->SetOutputMode(7); } },
      { "method -1", [&] { pass->SetMethod(-1); } }, { "method 3", [&] { pass->SetMethod(3); } },
      { "occluder thickness -1", [&] { pass->SetOccluderThickness(-1.0); } },
      { "horizon slices 0", [&] { pass->SetHorizonSlices(0); } },
      { "horizon steps 1000", [&] { pass->SetHorizonSteps(1000); } } };
    for (const Bad& b : bad)
    {
      observer->Clear();
      b.Apply();
      const bool warned = observer->GetWarning();
      window->Render();
      const double mean = Mean(window);
      Check(warned && mean > 0.2 && NoGLError(window, b.Name),
        std::string(b.Name) + ": warning, a lit frame, no GL error");
    }
  }

  // --- switching method, sample counts and output mode on every frame
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(ren, pass);
    bool ok = true;
    for (int i = 0; i < 40; ++i)
    {
      pass->SetKernelSize(1 + (i * 7) % 64);
      pass->SetOutputMode(i % 2);
      pass->SetMethod((i / 2) % 3);
      pass->SetHorizonSteps(1 + i % 8);
      window->Render();
      ok = ok && NoGLError(window, "switching") && Mean(window) > 0.2;
    }
    Check(ok,
      "method, sample counts and output mode switched on every frame: lit frames, no GL "
      "error");
  }

  // --- release, move to another renderer and window, destroy the window first
  {
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    ren->SetPass(pass);
    vtkSmartPointer<vtkRenderWindow> window = OwnWindow(ren);
    const SSAOTest::FloatImage first = SSAOTest::GrabWindow(window);
    pass->ReleaseGraphicsResources(window);
    window->Render();
    const SSAOTest::FloatImage again = SSAOTest::GrabWindow(window);
    Check(first.RGBA == again.RGBA && NoGLError(window, "after release"),
      "ReleaseGraphicsResources, then render: the same frame");

    // from a mapper's StartEvent, inside the pass's Render(): the frame completes with AO, the
    // release happens after it, the next frame creates the targets anew and is the same
    struct Release
    {
      vtkSSAORenderPass* Pass;
      vtkRenderWindow* Window;
      int Calls = 0;
    } release{ pass, window };
    vtkNew<vtkCallbackCommand> onStart;
    onStart->SetClientData(&release);
    onStart->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*)
      {
        auto* r = static_cast<Release*>(data);
        ++r->Calls;
        r->Pass->ReleaseGraphicsResources(r->Window);
      });
    vtkMapper* mapper = ren->GetActors()->GetLastActor()->GetMapper();
    const unsigned long tag = mapper->AddObserver(vtkCommand::StartEvent, onStart);
    const int created = pass->GetGraphicsResourceCreationCount();
    observer->Clear();
    window->Render();
    mapper->RemoveObserver(tag);
    const bool during = release.Calls > 0 && pass->GetLastRenderHadOcclusion() &&
      Mean(window) > 0.2 && NoGLError(window, "release during render");
    window->Render();
    const SSAOTest::FloatImage next = SSAOTest::GrabWindow(window);
    Check(during && !observer->GetError() && first.RGBA == next.RGBA &&
        pass->GetGraphicsResourceCreationCount() > created &&
        NoGLError(window, "after the release during render"),
      "ReleaseGraphicsResources from a mapper's StartEvent during the render: a frame with AO, "
      "targets created anew on the next, the same frame, no GL error");

    // the same pass on another renderer of another window
    vtkSmartPointer<vtkRenderer> other = SceneRenderer();
    ren->SetPass(nullptr);
    other->SetPass(pass);
    vtkNew<vtkRenderWindow> window2;
    window2->SetOffScreenRendering(1);
    window2->SetSize(160, 120);
    window2->AddRenderer(other);
    observer->Clear();
    window2->Render();
    const SSAOTest::FloatImage moved = SSAOTest::GrabWindow(window2);
    Check(!observer->GetError() && moved.RGBA == first.RGBA && NoGLError(window2, "moved"),
      "moved to another renderer and window: the same frame");

    // destroy the first window while the pass lives on, render again in the second
    window->RemoveRenderer(ren);
    window = nullptr;
    window2->Render();
    Check(SSAOTest::GrabWindow(window2).RGBA == first.RGBA && NoGLError(window2, "after"),
      "another window destroyed: rendering goes on");
  }
  {
    // destroy the window before the pass
    auto pass = vtkSmartPointer<vtkSSAOTestingRenderPass>::New();
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    ren->SetPass(pass);
    {
      vtkNew<vtkRenderWindow> window;
      window->SetOffScreenRendering(1);
      window->SetSize(160, 120);
      window->AddRenderer(ren);
      window->Render();
      window->RemoveRenderer(ren);
    }
    ren->SetPass(nullptr);
    pass = nullptr;
    Check(true, "window destroyed before the pass: no crash");
  }

  {
    // A resize while the pass is on no renderer of the window (taken off its renderer
    // before the renderer left the window, which releases a renderer's pass), so that the
    // pass is not told of what the window does then: an OSMesa window makes a new context
    // (its objects and its shader cache's programs go with the old one), an X window keeps
    // its own. The pass must render the same frame at the first size again, and under OSMesa
    // notice and build its programs anew. A window destroyed unseen is the other such case.
    vtkSmartPointer<vtkRenderer> ren = SceneRenderer();
    vtkNew<vtkSSAOTestingRenderPass> pass;
    pass->AddObserver(vtkCommand::ErrorEvent, observer);
    ren->SetPass(pass);
    vtkSmartPointer<vtkRenderWindow> window = OwnWindow(ren);
    const SSAOTest::FloatImage first = SSAOTest::GrabWindow(window);
    // the fresh pass's first frame builds one program per stage it runs; a new context must
    // make it build them all again (not only those whose settings changed)
    const int firstBuilds = pass->GetShaderBuildCount();
    int builds = firstBuilds;
    ren->SetPass(nullptr);
    window->RemoveRenderer(ren);
    window->SetSize(200, 150);
    window->Render();
    window->SetSize(160, 120);
    ren->SetPass(pass);
    window->AddRenderer(ren);
    observer->Clear();
    window->Render();
    Check(!observer->GetError() && SSAOTest::GrabWindow(window).RGBA == first.RGBA &&
        NoGLError(window, "after the unseen resize"),
      "resized while the renderer was out: the same frame");
    if (window->IsA("vtkOSOpenGLRenderWindow"))
    {
      Check(pass->GetShaderBuildCount() - builds >= firstBuilds,
        "resized while the renderer was out, OSMesa: every program is built anew");
    }

    builds = pass->GetShaderBuildCount();
    ren->SetPass(nullptr);
    window->RemoveRenderer(ren);
    window = nullptr;
    vtkNew<vtkRenderWindow> window2;
    window2->SetOffScreenRendering(1);
    window2->SetSize(160, 120);
    ren->SetPass(pass);
    window2->AddRenderer(ren);
    observer->Clear();
    window2->Render();
    Check(!observer->GetError() && SSAOTest::GrabWindow(window2).RGBA == first.RGBA &&
        NoGLError(window2, "after the unseen destruction"),
      "the window destroyed unseen, the pass in another: the same frame");
    std::printf("program builds: %d in the first frame, %d in the other window\n", firstBuilds,
      pass->GetShaderBuildCount() - builds);
    Check(pass->GetShaderBuildCount() - builds >= firstBuilds,
      "the window destroyed unseen: every program is built anew in the other");
  }

  {
    // One pass shared by two renderers of a window (side by side) and by two windows: each
    // view is refined on its own, so that rendering until GetConverged() ends, within
    // RefinementFrames + 2 renders of each view, with the image two passes of their own give.
    const int frames = 8;
    auto refining = [frames](vtkSSAOTestingRenderPass* p)
    {
      p->ProgressiveRefinementOn();
      p->SetRefinementFrames(frames);
    };
    auto converge = [](vtkSSAOTestingRenderPass* p, const std::function<void()>& render)
    {
      int renders = 0;
      do
      {
        render();
        ++renders;
      } while (!p->GetConverged() && renders < 100);
      return renders;
    };
    vtkSmartPointer<vtkRenderer> left = SceneRenderer();
    vtkSmartPointer<vtkRenderer> right = SceneRenderer();
    left->SetViewport(0.0, 0.0, 0.5, 1.0);
    right->SetViewport(0.5, 0.0, 1.0, 1.0);
    right->GetActiveCamera()->Azimuth(60.0);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(240, 120);
    window->AddRenderer(left);
    window->AddRenderer(right);
    vtkNew<vtkSSAOTestingRenderPass> own[2];
    refining(own[0]);
    refining(own[1]);
    left->SetPass(own[0]);
    right->SetPass(own[1]);
    converge(own[1], [&]() { window->Render(); });
    const bool ownConverged = own[0]->GetConverged() && own[1]->GetConverged();
    const SSAOTest::FloatImage separate = SSAOTest::GrabWindow(window);

    vtkNew<vtkSSAOTestingRenderPass> shared;
    shared->AddObserver(vtkCommand::ErrorEvent, observer);
    refining(shared);
    left->SetPass(shared);
    right->SetPass(shared);
    observer->Clear();
    const int renders = converge(shared, [&]() { window->Render(); });
    const SSAOTest::FloatImage together = SSAOTest::GrabWindow(window);
    window->Render();
    const bool still = SSAOTest::GrabWindow(window).RGBA == together.RGBA;
    std::printf("two renderers sharing a pass: converged after %d renders\n", renders);
    Check(ownConverged && renders <= frames + 2 && shared->GetConverged() && still &&
        together.RGBA == separate.RGBA && !observer->GetError() &&
        NoGLError(window, "a pass shared by two renderers"),
      "one pass shared by two renderers of a window: GetConverged() within RefinementFrames + "
      "2 renders, then unchanged, the image of a pass for each");

    // the same two views in two windows of their own, rendered in turn
    window->RemoveRenderer(right);
    left->SetViewport(0.0, 0.0, 1.0, 1.0);
    right->SetViewport(0.0, 0.0, 1.0, 1.0);
    vtkNew<vtkRenderWindow> window2;
    window2->SetOffScreenRendering(1);
    window2->SetSize(120, 120);
    window->SetSize(120, 120);
    window2->AddRenderer(right);
    const int turns = converge(shared,
      [&]()
      {
        window->Render();
        window2->Render();
      });
    const SSAOTest::FloatImage first = SSAOTest::GrabWindow(window);
    const SSAOTest::FloatImage second = SSAOTest::GrabWindow(window2);
    window->Render();
    window2->Render();
    std::printf("two windows sharing a pass: converged after %d renders of each\n", turns);
    Check(turns <= frames + 2 && shared->GetConverged() &&
        SSAOTest::GrabWindow(window).RGBA == first.RGBA &&
        SSAOTest::GrabWindow(window2).RGBA == second.RGBA && !observer->GetError() &&
        NoGLError(window, "a pass shared by two windows") &&
        NoGLError(window2, "a pass shared by two windows"),
      "one pass shared by two windows: GetConverged() within RefinementFrames + 2 renders of "
      "each, then unchanged");
    // a renderer that goes: its view is dropped, the other still converges alone
    window2->RemoveRenderer(right);
    right = nullptr;
    window->Render();
    Check(shared->GetConverged() && NoGLError(window, "a sharing renderer deleted"),
      "one of the sharing renderers deleted: the other's view stays converged");
    left->SetPass(nullptr);
    shared->ReleaseGraphicsResources(window);
    Check(NoGLError(window, "released"), "the shared pass released: no GL error");
  }

  SharedWindow() = nullptr; // closed here, not during static destruction
  return SSAOTest::Finish();
}
