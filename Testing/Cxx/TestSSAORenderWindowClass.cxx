// SPDX-License-Identifier: BSD-3-Clause
// Numeric test: the suite renders through the window class the VTK under test was built for,
// so that a run meant to be headless cannot fall back to X in silence. The expected class is
// VTKSSAO_EXPECTED_RENDER_WINDOW when set (scripts/test-osmesa.sh sets
// vtkOSOpenGLRenderWindow), otherwise what VTK selects: from VTK 9.4 on at run time
// (VTK_DEFAULT_OPENGL_WINDOW, else vtkXOpenGLRenderWindow with a display, else
// vtkEGLRenderWindow), before from its build configuration (vtkRenderingOpenGLConfigure.h):
// vtkOSOpenGLRenderWindow for an OSMesa build, vtkXOpenGLRenderWindow for an X build. One frame
// with the pass then has to render: the flat plane reads AO 1 (>= 0.99) and a box on it darkens the
// plane beside its foot, no pixel is NaN, and no OpenGL error is left behind.
#include "vtkSSAOCompat.h" // for VTKSSAO_VTK_WINDOW_AT_RUN_TIME
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRenderingOpenGLConfigure.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
std::string ExpectedWindowClass()
{
  if (const char* expected = std::getenv("VTKSSAO_EXPECTED_RENDER_WINDOW"))
  {
    if (*expected)
    {
      return expected;
    }
  }
#if VTKSSAO_VTK_WINDOW_AT_RUN_TIME && defined(VTK_USE_X)
  const char* chosen = std::getenv("VTK_DEFAULT_OPENGL_WINDOW");
  if (chosen && *chosen)
  {
    return chosen;
  }
  const char* display = std::getenv("DISPLAY");
  return display && *display ? "vtkXOpenGLRenderWindow" : "vtkEGLRenderWindow";
#elif defined(VTK_OPENGL_HAS_OSMESA)
  return "vtkOSOpenGLRenderWindow";
#elif defined(VTK_USE_X)
  return "vtkXOpenGLRenderWindow";
#else
  return std::string(); // another platform: the class is not checked, only the frame
#endif
}
}

int TestSSAORenderWindowClass(int, char*[])
{
  vtkNew<vtkRenderWindow> window;
  const std::string expected = ExpectedWindowClass();
  std::printf("render window class %s, expected %s\n", window->GetClassName(),
    expected.empty() ? "(any)" : expected.c_str());
  SSAOTest::Check(expected.empty() || expected == window->GetClassName(),
    "vtkRenderWindow::New() gives the expected window class");

  window->SetSize(200, 160);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 0, 1);
  window->AddRenderer(renderer);

  // a unit box standing on a plane, seen from above at an angle
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-4, -4, 0);
  plane->SetPoint1(4, -4, 0);
  plane->SetPoint2(-4, 4, 0);
  plane->SetResolution(8, 8);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  renderer->AddActor(planeActor);
  vtkNew<vtkCubeSource> box;
  box->SetCenter(0, 0, 0.5);
  vtkNew<vtkPolyDataMapper> boxMapper;
  boxMapper->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkActor> boxActor;
  boxActor->SetMapper(boxMapper);
  renderer->AddActor(boxActor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -6, 7);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkSSAORenderPass> ssao;
  ssao->SetRadius(1.0);
  ssao->SetOutputModeToAmbientOcclusion();
  window->Render();
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  SSAOTest::Check(glWindow != nullptr, "the window is an OpenGL render window");
  if (glWindow)
  {
    int major = 0;
    int minor = 0;
    glWindow->GetOpenGLVersion(major, minor);
    std::printf("OpenGL %d.%d context\n", major, minor);
    SSAOTest::Check(major > 3 || (major == 3 && minor >= 2), "an OpenGL 3.2 context or newer");
  }

  const SSAOTest::FloatImage image = SSAOTest::RenderFloat(window, renderer, ssao);
  SSAOTest::Check(SSAOTest::AllFiniteInUnitRange(image), "no pixel is NaN or out of [0, 1]");

  // the plane far from the box (a corner of the view) is unoccluded; the plane at the box's
  // foot, in front of it, is occluded
  double corner[2];
  double foot[2];
  const double cornerWorld[3] = { -3.0, -2.5, 0.0 };
  const double footWorld[3] = { 0.0, -0.6, 0.0 };
  SSAOTest::WorldToPixel(renderer, cornerWorld, corner);
  SSAOTest::WorldToPixel(renderer, footWorld, foot);
  const float* cornerAO = image.At(static_cast<int>(corner[0]), static_cast<int>(corner[1]));
  const float* footAO = image.At(static_cast<int>(foot[0]), static_cast<int>(foot[1]));
  std::printf("AO on the open plane %.4f, at the box's foot %.4f\n", cornerAO[0], footAO[0]);
  SSAOTest::Check(
    !SSAOTest::IsMagentaBackground(cornerAO) && cornerAO[0] >= 0.99f, "the open plane reads AO 1");
  SSAOTest::Check(!SSAOTest::IsMagentaBackground(footAO) && footAO[0] < 0.9f,
    "the plane at the box's foot is occluded");
  SSAOTest::Check(SSAOTest::NoGLError(window, "the frame"), "no OpenGL error left behind");
  return SSAOTest::Finish();
}
