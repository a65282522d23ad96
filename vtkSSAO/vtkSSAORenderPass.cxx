// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPass.cxx: the object, the Render() sequence, the radius, the per-frame
// constants and the refinement state. Its settings are in vtkSSAORenderPassSettings.cxx; the
// GL work lives in vtkSSAORenderPassResources.cxx (targets), vtkSSAORenderPassGBuffer.cxx
// (inside the delegate's draws), vtkSSAORenderPassSolids.cxx (what lies behind the surfaces),
// vtkSSAORenderPassStages.cxx (the full-screen stages) and vtkSSAORenderPassTracer.cxx (the
// ray-traced refinement).
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkInformationIntegerKey.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include VTKSSAO_GL_HEADER

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkSSAORenderPass);
vtkInformationKeyMacro(vtkSSAORenderPass, SOLID, Integer);

namespace
{
// The vtkSSAORenderPass whose Render() is running, to tell a nested one (rendering is done
// on one thread).
vtkSSAORenderPass* ActivePass = nullptr;

// A VTK matrix (row-major) in GLM's layout (column-major).
glm::dmat4 ToGLM(vtkMatrix4x4* matrix)
{
  glm::dmat4 m;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      m[j][i] = matrix->GetElement(i, j);
    }
  }
  return m;
}

// Projection matrix (view to clip) of the renderer's camera for its tile.
glm::dmat4 ProjectionMatrix(vtkRenderer* ren)
{
  return ToGLM(
    ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
}

// The camera's world -> view transform.
glm::dmat4 ViewMatrix(vtkRenderer* ren)
{
  return ToGLM(ren->GetActiveCamera()->GetViewTransformMatrix());
}
}

//------------------------------------------------------------------------------
vtkSSAORenderPass::vtkSSAORenderPass()
  : Internals(new vtkInternals)
  , Views(new vtkViews)
{
  vtkNew<vtkRenderStepsPass> steps;
  this->SetDelegatePass(steps);
}

//------------------------------------------------------------------------------
vtkSSAORenderPass::~vtkSSAORenderPass() = default;

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::ViewConverged() const
{
  return this->ProgressiveRefinement &&
    (this->TracedFrames > 0 ? this->TracedFrames >= this->RefinementFrames
                            : this->RefinementFrame >= this->RefinementFrames);
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::GetConverged() const
{
  if (!this->ViewConverged())
  {
    return false;
  }
  // the other views of the renders since this view's previous one (all of a window's
  // renderers, or of every window rendered in turn)
  for (const auto& view : this->Views->Others)
  {
    if (view->Renderer && view->LastRender > this->Views->PreviousRender && !view->Converged)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// The state of ren's view becomes the pass's own (Internals and the per-view ivars); the
// previous view's is set aside, and the states of renderers that no longer exist released.
void vtkSSAORenderPass::SelectView(vtkRenderer* ren)
{
  vtkViews& views = *this->Views;
  const unsigned long render = ++views.Renders;
  if (views.Renderer != ren && views.LastRender != 0)
  {
    auto found = std::find_if(views.Others.begin(), views.Others.end(),
      [ren](const std::unique_ptr<vtkViews::State>& view) { return view->Renderer == ren; });
    std::unique_ptr<vtkViews::State> next;
    if (found != views.Others.end())
    {
      next = std::move(*found);
      views.Others.erase(found);
    }
    // the pass's own state as a view state, and back
    auto swapState = [this, &views](vtkViews::State& state)
    {
      std::swap(state.Internals, this->Internals);
      std::swap(state.EffectiveRadius, this->EffectiveRadius);
      std::swap(state.ProjectedRadius, this->ProjectedRadius);
      std::swap(state.RefinementFrame, this->RefinementFrame);
      std::swap(state.TracedFrames, this->TracedFrames);
      std::swap(state.LastRenderHadOcclusion, this->LastRenderHadOcclusion);
      std::swap(state.LastRender, views.LastRender);
    };
    if (views.Renderer)
    {
      // set the last view aside, and take ren's (or a new one)
      const bool converged = this->ViewConverged();
      if (!next)
      {
        next.reset(new vtkViews::State);
        next->Internals.reset(new vtkInternals);
      }
      swapState(*next); // ren's state in, the last view's into `next`
      next->Renderer = views.Renderer;
      next->Converged = converged;
      views.Others.push_back(std::move(next));
    }
    else if (next)
    {
      // the last view's renderer is gone: its state goes, ren's comes in
      swapState(*next);
      next->Internals->Release(ren->GetRenderWindow());
    }
    // (else the state of the renderer that is gone serves ren)
    // the views of renderers that no longer exist: their objects go, in their own contexts
    // (ren's window current again after)
    for (auto it = views.Others.begin(); it != views.Others.end();)
    {
      if (!(*it)->Renderer)
      {
        (*it)->Internals->Release(ren->GetRenderWindow());
        it = views.Others.erase(it);
      }
      else
      {
        ++it;
      }
    }
  }
  views.Renderer = ren;
  views.PreviousRender = views.LastRender;
  views.LastRender = render;
}

//------------------------------------------------------------------------------
// StageTiming: one stage of Render() bounded by glFinish, timed by the wall clock and by a
// pair of timestamp queries (ready once glFinish has returned).
class vtkSSAORenderPass::StageClock
{
public:
  StageClock(vtkSSAORenderPass* pass, int stage)
    : Internals(pass->StageTiming ? pass->Internals.get() : nullptr)
    , Stage(stage)
  {
    if (!this->Internals)
    {
      return;
    }
    glFinish();
    this->Queries = vtkOpenGLRenderTimer::IsSupported();
    if (this->Queries)
    {
      this->Internals->StageTimer.Reset();
      this->Internals->StageTimer.Start();
    }
    this->Start = std::chrono::steady_clock::now();
  }
  ~StageClock()
  {
    if (!this->Internals)
    {
      return;
    }
    vtkOpenGLRenderTimer& timer = this->Internals->StageTimer;
    if (this->Queries)
    {
      timer.Stop();
    }
    glFinish();
    const auto stop = std::chrono::steady_clock::now();
    this->Internals->StageWallTime[this->Stage] =
      std::chrono::duration<double, std::milli>(stop - this->Start).count();
    this->Internals->StageGPUTime[this->Stage] =
      this->Queries && timer.Ready() ? timer.GetElapsedMilliseconds() : -1.0;
    timer.Reset(); // no query outlives the stage
  }
  StageClock(const StageClock&) = delete;
  void operator=(const StageClock&) = delete;

private:
  vtkInternals* Internals;
  int Stage;
  bool Queries = false;
  std::chrono::steady_clock::time_point Start;
};

//------------------------------------------------------------------------------
double vtkSSAORenderPass::GetStageTime(int stage, bool gpu) const
{
  if (stage < 0 || stage >= NumberOfStages)
  {
    return -1.0;
  }
  return gpu ? this->Internals->StageGPUTime[stage] : this->Internals->StageWallTime[stage];
}

//------------------------------------------------------------------------------
const char* vtkSSAORenderPass::GetStageName(int stage)
{
  static const char* const names[NumberOfStages] = { "G-buffer draw", "view-z resolve",
    "second draw", "occlusion", "denoise rows", "denoise column", "upsampling", "ray tracing",
    "composite", "after composite" };
  return stage >= 0 && stage < NumberOfStages ? names[stage] : "unknown";
}

//------------------------------------------------------------------------------
double vtkSSAORenderPass::ComputeRadius(vtkRenderer* ren, double centre[3])
{
  std::fill(centre, centre + 3, std::numeric_limits<double>::quiet_NaN());
  double bounds[6];
  std::copy(this->SceneBounds, this->SceneBounds + 6, bounds);
  // (the comparisons are false for NaN: such bounds count as uninitialised)
  const bool explicitBounds =
    bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5];
  if (!explicitBounds)
  {
    ren->ComputeVisiblePropBounds(bounds);
  }
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return this->Radius; // nothing visible: the value does not matter
  }
  for (int i = 0; i < 3; ++i)
  {
    centre[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  }
  const double dx = bounds[1] - bounds[0];
  const double dy = bounds[3] - bounds[2];
  const double dz = bounds[5] - bounds[4];
  const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
  double radius = this->Radius;
  if (this->AutomaticRadius)
  {
    radius = this->RadiusFraction * diagonal;
    if (!(radius >= this->GetRadiusMinValue()) || !(radius <= this->GetRadiusMaxValue()))
    {
      vtkWarningMacro(<< "Automatic radius " << radius << " from bounds diagonal " << diagonal
                      << " is unusable; using Radius " << this->Radius << " instead.");
      radius = this->Radius;
    }
  }
  // No two points of the scene are farther apart than the diagonal of its bounds, so a
  // radius beyond it sees exactly the same occluders (binary visibility within R): the
  // larger value would only spread the samples outside the scene.
  if (radius > diagonal && diagonal >= this->GetRadiusMinValue())
  {
    radius = diagonal;
  }
  return radius;
}

//------------------------------------------------------------------------------
// The AO grid's scale for this frame (HalfResolution, AdaptiveResolution), from R's
// projection at the depth of the scene's centre; sets ProjectedRadius.
int vtkSSAORenderPass::ChooseAOScale(vtkRenderer* ren, int width, const double centre[3])
{
  this->ProjectedRadius = 0.0;
  if (std::isfinite(centre[0]) && std::isfinite(centre[1]) && std::isfinite(centre[2]))
  {
    const glm::dvec4 c = ViewMatrix(ren) * glm::dvec4(centre[0], centre[1], centre[2], 1.0);
    const glm::dmat4 proj = ProjectionMatrix(ren);
    // clip w: -z in perspective, 1 in parallel (as the occlusion shader's screenRadius)
    const double w = proj[2][3] * c.z + proj[3][3];
    const double r = this->EffectiveRadius * 0.5 * width * proj[0][0] / w;
    this->ProjectedRadius = w > 0.0 && std::isfinite(r) ? std::fabs(r) : 0.0;
  }
  if (!this->HalfResolution)
  {
    return 1;
  }
  if (!this->AdaptiveResolution)
  {
    return 2;
  }
  const double enter = 4.0 * SSAO_AO_PIXELS_PER_RADIUS;
  const double threshold =
    this->Internals->AOScale == 4 ? SSAO_RESOLUTION_HYSTERESIS * enter : enter;
  return this->ProjectedRadius >= threshold ? 4 : 2;
}

int vtkSSAORenderPass::GetAOScale() const
{
  return this->Internals->AOScale;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::UpdateRefinement(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  this->TracedFrames = 0;
  if (!this->ProgressiveRefinement || !in.AOHistory)
  {
    in.RefinementKey.clear();
    this->RefinementFrame = 1;
    return true;
  }
  // What the AO depends on: camera, viewport, props (anything that redraws them differently,
  // their data included), and the settings of the estimator.
  vtkRenderer* ren = s->GetRenderer();
  std::vector<double> key;
  vtkMatrix4x4* view = ren->GetActiveCamera()->GetViewTransformMatrix();
  key.insert(key.end(), &view->GetData()[0], &view->GetData()[0] + 16);
  const glm::dmat4& proj = in.Frame.ProjectionD;
  key.insert(key.end(), glm::value_ptr(proj), glm::value_ptr(proj) + 16);
  key.insert(key.end(),
    { static_cast<double>(in.Width), static_cast<double>(in.Height), this->EffectiveRadius,
      this->Bias, static_cast<double>(this->Method), static_cast<double>(this->KernelSize),
      static_cast<double>(this->HorizonSlices), static_cast<double>(this->HorizonSteps),
      this->ThinOccluderCompensation, this->OccluderThickness, this->HorizonThickness,
      static_cast<double>(in.BackFBO != nullptr), static_cast<double>(in.AOScale),
      static_cast<double>(this->RefinementMethod) });
  std::vector<std::uintptr_t> props;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (vtkActor2D::SafeDownCast(prop))
    {
      continue; // drawn over the composited image: a new text or legend changes no AO
    }
    props.push_back(reinterpret_cast<std::uintptr_t>(prop));
    props.push_back(prop->GetVisibility() ? prop->GetRedrawMTime() : 0);
  }
  // The camera's matrices are compared to 1e-6 (relative): a capture such as
  // vtkWindowToImageFilter recomputes the tile's aspect ratio in single precision, which
  // changes them by about 1e-8 (a change of 1e-6 moves a 4000-pixel image by 0.004 pixels:
  // no change of the view); the props exactly.
  bool still = in.AOValid && key.size() == in.RefinementKey.size() && props == in.RefinementProps;
  for (size_t i = 0; still && i < key.size(); ++i)
  {
    still = std::fabs(key[i] - in.RefinementKey[i]) <=
      1e-6 * std::max(std::fabs(key[i]), std::fabs(in.RefinementKey[i]));
  }
  if (!still)
  {
    in.RefinementKey = std::move(key);
    in.RefinementProps = std::move(props);
    this->RefinementFrame = 1;
    return true;
  }
  // Ray traced: the first render of the view showed the estimator, whose AO stays as the
  // fallback of the pixels the tracer does not hold; the still frames after it add rays.
  if (this->RefinementMethod == RayTracedRefinement && in.TraceSumsFBO &&
    in.TraceScene.Update(s, in.Context, this))
  {
    const int traced = this->RefinementFrame - 1; // in the sums before this frame
    in.Frame.RayTrace = traced < this->RefinementFrames;
    this->RefinementFrame += in.Frame.RayTrace ? 1 : 0;
    this->TracedFrames = this->RefinementFrame - 1;
    return false;
  }
  if (this->RefinementFrame >= this->RefinementFrames)
  {
    return false; // converged: the AO target holds the mean of RefinementFrames frames
  }
  ++this->RefinementFrame;
  return true;
}

//------------------------------------------------------------------------------
// The fixed sequence: clear GL errors; targets made or resized; the per-frame constants; the
// delegate's opaque part into the G-buffer (and the second depth layer); the view-z resolve,
// occlusion, denoiser and composite quads; the rest of the delegate; GL errors checked.
void vtkSSAORenderPass::Render(const vtkRenderState* s)
{
  // The pass inside its own delegate (a vtkSequencePass holding it, say; SetDelegatePass only
  // sees the delegate itself): rendering it again there would recur without end. The inner
  // render draws nothing, the outer one goes on.
  if (this->Internals->InRender)
  {
    vtkErrorMacro(<< "This vtkSSAORenderPass is inside its own delegate: that render of it "
                     "draws nothing. Remove the pass from its delegate's passes.");
    return;
  }
  // this renderer's view: its own targets and refinement (a pass shared by several)
  this->SelectView(s->GetRenderer());
  struct RenderScope
  {
    explicit RenderScope(vtkSSAORenderPass* pass)
      : Pass(pass)
    {
      this->Pass->Internals->InRender = true;
    }
    ~RenderScope()
    {
      vtkInternals& in = *this->Pass->Internals;
      in.InRender = false;
      if (in.ReleasePending)
      {
        in.ReleasePending = false;
        if (in.ReleaseWindow)
        {
          this->Pass->ReleaseGraphicsResources(in.ReleaseWindow);
        }
      }
    }
    vtkSSAORenderPass* Pass;
  } inRender(this);
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->LastRenderHadOcclusion = false;
  if (this->StageTiming)
  {
    this->Internals->StageWallTime.fill(-1.0);
    this->Internals->StageGPUTime.fill(-1.0);
  }

  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro(<< "vtkSSAORenderPass needs a vtkOpenGLRenderWindow.");
    return;
  }
  if (!this->DelegatePass)
  {
    vtkWarningMacro(<< "No delegate pass: only the background is rendered.");
    this->ClearViewport(renWin, ren);
    return;
  }

  // A vtkSSAORenderPass somewhere inside another's delegate: the outer one's G-buffer is
  // being filled, through the mappers' hooks of both; only the outer one may add its own.
  if (ActivePass && ActivePass != this)
  {
    vtkErrorMacro(<< "A vtkSSAORenderPass inside the delegate of another renders its delegate "
                     "without ambient occlusion of its own.");
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }

  // Hardware selection renders ids, not colours: no occlusion then, and the selector draws
  // the props itself.
  if (ren->GetSelector())
  {
    this->Internals->SelectionCamera->Render(s);
    this->NumberOfRenderedProps = this->Internals->SelectionCamera->GetNumberOfRenderedProps();
    return;
  }

  // The target: this renderer's tile of the window, or the framebuffer of an enclosing pass.
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
  if (auto* target = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
  {
    target->GetLastSize(w, h);
  }
  else
  {
    ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  }
  if (w < 1 || h < 1)
  {
    return; // an empty viewport shows nothing
  }

  // R and the AO grid's scale first: the targets' size depends on them
  double centre[3];
  this->EffectiveRadius = this->ComputeRadius(ren, centre);
  const int scale = this->ChooseAOScale(ren, w, centre);
  if (!this->UpdateGraphicsResources(renWin, w, h, scale))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->UpdateDelegateSplit();
  this->ComputeFrame(s);
  struct ActiveScope
  {
    explicit ActiveScope(vtkSSAORenderPass* pass) { ActivePass = pass; }
    ~ActiveScope() { ActivePass = nullptr; }
  } active(this);
  const vtkSSAOFrame& frame = this->Internals->Frame;

  vtkOpenGLState* ostate = renWin->GetState();
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);

    {
      StageClock clock(this, GBufferStage);
      this->RenderGBuffer(s);
    }

    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    if (this->NeedsViewZResolve(s))
    {
      StageClock clock(this, ViewZResolveStage);
      this->RenderViewZResolve(renWin);
    }
    // (without slabs, HorizonThickness 0, the AO shader reads nothing of it)
    if (frame.ComputeOcclusion && this->Internals->BackFBO && this->HorizonThickness > 0.0)
    {
      StageClock clock(this, BackLayerStage);
      this->RenderBackLayer(s);
    }
    // (only the solids deep enough for a slab record their hidden side)
    if (frame.ComputeOcclusion && this->Internals->BackFacesFBO && this->Internals->DrewDeepSolid)
    {
      StageClock clock(this, BackLayerStage);
      this->RenderHiddenSides(s);
    }
    if (frame.ComputeOcclusion)
    {
      StageClock clock(this, OcclusionStage);
      this->RenderOcclusion(renWin);
    }
    bool rowsDenoised = false;
    bool columnDenoised = false;
    if (this->Blur)
    {
      StageClock clock(this, DenoiseRowsStage);
      rowsDenoised = this->RenderDenoiseRows(renWin);
    }
    if (rowsDenoised && frame.AOScale > 1)
    {
      StageClock clock(this, DenoiseColumnStage);
      columnDenoised = this->RenderDenoiseColumn(renWin);
    }
    bool upsampled = false;
    if (frame.AOScale > 1)
    {
      StageClock clock(this, UpsampleStage);
      upsampled = this->RenderUpsample(renWin, columnDenoised);
    }

    if (frame.RayTrace)
    {
      StageClock clock(this, RayTraceStage);
      this->RenderRayTrace(renWin);
    }

    ostate->vtkglViewport(x, y, w, h);
    ostate->vtkglScissor(x, y, w, h);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    StageClock clock(this, CompositeStage);
    this->RenderComposite(renWin, ren, rowsDenoised, columnDenoised, upsampled);
  }
  {
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
    ostate->vtkglViewport(x, y, w, h);
    ostate->vtkglScissor(x, y, w, h);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    StageClock clock(this, AfterCompositeStage);
    this->RenderAfterComposite(s);
  }

  // the occlusion was computed (or is the converged one) and composited
  this->LastRenderHadOcclusion = this->Internals->AOValid && this->Internals->Composite.Ready();
  vtkOpenGLCheckErrorMacro("failed after Render");
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::SetDelegatePass(vtkRenderPass* delegatePass)
{
  if (vtkSSAORenderPass::SafeDownCast(delegatePass))
  {
    vtkErrorMacro(<< (delegatePass == this
                         ? "A vtkSSAORenderPass cannot be its own delegate"
                         : "A vtkSSAORenderPass cannot be the delegate of another")
                  << "; the delegate is left unchanged.");
    return;
  }
  this->Superclass::SetDelegatePass(delegatePass);
}

//------------------------------------------------------------------------------
// What an empty renderer shows, rather than whatever the framebuffer held.
void vtkSSAORenderPass::ClearViewport(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren)
{
  if (!renWin->GetErase() || !ren->GetErase())
  {
    return;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  int w = 0;
  int h = 0;
  int x = 0;
  int y = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
  ostate->vtkglScissor(x, y, w, h);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ren->Clear();
}

//------------------------------------------------------------------------------
// The per-frame constants every stage reads, computed once.
void vtkSSAORenderPass::ComputeFrame(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkSSAOFrame& frame = in.Frame;
  frame.Width = in.Width;
  frame.Height = in.Height;
  frame.AOScale = in.AOScale;
  frame.AOWidth = (in.Width + in.AOScale - 1) / in.AOScale;
  frame.AOHeight = (in.Height + in.AOScale - 1) / in.AOScale;
  frame.Radius = this->EffectiveRadius; // (Render computed it)
  frame.ProjectionD = ProjectionMatrix(ren);
  frame.ViewD = ViewMatrix(ren);
  frame.Unit = vtkSSAOLengthUnit(frame.Radius);
  {
    // the projection of the scene scaled by 1 / Unit: P diag(Unit, Unit, Unit, 1), times the
    // homogeneous factor that keeps VTK's normalisation (clip w = -z perspective, 1 parallel),
    // so that no entry carries the scene's scale
    const glm::dmat4 scaled =
      frame.ProjectionD * glm::scale(glm::dmat4(1.0), glm::dvec3(frame.Unit));
    frame.Projection = glm::mat4(scaled / (std::fabs(scaled[2][3]) + std::fabs(scaled[3][3])));
  }
  // view z from window coordinates for unlit mappers (vtkSSAOMapperViewZ.glsl)
  const glm::dmat4& proj = frame.ProjectionD; // proj[column][row]
  const double p22 = proj[2][2];
  const double p23 = proj[3][2];
  const double p32 = proj[2][3];
  const double p33 = proj[3][3];
  frame.ProjectionZ = glm::vec4(glm::dvec4(p22, p23, p32, p33));
  if (p32 != 0.0)
  {
    frame.FragCoordToViewZ =
      glm::vec4(0.f, 0.f, static_cast<float>(1.0 / p32), static_cast<float>(-p33 / p32));
  }
  else
  {
    frame.FragCoordToViewZ =
      glm::vec4(static_cast<float>(2.0 / p22), static_cast<float>(-(1.0 + p23) / p22), 0.f, 0.f);
  }
  // The depth test's resolution at the far plane: one step of the float window depth
  // (2^-24 in [0.5, 1)) over d(depth)/dz = 0.5 (P22 P33 - P23 P32) / w^2. Where it exceeds
  // SSAO_COARSE_DEPTH of the depth range (perspective near/far ratios below about 1e-3.2; a
  // parallel projection never), walls of solids thinner than a few steps fight in the depth
  // test: a pixel shows the back face behind the front one, and the AO reads it as a pit.
  double nearFar[2] = { 0.0, 0.0 };
  ren->GetActiveCamera()->GetClippingRange(nearFar);
  const double farW = -p32 * nearFar[1] + p33;
  const double slope = std::fabs(p22 * p33 - p23 * p32);
  const double farResolution = slope > 0.0 ? std::ldexp(1.0, -23) * farW * farW / slope : 0.0;
  const bool frontFirst = farResolution > SSAO_COARSE_DEPTH * std::fabs(nearFar[1] - nearFar[0]);
  if (frontFirst != in.FrontFacesFirst)
  {
    in.FrontFacesFirst = frontFirst;
    in.ShaderStageTime.Modified(); // the mappers' G-buffer shaders change
  }
  // false when progressive refinement has converged on this view (the AO target holds it),
  // or refines it by ray tracing
  frame.RayTrace = false;
  frame.ComputeOcclusion = this->UpdateRefinement(s);
  frame.TracedFrames = this->TracedFrames;
  // progressive refinement: frame j = k - 1 of the still view, its mean with the previous ones
  frame.RefinementIndex = this->ProgressiveRefinement ? this->RefinementFrame - 1 : 0;
  frame.Accumulate = frame.RefinementIndex > 0 && in.AOHistory;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Internals->InRender)
  {
    // during this pass's Render() (an observer of one of the delegate's mappers, say): the
    // G-buffer is bound and the stages still to run need their targets; released when the
    // frame is done
    this->Internals->ReleasePending = true;
    this->Internals->ReleaseWindow = w;
    return;
  }
  this->Superclass::ReleaseGraphicsResources(w);
  this->Internals->Release(w);
  // the other views (a pass shared by several renderers): those of w, and those whose window
  // is gone; a view in another window keeps its objects and its refinement
  for (const auto& view : this->Views->Others)
  {
    vtkInternals& other = *view->Internals;
    if (!other.Context || other.Context.GetPointer() == w || other.Stale())
    {
      other.Release(w);
    }
  }
}
