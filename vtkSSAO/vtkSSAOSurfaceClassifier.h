// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAOSurfaceClassifier
 * @brief   Decides from a surface's topology whether solid lies behind it: closed solid or shell.
 *
 * A screen-space estimator sees only the front of what it occludes. Behind the front of a
 * closed solid (an isosurface that closes inside its volume, a CAD part, a scanned body) there
 * is more solid; behind an open sheet, a fin made of one polygon, lines or points there is
 * nothing. vtkSSAORenderPass asks this class per prop and lets solid slabs stand behind the
 * visible surface only where the prop is solid.
 *
 * The rule, per vtkPolyData (per leaf block of a composite dataset):
 * - points are identified by their coordinates (duplicated points along split normals or at
 *   a cube's corners are one point), polygons and triangle strips are cut into their edges;
 * - the surface is **solid** when it has polygons, every edge is traversed as often in one
 *   direction as in the other by the polygons that use it, and it holds no vertices or
 *   lines. That is a closed, consistently oriented surface (its boundary as a chain is zero):
 *   it encloses a volume. An edge of two polygons wound oppositely is the usual case; an edge
 *   where two closed sheets touch (four uses, two each way: the pinch points of marching
 *   cubes, whose coincident vertices are merged) is closed too;
 * - otherwise it is a **shell**: boundary edges (an open sheet, a mesh with a hole), edges
 *   with an odd number of uses (a fin on a closed surface: non-manifold), inconsistent
 *   orientation, lines, points, a NaN or infinite coordinate, no enclosed volume.
 * A composite dataset is solid when every non-empty leaf is.
 *
 * For a solid, the depth of solid behind its front is estimated too: the median, over
 * area-weighted sample points on the surface (a deterministic R2 sequence), of the distance
 * along the inward normal to the next surface (the local wall thickness: 0.05 on a fin 0.05
 * thick, the diameter on a sphere). The pass caps its solid slabs with it, so a part made of
 * thin closed walls (a heat sink) is not given slabs thicker than its walls.
 *
 * Cost: linear in the number of cells, plus a sort of the edges and a cell locator for the
 * thickness (timed on a 1M-triangle mesh in docs/solids.md). vtkSSAORenderPass caches the
 * answer per dataset and recomputes it only when the dataset's MTime changes.
 *
 * @sa vtkSSAORenderPass vtkFeatureEdges
 */

#ifndef vtkSSAOSurfaceClassifier_h
#define vtkSSAOSurfaceClassifier_h

#include "vtkObject.h"
#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSSAOModule.h" // for export macro

#include <vector> // for std::vector

VTK_ABI_NAMESPACE_BEGIN
class vtkDataObject;
class vtkPolyData;
VTK_ABI_NAMESPACE_END

class VTKSSAO_EXPORT vtkSSAOSurfaceClassifier : public vtkObject
{
public:
  static vtkSSAOSurfaceClassifier* New();
  vtkTypeMacro(vtkSSAOSurfaceClassifier, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Classifies a vtkPolyData or a composite dataset of them (other data sets and nullptr are
   * shells). Returns true when the whole object is solid; the per-block answers and the
   * counts below describe this call.
   */
  bool Classify(vtkDataObject* data);

  /// The result of the last Classify(): true when every non-empty leaf block is solid.
  vtkGetMacro(Solid, bool);

  /**
   * Estimated depth of solid behind the surface, in the data's units: the smallest of the
   * solid blocks' median wall thicknesses; 0 for a shell.
   */
  vtkGetMacro(Thickness, double);

  /**
   * Winding of a solid's polygons: +1 when they are counter-clockwise seen from outside (the
   * enclosed volume is positive, VTK's convention: the visible side is front-facing), -1 when
   * seen from inside (every normal points in), 0 for a shell or when the solid blocks of a
   * composite dataset disagree. vtkSSAORenderPass reads it to tell, per fragment, the hidden
   * side of a solid from its visible side.
   */
  vtkGetMacro(Orientation, int);

  /**
   * Whether the solid's pieces overlap: more than one in SSAO_OVERLAPPING_HITS_DIVISOR of
   * the thickness rays, cast inward from the surface, meet a side facing against them (a
   * piece entered from inside the solid: overlapping spheres appended into one dataset, a
   * surface that cuts itself). Behind the nearest hidden side of such a solid there may be
   * more of it, so vtkSSAORenderPass does not take the space there for open. False for a
   * shell, and for a consistently wound solid with voids (a void's wall faces along the ray
   * that leaves the solid through it).
   */
  vtkGetMacro(Overlapping, bool);

  ///@{
  /**
   * Totals over the blocks of the last Classify(): edges used by one polygon only (boundary),
   * by three or more (non-manifold, closed or not), by two or more not as often in one
   * direction as in the other (inconsistent), and the vertex and line cells.
   */
  vtkGetMacro(BoundaryEdges, long long);
  vtkGetMacro(NonManifoldEdges, long long);
  vtkGetMacro(InconsistentEdges, long long);
  vtkGetMacro(VertexAndLineCells, long long);
  ///@}

  ///@{
  /**
   * Per leaf block of the last Classify(), in the order of a composite dataset's iterator
   * (one block for a vtkPolyData; empty leaves are left out).
   */
  int GetNumberOfBlocks() const { return static_cast<int>(this->Blocks.size()); }
  bool GetBlockSolid(int block) const;
  double GetBlockThickness(int block) const;
  ///@}

  ///@{
  /**
   * Number of sample points of the thickness estimate. Default 256, range [1, 65536].
   */
  vtkSetClampMacro(ThicknessSamples, int, 1, 65536);
  vtkGetMacro(ThicknessSamples, int);
  ///@}

protected:
  vtkSSAOSurfaceClassifier() = default;
  ~vtkSSAOSurfaceClassifier() override = default;

  bool Solid = false;
  double Thickness = 0.0;
  int Orientation = 0;
  bool Overlapping = false;
  long long BoundaryEdges = 0;
  long long NonManifoldEdges = 0;
  long long InconsistentEdges = 0;
  long long VertexAndLineCells = 0;
  int ThicknessSamples = 256;

private:
  vtkSSAOSurfaceClassifier(const vtkSSAOSurfaceClassifier&) = delete;
  void operator=(const vtkSSAOSurfaceClassifier&) = delete;

  struct Block
  {
    bool Solid;
    double Thickness;
    int Orientation; // +1 outward, -1 inward, 0 shell
    bool Overlapping;
  };
  std::vector<Block> Blocks;
  Block ClassifyPolyData(vtkPolyData* polyData);
};

#endif
