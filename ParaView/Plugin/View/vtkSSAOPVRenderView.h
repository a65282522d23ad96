// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAOPVRenderView
 * @brief   ParaView render view with vtkSSAO's ambient occlusion, right on any number of ranks.
 *
 * A vtkPVRenderView whose synchronized renderers run a vtkSSAORenderPass as their image
 * processing pass (vtkPVSynchronizedRenderer::SetImageProcessingPass), with the depth buffer
 * composited: with the data split over MPI ranks, IceT composites the ranks' colour and depth
 * first and the pass computes the AO of the composited depth, so that an occluder on one rank
 * darkens a surface on another and N ranks give the AO of one. The pass therefore builds its
 * G-buffer from depth alone (the pass's DepthOnly, which it sets as a friend of the pass:
 * normals and view z from depth,
 * every surface a shell), on one rank as on many, and takes its automatic radius from the
 * view's geometry bounds, which the view gathers over all ranks
 * (the pass's SceneBounds), not from the local piece. Only the ranks that show the
 * composited image run it (the root; every rank of a tile or CAVE display).
 *
 * The AO settings a user tunes are forwarded to the pass under names prefixed "AO" (the
 * superclass already has Radius, KernelSize, Bias and Blur for VTK's own vtkSSAOPass); their
 * defaults and ranges are the pass's (GetAOSettingsTable, which the plugin's tests compare
 * with the proxy's XML). GetAmbientOcclusionPass gives the pass itself for what is not forwarded.
 *
 * @sa vtkSSAORenderPass vtkPVRenderViewWithEDL
 */
#ifndef vtkSSAOPVRenderView_h
#define vtkSSAOPVRenderView_h

#include "vtkNew.h" // for the pass
#include "vtkPVRenderView.h"
#include "vtkRenderStepsPass.h"        // for the per-rank delegate
#include "vtkSSAOParaViewViewModule.h" // for export macro
#include "vtkSSAORenderPass.h"         // for the forwarders
#include "vtkWrappingHints.h"          // for VTK_SIZEHINT

class VTKSSAOPARAVIEWVIEW_EXPORT vtkSSAOPVRenderView : public vtkPVRenderView
{
public:
  static vtkSSAOPVRenderView* New();
  vtkTypeMacro(vtkSSAOPVRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Ambient occlusion on (default) or off: off, the view renders as ParaView's own.
   */
  virtual void SetAmbientOcclusion(bool on);
  vtkGetMacro(AmbientOcclusion, bool);
  ///@}

  ///@{
  /**
   * For comparison only: compute the AO on each rank before compositing, from the rank's own
   * piece (the pass as vtkPVSynchronizedRenderer's render pass, with the mappers' G-buffer),
   * as a per-rank pass does. Occluders on other ranks are missed: seams along the pieces'
   * boundaries. Default off (the AO of the composited depth).
   */
  virtual void SetAOPerRank(bool on);
  vtkGetMacro(AOPerRank, bool);
  ///@}

  /**
   * The pass, for settings not forwarded below. The view owns it; do not set its delegate.
   */
  vtkSSAORenderPass* GetAmbientOcclusionPass() { return this->Pass; }

  ///@{
  /**
   * Forwarded to the pass (vtkSSAORenderPass states each one's default and range; values
   * out of range are clamped there with a warning). SetAORadius sets the explicit radius
   * without turning AOAutomaticRadius off: the properties are independent here, as ParaView
   * sets them in any order.
   */
  void SetAOMethod(int method) { this->Forward(&vtkSSAORenderPass::SetMethod, method); }
  int GetAOMethod() { return this->Pass->GetMethod(); }
  void SetAOAutomaticRadius(bool on) { this->Forward(&vtkSSAORenderPass::SetAutomaticRadius, on); }
  bool GetAOAutomaticRadius() { return this->Pass->GetAutomaticRadius(); }
  void SetAORadiusFraction(double f) { this->Forward(&vtkSSAORenderPass::SetRadiusFraction, f); }
  double GetAORadiusFraction() { return this->Pass->GetRadiusFraction(); }
  virtual void SetAORadius(double radius);
  double GetAORadius() { return this->Pass->GetRadius(); }
  void SetAOIntensity(double i) { this->Forward(&vtkSSAORenderPass::SetIntensity, i); }
  double GetAOIntensity() { return this->Pass->GetIntensity(); }
  void SetAOBias(double bias) { this->Forward(&vtkSSAORenderPass::SetBias, bias); }
  double GetAOBias() { return this->Pass->GetBias(); }
  void SetAOQuality(int quality) { this->Forward(&vtkSSAORenderPass::SetQuality, quality); }
  int GetAOQuality() { return this->Pass->GetQuality(); }
  void SetAOBlur(bool on) { this->Forward(&vtkSSAORenderPass::SetBlur, on); }
  bool GetAOBlur() { return this->Pass->GetBlur(); }
  void SetAOOutputMode(int mode) { this->Forward(&vtkSSAORenderPass::SetOutputMode, mode); }
  int GetAOOutputMode() { return this->Pass->GetOutputMode(); }
  ///@}

  ///@{
  /**
   * Deprecated, kept for one release (AOQuality replaces them): the quality level's sample
   * counts and the 2x2 AO grid, set directly. The next SetAOQuality sets them again.
   */
  void SetAOHorizonSlices(int n) { this->Forward(&vtkSSAORenderPass::SetHorizonSlices, n); }
  int GetAOHorizonSlices() { return this->Pass->GetHorizonSlices(); }
  void SetAOHorizonSteps(int n) { this->Forward(&vtkSSAORenderPass::SetHorizonSteps, n); }
  int GetAOHorizonSteps() { return this->Pass->GetHorizonSteps(); }
  void SetAOKernelSize(int n) { this->Forward(&vtkSSAORenderPass::SetKernelSize, n); }
  int GetAOKernelSize() { return this->Pass->GetKernelSize(); }
  void SetAOHalfResolution(bool on) { this->Forward(&vtkSSAORenderPass::SetHalfResolution, on); }
  bool GetAOHalfResolution() { return this->Pass->GetHalfResolution(); }
  ///@}

  /**
   * The forwarded settings of a newly made vtkSSAORenderPass, three numbers each (default,
   * minimum, maximum), in the order above: method, automatic radius, radius fraction, radius,
   * intensity, bias, quality, blur, output mode, then the deprecated slices, steps, kernel
   * size and half resolution (0 and 1 bound the booleans). Read by an information-only property of
   * the proxy, so that the plugin's tests hold the XML's defaults and domains to the pass's.
   */
  double* GetAOSettingsTable() VTK_SIZEHINT(39);

protected:
  vtkSSAOPVRenderView();
  ~vtkSSAOPVRenderView() override;

  /**
   * Gives the pass the view's geometry bounds (gathered over all ranks) before rendering.
   */
  void Render(bool interactive, bool skip_rendering) override;

  template <typename T>
  void Forward(void (vtkSSAORenderPass::*setter)(T), T value)
  {
    (this->Pass->*setter)(value);
    this->Modified();
  }

  void PlacePass();
  bool DisplaysCompositedImage();

  bool AmbientOcclusion = true;
  bool AOPerRank = false;
  vtkNew<vtkSSAORenderPass> Pass;
  vtkNew<vtkRenderStepsPass> PerRankSteps; // the pass's delegate with AOPerRank
  double AOSettingsTable[39] = {};

private:
  vtkSSAOPVRenderView(const vtkSSAOPVRenderView&) = delete;
  void operator=(const vtkSSAOPVRenderView&) = delete;
};

#endif
