// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAOTestingRenderPass
 * @brief   vtkSSAORenderPass with its internal settings and counters public, for tests.
 *
 * vtkSSAORenderPass decides by itself what the scene or its Quality level decides: the sample
 * counts and the AO grid, which props are solids and how deep their slabs are, whether the
 * hidden sides are measured, the denoiser. This subclass makes those settable, and its
 * counters and stage profile readable, so that the project's tests can drive each path
 * and the benchmarks can compare them (docs/design.md lists them and what they became).
 * It renders exactly as vtkSSAORenderPass with the same settings. Not an API for
 * applications: the names and ranges may change in any release.
 *
 * @sa vtkSSAORenderPass
 */
#ifndef vtkSSAOTestingRenderPass_h
#define vtkSSAOTestingRenderPass_h

#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestingModule.h" // for export macro

class VTKSSAOTESTING_EXPORT vtkSSAOTestingRenderPass : public vtkSSAORenderPass
{
public:
  static vtkSSAOTestingRenderPass* New();
  vtkTypeMacro(vtkSSAOTestingRenderPass, vtkSSAORenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// vtkSSAORenderPass's denoisers (SetDenoiser)
  enum Denoisers
  {
    BoxDenoiser = vtkSSAORenderPass::BoxDenoiser,
    BilateralDenoiser = vtkSSAORenderPass::BilateralDenoiser
  };

  /// vtkSSAORenderPass's stages, in the order Render() runs them (GetStageTime)
  enum Stages
  {
    GBufferStage = vtkSSAORenderPass::GBufferStage,
    ViewZResolveStage = vtkSSAORenderPass::ViewZResolveStage,
    BackLayerStage = vtkSSAORenderPass::BackLayerStage,
    OcclusionStage = vtkSSAORenderPass::OcclusionStage,
    DenoiseRowsStage = vtkSSAORenderPass::DenoiseRowsStage,
    DenoiseColumnStage = vtkSSAORenderPass::DenoiseColumnStage,
    UpsampleStage = vtkSSAORenderPass::UpsampleStage,
    RayTraceStage = vtkSSAORenderPass::RayTraceStage,
    CompositeStage = vtkSSAORenderPass::CompositeStage,
    AfterCompositeStage = vtkSSAORenderPass::AfterCompositeStage,
    NumberOfStages = vtkSSAORenderPass::NumberOfStages
  };

  ///@{
  /// Quality's parameters: horizon slices [1, 16] and steps per side [1, 128], hemisphere
  /// kernel samples [1, 256], the 2x2 AO grid (HalfResolution) and the 4x4 one where R covers
  /// many pixels (AdaptiveResolution). SetQuality() sets all five.
  void SetHorizonSlices(int v) override { this->Superclass::SetHorizonSlices(v); }
  int GetHorizonSlices() override { return this->Superclass::GetHorizonSlices(); }
  int GetHorizonSlicesMinValue() override { return this->Superclass::GetHorizonSlicesMinValue(); }
  int GetHorizonSlicesMaxValue() override { return this->Superclass::GetHorizonSlicesMaxValue(); }
  void SetHorizonSteps(int v) override { this->Superclass::SetHorizonSteps(v); }
  int GetHorizonSteps() override { return this->Superclass::GetHorizonSteps(); }
  int GetHorizonStepsMinValue() override { return this->Superclass::GetHorizonStepsMinValue(); }
  int GetHorizonStepsMaxValue() override { return this->Superclass::GetHorizonStepsMaxValue(); }
  void SetKernelSize(int v) override { this->Superclass::SetKernelSize(v); }
  int GetKernelSize() override { return this->Superclass::GetKernelSize(); }
  int GetKernelSizeMinValue() override { return this->Superclass::GetKernelSizeMinValue(); }
  int GetKernelSizeMaxValue() override { return this->Superclass::GetKernelSizeMaxValue(); }
  void SetHalfResolution(bool v) override { this->Superclass::SetHalfResolution(v); }
  bool GetHalfResolution() override { return this->Superclass::GetHalfResolution(); }
  vtkBooleanMacro(HalfResolution, bool);
  void SetAdaptiveResolution(bool v) override { this->Superclass::SetAdaptiveResolution(v); }
  bool GetAdaptiveResolution() override { return this->Superclass::GetAdaptiveResolution(); }
  vtkBooleanMacro(AdaptiveResolution, bool);
  ///@}

  ///@{
  /// What the data decides: per-prop solids (SolidDetection), the slabs' depth
  /// (HorizonThickness, fraction of R, [0, 100]), the slabs measured from the solids' hidden
  /// sides (BackFaceDepth) or by one step of depth peeling (DepthPeeledThickness), the
  /// horizon's thickness heuristic [0, 1] and the bitmask's occluder thickness [0.01, 100].
  void SetSolidDetection(bool v) override { this->Superclass::SetSolidDetection(v); }
  bool GetSolidDetection() override { return this->Superclass::GetSolidDetection(); }
  vtkBooleanMacro(SolidDetection, bool);
  void SetBackFaceDepth(bool v) override { this->Superclass::SetBackFaceDepth(v); }
  bool GetBackFaceDepth() override { return this->Superclass::GetBackFaceDepth(); }
  vtkBooleanMacro(BackFaceDepth, bool);
  void SetDepthPeeledThickness(bool v) override { this->Superclass::SetDepthPeeledThickness(v); }
  bool GetDepthPeeledThickness() override { return this->Superclass::GetDepthPeeledThickness(); }
  vtkBooleanMacro(DepthPeeledThickness, bool);
  void SetHorizonThickness(double v) override { this->Superclass::SetHorizonThickness(v); }
  double GetHorizonThickness() override { return this->Superclass::GetHorizonThickness(); }
  double GetHorizonThicknessMinValue() override
  {
    return this->Superclass::GetHorizonThicknessMinValue();
  }
  double GetHorizonThicknessMaxValue() override
  {
    return this->Superclass::GetHorizonThicknessMaxValue();
  }
  void SetThinOccluderCompensation(double v) override
  {
    this->Superclass::SetThinOccluderCompensation(v);
  }
  double GetThinOccluderCompensation() override
  {
    return this->Superclass::GetThinOccluderCompensation();
  }
  double GetThinOccluderCompensationMinValue() override
  {
    return this->Superclass::GetThinOccluderCompensationMinValue();
  }
  double GetThinOccluderCompensationMaxValue() override
  {
    return this->Superclass::GetThinOccluderCompensationMaxValue();
  }
  void SetOccluderThickness(double v) override { this->Superclass::SetOccluderThickness(v); }
  double GetOccluderThickness() override { return this->Superclass::GetOccluderThickness(); }
  double GetOccluderThicknessMinValue() override
  {
    return this->Superclass::GetOccluderThicknessMinValue();
  }
  double GetOccluderThicknessMaxValue() override
  {
    return this->Superclass::GetOccluderThicknessMaxValue();
  }
  ///@}

  ///@{
  /// The denoiser (Denoisers), rays per pixel and still frame of the ray-traced refinement
  /// [1, 64], the depth-only G-buffer and the scene bounds of a distributed render.
  void SetDenoiser(int v) override { this->Superclass::SetDenoiser(v); }
  int GetDenoiser() override { return this->Superclass::GetDenoiser(); }
  int GetDenoiserMinValue() override { return this->Superclass::GetDenoiserMinValue(); }
  int GetDenoiserMaxValue() override { return this->Superclass::GetDenoiserMaxValue(); }
  void SetDenoiserToBox() { this->SetDenoiser(BoxDenoiser); }
  void SetDenoiserToBilateral() { this->SetDenoiser(BilateralDenoiser); }
  void SetRefinementRaysPerFrame(int v) override { this->Superclass::SetRefinementRaysPerFrame(v); }
  int GetRefinementRaysPerFrame() override { return this->Superclass::GetRefinementRaysPerFrame(); }
  int GetRefinementRaysPerFrameMinValue() override
  {
    return this->Superclass::GetRefinementRaysPerFrameMinValue();
  }
  int GetRefinementRaysPerFrameMaxValue() override
  {
    return this->Superclass::GetRefinementRaysPerFrameMaxValue();
  }
  void SetDepthOnly(bool v) override { this->Superclass::SetDepthOnly(v); }
  bool GetDepthOnly() override { return this->Superclass::GetDepthOnly(); }
  vtkBooleanMacro(DepthOnly, bool);
  void SetSceneBounds(double b0, double b1, double b2, double b3, double b4, double b5) override
  {
    this->Superclass::SetSceneBounds(b0, b1, b2, b3, b4, b5);
  }
  void SetSceneBounds(const double b[6]) override { this->Superclass::SetSceneBounds(b); }
  double* GetSceneBounds() VTK_SIZEHINT(6) override { return this->Superclass::GetSceneBounds(); }
  ///@}

  ///@{
  /// Profiling: with StageTiming on every stage is bounded by glFinish and timed by the wall
  /// clock and by timestamp queries (GetStageTime, milliseconds; -1 for a stage that did not
  /// run, a stage out of range, or unsupported queries). For a stage profile, not frame rates.
  void SetStageTiming(bool v) override { this->Superclass::SetStageTiming(v); }
  bool GetStageTiming() override { return this->Superclass::GetStageTiming(); }
  vtkBooleanMacro(StageTiming, bool);
  double GetStageTime(int stage, bool gpu = false) const
  {
    return this->Superclass::GetStageTime(stage, gpu);
  }
  static const char* GetStageName(int stage) { return Superclass::GetStageName(stage); }
  ///@}

  ///@{
  /// Counters: the pass's own shader programs built, textures and framebuffers created,
  /// datasets classified (solid or shell), ray-tracing scenes built and their triangles and
  /// bytes, since the pass was created or in the last build; the last frame's AO grid
  /// (viewport pixels per AO pixel: 1, 2 or 4) and R's projection in pixels.
  int GetShaderBuildCount() override { return this->Superclass::GetShaderBuildCount(); }
  int GetGraphicsResourceCreationCount() override
  {
    return this->Superclass::GetGraphicsResourceCreationCount();
  }
  int GetSolidClassificationCount() const
  {
    return this->Superclass::GetSolidClassificationCount();
  }
  int GetRayTracingSceneBuildCount() const
  {
    return this->Superclass::GetRayTracingSceneBuildCount();
  }
  vtkIdType GetRayTracedTriangles() const { return this->Superclass::GetRayTracedTriangles(); }
  vtkIdType GetRayTracingSceneBytes() const { return this->Superclass::GetRayTracingSceneBytes(); }
  int GetAOScale() const { return this->Superclass::GetAOScale(); }
  double GetProjectedRadius() override { return this->Superclass::GetProjectedRadius(); }
  ///@}

protected:
  vtkSSAOTestingRenderPass() = default;
  ~vtkSSAOTestingRenderPass() override = default;

private:
  vtkSSAOTestingRenderPass(const vtkSSAOTestingRenderPass&) = delete;
  void operator=(const vtkSSAOTestingRenderPass&) = delete;
};

#endif
