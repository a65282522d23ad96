#include "vtkSSAORenderPass.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkHardwareSelector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkVolume.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkOpaquePass.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "vtkSSAOBlurFS.h"
#include "vtkSSAOCommon.h"
#include "vtkSSAOCompositeFS.h"
#include "vtkSSAODenoise.h"
#include "vtkSSAODenoiseColumnFS.h"
#include "vtkSSAOGBufferFS.h"
#include "vtkSSAOGBufferViewZFS.h"
#include "vtkSSAOHorizonFS.h"
#include "vtkSSAOOcclusionFS.h"
#include "vtkSSAOOutput.h"
#include "vtkSSAOResolveFS.h"
#include "vtkSSAOViewSpace.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSSAORenderPass);

namespace
{
// Side of the square rotation-noise tile; the blur covers exactly one tile. A power of two:
// the shaders wrap pixel coordinates into the tile with a bit mask.
constexpr int NoiseSize = 4;

// Tangent-plane distance, as a fraction of R, at which the bilateral denoiser's weight
// reaches zero (vtkSSAODenoise.glsl).
constexpr double DenoiseTolerance = 0.1;

// Frame offsets of progressive refinement: the R2 sequence (M. Roberts, "The Unreasonable
// Effectiveness of Quasirandom Sequences", 2018), frame j at fract(j / g), fract(j / g^2),
// g the plastic number; and the golden-ratio sequence for one dimension.
constexpr double R2A1 = 0.7548776662466927;
constexpr double R2A2 = 0.5698402909980532;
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

// Rotation vectors of the 4x4 noise tile: 16 angles evenly spread over the circle, laid out
// in the order of the 4x4 Bayer matrix so that neighbouring pixels get distant angles.
std::vector<float> MakeNoise()
{
  static const int bayer[NoiseSize * NoiseSize] = { 0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7,
    13, 5 };
  std::vector<float> noise(2 * NoiseSize * NoiseSize);
  for (int i = 0; i < NoiseSize * NoiseSize; ++i)
  {
    const double angle = 2.0 * vtkMath::Pi() * (bayer[i] + 0.5) / (NoiseSize * NoiseSize);
    noise[2 * i + 0] = static_cast<float>(std::cos(angle));
    noise[2 * i + 1] = static_cast<float>(std::sin(angle));
  }
  return noise;
}

std::string Define(const char* name, int value)
{
  std::ostringstream os;
  os << "#define " << name << " " << value << "\n";
  return os.str();
}

// Fill the //VTK::SSAO:: tags of one of the pass's own shaders.
std::string PrepareShader(const char* source, const std::string& settings)
{
  std::string fs = source;
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Settings", settings);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Common", vtkSSAOCommon);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::ViewSpace", vtkSSAOViewSpace);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Output", vtkSSAOOutput);
  vtkShaderProgram::Substitute(fs, "//VTK::SSAO::Denoise", vtkSSAODenoise);
  return fs;
}

// True when `source` declares the identifier `name` as a vec4 (not merely a longer identifier
// that starts with it).
bool DeclaresVec4(const std::string& source, const std::string& name)
{
  const std::string decl = "vec4 " + name;
  for (size_t pos = source.find(decl); pos != std::string::npos;
       pos = source.find(decl, pos + 1))
  {
    const size_t end = pos + decl.size();
    if (end >= source.size() ||
      !(std::isalnum(static_cast<unsigned char>(source[end])) || source[end] == '_'))
    {
      return true;
    }
  }
  return false;
}

// Projection matrix (view to clip) of the renderer's camera for its tile, in GLM's layout.
glm::dmat4 ProjectionMatrix(vtkRenderer* ren)
{
  vtkMatrix4x4* proj =
    ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  glm::dmat4 m;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      m[j][i] = proj->GetElement(i, j); // VTK is row-major, GLM column-major
    }
  }
  return m;
}

vtkSmartPointer<vtkTextureObject> NewTexture(vtkOpenGLRenderWindow* renWin)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(renWin);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  return tex;
}

vtkSmartPointer<vtkTextureObject> NewColorTexture(vtkOpenGLRenderWindow* renWin,
  unsigned int internalFormat, unsigned int format, int components, int vtkType, int w, int h)
{
  auto tex = NewTexture(renWin);
  tex->SetInternalFormat(internalFormat);
  tex->SetFormat(format);
  tex->SetDataType(vtkType == VTK_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE);
  if (!tex->Allocate2D(w, h, components, vtkType))
  {
    return nullptr;
  }
  return tex;
}
}

//------------------------------------------------------------------------------
namespace
{
// Clears the G-buffer's normal and view-z targets to "no G-buffer data" and "infinitely far"
// (ssaoNoGBuffer, ssaoFarViewZ in vtkSSAOCommon.glsl), and the specular target (when there
// is one) to none, then leaves only the colour target active: clears and background quads of
// the delegate do not write the others, and a shader that does not write an active target
// leaves it undefined. The polydata mappers turn the targets on for their own draws
// (SetShaderParameters).
void ClearGBufferTargets(vtkOpenGLFramebufferObject* fbo, vtkOpenGLState* ostate)
{
  const int targets = fbo->GetNumberOfColorAttachments();
  int size[2];
  fbo->GetLastSize(size);
  vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
  ostate->vtkglScissor(0, 0, size[0], size[1]);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  fbo->ActivateDrawBuffers(targets);
  const float noGBuffer[4] = { 8.f, 8.f, 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 1, noGBuffer);
  const float farViewZ[4] = { -3.0e38f, 0.f, 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 2, farViewZ);
  if (targets > 3)
  {
    const float noSpecular[4] = { 0.f, 0.f, 0.f, 0.f };
    glClearBufferfv(GL_COLOR, 3, noSpecular);
  }
  fbo->ActivateDrawBuffers(1);
}

// ClearGBufferTargets as the first step of the delegate's camera pass: after the renderer's
// own clear, which reaches every active draw buffer of the framebuffer.
class vtkSSAOGBufferClearPass : public vtkRenderPass
{
public:
  static vtkSSAOGBufferClearPass* New();
  vtkTypeMacro(vtkSSAOGBufferClearPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer());
    auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
    if (fbo && renWin)
    {
      ClearGBufferTargets(fbo, renWin->GetState());
    }
  }

protected:
  vtkSSAOGBufferClearPass() = default;
  ~vtkSSAOGBufferClearPass() override = default;
};
vtkStandardNewMacro(vtkSSAOGBufferClearPass);

// Hardware selection through a render pass: the props are drawn by the selector, as
// vtkRenderer::UpdateGeometry does without passes (a vtkRenderStepsPass would draw them
// without announcing each prop to the selector, and the selection would come back empty).
class vtkSSAOSelectionPass : public vtkRenderPass
{
public:
  static vtkSSAOSelectionPass* New();
  vtkTypeMacro(vtkSSAOSelectionPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    vtkRenderer* ren = s->GetRenderer();
    this->NumberOfRenderedProps = ren->GetSelector()
      ? ren->GetSelector()->Render(ren, s->GetPropArray(), s->GetPropArrayCount())
      : 0;
  }

protected:
  vtkSSAOSelectionPass() = default;
  ~vtkSSAOSelectionPass() override = default;
};
vtkStandardNewMacro(vtkSSAOSelectionPass);
}

//------------------------------------------------------------------------------
namespace
{
// Releases the framebuffers' and textures' graphics resources and drops them.
void ReleaseObjects(vtkWindow* w,
  std::initializer_list<vtkSmartPointer<vtkOpenGLFramebufferObject>*> fbos,
  std::initializer_list<vtkSmartPointer<vtkTextureObject>*> textures)
{
  for (auto* fbo : fbos)
  {
    if (*fbo)
    {
      (*fbo)->ReleaseGraphicsResources(w);
      *fbo = nullptr;
    }
  }
  for (auto* tex : textures)
  {
    if (*tex)
    {
      (*tex)->ReleaseGraphicsResources(w);
      *tex = nullptr;
    }
  }
}

// A framebuffer drawing into `color` (and `depth` if not null); `complete` and `desc` tell
// whether GL accepts it. The caller's framebuffer bindings are kept.
vtkSmartPointer<vtkOpenGLFramebufferObject> NewFramebuffer(vtkOpenGLRenderWindow* renWin,
  vtkTextureObject* color, vtkTextureObject* depth, bool& complete, const char*& desc)
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  auto fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  fbo->SetContext(renWin);
  fbo->Bind();
  fbo->AddColorAttachment(0, color);
  if (depth)
  {
    fbo->AddDepthAttachment(depth);
  }
  fbo->ActivateDrawBuffers(1);
  complete = vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
  ostate->PopFramebufferBindings();
  return fbo;
}
}

//------------------------------------------------------------------------------
class vtkSSAORenderPass::vtkInternals
{
public:
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  int Width = 0;
  int Height = 0;
  int AOScale = 1; // G-buffer pixels per AO pixel along each axis (2: HalfResolution)
  int AOWidth() const { return (this->Width + this->AOScale - 1) / this->AOScale; }
  int AOHeight() const { return (this->Height + this->AOScale - 1) / this->AOScale; }

  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Normal;
  vtkSmartPointer<vtkTextureObject> ViewZ; // linear view-space z, R32F
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> AO;
  vtkSmartPointer<vtkTextureObject> AOHistory; // progressive refinement: previous mean AO
  vtkSmartPointer<vtkTextureObject> Specular;  // AmbientDiffuseOnly: specular light
  vtkSmartPointer<vtkTextureObject> BlurSums;  // (weighted sum, weight) of the horizontal blur
  vtkSmartPointer<vtkTextureObject> Noise;
  vtkSmartPointer<vtkTextureObject> AODenoised; // HalfResolution: denoised AO to upsample
  vtkSmartPointer<vtkTextureObject> BackZ;      // DepthPeeledThickness: second layer's view z
  vtkSmartPointer<vtkTextureObject> BackDepth;  // and its depth buffer
  vtkSmartPointer<vtkOpenGLFramebufferObject> GBufferFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ResolveFBO; // view z only
  vtkSmartPointer<vtkOpenGLFramebufferObject> AOFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> BlurFBO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ColumnFBO; // HalfResolution: AODenoised
  vtkSmartPointer<vtkOpenGLFramebufferObject> BackFBO;   // DepthPeeledThickness

  std::unique_ptr<vtkOpenGLQuadHelper> ResolveQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> OcclusionQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> BlurQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> ColumnQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> CompositeQuad;
  // compile-time settings the current programs were built with
  std::string OcclusionSettings;
  std::string BlurSettings;
  std::string ColumnSettings;
  std::string CompositeSettings;

  // progressive refinement: what the accumulated AO was computed for, and whether the AO
  // and blur targets still hold it
  std::vector<double> RefinementKey;
  std::vector<std::uintptr_t> RefinementProps;
  bool AOValid = false;
  // when the G-buffer layout the mappers write last changed (GetShaderStageMTime)
  vtkTimeStamp ShaderStageTime;

  std::vector<float> Kernel;
  int KernelFrame = 0; // refinement frame the kernel was generated for
  glm::dmat4 ProjectionD = glm::dmat4(1.0); // this frame's view -> clip (ProjectionMatrix)
  glm::mat4 Projection = glm::mat4(1.f);     // the same, for the shaders

  // true while the delegate fills the G-buffer, and while the opaque props fill the second
  // depth layer
  bool RenderingGBuffer = false;
  bool RenderingBackLayer = false;
  // this frame's coefficients of ssaoFragCoordToViewZ (vtkSSAOGBufferViewZFS.glsl)
  glm::vec4 FragCoordToViewZ = glm::vec4(0.f);

  // stages of a vtkRenderStepsPass delegate: before and after the composite
  vtkNew<vtkSSAOGBufferClearPass> ClearTargets;
  vtkNew<vtkCameraPass> SelectionCamera; // camera, then the selector's own prop rendering
  vtkNew<vtkSequencePass> OpaqueSequence;
  vtkNew<vtkSequencePass> AfterSequence;
  vtkNew<vtkOpaquePass> BackLayerOpaque; // the second depth layer's draw of the opaque props

  vtkInternals()
  {
    vtkNew<vtkSSAOSelectionPass> selection;
    this->SelectionCamera->SetDelegatePass(selection);
    vtkNew<vtkRenderPassCollection> opaque;
    this->OpaqueSequence->SetPasses(opaque);
    vtkNew<vtkRenderPassCollection> after;
    this->AfterSequence->SetPasses(after);
  }

  void Release(vtkWindow* w)
  {
    this->ResolveQuad.reset();
    this->OcclusionQuad.reset();
    this->BlurQuad.reset();
    this->ColumnQuad.reset();
    this->CompositeQuad.reset();
    this->OcclusionSettings.clear();
    this->BlurSettings.clear();
    this->ColumnSettings.clear();
    this->CompositeSettings.clear();
    this->RefinementKey.clear();
    this->AOValid = false;
    ReleaseObjects(w,
      { &this->GBufferFBO, &this->ResolveFBO, &this->AOFBO, &this->BlurFBO, &this->ColumnFBO,
        &this->BackFBO },
      { &this->Color, &this->Normal, &this->ViewZ, &this->Depth, &this->AO, &this->AOHistory,
        &this->Specular, &this->BlurSums, &this->Noise, &this->AODenoised, &this->BackZ,
        &this->BackDepth });
    this->Width = 0;
    this->Height = 0;
    this->AOScale = 1;
    this->Context = nullptr;
  }

  void ReleaseColumn(vtkWindow* w)
  {
    this->ColumnQuad.reset();
    this->ColumnSettings.clear();
    ReleaseObjects(w, { &this->ColumnFBO }, { &this->AODenoised });
  }

  void ReleaseBackLayer(vtkWindow* w)
  {
    ReleaseObjects(w, { &this->BackFBO }, { &this->BackZ, &this->BackDepth });
  }

  // Build (when its settings changed) or bind a full-screen program; false when unusable.
  bool ReadyQuad(vtkOpenGLRenderWindow* renWin, std::unique_ptr<vtkOpenGLQuadHelper>& quad,
    bool rebuild, const char* source, const std::string& settings, int& buildCount)
  {
    if (quad && rebuild)
    {
      quad.reset();
    }
    if (!quad)
    {
      const std::string fs = PrepareShader(source, settings);
      quad.reset(new vtkOpenGLQuadHelper(renWin,
        vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
      ++buildCount;
    }
    else
    {
      renWin->GetShaderCache()->ReadyShaderProgram(quad->Program);
    }
    return quad->Program && quad->Program->GetCompiled();
  }
};

//------------------------------------------------------------------------------
vtkSSAORenderPass::vtkSSAORenderPass()
  : Internals(new vtkInternals)
{
  vtkNew<vtkRenderStepsPass> steps;
  this->SetDelegatePass(steps);
}

//------------------------------------------------------------------------------
vtkSSAORenderPass::~vtkSSAORenderPass() = default;

//------------------------------------------------------------------------------
void vtkSSAORenderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutomaticRadius: " << (this->AutomaticRadius ? "On" : "Off") << "\n";
  os << indent << "RadiusFraction: " << this->RadiusFraction << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "EffectiveRadius: " << this->EffectiveRadius << "\n";
  os << indent << "Bias: " << this->Bias << "\n";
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
  os << indent << "CompositeMode: "
     << (this->CompositeMode == AmbientDiffuseOnly ? "AmbientDiffuseOnly" : "MultiplyColor")
     << "\n";
  os << indent << "AOColor: (" << this->AOColor[0] << ", " << this->AOColor[1] << ", "
     << this->AOColor[2] << ")\n";
  os << indent << "ThinOccluderCompensation: " << this->ThinOccluderCompensation << "\n";
  os << indent << "OccluderThickness: " << this->OccluderThickness << "\n";
  os << indent << "HorizonThickness: " << this->HorizonThickness << "\n";
  os << indent << "DepthPeeledThickness: " << (this->DepthPeeledThickness ? "On" : "Off") << "\n";
  os << indent << "ProgressiveRefinement: " << (this->ProgressiveRefinement ? "On" : "Off")
     << "\n";
  os << indent << "RefinementFrames: " << this->RefinementFrames << "\n";
  os << indent << "RefinementFrame: " << this->RefinementFrame << "\n";
  os << indent << "OutputMode: "
     << (this->OutputMode == AmbientOcclusion ? "AmbientOcclusion" : "Composite") << "\n";
  os << indent << "ShaderBuildCount: " << this->ShaderBuildCount << "\n";
  os << indent << "GraphicsResourceCreationCount: " << this->GraphicsResourceCreationCount
     << "\n";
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
    if (!CheckedValue<double>(
          this, "AOColor", rgb[i], this->GetAOColorMinValue(), this->GetAOColorMaxValue(), checked[i]))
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

//------------------------------------------------------------------------------
double vtkSSAORenderPass::ComputeRadius(vtkRenderer* ren)
{
  double bounds[6];
  ren->ComputeVisiblePropBounds(bounds);
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return this->Radius; // nothing visible: the value does not matter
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
bool vtkSSAORenderPass::UpdateGraphicsResources(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  vtkInternals& in = *this->Internals;
  if (in.Context && in.Context != renWin)
  {
    // the pass moved to another window: the old context's objects are of no use here
    in.Release(in.Context);
  }
  in.Context = renWin;

  const int maxSize = vtkTextureObject::GetMaximumTextureSize(renWin);
  if (maxSize > 0 && (w > maxSize || h > maxSize))
  {
    vtkErrorMacro(<< "Viewport " << w << "x" << h << " exceeds the maximum texture size "
                  << maxSize << "; rendering without ambient occlusion.");
    return false;
  }

  if (!in.Color)
  {
    in.Color = NewColorTexture(renWin, GL_RGBA8, GL_RGBA, 4, VTK_UNSIGNED_CHAR, w, h);
    in.Normal = NewColorTexture(renWin, GL_RG16F, GL_RG, 2, VTK_FLOAT, w, h);
    in.ViewZ = NewColorTexture(renWin, GL_R32F, GL_RED, 1, VTK_FLOAT, w, h);
    in.AO = NewColorTexture(renWin, this->AOFormat(), GL_RED, 1, VTK_FLOAT, w, h);
    in.BlurSums = NewColorTexture(renWin, GL_RGBA16F, GL_RGBA, 4, VTK_FLOAT, w, h);
    in.Depth = NewTexture(renWin);
    const bool depthOk = in.Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    const std::vector<float> noise = MakeNoise();
    in.Noise = NewTexture(renWin);
    const bool noiseOk = in.Noise->Create2DFromRaw(
      NoiseSize, NoiseSize, 2, VTK_FLOAT, const_cast<float*>(noise.data()));
    if (!in.Color || !in.Normal || !in.ViewZ || !in.AO || !in.BlurSums || !depthOk || !noiseOk)
    {
      vtkErrorMacro(<< "Could not allocate the G-buffer textures (" << w << "x" << h
                    << "); rendering without ambient occlusion.");
      in.Release(renWin);
      return false;
    }
    in.GBufferFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.GBufferFBO->SetContext(renWin);
    in.ResolveFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.ResolveFBO->SetContext(renWin);
    in.AOFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.AOFBO->SetContext(renWin);
    in.BlurFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.BlurFBO->SetContext(renWin);
    in.Width = 0;
    // 7 textures (colour, normal, view z, depth, AO, blur sums, noise), 4 framebuffers
    this->GraphicsResourceCreationCount += 7 + 4;
  }

  // the AO targets: the viewport's size, or half of it (rounded up) with HalfResolution
  const int scale = this->HalfResolution ? 2 : 1;
  const int aw = (w + scale - 1) / scale;
  const int ah = (h + scale - 1) / scale;
  if (in.Width != w || in.Height != h || in.AOScale != scale)
  {
    vtkOpenGLState* ostate = renWin->GetState();
    ostate->PushFramebufferBindings();
    const bool attach = in.Width == 0; // just created
    // Resize through the framebuffers: they resize their attachments and keep their own
    // size (read by the delegate's camera pass) in step.
    bool complete = true;
    const char* desc = nullptr;
    in.GBufferFBO->Bind();
    if (attach)
    {
      in.GBufferFBO->AddColorAttachment(0, in.Color);
      in.GBufferFBO->AddColorAttachment(1, in.Normal);
      in.GBufferFBO->AddColorAttachment(2, in.ViewZ);
      in.GBufferFBO->AddDepthAttachment(in.Depth);
    }
    in.GBufferFBO->Resize(w, h);
    in.GBufferFBO->ActivateDrawBuffers(3);
    complete = complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    in.ResolveFBO->Bind();
    if (attach)
    {
      in.ResolveFBO->AddColorAttachment(0, in.ViewZ);
    }
    in.ResolveFBO->Resize(w, h);
    in.ResolveFBO->ActivateDrawBuffers(1);
    complete = complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    in.AOFBO->Bind();
    if (attach)
    {
      in.AOFBO->AddColorAttachment(0, in.AO);
    }
    in.AOFBO->Resize(aw, ah);
    in.AOFBO->ActivateDrawBuffers(1);
    complete = complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    in.BlurFBO->Bind();
    if (attach)
    {
      in.BlurFBO->AddColorAttachment(0, in.BlurSums);
    }
    in.BlurFBO->Resize(aw, ah);
    in.BlurFBO->ActivateDrawBuffers(1);
    complete = complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    if (in.AOHistory)
    {
      in.AOHistory->Resize(aw, ah); // not attached: the AO target swaps with it
    }
    if (in.BackFBO)
    {
      in.BackFBO->Bind();
      in.BackFBO->Resize(w, h);
      complete =
        complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    }
    if (in.ColumnFBO)
    {
      in.ColumnFBO->Bind();
      in.ColumnFBO->Resize(aw, ah);
      in.ColumnFBO->ActivateDrawBuffers(1);
      complete =
        complete && vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, desc);
    }
    ostate->PopFramebufferBindings();
    if (!complete)
    {
      vtkErrorMacro(<< "Incomplete G-buffer framebuffer (" << (desc ? desc : "unknown")
                    << "); rendering without ambient occlusion.");
      in.Release(renWin);
      return false;
    }
    in.Width = w;
    in.Height = h;
    in.AOScale = scale;
    in.AOValid = false;
  }
  return this->UpdateOptionalTargets(renWin, aw, ah);
}

//------------------------------------------------------------------------------
// While refining, the AO target and the history, which swap every frame, hold 32-bit floats:
// a running mean A_k = A_{k-1} + (a_k - A_{k-1}) / k kept in 16-bit floats loses each update
// below half a unit in the last place (2^-12 near 1), so that it drifts by up to that much per
// frame with a conversion that rounds towards zero (llvmpipe's: the terrain's mean signed error
// at 8x128 went from +0.0129 after 1 frame to +0.0075 after 64, and stays at +0.0131 in 32
// bits) and stops moving once k is in the thousands with any rounding. A single frame's
// factor needs no more than 16 bits.
unsigned int vtkSSAORenderPass::AOFormat() const
{
  return this->ProgressiveRefinement ? GL_R32F : GL_R16F;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::UpdateOptionalTargets(vtkOpenGLRenderWindow* renWin, int aw, int ah)
{
  vtkInternals& in = *this->Internals;
  const int w = in.Width;
  const int h = in.Height;
  // the specular light, for CompositeMode AmbientDiffuseOnly: G-buffer target 3
  const bool needSpecular = this->CompositeMode == AmbientDiffuseOnly;
  if (needSpecular != (in.Specular != nullptr))
  {
    vtkOpenGLState* ostate = renWin->GetState();
    ostate->PushFramebufferBindings();
    in.GBufferFBO->Bind();
    if (needSpecular)
    {
      in.Specular = NewColorTexture(renWin, GL_RGBA8, GL_RGBA, 4, VTK_UNSIGNED_CHAR, w, h);
      if (in.Specular)
      {
        in.GBufferFBO->AddColorAttachment(3, in.Specular);
        ++this->GraphicsResourceCreationCount;
      }
    }
    else
    {
      in.GBufferFBO->RemoveColorAttachment(3);
      in.Specular->ReleaseGraphicsResources(renWin);
      in.Specular = nullptr;
    }
    in.GBufferFBO->ActivateDrawBuffers(1);
    ostate->PopFramebufferBindings();
    if (needSpecular && !in.Specular)
    {
      vtkErrorMacro(<< "Could not allocate the specular target (" << w << "x" << h
                    << "); rendering without ambient occlusion.");
      return false;
    }
  }
  // progressive refinement: the previous frames' mean AO, and both in 32 bits (AOFormat)
  const bool refining = this->ProgressiveRefinement;
  if (in.AO->GetInternalFormat(VTK_FLOAT, 1, false) != this->AOFormat())
  {
    // refinement switched on or off since the targets were made: the raw AO target in the
    // other format (if it cannot be made, the old one stays: it works in either case)
    vtkSmartPointer<vtkTextureObject> ao =
      NewColorTexture(renWin, this->AOFormat(), GL_RED, 1, VTK_FLOAT, aw, ah);
    if (ao)
    {
      vtkOpenGLState* ostate = renWin->GetState();
      ostate->PushFramebufferBindings();
      in.AOFBO->Bind();
      in.AOFBO->AddColorAttachment(0, ao);
      ostate->PopFramebufferBindings();
      in.AO->ReleaseGraphicsResources(renWin);
      in.AO = ao;
      in.AOValid = false;
      ++this->GraphicsResourceCreationCount;
    }
  }
  if (refining && !in.AOHistory)
  {
    in.AOHistory = NewColorTexture(renWin, GL_R32F, GL_RED, 1, VTK_FLOAT, aw, ah);
    if (!in.AOHistory || in.AO->GetInternalFormat(VTK_FLOAT, 1, false) != GL_R32F)
    {
      vtkWarningMacro(<< "Could not allocate the refinement targets; refining is off.");
      if (in.AOHistory)
      {
        in.AOHistory->ReleaseGraphicsResources(renWin);
        in.AOHistory = nullptr;
      }
    }
    else
    {
      ++this->GraphicsResourceCreationCount;
    }
  }
  else if (!refining && in.AOHistory)
  {
    in.AOHistory->ReleaseGraphicsResources(renWin);
    in.AOHistory = nullptr;
  }
  // the denoised AO at half resolution, which the composite upsamples
  if (this->HalfResolution && !in.ColumnFBO)
  {
    in.AODenoised = NewColorTexture(renWin, GL_R16F, GL_RED, 1, VTK_FLOAT, aw, ah);
    if (in.AODenoised)
    {
      bool complete = false;
      const char* desc = nullptr;
      in.ColumnFBO = NewFramebuffer(renWin, in.AODenoised, nullptr, complete, desc);
      this->GraphicsResourceCreationCount += 2;
      if (!complete)
      {
        vtkErrorMacro(<< "Incomplete half-resolution AO framebuffer ("
                      << (desc ? desc : "unknown") << "); rendering without ambient occlusion.");
        in.ReleaseColumn(renWin);
        return false;
      }
    }
    else
    {
      vtkErrorMacro(<< "Could not allocate the half-resolution AO target (" << aw << "x" << ah
                    << "); rendering without ambient occlusion.");
      return false;
    }
  }
  else if (!this->HalfResolution && in.ColumnFBO)
  {
    in.ReleaseColumn(renWin);
  }
  // the second depth layer (DepthPeeledThickness); without it the slabs keep their constant
  // depth, so a failure only warns
  if (this->NeedsBackLayer() && !in.BackFBO)
  {
    in.BackZ = NewColorTexture(renWin, GL_R32F, GL_RED, 1, VTK_FLOAT, w, h);
    in.BackDepth = NewTexture(renWin);
    bool complete = in.BackZ && in.BackDepth->AllocateDepth(w, h, vtkTextureObject::Float32);
    const char* desc = nullptr;
    if (complete)
    {
      in.BackFBO = NewFramebuffer(renWin, in.BackZ, in.BackDepth, complete, desc);
      this->GraphicsResourceCreationCount += 3;
    }
    if (!complete)
    {
      vtkWarningMacro(<< "Could not allocate the second depth layer (" << w << "x" << h << ", "
                      << (desc ? desc : "no texture")
                      << "); the solid slabs keep their constant depth.");
      in.ReleaseBackLayer(renWin);
    }
  }
  else if (!this->NeedsBackLayer() && in.BackFBO)
  {
    in.ReleaseBackLayer(renWin);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::NeedsBackLayer() const
{
  return this->DepthPeeledThickness && this->Method == Horizon;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::UpdateRefinement(const vtkRenderState* s, int w, int h)
{
  vtkInternals& in = *this->Internals;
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
  const glm::dmat4& proj = in.ProjectionD;
  key.insert(key.end(), glm::value_ptr(proj), glm::value_ptr(proj) + 16);
  key.insert(key.end(),
    { static_cast<double>(w), static_cast<double>(h), this->EffectiveRadius, this->Bias,
      static_cast<double>(this->Method), static_cast<double>(this->KernelSize),
      static_cast<double>(this->HorizonSlices), static_cast<double>(this->HorizonSteps),
      this->ThinOccluderCompensation, this->OccluderThickness, this->HorizonThickness,
      static_cast<double>(in.BackFBO != nullptr), static_cast<double>(in.AOScale) });
  std::vector<std::uintptr_t> props;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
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
  if (this->RefinementFrame >= this->RefinementFrames)
  {
    return false; // converged: the AO target holds the mean of RefinementFrames frames
  }
  ++this->RefinementFrame;
  return true;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;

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
    // what an empty renderer shows, rather than whatever the framebuffer held
    if (renWin->GetErase() && ren->GetErase())
    {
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

  if (!this->UpdateGraphicsResources(renWin, w, h))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->EffectiveRadius = this->ComputeRadius(ren);
  this->Internals->ProjectionD = ProjectionMatrix(ren);
  this->Internals->Projection = glm::mat4(this->Internals->ProjectionD);
  // false when progressive refinement has converged on this view: the AO target holds it
  const bool computeOcclusion = this->UpdateRefinement(s, w, h);

  vtkOpenGLState* ostate = renWin->GetState();
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);

    this->RenderGBuffer(s, w, h);

    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    if (this->NeedsViewZResolve(s))
    {
      this->RenderViewZResolve(renWin, ren, w, h);
    }
    // (without slabs, HorizonThickness 0, the AO shader reads nothing of it)
    if (computeOcclusion && this->Internals->BackFBO && this->HorizonThickness > 0.0)
    {
      this->RenderBackLayer(s, w, h);
    }
    if (computeOcclusion)
    {
      this->RenderOcclusion(renWin, w, h);
    }
    if (this->Blur)
    {
      this->RenderBlur(renWin, w, h);
      if (this->Internals->AOScale > 1)
      {
        this->RenderDenoiseColumn(renWin, w, h);
      }
    }

    ostate->vtkglViewport(x, y, w, h);
    ostate->vtkglScissor(x, y, w, h);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    this->RenderComposite(renWin, ren);
  }
  {
    vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
    vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
    vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
    ostate->vtkglViewport(x, y, w, h);
    ostate->vtkglScissor(x, y, w, h);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    this->RenderAfterComposite(s);
  }

  vtkOpenGLCheckErrorMacro("failed after Render");
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderGBuffer(const vtkRenderState* s, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLState* ostate = in.Context->GetState();

  ostate->PushFramebufferBindings();
  in.GBufferFBO->Bind();
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  // normal and view-z targets to their markers (again inside a camera pass, after its clear)
  ClearGBufferTargets(in.GBufferFBO, ostate);

  // view z from window coordinates for unlit mappers (vtkSSAOGBufferViewZFS.glsl)
  {
    const glm::dmat4& proj = in.ProjectionD; // proj[column][row]
    const double p22 = proj[2][2];
    const double p23 = proj[3][2];
    const double p32 = proj[2][3];
    const double p33 = proj[3][3];
    if (p32 != 0.0)
    {
      in.FragCoordToViewZ =
        glm::vec4(0.f, 0.f, static_cast<float>(1.0 / p32), static_cast<float>(-p33 / p32));
    }
    else
    {
      in.FragCoordToViewZ =
        glm::vec4(static_cast<float>(2.0 / p22), static_cast<float>(-(1.0 + p23) / p22), 0.f, 0.f);
    }
  }

  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  vtkCameraPass* cameraPass = steps ? steps->GetCameraPass() : nullptr;
  vtkRenderWindow* window = ren->GetRenderWindow();
  if (!cameraPass || !window->GetErase() || !ren->GetErase())
  {
    // The delegate will not clear (a renderer that does not erase, a delegate without a
    // camera pass): start from a defined G-buffer, background colour and far depth.
    const double* bg = ren->GetBackground();
    ostate->vtkglClearColor(static_cast<float>(bg[0]), static_cast<float>(bg[1]),
      static_cast<float>(bg[2]), static_cast<float>(ren->GetBackgroundAlpha()));
    ostate->vtkglClearDepth(1.0);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  vtkRenderState gbufferState(ren);
  gbufferState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  gbufferState.SetFrameBuffer(in.GBufferFBO);

  this->PreRender(&gbufferState);
  in.RenderingGBuffer = true;
  // the peeling test's sampler needs a texture on a unit even where it is off
  const bool peelSampler = this->DepthPeeledThickness && in.Noise;
  if (peelSampler)
  {
    in.Noise->Activate();
  }
  if (cameraPass)
  {
    // Only the lights and the opaque geometry go into the G-buffer.
    vtkRenderPassCollection* passes = in.OpaqueSequence->GetPasses();
    passes->RemoveAllItems();
    passes->AddItem(in.ClearTargets);
    if (steps->GetLightsPass())
    {
      passes->AddItem(steps->GetLightsPass());
    }
    if (steps->GetOpaquePass())
    {
      passes->AddItem(steps->GetOpaquePass());
    }
    vtkSmartPointer<vtkRenderPass> savedDelegate = cameraPass->GetDelegatePass();
    cameraPass->SetDelegatePass(in.OpaqueSequence);
    cameraPass->Render(&gbufferState);
    cameraPass->SetDelegatePass(savedDelegate);
    this->NumberOfRenderedProps += cameraPass->GetNumberOfRenderedProps();
  }
  else
  {
    this->DelegatePass->Render(&gbufferState);
    this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  }
  in.RenderingGBuffer = false;
  if (peelSampler)
  {
    in.Noise->Deactivate();
  }
  this->PostRender(&gbufferState);
  // blending of draw buffers 1 and 2 back in line with the state VTK tracks for GL_BLEND
  if (ostate->GetEnumState(GL_BLEND))
  {
    glEnablei(GL_BLEND, 1);
    glEnablei(GL_BLEND, 2);
    if (in.Specular)
    {
      glEnablei(GL_BLEND, 3);
    }
  }

  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
// DepthPeeledThickness: the opaque props drawn again, with the same mapper shaders, into the
// second depth layer, where ssaoWriteGBuffer discards every fragment that is not behind the
// G-buffer's view z (vtkSSAOGBufferFS.glsl): the depth test keeps the nearest of the rest.
// The camera and lights are still those the delegate set up for the G-buffer.
void vtkSSAORenderPass::RenderBackLayer(const vtkRenderState* s, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = in.Context->GetState();
  ostate->PushFramebufferBindings();
  in.BackFBO->Bind();
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
  // nothing behind: a view z in front of the eye, which the AO shader reads as no depth
  const float nothingBehind[4] = { 3.0e38f, 0.f, 0.f, 0.f };
  glClearBufferfv(GL_COLOR, 0, nothingBehind);

  vtkRenderState backState(s->GetRenderer());
  backState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  backState.SetFrameBuffer(in.BackFBO);
  in.ViewZ->Activate();
  this->PreRender(&backState);
  in.RenderingBackLayer = true;
  in.BackLayerOpaque->Render(&backState);
  in.RenderingBackLayer = false;
  this->PostRender(&backState);
  in.ViewZ->Deactivate();
  // blending of draw buffer 2 back in line with the state VTK tracks for GL_BLEND
  if (ostate->GetEnumState(GL_BLEND))
  {
    glEnablei(GL_BLEND, 2);
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::NeedsViewZResolve(const vtkRenderState* s)
{
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps || !steps->GetCameraPass())
  {
    return true; // the whole delegate went into the G-buffer: anything may have
  }
  // Opaque props the G-buffer pass drew whose mapper is no polydata mapper wrote depth but
  // no view z. Volumes and 2D props are drawn after the composite.
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (!prop->GetVisibility() || vtkVolume::SafeDownCast(prop) ||
      vtkActor2D::SafeDownCast(prop))
    {
      continue;
    }
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if ((!actor || !vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper())) &&
      prop->HasOpaqueGeometry())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderViewZResolve(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.ReadyQuad(renWin, in.ResolveQuad, false, vtkSSAOResolveFS, "", this->ShaderBuildCount))
  {
    vtkErrorMacro(<< "Could not build the view-z resolve shader; props not drawn by polydata "
                     "mappers neither cast nor receive occlusion.");
    return;
  }
  const glm::dmat4 invProjD = glm::inverse(in.ProjectionD);
  // View z as a ratio of two affine functions of pixel coordinates (x, y) and depth d:
  // ndc = (2x/w - 1, 2y/h - 1, 2d - 1, 1), so row . ndc = (2 r0/w) x + (2 r1/h) y + 2 r2 d +
  // (r3 - r0 - r1 - r2), for the z and w rows r of the inverse projection (double precision).
  auto depthCoefficients = [&](int row) {
    const double r0 = invProjD[0][row];
    const double r1 = invProjD[1][row];
    const double r2 = invProjD[2][row];
    const double r3 = invProjD[3][row];
    return glm::vec4(static_cast<float>(2.0 * r0 / w), static_cast<float>(2.0 * r1 / h),
      static_cast<float>(2.0 * r2), static_cast<float>(r3 - r0 - r1 - r2));
  };
  const glm::vec4 viewZNumerator = depthCoefficients(2);
  const glm::vec4 viewZDenominator = depthCoefficients(3);

  ostate->PushFramebufferBindings();
  in.ResolveFBO->Bind();
  in.ResolveFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  vtkShaderProgram* program = in.ResolveQuad->Program;
  in.Depth->Activate();
  in.Normal->Activate();
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  const int size[2] = { w, h };
  program->SetUniform2i("size", size);
  program->SetUniform4f("viewZNumerator", glm::value_ptr(viewZNumerator));
  program->SetUniform4f("viewZDenominator", glm::value_ptr(viewZDenominator));
  in.ResolveQuad->Render();
  in.Normal->Deactivate();
  in.Depth->Deactivate();
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderOcclusion(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();

  // compile-time settings of the chosen estimator; the program is rebuilt when they change
  const bool horizon = this->Method == Horizon || this->Method == VisibilityBitmask;
  const std::string settings = Define("SSAO_NOISE_SIZE", NoiseSize) +
    Define("SSAO_SCALE", in.AOScale) +
    (horizon ? Define("SSAO_SLICES", this->HorizonSlices) + Define("SSAO_STEPS", this->HorizonSteps)
             : Define("SSAO_KERNEL_SIZE", this->KernelSize)) +
    (this->Method == VisibilityBitmask ? Define("SSAO_BITMASK", 1) : std::string()) +
    (horizon && in.BackFBO ? Define("SSAO_BACK_LAYER", 1) : std::string());
  const bool rebuild = in.OcclusionSettings != settings;
  const bool ready = in.ReadyQuad(renWin, in.OcclusionQuad, rebuild,
    horizon ? vtkSSAOHorizonFS : vtkSSAOOcclusionFS, settings, this->ShaderBuildCount);
  in.OcclusionSettings = settings;
  // progressive refinement: frame j = k - 1 of the still view, its mean with the previous ones
  const int frame = this->ProgressiveRefinement ? this->RefinementFrame - 1 : 0;
  const bool accumulate = frame > 0 && in.AOHistory;
  if (!horizon &&
    (rebuild || in.Kernel.size() != 3 * static_cast<size_t>(this->KernelSize) ||
      in.KernelFrame != frame))
  {
    in.Kernel = MakeKernel(this->KernelSize, frame);
    in.KernelFrame = frame;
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
  ostate->vtkglViewport(0, 0, in.AOWidth(), in.AOHeight());
  ostate->vtkglScissor(0, 0, in.AOWidth(), in.AOHeight());

  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the occlusion shader; rendering without occlusion.");
    ostate->vtkglClearColor(1.f, 1.f, 1.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->PopFramebufferBindings();
    in.AOValid = false;
    return;
  }

  vtkShaderProgram* program = in.OcclusionQuad->Program;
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
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("viewZTex", in.ViewZ->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  program->SetUniformi("noiseTex", in.Noise->GetTextureUnit());
  // (without history the sampler points at the noise texture, which it never reads)
  program->SetUniformi("historyTex",
    accumulate ? in.AOHistory->GetTextureUnit() : in.Noise->GetTextureUnit());
  program->SetUniformf(
    "historyWeight", accumulate ? static_cast<float>(1.0 - 1.0 / this->RefinementFrame) : 0.f);
  program->SetUniformf("bias", static_cast<float>(this->Bias * this->EffectiveRadius));
  if (!horizon)
  {
    program->SetUniform3fv("kernel", this->KernelSize, in.Kernel.data());
    // this frame's extra rotation: a fraction of the tile's angular step, golden-ratio spaced
    const double angle = 2.0 * vtkMath::Pi() / (NoiseSize * NoiseSize) * Fract(frame * GoldenA);
    const float rotation[2] = { static_cast<float>(std::cos(angle)),
      static_cast<float>(std::sin(angle)) };
    program->SetUniform2f("frameRotation", rotation);
  }
  else
  {
    program->SetUniformf("maxScreenRadius", static_cast<float>(std::max(w, h)));
    if (this->Method == VisibilityBitmask)
    {
      program->SetUniformf(
        "thickness", static_cast<float>(this->OccluderThickness * this->EffectiveRadius));
    }
    else
    {
      program->SetUniformf(
        "thickness", static_cast<float>(this->HorizonThickness * this->EffectiveRadius));
      program->SetUniformf(
        "thinOccluderCompensation", static_cast<float>(this->ThinOccluderCompensation));
    }
    const float jitter[2] = { static_cast<float>(Fract(frame * R2A1)),
      static_cast<float>(Fract(frame * R2A2)) };
    program->SetUniform2f("frameJitter", jitter);
  }
  program->SetUniformMatrix4x4("projMatrix", glm::value_ptr(in.Projection));
  const int size[2] = { w, h };
  program->SetUniform2i("size", size);
  program->SetUniformf("radius", static_cast<float>(this->EffectiveRadius));

  in.OcclusionQuad->Render();

  if (horizon && in.BackFBO)
  {
    in.BackZ->Deactivate();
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
void vtkSSAORenderPass::RenderBlur(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();

  const std::string settings = Define("SSAO_NOISE_SIZE", NoiseSize) +
    Define("SSAO_DENOISER", this->Denoiser) + Define("SSAO_SCALE", in.AOScale);
  const bool ready = in.ReadyQuad(renWin, in.BlurQuad, in.BlurSettings != settings,
    vtkSSAOBlurFS, settings, this->ShaderBuildCount);
  in.BlurSettings = settings;
  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the blur shader; the occlusion is not blurred.");
    return;
  }

  ostate->PushFramebufferBindings();
  in.BlurFBO->Bind();
  in.BlurFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, in.AOWidth(), in.AOHeight());
  ostate->vtkglScissor(0, 0, in.AOWidth(), in.AOHeight());

  vtkShaderProgram* program = in.BlurQuad->Program;
  in.AO->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  program->SetUniformi("aoTex", in.AO->GetTextureUnit());
  this->SetDenoiseUniforms(program, w, h);
  in.BlurQuad->Render();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.AO->Deactivate();

  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::RenderDenoiseColumn(vtkOpenGLRenderWindow* renWin, int w, int h)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  if (!in.BlurQuad || !in.BlurQuad->Program->GetCompiled() || !in.ColumnFBO)
  {
    return false; // no row sums to combine (RenderBlur reported why)
  }
  const std::string settings = Define("SSAO_NOISE_SIZE", NoiseSize) +
    Define("SSAO_DENOISER", this->Denoiser) + Define("SSAO_SCALE", in.AOScale);
  const bool ready = in.ReadyQuad(renWin, in.ColumnQuad, in.ColumnSettings != settings,
    vtkSSAODenoiseColumnFS, settings, this->ShaderBuildCount);
  in.ColumnSettings = settings;
  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the denoiser's column shader; the occlusion is not "
                     "blurred.");
    return false;
  }

  ostate->PushFramebufferBindings();
  in.ColumnFBO->Bind();
  in.ColumnFBO->ActivateDrawBuffers(1);
  ostate->vtkglViewport(0, 0, in.AOWidth(), in.AOHeight());
  ostate->vtkglScissor(0, 0, in.AOWidth(), in.AOHeight());
  vtkShaderProgram* program = in.ColumnQuad->Program;
  in.AO->Activate();
  in.BlurSums->Activate();
  in.ViewZ->Activate();
  in.Normal->Activate();
  program->SetUniformi("aoTex", in.AO->GetTextureUnit());
  program->SetUniformi("blurTex", in.BlurSums->GetTextureUnit());
  this->SetDenoiseUniforms(program, w, h);
  in.ColumnQuad->Render();
  in.Normal->Deactivate();
  in.ViewZ->Deactivate();
  in.BlurSums->Deactivate();
  in.AO->Deactivate();
  ostate->PopFramebufferBindings();
  return true;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::SetDenoiseUniforms(vtkShaderProgram* program, int w, int h)
{
  vtkInternals& in = *this->Internals;
  program->SetUniformi("viewZTex", in.ViewZ->GetTextureUnit());
  program->SetUniformi("normalTex", in.Normal->GetTextureUnit());
  program->SetUniformMatrix4x4("projMatrix", glm::value_ptr(in.Projection));
  const int size[2] = { w, h };
  program->SetUniform2i("size", size);
  program->SetUniformf(
    "denoiseInvTolerance", static_cast<float>(1.0 / (DenoiseTolerance * this->EffectiveRadius)));
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderComposite(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();

  const bool specular = this->CompositeMode == AmbientDiffuseOnly && in.Specular;
  const std::string settings = Define("SSAO_OUTPUT_MODE", this->OutputMode) +
    Define("SSAO_COMPOSITE_MODE", specular ? 1 : 0) + Define("SSAO_NOISE_SIZE", NoiseSize) +
    Define("SSAO_DENOISER", this->Denoiser) + Define("SSAO_SCALE", in.AOScale);
  const bool ready = in.ReadyQuad(renWin, in.CompositeQuad, in.CompositeSettings != settings,
    vtkSSAOCompositeFS, settings, this->ShaderBuildCount);
  in.CompositeSettings = settings;

  // a renderer that does not erase, or a transparent layer, keeps what lies under its
  // background pixels
  const bool keepBackground =
    !(renWin->GetErase() && ren->GetErase()) || ren->Transparent() != 0;

  if (!ready)
  {
    vtkErrorMacro(<< "Could not build the composite shader; showing the scene without "
                     "ambient occlusion.");
    // copy colour and depth of the G-buffer as they are
    ostate->PushReadFramebufferBinding();
    in.GBufferFBO->Bind(GL_READ_FRAMEBUFFER);
    std::array<int, 4> vp;
    ostate->vtkglGetIntegerv(GL_VIEWPORT, vp.data());
    glBlitFramebuffer(0, 0, in.Width, in.Height, vp[0], vp[1], vp[0] + vp[2], vp[1] + vp[3],
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    ostate->PopReadFramebufferBinding();
    return;
  }

  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);

  vtkShaderProgram* program = in.CompositeQuad->Program;
  // the blur's second half runs here, unless the first half could not run; at half
  // resolution it ran in its own pass, and the composite upsamples its result
  const bool blur = this->Blur && in.BlurQuad && in.BlurQuad->Program->GetCompiled();
  const bool denoised = blur && in.AOScale > 1 && in.ColumnQuad &&
    in.ColumnQuad->Program->GetCompiled();
  vtkTextureObject* ao = denoised ? in.AODenoised.GetPointer() : in.AO.GetPointer();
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
  program->SetUniformi("colorTex", in.Color->GetTextureUnit());
  program->SetUniformi("aoTex", ao->GetTextureUnit());
  program->SetUniformi("blurTex", in.BlurSums->GetTextureUnit());
  program->SetUniformi("depthTex", in.Depth->GetTextureUnit());
  program->SetUniformi("blur", blur ? 1 : 0);
  program->SetUniformi("keepBackground", keepBackground ? 1 : 0);
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  const float aoColor[3] = { static_cast<float>(this->AOColor[0]),
    static_cast<float>(this->AOColor[1]), static_cast<float>(this->AOColor[2]) };
  program->SetUniform3f("aoColor", aoColor);
  this->SetDenoiseUniforms(program, in.Width, in.Height);
  in.CompositeQuad->Render();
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

//------------------------------------------------------------------------------
void vtkSSAORenderPass::RenderAfterComposite(const vtkRenderState* s)
{
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps || !steps->GetCameraPass())
  {
    return; // the whole delegate went into the G-buffer
  }
  vtkInternals& in = *this->Internals;
  vtkRenderPassCollection* passes = in.AfterSequence->GetPasses();
  passes->RemoveAllItems();
  for (vtkRenderPass* pass :
    { steps->GetTranslucentPass(), steps->GetVolumetricPass(), steps->GetOverlayPass() })
  {
    if (pass)
    {
      passes->AddItem(pass);
    }
  }
  in.AfterSequence->Render(s);
  this->NumberOfRenderedProps += in.AfterSequence->GetNumberOfRenderedProps();
  if (steps->GetPostProcessPass())
  {
    steps->GetPostProcessPass()->Render(s);
    this->NumberOfRenderedProps += steps->GetPostProcessPass()->GetNumberOfRenderedProps();
  }
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::PreReplaceShaderValues(std::string&, std::string&,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    // mark the place after lighting, where the normal is final; filled in Post
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl",
      "//VTK::Light::Impl\n  //VTK::SSAO::GBuffer::Impl\n", false);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::PostReplaceShaderValues(std::string&, std::string&,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper) ||
    fragmentShader.find("//VTK::SSAO::GBuffer::Impl") == std::string::npos)
  {
    return true;
  }
  std::string gbuffer = vtkSSAOGBufferFS;
  vtkShaderProgram::Substitute(gbuffer, "//VTK::SSAO::Common", vtkSSAOCommon);
  if (this->DepthPeeledThickness)
  {
    gbuffer = "#define SSAO_PEEL\n" + gbuffer;
  }
  // View z: the view-space position where the shader has one (impostors update it to the
  // true surface point before lighting), else from the window coordinates.
  const bool hasPosition = DeclaresVec4(fragmentShader, "vertexVC");
  if (!hasPosition)
  {
    gbuffer += vtkSSAOGBufferViewZFS;
  }
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Output::Dec", "//VTK::Output::Dec\n" + gbuffer, false);
  // mappers without normals (e.g. unlit lines and points) get theirs from depth
  const bool hasNormal = fragmentShader.find("normalVCVSOutput") != std::string::npos;
  std::string write = "ssaoWriteGBuffer(";
  write += hasNormal ? "normalVCVSOutput, " : "vec3(0.0), ";
  write += hasPosition ? "vertexVC.z);" : "ssaoFragmentViewZ());";
  if (this->CompositeMode == AmbientDiffuseOnly)
  {
    // VTK's Phong lighting sums ambient, diffuse and specular light; other lighting has no
    // separate specular term (all of it is then attenuated)
    const bool phong = fragmentShader.find("ambientColor + diffuse + specular") != std::string::npos;
    write += phong ? "\n  ssaoWriteSpecular(specular);" : "\n  ssaoWriteSpecular(vec3(0.0));";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::SSAO::GBuffer::Impl", write, false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkSSAORenderPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  vtkInternals& in = *this->Internals;
  const bool polyData = vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr;
  if (in.RenderingBackLayer)
  {
    // only the view z (output 2) into the second layer's one target; other mappers, which
    // write no view z, draw nothing there
    const GLenum buffers[3] = { GL_NONE, GL_NONE, GL_COLOR_ATTACHMENT0 };
    glDrawBuffers(polyData ? 3 : 1, buffers);
    if (polyData)
    {
      glDisablei(GL_BLEND, 2);
    }
  }
  if (polyData && program && program->IsUniformUsed("ssaoPeel"))
  {
    // the peeling test reads the G-buffer's view z in the second layer's draw; in the
    // G-buffer's own it is off, its sampler on the noise tile (never read, and not a target)
    program->SetUniformi("ssaoPeel", in.RenderingBackLayer ? 1 : 0);
    vtkTextureObject* front = in.RenderingBackLayer ? in.ViewZ : in.Noise;
    program->SetUniformi("ssaoFrontViewZ", front ? front->GetTextureUnit() : 0);
  }
  if ((in.RenderingGBuffer || in.RenderingBackLayer) && polyData && program &&
    program->IsUniformUsed("ssaoFragCoordToViewZ"))
  {
    program->SetUniform4f("ssaoFragCoordToViewZ", glm::value_ptr(in.FragCoordToViewZ));
  }
  if (in.RenderingGBuffer && in.GBufferFBO)
  {
    // polydata mappers write the normal and view-z targets; other mappers only colour
    const bool specular = this->CompositeMode == AmbientDiffuseOnly && in.Specular;
    in.GBufferFBO->ActivateDrawBuffers(polyData ? (specular ? 4 : 3) : 1);
    if (polyData)
    {
      // Normals and z are written, never blended: with VTK's usual blending on, the targets
      // would be mixed with what lies under them (dst * (1 - alpha) is NaN when that is not a
      // number, e.g. where a background quad left a target undefined).
      glDisablei(GL_BLEND, 1);
      glDisablei(GL_BLEND, 2);
      if (specular)
      {
        glDisablei(GL_BLEND, 3);
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSSAORenderPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  this->Internals->Release(w);
}
