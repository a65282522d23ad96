//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: view z of the pixels that props drawn by other than polydata mappers (image
// slices, for instance) covered in the G-buffer: they wrote colour and depth, but no normal
// and no view z. Their z comes from the depth buffer, inverting the projection (far less
// precise than the mappers' own z at extreme near/far ratios, but these props have no other).
// Runs only when the scene holds such props; writes the view-z target, discards elsewhere.
//
// With SSAO_RESOLVE_NORMALS (vtkSSAORenderPass::DepthOnly: no mapper wrote anything but
// colour and depth) every covered pixel is resolved, and its normal is rebuilt here too, once,
// for the estimator, the denoiser and the upsampling alike: the cross product of the position
// differences to the horizontal and the vertical neighbour, each taken on the side closer in
// depth (not across a depth discontinuity), and written to the normal target.
//=========================================================================

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Settings

//VTK::SSAO::Common

uniform sampler2D depthTex;
uniform sampler2D normalTex;
uniform ivec2 size;
// view z = dot(N, q) / dot(D, q), q = (x, y, depth, 1): the z and w rows of the inverse
// projection, rewritten on the CPU in terms of pixel coordinates and depth
uniform vec4 viewZNumerator;
uniform vec4 viewZDenominator;

#ifdef SSAO_RESOLVE_NORMALS
// x and y view coordinates of a pixel centre at view z: the inverse projection's x and y rows,
// as viewZNumerator (x = dot(xRow, q) / dot(D, q), likewise y)
uniform vec4 viewXNumerator;
uniform vec4 viewYNumerator;
uniform int parallelProjection; // the viewer's direction is +z everywhere, not towards -p

// view-space position of pixel pix's centre from its depth d
vec3 resolvedPosition(ivec2 pix, float d)
{
  vec4 q = vec4(vec2(pix) + 0.5, d, 1.0);
  float w = dot(viewZDenominator, q);
  return vec3(dot(viewXNumerator, q), dot(viewYNumerator, q), dot(viewZNumerator, q)) / w;
}

// difference of positions along one axis at p (ssaoCloserDifference), forward f, backward b
vec3 resolvedDifference(ivec2 f, ivec2 b, vec3 p)
{
  float df = texelFetch(depthTex, f, 0).r;
  float db = texelFetch(depthTex, b, 0).r;
  return ssaoCloserDifference(
    resolvedPosition(f, df) - p, df < 1.0, p - resolvedPosition(b, db), db < 1.0);
}
#endif

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  float d = texelFetch(depthTex, pix, 0).r;
#ifdef SSAO_RESOLVE_NORMALS
  if (d >= 1.0)
  {
    discard;
  }
  vec3 p = resolvedPosition(pix, d);
  ivec2 maxPix = size - ivec2(1);
  vec3 dx = resolvedDifference(min(pix + ivec2(1, 0), maxPix), max(pix - ivec2(1, 0), ivec2(0)), p);
  vec3 dy = resolvedDifference(min(pix + ivec2(0, 1), maxPix), max(pix - ivec2(0, 1), ivec2(0)), p);
  vec3 n = cross(dx, dy);
  // facing the viewer (a zero normal encodes to "no normal": the AO shader rebuilds its own)
  vec3 towardsEye = parallelProjection != 0 ? vec3(0.0, 0.0, 1.0) : -p;
  gl_FragData[0] = vec4(p.z, 0.0, 0.0, 1.0);
  gl_FragData[1] = vec4(ssaoEncodeNormal(dot(n, towardsEye) < 0.0 ? -n : n), 0.0, 1.0);
#else
  if (d >= 1.0 || ssaoWrittenByPolyData(texelFetch(normalTex, pix, 0).rg))
  {
    discard;
  }
  vec4 q = vec4(vec2(pix) + 0.5, d, 1.0);
  gl_FragData[0] = vec4(dot(viewZNumerator, q) / dot(viewZDenominator, q), 0.0, 0.0, 1.0);
#endif
}
