// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassTracer.cxx: the ray-traced refinement of vtkSSAORenderPass. While the view
// is still, every frame traces more visibility rays per pixel against the opaque props'
// triangles, so that the mean converges to the ray-traced AO of the real geometry, which no
// number of frames of a screen-space estimator reaches. The triangles and their hierarchy are
// a vtkSSAOTraceScene (vtkSSAOTraceScene.h); two full-screen stages find
// each pixel's surface point once per still view (vtkSSAOTracePrimaryFS.glsl) and add rays in
// every still frame (vtkSSAOTraceFS.glsl).
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include VTKSSAO_GL_HEADER

#include "vtkSSAOTraceFS.h"
#include "vtkSSAOTraceLib.h"
#include "vtkSSAOTracePrimaryFS.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
int vtkSSAORenderPass::GetRayTracingSceneBuildCount() const
{
  return this->Internals->TraceScene.GetBuildCount();
}

vtkIdType vtkSSAORenderPass::GetRayTracedTriangles() const
{
  return static_cast<vtkIdType>(this->Internals->TraceScene.GetTriangles());
}

vtkIdType vtkSSAORenderPass::GetRayTracingSceneBytes() const
{
  return this->Internals->TraceScene.GetBytes();
}

//------------------------------------------------------------------------------
// First still frame: each pixel's surface point and normal, and the sums cleared.
bool vtkSSAORenderPass::RenderTracePrimary(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  const vtkSSAOFrame& frame = in.Frame;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.ReadyStage(
        renWin, in.TracePrimary, vtkSSAOTracePrimaryFS, std::string(), this->ShaderBuildCount))
  {
    return false;
  }
  vtkSSAODrawInto(ostate, in.TracePrimaryFBO, frame.Width, frame.Height);
  in.TracePrimaryFBO->ActivateDrawBuffers(2);
  vtkShaderProgram* program = in.TracePrimary.Quad->Program;
  in.Depth->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  in.TraceScene.GetNodes()->Activate();
  in.TraceScene.GetTriangleTexels()->Activate();
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("viewZTex", in.ViewZ->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  program->SetUniformi("bvhNodes", in.TraceScene.GetNodes()->GetTextureUnit());
  program->SetUniformi("bvhTriangles", in.TraceScene.GetTriangleTexels()->GetTextureUnit());
  glm::mat4 projection = frame.Projection;
  program->SetUniformMatrix4x4("projMatrix", glm::value_ptr(projection));
  const int size[2] = { frame.Width, frame.Height };
  program->SetUniform2i("size", size);
  // view positions in the shaders' unit -> the scene's coordinates (relative to its centre,
  // in its unit): a uniform scale by viewToSceneScale after a rigid motion
  const double sceneUnit = in.TraceScene.GetUnit();
  const glm::dmat4 viewToScene = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / sceneUnit)) *
    glm::translate(glm::dmat4(1.0), -in.TraceScene.GetOrigin()) * glm::inverse(frame.ViewD) *
    glm::scale(glm::dmat4(1.0), glm::dvec3(frame.Unit));
  glm::mat4 viewToSceneF(viewToScene);
  program->SetUniformMatrix4x4("viewToScene", glm::value_ptr(viewToSceneF));
  program->SetUniformf("viewToSceneScale", static_cast<float>(frame.Unit / sceneUnit));
  // the rasterised point and the traced one lie on the same triangle at the same pixel
  // centre: they differ by the rounding of view z and of the relative coordinates (view
  // units of the shaders)
  program->SetUniformf("searchLength",
    static_cast<float>((2e-3 * frame.Radius + 1e-6 * in.TraceScene.GetDiagonal()) / frame.Unit));
  in.TracePrimary.Quad->Render();
  in.TraceScene.GetTriangleTexels()->Deactivate();
  in.TraceScene.GetNodes()->Deactivate();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.Depth->Deactivate();
  ostate->PopFramebufferBindings();

  // the sums start at zero
  vtkSSAODrawInto(ostate, in.TraceSumsFBO, frame.Width, frame.Height);
  ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->PopFramebufferBindings();
  in.TraceRays = 0;
  return true;
}

//------------------------------------------------------------------------------
// Every still frame: RefinementRaysPerFrame more rays per pixel, added to the sums.
void vtkSSAORenderPass::RenderRayTrace(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  const vtkSSAOFrame& frame = in.Frame;
  vtkOpenGLState* ostate = renWin->GetState();
  const bool ready = (frame.TracedFrames > 1 || this->RenderTracePrimary(renWin)) &&
    in.ReadyStage(renWin, in.Trace, vtkSSAOTraceFS, std::string(), this->ShaderBuildCount);
  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the ray-traced refinement's shaders; refining with the "
                     "estimator instead.");
    in.TraceScene.Disable(); // until the props change
    in.RefinementKey.clear();
    this->TracedFrames = 0;
    in.Frame.TracedFrames = 0;
    return;
  }
  vtkSSAODrawInto(ostate, in.TraceSumsFBO, frame.Width, frame.Height);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
  ostate->vtkglBlendEquation(GL_FUNC_ADD);

  vtkShaderProgram* program = in.Trace.Quad->Program;
  in.TraceOrigin->Activate();
  in.TraceNormal->Activate();
  in.TraceScene.GetNodes()->Activate();
  in.TraceScene.GetTriangleTexels()->Activate();
  program->SetUniformi("originTex", in.TraceOrigin->GetTextureUnit());
  program->SetUniformi("hitNormalTex", in.TraceNormal->GetTextureUnit());
  program->SetUniformi("bvhNodes", in.TraceScene.GetNodes()->GetTextureUnit());
  program->SetUniformi("bvhTriangles", in.TraceScene.GetTriangleTexels()->GetTextureUnit());
  const int size[2] = { frame.Width, frame.Height };
  program->SetUniform2i("size", size);
  // ray j of a pixel (j counted over the still view's frames) has the offset fract(a (j + 1))
  const double j = static_cast<double>(in.TraceRays) + 1.0;
  const float start[2] = { static_cast<float>(j * SSAO_R2_A1 - std::floor(j * SSAO_R2_A1)),
    static_cast<float>(j * SSAO_R2_A2 - std::floor(j * SSAO_R2_A2)) };
  program->SetUniform2f("sequenceStart", start);
  program->SetUniformi("raysPerFrame", this->RefinementRaysPerFrame);
  // (lengths in the scene's unit)
  const double sceneUnit = in.TraceScene.GetUnit();
  program->SetUniformf("radius", static_cast<float>(frame.Radius / sceneUnit));
  // as the reference: float vertices relative to the centre carry errors of about 1e-7 of the
  // scene's size, and 1e-5 R is negligible against R
  program->SetUniformf("rayOffset",
    static_cast<float>((1e-6 * in.TraceScene.GetDiagonal() + 1e-5 * frame.Radius) / sceneUnit));
  in.Trace.Quad->Render();
  in.TraceRays += this->RefinementRaysPerFrame;
  in.TraceScene.GetTriangleTexels()->Deactivate();
  in.TraceScene.GetNodes()->Deactivate();
  in.TraceNormal->Deactivate();
  in.TraceOrigin->Deactivate();
  ostate->vtkglDisable(GL_BLEND);
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
double vtkSSAORenderPass::GetRefinementError()
{
  vtkInternals& in = *this->Internals;
  const int n = this->TracedFrames;
  if (n < 2 || !in.TraceSumsFBO || !in.TracePrimaryFBO || !in.Context || in.Stale())
  {
    return -1.0;
  }
  vtkOpenGLRenderWindow* renWin = in.Context;
  renWin->MakeCurrent();
  const std::size_t pixels = static_cast<std::size_t>(in.Width) * in.Height;
  std::vector<float> sums(2 * pixels);
  std::vector<float> origin(4 * pixels);
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushReadFramebufferBinding();
  ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  in.TraceSumsFBO->Bind(GL_READ_FRAMEBUFFER);
  in.TraceSumsFBO->ActivateReadBuffer(0);
  glReadPixels(0, 0, in.Width, in.Height, GL_RG, GL_FLOAT, sums.data());
  in.TracePrimaryFBO->Bind(GL_READ_FRAMEBUFFER);
  in.TracePrimaryFBO->ActivateReadBuffer(0);
  glReadPixels(0, 0, in.Width, in.Height, GL_RGBA, GL_FLOAT, origin.data());
  ostate->PopReadFramebufferBinding();
  double acc = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < pixels; ++i)
  {
    if (origin[4 * i + 3] > 0.5f)
    {
      const double mean = sums[2 * i] / n;
      const double variance = std::max(0.0, (sums[2 * i + 1] - n * mean * mean) / (n - 1));
      acc += variance / n;
      ++count;
    }
  }
  return count ? std::sqrt(acc / count) : -1.0;
}
