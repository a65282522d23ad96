// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassSettings.cxx: vtkSSAORenderPass's settings: PrintSelf, and the setters
// that check their values (NaN refused, out-of-range values clamped, each with a warning) and
// mark what a change rebuilds (the pass's own shaders through its settings, the mappers'
// through the shader-stage time).
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include <cmath>

//------------------------------------------------------------------------------
//------------------------------------------------------------------------------
void vtkSSAORenderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutomaticRadius: " << (this->AutomaticRadius ? "On" : "Off") << "\n";
  os << indent << "RadiusFraction: " << this->RadiusFraction << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "EffectiveRadius: " << this->EffectiveRadius << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
  static const char* const qualities[] = { "Low", "Medium", "High", "Ultra" };
  os << indent << "Quality: " << qualities[this->Quality] << "\n";
  os << indent << "Method: "
     << (this->Method == VisibilityBitmask ? "VisibilityBitmask"
                                           : (this->Method == Horizon ? "Horizon" : "Hemisphere"))
     << "\n";
  os << indent << "HorizonSlices: " << this->HorizonSlices << "\n";
  os << indent << "HorizonSteps: " << this->HorizonSteps << "\n";
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
  os << indent << "Blur: " << (this->Blur ? "On" : "Off") << "\n";
  os << indent << "Denoiser: " << (this->Denoiser == BoxDenoiser ? "Box" : "Bilateral") << "\n";
  os << indent << "HalfResolution: " << (this->HalfResolution ? "On" : "Off") << "\n";
  os << indent << "AdaptiveResolution: " << (this->AdaptiveResolution ? "On" : "Off") << "\n";
  os << indent << "ProjectedRadius: " << this->ProjectedRadius << "\n";
  os << indent << "CompositeMode: "
     << (this->CompositeMode == AmbientDiffuseOnly ? "AmbientDiffuseOnly" : "MultiplyColor")
     << "\n";
  os << indent << "AOColor: (" << this->AOColor[0] << ", " << this->AOColor[1] << ", "
     << this->AOColor[2] << ")\n";
  os << indent << "ThinOccluderCompensation: " << this->ThinOccluderCompensation << "\n";
  os << indent << "OccluderThickness: " << this->OccluderThickness << "\n";
  os << indent << "HorizonThickness: " << this->HorizonThickness << "\n";
  os << indent << "DepthPeeledThickness: " << (this->DepthPeeledThickness ? "On" : "Off") << "\n";
  os << indent << "BackFaceDepth: " << (this->BackFaceDepth ? "On" : "Off") << "\n";
  os << indent << "SolidDetection: " << (this->SolidDetection ? "On" : "Off") << "\n";
  os << indent << "DepthOnly: " << (this->DepthOnly ? "On" : "Off") << "\n";
  os << indent << "SceneBounds: (" << this->SceneBounds[0] << ", " << this->SceneBounds[1] << ", "
     << this->SceneBounds[2] << ", " << this->SceneBounds[3] << ", " << this->SceneBounds[4] << ", "
     << this->SceneBounds[5] << ")\n";
  os << indent << "ProgressiveRefinement: " << (this->ProgressiveRefinement ? "On" : "Off") << "\n";
  os << indent << "RefinementFrames: " << this->RefinementFrames << "\n";
  os << indent << "RefinementFrame: " << this->RefinementFrame << "\n";
  os << indent << "RefinementMethod: "
     << (this->RefinementMethod == RayTracedRefinement ? "RayTraced" : "Estimator") << "\n";
  os << indent << "RefinementRaysPerFrame: " << this->RefinementRaysPerFrame << "\n";
  os << indent << "TracedFrames: " << this->TracedFrames << "\n";
  os << indent << "Views: " << 1 + this->Views->Others.size()
     << " (renderers it renders, each refined on its own)\n";
  os << indent
     << "OutputMode: " << (this->OutputMode == AmbientOcclusion ? "AmbientOcclusion" : "Composite")
     << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent << "GraphicsResourceCreationCount: " << this->GraphicsResourceCreationCount << "\n";
  os << indent << "LastRenderHadOcclusion: " << (this->LastRenderHadOcclusion ? "On" : "Off")
     << "\n";
  os << indent << "MaximumViewportSize: " << this->MaximumViewportSize << "\n";
  os << indent << "StageTiming: " << (this->StageTiming ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
// Parameter setters: NaN is rejected and out-of-range values are clamped, each with a warning.
namespace
{
template <typename T>
bool CheckedValue(vtkObject* self, const char* name, T value, T lo, T hi, T& result)
{
  if (std::isnan(static_cast<double>(value)))
  {
    vtkWarningWithObjectMacro(self, << name << " cannot be NaN; the value is left unchanged.");
    return false;
  }
  result = value < lo ? lo : (value > hi ? hi : value);
  if (result != value)
  {
    vtkWarningWithObjectMacro(self, << name << " " << value << " is outside [" << lo << ", " << hi
                                    << "]; clamped to " << result << ".");
  }
  return true;
}
}

// The setters of the clamped settings; their ranges are the Get<Name>MinValue/MaxValue of the
// header.
#define vtkSSAOCheckedSetMacro(name, type)                                                         \
  void vtkSSAORenderPass::Set##name(type value)                                                    \
  {                                                                                                \
    type checked;                                                                                  \
    if (CheckedValue<type>(this, #name, value, this->Get##name##MinValue(),                        \
          this->Get##name##MaxValue(), checked) &&                                                 \
      checked != this->name)                                                                       \
    {                                                                                              \
      this->name = checked;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }

vtkSSAOCheckedSetMacro(RadiusFraction, double);
vtkSSAOCheckedSetMacro(Bias, double);
vtkSSAOCheckedSetMacro(KernelSize, int);
vtkSSAOCheckedSetMacro(Method, int);
vtkSSAOCheckedSetMacro(HorizonSlices, int);
vtkSSAOCheckedSetMacro(HorizonSteps, int);
vtkSSAOCheckedSetMacro(Intensity, double);
vtkSSAOCheckedSetMacro(OutputMode, int);
vtkSSAOCheckedSetMacro(Denoiser, int);
vtkSSAOCheckedSetMacro(ThinOccluderCompensation, double);
vtkSSAOCheckedSetMacro(OccluderThickness, double);
vtkSSAOCheckedSetMacro(HorizonThickness, double);
vtkSSAOCheckedSetMacro(RefinementFrames, int);
vtkSSAOCheckedSetMacro(RefinementMethod, int);
vtkSSAOCheckedSetMacro(RefinementRaysPerFrame, int);

void vtkSSAORenderPass::SetQuality(int value)
{
  int checked;
  if (!CheckedValue<int>(
        this, "Quality", value, this->GetQualityMinValue(), this->GetQualityMaxValue(), checked))
  {
    return;
  }
  static const int levels[SSAO_QUALITY_LEVEL_COUNT][5] = SSAO_QUALITY_LEVELS;
  static_assert(SSAO_QUALITY_LEVEL_COUNT == Ultra + 1, "one row per quality level");
  const int* level = levels[checked];
  if (checked != this->Quality)
  {
    this->Quality = checked;
    this->Modified();
  }
  // (each marks the pass modified when its value changes)
  this->SetHorizonSlices(level[0]);
  this->SetHorizonSteps(level[1]);
  this->SetKernelSize(level[2]);
  this->SetHalfResolution(level[3] > 1);
  this->SetAdaptiveResolution(level[4] != 0);
}

void vtkSSAORenderPass::SetCompositeMode(int value)
{
  int checked;
  if (CheckedValue<int>(this, "CompositeMode", value, this->GetCompositeModeMinValue(),
        this->GetCompositeModeMaxValue(), checked) &&
    checked != this->CompositeMode)
  {
    this->CompositeMode = checked;
    // the mappers write one more (or one less) G-buffer target: their shaders change
    this->Internals->ShaderStageTime.Modified();
    this->Modified();
  }
}

void vtkSSAORenderPass::SetDepthPeeledThickness(bool peel)
{
  if (peel != this->DepthPeeledThickness)
  {
    this->DepthPeeledThickness = peel;
    // the mappers' G-buffer shaders gain (or lose) the peeling test
    this->Internals->ShaderStageTime.Modified();
    this->Modified();
  }
}

void vtkSSAORenderPass::SetAOColor(double r, double g, double b)
{
  const double rgb[3] = { r, g, b };
  double checked[3];
  for (int i = 0; i < 3; ++i)
  {
    if (!CheckedValue<double>(this, "AOColor", rgb[i], this->GetAOColorMinValue(),
          this->GetAOColorMaxValue(), checked[i]))
    {
      return;
    }
  }
  if (checked[0] != this->AOColor[0] || checked[1] != this->AOColor[1] ||
    checked[2] != this->AOColor[2])
  {
    std::copy(checked, checked + 3, this->AOColor);
    this->Modified();
  }
}

void vtkSSAORenderPass::ResetRefinement()
{
  this->Internals->RefinementKey.clear();
}

vtkMTimeType vtkSSAORenderPass::GetShaderStageMTime()
{
  return this->Internals->ShaderStageTime.GetMTime();
}

void vtkSSAORenderPass::SetRadius(double value)
{
  double checked;
  if (CheckedValue<double>(
        this, "Radius", value, this->GetRadiusMinValue(), this->GetRadiusMaxValue(), checked) &&
    (checked != this->Radius || this->AutomaticRadius))
  {
    this->Radius = checked;
    this->AutomaticRadius = false;
    this->Modified();
  }
}
