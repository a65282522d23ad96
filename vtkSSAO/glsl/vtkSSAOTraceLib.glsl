// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: rays against the opaque props' triangles, for the ray-traced refinement. The
// triangles (world coordinates relative to the scene's centre) and a bounding-volume hierarchy
// over them live in two RGBA32F textures, built on the CPU (vtkSSAORenderPassTracer.cxx),
// texel i of each at (i mod 2^SSAO_TRACE_TEXTURE_WIDTH_LOG2, i / 2^...):
// - bvhNodes, 2 texels per node: (box min, a) and (box max, count). A leaf has count > 0
//   triangles from index a on; an inner node has count 0 and its two children at a, a + 1.
//   Indices are stored as floats, exact below 2^24.
// - bvhTriangles, 3 texels per triangle: v0, v1 - v0, v2 - v0.
// The traversal is the usual stack-based one (nearest child first, the other pushed), with the
// ray's segment shortened to the nearest hit so far (closest hit), or ended at the first hit
// (any hit, the visibility rays of the AO).
//=========================================================================

uniform sampler2D bvhNodes;
uniform sampler2D bvhTriangles;

// Texel i of one of the two textures.
vec4 ssaoTexel(sampler2D tex, int i)
{
  const int mask = (1 << SSAO_TRACE_TEXTURE_WIDTH_LOG2) - 1;
  return texelFetch(tex, ivec2(i & mask, i >> SSAO_TRACE_TEXTURE_WIDTH_LOG2), 0);
}

// Entry distance of the segment o + t d, t in [0, tmax], into the box [lo, hi] (the slab
// test, with invD = 1 / d), or -1 when it misses the box.
float ssaoEnterBox(vec3 lo, vec3 hi, vec3 o, vec3 invD, float tmax)
{
  vec3 t0 = (lo - o) * invD;
  vec3 t1 = (hi - o) * invD;
  vec3 near = min(t0, t1);
  vec3 far = max(t0, t1);
  float enter = max(max(near.x, near.y), max(near.z, 0.0));
  float leave = min(min(far.x, far.y), min(far.z, tmax));
  return enter <= leave ? enter : -1.0;
}

// The triangles are widened by this much in barycentric units: the test below is not
// watertight, and a ray through the edge two triangles share could otherwise miss both in
// float arithmetic (a pixel on a diagonal of a plane's quads did, for its primary hit).
const float ssaoEdgeTolerance = 1e-5;

// Distance t in (0, tmax] at which o + t d crosses triangle i, either face, or -1
// (Moller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", JGT 2(1), 1997).
float ssaoHitTriangle(int i, vec3 o, vec3 d, float tmax)
{
  vec3 v0 = ssaoTexel(bvhTriangles, 3 * i).xyz;
  vec3 e1 = ssaoTexel(bvhTriangles, 3 * i + 1).xyz;
  vec3 e2 = ssaoTexel(bvhTriangles, 3 * i + 2).xyz;
  vec3 p = cross(d, e2);
  float det = dot(e1, p);
  if (det == 0.0)
  {
    return -1.0; // the ray lies in the triangle's plane
  }
  float inv = 1.0 / det;
  vec3 s = o - v0;
  float u = dot(s, p) * inv;
  vec3 q = cross(s, e1);
  float v = dot(d, q) * inv;
  float t = dot(e2, q) * inv;
  return u >= -ssaoEdgeTolerance && v >= -ssaoEdgeTolerance && u + v <= 1.0 + ssaoEdgeTolerance &&
      t > 0.0 && t <= tmax
    ? t
    : -1.0;
}

// Unit normal of triangle i (the side is the caller's to choose).
vec3 ssaoTriangleNormal(int i)
{
  return normalize(
    cross(ssaoTexel(bvhTriangles, 3 * i + 1).xyz, ssaoTexel(bvhTriangles, 3 * i + 2).xyz));
}

// The first triangle o + t d meets for t in (0, tmax]: its distance, or -1 when none; the
// triangle's index in `hit`. With closest false, any triangle in the segment (the first one
// found) ends the search.
float ssaoTrace(vec3 o, vec3 d, float tmax, bool closest, out int hit)
{
  // (a zero direction component would make 0 * inf in the slab test)
  vec3 safe = vec3(abs(d.x) < 1e-20 ? 1e-20 : d.x, abs(d.y) < 1e-20 ? 1e-20 : d.y,
    abs(d.z) < 1e-20 ? 1e-20 : d.z);
  vec3 invD = 1.0 / safe;
  float best = tmax;
  hit = -1;
  if (ssaoEnterBox(ssaoTexel(bvhNodes, 0).xyz, ssaoTexel(bvhNodes, 1).xyz, o, invD, best) < 0.0)
  {
    return -1.0;
  }
  int stack[SSAO_TRACE_STACK];
  int top = 0;
  int node = 0;
  while (node >= 0)
  {
    vec4 lo = ssaoTexel(bvhNodes, 2 * node);
    vec4 hi = ssaoTexel(bvhNodes, 2 * node + 1);
    int count = int(hi.w);
    int first = int(lo.w);
    int next = -1;
    if (count > 0)
    {
      for (int k = first; k < first + count; ++k)
      {
        float t = ssaoHitTriangle(k, o, d, best);
        if (t > 0.0)
        {
          best = t;
          hit = k;
        }
      }
      if (hit >= 0 && !closest)
      {
        return best;
      }
    }
    else
    {
      float tl = ssaoEnterBox(ssaoTexel(bvhNodes, 2 * first).xyz,
        ssaoTexel(bvhNodes, 2 * first + 1).xyz, o, invD, best);
      float tr = ssaoEnterBox(ssaoTexel(bvhNodes, 2 * first + 2).xyz,
        ssaoTexel(bvhNodes, 2 * first + 3).xyz, o, invD, best);
      if (tl >= 0.0 && tr >= 0.0)
      {
        // the nearer child next, the other one later (the builder bounds the depth, so the
        // stack holds every pushed node)
        next = tl <= tr ? first : first + 1;
        stack[top++] = tl <= tr ? first + 1 : first;
      }
      else
      {
        next = tl >= 0.0 ? first : (tr >= 0.0 ? first + 1 : -1);
      }
    }
    if (next < 0)
    {
      next = top > 0 ? stack[--top] : -1;
    }
    node = next;
  }
  return hit >= 0 ? best : -1.0;
}
