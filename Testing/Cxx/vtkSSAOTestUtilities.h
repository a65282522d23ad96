// Helpers shared by the vtkSSAO tests: image comparison against baselines (VTK's and a strict
// one) and read-back of the exact floating-point output of a render pass.
#ifndef vtkSSAOTestUtilities_h
#define vtkSSAOTestUtilities_h

#include "vtkSmartPointer.h"

#include <array>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

class vtkRenderWindow;
class vtkRenderer;
class vtkRenderPass;
class vtkSSAORenderPass;

namespace SSAOTest
{
/// Strict comparison limits: a pixel "differs" when any channel is off by more than
/// LevelTolerance (of 255); the test fails when more than MaxDifferingFraction of the pixels
/// differ. llvmpipe is bit-for-bit deterministic, so the default allows for nothing but the
/// last-bit rounding of a different CPU's LLVM code generation: 2 levels on 0.1 % of pixels.
struct StrictLimits
{
  int LevelTolerance = 2;
  double MaxDifferingFraction = 0.001;
};

/// Compares the window with the test's baseline (-V argument): first with VTK's
/// vtkRegressionTestImage comparison, then strictly (see StrictLimits), since VTK 9.1's
/// comparison forgives a uniform 50 % darkening. Returns EXIT_SUCCESS or EXIT_FAILURE.
int CompareWithBaseline(
  int argc, char* argv[], vtkRenderWindow* window, const StrictLimits& limits = StrictLimits());

/// Renders `renderer` with `pass` in a new window of the given size and compares it with the
/// test's baseline (CompareWithBaseline). Returns EXIT_SUCCESS or EXIT_FAILURE.
int RenderAndCompare(int argc, char* argv[], vtkRenderer* renderer, vtkRenderPass* pass,
  int width = 400, int height = 300);

/// Renders `left` in the left half and `right` in the right half of `window` (width x
/// height), each with its pass, and compares with the test's baseline (CompareWithBaseline):
/// the image of tests that show a perspective and a parallel view side by side.
int CompareSideBySide(int argc, char* argv[], vtkRenderWindow* window, vtkRenderer* left,
  vtkRenderPass* leftPass, vtkRenderer* right, vtkRenderPass* rightPass, int width = 600,
  int height = 300);

/// Output of one frame read back as floats (RGBA, rows bottom to top).
struct FloatImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> RGBA;
  const float* At(int x, int y) const { return &this->RGBA[4 * (static_cast<size_t>(y) * this->Width + x)]; }
};

/// Renders `window` once with `pass` on `renderer`, the pass's output going into an RGBA32F
/// framebuffer that is read back exactly (no 8-bit quantisation, NaN and Inf preserved).
/// Restores the renderer's previous pass; `pass` keeps its graphics resources.
FloatImage RenderFloat(vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* pass);

/// True for the magenta background (1, 0, 1) the AO-only tests use: never a gray level, so
/// it tells background from AO pixels exactly.
inline bool IsMagentaBackground(const float* rgba)
{
  return rgba[0] == 1.f && rgba[1] == 0.f && rgba[2] == 1.f;
}

/// The window's current colour buffer as a FloatImage (8-bit values / 255, alpha 1). With
/// scale > 1 the window is rendered again in scale x scale tiles (vtkWindowToImageFilter) into
/// an image that much larger.
FloatImage GrabWindow(vtkRenderWindow* window, int scale = 1);

/// Checks that every pixel of `image` is finite and each channel within [0, 1]; prints the
/// first offender. Returns true when all are.
bool AllFiniteInUnitRange(const FloatImage& image);

/// One assertion of a numeric test: prints "ok" or "FAILED" and what it checks (flushed, so
/// that it shows even if a later case aborts), and counts the failures for Finish().
void Check(bool condition, const std::string& what);

/// Prints the number of failed Check()s; returns `result` when there was none, else
/// EXIT_FAILURE.
int Finish(int result = EXIT_SUCCESS);

/// The estimator's own noise-free AO for `ssao`'s settings: the mean of 64 still frames of
/// progressive refinement without denoiser (each frame has new rotations), read back as floats.
/// Restores the pass's Blur, ProgressiveRefinement and RefinementFrames.
FloatImage RenderNoiseFreeAO(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAORenderPass* ssao);

/// One frame each without denoiser, with the box filter and with the bilateral filter (read
/// back as floats); leaves `ssao` with Blur on and the bilateral filter.
struct DenoiserImages
{
  FloatImage Raw;
  FloatImage Box;
  FloatImage Bilateral;
};
DenoiserImages RenderDenoisers(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAORenderPass* ssao);

/// Foreground pixels of the window's last frame within 3 pixels of a depth discontinuity (a
/// 4-neighbour whose view depth differs by more than 5 %, or background), from its depth
/// buffer: where a filter or an upsampling can mix in the AO of the other side.
std::vector<bool> SilhouetteBand(vtkRenderWindow* window, vtkRenderer* renderer);

/// RMSE of the first channel of `image` against `limit` in the band and outside it, over the
/// pixels that are not magenta background in either.
struct BandErrors
{
  double Band = 0.0;
  double Interior = 0.0;
};
BandErrors MeasureBandErrors(
  const FloatImage& image, const FloatImage& limit, const std::vector<bool>& band);

/// The 2x2 layout of the AO-only image tests: four renderers of the gyroid scene on the
/// magenta background, perspective on top (0 left, 1 right), parallel projection below (2, 3).
using GyroidTiles = std::array<vtkSmartPointer<vtkRenderer>, 4>;
GyroidTiles MakeGyroidTiles();

/// Sets passes[i] (switched to AO-only output) on tiles[i], places the tiles in the quarters of
/// `window`, resized to 600x400, and renders it.
void ShowTiles(vtkRenderWindow* window, const GyroidTiles& tiles,
  const std::array<vtkSSAORenderPass*, 4>& passes);

/// Display (pixel) coordinates of a world point for `renderer`'s current camera.
void WorldToPixel(vtkRenderer* renderer, const double world[3], double pixel[2]);
}

#endif
