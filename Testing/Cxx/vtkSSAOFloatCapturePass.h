// SPDX-License-Identifier: BSD-3-Clause
// Test helper: renders its delegate into an RGBA32F framebuffer and reads it back, so tests
// can assert on exact output values (NaN, Inf and values outside [0, 1] included).
#ifndef vtkSSAOFloatCapturePass_h
#define vtkSSAOFloatCapturePass_h

#include "vtkRenderPass.h"
#include "vtkSSAOCompat.h"   // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSmartPointer.h" // for members

#include <vector> // for pixels

VTK_ABI_NAMESPACE_BEGIN
class vtkOpenGLFramebufferObject;
class vtkTextureObject;
VTK_ABI_NAMESPACE_END

class vtkSSAOFloatCapturePass : public vtkRenderPass
{
public:
  static vtkSSAOFloatCapturePass* New();
  vtkTypeMacro(vtkSSAOFloatCapturePass, vtkRenderPass);

  void SetDelegatePass(vtkRenderPass* pass) { this->DelegatePass = pass; }
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  /// RGBA floats, rows bottom to top, of the last render.
  const std::vector<float>& GetPixels() const { return this->Pixels; }

protected:
  vtkSSAOFloatCapturePass();
  ~vtkSSAOFloatCapturePass() override;

private:
  vtkSSAOFloatCapturePass(const vtkSSAOFloatCapturePass&) = delete;
  void operator=(const vtkSSAOFloatCapturePass&) = delete;

  vtkSmartPointer<vtkRenderPass> DelegatePass;
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  int Width = 0;
  int Height = 0;
  std::vector<float> Pixels;
};

#endif
