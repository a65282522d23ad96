// SPDX-License-Identifier: BSD-3-Clause
// The shared test helpers declared in vtkSSAOTestUtilities.h: baseline comparison, float
// read-back through vtkSSAOFloatCapturePass, window grabs, numeric assertions.
#include "vtkSSAOTestUtilities.h"

#include "vtkSSAOFloatCapturePass.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"
#include VTKSSAO_GL_HEADER
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
// Strict comparison of `actual` with one baseline PNG; prints the statistics.
bool StrictlyEqual(const std::string& baseline, vtkImageData* actual)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* expected = reader->GetOutput();
  int de[3];
  int da[3];
  expected->GetDimensions(de);
  actual->GetDimensions(da);
  if (de[0] != da[0] || de[1] != da[1])
  {
    std::printf("Strict comparison with %s: size %dx%d differs from the baseline's %dx%d.\n",
      baseline.c_str(), da[0], da[1], de[0], de[1]);
    return false;
  }
  const int ce = expected->GetNumberOfScalarComponents();
  const int ca = actual->GetNumberOfScalarComponents();
  auto* pe = static_cast<unsigned char*>(expected->GetScalarPointer());
  auto* pa = static_cast<unsigned char*>(actual->GetScalarPointer());
  const long n = static_cast<long>(de[0]) * de[1];
  long differing = 0;
  int maxDiff = 0;
  double sumDiff = 0.0;
  for (long i = 0; i < n; ++i)
  {
    int pixelMax = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int d = std::abs(static_cast<int>(pe[i * ce + c]) - static_cast<int>(pa[i * ca + c]));
      pixelMax = d > pixelMax ? d : pixelMax;
      sumDiff += d;
    }
    maxDiff = pixelMax > maxDiff ? pixelMax : maxDiff;
    if (pixelMax > SSAOTest::StrictLevelTolerance)
    {
      ++differing;
    }
  }
  const double fraction = static_cast<double>(differing) / n;
  std::printf("Strict comparison with %s: %ld of %ld pixels (%.4f %%) differ by more than %d "
              "levels (allowed %.4f %%); largest difference %d, mean %.4f levels.\n",
    baseline.c_str(), differing, n, 100.0 * fraction, SSAOTest::StrictLevelTolerance,
    100.0 * SSAOTest::StrictMaxDifferingFraction, maxDiff, sumDiff / (3.0 * n));
  return fraction <= SSAOTest::StrictMaxDifferingFraction;
}
}

namespace SSAOTest
{
int CompareWithBaseline(int argc, char* argv[], vtkRenderWindow* window)
{
  const int vtkResult = vtkRegressionTester::Test(argc, argv, window, 0.15);
  if (vtkResult == vtkTesting::DO_INTERACTOR)
  {
    return EXIT_SUCCESS;
  }
  if (vtkResult != vtkTesting::PASSED)
  {
    std::printf("VTK's regression image comparison failed.\n");
    return EXIT_FAILURE;
  }

  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  const char* valid = testing->GetValidImageFileName();
  if (!valid || !vtksys::SystemTools::FileExists(valid))
  {
    std::printf("Strict comparison: no baseline image.\n");
    return EXIT_FAILURE;
  }
  // Alternate baselines Name_1.png, Name_2.png, ... as VTK keeps them (e.g. for another Mesa
  // version): the test passes when one of them matches strictly.
  std::vector<std::string> baselines = { valid };
  const std::string stem = std::string(valid).substr(0, std::string(valid).size() - 4);
  for (int i = 1; i < 10; ++i)
  {
    const std::string alternate = stem + "_" + std::to_string(i) + ".png";
    if (vtksys::SystemTools::FileExists(alternate))
    {
      baselines.push_back(alternate);
    }
  }

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* actual = grab->GetOutput();
  for (const std::string& baseline : baselines)
  {
    if (StrictlyEqual(baseline, actual))
    {
      return EXIT_SUCCESS;
    }
  }
  // VTK writes the image only when its own comparison fails: the one the strict comparison
  // rejected goes beside it, to be inspected (TESTING.md)
  const std::string written = std::string(testing->GetTempDirectory()) + "/" +
    vtksys::SystemTools::GetFilenameWithoutLastExtension(valid) + "-strict.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(written.c_str());
  writer->SetInputData(actual);
  writer->Write();
  std::printf("Strict comparison FAILED against all %zu baseline(s); the image: %s\n",
    baselines.size(), written.c_str());
  return EXIT_FAILURE;
}

int RenderAndCompare(
  int argc, char* argv[], vtkRenderer* renderer, vtkRenderPass* pass, int width, int height)
{
  renderer->SetPass(pass);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  return CompareWithBaseline(argc, argv, window);
}

int CompareSideBySide(int argc, char* argv[], vtkRenderWindow* window, vtkRenderer* left,
  vtkRenderPass* leftPass, vtkRenderer* right, vtkRenderPass* rightPass, int width, int height)
{
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  left->SetPass(leftPass);
  right->SetPass(rightPass);
  window->SetSize(width, height);
  window->AddRenderer(left);
  window->AddRenderer(right);
  window->Render();
  return CompareWithBaseline(argc, argv, window);
}

FloatImage RenderFloat(vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* pass)
{
  vtkSmartPointer<vtkRenderPass> previous = renderer->GetPass();
  vtkNew<vtkSSAOFloatCapturePass> capture;
  capture->SetDelegatePass(pass);
  renderer->SetPass(capture);
  window->Render();
  FloatImage image;
  image.Width = capture->GetWidth();
  image.Height = capture->GetHeight();
  image.RGBA = capture->GetPixels();
  renderer->SetPass(previous);
  // the capture's own objects only: the pass keeps its resources (and its accumulated
  // refinement) from one call to the next, as between an application's frames
  capture->SetDelegatePass(nullptr);
  capture->ReleaseGraphicsResources(window);
  return image;
}

namespace
{
int CheckFailures = 0;
}

void Check(bool condition, const std::string& what)
{
  std::printf("%s: %s\n", condition ? "ok" : "FAILED", what.c_str());
  std::fflush(stdout);
  CheckFailures += condition ? 0 : 1;
}

bool NoGLError(vtkRenderWindow* window, const char* when)
{
  window->MakeCurrent();
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    std::printf("  OpenGL error 0x%x %s\n", error, when);
  }
  return error == GL_NO_ERROR;
}

int Finish(int result)
{
  std::printf("%d failure(s)\n", CheckFailures);
  // flushed: LeakSanitizer ends the process without flushing stdio when it reports leaks
  std::fflush(stdout);
  return CheckFailures == 0 ? result : EXIT_FAILURE;
}

FloatImage GrabWindow(vtkRenderWindow* window, int scale)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetScale(scale);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  FloatImage result;
  result.Width = dims[0];
  result.Height = dims[1];
  result.RGBA.resize(4 * static_cast<size_t>(dims[0]) * dims[1]);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < static_cast<size_t>(dims[0]) * dims[1]; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.RGBA[4 * i + c] = p[3 * i + c] / 255.f;
    }
    result.RGBA[4 * i + 3] = 1.f;
  }
  return result;
}

bool SameCoverage(const FloatImage& a, const FloatImage& b)
{
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      if (IsMagentaBackground(a.At(x, y)) != IsMagentaBackground(b.At(x, y)))
      {
        std::printf("  coverage differs at pixel (%d, %d)\n", x, y);
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool AllFiniteInUnitRange(const FloatImage& image)
{
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const float* p = image.At(x, y);
      for (int c = 0; c < 4; ++c)
      {
        if (!std::isfinite(p[c]) || p[c] < 0.f || p[c] > 1.f)
        {
          std::printf("pixel (%d, %d) channel %d is %g: not a finite value in [0, 1]\n", x, y, c,
            static_cast<double>(p[c]));
          return false;
        }
      }
    }
  }
  return true;
}

void WorldToPixel(vtkRenderer* renderer, const double world[3], double pixel[2])
{
  renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  pixel[0] = d[0];
  pixel[1] = d[1];
}
}
