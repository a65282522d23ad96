// SPDX-License-Identifier: BSD-3-Clause
// Image test: what VTK draws, each kind in its own tile (a renderer in a viewport with its own
// pass), every object resting on a plate so that it casts AO onto the plate and receives
// AO from it:
//   polydata mapper | composite mapper, multiblock with a hidden block and block colours |
//   scalars through a lookup table | textured actor
//   glyph mapper (instancing) | wide lines and large points (unlit: normals from depth) |
//   sphere impostors (vtkOpenGLSphereMapper) | ball-and-stick molecule (vtkMoleculeMapper:
//   sphere and stick impostors)
//   point-gaussian sphere splats | assembly with a user transform | open hemisphere seen from
//   the back, two-sided lighting | clipping plane | an image actor (no polydata mapper: its
//   view z comes from the depth buffer, through the pass's resolve step)
// Read-back assertions per tile, from the same window rendered with and without the passes:
// AO only darkens (no pixel brighter by more than 2 levels), it darkens the contact region
// (at least MinDarkened pixels by 8 levels or more), and the tile is neither black nor empty.
// Impostors must darken the plate under them: they write their true per-fragment depth and
// normal. Then the window is compared with the baseline.
#include "SSAOScenes.h"
#include "vtkSSAORenderPass.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkSSAOCompat.h" // for vtkSSAOCompositeMapper
#include VTKSSAO_COMPOSITE_MAPPER_HEADER
#include "vtkConeSource.h"
#include "vtkCubeSource.h"
#include "vtkElevationFilter.h"
#include "vtkFloatArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageActor.h"
#include "vtkImageCanvasSource2D.h"
#include "vtkImageMapper3D.h"
#include "vtkLineSource.h"
#include "vtkMolecule.h"
#include "vtkMoleculeMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkTransform.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr int Columns = 5;
constexpr int Rows = 3;
constexpr int TileWidth = 200;
constexpr int TileHeight = 160;
constexpr long MinDarkened = 100;

vtkActor* AddActor(vtkRenderer* ren, vtkMapper* mapper, double r, double g, double b)
{
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  ren->AddActor(actor);
  return actor;
}

// the plate every object rests on: z in [-0.1, 0], x and y in [-2, 2]
void AddPlate(vtkRenderer* ren)
{
  vtkNew<vtkCubeSource> plate;
  plate->SetBounds(-2, 2, -2, 2, -0.1, 0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plate->GetOutputPort());
  AddActor(ren, mapper, 0.8, 0.8, 0.78);
}

vtkSmartPointer<vtkPolyData> Sphere(double x, double y, double radius)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, y, radius);
  s->SetRadius(radius);
  s->SetThetaResolution(32);
  s->SetPhiResolution(24);
  s->Update();
  return s->GetOutput();
}

void PolyData(vtkRenderer* ren)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere(0, 0, 1.0));
  AddActor(ren, mapper, 0.9, 0.4, 0.3);
}

void Multiblock(vtkRenderer* ren)
{
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(3);
  blocks->SetBlock(0, Sphere(-0.9, 0, 0.8));
  blocks->SetBlock(1, Sphere(0.9, 0, 0.8));
  blocks->SetBlock(2, Sphere(0, 1.2, 0.6)); // hidden
  vtkNew<vtkSSAOCompositeMapper> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  mapper->SetCompositeDataDisplayAttributes(attributes);
  // flat indices: 0 is the multiblock itself, its blocks are 1, 2, 3
  mapper->SetBlockColor(1, 0.3, 0.5, 0.9);
  mapper->SetBlockColor(2, 0.9, 0.8, 0.2);
  mapper->SetBlockVisibility(3, false);
  AddActor(ren, mapper, 1, 1, 1);
}

void LookupTable(vtkRenderer* ren)
{
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputData(Sphere(0, 0, 1.0));
  elevation->SetLowPoint(0, 0, 0);
  elevation->SetHighPoint(0, 0, 2);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(elevation->GetOutputPort());
  mapper->SetScalarRange(0, 1);
  AddActor(ren, mapper, 1, 1, 1);
}

void Textured(vtkRenderer* ren)
{
  vtkNew<vtkImageCanvasSource2D> checker;
  checker->SetScalarTypeToUnsignedChar();
  checker->SetNumberOfScalarComponents(3);
  checker->SetExtent(0, 63, 0, 63, 0, 0);
  checker->SetDrawColor(230, 230, 230);
  checker->FillBox(0, 63, 0, 63);
  checker->SetDrawColor(60, 120, 200);
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if ((i + j) % 2 == 0)
      {
        checker->FillBox(16 * i, 16 * i + 15, 16 * j, 16 * j + 15);
      }
    }
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(checker->GetOutputPort());
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.8, 0.8, -0.8, 0.8, 0, 1.6);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkActor* actor = AddActor(ren, mapper, 1, 1, 1);
  actor->SetTexture(texture);
}

void Glyphs(vtkRenderer* ren)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      points->InsertNextPoint(-1.2 + 1.2 * i, -1.2 + 1.2 * j, 0.35);
    }
  }
  vtkNew<vtkPolyData> centres;
  centres->SetPoints(points);
  vtkNew<vtkCubeSource> glyph;
  glyph->SetXLength(0.7);
  glyph->SetYLength(0.7);
  glyph->SetZLength(0.7);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(centres);
  mapper->SetSourceConnection(glyph->GetOutputPort());
  AddActor(ren, mapper, 0.4, 0.8, 0.5);
}

void LinesAndPoints(vtkRenderer* ren)
{
  for (int i = 0; i < 5; ++i)
  {
    vtkNew<vtkLineSource> line;
    line->SetPoint1(-1.2 + 0.6 * i, -0.5, 0.0);
    line->SetPoint2(-1.2 + 0.6 * i, 0.5, 1.5);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(line->GetOutputPort());
    vtkActor* actor = AddActor(ren, mapper, 0.9, 0.5, 0.2);
    actor->GetProperty()->SetLineWidth(6);
    actor->GetProperty()->LightingOff();
  }
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(-1.25 + 0.5 * i, 1.2, 0.1);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < 6; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  cloud->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  vtkActor* actor = AddActor(ren, mapper, 0.2, 0.4, 0.9);
  actor->GetProperty()->SetPointSize(12);
  actor->GetProperty()->LightingOff();
}

vtkSmartPointer<vtkPolyData> Centres(const std::vector<std::array<double, 3>>& xyz)
{
  vtkNew<vtkPoints> points;
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(verts);
  return data;
}

void SphereImpostors(vtkRenderer* ren)
{
  vtkNew<vtkOpenGLSphereMapper> mapper;
  mapper->SetInputData(Centres({ { -0.8, -0.4, 0.7 }, { 0.8, -0.4, 0.7 }, { 0.0, 0.8, 0.7 } }));
  mapper->SetRadius(0.7);
  AddActor(ren, mapper, 0.8, 0.3, 0.6);
}

void Molecule(vtkRenderer* ren)
{
  vtkNew<vtkMolecule> molecule;
  const vtkAtom c = molecule->AppendAtom(6, 0.0, 0.0, 1.0);
  const double h[4][3] = { { 0.9, 0.0, 0.45 }, { -0.9, 0.0, 0.45 }, { 0.0, 0.9, 1.6 },
    { 0.0, -0.9, 1.6 } };
  for (const auto& p : h)
  {
    const vtkAtom a = molecule->AppendAtom(8, p[0], p[1], p[2]);
    molecule->AppendBond(c, a, 1);
  }
  vtkNew<vtkMoleculeMapper> mapper;
  mapper->SetInputData(molecule);
  mapper->UseBallAndStickSettings();
  mapper->SetAtomicRadiusScaleFactor(0.3);
  mapper->SetBondRadius(0.12);
  AddActor(ren, mapper, 1, 1, 1);
}

void PointGaussian(vtkRenderer* ren)
{
  vtkNew<vtkPointGaussianMapper> mapper;
  mapper->SetInputData(Centres({ { -0.8, -0.4, 0.6 }, { 0.8, -0.4, 0.6 }, { 0.0, 0.8, 0.6 } }));
  mapper->SetScaleFactor(0.6);
  mapper->EmissiveOff();
  // opaque shaded discs
  mapper->SetSplatShaderCode("//VTK::Color::Impl\n"
                             "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                             "if (dist > 1.0) { discard; }\n"
                             "float scale = sqrt(1.0 - dist);\n"
                             "ambientColor *= scale;\n"
                             "diffuseColor *= scale;\n");
  AddActor(ren, mapper, 0.3, 0.7, 0.8);
}

void Assembly(vtkRenderer* ren)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.6, 0.6, -0.6, 0.6, 0, 1.2);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->SetColor(0.9, 0.6, 0.3);
  vtkNew<vtkConeSource> cone;
  cone->SetCenter(0, 0, 1.7);
  cone->SetDirection(0, 0, 1);
  cone->SetHeight(1.0);
  cone->SetRadius(0.5);
  cone->SetResolution(32);
  vtkNew<vtkPolyDataMapper> coneMapper;
  coneMapper->SetInputConnection(cone->GetOutputPort());
  vtkNew<vtkActor> coneActor;
  coneActor->SetMapper(coneMapper);
  coneActor->GetProperty()->SetColor(0.4, 0.6, 0.9);
  vtkNew<vtkAssembly> assembly;
  assembly->AddPart(cubeActor);
  assembly->AddPart(coneActor);
  vtkNew<vtkTransform> transform;
  transform->Translate(0.4, 0.2, 0);
  transform->RotateZ(30);
  assembly->SetUserTransform(transform);
  ren->AddViewProp(assembly);
}

void TwoSidedBack(vtkRenderer* ren)
{
  // a bowl (lower hemisphere, open at the top) standing on the plate, seen from above: the
  // inside is the back side of its triangles
  vtkNew<vtkSphereSource> bowl;
  bowl->SetCenter(0, 0, 1.2);
  bowl->SetRadius(1.2);
  bowl->SetStartPhi(90);
  bowl->SetEndPhi(180);
  bowl->SetThetaResolution(48);
  bowl->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(bowl->GetOutputPort());
  AddActor(ren, mapper, 0.9, 0.85, 0.5);
  ren->TwoSidedLightingOn();
}

void Clipped(vtkRenderer* ren)
{
  vtkNew<vtkPlane> clip;
  clip->SetOrigin(0, 0, 1.3);
  clip->SetNormal(0, 0, -1); // keeps z < 1.3
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere(0, 0, 1.0));
  mapper->AddClippingPlane(clip);
  AddActor(ren, mapper, 0.5, 0.8, 0.4);
}

void ImageActor(vtkRenderer* ren)
{
  // a gray 3 x 1.5 image standing upright on the plate
  vtkNew<vtkImageCanvasSource2D> image;
  image->SetScalarTypeToUnsignedChar();
  image->SetNumberOfScalarComponents(3);
  image->SetExtent(0, 59, 0, 29, 0, 0);
  image->SetDrawColor(210, 200, 170);
  image->FillBox(0, 59, 0, 29);
  vtkNew<vtkImageActor> actor;
  actor->GetMapper()->SetInputConnection(image->GetOutputPort());
  actor->SetScale(0.05, 0.05, 1.0);
  actor->RotateX(90);
  actor->SetPosition(-1.5, 0.3, 0.0);
  ren->AddActor(actor);
}

struct Tile
{
  const char* Name;
  std::function<void(vtkRenderer*)> Build;
};

struct Stats
{
  long Darkened = 0;
  long Brightened = 0;
  double Mean = 0.0;
};

Stats Compare(const SSAOTest::FloatImage& with, const SSAOTest::FloatImage& without, int tile)
{
  Stats s;
  const int x0 = (tile % Columns) * TileWidth;
  const int y0 = (Rows - 1 - tile / Columns) * TileHeight;
  for (int y = y0; y < y0 + TileHeight; ++y)
  {
    for (int x = x0; x < x0 + TileWidth; ++x)
    {
      const float* a = with.At(x, y);
      const float* b = without.At(x, y);
      const float la = a[0] + a[1] + a[2];
      const float lb = b[0] + b[1] + b[2];
      s.Darkened += lb - la >= 3 * 8.f / 255.f ? 1 : 0;
      s.Brightened += la - lb > 3 * 2.5f / 255.f ? 1 : 0;
      s.Mean += la / 3.0;
    }
  }
  s.Mean /= TileWidth * TileHeight;
  return s;
}
}

int TestSSAORenderPassMappers(int argc, char* argv[])
{
  const std::vector<Tile> tiles = { { "polydata", PolyData }, { "multiblock", Multiblock },
    { "lookup table", LookupTable }, { "textured", Textured }, { "glyphs", Glyphs },
    { "wide lines, points", LinesAndPoints }, { "sphere impostors", SphereImpostors },
    { "molecule", Molecule }, { "point gaussian", PointGaussian },
    { "assembly, user transform", Assembly }, { "two-sided, back faces", TwoSidedBack },
    { "clipping plane", Clipped }, { "image actor", ImageActor } };

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Columns * TileWidth, Rows * TileHeight);
  window->SetMultiSamples(0);
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  std::vector<vtkSmartPointer<vtkSSAORenderPass>> passes;
  for (size_t i = 0; i < static_cast<size_t>(Columns * Rows); ++i)
  {
    auto ren = vtkSmartPointer<vtkRenderer>::New();
    const double col = static_cast<double>(i % Columns);
    const double row = static_cast<double>(Rows - 1 - static_cast<int>(i) / Columns);
    ren->SetViewport(col / Columns, row / Rows, (col + 1) / Columns, (row + 1) / Rows);
    ren->SetBackground(0.3, 0.35, 0.45);
    if (i >= tiles.size())
    {
      window->AddRenderer(ren); // an empty tile: the background only
      continue;
    }
    AddPlate(ren);
    tiles[i].Build(ren);
    SSAOScenes::SetThreeQuarterView(ren);
    auto pass = vtkSmartPointer<vtkSSAORenderPass>::New();
    pass->SetRadius(0.6);
    window->AddRenderer(ren);
    renderers.push_back(ren);
    passes.push_back(pass);
  }

  for (auto& ren : renderers)
  {
    ren->SetPass(nullptr);
  }
  window->Render();
  const SSAOTest::FloatImage without = SSAOTest::GrabWindow(window);
  for (size_t i = 0; i < tiles.size(); ++i)
  {
    renderers[i]->SetPass(passes[i]);
  }
  window->Render();
  const SSAOTest::FloatImage with = SSAOTest::GrabWindow(window);

  for (size_t i = 0; i < tiles.size(); ++i)
  {
    const Stats s = Compare(with, without, static_cast<int>(i));
    char what[128];
    std::snprintf(what, sizeof(what), "%-26s darkened %5ld, brightened %3ld, mean %.3f",
      tiles[i].Name, s.Darkened, s.Brightened, s.Mean);
    SSAOTest::Check(s.Darkened >= MinDarkened && s.Brightened == 0 && s.Mean > 0.2, what);
  }
  const int result = SSAOTest::CompareWithBaseline(argc, argv, window);
  return SSAOTest::Finish(result);
}
