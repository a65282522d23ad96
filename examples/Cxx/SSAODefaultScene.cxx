// SPDX-License-Identifier: BSD-3-Clause
// The project's main job: render the built-in default scene (a gyroid isosurface over a
// ground plane, generated on the fly) with screen-space ambient occlusion and write a PNG.
//
//   SSAODefaultScene [--output FILE.png] [--size WIDTHxHEIGHT] [--no-ao] [--ao-only]
//   SSAODefaultScene --write-scene PREFIX
//
// --write-scene writes the scene's polydata, one PREFIX-N.vtp per actor in the order the scene
// adds them (0: the gyroid, 1: the ground), and renders nothing: the Python package builds the
// same scene (vtkssao.scenes.gyroid) and Testing/Python/TestSSAOScenes.py compares the two.
//
// Runs headless under Xvfb (Debian's VTK is an X11 build) and, unchanged, with VTK builds
// that use OSMesa or EGL.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
int Usage(const char* argv0)
{
  std::fprintf(stderr,
    "usage: %s [--output FILE.png] [--size WIDTHxHEIGHT] [--no-ao] [--ao-only]\n"
    "       %s --write-scene PREFIX\n"
    "Renders the built-in default scene (a gyroid isosurface on a ground plane) with\n"
    "screen-space ambient occlusion to FILE.png (default: ssao-default-scene.png).\n"
    "--write-scene writes the scene's polydata instead, PREFIX-N.vtp for actor N.\n",
    argv0, argv0);
  return EXIT_FAILURE;
}

// Writes the input polydata of every actor of the renderer, in order, to PREFIX-N.vtp.
int WriteScene(vtkRenderer* renderer, const std::string& prefix)
{
  vtkActorCollection* actors = renderer->GetActors();
  int n = 0;
  for (int i = 0; i < actors->GetNumberOfItems(); ++i)
  {
    auto* actor = vtkActor::SafeDownCast(actors->GetItemAsObject(i));
    if (!actor)
    {
      continue;
    }
    vtkMapper* mapper = actor->GetMapper();
    mapper->GetInputAlgorithm()->Update();
    vtkPolyData* data = vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0));
    const std::string file = prefix + "-" + std::to_string(n++) + ".vtp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(data);
    if (!data || writer->Write() == 0)
    {
      std::fprintf(stderr, "error: could not write %s\n", file.c_str());
      return EXIT_FAILURE;
    }
    std::printf("vtkSSAO: wrote %s (%lld points, %lld cells)\n", file.c_str(),
      static_cast<long long>(data->GetNumberOfPoints()),
      static_cast<long long>(data->GetNumberOfCells()));
  }
  return EXIT_SUCCESS;
}
}

int main(int argc, char* argv[])
{
  std::string output = "ssao-default-scene.png";
  int width = 1280;
  int height = 720;
  bool ao = true;
  bool aoOnly = false;
  std::string scenePrefix;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--output") && i + 1 < argc)
    {
      output = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1 ||
        width > 16384 || height > 16384)
      {
        std::fprintf(stderr, "error: --size wants WIDTHxHEIGHT, e.g. 1280x720\n");
        return EXIT_FAILURE;
      }
    }
    else if (!std::strcmp(argv[i], "--no-ao"))
    {
      ao = false;
    }
    else if (!std::strcmp(argv[i], "--ao-only"))
    {
      aoOnly = true;
    }
    else if (!std::strcmp(argv[i], "--write-scene") && i + 1 < argc)
    {
      scenePrefix = argv[++i];
    }
    else
    {
      return Usage(argv[0]);
    }
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->SetBackground2(0.08, 0.08, 0.12);
  renderer->GradientBackgroundOn();
  SSAOScenes::AddGyroidScene(renderer);
  if (!scenePrefix.empty())
  {
    return WriteScene(renderer, scenePrefix);
  }

  vtkNew<vtkSSAORenderPass> ssao;
  if (aoOnly)
  {
    ssao->SetOutputModeToAmbientOcclusion();
  }
  if (ao)
  {
    renderer->SetPass(ssao);
  }

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(output.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::fprintf(stderr, "error: could not write %s\n", output.c_str());
    return EXIT_FAILURE;
  }
  std::string mode = "no ambient occlusion";
  if (ao)
  {
    mode = aoOnly ? "ambient occlusion factor only" : "with ambient occlusion";
    mode += ", radius " + std::to_string(ssao->GetEffectiveRadius());
  }
  std::printf("vtkSSAO: rendered the built-in default scene (gyroid isosurface on a ground "
              "plane, %dx%d, %s) to %s\n",
    width, height, mode.c_str(), vtksys::SystemTools::CollapseFullPath(output).c_str());
  return EXIT_SUCCESS;
}
