// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOSurfaceClassifier.h"

#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkGenericCell.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSSAOSharedConstants.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>

vtkStandardNewMacro(vtkSSAOSurfaceClassifier);

namespace
{
// Points identified by their coordinates: the canonical index of every point.
struct CoordinateHash
{
  std::size_t operator()(const std::array<double, 3>& p) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (double c : p)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof(bits));
      h = (h ^ bits) * 1099511628211ull;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// False (and an empty result) when a coordinate is not finite: such a surface encloses
// nothing that can be measured, and NaN keys would break the map's equality.
bool MergeCoincidentPoints(vtkPoints* points, std::vector<std::int64_t>& canonical)
{
  const vtkIdType n = points->GetNumberOfPoints();
  canonical.assign(static_cast<std::size_t>(n), 0);
  std::unordered_map<std::array<double, 3>, std::int64_t, CoordinateHash> first;
  first.reserve(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::array<double, 3> p;
    points->GetPoint(i, p.data());
    for (double& c : p)
    {
      if (!std::isfinite(c))
      {
        canonical.clear();
        return false;
      }
      c = c == 0.0 ? 0.0 : c; // -0 and +0 are one coordinate
    }
    canonical[static_cast<std::size_t>(i)] = first.emplace(p, i).first->second;
  }
  return true;
}

// The triangles of the polygons (fans) and strips, in the points' own ids, wound as the cells.
void CollectTriangles(vtkPolyData* pd, std::vector<std::array<vtkIdType, 3>>& triangles,
  std::vector<std::pair<std::int64_t, std::int64_t>>& edges, const std::vector<std::int64_t>& id)
{
  auto addEdge = [&](vtkIdType a, vtkIdType b)
  { edges.emplace_back(id[static_cast<std::size_t>(a)], id[static_cast<std::size_t>(b)]); };
  vtkSmartPointer<vtkCellArrayIterator> it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      addEdge(pts[k], pts[(k + 1) % npts]);
    }
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      triangles.push_back({ pts[0], pts[k], pts[k + 1] });
    }
  }
  it = vtk::TakeSmartPointer(pd->GetStrips()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    it->GetCurrentCell(npts, pts);
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      // every other triangle of a strip is wound the other way round
      const bool odd = (k % 2) != 0;
      const std::array<vtkIdType, 3> t = odd
        ? std::array<vtkIdType, 3>{ pts[k + 1], pts[k], pts[k + 2] }
        : std::array<vtkIdType, 3>{ pts[k], pts[k + 1], pts[k + 2] };
      triangles.push_back(t);
      addEdge(t[0], t[1]);
      addEdge(t[1], t[2]);
      addEdge(t[2], t[0]);
    }
  }
}
}

//------------------------------------------------------------------------------
bool vtkSSAOSurfaceClassifier::Classify(vtkDataObject* data)
{
  this->Blocks.clear();
  this->BoundaryEdges = this->NonManifoldEdges = this->InconsistentEdges = 0;
  this->VertexAndLineCells = 0;
  if (vtkCompositeDataSet* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
    it->SkipEmptyNodesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      this->Blocks.push_back(
        this->ClassifyPolyData(vtkPolyData::SafeDownCast(it->GetCurrentDataObject())));
    }
  }
  else
  {
    this->Blocks.push_back(this->ClassifyPolyData(vtkPolyData::SafeDownCast(data)));
  }
  this->Solid = !this->Blocks.empty();
  this->Overlapping = false;
  this->Thickness = 0.0;
  this->Orientation = this->Blocks.empty() ? 0 : this->Blocks.front().Orientation;
  bool first = true;
  for (const Block& b : this->Blocks)
  {
    this->Solid = this->Solid && b.Solid;
    this->Overlapping = this->Overlapping || b.Overlapping;
    this->Thickness = first ? b.Thickness : std::min(this->Thickness, b.Thickness);
    this->Orientation = b.Orientation == this->Orientation ? this->Orientation : 0;
    first = false;
  }
  if (!this->Solid)
  {
    this->Thickness = 0.0;
    this->Orientation = 0;
    this->Overlapping = false;
  }
  return this->Solid;
}

//------------------------------------------------------------------------------
vtkSSAOSurfaceClassifier::Block vtkSSAOSurfaceClassifier::ClassifyPolyData(vtkPolyData* pd)
{
  const Block shell = { false, 0.0, 0, false };
  if (!pd || !pd->GetPoints() || pd->GetNumberOfPoints() < 3)
  {
    return shell;
  }
  const long long vertsAndLines = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
  this->VertexAndLineCells += vertsAndLines;

  // the edges, as (lower, higher) canonical point ids, the direction in the sign of the
  // lower's slot: sorted, an edge's uses are adjacent
  std::vector<std::int64_t> id;
  if (!MergeCoincidentPoints(pd->GetPoints(), id))
  {
    return shell; // a NaN or infinite coordinate
  }
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<std::pair<std::int64_t, std::int64_t>> directed;
  directed.reserve(
    static_cast<std::size_t>(3 * (pd->GetNumberOfPolys() + pd->GetNumberOfStrips())));
  CollectTriangles(pd, triangles, directed, id);
  if (triangles.empty())
  {
    return shell; // vertices and lines only
  }
  struct Use
  {
    std::int64_t A, B; // A < B
    bool Forward;      // traversed from A to B
  };
  std::vector<Use> uses;
  uses.reserve(directed.size());
  for (const auto& e : directed)
  {
    if (e.first != e.second) // degenerate edges (repeated points) bound nothing
    {
      uses.push_back(
        { std::min(e.first, e.second), std::max(e.first, e.second), e.first < e.second });
    }
  }
  std::sort(uses.begin(), uses.end(),
    [](const Use& x, const Use& y) { return x.A != y.A ? x.A < y.A : x.B < y.B; });
  long long boundary = 0, nonManifold = 0, inconsistent = 0, unbalanced = 0;
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
    {
      ++j;
    }
    const std::size_t count = j - i;
    std::size_t forward = 0;
    for (std::size_t k = i; k < j; ++k)
    {
      forward += uses[k].Forward ? 1 : 0;
    }
    const bool balanced = 2 * forward == count;
    boundary += count == 1 ? 1 : 0;
    nonManifold += count > 2 ? 1 : 0;
    unbalanced += balanced ? 0 : 1;
    inconsistent += count > 1 && !balanced ? 1 : 0;
    i = j;
  }
  this->BoundaryEdges += boundary;
  this->NonManifoldEdges += nonManifold;
  this->InconsistentEdges += inconsistent;
  if (unbalanced || vertsAndLines)
  {
    return shell;
  }

  // Closed and consistently oriented: the enclosed volume's sign tells outward from inward
  // winding (divergence theorem, about the bounds' centre for precision), the triangles'
  // areas weight the samples of the thickness.
  double bounds[6];
  pd->GetBounds(bounds);
  const glm::dvec3 centre(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
  std::vector<double> cumulativeArea(triangles.size());
  double volume6 = 0.0, area = 0.0;
  auto vertex = [&](vtkIdType i)
  {
    double p[3];
    pd->GetPoint(i, p);
    return glm::dvec3(p[0], p[1], p[2]) - centre;
  };
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const glm::dvec3 a = vertex(triangles[t][0]), b = vertex(triangles[t][1]),
                     c = vertex(triangles[t][2]);
    volume6 += glm::dot(a, glm::cross(b, c));
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
    cumulativeArea[t] = area;
  }
  if (!(area > 0.0) || !(diagonal > 0.0) ||
    !(std::fabs(volume6) > 1e-12 * diagonal * diagonal * diagonal))
  {
    return shell; // no area or no volume: nothing encloses solid
  }
  const double outward = volume6 > 0.0 ? 1.0 : -1.0;

  // thickness: distance along the inward normal to the next surface, at area-weighted
  // points of a three-dimensional R2 sequence (M. Roberts, "The unreasonable effectiveness of
  // quasirandom sequences", 2018); the median of the hits
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(pd);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  const double g = 1.22074408460575947536; // the plastic number's 3-d analogue: x^4 = x + 1
  const glm::dvec3 step(1.0 / g, 1.0 / (g * g), 1.0 / (g * g * g));
  // rays start just inside the surface and end where they leave the bounds (padded): VTK
  // 9.3's vtkStaticCellLocator reports no hit for segments that end far outside its bounds
  const double start = 1e-7 * diagonal, pad = 1e-3 * diagonal;
  auto exitDistance = [&](const glm::dvec3& p, const glm::dvec3& d)
  {
    double t = 2.0 * diagonal;
    for (int i = 0; i < 3; ++i)
    {
      if (d[i] > 0.0)
      {
        t = std::min(t, (bounds[2 * i + 1] + pad - p[i]) / d[i]);
      }
      else if (d[i] < 0.0)
      {
        t = std::min(t, (bounds[2 * i] - pad - p[i]) / d[i]);
      }
    }
    return std::max(t, 2.0 * start);
  };
  std::vector<double> depths;
  int entering = 0;
  depths.reserve(static_cast<std::size_t>(this->ThicknessSamples));
  for (int k = 0; k < this->ThicknessSamples; ++k)
  {
    const glm::dvec3 u = glm::fract(glm::dvec3(0.5) + double(k + 1) * step);
    const std::size_t t = std::min<std::size_t>(
      std::lower_bound(cumulativeArea.begin(), cumulativeArea.end(), u.x * area) -
        cumulativeArea.begin(),
      triangles.size() - 1);
    const glm::dvec3 a = vertex(triangles[t][0]), b = vertex(triangles[t][1]),
                     c = vertex(triangles[t][2]);
    glm::dvec3 normal = glm::cross(b - a, c - a);
    const double twiceArea = glm::length(normal);
    if (!(twiceArea > 0.0))
    {
      continue;
    }
    const glm::dvec3 inward = -outward * normal / twiceArea;
    const double r1 = u.y + u.z > 1.0 ? 1.0 - u.y : u.y;
    const double r2 = u.y + u.z > 1.0 ? 1.0 - u.z : u.z;
    const glm::dvec3 p = a + r1 * (b - a) + r2 * (c - a) + centre;
    const double length = exitDistance(p, inward);
    const glm::dvec3 p1 = p + start * inward, p2 = p + length * inward;
    double x[3], pcoords[3], hit = 0.0;
    int subId = 0;
    vtkIdType cellId = -1;
    double a0[3] = { p1.x, p1.y, p1.z }, a1[3] = { p2.x, p2.y, p2.z };
    if (locator->IntersectWithLine(a0, a1, 0.0, hit, x, pcoords, subId, cellId, cell) &&
      cellId >= 0)
    {
      depths.push_back(start + hit * (length - start));
      // a ray inside the solid leaves it through a side that faces along the ray; one facing
      // against it belongs to a piece the ray enters while already inside (polygons only:
      // a strip's winding alternates)
      if (cell->GetCellType() != VTK_TRIANGLE_STRIP && cell->GetNumberOfPoints() >= 3)
      {
        double n[3];
        vtkPolygon::ComputeNormal(cell->GetPoints(), n);
        entering += outward * glm::dot(glm::dvec3(n[0], n[1], n[2]), inward) < 0.0 ? 1 : 0;
      }
    }
  }
  if (depths.empty())
  {
    return shell;
  }
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  const bool overlapping =
    entering * SSAO_OVERLAPPING_HITS_DIVISOR > static_cast<int>(depths.size());
  return { true, depths[depths.size() / 2], volume6 > 0.0 ? 1 : -1, overlapping };
}

//------------------------------------------------------------------------------
bool vtkSSAOSurfaceClassifier::GetBlockSolid(int block) const
{
  return block >= 0 && block < this->GetNumberOfBlocks() && this->Blocks[block].Solid;
}

//------------------------------------------------------------------------------
double vtkSSAOSurfaceClassifier::GetBlockThickness(int block) const
{
  return block >= 0 && block < this->GetNumberOfBlocks() ? this->Blocks[block].Thickness : 0.0;
}

//------------------------------------------------------------------------------
void vtkSSAOSurfaceClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Solid: " << this->Solid << "\n";
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  os << indent << "Overlapping: " << this->Overlapping << "\n";
  os << indent << "BoundaryEdges: " << this->BoundaryEdges << "\n";
  os << indent << "NonManifoldEdges: " << this->NonManifoldEdges << "\n";
  os << indent << "InconsistentEdges: " << this->InconsistentEdges << "\n";
  os << indent << "VertexAndLineCells: " << this->VertexAndLineCells << "\n";
  os << indent << "ThicknessSamples: " << this->ThicknessSamples << "\n";
  os << indent << "Blocks: " << this->Blocks.size() << "\n";
}
