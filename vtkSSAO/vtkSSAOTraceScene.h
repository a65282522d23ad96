// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSSAOTraceScene
 * @brief   the ray-traced refinement's scene: the opaque props' triangles and a bounding-volume
 *          hierarchy over them, in two GPU textures
 *
 * Private to the vtkSSAO module (not installed, not wrapped): vtkSSAORenderPass holds one and
 * its tracer stages (vtkSSAORenderPassTracer.cxx) read its textures. The triangles are taken in
 * world coordinates from the view's opaque surface actors (as their polydata mappers draw the
 * polygons and strips), stored relative to the scene's centre so that 32-bit floats keep the
 * precision and in units of a power of two near its size (GetUnit) so that the tracer's
 * products of lengths stay in float range at any scale, and ordered by a hierarchy built top down
 * with the binned surface area heuristic (Wald, "On fast Construction of SAH-based Bounding Volume
 * Hierarchies", IEEE Symposium on Interactive Ray Tracing 2007). The layout of both textures is the
 * one vtkSSAOTraceLib.glsl reads: rows of 2^SSAO_TRACE_TEXTURE_WIDTH_LOG2 RGBA32F texels; a node is
 * 2 texels (bounds, and in their w the first child or first triangle and the triangle count), a
 * triangle 3 (a vertex and two edges).
 *
 * The scene is rebuilt only when a prop, its matrix or its data changed since the last build.
 */
#ifndef vtkSSAOTraceScene_h
#define vtkSSAOTraceScene_h

#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkType.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

VTK_ABI_NAMESPACE_BEGIN
class vtkObject;
class vtkOpenGLRenderWindow;
class vtkRenderState;
class vtkWindow;
VTK_ABI_NAMESPACE_END

/**
 * The power of two nearest to a length (in the log), as the unit in which the shaders see
 * lengths of that order: dividing by it is exact, and lengths of that order become about 1.
 * 1 for a length that is not finite and positive.
 */
inline double vtkSSAOLengthUnit(double length)
{
  return std::isfinite(length) && length > 0.0 ? std::exp2(std::round(std::log2(length))) : 1.0;
}

class vtkSSAOTraceScene
{
public:
  /**
   * Brings the scene up to date with the render state's props, in the context of renWin.
   * Returns true when every opaque prop of the view is held, so that rays traced against the
   * scene see all that the view's opaque pass drew: false when a prop is drawn by a mapper
   * whose output is not its input's triangles (impostors, glyphs), when the view has no
   * triangle or more than the textures hold, or when the upload failed (warnings go to owner).
   */
  bool Update(const vtkRenderState* s, vtkOpenGLRenderWindow* renWin, vtkObject* owner);

  /// Frees the textures and forgets what they were built from (the build count stays).
  void ReleaseGraphicsResources(vtkWindow* w);

  /// Drops the textures without a GL call (their context is gone).
  void Reset();

  /// Not traceable until the props change (the tracer's programs could not be built).
  void Disable() { this->Traceable = false; }

  ///@{
  /// The node and triangle textures (null before a successful build).
  vtkTextureObject* GetNodes() const { return this->Nodes; }
  vtkTextureObject* GetTriangleTexels() const { return this->TriangleTexels; }
  ///@}

  /// The scene's centre in world coordinates: the stored triangles are relative to it.
  const glm::dvec3& GetOrigin() const { return this->Origin; }
  /// The stored triangles' unit of length, world units (vtkSSAOLengthUnit of the diagonal).
  double GetUnit() const { return this->Unit; }
  /// The length of the triangles' bounding box diagonal.
  double GetDiagonal() const { return this->Diagonal; }
  /// Triangles held.
  std::size_t GetTriangles() const { return this->Triangles; }
  /// GPU memory of both textures, in bytes.
  vtkIdType GetBytes() const;
  /// How many times the scene was built since the object was made (tests read it).
  int GetBuildCount() const { return this->Builds; }

private:
  // fills Triangles, Origin, Unit, Diagonal and the textures from world-space vertices (3 a
  // triangle)
  bool Build(
    const std::vector<glm::dvec3>& vertices, vtkOpenGLRenderWindow* renWin, vtkObject* owner);

  std::vector<std::uintptr_t> Key; // props, their data and the data's MTimes
  std::vector<double> Matrices;    // the props' matrices
  bool Traceable = false;          // every opaque prop of the view is held
  std::size_t Triangles = 0;
  glm::dvec3 Origin = glm::dvec3(0.0);
  double Unit = 1.0;
  double Diagonal = 0.0;
  int Builds = 0;
  vtkSmartPointer<vtkTextureObject> Nodes;
  vtkSmartPointer<vtkTextureObject> TriangleTexels;
};

#endif
