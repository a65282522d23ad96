// SPDX-License-Identifier: BSD-3-Clause
// Fixtures of the denoiser tests (TestSSAORenderPassDenoise, TestSSAORenderPassHalfResolution),
// in the vtkSSAOTestUtilities library: the estimator's noise-free AO, one frame per denoiser,
// the silhouette band and the errors in it and inside, and the 2x2 gyroid layout of their
// image tests.
#ifndef vtkSSAODenoiseFixtures_h
#define vtkSSAODenoiseFixtures_h

#include "vtkSSAOTestUtilities.h"

#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSmartPointer.h"

#include <array>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
class vtkRenderWindow;
class vtkRenderer;
VTK_ABI_NAMESPACE_END
class vtkSSAOTestingRenderPass;

namespace SSAOTest
{
/// The estimator's own noise-free AO for `ssao`'s settings: the mean of 64 still frames of
/// progressive refinement without denoiser (each frame has new rotations), read back as floats.
/// Restores the pass's Blur, ProgressiveRefinement and RefinementFrames.
FloatImage RenderNoiseFreeAO(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao);

/// One frame each without denoiser, with the box filter and with the bilateral filter (read
/// back as floats); leaves `ssao` with Blur on and the bilateral filter.
struct DenoiserImages
{
  FloatImage Raw;
  FloatImage Box;
  FloatImage Bilateral;
};
DenoiserImages RenderDenoisers(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkSSAOTestingRenderPass* ssao);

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

/// The 2x2 layout of the denoiser image tests: four renderers of the gyroid scene on the
/// magenta background, perspective on top (0 left, 1 right), parallel projection below (2, 3).
using GyroidTiles = std::array<vtkSmartPointer<vtkRenderer>, 4>;
GyroidTiles MakeGyroidTiles();

/// Sets passes[i] (switched to AO-only output) on tiles[i], places the tiles in the quarters of
/// `window`, resized to 600x400, and renders it.
void ShowTiles(vtkRenderWindow* window, const GyroidTiles& tiles,
  const std::array<vtkSSAOTestingRenderPass*, 4>& passes);
}

#endif
