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
 *   (2 slices x 16 steps at half resolution by default): the cosine-weighted
 *   visibility within the radius integrated analytically over horizon slices, with solid
 *   slabs behind the surfaces of props that are closed solids (decided per prop from the
 *   data by vtkSSAOSurfaceClassifier, or set with the SOLID() key) and thin solids that hide
 *   only the directions their surface spans; optionally measured with one step of depth
 *   peeling.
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
 * Settings are compile-time switches of the shaders (method, sample counts, denoiser,
 * resolution, composite and output modes: changing one rebuilds a shader once) or uniforms
 * (radius, bias, intensity, colour, thicknesses: changing one never recompiles); each
 * setter's documentation says which. The design (G-buffer layout and memory, numerical
 * robustness, the render sequence) is described in docs/design.md; measured errors and
 * times in docs/accuracy/accuracy.md and docs/benchmark.md, which the benchmarks regenerate.
 *
 * The pass uses only the OpenGL context of the render window it renders into: X/GLX, OSMesa
 * and EGL windows alike.
 *
 * docs/solids.md measures the per-prop solid detection and the horizon method's defaults
 * against vtkSSAOPass.
 *
 * @sa vtkSSAOPass vtkImageProcessingPass vtkRenderStepsPass vtkSSAOSurfaceClassifier
 */

#ifndef vtkSSAORenderPass_h
#define vtkSSAORenderPass_h

#include "vtkImageProcessingPass.h"
#include "vtkSSAOModule.h" // for export macro
#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN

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
     * but each sample hides only the directions behind it down to OccluderThickness x the
     * radius, so that thin occluders and the space behind objects do not over-occlude.
     */
    VisibilityBitmask = 2
  };

  /**
   * How the noise of the per-pixel sample rotations is filtered.
   */
  enum Denoisers
  {
    /** Average over the 4x4 noise tile, background excluded. */
    BoxDenoiser = 0,
    /**
     * Cross-bilateral filter over the 4x4 tile, weighted by tangent-plane distance and normal
     * agreement: does not bleed across silhouettes and creases.
     */
    BilateralDenoiser = 1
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

  /**
   * Per-prop override of what lies behind the prop's visible surface, set on the prop's
   * property keys (`prop->GetPropertyKeys()`, as vtkShadowMapBakerPass::OCCLUDER()): 1, the
   * prop is a solid (slabs HorizonThickness x the radius deep stand behind its surface,
   * without the estimated wall thickness); 0, it is a shell (no slabs). Without the key,
   * SolidDetection decides.
   */
  static vtkInformationIntegerKey* SOLID();

  ///@{
  /**
   * Decide per prop, from its data, whether it is a closed solid (vtkSSAOSurfaceClassifier:
   * closed, consistently oriented, edge-manifold polygons; per leaf of a composite dataset),
   * and give slabs only to solids, capped by their estimated wall thickness. The answer is
   * cached per dataset and recomputed when its MTime changes. Off: every prop drawn by a
   * polygonal mapper gets the full slabs, as if solid. Default on. The SOLID() key overrides
   * it per prop. A per-draw uniform: toggling it never recompiles. With the horizon
   * method's slabs, the G-buffer draw culls the hidden side of a solid it detected where that
   * side can never show (the eye outside the prop's bounds, no clipping plane, no culling set
   * on the prop's property, every opaque prop drawn by a polydata mapper): the same image,
   * fewer fragments. A keyed solid is never culled.
   */
  vtkSetMacro(SolidDetection, bool);
  vtkGetMacro(SolidDetection, bool);
  vtkBooleanMacro(SolidDetection, bool);
  ///@}

  /**
   * How many times a dataset was classified (SolidDetection) since the pass was created: a
   * still scene classifies nothing after its first frame; a dataset is classified again when
   * its MTime changes. For tests and profiling.
   */
  int GetSolidClassificationCount() const;

  ///@{
  /**
   * Build the G-buffer from the delegate's depth buffer alone: no shader replacement in the
   * props' mappers; view z and normals come from depth (as for props not drawn by polydata
   * mappers), and every surface is a shell (no solid slabs, no second depth layer). For
   * delegates whose final depth is not drawn by the props in this pass's own framebuffer:
   * ParaView's IceT compositing of several ranks' images, where each rank draws its piece and
   * the composited colour and depth are pasted into the framebuffer afterwards. Default off.
   * Toggling it rebuilds the mappers' shaders (they lose or regain the hooks), not the pass's.
   */
  vtkSetMacro(DepthOnly, bool);
  vtkGetMacro(DepthOnly, bool);
  vtkBooleanMacro(DepthOnly, bool);
  ///@}

  ///@{
  /**
   * Bounds of the scene (xmin, xmax, ymin, ymax, zmin, zmax, world units) that the automatic
   * radius and the radius cap use instead of the renderer's visible props. For a renderer that
   * holds only a piece of the scene: each rank of a distributed render sees its own piece,
   * and the radius must be that of the whole. Default uninitialised (xmin > xmax): the
   * renderer's visible props' bounds, recomputed every frame. Bounds with a NaN or with a
   * minimum above its maximum count as uninitialised.
   */
  vtkSetVector6Macro(SceneBounds, double);
  vtkGetVector6Macro(SceneBounds, double);
  ///@}

  ///@{
  /**
   * When on (default), the radius is RadiusFraction times the diagonal of the bounds of the
   * renderer's visible props (or SceneBounds), recomputed every frame. Calling SetRadius() turns it off.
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
   * AutomaticRadius off. Default 1, range [1e-30, 1e30]. A uniform.
   */
  virtual void SetRadius(double radius);
  vtkGetMacro(Radius, double);
  virtual double GetRadiusMinValue() { return 1e-30; }
  virtual double GetRadiusMaxValue() { return 1e30; }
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
   * Horizon and VisibilityBitmask methods: slice directions per pixel and steps on each side
   * of a slice, so 2 x HorizonSlices x HorizonSteps depth samples per pixel whatever the radius
   * (the steps spread over the radius's projection, capped at the viewport). Defaults 2 and 16,
   * ranges [1, 16] and [1, 128]. The error falls with the steps more than with the slices
   * (the denoiser averages the slices' rotations), see docs/accuracy/accuracy.md. Compile-time:
   * changing one rebuilds the AO shader once.
   */
  virtual void SetHorizonSlices(int slices);
  vtkGetMacro(HorizonSlices, int);
  virtual int GetHorizonSlicesMinValue() { return 1; }
  virtual int GetHorizonSlicesMaxValue() { return 16; }
  virtual void SetHorizonSteps(int steps);
  vtkGetMacro(HorizonSteps, int);
  virtual int GetHorizonStepsMinValue() { return 1; }
  virtual int GetHorizonStepsMaxValue() { return 128; }
  ///@}

  ///@{
  /**
   * Hemisphere method: kernel samples per pixel. Default 16, range [1, 256]. Compile-time:
   * changing it rebuilds the AO shader once.
   */
  virtual void SetKernelSize(int size);
  vtkGetMacro(KernelSize, int);
  virtual int GetKernelSizeMinValue() { return 1; }
  virtual int GetKernelSizeMaxValue() { return 256; }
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
   * Denoise the occlusion factor over the 4x4 noise tile (with the Denoiser) to remove the
   * rotation noise. Background pixels do not contribute. A uniform: toggling it never
   * recompiles. Default on.
   */
  vtkSetMacro(Blur, bool);
  vtkGetMacro(Blur, bool);
  vtkBooleanMacro(Blur, bool);
  ///@}

  ///@{
  /**
   * Denoiser, see Denoisers; used when Blur is on. Default BilateralDenoiser, range
   * [BoxDenoiser, BilateralDenoiser]. Compile-time: rebuilds the denoiser shaders once.
   */
  virtual void SetDenoiser(int denoiser);
  vtkGetMacro(Denoiser, int);
  virtual int GetDenoiserMinValue() { return BoxDenoiser; }
  virtual int GetDenoiserMaxValue() { return BilateralDenoiser; }
  void SetDenoiserToBox() { this->SetDenoiser(BoxDenoiser); }
  void SetDenoiserToBilateral() { this->SetDenoiser(BilateralDenoiser); }
  ///@}

  ///@{
  /**
   * Compute the occlusion at half the viewport's resolution along each axis: one shading
   * point per 2x2 pixels (the lower-left one), denoised on that grid and brought back to
   * every pixel by joint-bilateral upsampling, guided by the full-resolution depth and normals
   * so that AO does not cross silhouettes or creases. About a quarter of the cost of the
   * occlusion and denoiser passes, at the price of detail finer than two pixels (a pixel that
   * no shading point of its neighbourhood lies on, e.g. a one-pixel line, gets the nearest
   * plausible value, or none). Default on. Compile-time: changes the AO targets' size and
   * rebuilds the AO shaders once.
   */
  vtkSetMacro(HalfResolution, bool);
  vtkGetMacro(HalfResolution, bool);
  vtkBooleanMacro(HalfResolution, bool);
  ///@}

  ///@{
  /**
   * With HalfResolution on, coarsen the AO grid to a quarter of the viewport's resolution
   * along each axis (one shading point per 4x4 pixels) when the radius R is large on screen:
   * when R projects, at the depth of the centre of the scene's bounds, to at least
   * SSAO_AO_PIXELS_PER_RADIUS (vtkSSAOSharedConstants.h) quarter-grid pixels, so that the AO,
   * which varies over distances of the order of R, is sampled as finely relative to R as at
   * half resolution in a smaller window (large windows, close-ups). It switches back to half
   * resolution below SSAO_RESOLUTION_HYSTERESIS of that, so that a zoom does not toggle it
   * from frame to frame. Default on. A change of the scale resizes the AO targets and uses
   * the AO shaders compiled for it. GetAOScale() tells which grid the last frame used.
   */
  vtkSetMacro(AdaptiveResolution, bool);
  vtkGetMacro(AdaptiveResolution, bool);
  vtkBooleanMacro(AdaptiveResolution, bool);
  ///@}

  /**
   * Viewport pixels per AO pixel along each axis in the last frame: 1 (HalfResolution off),
   * 2 (half resolution) or 4 (quarter resolution, AdaptiveResolution).
   */
  int GetAOScale() const;

  /**
   * R's projection, in viewport pixels, at the depth of the centre of the scene's bounds in
   * the last frame (what AdaptiveResolution compares); 0 when that centre is not in front of
   * the camera or nothing is visible.
   */
  vtkGetMacro(ProjectedRadius, double);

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
   * Horizon method: thickness heuristic of the GTAO paper. The depth buffer is a height
   * field, so a thin occluder (a pole, a fin) seems to extend infinitely far behind itself
   * and over-occludes; with a value c > 0 a slice's horizon relaxes towards each farther,
   * lower sample by the fraction c, so an occluder's effect fades once the search has passed
   * it. 0 (default) keeps the highest horizon (the height-field assumption), 1 keeps only the
   * last sample. Range [0, 1], no unit. A uniform.
   */
  virtual void SetThinOccluderCompensation(double c);
  vtkGetMacro(ThinOccluderCompensation, double);
  virtual double GetThinOccluderCompensationMinValue() { return 0.0; }
  virtual double GetThinOccluderCompensationMaxValue() { return 1.0; }
  ///@}

  ///@{
  /**
   * Horizon method: the depth of solid assumed behind the surfaces of solid props (see
   * SolidDetection and SOLID()), as a fraction of the effective radius. A sample whose front
   * lies farther than the radius from the shaded point (an object standing well in front of
   * it) still occludes where this slab behind its front comes within the radius, as the
   * hidden side of a solid does; fronts within the radius count as before. A solid's slab
   * is also capped by its estimated wall thickness; shells get none (a slab behind a thin
   * shell over-occludes the space behind it). A solid whose walls are thinner than the slab
   * is a thin solid (fins, thin boxes, pins): it hides only the directions its visible surface
   * spans within the radius, not the ones below it. With DepthPeeledThickness the slabs of
   * solids end at the surface behind and this value only caps them. Default 0.25, range
   * [0, 100], 0 turns the slabs (and the thin-solid rule) off. A uniform.
   */
  virtual void SetHorizonThickness(double thickness);
  vtkGetMacro(HorizonThickness, double);
  virtual double GetHorizonThicknessMinValue() { return 0.0; }
  virtual double GetHorizonThicknessMaxValue() { return 100.0; }
  ///@}

  ///@{
  /**
   * Horizon method with solid slabs (HorizonThickness > 0): measure each sample's depth of
   * solid instead of assuming it. The opaque geometry is drawn a second time into a second
   * depth layer, which keeps at every pixel the nearest surface behind the visible one (one
   * step of depth peeling); a slab then ends there, and HorizonThickness only caps it. A
   * closed solid's slab is its true depth along the eye ray, a thin wall's its thickness, an
   * open surface with nothing behind it has none. The visibility bitmask does not read the
   * layer. Costs one more draw of the opaque props (on a GPU a fraction of the frame; with
   * Mesa's llvmpipe about one plain render) and 8 bytes per pixel. The most accurate setting
   * on scenes with cavities, undercuts and clustered solids (docs/solids.md). Default off.
   * Compile-time: the mappers' and the AO shaders are rebuilt once.
   */
  virtual void SetDepthPeeledThickness(bool peel);
  vtkGetMacro(DepthPeeledThickness, bool);
  vtkBooleanMacro(DepthPeeledThickness, bool);
  ///@}

  ///@{
  /**
   * Horizon method with solid slabs (HorizonThickness > 0): measure the depth of solid behind
   * every pixel of a closed solid from the solid's hidden side (its back faces, for VTK's
   * outward winding). After the G-buffer draw the deep solids are drawn once more, depth only,
   * with their visible side culled (every other prop draws nothing): the depth test keeps the
   * nearest hidden-side fragment at each pixel, which is where the solid under the visible
   * surface ends. A slab then ends there, capped at SSAO_MEASURED_SLAB_CAP radii, and where
   * that end lies within the radius the space behind it is taken as open: the slab hides the
   * directions of its chord only, not all below it (unless the solid's pieces overlap, or its
   * bounds overlap another deep solid's, where more solid may lie behind: then it raises the
   * horizon as an assumed slab does). A solid's walls thinner than HorizonThickness keep the
   * thin-solid rule, and where nothing was measured the slab keeps its assumed depth. It costs a second draw of the solids (on
   * Mesa's llvmpipe about a plain render of them, which the G-buffer draw saves by culling
   * the hidden sides of detected closed solids; cheap on a GPU: docs/solids.md) and 12 bytes
   * per pixel, and runs only in frames that drew a deep solid. DepthPeeledThickness, when on, measures instead (the surface behind, whatever
   * prop it belongs to). Default on. Compile-time: the AO shader is rebuilt once.
   */
  vtkSetMacro(BackFaceDepth, bool);
  vtkGetMacro(BackFaceDepth, bool);
  vtkBooleanMacro(BackFaceDepth, bool);
  ///@}

  ///@{
  /**
   * VisibilityBitmask method: the thickness assumed for every surface seen in the depth
   * buffer, as a fraction of the effective radius (so it follows the scene's size with the
   * automatic radius). A sample hides the directions between its front and its back, the
   * front pushed this far along its eye ray; large values approach the horizon method (a
   * height field), small ones let light through thin walls and behind objects. Default 0.5,
   * range [0.01, 100]. A uniform. The bitmask needs samples dense enough to cover surfaces:
   * use HorizonSteps >= 8 (the default 16 is enough); with 4 it reads too bright.
   */
  virtual void SetOccluderThickness(double thickness);
  vtkGetMacro(OccluderThickness, double);
  virtual double GetOccluderThicknessMinValue() { return 0.01; }
  virtual double GetOccluderThicknessMaxValue() { return 100.0; }
  ///@}

  ///@{
  /**
   * Progressive refinement while the view is still: each render of an unchanged view (same
   * camera, props, viewport and AO settings) adds a frame with new sample rotations to the
   * running mean, up to RefinementFrames frames. Default off. Allocates the history target
   * (and makes the raw AO 32-bit) once; no shader changes.
   */
  vtkSetMacro(ProgressiveRefinement, bool);
  vtkGetMacro(ProgressiveRefinement, bool);
  vtkBooleanMacro(ProgressiveRefinement, bool);
  ///@}

  /**
   * How progressive refinement refines a still view (RefinementMethod).
   */
  enum RefinementMethods
  {
    /// More sample rotations of the estimator, averaged: removes the estimator's noise, not
    /// its error (what one depth layer does not show stays unseen).
    EstimatorRefinement = 0,
    /// Rays against the opaque props' triangles, RefinementRaysPerFrame per pixel and still
    /// frame: the mean converges to the ray-traced AO of the real geometry (binary visibility
    /// within R, cosine-weighted; the definition of the benchmark's reference). The first
    /// render of a view shows the estimator; every render of the same view after it adds
    /// rays. Needs every visible opaque prop to be a vtkActor whose mapper draws vtkPolyData
    /// (or a composite dataset of them) as surfaces; a view with another kind of opaque prop
    /// (volumes, glyph mappers, impostors, wireframes) is refined with the estimator instead.
    /// Pixels that show no triangle (lines, points) keep the estimator's AO.
    RayTracedRefinement = 1
  };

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
   * Ray-traced refinement: visibility rays per pixel in each still frame. More rays make each
   * frame slower and the convergence faster in frames (the error falls with the total number
   * of rays). Default 4, range [1, 64]. A uniform: changing it compiles nothing (the sums
   * already made are kept).
   */
  virtual void SetRefinementRaysPerFrame(int rays);
  vtkGetMacro(RefinementRaysPerFrame, int);
  virtual int GetRefinementRaysPerFrameMinValue() { return 1; }
  virtual int GetRefinementRaysPerFrameMaxValue() { return 64; }
  ///@}

  /**
   * Ray-traced refinement: still frames whose rays the last render's AO holds (0 when it
   * showed the estimator: the view had just changed, or the refinement is not ray traced).
   */
  int GetRayTracedFrames() const { return this->TracedFrames; }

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
   * Diagnostic: how many times the ray-traced refinement gathered the props' triangles and
   * built their hierarchy. It does so on the first still frame after a change of the props or
   * their data, and never again while they stay unchanged.
   */
  int GetRayTracingSceneBuildCount() const;

  /**
   * Ray-traced refinement: triangles the last build held (0 before the first).
   */
  vtkIdType GetRayTracedTriangles() const;

  /**
   * Ray-traced refinement: GPU memory of the triangles and their hierarchy, in bytes (48 per
   * triangle and 32 per node of the hierarchy; 0 when none is built). The per-pixel targets
   * take 32 bytes per pixel on top (primary hits RGBA32F, their normals RGBA16F, the sums
   * RG32F), allocated while the refinement is on.
   */
  vtkIdType GetRayTracingSceneBytes() const;

  ///@{
  /**
   * Number of frames progressive refinement accumulates before it is converged; renders of
   * the same view after that reuse the converged AO and skip its passes. With the estimator
   * the frames are counted from the first render of the view; ray traced, the still frames
   * after it (each adds RefinementRaysPerFrame rays per pixel). Default 256, range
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
   * True when progressive refinement is on and the last render's AO holds RefinementFrames
   * frames: rendering the same view again changes nothing. An application that wants a
   * converged screenshot renders until this is true.
   */
  bool GetConverged() const
  {
    return this->ProgressiveRefinement &&
      (this->TracedFrames > 0 ? this->TracedFrames >= this->RefinementFrames
                              : this->RefinementFrame >= this->RefinementFrames);
  }

  /**
   * Start the accumulation again with the next render, as a change of the view would.
   */
  void ResetRefinement();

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

  /**
   * The stages of a frame, in the order Render() runs them (GetStageTime, GetStageName).
   */
  enum Stages
  {
    GBufferStage = 0,   ///< the delegate's opaque draw into the G-buffer (with its clear)
    ViewZResolveStage,  ///< view z for props not drawn by polydata mappers (when needed)
    BackLayerStage,     ///< the second geometry draw: DepthPeeledThickness's second depth
                        ///< layer, or BackFaceDepth's hidden sides of the deep solids
    OcclusionStage,     ///< the AO estimator
    DenoiseRowsStage,   ///< the denoiser's horizontal half
    DenoiseColumnStage, ///< its vertical half (HalfResolution; else inside the composite)
    UpsampleStage,      ///< HalfResolution: joint-bilateral upsampling to 2x2 blocks
    RayTraceStage,      ///< ray-traced refinement: primary hits (first still frame) and rays
    CompositeStage,     ///< the vertical half at full resolution, composite
    AfterCompositeStage, ///< the delegate's translucent, volume, overlay and post passes
    NumberOfStages
  };

  ///@{
  /**
   * Profiling: time each stage of every frame. Default off. While on, every stage is bounded
   * by glFinish and timed twice: by the wall clock, and by OpenGL timestamp queries
   * (vtkOpenGLRenderTimer). The glFinish calls serialise the pipeline, so frames take longer
   * than without: use it for a stage profile, not for frame rates. Not a compile-time setting:
   * switching it builds nothing.
   */
  vtkSetMacro(StageTiming, bool);
  vtkGetMacro(StageTiming, bool);
  vtkBooleanMacro(StageTiming, bool);
  ///@}

  /**
   * Milliseconds `stage` (Stages) took in the last frame rendered with StageTiming on: by the
   * wall clock, or with `gpu` by the timestamp queries (which on a CPU rasteriser such as
   * llvmpipe leave out the vertex work done before rasterisation). -1 when the stage did not
   * run in that frame, when the queries are not supported, or for a stage out of range.
   */
  double GetStageTime(int stage, bool gpu = false) const;

  /**
   * Name of a stage (Stages) for reports, e.g. "occlusion"; "unknown" out of range.
   */
  static const char* GetStageName(int stage);

  /**
   * Diagnostic: how many times this pass has built one of its own shader programs since it was
   * created. Changing radius, bias or intensity does not change it.
   */
  vtkGetMacro(ShaderBuildCount, int);

  /**
   * Diagnostic: how many OpenGL objects (textures and framebuffers) this pass has created since
   * it was created. They are created on the first frame (and again after
   * ReleaseGraphicsResources or a move to another window), then reused: frames and resizes
   * create none.
   */
  vtkGetMacro(GraphicsResourceCreationCount, int);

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

  bool AutomaticRadius = true;
  double RadiusFraction = 0.1;
  double Radius = 1.0;
  double EffectiveRadius = 1.0;
  double Bias = 0.025;
  int KernelSize = 16;
  int Method = Horizon;
  int HorizonSlices = 2;
  int HorizonSteps = 16;
  double Intensity = 1.0;
  bool Blur = true;
  int Denoiser = BilateralDenoiser;
  bool HalfResolution = true;
  bool AdaptiveResolution = true;
  double ProjectedRadius = 0.0;
  int CompositeMode = MultiplyColor;
  double AOColor[3] = { 0.0, 0.0, 0.0 };
  double ThinOccluderCompensation = 0.0;
  double OccluderThickness = 0.5;
  double HorizonThickness = 0.25;
  bool DepthPeeledThickness = false;
  bool BackFaceDepth = true;
  bool SolidDetection = true;
  bool DepthOnly = false;
  double SceneBounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
  bool ProgressiveRefinement = false;
  int RefinementFrames = 256;
  int RefinementFrame = 0;
  int RefinementMethod = RayTracedRefinement;
  int RefinementRaysPerFrame = 4;
  int TracedFrames = 0;
  int OutputMode = Composite;
  int ShaderBuildCount = 0;
  int GraphicsResourceCreationCount = 0;
  bool LastRenderHadOcclusion = false;
  int MaximumViewportSize = 0;
  bool StageTiming = false;

private:
  vtkSSAORenderPass(const vtkSSAORenderPass&) = delete;
  void operator=(const vtkSSAORenderPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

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
  int RecordedSide(vtkAbstractMapper* mapper, vtkProp* prop); // which side records, 0 none
  void FindOverlappingSolids(vtkProp** props, int count); // of the hidden sides' draw
  void SetHiddenSideState(int side); // culling and outputs of one draw of the hidden sides
  bool HiddenSideNeverShows(vtkAbstractMapper* mapper, vtkProp* prop) const;
  int CulledSide(vtkAbstractMapper* mapper, vtkProp* prop); // G-buffer draw: side culled, 0 none
  // vtkSSAORenderPassGBuffer.cxx: inside the delegate's draws
  void UpdateDelegateSplit();
  void RenderGBuffer(const vtkRenderState* s);
  void RenderBackLayer(const vtkRenderState* s);
  void RenderHiddenSides(const vtkRenderState* s);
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
  bool UpdateTraceScene(const vtkRenderState* s);
  void RenderRayTrace(vtkOpenGLRenderWindow* renWin);
  bool RenderTracePrimary(vtkOpenGLRenderWindow* renWin);
};

#endif
