//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: view z of the pixels that props drawn by other than polydata mappers (image
// slices, for instance) covered in the G-buffer: they wrote colour and depth, but no normal
// and no view z. Their z comes from the depth buffer, inverting the projection (far less
// precise than the mappers' own z at extreme near/far ratios, but these props have no other).
// Runs only when the scene holds such props; writes the view-z target, discards elsewhere.
//=========================================================================

//VTK::Output::Dec

in vec2 texCoord;

//VTK::SSAO::Common

uniform sampler2D depthTex;
uniform sampler2D normalTex;
uniform ivec2 size;
// view z = dot(N, q) / dot(D, q), q = (x, y, depth, 1): the z and w rows of the inverse
// projection, rewritten on the CPU in terms of pixel coordinates and depth
uniform vec4 viewZNumerator;
uniform vec4 viewZDenominator;

void main()
{
  ivec2 pix = ivec2(texCoord * vec2(size));
  float d = texelFetch(depthTex, pix, 0).r;
  if (d >= 1.0 || ssaoWrittenByPolyData(texelFetch(normalTex, pix, 0).rg))
  {
    discard;
  }
  vec4 q = vec4(vec2(pix) + 0.5, d, 1.0);
  gl_FragData[0] = vec4(dot(viewZNumerator, q) / dot(viewZDenominator, q), 0.0, 0.0, 1.0);
}
