// SPDX-License-Identifier: BSD-3-Clause
// Numeric test of the solid/shell rule (vtkSSAOSurfaceClassifier): a closed mesh is solid,
// an open mesh, a mesh with a hole, a non-manifold mesh and one with a flipped triangle are
// shells, with the offending edges counted; coincident points (split normals), triangle
// strips, inward winding and pinched closed sheets stay solid; vertices and lines are shells;
// a composite dataset is answered per block and is solid only when every block is. The wall
// thickness: a sphere's diameter, a thin box's thickness. The winding: outward +1, inward -1,
// a shell or blocks that disagree 0. Overlapping pieces: two appended spheres that overlap,
// not a solid with a void nor two spheres apart.
#include "vtkSSAOSolidFixtures.h"
#include "vtkSSAOSurfaceClassifier.h"
#include "vtkSSAOTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCubeSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <cstdio>
#include <string>

using SSAOTest::Check;
namespace Fix = SSAOSolidFixtures;

namespace
{
bool Classify(vtkDataObject* data, const std::string& name, vtkSSAOSurfaceClassifier* c)
{
  const bool solid = c->Classify(data);
  std::printf("%-34s solid %d, thickness %.4f, boundary %lld, non-manifold %lld, inconsistent "
              "%lld, vertices/lines %lld\n",
    name.c_str(), solid, c->GetThickness(), c->GetBoundaryEdges(), c->GetNonManifoldEdges(),
    c->GetInconsistentEdges(), c->GetVertexAndLineCells());
  return solid;
}

vtkSmartPointer<vtkPolyData> Output(vtkPolyDataAlgorithm* a)
{
  a->Update();
  return a->GetOutput();
}
}

int TestSSAOSurfaceClassifier(int, char*[])
{
  vtkNew<vtkSSAOSurfaceClassifier> c;

  // closed: solid, no offending edge, thickness the diameter (the median of the chords
  // along the inward normals through a sphere of radius 1: 2 cos 0 = 2, within the
  // tessellation's sagitta)
  Check(Classify(Fix::ClosedSphere(), "closed sphere", c) && c->GetBoundaryEdges() == 0 &&
      c->GetNonManifoldEdges() == 0 && c->GetInconsistentEdges() == 0,
    "closed mesh: solid");
  Check(std::fabs(c->GetThickness() - 2.0) < 0.03, "closed sphere: thickness 2 (diameter)");
  Check(c->GetOrientation() == 1, "closed sphere: wound outward (orientation +1)");
  Check(!c->GetOverlapping(), "closed sphere: its pieces do not overlap");

  // overlapping pieces: two spheres appended into one dataset, each closed, a third of one
  // inside the other; the rays cast inward from the part inside meet the other's outside
  // first. A solid with a void (a sphere wound inward inside a larger one) does not overlap:
  // the void's wall faces along the ray that leaves the solid through it.
  {
    vtkNew<vtkSphereSource> a;
    a->SetRadius(1.0);
    a->SetThetaResolution(32);
    a->SetPhiResolution(32);
    vtkNew<vtkSphereSource> b;
    b->SetCenter(1.2, 0.0, 0.0);
    b->SetRadius(1.0);
    b->SetThetaResolution(32);
    b->SetPhiResolution(32);
    vtkNew<vtkAppendPolyData> overlapping;
    overlapping->AddInputConnection(a->GetOutputPort());
    overlapping->AddInputConnection(b->GetOutputPort());
    Check(Classify(Output(overlapping), "two overlapping spheres", c) && c->GetOverlapping(),
      "two overlapping closed spheres: solid, overlapping");
    vtkNew<vtkSphereSource> outer;
    outer->SetRadius(2.0);
    outer->SetThetaResolution(32);
    outer->SetPhiResolution(32);
    vtkNew<vtkReverseSense> voidWall;
    voidWall->SetInputConnection(a->GetOutputPort());
    voidWall->ReverseCellsOn();
    vtkNew<vtkAppendPolyData> hollow;
    hollow->AddInputConnection(outer->GetOutputPort());
    hollow->AddInputConnection(voidWall->GetOutputPort());
    Check(Classify(Output(hollow), "sphere with a spherical void", c) && !c->GetOverlapping(),
      "a solid with a void: solid, not overlapping");
    vtkNew<vtkAppendPolyData> apart;
    vtkNew<vtkSphereSource> far;
    far->SetCenter(3.0, 0.0, 0.0);
    apart->AddInputConnection(a->GetOutputPort());
    apart->AddInputConnection(far->GetOutputPort());
    Check(Classify(Output(apart), "two spheres apart", c) && !c->GetOverlapping(),
      "two closed spheres apart: solid, not overlapping");
  }

  // open: the dome's equator is a boundary of 32 edges
  Check(!Classify(Fix::OpenDome(), "open dome", c) && c->GetBoundaryEdges() == 32 &&
      c->GetOrientation() == 0 && c->GetThickness() == 0.0,
    "open mesh: shell, 32 boundary edges, thickness 0");
  // a hole: the south pole's fan of 32 triangles removed leaves a ring of 32 boundary edges
  Check(!Classify(Fix::SphereWithHole(), "sphere with a hole", c) && c->GetBoundaryEdges() == 32,
    "mesh with a hole: shell, 32 boundary edges");
  // non-manifold: a fin triangle on one edge: that edge has 3 polygons, the fin's other two
  // edges are boundary
  Check(!Classify(Fix::NonManifoldSphere(), "sphere with a fin", c) &&
      c->GetNonManifoldEdges() == 1 && c->GetBoundaryEdges() == 2,
    "non-manifold mesh: shell, 1 non-manifold and 2 boundary edges");
  // inconsistent orientation: the flipped triangle's 3 edges are traversed twice the same way
  Check(!Classify(Fix::FlippedTriangleSphere(), "sphere with a flipped triangle", c) &&
      c->GetInconsistentEdges() == 3 && c->GetBoundaryEdges() == 0,
    "inconsistently oriented mesh: shell, 3 inconsistent edges");

  // closed whatever its representation: inward winding, triangle strips, split normals
  // (duplicated points: a cube's 24 points, feature edges), a pinch (two tetrahedra sharing
  // one edge: four uses, two each way)
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(Fix::ClosedSphere());
  reverse->ReverseCellsOn();
  Check(Classify(Output(reverse), "inward-wound sphere", c) &&
      std::fabs(c->GetThickness() - 2.0) < 0.03,
    "inward winding: solid, thickness 2");
  Check(c->GetOrientation() == -1, "inward winding: orientation -1");
  vtkNew<vtkMultiBlockDataSet> bothWindings;
  bothWindings->SetNumberOfBlocks(2);
  bothWindings->SetBlock(0, Fix::ClosedSphere());
  bothWindings->SetBlock(1, Output(reverse));
  Check(
    Classify(bothWindings, "composite: outward and inward sphere", c) && c->GetOrientation() == 0,
    "composite of an outward and an inward solid: solid, orientation 0 (they disagree)");
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(Fix::ClosedSphere());
  vtkNew<vtkStripper> strips;
  strips->SetInputConnection(triangles->GetOutputPort());
  vtkSmartPointer<vtkPolyData> stripped = Output(strips);
  Check(stripped->GetNumberOfStrips() > 0 && Classify(stripped, "sphere as strips", c),
    "triangle strips: solid");
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-1, 1, -1, 1, 0, 0.05);
  Check(Classify(Output(box), "box 2 x 2 x 0.05 (24 points)", c) &&
      std::fabs(c->GetThickness() - 0.05) < 1e-6,
    "closed box with split points: solid, thickness 0.05 (its wall)");
  vtkNew<vtkPolyDataNormals> split;
  split->SetInputData(Fix::ClosedSphere());
  split->SetFeatureAngle(5.0);
  split->SplittingOn();
  vtkSmartPointer<vtkPolyData> splitSphere = Output(split);
  Check(splitSphere->GetNumberOfPoints() > Fix::ClosedSphere()->GetNumberOfPoints() &&
      Classify(splitSphere, "sphere with split normals", c),
    "split normals (duplicated points): solid");
  {
    vtkNew<vtkPoints> points;
    const double p[6][3] = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 0.5 }, { 0.5, 1, 0.5 },
      { -1, 0, 0.5 }, { -0.5, -1, 0.5 } };
    for (const auto& q : p)
    {
      points->InsertNextPoint(q);
    }
    // two tetrahedra (0 1 2 3) and (0 1 4 5), outward wound, sharing the edge 0-1
    const vtkIdType faces[8][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 }, { 0, 4, 1 },
      { 0, 1, 5 }, { 0, 5, 4 }, { 1, 4, 5 } };
    vtkNew<vtkCellArray> polys;
    for (const auto& f : faces)
    {
      polys->InsertNextCell(3, f);
    }
    vtkNew<vtkPolyData> pinch;
    pinch->SetPoints(points);
    pinch->SetPolys(polys);
    const bool solid = Classify(pinch, "two tetrahedra sharing an edge", c);
    Check(solid && c->GetNonManifoldEdges() == 1 && c->GetInconsistentEdges() == 0,
      "pinched closed sheets: solid, 1 non-manifold edge, none inconsistent");
  }
  {
    // vertices and lines only, and a closed sphere with lines: shells
    vtkSmartPointer<vtkPolyData> withLines = Fix::ClosedSphere();
    const vtkIdType line[2] = { 0, 1 };
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(2, line);
    withLines->SetLines(lines);
    Check(!Classify(withLines, "closed sphere plus a line", c) && c->GetVertexAndLineCells() == 1,
      "a mesh with lines: shell");
    vtkNew<vtkPolyData> linesOnly;
    linesOnly->SetPoints(withLines->GetPoints());
    linesOnly->SetLines(lines);
    Check(!Classify(linesOnly, "lines only", c), "lines only: shell");
    Check(!c->Classify(nullptr) && c->GetNumberOfBlocks() == 1, "nullptr: shell");
  }

  // composite: one of each, answered per block in order; the whole is a shell. Two closed
  // blocks: solid, with the smaller thickness.
  vtkSmartPointer<vtkMultiBlockDataSet> oneOfEach = Fix::OneOfEach();
  const bool all = Classify(oneOfEach, "composite: one of each", c);
  Check(!all && c->GetNumberOfBlocks() == 4 && c->GetBlockSolid(0) && !c->GetBlockSolid(1) &&
      !c->GetBlockSolid(2) && !c->GetBlockSolid(3),
    "composite of closed, open, hole, non-manifold: blocks solid, shell, shell, shell");
  Check(c->GetOrientation() == 0, "composite with shells: orientation 0");
  Check(c->GetBoundaryEdges() == 32 + 32 + 2 && c->GetNonManifoldEdges() == 1,
    "composite: the blocks' edge counts summed");
  vtkNew<vtkMultiBlockDataSet> twoSolids;
  twoSolids->SetNumberOfBlocks(3);
  twoSolids->SetBlock(0, Fix::ClosedSphere(1.0, 1.0));
  twoSolids->SetBlock(1, Output(box));
  // (block 2 empty: skipped)
  Check(Classify(twoSolids, "composite: sphere and thin box", c) && c->GetNumberOfBlocks() == 2 &&
      std::fabs(c->GetThickness() - 0.05) < 1e-6,
    "composite of two closed blocks: solid, thickness the thinner's");
  Check(!c->GetBlockSolid(7) && c->GetBlockThickness(-1) == 0.0, "out-of-range block: shell");

  // hostile meshes: a NaN or an infinite coordinate in a closed sphere, every point at one
  // place, no points, no cells: shells, no crash
  for (double bad : { std::nan(""), HUGE_VAL })
  {
    vtkSmartPointer<vtkPolyData> broken = Fix::ClosedSphere();
    broken->GetPoints()->SetPoint(5, bad, 0.0, 1.0);
    Check(!Classify(broken,
            std::isnan(bad) ? "sphere with a NaN point" : "sphere with an infinite point", c) &&
        c->GetThickness() == 0.0,
      "a closed mesh with a non-finite point: shell, thickness 0");
  }
  {
    vtkSmartPointer<vtkPolyData> collapsed = Fix::ClosedSphere();
    for (vtkIdType i = 0; i < collapsed->GetNumberOfPoints(); ++i)
    {
      collapsed->GetPoints()->SetPoint(i, 1.0, 2.0, 3.0);
    }
    Check(
      !Classify(collapsed, "sphere collapsed to a point", c), "every point at one place: shell");
    vtkNew<vtkPolyData> empty;
    Check(!Classify(empty, "empty polydata", c), "no points: shell");
    vtkNew<vtkPolyData> pointsOnly;
    pointsOnly->SetPoints(collapsed->GetPoints());
    Check(!Classify(pointsOnly, "points without cells", c), "no cells: shell");
  }

  c->SetThicknessSamples(0);
  Check(c->GetThicknessSamples() == 1, "ThicknessSamples clamped to [1, 65536]");
  return SSAOTest::Finish();
}
