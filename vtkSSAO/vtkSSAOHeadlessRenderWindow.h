// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAOHeadlessRenderWindow
 * @brief   A render window with no X server, for a VTK built for X11 only.
 *
 * A VTK built for X11 (Debian's, for one) gives vtkXOpenGLRenderWindow, which aborts the
 * process when no X display can be opened. This window renders without any: it makes an
 * OpenGL 3.2 core context on EGL's surfaceless platform (EGL_MESA_platform_surfaceless; with
 * Mesa, llvmpipe or the GPU's driver), current with no surface, and lets VTK render into its
 * own offscreen framebuffers, which vtkWindowToImageFilter reads as usual. It is a
 * vtkGenericOpenGLRenderWindow that owns its context.
 *
 * A GLEW built for GLX (Debian's) loads the OpenGL entry points and then fails on GLX's own
 * extensions for want of a GLX display (GLEW_ERROR_NO_GLX_DISPLAY); an EGL context needs none
 * of them, so this window accepts that code where vtkOpenGLRenderWindow would stop. Nothing
 * is compiled in when VTK renders without X already (OSMesa or EGL builds): there,
 * vtkRenderWindow::New() needs no display.
 *
 * @code
 * vtkNew<vtkSSAOHeadlessRenderWindow> window;
 * if (!window->CreateContext()) { ... no EGL either: report it, do not render ... }
 * window->AddRenderer(renderer);
 * window->SetSize(800, 600);
 * window->Render();
 * @endcode
 *
 * The Python package (vtkssao.simple, vtkssao-render, vtkssao-view's scripted mode) uses it
 * when the X display cannot be opened.
 */
#ifndef vtkSSAOHeadlessRenderWindow_h
#define vtkSSAOHeadlessRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkSSAOModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKSSAO_EXPORT vtkSSAOHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkSSAOHeadlessRenderWindow* New();
  vtkTypeMacro(vtkSSAOHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Makes the EGL context (once) and makes it current. Returns false, with the reason in
   * GetContextError(), when EGL offers no surfaceless OpenGL 3.2 context; the window then
   * renders nothing. Render() calls it on first use.
   */
  bool CreateContext();

  /**
   * Why CreateContext() failed; empty when it has not, or succeeded.
   */
  const char* GetContextError();

  ///@{
  /**
   * The context's life: made current by VTK through these, released by Finalize().
   */
  void Initialize() override;
  void Finalize() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  void Render() override;
  ///@}

  /**
   * Initialises VTK's OpenGL state for the context, accepting GLEW's
   * GLEW_ERROR_NO_GLX_DISPLAY (see the class description).
   */
  void OpenGLInitContext() override;

protected:
  vtkSSAOHeadlessRenderWindow();
  ~vtkSSAOHeadlessRenderWindow() override;

private:
  vtkSSAOHeadlessRenderWindow(const vtkSSAOHeadlessRenderWindow&) = delete;
  void operator=(const vtkSSAOHeadlessRenderWindow&) = delete;

  struct Context;
  std::unique_ptr<Context> EGL;
};

#endif
