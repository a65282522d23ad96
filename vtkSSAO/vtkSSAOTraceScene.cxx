// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAOTraceScene.cxx: the ray-traced refinement's triangles and their bounding-volume
// hierarchy (vtkSSAOTraceScene.h), gathered from the view's props and uploaded as textures.
#include "vtkSSAOTraceScene.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSetMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkTriangleFilter.h"
#include "vtkVolume.h"
#include VTKSSAO_GL_HEADER

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

namespace
{
// The polydata an actor's mapper draws as triangles, or false when the actor is drawn by a
// mapper the tracer cannot follow (impostors, glyphs, point sprites: what they draw is not the
// input's triangles).
bool TracedData(vtkActor* actor, std::vector<vtkPolyData*>& data)
{
  vtkMapper* mapper = actor->GetMapper();
  if (auto* dsMapper = vtkDataSetMapper::SafeDownCast(mapper))
  {
    mapper = dsMapper->GetPolyDataMapper(); // the surface it extracted, once it has rendered
  }
  if (!mapper)
  {
    return false;
  }
  // the polydata mapper itself, or a composite one (whose blocks it draws with polydata
  // mappers): not their subclasses that draw something else (sphere and stick impostors,
  // point gaussians)
  const std::string name = mapper->GetClassName();
  // (by name: vtkCompositePolyDataMapper2 is deprecated from VTK 9.3 on, where
  // vtkCompositePolyDataMapper takes its place)
  if (name != "vtkOpenGLPolyDataMapper" && !mapper->IsA("vtkCompositePolyDataMapper2") &&
    !mapper->IsA("vtkCompositePolyDataMapper"))
  {
    return false;
  }
  vtkDataObject* input = mapper->GetInputDataObject(0, 0);
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    data.push_back(poly);
    return true;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    return false;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* leaf = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!leaf)
    {
      return false;
    }
    data.push_back(leaf);
  }
  return true;
}

// Bounding-volume hierarchy over triangles, built top down with the surface area heuristic
// evaluated in bins (Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies",
// IEEE Symposium on Interactive Ray Tracing 2007). Layout as vtkSSAOTraceLib.glsl reads it.
class HierarchyBuilder
{
public:
  // triangles: 9 floats each
  explicit HierarchyBuilder(const std::vector<float>& triangles)
    : Triangles(triangles)
  {
    const std::size_t n = triangles.size() / 9;
    this->Lo.resize(n);
    this->Hi.resize(n);
    this->Centre.resize(n);
    this->Order.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const float* t = &triangles[9 * i];
      glm::vec3 a(t[0], t[1], t[2]);
      glm::vec3 b(t[3], t[4], t[5]);
      glm::vec3 c(t[6], t[7], t[8]);
      this->Lo[i] = glm::min(a, glm::min(b, c));
      this->Hi[i] = glm::max(a, glm::max(b, c));
      this->Centre[i] = 0.5f * (this->Lo[i] + this->Hi[i]);
      this->Order[i] = static_cast<int>(i);
    }
  }

  // Nodes (8 floats each) and triangle texels (12 floats each: v0, e1, e2, in leaf order).
  void Build(std::vector<float>& nodes, std::vector<float>& texels)
  {
    struct Task
    {
      int Node;
      int Begin;
      int End;
      int Depth;
    };
    nodes.assign(8, 0.f);
    std::vector<Task> tasks{ { 0, 0, static_cast<int>(this->Order.size()), 1 } };
    while (!tasks.empty())
    {
      const Task task = tasks.back();
      tasks.pop_back();
      glm::vec3 lo(std::numeric_limits<float>::max());
      glm::vec3 hi(-std::numeric_limits<float>::max());
      glm::vec3 clo = lo;
      glm::vec3 chi = hi;
      for (int k = task.Begin; k < task.End; ++k)
      {
        const int i = this->Order[k];
        lo = glm::min(lo, this->Lo[i]);
        hi = glm::max(hi, this->Hi[i]);
        clo = glm::min(clo, this->Centre[i]);
        chi = glm::max(chi, this->Centre[i]);
      }
      float* node = &nodes[8 * static_cast<std::size_t>(task.Node)];
      node[0] = lo.x;
      node[1] = lo.y;
      node[2] = lo.z;
      node[4] = hi.x;
      node[5] = hi.y;
      node[6] = hi.z;
      const int count = task.End - task.Begin;
      const int mid = count > SSAO_TRACE_LEAF_SIZE && task.Depth < SSAO_TRACE_STACK - 1
        ? this->Split(task.Begin, task.End, clo, chi)
        : task.Begin;
      if (mid == task.Begin)
      {
        node = &nodes[8 * static_cast<std::size_t>(task.Node)];
        node[3] = static_cast<float>(task.Begin); // leaf: its triangles, in Order
        node[7] = static_cast<float>(count);
        continue;
      }
      const int left = static_cast<int>(nodes.size() / 8);
      nodes.resize(nodes.size() + 16, 0.f);
      node = &nodes[8 * static_cast<std::size_t>(task.Node)];
      node[3] = static_cast<float>(left);
      node[7] = 0.f;
      tasks.push_back({ left, task.Begin, mid, task.Depth + 1 });
      tasks.push_back({ left + 1, mid, task.End, task.Depth + 1 });
    }
    texels.resize(12 * this->Order.size());
    for (std::size_t k = 0; k < this->Order.size(); ++k)
    {
      const float* t = &this->Triangles[9 * static_cast<std::size_t>(this->Order[k])];
      float* out = &texels[12 * k];
      for (int c = 0; c < 3; ++c)
      {
        out[c] = t[c];
        out[4 + c] = t[3 + c] - t[c];
        out[8 + c] = t[6 + c] - t[c];
      }
      out[3] = out[7] = out[11] = 0.f;
    }
  }

private:
  static float Area(const glm::vec3& lo, const glm::vec3& hi)
  {
    const glm::vec3 e = glm::max(hi - lo, glm::vec3(0.f));
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }

  // Partitions Order[begin, end) and returns the first index of the right half, or begin for
  // a leaf (no split is cheaper than intersecting every triangle).
  int Split(int begin, int end, const glm::vec3& clo, const glm::vec3& chi)
  {
    constexpr int Bins = 16;
    const glm::vec3 extent = chi - clo;
    const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const int count = end - begin;
    if (!(extent[axis] > 0.f))
    {
      // coincident centres: halve the run, so that leaves stay small
      return count > 2 * SSAO_TRACE_LEAF_SIZE ? begin + count / 2 : begin;
    }
    struct Bin
    {
      glm::vec3 Lo = glm::vec3(std::numeric_limits<float>::max());
      glm::vec3 Hi = glm::vec3(-std::numeric_limits<float>::max());
      int Count = 0;
    };
    Bin bins[Bins];
    const float scale = Bins / extent[axis];
    auto binOf = [&](int i)
    { return std::min(Bins - 1, static_cast<int>((this->Centre[i][axis] - clo[axis]) * scale)); };
    for (int k = begin; k < end; ++k)
    {
      const int i = this->Order[k];
      Bin& bin = bins[binOf(i)];
      bin.Lo = glm::min(bin.Lo, this->Lo[i]);
      bin.Hi = glm::max(bin.Hi, this->Hi[i]);
      ++bin.Count;
    }
    // cost of splitting after bin s: area-weighted counts of both sides
    float rightCost[Bins] = {};
    Bin acc;
    for (int s = Bins - 1; s > 0; --s)
    {
      acc.Lo = glm::min(acc.Lo, bins[s].Lo);
      acc.Hi = glm::max(acc.Hi, bins[s].Hi);
      acc.Count += bins[s].Count;
      rightCost[s] = acc.Count ? acc.Count * Area(acc.Lo, acc.Hi) : 0.f;
    }
    acc = Bin();
    float best = std::numeric_limits<float>::max();
    int bestSplit = -1;
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (int s = 1; s < Bins; ++s)
    {
      acc.Lo = glm::min(acc.Lo, bins[s - 1].Lo);
      acc.Hi = glm::max(acc.Hi, bins[s - 1].Hi);
      acc.Count += bins[s - 1].Count;
      lo = glm::min(lo, acc.Lo);
      hi = glm::max(hi, acc.Hi);
      const float cost = (acc.Count ? acc.Count * Area(acc.Lo, acc.Hi) : 0.f) + rightCost[s];
      if (acc.Count > 0 && acc.Count < count && cost < best)
      {
        best = cost;
        bestSplit = s;
      }
    }
    if (bestSplit < 0)
    {
      return count > 2 * SSAO_TRACE_LEAF_SIZE ? begin + count / 2 : begin;
    }
    // a leaf costs count intersections over the node's area; a split one traversal step
    // (about one intersection) plus its children's
    for (int s = 0; s < Bins; ++s)
    {
      lo = glm::min(lo, bins[s].Lo);
      hi = glm::max(hi, bins[s].Hi);
    }
    const float area = Area(lo, hi);
    if (area > 0.f && count <= 2 * SSAO_TRACE_LEAF_SIZE && 1.f + best / area >= count)
    {
      return begin;
    }
    auto middle = std::partition(this->Order.begin() + begin, this->Order.begin() + end,
      [&](int i) { return binOf(i) < bestSplit; });
    return static_cast<int>(middle - this->Order.begin());
  }

  const std::vector<float>& Triangles;
  std::vector<glm::vec3> Lo;
  std::vector<glm::vec3> Hi;
  std::vector<glm::vec3> Centre;
  std::vector<int> Order;
};
}

//------------------------------------------------------------------------------
void vtkSSAOTraceScene::ReleaseGraphicsResources(vtkWindow* w)
{
  for (vtkTextureObject* tex : { this->Nodes.GetPointer(), this->TriangleTexels.GetPointer() })
  {
    if (tex)
    {
      tex->ReleaseGraphicsResources(w);
    }
  }
  this->Reset();
}

//------------------------------------------------------------------------------
void vtkSSAOTraceScene::Reset()
{
  const int builds = this->Builds;
  *this = vtkSSAOTraceScene();
  this->Builds = builds;
}

//------------------------------------------------------------------------------
vtkIdType vtkSSAOTraceScene::GetBytes() const
{
  return static_cast<vtkIdType>(
    this->Nodes ? 16 * (this->Nodes->GetTuples() + this->TriangleTexels->GetTuples()) : 0);
}

//------------------------------------------------------------------------------
bool vtkSSAOTraceScene::Update(
  const vtkRenderState* s, vtkOpenGLRenderWindow* renWin, vtkObject* owner)
{
  std::vector<std::uintptr_t> key;
  std::vector<double> matrices;
  std::vector<std::pair<vtkActor*, vtkPolyData*>> parts;
  bool traceable = true;
  for (int i = 0; i < s->GetPropArrayCount() && traceable; ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    // 2D props are drawn over the image, volumes after the composite: neither is in the
    // opaque depth buffer the estimator reads, nor occludes here
    if (!prop->GetVisibility() || vtkActor2D::SafeDownCast(prop) || vtkVolume::SafeDownCast(prop))
    {
      continue;
    }
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (actor && !actor->HasOpaqueGeometry())
    {
      continue; // translucent: drawn after the composite, and does not occlude
    }
    if (!actor)
    {
      traceable = !prop->HasOpaqueGeometry();
      continue;
    }
    if (actor->GetProperty()->GetRepresentation() != VTK_SURFACE)
    {
      continue; // wireframe or points: lines occlude no rays; their pixels keep the estimate
    }
    std::vector<vtkPolyData*> data;
    traceable = TracedData(actor, data);
    // (the matrix by value: its MTime moves whenever the actor's does, a new colour too)
    vtkMatrix4x4* matrix = actor->GetMatrix();
    matrices.insert(matrices.end(), matrix->GetData(), matrix->GetData() + 16);
    key.push_back(reinterpret_cast<std::uintptr_t>(actor));
    for (vtkPolyData* poly : data)
    {
      key.insert(key.end(),
        { reinterpret_cast<std::uintptr_t>(poly), static_cast<std::uintptr_t>(poly->GetMTime()) });
      parts.emplace_back(actor, poly);
    }
  }
  key.push_back(traceable ? 1 : 0);
  if (!this->Key.empty() && key == this->Key && matrices == this->Matrices)
  {
    return this->Traceable;
  }
  this->ReleaseGraphicsResources(renWin);
  // (kept on failure too: a scene that cannot be traced is not tried again until it changes)
  this->Key = key;
  this->Matrices = matrices;
  if (!traceable || !renWin)
  {
    return false;
  }
  ++this->Builds;

  // the triangles in world coordinates (as the mappers draw the polygons and strips)
  std::vector<glm::dvec3> vertices;
  for (const auto& part : parts)
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(part.second);
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    triangles->Update();
    vtkPolyData* mesh = triangles->GetOutput();
    vtkMatrix4x4* m = part.first->GetMatrix();
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      for (vtkIdType k = 0; npts == 3 && k < 3; ++k)
      {
        double p[4] = { 0.0, 0.0, 0.0, 1.0 };
        mesh->GetPoint(ids[k], p);
        double q[4];
        m->MultiplyPoint(p, q);
        vertices.emplace_back(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
      }
    }
  }
  this->Traceable = this->Build(vertices, renWin, owner);
  return this->Traceable;
}

//------------------------------------------------------------------------------
bool vtkSSAOTraceScene::Build(
  const std::vector<glm::dvec3>& vertices, vtkOpenGLRenderWindow* renWin, vtkObject* owner)
{
  const std::size_t count = vertices.size() / 3;
  // (indices are stored as floats in the node texels: exact below 2^24; the textures have
  // at most GL_MAX_TEXTURE_SIZE rows, and the larger one is the hierarchy's: 2 texels for
  // each of at most 2 T - 1 nodes, against 3 per triangle)
  GLint maxRows = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxRows);
  const std::size_t maxTexels = static_cast<std::size_t>(std::max(0, maxRows))
    << SSAO_TRACE_TEXTURE_WIDTH_LOG2;
  if (count == 0 || 3 * count >= (1u << 24) || 4 * count > maxTexels)
  {
    if (count > 0)
    {
      vtkWarningWithObjectMacro(owner, << "The ray-traced refinement holds at most "
                                       << std::min<std::size_t>((1u << 24) / 3, maxTexels / 4)
                                       << " triangles here, the view has " << count
                                       << "; refining with the estimator instead.");
    }
    return false;
  }
  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& v : vertices)
  {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const glm::dvec3 origin = 0.5 * (lo + hi);
  const double unit = vtkSSAOLengthUnit(glm::length(hi - lo));
  std::vector<float> triangles(3 * vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    // relative, so that float keeps the precision; in units of about the scene's size
    const glm::dvec3 r = (vertices[i] - origin) / unit;
    triangles[3 * i + 0] = static_cast<float>(r.x);
    triangles[3 * i + 1] = static_cast<float>(r.y);
    triangles[3 * i + 2] = static_cast<float>(r.z);
  }
  std::vector<float> nodes;
  std::vector<float> texels;
  HierarchyBuilder(triangles).Build(nodes, texels);

  // rows of 2^SSAO_TRACE_TEXTURE_WIDTH_LOG2 RGBA32F texels, the last one padded
  const int width = 1 << SSAO_TRACE_TEXTURE_WIDTH_LOG2;
  auto upload = [&](std::vector<float>& values, vtkSmartPointer<vtkTextureObject>& tex)
  {
    const std::size_t n = values.size() / 4;
    const unsigned int rows = static_cast<unsigned int>((n + width - 1) / width);
    values.resize(4 * static_cast<std::size_t>(rows) * width, 0.f);
    tex = vtkSmartPointer<vtkTextureObject>::New();
    tex->SetContext(renWin);
    tex->SetMinificationFilter(vtkTextureObject::Nearest);
    tex->SetMagnificationFilter(vtkTextureObject::Nearest);
    return tex->Create2DFromRaw(width, rows, 4, VTK_FLOAT, values.data());
  };
  if (!upload(nodes, this->Nodes) || !upload(texels, this->TriangleTexels))
  {
    vtkWarningWithObjectMacro(owner, << "Could not upload the ray-traced refinement's " << count
                                     << " triangles; refining with the estimator instead.");
    for (vtkTextureObject* tex : { this->Nodes.GetPointer(), this->TriangleTexels.GetPointer() })
    {
      if (tex)
      {
        tex->ReleaseGraphicsResources(renWin);
      }
    }
    this->Nodes = nullptr;
    this->TriangleTexels = nullptr;
    return false;
  }
  this->Triangles = count;
  this->Origin = origin;
  this->Unit = unit;
  this->Diagonal = glm::length(hi - lo);
  return true;
}
