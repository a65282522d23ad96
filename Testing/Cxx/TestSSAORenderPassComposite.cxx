// SPDX-License-Identifier: BSD-3-Clause
// Composite modes and AO colour, read back as floats, and an image test of the three:
// multiply the lit colour (left, default), ambient and diffuse light only (middle), AO colour
// blue (right). Scene: a shiny sphere in a corner (floor and wall with broad highlights, so
// that specular light reaches the occluded corner), radius twice the sphere's.
//
// Exact properties checked, pixel by pixel, against the same view without AO (colour C) and
// without specular light (C0, the sphere's specular coefficient 0), specular S = C - C0:
// - ambient+diffuse only equals multiply wherever S = 0, and is brighter than multiply by at
//   least 2 levels on highlight pixels (S > 0.1) where the AO factor (AO-only output) is below
//   0.9 (>= 100 of them);
// - AO colour (0, 0, 1): red and green as with black, blue as without AO (C.b);
// - switching back to multiply gives the multiply image again (mapper shaders rebuilt twice).
#include "SSAOScenes.h"
#include "vtkSSAOTestUtilities.h"
#include "vtkSSAOTestingRenderPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
using SSAOTest::Check;

vtkActor* BuildScene(vtkRenderer* renderer)
{
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddCorner(renderer, 4.0);
  // broad highlights on floor and wall, into the occluded corner
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* quad = actors->GetNextActor())
  {
    quad->GetProperty()->SetSpecular(0.5);
    quad->GetProperty()->SetSpecularPower(3.0);
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.6);
  sphere->SetCenter(0.75, 0.0, 0.65);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.55, 0.3);
  actor->GetProperty()->SetSpecular(0.8);
  actor->GetProperty()->SetSpecularPower(12.0);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.4, 0.0, 0.4);
  camera->SetPosition(3.2, -0.6, 2.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(40.0);
  renderer->ResetCameraClippingRange();
  return actor;
}

void Configure(vtkSSAOTestingRenderPass* ssao, int mode, bool blue)
{
  ssao->SetRadius(1.2);
  ssao->SetCompositeMode(mode);
  if (blue)
  {
    ssao->SetAOColor(0.0, 0.0, 1.0);
  }
}
}

int TestSSAORenderPassComposite(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  BuildScene(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  vtkNew<vtkRenderStepsPass> plainPass;
  vtkNew<vtkSSAOTestingRenderPass> ssao;
  Check(ssao->GetCompositeMode() == vtkSSAOTestingRenderPass::MultiplyColor,
    "CompositeMode defaults to MultiplyColor");
  Check(
    ssao->GetAOColor()[0] == 0.0 && ssao->GetAOColor()[1] == 0.0 && ssao->GetAOColor()[2] == 0.0,
    "AOColor defaults to black");
  const SSAOTest::FloatImage plain = SSAOTest::RenderFloat(window, renderer, plainPass);
  std::vector<double> specular;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    specular.push_back(actor->GetProperty()->GetSpecular());
    actor->GetProperty()->SetSpecular(0.0);
  }
  const SSAOTest::FloatImage noSpecular = SSAOTest::RenderFloat(window, renderer, plainPass);
  actors->InitTraversal();
  for (double value : specular)
  {
    actors->GetNextActor()->GetProperty()->SetSpecular(value);
  }

  Configure(ssao, vtkSSAOTestingRenderPass::MultiplyColor, false);
  const SSAOTest::FloatImage multiply = SSAOTest::RenderFloat(window, renderer, ssao);
  const int resources = ssao->GetGraphicsResourceCreationCount();
  Configure(ssao, vtkSSAOTestingRenderPass::AmbientDiffuseOnly, false);
  const SSAOTest::FloatImage ambientDiffuse = SSAOTest::RenderFloat(window, renderer, ssao);
  Check(ssao->GetGraphicsResourceCreationCount() == resources + 1,
    "one specular target (4 bytes/pixel) more");
  Configure(ssao, vtkSSAOTestingRenderPass::MultiplyColor, true);
  const SSAOTest::FloatImage blue = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetAOColor(0.0, 0.0, 0.0);
  const SSAOTest::FloatImage multiplyAgain = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetOutputModeToAmbientOcclusion();
  const SSAOTest::FloatImage factor = SSAOTest::RenderFloat(window, renderer, ssao);
  ssao->SetOutputModeToComposite();
  Check(multiplyAgain.RGBA == multiply.RGBA, "back to multiply: the multiply image again");

  const float level = 1.f / 255.f;
  long specularFree = 0;
  long specularFreeDiffering = 0;
  long occludedHighlights = 0;
  long darkerHighlights = 0;
  long brighterHighlights = 0;
  long occluded = 0;
  long blueWrong = 0;
  for (int y = 0; y < plain.Height; ++y)
  {
    for (int x = 0; x < plain.Width; ++x)
    {
      const float* c = plain.At(x, y);
      const float* c0 = noSpecular.At(x, y);
      const float* m = multiply.At(x, y);
      const float* a = ambientDiffuse.At(x, y);
      const float* b = blue.At(x, y);
      float s = 0.f;
      for (int k = 0; k < 3; ++k)
      {
        s = std::max(s, c[k] - c0[k]);
      }
      const bool occludedHere = factor.At(x, y)[0] < 0.9f;
      occluded += occludedHere ? 1 : 0;
      if (s <= 0.5f * level)
      {
        ++specularFree;
        bool differs = false;
        for (int k = 0; k < 3; ++k)
        {
          differs = differs || std::fabs(a[k] - m[k]) > 0.5f * level;
        }
        specularFreeDiffering += differs ? 1 : 0;
      }
      else if (s > 0.1f && occludedHere)
      {
        ++occludedHighlights;
        bool brighter = false;
        bool darker = false;
        for (int k = 0; k < 3; ++k)
        {
          brighter = brighter || a[k] > m[k] + 2.f * level;
          darker = darker || a[k] < m[k] - 0.5f * level;
        }
        brighterHighlights += brighter ? 1 : 0;
        darkerHighlights += darker ? 1 : 0;
      }
      // AO colour: red and green as with black, blue as without AO
      if (b[0] != m[0] || b[1] != m[1] || std::fabs(b[2] - c[2]) > 0.5f * level)
      {
        ++blueWrong;
      }
    }
  }
  std::printf("occluded pixels %ld; without specular light %ld (ambient+diffuse differing from "
              "multiply: %ld); occluded highlights %ld (brighter %ld, darker %ld); AO colour "
              "pixels wrong %ld\n",
    occluded, specularFree, specularFreeDiffering, occludedHighlights, brighterHighlights,
    darkerHighlights, blueWrong);
  Check(occluded > 2000, "the corner and the sphere's contact are occluded (factor < 0.9)");
  Check(specularFree > 1000 && specularFreeDiffering == 0,
    "without specular light the two modes are identical");
  Check(occludedHighlights >= 100 && brighterHighlights >= 100 && darkerHighlights == 0,
    "occluded highlights keep their specular light");
  Check(blueWrong == 0, "AO colour blue: red and green attenuated, blue untouched");

  // image test: the three side by side
  vtkNew<vtkRenderer> renderers[3];
  vtkNew<vtkSSAOTestingRenderPass> passes[3];
  vtkNew<vtkRenderWindow> tiles;
  tiles->SetSize(600, 200);
  for (int i = 0; i < 3; ++i)
  {
    BuildScene(renderers[i]);
    renderers[i]->SetViewport(i / 3.0, 0.0, (i + 1) / 3.0, 1.0);
    Configure(passes[i],
      i == 1 ? vtkSSAOTestingRenderPass::AmbientDiffuseOnly
             : vtkSSAOTestingRenderPass::MultiplyColor,
      i == 2);
    renderers[i]->SetPass(passes[i]);
    tiles->AddRenderer(renderers[i]);
  }
  tiles->Render();
  const int result = SSAOTest::CompareWithBaseline(argc, argv, tiles);
  return SSAOTest::Finish(result);
}
