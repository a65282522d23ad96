// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: the G-buffer in view space, shared by the occlusion estimators. View space is
// VTK's: camera at the origin (perspective) looking down -z, so a larger z is closer to the
// camera.
//=========================================================================

uniform sampler2D depthTex;
uniform sampler2D viewZTex;  // linear view z of the G-buffer, ssaoFarViewZ on background
uniform sampler2D normalTex;
uniform mat4 projMatrix;     // view -> clip, OpenGL convention (column-major)
uniform ivec2 size;          // G-buffer size in pixels

// Resolution of the AO targets: SSAO_SCALE G-buffer pixels per AO pixel along each axis, 1
// (full resolution, the default) or 2 (HalfResolution). AO pixel a is the occlusion of its
// block's lower-left G-buffer pixel SSAO_SCALE a, whose position and normal also guide the
// denoiser and the upsampling in the composite.
#ifndef SSAO_SCALE
#define SSAO_SCALE 1
#endif

ivec2 ssaoAOSize()
{
  return (size + (SSAO_SCALE - 1)) / SSAO_SCALE;
}

ivec2 ssaoGBufferPixel(ivec2 a)
{
  return min(a * SSAO_SCALE, size - ivec2(1));
}

// Scene view z at integer pixel p.
float ssaoSceneZ(ivec2 p)
{
  return texelFetch(viewZTex, p, 0).r;
}

// View-space position of the point with view z at pixel coordinates `pixel`, inverting the
// projection's x and y rows for the known z: clip.x = P00 x + P02 z + P03 and
// clip.w = P32 z + P33, so x = (ndc.x clip.w - P02 z - P03) / P00 (y alike). Perspective and
// parallel projections alike (P32 = -1, P33 = 0, or P32 = 0, P33 = 1), off-axis too.
vec3 ssaoViewPosition(vec2 pixel, float z)
{
  vec2 ndc = 2.0 * pixel / vec2(size) - 1.0;
  float w = projMatrix[2][3] * z + projMatrix[3][3];
  vec2 xy = (ndc * w - vec2(projMatrix[2][0], projMatrix[2][1]) * z -
              vec2(projMatrix[3][0], projMatrix[3][1])) / vec2(projMatrix[0][0], projMatrix[1][1]);
  return vec3(xy, z);
}

// True for a parallel projection (projMatrix[3][3] is 1 then, 0 for a perspective one).
bool ssaoParallel()
{
  return projMatrix[3][3] > 0.5;
}

// Screen-space gradient of P's tangent plane (normal n), per pixel, in the units of
// ssaoPushBack: of 1/z for a perspective projection, of -z for a parallel one. With
// X = (z alpha(s) + beta(s), z) (ssaoViewPosition, alpha and beta affine in the pixel s), the
// plane n . X = n . p reads z A(s) = B(s), A = n.xy . alpha + n.z, B = n . p - n.xy . beta.
// Perspective (beta constant, P32 = -1): 1/z = A / B, gradient n.xy 2 P32 / (size diag B);
// parallel (alpha constant, P33 = 1): z = B / A, -z of gradient n.xy 2 P33 / (size diag A).
// Unbounded (capped) when the plane is seen edge-on: nothing behind its pixels is known then.
vec2 ssaoPlaneGradient(vec3 n, vec3 p)
{
  vec2 diag = vec2(projMatrix[0][0], projMatrix[1][1]);
  float d = ssaoParallel()
    ? n.z - n.x * projMatrix[2][0] / projMatrix[0][0] - n.y * projMatrix[2][1] / projMatrix[1][1]
    : dot(n, p);
  d = d >= 0.0 ? max(d, 1e-30) : min(d, -1e-30);
  vec2 g = n.xy * (2.0 * (projMatrix[2][3] + projMatrix[3][3])) / (vec2(size) * diag * d);
  return clamp(g, -1e30, 1e30);
}

// Half-texel change of P's tangent plane in screen space, a slope-scaled bias: the scene z at
// a texel centre is compared with a sample up to half a texel away, so by at most half the
// gradient's components. Infinite when the plane is seen edge-on.
float ssaoHalfTexelSlope(vec3 n, vec3 p)
{
  vec2 g = ssaoPlaneGradient(n, p);
  return 0.5 * (abs(g.x) + abs(g.y));
}

// The push-back of a scene z by the half-texel slope s, as the linear-fractional map
// z' = (z - push.y) / (1 + push.x z): perspective, -1/z' = -1/z - s gives push = (s, 0), and
// 1 + s z <= 0 means "pushed beyond infinity"; parallel, z' = z - s gives push = (0, s).
// Kept as a fraction so that the loop compares without dividing.
vec2 ssaoPushBack(float slope)
{
  return ssaoParallel() ? vec2(0.0, slope) : vec2(slope, 0.0);
}

// Direction from P towards the eye.
vec3 ssaoViewDirection(vec3 p)
{
  return ssaoParallel() ? vec3(0.0, 0.0, 1.0) : normalize(-p);
}

// Position difference along one axis at P (pixel pix): towards the forward or the backward
// neighbour, whichever is closer in depth (not across a depth discontinuity); a background
// neighbour is never used, and with both background the difference is zero.
vec3 ssaoDifference(ivec2 forward, ivec2 backward, vec3 p)
{
  float zf = ssaoSceneZ(forward);
  float zb = ssaoSceneZ(backward);
  vec3 df = ssaoViewPosition(vec2(forward) + 0.5, zf) - p;
  vec3 db = p - ssaoViewPosition(vec2(backward) + 0.5, zb);
  return ssaoCloserDifference(df, !ssaoIsFar(zf), db, !ssaoIsFar(zb));
}

// Normal from the G-buffer's positions, for pixels whose mapper did not provide one: the
// cross product of the position differences along x and y.
vec3 ssaoNormalFromDepth(ivec2 pix, vec3 p)
{
  ivec2 maxPix = size - ivec2(1);
  vec3 dx = ssaoDifference(min(pix + ivec2(1, 0), maxPix), max(pix - ivec2(1, 0), ivec2(0)), p);
  vec3 dy = ssaoDifference(min(pix + ivec2(0, 1), maxPix), max(pix - ivec2(0, 1), ivec2(0)), p);
  vec3 n = cross(dx, dy);
  float len = length(n);
  if (!(len > 0.0) || len > 1e30)
  {
    return ssaoViewDirection(p);
  }
  n /= len;
  return dot(n, ssaoViewDirection(p)) < 0.0 ? -n : n;
}

// The shaded point at pixel pix: its view-space position and unit normal (the mapper's, or
// rebuilt from positions). False on background, and on pixels without a view z (which the
// resolve step did not get to): no AO there.
bool ssaoShadingPoint(ivec2 pix, out vec3 p, out vec3 n)
{
  float z = ssaoSceneZ(pix);
  if (texelFetch(depthTex, pix, 0).r >= 1.0 || ssaoIsFar(z))
  {
    return false;
  }
  p = ssaoViewPosition(vec2(pix) + 0.5, z);
  vec2 enc = texelFetch(normalTex, pix, 0).rg;
  // (an if, not a ?: select, so that the rebuilt normal costs only where it is used)
  if (ssaoHasNormal(enc))
  {
    n = ssaoDecodeNormal(enc);
  }
  else
  {
    n = ssaoNormalFromDepth(pix, p);
  }
  return true;
}

// The shaded point of this fragment of an estimator's pass on the AO grid: its AO pixel
// (texCoord is at its centre), its G-buffer pixel, position and normal (ssaoShadingPoint).
// False on background.
bool ssaoFragmentShadingPoint(out ivec2 aoPix, out ivec2 pix, out vec3 p, out vec3 n)
{
  aoPix = ivec2(texCoord * vec2(ssaoAOSize()));
  pix = ssaoGBufferPixel(aoPix);
  return ssaoShadingPoint(pix, p, n);
}
