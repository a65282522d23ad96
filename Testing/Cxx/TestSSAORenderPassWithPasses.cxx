// SPDX-License-Identifier: BSD-3-Clause
// Image tests: vtkSSAORenderPass living with other passes and window features. One variant per
// run, named by the first argument (each registered as its own test with its own baseline):
//   fxaa          the renderer's UseFXAA over the pass
//   fxaapass      vtkOpenGLFXAAPass with the pass as its delegate
//   tonemapping   vtkToneMappingPass (filmic) with the pass as its delegate
//   sequence      the pass over a hand-built vtkCameraPass / vtkSequencePass pipeline
//   peeling       dual depth peeling for a translucent sphere (the render steps' translucent
//                 stage replaced by vtkDualDepthPeelingPass)
//   layers        an overlay renderer in layer 1, without the pass, over the AO'd layer 0
//   multisamples  a window with 4 samples per pixel
//   stereo        split-viewport stereo: both eyes, each with AO
// Each variant is rendered with the pass in the chain and with a plain vtkRenderStepsPass in
// its place; asserted on read-back: the pass darkens the contact regions (at least 500 pixels
// by 8 levels) and brightens nothing beyond what edge antialiasing may shift (FXAA and
// multisampling: 0.5 % of the pixels by more than 2 levels, otherwise none), no OpenGL error. Then
// the window is compared with the variant's baseline. Numeric variants (no baseline):
//   selection     (also without argument) vtkHardwareSelector: the same props and cells
//                 selected with and without the pass
//   scaled        vtkWindowToImageFilter at twice the window size (tiled rendering): the
//                 tiles agree with a window twice the size (mean difference under 1 level)
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkCameraPass.h"
#include "vtkConeSource.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkLightsPass.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkOverlayPass.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSequencePass.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkToneMappingPass.h"
#include "vtkTranslucentPass.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>

namespace
{
constexpr int Width = 400;
constexpr int Height = 300;

// the pass under test or, for the reference image, a plain render-steps pass
vtkSmartPointer<vtkRenderPass> Core(bool ssao)
{
  if (!ssao)
  {
    return vtkSmartPointer<vtkRenderStepsPass>::New();
  }
  auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
  pass->SetRadius(0.8);
  return pass;
}

// the scene with `variant`'s chain around Core(ssao), in a new window
vtkSmartPointer<vtkRenderWindow> Build(const std::string& variant, bool ssao)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(Width, Height);
  window->SetMultiSamples(variant == "multisamples" ? 4 : 0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(ren);
  window->AddRenderer(ren);

  vtkSmartPointer<vtkRenderPass> core = Core(ssao);
  if (variant == "fxaa")
  {
    ren->UseFXAAOn();
    ren->SetPass(core);
  }
  else if (variant == "fxaapass")
  {
    vtkNew<vtkOpenGLFXAAPass> fxaa;
    fxaa->SetDelegatePass(core);
    ren->SetPass(fxaa);
  }
  else if (variant == "tonemapping")
  {
    vtkNew<vtkToneMappingPass> tone;
    tone->SetToneMappingType(vtkToneMappingPass::GenericFilmic);
    tone->SetGenericFilmicDefaultPresets();
    tone->SetExposure(1.5);
    tone->SetDelegatePass(core);
    ren->SetPass(tone);
  }
  else if (variant == "sequence")
  {
    vtkNew<vtkLightsPass> lights;
    vtkNew<vtkOpaquePass> opaque;
    vtkNew<vtkTranslucentPass> translucent;
    vtkNew<vtkOverlayPass> overlay;
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(lights);
    passes->AddItem(opaque);
    passes->AddItem(translucent);
    passes->AddItem(overlay);
    vtkNew<vtkSequencePass> sequence;
    sequence->SetPasses(passes);
    vtkNew<vtkCameraPass> camera;
    camera->SetDelegatePass(sequence);
    if (auto* pass = vtkSSAORenderPass::SafeDownCast(core))
    {
      pass->SetDelegatePass(camera);
      ren->SetPass(pass);
    }
    else
    {
      ren->SetPass(camera);
    }
  }
  else if (variant == "peeling")
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(-1.8, -2.2, 1.0);
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> glass;
    glass->SetMapper(mapper);
    glass->GetProperty()->SetColor(0.3, 0.9, 0.9);
    glass->GetProperty()->SetOpacity(0.4);
    ren->AddActor(glass);
    vtkNew<vtkDualDepthPeelingPass> peeling;
    vtkNew<vtkTranslucentPass> translucent;
    peeling->SetTranslucentPass(translucent);
    vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(core);
    if (auto* pass = vtkSSAORenderPass::SafeDownCast(core))
    {
      steps = vtkRenderStepsPass::SafeDownCast(pass->GetDelegatePass());
    }
    steps->SetTranslucentPass(peeling);
    ren->SetPass(core);
  }
  else if (variant == "layers")
  {
    ren->SetPass(core);
    window->SetNumberOfLayers(2);
    vtkNew<vtkRenderer> overlay;
    overlay->SetLayer(1);
    overlay->SetViewport(0.0, 0.0, 0.4, 0.45);
    vtkNew<vtkConeSource> cone;
    cone->SetResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cone->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.95, 0.6, 0.2);
    overlay->AddActor(actor);
    window->AddRenderer(overlay);
  }
  else if (variant == "stereo")
  {
    window->SetStereoTypeToSplitViewportHorizontal();
    window->StereoRenderOn();
    ren->SetPass(core);
  }
  else
  {
    ren->SetPass(core);
  }
  return window;
}

std::set<std::pair<int, vtkIdType>> Select(vtkRenderWindow* window)
{
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  window->Render();
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(ren);
  selector->SetArea(0, 0, Width - 1, Height - 1);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  std::set<std::pair<int, vtkIdType>> picked;
  for (unsigned int n = 0; selection && n < selection->GetNumberOfNodes(); ++n)
  {
    vtkSelectionNode* node = selection->GetNode(n);
    const int prop = node->GetProperties()->Get(vtkSelectionNode::PROP_ID());
    vtkAbstractArray* ids = node->GetSelectionList();
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      picked.insert({ prop, ids->GetVariantValue(i).ToLongLong() });
    }
  }
  return picked;
}
}

int TestSSAORenderPassWithPasses(int argc, char* argv[])
{
  const std::string variant = argc > 1 && argv[1][0] != '-' ? argv[1] : "";
  std::printf("variant '%s'\n", variant.c_str());

  if (variant.empty() || variant == "selection")
  {
    const auto with = Select(Build("", true));
    // without: no pass at all (VTK 9.1's selection through a plain vtkRenderStepsPass
    // comes back empty)
    vtkSmartPointer<vtkRenderWindow> plain = Build("", false);
    plain->GetRenderers()->GetFirstRenderer()->SetPass(nullptr);
    const auto without = Select(plain);
    std::printf("%zu cells selected with the pass, %zu without\n", with.size(), without.size());
    return !with.empty() && with == without ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  if (variant == "scaled")
  {
    vtkSmartPointer<vtkRenderWindow> small = Build("", true);
    small->Render();
    const SSAOTest::FloatImage tiled = SSAOTest::GrabWindow(small, 2);
    vtkSmartPointer<vtkRenderWindow> big = Build("", true);
    big->SetSize(2 * Width, 2 * Height);
    big->Render();
    const SSAOTest::FloatImage direct = SSAOTest::GrabWindow(big);
    if (tiled.RGBA.size() != direct.RGBA.size())
    {
      std::printf("sizes differ\n");
      return EXIT_FAILURE;
    }
    double sum = 0.0;
    for (size_t i = 0; i < tiled.RGBA.size(); ++i)
    {
      sum += std::fabs(tiled.RGBA[i] - direct.RGBA[i]);
    }
    const double mean = 255.0 * sum / (0.75 * tiled.RGBA.size());
    std::printf("tiled 2x image against a 2x window: mean difference %.3f levels\n", mean);
    return mean < 1.0 && SSAOTest::NoGLError(small, "after the tiled rendering") ? EXIT_SUCCESS
                                                                                 : EXIT_FAILURE;
  }

  vtkSmartPointer<vtkRenderWindow> without = Build(variant, false);
  without->Render();
  const SSAOTest::FloatImage plain = SSAOTest::GrabWindow(without);
  vtkSmartPointer<vtkRenderWindow> window = Build(variant, true);
  window->Render();
  const SSAOTest::FloatImage shaded = SSAOTest::GrabWindow(window);
  long darkened = 0;
  long brightened = 0;
  for (size_t i = 0; i < plain.RGBA.size(); i += 4)
  {
    const float a = shaded.RGBA[i] + shaded.RGBA[i + 1] + shaded.RGBA[i + 2];
    const float b = plain.RGBA[i] + plain.RGBA[i + 1] + plain.RGBA[i + 2];
    darkened += b - a >= 3 * 8.f / 255.f ? 1 : 0;
    brightened += a - b > 3 * 2.5f / 255.f ? 1 : 0;
  }
  // Raised for two variants, edge pixels only: an edge filter (FXAA) after the pass blends
  // across the edges the AO made darker; with multisampling, the reference is antialiased
  // while the pass's single-sample G-buffer is not (a documented limitation), so edge pixels
  // against the dark background differ both ways.
  const bool edges = variant.find("fxaa") == 0 || variant == "multisamples";
  const long allowed = edges ? Width * Height / 200 : 0;
  std::printf("darkened %ld pixels, brightened %ld (allowed %ld)\n", darkened, brightened, allowed);
  const bool ok =
    darkened >= 500 && brightened <= allowed && SSAOTest::NoGLError(window, "after the frames");
  const int image = SSAOTest::CompareWithBaseline(argc, argv, window);
  return ok ? image : EXIT_FAILURE;
}
