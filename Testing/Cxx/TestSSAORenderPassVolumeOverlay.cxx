// SPDX-License-Identifier: BSD-3-Clause
// Image test: a GPU-ray-cast volume and a 2D text overlay over the AO-shaded spheres-on-a-plane
// scene. Both are rendered after the composite. Read-back checks in AO-only mode, where every
// AO-shaded pixel is gray: the volume's red and the text's green survive (they receive no AO,
// they were drawn after it), and the plane hides the lower half of the volume (it depth-tests
// against the opaque scene's restored depth): fewer red pixels with the plane than without.
// Read from the window: the GPU volume mapper does not render into the float capture
// framebuffer of the other tests (vtkSSAOFloatCapturePass), a limitation of that helper.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSampleFunction.h"
#include "vtkSphere.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstdlib>

namespace
{
void Count(const SSAOTest::FloatImage& image, long& red, long& green)
{
  red = 0;
  green = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      red += p[0] > p[1] + 0.1f && p[0] > p[2] + 0.1f ? 1 : 0;
      green += p[1] > 0.5f && p[0] < 0.3f && p[2] < 0.3f ? 1 : 0;
    }
  }
}
}

int TestSSAORenderPassVolumeOverlay(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.3, 0.35, 0.45);
  SSAOScenes::AddSpheresOnPlane(renderer);
  vtkActor* plane = vtkActor::SafeDownCast(renderer->GetActors()->GetLastItem());

  // a fuzzy ball of density centred on the plane: its lower half lies below it
  vtkNew<vtkSphere> sphere;
  sphere->SetCenter(2.6, 1.8, 0.0);
  sphere->SetRadius(0.0);
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(sphere);
  sample->SetModelBounds(1.4, 3.8, 0.6, 3.0, -1.2, 1.2);
  sample->SetSampleDimensions(32, 32, 32);
  sample->SetOutputScalarTypeToFloat();
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(sample->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.1, 0.05);
  color->AddRGBPoint(1.44, 1.0, 0.1, 0.05);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.6); // squared distance from the centre
  opacity->AddPoint(1.0, 0.3);
  opacity->AddPoint(1.1, 0.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);

  vtkNew<vtkTextActor> text;
  text->SetInput("vtkSSAO");
  text->GetTextProperty()->SetFontSize(28);
  text->GetTextProperty()->SetColor(0.0, 1.0, 0.0);
  text->SetDisplayPosition(10, 10);
  renderer->AddViewProp(text);

  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetOutputModeToAmbientOcclusion();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->AddRenderer(renderer);

  renderer->SetPass(ssao);
  long redWithPlane, greenWithPlane, redWithoutPlane, greenWithoutPlane;
  window->Render();
  Count(SSAOTest::GrabWindow(window), redWithPlane, greenWithPlane);
  plane->VisibilityOff();
  window->Render();
  Count(SSAOTest::GrabWindow(window), redWithoutPlane, greenWithoutPlane);
  plane->VisibilityOn();
  std::printf("red (volume) pixels: %ld with the plane, %ld without; green (text) pixels: %ld\n",
    redWithPlane, redWithoutPlane, greenWithPlane);
  // Without a depth test against the plane both counts would be equal; from this camera the
  // plane hides about a quarter of the ball (the rest of its lower half is behind the upper
  // half), so at least 10 % fewer red pixels are required.
  if (redWithPlane < 500 || greenWithPlane < 100 ||
    redWithPlane > 0.9 * static_cast<double>(redWithoutPlane))
  {
    std::printf("the volume or the overlay received AO, or the volume ignored the plane's depth\n");
    return EXIT_FAILURE;
  }

  ssao->SetOutputModeToComposite();
  window->Render();
  return SSAOTest::CompareWithBaseline(argc, argv, window);
}
