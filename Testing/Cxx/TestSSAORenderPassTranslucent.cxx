// SPDX-License-Identifier: BSD-3-Clause
// Image test: a translucent sphere over the AO-shaded spheres-on-a-plane scene. The
// translucent actor is rendered after the composite: it neither casts nor receives AO and
// depth-tests against the opaque scene (the part of it below the plane is hidden).
// Read-back checks: the translucent sphere changes the image where it is, and the AO factor
// of the opaque scene is not changed by it (it casts no occlusion).
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int TestSSAORenderPassTranslucent(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(renderer);

  vtkNew<vtkSphereSource> source;
  source->SetCenter(-0.5, -2.5, 0.3);
  source->SetRadius(1.6);
  source->SetThetaResolution(48);
  source->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> glass;
  glass->SetMapper(mapper);
  glass->GetProperty()->SetColor(0.2, 0.9, 0.9);
  glass->GetProperty()->SetOpacity(0.35);

  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  // fix the radius so that adding the sphere does not change it through the bounds
  const SSAOTest::FloatImage without = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetRadius(ssao->GetEffectiveRadius());
  renderer->AddActor(glass);
  glass->VisibilityOff();
  const SSAOTest::FloatImage reference = SSAOTest::RenderFloat(window, renderer, ssao);
  glass->VisibilityOn();
  const SSAOTest::FloatImage with = SSAOTest::RenderFloat(window, renderer, ssao);

  // Where the glass is, colours differ from the AO-only gray; elsewhere the AO factor
  // must be identical to the render without it (it casts no AO).
  long changed = 0;
  for (size_t i = 0; i < with.RGBA.size(); i += 4)
  {
    const bool same = std::fabs(with.RGBA[i] - reference.RGBA[i]) == 0.f &&
      std::fabs(with.RGBA[i + 1] - reference.RGBA[i + 1]) == 0.f &&
      std::fabs(with.RGBA[i + 2] - reference.RGBA[i + 2]) == 0.f;
    if (!same)
    {
      ++changed;
      // a changed pixel must show the cyan glass: more green than red
      if (!(with.RGBA[i + 1] > with.RGBA[i]))
      {
        std::printf("pixel %zu changed without showing the glass\n", i / 4);
        return EXIT_FAILURE;
      }
    }
  }
  std::printf("pixels changed by the translucent sphere: %ld\n", changed);
  if (changed < 2000 || without.RGBA != reference.RGBA)
  {
    std::printf("the translucent sphere is missing or changed the opaque scene's AO\n");
    return EXIT_FAILURE;
  }

  ssao->SetOutputModeToComposite();
  renderer->SetPass(ssao);
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
