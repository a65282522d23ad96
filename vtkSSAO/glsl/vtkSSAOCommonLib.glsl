// SPDX-License-Identifier: BSD-3-Clause
//=========================================================================
// vtkSSAO: functions shared by the G-buffer writer and the AO shaders, and the constants
// shared with the C++ side (vtkSSAOSharedConstants.h, substituted below).
//=========================================================================

//VTK::SSAO::SharedConstants

// Octahedral unit-vector encoding: Cigolle, Donow, Evangelakos, Mara, McGuire, Meyer,
// "A Survey of Efficient Representations for Independent Unit Vectors", JCGT 3(2), 2014,
// section 3.6 (oct). The sphere is projected onto the octahedron |x|+|y|+|z| = 1, whose lower
// half is folded over the upper one, giving a point of the square [-1,1]^2 that two 16-bit
// floats store with a maximal angular error far below one degree.

// Marker written where a mapper provides no normal: the AO shader then derives the normal
// from the G-buffer's positions. Outside [-1,1]^2, so no unit vector encodes to it.
const vec2 ssaoNoNormal = vec2(4.0, 4.0);

// Marker the normal target is cleared to: no polydata mapper wrote this pixel (background,
// or a prop drawn by another kind of mapper, whose view z the resolve pass takes from the
// depth buffer). Also "no normal" for the AO shader.
const vec2 ssaoNoGBuffer = vec2(SSAO_NO_GBUFFER);

bool ssaoWrittenByPolyData(vec2 e)
{
  return e.x < 6.0;
}

// View z the view-z target is cleared to: infinitely far, so background never occludes.
const float ssaoFarViewZ = SSAO_FAR_VIEW_Z;

bool ssaoIsFar(float z)
{
  return z < -1.0e38;
}

// Of the position differences towards a pixel's forward and backward neighbour along one axis,
// the one towards the neighbour closer in depth (not across a depth discontinuity); a
// neighbour without a surface (background) is never used, and with neither the difference is
// zero. Shared by the normals rebuilt from depth in the AO shaders and in the resolve stage.
vec3 ssaoCloserDifference(vec3 forward, bool hasForward, vec3 backward, bool hasBackward)
{
  if (!hasForward)
  {
    return hasBackward ? backward : vec3(0.0);
  }
  return !hasBackward || abs(forward.z) < abs(backward.z) ? forward : backward;
}

vec2 ssaoSignNotZero(vec2 v)
{
  return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

vec2 ssaoEncodeNormal(vec3 n)
{
  float l1 = abs(n.x) + abs(n.y) + abs(n.z);
  // a zero or non-finite normal carries no direction: let the AO shader rebuild it
  if (!(l1 > 1e-30) || l1 > 1e30)
  {
    return ssaoNoNormal;
  }
  n /= l1;
  return n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * ssaoSignNotZero(n.xy);
}

bool ssaoHasNormal(vec2 e)
{
  return abs(e.x) <= 1.5 && abs(e.y) <= 1.5;
}

vec3 ssaoDecodeNormal(vec2 e)
{
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0)
  {
    n.xy = (1.0 - abs(n.yx)) * ssaoSignNotZero(n.xy);
  }
  return normalize(n);
}
