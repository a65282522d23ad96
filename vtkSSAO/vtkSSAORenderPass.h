/**
 * @class   vtkSSAORenderPass
 * @brief   Screen-space ambient occlusion as a VTK render pass, with a compact G-buffer.
 *
 * vtkSSAORenderPass renders its delegate (by default a vtkRenderStepsPass) into a G-buffer
 * of its own, computes an ambient-occlusion factor per pixel from that G-buffer, removes the
 * per-pixel rotation noise with a blur sized to the noise tile, and multiplies the lit colour
 * by the result. Attach it with `renderer->SetPass(pass)`.
 *
 * The occlusion estimator is the normal-oriented hemisphere kernel of
 * J. Chapman, "SSAO Tutorial" (2011), itself derived from M. Mittring, "Finding next gen:
 * CryEngine 2", SIGGRAPH 2007 course notes: N sample offsets in tangent space (+z along the
 * surface normal), their lengths scaled with an accelerating (quadratic) interpolation so that
 * more samples lie close to the shaded point, rotated per pixel about the normal by a 4x4 tiled
 * rotation texture through a Gram-Schmidt tangent frame, compared against the depth buffer with a
 * depth bias and a range check. The sample directions are cosine-distributed and come from a
 * Halton (2,3) sequence, so the kernel is the same on every platform and baselines do not drift.
 *
 * The second estimator (SetMethodToHorizon) is horizon-based ground-truth AO: J. Jimenez,
 * X.-C. Wu, A. Pesce, A. Jarabo, "Practical Realtime Strategies for Accurate Indirect
 * Occlusion", SIGGRAPH 2016 course. Per pixel, HorizonSlices slices through the view
 * direction, a horizon search of HorizonSteps depth samples on each side within the radius,
 * and the analytic cosine-weighted visibility of each slice: the quantity the ray-traced
 * reference computes (binary visibility within R), for perspective and parallel cameras.
 * With HorizonThickness > 0 every visible surface is taken as a solid slab that deep, so an
 * object standing more than R in front of a point still occludes it through its hidden side.
 *
 * The third (SetMethodToVisibilityBitmask) keeps the horizon method's slices and samples but
 * not its height-field assumption: O. Therrien, Y. Levesque, G. Gilet, "Screen Space Indirect
 * Lighting with Visibility Bitmask", The Visual Computer 39 (2023). Each sample is a surface
 * OccluderThickness x the radius deep and hides only the directions it covers, in 32 sectors of
 * equal cosine-weighted measure per side of a slice, so thin walls and the space behind
 * objects let light through.
 *
 * G-buffer (what AO needs, nothing more). View-space position is not stored: only its z, linear
 * and in float, from which x and y follow with the projection, for perspective and parallel
 * cameras alike. The depth buffer alone would not do: near 1 it resolves z only to
 * 2^-24 |z| / near, a few per cent of z for a near/far ratio of 1e-6. Props drawn by other
 * mappers than polydata mappers write no z; there it is taken from the depth buffer.
 *
 * | buffer        | format                         | bytes/pixel |
 * |---------------|--------------------------------|-------------|
 * | lit colour    | RGBA8                          | 4           |
 * | depth         | DEPTH_COMPONENT32F             | 4           |
 * | normal        | RG16F, octahedral encoding     | 4           |
 * | view z        | R32F                           | 4           |
 * | AO (raw)      | R16F                           | 2           |
 * | denoiser sums | RGBA16F (sums of a row, normal)| 8           |
 * | **total**     |                                | **26**      |
 *
 * VTK's vtkSSAOPass holds colour RGBA32F (16) + position RGBA16F (8) + normal RGBA16F (8) +
 * AO R8 (1) + depth 32F (4) = 37 bytes per pixel, so this pass needs 70 % of its memory.
 * Two targets exist only when a setting needs them: the previous frames' mean AO with
 * ProgressiveRefinement (R32F, and the raw AO becomes R32F too, so that the running mean keeps
 * every frame's update: 6 bytes more), the specular light (RGBA8, 4 bytes) with
 * CompositeMode AmbientDiffuseOnly, and the second depth layer with DepthPeeledThickness (view z
 * R32F and its depth buffer, 8 bytes). With HalfResolution the AO targets (raw, denoiser sums,
 * history) have a quarter of the pixels, and a denoised half-resolution AO (R16F) is added:
 * 16 + (2 + 8 + 2) / 4 = 19 bytes per pixel.
 *
 * Denoising: the noise of the per-pixel rotations is filtered over one 4x4 tile by a
 * separable cross-bilateral filter guided by the G-buffer (default): a neighbour counts by
 * its distance from the centre's tangent plane and the agreement of the normals, so AO does
 * not bleed across silhouettes and creases (Dammertz et al., "Edge-Avoiding A-Trous Wavelet
 * Transform for fast Global Illumination Filtering", HPG 2010). A plain box filter over the
 * tile is the alternative. A horizontal pass writes weighted sums of 4-pixel row segments,
 * the composite combines 4 of them vertically (8 taps instead of 16).
 *
 * Half resolution (HalfResolution, off by default): the occlusion and the denoiser run for
 * one pixel of each 2x2 block, and the composite brings the result back to every pixel by
 * joint-bilateral upsampling (J. Kopf, M. Cohen, D. Lischinski, M. Uyttendaele, "Joint
 * Bilateral Upsampling", SIGGRAPH 2007) guided by the full-resolution depth and normals, with
 * the denoiser's edge-stopping weights: about a quarter of the occlusion's cost, nearly the
 * same error against ray-traced AO on the benchmark scenes, less detail below two pixels.
 *
 * Progressive refinement (off by default): while camera, props, viewport and the AO
 * settings stay the same, each render uses new sample rotations (and, for the hemisphere
 * kernel, new kernel points; for the horizon method, new step offsets) and stores the running
 * mean of all frames since the last change, so the AO converges towards the estimator's
 * noise-free value. After RefinementFrames frames it is converged: later renders of the
 * same view reuse it and skip the AO and denoiser passes. Any change starts again.
 *
 * Numerical robustness: the bias is a fraction of the radius, and the radius a fraction of the
 * scene's size, so the result does not change when the scene is scaled (tested from 1e-6 to
 * 1e6) or moved far from the origin (1e7). The scene depth a sample is compared with is that
 * of the centre of the texel it falls in; at grazing angles it differs from the depth at the
 * sample by up to half a texel of the surface's slope. The hemisphere kernel pushes it back
 * by that amount (a slope-scaled bias, exact for planes, computed in 1/z for perspective
 * projections); the horizon method, whose maximum over samples would turn that one-sided
 * shift into a bright bias, carries it to the sample with the slope of the shaded point's
 * tangent plane (exact on that plane, never nearer to the eye by more than the bias). A
 * radius larger than the diagonal of the visible props' bounds is reduced to it, which does
 * not change the AO (no occluder is farther away) but keeps the samples inside the scene.
 *
 * Render sequence: clear GL errors; create or resize textures lazily; render the opaque part
 * of the delegate into the G-buffer (colour, normal, view z and depth through the
 * shader-replacement hooks PreReplaceShaderValues / PostReplaceShaderValues /
 * SetShaderParameters); when opaque props drawn by other mappers are present, take their view
 * z from depth (resolve step); run the AO, blur and composite full-screen passes; check GL
 * errors. Background pixels are detected from the depth buffer and take no AO samples; they
 * keep the background colour. During hardware selection the pass draws no AO: the selector
 * renders the props itself, as it does without passes, and selects the same cells.
 *
 * Translucent geometry, volumes and 2D overlays neither cast nor receive AO. When the delegate
 * is a vtkRenderStepsPass (the default), its lights and opaque passes fill the G-buffer and its
 * translucent, volumetric and overlay passes are rendered after the composite, into the
 * renderer's framebuffer, where the composite has restored the opaque scene's depth: they
 * depth-test correctly against the AO-shaded opaque surfaces. Any other delegate is rendered
 * entirely into the G-buffer.
 *
 * Settings and per-frame constants are split: the method, sample counts, denoiser, resolution,
 * composite and output modes are compile-time switches of the shaders, which are rebuilt
 * only when they change; the radius, bias, intensity, AO colour, thickness heuristic and
 * blur toggle are uniforms, so changing them never recompiles anything.
 *
 * The pass uses only the OpenGL context of the render window it renders into; it works the same
 * with X/GLX, OSMesa or EGL windows.
 *
 * @sa vtkSSAOPass vtkImageProcessingPass vtkRenderStepsPass
 */

#ifndef vtkSSAORenderPass_h
#define vtkSSAORenderPass_h

#include "vtkImageProcessingPass.h"
#include "vtkSSAOModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkAbstractMapper;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkProp;
class vtkRenderer;
class vtkRenderState;
class vtkShaderProgram;

class VTKSSAO_EXPORT vtkSSAORenderPass : public vtkImageProcessingPass
{
public:
  static vtkSSAORenderPass* New();
  vtkTypeMacro(vtkSSAORenderPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What the pass writes into the renderer's framebuffer.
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

  ///@{
  /**
   * When on (default), the radius is RadiusFraction times the diagonal of the bounds of the
   * renderer's visible props, recomputed every frame. Calling SetRadius() turns it off.
   */
  vtkSetMacro(AutomaticRadius, bool);
  vtkGetMacro(AutomaticRadius, bool);
  vtkBooleanMacro(AutomaticRadius, bool);
  ///@}

  ///@{
  /**
   * Fraction of the visible props' bounding-box diagonal used as radius when AutomaticRadius is
   * on. Default 0.1, range [1e-4, 1]; values outside are clamped with a warning.
   */
  virtual void SetRadiusFraction(double fraction);
  vtkGetMacro(RadiusFraction, double);
  virtual double GetRadiusFractionMinValue() { return 1e-4; }
  virtual double GetRadiusFractionMaxValue() { return 1.0; }
  ///@}

  ///@{
  /**
   * Sampling radius in world units, used when AutomaticRadius is off. Setting it turns
   * AutomaticRadius off. Default 1, range [1e-30, 1e30]; values outside are clamped with a
   * warning, NaN is rejected with a warning.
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
   * Being relative, it holds at any scene scale. Default 0.025, range [0, 0.5].
   */
  virtual void SetBias(double bias);
  vtkGetMacro(Bias, double);
  virtual double GetBiasMinValue() { return 0.0; }
  virtual double GetBiasMaxValue() { return 0.5; }
  ///@}

  ///@{
  /**
   * Occlusion estimator, see Methods. A compile-time switch: changing it builds the other AO
   * shader once. Default Hemisphere.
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
   * (the steps spread over the radius's projection, capped at the viewport). Compile-time
   * switches. Defaults 3 and 4, ranges [1, 16] and [1, 128]. Presets at full resolution:
   * 2 x 3 (fast), 3 x 4 (default), 4 x 8 (high); at half resolution 2 x 16 and 2 x 32. The
   * error against ray-traced AO falls with the steps far more than with the slices (the
   * denoiser averages the slices' rotations; a horizon between two steps is missed), so more
   * steps on fewer slices are the better buy: see docs/accuracy/accuracy.md.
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
   * Number of kernel samples per pixel. A compile-time switch of the AO shader: changing it
   * rebuilds that shader once. Default 16, range [1, 256]. Hemisphere method only.
   */
  virtual void SetKernelSize(int size);
  vtkGetMacro(KernelSize, int);
  virtual int GetKernelSizeMinValue() { return 1; }
  virtual int GetKernelSizeMaxValue() { return 256; }
  ///@}

  ///@{
  /**
   * Exponent applied to the occlusion factor (AO^Intensity): 0 disables the effect, values
   * above 1 darken occluded areas more. Default 1, range [0, 10].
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
   * Denoiser, see Denoisers; used when Blur is on. A compile-time switch of the denoiser
   * shaders. Default BilateralDenoiser.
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
   * plausible value, or none). Changes the AO targets' size and rebuilds the AO shaders once.
   * Default off.
   */
  vtkSetMacro(HalfResolution, bool);
  vtkGetMacro(HalfResolution, bool);
  vtkBooleanMacro(HalfResolution, bool);
  ///@}

  ///@{
  /**
   * Which light the occlusion attenuates, see CompositeModes. A compile-time switch of the
   * composite shader and of the G-buffer's layout (the delegate's mappers rebuild their
   * shaders once when it changes). Default MultiplyColor.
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
   * blue, for instance, tints creases. A uniform. Components in [0, 1].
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
   * last sample. A uniform. Range [0, 1].
   */
  virtual void SetThinOccluderCompensation(double c);
  vtkGetMacro(ThinOccluderCompensation, double);
  virtual double GetThinOccluderCompensationMinValue() { return 0.0; }
  virtual double GetThinOccluderCompensationMaxValue() { return 1.0; }
  ///@}

  ///@{
  /**
   * Horizon method: the depth of solid assumed behind every surface seen in the depth
   * buffer, as a fraction of the effective radius. A sample whose front lies farther than the
   * radius from the shaded point (an object standing well in front of it) still occludes
   * where this slab behind its front comes within the radius, as the hidden side of a solid
   * does; fronts within the radius count as before. 0 (default) counts fronts only. For
   * scenes of closed solids (molecules, isosurfaces, porous media) 0.5 lowers the error
   * against ray-traced AO by a third (accuracy benchmark, horizon 3 x 4 at half resolution:
   * molecule 0.100 -> 0.064, isosurface 0.156 -> 0.103, porous solid 0.091 -> 0.058); on thin
   * shells it over-occludes the space behind them (thin-walled scene 0.055 -> 0.163), so it is
   * not the default. With DepthPeeledThickness the slabs end at the surface behind and this
   * value only caps them. A uniform. Range [0, 100].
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
   * open surface with nothing behind it has none. (The visibility bitmask does not read the
   * layer: with its occluders ended there, thin-walled 0.052 -> 0.074 at 4x16.) Costs one
   * more draw of the opaque props (on the porous benchmark solid about as much as a plain
   * render) and 8 bytes per pixel. Compile-time (the mappers' and the AO shaders change).
   * Default off.
   */
  virtual void SetDepthPeeledThickness(bool peel);
  vtkGetMacro(DepthPeeledThickness, bool);
  vtkBooleanMacro(DepthPeeledThickness, bool);
  ///@}

  ///@{
  /**
   * VisibilityBitmask method: the thickness assumed for every surface seen in the depth
   * buffer, as a fraction of the effective radius (so it follows the scene's size with the
   * automatic radius). A sample hides the directions between its front and its back, the
   * front pushed this far along its eye ray; large values approach the horizon method (a
   * height field), small ones let light through thin walls and behind objects. A uniform.
   * Default 0.5, range [0.01, 100]. The bitmask needs samples dense enough to cover surfaces:
   * use HorizonSteps >= 8 (16 recommended); with the default 4 it reads too bright.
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
   * running mean, up to RefinementFrames frames. Default off.
   */
  vtkSetMacro(ProgressiveRefinement, bool);
  vtkGetMacro(ProgressiveRefinement, bool);
  vtkBooleanMacro(ProgressiveRefinement, bool);
  ///@}

  ///@{
  /**
   * Number of frames progressive refinement accumulates before it is converged; renders of
   * the same view after that reuse the converged AO and skip its passes. Default 16, range
   * [1, 4096]. Changing it does not restart the accumulation.
   */
  virtual void SetRefinementFrames(int frames);
  vtkGetMacro(RefinementFrames, int);
  virtual int GetRefinementFramesMinValue() { return 1; }
  virtual int GetRefinementFramesMaxValue() { return 4096; }
  ///@}

  /**
   * Frames in the AO of the last render: 1 after any change of the view (and always without
   * progressive refinement), up to RefinementFrames while it stays still.
   */
  vtkGetMacro(RefinementFrame, int);

  /**
   * True when progressive refinement is on and the last render's AO holds RefinementFrames
   * frames: rendering the same view again changes nothing. An application that wants a
   * converged screenshot renders until this is true.
   */
  bool GetConverged() const
  {
    return this->ProgressiveRefinement && this->RefinementFrame >= this->RefinementFrames;
  }

  /**
   * Start the accumulation again with the next render, as a change of the view would.
   */
  void ResetRefinement();

  ///@{
  /**
   * Output mode, see OutputModes. A compile-time switch of the composite shader.
   * Default Composite.
   */
  virtual void SetOutputMode(int mode);
  vtkGetMacro(OutputMode, int);
  virtual int GetOutputModeMinValue() { return Composite; }
  virtual int GetOutputModeMaxValue() { return AmbientOcclusion; }
  void SetOutputModeToComposite() { this->SetOutputMode(Composite); }
  void SetOutputModeToAmbientOcclusion() { this->SetOutputMode(AmbientOcclusion); }
  ///@}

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
  int Method = Hemisphere;
  int HorizonSlices = 3;
  int HorizonSteps = 4;
  double Intensity = 1.0;
  bool Blur = true;
  int Denoiser = BilateralDenoiser;
  bool HalfResolution = false;
  int CompositeMode = MultiplyColor;
  double AOColor[3] = { 0.0, 0.0, 0.0 };
  double ThinOccluderCompensation = 0.0;
  double OccluderThickness = 0.5;
  double HorizonThickness = 0.0;
  bool DepthPeeledThickness = false;
  bool ProgressiveRefinement = false;
  int RefinementFrames = 16;
  int RefinementFrame = 0;
  int OutputMode = Composite;
  int ShaderBuildCount = 0;
  int GraphicsResourceCreationCount = 0;

private:
  vtkSSAORenderPass(const vtkSSAORenderPass&) = delete;
  void operator=(const vtkSSAORenderPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  // vtkSSAORenderPass.cxx: the frame's constants and the refinement state
  double ComputeRadius(vtkRenderer* ren);
  void ComputeFrame(const vtkRenderState* s);
  bool UpdateRefinement(const vtkRenderState* s);
  void ClearViewport(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren);
  // vtkSSAORenderPassResources.cxx: the targets
  bool UpdateGraphicsResources(vtkOpenGLRenderWindow* renWin, int width, int height);
  bool ResizeTargets(vtkOpenGLRenderWindow* renWin);
  bool UpdateTargetGroup(vtkOpenGLRenderWindow* renWin, int group);
  unsigned int AOFormat() const; // of the raw AO target: R32F while refining, else R16F
  bool NeedsBackLayer() const;   // DepthPeeledThickness with the horizon method
  // vtkSSAORenderPassGBuffer.cxx: inside the delegate's draws
  void UpdateDelegateSplit();
  void RenderGBuffer(const vtkRenderState* s);
  void RenderBackLayer(const vtkRenderState* s);
  bool NeedsViewZResolve(const vtkRenderState* s) const;
  void RenderViewZResolve(vtkOpenGLRenderWindow* renWin);
  void RenderAfterComposite(const vtkRenderState* s);
  // vtkSSAORenderPassStages.cxx: the full-screen stages
  void RenderOcclusion(vtkOpenGLRenderWindow* renWin);
  std::string DenoiserSettings() const;
  bool RenderDenoiseRows(vtkOpenGLRenderWindow* renWin);
  bool RenderDenoiseColumn(vtkOpenGLRenderWindow* renWin);
  void SetDenoiseUniforms(vtkShaderProgram* program);
  void RenderComposite(
    vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, bool rowsDenoised, bool columnDenoised);
};

#endif
