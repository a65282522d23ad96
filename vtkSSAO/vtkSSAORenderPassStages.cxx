// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassStages.cxx: the full-screen stages of vtkSSAORenderPass, in pipeline
// order: the occlusion estimators (hemisphere kernel, horizon search, visibility bitmask)
// with their deterministic sample patterns, the two halves of the denoiser, and the composite
// into the renderer's framebuffer.
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkMath.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include VTKSSAO_GL_HEADER

#include "vtkSSAOCommonLib.h"
#include "vtkSSAOCompositeFS.h"
#include "vtkSSAODenoiseColumnFS.h"
#include "vtkSSAODenoiseLib.h"
#include "vtkSSAODenoiseRowFS.h"
#include "vtkSSAOHemisphereFS.h"
#include "vtkSSAOHorizonFS.h"
#include "vtkSSAOOutputLib.h"
#include "vtkSSAOSharedConstantsGLSL.h"
#include "vtkSSAOTraceLib.h"
#include "vtkSSAOUpsampleFS.h"
#include "vtkSSAOViewSpaceLib.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

namespace
{
// Frame offsets of progressive refinement: the R2 sequence (SSAO_R2_A1, SSAO_R2_A2), and the
// golden-ratio sequence for one dimension.
constexpr double GoldenA = 0.6180339887498949;

double Fract(double x)
{
  return x - std::floor(x);
}

// Radical inverse of i in the given base: the i-th point of a van der Corput sequence.
double RadicalInverse(unsigned int i, unsigned int base)
{
  double inv = 1.0 / base;
  double f = inv;
  double r = 0.0;
  while (i > 0)
  {
    r += f * (i % base);
    i /= base;
    f *= inv;
  }
  return r;
}

// Hemisphere kernel in tangent space (+z along the normal). Directions are cosine-distributed
// (Malley's method on the Halton (2,3) points); lengths follow the accelerating interpolation
// 0.1 + 0.9 s^2 of the reference design, so that more samples lie close to the shaded point.
// Refinement frame j takes the next n points of the sequence and shifts the length strata.
std::vector<float> MakeKernel(int n, int frame)
{
  std::vector<float> kernel(3 * static_cast<size_t>(n));
  const double shift = frame == 0 ? 0.5 : Fract(0.5 + frame * GoldenA);
  for (int i = 0; i < n; ++i)
  {
    const auto index = static_cast<unsigned int>(i + 1 + static_cast<long long>(frame) * n);
    const double u = RadicalInverse(index, 2);
    const double v = RadicalInverse(index, 3);
    const double r = std::sqrt(u);
    const double phi = 2.0 * vtkMath::Pi() * v;
    const double s = (i + shift) / n;
    const double scale = 0.1 + 0.9 * s * s;
    kernel[3 * i + 0] = static_cast<float>(scale * r * std::cos(phi));
    kernel[3 * i + 1] = static_cast<float>(scale * r * std::sin(phi));
    kernel[3 * i + 2] = static_cast<float>(scale * std::sqrt(1.0 - u));
  }
  return kernel;
}

std::string Define(const char* name, int value)
{
  std::ostringstream os;
  os << "#define " << name << " " << value << "\n";
  return os.str();
}
}

//------------------------------------------------------------------------------
void vtkSSAODrawInto(vtkOpenGLState* ostate, vtkOpenGLFramebufferObject* fbo, int w, int h)
{
  ostate->PushFramebufferBindings();
  fbo->Bind();
  fbo->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
}

//------------------------------------------------------------------------------
// Rotation vectors of the noise tile: SSAO_NOISE_SIZE^2 angles evenly spread over the circle,
// laid out in the order of the 4x4 Bayer matrix so that neighbouring pixels get distant angles.
std::vector<float> vtkSSAORotationNoise()
{
  static_assert(SSAO_NOISE_SIZE == 4, "the Bayer matrix below is 4x4");
  static const int bayer[SSAO_NOISE_SIZE * SSAO_NOISE_SIZE] = { 0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1,
    9, 15, 7, 13, 5 };
  std::vector<float> noise(2 * SSAO_NOISE_SIZE * SSAO_NOISE_SIZE);
  for (int i = 0; i < SSAO_NOISE_SIZE * SSAO_NOISE_SIZE; ++i)
  {
    const double angle =
      2.0 * vtkMath::Pi() * (bayer[i] + 0.5) / (SSAO_NOISE_SIZE * SSAO_NOISE_SIZE);
    noise[2 * i + 0] = static_cast<float>(std::cos(angle));
    noise[2 * i + 1] = static_cast<float>(std::sin(angle));
  }
  return noise;
}

//------------------------------------------------------------------------------
std::string vtkSSAOPrepareShader(const char* source, const std::string& settings)
{
  std::string fs = source;
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Settings", settings);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Common", vtkSSAOCommonLib);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::SharedConstants", vtkSSAOSharedConstantsGLSL);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::ViewSpace", vtkSSAOViewSpaceLib);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Output", vtkSSAOOutputLib);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Denoise", vtkSSAODenoiseLib);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Trace", vtkSSAOTraceLib);
  return fs;
}

//------------------------------------------------------------------------------
// The programs of the full-screen stages: a few per stage, most recently used first.
void vtkSSAORenderPass::vtkInternals::Stage::Release(vtkWindow* w)
{
  for (Program& program : this->Programs)
  {
    if (program.Quad->Program)
    {
      // the shader cache keeps the program object; its GL program (the compiled code) goes
      program.Quad->Program->ReleaseGraphicsResources(w);
    }
    program.Quad->ReleaseGraphicsResources(w);
  }
  this->Programs.clear();
  this->Quad = nullptr;
  this->Settings.clear();
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::vtkInternals::ReadyStage(vtkOpenGLRenderWindow* renWin, Stage& stage,
  const char* source, const std::string& settings, int& buildCount)
{
  auto found = std::find_if(stage.Programs.begin(), stage.Programs.end(),
    [&](const Stage::Program& program) { return program.Settings == settings; });
  if (found == stage.Programs.end())
  {
    // make room first: releasing a program unbinds the shader cache's current one, and the
    // new program is bound by its construction
    while (stage.Programs.size() >= MaxProgramsPerStage)
    {
      Stage::Program& oldest = stage.Programs.back();
      if (oldest.Quad->Program)
      {
        oldest.Quad->Program->ReleaseGraphicsResources(renWin);
      }
      oldest.Quad->ReleaseGraphicsResources(renWin);
      stage.Programs.pop_back();
    }
    const std::string fs = vtkSSAOPrepareShader(source, settings);
    Stage::Program program;
    program.Settings = settings;
    program.Quad.reset(new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
    ++buildCount;
    stage.Programs.push_front(std::move(program));
  }
  else
  {
    stage.Programs.splice(stage.Programs.begin(), stage.Programs, found);
    if (stage.Programs.front().Quad->Program)
    {
      renWin->GetShaderCache()->ReadyShaderProgram(stage.Programs.front().Quad->Program);
    }
  }
  stage.Quad = stage.Programs.front().Quad.get();
  stage.Settings = settings;
  return stage.Ready();
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderOcclusion(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  const vtkSSAOFrame& frame = in.Frame;
  vtkOpenGLState* ostate = renWin->GetState();

  // compile-time settings of the chosen estimator; the program is rebuilt when they change
  // (a few programs per stage are kept, so a switch back builds nothing)
  const bool horizon = this->Method == Horizon || this->Method == VisibilityBitmask;
  const bool backLayer = horizon && in.BackFBO;
  // BackFaceDepth: the solids' slabs end at their measured hidden side
  const bool backFaces = this->Method == Horizon && in.BackFaces;
  // the horizon method's code for solids, only as far as the G-buffer draw found them
  const bool solids = this->Method == Horizon && this->HorizonThickness > 0.0 && in.DrewSolid;
  const std::string settings = Define("SSAO_SCALE", frame.AOScale) +
    (horizon ? Define("SSAO_SLICES", this->HorizonSlices) + Define("SSAO_STEPS", this->HorizonSteps)
             : Define("SSAO_KERNEL_SIZE", this->KernelSize)) +
    (this->Method == VisibilityBitmask ? Define("SSAO_BITMASK", 1) : std::string()) +
    (backLayer ? Define("SSAO_BACK_LAYER", 1) : std::string()) +
    (backFaces && solids && in.DrewDeepSolid ? Define("SSAO_BACK_FACES", 1) : std::string()) +
    (solids ? Define("SSAO_SOLIDS", 1) : std::string()) +
    (solids && (backLayer || in.DrewDeepSolid) ? Define("SSAO_SLABS", 1) : std::string()) +
    (solids && !backLayer && in.DrewThinSolid ? Define("SSAO_THIN_SOLIDS", 1) : std::string());
  const bool rebuild = in.Occlusion.Settings != settings;
  const bool ready = in.ReadyStage(renWin, in.Occlusion,
    horizon ? vtkSSAOHorizonFS : vtkSSAOHemisphereFS, settings, this->ShaderBuildCount);
  const int index = frame.RefinementIndex;
  const bool accumulate = frame.Accumulate;
  if (!horizon &&
    (rebuild || in.Kernel.size() != 3 * static_cast<size_t>(this->KernelSize) ||
      in.KernelFrame != index))
  {
    in.Kernel = MakeKernel(this->KernelSize, index);
    in.KernelFrame = index;
  }

  ostate->PushFramebufferBindings();
  in.AOFBO->Bind();
  if (accumulate)
  {
    // the last mean becomes the history, the other target receives the new mean
    std::swap(in.AO, in.AOHistory);
    in.AOFBO->AddColorAttachment(0, in.AO);
  }
  in.AOFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, frame.AOWidth, frame.AOHeight);
  ostate->vtkglScissor(0, 0, frame.AOWidth, frame.AOHeight);

  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the occlusion shader; rendering without occlusion.");
    ostate->vtkglClearColor(1.f, 1.f, 1.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->PopFramebufferBindings();
    in.AOValid = false;
    return;
  }

  vtkShaderProgram* program = in.Occlusion.Quad->Program;
  in.Depth->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  in.Noise->Activate();
  if (accumulate)
  {
    in.AOHistory->Activate();
  }
  if (horizon && in.BackFBO)
  {
    in.BackZ->Activate();
    program->SetUniformi("backZTex", in.BackZ->GetTextureUnit());
  }
  const bool backFacesRead = program->IsUniformUsed("backFacesTex");
  if (backFacesRead)
  {
    in.BackFaces->Activate();
    program->SetUniformi("backFacesTex", in.BackFaces->GetTextureUnit());
  }
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("viewZTex", in.ViewZ->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  program->SetUniformi("noiseTex", in.Noise->GetTextureUnit());
  // (without history the sampler points at the noise texture, which it never reads)
  program->SetUniformi(
    "historyTex", accumulate ? in.AOHistory->GetTextureUnit() : in.Noise->GetTextureUnit());
  program->SetUniformf(
    "historyWeight", accumulate ? static_cast<float>(1.0 - 1.0 / this->RefinementFrame) : 0.f);
  // (lengths in the shaders' unit, vtkSSAOFrame::Unit)
  const double radius = frame.Radius / frame.Unit;
  program->SetUniformf("bias", static_cast<float>(this->Bias * radius));
  if (!horizon)
  {
    program->SetUniform3fv("kernel", this->KernelSize, in.Kernel.data());
    // this frame's extra rotation: a fraction of the tile's angular step, golden-ratio spaced
    const double angle =
      2.0 * vtkMath::Pi() / (SSAO_NOISE_SIZE * SSAO_NOISE_SIZE) * Fract(index * GoldenA);
    const float rotation[2] = { static_cast<float>(std::cos(angle)),
      static_cast<float>(std::sin(angle)) };
    program->SetUniform2f("frameRotation", rotation);
  }
  else
  {
    program->SetUniformf(
      "maxScreenRadius", static_cast<float>(std::max(frame.Width, frame.Height)));
    if (this->Method == VisibilityBitmask)
    {
      program->SetUniformf("thickness", static_cast<float>(this->OccluderThickness * radius));
    }
    else
    {
      program->SetUniformf("thickness", static_cast<float>(this->HorizonThickness * radius));
      program->SetUniformf(
        "thinOccluderCompensation", static_cast<float>(this->ThinOccluderCompensation));
    }
    const float jitter[2] = { static_cast<float>(Fract(index * SSAO_R2_A1)),
      static_cast<float>(Fract(index * SSAO_R2_A2)) };
    program->SetUniform2f("frameJitter", jitter);
  }
  program->SetUniformMatrix4x4("projMatrix", glm::value_ptr(in.Frame.Projection));
  const int size[2] = { frame.Width, frame.Height };
  program->SetUniform2i("size", size);
  program->SetUniformf("radius", static_cast<float>(radius));

  in.Occlusion.Quad->Render();

  if (horizon && in.BackFBO)
  {
    in.BackZ->Deactivate();
  }
  if (backFacesRead)
  {
    in.BackFaces->Deactivate();
  }
  if (accumulate)
  {
    in.AOHistory->Deactivate();
  }
  in.Noise->Deactivate();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.Depth->Deactivate();
  ostate->PopFramebufferBindings();
  in.AOValid = true;
}

//------------------------------------------------------------------------------
// Compile-time settings of the denoiser's halves and of the composite, which finishes it.
std::string vtkSSAORenderPass::DenoiserSettings() const
{
  return Define("SSAO_DENOISER", this->Denoiser) +
    Define("SSAO_SCALE", this->Internals->Frame.AOScale);
}

//------------------------------------------------------------------------------
// The denoiser's horizontal half: weighted sums of row segments. False when it did not run.
bool vtkSSAORenderPass::RenderDenoiseRows(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.ReadyStage(renWin, in.DenoiseRows, vtkSSAODenoiseRowFS, this->DenoiserSettings(),
        this->ShaderBuildCount))
  {
    vtkErrorMacro(<< "Could not build the blur shader; the occlusion is not blurred.");
    return false;
  }

  vtkSSAODrawInto(ostate, in.BlurFBO, in.Frame.AOWidth, in.Frame.AOHeight);

  vtkShaderProgram* program = in.DenoiseRows.Quad->Program;
  in.AO->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  program->SetUniformi("aoTex", in.AO->GetTextureUnit());
  this->SetDenoiseUniforms(program);
  in.DenoiseRows.Quad->Render();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.AO->Deactivate();

  ostate->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
// The denoiser's vertical half as a pass of its own (HalfResolution). False when it did not
// run.
bool vtkSSAORenderPass::RenderDenoiseColumn(vtkOpenGLRenderWindow* renWin)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.ColumnFBO)
  {
    return false;
  }
  if (!in.ReadyStage(renWin, in.DenoiseColumn, vtkSSAODenoiseColumnFS, this->DenoiserSettings(),
        this->ShaderBuildCount))
  {
    vtkErrorMacro(<< "Could not build the denoiser's column shader; the occlusion is not "
                     "blurred.");
    return false;
  }

  vtkSSAODrawInto(ostate, in.ColumnFBO, in.Frame.AOWidth, in.Frame.AOHeight);
  vtkShaderProgram* program = in.DenoiseColumn.Quad->Program;
  in.AO->Activate();
  in.BlurSums->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  program->SetUniformi("aoTex", in.AO->GetTextureUnit());
  program->SetUniformi("blurTex", in.BlurSums->GetTextureUnit());
  this->SetDenoiseUniforms(program);
  in.DenoiseColumn.Quad->Render();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.BlurSums->Deactivate();
  in.AO->Deactivate();
  ostate->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
// HalfResolution: the factors of the 2x2 G-buffer pixels of every AO pixel, upsampled from the
// denoised AO (or the raw one when the denoiser did not run). False when it did not run.
bool vtkSSAORenderPass::RenderUpsample(vtkOpenGLRenderWindow* renWin, bool columnDenoised)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.UpsampleFBO)
  {
    return false;
  }
  if (!in.ReadyStage(
        renWin, in.Upsample, vtkSSAOUpsampleFS, this->DenoiserSettings(), this->ShaderBuildCount))
  {
    vtkErrorMacro(<< "Could not build the upsampling shader; the occlusion is shown at half "
                     "resolution without it.");
    return false;
  }

  // on the half-resolution grid, 2x2 pixels per invocation, at either scale
  vtkSSAODrawInto(ostate, in.UpsampleFBO, (in.Frame.Width + 1) / 2, (in.Frame.Height + 1) / 2);
  vtkShaderProgram* program = in.Upsample.Quad->Program;
  vtkTextureObject* ao = columnDenoised ? in.AODenoised.GetPointer() : in.AO.GetPointer();
  ao->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  program->SetUniformi("aoTex", ao->GetTextureUnit());
  this->SetDenoiseUniforms(program);
  in.Upsample.Quad->Render();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  ao->Deactivate();
  ostate->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::SetDenoiseUniforms(vtkShaderProgram* program)
{
  vtkInternals& in = *this->Internals;
  program->SetUniformi("viewZTex", in.ViewZ->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  program->SetUniformMatrix4x4("projMatrix", glm::value_ptr(in.Frame.Projection));
  const int size[2] = { in.Frame.Width, in.Frame.Height };
  program->SetUniform2i("size", size);
  program->SetUniformf("denoiseInvTolerance",
    static_cast<float>(in.Frame.Unit / (SSAO_DENOISE_TOLERANCE * in.Frame.Radius)));
}

//------------------------------------------------------------------------------
// rowsDenoised: the denoiser's horizontal half ran (the composite finishes it at full
// resolution); columnDenoised: at half resolution, its vertical half ran too; upsampled: at
// half resolution, the upsampling ran.
void vtkSSAORenderPass::RenderComposite(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren,
  bool rowsDenoised, bool columnDenoised, bool upsampled)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();

  const bool specular = this->CompositeMode == AmbientDiffuseOnly && in.Specular;
  // ray-traced refinement: the traced mean where the tracer holds the pixel
  const bool traced = in.Frame.TracedFrames > 0 && in.TraceSums;
  const std::string settings = Define("SSAO_OUTPUT_MODE", this->OutputMode) +
    Define("SSAO_COMPOSITE_MODE", specular ? 1 : 0) + this->DenoiserSettings() +
    (traced ? Define("SSAO_TRACED", 1) : std::string());
  const bool ready =
    in.ReadyStage(renWin, in.Composite, vtkSSAOCompositeFS, settings, this->ShaderBuildCount);

  // a renderer that does not erase, or a transparent layer, keeps what lies under its
  // background pixels (keepBackground of vtkSSAOCompositeFS.glsl)
  const bool keepBackground = !(renWin->GetErase() && ren->GetErase()) || ren->Transparent() != 0;

  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the composite shader; showing the scene without "
                     "ambient occlusion.");
    // copy colour and depth of the G-buffer as they are
    ostate->PushReadFramebufferBinding();
    in.GBufferFBO->Bind(GL_READ_FRAMEBUFFER);
    std::array<int, 4> vp;
    ostate->vtkglGetIntegerv(GL_VIEWPORT, vp.data());
    glBlitFramebuffer(0, 0, in.Frame.Width, in.Frame.Height, vp[0], vp[1], vp[0] + vp[2],
      vp[1] + vp[3], GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    ostate->PopReadFramebufferBinding();
    return;
  }

  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);

  vtkShaderProgram* program = in.Composite.Quad->Program;
  // the denoiser's vertical half runs here, unless the first half could not run; at half
  // resolution it ran in its own pass, and the upsampling pass's result is composited
  vtkTextureObject* ao = upsampled
    ? in.AOUpsampled.GetPointer()
    : (columnDenoised ? in.AODenoised.GetPointer() : in.AO.GetPointer());
  in.Color->Activate();
  ao->Activate();
  in.BlurSums->Activate();
  in.Depth->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  if (specular)
  {
    in.Specular->Activate();
    program->SetUniformi("specularTex", in.Specular->GetTextureUnit());
  }
  if (traced)
  {
    in.TraceOrigin->Activate();
    in.TraceSums->Activate();
    program->SetUniformi("originTex", in.TraceOrigin->GetTextureUnit());
    program->SetUniformi("tracedTex", in.TraceSums->GetTextureUnit());
    program->SetUniformf("tracedFrames", static_cast<float>(in.Frame.TracedFrames));
  }
  program->SetUniformi("colorTex", in.Color->GetTextureUnit());
  program->SetUniformi("aoTex", ao->GetTextureUnit());
  program->SetUniformi("blurTex", in.BlurSums->GetTextureUnit());
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("blur", rowsDenoised ? 1 : 0);
  program->SetUniformi("upsampled", upsampled ? 1 : 0);
  program->SetUniformi("keepBackground", keepBackground ? 1 : 0);
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  const float aoColor[3] = { static_cast<float>(this->AOColor[0]),
    static_cast<float>(this->AOColor[1]), static_cast<float>(this->AOColor[2]) };
  program->SetUniform3f("aoColor", aoColor);
  this->SetDenoiseUniforms(program);
  in.Composite.Quad->Render();
  if (traced)
  {
    in.TraceSums->Deactivate();
    in.TraceOrigin->Deactivate();
  }
  if (specular)
  {
    in.Specular->Deactivate();
  }
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.Depth->Deactivate();
  in.BlurSums->Deactivate();
  ao->Deactivate();
  in.Color->Deactivate();
}
