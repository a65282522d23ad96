// SPDX-License-Identifier: BSD-3-Clause
// Renders a sphere on a plane with vtkSSAORenderPass from an installed vtkSSAO and writes
// a PNG: the smallest complete use of the package from C++.
#include "vtkSSAORenderPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUTPUT.png\n", argv[0]);
    return EXIT_FAILURE;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, 1);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-3, -3, 0.5);
  plane->SetPoint1(3, -3, 0.5);
  plane->SetPoint2(-3, 3, 0.5);
  for (vtkPolyDataAlgorithm* source :
    { static_cast<vtkPolyDataAlgorithm*>(sphere), static_cast<vtkPolyDataAlgorithm*>(plane) })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
  renderer->GetActiveCamera()->Elevation(-55);
  renderer->ResetCamera();

  vtkNew<vtkSSAORenderPass> ssao;
  renderer->SetPass(ssao);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(320, 240);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[1]);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::printf("ssao_consumer: radius %g, wrote %s\n", ssao->GetEffectiveRadius(), argv[1]);
  return writer->GetErrorCode() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
