// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAORenderPass
 * @brief   Screen-space ambient occlusion as a VTK render pass, with a G-buffer of its own.
 *
 * Attach it with `renderer->SetPass(pass)`. Each frame it renders the opaque part of its
 * delegate (by default a vtkRenderStepsPass) into a G-buffer of its own, filled through the
 * shader-replacement hooks of the delegate's mappers (lit colour, depth, octahedral normal,
 * linear view z), computes an ambient-occlusion factor per pixel, removes the per-pixel
 * rotation noise with a denoiser, multiplies the light by the result, and renders the rest of
 * the delegate (translucent geometry, volumes, overlays) on top, against the restored depth.
 *
 * Occlusion estimators (Method):
 * - Hemisphere: the normal-oriented hemisphere kernel of J. Chapman, "SSAO
 *   Tutorial" (2011), after M. Mittring, "Finding next gen: CryEngine 2", SIGGRAPH 2007, with
 *   cosine-distributed Halton (2,3) directions and a slope-scaled depth bias.
 * - Horizon (default): ground-truth AO, J. Jimenez, X.-C. Wu, A. Pesce, A. Jarabo,
 *   "Practical Realtime Strategies for Accurate Indirect Occlusion", SIGGRAPH 2016 course
 *   (2 slices x 16 steps at half resolution at the default Quality): the cosine-weighted
 *   visibility within the radius integrated analytically over horizon slices, with solid
 *   slabs behind the surfaces of props that are closed solids (decided per prop from the
 *   data by vtkSSAOSurfaceClassifier, or set with the SOLID() key), each ending where the
 *   solid's hidden side is measured, and thin solids that hide only the directions their
 *   surface spans.
 * - VisibilityBitmask: O. Therrien, Y. Levesque, G. Gilet, "Screen Space Indirect Lighting
 *   with Visibility Bitmask", The Visual Computer 39 (2023): the horizon slices with
 *   occluders of a finite thickness.
 *
 * Denoising: a separable cross-bilateral filter over the 4x4 noise tile with the geometric
 * edge-stopping weights of H. Dammertz et al., "Edge-Avoiding A-Trous Wavelet Transform for
 * fast Global Illumination Filtering", HPG 2010; at half resolution, joint-bilateral
 * upsampling (J. Kopf et al., SIGGRAPH 2007). Optional progressive refinement averages new
 * sample patterns while the view is still.
 *
 * A user sets what only the user can know (radius, intensity, bias, method, quality, output
 * and composite modes, blur, refinement); what the scene decides (which props are solids, the
 * slabs behind them, back faces, the AO grid's resolution) the pass derives from the data,
 * overridable per prop with the SOLID() key. Settings are compile-time switches of the shaders
 * (method, quality, composite and output modes: changing one rebuilds a shader once) or
 * uniforms (radius, bias, intensity, colour: changing one never recompiles); each setter says
 * which. The design is described in docs/design.md (with what each former expert setting
 * became), measured errors and times in docs/index.md's reports. vtkSSAOTestingRenderPass
 * (module vtkSSAOTesting) exposes the internal settings and counters to tests and benchmarks.
 *
 * The pass uses only the OpenGL context of the render window it renders into: X/GLX, OSMesa
 * and EGL windows alike.
 *
 * @sa vtkSSAOPass vtkImageProcessingPass vtkRenderStepsPass vtkSSAOSurfaceClassifier
 * vtkSSAOTestingRenderPass
 */

#ifndef vtkSSAORenderPass_h
#define vtkSSAORenderPass_h

#include "vtkImageProcessingPass.h"
#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSSAOModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

VTK_ABI_NAMESPACE_BEGIN
class vtkAbstractMapper;
class vtkInformationIntegerKey;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkProp;
class vtkRenderer;
class vtkRenderState;
class vtkShaderProgram;
VTK_ABI_NAMESPACE_END
class vtkSSAOPVRenderView;

class VTKSSAO_EXPORT vtkSSAORenderPass : public vtkImageProcessingPass
{
public:
  static vtkSSAORenderPass* New();
  vtkTypeMacro(vtkSSAORenderPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The occlusion estimator (SetMethod).
   */
  enum Methods
  {
    /** Normal-oriented hemisphere kernel (Chapman 2011, after Mittring 2007). */
    Hemisphere = 0,
    /**
     * Horizon-based ground-truth AO (GTAO, Jimenez et al. 2016): per-pixel slices, a horizon
     * search on both sides of each, the analytic cosine-weighted inner integral.
     */
    Horizon = 1,
    /**
     * Visibility bitmask (Therrien et al. 2023): the horizon method's slices and samples,
     * but each sample hides only the directions behind it down to a finite thickness (half
     * the radius), so that thin occluders and the space behind objects do not over-occlude.
     */
    VisibilityBitmask = 2
  };

  /**
   * How many samples the estimator takes and on which grid (SetQuality), as Filament's
   * AmbientOcclusionOptions::quality: each level is a row of SSAO_QUALITY_LEVELS
   * (vtkSSAOSharedConstants.h, which docs/design.md tabulates).
   */
  enum QualityLevels
  {
    /** Fewer samples (horizon: 2 slices x 8 steps; hemisphere: 8), AO on the 2x2 grid. */
    Low = 0,
    /**
     * The default: horizon 2 x 16, hemisphere 16, AO on the 2x2 grid, or the 4x4 grid where
     * the radius covers many pixels (large windows, close-ups). The most accurate setting
     * within the frame time of VTK's vtkSSAOPass (docs/accuracy/accuracy.md).
     */
    Medium = 1,
    /** Twice the samples (horizon 2 x 32, hemisphere 32), never coarser than the 2x2 grid. */
    High = 2,
    /** Horizon 4 x 32, hemisphere 64, every pixel: for stills, several times the cost. */
    Ultra = 3
  };

  /**
   * Which light the occlusion factor attenuates.
   */
  enum CompositeModes
  {
    /** The lit colour, as VTK's vtkSSAOPass does. */
    MultiplyColor = 0,
    /**
     * Ambient and diffuse light only; specular highlights are left untouched (they need one
     * more G-buffer target, 4 bytes per pixel, allocated only in this mode). Applies to
     * VTK's Phong lighting; with PBR or without lighting all the colour is attenuated.
     */
    AmbientDiffuseOnly = 1
  };

  /**
   * What the pass writes into the renderer's framebuffer (SetOutputMode).
   */
  enum OutputModes
  {
    /** Lit colour multiplied by the (blurred) occlusion factor. */
    Composite = 0,
    /** The (blurred) occlusion factor in gray; background pixels keep the background colour. */
    AmbientOcclusion = 1
  };

  /**
   * How progressive refinement refines a still view (RefinementMethod).
   */
  enum RefinementMethods
  {
    /// More sample rotations of the estimator, averaged: removes the estimator's noise, not
    /// its error (what one depth layer does not show stays unseen).
    EstimatorRefinement = 0,
    /// Rays against the opaque props' triangles: the mean converges to the ray-traced AO of
    /// the real geometry (binary visibility within R, cosine-weighted). The first render of a
    /// view shows the estimator; every render of the same view after it adds rays. Needs
    /// every visible opaque prop to be a vtkActor whose mapper draws vtkPolyData (or a
    /// composite dataset of them) as surfaces; a view with another kind of opaque prop
    /// (volumes, glyph mappers, impostors, wireframes) is refined with the estimator instead.
    /// Pixels that show no triangle (lines, points) keep the estimator's AO.
    RayTracedRefinement = 1
  };

  /**
   * Render the delegate with ambient occlusion according to render state `s`.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Release the textures, framebuffers and shaders of this pass and of its delegate.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * The pass that renders the scene, by default a vtkRenderStepsPass. A vtkSSAORenderPass
   * (this one or another) is refused with an error and the delegate is left as it was: a
   * pass that fills the G-buffer through the mappers' shaders cannot be nested in another.
   */
  void SetDelegatePass(vtkRenderPass* delegatePass) override;

  /**
   * Per-prop override of what lies behind the prop's visible surface, set on the prop's
   * property keys (`prop->GetPropertyKeys()`, as vtkShadowMapBakerPass::OCCLUDER()): 1, the
   * prop is a solid (slabs stand behind its surface, without the estimated wall thickness);
   * 0, it is a shell (no slabs). Without the key the pass decides from the prop's data
   * (vtkSSAOSurfaceClassifier: closed, consistently oriented, edge-manifold polygons).
   */
  static vtkInformationIntegerKey* SOLID();

  ///@{
  /**
   * How many samples the estimator takes and on which grid, see QualityLevels. Default
   * Medium, range [Low, Ultra]. Compile-time: changing it rebuilds the AO shaders once.
   */
  virtual void SetQuality(int quality);
  vtkGetMacro(Quality, int);
  virtual int GetQualityMinValue() { return Low; }
  virtual int GetQualityMaxValue() { return Ultra; }
  void SetQualityToLow() { this->SetQuality(Low); }
  void SetQualityToMedium() { this->SetQuality(Medium); }
  void SetQualityToHigh() { this->SetQuality(High); }
  void SetQualityToUltra() { this->SetQuality(Ultra); }
  ///@}

  ///@{
  /**
   * When on (default), the radius is RadiusFraction times the diagonal of the bounds of the
   * renderer's visible props, recomputed every frame. Calling SetRadius() turns it off.
   * A uniform: changing it never recompiles.
   */
  vtkSetMacro(AutomaticRadius, bool);
  vtkGetMacro(AutomaticRadius, bool);
  vtkBooleanMacro(AutomaticRadius, bool);
  ///@}

  ///@{
  /**
   * Fraction of the visible props' bounding-box diagonal used as radius when AutomaticRadius is
   * on (no unit). Default 0.1, range [1e-4, 1]; values outside are clamped with a warning,
   * NaN is refused with a warning (as for every clamped setting below). A uniform.
   */
  virtual void SetRadiusFraction(double fraction);
  vtkGetMacro(RadiusFraction, double);
  virtual double GetRadiusFractionMinValue() { return 1e-4; }
  virtual double GetRadiusFractionMaxValue() { return 1.0; }
  ///@}

  ///@{
  /**
   * Sampling radius in world units, used when AutomaticRadius is off. Setting it turns
   * AutomaticRadius off. Default 1, range [1e-30, 1e35]. A uniform.
   */
  virtual void SetRadius(double radius);
  vtkGetMacro(Radius, double);
  virtual double GetRadiusMinValue() { return 1e-30; }
  virtual double GetRadiusMaxValue() { return 1e35; }
  ///@}

  /**
   * The radius, in world units, used by the last rendered frame: the automatic or explicit
   * radius, but never more than the diagonal of the visible props' bounds. No occluder lies
   * farther than that, so with binary visibility within R a larger radius would give the same
   * AO while spreading the samples outside the scene.
   */
  vtkGetMacro(EffectiveRadius, double);

  ///@{
  /**
   * Depth bias, as a fraction of the radius, that keeps a surface from occluding itself.
   * Being relative, it holds at any scene scale. Default 0.025, range [0, 0.5]. A uniform.
   */
  virtual void SetBias(double bias);
  vtkGetMacro(Bias, double);
  virtual double GetBiasMinValue() { return 0.0; }
  virtual double GetBiasMaxValue() { return 0.5; }
  ///@}

  ///@{
  /**
   * Occlusion estimator, see Methods. Default Horizon, range [Hemisphere,
   * VisibilityBitmask]. Compile-time: changing it builds the other AO shader once.
   */
  virtual void SetMethod(int method);
  vtkGetMacro(Method, int);
  virtual int GetMethodMinValue() { return Hemisphere; }
  virtual int GetMethodMaxValue() { return VisibilityBitmask; }
  void SetMethodToHemisphere() { this->SetMethod(Hemisphere); }
  void SetMethodToHorizon() { this->SetMethod(Horizon); }
  void SetMethodToVisibilityBitmask() { this->SetMethod(VisibilityBitmask); }
  ///@}

  ///@{
  /**
   * Exponent applied to the occlusion factor (AO^Intensity, no unit): 0 disables the effect,
   * values above 1 darken occluded areas more. Default 1, range [0, 10]. A uniform.
   */
  virtual void SetIntensity(double intensity);
  vtkGetMacro(Intensity, double);
  virtual double GetIntensityMinValue() { return 0.0; }
  virtual double GetIntensityMaxValue() { return 10.0; }
  ///@}

  ///@{
  /**
   * Denoise the occlusion factor over the 4x4 noise tile with a cross-bilateral filter that
   * does not cross silhouettes or creases, to remove the rotation noise. Background pixels do
   * not contribute. A uniform: toggling it never recompiles. Default on.
   */
  vtkSetMacro(Blur, bool);
  vtkGetMacro(Blur, bool);
  vtkBooleanMacro(Blur, bool);
  ///@}

  ///@{
  /**
   * Which light the occlusion attenuates, see CompositeModes. Default MultiplyColor, range
   * [MultiplyColor, AmbientDiffuseOnly]. Compile-time: rebuilds the composite shader, and
   * the delegate's mappers rebuild theirs once (the G-buffer gains or loses a target).
   */
  virtual void SetCompositeMode(int mode);
  vtkGetMacro(CompositeMode, int);
  virtual int GetCompositeModeMinValue() { return MultiplyColor; }
  virtual int GetCompositeModeMaxValue() { return AmbientDiffuseOnly; }
  void SetCompositeModeToMultiplyColor() { this->SetCompositeMode(MultiplyColor); }
  void SetCompositeModeToAmbientDiffuseOnly() { this->SetCompositeMode(AmbientDiffuseOnly); }
  ///@}

  ///@{
  /**
   * Colour that fully occluded light turns into: the attenuated light is
   * light * (AOColor + (1 - AOColor) * AO). Black (default) removes it, as VTK does; a dark
   * blue, for instance, tints creases. Default (0, 0, 0), components in [0, 1]. A uniform.
   */
  virtual void SetAOColor(double r, double g, double b);
  virtual void SetAOColor(const double rgb[3]) { this->SetAOColor(rgb[0], rgb[1], rgb[2]); }
  vtkGetVector3Macro(AOColor, double);
  virtual double GetAOColorMinValue() { return 0.0; }
  virtual double GetAOColorMaxValue() { return 1.0; }
  ///@}

  ///@{
  /**
   * Output mode, see OutputModes. Default Composite, range [Composite, AmbientOcclusion].
   * Compile-time: rebuilds the composite shader once.
   */
  virtual void SetOutputMode(int mode);
  vtkGetMacro(OutputMode, int);
  virtual int GetOutputModeMinValue() { return Composite; }
  virtual int GetOutputModeMaxValue() { return AmbientOcclusion; }
  void SetOutputModeToComposite() { this->SetOutputMode(Composite); }
  void SetOutputModeToAmbientOcclusion() { this->SetOutputMode(AmbientOcclusion); }
  ///@}

  ///@{
  /**
   * Progressive refinement while the view is still: each render of an unchanged view (same
   * camera, props, viewport and AO settings) adds to the AO of the view, see
   * RefinementMethod, up to RefinementFrames frames. Default off. Allocates the history
   * target (and makes the raw AO 32-bit) once; no shader changes.
   */
  vtkSetMacro(ProgressiveRefinement, bool);
  vtkGetMacro(ProgressiveRefinement, bool);
  vtkBooleanMacro(ProgressiveRefinement, bool);
  ///@}

  ///@{
  /**
   * What progressive refinement does with a still view, see RefinementMethods. Default
   * RayTracedRefinement, range [EstimatorRefinement, RayTracedRefinement]. Switching it
   * restarts the refinement; it builds the tracer's programs on its first still frame.
   */
  virtual void SetRefinementMethod(int method);
  vtkGetMacro(RefinementMethod, int);
  virtual int GetRefinementMethodMinValue() { return EstimatorRefinement; }
  virtual int GetRefinementMethodMaxValue() { return RayTracedRefinement; }
  void SetRefinementMethodToEstimator() { this->SetRefinementMethod(EstimatorRefinement); }
  void SetRefinementMethodToRayTraced() { this->SetRefinementMethod(RayTracedRefinement); }
  ///@}

  ///@{
  /**
   * Number of frames progressive refinement accumulates before it is converged; renders of
   * the same view after that reuse the converged AO and skip its passes. With the estimator
   * the frames are counted from the first render of the view; ray traced, the still frames
   * after it (each adds 4 rays per pixel). Default 256, range
   * [1, 4096]. Changing it does not restart the accumulation, nor recompile anything.
   */
  virtual void SetRefinementFrames(int frames);
  vtkGetMacro(RefinementFrames, int);
  virtual int GetRefinementFramesMinValue() { return 1; }
  virtual int GetRefinementFramesMaxValue() { return 4096; }
  ///@}

  /**
   * Frames in the AO of the last render: 1 after any change of the view (and always without
   * progressive refinement), up to RefinementFrames while it stays still (ray traced: up to
   * RefinementFrames + 1, the first render and the traced still frames).
   */
  vtkGetMacro(RefinementFrame, int);

  /**
   * Ray-traced refinement: still frames whose rays the last render's AO holds (0 when it
   * showed the estimator: the view had just changed, or the refinement is not ray traced).
   */
  int GetRayTracedFrames() const { return this->TracedFrames; }

  /**
   * True when progressive refinement is on and the last render's AO holds RefinementFrames
   * frames: rendering the same view again changes nothing. An application that wants a
   * converged screenshot renders until this is true. A pass shared by several renderers (in
   * one window or several) refines each renderer's view on its own: then true when every
   * view it rendered since the last render's previous one has converged, so that rendering
   * the windows until this is true ends with all of them converged. (The other getters of
   * the last render's state, as GetRefinementFrame and GetEffectiveRadius, are of the view
   * rendered last.)
   */
  bool GetConverged() const;

  /**
   * Ray-traced refinement: an estimate of the remaining error of the last render's AO, the
   * root mean square over the traced pixels of the standard error of each pixel's mean,
   * sqrt(s^2 / n) with s^2 the variance of its n frames' values. The frames' directions are
   * stratified (a low-discrepancy sequence), so the true error is usually smaller. -1 before
   * two traced frames. Reads the sums back from the GPU: for a progress report, not for every
   * frame.
   */
  double GetRefinementError();

  /**
   * Start the accumulation again with the next render, as a change of the view would.
   */
  void ResetRefinement();

  /**
   * True when the last Render() drew ambient occlusion; false when it rendered the scene
   * without (a viewport beyond MaximumViewportSize, a target or shader that could not be
   * made, hardware selection, no delegate, an empty viewport). Applications that report what
   * they rendered read it after the render.
   */
  vtkGetMacro(LastRenderHadOcclusion, bool);

  /**
   * The largest viewport width and height with which the pass can render ambient occlusion
   * in the window it last rendered into: the smallest of that context's maximum texture
   * size, renderbuffer size and viewport dimensions (0 before the first render). Larger
   * viewports are rendered without occlusion, with an error. Memory may still run out below
   * it: LastRenderHadOcclusion says whether it did.
   */
  vtkGetMacro(MaximumViewportSize, int);

  ///@{
  /**
   * Shader-replacement hooks through which the delegate's mappers fill the G-buffer.
   * Public because the mappers call them; not meant for applications.
   */
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;
  ///@}

protected:
  vtkSSAORenderPass();
  ~vtkSSAORenderPass() override;

  // What the pass decides by itself, from the data or from Quality, and its diagnostics.
  // Protected: vtkSSAOTestingRenderPass (module vtkSSAOTesting) makes them public for the
  // project's tests and benchmarks, and the ParaView view (vtkSSAOPVRenderView) sets the
  // depth-only mode and the scene bounds of a distributed render. docs/design.md says what
  // each one does and why it is not a user's setting.

  /// How the noise of the per-pixel sample rotations is filtered (Denoiser).
  enum Denoisers
  {
    BoxDenoiser = 0,      ///< average over the 4x4 noise tile, background excluded
    BilateralDenoiser = 1 ///< cross-bilateral, weighted by tangent-plane distance and normals
  };

  /// The stages of a frame, in the order Render() runs them (GetStageTime, GetStageName).
  enum Stages
  {
    GBufferStage = 0,    ///< the delegate's opaque draw into the G-buffer (with its clear)
    ViewZResolveStage,   ///< view z for props not drawn by polydata mappers (when needed)
    BackLayerStage,      ///< the second geometry draw: the second depth layer, or the hidden
                         ///< sides of the deep solids
    OcclusionStage,      ///< the AO estimator
    DenoiseRowsStage,    ///< the denoiser's horizontal half
    DenoiseColumnStage,  ///< its vertical half (on the coarse grid; else inside the composite)
    UpsampleStage,       ///< coarse grid: joint-bilateral upsampling to 2x2 or 4x4 blocks
    RayTraceStage,       ///< ray-traced refinement: primary hits (first still frame) and rays
    CompositeStage,      ///< the vertical half at full resolution, composite
    AfterCompositeStage, ///< the delegate's translucent, volume, overlay and post passes
    NumberOfStages
  };

  // Quality's parameters (SSAO_QUALITY_LEVELS): sample counts and the AO grid.
  vtkGetMacro(HorizonSlices, int);
  vtkGetMacro(HorizonSteps, int);
  vtkGetMacro(KernelSize, int);
  vtkSetMacro(HalfResolution, bool);
  vtkGetMacro(HalfResolution, bool);
  vtkSetMacro(AdaptiveResolution, bool);
  vtkGetMacro(AdaptiveResolution, bool);
  vtkGetMacro(ProjectedRadius, double);
  // what the data decides: solids, slabs, back faces; the depth-only G-buffer and the scene
  // bounds of a distributed render
  vtkSetMacro(SolidDetection, bool);
  vtkGetMacro(SolidDetection, bool);
  vtkSetMacro(BackFaceDepth, bool);
  vtkGetMacro(BackFaceDepth, bool);
  vtkGetMacro(DepthPeeledThickness, bool);
  vtkGetMacro(HorizonThickness, double);
  vtkGetMacro(ThinOccluderCompensation, double);
  vtkGetMacro(OccluderThickness, double);
  vtkGetMacro(Denoiser, int);
  vtkGetMacro(RefinementRaysPerFrame, int);
  vtkSetMacro(DepthOnly, bool);
  vtkGetMacro(DepthOnly, bool);
  vtkSetVector6Macro(SceneBounds, double);
  vtkGetVector6Macro(SceneBounds, double);
  vtkSetMacro(StageTiming, bool);
  vtkGetMacro(StageTiming, bool);
  vtkGetMacro(ShaderBuildCount, int);
  vtkGetMacro(GraphicsResourceCreationCount, int);
  virtual void SetHorizonSlices(int slices); // [1, 16]
  virtual int GetHorizonSlicesMinValue() { return 1; }
  virtual int GetHorizonSlicesMaxValue() { return 16; }
  virtual void SetHorizonSteps(int steps); // [1, 128]
  virtual int GetHorizonStepsMinValue() { return 1; }
  virtual int GetHorizonStepsMaxValue() { return 128; }
  virtual void SetKernelSize(int size); // [1, 256]
  virtual int GetKernelSizeMinValue() { return 1; }
  virtual int GetKernelSizeMaxValue() { return 256; }
  // the denoiser (Box or Bilateral)
  virtual void SetDenoiser(int denoiser);
  virtual int GetDenoiserMinValue() { return BoxDenoiser; }
  virtual int GetDenoiserMaxValue() { return BilateralDenoiser; }
  // the horizon method's thickness heuristic of the GTAO paper, [0, 1]
  virtual void SetThinOccluderCompensation(double c);
  virtual double GetThinOccluderCompensationMinValue() { return 0.0; }
  virtual double GetThinOccluderCompensationMaxValue() { return 1.0; }
  // depth of the solid slabs, fraction of R, [0, 100]; 0 turns them off
  virtual void SetHorizonThickness(double thickness);
  virtual double GetHorizonThicknessMinValue() { return 0.0; }
  virtual double GetHorizonThicknessMaxValue() { return 100.0; }
  // slabs measured by one step of depth peeling (a second draw of every opaque prop)
  virtual void SetDepthPeeledThickness(bool peel);
  // the visibility bitmask's occluder thickness, fraction of R, [0.01, 100]
  virtual void SetOccluderThickness(double thickness);
  virtual double GetOccluderThicknessMinValue() { return 0.01; }
  virtual double GetOccluderThicknessMaxValue() { return 100.0; }
  // ray-traced refinement: rays per pixel and still frame, [1, 64]
  virtual void SetRefinementRaysPerFrame(int rays);
  virtual int GetRefinementRaysPerFrameMinValue() { return 1; }
  virtual int GetRefinementRaysPerFrameMaxValue() { return 64; }
  // the stage profile and the counters (milliseconds; -1 for a stage that did not run)
  double GetStageTime(int stage, bool gpu = false) const;
  static const char* GetStageName(int stage);
  int GetSolidClassificationCount() const;
  int GetRayTracingSceneBuildCount() const;
  vtkIdType GetRayTracedTriangles() const;
  vtkIdType GetRayTracingSceneBytes() const;
  int GetAOScale() const; // viewport pixels per AO pixel along each axis: 1, 2 or 4

  int Quality = Medium;
  bool AutomaticRadius = true;
  double RadiusFraction = 0.1;
  double Radius = 1.0;
  double EffectiveRadius = 1.0;
  double Bias = 0.025;
  int Method = Horizon;
  // the next five: Quality's row (SetQuality writes them)
  int KernelSize = 16;
  int HorizonSlices = 2;
  int HorizonSteps = 16;
  bool HalfResolution = true;     // AO on the 2x2 grid
  bool AdaptiveResolution = true; // or the 4x4 grid where R covers many pixels
  double ProjectedRadius = 0.0;   // R in viewport pixels at the scene's centre, last frame
  double Intensity = 1.0;
  bool Blur = true;
  int Denoiser = BilateralDenoiser;
  int CompositeMode = MultiplyColor;
  double AOColor[3] = { 0.0, 0.0, 0.0 };
  double ThinOccluderCompensation = 0.0;
  double OccluderThickness = 0.5;
  double HorizonThickness = 0.25;
  bool DepthPeeledThickness = false;
  bool BackFaceDepth = true;  // slabs measured from the solids' hidden sides
  bool SolidDetection = true; // per-prop solids from the data (off: every prop solid)
  bool DepthOnly = false;     // the G-buffer from depth alone (ParaView's IceT compositing)
  double SceneBounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 }; // uninitialised: the props'
  bool ProgressiveRefinement = false;
  int RefinementFrames = 256;
  int RefinementFrame = 0;
  int RefinementMethod = RayTracedRefinement;
  int RefinementRaysPerFrame = 4;
  int TracedFrames = 0;
  int OutputMode = Composite;
  int ShaderBuildCount = 0;              // the pass's own programs built since creation
  int GraphicsResourceCreationCount = 0; // textures and framebuffers created since creation
  bool LastRenderHadOcclusion = false;
  int MaximumViewportSize = 0;
  bool StageTiming = false; // every stage bounded by glFinish and timed

private:
  vtkSSAORenderPass(const vtkSSAORenderPass&) = delete;
  void operator=(const vtkSSAORenderPass&) = delete;
  friend class vtkSSAOPVRenderView; // DepthOnly and SceneBounds of a distributed render

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals; // the state of the view rendered last
  // The other views this pass renders (renderers sharing it), each with its own state:
  // targets, refinement and its progress (SelectView swaps them in).
  struct vtkViews;
  std::unique_ptr<vtkViews> Views;
  void SelectView(vtkRenderer* ren);
  bool ViewConverged() const; // the last view's refinement alone (GetConverged: all views')

  // vtkSSAORenderPass.cxx: the frame's constants and the refinement state
  double ComputeRadius(vtkRenderer* ren, double centre[3]);
  int ChooseAOScale(vtkRenderer* ren, int width, const double centre[3]);
  void ComputeFrame(const vtkRenderState* s);
  bool UpdateRefinement(const vtkRenderState* s);
  void ClearViewport(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren);
  class StageClock; // StageTiming: times one stage of Render() while in scope
  // vtkSSAORenderPassResources.cxx: the targets
  bool UpdateGraphicsResources(vtkOpenGLRenderWindow* renWin, int width, int height, int scale);
  bool ResizeTargets(vtkOpenGLRenderWindow* renWin);
  bool UpdateTargetGroup(vtkOpenGLRenderWindow* renWin, int group);
  unsigned int AOFormat() const; // of the raw AO target: R32F while refining, else R16F
  bool NeedsBackLayer() const;   // DepthPeeledThickness with the horizon method
  bool NeedsBackFaces() const;   // BackFaceDepth with the horizon method, where supported
  // vtkSSAORenderPassSolids.cxx: what lies behind the surfaces
  void RenderHiddenSides(const vtkRenderState* s);
  int RecordedSide(vtkAbstractMapper* mapper, vtkProp* prop); // which side records, 0 none
  void FindOverlappingSolids(vtkProp** props, int count);     // of the hidden sides' draw
  void SetHiddenSideState(int side); // culling and outputs of one draw of the hidden sides
  bool HiddenSideNeverShows(vtkAbstractMapper* mapper, vtkProp* prop) const;
  int CulledSide(vtkAbstractMapper* mapper, vtkProp* prop); // G-buffer draw: side culled, 0 none
  // vtkSSAORenderPassGBuffer.cxx: inside the delegate's draws
  void UpdateDelegateSplit();
  void RenderGBuffer(const vtkRenderState* s);
  void RenderBackLayer(const vtkRenderState* s);
  bool OnlyPolyDataActors(const vtkRenderState* s) const;
  bool NeedsViewZResolve(const vtkRenderState* s) const;
  void RenderViewZResolve(vtkOpenGLRenderWindow* renWin);
  void RenderAfterComposite(const vtkRenderState* s);
  // vtkSSAORenderPassStages.cxx: the full-screen stages
  void RenderOcclusion(vtkOpenGLRenderWindow* renWin);
  std::string DenoiserSettings() const;
  bool RenderDenoiseRows(vtkOpenGLRenderWindow* renWin);
  bool RenderDenoiseColumn(vtkOpenGLRenderWindow* renWin);
  bool RenderUpsample(vtkOpenGLRenderWindow* renWin, bool columnDenoised);
  void SetDenoiseUniforms(vtkShaderProgram* program);
  void RenderComposite(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, bool rowsDenoised,
    bool columnDenoised, bool upsampled);
  // vtkSSAORenderPassTracer.cxx: the ray-traced refinement
  void RenderRayTrace(vtkOpenGLRenderWindow* renWin);
  bool RenderTracePrimary(vtkOpenGLRenderWindow* renWin);
};

#endif
