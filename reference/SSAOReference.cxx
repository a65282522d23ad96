#include "SSAOReference.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"

#include "SSAOEmbree.h"
#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace SSAOReference
{
struct Tracer::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  glm::dvec3 Origin{ 0.0 }; // vertices are stored relative to the scene centre (float range)
  double Diagonal = 1.0;
  std::size_t Triangles = 0;

  ~Internals()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
    }
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }
};

namespace
{
// Roberts' R2 sequence: the generalised golden ratio in two dimensions, progressive (any
// prefix is well distributed), so sampling can stop at any count.
constexpr double Plastic = 1.32471795724474602596;
constexpr double R2a1 = 1.0 / Plastic;
constexpr double R2a2 = 1.0 / (Plastic * Plastic);

// A 32-bit integer hash (Wellons' "lowbias32") for the per-pixel rotation of the sequence.
std::uint32_t Hash(std::uint32_t x)
{
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// Orthonormal basis around a unit vector: Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 6(1), 2017.
void Basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b)
{
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}
}

Tracer::Tracer(vtkRenderer* renderer)
  : Impl(new Internals)
  , Renderer(renderer)
{
  // gather the triangles of the visible opaque actors, in world coordinates
  std::vector<glm::dvec3> vertices;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (!actor->GetVisibility() || !actor->GetMapper() ||
      actor->GetProperty()->GetOpacity() < 1.0)
    {
      continue;
    }
    actor->GetMapper()->Update();
    auto* input = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
    if (!input)
    {
      continue;
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(input);
    triangles->PassLinesOff();
    triangles->PassVertsOff();
    triangles->Update();
    vtkPolyData* mesh = triangles->GetOutput();
    vtkMatrix4x4* m = actor->GetMatrix();
    const vtkIdType* ids = nullptr;
    vtkIdType npts = 0;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      if (npts != 3)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        double p[4] = { 0, 0, 0, 1 };
        mesh->GetPoint(ids[k], p);
        double q[4];
        m->MultiplyPoint(p, q);
        vertices.emplace_back(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
      }
    }
  }
  this->Impl->Triangles = vertices.size() / 3;

  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& v : vertices)
  {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  if (!vertices.empty())
  {
    this->Impl->Origin = 0.5 * (lo + hi);
    this->Impl->Diagonal = std::max(glm::length(hi - lo), std::numeric_limits<double>::min());
  }

  this->Impl->Device = rtcNewDevice(nullptr);
  if (!this->Impl->Device)
  {
    throw std::runtime_error("Embree: rtcNewDevice failed");
  }
  this->Impl->Scene = rtcNewScene(this->Impl->Device);
  rtcSetSceneBuildQuality(this->Impl->Scene, RTC_BUILD_QUALITY_HIGH);
  if (!vertices.empty())
  {
    RTCGeometry geometry = rtcNewGeometry(this->Impl->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
      RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size()));
    auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX,
      0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), this->Impl->Triangles));
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
      const glm::dvec3 r = vertices[i] - this->Impl->Origin;
      v[3 * i + 0] = static_cast<float>(r.x);
      v[3 * i + 1] = static_cast<float>(r.y);
      v[3 * i + 2] = static_cast<float>(r.z);
      index[i] = static_cast<unsigned>(i);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(this->Impl->Scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(this->Impl->Scene);
}

Tracer::~Tracer() = default;

std::size_t Tracer::GetNumberOfTriangles() const
{
  return this->Impl->Triangles;
}

double Tracer::AmbientOcclusion(const double pw[3], const double nw[3], const Options& options,
  double* stdError, int* samples, std::uint32_t seed) const
{
  const glm::dvec3 n = glm::normalize(glm::dvec3(nw[0], nw[1], nw[2]));
  glm::dvec3 t;
  glm::dvec3 b;
  Basis(n, t, b);
  // Start rays a little off the surface: float vertices (relative to the scene centre) carry
  // errors of about 1e-7 of the scene size; 1e-5 R keeps the shift negligible against R.
  const double offset = 1e-6 * this->Impl->Diagonal + 1e-5 * options.Radius;
  const glm::dvec3 p = glm::dvec3(pw[0], pw[1], pw[2]) - this->Impl->Origin + offset * n;

  const std::uint32_t h = Hash(seed);
  const double s1 = (h & 0xffff) / 65536.0;
  const double s2 = (h >> 16) / 65536.0;
  EmbreeQuery query;
  int open = 0;
  int count = 0;
  double se = 0.0;
  const int batch = 32;
  while (count < options.MaxSamples)
  {
    for (int k = 0; k < batch; ++k, ++count)
    {
      double u = s1 + R2a1 * (count + 1);
      double w = s2 + R2a2 * (count + 1);
      u -= std::floor(u);
      w -= std::floor(w);
      // cosine-weighted direction (Malley's method)
      const double r = std::sqrt(u);
      const double phi = 2.0 * M_PI * w;
      const glm::dvec3 d =
        r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1.0 - u)) * n;
      RTCRay ray;
      ray.org_x = static_cast<float>(p.x);
      ray.org_y = static_cast<float>(p.y);
      ray.org_z = static_cast<float>(p.z);
      ray.dir_x = static_cast<float>(d.x);
      ray.dir_y = static_cast<float>(d.y);
      ray.dir_z = static_cast<float>(d.z);
      ray.tnear = 0.0f;
      ray.tfar = static_cast<float>(options.Radius);
      ray.mask = 0xffffffffU;
      ray.id = 0;
      ray.flags = 0;
      ray.time = 0.0f;
      query.Occluded(this->Impl->Scene, &ray);
      open += ray.tfar >= 0.0f ? 1 : 0; // rtcOccluded1 sets tfar to -inf on a hit
    }
    // Standard deviation of the Beta(open + 1, closed + 1) posterior: unlike the plain
    // binomial estimate it is not zero after a run of identical outcomes, so a pixel with a
    // small occluded fraction is not stopped early at AO = 1.
    const double a = open + 1.0;
    const double c = count - open + 1.0;
    se = std::sqrt(a * c / ((a + c) * (a + c) * (a + c + 1.0)));
    if (count >= options.MinSamples && se <= options.TargetStdError)
    {
      break;
    }
  }
  if (stdError)
  {
    *stdError = se;
  }
  if (samples)
  {
    *samples = count;
  }
  return static_cast<double>(open) / count;
}

Image Tracer::Render(int width, int height, const Options& options) const
{
  Image image;
  image.Width = width;
  image.Height = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  image.AO.assign(n, 1.0f);
  image.StdError.assign(n, 0.0f);
  image.Covered.assign(n, 0);
  image.Depth.assign(n, 0.0f);

  // world -> normalised device coordinates for this aspect, inverted in double precision
  vtkMatrix4x4* composite = this->Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1, 1);
  glm::dmat4 toNDC;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      toNDC[j][i] = composite->GetElement(i, j);
    }
  }
  const glm::dmat4 fromNDC = glm::inverse(toNDC);
  auto unproject = [&](double x, double y, double z) {
    const glm::dvec4 w = fromNDC * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(w) / w.w;
  };

  std::atomic<int> nextRow(0);
  std::atomic<std::int64_t> rays(0);
  auto work = [&]() {
    EmbreeQuery query;
    for (int y = nextRow++; y < height; y = nextRow++)
    {
      std::int64_t rowRays = 0;
      for (int x = 0; x < width; ++x)
      {
        const double nx = 2.0 * (x + 0.5) / width - 1.0;
        const double ny = 2.0 * (y + 0.5) / height - 1.0;
        const glm::dvec3 nearP = unproject(nx, ny, -1.0);
        const glm::dvec3 farP = unproject(nx, ny, 1.0);
        const glm::dvec3 o = nearP - this->Impl->Origin;
        const double length = glm::length(farP - nearP);
        const glm::dvec3 d = (farP - nearP) / length;
        RTCRayHit rh;
        rh.ray.org_x = static_cast<float>(o.x);
        rh.ray.org_y = static_cast<float>(o.y);
        rh.ray.org_z = static_cast<float>(o.z);
        rh.ray.dir_x = static_cast<float>(d.x);
        rh.ray.dir_y = static_cast<float>(d.y);
        rh.ray.dir_z = static_cast<float>(d.z);
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = static_cast<float>(length);
        rh.ray.mask = 0xffffffffU;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.ray.time = 0.0f;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        query.Intersect(this->Impl->Scene, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        {
          continue;
        }
        glm::dvec3 normal = glm::normalize(glm::dvec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
        if (glm::dot(normal, d) > 0.0)
        {
          normal = -normal; // the side facing the camera
        }
        const glm::dvec3 p = o + static_cast<double>(rh.ray.tfar) * d + this->Impl->Origin;
        const double pw[3] = { p.x, p.y, p.z };
        const double nw[3] = { normal.x, normal.y, normal.z };
        double se = 0.0;
        int samples = 0;
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        image.AO[i] = static_cast<float>(this->AmbientOcclusion(
          pw, nw, options, &se, &samples, static_cast<std::uint32_t>(i)));
        image.StdError[i] = static_cast<float>(se);
        image.Covered[i] = 1;
        image.Depth[i] = rh.ray.tfar;
        rowRays += samples;
      }
      rays += rowRays;
    }
  };
  const int threads = options.Threads > 0
    ? options.Threads
    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k)
  {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& thread : pool)
  {
    thread.join();
  }
  image.Rays = rays;
  return image;
}
}
