//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO, ray-traced refinement, once per still view: the surface point of every pixel that
// the AO rays start from, as the ray-traced reference defines it: where the ray through the
// pixel's centre meets the nearest triangle, with that triangle's (geometric) normal turned
// towards the viewer. The ray is not traced from the eye: only a short segment around the
// point the G-buffer holds (view z, rasterised at the same pixel centre), which keeps the
// hit precise at any distance. A pixel whose segment meets no triangle shows something the
// tracer does not hold (lines, points, a prop of another kind) and is marked invalid: the
// composite keeps the estimator's AO there.
// Writes the point (the scene's coordinates: relative to its centre, in its unit; w: 1 valid,
// 0 not) and the normal (world).
//=========================================================================

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Settings

//VTK::SSAO::Common

//VTK::SSAO::ViewSpace

//VTK::SSAO::Trace

uniform mat4 viewToScene;      // view -> the scene's coordinates (vtkSSAOTraceScene)
uniform float viewToSceneScale; // its scale: scene lengths per view length
uniform float searchLength;    // half length of the segment around the G-buffer's point (view)

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  float z = ssaoSceneZ(pix);
  gl_FragData[0] = vec4(0.0);
  gl_FragData[1] = vec4(0.0);
  if (ssaoIsFar(z))
  {
    return;
  }
  vec3 p = ssaoViewPosition(vec2(pix) + 0.5, z);
  vec3 view = ssaoParallel() ? vec3(0.0, 0.0, -1.0) : normalize(p); // eye -> point
  float search = searchLength + 1e-5 * abs(z);
  vec3 o = (viewToScene * vec4(p - search * view, 1.0)).xyz;
  vec3 d = normalize(mat3(viewToScene) * view);
  int hit;
  float t = ssaoTrace(o, d, 2.0 * search * viewToSceneScale, true, hit);
  if (t < 0.0)
  {
    return;
  }
  vec3 n = ssaoTriangleNormal(hit);
  n = dot(n, d) > 0.0 ? -n : n;
  gl_FragData[0] = vec4(o + t * d, 1.0);
  gl_FragData[1] = vec4(n, 0.0);
}
