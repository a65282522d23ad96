// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: view z of a fragment for mappers whose shader has no view-space position (unlit
// primitives): from the window coordinates, z = a * gl_FragCoord.z + b + c / gl_FragCoord.w + d.
// Perspective (VTK's clip w is -z): a = b = 0, c = 1/P32, d = -P33/P32, precise at any
// near/far ratio because 1/w is interpolated, not read from the depth range. Parallel (w = 1,
// depth linear in z): a = 2/P22, b = -(1 + P23)/P22, c = d = 0. Set by vtkSSAORenderPass.
//
// SSAO_VIEWZ_FROM_DEPTH (mappers with a geometry shader): a geometry shader may emit any clip
// w (VTK 9.6's point Gaussian splats emit NDC positions, w = 1), so only the window depth is
// the surface's. With n = 2 gl_FragCoord.z - 1 = (P22 z + P23) / (P32 z + P33), solved for z:
// z = (P23 - n P33) / (n P32 - P22), for either projection (ssaoProjectionZ = P22, P23, P32,
// P33).
//=========================================================================

#ifdef SSAO_VIEWZ_FROM_DEPTH
uniform vec4 ssaoProjectionZ;

float ssaoFragmentViewZ()
{
  vec4 p = ssaoProjectionZ;
  float n = 2.0 * gl_FragCoord.z - 1.0;
  return (p.y - n * p.w) / (n * p.z - p.x);
}
#else
uniform vec4 ssaoFragCoordToViewZ;

float ssaoFragmentViewZ()
{
  vec4 k = ssaoFragCoordToViewZ;
  return k.x * gl_FragCoord.z + k.y + k.z / gl_FragCoord.w + k.w;
}
#endif
