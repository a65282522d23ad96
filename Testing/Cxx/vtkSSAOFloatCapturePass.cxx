// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOFloatCapturePass.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkTextureObject.h"
#include VTKSSAO_GL_HEADER

vtkStandardNewMacro(vtkSSAOFloatCapturePass);

vtkSSAOFloatCapturePass::vtkSSAOFloatCapturePass() = default;
vtkSSAOFloatCapturePass::~vtkSSAOFloatCapturePass() = default;

void vtkSSAOFloatCapturePass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  vtkRenderer* ren = s->GetRenderer();
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  int w, h, x, y;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (!renWin || !this->DelegatePass || w < 1 || h < 1)
  {
    vtkErrorMacro(<< "Nothing to capture.");
    return;
  }
  if (!this->FBO)
  {
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
    this->Color->SetContext(renWin);
    this->Color->SetInternalFormat(GL_RGBA32F);
    this->Color->SetFormat(GL_RGBA);
    this->Color->SetDataType(GL_FLOAT);
    this->Color->Allocate2D(w, h, 4, VTK_FLOAT);
    this->Depth = vtkSmartPointer<vtkTextureObject>::New();
    this->Depth->SetContext(renWin);
    this->Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    this->FBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->FBO->SetContext(renWin);
  }

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  this->FBO->Bind();
  this->FBO->AddColorAttachment(0, this->Color);
  this->FBO->AddDepthAttachment(this->Depth);
  this->FBO->Resize(w, h);
  this->FBO->ActivateDrawBuffers(1);
  this->FBO->ActivateReadBuffer(0);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);

  vtkRenderState s2(ren);
  s2.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  s2.SetFrameBuffer(this->FBO);
  this->DelegatePass->Render(&s2);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();

  this->FBO->Bind();
  this->FBO->ActivateReadBuffer(0);
  this->Width = w;
  this->Height = h;
  this->Pixels.assign(4 * static_cast<size_t>(w) * h, 0.f);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, this->Pixels.data());
  ostate->PopFramebufferBindings();
}

void vtkSSAOFloatCapturePass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  if (this->FBO)
  {
    this->FBO->ReleaseGraphicsResources(w);
    this->FBO = nullptr;
  }
  for (auto* tex : { &this->Color, &this->Depth })
  {
    if (*tex)
    {
      (*tex)->ReleaseGraphicsResources(w);
      *tex = nullptr;
    }
  }
}
