// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: view z of a fragment for mappers whose shader has no view-space position (unlit
// primitives): from the window coordinates, z = a * gl_FragCoord.z + b + c / gl_FragCoord.w + d.
// Perspective (VTK's clip w is -z): a = b = 0, c = 1/P32, d = -P33/P32, precise at any
// near/far ratio because 1/w is interpolated, not read from the depth range. Parallel (w = 1,
// depth linear in z): a = 2/P22, b = -(1 + P23)/P22, c = d = 0. Set by vtkSSAORenderPass.
//=========================================================================

uniform vec4 ssaoFragCoordToViewZ;

float ssaoFragmentViewZ()
{
  vec4 k = ssaoFragCoordToViewZ;
  return k.x * gl_FragCoord.z + k.y + k.z / gl_FragCoord.w + k.w;
}
