// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassGBuffer.cxx: the GL work of vtkSSAORenderPass that runs inside the
// delegate's draws, where other mappers' state is in force: the shader-replacement hooks that
// make every polydata mapper write the G-buffer, the G-buffer's and the second depth layer's
// draws, the per-target blending around them, the view-z resolve for other mappers' props,
// and the delegate's steps rendered after the composite. What lies behind the solids (their
// depth, the hidden sides' draw, culling) is in vtkSSAORenderPassSolids.cxx.
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkVolume.h"
#include VTKSSAO_GL_HEADER

#include "vtkSSAOCommonLib.h"
#include "vtkSSAOMapperGBuffer.h"
#include "vtkSSAOMapperViewZ.h"
#include "vtkSSAOResolveFS.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
// Clears the G-buffer's normal and view-z targets to "no G-buffer data" and "infinitely far",
// and the specular target (when there is one) to none, then leaves only the colour target
// active: clears and background quads of the delegate do not write the others, and a shader
// that does not write an active target leaves it undefined. The polydata mappers turn the
// targets on for their own draws (SetShaderParameters).
void ClearGBufferTargets(vtkOpenGLFramebufferObject* fbo, vtkOpenGLState* ostate)
{
  const int targets = fbo->GetNumberOfColorAttachments();
  int size[2];
  fbo->GetLastSize(size);
  vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
  ostate->vtkglScissor(0, 0, size[0], size[1]);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  fbo->ActivateDrawBuffers(targets);
  const float noGBuffer[4] = { static_cast<float>(SSAO_NO_GBUFFER),
    static_cast<float>(SSAO_NO_GBUFFER), 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 1, noGBuffer);
  const float farViewZ[4] = { static_cast<float>(SSAO_FAR_VIEW_Z), 0.f, 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 2, farViewZ);
  if (targets > 3)
  {
    const float noSpecular[4] = { 0.f, 0.f, 0.f, 0.f };
    glClearBufferfv(GL_COLOR, 3, noSpecular);
  }
  fbo->ActivateDrawBuffers(1);
}

// True when `source` declares the identifier `name` as a vec4 (not merely a longer identifier
// that starts with it).
bool DeclaresVec4(const std::string& source, const std::string& name)
{
  const std::string decl = "vec4 " + name;
  for (size_t pos = source.find(decl); pos != std::string::npos; pos = source.find(decl, pos + 1))
  {
    const size_t end = pos + decl.size();
    if (end >= source.size() ||
      !(std::isalnum(static_cast<unsigned char>(source[end])) || source[end] == '_'))
    {
      return true;
    }
  }
  return false;
}

// Whether a shader assigns gl_FragDepth (VTK's template names it in a comment as well).
bool WritesFragDepth(const std::string& source)
{
  const std::string name = "gl_FragDepth";
  for (size_t pos = source.find(name); pos != std::string::npos; pos = source.find(name, pos + 1))
  {
    size_t next = source.find_first_not_of(" \t", pos + name.size());
    if (next != std::string::npos && source[next] == '=' &&
      (next + 1 >= source.size() || source[next + 1] != '='))
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkSSAOGBufferClearPass);

void vtkSSAOGBufferClearPass::Render(const vtkRenderState* s)
{
  auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer());
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (fbo && renWin)
  {
    ClearGBufferTargets(fbo, renWin->GetState());
  }
}

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkSSAOSelectionPass);

void vtkSSAOSelectionPass::Render(const vtkRenderState* s)
{
  vtkRenderer* ren = s->GetRenderer();
  this->NumberOfRenderedProps = ren->GetSelector()
    ? ren->GetSelector()->Render(ren, s->GetPropArray(), s->GetPropArrayCount())
    : 0;
}

//------------------------------------------------------------------------------
void vtkSSAOSetBlending(int first, int last, bool enable)
{
  for (int i = first; i <= last; ++i)
  {
    if (enable)
    {
      glEnablei(GL_BLEND, i);
    }
    else
    {
      glDisablei(GL_BLEND, i);
    }
  }
}

//------------------------------------------------------------------------------
void vtkSSAOBeginSecondDraw(
  vtkOpenGLState* ostate, vtkOpenGLFramebufferObject* fbo, int width, int height, float nothing)
{
  ostate->PushFramebufferBindings();
  fbo->Bind();
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglScissor(0, 0, width, height);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
  fbo->ActivateDrawBuffers(1);
  const float clear[4] = { nothing, 0.f, 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 0, clear);
}

//------------------------------------------------------------------------------
vtkMapper* vtkSSAOActorPolyDataMapper(vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  return mapper &&
      (vtkOpenGLPolyDataMapper::SafeDownCast(mapper) || mapper->IsA("vtkCompositePolyDataMapper"))
    ? mapper
    : nullptr;
}

//------------------------------------------------------------------------------
// Compose the delegate's steps once, and again only when the delegate (or one of its steps)
// changes: the user's passes are put into sequences of the pass's own, never re-pointed.
void vtkSSAORenderPass::UpdateDelegateSplit()
{
  vtkSSAODelegateSplit& split = this->Internals->Split;
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  vtkCameraPass* camera = steps ? steps->GetCameraPass() : nullptr;
  const vtkMTimeType delegateTime = steps ? steps->GetMTime() : 0;
  const vtkMTimeType cameraTime = camera ? camera->GetMTime() : 0;
  if (split.Delegate == this->DelegatePass && split.DelegateTime == delegateTime &&
    split.CameraTime == cameraTime)
  {
    return;
  }
  split.Delegate = this->DelegatePass;
  split.DelegateTime = delegateTime;
  split.CameraTime = cameraTime;
  split.Steps = camera ? steps : nullptr;
  vtkNew<vtkRenderPassCollection> opaque;
  vtkNew<vtkRenderPassCollection> after;
  split.PostProcess = nullptr;
  if (split.Steps)
  {
    // Only the lights and the opaque geometry go into the G-buffer, after the targets' clear.
    opaque->AddItem(split.ClearTargets);
    for (vtkRenderPass* pass : { steps->GetLightsPass(), steps->GetOpaquePass() })
    {
      if (pass)
      {
        opaque->AddItem(pass);
      }
    }
    for (vtkRenderPass* pass :
      { steps->GetTranslucentPass(), steps->GetVolumetricPass(), steps->GetOverlayPass() })
    {
      if (pass)
      {
        after->AddItem(pass);
      }
    }
    split.PostProcess = steps->GetPostProcessPass();
    split.GBufferCamera->SetAspectRatioOverride(camera->GetAspectRatioOverride());
  }
  split.OpaqueSequence->SetPasses(opaque);
  split.AfterSequence->SetPasses(after);
  split.GBufferCamera->SetDelegatePass(split.OpaqueSequence);
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderGBuffer(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  const vtkSSAOFrame& frame = in.Frame;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLState* ostate = in.Context->GetState();

  ostate->PushFramebufferBindings();
  in.GBufferFBO->Bind();
  ostate->vtkglViewport(0, 0, frame.Width, frame.Height);
  ostate->vtkglScissor(0, 0, frame.Width, frame.Height);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  // normal and view-z targets to their markers (again inside a camera pass, after its clear)
  ClearGBufferTargets(in.GBufferFBO, ostate);

  vtkSSAODelegateSplit& split = in.Split;
  vtkRenderWindow* window = ren->GetRenderWindow();
  if (!split.Steps || !window->GetErase() || !ren->GetErase())
  {
    // The delegate will not clear (a renderer that does not erase, a delegate without a
    // camera pass): start from a defined G-buffer, background colour and far depth.
    const double* bg = ren->GetBackground();
    ostate->vtkglClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]),
      static_cast<float>(bg[2]), static_cast<float>(ren->GetBackgroundAlpha()));
    ostate->vtkglClearDepth(1.0);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // the hidden sides of closed solids culled where they can never show (CulledSide)
  in.CullHiddenSides = split.Steps && !this->DepthOnly && this->Method == Horizon &&
    this->HorizonThickness > 0.0 && this->SolidDetection && this->OnlyPolyDataActors(s);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  GLint cullMode = GL_BACK;
  glGetIntegerv(GL_CULL_FACE_MODE, &cullMode);
  vtkRenderState gbufferState(ren);
  gbufferState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  gbufferState.SetFrameBuffer(in.GBufferFBO);

  // the mappers' hooks (the pass in the props' RenderPasses() key), unless DepthOnly
  if (!this->DepthOnly)
  {
    this->PreRender(&gbufferState);
  }
  in.RenderingGBuffer = true;
  in.DrewSolid = in.DrewDeepSolid = in.DrewThinSolid = false;
  // the peeling test's sampler needs a texture on a unit even where it is off
  if (this->DepthPeeledThickness)
  {
    in.Noise->Activate();
  }
  // only the lights and the opaque geometry of a split delegate, else all of it
  vtkRenderPass* gbufferPass =
    split.Steps ? static_cast<vtkRenderPass*>(split.GBufferCamera) : this->DelegatePass;
  gbufferPass->Render(&gbufferState);
  this->NumberOfRenderedProps += gbufferPass->GetNumberOfRenderedProps();
  in.RenderingGBuffer = false;
  in.CullHiddenSides = false;
  ostate->vtkglCullFace(static_cast<unsigned int>(cullMode));
  if (this->DepthPeeledThickness)
  {
    in.Noise->Deactivate();
  }
  if (!this->DepthOnly)
  {
    this->PostRender(&gbufferState);
  }
  // blending of draw buffers 1 and 2 (3) back in line with the state VTK tracks for GL_BLEND
  if (ostate->GetEnumState(GL_BLEND))
  {
    vtkSSAOSetBlending(1, in.Specular ? 3 : 2, true);
  }

  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
// DepthPeeledThickness: the opaque props drawn again, with the same mapper shaders, into the
// second depth layer, where ssaoWriteGBuffer discards every fragment that is not behind the
// G-buffer's view z (vtkSSAOMapperGBuffer.glsl): the depth test keeps the nearest of the rest.
// The camera and lights are still those the delegate set up for the G-buffer.
void vtkSSAORenderPass::RenderBackLayer(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = in.Context->GetState();
  vtkSSAOBeginSecondDraw(
    ostate, in.BackFBO, in.Frame.Width, in.Frame.Height, static_cast<float>(SSAO_NOTHING_BEHIND));
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);

  vtkRenderState backState(s->GetRenderer());
  backState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  backState.SetFrameBuffer(in.BackFBO);
  in.ViewZ->Activate();
  this->PreRender(&backState);
  in.RenderingBackLayer = true;
  in.BackLayerOpaque->Render(&backState);
  in.RenderingBackLayer = false;
  this->PostRender(&backState);
  in.ViewZ->Deactivate();
  // blending of draw buffer 2 back in line with the state VTK tracks for GL_BLEND
  if (ostate->GetEnumState(GL_BLEND))
  {
    vtkSSAOSetBlending(2, 2, true);
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
// Whether every visible opaque prop is an actor whose mapper is a polydata mapper, so that
// every draw of the G-buffer pass goes through the pass's hooks (volumes and 2D props are
// drawn after the composite).
bool vtkSSAORenderPass::OnlyPolyDataActors(const vtkRenderState* s) const
{
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (!prop->GetVisibility() || vtkVolume::SafeDownCast(prop) || vtkActor2D::SafeDownCast(prop))
    {
      continue;
    }
    if (!vtkSSAOActorPolyDataMapper(prop) && prop->HasOpaqueGeometry())
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::NeedsViewZResolve(const vtkRenderState* s) const
{
  // the whole delegate went into the G-buffer (anything may have), or no hooks; else opaque
  // props whose mapper is no polydata mapper wrote depth but no view z
  return !this->Internals->Split.Steps || this->DepthOnly || !this->OnlyPolyDataActors(s);
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderViewZResolve(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  const vtkSSAOFrame& frame = in.Frame;
  vtkOpenGLState* ostate = renWin->GetState();
  // DepthOnly: every covered pixel, normals rebuilt from depth as well (a setting of its own)
  const bool normals = this->DepthOnly;
  if (!in.ReadyStage(renWin, in.Resolve, vtkSSAOResolveFS,
        normals ? "#define SSAO_RESOLVE_NORMALS\n" : "", this->ShaderBuildCount))
  {
    vtkErrorMacro(<< "Could not build the view-z resolve shader; props not drawn by polydata "
                     "mappers neither cast nor receive occlusion.");
    return;
  }
  const int w = frame.Width;
  const int h = frame.Height;
  const glm::dmat4 invProjD = glm::inverse(frame.ProjectionD);
  // View z as a ratio of two affine functions of pixel coordinates (x, y) and depth d:
  // ndc = (2x/w - 1, 2y/h - 1, 2d - 1, 1), so row . ndc = (2 r0/w) x + (2 r1/h) y + 2 r2 d +
  // (r3 - r0 - r1 - r2), for the z and w rows r of the inverse projection (double precision).
  auto depthCoefficients = [&](int row)
  {
    const double r0 = invProjD[0][row];
    const double r1 = invProjD[1][row];
    const double r2 = invProjD[2][row];
    const double r3 = invProjD[3][row];
    const double u = row == 3 ? 1.0 : 1.0 / frame.Unit;
    return glm::vec4(static_cast<float>(2.0 * r0 / w * u), static_cast<float>(2.0 * r1 / h * u),
      static_cast<float>(2.0 * r2 * u), static_cast<float>((r3 - r0 - r1 - r2) * u));
  };
  // (view positions in the shaders' unit, vtkSSAOFrame::Unit: the numerators divided by it)
  const glm::vec4 viewZNumerator = depthCoefficients(2);
  const glm::vec4 viewZDenominator = depthCoefficients(3);

  vtkSSAODrawInto(ostate, normals ? in.ResolveNormalFBO : in.ResolveFBO, w, h);
  vtkShaderProgram* program = in.Resolve.Quad->Program;
  if (normals)
  {
    in.ResolveNormalFBO->ActivateDrawBuffers(2);
    program->SetUniform4f("viewXNumerator", glm::value_ptr(depthCoefficients(0)));
    program->SetUniform4f("viewYNumerator", glm::value_ptr(depthCoefficients(1)));
    program->SetUniformi("parallelProjection", frame.ProjectionD[3][3] > 0.5 ? 1 : 0);
  }
  in.Depth->Activate();
  if (!normals) // (written, not read, when rebuilt)
  {
    in.Normal->Activate();
    program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  }
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  const int size[2] = { w, h };
  program->SetUniform2i("size", size);
  program->SetUniform4f("viewZNumerator", glm::value_ptr(viewZNumerator));
  program->SetUniform4f("viewZDenominator", glm::value_ptr(viewZDenominator));
  in.Resolve.Quad->Render();
  if (!normals)
  {
    in.Normal->Deactivate();
  }
  in.Depth->Deactivate();
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderAfterComposite(const vtkRenderState* s)
{
  vtkSSAODelegateSplit& split = this->Internals->Split;
  if (!split.Steps)
  {
    return; // the whole delegate went into the G-buffer
  }
  split.AfterSequence->Render(s);
  this->NumberOfRenderedProps += split.AfterSequence->GetNumberOfRenderedProps();
  if (split.PostProcess)
  {
    split.PostProcess->Render(s);
    this->NumberOfRenderedProps += split.PostProcess->GetNumberOfRenderedProps();
  }
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    // mark the place after lighting, where the normal is final; filled in Post
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl",
      "//VTK::Light::Impl\n  //VTK::SSAO::GBuffer::Impl\n", false);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::PostReplaceShaderValues(std::string&, std::string& geometryShader,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper) ||
    fragmentShader.find("//VTK::SSAO::GBuffer::Impl") == std::string::npos)
  {
    return true;
  }
  std::string gbuffer = vtkSSAOPrepareShader(vtkSSAOMapperGBuffer, "");
  if (this->DepthPeeledThickness)
  {
    gbuffer = "#define SSAO_PEEL\n" + gbuffer;
  }
  // coarse depth: back faces of solids yield to front faces, unless the mapper writes its own
  // depth (impostors: front-facing quads whose depth is the surface's)
  if (this->Internals->FrontFacesFirst && !WritesFragDepth(fragmentShader))
  {
    gbuffer = "#define SSAO_FRONT_FACES_FIRST\n" + gbuffer;
  }
  // View z: the view-space position where the shader has one (impostors update it to the
  // true surface point before lighting), else from the window coordinates.
  const bool hasPosition = DeclaresVec4(fragmentShader, "vertexVC");
  if (!hasPosition)
  {
    // (after a geometry shader, from the window depth alone: vtkSSAOMapperViewZ.glsl)
    if (geometryShader.find("main") != std::string::npos)
    {
      gbuffer += "#define SSAO_VIEWZ_FROM_DEPTH\n";
    }
    gbuffer += vtkSSAOMapperViewZ;
  }
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Output::Dec", "//VTK::Output::Dec\n" + gbuffer, false);
  // VTK's fragment normal, robust at any scale of the scene (vtkSSAOMapperGBuffer.glsl): the
  // G-buffer's normal and the colour's lighting both read it
  vtkShaderProgram::Substitute(
    fragmentShader, "normalize(normalVCVSOutput)", "ssaoRobustNormalize(normalVCVSOutput)", true);
  vtkShaderProgram::Substitute(fragmentShader, "normalize(cross(fdx,fdy))",
    "ssaoRobustNormalize(ssaoRobustCross(fdx, fdy))", true);
  // mappers without normals (e.g. unlit lines and points) get theirs from depth
  const bool hasNormal = fragmentShader.find("normalVCVSOutput") != std::string::npos;
  std::string write = "ssaoWriteGBuffer(";
  write += hasNormal ? "normalVCVSOutput, " : "vec3(0.0), ";
  write += hasPosition ? "vertexVC.z);" : "ssaoFragmentViewZ());";
  if (this->CompositeMode == AmbientDiffuseOnly)
  {
    // VTK's Phong lighting sums ambient, diffuse and specular light; other lighting has no
    // separate specular term (all of it is then attenuated)
    const bool phong =
      fragmentShader.find("ambientColor + diffuse + specular") != std::string::npos;
    write += phong ? "\n  ssaoWriteSpecular(specular);" : "\n  ssaoWriteSpecular(vec3(0.0));";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::SSAO::GBuffer::Impl", write, false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  vtkInternals& in = *this->Internals;
  const bool polyData = vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr;
  if (in.RenderingBackLayer)
  {
    // only the view z (output 2) into the second layer's one target; other mappers, which
    // write no view z, draw nothing there
    GLenum buffers[3] = { GL_NONE, GL_NONE, GL_COLOR_ATTACHMENT0 };
    in.Context->GetState()->vtkglDrawBuffers(polyData ? 3 : 1, buffers);
    if (polyData)
    {
      vtkSSAOSetBlending(2, 2, false);
    }
  }
  if (in.RenderingHiddenSides)
  {
    this->SetHiddenSideState(polyData ? this->RecordedSide(mapper, prop) : 0);
  }
  else if (in.RenderingGBuffer && polyData && in.CullHiddenSides)
  {
    // (the prop's own culling was set before its mapper's shader parameters)
    if (const int side = this->CulledSide(mapper, prop))
    {
      vtkOpenGLState* ostate = in.Context->GetState();
      ostate->vtkglEnable(GL_CULL_FACE);
      ostate->vtkglCullFace(side > 0 ? GL_BACK : GL_FRONT);
    }
  }
  if (polyData && program && program->IsUniformUsed("ssaoPeel"))
  {
    // the peeling test reads the G-buffer's view z in the second layer's draw; in the
    // G-buffer's own it is off, its sampler on the noise tile (never read, and not a target)
    program->SetUniformi("ssaoPeel", in.RenderingBackLayer ? 1 : 0);
    vtkTextureObject* front = in.RenderingBackLayer ? in.ViewZ : in.Noise;
    program->SetUniformi("ssaoFrontViewZ", front ? front->GetTextureUnit() : 0);
  }
  if ((in.RenderingGBuffer || in.RenderingBackLayer || in.RenderingHiddenSides) && polyData &&
    program)
  {
    // view z from window coordinates (vtkSSAOMapperViewZ.glsl: one of the two is declared)
    if (program->IsUniformUsed("ssaoFragCoordToViewZ"))
    {
      program->SetUniform4f("ssaoFragCoordToViewZ", glm::value_ptr(in.Frame.FragCoordToViewZ));
    }
    if (program->IsUniformUsed("ssaoProjectionZ"))
    {
      program->SetUniform4f("ssaoProjectionZ", glm::value_ptr(in.Frame.ProjectionZ));
    }
    // the G-buffer holds view z in the shaders' unit (vtkSSAOFrame::Unit)
    program->SetUniformf("ssaoInverseUnit", static_cast<float>(1.0 / in.Frame.Unit));
  }
  if ((in.RenderingGBuffer || in.RenderingBackLayer || in.RenderingHiddenSides) && polyData &&
    program && program->IsUniformUsed("ssaoSolidDepth"))
  {
    // what lies behind this prop's surface (SolidDetection, SOLID()): the horizon method's
    // slabs read it, and the face order of solids where the depth buffer is coarse (in every
    // draw of the prop: props with the same shader share its program)
    const bool slabs =
      (this->Method == Horizon && this->HorizonThickness > 0.0) || in.FrontFacesFirst;
    const double depth = slabs ? in.SolidDepth(mapper, prop, this->SolidDetection, nullptr) : 0.0;
    // in the hidden sides' draw, negative for a solid that may continue behind its nearest
    // hidden side (FindOverlappingSolids): the AO shader then takes no open space there
    const bool overlapping = in.RenderingHiddenSides && in.OverlappingSolids.count(prop) != 0;
    // (in the shaders' unit, at most "unlimited")
    const float unitDepth =
      static_cast<float>(std::min<double>(depth / in.Frame.Unit, SSAO_UNLIMITED_SOLID_DEPTH));
    program->SetUniformf("ssaoSolidDepth", overlapping ? -unitDepth : unitDepth);
    // (compared as the occlusion shader compares it with its uniform `thickness`)
    const double thickness = this->HorizonThickness * in.Frame.Radius;
    if (in.RenderingGBuffer)
    {
      in.DrewSolid = in.DrewSolid || depth > 0.0;
      in.DrewDeepSolid = in.DrewDeepSolid || (depth > 0.0 && depth >= thickness);
      in.DrewThinSolid = in.DrewThinSolid || (depth > 0.0 && depth < thickness);
    }
  }
  if (in.RenderingGBuffer && in.GBufferFBO)
  {
    // polydata mappers write the normal and view-z targets; other mappers only colour
    const bool specular = this->CompositeMode == AmbientDiffuseOnly && in.Specular;
    in.GBufferFBO->ActivateDrawBuffers(polyData ? (specular ? 4 : 3) : 1);
    if (polyData)
    {
      // Normals and z are written, never blended: with VTK's usual blending on, the targets
      // would be mixed with what lies under them (dst * (1 - alpha) is NaN when that is not a
      // number, e.g. where a background quad left a target undefined).
      vtkSSAOSetBlending(1, specular ? 3 : 2, false);
    }
  }
  return true;
}
