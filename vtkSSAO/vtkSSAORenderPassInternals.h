// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassInternals.h (private, not installed): the state vtkSSAORenderPass keeps
// between frames, shared by its source files:
// - vtkSSAORenderPass.cxx: object, settings, the Render() sequence, radius, refinement;
// - vtkSSAORenderPassResources.cxx: textures and framebuffers, walked through one table;
// - vtkSSAORenderPassGBuffer.cxx: everything that runs inside the delegate's draws (shader
//   hooks, G-buffer, second depth layer), the view-z resolve and the after-composite steps;
// - vtkSSAORenderPassSolids.cxx: what lies behind the surfaces: each prop's depth of solid,
//   the hidden sides' draw of the deep solids, the culling of sides that never show;
// - vtkSSAORenderPassStages.cxx: the pass's own full-screen stages (occlusion, denoiser,
//   composite) and their sample patterns;
// - vtkSSAORenderPassTracer.cxx: the ray-traced refinement's stages (primary hits, visibility
//   rays) and its error estimate; the triangles and their hierarchy are a vtkSSAOTraceScene
//   (vtkSSAOTraceScene.h/.cxx), a helper class of its own.
#ifndef vtkSSAORenderPassInternals_h
#define vtkSSAORenderPassInternals_h

#include "vtkSSAORenderPass.h"

#include "vtkCameraPass.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkRenderPass.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSSAOTraceScene.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimeStamp.h"
#include "vtkWeakPointer.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
class vtkAbstractMapper;
VTK_ABI_NAMESPACE_END

VTK_ABI_NAMESPACE_BEGIN
class vtkDataObject;
class vtkMapper;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkProp;
class vtkRenderStepsPass;
VTK_ABI_NAMESPACE_END

/**
 * First step of the G-buffer's camera pass, after the renderer's own clear (which reaches
 * every active draw buffer): the normal and view-z targets to "no G-buffer data" and
 * "infinitely far", then only the colour target active (vtkSSAORenderPassGBuffer.cxx).
 */
class vtkSSAOGBufferClearPass : public vtkRenderPass
{
public:
  static vtkSSAOGBufferClearPass* New();
  vtkTypeMacro(vtkSSAOGBufferClearPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override;

protected:
  vtkSSAOGBufferClearPass() = default;
  ~vtkSSAOGBufferClearPass() override = default;

private:
  vtkSSAOGBufferClearPass(const vtkSSAOGBufferClearPass&) = delete;
  void operator=(const vtkSSAOGBufferClearPass&) = delete;
};

/**
 * Hardware selection through a render pass: the props are drawn by the selector, as
 * vtkRenderer::UpdateGeometry does without passes (a vtkRenderStepsPass would draw them
 * without announcing each prop to the selector, and the selection would come back empty).
 */
class vtkSSAOSelectionPass : public vtkRenderPass
{
public:
  static vtkSSAOSelectionPass* New();
  vtkTypeMacro(vtkSSAOSelectionPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override;

protected:
  vtkSSAOSelectionPass() = default;
  ~vtkSSAOSelectionPass() override = default;

private:
  vtkSSAOSelectionPass(const vtkSSAOSelectionPass&) = delete;
  void operator=(const vtkSSAOSelectionPass&) = delete;
};

/**
 * The per-frame constants: computed once at the start of each frame (ComputeFrame), read by
 * every stage.
 */
struct vtkSSAOFrame
{
  int Width = 0; // the G-buffer's (viewport's) size
  int Height = 0;
  int AOScale = 1; // G-buffer pixels per AO pixel along each axis (2: HalfResolution)
  int AOWidth = 0; // the AO targets' size
  int AOHeight = 0;
  double Radius = 1.0; // the effective radius, world units
  // The shaders' unit of length: every view-space length they see (the G-buffer's view z,
  // positions, the radius, bias, thicknesses) is in units of a power of two near R, so that
  // no intermediate leaves float range, whatever the scene's size (squares of lengths of
  // 1e19 overflow, of 1e-20 underflow); a power of two scales exactly.
  double Unit = 1.0;
  glm::dmat4 ViewD = glm::dmat4(1.0);       // world -> view, double precision
  glm::dmat4 ProjectionD = glm::dmat4(1.0); // view -> clip, double precision
  // view (in Unit) -> clip, for the shaders: ProjectionD diag(Unit, Unit, Unit, 1) up to a
  // homogeneous factor (ComputeFrame)
  glm::mat4 Projection = glm::mat4(1.f);
  // coefficients of ssaoFragCoordToViewZ (vtkSSAOMapperViewZ.glsl)
  glm::vec4 FragCoordToViewZ = glm::vec4(0.f);
  // P22, P23, P32, P33 of the projection, for view z from the window depth alone
  // (ssaoProjectionZ, vtkSSAOMapperViewZ.glsl)
  glm::vec4 ProjectionZ = glm::vec4(0.f);
  // progressive refinement: this frame's index j = k - 1 in the still view (0 otherwise),
  // and whether it is averaged with the previous frames' mean
  int RefinementIndex = 0;
  bool Accumulate = false;
  // false when refinement has converged on this view: the AO target already holds it
  bool ComputeOcclusion = true;
  // ray-traced refinement: this still frame adds visibility rays (RayTrace), and the sums
  // hold TracedFrames frames after it (0: the estimator's AO is shown)
  bool RayTrace = false;
  int TracedFrames = 0;
};

/**
 * How the delegate is rendered, decided once per delegate (and again when it changes): a
 * vtkRenderStepsPass with a camera pass is split, its lights and opaque passes into the
 * G-buffer through a camera pass of the pass's own, its translucent, volumetric, overlay and
 * post-process passes after the composite; any other delegate goes whole into the G-buffer.
 * The user's passes are composed, never re-pointed.
 */
struct vtkSSAODelegateSplit
{
  vtkWeakPointer<vtkRenderPass> Delegate; // what the split was built for
  vtkMTimeType DelegateTime = 0;          // its MTime, and its camera pass's, then
  vtkMTimeType CameraTime = 0;
  vtkRenderStepsPass* Steps = nullptr; // the delegate, when split (it holds the delegate)
  vtkNew<vtkSSAOGBufferClearPass> ClearTargets;
  vtkNew<vtkCameraPass> GBufferCamera; // camera, then OpaqueSequence
  vtkNew<vtkSequencePass> OpaqueSequence;
  vtkNew<vtkSequencePass> AfterSequence; // translucent, volumetric, overlay
  vtkRenderPass* PostProcess = nullptr;
};

/**
 * The textures and framebuffers, and the size they have. vtkSSAORenderPassResources.cxx holds
 * the table that says what each one is, when it is needed and where it is attached.
 */
struct vtkSSAOTargets
{
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  // Context's GetContextCreationTime() when the pass's objects were made in it (0: none made):
  // when it changes, the window released its context's objects, the shader cache's programs
  // with them, without telling the pass (vtkSSAORenderPass::UpdateGraphicsResources)
  vtkMTimeType ContextTime = 0;
  int Width = 0; // size the targets have now (0: not made yet)
  int Height = 0;
  int AOScale = 1;

  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Normal;
  vtkSmartPointer<vtkTextureObject>
    ViewZ; // linear view-space z, R32F (RG32F with the depth of solid: horizon)
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> AO;
  vtkSmartPointer<vtkTextureObject> BlurSums; // the denoiser's row sums
  vtkSmartPointer<vtkTextureObject> Noise;
  vtkSmartPointer<vtkTextureObject> Specular;       // AmbientDiffuseOnly: specular light
  vtkSmartPointer<vtkTextureObject> AOHistory;      // progressive refinement: previous mean AO
  vtkSmartPointer<vtkTextureObject> AODenoised;     // HalfResolution: denoised AO to upsample
  vtkSmartPointer<vtkTextureObject> AOUpsampled;    // and its factors of 2x2 G-buffer pixels
  vtkSmartPointer<vtkTextureObject> BackZ;          // DepthPeeledThickness: second layer's view z
  vtkSmartPointer<vtkTextureObject> BackDepth;      // and its depth buffer
  vtkSmartPointer<vtkTextureObject> BackFaces;      // BackFaceDepth: nearest hidden side's view z
  vtkSmartPointer<vtkTextureObject> BackFacesDepth; // and its depth buffer
  vtkSmartPointer<vtkTextureObject> TraceOrigin;    // ray-traced refinement: primary hits
  vtkSmartPointer<vtkTextureObject> TraceNormal;    // and their normals
  vtkSmartPointer<vtkTextureObject> TraceSums;      // sums of the frames' visibility, and squares
  vtkSmartPointer<vtkOpenGLFramebufferObject> GBufferFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ResolveFBO;       // view z only
  vtkSmartPointer<vtkOpenGLFramebufferObject> ResolveNormalFBO; // view z, normal: DepthOnly
  vtkSmartPointer<vtkOpenGLFramebufferObject> AOFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> BlurFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ColumnFBO;    // HalfResolution: AODenoised
  vtkSmartPointer<vtkOpenGLFramebufferObject> UpsampleFBO;  // and AOUpsampled
  vtkSmartPointer<vtkOpenGLFramebufferObject> BackFBO;      // DepthPeeledThickness
  vtkSmartPointer<vtkOpenGLFramebufferObject> BackFacesFBO; // BackFaceDepth: the hidden sides' draw
  vtkSmartPointer<vtkOpenGLFramebufferObject> TracePrimaryFBO; // TraceOrigin, TraceNormal
  vtkSmartPointer<vtkOpenGLFramebufferObject> TraceSumsFBO;
};

class vtkSSAORenderPass::vtkInternals : public vtkSSAOTargets
{
public:
  // inside Render(): entering it again is the pass inside its own delegate
  bool InRender = false;
  // ReleaseGraphicsResources() called during Render() (from an observer of a mapper, say):
  // the targets in use are released when the frame is done, for this window
  bool ReleasePending = false;
  vtkWeakPointer<vtkWindow> ReleaseWindow;
  // The full-screen programs. A stage keeps the programs of its last few compile-time
  // settings (a switch back to one of them builds nothing); a program pushed out of that
  // bounded cache, or released, gives its GL resources back, so that an application that
  // sweeps settings does not grow without bound.
  static constexpr size_t MaxProgramsPerStage = 4;
  struct Stage
  {
    struct Program
    {
      std::string Settings;
      std::unique_ptr<vtkOpenGLQuadHelper> Quad;
    };
    std::list<Program> Programs;         // most recently used first
    vtkOpenGLQuadHelper* Quad = nullptr; // the current one (Programs.front()), or none
    std::string Settings;                // its settings
    bool Ready() const
    {
      return this->Quad && this->Quad->Program && this->Quad->Program->GetCompiled();
    }
    void Release(vtkWindow* w);
  };
  Stage Resolve;
  Stage Occlusion;
  Stage DenoiseRows;
  Stage DenoiseColumn;
  Stage Upsample;
  Stage Composite;
  Stage TracePrimary;
  Stage Trace;
  // every stage above, for what is done to all of them (release, forget)
  std::array<Stage*, 8> AllStages()
  {
    return { &this->Resolve, &this->Occlusion, &this->DenoiseRows, &this->DenoiseColumn,
      &this->Upsample, &this->Composite, &this->TracePrimary, &this->Trace };
  }
  vtkSSAOTraceScene TraceScene; // the ray-traced refinement's triangles and hierarchy
  int TraceRays = 0;            // rays per pixel in the sums (the sequence's next index)

  vtkSSAOFrame Frame;
  vtkSSAODelegateSplit Split;

  // progressive refinement: what the accumulated AO was computed for, and whether the AO
  // and denoiser targets still hold it
  std::vector<double> RefinementKey;
  std::vector<std::uintptr_t> RefinementProps;
  bool AOValid = false;
  // when the G-buffer layout the mappers write last changed (GetShaderStageMTime)
  vtkTimeStamp ShaderStageTime;
  // the depth buffer is too coarse for the clipping range: in the G-buffer draw the back
  // faces of solids yield to front faces a few depth steps behind them (ComputeFrame)
  bool FrontFacesFirst = false;

  std::vector<float> Kernel;
  int KernelFrame = 0; // refinement frame the kernel was generated for

  // true while the delegate fills the G-buffer, while the opaque props fill the second
  // depth layer, and while they draw the solids' hidden sides (BackFaceDepth)
  bool RenderingGBuffer = false;
  bool RenderingBackLayer = false;
  bool RenderingHiddenSides = false;
  // in this G-buffer draw, the hidden sides of closed solids may be culled (CulledSide): every
  // opaque prop is drawn by a polydata mapper through the hooks, so no other draw inherits
  // the culling
  bool CullHiddenSides = false;
  // what the G-buffer draw found behind the props' surfaces (SetShaderParameters): a solid,
  // a solid at least as deep as the slabs (HorizonThickness R), one shallower; the occlusion
  // shader compiles only the code they need
  bool DrewSolid = false;
  bool DrewDeepSolid = false;
  bool DrewThinSolid = false;

  // SolidDetection: the classification of every dataset drawn, valid while the dataset lives
  // and its MTime is unchanged (vtkSSAORenderPassGBuffer.cxx, SolidDepth)
  struct SolidEntry
  {
    vtkWeakPointer<vtkDataObject> Data;
    vtkMTimeType MTime = 0;
    bool Solid = false;
    double Thickness = 0.0;   // data units
    int Orientation = 0;      // vtkSSAOSurfaceClassifier::GetOrientation()
    bool Overlapping = false; // vtkSSAOSurfaceClassifier::GetOverlapping()
  };
  std::unordered_map<const vtkDataObject*, SolidEntry> Solids;
  int SolidClassifications = 0; // how many datasets were classified (tests read the cache)
  // The depth of solid behind `prop`'s surface in view (= world) units: 0 for a shell,
  // infinity for a solid without an estimated thickness (SSAO_UNLIMITED_SOLID_DEPTH in the
  // G-buffer).
  // `hiddenFacing` (when not null) receives which side of the prop's polygons is hidden
  // behind its visible side: 1 the back-facing one, -1 the front-facing one (a solid wound
  // inward, or mirrored by the prop's matrix), 0 none known (a shell).
  // `overlapping` (when not null) receives whether more of the solid may lie behind its
  // nearest hidden side (vtkSSAOSurfaceClassifier::GetOverlapping(); false for a SOLID()
  // key, which declares one closed solid; true with SolidDetection off, and for a shell).
  double SolidDepth(vtkAbstractMapper* mapper, vtkProp* prop, bool detect, int* hiddenFacing,
    bool* overlapping = nullptr);
  // BackFaceDepth: the props of this frame's hidden sides' draw whose solid may continue
  // behind its nearest hidden side: their own pieces overlap, or their bounds overlap those
  // of another prop that draws a deep solid (RenderHiddenSides)
  std::unordered_set<const vtkProp*> OverlappingSolids;

  // StageTiming: the last timed frame's milliseconds per stage (-1: did not run), by the
  // wall clock and by timestamp queries
  std::array<double, vtkSSAORenderPass::NumberOfStages> StageWallTime;
  std::array<double, vtkSSAORenderPass::NumberOfStages> StageGPUTime;
  vtkOpenGLRenderTimer StageTimer;

  vtkNew<vtkCameraPass> SelectionCamera; // camera, then the selector's own prop rendering
  vtkNew<vtkOpaquePass> BackLayerOpaque; // the second depth layer's draw of the opaque props

  vtkInternals();
  ~vtkInternals();

  // vtkSSAORenderPassResources.cxx
  void Release(vtkWindow* w);
  // Drops every GL object and program the pass holds without a GL call, for a context that
  // released them already or is gone.
  void Forget();
  // True when the objects' context released them, or its window is gone (ContextTime).
  bool Stale() const;
  // Build (when `settings` differ from the stage's) or bind a full-screen program; false
  // when it is unusable.
  bool ReadyStage(vtkOpenGLRenderWindow* renWin, Stage& stage, const char* source,
    const std::string& settings, int& buildCount);
};

/// Enables or disables blending of draw buffers [first, last] of the bound framebuffer
/// (VTK's state tracks GL_BLEND for all of them at once).
void vtkSSAOSetBlending(int first, int last, bool enable);

/// A second draw of the opaque props (the second depth layer, the hidden sides): its target
/// bound (the bindings pushed) with the G-buffer's viewport, depth cleared to far and the
/// colour target to `nothing` (vtkSSAORenderPassGBuffer.cxx).
void vtkSSAOBeginSecondDraw(
  vtkOpenGLState* ostate, vtkOpenGLFramebufferObject* fbo, int width, int height, float nothing);

/**
 * The views a pass shared by several renderers renders besides the last one (whose state is
 * the pass's own: its Internals and per-view ivars). Render() swaps the renderer's state in
 * (SelectView), so that each view keeps its targets and its refinement; states of renderers
 * that no longer exist are released.
 */
struct vtkSSAORenderPass::vtkViews
{
  struct State
  {
    vtkWeakPointer<vtkRenderer> Renderer;
    std::unique_ptr<vtkInternals> Internals;
    double EffectiveRadius = 1.0;
    double ProjectedRadius = 0.0;
    int RefinementFrame = 0;
    int TracedFrames = 0;
    bool LastRenderHadOcclusion = false;
    bool Converged = false;       // ViewConverged() when it was set aside
    unsigned long LastRender = 0; // Renders when it was last rendered
  };
  vtkWeakPointer<vtkRenderer> Renderer; // the pass's own state's (null: none rendered yet)
  unsigned long Renders = 0;            // renders of the pass
  unsigned long LastRender = 0;         // of the pass's own state's view
  unsigned long PreviousRender = 0;     // the one before (0: none)
  std::vector<std::unique_ptr<State>> Others;
};

/// The mapper of `prop` when it is an actor whose draws all go through the pass's hooks (else
/// null): a polydata mapper, or a composite one, which draws its blocks with polydata mappers
/// (by name: vtkCompositePolyDataMapper2, an OpenGL polydata mapper, until VTK 9.3, then
/// vtkCompositePolyDataMapper, which is none and draws through vtkOpenGLBatchedPolyDataMapper).
vtkMapper* vtkSSAOActorPolyDataMapper(vtkProp* prop);

/// Pushes the framebuffer bindings, binds `fbo` with its first draw buffer active and sets
/// viewport and scissor to its w x h pixels; the caller pops the bindings.
void vtkSSAODrawInto(vtkOpenGLState* ostate, vtkOpenGLFramebufferObject* fbo, int w, int h);

/// The rotation vectors (cos, sin) of the SSAO_NOISE_SIZE^2 pixels of the noise tile
/// (vtkSSAORenderPassStages.cxx, with the other sample patterns).
std::vector<float> vtkSSAORotationNoise();

/// Fill the //VTK::SSAO:: tags of one of the pass's own shaders: the settings and the
/// vtkSSAO*Lib.glsl includes.
std::string vtkSSAOPrepareShader(const char* source, const std::string& settings);

#endif
