// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOPVRenderView.h"

#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h"

#include <algorithm>

vtkStandardNewMacro(vtkSSAOPVRenderView);

//------------------------------------------------------------------------------
vtkSSAOPVRenderView::vtkSSAOPVRenderView()
{
  this->PlacePass();
}

//------------------------------------------------------------------------------
vtkSSAOPVRenderView::~vtkSSAOPVRenderView() = default;

//------------------------------------------------------------------------------
// The pass's place in the synchronized renderers' chain, set when a setting changes it (the
// chain is composed once, never re-pointed per frame).
void vtkSSAOPVRenderView::PlacePass()
{
  vtkPVSynchronizedRenderer* sync = this->SynchronizedRenderers;
  if (this->AmbientOcclusion && this->AOPerRank)
  {
    // before compositing, on each rank's piece, with the mappers' normals
    this->Pass->SetDepthOnly(false);
    this->Pass->SetDelegatePass(this->PerRankSteps);
    sync->SetImageProcessingPass(nullptr);
    sync->SetUseDepthBuffer(false);
    sync->SetRenderPass(this->Pass);
  }
  else if (this->AmbientOcclusion && this->DisplaysCompositedImage())
  {
    // after compositing, on what IceT composited (or, on one rank, on what the renderer
    // drew): depth alone, the same way on any number of ranks; the synchronized renderers
    // give the pass its delegate
    this->Pass->SetDepthOnly(true);
    sync->SetRenderPass(nullptr);
    sync->SetImageProcessingPass(this->Pass);
    sync->SetUseDepthBuffer(true);
  }
  else
  {
    sync->SetRenderPass(nullptr);
    sync->SetImageProcessingPass(nullptr);
    sync->SetUseDepthBuffer(false);
  }
}

//------------------------------------------------------------------------------
// Only the ranks that show IceT's result need the AO of it: the root (which a pvbatch script
// and a pvserver's client get their image from), and every rank of a tile or CAVE display.
// The others only take part in the compositing, which needs no pass of theirs.
bool vtkSSAOPVRenderView::DisplaysCompositedImage()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return !controller || controller->GetLocalProcessId() == 0 || this->InTileDisplayMode() ||
    this->InCaveDisplayMode();
}

//------------------------------------------------------------------------------
void vtkSSAOPVRenderView::SetAmbientOcclusion(bool on)
{
  if (on != this->AmbientOcclusion)
  {
    this->AmbientOcclusion = on;
    this->PlacePass();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSSAOPVRenderView::SetAOPerRank(bool on)
{
  if (on != this->AOPerRank)
  {
    this->AOPerRank = on;
    this->PlacePass();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSSAOPVRenderView::SetAORadius(double radius)
{
  const bool automatic = this->Pass->GetAutomaticRadius();
  this->Pass->SetRadius(radius); // (turns the automatic radius off)
  this->Pass->SetAutomaticRadius(automatic);
  this->Modified();
}

//------------------------------------------------------------------------------
double* vtkSSAOPVRenderView::GetAOSettingsTable()
{
  vtkNew<vtkSSAORenderPass> p;
  const double table[39] = {
    // clang-format off
    double(p->GetMethod()),           double(p->GetMethodMinValue()),        double(p->GetMethodMaxValue()),
    double(p->GetAutomaticRadius()),  0.0,                                   1.0,
    p->GetRadiusFraction(),           p->GetRadiusFractionMinValue(),        p->GetRadiusFractionMaxValue(),
    p->GetRadius(),                   p->GetRadiusMinValue(),                p->GetRadiusMaxValue(),
    p->GetIntensity(),                p->GetIntensityMinValue(),             p->GetIntensityMaxValue(),
    p->GetBias(),                     p->GetBiasMinValue(),                  p->GetBiasMaxValue(),
    double(p->GetQuality()),          double(p->GetQualityMinValue()),       double(p->GetQualityMaxValue()),
    double(p->GetBlur()),             0.0,                                   1.0,
    double(p->GetOutputMode()),       double(p->GetOutputModeMinValue()),    double(p->GetOutputModeMaxValue()),
    double(p->GetHorizonSlices()),    double(p->GetHorizonSlicesMinValue()), double(p->GetHorizonSlicesMaxValue()),
    double(p->GetHorizonSteps()),     double(p->GetHorizonStepsMinValue()),  double(p->GetHorizonStepsMaxValue()),
    double(p->GetKernelSize()),       double(p->GetKernelSizeMinValue()),    double(p->GetKernelSizeMaxValue()),
    double(p->GetHalfResolution()),   0.0,                                   1.0
    // clang-format on
  };
  std::copy(table, table + 39, this->AOSettingsTable);
  return this->AOSettingsTable;
}

//------------------------------------------------------------------------------
void vtkSSAOPVRenderView::Render(bool interactive, bool skip_rendering)
{
  // GeometryBounds holds the bounds of every rank's geometry (SynchronizeGeometryBounds in
  // Update); uninitialised bounds let the pass use the renderer's own.
  double bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
  if (this->GeometryBounds.IsValid())
  {
    this->GeometryBounds.GetBounds(bounds);
  }
  this->Pass->SetSceneBounds(bounds);
  this->Superclass::Render(interactive, skip_rendering);
}

//------------------------------------------------------------------------------
void vtkSSAOPVRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AmbientOcclusion: " << (this->AmbientOcclusion ? "On" : "Off") << "\n";
  os << indent << "AOPerRank: " << (this->AOPerRank ? "On" : "Off") << "\n";
  os << indent << "Pass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}
