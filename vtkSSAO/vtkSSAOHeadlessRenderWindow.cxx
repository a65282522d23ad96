// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOHeadlessRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLState.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include VTKSSAO_GL_HEADER

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

vtkStandardNewMacro(vtkSSAOHeadlessRenderWindow);

// The EGL objects of one window: its display connection (EGL shares one per platform and
// process; it is never terminated here, other windows may use it) and its context.
struct vtkSSAOHeadlessRenderWindow::Context
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Handle = EGL_NO_CONTEXT;
  bool Tried = false;
  std::string Error;
};

//------------------------------------------------------------------------------
vtkSSAOHeadlessRenderWindow::vtkSSAOHeadlessRenderWindow()
  : EGL(new Context)
{
  // VTK renders into its own framebuffers; there is no default framebuffer to copy into
  this->FrameBlitMode = NoBlit;
  this->OwnContext = 1;
}

//------------------------------------------------------------------------------
vtkSSAOHeadlessRenderWindow::~vtkSSAOHeadlessRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
bool vtkSSAOHeadlessRenderWindow::CreateContext()
{
  Context& egl = *this->EGL;
  if (egl.Handle != EGL_NO_CONTEXT)
  {
    this->MakeCurrent();
    return true;
  }
  if (egl.Tried)
  {
    return false; // failed before: the reason is in egl.Error
  }
  egl.Tried = true;

  // Mesa's surfaceless platform: rendering with no window system at all
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
    eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!clientExtensions || !std::strstr(clientExtensions, "EGL_MESA_platform_surfaceless") ||
    !getPlatformDisplay)
  {
    egl.Error = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)";
    return false;
  }
  egl.Display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0;
  EGLint minor = 0;
  if (egl.Display == EGL_NO_DISPLAY || !eglInitialize(egl.Display, &major, &minor))
  {
    egl.Error = "eglInitialize failed on the surfaceless platform";
    egl.Display = EGL_NO_DISPLAY;
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    egl.Error = "EGL does not offer desktop OpenGL";
    return false;
  }
  // any OpenGL configuration: VTK renders into framebuffer objects of its own, so the
  // context needs neither colour nor depth buffers. The surfaceless platform has pbuffer
  // configurations only (EGL_SURFACE_TYPE would default to windows).
  const EGLint configAttributes[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
    EGL_PBUFFER_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(egl.Display, configAttributes, &config, 1, &configs) || configs < 1)
  {
    egl.Error = "EGL offers no OpenGL configuration on the surfaceless platform";
    return false;
  }
  // OpenGL 3.2 core, what VTK's OpenGL2 backend needs
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  egl.Handle = eglCreateContext(egl.Display, config, EGL_NO_CONTEXT, contextAttributes);
  if (egl.Handle == EGL_NO_CONTEXT)
  {
    egl.Error = "EGL could not create an OpenGL 3.2 core context";
    return false;
  }
  if (!eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl.Handle))
  {
    egl.Error = "the EGL context cannot be made current without a surface";
    eglDestroyContext(egl.Display, egl.Handle);
    egl.Handle = EGL_NO_CONTEXT;
    return false;
  }
  egl.Error.clear();
  this->SetSupportsOpenGL(1);
  this->SetIsDirect(1);
  this->OpenGLInit();
  return this->Initialized;
}

//------------------------------------------------------------------------------
const char* vtkSSAOHeadlessRenderWindow::GetContextError()
{
  return this->EGL->Error.c_str();
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::OpenGLInitContext()
{
  if (this->Initialized)
  {
    return;
  }
  this->ContextCreationTime.Modified();
  // A GLEW built for GLX loads the OpenGL entry points first, then fails on GLX for want of a
  // display: that code is expected here, the context being EGL's.
  const GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro("GLEW could not be initialized: " << reinterpret_cast<const char*>(
                    glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2)
  {
    vtkErrorMacro("the EGL context does not offer OpenGL 3.2");
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;
  GLfloat lineWidthRange[2] = { 1.f, 1.f };
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineWidthRange);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? lineWidthRange[1] : 1.f;
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::Initialize()
{
  this->CreateContext();
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::Finalize()
{
  Context& egl = *this->EGL;
  if (egl.Handle == EGL_NO_CONTEXT)
  {
    return;
  }
  this->MakeCurrent();
  this->ReleaseGraphicsResources(this);
  eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl.Display, egl.Handle);
  egl.Handle = EGL_NO_CONTEXT;
  egl.Tried = false;
  this->Initialized = false;
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::MakeCurrent()
{
  Context& egl = *this->EGL;
  if (egl.Handle != EGL_NO_CONTEXT && eglGetCurrentContext() != egl.Handle)
  {
    eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl.Handle);
  }
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::ReleaseCurrent()
{
  Context& egl = *this->EGL;
  if (egl.Handle != EGL_NO_CONTEXT && eglGetCurrentContext() == egl.Handle)
  {
    eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
bool vtkSSAOHeadlessRenderWindow::IsCurrent()
{
  return this->EGL->Handle != EGL_NO_CONTEXT && eglGetCurrentContext() == this->EGL->Handle;
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::Render()
{
  const bool firstTry = !this->EGL->Tried;
  if (!this->CreateContext())
  {
    if (firstTry)
    {
      vtkErrorMacro("cannot render: " << this->EGL->Error);
    }
    return;
  }
  this->Superclass::Render();
}

//------------------------------------------------------------------------------
void vtkSSAOHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << (this->EGL->Handle != EGL_NO_CONTEXT ? "EGL, surfaceless" : "none")
     << "\n";
  os << indent << "ContextError: " << (this->EGL->Error.empty() ? "(none)" : this->EGL->Error)
     << "\n";
}
